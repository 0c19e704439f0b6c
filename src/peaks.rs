//! The largest and smallest value of every output over a run: what a design study keeps of an
//! ejection when it asks for no history.
//!
//! Runs of one model on its uncoupled modes (the rigid seat) are stepped side by side,
//! [`LANES`] at a time (see [`crate::lanes`]): each lane gives the bits its run gives alone,
//! which a run alone computes through [`Simulation::advance_continuing`]. Other models run one
//! after another.

use macro_rules_attribute::apply;

use crate::dri::{self, DriModel, dri_of};
use crate::fracture::spinal_injury_probability;
use crate::lanes::{LANES, Lanes, Real, each_index};
use crate::modal::{ModalLanes, ModalState};
use crate::outputs::{OutputsOf, chain_outputs_of, level_output};
use crate::parameter::Parameter;
use crate::pulse::{Piece, Sampling};
use crate::risk::{LevelLoads, LoadKernel, MAX_PIECES, RiskPeak, track_risk};
use crate::simulation::{modal_states_inside, sample_count};
use crate::subject::{BODY_COUNT, DISC_COUNT, Subject};
use crate::{Cushion, Error, Outputs, Pulse, Quantity, Simulation, State};

/// The largest and smallest sample of every output of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Peaks {
    /// The largest sample of each output.
    pub max: Outputs,
    /// The smallest sample of each output.
    pub min: Outputs,
}

impl Peaks {
    /// The peaks of `quantities`, in their order: (largest, smallest).
    pub fn of(&self, quantities: &[Quantity]) -> (Vec<f64>, Vec<f64>) {
        let max = quantities.iter().map(|&q| self.max.get(q)).collect();
        let min = quantities.iter().map(|&q| self.min.get(q)).collect();
        (max, min)
    }
}

/// Fewer runs than this are not worth the lanes they would leave empty: a run alone costs
/// about as much as 1.8 lanes of a block (`python3 benches/sweep.py`), so from 5 runs a block
/// of 8 lanes is the cheaper.
const SIDE_BY_SIDE_FROM: usize = 5;

/// The peaks of the outputs of `simulation`'s model under each of `pulses`, from the initial
/// state, sampled every `step` to `stop_time` as [`Simulation::run`] samples them; each run
/// gives the same bits alone or beside others. `simulation` is left reset, its discretisations
/// cached.
pub fn peaks_of_runs(
    simulation: &mut Simulation,
    pulses: &[Pulse],
    stop_time: f64,
    step: f64,
) -> Result<Vec<Peaks>, Error> {
    let samples = sample_count(stop_time, step)?;
    let mut all = Vec::with_capacity(pulses.len());
    let uncoupled =
        simulation.model().options().cushion.is_none() && simulation.model_and_modes().is_some();
    for block in pulses.chunks(LANES) {
        if uncoupled && block.len() >= SIDE_BY_SIDE_FROM {
            all.extend(runs_side_by_side(simulation, block, samples, step)?);
        } else {
            for pulse in block {
                all.push(one_run(simulation, pulse, samples, step)?);
            }
        }
    }
    simulation.reset();
    Ok(all)
}

/// One run through the simulation's own steps.
fn one_run(
    simulation: &mut Simulation,
    pulse: &Pulse,
    samples: usize,
    step: f64,
) -> Result<Peaks, Error> {
    let (mut max, mut min) = (
        Outputs::splat(f64::NEG_INFINITY),
        Outputs::splat(f64::INFINITY),
    );
    let mut sample = Outputs::zeros();
    simulation.each_sample(pulse, samples, step, |sim, _, a| {
        sim.outputs_into(a, &mut sample.slots());
        extend(&mut max, &mut min, &sample);
    })?;
    Ok(Peaks { max, min })
}

/// Up to [`LANES`] runs in the lanes of one modal state; the lanes past `pulses` repeat its
/// last run and are dropped. The operations of each lane are those of [`one_run`]: the same
/// pieces, the same modal steps (a lane split by a breakpoint steps through its pieces alone),
/// the same DRI model and outputs.
fn runs_side_by_side(
    simulation: &mut Simulation,
    pulses: &[Pulse],
    samples: usize,
    step: f64,
) -> Result<Vec<Peaks>, Error> {
    // The input's range, checked once for the whole run instead of at every step.
    for pulse in pulses {
        let peak = pulse.peak_magnitude();
        Parameter::SeatAcceleration.check(peak)?;
    }
    simulation.reset();
    let start = simulation.state().clone();
    let Some((model, modes)) = simulation.model_and_modes() else {
        unreachable!("checked by the caller")
    };
    let Some(mut state) = modes.lanes_at(&start.x, &start.v) else {
        unreachable!("checked by the caller: no cushion")
    };
    let (subject, cushion, g) = (
        model.subject(),
        model.options().cushion,
        model.options().gravity,
    );
    let mut samplings: [Sampling; LANES] =
        std::array::from_fn(|l| Sampling::new(&pulses[l.min(pulses.len() - 1)], step));
    let mut dri_models: [DriModel; LANES] = Default::default();
    let mut whole_steps = DriModel::default();
    let mut dri = [start.dri; LANES];
    let mut dri_max = [start.dri_max; LANES];
    let mut pieces: [Vec<Piece>; LANES] = Default::default();
    let mut split: [Vec<Piece>; LANES] = Default::default();
    // The risks' running maxima, stepped lane by lane as a run alone steps them: from the
    // levels' loads at each piece's ends (those of the last piece's end kept for the next).
    let inverse = model.inverse_strengths();
    let kernel = LoadKernel::new(subject, inverse);
    let n = model.dof();
    let lane_loads = |x: &[Lanes; BODY_COUNT], v: &[Lanes; BODY_COUNT], l: usize, u: f64| {
        // The padding past the moving bodies is 0, as the kernel takes it.
        let position: [f64; BODY_COUNT] = std::array::from_fn(|i| x[i].0[l]);
        let velocity: [f64; BODY_COUNT] = std::array::from_fn(|i| v[i].0[l]);
        let mut loads = LevelLoads::ZERO;
        kernel.loads_into(&position, &velocity, u, None, None, &mut loads);
        loads
    };
    let mut risk = [RiskPeak {
        max: start.risk_max,
        level: start.risk_level,
    }; LANES];
    let mut last_loads: [Option<(u64, LevelLoads)>; LANES] = [None; LANES];
    let mut between = Vec::with_capacity(MAX_PIECES);
    // Where a lane's start loads are shifted or computed (kept by reference otherwise).
    let mut scratch = LevelLoads::ZERO;
    let lane_state = |x: &[Lanes; BODY_COUNT], v: &[Lanes; BODY_COUNT], l: usize| {
        let x: [f64; BODY_COUNT] = std::array::from_fn(|i| x[i].0[l]);
        let v: [f64; BODY_COUNT] = std::array::from_fn(|i| v[i].0[l]);
        (x, v)
    };
    let padded = |values: &[f64]| -> [f64; BODY_COUNT] {
        std::array::from_fn(|i| values.get(i).copied().unwrap_or(0.0))
    };
    let (start_x, start_v) = (padded(&start.x), padded(&start.v));
    let mut injury = [(start.dri_max, spinal_injury_probability(start.dri_max)); LANES];
    let mut alone = ModalState::zeros(n);
    let (mut max, mut min) = (
        OutputsOf::splat(Lanes::splat(f64::NEG_INFINITY)),
        OutputsOf::splat(Lanes::splat(f64::INFINITY)),
    );
    let mut track = |state: &ModalLanes,
                     a: Lanes,
                     dri: &[[f64; 2]; LANES],
                     dri_max: &[f64; LANES],
                     risk: &[RiskPeak; LANES],
                     injury: &[(f64, f64); LANES]| {
        let (x, v) = state.bodies();
        let dri = Lanes(std::array::from_fn(|l| dri_of(dri[l][0])));
        let sample = Sample {
            x,
            v,
            a,
            dri,
            dri_max: Lanes(*dri_max),
            risk_max: Lanes(std::array::from_fn(|l| risk[l].max)),
            risk_level: Lanes(std::array::from_fn(|l| level_output(risk[l].level))),
            dri_injury_probability: Lanes(std::array::from_fn(|l| injury[l].1)),
        };
        track_lanes(subject, cushion, inverse, g, &sample, &mut max, &mut min);
    };
    let at_start = Lanes(std::array::from_fn(|l| samplings[l].at(0)));
    track(&state, at_start, &dri, &dri_max, &risk, &injury);
    for k in 0..samples {
        let (mut u_start, mut u_end) = (Lanes::splat(0.0), Lanes::splat(0.0));
        let (mut a_start, mut a_end) = ([0.0; LANES], [0.0; LANES]);
        let mut whole = [false; LANES];
        let mut step_peaks = [f64::NEG_INFINITY; LANES];
        for l in 0..LANES {
            samplings[l].pieces(k, &mut pieces[l]);
            split[l].clear();
            if let [only] = pieces[l][..] {
                whole[l] = true;
                (a_start[l], a_end[l]) = (only.start, only.end);
                u_start.0[l] = only.start + g;
                u_end.0[l] = only.end + g;
            } else {
                for piece in &pieces[l] {
                    let peak = dri_models[l].advance(&mut dri[l], piece.h, piece.start, piece.end);
                    step_peaks[l] = step_peaks[l].max(peak);
                }
                split[l].extend(pieces[l].iter().map(|p| Piece {
                    h: p.h,
                    start: p.start + g,
                    end: p.end + g,
                }));
            }
        }
        dri::advance_lanes(
            &mut whole_steps,
            &mut dri_models,
            &mut dri,
            step,
            &a_start,
            &a_end,
            &whole,
            &mut step_peaks,
        );
        for l in 0..LANES {
            dri_max[l] = dri_max[l].max(step_peaks[l]);
            if injury[l].0.to_bits() != dri_max[l].to_bits() {
                injury[l] = (dri_max[l], spinal_injury_probability(dri_max[l]));
            }
        }
        // A lane split by a breakpoint: its pieces through the modes alone, for the states
        // between them (the lanes' step below gives the same end).
        for l in (0..LANES).filter(|&l| !split[l].is_empty()) {
            let (q, qd) = state.lane_modes(l, n);
            modes.restore(&q, &qd, &mut alone);
            let u = split[l][0].start;
            let mut from = *lane_start_loads(&kernel, &last_loads[l], u, &mut scratch, &start);
            let (mut x0, mut v0) = if k == 0 {
                (start_x, start_v)
            } else {
                let (x, v) = state.bodies();
                lane_state(x, v, l)
            };
            let mut previous = last_loads[l].map(|(_, loads)| loads);
            for (p, piece) in split[l].iter().enumerate() {
                // A later piece starts where the last ended, from its loads unless the input
                // jumps there (as a run alone reuses them).
                let before = if p > 0 {
                    split[l][p - 1].end
                } else {
                    piece.start
                };
                if before.to_bits() != piece.start.to_bits() {
                    from = kernel.shifted(&from, before, piece.start, true);
                }
                modes.advance(&mut alone, piece.h, piece.start, piece.end)?;
                let to = kernel.loads(alone.x(), alone.v(), piece.end, None, None);
                track_risk(
                    &mut risk[l],
                    piece.h,
                    f64::INFINITY,
                    (&from, &to),
                    previous.as_ref(),
                    &mut between,
                    |pieces, inside| {
                        modal_states_inside(
                            (model, &kernel),
                            modes,
                            (&x0[..n], &v0[..n]),
                            piece.h,
                            (piece.start, piece.end),
                            pieces,
                            inside,
                        )
                    },
                );
                previous = Some(to);
                from = to;
                x0[..n].copy_from_slice(alone.x());
                v0[..n].copy_from_slice(alone.v());
            }
            last_loads[l] = Some((split[l][split[l].len() - 1].end.to_bits(), from));
        }
        modes.advance_lanes(&mut state, step, u_start, u_end, &split)?;
        for l in (0..LANES).filter(|&l| split[l].is_empty()) {
            let (x, v) = state.bodies();
            let (u0, u1) = (u_start.0[l], u_end.0[l]);
            let from = lane_start_loads(&kernel, &last_loads[l], u0, &mut scratch, &start);
            let to = lane_loads(x, v, l, u1);
            let h = pieces[l][0].h;
            track_risk(
                &mut risk[l],
                h,
                f64::INFINITY,
                (from, &to),
                last_loads[l].as_ref().map(|(_, loads)| loads),
                &mut between,
                |pieces, inside| {
                    // The lane's state at the step's start, gathered only when needed.
                    let (x0, v0) = if k == 0 {
                        (start_x, start_v)
                    } else {
                        let (x, v) = state.bodies_before();
                        lane_state(x, v, l)
                    };
                    modal_states_inside(
                        (model, &kernel),
                        modes,
                        (&x0[..n], &v0[..n]),
                        h,
                        (u0, u1),
                        pieces,
                        inside,
                    )
                },
            );
            last_loads[l] = Some((u1.to_bits(), to));
        }
        // The seat acceleration at the sample: the end of each lane's last piece.
        let at_sample = Lanes(std::array::from_fn(|l| pieces[l][pieces[l].len() - 1].end));
        track(&state, at_sample, &dri, &dri_max, &risk, &injury);
    }
    // A non-finite value stays non-finite through every later step (and a non-finite DRI peak
    // comes from a non-finite DRI state): one check at the end catches what a check on every
    // step would.
    if !state.all_finite() {
        return Err(Error::Numerical(
            "the step would give a non-finite state".into(),
        ));
    }
    if !dri.iter().flatten().chain(&dri_max).all(|d| d.is_finite()) {
        return Err(Error::Numerical(
            "the step would give a non-finite DRI state".into(),
        ));
    }
    Ok((0..pulses.len())
        .map(|l| Peaks {
            max: max.map(|x| x.0[l]),
            min: min.map(|x| x.0[l]),
        })
        .collect())
}

/// The levels' loads at a lane's start under `u`, as a run alone takes them
/// ([`LoadKernel::start_loads`]): from those its last step ended on (`last`), or from the run's
/// `start` state before its first step.
fn lane_start_loads<'a>(
    kernel: &LoadKernel,
    last: &'a Option<(u64, LevelLoads)>,
    u: f64,
    scratch: &'a mut LevelLoads,
    start: &State,
) -> &'a LevelLoads {
    let last = last.as_ref().map(|(bits, loads)| (*bits, loads));
    kernel.start_loads(last, u, true, scratch, || {
        kernel.loads(&start.x, &start.v, u, None, None)
    })
}

/// Raises `max` and lowers `min` to `y`, output by output.
#[apply(crate::lanes::unfused_targets!)]
fn extend(max: &mut Outputs, min: &mut Outputs, y: &Outputs) {
    extend_of(max, min, y);
}

/// The state of runs side by side at one sample, and what their outputs need besides.
struct Sample<'a> {
    x: &'a [Lanes; BODY_COUNT],
    v: &'a [Lanes; BODY_COUNT],
    a: Lanes,
    dri: Lanes,
    dri_max: Lanes,
    risk_max: Lanes,
    risk_level: Lanes,
    dri_injury_probability: Lanes,
}

/// Raises `max` and lowers `min` to the outputs of runs side by side at `sample`: the chain's
/// outputs and the peaks in one pass, the outputs never leaving the kernel.
#[apply(crate::lanes::unfused_targets!)]
fn track_lanes(
    subject: &Subject,
    cushion: Option<Cushion>,
    inverse_strength: &[f64; DISC_COUNT],
    g: f64,
    sample: &Sample,
    max: &mut OutputsOf<Lanes>,
    min: &mut OutputsOf<Lanes>,
) {
    let mut outputs = OutputsOf::splat(Lanes::splat(0.0));
    chain_outputs_of(
        subject,
        cushion,
        None,
        None,
        inverse_strength,
        sample.x,
        sample.v,
        sample.a,
        g,
        &mut outputs.slots(),
    );
    outputs.dri = sample.dri;
    outputs.dri_max = sample.dri_max;
    outputs.risk_max = sample.risk_max;
    outputs.risk_level = sample.risk_level;
    outputs.dri_injury_probability = sample.dri_injury_probability;
    extend_of(max, min, &outputs);
}

/// [`extend`] of one run or several: fixed-length loops over the output arrays, a few vector
/// instructions each.
#[inline(always)]
fn extend_of<T: Real>(max: &mut OutputsOf<T>, min: &mut OutputsOf<T>, y: &OutputsOf<T>) {
    #[inline(always)]
    fn each<T: Real, const N: usize>(max: &mut [T; N], min: &mut [T; N], y: &[T; N]) {
        each_index!(T, N, |i| {
            max[i] = y[i].raise_to(max[i]);
            min[i] = y[i].lower_to(min[i]);
        });
    }
    each(&mut max.compression, &mut min.compression, &y.compression);
    each(&mut max.disc_force, &mut min.disc_force, &y.disc_force);
    each(&mut max.body_force, &mut min.body_force, &y.body_force);
    each(&mut max.risk, &mut min.risk, &y.risk);
    let scalars = |o: &OutputsOf<T>| {
        [
            o.seat_force,
            o.head_acceleration,
            o.dri,
            o.dri_max,
            o.cushion_compression,
            o.cushion_force,
            o.risk_max,
            o.risk_level,
            o.dri_injury_probability,
        ]
    };
    let (mut hi, mut lo) = (scalars(max), scalars(min));
    each(&mut hi, &mut lo, &scalars(y));
    for (o, s) in [(&mut *max, hi), (&mut *min, lo)] {
        [
            o.seat_force,
            o.head_acceleration,
            o.dri,
            o.dri_max,
            o.cushion_compression,
            o.cushion_force,
            o.risk_max,
            o.risk_level,
            o.dri_injury_probability,
        ] = s;
    }
}
