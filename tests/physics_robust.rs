//! Bounded, verified steps: any step length, the corners of the parameter ranges, the refusals.

mod common;

use common::{max_relative_difference, paper_pulse, peak_magnitudes};
use spine_ejection::dri::{DRI_ZETA, dri_of};
use spine_ejection::limits::{self, NEWMARK_MAX_SUBSTEPS};
use spine_ejection::model::STANDARD_GRAVITY;
use spine_ejection::newmark::NewmarkParameters;
use spine_ejection::parameter::OutOfRange;
use spine_ejection::subject::{BODY_COUNT, DISC_COUNT};
use spine_ejection::{
    Cushion, Error, History, ModelOptions, Parameter, Pulse, Quantity, Simulation, Solver,
    SpineModel, Subject, simulate,
};

fn rigid() -> ModelOptions {
    ModelOptions::default()
}

fn cushioned() -> ModelOptions {
    ModelOptions {
        cushion: Some(Cushion::VAN_TOEN_MEAN),
        gravity: STANDARD_GRAVITY,
        ..Default::default()
    }
}

/// Quasi-static disc compressions under a held seat acceleration `a` (plus gravity): each disc
/// carries the mass above it.
fn quasi_static_compressions(subject: &Subject, a: f64) -> Vec<f64> {
    (0..DISC_COUNT)
        .map(|j| subject.mass_above(j) * a / subject.stiffnesses[j])
        .collect()
}

fn assert_quasi_static(sim: &Simulation, a: f64, tolerance: f64) {
    let subject = sim.model().subject().clone();
    let g = sim.model().options().gravity;
    let expected = quasi_static_compressions(&subject, a + g);
    let out = sim.outputs(a);
    let scale = expected.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    for (j, (got, expected)) in out.compression.iter().zip(&expected).enumerate() {
        let miss = (got - expected).abs() / scale;
        assert!(miss < tolerance, "disc {j}: {got} vs {expected}: {miss:e}");
    }
}

#[test]
fn one_step_of_any_length_reaches_the_static_solution_in_bounded_time() {
    // A held 10 g for h seconds from rest: once h dwarfs every time constant, the state is the
    // static one, and the DRI oscillator's in-step peak is the step response's first overshoot.
    let a = 98.0665;
    let overshoot =
        1.0 + (-DRI_ZETA * std::f64::consts::PI / (1.0 - DRI_ZETA * DRI_ZETA).sqrt()).exp();
    for options in [rigid(), cushioned()] {
        for h in [10.0, 1e3, 1e6, 1e17, 1e300] {
            let model = SpineModel::new(Subject::paper(), options).unwrap();
            let mut sim = Simulation::new(model, Solver::Exact).unwrap();
            sim.advance(h, a, a).unwrap();
            assert_quasi_static(&sim, a, 1e-9);
            let state = sim.state();
            assert!((dri_of(state.dri[0]) - a / STANDARD_GRAVITY).abs() < 1e-9);
            let peak = a / STANDARD_GRAVITY * overshoot;
            assert!(
                (state.dri_max - peak).abs() < 1e-12 * peak,
                "{} vs {peak}",
                state.dri_max
            );
        }
    }
}

/// The stiffest, lightest, most damped subject the ranges allow, variants of it, and how closely
/// runs at different step sizes agree for each (relative to the outputs' peaks): rounding only,
/// but the mixed chain's eigenproblem spans 10 decades.
fn corner_subjects() -> Vec<(Subject, f64)> {
    let mut corners = Vec::new();
    for &beta in &[limits::BETA.min, limits::BETA.max] {
        for &alpha in &[limits::ALPHA.min, limits::ALPHA.max] {
            let mut s = Subject::paper();
            s.masses = [limits::BODY_MASS.min; BODY_COUNT];
            s.stiffnesses = [limits::DISC_STIFFNESS.max; DISC_COUNT];
            s.alpha = alpha;
            s.beta = beta;
            corners.push((s, 1e-10));
        }
    }
    // Heavy and soft, and mixed extremes along the chain.
    let mut heavy = Subject::paper();
    heavy.masses = [limits::BODY_MASS.max; BODY_COUNT];
    heavy.stiffnesses = [limits::DISC_STIFFNESS.min; DISC_COUNT];
    corners.push((heavy, 1e-10));
    let mut mixed = Subject::paper();
    for i in 0..BODY_COUNT {
        mixed.masses[i] = if i % 2 == 0 {
            limits::BODY_MASS.min
        } else {
            limits::BODY_MASS.max
        };
    }
    for j in 0..DISC_COUNT {
        mixed.stiffnesses[j] = if j % 3 == 0 {
            limits::DISC_STIFFNESS.max
        } else {
            limits::DISC_STIFFNESS.min
        };
    }
    mixed.beta = limits::BETA.max;
    corners.push((mixed, 1e-7));
    // A reported case brought into the ranges: a stiff head joint under a light head.
    let mut stiff_head = Subject::paper();
    stiff_head.stiffnesses[0] = limits::DISC_STIFFNESS.max;
    stiff_head.masses[0] = limits::BODY_MASS.min;
    corners.push((stiff_head, 1e-9));
    corners
}

#[test]
fn corners_of_the_ranges_reach_the_quasi_static_limit_at_every_step_size() {
    // A held 10 g after a slow rise: every step size must land on the same static state.
    let a = 98.0665;
    // The undamped corner (α = β = 0) never settles; every other one must.
    let damped = corner_subjects()
        .into_iter()
        .map(|(s, _)| s)
        .filter(|s| s.alpha + s.beta > 0.0);
    for subject in damped {
        for options in [rigid(), cushioned()] {
            for h in [1e-5f64, 1e-3, 0.1, 30.0] {
                let model = SpineModel::new(subject.clone(), options).unwrap();
                let mut sim = Simulation::new(model, Solver::Exact).unwrap();
                // A rise to `a` over 2 s in steps of h (its first 0.1 s for the finest), then
                // one step long enough for the slowest overdamped mode to settle.
                let ramp = |t: f64| a * (t / 2.0).min(1.0);
                let mut t = 0.0;
                while t < 2.0 && t < 2000.0 * h {
                    sim.advance(h, ramp(t), ramp(t + h)).unwrap();
                    t += h;
                }
                sim.advance(2.0 - t.min(2.0) + 1e-9, ramp(t), a).unwrap();
                sim.advance(1e4, a, a).unwrap();
                assert_quasi_static(&sim, a, 1e-7);
            }
        }
    }
}

/// Largest difference between two runs on the same grid, each output relative to the largest
/// peak among the outputs of its unit: a heavy, soft chain leaves the upper discs at rounding
/// noise within a short run, which must not count as their own scale.
fn difference_by_unit(reference: &History, other: &History) -> f64 {
    // All but the risks' running maximum, which is located inside each step on interpolants
    // through states 0.1 ms apart: on the undamped corner subjects (7 kHz modes) it does not
    // reach these tolerances; nor its level, which there goes to whichever of levels loaded
    // within that error of each other comes first.
    let quantities: Vec<Quantity> = Quantity::all(true)
        .into_iter()
        .filter(|q| !matches!(q, Quantity::RiskMax | Quantity::RiskLevel))
        .collect();
    let peaks = peak_magnitudes(reference, &quantities);
    let scale = |q: Quantity| {
        quantities
            .iter()
            .zip(&peaks)
            .filter(|(p, _)| p.unit() == q.unit())
            .fold(0.0f64, |m, (_, peak)| m.max(*peak))
    };
    // The head's acceleration is the only one of its unit: the seat's is its scale too.
    let seat = reference
        .seat_acceleration
        .iter()
        .fold(0.0f64, |m, a| m.max(a.abs()));
    let mut worst = 0.0f64;
    for (r, o) in reference.outputs.iter().zip(&other.outputs) {
        for &q in &quantities {
            let floor = if q == Quantity::HeadAcceleration {
                seat
            } else {
                f64::MIN_POSITIVE
            };
            worst = worst.max((r.get(q) - o.get(q)).abs() / scale(q).max(floor));
        }
    }
    worst
}

#[test]
fn corners_of_the_ranges_give_the_same_run_at_every_step_size() {
    let pulse = paper_pulse();
    for (subject, tolerance) in corner_subjects() {
        for options in [rigid(), cushioned()] {
            let run = |step| {
                let model = SpineModel::new(subject.clone(), options).unwrap();
                simulate(model, Solver::Exact, &pulse, 0.3, step).unwrap()
            };
            let reference = run(1e-4);
            for step in [1e-3f64, 0.01, 0.03] {
                let ratio = (step / 1e-4).round() as usize;
                let on_grid = History {
                    time: reference.time.iter().step_by(ratio).copied().collect(),
                    seat_acceleration: reference.seat_acceleration.clone(),
                    outputs: reference.outputs.iter().step_by(ratio).cloned().collect(),
                };
                let d = difference_by_unit(&on_grid, &run(step));
                assert!(d < tolerance, "{subject:?} {options:?}, step {step}: {d:e}");
            }
        }
    }
}

#[test]
fn the_modal_step_equals_the_dense_exponential_on_the_paper_scenario() {
    let quantities = Quantity::all(true);
    for gravity in [0.0, STANDARD_GRAVITY] {
        let options = ModelOptions {
            cushion: None,
            gravity,
            ..Default::default()
        };
        for step in [1e-3, 7e-4] {
            let run = |solver| {
                let model = SpineModel::new(Subject::paper(), options).unwrap();
                simulate(model, solver, &paper_pulse(), 0.49, step).unwrap()
            };
            let d =
                max_relative_difference(&run(Solver::ExactDense), &run(Solver::Exact), &quantities);
            assert!(d < 2e-11, "gravity {gravity}, step {step}: {d:e}");
        }
    }
}

#[test]
fn out_of_range_values_are_refused_naming_the_parameter() {
    let out_of_range = |e: Error, expected: Parameter, name: &str| {
        assert!(e.to_string().contains(name), "{e}");
        match e {
            Error::OutOfRange(OutOfRange {
                parameter, range, ..
            }) => {
                assert_eq!(parameter, expected);
                assert_eq!(Some(range), expected.range());
            }
            other => panic!("expected OutOfRange, got {other}"),
        }
    };
    let mut s = Subject::paper();
    s.masses[0] = 1e-39;
    out_of_range(s.validate().unwrap_err(), Parameter::Mass(0), "masses.Head");
    let mut s = Subject::paper();
    s.stiffnesses[24] = 1e100;
    out_of_range(
        s.validate().unwrap_err(),
        Parameter::Stiffness(24),
        "stiffnesses.L5_S1",
    );
    let mut s = Subject::paper();
    s.alpha = 1e60;
    out_of_range(s.validate().unwrap_err(), Parameter::Alpha, "alpha");
    let mut s = Subject::paper();
    s.beta = 1e100;
    let e = SpineModel::new(s, rigid()).unwrap_err();
    out_of_range(e, Parameter::Beta, "beta");
    let gravity = ModelOptions {
        cushion: None,
        gravity: 1.7e308,
        ..Default::default()
    };
    let e = SpineModel::new(Subject::paper(), gravity).unwrap_err();
    out_of_range(e, Parameter::Gravity, "gravity");
    for (k, c, parameter, name) in [
        (1e100, 1.0, Parameter::CushionStiffness, "cushion.k"),
        (1e5, 1e100, Parameter::CushionDamping, "cushion.c"),
    ] {
        let options = ModelOptions {
            cushion: Some(Cushion {
                stiffness: k,
                damping: c,
            }),
            gravity: 0.0,
            ..Default::default()
        };
        out_of_range(
            SpineModel::new(Subject::paper(), options).unwrap_err(),
            parameter,
            name,
        );
    }
    let newmark = |gamma, beta, max_step| {
        Simulation::new(
            SpineModel::paper(),
            Solver::Newmark {
                parameters: NewmarkParameters { gamma, beta },
                max_step,
            },
        )
        .unwrap_err()
    };
    out_of_range(
        newmark(0.5, 0.25, 1e-300),
        Parameter::NewmarkStep,
        "newmark.step",
    );
    out_of_range(
        newmark(0.4, 0.25, 1e-4),
        Parameter::NewmarkGamma,
        "newmark.gamma",
    );
    out_of_range(
        newmark(0.5, 0.2, 1e-4),
        Parameter::NewmarkBeta,
        "newmark.beta",
    );
    assert!(
        newmark(1.0, 0.3, 1e-4)
            .to_string()
            .contains("2 beta >= gamma")
    );
    let mut sim = Simulation::new(SpineModel::paper(), Solver::Exact).unwrap();
    let before = sim.state().clone();
    out_of_range(
        sim.advance(1e-3, 0.0, 1e308).unwrap_err(),
        Parameter::SeatAcceleration,
        "seat_acceleration",
    );
    assert_eq!(sim.state(), &before);
}

#[test]
fn a_step_that_would_not_be_finite_leaves_the_state_alone() {
    for solver in [Solver::Exact, Solver::ExactDense, Solver::newmark(1e-4)] {
        let mut sim = Simulation::new(SpineModel::paper(), solver).unwrap();
        let mut state = sim.state().clone();
        state.x.iter_mut().for_each(|x| *x = 1e306);
        state.v.iter_mut().for_each(|v| *v = -1e306);
        sim.set_state(state.clone()).unwrap();
        match sim.advance(1e-3, 0.0, 0.0) {
            Ok(()) => {
                let s = sim.state();
                assert!(s.x.iter().chain(&s.v).all(|z| z.is_finite()));
            }
            Err(e) => {
                assert!(matches!(e, Error::Numerical(_)), "{e}");
                assert_eq!(sim.state(), &state);
            }
        }
    }
}

#[test]
fn newmark_refuses_a_step_with_too_many_substeps() {
    let mut sim = Simulation::new(SpineModel::paper(), Solver::newmark(1e-6)).unwrap();
    let e = sim
        .advance(1e-6 * NEWMARK_MAX_SUBSTEPS * 1.01, 0.0, 0.0)
        .unwrap_err();
    assert!(e.to_string().contains("Newmark steps"), "{e}");
    assert_eq!(sim.time(), 0.0);
    sim.advance(0.5, 0.0, 10.0).unwrap();
}

#[test]
fn a_fixed_step_run_and_an_importer_cycling_step_sizes_reuse_their_discretisations() {
    let pulse = paper_pulse();
    let mut sim = Simulation::new(SpineModel::paper(), Solver::Exact).unwrap();
    // Steps t₁ − t₀ of an importer that adds h to its time: equal to within rounding.
    let mut t: f64 = 0.123;
    for _ in 0..500 {
        let next = t + 1e-3;
        sim.advance(next - t, pulse.right_value(t), pulse.left_value(next))
            .unwrap();
        t = next;
    }
    assert_eq!(sim.cached_step_sizes(), 1);
    for round in 0..20 {
        for k in 1..=9 {
            sim.advance(1e-4 * k as f64, 0.0, 0.0).unwrap();
        }
        assert_eq!(sim.cached_step_sizes(), 10, "round {round}");
    }
    // A clone shares the cache; reset keeps it.
    let mut clone = sim.clone();
    clone.reset();
    assert_eq!(clone.cached_step_sizes(), 10);
}

#[test]
fn newmark_follows_a_finely_sampled_half_sine_pulse_at_late_times() {
    // 15 g half-sine over 0.5 s sampled every 0.1 ms as a CSV would hold it: breakpoints a
    // rounding hair off the 50 µs step boundaries must not become sub-steps of 1e-17 s.
    let times: Vec<f64> = (0..=5000)
        .map(|k| format!("{:.4}", k as f64 * 1e-4).parse().unwrap())
        .collect();
    let values: Vec<f64> = times
        .iter()
        .map(|t| 15.0 * STANDARD_GRAVITY * (std::f64::consts::PI * t / 0.5).sin())
        .collect();
    let pulse = Pulse::table(times, values).unwrap();
    let quantities = Quantity::all(false);
    let exact = simulate(SpineModel::paper(), Solver::Exact, &pulse, 0.5, 5e-5).unwrap();
    // Newmark's own error is second order: 4e-6 of the peak at 50 µs, 1.6e-7 at 10 µs.
    let fine = simulate(
        SpineModel::paper(),
        Solver::newmark(1e-5),
        &pulse,
        0.5,
        5e-5,
    )
    .unwrap();
    let d = max_relative_difference(&exact, &fine, &quantities);
    assert!(d < 1e-6, "{d:e}");
    let newmark = simulate(
        SpineModel::paper(),
        Solver::newmark(5e-5),
        &pulse,
        0.5,
        5e-5,
    )
    .unwrap();
    let head = |h: &spine_ejection::History| {
        h.outputs
            .iter()
            .map(|o| o.head_acceleration.abs())
            .fold(0.0, f64::max)
            / STANDARD_GRAVITY
    };
    assert!(
        (head(&newmark) - head(&exact)).abs() < 1e-3,
        "{} g",
        head(&newmark)
    );
}
