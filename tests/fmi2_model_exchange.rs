//! Model Exchange, directional derivatives and output derivatives through the raw C ABI: the ME
//! state machine, derivatives against the core's equations, Jacobian–vector products against
//! finite differences of the FMU's own functions (and their sparsity against the XML), output
//! derivatives against finite differences of co-simulation steps, ME save/restore.

mod fmi_support;
mod fuzz_rng;

use std::collections::{BTreeSet, HashMap};

use fmi_support::*;
use fuzz_rng::Rng;
use spine_ejection::dri::dri_derivative;
use spine_ejection::fmi2::interface::{GUID, STATE_VECTOR, VARIABLES};
use spine_ejection::fmi2::*;
use spine_ejection::model::{Cushion, ModelOptions};
use spine_ejection::{Quantity, Simulation, Solver, SpineModel, Subject};

const NX: usize = 54;

fn me(cushion: bool, gravity: f64) -> Fmu {
    let fmu = Fmu::try_new("spine", fmi2ModelExchange, GUID, None, false, |_| {})
        .0
        .expect("ME instantiation succeeds");
    assert_eq!(fmu.set_boolean("cushion", cushion), fmi2OK);
    assert_eq!(fmu.set_real("gravity", gravity), fmi2OK);
    fmu
}

/// Instantiated → initialized → event mode → continuous-time mode.
fn to_continuous(fmu: &Fmu) {
    fmu.initialize();
    let mut info = fmi2EventInfo::default();
    assert_eq!(unsafe { fmi2NewDiscreteStates(fmu.c, &mut info) }, fmi2OK);
    assert_eq!(info.newDiscreteStatesNeeded, fmi2False);
    assert_eq!(info.nextEventTimeDefined, fmi2False);
    assert_eq!(info.terminateSimulation, fmi2False);
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, fmi2OK);
}

fn model(cushion: bool, gravity: f64) -> SpineModel {
    let options = ModelOptions {
        cushion: cushion.then_some(Cushion::VAN_TOEN_MEAN),
        gravity,
        ..Default::default()
    };
    SpineModel::new(Subject::paper(), options).unwrap()
}

/// A state vector mid-pulse from the core (60 ms into a 20 g / 0.1 s ramp), and the input then.
fn mid_pulse(cushion: bool, gravity: f64) -> (Vec<f64>, f64) {
    let mut sim = Simulation::new(model(cushion, gravity), Solver::Exact).unwrap();
    for k in 0..60 {
        let a = |k: usize| 1960.0 * k as f64 * 1e-3 / 0.1;
        sim.advance(1e-3, a(k), a(k + 1)).unwrap();
    }
    let s = sim.state();
    let mut x = vec![0.0; NX];
    let n = s.x.len();
    x[..n].copy_from_slice(&s.x);
    x[26..26 + n].copy_from_slice(&s.v);
    x[52] = s.dri[0];
    x[53] = s.dri[1];
    (x, 1176.0)
}

#[test]
fn model_exchange_calling_sequence_and_derivatives_at_rest() {
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    assert!(fmu.states().iter().all(|x| *x == 0.0));
    let mut nominals = vec![0.0; NX];
    assert_eq!(
        unsafe { fmi2GetNominalsOfContinuousStates(fmu.c, nominals.as_mut_ptr(), NX) },
        fmi2OK
    );
    assert!(nominals.iter().all(|n| *n > 0.0));
    // The three contact indicators, constant 1 on the rigid seat.
    let mut z = [f64::NAN; 3];
    assert_eq!(
        unsafe { fmi2GetEventIndicators(fmu.c, z.as_mut_ptr(), 3) },
        fmi2OK
    );
    assert_eq!(z, [1.0; 3]);
    assert_eq!(fmu.set_real("seat_acceleration", 100.0), fmi2OK);
    assert_eq!(unsafe { fmi2SetTime(fmu.c, 0.01) }, fmi2OK);
    let d = fmu.derivatives();
    for i in 0..25 {
        assert_eq!(d[i], 0.0);
        assert!(
            (d[26 + i] + 100.0).abs() < 1e-9,
            "der(v_{i}) = {}",
            d[26 + i]
        );
    }
    // The rigid seat: the Pelvis states are identically 0.
    assert_eq!((d[25], d[51]), (0.0, 0.0));
    assert_eq!(d[53], 100.0);
    let (mut event, mut terminate) = (fmi2True, fmi2True);
    assert_eq!(
        unsafe { fmi2CompletedIntegratorStep(fmu.c, fmi2True, &mut event, &mut terminate) },
        fmi2OK
    );
    assert_eq!((event, terminate), (fmi2False, fmi2False));
    assert_eq!(unsafe { fmi2EnterEventMode(fmu.c) }, fmi2OK);
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu.c) }, fmi2OK);
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, fmi2OK);
    assert!(fmu.errors().is_empty(), "{:?}", fmu.errors());
    fmu.assert_messages_well_formed();
}

#[test]
fn model_exchange_refuses_wrong_arguments_with_logs() {
    // Which call is allowed in which state: tests/fmi_state_machine.rs.
    let x = vec![0.0; NX];
    let mut buffer = vec![0.0; NX];
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    fmu.assert_error(
        fmu.set_real("alpha", 1.0),
        "cannot be set after initialization",
    );
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    fmu.assert_error(fmu.set_real("Head.x", 1.0), "fmi2SetContinuousStates");
    // Wrong sizes and values.
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    fmu.assert_error(
        unsafe { fmi2SetContinuousStates(fmu.c, x.as_ptr(), NX - 1) },
        "54 continuous states",
    );
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    fmu.assert_error(
        unsafe { fmi2GetDerivatives(fmu.c, buffer.as_mut_ptr(), 3) },
        "54 continuous states",
    );
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    let mut bad = x.clone();
    bad[7] = f64::NAN;
    fmu.assert_error(
        unsafe { fmi2SetContinuousStates(fmu.c, bad.as_ptr(), NX) },
        "C7.x",
    );
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    fmu.assert_error(
        unsafe { fmi2GetEventIndicators(fmu.c, buffer.as_mut_ptr(), 1) },
        "3 event indicators",
    );
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    fmu.assert_error(unsafe { fmi2SetTime(fmu.c, f64::INFINITY) }, "finite");
    // Co-Simulation functions on a Model Exchange instance.
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    fmu.assert_error(fmu.do_step(0.0, 1e-3), "is a Co-Simulation function");
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    fmu.assert_error(fmu.set_input_derivative(1.0), "is a Co-Simulation function");
    fmu.assert_messages_well_formed();
}

#[test]
fn derivatives_are_the_core_equations() {
    for (cushion, gravity) in [(false, 0.0), (true, 9.80665), (false, 9.80665)] {
        let fmu = me(cushion, gravity);
        to_continuous(&fmu);
        let (x, a) = mid_pulse(cushion, gravity);
        fmu.set_states(&x);
        assert_eq!(fmu.set_real("seat_acceleration", a), fmi2OK);
        let d = fmu.derivatives();
        let m = model(cushion, gravity);
        let n = m.dof();
        let mut acc = vec![0.0; n];
        m.acceleration(&x[..n], &x[26..26 + n], a + gravity, &mut acc);
        for i in 0..26 {
            let (dx, dv) = if i < n {
                (x[26 + i], acc[i])
            } else {
                (0.0, 0.0)
            };
            assert_eq!(d[i], dx, "der(x_{i})");
            assert_eq!(d[26 + i], dv, "der(v_{i})");
        }
        let dri = dri_derivative([x[52], x[53]], a);
        assert_eq!((d[52], d[53]), (dri[0], dri[1]));
        // The states and derivatives are also readable by name.
        assert_eq!(fmu.get_real("T1.x"), x[8]);
        assert_eq!(fmu.get_real("der(T1.v)"), d[26 + 8]);
        assert_eq!(fmu.get_real("der(DRI.v)"), d[53]);
        // Outputs at that state are the core's.
        let s = spine_ejection::Outputs::evaluate(&m, &x[..n], &x[26..26 + n], a, x[52], 0.0);
        assert_eq!(fmu.get_real("L5_S1.force"), s.disc_force[24]);
        assert_eq!(fmu.get_real("seat_force"), s.seat_force);
    }
}

fn state_vrs() -> Vec<fmi2ValueReference> {
    STATE_VECTOR.iter().map(|s| s.value_reference).collect()
}

fn derivative_vrs() -> Vec<fmi2ValueReference> {
    STATE_VECTOR.iter().map(|s| s.derivative).collect()
}

/// Uniform in [-1, 1].
fn symmetric(random: &mut Rng) -> f64 {
    random.uniform(-1.0, 1.0)
}

fn assert_close(fd: &[f64], exact: &[f64], names: &[String], rtol: f64, what: &str) {
    let scale = exact.iter().map(|v| v.abs()).fold(0.0, f64::max);
    for ((f, e), name) in fd.iter().zip(exact).zip(names) {
        assert!(
            (f - e).abs() <= rtol * e.abs().max(f.abs()) + 1e-10 * scale,
            "{what}: {name}: finite difference {f} vs exact {e}"
        );
    }
}

fn name_of(vr: u32) -> String {
    VARIABLES
        .iter()
        .find(|v| v.value_reference == vr)
        .unwrap()
        .name
        .to_owned()
}

#[test]
fn model_exchange_directional_derivatives_agree_with_finite_differences() {
    // Random directions: the seed that repeats them is in the failure message.
    let rng_seed = fuzz_rng::seed(0x9e37_79b9_7f4a_7c15);
    let again = fuzz_rng::reproduce(rng_seed);
    let mut random = Rng::new(rng_seed);
    for (cushion, gravity) in [(false, 0.0), (true, 9.80665)] {
        let fmu = me(cushion, gravity);
        to_continuous(&fmu);
        let (x, a) = mid_pulse(cushion, gravity);
        fmu.set_states(&x);
        assert_eq!(fmu.set_real("seat_acceleration", a), fmi2OK);
        let mut nominals = vec![0.0; NX];
        unsafe { fmi2GetNominalsOfContinuousStates(fmu.c, nominals.as_mut_ptr(), NX) };
        let mut knowns = state_vrs();
        knowns.push(vr("seat_acceleration"));
        let mut unknowns = derivative_vrs();
        unknowns.extend(output_vrs());
        let names: Vec<String> = unknowns.iter().map(|v| name_of(*v)).collect();
        let evaluate = |x: &[f64], a: f64| -> Vec<f64> {
            fmu.set_states(x);
            assert_eq!(fmu.set_real("seat_acceleration", a), fmi2OK);
            let mut y = fmu.derivatives();
            y.extend(fmu.get_reals(&output_vrs()));
            y
        };
        for _ in 0..5 {
            let mut seed: Vec<f64> = (0..NX)
                .map(|k| nominals[k] * symmetric(&mut random))
                .collect();
            seed.push(100.0 * symmetric(&mut random));
            fmu.set_states(&x);
            assert_eq!(fmu.set_real("seat_acceleration", a), fmi2OK);
            let exact = fmu.directional(&unknowns, &knowns, &seed);
            let eps = 1e-4;
            let shifted = |s: f64| {
                let xs: Vec<f64> = x.iter().zip(&seed).map(|(x, d)| x + s * d).collect();
                evaluate(&xs, a + s * seed[NX])
            };
            let (plus, minus) = (shifted(eps), shifted(-eps));
            let fd: Vec<f64> = plus
                .iter()
                .zip(&minus)
                .map(|(p, m)| (p - m) / (2.0 * eps))
                .collect();
            assert_close(&fd, &exact, &names, 1e-6, &format!("ME ({again})"));
        }
    }
}

/// (unknown value reference, declared known value references) of the computed ModelStructure
/// that both model descriptions carry.
fn declared() -> HashMap<u32, BTreeSet<u32>> {
    let structure = spine_ejection::interface::structure::model_structure().unwrap();
    structure
        .outputs
        .iter()
        .chain(&structure.derivatives)
        .map(|d| (d.unknown, d.knowns.iter().copied().collect()))
        .collect()
}

#[test]
fn jacobian_sparsity_is_within_the_declared_dependencies() {
    let structure = declared();
    for (cushion, gravity) in [(false, 0.0), (true, 9.80665)] {
        let fmu = me(cushion, gravity);
        to_continuous(&fmu);
        let (x, a) = mid_pulse(cushion, gravity);
        fmu.set_states(&x);
        assert_eq!(fmu.set_real("seat_acceleration", a), fmi2OK);
        let mut unknowns = derivative_vrs();
        unknowns.extend(output_vrs());
        let mut knowns = state_vrs();
        knowns.push(vr("seat_acceleration"));
        let mut used = BTreeSet::new();
        for &k in &knowns {
            let column = fmu.directional(&unknowns, &[k], &[1.0]);
            for (&u, d) in unknowns.iter().zip(&column) {
                if *d != 0.0 {
                    assert!(
                        structure[&u].contains(&k),
                        "{} depends on {}, which is not declared",
                        name_of(u),
                        name_of(k)
                    );
                    used.insert((u, k));
                }
            }
        }
        if cushion {
            // With the cushion every declared dependency is a real one, but for the direct
            // input dependencies of Pelvis.force and seat_force and seat_force's on L5.x (the
            // lowest disc), which are the rigid seat's.
            let input = vr("seat_acceleration");
            let rigid_only = [
                (vr("Pelvis.force"), input),
                (vr("seat_force"), input),
                (vr("seat_force"), vr("L5.x")),
            ];
            for &u in &unknowns {
                for &k in &structure[&u] {
                    if rigid_only.contains(&(u, k)) {
                        continue;
                    }
                    assert!(
                        used.contains(&(u, k)),
                        "{} is declared to depend on {}, but does not",
                        name_of(u),
                        name_of(k)
                    );
                }
            }
        }
    }
}

#[test]
fn co_simulation_directional_derivatives_are_with_respect_to_the_input() {
    let fmu = Fmu::new(false);
    fmu.initialize();
    run_scenario(&fmu, 1e-3, 0.06, true);
    let a = fmu.get_real("seat_acceleration");
    let unknowns = output_vrs();
    let names: Vec<String> = unknowns.iter().map(|v| name_of(*v)).collect();
    let input = vr("seat_acceleration");
    let exact = fmu.directional(&unknowns, &[input], &[1.0]);
    let eps = 1.0;
    assert_eq!(fmu.set_real("seat_acceleration", a + eps), fmi2OK);
    let plus = fmu.get_reals(&unknowns);
    assert_eq!(fmu.set_real("seat_acceleration", a - eps), fmi2OK);
    let minus = fmu.get_reals(&unknowns);
    let fd: Vec<f64> = plus
        .iter()
        .zip(&minus)
        .map(|(p, m)| (p - m) / (2.0 * eps))
        .collect();
    assert_close(&fd, &exact, &names, 1e-6, "CS");
    let pelvis = unknowns
        .iter()
        .position(|&u| u == vr("Pelvis.force"))
        .unwrap();
    assert_eq!(exact[pelvis], Subject::paper().masses[25]);
    // Parameters and local variables are no knowns or unknowns.
    let (alpha, mut out, seed) = (vr("alpha"), 0.0, 1.0);
    let dri = vr("DRI");
    fmu.assert_error(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, &dri, 1, &alpha, 1, &seed, &mut out) },
        "alpha is not a known",
    );
    let fmu = Fmu::new(false);
    fmu.initialize();
    let der = vr("der(Head.v)");
    fmu.assert_error(
        unsafe { fmi2GetDirectionalDerivative(fmu.c, &der, 1, &input, 1, &seed, &mut out) },
        "is not an unknown",
    );
}

fn output_derivatives(fmu: &Fmu, vrs: &[u32], order: i32) -> (fmi2Status, Vec<f64>) {
    let orders = vec![order; vrs.len()];
    let mut out = vec![f64::NAN; vrs.len()];
    let status = unsafe {
        fmi2GetRealOutputDerivatives(
            fmu.c,
            vrs.as_ptr(),
            vrs.len(),
            orders.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    (status, out)
}

#[test]
fn output_derivatives_agree_with_finite_differences_of_co_simulation_steps() {
    for (cushion, gravity, derivatives, stop) in [
        (false, 0.0, true, 0.06),
        (true, 9.80665, true, 0.1),
        (false, 0.0, false, 0.3),
    ] {
        let fmu = Fmu::new(false);
        assert_eq!(fmu.set_boolean("cushion", cushion), fmi2OK);
        assert_eq!(fmu.set_real("gravity", gravity), fmi2OK);
        fmu.initialize();
        run_scenario(&fmu, 1e-3, stop, derivatives);
        let vrs = output_vrs();
        let names: Vec<String> = vrs.iter().map(|v| name_of(*v)).collect();
        let (status, exact) = output_derivatives(&fmu, &vrs, 1);
        assert_eq!(status, fmi2OK, "{:?}", fmu.errors());
        // The slope of the step just taken continues (the ramp), or the input is held.
        let pulse = paper_pulse();
        let t = fmu.get_real_status_time();
        let slope = if derivatives && t < 0.25 {
            (pulse.left_value(t) - pulse.left_value(t - 1e-3)) / 1e-3
        } else {
            0.0
        };
        let saved = fmu.get_state();
        let a = fmu.get_real("seat_acceleration");
        let h = 2e-6;
        let at = |k: f64| {
            assert_eq!(fmu.set_state(saved), fmi2OK);
            assert_eq!(fmu.set_real("seat_acceleration", a), fmi2OK);
            assert_eq!(fmu.set_input_derivative(slope), fmi2OK);
            assert_eq!(fmu.do_step(t, k * h), fmi2OK, "{:?}", fmu.errors());
            fmu.get_reals(&vrs)
        };
        assert_eq!(fmu.set_state(saved), fmi2OK);
        let y0 = fmu.get_reals(&vrs);
        let (y1, y2) = (at(1.0), at(2.0));
        let fd: Vec<f64> = (0..vrs.len())
            .map(|k| (-3.0 * y0[k] + 4.0 * y1[k] - y2[k]) / (2.0 * h))
            .collect();
        assert_close(&fd, &exact, &names, 1e-5, &format!("t = {t}"));
        fmu.free_state(saved);
        // Only order 1, only outputs.
        let (status, _) = output_derivatives(&fmu, &vrs[..1], 2);
        assert_eq!(status, fmi2Error);
        assert!(
            fmu.errors().iter().any(|e| e.contains("order 2")),
            "{:?}",
            fmu.errors()
        );
    }
    let fmu = Fmu::new(false);
    fmu.initialize();
    let (status, _) = output_derivatives(&fmu, &[vr("alpha")], 1);
    fmu.assert_error(status, "alpha is not an output");
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    let (status, _) = output_derivatives(&fmu, &[vr("DRI")], 1);
    fmu.assert_error(status, "is a Co-Simulation function");
}

trait LastTime {
    fn get_real_status_time(&self) -> f64;
}
impl LastTime for Fmu {
    fn get_real_status_time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut t) },
            fmi2OK
        );
        t
    }
}

/// Explicit Euler steps through the ME interface (a stand-in for an importer's solver).
fn euler(fmu: &Fmu, t0: f64, steps: usize, h: f64) -> Vec<f64> {
    let mut t = t0;
    for _ in 0..steps {
        let x = fmu.states();
        let d = fmu.derivatives();
        t += h;
        assert_eq!(unsafe { fmi2SetTime(fmu.c, t) }, fmi2OK);
        let next: Vec<f64> = x.iter().zip(&d).map(|(x, d)| x + h * d).collect();
        fmu.set_states(&next);
        let (mut e, mut s) = (0, 0);
        assert_eq!(
            unsafe { fmi2CompletedIntegratorStep(fmu.c, fmi2True, &mut e, &mut s) },
            fmi2OK
        );
    }
    let mut y = fmu.states();
    y.extend(fmu.get_reals(&output_vrs()));
    y
}

#[test]
fn model_exchange_state_saved_restored_and_serialized_reruns_bit_for_bit() {
    let fmu = me(true, 9.80665);
    to_continuous(&fmu);
    assert_eq!(fmu.set_real("seat_acceleration", 150.0), fmi2OK);
    euler(&fmu, 0.0, 50, 1e-6);
    let saved = fmu.get_state();
    let bytes = fmu.serialize(saved);
    let first = euler(&fmu, 50e-6, 50, 1e-6);
    assert!(first.iter().all(|v| v.is_finite()));
    assert!(fmu.get_real("DRI_max") > 0.0);
    assert_eq!(fmu.set_state(saved), fmi2OK);
    let again = euler(&fmu, 50e-6, 50, 1e-6);
    assert_eq!(first, again);
    // Into another ME instance, through the serialized bytes.
    let other = me(false, 0.0);
    let state = other.deserialize(&bytes).unwrap();
    assert_eq!(other.set_state(state), fmi2OK, "{:?}", other.errors());
    assert_eq!(euler(&other, 50e-6, 50, 1e-6), first);
    // A Model Exchange state does not restore into a Co-Simulation instance.
    let cs = Fmu::new(false);
    let state = cs.deserialize(&bytes).unwrap();
    cs.assert_error(cs.set_state(state), "other interface");
    fmu.free_state(saved);
}

#[test]
fn dri_max_in_model_exchange_is_the_peak_over_accepted_steps() {
    // DRI of a constant 10 g: the oscillator overshoots to about 1.49 x 10 (zeta = 0.224).
    let fmu = me(false, 0.0);
    to_continuous(&fmu);
    assert_eq!(fmu.set_real("seat_acceleration", 98.0665), fmi2OK);
    // Accepted steps of 2 ms of the exact DRI solution: set the exact state at each.
    let mut dri = spine_ejection::dri::DriModel::default();
    let mut s = [0.0; 2];
    let mut exact_peak: f64 = 0.0;
    let mut x = fmu.states();
    for k in 1..=40 {
        exact_peak = exact_peak.max(dri.advance(&mut s, 2e-3, 98.0665, 98.0665));
        assert_eq!(unsafe { fmi2SetTime(fmu.c, k as f64 * 2e-3) }, fmi2OK);
        x[52] = s[0];
        x[53] = s[1];
        fmu.set_states(&x);
        let (mut e, mut t) = (0, 0);
        assert_eq!(
            unsafe { fmi2CompletedIntegratorStep(fmu.c, fmi2True, &mut e, &mut t) },
            fmi2OK
        );
    }
    let reported = fmu.get_real("DRI_max");
    assert!(exact_peak > 14.0, "{exact_peak}");
    assert!(
        (reported - exact_peak).abs() < 1e-5 * exact_peak,
        "{reported} vs {exact_peak}"
    );
    // It never falls below the current DRI, even between accepted steps.
    x[52] = 1.0;
    fmu.set_states(&x);
    assert_eq!(fmu.get_real("DRI_max"), fmu.get_real("DRI"));
    assert!(
        Quantity::all(true).contains(&Quantity::DriMax),
        "DRI_max is an output"
    );
}
