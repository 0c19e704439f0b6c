//! Dynamic Response Index: the standard single-degree-of-freedom spinal injury measure,
//! δ̈ + 2ζω_n δ̇ + ω_n² δ = a(t), DRI = ω_n² δ / g, driven by the seat acceleration.

use macro_rules_attribute::apply;
use nalgebra::{DMatrix, DVector};

use crate::lanes::LANES;

use crate::lti::same_step;
use crate::pulse::STANDARD_GRAVITY;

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

/// Decay rate σ = ζω of the DRI oscillator (1/s).
const SIGMA: f64 = DRI_ZETA * DRI_OMEGA;

/// Damped circular frequency ω√(1 − ζ²) (rad/s).
fn damped_omega() -> f64 {
    DRI_OMEGA * (1.0 - DRI_ZETA * DRI_ZETA).sqrt()
}

/// Half the damped period π/ω_d (s), folded to a constant by the compiler.
fn half_period() -> f64 {
    std::f64::consts::PI / damped_omega()
}

/// ωτ below which the response comes from its Taylor series, and the most terms it takes: the
/// terms fall at least like (ωτ)^k/k!, so 20 reach 1e-25 of the first (short steps stop early).
const SERIES_BELOW: f64 = 0.5;
const SERIES_TERMS: usize = 20;

/// Past this time from the start of a step the free oscillation has decayed by e⁻⁶⁰ ≈ 1e-26,
/// far below rounding: δ is then the particular (linear) solution and has no turning point.
const DECAYED: f64 = 60.0 / SIGMA;

/// The exact response over τ of the underdamped oscillator, as the weights of the start state
/// (δ₀, δ̇₀), the start input a₀ and the input's slope s: the closed form of the matrix
/// exponential of the first-order hold, written so that no term cancels catastrophically as
/// τ → 0 (1 − e^{−στ} by `exp_m1`, 1 − cos by 2 sin²).
#[derive(Debug, Clone, Copy)]
struct Response {
    phi: [[f64; 2]; 2],
    /// δ and δ̇ per unit held input: ((1 − Φ₁₁)/ω², Φ₁₂).
    held: [f64; 2],
    /// δ and δ̇ per unit input slope.
    slope: [f64; 2],
}

impl Response {
    fn at(tau: f64) -> Self {
        if DRI_OMEGA * tau < SERIES_BELOW {
            return Self::series(tau);
        }
        let (w, wd) = (DRI_OMEGA, damped_omega());
        let y = wd * tau;
        let (sin, cos) = y.sin_cos();
        let decay = (-SIGMA * tau).exp();
        let half_sin = (0.5 * y).sin();
        let one_minus_cos = 2.0 * half_sin * half_sin;
        let ratio = SIGMA / wd;
        let phi12 = decay * sin / wd;
        let phi = [
            [decay * (cos + ratio * sin), phi12],
            [-w * w * phi12, decay * (cos - ratio * sin)],
        ];
        let one_minus_phi11 = -(-SIGMA * tau).exp_m1() + decay * (one_minus_cos - ratio * sin);
        let step_response = one_minus_phi11 / (w * w);
        let ramp_response = (tau - phi12 - 2.0 * DRI_ZETA / w * one_minus_phi11) / (w * w);
        Self {
            phi,
            held: [step_response, phi12],
            slope: [ramp_response, step_response],
        }
    }

    /// For short τ the closed form's terms of order τ cancel to a result of order (ωτ)²τ: the
    /// Taylor series of the impulse response y (y'' = −2σy' − ω²y, y(0) = 0, y'(0) = 1) and its
    /// first two integrals is exact to rounding instead.
    fn series(tau: f64) -> Self {
        let w2 = DRI_OMEGA * DRI_OMEGA;
        // a_k τ^k terms of y; y, ∫y and ∫∫y summed together.
        let (mut previous, mut current) = (0.0, tau);
        let (mut impulse, mut step, mut ramp) = (0.0, 0.0, 0.0);
        for k in 1..SERIES_TERMS {
            let kf = k as f64;
            impulse += current;
            step += current * tau / (kf + 1.0);
            ramp += current * tau * tau / ((kf + 1.0) * (kf + 2.0));
            let next =
                (-2.0 * SIGMA * kf * current * tau - w2 * previous * tau * tau) / ((kf + 1.0) * kf);
            previous = current;
            current = next;
            // Both remaining seeds below rounding of the sum: the rest of the series is too.
            if current.abs() + previous.abs() * tau * DRI_OMEGA <= 1e-18 * impulse.abs() {
                break;
            }
        }
        let phi11 = 1.0 - w2 * step;
        Self {
            phi: [
                [phi11, impulse],
                [-w2 * impulse, phi11 - 2.0 * SIGMA * impulse],
            ],
            held: [step, impulse],
            slope: [ramp, step],
        }
    }

    fn apply(&self, start: [f64; 2], a_start: f64, slope: f64) -> [f64; 2] {
        let [p0, p1] = self.phi;
        [
            p0[0] * start[0] + p0[1] * start[1] + self.held[0] * a_start + self.slope[0] * slope,
            p1[0] * start[0] + p1[1] * start[1] + self.held[1] * a_start + self.slope[1] * slope,
        ]
    }
}

/// δ̈ from the equation of motion.
fn acceleration(state: [f64; 2], a: f64) -> f64 {
    dri_derivative(state, a)[1]
}

/// The DRI oscillator, integrated exactly in closed form, with the largest DRI reached inside
/// each step found exactly too, so that `DRI_max` does not depend on the step size.
#[derive(Debug, Clone, Default)]
pub struct DriModel {
    /// The response over the last step size (steps are usually all the same).
    last_step: Option<(f64, Response)>,
}

impl DriModel {
    /// The response over `h`, kept for the next step of the same size. By reference: a copy
    /// on the stack, read back in other widths than it was written with, waits for its stores.
    fn response(&mut self, h: f64) -> &Response {
        if !matches!(self.last_step, Some((step, _)) if same_step(step, h)) {
            self.last_step = Some((h, Response::at(h)));
        }
        let Some((_, response)) = &self.last_step else {
            unreachable!("set above")
        };
        response
    }

    /// Advances (δ, δ̇) by `h` with the seat acceleration linear from `a_start` to `a_end`, and
    /// returns the largest DRI reached during the step, ends included.
    ///
    /// Turning points are found from the closed form δ̇(τ) = p₁ + e^{−στ} R cos(ω_d τ + ψ), with
    /// p₁ the velocity of the ramp's particular solution: between consecutive extrema of the
    /// cosine term (π/ω_d apart) δ̇ is monotone, so each such stretch holds at most one zero, and
    /// none remain once e^{−στ} R < |p₁| or the oscillation has decayed below rounding. The
    /// work is bounded for any h.
    pub fn advance(&mut self, state: &mut [f64; 2], h: f64, a_start: f64, a_end: f64) -> f64 {
        let start = *state;
        let slope = (a_end - a_start) / h;
        let response = self.response(h);
        let end = step_ends(response, start, a_start, a_end, slope);
        *state = end.state;
        let mut peak = end.peak;
        let at = |tau: f64| Response::at(tau).apply(start, a_start, slope);
        // Within less than half a period δ̈ changes sign at most once; no change means δ̇ is
        // monotone and only a downward zero of δ̇ between the ends can hide a peak.
        if h < half_period() && end.same_curvature {
            if end.turns_down {
                peak = peak.max(dri_of(turning_point(
                    &at, a_start, slope, 0.0, h, start, *state,
                )));
            }
            return peak;
        }
        let w2 = DRI_OMEGA * DRI_OMEGA;
        let wd = damped_omega();
        // Free oscillation e = δ − particular solution (p₀ + p₁ τ).
        let p1 = slope / w2;
        let p0 = a_start / w2 - 2.0 * DRI_ZETA * slope / (w2 * DRI_OMEGA);
        let (e0, e0_rate) = (start[0] - p0, start[1] - p1);
        // ė(τ) = e^{−στ} R cos(ω_d τ + ψ).
        let (r_cos, r_sin) = (e0_rate, (SIGMA * e0_rate + w2 * e0) / wd);
        let amplitude = r_cos.hypot(r_sin);
        let psi = r_sin.atan2(r_cos);
        let mut end = h.min(DECAYED);
        if p1 != 0.0 {
            end = end.min(if amplitude > p1.abs() {
                (amplitude / p1.abs()).ln() / SIGMA
            } else {
                0.0
            });
        }
        let last = at(end);
        peak = peak.max(dri_of(last[0]));
        // Extrema of the cosine term: ω_d τ + ψ = kπ − atan(σ/ω_d).
        let chi = (SIGMA / wd).atan();
        let first = ((psi + chi) / std::f64::consts::PI).floor() + 1.0;
        let mut before = (0.0, start);
        let mut k = first;
        loop {
            let tau = (k * std::f64::consts::PI - chi - psi) / wd;
            let (tau, after) = if tau >= end {
                (end, last)
            } else {
                (tau, at(tau))
            };
            if tau > before.0 && before.1[1] > 0.0 && after[1] < 0.0 {
                let deflection = turning_point(&at, a_start, slope, before.0, tau, before.1, after);
                peak = peak.max(dri_of(deflection));
            }
            if tau >= end {
                break;
            }
            before = (tau, after);
            k += 1.0;
        }
        peak
    }
}

/// [`DriModel::advance`] of runs side by side over one step `h`, in the lanes marked `whole`
/// (the others are left alone): the closed-form step of every lane in one pass, and the peak
/// from the step's ends where `advance` takes it from them (δ̈ keeps its sign over less than
/// half a period and δ̇ does not turn down). Each other lane goes through `advance` from its
/// start, so every lane gets the bits `advance` gives it. `shared` keeps the response of the
/// lanes' common steps.
#[allow(clippy::too_many_arguments)]
pub fn advance_lanes(
    shared: &mut DriModel,
    models: &mut [DriModel; LANES],
    states: &mut [[f64; 2]; LANES],
    h: f64,
    a_start: &[f64; LANES],
    a_end: &[f64; LANES],
    whole: &[bool; LANES],
    peaks: &mut [f64; LANES],
) {
    let response = shared.response(h);
    let mut ends = [[0.0; 2]; LANES];
    let mut from_ends = [false; LANES];
    let mut end_peaks = [0.0; LANES];
    step_lanes(
        response,
        states,
        h,
        a_start,
        a_end,
        &mut ends,
        &mut end_peaks,
        &mut from_ends,
    );
    let short = h < half_period();
    for l in (0..LANES).filter(|&l| whole[l]) {
        if short && from_ends[l] {
            states[l] = ends[l];
            peaks[l] = end_peaks[l];
        } else {
            peaks[l] = models[l].advance(&mut states[l], h, a_start[l], a_end[l]);
        }
    }
}

/// The lanes' closed-form steps, the peaks at their ends, and whether those are the step's.
#[allow(clippy::too_many_arguments)]
#[apply(crate::lanes::unfused_targets!)]
fn step_lanes(
    response: &Response,
    starts: &[[f64; 2]; LANES],
    h: f64,
    a_start: &[f64; LANES],
    a_end: &[f64; LANES],
    ends: &mut [[f64; 2]; LANES],
    peaks: &mut [f64; LANES],
    from_ends: &mut [bool; LANES],
) {
    for l in 0..LANES {
        let slope = (a_end[l] - a_start[l]) / h;
        let end = step_ends(response, starts[l], a_start[l], a_end[l], slope);
        ends[l] = end.state;
        peaks[l] = end.peak;
        from_ends[l] = end.same_curvature && !end.turns_down;
    }
}

/// A step's end and what its two ends tell of the peak between them.
struct StepEnds {
    state: [f64; 2],
    /// The larger DRI of the two ends.
    peak: f64,
    /// Whether δ̈ has the same sign at both ends.
    same_curvature: bool,
    /// Whether δ̇ goes from rising to falling.
    turns_down: bool,
}

/// The closed-form step from `start` and what its ends give, for [`DriModel::advance`] and the
/// lanes alike (the same operations, so the same bits).
#[inline(always)]
fn step_ends(
    response: &Response,
    start: [f64; 2],
    a_start: f64,
    a_end: f64,
    slope: f64,
) -> StepEnds {
    let state = response.apply(start, a_start, slope);
    StepEnds {
        state,
        // dri_of is increasing: the DRI of the larger deflection, one product.
        peak: dri_of(start[0].max(state[0])),
        same_curvature: acceleration(start, a_start).signum()
            == acceleration(state, a_end).signum(),
        turns_down: start[1] > 0.0 && state[1] < 0.0,
    }
}

/// δ at the zero of δ̇ between `lo` and `hi` (δ̇ > 0 at `lo`, < 0 at `hi`, monotone between):
/// Newton's method on the closed form with bisection as a safeguard.
fn turning_point(
    at: &impl Fn(f64) -> [f64; 2],
    a_start: f64,
    slope: f64,
    mut lo: f64,
    mut hi: f64,
    lo_state: [f64; 2],
    hi_state: [f64; 2],
) -> f64 {
    // Start from the secant's zero of δ̇.
    let mut tau = lo + (hi - lo) * lo_state[1] / (lo_state[1] - hi_state[1]);
    let mut best = if lo_state[1] < -hi_state[1] {
        lo_state
    } else {
        hi_state
    };
    for _ in 0..100 {
        if !(tau > lo && tau < hi) {
            tau = 0.5 * (lo + hi);
        }
        let s = at(tau);
        best = s;
        if s[1] == 0.0 {
            break;
        }
        if s[1] > 0.0 {
            lo = tau;
        } else {
            hi = tau;
        }
        let next = tau - s[1] / acceleration(s, a_start + slope * tau);
        if (next - tau).abs() <= 2.0 * f64::EPSILON * tau || hi - lo <= 2.0 * f64::EPSILON * hi {
            break;
        }
        tau = next;
    }
    best[0]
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
    let h = t1 - t0;
    if !(h.is_finite() && h > 0.0) {
        return dri_of(s0[0]).max(dri_of(s1[0]));
    }
    // DRI is δ times a positive constant, so the peak DRI is the DRI of the peak δ.
    dri_of(crate::hermite::hermite_max(s0[0], s0[1], s1[0], s1[1], h))
}

/// DRI of a deflection δ (m).
pub fn dri_of(deflection: f64) -> f64 {
    // A product by a constant, not a division.
    const PER_DEFLECTION: f64 = DRI_OMEGA * DRI_OMEGA / STANDARD_GRAVITY;
    PER_DEFLECTION * deflection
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

    /// The same step through the matrix exponential of the first-order hold.
    fn dense_step(start: [f64; 2], h: f64, a_start: f64, a_end: f64) -> [f64; 2] {
        use crate::lti::{Discretization, Invariants};
        let (a, b) = dri_state_space();
        let d = Discretization::new(&a, &b, h, &Invariants::new(&a, &b).unwrap()).unwrap();
        let mut next = DVector::zeros(2);
        d.apply(
            &DVector::from_column_slice(&start),
            a_start,
            a_end,
            &mut next,
        );
        [next[0], next[1]]
    }

    #[test]
    fn closed_form_step_and_peak_equal_the_matrix_exponential() {
        let cases = [
            ([0.0, 0.0], 0.0, 100.0),
            ([0.01, 0.5], 50.0, -20.0),
            ([-0.02, 1.5], 0.0, 0.0),
            ([0.003, -0.7], 196.0, 196.0),
            ([0.0, 0.2], -300.0, 4000.0),
        ];
        for h in [1e-6, 1e-4, 1e-3, 5e-3, 0.013, 0.05, 0.3, 1.0, 3.0, 40.0] {
            for (start, a0, a1) in cases {
                let mut state = start;
                let peak = DriModel::default().advance(&mut state, h, a0, a1);
                let expected = dense_step(start, h, a0, a1);
                let scale = start[0].abs().max(expected[0].abs()).max(1e-300);
                let rate_scale = start[1].abs().max(expected[1].abs()).max(1e-300);
                assert!(
                    (state[0] - expected[0]).abs() <= 1e-12 * scale,
                    "h {h}: {state:?} vs {expected:?}"
                );
                assert!(
                    (state[1] - expected[1]).abs() <= 1e-12 * rate_scale,
                    "h {h}: {state:?} vs {expected:?}"
                );
                // The peak against δ sampled densely through the exponential over [0, min(h, 2 s)].
                let samples = 4000;
                let span = h.min(2.0);
                let sampled = (0..=samples)
                    .map(|k| {
                        let tau = span * k as f64 / samples as f64;
                        let a_tau = a0 + (a1 - a0) * tau / h;
                        if tau == 0.0 {
                            start[0]
                        } else {
                            dense_step(start, tau, a0, a_tau)[0]
                        }
                    })
                    .fold(f64::NEG_INFINITY, f64::max)
                    .max(expected[0]);
                let sampled = dri_of(sampled);
                assert!(
                    peak >= sampled - 1e-12 * sampled.abs(),
                    "h {h}: {peak} below {sampled}"
                );
                // Sampling misses at most the curvature over half a sample spacing.
                let spacing = span / samples as f64;
                let slack = 0.5 * DRI_OMEGA.powi(2) * spacing.powi(2) * (peak.abs() + 10.0);
                assert!(peak <= sampled + slack, "h {h}: {peak} above {sampled}");
            }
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
