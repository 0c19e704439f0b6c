//! SAE J211-1 channel frequency class (CFC) filters: the phaseless four-pole Butterworth low-pass
//! that crash and ejection test engineers apply to measured acceleration before computing DRI.
//!
//! A two-pole Butterworth (bilinear transform, pre-warped with J211's ω_d = 2π·CFC·2.0775) run
//! forward and then backward: the magnitudes multiply to four poles and the phases cancel.

use crate::Error;

/// The standard's channel frequency classes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChannelFrequencyClass {
    /// CFC 60: pass band to 60 Hz (F_N = 100 Hz).
    Cfc60,
    /// CFC 180: pass band to 180 Hz (F_N = 300 Hz).
    Cfc180,
    /// CFC 600: pass band to 600 Hz (F_N = 1000 Hz).
    Cfc600,
    /// CFC 1000: pass band to 1000 Hz (F_N = 1650 Hz).
    Cfc1000,
}

impl ChannelFrequencyClass {
    /// Every class, from the lowest pass band to the highest.
    pub const ALL: [ChannelFrequencyClass; 4] = [
        ChannelFrequencyClass::Cfc60,
        ChannelFrequencyClass::Cfc180,
        ChannelFrequencyClass::Cfc600,
        ChannelFrequencyClass::Cfc1000,
    ];

    /// The class numbered `cfc` (60, 180, 600 or 1000); any other number is refused.
    pub fn from_number(cfc: u32) -> Result<Self, Error> {
        Self::ALL
            .into_iter()
            .find(|c| c.number() == cfc)
            .ok_or_else(|| {
                Error::InvalidParameter(format!(
                    "channel frequency class must be 60, 180, 600 or 1000, got {cfc}"
                ))
            })
    }

    /// The class number, which is also the upper end of its pass band F_H (Hz).
    pub fn number(self) -> u32 {
        match self {
            ChannelFrequencyClass::Cfc60 => 60,
            ChannelFrequencyClass::Cfc180 => 180,
            ChannelFrequencyClass::Cfc600 => 600,
            ChannelFrequencyClass::Cfc1000 => 1000,
        }
    }

    /// Nominal −3 dB frequency F_N = 5/3 · CFC (Hz): 100, 300, 1000, 1650 Hz.
    pub fn corner_frequency(self) -> f64 {
        match self {
            ChannelFrequencyClass::Cfc1000 => 1650.0,
            other => other.number() as f64 * 5.0 / 3.0,
        }
    }

    /// Stop-band attenuation the standard requires (dB, negative).
    pub fn stop_band_attenuation_db(self) -> f64 {
        match self {
            ChannelFrequencyClass::Cfc60 | ChannelFrequencyClass::Cfc180 => -30.0,
            ChannelFrequencyClass::Cfc600 | ChannelFrequencyClass::Cfc1000 => -40.0,
        }
    }
}

/// Coefficients of the two-pole section y_t = a0 x_t + a1 x_{t−1} + a2 x_{t−2} + b1 y_{t−1} + b2 y_{t−2}.
struct Section {
    a: [f64; 3],
    b: [f64; 2],
}

impl Section {
    fn new(cfc: ChannelFrequencyClass, step: f64) -> Self {
        let omega_d = std::f64::consts::TAU * cfc.number() as f64 * 2.0775;
        let omega_a = (omega_d * step / 2.0).tan();
        let sqrt2 = std::f64::consts::SQRT_2;
        let denominator = 1.0 + sqrt2 * omega_a + omega_a * omega_a;
        let a0 = omega_a * omega_a / denominator;
        Section {
            a: [a0, 2.0 * a0, a0],
            b: [
                -2.0 * (omega_a * omega_a - 1.0) / denominator,
                (-1.0 + sqrt2 * omega_a - omega_a * omega_a) / denominator,
            ],
        }
    }

    /// One pass, started from rest at the first sample's value (no start-up transient).
    fn run(&self, x: &mut [f64]) {
        let (mut x1, mut x2) = (x[0], x[0]);
        let (mut y1, mut y2) = (x[0], x[0]);
        for value in x.iter_mut() {
            let x0 = *value;
            let y0 =
                self.a[0] * x0 + self.a[1] * x1 + self.a[2] * x2 + self.b[0] * y1 + self.b[1] * y2;
            (x2, x1, y2, y1) = (x1, x0, y1, y0);
            *value = y0;
        }
    }
}

/// Filters uniformly sampled data (`step` seconds apart) with the CFC filter, forward and back.
///
/// Both ends are padded with the signal's odd reflection about its end value, so a pulse that
/// does not start and end at rest gets no artificial step.
pub fn cfc_filter(
    samples: &[f64],
    step: f64,
    cfc: ChannelFrequencyClass,
) -> Result<Vec<f64>, Error> {
    if !(step.is_finite() && step > 0.0) {
        return Err(Error::InvalidParameter(format!(
            "sampling interval must be finite and positive, got {step:?}"
        )));
    }
    let sampling_frequency = 1.0 / step;
    let minimum = 6.0 * cfc.corner_frequency();
    if sampling_frequency < minimum {
        return Err(Error::InvalidParameter(format!(
            "CFC {} needs a sampling frequency of at least {minimum:?} Hz (6 × F_N), got {sampling_frequency:?} Hz",
            cfc.number()
        )));
    }
    if samples.len() < 2 || samples.iter().any(|v| !v.is_finite()) {
        return Err(Error::InvalidParameter(
            "CFC filtering needs at least two finite samples".into(),
        ));
    }
    // Ten periods of the corner frequency settle the filter; no more than the data can mirror.
    let pad = ((10.0 / (cfc.corner_frequency() * step)).ceil() as usize).min(samples.len() - 1);
    let (first, last) = (samples[0], samples[samples.len() - 1]);
    let mut padded: Vec<f64> = (1..=pad).rev().map(|k| 2.0 * first - samples[k]).collect();
    padded.extend_from_slice(samples);
    padded.extend((1..=pad).map(|k| 2.0 * last - samples[samples.len() - 1 - k]));
    let section = Section::new(cfc, step);
    section.run(&mut padded);
    padded.reverse();
    section.run(&mut padded);
    padded.reverse();
    Ok(padded[pad..pad + samples.len()].to_vec())
}
