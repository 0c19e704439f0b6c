//! Dynamic Response Index: the standard single-degree-of-freedom spinal injury measure,
//! δ̈ + 2ζω_n δ̇ + ω_n² δ = a(t), DRI = ω_n² δ / g, driven by the seat acceleration.

use nalgebra::{DMatrix, DVector};

use crate::lti::ExactIntegrator;
use crate::model::STANDARD_GRAVITY;

/// Natural circular frequency of the DRI model (rad/s).
pub const DRI_OMEGA: f64 = 52.9;
/// Damping ratio of the DRI model.
pub const DRI_ZETA: f64 = 0.224;
/// Design limit of ejection-seat standards.
pub const DRI_LIMIT: f64 = 18.0;

/// The DRI model's state space (δ, δ̇); δ is positive in compression for an upward pulse.
pub fn dri_state_space() -> (DMatrix<f64>, DVector<f64>) {
    let a = DMatrix::from_row_slice(
        2,
        2,
        &[
            0.0,
            1.0,
            -DRI_OMEGA * DRI_OMEGA,
            -2.0 * DRI_ZETA * DRI_OMEGA,
        ],
    );
    (a, DVector::from_vec(vec![0.0, 1.0]))
}

pub fn dri_integrator() -> ExactIntegrator {
    let (a, b) = dri_state_space();
    ExactIntegrator::new(a, b)
}

/// DRI of a deflection δ (m).
pub fn dri_of(deflection: f64) -> f64 {
    DRI_OMEGA * DRI_OMEGA * deflection / STANDARD_GRAVITY
}
