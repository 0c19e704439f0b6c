//! The largest value of a cubic Hermite interpolant over a step: how the peaks of the DRI and of
//! the levels' risks are located inside a step from the values and exact rates at its ends.

/// The largest value over a step of length `h` of the cubic Hermite interpolant through
/// (`y0`, rate `d0`) at its start and (`y1`, `d1`) at its end, ends included.
///
/// For a function f with four continuous derivatives the interpolant is within
/// h⁴/384 · max|f⁗| of f over the step, so its maximum is within that of f's: for a component
/// of frequency f_n and amplitude A, (2π f_n h)⁴ A/384, 4·10⁻⁸ A for 10 Hz at h = 1 ms.
/// Where f is less smooth inside the step (a contact switch, at which the pelvis acceleration
/// and so the rate of the lowest discs' forces jump) the error is first order in h there.
pub fn hermite_max(y0: f64, d0: f64, y1: f64, d1: f64, h: f64) -> f64 {
    let mut peak = y0.max(y1);
    let (m0, m1) = (h * d0, h * d1);
    // p'(s) = a s² + b s + c on s ∈ [0, 1].
    let a = 6.0 * y0 + 3.0 * m0 - 6.0 * y1 + 3.0 * m1;
    let b = -6.0 * y0 - 4.0 * m0 + 6.0 * y1 - 2.0 * m1;
    let c = m0;
    let p = |s: f64| {
        let s2 = s * s;
        let s3 = s2 * s;
        (2.0 * s3 - 3.0 * s2 + 1.0) * y0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * y1
            + (s3 - s2) * m1
    };
    let mut consider = |s: f64| {
        if s > 0.0 && s < 1.0 {
            peak = peak.max(p(s));
        }
    };
    if a.abs() <= 1e-14 * (b.abs() + c.abs()) {
        if b != 0.0 {
            consider(-c / b);
        }
    } else {
        let disc = b * b - 4.0 * a * c;
        if disc >= 0.0 {
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            if q != 0.0 {
                consider(q / a);
                consider(c / q);
            }
        }
    }
    peak
}
