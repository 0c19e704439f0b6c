//! In steady state the FMI 3.0 co-simulation hot path allocates nothing: fmi3SetFloat64 of the
//! input, fmi3DoStep and fmi3GetFloat64 (all outputs, and one output) make no heap allocation,
//! with either solver, with and without the cushion. The counting global allocator of
//! tests/allocation_counter (per thread) proves it, as tests/fmi2_allocations.rs does
//! for FMI 2.0.

mod allocation_counter;
mod fmi_support;

use allocation_counter::allocations;
use fmi_support::fmi3::Fmu3;
use fmi_support::*;
use spine_ejection::fmi3::*;

const H: f64 = 1e-3;

/// Allocations made by `steps` communication steps of the paper's ramp, each one setting the
/// input, stepping, reading every output and then one output alone.
fn allocations_per_run(fmu: &Fmu3, first: usize, steps: usize) -> usize {
    let input = [vr("seat_acceleration")];
    let outputs = output_vrs();
    let one = [vr("L5_S1.compression")];
    let mut values = vec![0.0; outputs.len()];
    let mut value = [0.0];
    let pulse = paper_pulse();
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    let before = allocations();
    for k in first..first + steps {
        let t = k as f64 * H;
        let a = [pulse.right_value(t)];
        let statuses = unsafe {
            [
                fmi3SetFloat64(fmu.instance, input.as_ptr(), 1, a.as_ptr(), 1),
                fmi3DoStep(
                    fmu.instance,
                    t,
                    H,
                    true,
                    &mut event,
                    &mut terminate,
                    &mut early,
                    &mut last,
                ),
                fmi3GetFloat64(
                    fmu.instance,
                    outputs.as_ptr(),
                    outputs.len(),
                    values.as_mut_ptr(),
                    values.len(),
                ),
                fmi3GetFloat64(fmu.instance, one.as_ptr(), 1, value.as_mut_ptr(), 1),
            ]
        };
        assert_eq!(statuses, [fmi3OK; 4], "step {k}");
        assert!(
            !(event || terminate || early),
            "step {k}: a flag was raised"
        );
    }
    allocations() - before
}

#[test]
fn the_step_loop_allocates_nothing_in_steady_state() {
    type Configuration<'a> = (&'a str, i64, f64, bool);
    let configurations: [Configuration; 3] = [
        ("exact", 1, 0.0, false),
        ("newmark", 2, 0.0, false),
        ("exact with cushion and gravity", 1, 9.80665, true),
    ];
    for (label, solver, gravity, cushion) in configurations {
        let fmu = Fmu3::new(false);
        let statuses = unsafe {
            [
                fmi3SetInt64(fmu.instance, &vr("solver"), 1, &solver, 1),
                fmi3SetFloat64(fmu.instance, &vr("gravity"), 1, &gravity, 1),
                fmi3SetBoolean(fmu.instance, &vr("cushion"), 1, &cushion, 1),
            ]
        };
        assert_eq!(statuses, [fmi3OK; 3], "{label}: {:?}", fmu.errors());
        fmu.initialize();
        // The first steps build what is cached per step size; from then on nothing is new.
        allocations_per_run(&fmu, 0, 5);
        let count = allocations_per_run(&fmu, 5, 400);
        assert_eq!(count, 0, "{label}: {count} allocations in 400 steps");
    }
}
