//! The packaged FMU (target/fmu/SpineEjection.fmu) through a real importer, the `fmi` crate:
//! it unzips the archive, reads modelDescription.xml with fmi-schema and loads the shared
//! library from binaries/linux64; both Co-Simulation and Model Exchange. The FMU is SPINE_FMU or, unset,
//! packaged on first use (`fmu_tests`).

mod fmi_support;

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiStatus};
use fmi_support::{paper_pulse, vr};
use spine_ejection::fmi2::interface::GUID;
use spine_ejection::{Quantity, Simulation, Solver, SpineModel};

const H: f64 = 1e-3;

/// The packaged FMU: `SPINE_FMU`, else target/fmu/SpineEjection.fmu, which `cargo run --release
/// -p packaging` writes (tests/run-all.sh packages before it tests).
fn packaged_fmu() -> PathBuf {
    fmu_tests::fmi2_fmu()
}

fn import() -> Fmi2Import {
    fmi::import::from_path::<Fmi2Import>(packaged_fmu()).expect("the fmi crate imports the FMU")
}

type Instance = fmi::fmi2::instance::Instance<fmi::CS>;

fn start(import: &Fmi2Import, name: &str) -> Instance {
    let mut inst = import
        .instantiate_cs(name, false, false)
        .expect("instantiates");
    inst.setup_experiment(None, 0.0, Some(0.5)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

/// Every output, read as a Real as masters such as cofmupy 1.0.0 read all of them
/// (`risk_level` included).
fn output_vrs() -> Vec<u32> {
    Quantity::all(true).iter().map(|q| vr(&q.name())).collect()
}

/// The paper's pulse, sampled at each communication point and held over the step (the importer
/// sets no input derivatives): the outputs after each step.
fn run(inst: &mut Instance, first: usize, last: usize) -> Vec<Vec<f64>> {
    let pulse = paper_pulse();
    let input = vr("seat_acceleration");
    let outputs = output_vrs();
    let mut history = Vec::new();
    for k in first..last {
        let t = k as f64 * H;
        inst.set_real(&[input], &[pulse.right_value(t)]).unwrap();
        inst.do_step(t, H, true).unwrap();
        let mut values = vec![0.0; outputs.len()];
        inst.get_real(&outputs, &mut values).unwrap();
        history.push(values);
    }
    history
}

/// The same held-input run on the core directly.
fn core_held(steps: usize) -> Vec<Vec<f64>> {
    let pulse = paper_pulse();
    let mut sim = Simulation::new(SpineModel::paper(), Solver::Exact).unwrap();
    let all = Quantity::all(true);
    (0..steps)
        .map(|k| {
            let a = pulse.right_value(k as f64 * H);
            // Continuing on the modes from step to step, as the FMU does.
            sim.advance_continuing(H, a, a).unwrap();
            let o = sim.outputs(a);
            all.iter().map(|q| o.get(*q)).collect()
        })
        .collect()
}

#[test]
fn the_packaged_fmu_reads_as_the_interface_built_into_it() {
    let import = import();
    let md = import.model_description();
    assert_eq!(md.guid, GUID);
    assert_eq!(md.model_name, "SpineEjection");
    assert_eq!(
        md.model_variables.variables.len(),
        spine_ejection::fmi2::interface::VARIABLES.len()
    );
    let cs = md.co_simulation.as_ref().unwrap();
    assert_eq!(cs.model_identifier, "SpineEjection");
}

#[test]
fn paper_scenario_through_the_importer_equals_the_core() {
    let import = import();
    let mut inst = start(&import, "paper");
    assert_eq!(inst.get_version(), "2.0");
    assert_eq!(inst.get_types_platform(), "default");
    let through_fmu = run(&mut inst, 0, 500);
    let core = core_held(500);
    let d = fmi_support::relative_difference(&through_fmu, &core);
    assert!(d < 1e-9, "relative difference {d}");
    inst.terminate().unwrap();
}

#[test]
fn importer_state_save_restore_and_serialization_rerun_bit_for_bit() {
    let import = import();
    let mut inst = start(&import, "state");
    run(&mut inst, 0, 100);
    let state = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&state).unwrap();
    let first = run(&mut inst, 100, 250);
    inst.set_fmu_state(&state).ok().unwrap();
    let second = run(&mut inst, 100, 250);
    assert_eq!(first, second);
    // The serialized bytes restore into a fresh instance.
    let mut other = import.instantiate_cs("other", false, false).unwrap();
    let restored = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&restored).ok().unwrap();
    let third = run(&mut other, 100, 250);
    assert_eq!(first, third);
    // Corrupted bytes are refused.
    let mut corrupted = bytes.clone();
    let i = corrupted.len() / 2;
    corrupted[i] ^= 0xff;
    assert!(other.deserialize_fmu_state(&corrupted).is_err());
}

#[test]
fn two_importers_on_two_threads_match_one_alone() {
    let alone = {
        let import = import();
        let mut inst = start(&import, "alone");
        run(&mut inst, 0, 300)
    };
    let handles: Vec<_> = (0..2)
        .map(|k| {
            std::thread::spawn(move || {
                let import = import();
                let mut inst = start(&import, &format!("thread{k}"));
                run(&mut inst, 0, 300)
            })
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), alone);
    }
}

#[test]
fn importer_sees_invalid_parameters_refused() {
    let import = import();
    let mut inst = import.instantiate_cs("bad", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    // Refused at the call that sets it, not later at initialization.
    assert!(inst.set_real(&[vr("T4.m")], &[-1.0]).is_err());
    inst.reset().unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    // A non-finite input is refused when set; reset makes the instance usable again.
    assert!(
        inst.set_real(&[vr("seat_acceleration")], &[f64::NAN])
            .is_err()
    );
    inst.reset().unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    assert_eq!(run(&mut inst, 0, 50), core_held(50));
}

/// Model Exchange through the importer, integrated by a classical Runge–Kutta loop written here
/// (an importer's own solver), against the core's exact solution of the same ramp.
#[test]
fn model_exchange_through_the_importer_integrates_to_the_exact_solution() {
    use fmi::fmi2::instance::ModelExchange;

    let import = import();
    let mut inst = import
        .instantiate_me("me", false, false)
        .expect("instantiates for Model Exchange");
    let input = vr("seat_acceleration");
    let n = spine_ejection::fmi2::interface::STATE_VECTOR.len();
    inst.setup_experiment(None, 0.0, Some(0.25)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut flags = fmi::EventFlags::default();
    inst.new_discrete_states(&mut flags).unwrap();
    inst.enter_continuous_time_mode().unwrap();

    let pulse = paper_pulse();
    let mut x = vec![0.0; n];
    inst.get_continuous_states(&mut x).unwrap();
    let mut derivative = |t: f64, x: &[f64]| {
        inst.set_time(t).unwrap();
        inst.set_real(&[input], &[pulse.left_value(t)]).unwrap();
        inst.set_continuous_states(x).unwrap();
        let mut dx = vec![0.0; x.len()];
        inst.get_derivatives(&mut dx).unwrap();
        dx
    };
    // RK4 at 20 µs: inside its stability limit for the stiffest disc mode (|λh| ≈ 0.8 < 2.78).
    let h: f64 = 2e-5;
    let steps = (0.25 / h).round() as usize;
    let mut core = Simulation::new(SpineModel::paper(), Solver::Exact).unwrap();
    let mut worst: f64 = 0.0;
    for k in 0..steps {
        let t = k as f64 * h;
        let k1 = derivative(t, &x);
        let stage = |k: &[f64], c: f64| {
            x.iter()
                .zip(k)
                .map(|(x, k)| x + c * h * k)
                .collect::<Vec<_>>()
        };
        let k2 = derivative(t + h / 2.0, &stage(&k1, 0.5));
        let k3 = derivative(t + h / 2.0, &stage(&k2, 0.5));
        let k4 = derivative(t + h, &stage(&k3, 1.0));
        for i in 0..n {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        core.advance(h, pulse.right_value(t), pulse.left_value(t + h))
            .unwrap();
        // Compare the body states (relative displacement and velocity) with the core every 10 ms.
        if (k + 1) % 500 == 0 {
            let state = core.state();
            let scale = state.x.iter().map(|v| v.abs()).fold(1e-12, f64::max);
            let velocity_scale = state.v.iter().map(|v| v.abs()).fold(1e-12, f64::max);
            for i in 0..state.x.len() {
                worst = worst.max((x[i] - state.x[i]).abs() / scale);
                worst = worst.max((x[26 + i] - state.v[i]).abs() / velocity_scale);
            }
        }
    }
    assert!(worst < 1e-8, "largest relative state difference {worst:e}");
    // The outputs the importer reads at the end agree with the core's too.
    derivative(0.25, &x);
    let outputs = output_vrs();
    let mut values = vec![0.0; outputs.len()];
    inst.get_real(&outputs, &mut values).unwrap();
    let expected = core.outputs(pulse.left_value(0.25));
    for (q, value) in Quantity::all(true).iter().zip(&values) {
        if matches!(
            q,
            Quantity::DriMax
                | Quantity::DriInjuryProbability
                | Quantity::RiskMax
                | Quantity::RiskLevel
        ) {
            continue; // in Model Exchange, maxima over the accepted steps only
        }
        let e = expected.get(*q);
        assert!(
            (value - e).abs() <= 1e-7 * e.abs().max(1e-3),
            "{}: {value} vs {e}",
            q.name()
        );
    }
}
