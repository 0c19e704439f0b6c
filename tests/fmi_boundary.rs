//! The FMI boundary's answers to a careless importer: tolerances, inputs past their range,
//! outputs left alone on error, the earlier error named, reads after an error.

mod fmi_support;

use fmi_support::fmi3::Fmu3;
use fmi_support::*;
use spine_ejection::fmi2::interface::GUID;
use spine_ejection::fmi2::*;
use spine_ejection::fmi3::*;

const H: f64 = 1e-3;

#[test]
fn a_tolerance_that_is_not_positive_and_finite_is_warned_about() {
    for bad in [f64::NAN, -1.0, 0.0, f64::INFINITY] {
        let fmu = Fmu::new(false);
        let s = unsafe { fmi2SetupExperiment(fmu.c, fmi2True, bad, 0.0, fmi2False, 0.0) };
        assert_eq!(s, fmi2Warning, "tolerance {bad}");
        assert!(fmu.messages().iter().any(|m| m.text.contains("tolerance")));
        let fmu3 = Fmu3::new(false);
        let s = unsafe { fmi3EnterInitializationMode(fmu3.instance, true, bad, 0.0, false, 0.0) };
        assert_eq!(s, fmi3Warning, "tolerance {bad}");
    }
    let fmu = Fmu::new(false);
    let s = unsafe { fmi2SetupExperiment(fmu.c, fmi2True, 1e-6, 0.0, fmi2False, 0.0) };
    assert_eq!(s, fmi2OK);
}

#[test]
fn an_input_past_its_range_is_warned_about_and_used() {
    let fmu = Fmu::new(false);
    fmu.initialize();
    assert_eq!(fmu.set_real("seat_acceleration", 1e4), fmi2Warning);
    assert_eq!(fmu.get_real("seat_acceleration"), 1e4);
    assert_eq!(fmu.do_step(0.0, H), fmi2OK);
    // Used, not clamped: the pelvis force is m·a with a = 1e4.
    let pelvis = fmu.get_real("Pelvis.m");
    assert_eq!(fmu.get_real("Pelvis.force"), pelvis * 1e4);
}

#[test]
fn an_error_leaves_the_adjoint_and_directional_outputs_untouched() {
    let fmu3 = Fmu3::new(false);
    fmu3.initialize();
    let (unknown, known) = (vr("DRI"), 1_000_000u32);
    let (seed, mut out) = ([1.0], [42.0]);
    let s = unsafe {
        fmi3GetAdjointDerivative(
            fmu3.instance,
            &unknown,
            1,
            &known,
            1,
            seed.as_ptr(),
            1,
            out.as_mut_ptr(),
            1,
        )
    };
    assert_eq!(s, fmi3Error);
    assert_eq!(out, [42.0]);
}

/// An FMI 3.0 Co-Simulation instance in Terminated by an error (a set of the unknown value
/// reference 1000000), its messages cleared.
fn terminated_by_an_error() -> Fmu3 {
    let fmu3 = Fmu3::new(false);
    fmu3.initialize();
    assert_eq!(fmu3.set(1_000_000, 1.0), fmi3Error);
    fmu3.clear_messages();
    fmu3
}

#[test]
fn a_call_refused_after_an_error_names_that_error() {
    let fmu3 = terminated_by_an_error();
    assert_eq!(fmu3.step(0.0, H).0, fmi3Error);
    let errors = fmu3.errors();
    assert!(
        errors
            .iter()
            .any(|e| e.contains("terminated because of an earlier error")
                && e.contains("unknown value reference 1000000")),
        "{errors:?}"
    );
}

/// After an error, a refusal says which states the call is allowed in without reading as if
/// it were allowed now, and names the state the instance is in.
#[test]
fn a_refusal_after_an_error_does_not_read_as_allowed() {
    let fmu3 = terminated_by_an_error();
    assert_eq!(fmu3.step(0.0, H).0, fmi3Error);
    let errors = fmu3.errors();
    assert!(
        errors.iter().any(|e| e.contains("in state Terminated")
            && e.contains("it is allowed only in StepMode")
            && !e.contains("(allowed in")),
        "{errors:?}"
    );
}

/// fmi3Terminate after an error: the instance is in Terminated already (FMI 3.0 section
/// 2.3.1), where fmi3Terminate is not allowed (sections 2.3.4 and 2.3.8; Reference-FMUs'
/// MASK_fmi3Terminate), so it returns fmi3Error as section 2.2.4 requires, saying that no
/// fmi3Terminate is needed and naming the earlier error; fmi3FreeInstance then frees it.
#[test]
fn fmi3_terminate_after_an_error_says_it_is_not_needed() {
    let fmu3 = terminated_by_an_error();
    assert_eq!(unsafe { fmi3Terminate(fmu3.instance) }, fmi3Error);
    let errors = fmu3.errors();
    assert!(
        errors.len() == 1
            && errors[0].starts_with("fmi3Terminate: not needed: the instance is terminated")
            && errors[0].contains("unknown value reference 1000000"),
        "{errors:?}"
    );
}

#[test]
fn newmark_in_model_exchange_is_warned_about() {
    let (fmu, _) = Fmu::try_new("spine", fmi2ModelExchange, GUID, None, false, |_| {});
    let fmu = fmu.unwrap();
    assert_eq!(fmu.set_integer("solver", 2), fmi2Warning);
    assert!(
        fmu.messages()
            .iter()
            .any(|m| m.text.contains("no effect in Model Exchange"))
    );
    let cs = Fmu::new(false);
    assert_eq!(cs.set_integer("solver", 2), fmi2OK);
}

#[test]
fn reads_after_an_error_follow_one_rule() {
    // A runtime error: the values of the last consistent point are read.
    let fmu = Fmu::new(false);
    fmu.initialize();
    run_scenario(&fmu, H, 0.01, true);
    let before = fmu.get_reals(&output_vrs());
    fmu.assert_error(fmu.do_step(0.5, H), "currentCommunicationPoint");
    assert_eq!(fmu.get_reals(&output_vrs()), before);
    // A failed initialization: no consistent point; the read is refused, naming both errors.
    let fmu = Fmu::new(false);
    assert_eq!(fmu.set_integer("solver", 2), fmi2OK);
    assert_eq!(fmu.set_real("newmark.gamma", 1.0), fmi2OK);
    assert_eq!(fmu.set_real("newmark.beta", 0.3), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    fmu.clear_messages();
    let vr = vr("DRI");
    let mut x = 7.0;
    fmu.assert_error(
        unsafe { fmi2GetReal(fmu.c, &vr, 1, &mut x) },
        "earlier error",
    );
    assert_eq!(x, 7.0);
}
