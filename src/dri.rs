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
    /// The state as a vector for the integrator, kept to spare an allocation per step.
    vector: DVector<f64>,
}

impl Default for DriModel {
    fn default() -> Self {
        let (a, b) = dri_state_space();
        Self {
            integrator: ExactIntegrator::new(a.clone(), b.clone()),
            a,
            b,
            vector: DVector::zeros(2),
        }
    }
}

impl DriModel {
    /// Advances (δ, δ̇) by `h` with the seat acceleration linear from `a_start` to `a_end`, and
    /// returns the largest DRI reached during the step, ends included.
    pub fn advance(&mut self, state: &mut [f64; 2], h: f64, a_start: f64, a_end: f64) -> f64 {
        let start_values = *state;
        self.vector.copy_from_slice(state);
        self.integrator.advance(&mut self.vector, h, a_start, a_end);
        *state = [self.vector[0], self.vector[1]];
        let mut peak = dri_of(start_values[0]).max(dri_of(state[0]));
        let stretches = (h / search_stretch()).ceil().max(1.0) as usize;
        // A stretch holds at most one turning point of δ: within a single one, only a downward
        // zero of δ̇ hides a peak, and the common step has none.
        if stretches == 1 && !(start_values[1] > 0.0 && state[1] < 0.0) {
            return peak;
        }
        let start = DVector::from_column_slice(&start_values);
        let end = DVector::from_column_slice(state);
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

/// Time derivative (δ̇, δ̈) of the DRI model's state (δ, δ̇) under seat acceleration `a`.
pub fn dri_derivative(state: [f64; 2], a: f64) -> [f64; 2] {
    [
        state[1],
        a - 2.0 * DRI_ZETA * DRI_OMEGA * state[1] - DRI_OMEGA * DRI_OMEGA * state[0],
    ]
}

/// Largest DRI of the cubic Hermite interpolant of δ through the DRI states `s0` at `t0` and
/// `s1` at `t1` (values and rates), ends included: the peak inside a step of an integrator
/// that only reports the step's ends, accurate to the fourth order of the step.
pub fn hermite_peak(t0: f64, s0: [f64; 2], t1: f64, s1: [f64; 2]) -> f64 {
    let mut peak = dri_of(s0[0]).max(dri_of(s1[0]));
    let h = t1 - t0;
    if !(h.is_finite() && h > 0.0) {
        return peak;
    }
    let (y0, m0, y1, m1) = (s0[0], h * s0[1], s1[0], h * s1[1]);
    // p'(τ) = A τ² + B τ + C on τ ∈ [0, 1].
    let a = 6.0 * y0 + 3.0 * m0 - 6.0 * y1 + 3.0 * m1;
    let b = -6.0 * y0 - 4.0 * m0 + 6.0 * y1 - 2.0 * m1;
    let c = m0;
    let p = |t: f64| {
        let t2 = t * t;
        let t3 = t2 * t;
        (2.0 * t3 - 3.0 * t2 + 1.0) * y0
            + (t3 - 2.0 * t2 + t) * m0
            + (-2.0 * t3 + 3.0 * t2) * y1
            + (t3 - t2) * m1
    };
    let mut roots = Vec::with_capacity(2);
    if a.abs() <= 1e-14 * (b.abs() + c.abs()) {
        if b != 0.0 {
            roots.push(-c / b);
        }
    } else {
        let disc = b * b - 4.0 * a * c;
        if disc >= 0.0 {
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            if q != 0.0 {
                roots.push(q / a);
                roots.push(c / q);
            } else {
                roots.push(0.0);
            }
        }
    }
    for t in roots {
        if t > 0.0 && t < 1.0 {
            peak = peak.max(dri_of(p(t)));
        }
    }
    peak
}

/// DRI of a deflection δ (m).
pub fn dri_of(deflection: f64) -> f64 {
    DRI_OMEGA * DRI_OMEGA * deflection / STANDARD_GRAVITY
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_peak_finds_the_exact_peak_to_the_fourth_order() {
        // A ramp to 20 g over 0.1 s then 0: the exact in-step peak against the interpolated one.
        let pulse = |t: f64| if t < 0.1 { 1960.0 * t / 0.1 } else { 0.0 };
        for (h, tolerance) in [(1e-3, 1e-7), (4e-3, 2e-5)] {
            let mut model = DriModel::default();
            let mut state = [0.0; 2];
            let (mut exact, mut interpolated) = (0.0f64, 0.0f64);
            let steps = (0.2 / h) as usize;
            for k in 0..steps {
                let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
                let before = state;
                // Step ends on the ramp's end, so the input is linear within each step.
                let a1 = if t1 <= 0.1 + 1e-12 {
                    1960.0 * t1 / 0.1
                } else {
                    0.0
                };
                exact = exact.max(model.advance(&mut state, h, pulse(t0), a1));
                interpolated = interpolated.max(hermite_peak(t0, before, t1, state));
            }
            assert!(exact > 15.0, "{exact}");
            assert!(
                (interpolated - exact).abs() <= tolerance * exact,
                "h = {h}: {interpolated} vs {exact}"
            );
        }
    }

    #[test]
    fn dri_derivative_is_the_oscillator() {
        let d = dri_derivative([0.01, 0.5], 100.0);
        assert_eq!(d[0], 0.5);
        let expected = 100.0 - 2.0 * DRI_ZETA * DRI_OMEGA * 0.5 - DRI_OMEGA * DRI_OMEGA * 0.01;
        assert!((d[1] - expected).abs() < 1e-12);
    }
}
