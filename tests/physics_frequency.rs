//! The frequency response against the time domain: a `Simulation` driven by a sine, its
//! `seat_force` and `head_acceleration` fitted once the transients have decayed, must give the
//! apparent mass and transmissibility `frequency::response` computes from the matrices.

use spine_ejection::frequency::response;
use spine_ejection::model::{Cushion, ModelOptions};
use spine_ejection::{Simulation, Solver, SpineModel, Subject};

/// Seat acceleration amplitude (m/s²).
const AMPLITUDE: f64 = 10.0;
/// Sample and step interval (s): the piecewise-linear input follows the sine to (ωh)²/12.
const STEP: f64 = 1e-4;
/// Settling time (s): the slowest mode decays as e^{−ζω t}, ζω ≈ 15 /s (rigid seat) and 21 /s
/// (cushion), so its transient is below e^{−30} of its start.
const SETTLE: f64 = 2.0;

/// (p, q) of y ≈ p sin ωt + q cos ωt over whole periods of `samples` (one period holds a whole
/// number of samples, so the discrete sums are orthogonal), as the complex ratio p + iq to a
/// seat acceleration AMPLITUDE·sin ωt, i.e. Im((p + iq) e^{iωt}).
fn fitted(samples: &[(f64, f64)], omega: f64) -> (f64, f64) {
    let (mut p, mut q) = (0.0, 0.0);
    for &(t, y) in samples {
        p += y * (omega * t).sin();
        q += y * (omega * t).cos();
    }
    let scale = 2.0 / (samples.len() as f64 * AMPLITUDE);
    (p * scale, q * scale)
}

fn check(model: SpineModel, frequency_hz: f64, periods: usize) {
    let omega = std::f64::consts::TAU * frequency_hz;
    let per_period = (1.0 / (frequency_hz * STEP)).round() as usize;
    assert!(((per_period as f64) * STEP * frequency_hz - 1.0).abs() < 1e-12);
    let settle = (SETTLE / STEP).round() as usize;
    let total = settle + periods * per_period;
    let expected = response(&model, frequency_hz).unwrap();
    let mut simulation = Simulation::new(model, Solver::Exact).unwrap();
    let seat = |k: usize| AMPLITUDE * (omega * k as f64 * STEP).sin();
    let (mut force, mut head) = (Vec::new(), Vec::new());
    for k in 0..total {
        simulation
            .advance_continuing(STEP, seat(k), seat(k + 1))
            .unwrap();
        if k + 1 > settle {
            let t = (k + 1) as f64 * STEP;
            let outputs = simulation.outputs(seat(k + 1));
            force.push((t, outputs.seat_force));
            head.push((t, outputs.head_acceleration));
        }
    }
    for (what, samples, exact) in [
        ("apparent mass", &force, expected.apparent_mass),
        ("transmissibility", &head, expected.transmissibility),
    ] {
        let (re, im) = fitted(samples, omega);
        let error = ((re - exact.re).powi(2) + (im - exact.im).powi(2)).sqrt() / exact.norm();
        assert!(
            error < 1e-4,
            "{what} at {frequency_hz} Hz: fitted {re} + {im}i, exact {exact}, relative error \
             {error:e}"
        );
    }
}

#[test]
fn rigid_seat_sine_runs_settle_on_the_frequency_response() {
    for (f, periods) in [(2.0, 4), (10.0, 20), (25.0, 50)] {
        check(SpineModel::paper(), f, periods);
    }
}

#[test]
fn cushion_sine_runs_settle_on_the_frequency_response() {
    let cushioned = || {
        SpineModel::new(
            Subject::paper(),
            ModelOptions::new(Some(Cushion::VAN_TOEN_MEAN), 0.0),
        )
        .unwrap()
    };
    for (f, periods) in [(4.0, 8), (8.0, 16)] {
        check(cushioned(), f, periods);
    }
}
