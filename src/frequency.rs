//! The body's frequency response in vertical vibration: the seated apparent mass and the
//! seat-to-head transmissibility, exactly, from the model's M, C and K.
//!
//! Under a seat acceleration a(t) = Re(A e^{iωt}) the steady state of M ẍ + C ẋ + K x = −M·1·a
//! is x = Re(X e^{iωt}) with (K + iωC − ω²M) X = −M·1·A. The apparent mass is the seat force
//! over the seat acceleration, M(f) = F/A (kg: the static limit is the total mass), and the
//! transmissibility the absolute head acceleration over it, T(f) = (A − ω²X_head)/A. Both are
//! taken from the outputs' own definitions ([`Outputs::linear_part`]: `seat_force` with the
//! pelvis inertia on the rigid seat and the dampers' reactions, `head_acceleration`), applied to
//! the real and the imaginary part of the complex amplitude, so they are the ratios a
//! sinusoidal run of the FMU would show once its transients have decayed.
//!
//! Only the linear model has a frequency response: the cushion's separation and bottoming are
//! refused. Gravity is a constant offset of the outputs and does not enter.

use nalgebra::{Complex, DMatrix, DVector};

use crate::Error;
use crate::model::SpineModel;
use crate::outputs::Outputs;

/// The columns of a frequency-response table (the CLI's `--csv`, the Python package's
/// DataFrame): frequency (Hz), |M| (kg), phase of M (deg), |M|/M(0), |T|, phase of T (deg).
pub const COLUMNS: [&str; 6] = [
    "frequency_hz",
    "apparent_mass_kg",
    "apparent_mass_phase_deg",
    "normalised_apparent_mass",
    "transmissibility",
    "transmissibility_phase_deg",
];

/// Most frequencies one call computes: far more than a figure needs, a bound on the work.
pub const MAX_POINTS: usize = 100_000;

/// The response at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// Apparent mass F_seat/a_seat (kg, i.e. N per m/s²), complex: its argument is the phase
    /// of the seat force against the seat acceleration.
    pub apparent_mass: Complex<f64>,
    /// Seat-to-head transmissibility a_head/a_seat of the absolute accelerations, complex.
    pub transmissibility: Complex<f64>,
}

impl Response {
    /// The row of [`COLUMNS`], with the apparent mass normalised by `static_mass`.
    pub fn row(&self, static_mass: f64) -> [f64; 6] {
        [
            self.frequency_hz,
            self.apparent_mass.norm(),
            phase_degrees(self.apparent_mass),
            self.apparent_mass.norm() / static_mass,
            self.transmissibility.norm(),
            phase_degrees(self.transmissibility),
        ]
    }

    /// The mechanical impedance F/v (N·s/m) at the seat: iω times the apparent mass, as
    /// v = A/(iω). Its real part is the power the seat puts into the body per unit of |v|²/2.
    pub fn impedance(&self) -> Complex<f64> {
        Complex::new(0.0, std::f64::consts::TAU * self.frequency_hz) * self.apparent_mass
    }
}

/// The phase of `z` in degrees, in (−180, 180].
pub fn phase_degrees(z: Complex<f64>) -> f64 {
    z.arg().to_degrees()
}

/// The relative displacement amplitudes X (m per m/s² of seat acceleration) of the bodies whose
/// masses are `mass`, with stiffness and damping matrices `stiffness` and `damping`, under a
/// unit seat acceleration at angular frequency `omega` (rad/s): the solution of
/// (K + iωC − ω²M) X = −M·1. `None` if that matrix is singular (an undamped resonance).
pub fn relative_amplitudes(
    mass: &[f64],
    stiffness: &DMatrix<f64>,
    damping: &DMatrix<f64>,
    omega: f64,
) -> Option<DVector<Complex<f64>>> {
    let n = mass.len();
    let dynamic = DMatrix::from_fn(n, n, |i, j| {
        let inertia = if i == j { omega * omega * mass[i] } else { 0.0 };
        Complex::new(stiffness[(i, j)] - inertia, omega * damping[(i, j)])
    });
    let load = DVector::from_iterator(n, mass.iter().map(|m| Complex::new(-m, 0.0)));
    dynamic.lu().solve(&load)
}

/// The response of `model` at `frequency_hz` (finite, ≥ 0; 0 is the static limit).
pub fn response(model: &SpineModel, frequency_hz: f64) -> Result<Response, Error> {
    Ok(frequency_response(model, &[frequency_hz])?[0])
}

/// The responses of `model` at each of `frequencies_hz`.
pub fn frequency_response(
    model: &SpineModel,
    frequencies_hz: &[f64],
) -> Result<Vec<Response>, Error> {
    check_linear(model)?;
    if frequencies_hz.len() > MAX_POINTS {
        return Err(Error::InvalidParameter(format!(
            "at most {MAX_POINTS} frequencies, got {}",
            frequencies_hz.len()
        )));
    }
    if let Some(f) = frequencies_hz
        .iter()
        .find(|f| !(f.is_finite() && **f >= 0.0))
    {
        return Err(Error::InvalidParameter(format!(
            "a frequency must be finite and non-negative, got {f:?} Hz"
        )));
    }
    let (stiffness, damping) = (model.stiffness_matrix(), model.damping_matrix());
    Ok(frequencies_hz
        .iter()
        .map(|&f| response_unchecked(model, &stiffness, &damping, f))
        .collect())
}

/// The static limit of the apparent mass (kg): the seat force per unit of a constant seat
/// acceleration, the total mass of the occupant the model holds.
pub fn static_apparent_mass(model: &SpineModel) -> Result<f64, Error> {
    Ok(response(model, 0.0)?.apparent_mass.re)
}

/// `count` ≥ 2 frequencies from `from` to `to` (Hz, 0 < from < to), equally spaced on a
/// logarithmic scale.
pub fn log_spaced(from: f64, to: f64, count: usize) -> Result<Vec<f64>, Error> {
    check_band(from, to, 0.0)?;
    if !(2..=MAX_POINTS).contains(&count) {
        return Err(Error::InvalidParameter(format!(
            "the number of frequencies must lie in [2, {MAX_POINTS}], got {count}"
        )));
    }
    let ratio = (to / from).ln() / (count - 1) as f64;
    Ok((0..count)
        .map(|k| match k {
            0 => from,
            k if k == count - 1 => to,
            k => from * (ratio * k as f64).exp(),
        })
        .collect())
}

/// Frequencies from `from` to `to` (Hz, 0 ≤ from < to) every `step`, `to` included when it is
/// a whole number of steps from `from` (to a millionth of a step).
pub fn evenly_spaced(from: f64, to: f64, step: f64) -> Result<Vec<f64>, Error> {
    check_band(from, to, -1.0)?;
    if !(step.is_finite() && step > 0.0) {
        return Err(Error::InvalidParameter(format!(
            "the frequency step must be finite and positive, got {step:?} Hz"
        )));
    }
    let steps = ((to - from) / step + 1e-6).floor();
    if steps + 1.0 > MAX_POINTS as f64 {
        return Err(Error::InvalidParameter(format!(
            "{from} to {to} Hz every {step} Hz is more than {MAX_POINTS} frequencies"
        )));
    }
    Ok((0..=steps as usize)
        .map(|k| from + k as f64 * step)
        .collect())
}

/// `Ok` if `from` > `lowest` (and ≥ 0) and `from` < `to`, both finite.
fn check_band(from: f64, to: f64, lowest: f64) -> Result<(), Error> {
    if from.is_finite() && to.is_finite() && from > lowest && from >= 0.0 && from < to {
        Ok(())
    } else {
        let bound = if lowest < 0.0 { "≥ 0" } else { "> 0" };
        Err(Error::InvalidParameter(format!(
            "the frequency band needs finite from {bound} and from < to, got {from:?} to \
             {to:?} Hz"
        )))
    }
}

fn check_linear(model: &SpineModel) -> Result<(), Error> {
    if model.options().contact.is_linear() {
        Ok(())
    } else {
        Err(Error::InvalidParameter(
            "the frequency response needs the linear model: the cushion's separation and \
             bottoming are not linear"
                .into(),
        ))
    }
}

fn response_unchecked(
    model: &SpineModel,
    stiffness: &DMatrix<f64>,
    damping: &DMatrix<f64>,
    frequency_hz: f64,
) -> Response {
    let omega = std::f64::consts::TAU * frequency_hz;
    // K is positive definite (the chain is tied to the seat) and C positive semi-definite, so
    // K + iωC − ω²M is singular only for an undamped chain exactly at a natural frequency.
    let nan = Complex::new(f64::NAN, f64::NAN);
    let Some(x) = relative_amplitudes(model.masses(), stiffness, damping, omega) else {
        return Response {
            frequency_hz,
            apparent_mass: nan,
            transmissibility: nan,
        };
    };
    let v = x.map(|x| Complex::new(0.0, omega) * x);
    // The outputs are linear in (x, ẋ, a): the complex amplitude's real and imaginary parts
    // give those of each output, for a seat acceleration of amplitude 1 (real).
    let part = |re: bool, seat: f64| {
        let pick = |z: &Complex<f64>| if re { z.re } else { z.im };
        let (dx, dv): (Vec<f64>, Vec<f64>) = x
            .iter()
            .zip(v.iter())
            .map(|(x, v)| (pick(x), pick(v)))
            .unzip();
        Outputs::linear_part(model, &dx, &dv, seat, 0.0)
    };
    let (real, imaginary) = (part(true, 1.0), part(false, 0.0));
    Response {
        frequency_hz,
        apparent_mass: Complex::new(real.seat_force, imaginary.seat_force),
        transmissibility: Complex::new(real.head_acceleration, imaginary.head_acceleration),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Bottoming, ContactLaw, Cushion, ModelOptions};
    use crate::subject::Subject;

    fn cushioned() -> SpineModel {
        SpineModel::new(
            Subject::paper(),
            ModelOptions::new(Some(Cushion::VAN_TOEN_MEAN), 0.0),
        )
        .unwrap()
    }

    /// The paper's Table I masses summed outside the code (head 4.5 kg, ..., pelvis 16.877 kg):
    /// 47.248 kg, the 47.25 kg `modes` prints.
    const PAPER_TOTAL_MASS: f64 = 47.248;

    #[test]
    fn static_limit_is_the_total_mass_in_phase_and_a_transmissibility_of_one() {
        for model in [SpineModel::paper(), cushioned()] {
            for f in [0.0, 1e-4] {
                let r = response(&model, f).unwrap();
                assert!(
                    (r.apparent_mass - Complex::new(PAPER_TOTAL_MASS, 0.0)).norm() < 1e-6,
                    "{f} Hz: {}",
                    r.apparent_mass
                );
                assert!((r.transmissibility - Complex::new(1.0, 0.0)).norm() < 1e-8);
            }
            assert!((static_apparent_mass(&model).unwrap() - PAPER_TOTAL_MASS).abs() < 1e-9);
        }
    }

    /// One mass m on a spring k and damper c from the seat: the textbook base-excitation
    /// transmissibility T = (k + iωc)/(k − ω²m + iωc), apparent mass m·T.
    #[test]
    fn one_body_matches_its_closed_form() {
        let (m, k, c) = (10.0, 4.0e4, 150.0);
        for f in [0.5, 3.0, 10.066, 25.0] {
            let w = std::f64::consts::TAU * f;
            let x = relative_amplitudes(
                &[m],
                &DMatrix::from_element(1, 1, k),
                &DMatrix::from_element(1, 1, c),
                w,
            )
            .unwrap();
            let transmissibility = Complex::new(1.0, 0.0) - x[0] * (w * w);
            let expected = Complex::new(k, w * c) / Complex::new(k - w * w * m, w * c);
            assert!((transmissibility - expected).norm() < 1e-12 * expected.norm());
        }
    }

    /// Two masses in a chain (m1 on k1, c1 above m2 on k2, c2 from the seat), the 2×2 system
    /// solved by Cramer's rule in absolute coordinates: Y = Z⁻¹ (0, k2 + iωc2)ᵀ with
    /// Z = [[k1 + iωc1 − ω²m1, −(k1 + iωc1)], [−(k1 + iωc1), k1 + k2 + iω(c1 + c2) − ω²m2]].
    #[test]
    fn two_body_chain_matches_cramers_rule() {
        let (m1, m2, k1, k2, c1, c2) = (5.0, 20.0, 3.0e4, 9.0e4, 80.0, 400.0);
        let stiffness = DMatrix::from_row_slice(2, 2, &[k1, -k1, -k1, k1 + k2]);
        let damping = DMatrix::from_row_slice(2, 2, &[c1, -c1, -c1, c1 + c2]);
        for f in [0.7, 4.0, 9.5, 17.0, 29.0] {
            let w = std::f64::consts::TAU * f;
            let upper = Complex::new(k1, w * c1);
            let lower = Complex::new(k2, w * c2);
            let z11 = upper - w * w * m1;
            let z22 = upper + lower - w * w * m2;
            let determinant = z11 * z22 - upper * upper;
            // Absolute displacement per unit base displacement; the accelerations' ratio is the
            // same.
            let y1 = upper * lower / determinant;
            let y2 = z11 * lower / determinant;
            let x = relative_amplitudes(&[m1, m2], &stiffness, &damping, w).unwrap();
            // x is relative displacement per unit base acceleration; per unit base
            // displacement, x·(−ω²), and the absolute is that plus 1.
            let absolute = |xi: Complex<f64>| Complex::new(1.0, 0.0) - xi * (w * w);
            assert!(
                (absolute(x[0]) - y1).norm() < 1e-11 * y1.norm(),
                "{f} Hz top"
            );
            assert!(
                (absolute(x[1]) - y2).norm() < 1e-11 * y2.norm(),
                "{f} Hz bottom"
            );
            // The force the base puts in, the lower spring-damper's (k2 + iωc2)(1 − y2) per
            // unit base displacement, is Σ m·ÿ by momentum balance; per unit base acceleration
            // both are divided by −ω².
            let by_spring = lower * (Complex::new(1.0, 0.0) - y2) / (-w * w);
            let by_momentum = y1 * m1 + y2 * m2;
            assert!((by_spring - by_momentum).norm() < 1e-11 * by_momentum.norm());
        }
    }

    /// The seat force the outputs define equals Σ m (ẍ + a) over every body, the pelvis moving
    /// with the seat included: momentum balance, computed here from X alone.
    #[test]
    fn apparent_mass_is_the_momentum_of_every_body() {
        for model in [SpineModel::paper(), cushioned()] {
            let masses = &model.subject().masses;
            for f in [0.5, 4.0, 9.9, 21.0, 30.0] {
                let w = std::f64::consts::TAU * f;
                let x = relative_amplitudes(
                    model.masses(),
                    &model.stiffness_matrix(),
                    &model.damping_matrix(),
                    w,
                )
                .unwrap();
                let momentum: Complex<f64> = masses
                    .iter()
                    .enumerate()
                    .map(|(i, m)| {
                        let relative = x.get(i).copied().unwrap_or_default();
                        (Complex::new(1.0, 0.0) - relative * (w * w)) * *m
                    })
                    .sum();
                let r = response(&model, f).unwrap();
                assert!(
                    (r.apparent_mass - momentum).norm() < 1e-9 * momentum.norm(),
                    "{f} Hz: {} against {momentum}",
                    r.apparent_mass
                );
                let head = Complex::new(1.0, 0.0) - x[0] * (w * w);
                assert!((r.transmissibility - head).norm() < 1e-12);
            }
        }
    }

    /// The apparent mass peaks near the first natural frequency: 9.92 Hz on the rigid seat,
    /// 7.47 Hz on the cushion (`modes`), the damping (ζ₁ = 0.24 and 0.44) moving the peak down.
    #[test]
    fn apparent_mass_peaks_near_the_first_mode() {
        for (model, low, high) in [(SpineModel::paper(), 0.85, 1.0), (cushioned(), 0.7, 1.0)] {
            let first = model.modes().frequencies_hz[0];
            let grid = evenly_spaced(0.5, 30.0, 0.01).unwrap();
            let responses = frequency_response(&model, &grid).unwrap();
            let peak = responses
                .iter()
                .max_by(|a, b| a.apparent_mass.norm().total_cmp(&b.apparent_mass.norm()))
                .unwrap();
            let ratio = peak.frequency_hz / first;
            assert!(
                (low..high).contains(&ratio),
                "peak at {} Hz, first mode {first} Hz",
                peak.frequency_hz
            );
            assert!(peak.apparent_mass.norm() > 1.2 * PAPER_TOTAL_MASS);
        }
    }

    /// Power flows into the damped body: the real part of the impedance is not negative, so
    /// the apparent mass lags the seat acceleration (phase in [−180°, 0°]).
    #[test]
    fn the_body_absorbs_power_at_every_frequency() {
        let occupants = [
            SpineModel::paper(),
            cushioned(),
            // A 95th-percentile man (Hybrid III scaling) on a soft, lightly damped cushion.
            SpineModel::new(
                crate::occupant::scale(&Subject::paper(), 77.7, 101.3).unwrap(),
                ModelOptions::new(
                    Some(Cushion {
                        stiffness: 5.0e4,
                        damping: 500.0,
                    }),
                    0.0,
                ),
            )
            .unwrap(),
        ];
        let grid = log_spaced(0.1, 200.0, 400).unwrap();
        for model in occupants {
            for r in frequency_response(&model, &grid).unwrap() {
                assert!(
                    r.impedance().re >= 0.0,
                    "{} Hz: {}",
                    r.frequency_hz,
                    r.impedance()
                );
                assert!(phase_degrees(r.apparent_mass) <= 0.0);
            }
        }
    }

    #[test]
    fn grids_hold_their_ends_and_refuse_bad_bands() {
        let even = evenly_spaced(0.5, 30.0, 0.5).unwrap();
        assert_eq!(even.len(), 60);
        assert_eq!((even[0], even[59]), (0.5, 30.0));
        let log = log_spaced(0.5, 30.0, 7).unwrap();
        assert_eq!((log[0], log[6]), (0.5, 30.0));
        assert!((log[3] - (0.5f64 * 30.0).sqrt()).abs() < 1e-12);
        assert!(evenly_spaced(30.0, 0.5, 0.5).is_err());
        assert!(evenly_spaced(0.5, 30.0, 0.0).is_err());
        assert!(evenly_spaced(0.0, 1.0, 1e-9).is_err());
        assert!(log_spaced(0.0, 30.0, 10).is_err());
        assert!(log_spaced(0.5, 30.0, 1).is_err());
        assert!(response(&SpineModel::paper(), -1.0).is_err());
        assert!(frequency_response(&SpineModel::paper(), &[f64::NAN]).is_err());
    }

    #[test]
    fn the_non_linear_cushion_is_refused() {
        let model = SpineModel::new(
            Subject::paper(),
            ModelOptions {
                contact: ContactLaw {
                    separation: true,
                    bottoming: Some(Bottoming {
                        bottom_out: 0.03,
                        stiffness: 1e6,
                    }),
                },
                ..ModelOptions::new(Some(Cushion::VAN_TOEN_MEAN), 0.0)
            },
        )
        .unwrap();
        assert!(response(&model, 5.0).is_err());
    }
}
