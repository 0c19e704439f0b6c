//! In steady state the co-simulation hot path allocates nothing: fmi2SetReal of the input,
//! fmi2SetRealInputDerivatives, fmi2DoStep and fmi2GetReal (all outputs, and one output) make no
//! heap allocation, with either solver, with and without the cushion. The counting global
//! allocator of tests/allocation_counter (per thread) proves it.

mod allocation_counter;
mod fmi_support;

use allocation_counter::allocations;
use fmi_support::*;
use spine_ejection::fmi2::*;

const H: f64 = 1e-3;

/// Allocations made by `steps` communication steps of the paper's ramp, each one setting the
/// input and its derivative, stepping, reading every output and then one output alone.
fn allocations_per_run(fmu: &Fmu, first: usize, steps: usize) -> usize {
    let input = [vr("seat_acceleration")];
    let outputs = output_vrs();
    let one = [vr("L5_S1.compression")];
    let order = [1];
    let mut values = vec![0.0; outputs.len()];
    let mut value = [0.0];
    let pulse = paper_pulse();
    let before = allocations();
    for k in first..first + steps {
        let t = k as f64 * H;
        let a = [pulse.right_value(t)];
        let rate = [(pulse.left_value(t + H) - a[0]) / H];
        let statuses = unsafe {
            [
                fmi2SetReal(fmu.c, input.as_ptr(), 1, a.as_ptr()),
                fmi2SetRealInputDerivatives(
                    fmu.c,
                    input.as_ptr(),
                    1,
                    order.as_ptr(),
                    rate.as_ptr(),
                ),
                fmi2DoStep(fmu.c, t, H, fmi2True),
                fmi2GetReal(fmu.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()),
                fmi2GetReal(fmu.c, one.as_ptr(), 1, value.as_mut_ptr()),
            ]
        };
        assert_eq!(statuses, [fmi2OK; 5], "step {k}");
    }
    allocations() - before
}

#[test]
fn the_step_loop_allocates_nothing_in_steady_state() {
    type Configuration<'a> = (&'a str, &'a [(&'a str, f64)], &'a [(&'a str, bool)]);
    let configurations: [Configuration; 3] = [
        ("exact", &[], &[]),
        ("newmark", &[], &[]),
        (
            "exact with cushion and gravity",
            &[("gravity", 9.80665)],
            &[("cushion", true)],
        ),
    ];
    for (label, reals, booleans) in configurations {
        let fmu = Fmu::new(false);
        if label.starts_with("newmark") {
            assert_eq!(fmu.set_integer("solver", 2), fmi2OK);
        }
        for &(name, x) in reals {
            assert_eq!(fmu.set_real(name, x), fmi2OK);
        }
        for &(name, b) in booleans {
            assert_eq!(fmu.set_boolean(name, b), fmi2OK);
        }
        fmu.initialize();
        // The first steps build what is cached per step size; from then on nothing is new.
        allocations_per_run(&fmu, 0, 5);
        let count = allocations_per_run(&fmu, 5, 400);
        assert_eq!(count, 0, "{label}: {count} allocations in 400 steps");
    }
}
