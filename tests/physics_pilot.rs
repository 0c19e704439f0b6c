//! The cushion force, the per-level fracture risk and their running maximum through the core
//! simulation, against hand computations and finely sampled reference runs; and, with the
//! contact law off, every output as it was before they were added.

use spine_ejection::contact::{Bottoming, ContactLaw, Regime};
use spine_ejection::model::STANDARD_GRAVITY;
use spine_ejection::subject::{BODY_COUNT, DISC_COUNT, DISC_NAMES};
use spine_ejection::{
    Cushion, Error, ModelOptions, Outputs, Pulse, Quantity, Simulation, Solver, SpineModel,
    Subject, simulate,
};

const G: f64 = STANDARD_GRAVITY;

fn model(cushion: Option<Cushion>, contact: ContactLaw, length_scale: f64) -> SpineModel {
    SpineModel::new(
        Subject::paper(),
        ModelOptions {
            cushion,
            gravity: G,
            contact,
            length_scale,
        },
    )
    .unwrap()
}

/// Separation and bottoming on a soft cushion that bottoms out under the paper's ramp.
fn full_law() -> ContactLaw {
    ContactLaw {
        separation: true,
        bottoming: Some(Bottoming {
            bottom_out: 0.02,
            stiffness: 2e6,
        }),
    }
}

fn soft() -> Cushion {
    Cushion {
        stiffness: 60e3,
        damping: 1.5e3,
    }
}

/// Catapult then deceleration, m/s²: 12 g from 20 ms to 100 ms, −3 g to 160 ms, then 0; the
/// occupant leaves the seat in the deceleration and lands again.
fn catapult() -> Pulse {
    Pulse::table(
        vec![0.0, 0.02, 0.1, 0.11, 0.16, 0.17, 0.4],
        vec![0.0, 12.0 * G, 12.0 * G, -3.0 * G, -3.0 * G, 0.0, 0.0],
    )
    .unwrap()
}

/// The state (x, ẋ) of `sim` and its time.
fn state(sim: &Simulation) -> (Vec<f64>, Vec<f64>) {
    (sim.state().x.clone(), sim.state().v.clone())
}

/// Steps `sim` along `pulse` to `t` (s) on steps of `h`.
fn run_to(sim: &mut Simulation, pulse: &Pulse, t: f64, h: f64) {
    while sim.time() < t - 1e-12 {
        let t0 = sim.time();
        let step = h.min(t - t0);
        sim.advance(step, pulse.right_value(t0), pulse.left_value(t0 + step))
            .unwrap();
    }
}

/// The pelvis's momentum balance: the cushion's force on it equals its mass times its absolute
/// acceleration (from a central difference of the velocity along the exact solution) plus the
/// lowest disc's force (by hand, k (c + β ċ)), the Rayleigh damper's α m ẋ (against the
/// centre of mass when airborne) and its weight.
fn check_pelvis_balance(model: &SpineModel, pulse: &Pulse, times: &[f64]) -> usize {
    let subject = model.subject().clone();
    let n = BODY_COUNT;
    let (m, k, beta, alpha) = (
        subject.masses[n - 1],
        subject.stiffnesses[DISC_COUNT - 1],
        subject.beta,
        subject.alpha,
    );
    let mut airborne = 0;
    for &t in times {
        let mut sim = Simulation::new(model.clone(), Solver::Exact).unwrap();
        let eps = 1e-6;
        run_to(&mut sim, pulse, t - eps, 1e-3);
        let before = sim.state().v[n - 1];
        run_to(&mut sim, pulse, t, 1e-3);
        let (x, v) = state(&sim);
        let a = pulse.right_value(t);
        let outputs = sim.outputs(a);
        airborne += usize::from(sim.state().regime == Regime::Airborne);
        run_to(&mut sim, pulse, t + eps, 1e-3);
        let after = sim.state().v[n - 1];
        let relative_acceleration = (after - before) / (2.0 * eps);
        let disc = k * (x[n - 1] - x[n - 2] + beta * (v[n - 1] - v[n - 2]));
        // The αM damper acts against the seat, or against the centre of mass when airborne.
        let frame = if sim.state().regime == Regime::Airborne {
            let masses = &subject.masses;
            masses.iter().zip(&v).map(|(m, v)| m * v).sum::<f64>() / masses.iter().sum::<f64>()
        } else {
            0.0
        };
        let damper = alpha * m * (v[n - 1] - frame);
        let expected = m * (relative_acceleration + a) + disc + damper + m * G;
        let force = outputs.get(Quantity::CushionForce);
        // The difference quotient is second order: (1 µs)² times the jerk's rate.
        let scale = disc.abs().max(force.abs()).max(m * G);
        assert!(
            (force - expected).abs() <= 2e-4 * scale,
            "t = {t:?}: cushion.force {force:?}, momentum balance {expected:?}"
        );
        // And the law itself, by hand from the compression and its rate.
        let (delta, rate) = (-x[n - 1], -v[n - 1]);
        let cushion = model.options().cushion.unwrap();
        let mut law = cushion.stiffness * delta + cushion.damping * rate;
        if let Some(b) = model.options().contact.bottoming
            && delta > b.bottom_out
        {
            law += b.stiffness * (delta - b.bottom_out);
        }
        if model.options().contact.separation && !(delta > 0.0 && law > 0.0) {
            law = 0.0;
        }
        assert!(
            (force - law).abs() <= 1e-9 * law.abs().max(1.0),
            "t = {t:?}: {force:?} vs the law {law:?}"
        );
    }
    airborne
}

#[test]
fn cushion_force_balances_the_pelvis_momentum_on_the_linear_and_the_contact_cushion() {
    let times: Vec<f64> = (1..40).map(|k| k as f64 * 0.0097).collect();
    let linear = model(Some(Cushion::VAN_TOEN_MEAN), ContactLaw::default(), 1.0);
    check_pelvis_balance(&linear, &catapult(), &times);
    // With separation the occupant leaves the seat: some of the instants are airborne (force 0).
    let contact = model(Some(soft()), full_law(), 1.0);
    let airborne = check_pelvis_balance(&contact, &catapult(), &times);
    assert!(airborne >= 2, "{airborne} airborne instants");
    // The rigid seat has no cushion: its force is 0.
    let history = simulate(SpineModel::paper(), Solver::Exact, &catapult(), 0.2, 1e-3).unwrap();
    assert!(history.outputs.iter().all(|o| o.cushion_force == 0.0));
}

/// Strengths by hand (N): 3,022 N for C1 to T1, then 170 N more per level down to L5.
fn strength_by_hand(vertebra: &str) -> f64 {
    let order = [
        "C1", "C2", "C3", "C4", "C5", "C6", "C7", "T1", "T2", "T3", "T4", "T5", "T6", "T7", "T8",
        "T9", "T10", "T11", "T12", "L1", "L2", "L3", "L4", "L5",
    ];
    let v = order.iter().position(|o| *o == vertebra).unwrap();
    3022.0 + 170.0 * v.saturating_sub(7) as f64
}

#[test]
fn risk_is_the_disc_force_over_the_weaker_vertebras_strength() {
    // 60 ms into the paper's ramp, and 30 ms into a deceleration that puts the upper discs in
    // tension; the reference and a 95th-percentile occupant (λ = 1.0924, λ² = 1.19342).
    let ramp = Pulse::ramp(2.0, 0.25).unwrap();
    let drop = Pulse::table(vec![0.0, 0.01, 0.2], vec![0.0, -8.0 * G, -8.0 * G]).unwrap();
    let mut tension = 0;
    for (lambda, area) in [(1.0, 1.0), (1.092_436, 1.193_416_4)] {
        for (pulse, t) in [(&ramp, 0.06), (&drop, 0.03)] {
            let model = model(None, ContactLaw::default(), lambda);
            let mut sim = Simulation::new(model, Solver::Exact).unwrap();
            run_to(&mut sim, pulse, t, 1e-3);
            let o = sim.outputs(pulse.left_value(t));
            // Disc: (its name, the weaker of the vertebrae it joins).
            for (disc, weaker) in [
                ("Head_C1", "C1"),
                ("C7_T1", "C7"),
                ("T1_T2", "T1"),
                ("T12_L1", "T12"),
                ("L4_L5", "L4"),
                ("L5_S1", "L5"),
            ] {
                let j = DISC_NAMES.iter().position(|d| *d == disc).unwrap();
                let force = o.disc_force[j];
                let expected = if force > 0.0 {
                    force / (strength_by_hand(weaker) * area)
                } else {
                    tension += 1;
                    0.0
                };
                let risk = o.get(Quantity::Risk(j));
                assert!(
                    (risk - expected).abs() <= 1e-6 * expected,
                    "λ {lambda:?}, {disc}: risk {risk:?}, force/strength {expected:?}"
                );
            }
        }
    }
    assert!(tension >= 2, "{tension} levels in tension");
}

/// The largest risk over the levels at each sample of a run on steps of `h` to `stop`, and the
/// level, from the disc forces and the strengths by hand.
fn sampled_peak(model: &SpineModel, pulse: &Pulse, stop: f64, h: f64) -> (f64, usize) {
    let strengths: Vec<f64> = (0..DISC_COUNT)
        .map(|j| {
            let names = spine_ejection::subject::BODY_NAMES;
            let candidates: Vec<f64> = [j, j + 1]
                .iter()
                .filter(|&&b| (1..=24).contains(&b))
                .map(|&b| strength_by_hand(names[b]))
                .collect();
            candidates.into_iter().fold(f64::INFINITY, f64::min)
                * model.options().length_scale.powi(2)
        })
        .collect();
    let history = simulate(model.clone(), Solver::Exact, pulse, stop, h).unwrap();
    let mut best = (0.0, usize::MAX);
    for o in &history.outputs {
        for (j, strength) in strengths.iter().enumerate() {
            let risk = o.disc_force[j].max(0.0) / strength;
            if risk > best.0 {
                best = (risk, j);
            }
        }
    }
    best
}

fn final_outputs(model: &SpineModel, pulse: &Pulse, stop: f64, h: f64) -> Outputs {
    let history = simulate(model.clone(), Solver::Exact, pulse, stop, h).unwrap();
    history.outputs.last().unwrap().clone()
}

/// The runs `risk_max` is checked on: a name, the model, the pulse and the stop time (s).
fn risk_cases() -> [(&'static str, SpineModel, Pulse, f64); 3] {
    [
        (
            "rigid seat, paper's ramp",
            model(None, ContactLaw::default(), 1.0),
            Pulse::ramp(2.0, 0.25).unwrap(),
            0.4,
        ),
        (
            "linear cushion, catapult",
            model(Some(Cushion::VAN_TOEN_MEAN), ContactLaw::default(), 1.0),
            catapult(),
            0.3,
        ),
        (
            "separation and bottoming, catapult",
            model(Some(soft()), full_law(), 1.0),
            catapult(),
            0.3,
        ),
    ]
}

#[test]
fn risk_max_and_its_level_are_the_peak_of_a_finely_sampled_run() {
    for (name, model, pulse, stop) in risk_cases() {
        let (reference, level) = sampled_peak(&model, &pulse, stop, 1e-5);
        // Within the reference's own sampling error (it may miss the curvature over 5 µs),
        // whatever the step.
        for (h, tolerance) in [(1e-3, 1e-7), (4e-3, 1e-7)] {
            let o = final_outputs(&model, &pulse, stop, h);
            let error = (o.risk_max - reference) / reference;
            assert!(
                error.abs() <= tolerance,
                "{name}, h = {h:?}: risk_max {:?}, reference {reference:?}",
                o.risk_max
            );
            assert_eq!(
                o.risk_level, level as f64,
                "{name}, h = {h:?}: level {} vs {}",
                o.risk_level, DISC_NAMES[level]
            );
            // The running maximum over the levels and time, at least every sample's risk.
            let history = simulate(model.clone(), Solver::Exact, &pulse, stop, h).unwrap();
            for pair in history.outputs.windows(2) {
                assert!(pair[1].risk_max >= pair[0].risk_max);
                assert!(pair[1].risk.iter().all(|r| *r <= pair[1].risk_max));
            }
        }
    }
}

/// Every run of `model` before the cushion force and the risk were added, as a hash of the bits
/// of its outputs, for the paper's ramp sampled every millisecond to 0.3 s.
fn hash_of_base_outputs(model: &SpineModel, solver: Solver) -> u64 {
    let pulse = Pulse::ramp(2.0, 0.25).unwrap();
    let history = simulate(model.clone(), solver, &pulse, 0.3, 1e-3).unwrap();
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for o in &history.outputs {
        for q in Quantity::base(model.options().cushion.is_some()) {
            hash = (hash ^ o.get(q).to_bits()).wrapping_mul(0x0100_0000_01b3);
        }
    }
    hash
}

/// With separation and bottoming off, every output that existed before is bit for bit what it
/// was: hashes recorded from the code before the contact law and the risk were wired in (on
/// an AVX2+FMA machine without AVX-512, whose kernels they are; elsewhere the kernels round
/// differently and the test says so and checks nothing).
#[test]
fn with_the_contact_law_off_every_old_output_is_bit_identical() {
    #[cfg(target_arch = "x86_64")]
    let same_kernels = is_x86_feature_detected!("avx2")
        && is_x86_feature_detected!("fma")
        && !is_x86_feature_detected!("avx512f");
    #[cfg(not(target_arch = "x86_64"))]
    let same_kernels = false;
    if !same_kernels {
        eprintln!("the recorded hashes are of the AVX2+FMA kernels: not checked here");
        return;
    }
    let recorded: [(Option<Cushion>, f64, [u64; 3]); 3] = [
        (
            None,
            0.0,
            [0xd95d82eef8d43628, 0xe18f33b1440e5922, 0xce9d3f5dfef5826a],
        ),
        (
            None,
            G,
            [0xc633d045529fb71d, 0xdcb18256de92f82a, 0x52d902f4bc9b0aed],
        ),
        (
            Some(Cushion::VAN_TOEN_MEAN),
            G,
            [0x2a95736295913fcc, 0x34afb0dda4b12641, 0x939669bd868bb856],
        ),
    ];
    for (cushion, gravity, hashes) in recorded {
        let model = SpineModel::new(Subject::paper(), ModelOptions::new(cushion, gravity)).unwrap();
        for (solver, hash) in [Solver::Exact, Solver::ExactDense, Solver::newmark(2e-4)]
            .into_iter()
            .zip(hashes)
        {
            assert_eq!(
                hash_of_base_outputs(&model, solver),
                hash,
                "{cushion:?}, gravity {gravity:?}, {solver:?}"
            );
        }
    }
}

#[test]
fn the_contact_law_runs_on_both_exact_solvers_and_newmark_refuses_it() {
    let model = model(Some(soft()), full_law(), 1.0);
    let exact = simulate(model.clone(), Solver::Exact, &catapult(), 0.3, 1e-3).unwrap();
    let dense = simulate(model.clone(), Solver::ExactDense, &catapult(), 0.3, 1e-3).unwrap();
    for (a, b) in exact.outputs.iter().zip(&dense.outputs) {
        assert_eq!(a, b);
    }
    let Err(Error::InvalidParameter(message)) = Simulation::new(model, Solver::newmark(1e-4))
    else {
        panic!("Newmark must refuse the contact law")
    };
    assert!(message.contains("exact solver only"), "{message}");
    // Separation and bottoming need a cushion.
    let options = ModelOptions {
        contact: full_law(),
        ..Default::default()
    };
    assert!(SpineModel::new(Subject::paper(), options).is_err());
}

#[test]
fn a_saved_state_with_its_regime_and_risk_replays_bit_for_bit() {
    let model = model(Some(soft()), full_law(), 1.0);
    let pulse = catapult();
    let mut sim = Simulation::new(model.clone(), Solver::Exact).unwrap();
    // Into the flight: airborne, risk_max set on the catapult stroke.
    run_to(&mut sim, &pulse, 0.14, 1e-3);
    let saved = sim.state().clone();
    assert_eq!(saved.regime, Regime::Airborne, "{saved:?}");
    assert!(saved.risk_max > 0.0 && saved.risk_level.is_some());
    run_to(&mut sim, &pulse, 0.3, 1e-3);
    let mut restored = Simulation::new(model, Solver::Exact).unwrap();
    restored.set_state(saved).unwrap();
    run_to(&mut restored, &pulse, 0.3, 1e-3);
    assert_eq!(restored.state(), sim.state());
    assert_eq!(restored.outputs(0.0), sim.outputs(0.0));
}

#[test]
fn the_injury_probability_is_the_curve_at_dri_max() {
    let history = simulate(SpineModel::paper(), Solver::Exact, &catapult(), 0.3, 1e-3).unwrap();
    let last = history.outputs.last().unwrap();
    assert!(last.dri_max > 5.0);
    // Φ((ln DRI_max − ln DRI₅₀)/0.1), DRI₅₀ = 18·exp(1.644854·0.1), by libm's erfc here.
    let z = (last.dri_max / (18.0 * (1.644_853_626_951_472_2f64 * 0.1).exp())).ln() / 0.1;
    let expected = 0.5 * libm::erfc(-z / std::f64::consts::SQRT_2);
    let got = last.get(Quantity::DriInjuryProbability);
    assert!((got - expected).abs() <= 1e-12, "{got:?} vs {expected:?}");
}

/// The peak of the risks over a run of `model` that holds the seat acceleration of `pulse` at
/// its value at the start of each step of `h` (as an importer without input derivatives does),
/// sampled every `h / substeps`: the reference for `risk_max` under such an input.
fn held_input_peaks(model: &SpineModel, pulse: &Pulse, stop: f64, h: f64, substeps: usize) -> f64 {
    let mut sim = Simulation::new(model.clone(), Solver::Exact).unwrap();
    let piece = h / substeps as f64;
    let mut peak = 0.0f64;
    for k in 0..(stop / h).round() as usize {
        let a = pulse.right_value(k as f64 * h);
        for _ in 0..substeps {
            sim.advance_continuing(piece, a, a).unwrap();
            let o = sim.outputs(a);
            peak = o.risk.iter().fold(peak, |p, r| p.max(*r));
        }
    }
    peak
}

#[test]
fn risk_max_under_a_held_input_is_the_peak_of_the_same_input_sampled_finely() {
    for (name, model, pulse, stop) in risk_cases() {
        for h in [1e-3, 4e-3] {
            // Sampled every 2 µs: within a few 10⁻⁹ of the peak; the cubic over each step alone
            // misses it by 3·10⁻⁴ on the rigid seat, where the transient after each jump is.
            let reference = held_input_peaks(&model, &pulse, stop, h, (h / 2e-6).round() as usize);
            let mut sim = Simulation::new(model.clone(), Solver::Exact).unwrap();
            for k in 0..(stop / h).round() as usize {
                let a = pulse.right_value(k as f64 * h);
                sim.advance_continuing(h, a, a).unwrap();
            }
            let error = (sim.state().risk_max - reference) / reference;
            assert!(
                error.abs() <= 1e-7,
                "{name}, h = {h:?}: risk_max {:?}, reference {reference:?}",
                sim.state().risk_max
            );
        }
    }
}

/// Issue 22: nothing connects an airborne occupant to the seat. A 15 g launch for 0.1 s, then
/// the seat dropping away at 1.5 g below free fall: while the pelvis is off the cushion the
/// seat feels no force (`seat_force` is the cushion's, 0; the Rayleigh αM term used to act as a
/// dashpot from every body to the seat, up to 1.2 kN), and the occupant's momentum changes by
/// its weight and the frame's acceleration alone, Σm·Δẋ = −M∫(a + g)dt.
#[test]
fn an_airborne_occupant_feels_nothing_from_the_seat() {
    let model = model(Some(Cushion::VAN_TOEN_MEAN), full_law(), 1.0);
    let total: f64 = model.masses().iter().sum();
    let mut sim = Simulation::new(model, Solver::Exact).unwrap();
    let seat = |t: f64| if t < 0.1 { 15.0 * G } else { -2.5 * G };
    let h = 1e-3;
    let momentum = |sim: &Simulation| {
        let masses = sim.model().masses();
        masses
            .iter()
            .zip(&sim.state().v)
            .map(|(m, v)| m * v)
            .sum::<f64>()
    };
    let (mut airborne_steps, mut worst_balance) = (0, 0.0f64);
    let mut swing = (0.0f64, 0.0f64);
    for k in 0..300 {
        let a = seat(k as f64 * h);
        let before = (sim.state().regime, momentum(&sim));
        sim.advance(h, a, a).unwrap();
        let outputs = sim.outputs(a);
        if sim.state().regime == Regime::Airborne {
            let (seat_force, cushion) = (
                outputs.get(Quantity::SeatForce),
                outputs.get(Quantity::CushionForce),
            );
            swing = (swing.0.min(seat_force), swing.1.max(seat_force));
            assert_eq!(cushion, 0.0, "step {k}");
            if before.0 == Regime::Airborne {
                airborne_steps += 1;
                let change = momentum(&sim) - before.1;
                let expected = -total * (a + G) * h;
                worst_balance = worst_balance.max((change - expected).abs() / expected.abs());
            }
        }
    }
    assert!(airborne_steps > 100, "airborne for {airborne_steps} steps");
    assert_eq!(swing, (0.0, 0.0), "seat_force while airborne");
    assert!(
        worst_balance < 1e-9,
        "momentum balance off by {worst_balance:e}"
    );
}
