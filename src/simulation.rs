//! Stepping the model through time: the interface both the CLI and the FMU drive.

use nalgebra::DVector;

use crate::Error;
use crate::contact::{self, ContactIntegrator, Regime};
use crate::dri::DriModel;
use crate::fracture::spinal_injury_probability;
use crate::levels::{BODY_COUNT, DISC_COUNT};
use crate::lti::ExactIntegrator;
use crate::modal::{ModalIntegrator, ModalState};
use crate::model::SpineModel;
use crate::newmark::{NewmarkIntegrator, NewmarkParameters, substep_count};
use crate::outputs::{OutputSlots, Outputs, Running};
use crate::parameter::Parameter;
use crate::pulse::{Pulse, Sampling};
use crate::risk::{LevelLoads, LoadKernel, MAX_PIECES, RiskPeak, track_risk};

/// How the spine's equations are integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Solver {
    /// Exact for a piecewise-linear input, in modal coordinates: uncoupled 2×2 steps on the
    /// rigid seat (Rayleigh damping), one dense exponential in energy coordinates with a cushion.
    Exact,
    /// The exact solution through the dense matrix exponential of the physical state space (the
    /// reference the modal step is checked against; less accurate for the stiffest subjects).
    ExactDense,
    /// Newmark-β, sub-stepped so no internal step exceeds `max_step` (s): on the rigid seat on
    /// each uncoupled mode (the same scheme, since Newmark commutes with the modal
    /// transformation), with a cushion on the chain.
    Newmark {
        /// Newmark's γ and β.
        parameters: NewmarkParameters,
        /// Largest internal step (s); a longer step is split into equal sub-steps.
        max_step: f64,
    },
}

impl Solver {
    /// Average-acceleration Newmark with at most `max_step` per internal step.
    pub fn newmark(max_step: f64) -> Solver {
        Solver::Newmark {
            parameters: NewmarkParameters::default(),
            max_step,
        }
    }
}

/// Everything that evolves: the spine's relative displacements and velocities, the DRI model,
/// and time. Copying it out and back in is how an FMU saves and restores its state.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Simulation time (s).
    pub time: f64,
    /// Displacement of each moving body relative to the seat (m), positive up.
    pub x: Vec<f64>,
    /// Velocity relative to the seat (m/s).
    pub v: Vec<f64>,
    /// DRI model deflection (m) and its rate (m/s).
    pub dri: [f64; 2],
    /// Running maximum of the DRI since the start (dimensionless).
    pub dri_max: f64,
    /// The cushion's regime under its contact law ([`Regime::Contact`] for the linear cushion
    /// and the rigid seat, which have no other).
    pub regime: Regime,
    /// Running maximum since the start of the disc levels' risks, compressive force over
    /// strength (dimensionless).
    pub risk_max: f64,
    /// The level (`DISC_NAMES` index) that set `risk_max`; `None` while no level has been in
    /// compression.
    pub risk_level: Option<usize>,
}

#[derive(Debug, Clone)]
enum Integrator {
    Modal {
        integrator: Box<ModalIntegrator>,
        /// Scratch: projected from (x, ẋ) on every step, so that a step is a function of the
        /// state alone and a restored state replays bit for bit; a run continues from it (see
        /// [`Simulation::advance_continuing`]).
        state: Box<ModalState>,
        /// Whether `state` holds the modal coordinates the last step ended on, from which the
        /// present (x, ẋ) were combined.
        continuable: bool,
    },
    Dense {
        integrator: ExactIntegrator,
        state: DVector<f64>,
    },
    Newmark {
        integrator: NewmarkIntegrator,
        max_step: f64,
    },
    /// The cushion with separation or bottoming: exact per regime, switches located inside the
    /// step ([`crate::contact`]).
    Contact {
        integrator: Box<ContactIntegrator>,
        /// Scratch: the step's new (x, ẋ) until the commit.
        x: Vec<f64>,
        v: Vec<f64>,
    },
}

impl Integrator {
    /// The (x, ẋ) of `n` degrees of freedom the last step ended on, before the commit.
    fn result(&self, n: usize) -> (&[f64], &[f64]) {
        match self {
            Integrator::Modal { state, .. } => (state.x(), state.v()),
            Integrator::Dense { state, .. } => state.as_slice().split_at(n),
            Integrator::Newmark { integrator, .. } => (integrator.x(), integrator.v()),
            Integrator::Contact { x, v, .. } => (x, v),
        }
    }
}

/// A model with its integrator and state.
///
/// Discretisations are cached per step size and survive [`Simulation::reset`]; a clone shares
/// them (they are immutable and reference-counted), so many runs of one model start from one
/// prepared `Simulation`: clone it, or `reset` it between runs.
#[derive(Debug, Clone)]
pub struct Simulation {
    model: SpineModel,
    integrator: Integrator,
    dri: DriModel,
    state: State,
    /// The disc levels' loads at the ends of the last two steps, in place (no step copies them).
    level_loads: [LevelLoads; 2],
    /// Which of `level_loads` the last step ended on, and the excitation (its bits) they were
    /// taken at: the next step's start when it continues from there (`None` after a state was
    /// set).
    last_loads: Option<(usize, u64)>,
    /// `DRI_max` and the injury probability at it, computed when `DRI_max` changes.
    injury: (f64, f64),
    /// The model's constants for the levels' loads.
    kernel: LoadKernel,
    /// Scratch: the levels' loads at the start of a step that does not continue from the last.
    start_loads: LevelLoads,
    /// A copy of the integrator that takes the pieces of a step the risks' peak is located in:
    /// their step sizes are cached there, not beside the run's own.
    refiner: Box<Integrator>,
    /// Scratch: the levels' loads between those pieces (room for all, so no step allocates).
    inside: Vec<LevelLoads>,
    /// The step size whose pieces the refiner has prepared (cached on the first step of a
    /// size, so that a later step that needs them allocates nothing).
    prepared: f64,
}

impl Simulation {
    /// A simulation of `model` at rest in its initial state. The Newmark step and parameters
    /// must lie in their ranges from [`crate::limits`], with 2β ≥ γ.
    ///
    /// A cushion with separation or bottoming runs on the [`ContactIntegrator`] for both exact
    /// solvers; Newmark refuses it (it would step over the switching instants).
    pub fn new(model: SpineModel, solver: Solver) -> Result<Self, Error> {
        let n = model.dof();
        let law = model.options().contact;
        let integrator = match solver {
            Solver::Exact | Solver::ExactDense if !law.is_linear() => Integrator::Contact {
                integrator: Box::new(ContactIntegrator::new(&model, law)?),
                x: vec![0.0; n],
                v: vec![0.0; n],
            },
            Solver::Newmark { .. } if !law.is_linear() => {
                return Err(Error::InvalidParameter(
                    "cushion separation and bottoming run on the exact solver only: Newmark \
                     would step over the instants the cushion switches at"
                        .into(),
                ));
            }
            Solver::Exact => Integrator::Modal {
                integrator: Box::new(ModalIntegrator::new(&model)?),
                state: Box::new(ModalState::zeros(n)),
                continuable: false,
            },
            Solver::ExactDense => {
                let (a, b) = model.state_space();
                Integrator::Dense {
                    integrator: ExactIntegrator::new(a, b)?,
                    state: DVector::zeros(2 * n),
                }
            }
            Solver::Newmark {
                parameters,
                max_step,
            } => {
                parameters.check(max_step)?;
                if model.options().cushion.is_none() {
                    Integrator::Modal {
                        integrator: Box::new(ModalIntegrator::newmark(
                            &model, parameters, max_step,
                        )?),
                        state: Box::new(ModalState::zeros(n)),
                        continuable: false,
                    }
                } else {
                    Integrator::Newmark {
                        integrator: NewmarkIntegrator::new(parameters, n)?,
                        max_step,
                    }
                }
            }
        };
        let state = Self::initial_state(&model);
        let kernel = LoadKernel::new(model.subject(), model.inverse_strengths());
        Ok(Self {
            model,
            dri: DriModel::default(),
            state,
            level_loads: [LevelLoads::ZERO; 2],
            last_loads: None,
            injury: (0.0, 0.0),
            kernel,
            start_loads: LevelLoads::ZERO,
            refiner: Box::new(integrator.clone()),
            inside: Vec::with_capacity(MAX_PIECES),
            prepared: 0.0,
            integrator,
        })
    }

    /// At rest, in static equilibrium under the model's gravity (x = 0 without gravity), on a
    /// bottomed cushion if its static compression passes `bottom_out`; the running maximum of
    /// the risks is that of the static disc forces.
    pub fn initial_state(model: &SpineModel) -> State {
        let n = model.dof();
        let options = model.options();
        let g = options.gravity;
        let mut x = model.static_displacement(g);
        let mut regime = Regime::Contact;
        if let Some(cushion) = options.cushion
            && !options.contact.is_linear()
        {
            if let Some(b) = options.contact.bottoming
                && -x[n - 1] > b.bottom_out
            {
                // K x = −M·1·g + k_bottom (δ − bottom_out) on the pelvis, δ = −x_pelvis.
                let mut stiffness = model.stiffness().clone();
                stiffness.diagonal[n - 1] += b.stiffness;
                x = model.masses().iter().map(|m| -m * g).collect();
                x[n - 1] -= b.stiffness * b.bottom_out;
                stiffness
                    .factor()
                    .expect("K of a chain on a cushion, stiffened, is positive definite")
                    .solve_in_place(&mut x);
            }
            regime = contact::law_regime(cushion, options.contact, -x[n - 1], 0.0);
        }
        let v = vec![0.0; n];
        let kernel = LoadKernel::new(model.subject(), model.inverse_strengths());
        let peak = RiskPeak::at(&loads_of(model, &kernel, &x, &v, g));
        State {
            time: 0.0,
            x,
            v,
            dri: [0.0; 2],
            dri_max: 0.0,
            regime,
            risk_max: peak.max,
            risk_level: peak.level,
        }
    }

    /// The disc levels' loads at (x, ẋ) under the excitation `u` (seat acceleration plus
    /// gravity).
    pub(crate) fn loads_at(&self, x: &[f64], v: &[f64], u: f64) -> LevelLoads {
        loads_of(&self.model, &self.kernel, x, v, u)
    }

    /// The model being simulated.
    pub fn model(&self) -> &SpineModel {
        &self.model
    }

    /// The current state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The current simulation time (s).
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Replaces the state (restoring a saved one); its sizes must fit the model.
    pub fn set_state(&mut self, state: State) -> Result<(), Error> {
        let n = self.model.dof();
        if state.x.len() != n || state.v.len() != n {
            return Err(Error::InvalidState(format!(
                "state has {} displacements and {} velocities, the model {n} degrees of freedom",
                state.x.len(),
                state.v.len()
            )));
        }
        let mut values = state.x.iter().chain(&state.v).chain(&state.dri);
        if !state.time.is_finite()
            || !state.dri_max.is_finite()
            || !state.risk_max.is_finite()
            || !values.all(|v| v.is_finite())
        {
            return Err(Error::InvalidState("state holds a non-finite value".into()));
        }
        if state.risk_max < 0.0 || state.risk_level.is_some_and(|j| j >= DISC_COUNT) {
            return Err(Error::InvalidState(format!(
                "state holds a negative risk maximum {:?} or a level {:?} past the last disc",
                state.risk_max, state.risk_level
            )));
        }
        let mut state = state;
        if let Some(cushion) = self.model.options().cushion
            && !self.model.options().contact.is_linear()
        {
            // A regime the law does not have becomes the one the state lies in (a step replaces
            // one inconsistent with the state the same way).
            let law = self.model.options().contact;
            let (delta, rate) = (-state.x[n - 1], -state.v[n - 1]);
            let found = contact::law_regime(cushion, law, delta, rate);
            let possible = match state.regime {
                Regime::Airborne => law.separation,
                Regime::Contact => true,
                Regime::Bottomed => law.bottoming.is_some(),
            };
            if !possible {
                state.regime = found;
            }
        } else {
            state.regime = Regime::Contact;
        }
        self.state = state;
        self.forget_modal_state();
        Ok(())
    }

    /// Back to the initial state at t = 0 (cached discretisations are kept, but for the DRI
    /// model's one step, so that a run after a reset repeats a fresh one bit for bit).
    pub fn reset(&mut self) {
        self.state = Self::initial_state(&self.model);
        self.dri = DriModel::default();
        self.forget_modal_state();
    }

    /// The probability of spinal injury at the state's `DRI_max`.
    fn injury_probability(&self) -> f64 {
        let (dri_max, probability) = self.injury;
        if dri_max.to_bits() == self.state.dri_max.to_bits() {
            probability
        } else {
            spinal_injury_probability(self.state.dri_max)
        }
    }

    /// The modal coordinates (q, q̇) the last step ended on, when the spine runs on its modes:
    /// saved beside the state, they let a restored run continue exactly as the original did
    /// ([`Self::continue_from_modes`]).
    pub fn modal_coordinates(&self) -> Option<(Vec<f64>, Vec<f64>)> {
        match &self.integrator {
            Integrator::Modal {
                state,
                continuable: true,
                ..
            } => {
                let (q, qd) = state.modes();
                Some((q.to_vec(), qd.to_vec()))
            }
            _ => None,
        }
    }

    /// After [`Self::set_state`]: continues the next [`Self::advance_continuing`] from the
    /// modal coordinates `q`, `q̇` if they combine to exactly the state's displacements and
    /// velocities (so they are the ones it was saved with, on this machine's kernels); otherwise
    /// the next step projects the state onto the modes. Returns whether they were taken.
    pub fn continue_from_modes(&mut self, q: &[f64], qd: &[f64]) -> bool {
        let Integrator::Modal {
            integrator,
            state: modal,
            continuable,
        } = &mut self.integrator
        else {
            return false;
        };
        let n = integrator.dof();
        let finite = q.iter().chain(qd).all(|v| v.is_finite());
        if q.len() != n || qd.len() != n || !finite {
            return false;
        }
        integrator.restore(q, qd, modal);
        *continuable = modal.x() == self.state.x.as_slice() && modal.v() == self.state.v.as_slice();
        *continuable
    }

    /// The model and its modes, when the spine runs on them (for runs side by side).
    pub(crate) fn model_and_modes(&mut self) -> Option<(&SpineModel, &mut ModalIntegrator)> {
        match &mut self.integrator {
            Integrator::Modal { integrator, .. } => Some((&self.model, integrator)),
            _ => None,
        }
    }

    fn forget_modal_state(&mut self) {
        if let Integrator::Modal { continuable, .. } = &mut self.integrator {
            *continuable = false;
        }
        self.last_loads = None;
    }

    /// Advances by `h` with the seat acceleration going linearly from `a_start` to `a_end`.
    /// On an error the state is unchanged: the input outside its range, a step that cannot be
    /// taken (too many Newmark sub-steps, a discretisation that fails its check), or one whose
    /// result would not be finite.
    pub fn advance(&mut self, h: f64, a_start: f64, a_end: f64) -> Result<(), Error> {
        self.step(h, a_start, a_end, false, true)
    }

    /// [`Self::advance`] for a run that saves and restores no state on the way: on the modal
    /// path it continues from the modal coordinates the previous step ended on instead of
    /// projecting (x, ẋ) back onto the modes (the same state to rounding, a quarter of the
    /// step's work saved).
    pub fn advance_continuing(&mut self, h: f64, a_start: f64, a_end: f64) -> Result<(), Error> {
        self.step(h, a_start, a_end, true, true)
    }

    /// [`Self::advance_continuing`] for an input that needs only be finite, not inside its
    /// range (the FMU's input, whose range is a plausibility bound it warns about).
    pub fn advance_continuing_unbounded(
        &mut self,
        h: f64,
        a_start: f64,
        a_end: f64,
    ) -> Result<(), Error> {
        if !(a_start.is_finite() && a_end.is_finite()) {
            return Err(Error::InvalidInput(format!(
                "seat_acceleration must be finite, got {a_start:?} to {a_end:?}"
            )));
        }
        self.step(h, a_start, a_end, true, false)
    }

    fn step(
        &mut self,
        h: f64,
        a_start: f64,
        a_end: f64,
        continuing: bool,
        ranged: bool,
    ) -> Result<(), Error> {
        if !(h.is_finite() && h > 0.0) {
            return Err(Error::InvalidInput(format!(
                "step size must be finite and positive, got {h:?}"
            )));
        }
        if ranged {
            Parameter::SeatAcceleration.check(a_start)?;
            Parameter::SeatAcceleration.check(a_end)?;
        }
        let g = self.model.options().gravity;
        let n = self.model.dof();
        let u_start = a_start + g;
        let state = &mut self.state;
        let start_regime = state.regime;
        let mut regime = state.regime;
        match &mut self.integrator {
            Integrator::Modal {
                integrator,
                state: modal,
                continuable,
            } => {
                if !(continuing && *continuable) {
                    integrator.project(&state.x, &state.v, modal);
                }
                // Until the commit below: a step that fails after the modes moved leaves them
                // ahead of (x, ẋ).
                *continuable = false;
                integrator.advance(modal, h, a_start + g, a_end + g)?;
            }
            Integrator::Dense {
                integrator,
                state: s,
            } => {
                s.rows_mut(0, n).copy_from_slice(&state.x);
                s.rows_mut(n, n).copy_from_slice(&state.v);
                integrator.advance(s, h, a_start + g, a_end + g)?;
            }
            Integrator::Newmark {
                integrator,
                max_step,
            } => {
                let substeps = substep_count(h, *max_step)?;
                integrator.advance_substeps(
                    &self.model,
                    &state.x,
                    &state.v,
                    h,
                    substeps,
                    a_start + g,
                    a_end + g,
                )?;
            }
            Integrator::Contact { integrator, x, v } => {
                x.copy_from_slice(&state.x);
                v.copy_from_slice(&state.v);
                integrator.advance(x, v, &mut regime, h, a_start + g, a_end + g)?;
            }
        }
        let mut dri = state.dri;
        let peak = self.dri.advance(&mut dri, h, a_start, a_end);
        let time = state.time + h;
        if !(dri.iter().all(|d| d.is_finite()) && peak.is_finite() && time.is_finite()) {
            return Err(Error::Numerical(
                "the step would give a non-finite DRI state".into(),
            ));
        }
        self.track_risk(h, u_start, a_end + g, start_regime);
        // Commit: the spine's new state sits in the integrator until here.
        let state = &mut self.state;
        let (x, v) = self.integrator.result(n);
        state.x.copy_from_slice(x);
        state.v.copy_from_slice(v);
        if let Integrator::Modal { continuable, .. } = &mut self.integrator {
            *continuable = true;
        }
        state.regime = regime;
        state.dri = dri;
        state.dri_max = state.dri_max.max(peak);
        state.time = time;
        if self.injury.0.to_bits() != state.dri_max.to_bits() {
            self.injury = (state.dri_max, spinal_injury_probability(state.dri_max));
        }
        Ok(())
    }

    /// Raises the risks' running peak over the step of `h` the integrator has taken from the
    /// state (not yet committed) under the excitation linear from `u_start` to `u_end`, from the
    /// levels' loads at its ends (those at its start kept from the last step when it ended
    /// where this one starts), and keeps the loads at its end for the next.
    fn track_risk(&mut self, h: f64, u_start: f64, u_end: f64, start_regime: Regime) {
        let n = self.model.dof();
        let end = self.last_loads.map_or(0, |(last, _)| 1 - last);
        let [first, second] = &mut self.level_loads;
        let (end_loads, last) = if end == 0 {
            (first, &*second)
        } else {
            (second, &*first)
        };
        let (model, kernel, state) = (&self.model, &self.kernel, &self.state);
        match &self.integrator {
            // The modes' padded body arrays go to the kernel as they are.
            Integrator::Modal { state: modal, .. } => {
                let (x, v) = modal.bodies();
                let below = support(model, x[n - 1], v[n - 1]);
                // The modes run the rigid seat and the linear cushion: the αM frame is the seat.
                kernel.loads_into(x, v, u_end, below, None, end_loads);
            }
            integrator => {
                let (x, v) = integrator.result(n);
                *end_loads = loads_of(model, kernel, x, v, u_end);
            }
        }
        let previous = self.last_loads.map(|_| last);
        let start_loads = kernel.start_loads(
            self.last_loads.map(|(_, u)| (u, last)),
            u_start,
            model.options().cushion.is_none(),
            &mut self.start_loads,
            || loads_of(model, kernel, &state.x, &state.v, u_start),
        );
        let mut risk = RiskPeak {
            max: state.risk_max,
            level: state.risk_level,
        };
        // The contact's fastest motion, a stiff bottoming pan's, can oscillate within a step.
        let trusted = match &self.integrator {
            Integrator::Contact { integrator, .. } => integrator.fastest_span(),
            _ => f64::INFINITY,
        };
        if !crate::lti::same_step(self.prepared, h) {
            // One piece from rest, for its propagator (so that no later step of this size
            // allocates); a failure shows when a step needs it.
            let piece = h / RiskPeak::pieces(h, trusted) as f64;
            let _ = prepare_piece(model, &mut self.refiner, piece);
            self.prepared = h;
        }
        let refiner = &mut self.refiner;
        track_risk(
            &mut risk,
            h,
            trusted,
            (start_loads, end_loads),
            previous,
            &mut self.inside,
            |pieces, inside| {
                states_inside(
                    (model, kernel),
                    refiner,
                    (&state.x, &state.v, start_regime),
                    h,
                    (u_start, u_end),
                    pieces,
                    inside,
                )
            },
        );
        (self.state.risk_max, self.state.risk_level) = (risk.max, risk.level);
        self.last_loads = Some((end, u_end.to_bits()));
    }

    /// How many step sizes have a discretisation cached (0 for Newmark on the chain, which keeps
    /// one).
    pub fn cached_step_sizes(&self) -> usize {
        match &self.integrator {
            Integrator::Modal { integrator, .. } => integrator.cached_step_sizes(),
            Integrator::Dense { integrator, .. } => integrator.cached_step_sizes(),
            Integrator::Newmark { .. } => 0,
            Integrator::Contact { integrator, .. } => integrator.cached_step_sizes(),
        }
    }

    /// Outputs at the current state with seat acceleration `a` at this instant.
    pub fn outputs(&self, a: f64) -> Outputs {
        let mut outputs = Outputs::zeros();
        self.outputs_into(a, &mut outputs.slots());
        outputs
    }

    /// [`Self::outputs`] written into `outputs`; after a modal step straight from the
    /// integrator's padded state, which is the committed one. Returns whether every output is
    /// finite.
    pub fn outputs_into(&self, a: f64, outputs: &mut OutputSlots<'_, f64>) -> bool {
        let g = self.model.options().gravity;
        let s = &self.state;
        let running = Running {
            dri_deflection: s.dri[0],
            dri_max: s.dri_max,
            risk_max: s.risk_max,
            risk_level: s.risk_level,
            dri_injury_probability: self.injury_probability(),
        };
        if let Integrator::Modal {
            state: modal,
            continuable: true,
            ..
        } = &self.integrator
        {
            let (position, velocity) = modal.bodies();
            outputs.fill(&self.model, position, velocity, a, g, &running)
        } else {
            let n = self.model.dof();
            let (mut position, mut velocity) = ([0.0; BODY_COUNT], [0.0; BODY_COUNT]);
            position[..n].copy_from_slice(&self.state.x);
            velocity[..n].copy_from_slice(&self.state.v);
            outputs.fill(&self.model, &position, &velocity, a, g, &running)
        }
    }
}

/// The levels' loads of `model` (its constants in `kernel`) at (x, ẋ) under the excitation
/// `u`, with the cushion's force on the pelvis.
pub(crate) fn loads_of(
    model: &SpineModel,
    kernel: &LoadKernel,
    x: &[f64],
    v: &[f64],
    u: f64,
) -> LevelLoads {
    let frame = contact::free_damping_frame(model, x, v);
    kernel.loads(
        x,
        v,
        u,
        support(model, x[x.len() - 1], v[v.len() - 1]),
        frame,
    )
}

/// The cushion's force on the pelvis of `model` at its displacement `x` and velocity `v`
/// relative to the seat (`None` on the rigid seat).
fn support(model: &SpineModel, x: f64, v: f64) -> Option<f64> {
    let options = model.options();
    options.cushion.map(|c| {
        if options.contact.is_linear() {
            x * -c.stiffness - v * c.damping
        } else {
            contact::law_force(c, options.contact, -x, -v)
        }
    })
}

/// Takes one step of `piece` from rest on `integrator`, so that its propagator is cached.
fn prepare_piece(model: &SpineModel, integrator: &mut Integrator, piece: f64) -> Result<(), Error> {
    let n = model.dof();
    match integrator {
        Integrator::Modal { integrator, .. } => {
            let mut s = ModalState::zeros(n);
            integrator.advance(&mut s, piece, 0.0, 0.0)
        }
        Integrator::Dense { integrator, .. } => {
            let mut s = DVector::zeros(2 * n);
            Ok(integrator.advance(&mut s, piece, 0.0, 0.0)?)
        }
        Integrator::Contact { integrator, .. } => {
            let (mut x, mut v, mut regime) = (vec![0.0; n], vec![0.0; n], Regime::Contact);
            integrator
                .advance(&mut x, &mut v, &mut regime, piece, 0.0, 0.0)
                .map(|_| ())
        }
        Integrator::Newmark { .. } => Ok(()),
    }
}

/// [`states_inside`] on the modes.
pub(crate) fn modal_states_inside(
    (model, kernel): (&SpineModel, &LoadKernel),
    integrator: &mut ModalIntegrator,
    start: (&[f64], &[f64]),
    h: f64,
    u: (f64, f64),
    pieces: usize,
    loads: &mut Vec<LevelLoads>,
) -> Result<(), Error> {
    let piece = h / pieces as f64;
    let u_at = |k: usize| u.0 + (u.1 - u.0) * (k as f64 / pieces as f64);
    let mut s = ModalState::zeros(model.dof());
    integrator.project(start.0, start.1, &mut s);
    for k in 1..pieces {
        integrator.advance(&mut s, piece, u_at(k - 1), u_at(k))?;
        loads.push(loads_of(model, kernel, s.x(), s.v(), u_at(k)));
    }
    Ok(())
}

/// The levels' loads inside a step of `h` from (x, ẋ, regime) `start` under the excitation
/// linear from `u.0` to `u.1`, at the ends of its first `pieces − 1` equal pieces, each taken by
/// the simulation's own integrator from the state the last ended on (none for Newmark, whose
/// chain integrator holds the step's result until the commit).
fn states_inside(
    (model, kernel): (&SpineModel, &LoadKernel),
    integrator: &mut Integrator,
    start: (&[f64], &[f64], Regime),
    h: f64,
    u: (f64, f64),
    pieces: usize,
    loads: &mut Vec<LevelLoads>,
) -> Result<(), Error> {
    let n = model.dof();
    let piece = h / pieces as f64;
    let u_at = |k: usize| u.0 + (u.1 - u.0) * (k as f64 / pieces as f64);
    match integrator {
        Integrator::Modal { integrator, .. } => {
            return modal_states_inside(
                (model, kernel),
                integrator,
                (start.0, start.1),
                h,
                u,
                pieces,
                loads,
            );
        }
        Integrator::Dense { integrator, .. } => {
            let mut s = DVector::zeros(2 * n);
            s.rows_mut(0, n).copy_from_slice(start.0);
            s.rows_mut(n, n).copy_from_slice(start.1);
            for k in 1..pieces {
                integrator.advance(&mut s, piece, u_at(k - 1), u_at(k))?;
                let (x, v) = s.as_slice().split_at(n);
                loads.push(loads_of(model, kernel, x, v, u_at(k)));
            }
        }
        Integrator::Contact { integrator, .. } => {
            let (mut x, mut v, mut regime) = (start.0.to_vec(), start.1.to_vec(), start.2);
            for k in 1..pieces {
                integrator.advance(&mut x, &mut v, &mut regime, piece, u_at(k - 1), u_at(k))?;
                loads.push(loads_of(model, kernel, &x, &v, u_at(k)));
            }
        }
        Integrator::Newmark { .. } => {}
    }
    Ok(())
}

/// A whole run sampled on a uniform grid.
#[derive(Debug, Clone)]
pub struct History {
    /// Sample times (s), from 0 to the stop time.
    pub time: Vec<f64>,
    /// Seat acceleration at each sample (m/s², positive up; the left limit where the pulse jumps).
    pub seat_acceleration: Vec<f64>,
    /// The outputs at each sample.
    pub outputs: Vec<Outputs>,
}

/// Simulates `pulse` from 0 to `stop_time`, sampling every `step`. Steps are split at the pulse's
/// breakpoints so that the piecewise-linear input is followed exactly.
pub fn simulate(
    model: SpineModel,
    solver: Solver,
    pulse: &Pulse,
    stop_time: f64,
    step: f64,
) -> Result<History, Error> {
    Simulation::new(model, solver)?.run(pulse, stop_time, step)
}

/// The number of whole steps of `step` to `stop_time`, or an error if there is not one.
pub(crate) fn sample_count(stop_time: f64, step: f64) -> Result<usize, Error> {
    if !(stop_time.is_finite() && stop_time > 0.0 && step.is_finite() && step > 0.0) {
        return Err(Error::InvalidParameter(format!(
            "stop time and step must be finite and positive, got {stop_time:?} and {step:?}"
        )));
    }
    let samples = (stop_time / step).round() as usize;
    if samples == 0 || ((samples as f64) * step - stop_time).abs() > 1e-9 * stop_time {
        return Err(Error::InvalidParameter(format!(
            "stop time {stop_time:?} s is not a whole number of steps of {step:?} s"
        )));
    }
    Ok(samples)
}

impl Simulation {
    /// [`simulate`] on this simulation: from the initial state ([`Self::reset`] first) with the
    /// discretisations it has cached, so that repeated runs of one model compute them once.
    pub fn run(&mut self, pulse: &Pulse, stop_time: f64, step: f64) -> Result<History, Error> {
        let samples = sample_count(stop_time, step)?;
        let mut history = History {
            time: Vec::with_capacity(samples + 1),
            seat_acceleration: Vec::with_capacity(samples + 1),
            outputs: Vec::with_capacity(samples + 1),
        };
        self.each_sample(pulse, samples, step, |sim, k, a| {
            history.time.push(k as f64 * step);
            history.seat_acceleration.push(a);
            // Evaluated in place: 81 values are not copied twice more.
            history.outputs.push(Outputs::zeros());
            if let Some(outputs) = history.outputs.last_mut() {
                sim.outputs_into(a, &mut outputs.slots());
            }
        })?;
        Ok(history)
    }

    /// From the initial state ([`Self::reset`] first), `visit(self, k, a)` at each of the
    /// `samples` + 1 samples k of `pulse` every `step`, a the seat acceleration there: the
    /// stepping of [`Self::run`], whatever is kept of each sample.
    pub(crate) fn each_sample(
        &mut self,
        pulse: &Pulse,
        samples: usize,
        step: f64,
        mut visit: impl FnMut(&Simulation, usize, f64),
    ) -> Result<(), Error> {
        self.reset();
        let mut sampling = Sampling::new(pulse, step);
        visit(self, 0, sampling.at(0));
        let mut pieces = Vec::new();
        for k in 0..samples {
            sampling.pieces(k, &mut pieces);
            for piece in &pieces {
                self.advance_continuing(piece.h, piece.start, piece.end)?;
            }
            visit(self, k + 1, sampling.at(k + 1));
        }
        Ok(())
    }
}
