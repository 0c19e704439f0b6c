//! The packaged FMI 3.0 FMU (target/fmu/SpineEjection-fmi3.fmu) through a real importer, the
//! `fmi` crate's FMI 3.0 side: it reads fmi3/modelDescription.xml with fmi-schema, loads the
//! binary from binaries/x86_64-linux and drives Co-Simulation and Model Exchange. The results
//! are the core's, bit for bit. The FMU is SPINE_FMU3 or, unset, packaged on first use
//! (`fmu_tests`).

mod fmi_support;

use std::path::PathBuf;

use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet, ModelExchange};
use fmi_support::{paper_pulse, vr};
use spine_ejection::fmi2::interface::STATE_COUNT;
use spine_ejection::{Quantity, Simulation, Solver, SpineModel};

const H: f64 = 1e-3;

fn packaged_fmu3() -> PathBuf {
    fmu_tests::fmi3_fmu()
}

fn import() -> Fmi3Import {
    fmi::import::from_path::<Fmi3Import>(packaged_fmu3()).expect("the fmi crate imports the FMU")
}

#[test]
fn importer_runs_co_simulation_equal_to_the_core() {
    let import = import();
    let mut inst = import
        .instantiate_cs("spine3", false, false, false, false, &[])
        .expect("instantiates");
    inst.enter_initialization_mode(None, 0.0, Some(0.5))
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    // Every output, read as a Float64 as cofmupy 1.0.0 reads all of them (risk_level too).
    let all = Quantity::all(true);
    let outputs: Vec<u32> = all.iter().map(|q| vr(&q.name())).collect();
    let input = vr("seat_acceleration");
    let pulse = paper_pulse();
    let mut sim = Simulation::new(SpineModel::paper(), Solver::Exact).unwrap();
    for k in 0..300 {
        let t = k as f64 * H;
        let a = pulse.right_value(t);
        inst.set_float64(&[input], &[a]).unwrap();
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        inst.do_step(
            t,
            H,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
        .unwrap();
        assert!(!(event || terminate || early));
        assert!((last - (t + H)).abs() < 1e-12);
        let mut values = vec![0.0; outputs.len()];
        inst.get_float64(&outputs, &mut values).unwrap();
        // The FMU continues on the modes from step to step, as a run of the core does.
        sim.advance_continuing(H, a, a).unwrap();
        let core: Vec<f64> = all.iter().map(|q| sim.outputs(a).get(*q)).collect();
        assert_eq!(values, core, "step {k}");
    }
}

#[test]
fn importer_runs_model_exchange_states_and_derivatives() {
    let import = import();
    let mut inst = import
        .instantiate_me("spine3", false, false)
        .expect("instantiates");
    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    inst.exit_initialization_mode().unwrap();
    // Asked in Event Mode: FMI 3.0 allows it there and in Instantiated only (2.3.2, 2.3.5).
    let n = inst.get_number_of_continuous_states().unwrap();
    assert_eq!(n, STATE_COUNT);
    inst.enter_continuous_time_mode().unwrap();
    inst.set_float64(&[vr("seat_acceleration")], &[100.0])
        .unwrap();
    let mut x = vec![f64::NAN; n];
    inst.get_continuous_states(&mut x).unwrap();
    assert!(x.iter().all(|v| *v == 0.0), "at rest: {x:?}");
    let mut dx = vec![f64::NAN; n];
    inst.get_continuous_state_derivatives(&mut dx).unwrap();
    // At rest under 100 m/s² every moving body accelerates at −100 relative to the seat, and
    // the DRI oscillator's rate of change is the input.
    let body_v = vr("der(Head.v)");
    let mut head = [0.0];
    inst.get_float64(&[body_v], &mut head).unwrap();
    assert_eq!(head[0], -100.0);
    assert_eq!(dx[STATE_COUNT - 1], 100.0);
}
