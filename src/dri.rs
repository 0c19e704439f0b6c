//! Dynamic Response Index: the standard single-degree-of-freedom spinal injury measure,
//! δ̈ + 2ζω_n δ̇ + ω_n² δ = a(t), DRI = ω_n² δ / g, driven by the seat acceleration.

use nalgebra::{DMatrix, DVector};

use crate::lti::{Discretization, ExactIntegrator};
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

/// Longest stretch searched for a peak in one go: an eighth of the damped period, so a stretch
/// holds at most one turning point of δ.
fn search_stretch() -> f64 {
    std::f64::consts::TAU / (DRI_OMEGA * (1.0 - DRI_ZETA * DRI_ZETA).sqrt()) / 8.0
}

/// The DRI oscillator, integrated exactly, with the largest DRI reached inside each step found
/// exactly too, so that `DRI_max` does not depend on the step size.
#[derive(Debug, Clone)]
pub struct DriModel {
    integrator: ExactIntegrator,
    a: DMatrix<f64>,
    b: DVector<f64>,
}

impl Default for DriModel {
    fn default() -> Self {
        let (a, b) = dri_state_space();
        Self {
            integrator: ExactIntegrator::new(a.clone(), b.clone()),
            a,
            b,
        }
    }
}

impl DriModel {
    /// Advances (δ, δ̇) by `h` with the seat acceleration linear from `a_start` to `a_end`, and
    /// returns the largest DRI reached during the step, ends included.
    pub fn advance(&mut self, state: &mut [f64; 2], h: f64, a_start: f64, a_end: f64) -> f64 {
        let start = DVector::from_column_slice(state);
        let mut end = start.clone();
        self.integrator.advance(&mut end, h, a_start, a_end);
        *state = [end[0], end[1]];
        let mut peak = dri_of(start[0]).max(dri_of(end[0]));
        // δ inside the step, at τ from its start.
        let inside = |tau: f64| {
            let mut s = DVector::zeros(2);
            Discretization::new(&self.a, &self.b, tau).apply(
                &start,
                a_start,
                a_start + (a_end - a_start) * tau / h,
                &mut s,
            );
            s
        };
        let stretches = (h / search_stretch()).ceil().max(1.0) as usize;
        let mut before = (0.0, start.clone());
        for k in 1..=stretches {
            let tau = h * k as f64 / stretches as f64;
            let after = if k == stretches {
                end.clone()
            } else {
                inside(tau)
            };
            if before.1[1] > 0.0 && after[1] < 0.0 {
                // A maximum of δ where δ̇ crosses zero downwards: bisect for it.
                let (mut lo, mut hi) = (before.0, tau);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if inside(mid)[1] > 0.0 {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                peak = peak.max(dri_of(inside(0.5 * (lo + hi))[0]));
            }
            before = (tau, after);
        }
        peak
    }
}

/// DRI of a deflection δ (m).
pub fn dri_of(deflection: f64) -> f64 {
    DRI_OMEGA * DRI_OMEGA * deflection / STANDARD_GRAVITY
}
