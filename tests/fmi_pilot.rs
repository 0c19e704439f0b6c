//! The contact cushion (separation, bottoming) and the fracture-risk outputs in both FMUs,
//! through the raw C ABI: the variables exist with their types, a Co-Simulation run with
//! separation and bottoming equals the core simulation bit for bit, a step that would switch
//! too often is discarded with the state unchanged, FMU states carry the regime, and Model
//! Exchange reports the contact's event indicators and updates the regime in event mode.

mod fmi_support;

use fmi_support::fmi3::Fmu3;
use fmi_support::*;
use spine_ejection::fmi2::interface::{GUID, VARIABLES, by_name};
use spine_ejection::fmi2::*;
use spine_ejection::fmi3::{
    fmi3Discard, fmi3DoStep, fmi3EnterContinuousTimeMode, fmi3EnterEventMode, fmi3Error,
    fmi3Float64, fmi3GetContinuousStateDerivatives, fmi3GetContinuousStates,
    fmi3GetEventIndicators, fmi3GetNumberOfEventIndicators, fmi3OK, fmi3Reset, fmi3SetBoolean,
    fmi3SetContinuousStates, fmi3Status, fmi3UpdateDiscreteStates, fmi3ValueReference,
};
use spine_ejection::parameter::{Parameter, Value};
use spine_ejection::parameters::Parameters;
use spine_ejection::subject::DISC_NAMES;

/// The catapult-then-deceleration pulse (m/s²): a 16 g catapult with 20 ms ramps over 0.12 s,
/// then a 6 g deceleration (negative) with 10 ms ramps until 0.25 s, then nothing.
fn pulse(t: f64) -> f64 {
    let g = 9.80665;
    let trapezoid = |t: f64, start: f64, end: f64, ramp: f64, peak: f64| {
        if t <= start || t >= end {
            0.0
        } else {
            peak * ((t - start) / ramp).min((end - t) / ramp).min(1.0)
        }
    };
    trapezoid(t, 0.0, 0.12, 0.02, 16.0 * g) - trapezoid(t, 0.12, 0.25, 0.01, 6.0 * g)
}

const STEP: f64 = 1e-3;
const STEPS: usize = 400;

/// The pilot's settings: the cushion with separation and bottoming, under gravity.
const SETTINGS: [(&str, Value); 5] = [
    ("cushion", Value::Boolean(true)),
    ("cushion.separation", Value::Boolean(true)),
    ("cushion.bottoming", Value::Boolean(true)),
    ("cushion.bottom_out", Value::Real(0.03)),
    ("gravity", Value::Real(9.81)),
];

fn added_outputs() -> Vec<String> {
    let mut names = vec!["cushion.force".to_string()];
    names.extend(DISC_NAMES.iter().map(|d| format!("{d}.risk")));
    names.extend([
        "risk_max".into(),
        "risk_level".into(),
        "DRI_injury_probability".into(),
    ]);
    names
}

/// The core's run: the parameters of [`SETTINGS`], the input held over each step as the FMU
/// holds it without an input derivative; each row every output, in [`outputs`]' order.
fn core_run() -> Vec<Vec<f64>> {
    let mut parameters = Parameters::from_start_values();
    for (name, value) in SETTINGS {
        assert!(parameters.set(Parameter::parse(name).unwrap(), value));
    }
    let mut sim = parameters.simulation().unwrap();
    let quantities: Vec<_> = outputs()
        .iter()
        .map(|&r| spine_ejection::Quantity::parse(name(r)).unwrap())
        .collect();
    let mut rows = Vec::new();
    for k in 0..STEPS {
        let a = pulse(k as f64 * STEP);
        sim.advance_continuing_unbounded(STEP, a, a).unwrap();
        let values = sim.outputs(a);
        rows.push(quantities.iter().map(|&q| values.get(q)).collect());
    }
    rows
}

/// The name of the variable of value reference `vr` (after FMI 3.0's `time`, `vr` is not its
/// index in [`VARIABLES`]).
fn name(vr: fmi2ValueReference) -> &'static str {
    &spine_ejection::fmi2::interface::lookup(vr)
        .unwrap()
        .variable
        .name
}

/// Every output of the FMU, read as a Real as co-simulation masters such as cofmupy 1.0.0 read
/// all of them (with fmi2GetReal / fmi3GetFloat64): `risk_level` included.
fn outputs() -> Vec<fmi2ValueReference> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == spine_ejection::fmi2::interface::Causality::Output)
        .map(|v| v.value_reference)
        .collect()
}

/// Sets each of `settings` through FMI 2.0, each expected to be accepted.
fn apply_fmi2(fmu: &Fmu, settings: &[(&str, Value)]) {
    for &(name, value) in settings {
        let status = match value {
            Value::Boolean(b) => fmu.set_boolean(name, b),
            Value::Real(x) => fmu.set_real(name, x),
            Value::Integer(i) => fmu.set_integer(name, i),
        };
        assert_eq!(status, fmi2OK, "{name}: {:?}", fmu.errors());
    }
}

#[test]
fn the_new_variables_exist_with_their_types_in_both_descriptions() {
    for name in added_outputs() {
        let v = by_name(&name).unwrap_or_else(|| panic!("{name} is declared"));
        assert_eq!(
            v.kind,
            spine_ejection::fmi2::interface::Kind::Real,
            "{name}"
        );
        assert_eq!(
            v.causality,
            spine_ejection::fmi2::interface::Causality::Output
        );
    }
    // risk_level, a level's index, is a Real: importers read every output as one. It changes
    // whenever risk_max does, in Model Exchange at accepted integrator steps, which are not
    // events, so it is not `discrete` (FMI 2.0 section 2.2.7, FMI 3.0 section 2.4.7.4: a
    // discrete variable changes only at events); `continuous` puts no restriction on it.
    let level = by_name("risk_level").unwrap();
    assert_eq!(
        level.variability,
        spine_ejection::fmi2::interface::Variability::Continuous
    );
    for (name, boolean) in [
        ("cushion.separation", true),
        ("cushion.bottoming", true),
        ("cushion.bottom_out", false),
        ("cushion.k_bottom", false),
    ] {
        let v = by_name(name).unwrap_or_else(|| panic!("{name} is declared"));
        let expected = if boolean {
            spine_ejection::fmi2::interface::Kind::Boolean
        } else {
            spine_ejection::fmi2::interface::Kind::Real
        };
        assert_eq!(v.kind, expected, "{name}");
        assert_eq!(
            v.causality,
            spine_ejection::fmi2::interface::Causality::Parameter
        );
    }
    // The written descriptions declare the level as Real / Float64.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let fmi2 = std::fs::read_to_string(root.join("modelDescription.xml")).unwrap();
    let fmi3 = std::fs::read_to_string(root.join("fmi3/modelDescription.xml")).unwrap();
    let level_vr = level.value_reference;
    let fmi2_level = format!("<ScalarVariable name=\"risk_level\" valueReference=\"{level_vr}\"");
    let at = fmi2
        .find(&fmi2_level)
        .expect("risk_level in the FMI 2.0 description");
    let declaration = &fmi2[at..at + fmi2[at..].find("</ScalarVariable>").unwrap()];
    assert!(
        declaration.contains("variability=\"continuous\""),
        "{declaration}"
    );
    assert!(declaration.contains("<Real"), "{declaration}");
    let fmi3_level = format!("<Float64 name=\"risk_level\" valueReference=\"{level_vr}\"");
    let at = fmi3
        .find(&fmi3_level)
        .expect("risk_level, a Float64, in the FMI 3.0 description");
    let declaration = &fmi3[at..at + fmi3[at..].find("/>").unwrap()];
    assert!(
        declaration.contains("variability=\"continuous\""),
        "{declaration}"
    );
    assert!(!fmi2.contains("<Integer/>") && !fmi3.contains("<Int32 "));
    assert!(fmi2.contains("numberOfEventIndicators=\"3\""));
    assert_eq!(fmi3.matches("<EventIndicator ").count(), 3);
}

/// FMI 2.0 Co-Simulation with separation and bottoming equals the core run bit for bit,
/// `risk_level` included; the run does separate and bottom out.
#[test]
fn fmi2_co_simulation_with_contact_equals_the_core() {
    let reference = core_run();
    let fmu = Fmu::new(false);
    apply_fmi2(&fmu, &SETTINGS);
    fmu.initialize();
    let outputs = outputs();
    let force = outputs
        .iter()
        .position(|&r| r == vr("cushion.force"))
        .unwrap();
    let compression = outputs
        .iter()
        .position(|&r| r == vr("cushion.compression"))
        .unwrap();
    let (mut airborne, mut bottomed) = (false, false);
    for (k, expected) in reference.iter().enumerate() {
        let a = pulse(k as f64 * STEP);
        assert_eq!(fmu.set_real("seat_acceleration", a), fmi2OK);
        assert_eq!(
            fmu.do_step(k as f64 * STEP, STEP),
            fmi2OK,
            "{:?}",
            fmu.errors()
        );
        let got = fmu.get_reals(&outputs);
        for (i, (g, e)) in got.iter().zip(expected).enumerate() {
            assert_eq!(
                g.to_bits(),
                e.to_bits(),
                "step {k}: {} is {g:?}, the core has {e:?}",
                name(outputs[i])
            );
        }
        airborne |= got[force] == 0.0;
        bottomed |= got[compression] > 0.03;
    }
    assert!(airborne, "the pelvis never left the cushion");
    assert!(bottomed, "the cushion never bottomed out");
    let level = outputs.iter().position(|&r| r == vr("risk_level")).unwrap();
    let last_level = reference.last().unwrap()[level];
    assert!(
        (0.0..DISC_NAMES.len() as f64).contains(&last_level) && last_level.fract() == 0.0,
        "risk_level {last_level} is not a level's index"
    );
}

/// Sets each of `settings` through FMI 3.0, each expected to be accepted.
fn apply_fmi3(fmu: &Fmu3, settings: &[(&str, Value)]) {
    for &(name, value) in settings {
        let vr: fmi3ValueReference = vr(name);
        let status: fmi3Status = match value {
            Value::Boolean(b) => unsafe { fmi3SetBoolean(fmu.instance, &vr, 1, &b, 1) },
            Value::Real(x) => fmu.set(vr, x),
            Value::Integer(_) => unreachable!(),
        };
        assert_eq!(status, fmi3OK, "{name}: {:?}", fmu.errors());
    }
}

/// The same through FMI 3.0, every output (`risk_level` included) read as Float64.
#[test]
fn fmi3_co_simulation_with_contact_equals_the_core() {
    let reference = core_run();
    let fmu = Fmu3::new(false);
    apply_fmi3(&fmu, &SETTINGS);
    fmu.initialize();
    let outputs = outputs();
    for (k, expected) in reference.iter().enumerate() {
        let a = pulse(k as f64 * STEP);
        assert_eq!(fmu.set(vr("seat_acceleration"), a), fmi3OK);
        let (status, _) = fmu.step(k as f64 * STEP, STEP);
        assert_eq!(status, fmi3OK, "{:?}", fmu.errors());
        let got = fmu.get(&outputs);
        for (g, e) in got.iter().zip(expected) {
            assert_eq!(g.to_bits(), e.to_bits(), "step {k}");
        }
    }
    let _: fmi3Float64 = 0.0;
    let _ = fmi3DoStep;
}

/// An FMU state taken while the pelvis is airborne restores the regime: the run from it equals
/// the run that went on, bit for bit, through a serialised copy too.
#[test]
fn fmi2_fmu_states_carry_the_contact_regime() {
    let fmu = Fmu::new(false);
    apply_fmi2(&fmu, &SETTINGS);
    fmu.initialize();
    let outputs = outputs();
    let force = outputs
        .iter()
        .position(|&r| r == vr("cushion.force"))
        .unwrap();
    let mut k = 0;
    // Step until the pelvis is airborne.
    loop {
        let a = pulse(k as f64 * STEP);
        assert_eq!(fmu.set_real("seat_acceleration", a), fmi2OK);
        assert_eq!(fmu.do_step(k as f64 * STEP, STEP), fmi2OK);
        k += 1;
        if fmu.get_reals(&outputs)[force] == 0.0 && fmu.get_real("cushion.compression") > 0.0 {
            break;
        }
        assert!(
            k < STEPS,
            "never airborne with the cushion still compressed"
        );
    }
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let run = |fmu: &Fmu, from: usize| {
        let mut rows = Vec::new();
        for j in from..from + 50 {
            let a = pulse(j as f64 * STEP);
            assert_eq!(fmu.set_real("seat_acceleration", a), fmi2OK);
            assert_eq!(fmu.do_step(j as f64 * STEP, STEP), fmi2OK);
            rows.push(fmu.get_reals(&outputs));
        }
        rows
    };
    let went_on = run(&fmu, k);
    assert_eq!(fmu.set_state(state), fmi2OK, "{:?}", fmu.errors());
    assert_eq!(run(&fmu, k), went_on);
    let other = Fmu::new(false);
    apply_fmi2(&other, &SETTINGS);
    other.initialize();
    let restored = other.deserialize(&bytes).expect("the bytes deserialise");
    assert_eq!(other.set_state(restored), fmi2OK, "{:?}", other.errors());
    assert_eq!(run(&other, k), went_on);
    fmu.free_state(state);
    other.free_state(restored);
}

/// Model Exchange, FMI 2.0: three event indicators, constant 1 with both options off; with
/// separation, δ and the force; an event at the landing changes the regime and asks for one
/// more round, which settles.
#[test]
fn fmi2_model_exchange_event_indicators_and_event_iteration() {
    for contact in [false, true] {
        let fmu = Fmu::try_new("spine", fmi2ModelExchange, GUID, None, false, |_| {})
            .0
            .unwrap();
        assert_eq!(fmu.set_boolean("cushion", true), fmi2OK);
        if contact {
            apply_fmi2(&fmu, &SETTINGS);
        }
        fmu.initialize();
        let mut info = fmi2EventInfo::default();
        assert_eq!(unsafe { fmi2NewDiscreteStates(fmu.c, &mut info) }, fmi2OK);
        assert_eq!(info.newDiscreteStatesNeeded, fmi2False);
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, fmi2OK);
        let mut z = [f64::NAN; 3];
        assert_eq!(
            unsafe { fmi2GetEventIndicators(fmu.c, z.as_mut_ptr(), 3) },
            fmi2OK
        );
        if !contact {
            assert_eq!(z, [1.0; 3]);
            continue;
        }
        // At rest under gravity: compressed, pushing, not bottomed.
        let delta = fmu.get_real("cushion.compression");
        assert_eq!(z[0], delta);
        assert!(z[0] > 0.0 && z[1] > 0.0 && z[2] < 0.0, "{z:?}");
        // Move the pelvis above the seat: δ < 0 and the force negative, still in contact until
        // the event.
        let mut x = vec![0.0; 54];
        assert_eq!(
            unsafe { fmi2GetContinuousStates(fmu.c, x.as_mut_ptr(), 54) },
            fmi2OK
        );
        let pelvis = 25;
        for xi in &mut x[..=pelvis] {
            *xi += 0.05;
        }
        assert_eq!(
            unsafe { fmi2SetContinuousStates(fmu.c, x.as_ptr(), 54) },
            fmi2OK
        );
        let mut d_contact = vec![0.0; 54];
        assert_eq!(
            unsafe { fmi2GetDerivatives(fmu.c, d_contact.as_mut_ptr(), 54) },
            fmi2OK
        );
        assert_eq!(
            unsafe { fmi2GetEventIndicators(fmu.c, z.as_mut_ptr(), 3) },
            fmi2OK
        );
        assert!(z[0] < 0.0 && z[1] < 0.0, "{z:?}");
        assert_eq!(unsafe { fmi2EnterEventMode(fmu.c) }, fmi2OK);
        assert_eq!(unsafe { fmi2NewDiscreteStates(fmu.c, &mut info) }, fmi2OK);
        assert_eq!(info.newDiscreteStatesNeeded, fmi2True, "the regime changed");
        assert_eq!(info.valuesOfContinuousStatesChanged, fmi2False);
        assert_eq!(unsafe { fmi2NewDiscreteStates(fmu.c, &mut info) }, fmi2OK);
        assert_eq!(info.newDiscreteStatesNeeded, fmi2False, "settled");
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, fmi2OK);
        // Airborne: the pelvis feels gravity and its disc only, no cushion.
        let mut d_air = vec![0.0; 54];
        assert_eq!(
            unsafe { fmi2GetDerivatives(fmu.c, d_air.as_mut_ptr(), 54) },
            fmi2OK
        );
        assert_eq!(fmu.get_real("cushion.force"), 0.0);
        let a = 26 + pelvis;
        // Lifted above the seat, the linear cushion would pull the pelvis down; airborne, it
        // only feels its disc and gravity.
        assert!(d_air[a] > d_contact[a], "{} {}", d_air[a], d_contact[a]);
        assert_eq!(d_air[..a], d_contact[..a]);
    }
}

/// FMI 3.0 Model Exchange: the count and the indicators.
#[test]
fn fmi3_model_exchange_declares_and_returns_the_event_indicators() {
    let fmu = Fmu3::new(true);
    apply_fmi3(&fmu, &SETTINGS);
    fmu.initialize();
    let mut n = 0usize;
    assert_eq!(
        unsafe { fmi3GetNumberOfEventIndicators(fmu.instance, &mut n) },
        fmi3OK
    );
    assert_eq!(n, 3);
    let mut z = [f64::NAN; 3];
    assert_eq!(
        unsafe { fmi3GetEventIndicators(fmu.instance, z.as_mut_ptr(), 3) },
        fmi3OK,
        "{:?}",
        fmu.errors()
    );
    assert!(z[0] > 0.0 && z[1] > 0.0 && z[2] < 0.0, "{z:?}");
    let vrs: Vec<u32> = [
        "cushion.indicator_contact",
        "cushion.indicator_force",
        "cushion.indicator_bottom_out",
    ]
    .iter()
    .map(|n| vr(n))
    .collect();
    assert_eq!(fmu.get(&vrs), z);
}

// ------------------------------------------------------------------------------------------
// A step the contact would switch in too often: Discard, through both C ABIs.

/// Settings that make the contact chatter, every value inside its declared range: the
/// cushion with separation and bottoming (default k, bottom_out and k_bottom) but no damping
/// anywhere (`cushion.c`, `alpha` and `beta` at 0, the low ends of their ranges) and 10 g of
/// gravity (`gravity` = 98.1, near the top of its range), so that once kicked the pelvis keeps
/// bouncing: it lands, bottoms out, comes back up and leaves the cushion over and over.
const CHATTER: [(&str, Value); 7] = [
    ("cushion", Value::Boolean(true)),
    ("cushion.separation", Value::Boolean(true)),
    ("cushion.bottoming", Value::Boolean(true)),
    ("cushion.c", Value::Real(0.0)),
    ("alpha", Value::Real(0.0)),
    ("beta", Value::Real(0.0)),
    ("gravity", Value::Real(98.1)),
];

/// The kick: 20 g for 50 ms, then 10 g for 10 ms (to [`KICK`] s), then no seat acceleration.
const KICK: f64 = 0.06;
const KICK_ACCELERATION: f64 = 20.0 * 9.80665;
/// The long step the contact switches in more than `contact::MAX_SWITCHES` times.
const LONG: f64 = 1.0;
/// The shorter steps that cover the same interval.
const SHORT: f64 = 1e-3;

fn all_reals() -> Vec<fmi2ValueReference> {
    VARIABLES
        .iter()
        .filter(|v| v.kind == spine_ejection::fmi2::interface::Kind::Real)
        .map(|v| v.value_reference)
        .collect()
}

/// How often the contact switched over a run sampled at the end of each step (lift-off or
/// landing: the cushion force becomes or stops being 0; bottoming: the compression crosses
/// `cushion.bottom_out`). Sampled, it counts at most the switches there were.
fn sampled_switches(rows: &[Vec<f64>]) -> usize {
    let all = all_reals();
    let at = |name: &str| all.iter().position(|&r| r == vr(name)).unwrap();
    let (force, compression) = (at("cushion.force"), at("cushion.compression"));
    let bottom_out = at("cushion.bottom_out");
    let regime = |row: &Vec<f64>| (row[force] > 0.0, row[compression] > row[bottom_out]);
    rows.windows(2)
        .map(|w| {
            let (a, b) = (regime(&w[0]), regime(&w[1]));
            usize::from(a.0 != b.0) + usize::from(a.1 != b.1)
        })
        .sum()
}

/// FMI 2.0: a step of 1 s in which the contact would switch more than 16 times returns
/// fmi2Discard (FMI 2.0 section 4.2.2: "the slave computed successfully only a subinterval of
/// the communication step", here none of it) with the reason logged under that status; every
/// value is the one before the step; the status functions of section 4.2.3 answer as the
/// standard has it (fmi2LastSuccessfulTime: the end of the last completed step; fmi2Terminated:
/// false; fmi2DoStepStatus, only for an asynchronous step, Discard: not retrievable); the
/// step is redone, as section 4.2.2 describes, by fmi2SetFMUstate to the state recorded before
/// it and shorter steps, which succeed and equal, bit for bit, a run that never discarded.
#[test]
fn fmi2_a_chattering_step_is_discarded_and_shorter_steps_redo_it() {
    let all = all_reals();
    let kicked = || {
        let fmu = Fmu::new(false);
        apply_fmi2(&fmu, &CHATTER);
        fmu.initialize();
        assert_eq!(fmu.set_real("seat_acceleration", KICK_ACCELERATION), fmi2OK);
        assert_eq!(fmu.do_step(0.0, 0.05), fmi2OK, "{:?}", fmu.errors());
        assert_eq!(
            fmu.set_real("seat_acceleration", KICK_ACCELERATION / 2.0),
            fmi2OK
        );
        assert_eq!(fmu.do_step(0.05, KICK - 0.05), fmi2OK, "{:?}", fmu.errors());
        assert_eq!(fmu.set_real("seat_acceleration", 0.0), fmi2OK);
        fmu
    };
    let short_steps = |fmu: &Fmu| {
        let mut rows = vec![fmu.get_reals(&all)];
        for k in 0..(LONG / SHORT).round() as usize {
            let t = KICK + k as f64 * SHORT;
            assert_eq!(fmu.do_step(t, SHORT), fmi2OK, "at {t}: {:?}", fmu.errors());
            rows.push(fmu.get_reals(&all));
        }
        rows
    };

    // The run that never discarded: the contact does switch more than 16 times in that second.
    let never = short_steps(&kicked());
    let switches = sampled_switches(&never);
    assert!(
        switches > spine_ejection::contact::MAX_SWITCHES,
        "only {switches} switches in the second after the kick: no chattering to discard"
    );

    let fmu = kicked();
    let before = fmu.get_reals(&all);
    let state = fmu.get_state();
    fmu.clear_messages();
    assert_eq!(fmu.do_step(KICK, LONG), fmi2Discard, "{:?}", fmu.messages());
    let messages = fmu.messages();
    assert_eq!(messages.len(), 1, "{messages:?}");
    let reason = &messages[0];
    assert_eq!(reason.status, fmi2Discard, "{reason:?}");
    // The function called, and only it.
    assert!(
        reason.text.starts_with("fmi2DoStep discarded: ") && !reason.text.contains("fmi3"),
        "{reason:?}"
    );
    for needle in [
        &format!(
            "switches more than {} times",
            spine_ejection::contact::MAX_SWITCHES
        ),
        "take shorter steps",
    ] {
        assert!(reason.text.contains(needle), "{needle:?} in {reason:?}");
    }
    // Nothing moved: every Real (states, outputs, DRI_max, risk_max, risk_level).
    let after = fmu.get_reals(&all);
    for ((b, a), &r) in before.iter().zip(&after).zip(&all) {
        assert_eq!(
            a.to_bits(),
            b.to_bits(),
            "{} {a:?} after the discarded step, {b:?} before",
            name(r)
        );
    }

    // Section 4.2.3's status functions after the Discard.
    let mut last = f64::NAN;
    assert_eq!(
        unsafe { fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut last) },
        fmi2OK
    );
    assert_eq!(last, KICK, "the end of the last completed step");
    let mut terminated = fmi2True;
    assert_eq!(
        unsafe { fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &mut terminated) },
        fmi2OK
    );
    assert_eq!(terminated, fmi2False, "the FMU does not ask to end the run");
    let mut step_status = fmi2OK;
    assert_eq!(
        unsafe { fmi2GetStatus(fmu.c, fmi2DoStepStatus, &mut step_status) },
        fmi2Discard,
        "no asynchronous step: nothing to retrieve"
    );
    // In stepFailed fmi2DoStep is not allowed (the table of section 4.2.4): the step is redone
    // from the recorded state.
    assert_eq!(fmu.set_state(state), fmi2OK, "{:?}", fmu.errors());
    assert_eq!(fmu.get_reals(&all), before);
    assert_eq!(fmu.set_real("seat_acceleration", 0.0), fmi2OK);
    let redone = short_steps(&fmu);
    assert_eq!(redone.len(), never.len());
    for (k, (r, n)) in redone.iter().zip(&never).enumerate() {
        for ((x, y), &v) in r.iter().zip(n).zip(&all) {
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "step {k}: {} is {x:?}, the run that never discarded has {y:?}",
                name(v)
            );
        }
    }
    assert!(redone.iter().flatten().all(|v| v.is_finite()));
    fmu.free_state(state);
    fmu.assert_messages_well_formed();
}

/// FMI 3.0: fmi3DoStep returns fmi3Discard for the same step. FMI 3.0.2 section 4.2.1 (State:
/// Step Mode, fmi3DoStep, `earlyReturn`): "the function can return with fmi3Discard, if the FMU
/// is in the same state as before the call, i.e. the output argument values are undefined, but
/// the computation may continue"; `earlyReturn = fmi3True` "must not be used to signal that
/// the requested step was not completed due to an error". So the instance stays in Step Mode,
/// every value is the one before the call, and the importer goes on from there with shorter
/// steps, without fmi3SetFMUState, to the run that never discarded, bit for bit. The output
/// arguments are undefined under Discard; this FMU writes earlyReturn = false and
/// lastSuccessfulTime = the time before the step, which the test also checks.
#[test]
fn fmi3_a_chattering_step_is_discarded_and_shorter_steps_go_on() {
    let all = all_reals();
    let kicked = || {
        let fmu = Fmu3::new(false);
        apply_fmi3(&fmu, &CHATTER);
        fmu.initialize();
        assert_eq!(fmu.set(vr("seat_acceleration"), KICK_ACCELERATION), fmi3OK);
        assert_eq!(fmu.step(0.0, 0.05).0, fmi3OK, "{:?}", fmu.errors());
        assert_eq!(
            fmu.set(vr("seat_acceleration"), KICK_ACCELERATION / 2.0),
            fmi3OK
        );
        let (status, last) = fmu.step(0.05, KICK - 0.05);
        assert_eq!((status, last), (fmi3OK, KICK), "{:?}", fmu.errors());
        assert_eq!(fmu.set(vr("seat_acceleration"), 0.0), fmi3OK);
        fmu
    };
    let short_steps = |fmu: &Fmu3| {
        let mut rows = vec![fmu.get(&all)];
        for k in 0..(LONG / SHORT).round() as usize {
            let t = KICK + k as f64 * SHORT;
            let (status, _) = fmu.step(t, SHORT);
            assert_eq!(status, fmi3OK, "at {t}: {:?}", fmu.errors());
            rows.push(fmu.get(&all));
        }
        rows
    };
    let never = short_steps(&kicked());
    assert!(sampled_switches(&never) > spine_ejection::contact::MAX_SWITCHES);

    let fmu = kicked();
    let before = fmu.get(&all);
    fmu.clear_messages();
    let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
    let status = unsafe {
        fmi3DoStep(
            fmu.instance,
            KICK,
            LONG,
            false,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
    };
    assert_eq!(status, fmi3Discard, "{:?}", fmu.messages());
    assert!(!early, "earlyReturn must not signal a step not completed");
    assert!(!event && !terminate);
    assert_eq!(last, KICK);
    let messages = fmu.messages();
    assert_eq!(messages.len(), 1, "{messages:?}");
    assert_eq!(messages[0].status, fmi3Discard);
    // The function called, and only it.
    assert!(
        messages[0].text.starts_with("fmi3DoStep discarded: ")
            && !messages[0].text.contains("fmi2"),
        "{:?}",
        messages[0]
    );
    assert!(
        messages[0].text.contains("switches more than 16 times")
            && messages[0].text.contains("take shorter steps"),
        "{:?}",
        messages[0]
    );
    let after = fmu.get(&all);
    for ((b, a), &r) in before.iter().zip(&after).zip(&all) {
        assert_eq!(
            a.to_bits(),
            b.to_bits(),
            "{} {a:?} after the discarded step, {b:?} before",
            name(r)
        );
    }
    // Still in Step Mode: the same interval in shorter steps, straight away.
    let went_on = short_steps(&fmu);
    assert_eq!(went_on.len(), never.len());
    for (k, (r, n)) in went_on.iter().zip(&never).enumerate() {
        for ((x, y), &v) in r.iter().zip(n).zip(&all) {
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "step {k}: {} is {x:?}, the run that never discarded has {y:?}",
                name(v)
            );
        }
    }
    fmu.assert_messages_well_formed();
}

/// A long Co-Simulation step must give the state that short steps over the same interval
/// give: each regime is solved exactly and every switch located inside the step.
/// Settings inside their ranges: the default cushion and spine damping, separation and
/// bottoming, `gravity` 98.1; a 20 g kick for 50 ms, then one step of 0.1 s at no seat
/// acceleration against 100 steps of 1 ms (which agree with steps of 0.1 ms to 7 digits).
///
/// Failed when a whole step was screened on one cubic Hermite interpolant: the step of 0.1 s
/// returned fmi2OK with the cushion compression 3.0568e-2 m where the short steps give
/// 2.1220e-2 m (T12-L1 force 4295 N against 3248 N); steps of 50 ms and less agreed.
#[test]
fn a_long_contact_step_equals_short_steps() {
    let settings: [(&str, Value); 4] = [
        ("cushion", Value::Boolean(true)),
        ("cushion.separation", Value::Boolean(true)),
        ("cushion.bottoming", Value::Boolean(true)),
        ("gravity", Value::Real(98.1)),
    ];
    let kicked = || {
        let fmu = Fmu::new(false);
        apply_fmi2(&fmu, &settings);
        fmu.initialize();
        assert_eq!(fmu.set_real("seat_acceleration", KICK_ACCELERATION), fmi2OK);
        assert_eq!(fmu.do_step(0.0, 0.05), fmi2OK);
        assert_eq!(fmu.set_real("seat_acceleration", 0.0), fmi2OK);
        fmu
    };
    let names = [
        "cushion.compression",
        "T12_L1.force",
        "Pelvis.x",
        "Pelvis.v",
        "Head.x",
    ];
    let vrs: Vec<_> = names.iter().map(|n| vr(n)).collect();
    let short = kicked();
    for k in 0..100 {
        assert_eq!(short.do_step(0.05 + k as f64 * 1e-3, 1e-3), fmi2OK);
    }
    let expected = short.get_reals(&vrs);
    let long = kicked();
    // Its switches are located, not refused.
    assert_eq!(long.do_step(0.05, 0.1), fmi2OK, "{:?}", long.errors());
    let got = long.get_reals(&vrs);
    for ((name, g), e) in names.iter().zip(&got).zip(&expected) {
        assert!(
            (g - e).abs() <= 1e-6 * e.abs().max(1e-3),
            "{name}: one step of 0.1 s gives {g:?}, 100 steps of 1 ms {e:?}"
        );
    }
}

// ------------------------------------------------------------------------------------------
// The new parameters at the ends of their declared ranges and just past them.

/// The new Real parameters with their declared ranges, for the range-ends tests of both FMI
/// versions.
fn new_parameter_ranges() -> [(&'static str, spine_ejection::limits::Range); 5] {
    use spine_ejection::limits::{
        CUSHION_BOTTOM_OUT, CUSHION_DAMPING, CUSHION_K_BOTTOM, CUSHION_STIFFNESS, OCCUPANT_MASS,
    };
    [
        ("occupant.mass", OCCUPANT_MASS),
        ("cushion.k", CUSHION_STIFFNESS),
        ("cushion.c", CUSHION_DAMPING),
        ("cushion.bottom_out", CUSHION_BOTTOM_OUT),
        ("cushion.k_bottom", CUSHION_K_BOTTOM),
    ]
}

/// Just below and just above a range: the values the range-ends tests expect refused.
fn past_the_ends(range: spine_ejection::limits::Range) -> [f64; 2] {
    let below = if range.min == 0.0 {
        -f64::MIN_POSITIVE
    } else {
        range.min * (1.0 - 1e-12)
    };
    [below, range.max * (1.0 + 1e-12)]
}

/// Every new parameter (`occupant.mass`, `cushion.k`, `cushion.c`, `cushion.bottom_out`,
/// `cushion.k_bottom`) at each end of its declared range, with separation and bottoming on:
/// Co-Simulation steps the catapult-then-deceleration pulse with every Real finite under OK,
/// and Model Exchange initializes, settles event mode in a bounded number of rounds and gives
/// finite derivatives and event indicators. Just past either end the value is refused by
/// fmi2SetReal with its name, and after fmi2Reset the same instance runs again.
#[test]
fn new_parameters_at_and_past_the_ends_of_their_ranges() {
    let all = all_reals();
    let parameters = new_parameter_ranges();
    let run_cs = |fmu: &Fmu, label: &str| {
        apply_fmi2(fmu, &SETTINGS);
        fmu.initialize();
        for k in 0..300 {
            let t = k as f64 * STEP;
            assert_eq!(fmu.set_real("seat_acceleration", pulse(t)), fmi2OK);
            assert_eq!(
                fmu.do_step(t, STEP),
                fmi2OK,
                "{label}, step {k}: {:?}",
                fmu.errors()
            );
            let values = fmu.get_reals(&all);
            if let Some(i) = values.iter().position(|v| !v.is_finite()) {
                panic!("{label}, step {k}: {} is {:?}", name(all[i]), values[i]);
            }
        }
    };
    for (name, range) in parameters {
        for value in [range.min, range.max] {
            let label = format!("{name} = {value:?}");
            let cs = Fmu::new(false);
            assert_eq!(
                cs.set_real(name, value),
                fmi2OK,
                "{label}: {:?}",
                cs.errors()
            );
            run_cs(&cs, &label);

            let me = Fmu::try_new("spine", fmi2ModelExchange, GUID, None, false, |_| {})
                .0
                .unwrap();
            assert_eq!(me.set_real(name, value), fmi2OK);
            apply_fmi2(&me, &SETTINGS);
            me.initialize();
            let mut info = fmi2EventInfo::default();
            let mut rounds = 0;
            loop {
                assert_eq!(
                    unsafe { fmi2NewDiscreteStates(me.c, &mut info) },
                    fmi2OK,
                    "{label}"
                );
                rounds += 1;
                if info.newDiscreteStatesNeeded == fmi2False {
                    break;
                }
                assert!(rounds < 10, "{label}: event iteration does not settle");
            }
            assert_eq!(unsafe { fmi2EnterContinuousTimeMode(me.c) }, fmi2OK);
            let mut dx = [f64::NAN; 54];
            let mut z = [f64::NAN; 3];
            assert_eq!(
                unsafe { fmi2GetDerivatives(me.c, dx.as_mut_ptr(), 54) },
                fmi2OK
            );
            assert_eq!(
                unsafe { fmi2GetEventIndicators(me.c, z.as_mut_ptr(), 3) },
                fmi2OK
            );
            assert!(
                dx.iter().chain(&z).all(|v| v.is_finite()),
                "{label}: {dx:?} {z:?}"
            );
        }
        for value in past_the_ends(range) {
            let label = format!("{name} = {value:?}");
            let fmu = Fmu::new(false);
            let status = fmu.set_real(name, value);
            assert_eq!(status, fmi2Error, "{label} is accepted");
            assert!(
                fmu.errors()
                    .iter()
                    .any(|e| e.contains(name) && e.contains("outside its range")),
                "{label}: {:?}",
                fmu.errors()
            );
            assert_eq!(fmu.reset(), fmi2OK, "{label}: {:?}", fmu.errors());
            fmu.clear_messages();
            run_cs(&fmu, &format!("after {label} and fmi2Reset"));
        }
    }
}

/// The same through the FMI 3.0 C ABI: each new parameter at each end of its range in
/// Co-Simulation (every Float64 finite under OK over the pulse) and Model Exchange (event
/// mode settles in a bounded number of rounds of fmi3UpdateDiscreteStates, then finite
/// derivatives and event indicators); just past either end fmi3SetFloat64 refuses it with
/// its name, and after fmi3Reset the same instance runs again.
#[test]
fn fmi3_new_parameters_at_and_past_the_ends_of_their_ranges() {
    let all = all_reals();
    let run_cs = |fmu: &Fmu3, label: &str| {
        apply_fmi3(fmu, &SETTINGS);
        fmu.initialize();
        for k in 0..300 {
            let t = k as f64 * STEP;
            assert_eq!(fmu.set(vr("seat_acceleration"), pulse(t)), fmi3OK);
            let (status, _) = fmu.step(t, STEP);
            assert_eq!(status, fmi3OK, "{label}, step {k}: {:?}", fmu.errors());
            let values = fmu.get(&all);
            if let Some(i) = values.iter().position(|v| !v.is_finite()) {
                panic!("{label}, step {k}: {} is {:?}", name(all[i]), values[i]);
            }
        }
    };
    for (name, range) in new_parameter_ranges() {
        for value in [range.min, range.max] {
            let label = format!("{name} = {value:?}");
            let cs = Fmu3::new(false);
            assert_eq!(
                cs.set(vr(name), value),
                fmi3OK,
                "{label}: {:?}",
                cs.errors()
            );
            run_cs(&cs, &label);

            let me = Me::V3(Fmu3::new(true));
            assert!(me.set_real(name, value), "{label}: {:?}", me.errors());
            me.settings_and_initialize();
            let rounds = me.settle(&label);
            assert!(rounds <= MAX_ROUNDS, "{label}");
            me.enter_continuous_time_mode();
            let (dx, z) = (me.derivatives(), me.indicators());
            assert!(
                dx.iter().chain(&z).all(|v| v.is_finite()),
                "{label}: {dx:?} {z:?}"
            );
        }
        for value in past_the_ends(range) {
            let label = format!("{name} = {value:?}");
            let fmu = Fmu3::new(false);
            assert_eq!(fmu.set(vr(name), value), fmi3Error, "{label} is accepted");
            assert!(
                fmu.errors()
                    .iter()
                    .any(|e| e.contains(name) && e.contains("outside its range")),
                "{label}: {:?}",
                fmu.errors()
            );
            assert_eq!(
                unsafe { fmi3Reset(fmu.instance) },
                fmi3OK,
                "{label}: {:?}",
                fmu.errors()
            );
            fmu.clear_messages();
            run_cs(&fmu, &format!("after {label} and fmi3Reset"));
        }
    }
}

// ------------------------------------------------------------------------------------------
// Model Exchange event mode at hostile moments, through both C ABIs.
//
// Followed: FMI 2.0.2 section 3.2.2 (fmi2NewDiscreteStates: while newDiscreteStatesNeeded is
// true the importer stays in Event Mode and calls it again; when every FMU returns false it
// calls fmi2EnterContinuousTimeMode; valuesOfContinuousStatesChanged must be false when no
// state changed, "If fmi2True would be returned in this case, an infinite event loop may
// occur") and FMI 3.0 section 3.2 (the Model Exchange state machine: Event Mode is entered by
// fmi3EnterEventMode from Continuous-Time Mode, fmi3UpdateDiscreteStates is called while
// discreteStatesNeedUpdate is true, then fmi3EnterContinuousTimeMode). The standard does not
// bound the number of rounds; an importer loops until the FMU says no more, so a state on
// which the FMU never settles hangs it: every loop below is bounded by [`MAX_ROUNDS`].

/// The most rounds of event iteration one event may take: the one discrete state (the
/// cushion's regime) is a function of the continuous state, so one round sets it and the
/// next finds it settled.
const MAX_ROUNDS: usize = 2;
/// The test's own bound on every loop of event iteration (beyond it the FMU would hang an
/// importer).
const LOOP_BOUND: usize = 20;
/// The state vector's length, the pelvis's index among the positions and the first velocity's
/// slot.
const NX: usize = 54;
const PELVIS: usize = 25;
const V0: usize = 26;

/// A Model Exchange instance of either FMI version, through its C ABI.
enum Me {
    V2(Fmu),
    V3(Fmu3),
}

impl Me {
    fn new(v3: bool) -> Me {
        if v3 {
            Me::V3(Fmu3::new(true))
        } else {
            Me::V2(
                Fmu::try_new("spine", fmi2ModelExchange, GUID, None, false, |_| {})
                    .0
                    .unwrap(),
            )
        }
    }

    fn version(&self) -> &'static str {
        match self {
            Me::V2(_) => "FMI 2.0",
            Me::V3(_) => "FMI 3.0",
        }
    }

    fn errors(&self) -> Vec<String> {
        match self {
            Me::V2(f) => f.errors(),
            Me::V3(f) => f.errors(),
        }
    }

    fn set_real(&self, name: &str, value: f64) -> bool {
        match self {
            Me::V2(f) => f.set_real(name, value) == fmi2OK,
            Me::V3(f) => f.set(vr(name), value) == fmi3OK,
        }
    }

    fn get_real(&self, name: &str) -> f64 {
        match self {
            Me::V2(f) => f.get_real(name),
            Me::V3(f) => f.get(&[vr(name)])[0],
        }
    }

    /// [`SETTINGS`] (separation and bottoming on), then initialization: the instance is in
    /// Event Mode.
    fn settings_and_initialize(&self) {
        match self {
            Me::V2(f) => {
                apply_fmi2(f, &SETTINGS);
                f.initialize();
            }
            Me::V3(f) => {
                apply_fmi3(f, &SETTINGS);
                f.initialize();
            }
        }
    }

    /// One round of event iteration: (OK, needs another round, continuous states changed).
    fn update(&self) -> (bool, bool, bool) {
        match self {
            Me::V2(f) => {
                let mut info = fmi2EventInfo::default();
                let s = unsafe { fmi2NewDiscreteStates(f.c, &mut info) };
                (
                    s == fmi2OK,
                    info.newDiscreteStatesNeeded != fmi2False,
                    info.valuesOfContinuousStatesChanged != fmi2False,
                )
            }
            Me::V3(f) => {
                let (mut needed, mut terminate, mut nominals, mut values, mut defined) =
                    (true, true, true, true, true);
                let mut next = f64::NAN;
                let s = unsafe {
                    fmi3UpdateDiscreteStates(
                        f.instance,
                        &mut needed,
                        &mut terminate,
                        &mut nominals,
                        &mut values,
                        &mut defined,
                        &mut next,
                    )
                };
                assert!(!(terminate || nominals || defined), "{}", self.version());
                (s == fmi3OK, needed, values)
            }
        }
    }

    /// Event iteration until the FMU asks for no further round, bounded by [`LOOP_BOUND`]:
    /// the number of rounds it took.
    fn settle(&self, label: &str) -> usize {
        for round in 1..=LOOP_BOUND {
            let (ok, needed, values_changed) = self.update();
            let v = self.version();
            assert!(ok, "{v}, {label}, round {round}: {:?}", self.errors());
            assert!(
                !values_changed,
                "{v}, {label}: no state changes at an event"
            );
            if !needed {
                return round;
            }
        }
        panic!(
            "{}, {label}: event iteration does not settle in {LOOP_BOUND} rounds",
            self.version()
        );
    }

    fn enter_event_mode(&self) {
        let ok = match self {
            Me::V2(f) => (unsafe { fmi2EnterEventMode(f.c) }) == fmi2OK,
            Me::V3(f) => (unsafe { fmi3EnterEventMode(f.instance) }) == fmi3OK,
        };
        assert!(ok, "{}: {:?}", self.version(), self.errors());
    }

    fn enter_continuous_time_mode(&self) {
        let ok = match self {
            Me::V2(f) => (unsafe { fmi2EnterContinuousTimeMode(f.c) }) == fmi2OK,
            Me::V3(f) => (unsafe { fmi3EnterContinuousTimeMode(f.instance) }) == fmi3OK,
        };
        assert!(ok, "{}: {:?}", self.version(), self.errors());
    }

    fn states(&self) -> Vec<f64> {
        let mut x = vec![f64::NAN; NX];
        let ok = match self {
            Me::V2(f) => (unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX) }) == fmi2OK,
            Me::V3(f) => {
                (unsafe { fmi3GetContinuousStates(f.instance, x.as_mut_ptr(), NX) }) == fmi3OK
            }
        };
        assert!(ok, "{}: {:?}", self.version(), self.errors());
        x
    }

    fn set_states(&self, x: &[f64]) {
        let ok = match self {
            Me::V2(f) => (unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX) }) == fmi2OK,
            Me::V3(f) => (unsafe { fmi3SetContinuousStates(f.instance, x.as_ptr(), NX) }) == fmi3OK,
        };
        assert!(ok, "{}: {:?}", self.version(), self.errors());
    }

    /// The derivatives, asserted OK and finite.
    fn derivatives(&self) -> Vec<f64> {
        let mut dx = vec![f64::NAN; NX];
        let ok = match self {
            Me::V2(f) => (unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX) }) == fmi2OK,
            Me::V3(f) => {
                (unsafe { fmi3GetContinuousStateDerivatives(f.instance, dx.as_mut_ptr(), NX) })
                    == fmi3OK
            }
        };
        assert!(ok, "{}: {:?}", self.version(), self.errors());
        assert!(
            dx.iter().all(|d| d.is_finite()),
            "{}: {dx:?}",
            self.version()
        );
        dx
    }

    /// The event indicators, asserted OK and finite.
    fn indicators(&self) -> Vec<f64> {
        let mut z = vec![f64::NAN; 3];
        let ok = match self {
            Me::V2(f) => (unsafe { fmi2GetEventIndicators(f.c, z.as_mut_ptr(), 3) }) == fmi2OK,
            Me::V3(f) => {
                (unsafe { fmi3GetEventIndicators(f.instance, z.as_mut_ptr(), 3) }) == fmi3OK
            }
        };
        assert!(ok, "{}: {:?}", self.version(), self.errors());
        assert!(z.iter().all(|d| d.is_finite()), "{}: {z:?}", self.version());
        z
    }

    fn reset(&self) {
        let ok = match self {
            Me::V2(f) => f.reset() == fmi2OK,
            Me::V3(f) => (unsafe { fmi3Reset(f.instance) }) == fmi3OK,
        };
        assert!(ok, "{}: {:?}", self.version(), self.errors());
    }
}

/// The instance's run from initialization: settled, in Continuous-Time Mode, its derivatives.
fn start(me: &Me) -> Vec<f64> {
    me.settings_and_initialize();
    let rounds = me.settle("initialization");
    assert!(rounds <= MAX_ROUNDS, "{}", me.version());
    me.enter_continuous_time_mode();
    me.derivatives()
}

/// The state at rest `x0` moved rigidly so that the cushion compression δ = −x(pelvis) is
/// `delta`, every mass moving at −`rate` (so δ̇ = `rate`): the discs keep their lengths.
fn on_surface(x0: &[f64], delta: f64, rate: f64) -> Vec<f64> {
    let mut x = x0.to_vec();
    let shift = -delta - x0[PELVIS];
    for xi in &mut x[..=PELVIS] {
        *xi += shift;
    }
    for vi in &mut x[V0..=V0 + PELVIS] {
        *vi = -rate;
    }
    x
}

/// Model Exchange, both FMI versions, separation and bottoming on: continuous states set
/// exactly on each switching surface (compression 0, exactly `cushion.bottom_out`, cushion
/// force 0 below and beyond `bottom_out`) moving in, out or not at all, and far outside the
/// physical (1 m compression or 1 m above the seat, 100 m/s either way) but finite. For each:
/// the event indicators are finite; fmi2EnterEventMode / fmi3EnterEventMode and event
/// iteration end within [`MAX_ROUNDS`] rounds with no continuous state changed; one more
/// round after it said no more changes nothing; entering event mode again at the same time,
/// five times over, needs no round beyond the first and leaves the derivatives bit for bit;
/// derivatives and indicators are finite under OK; off the surfaces `cushion.force` is the
/// contact law's max(0, k·δ + c·δ̇ + k_bottom·max(0, δ − bottom_out)) for δ > 0, else 0,
/// evaluated here. After fmi2Reset / fmi3Reset in the middle of event iteration the instance
/// runs as a fresh one, bit for bit.
#[test]
fn model_exchange_event_mode_at_hostile_moments() {
    for v3 in [false, true] {
        let fresh = Me::new(v3);
        let fresh_rates = start(&fresh);
        let me = Me::new(v3);
        let v = me.version();
        assert_eq!(start(&me), fresh_rates, "{v}");
        let x0 = me.states();
        let (k, c) = (me.get_real("cushion.k"), me.get_real("cushion.c"));
        let (bottom_out, k_bottom) = (
            me.get_real("cushion.bottom_out"),
            me.get_real("cushion.k_bottom"),
        );
        assert!(c > 0.0, "{v}: the surface of zero force needs damping");
        let zero_force_rate =
            |delta: f64| -(k * delta + k_bottom * (delta - bottom_out).max(0.0)) / c;
        // (label, δ, δ̇, off every switching surface)
        let cases = [
            ("δ = 0 at rest", 0.0, 0.0, false),
            ("δ = 0 landing", 0.0, 1.0, false),
            ("δ = 0 leaving", 0.0, -1.0, false),
            ("δ = bottom_out at rest", bottom_out, 0.0, false),
            ("δ = bottom_out going in", bottom_out, 1.0, false),
            ("δ = bottom_out coming out", bottom_out, -1.0, false),
            (
                "force 0 below bottom_out",
                0.01,
                zero_force_rate(0.01),
                false,
            ),
            (
                "force 0 beyond bottom_out",
                0.05,
                zero_force_rate(0.05),
                false,
            ),
            ("δ = 1 m, 100 m/s in", 1.0, 100.0, true),
            ("δ = 1 m, 100 m/s out", 1.0, -100.0, true),
            ("1 m above the seat, 100 m/s down", -1.0, 100.0, true),
            ("1 m above the seat, 100 m/s up", -1.0, -100.0, true),
        ];
        for (label, delta, rate, off_surfaces) in cases {
            let x = on_surface(&x0, delta, rate);
            me.set_states(&x);
            let z = me.indicators();
            // The indicators are δ, the force before the clamp and δ − bottom_out.
            assert_eq!(z[0], delta, "{v}, {label}: {z:?}");
            assert_eq!(z[2], delta - bottom_out, "{v}, {label}: {z:?}");
            me.enter_event_mode();
            let rounds = me.settle(label);
            assert!(rounds <= MAX_ROUNDS, "{v}, {label}: {rounds} rounds");
            // Called again after it said no more events: nothing further.
            let (ok, needed, changed) = me.update();
            assert!(ok && !needed && !changed, "{v}, {label}: {:?}", me.errors());
            me.enter_continuous_time_mode();
            assert_eq!(me.states(), x, "{v}, {label}: an event changed the state");
            let rates = me.derivatives();
            let z = me.indicators();
            let force = me.get_real("cushion.force");
            assert!(force.is_finite() && force >= 0.0, "{v}, {label}: {force:?}");
            if off_surfaces {
                let expected = if delta > 0.0 {
                    (k * delta + c * rate + k_bottom * (delta - bottom_out).max(0.0)).max(0.0)
                } else {
                    0.0
                };
                let tolerance = 1e-12 * (k * delta.abs() + c * rate.abs() + k_bottom);
                assert!(
                    (force - expected).abs() <= tolerance,
                    "{v}, {label}: cushion.force {force:?}, the law gives {expected:?}"
                );
            }
            // Entering event mode again and again at the same instant.
            for again in 0..5 {
                me.enter_event_mode();
                let rounds = me.settle(label);
                assert_eq!(rounds, 1, "{v}, {label}, again {again}: settled already");
                me.enter_continuous_time_mode();
                assert_eq!(me.derivatives(), rates, "{v}, {label}, again {again}");
                assert_eq!(me.indicators(), z, "{v}, {label}, again {again}");
            }
        }
        // The last case left the pelvis airborne: back in the cushion, the first round of
        // event iteration changes the regime and asks for another, and the instance is reset
        // in the middle of the iteration.
        me.set_states(&on_surface(&x0, 0.01, 0.0));
        me.enter_event_mode();
        let (ok, needed, _) = me.update();
        assert!(ok && needed, "{v}: the landing changes the regime");
        me.reset();
        assert_eq!(start(&me), fresh_rates, "{v}: after reset");
        assert_eq!(me.states(), x0, "{v}: after reset");
    }
}

// ------------------------------------------------------------------------------------------
// Issue 22: a rigid bottoming pan under a held input, every communication step length.

/// The outside reproducer's settings: separation and a rigid bottoming pan 1 mm down.
const RIGID_PAN: [(&str, Value); 6] = [
    ("cushion", Value::Boolean(true)),
    ("cushion.separation", Value::Boolean(true)),
    ("cushion.bottoming", Value::Boolean(true)),
    ("cushion.bottom_out", Value::Real(0.001)),
    ("cushion.k_bottom", Value::Real(1e9)),
    ("gravity", Value::Real(9.80665)),
];

/// ±10 g in square halves of `half` s, held over each step.
fn held_square(t: f64, half: f64) -> f64 {
    let phase = ((t + 1e-9 * half) / half).floor() as i64;
    if phase % 2 == 0 { 98.0665 } else { -98.0665 }
}

/// Every Real output every 10 ms of a 60 ms run at steps of `h`, through `step` (which sets
/// the input, does the step and returns the outputs).
fn sampled_outputs(h: f64, mut step: impl FnMut(f64, f64) -> Vec<f64>) -> Vec<Vec<f64>> {
    let (steps, every) = ((0.06 / h).round() as usize, (0.01 / h).round() as usize);
    (0..steps)
        .filter_map(|k| {
            let outputs = step(k as f64 * h, h);
            ((k + 1) % every == 0).then_some(outputs)
        })
        .collect()
}

/// The largest difference of each output between `coarse` and `fine`, relative to the
/// output's peak in `fine` (outputs that stay within 10⁻⁹ of zero skipped), with its name.
fn worst_output_miss(coarse: &[Vec<f64>], fine: &[Vec<f64>]) -> (f64, String) {
    let outputs = outputs();
    let mut worst = (0.0, String::new());
    for (i, &vr) in outputs.iter().enumerate() {
        let peak = fine.iter().fold(0.0f64, |m, row| m.max(row[i].abs()));
        if peak <= 1e-9 {
            continue;
        }
        let miss = coarse
            .iter()
            .zip(fine)
            .fold(0.0f64, |m, (c, f)| m.max((c[i] - f[i]).abs()))
            / peak;
        if miss > worst.0 {
            worst = (miss, VARIABLES[vr as usize].name.to_string());
        }
    }
    worst
}

#[test]
fn fmi2_steps_of_1_and_10_ms_on_a_rigid_pan_follow_steps_of_10_us() {
    let outputs = outputs();
    let run = |h: f64, half: f64| {
        let fmu = Fmu::new(false);
        apply_fmi2(&fmu, &RIGID_PAN);
        fmu.initialize();
        sampled_outputs(h, |t, h| {
            assert_eq!(
                fmu.set_real("seat_acceleration", held_square(t, half)),
                fmi2OK
            );
            assert_eq!(fmu.do_step(t, h), fmi2OK, "t = {t}: {:?}", fmu.errors());
            fmu.get_reals(&outputs)
        })
    };
    for (h, half) in [(1e-3, 5e-3), (1e-2, 1e-2)] {
        let (miss, name) = worst_output_miss(&run(h, half), &run(1e-5, half));
        assert!(miss < 1e-6, "h = {h}: {name} off by {miss:e} of its peak");
    }
}

#[test]
fn fmi3_steps_of_1_and_10_ms_on_a_rigid_pan_follow_steps_of_10_us() {
    let outputs = outputs();
    let run = |h: f64, half: f64| {
        let fmu = Fmu3::new(false);
        apply_fmi3(&fmu, &RIGID_PAN);
        fmu.initialize();
        sampled_outputs(h, |t, h| {
            assert_eq!(
                fmu.set(vr("seat_acceleration"), held_square(t, half)),
                fmi3OK
            );
            let (status, _) = fmu.step(t, h);
            assert_eq!(status, fmi3OK, "t = {t}: {:?}", fmu.errors());
            fmu.get(&outputs)
        })
    };
    for (h, half) in [(1e-3, 5e-3), (1e-2, 1e-2)] {
        let (miss, name) = worst_output_miss(&run(h, half), &run(1e-5, half));
        assert!(miss < 1e-6, "h = {h}: {name} off by {miss:e} of its peak");
    }
}

/// The outside reproducer's cushion, resting bottomed out: 1 mm down under gravity.
const RESTING_BOTTOMED: [(&str, Value); 5] = [
    ("cushion", Value::Boolean(true)),
    ("cushion.separation", Value::Boolean(true)),
    ("cushion.bottoming", Value::Boolean(true)),
    ("cushion.bottom_out", Value::Real(0.001)),
    ("gravity", Value::Real(9.80665)),
];

/// A step of 10⁶ s from a state resting bottomed out ran without end (some 10⁹ screened
/// pieces). Both FMUs discard it at once naming the function, the regime and the longest step
/// taken; the instance goes on with a step of 1 ms (in FMI 2.0 from a restored state).
#[test]
fn fmi2_a_step_too_long_for_the_contact_is_discarded_at_once() {
    let fmu = Fmu::new(true);
    apply_fmi2(&fmu, &RESTING_BOTTOMED);
    fmu.initialize();
    let state = fmu.get_state();
    fmu.clear_messages();
    assert_eq!(fmu.do_step(0.0, 1e6), fmi2Discard, "{:?}", fmu.messages());
    let messages = fmu.messages();
    let reason = messages.iter().find(|m| m.status == fmi2Discard).unwrap();
    for needle in [
        "fmi2DoStep",
        "Bottomed",
        "too long for the contact cushion",
        "at most",
    ] {
        assert!(reason.text.contains(needle), "{needle}: {reason:?}");
    }
    // FMI 2.0 section 4.2.3: after a discarded step the master restores a state to go on.
    assert_eq!(fmu.set_state(state), fmi2OK, "{:?}", fmu.errors());
    assert_eq!(fmu.do_step(0.0, 1e-3), fmi2OK, "{:?}", fmu.errors());
    fmu.free_state(state);
}

#[test]
fn fmi3_a_step_too_long_for_the_contact_is_discarded_at_once() {
    let fmu = Fmu3::new(false);
    apply_fmi3(&fmu, &RESTING_BOTTOMED);
    fmu.initialize();
    let (status, _) = fmu.step(0.0, 1e6);
    assert_eq!(status, fmi3Discard, "{:?}", fmu.messages());
    let messages = fmu.messages();
    let reason = messages.iter().find(|m| m.status == fmi3Discard).unwrap();
    for needle in [
        "fmi3DoStep",
        "Bottomed",
        "too long for the contact cushion",
        "at most",
    ] {
        assert!(reason.text.contains(needle), "{needle}: {reason:?}");
    }
    assert_eq!(fmu.step(0.0, 1e-3).0, fmi3OK, "{:?}", fmu.errors());
}
