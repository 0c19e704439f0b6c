//! Seat acceleration pulses: the paper's ramp, or a table read from a CSV file.

use std::path::Path;

use crate::Error;
use crate::filter::{ChannelFrequencyClass, cfc_filter};

/// Standard gravity g₀ (m/s²), the unit of accelerations given in g.
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Unit of the acceleration column of a pulse file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AccelerationUnit {
    /// m/s².
    MetresPerSecondSquared,
    /// Multiples of standard gravity g₀ = 9.80665 m/s².
    StandardGravity,
}

/// Seat acceleration a(t) (m/s², positive up), zero before it starts and after it ends.
#[derive(Debug, Clone, PartialEq)]
pub enum Pulse {
    /// a = k₀ t for 0 ≤ t ≤ t_c, then 0.
    Ramp {
        /// Ramp rate k₀ (m/s³).
        rate: f64,
        /// Duration t_c (s), the critical time.
        duration: f64,
    },
    /// Linear interpolation between samples (strictly increasing times).
    Table {
        /// Sample times (s), strictly increasing, from t ≥ 0.
        time: Vec<f64>,
        /// Seat acceleration at each sample time (m/s², positive up).
        acceleration: Vec<f64>,
    },
}

impl Pulse {
    /// The paper's ramp lifting the seat by `height` in `critical_time`.
    pub fn ramp(height: f64, critical_time: f64) -> Result<Pulse, Error> {
        let rate = crate::ejection::ramp_rate(height, critical_time)?;
        Ok(Pulse::Ramp {
            rate,
            duration: critical_time,
        })
    }

    /// A tabulated pulse; refused unless it has at least two finite samples, one acceleration
    /// per time, and times that increase strictly from t ≥ 0.
    pub fn table(time: Vec<f64>, acceleration: Vec<f64>) -> Result<Pulse, Error> {
        if time.len() != acceleration.len() || time.len() < 2 {
            return Err(Error::InvalidPulse(format!(
                "a pulse needs at least two samples with one acceleration per time, got {} times \
                 and {} accelerations",
                time.len(),
                acceleration.len()
            )));
        }
        if let Some(i) =
            (0..time.len()).find(|&i| !time[i].is_finite() || !acceleration[i].is_finite())
        {
            return Err(Error::InvalidPulse(format!(
                "sample {} is not finite",
                i + 1
            )));
        }
        if let Some(i) = (1..time.len()).find(|&i| time[i] <= time[i - 1]) {
            return Err(Error::InvalidPulse(format!(
                "times must increase strictly: sample {} at {:?} s follows {:?} s",
                i + 1,
                time[i],
                time[i - 1]
            )));
        }
        if time[0] < 0.0 {
            return Err(Error::InvalidPulse(format!(
                "the pulse starts at {:?} s, before t = 0",
                time[0]
            )));
        }
        Ok(Pulse::Table { time, acceleration })
    }

    /// Reads a CSV of time (s) and acceleration as the first two columns, with or without a
    /// header row; lines starting with `#` are comments.
    ///
    /// Whether the first row is a header is decided from its content: a row whose fields are
    /// all numbers is data, a row with no number among its first two fields is a header. Any
    /// other first row (one number beside a word, or a field count unlike the next row's) is
    /// ambiguous and refused, naming its line, rather than guessed at: a data row taken for a
    /// header would silently lose the first sample.
    pub fn from_csv(path: &Path, unit: AccelerationUnit) -> Result<Pulse, Error> {
        let bytes = std::fs::read(path)
            .map_err(|e| Error::Io(format!("cannot read pulse file {}: {e}", path.display())))?;
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .flexible(true)
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_reader(&bytes[..]);
        // The line of a record from its starting byte, counting comment lines (which the
        // reader's own count skips); a record's position can lie before comments it skipped.
        let line_at = |byte: u64| {
            let mut start = (byte as usize).min(bytes.len());
            loop {
                let rest = &bytes[start..];
                let end = rest.iter().position(|&b| b == b'\n');
                let text = rest[..end.unwrap_or(rest.len())].trim_ascii();
                match end {
                    Some(end) if text.is_empty() || text.starts_with(b"#") => start += end + 1,
                    _ => break,
                }
            }
            1 + bytes[..start].iter().filter(|&&b| b == b'\n').count() as u64
        };
        let scale = match unit {
            AccelerationUnit::MetresPerSecondSquared => 1.0,
            AccelerationUnit::StandardGravity => STANDARD_GRAVITY,
        };
        let line_of =
            |record: &csv::StringRecord| record.position().map_or(0, |p| line_at(p.byte()));
        let refuse = |line: u64, why: String| {
            Error::InvalidPulse(format!("{} line {line}: {why}", path.display()))
        };
        let mut records = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| {
                let line = e.position().map_or(0, |p| line_at(p.byte()));
                refuse(line, e.to_string())
            })?;
            records.push(record);
        }
        let is_number = |text: &str| text.parse::<f64>().is_ok();
        let mut data = &records[..];
        if let Some(first) = records.first() {
            let line = line_of(first);
            let numbers = first.iter().filter(|f| is_number(f)).count();
            let leading_numbers = first.iter().take(2).filter(|f| is_number(f)).count();
            let next_len = records.get(1).map(csv::StringRecord::len);
            if first.len() < 2 || next_len.is_some_and(|n| n != first.len()) {
                return Err(refuse(
                    line,
                    format!(
                        "the first row has {} field(s){}, so it is neither a header nor a \
                         sample of time and acceleration: give a header row of column names, \
                         or none",
                        first.len(),
                        next_len.map_or(String::new(), |n| format!(" and the next {n}"))
                    ),
                ));
            }
            if numbers == first.len() {
                // All numbers: the first sample.
            } else if leading_numbers == 0 {
                data = &records[1..];
            } else {
                return Err(refuse(
                    line,
                    format!(
                        "the first row `{}` mixes numbers and words, so it is neither a clear \
                         header nor a sample: write a header row of column names, or none",
                        first.iter().collect::<Vec<_>>().join(",")
                    ),
                ));
            }
        }
        let (mut time, mut acceleration) = (Vec::new(), Vec::new());
        for record in data {
            let line = line_of(record);
            let field = |i: usize, what: &str| -> Result<f64, Error> {
                let text = record
                    .get(i)
                    .ok_or_else(|| refuse(line, format!("no {what} column")))?;
                text.parse::<f64>()
                    .map_err(|_| refuse(line, format!("{what} `{text}` is not a number")))
            };
            time.push(field(0, "time")?);
            acceleration.push(field(1, "acceleration")? * scale);
        }
        Pulse::table(time, acceleration)
            .map_err(|e| Error::InvalidPulse(format!("{}: {e}", path.display())))
    }

    /// The pulse filtered with an SAE J211 CFC filter; a table must be uniformly sampled.
    pub fn filtered(&self, cfc: ChannelFrequencyClass) -> Result<Pulse, Error> {
        let Pulse::Table { time, acceleration } = self else {
            return Err(Error::InvalidPulse(
                "only a measured (tabulated) pulse can be filtered".into(),
            ));
        };
        let step = (time[time.len() - 1] - time[0]) / (time.len() - 1) as f64;
        if let Some(i) =
            (1..time.len()).find(|&i| ((time[i] - time[i - 1]) - step).abs() > 1e-6 * step)
        {
            return Err(Error::InvalidPulse(format!(
                "CFC filtering needs uniform sampling: interval {:?} s before sample {} differs from the mean {step:?} s",
                time[i] - time[i - 1],
                i + 1
            )));
        }
        let acceleration = cfc_filter(acceleration, step, cfc)?;
        Pulse::table(time.clone(), acceleration)
    }

    /// Times where a(t) has a kink or a jump: the integrator steps to them.
    pub fn breakpoints(&self) -> Vec<f64> {
        match self {
            Pulse::Ramp { duration, .. } => vec![0.0, *duration],
            Pulse::Table { time, .. } => time.clone(),
        }
    }

    /// a(t⁻): the limit from the left (the value at the end of a step ending at t).
    #[inline]
    pub fn left_value(&self, t: f64) -> f64 {
        match self {
            Pulse::Ramp { rate, duration } => {
                if t > 0.0 && t <= *duration {
                    rate * t
                } else {
                    0.0
                }
            }
            Pulse::Table { time, acceleration } => {
                if t <= time[0] || t > time[time.len() - 1] {
                    0.0
                } else {
                    interpolate(time, acceleration, t)
                }
            }
        }
    }

    /// a(t⁺): the limit from the right (the value at the start of a step starting at t).
    #[inline]
    pub fn right_value(&self, t: f64) -> f64 {
        match self {
            Pulse::Ramp { rate, duration } => {
                if t >= 0.0 && t < *duration {
                    rate * t
                } else {
                    0.0
                }
            }
            Pulse::Table { time, acceleration } => {
                if t < time[0] || t >= time[time.len() - 1] {
                    0.0
                } else {
                    interpolate(time, acceleration, t)
                }
            }
        }
    }

    /// The largest |a(t)| (m/s²): the pulse is linear between its breakpoints, so it is the
    /// largest of its limits there.
    pub fn peak_magnitude(&self) -> f64 {
        self.breakpoints()
            .into_iter()
            .flat_map(|t| [self.left_value(t), self.right_value(t)])
            .fold(0.0_f64, |m, a| m.max(a.abs()))
    }

    /// Time of the last non-zero part of the pulse.
    pub fn end_time(&self) -> f64 {
        match self {
            Pulse::Ramp { duration, .. } => *duration,
            Pulse::Table { time, .. } => time[time.len() - 1],
        }
    }
}

/// A stretch of time over which an input is linear: its length and its values at the ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// Length (s).
    pub h: f64,
    /// Value at the start (the right limit there).
    pub start: f64,
    /// Value at the end (the left limit there).
    pub end: f64,
}

/// A pulse sampled every `step` from t = 0: sample k is at k·step, counted from the start, so
/// that every whole interval is exactly `step` long and shares one discretisation; an interval
/// with breakpoints strictly inside it is split at them, so that the piecewise-linear input is
/// followed exactly.
#[derive(Debug, Clone)]
pub struct Sampling<'a> {
    pulse: &'a Pulse,
    step: f64,
    breakpoints: Vec<f64>,
    /// The first breakpoint not yet passed.
    next: usize,
}

impl<'a> Sampling<'a> {
    /// `pulse` every `step` (finite and positive).
    pub fn new(pulse: &'a Pulse, step: f64) -> Self {
        Self {
            pulse,
            step,
            breakpoints: pulse.breakpoints(),
            next: 0,
        }
    }

    /// The seat acceleration at sample `k` (the left limit, as a step ending there sees it).
    #[inline]
    pub fn at(&self, k: usize) -> f64 {
        self.pulse.left_value(k as f64 * self.step)
    }

    /// The pieces of the interval from sample `k` to `k + 1` into `pieces` (cleared first):
    /// one of exactly `step` unless breakpoints split it. Intervals are asked for in order.
    pub fn pieces(&mut self, k: usize, pieces: &mut Vec<Piece>) {
        pieces.clear();
        let (t0, t1) = (k as f64 * self.step, (k + 1) as f64 * self.step);
        let bounds = &self.breakpoints;
        while self.next < bounds.len() && bounds[self.next] <= t0 {
            self.next += 1;
        }
        if bounds.get(self.next).is_none_or(|&b| b >= t1) {
            pieces.push(Piece {
                h: self.step,
                ..self.piece(t0, t1)
            });
            return;
        }
        // Breakpoints closer than this to a sample are rounding hairs, not pulse features: a
        // few ulps of t (which outgrow a fixed fraction of the step late in a long run) plus a
        // small fraction of the step.
        let hair = 8.0 * f64::EPSILON * t1.abs() + 1e-9 * self.step;
        let mut t = t0;
        while self.next < bounds.len() && bounds[self.next] < t1 {
            let b = bounds[self.next];
            if b - t > hair && t1 - b > hair {
                pieces.push(self.piece(t, b));
                t = b;
            }
            self.next += 1;
        }
        let h = if t == t0 { self.step } else { t1 - t };
        pieces.push(Piece {
            h,
            ..self.piece(t, t1)
        });
    }

    #[inline]
    fn piece(&self, from: f64, to: f64) -> Piece {
        Piece {
            h: to - from,
            start: self.pulse.right_value(from),
            end: self.pulse.left_value(to),
        }
    }
}

fn interpolate(time: &[f64], value: &[f64], t: f64) -> f64 {
    let i = time.partition_point(|&s| s <= t).clamp(1, time.len() - 1);
    let w = (t - time[i - 1]) / (time[i] - time[i - 1]);
    value[i - 1] + w * (value[i] - value[i - 1])
}
