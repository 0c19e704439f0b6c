//! The FMI 3.0 functions through the C ABI: the same model as FMI 2.0 behind them, so a run
//! gives the FMI 2.0 outputs bit for bit (Co-Simulation and Model Exchange), plus what is new in
//! FMI 3.0: the `time` variable, enumerations as Int64, adjoint derivatives, typed refusals.

mod fmi_support;

use fmi_support::fmi3::Fmu3;
use fmi_support::*;
use spine_ejection::fmi2::interface::{GUID, TIME};
use spine_ejection::fmi2::{fmi2OK, fmi2SetRealInputDerivatives};
use spine_ejection::fmi3::*;

const H: f64 = 1e-3;

#[test]
fn co_simulation_equals_fmi2_bit_for_bit() {
    let fmu2 = Fmu::new(false);
    fmu2.initialize();
    let fmu3 = Fmu3::new(false);
    fmu3.initialize();
    let (input, outputs) = (vr("seat_acceleration"), output_vrs());
    let pulse = paper_pulse();
    for k in 0..400 {
        let t = k as f64 * H;
        let a = pulse.right_value(t);
        assert_eq!(fmu2.set_real("seat_acceleration", a), fmi2OK);
        assert_eq!(fmu3.set(input, a), fmi3OK);
        assert_eq!(fmu2.do_step(t, H), fmi2OK);
        let (status, last) = fmu3.step(t, H);
        assert_eq!(status, fmi3OK);
        assert_eq!(last, fmu3.get(&[TIME.value_reference])[0]);
        assert_eq!(fmu2.get_reals(&outputs), fmu3.get(&outputs), "step {k}");
    }
    assert!((fmu3.get(&[TIME.value_reference])[0] - 0.4).abs() < 1e-12);
}

#[test]
fn model_exchange_states_and_derivatives_equal_fmi2() {
    let fmu2 = Fmu::try_new(
        "spine",
        spine_ejection::fmi2::fmi2ModelExchange,
        GUID,
        None,
        false,
        |_| {},
    )
    .0
    .unwrap();
    fmu2.initialize();
    let fmu3 = Fmu3::new(true);
    fmu3.initialize();
    let mut n = 0;
    assert_eq!(
        unsafe { fmi3GetNumberOfContinuousStates(fmu3.instance, &mut n) },
        fmi3OK
    );
    use spine_ejection::fmi2::*;
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(fmu2.c) }, fmi2OK);
    assert_eq!(
        unsafe { fmi3EnterContinuousTimeMode(fmu3.instance) },
        fmi3OK
    );
    // A state away from rest, under an input, at a time: the derivatives agree exactly.
    let x: Vec<f64> = (0..n).map(|i| 1e-4 * ((i * 7 % 11) as f64 - 5.0)).collect();
    assert_eq!(fmu2.set_real("seat_acceleration", 150.0), fmi2OK);
    assert_eq!(fmu3.set(vr("seat_acceleration"), 150.0), fmi3OK);
    unsafe {
        assert_eq!(fmi2SetTime(fmu2.c, 0.1), fmi2OK);
        assert_eq!(fmi3SetTime(fmu3.instance, 0.1), fmi3OK);
        assert_eq!(fmi2SetContinuousStates(fmu2.c, x.as_ptr(), n), fmi2OK);
        assert_eq!(
            fmi3SetContinuousStates(fmu3.instance, x.as_ptr(), n),
            fmi3OK
        );
    }
    let (mut d2, mut d3) = (vec![0.0; n], vec![1.0; n]);
    unsafe {
        assert_eq!(fmi2GetDerivatives(fmu2.c, d2.as_mut_ptr(), n), fmi2OK);
        assert_eq!(
            fmi3GetContinuousStateDerivatives(fmu3.instance, d3.as_mut_ptr(), n),
            fmi3OK
        );
    }
    assert_eq!(d2, d3);
    let outputs = output_vrs();
    assert_eq!(fmu2.get_reals(&outputs), fmu3.get(&outputs));
    assert_eq!(fmu3.get(&[TIME.value_reference]), vec![0.1]);
}

#[test]
fn adjoint_derivatives_are_the_transposed_directional_ones() {
    let fmu = Fmu3::new(true);
    fmu.initialize();
    let unknowns = [vr("L5_S1.force"), vr("der(Head.v)"), vr("seat_force")];
    let knowns = [vr("seat_acceleration"), vr("Head.x"), vr("L5.v")];
    // The Jacobian column by column, by directional derivatives.
    let mut jacobian = [[0.0; 3]; 3];
    for (j, known) in knowns.iter().enumerate() {
        let mut column = [0.0; 3];
        let s = unsafe {
            fmi3GetDirectionalDerivative(
                fmu.instance,
                unknowns.as_ptr(),
                3,
                known,
                1,
                &1.0,
                1,
                column.as_mut_ptr(),
                3,
            )
        };
        assert_eq!(s, fmi3OK);
        for i in 0..3 {
            jacobian[i][j] = column[i];
        }
    }
    assert!(jacobian.iter().flatten().any(|v| *v != 0.0));
    let seed = [0.5, -2.0, 3.0];
    let mut adjoint = [0.0; 3];
    let s = unsafe {
        fmi3GetAdjointDerivative(
            fmu.instance,
            unknowns.as_ptr(),
            3,
            knowns.as_ptr(),
            3,
            seed.as_ptr(),
            3,
            adjoint.as_mut_ptr(),
            3,
        )
    };
    assert_eq!(s, fmi3OK);
    for j in 0..3 {
        let expected: f64 = (0..3).map(|i| seed[i] * jacobian[i][j]).sum();
        assert!((adjoint[j] - expected).abs() <= 1e-12 * expected.abs().max(1.0));
    }
}

#[test]
fn enumerations_are_int64_and_other_types_are_refused() {
    let fmu = Fmu3::new(false);
    let solver = vr("solver");
    let mut value = 0i64;
    let s = unsafe { fmi3EnterInitializationMode(fmu.instance, false, 0.0, 0.0, false, 0.0) };
    assert_eq!(s, fmi3OK);
    assert_eq!(
        unsafe { fmi3GetInt64(fmu.instance, &solver, 1, &mut value, 1) },
        fmi3OK
    );
    assert_eq!(value, 1);
    assert_eq!(
        unsafe { fmi3SetInt64(fmu.instance, &solver, 1, &2, 1) },
        fmi3OK
    );
    assert_eq!(unsafe { fmi3ExitInitializationMode(fmu.instance) }, fmi3OK);
    assert_eq!(fmu.step(0.0, H).0, fmi3OK);

    let fmu = Fmu3::new(false);
    fmu.initialize();
    let mut int32 = 0i32;
    let s = unsafe { fmi3GetInt32(fmu.instance, &solver, 1, &mut int32, 1) };
    assert_eq!(s, fmi3Error);
    // The FMU has no Int32 variable: enumerations are read as Int64.
    assert!(
        fmu.errors().iter().any(|e| e.contains("solver")),
        "{:?}",
        fmu.errors()
    );
    // A value count that is not the reference count.
    let fmu = Fmu3::new(false);
    fmu.initialize();
    let mut values = [0.0; 2];
    let s = unsafe { fmi3GetFloat64(fmu.instance, &solver, 1, values.as_mut_ptr(), 2) };
    assert_eq!(s, fmi3Error);
    assert!(fmu.errors().iter().any(|e| e.contains("nValues")));
    // An FMI 2.0 function on an FMI 3.0 instance is refused, not misread.
    let order = 1;
    let s = unsafe { fmi2SetRealInputDerivatives(fmu.instance, &solver, 1, &order, &1.0) };
    assert_ne!(s, fmi2OK);
}

#[test]
fn fmu_state_round_trips_through_serialization() {
    let fmu = Fmu3::new(false);
    fmu.initialize();
    let input = vr("seat_acceleration");
    let outputs = output_vrs();
    for k in 0..100 {
        assert_eq!(fmu.set(input, 100.0), fmi3OK);
        assert_eq!(fmu.step(k as f64 * H, H).0, fmi3OK);
    }
    let mut state: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(fmu.instance, &mut state) }, fmi3OK);
    let mut size = 0;
    assert_eq!(
        unsafe { fmi3SerializedFMUStateSize(fmu.instance, state, &mut size) },
        fmi3OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { fmi3SerializeFMUState(fmu.instance, state, bytes.as_mut_ptr(), size) },
        fmi3OK
    );
    let run_on = |f: &Fmu3| {
        (100..150)
            .map(|k| {
                assert_eq!(f.step(k as f64 * H, H).0, fmi3OK);
                f.get(&outputs)
            })
            .collect::<Vec<_>>()
    };
    let first = run_on(&fmu);
    let other = Fmu3::new(false);
    other.initialize();
    let mut restored: fmi3FMUState = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            fmi3DeserializeFMUState(other.instance, bytes.as_ptr(), size, &mut restored),
            fmi3OK
        );
        assert_eq!(fmi3SetFMUState(other.instance, restored), fmi3OK);
        assert_eq!(fmi3FreeFMUState(other.instance, &mut restored), fmi3OK);
        assert_eq!(fmi3FreeFMUState(fmu.instance, &mut state), fmi3OK);
    }
    assert_eq!(first, run_on(&other));
}

/// After an error an FMI 3.0 instance is Terminated, where fmi3GetFMUState and fmi3SetFMUState
/// are allowed: a state saved there is restored, whether the error came before initialization
/// (no simulation ran) or after a reset and a parameter change (the simulation of the earlier
/// run is stale). Found by tests/fmi_fuzz.rs.
#[test]
fn a_state_saved_in_terminated_after_an_error_is_restored() {
    let unknown = 1_000_000;
    let before_initialization = Fmu3::new(false);
    let after_reset = Fmu3::new(true);
    after_reset.initialize();
    unsafe {
        assert_eq!(fmi3Terminate(after_reset.instance), fmi3OK);
        assert_eq!(fmi3Reset(after_reset.instance), fmi3OK);
        assert_eq!(
            fmi3SetBoolean(after_reset.instance, &vr("cushion"), 1, &true, 1),
            fmi3OK
        );
    }
    for fmu in [&before_initialization, &after_reset] {
        assert_eq!(fmu.set(unknown, 0.0), fmi3Error);
        let mut state: fmi3FMUState = std::ptr::null_mut();
        unsafe {
            assert_eq!(fmi3GetFMUState(fmu.instance, &mut state), fmi3OK);
            fmu.clear_messages();
            assert_eq!(
                fmi3SetFMUState(fmu.instance, state),
                fmi3OK,
                "{:?}",
                fmu.errors()
            );
            assert_eq!(fmi3FreeFMUState(fmu.instance, &mut state), fmi3OK);
            // Still Terminated: a reset starts a run again.
            assert_eq!(fmi3Reset(fmu.instance), fmi3OK);
        }
        fmu.initialize();
    }
}

/// A refusal names the states of FMI 3.0 (one Step Mode, no Error state), not FMI 2.0's.
#[test]
fn refusals_name_fmi3_states() {
    let fmu = Fmu3::new(false);
    fmu.initialize();
    assert_eq!(fmu.enter_init(0.0, None), fmi3Error);
    let errors = fmu.errors();
    assert_eq!(
        errors,
        [
            "fmi3EnterInitializationMode: not allowed in state StepMode; it is allowed only in Instantiated"
        ]
    );
    fmu.clear_messages();
    let mut n = 0;
    assert_eq!(
        unsafe { fmi3GetNumberOfContinuousStates(fmu.instance, &mut n) },
        fmi3Error
    );
    assert!(
        fmu.errors()
            .iter()
            .all(|e| !e.contains("StepComplete") && !e.contains("Error")),
        "{:?}",
        fmu.errors()
    );
}
