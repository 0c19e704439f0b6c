//! Model Exchange directional derivatives of the pilot's outputs (the cushion force, the levels'
//! risks, `risk_max` and the injury probability) through the FMI 2.0 C ABI, against central
//! finite differences of the FMU's own outputs and state derivatives: with the linear cushion,
//! and with separation and bottoming in each regime (airborne, contact, bottomed) at a state
//! away from every switching surface, with levels in compression and in tension.

mod fmi_support;

use fmi_support::*;
use spine_ejection::fmi2::interface::{Causality, GUID, Kind, STATE_VECTOR, VARIABLES};
use spine_ejection::fmi2::*;
use spine_ejection::fracture::spinal_injury_probability;
use spine_ejection::subject::DISC_NAMES;

const NX: usize = 54;
const PELVIS: usize = 25;
const BOTTOM_OUT: f64 = 0.03;
/// The level stretched into tension in every state below (T4-T5).
const STRETCHED: usize = 11;

fn instance(separation: bool, bottoming: bool) -> Fmu {
    let fmu = Fmu::try_new("spine", fmi2ModelExchange, GUID, None, false, |_| {})
        .0
        .expect("ME instantiation succeeds");
    assert_eq!(fmu.set_boolean("cushion", true), fmi2OK);
    assert_eq!(fmu.set_real("gravity", 9.81), fmi2OK);
    assert_eq!(fmu.set_boolean("cushion.separation", separation), fmi2OK);
    assert_eq!(fmu.set_boolean("cushion.bottoming", bottoming), fmi2OK);
    assert_eq!(fmu.set_real("cushion.bottom_out", BOTTOM_OUT), fmi2OK);
    fmu.initialize();
    settle(&fmu);
    fmu
}

/// Event mode, event iteration until the regime is settled, continuous-time mode.
fn settle(fmu: &Fmu) {
    let mut info = fmi2EventInfo::default();
    for _ in 0..5 {
        assert_eq!(unsafe { fmi2NewDiscreteStates(fmu.c, &mut info) }, fmi2OK);
        if info.newDiscreteStatesNeeded == fmi2False {
            break;
        }
    }
    assert_eq!(info.newDiscreteStatesNeeded, fmi2False, "settled");
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, fmi2OK);
}

fn name_of(vr: u32) -> String {
    VARIABLES
        .iter()
        .find(|v| v.value_reference == vr)
        .unwrap()
        .name
        .to_owned()
}

/// Every Real output, the pilot's included.
fn real_outputs() -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output && v.kind == Kind::Real)
        .map(|v| v.value_reference)
        .collect()
}

/// The state at rest on the cushion with every body moved by `shift` (m, up), the bodies from
/// the head to the one above [`STRETCHED`] 2 mm further up (that level in tension, the others
/// in compression), and small velocities.
fn shaped(rest: &[f64], shift: f64) -> Vec<f64> {
    let mut x = rest.to_vec();
    for (i, xi) in x[..=PELVIS].iter_mut().enumerate() {
        *xi += shift + if i <= STRETCHED { 2e-3 } else { 0.0 };
    }
    for (i, vi) in x[26..26 + PELVIS + 1].iter_mut().enumerate() {
        *vi += 0.01 * (0.3 * i as f64).cos();
    }
    // The DRI model deflected upward (DRI about 20): DRI above the DRI_max committed at the
    // last accepted point, so DRI_max is DRI now and the injury probability (about 0.27) that
    // of DRI.
    x[52] = 0.07;
    x[53] = 0.05;
    x
}

/// The knowns (states, then `seat_acceleration`) and the seeds probed: a spread direction, its
/// opposite, and the pelvis displacement, velocity and the input alone.
fn seeds(fmu: &Fmu) -> (Vec<u32>, Vec<Vec<f64>>) {
    let mut nominals = vec![0.0; NX];
    let status = unsafe { fmi2GetNominalsOfContinuousStates(fmu.c, nominals.as_mut_ptr(), NX) };
    assert_eq!(status, fmi2OK);
    let mut knowns: Vec<u32> = STATE_VECTOR.iter().map(|s| s.value_reference).collect();
    knowns.push(vr("seat_acceleration"));
    let mut spread: Vec<f64> = (0..NX)
        .map(|k| nominals[k] * (1.3 * k as f64 + 0.7).sin())
        .collect();
    spread.push(100.0);
    let unit = |k: usize, scale: f64| {
        let mut s = vec![0.0; NX + 1];
        s[k] = scale;
        s
    };
    let opposite = spread.iter().map(|s| -s).collect();
    let seeds = vec![
        spread,
        opposite,
        unit(PELVIS, nominals[PELVIS]),
        unit(26 + PELVIS, nominals[26 + PELVIS]),
        unit(NX, 100.0),
    ];
    (knowns, seeds)
}

/// Checks the directional derivatives at the current state against central differences of
/// the outputs and derivatives; every seed moves the state by at most 1e-6 m, 1e-5 m/s.
/// Returns the outputs at the state, by name.
fn check_at(fmu: &Fmu, x: &[f64], input: f64, what: &str, skip: &[&str]) -> Vec<(String, f64)> {
    let outputs = real_outputs();
    let mut unknowns: Vec<u32> = STATE_VECTOR.iter().map(|s| s.derivative).collect();
    unknowns.extend(&outputs);
    let names: Vec<String> = unknowns.iter().map(|&v| name_of(v)).collect();
    let evaluate = |x: &[f64], a: f64| -> Vec<f64> {
        fmu.set_states(x);
        assert_eq!(fmu.set_real("seat_acceleration", a), fmi2OK);
        let mut y = fmu.derivatives();
        y.extend(fmu.get_reals(&outputs));
        y
    };
    let at = evaluate(x, input);
    let (knowns, seeds) = seeds(fmu);
    let eps = 1e-4;
    let mut failures = Vec::new();
    for (s, seed) in seeds.iter().enumerate() {
        evaluate(x, input);
        let exact = fmu.directional(&unknowns, &knowns, seed);
        let shifted = |h: f64| {
            let xs: Vec<f64> = x.iter().zip(seed).map(|(x, d)| x + h * d).collect();
            evaluate(&xs, input + h * seed[NX])
        };
        let (plus, minus) = (shifted(eps), shifted(-eps));
        for k in 0..unknowns.len() {
            if skip.contains(&names[k].as_str()) {
                continue;
            }
            let fd = (plus[k] - minus[k]) / (2.0 * eps);
            // The model is piecewise linear: the difference is exact but for the rounding of
            // the values differenced.
            let rounding = 1e-13 * (plus[k].abs() + minus[k].abs() + at[k].abs()) / eps;
            if (fd - exact[k]).abs() > 1e-6 * exact[k].abs().max(fd.abs()) + rounding {
                failures.push(format!(
                    "{what}, seed {s}: {}: finite difference {fd:e} vs directional derivative \
                     {:e} (value {:e})",
                    names[k], exact[k], at[k]
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    evaluate(x, input);
    let values = fmu.get_reals(&outputs);
    outputs.iter().map(|&v| name_of(v)).zip(values).collect()
}

fn value(values: &[(String, f64)], name: &str) -> f64 {
    values.iter().find(|(n, _)| n == name).unwrap().1
}

/// The levels are in compression but [`STRETCHED`], in tension, and no level is near 0 force.
fn assert_levels(values: &[(String, f64)], what: &str) {
    for (j, disc) in DISC_NAMES.iter().enumerate() {
        let force = value(values, &format!("{disc}.force"));
        let risk = value(values, &format!("{disc}.risk"));
        if j == STRETCHED {
            assert!(
                force < -500.0 && risk == 0.0,
                "{what}: {disc} {force} {risk}"
            );
        } else {
            assert!(force > 20.0 && risk > 0.0, "{what}: {disc} {force} {risk}");
        }
    }
}

/// The linear cushion: a mid-range state with one level in tension.
#[test]
fn linear_cushion_derivatives_agree_with_finite_differences() {
    let fmu = instance(false, false);
    let rest = fmu.states();
    for shift in [0.0, -0.01] {
        let x = shaped(&rest, shift);
        let values = check_at(
            &fmu,
            &x,
            50.0,
            &format!("linear cushion, shift {shift}"),
            &[],
        );
        assert_levels(&values, "linear cushion");
        assert!(value(&values, "cushion.force") > 0.0);
    }
    // Lifted off the seat, the linear cushion pulls the pelvis down.
    let x = shaped(&rest, 0.05);
    let values = check_at(&fmu, &x, 50.0, "linear cushion, lifted", &[]);
    assert!(value(&values, "cushion.force") < -5e3);
}

/// Separation and bottoming: one state well inside each regime (the regime settled by event
/// iteration there, as an importer's event at the crossing leaves it).
#[test]
fn contact_law_derivatives_agree_with_finite_differences_in_each_regime() {
    for (separation, bottoming) in [(true, true), (true, false), (false, true)] {
        let fmu = instance(separation, bottoming);
        let rest = fmu.states();
        let delta_rest = -rest[PELVIS];
        // Pelvis compression 5 cm above the seat, 15 mm, 45 mm (bottomed beyond 30 mm).
        for (delta, regime) in [(-0.05, "airborne"), (0.015, "contact"), (0.045, "bottomed")] {
            if (regime == "airborne" && !separation) || (regime == "bottomed" && !bottoming) {
                continue;
            }
            let x = shaped(&rest, delta_rest - delta);
            // The event (which commits DRI_max) with the DRI lower than at the state checked,
            // so that DRI_max follows DRI there rather than sitting at its kink.
            let mut event = x.clone();
            event[52] *= 0.5;
            fmu.set_states(&event);
            assert_eq!(unsafe { fmi2EnterEventMode(fmu.c) }, fmi2OK);
            settle(&fmu);
            let what = format!("separation {separation}, bottoming {bottoming}, {regime}");
            let values = check_at(&fmu, &x, 50.0, &what, &[]);
            assert_levels(&values, &what);
            let force = value(&values, "cushion.force");
            let compression = value(&values, "cushion.compression");
            assert!((compression - delta).abs() < 1e-12, "{what}: {compression}");
            match regime {
                "airborne" => assert_eq!(force, 0.0, "{what}"),
                _ => assert!(force > 1e3, "{what}: {force}"),
            }
        }
    }
}

/// At an accepted point (fmi2CompletedIntegratorStep) where the risk and the DRI now are the
/// maxima: `risk_max`, raised only at accepted points, does not move with the state and its
/// directional derivative is 0; `DRI_max` sits at its kink (it follows DRI up, not down) and
/// both it and the injury probability are given the derivative of the rising branch.
#[test]
fn running_outputs_at_an_accepted_point() {
    let fmu = instance(true, true);
    let rest = fmu.states();
    let x = shaped(&rest, -rest[PELVIS] - 0.045);
    fmu.set_states(&x);
    assert_eq!(unsafe { fmi2EnterEventMode(fmu.c) }, fmi2OK);
    settle(&fmu);
    // The current point accepted: risk_max is the largest risk now.
    let (mut enter, mut terminate) = (fmi2False, fmi2False);
    let status =
        unsafe { fmi2CompletedIntegratorStep(fmu.c, fmi2True, &mut enter, &mut terminate) };
    assert_eq!(status, fmi2OK);
    // DRI_max is at the current DRI: a kink (it follows DRI up, not down), where a central
    // difference gives half the slope; it and the probability are left out here.
    let values = check_at(
        &fmu,
        &x,
        50.0,
        "running maxima",
        &["DRI_max", "DRI_injury_probability"],
    );
    let largest = DISC_NAMES
        .iter()
        .map(|d| value(&values, &format!("{d}.risk")))
        .fold(0.0, f64::max);
    assert_eq!(value(&values, "risk_max"), largest);
    let dri_max = value(&values, "DRI_max");
    assert!(dri_max > 10.0, "{dri_max}");
    let probability = value(&values, "DRI_injury_probability");
    assert_eq!(probability, spinal_injury_probability(dri_max));
    assert!(probability > 0.1, "{probability}");
    let (knowns, seeds) = seeds(&fmu);
    let running = [
        vr("risk_max"),
        vr("DRI"),
        vr("DRI_max"),
        vr("DRI_injury_probability"),
    ];
    for seed in &seeds {
        let d = fmu.directional(&running, &knowns, seed);
        assert_eq!(d[0], 0.0, "risk_max");
        // At the kink DRI_max = DRI both follow DRI, and the probability DRI_max.
        assert_eq!(d[2], d[1], "DRI_max");
        let h = 1e-6 * dri_max;
        let slope = (spinal_injury_probability(dri_max + h)
            - spinal_injury_probability(dri_max - h))
            / (2.0 * h);
        assert!(
            (d[3] - slope * d[2]).abs() <= 1e-6 * (slope * d[2]).abs() + 1e-300,
            "DRI_injury_probability: {} vs {}",
            d[3],
            slope * d[2]
        );
    }
}

/// Model Exchange between accepted points: `DRI_max` is the largest of the committed maximum
/// and the DRI now, and the injury probability is that of the `DRI_max` reported.
#[test]
fn injury_probability_is_that_of_the_dri_max_reported() {
    let fmu = instance(true, true);
    let rest = fmu.states();
    let x = shaped(&rest, -rest[PELVIS] - 0.015);
    fmu.set_states(&x);
    let dri = fmu.get_real("DRI");
    assert_eq!(fmu.get_real("DRI_max"), dri);
    assert_eq!(
        fmu.get_real("DRI_injury_probability"),
        spinal_injury_probability(dri)
    );
}
