//! The levels' risks along a run: their loads at an instant (from the state, by the equations
//! of motion) and their running peak over levels and time, located inside each step.

use macro_rules_attribute::apply;

use crate::Error;
use crate::hermite::hermite_max;
use crate::subject::{BODY_COUNT, DISC_COUNT, Subject};

/// The disc levels' risks and their time derivatives at one instant, unclamped: each disc
/// force (compression positive) times the reciprocal of its level's strength, negative in
/// tension.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevelLoads {
    /// Force over strength, per level.
    pub value: [f64; DISC_COUNT],
    /// Its rate (1/s).
    pub rate: [f64; DISC_COUNT],
}

impl LevelLoads {
    /// Every level unloaded and at rest.
    pub const ZERO: Self = Self {
        value: [0.0; DISC_COUNT],
        rate: [0.0; DISC_COUNT],
    };
}

/// A model's constants for its [`LevelLoads`], computed once, for the evaluation every step
/// makes.
///
/// Each disc force is k (c + β ċ) and its rate k (ċ + β c̈), c̈ from the bodies' accelerations
/// m ẍ = F_below − F_above − α m ẋ − m u: the equations of motion, from the disc forces just
/// computed, with no matrix product.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadKernel {
    stiffness: [f64; DISC_COUNT],
    inverse_strength: [f64; DISC_COUNT],
    /// k / strength, for the rates.
    stiffness_over_strength: [f64; DISC_COUNT],
    inverse_mass: [f64; BODY_COUNT],
    alpha: f64,
    beta: f64,
}

impl LoadKernel {
    /// The kernel of `subject` with its levels' strengths given as reciprocals (1/N).
    pub fn new(subject: &Subject, inverse_strength: &[f64; DISC_COUNT]) -> Self {
        Self {
            stiffness: subject.stiffnesses,
            inverse_strength: *inverse_strength,
            stiffness_over_strength: std::array::from_fn(|j| {
                subject.stiffnesses[j] * inverse_strength[j]
            }),
            inverse_mass: subject.masses.map(|m| 1.0 / m),
            alpha: subject.alpha,
            beta: subject.beta,
        }
    }

    /// The loads at displacements `x` and velocities `v` relative to the seat (of every moving
    /// body: all of them, or all but the pelvis when it is strapped to the seat), under the
    /// excitation `u` (seat acceleration plus gravity), with `support` the force from below on
    /// the pelvis (the cushion's; `None` for the rigid seat, whose pelvis moves with it) and
    /// `frame` the velocity the αM term damps against when not the seat's
    /// ([`crate::contact::free_damping_frame`]).
    ///
    /// The values are the disc forces times the reciprocal strengths, in the order the outputs
    /// compute them, so that a level's risk output never exceeds the peak taken from them.
    pub fn loads(
        &self,
        x: &[f64],
        v: &[f64],
        u: f64,
        support: Option<f64>,
        frame: Option<f64>,
    ) -> LevelLoads {
        // Fixed-size copies (the pelvis at rest on the rigid seat): loops without bounds checks.
        let (mut position, mut velocity) = ([0.0; BODY_COUNT], [0.0; BODY_COUNT]);
        let moving = x.len().min(v.len()).min(BODY_COUNT);
        position[..moving].copy_from_slice(&x[..moving]);
        velocity[..moving].copy_from_slice(&v[..moving]);
        let mut loads = LevelLoads::ZERO;
        self.loads_into(&position, &velocity, u, support, frame, &mut loads);
        loads
    }

    /// `loads`, taken under the excitation `from`, at the same state under `to`: the values
    /// do not change, and the rates only where a body is held to the seat. Every free body's
    /// acceleration changes by `from − to`, which cancels between neighbours, but the pelvis
    /// strapped to the rigid seat (`rigid`) keeps its acceleration 0, so the lowest level's
    /// compression acceleration changes by `to − from`.
    pub fn shifted(&self, loads: &LevelLoads, from: f64, to: f64, rigid: bool) -> LevelLoads {
        let mut shifted = *loads;
        if rigid {
            let j = DISC_COUNT - 1;
            shifted.rate[j] += (to - from) * self.beta * self.stiffness_over_strength[j];
        }
        shifted
    }

    /// The loads at a step's start under the excitation `u`: `last`, the loads the last step
    /// ended on with their excitation's bits, where the input did not jump; those
    /// [`Self::shifted`] to `u` where it did; else (no last step) `at_state()`, written into
    /// `scratch` as a shifted one is.
    pub fn start_loads<'a>(
        &self,
        last: Option<(u64, &'a LevelLoads)>,
        u: f64,
        rigid: bool,
        scratch: &'a mut LevelLoads,
        at_state: impl FnOnce() -> LevelLoads,
    ) -> &'a LevelLoads {
        match last {
            Some((bits, loads)) if bits == u.to_bits() => loads,
            Some((bits, loads)) => {
                *scratch = self.shifted(loads, f64::from_bits(bits), u, rigid);
                scratch
            }
            None => {
                *scratch = at_state();
                scratch
            }
        }
    }

    /// [`Self::loads`] at every body's (x, ẋ) (the pelvis 0 when it is strapped to the seat),
    /// written in place.
    pub fn loads_into(
        &self,
        position: &[f64; BODY_COUNT],
        velocity: &[f64; BODY_COUNT],
        u: f64,
        support: Option<f64>,
        frame: Option<f64>,
        loads: &mut LevelLoads,
    ) {
        level_loads(self, position, velocity, u, support, frame, loads);
    }
}

/// [`LoadKernel::loads`] on every body's (x, ẋ); its sums and products round once each, in
/// one order, so that every clone gives the same bits.
#[apply(crate::lanes::unfused_targets!)]
fn level_loads(
    kernel: &LoadKernel,
    position: &[f64; BODY_COUNT],
    velocity: &[f64; BODY_COUNT],
    u: f64,
    support: Option<f64>,
    frame: Option<f64>,
    loads: &mut LevelLoads,
) {
    const LAST: usize = BODY_COUNT - 1;
    let (alpha, beta) = (kernel.alpha, kernel.beta);
    // Airborne, αM damps against the centre of mass: α·v̄ back on every body.
    let u = u - frame.map_or(0.0, |f| alpha * f);
    let mut rate = [0.0; DISC_COUNT];
    let mut force = [0.0; DISC_COUNT];
    for j in 0..DISC_COUNT {
        rate[j] = velocity[j + 1] - velocity[j];
        force[j] = (position[j + 1] - position[j] + rate[j] * beta) * kernel.stiffness[j];
    }
    let mut acceleration = [0.0; BODY_COUNT];
    acceleration[0] = force[0] * kernel.inverse_mass[0] - alpha * velocity[0] - u;
    for i in 1..DISC_COUNT {
        acceleration[i] =
            (force[i] - force[i - 1]) * kernel.inverse_mass[i] - alpha * velocity[i] - u;
    }
    acceleration[LAST] = match support {
        Some(below) => {
            (below - force[DISC_COUNT - 1]) * kernel.inverse_mass[LAST] - alpha * velocity[LAST] - u
        }
        None => 0.0,
    };
    for j in 0..DISC_COUNT {
        let compression_acceleration = acceleration[j + 1] - acceleration[j];
        loads.value[j] = force[j] * kernel.inverse_strength[j];
        loads.rate[j] =
            (rate[j] + compression_acceleration * beta) * kernel.stiffness_over_strength[j];
    }
}

/// Longest piece (s) a step that needs states inside is cut into: the peak over each piece is
/// then located on its own interpolant, whose error after an input jump (the fast transient
/// over a piece of a tenth of a millisecond) is of order 10⁻⁸ of the peak.
pub const REFINED_PIECE: f64 = 1e-4;

/// Most pieces a step is cut into for the risks' peak.
pub const MAX_PIECES: usize = 64;

/// Most pieces a step longer than the motion's trusted span is cut into (bounded work: a 1 s
/// step on a rigid bottoming pan, k_bottom = 10⁹ N/m, needs about 6·10⁴).
pub const MAX_FAST_PIECES: usize = 1 << 16;

/// The running maximum of the levels' risks and the level that set it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RiskPeak {
    /// Largest risk so far (0 before any level is in compression).
    pub max: f64,
    /// The level that set it, if any.
    pub level: Option<usize>,
}

/// How far (relative) an interpolant must turn above its ends for the step to be taken in
/// pieces: far above rounding, so that a level at rest (its rates rounding noise, its value the
/// peak) is not replayed step after step, and far below any error that matters.
const TURN: f64 = 1e-10;

/// (4/27)·h·(|ẏ₀| + |ẏ₁|) bounds how far a cubic Hermite interpolant rises above its larger
/// end over a step of h.
const RISE: f64 = 4.0 / 27.0;

impl RiskPeak {
    /// The peak of the risks at one instant (their positive parts).
    pub fn at(loads: &LevelLoads) -> Self {
        let mut peak = Self {
            max: 0.0,
            level: None,
        };
        for (j, &value) in loads.value.iter().enumerate() {
            if value > peak.max {
                peak = Self {
                    max: value,
                    level: Some(j),
                };
            }
        }
        peak
    }

    /// How many equal pieces a step of `h` is cut into when it needs states inside: a power of
    /// two making each at most [`REFINED_PIECE`], at most [`MAX_PIECES`] (longer pieces beyond
    /// steps of 6.4 ms). A step longer than `trusted` (see `track_risk`) is cut finer, into
    /// pieces of at most `trusted`/8, up to [`MAX_FAST_PIECES`].
    pub fn pieces(h: f64, trusted: f64) -> usize {
        let wanted = (h / REFINED_PIECE).ceil();
        let slow = if wanted >= MAX_PIECES as f64 {
            MAX_PIECES
        } else {
            (wanted.max(1.0) as usize).next_power_of_two()
        };
        if h <= trusted {
            return slow;
        }
        let fast = (8.0 * h / trusted).ceil();
        if fast >= MAX_FAST_PIECES as f64 {
            MAX_FAST_PIECES
        } else {
            slow.max((fast as usize).next_power_of_two())
        }
    }

    /// Raises the peak to the largest risk over a step of `h` from `start` to `end`, from their
    /// values and exact rates, with `previous` the loads the last step ended on (`None` after a
    /// state was set or reset); or, when the step's ends cannot tell its peak, returns `false`
    /// and leaves the peak as it was, for [`Self::advance`] over pieces of the step.
    ///
    /// A level is examined inside the step only when the bound max(y₀, y₁) + (4/27)·h·(|ẏ₀| +
    /// |ẏ₁|) on its cubic Hermite interpolant can exceed the peak so far, so that most steps
    /// cost one pass over the ends. The ends cannot tell the peak in two cases:
    ///
    /// - The interpolant turns inside the step above both ends (by more than 10⁻¹⁰ of its
    ///   peak) and the peak so far: its peak is then only as good as the interpolant, poor where
    ///   the motion is not smooth inside the step (a contact switch).
    /// - The input jumped at the step's start. That excites the chain's fast overdamped modes
    ///   (time constants of about 1/(β ω²), 0.1 ms for the paper's subject), which a cubic over
    ///   the whole step cannot follow: the level's rate jumps from `previous`, then relaxes
    ///   within about [`REFINED_PIECE`], and the peak the transient can hide is about that jump
    ///   times that time. It matters when it could raise the peak by more than 10⁻⁶ of it and
    ///   the level's rate, before the jump, after it or at the end, changes sign: a level
    ///   whose rate keeps its sign rises (or falls) through the step, with its peak at an end.
    pub fn advance_from_ends(
        &mut self,
        h: f64,
        start: &LevelLoads,
        end: &LevelLoads,
        previous: Option<&LevelLoads>,
    ) -> bool {
        let before = *self;
        let slow_rates = previous.map_or(&start.rate, |p| &p.rate);
        let piece = REFINED_PIECE.min(h);
        // A pass without branches over every level, a second over the few it leaves.
        let mut bound = [0.0; DISC_COUNT];
        peak_bounds(h, start, end, slow_rates, &mut bound);
        for j in 0..DISC_COUNT {
            if bound[j] <= self.max {
                continue;
            }
            let (y0, y1) = (start.value[j], end.value[j]);
            let (d0, d1, slow) = (start.rate[j], end.rate[j], slow_rates[j]);
            let hidden = (d0 - slow).abs() * piece;
            let high = y0.max(y1);
            let jumped = hidden > 1e-6 * self.max.max(high);
            let peak = if jumped {
                let monotone = (d0 >= 0.0 && slow >= 0.0 && d1 >= 0.0)
                    || (d0 <= 0.0 && slow <= 0.0 && d1 <= 0.0);
                // The slow motion's interpolant, from the rate before the jump.
                if !monotone && hermite_max(y0, slow, y1, d1, h) + hidden > self.max {
                    *self = before;
                    return false;
                }
                high
            } else {
                let peak = hermite_max(y0, d0, y1, d1, h);
                if peak > self.max && peak - high > TURN * peak {
                    *self = before;
                    return false;
                }
                peak
            };
            if peak > self.max {
                *self = Self {
                    max: peak,
                    level: Some(j),
                };
            }
        }
        true
    }

    /// Raises the peak to the largest risk over a step of `h` from `start` to `end`, located
    /// inside the step on the cubic Hermite interpolant of each level's risk through its values
    /// and exact rates at the ends (see [`hermite_max`] for its error), for a level whose bound
    /// (as in [`Self::advance_from_ends`]) exceeds the peak so far. On a tie the earlier peak
    /// (and then the upper level) is kept.
    pub fn advance(&mut self, h: f64, start: &LevelLoads, end: &LevelLoads) {
        for j in 0..DISC_COUNT {
            let (y0, y1) = (start.value[j], end.value[j]);
            let (d0, d1) = (start.rate[j], end.rate[j]);
            if y0.max(y1) + RISE * h * (d0.abs() + d1.abs()) > self.max {
                let peak = hermite_max(y0, d0, y1, d1, h);
                if peak > self.max {
                    *self = Self {
                        max: peak,
                        level: Some(j),
                    };
                }
            }
        }
    }
}

/// Each level's bound on its risk over a step of `h` from `start` to `end` after rates
/// `slow` ([`RiskPeak::advance_from_ends`]), without branches: a loop over all the levels that
/// vectorises.
#[apply(crate::lanes::unfused_targets!)]
fn peak_bounds(
    h: f64,
    start: &LevelLoads,
    end: &LevelLoads,
    slow: &[f64; DISC_COUNT],
    bound: &mut [f64; DISC_COUNT],
) {
    let piece = REFINED_PIECE.min(h);
    for j in 0..DISC_COUNT {
        let (d0, d1) = (start.rate[j], end.rate[j]);
        bound[j] = start.value[j].max(end.value[j])
            + RISE * h * (d0.abs() + d1.abs())
            + (d0 - slow[j]).abs() * piece;
    }
}

/// Raises `risk` to the peak of the levels' risks over a step of `h`, from the levels' `loads`
/// at its ends: from the ends alone where they tell it ([`RiskPeak::advance_from_ends`]), else
/// over the pieces whose inner loads `inside(pieces, between)` gives (a piece that cannot be
/// taken leaves the whole step's interpolant). `previous` are the loads the last step ended on;
/// `between` is scratch for the loads inside.
///
/// `trusted` is the longest step whose ends can tell its peak: the span of the motion's
/// fastest oscillation, 1/ω (`f64::INFINITY` where the ends' screen of
/// [`RiskPeak::advance_from_ends`] covers every motion, as on the chain's own modes). A longer
/// step is always located on pieces of at most `trusted`/8, over which the cubic Hermite
/// interpolant follows an oscillation at ω to (1/8)⁴/384 ≈ 6·10⁻⁷ of its amplitude: over a step
/// of several periods the ends' values and rates say nothing of the peaks between them.
pub(crate) fn track_risk(
    risk: &mut RiskPeak,
    h: f64,
    trusted: f64,
    loads: (&LevelLoads, &LevelLoads),
    previous: Option<&LevelLoads>,
    between: &mut Vec<LevelLoads>,
    inside: impl FnOnce(usize, &mut Vec<LevelLoads>) -> Result<(), Error>,
) {
    let (start, end) = loads;
    if h <= trusted && risk.advance_from_ends(h, start, end, previous) {
        return;
    }
    between.clear();
    if inside(RiskPeak::pieces(h, trusted), between).is_err() || between.is_empty() {
        risk.advance(h, start, end);
        return;
    }
    let piece = h / (between.len() + 1) as f64;
    let mut from = start;
    for loads in between.iter().chain([end]) {
        risk.advance(piece, from, loads);
        from = loads;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Loads of every level at `value` with the rates `rate`.
    fn loads(value: f64, rate: [f64; DISC_COUNT]) -> LevelLoads {
        LevelLoads {
            value: [value; DISC_COUNT],
            rate,
        }
    }

    #[test]
    fn a_spine_at_rest_is_decided_from_the_ends_and_a_real_turn_is_not() {
        // At rest on the cushion: the values are the static peak, the rates rounding noise of
        // either sign (a cubic through them turns 10⁻¹⁷ above its ends). Replaying such a step
        // in pieces, step after step, made a resting Simulation 14× slower.
        let noise = std::array::from_fn(|j| if j % 2 == 0 { 3e-13 } else { -2e-13 });
        let mut peak = RiskPeak {
            max: 0.4,
            level: Some(3),
        };
        let (start, end) = (loads(0.4, noise), loads(0.4, noise.map(|r| -r)));
        assert!(peak.advance_from_ends(1e-3, &start, &end, Some(&start)));
        assert!((peak.max - 0.4).abs() < 1e-15, "{:?}", peak.max);
        // A level that rises and falls inside the step (rates ±10/s, a turn of 2.5·10⁻³ over
        // 1 ms) is taken in pieces.
        let (start, end) = (
            loads(0.4, [10.0; DISC_COUNT]),
            loads(0.4, [-10.0; DISC_COUNT]),
        );
        let before = peak;
        assert!(!peak.advance_from_ends(1e-3, &start, &end, Some(&start)));
        assert_eq!(peak, before, "left as it was for the pieces");
    }
}
