//! Helpers shared by the physics tests.
#![allow(dead_code)]

use spine_ejection::{History, Pulse, Quantity};

/// The paper's default scenario pulse: t_c = 0.25 s, H = 2 m.
pub fn paper_pulse() -> Pulse {
    Pulse::ramp(2.0, 0.25).unwrap()
}

/// Largest |value| of each output over a history.
pub fn peak_magnitudes(history: &History, quantities: &[Quantity]) -> Vec<f64> {
    quantities
        .iter()
        .map(|&q| {
            history
                .outputs
                .iter()
                .map(|o| o.get(q).abs())
                .fold(0.0, f64::max)
        })
        .collect()
}

/// Largest difference between two histories at common sample times, each output relative to its
/// own peak magnitude in `reference`.
pub fn max_relative_difference(
    reference: &History,
    other: &History,
    quantities: &[Quantity],
) -> f64 {
    let peaks = peak_magnitudes(reference, quantities);
    let mut worst: f64 = 0.0;
    for (k, &t) in other.time.iter().enumerate() {
        let Some(r) = reference.time.iter().position(|&rt| (rt - t).abs() < 1e-12) else {
            continue;
        };
        for (q, peak) in quantities.iter().zip(&peaks) {
            let d = (reference.outputs[r].get(*q) - other.outputs[k].get(*q)).abs();
            worst = worst.max(d / peak);
        }
    }
    worst
}
