//! One FMU instance in safe Rust, whichever FMI version hosts it: its fields, instantiation,
//! the life cycle (initialization, termination, reset) and the core simulation it drives.
//! Values are in `values.rs`, Co-Simulation's step in `co_simulation.rs`, Model Exchange and
//! the derivatives in `model_exchange.rs`, FMU states in `consistency.rs`, the state machine in
//! `phase.rs` and the logger in `logger.rs`. The C functions of `crate::fmi2` and
//! `crate::fmi3` only check pointers and call into this. Doc comments name the FMI 2.0
//! function; the FMI 3.0 one maps to the same method.

use std::ffi::CStr;
use std::path::PathBuf;

use crate::limits::all_finite;
use crate::outputs::OUTPUT_COUNT;
use crate::simulation::Simulation;

use super::description::LOG_CATEGORIES;
use super::logger::{CATEGORY_EVENTS, CATEGORY_WARNING, Logger};
use super::output_cache::{OutputRead, REAL_SLOTS, RealSlot};
use super::parameters::{self, Parameters};
use super::phase::{self, Call, Phase};
use super::variables::{
    BY_VALUE_REFERENCE, Binding, Bound, Causality, GUID, Kind, STATE_COUNT, STATE_VECTOR, Start,
    VARIABLES, Variable, lookup,
};
use super::{CallError, CallResult, InterfaceType, LogSink, Status};

/// One FMU instance: its parameters, its place in the FMI state machine, the core simulation it
/// drives and its logger.
pub struct Instance<S> {
    pub(crate) fmu_type: InterfaceType,
    pub(crate) logger: Logger<S>,
    pub(super) logging_on_at_instantiation: bool,
    pub(crate) resource_path: Option<PathBuf>,
    pub(crate) phase: Phase,
    pub(super) parameters: Parameters,
    pub(super) input: f64,
    pub(super) input_derivative: Option<f64>,
    /// Slope of the input over the last fmi2DoStep (0 when it was held): the ȧ of
    /// fmi2GetRealOutputDerivatives.
    pub(super) last_step_input_rate: f64,
    /// Model Exchange: the last accepted point (time, DRI state) from which `DRI_max` is
    /// updated with the Hermite peak of the next accepted step.
    pub(super) dri_commit: (f64, [f64; 2]),
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) last_successful_time: f64,
    /// The simulation and the parameters it was built from.
    pub(super) simulation: Option<(Parameters, Simulation)>,
    /// Whether `flat_outputs` are those of the present state and input; every change of either
    /// clears it.
    pub(super) outputs_fresh: bool,
    /// The continuous state vector as last read by fmi2GetReal (kept here, not on the stack,
    /// so a call that reads no state does not pay for it).
    pub(super) vector: [f64; STATE_COUNT],
    /// The outputs last computed, in the order of [`Quantity::all`].
    pub(super) flat_outputs: [f64; OUTPUT_COUNT],
    /// The two lists of output value references read most recently, with their indices into
    /// `flat_outputs`.
    pub(super) output_reads: [OutputRead; 2],
    /// Where each Real's value is, by value reference (fmi2GetReal's direct index).
    pub(super) real_slots: &'static [RealSlot],
    /// The variable table by value reference, looked up once (the hot path indexes it directly).
    pub(super) variables: &'static [Option<Bound>],
    /// FMI 3.0's independent variable, readable with the other Reals; `None` for FMI 2.0.
    pub(super) time_variable: Option<&'static Variable>,
    /// The message of the first error since instantiation, reset or a restored state: named
    /// when a later call is refused because of it.
    pub(crate) failure: Option<String>,
}

fn input_start() -> f64 {
    VARIABLES
        .iter()
        .find(|v| v.causality == Causality::Input)
        .and_then(|v| match v.start {
            Some(Start::Real(x)) => Some(x),
            _ => None,
        })
        .unwrap_or(0.0)
}

impl<S: LogSink> Instance<S> {
    /// fmi2Instantiate after the pointers were read; the error says why instantiation failed.
    pub(crate) fn new(
        name: &str,
        fmu_type: InterfaceType,
        guid: &str,
        resource_path: Result<Option<PathBuf>, String>,
        sink: S,
        logging_on: bool,
    ) -> Result<Instance<S>, String> {
        if name.trim().is_empty() {
            return Err(format!(
                "instanceName \"{name}\" is empty or blank: it must name the instance"
            ));
        }
        if guid != GUID {
            return Err(format!(
                "GUID {guid} does not match this FMU's {GUID}: the modelDescription.xml is from \
                 another build"
            ));
        }
        let logger = Logger::new(sink, name, logging_on);
        let resource_path = match resource_path {
            Ok(path) => path,
            Err(warning) => {
                // The FMU reads no resources, so an unusable location is only worth a note.
                logger.log(Status::Warning, CATEGORY_WARNING, &warning);
                None
            }
        };
        let mut instance = Instance {
            fmu_type,
            logger,
            logging_on_at_instantiation: logging_on,
            resource_path,
            phase: Phase::Instantiated,
            parameters: Parameters::from_start_values(),
            input: input_start(),
            input_derivative: None,
            last_step_input_rate: 0.0,
            dri_commit: (0.0, [0.0; 2]),
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            simulation: None,
            outputs_fresh: false,
            vector: [0.0; STATE_COUNT],
            flat_outputs: [0.0; OUTPUT_COUNT],
            output_reads: Default::default(),
            real_slots: REAL_SLOTS.as_slice(),
            variables: BY_VALUE_REFERENCE.as_slice(),
            time_variable: None,
            failure: None,
        };
        instance.reset_values();
        let resources = match &instance.resource_path {
            Some(p) => format!("resources at {}", p.display()),
            None => "no resource location".to_owned(),
        };
        let interface = if fmu_type == InterfaceType::ModelExchange {
            "Model Exchange"
        } else {
            "Co-Simulation"
        };
        instance.event(&format!("instantiated for {interface} ({resources})"));
        Ok(instance)
    }

    pub(super) fn reset_values(&mut self) {
        self.phase = Phase::Instantiated;
        self.failure = None;
        self.outputs_fresh = false;
        self.parameters = Parameters::from_start_values();
        self.input = input_start();
        self.input_derivative = None;
        self.last_step_input_rate = 0.0;
        self.dri_commit = (0.0, [0.0; 2]);
        self.start_time = 0.0;
        self.stop_time = None;
        self.last_successful_time = 0.0;
        // The simulation is kept: it is rebuilt only if the parameters change.
        if let Some((_, sim)) = &mut self.simulation {
            sim.reset();
        }
    }

    pub(crate) fn event(&self, message: &str) {
        self.logger.log(Status::Ok, CATEGORY_EVENTS, message);
    }

    pub(crate) fn model_exchange(&self) -> bool {
        self.fmu_type == InterfaceType::ModelExchange
    }

    /// Checks that `function`, of the given interface, may be called on this instance.
    pub(crate) fn require_interface(&self, model_exchange: bool) -> Result<(), String> {
        match (model_exchange, self.model_exchange()) {
            (true, false) => Err("this is a Model Exchange function; this instance was \
                                  instantiated for Co-Simulation"
                .into()),
            (false, true) => Err("this is a Co-Simulation function; this instance was \
                                  instantiated for Model Exchange"
                .into()),
            _ => Ok(()),
        }
    }

    /// Where an error leaves the instance: FMI 2.0's Error state (FMI 2.0 section 2.1.3); FMI 3.0
    /// has none, its instance is Terminated (FMI 3.0 section 2.3.1).
    pub(crate) fn phase_after_error() -> Phase {
        phase::after_error(S::VERSION)
    }

    /// The one check of the state machine: whether `call` may be made now (the table is
    /// [`phase::allowed`]).
    #[inline]
    pub(crate) fn require(&self, call: Call) -> Result<(), CallError> {
        phase::check(S::VERSION, self.phase, self.failure.as_deref(), call)
    }

    /// After an error, the values of the last consistent point, or none. One rule for every
    /// path into the error state (FMI 2.0 Error, FMI 3.0 Terminated by an error): a failed
    /// call leaves the simulation as it was before it (the core's steps are atomic), and a read
    /// then answers from that point, for debugging as FMI 2.0 section 3.2.3 note 7 and FMI
    /// 3.0 section 2.2.4 allow. An instance that never got past initialization has no such
    /// point but the model at rest for the parameters it holds: that is built, and where it
    /// cannot be (the initialization failed on them) the read is refused naming the reason
    /// and the earlier error, never answered from a model built for other parameters before
    /// a reset.
    #[inline]
    pub(super) fn require_values(&mut self) -> Result<(), String> {
        // Every read asks: the answer without an earlier error is inlined into it.
        if self.failure.is_none() {
            return Ok(());
        }
        self.require_values_after_error()
    }

    #[cold]
    fn require_values_after_error(&mut self) -> Result<(), String> {
        let Some(first) = &self.failure else {
            return Ok(());
        };
        if self.phase != Self::phase_after_error()
            || matches!(&self.simulation, Some((p, _)) if *p == self.parameters)
        {
            return Ok(());
        }
        match parameters::simulation(&self.parameters) {
            Ok(sim) => {
                self.simulation = Some((self.parameters.clone(), sim));
                self.outputs_fresh = false;
                Ok(())
            }
            Err(e) => Err(format!(
                "no values: {e}, so the model was never built (the earlier error: {first}); \
                 reset the instance or restore a saved FMU state"
            )),
        }
    }

    pub(crate) fn set_debug_logging<'a>(
        &mut self,
        on: bool,
        categories: impl ExactSizeIterator<Item = &'a CStr>,
    ) -> CallResult {
        let unknown = self.logger.set(on, categories);
        if unknown.is_empty() {
            return Ok(Status::Ok);
        }
        self.logger.log(
            Status::Warning,
            CATEGORY_WARNING,
            &format!(
                "unknown log categories ignored: {} (declared: {})",
                unknown.join(", "),
                LOG_CATEGORIES.map(|(name, _)| name).join(", ")
            ),
        );
        Ok(Status::Warning)
    }

    /// fmi2SetupExperiment (and the experiment part of fmi3EnterInitializationMode).
    /// `tolerance` is the tolerance when the importer defines one.
    pub(crate) fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        self.require(Call::SetupExperiment)?;
        if !start_time.is_finite() {
            return Err(format!("startTime must be finite, got {start_time:?}").into());
        }
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return Err(format!(
                "stopTime must be finite and not before startTime {start_time:?}, got {stop:?}"
            )
            .into());
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.last_successful_time = start_time;
        // A defined tolerance must be a positive, finite relative tolerance. It is warned
        // about, not refused: the FMU's solvers (the exact discretisation, fixed-step Newmark)
        // use no tolerance (FMI 2.0 section 2.1.6, FMI 3.0 section 2.3.2: it is for the
        // FMU's error-controlled algorithms), so the value cannot change a result, and
        // fmi2Warning is "things are not quite right, but the computation can continue" (FMI
        // 2.0 section 2.1.3; fmi3Warning, FMI 3.0 section 2.2.4). The importer hears of its
        // mistake without losing a run that is correct.
        if let Some(tolerance) = tolerance
            && !(tolerance.is_finite() && tolerance > 0.0)
        {
            self.logger.log(
                Status::Warning,
                CATEGORY_WARNING,
                &format!(
                    "tolerance must be finite and positive when toleranceDefined is true, got \
                     {tolerance:?}; ignored (this FMU's solvers use no tolerance)"
                ),
            );
            return Ok(Status::Warning);
        }
        Ok(Status::Ok)
    }

    pub(crate) fn enter_initialization_mode(&mut self) -> CallResult {
        self.require(Call::EnterInitializationMode)?;
        self.phase = Phase::InitializationMode;
        self.event("entered initialization mode");
        Ok(Status::Ok)
    }

    /// The simulation for the current parameters, built (and validated) if they changed.
    pub(super) fn ensure_simulation(&mut self) -> Result<&mut Simulation, String> {
        // After initialization the parameters are fixed: no need to compare them each time.
        let fixed = !matches!(self.phase, Phase::Instantiated | Phase::InitializationMode);
        let stale = match &self.simulation {
            None => true,
            Some(_) if fixed => false,
            Some((p, _)) => *p != self.parameters,
        };
        if stale {
            let sim = parameters::simulation(&self.parameters)?;
            self.simulation = Some((self.parameters.clone(), sim));
        }
        Ok(&mut self.simulation.as_mut().expect("just built").1)
    }

    pub(crate) fn exit_initialization_mode(&mut self) -> CallResult {
        self.require(Call::ExitInitializationMode)?;
        let sim = self.ensure_simulation()?;
        sim.reset();
        self.dri_commit = (sim.time(), sim.state().dri);
        self.outputs_fresh = false;
        if self.model_exchange() {
            self.phase = Phase::EventMode;
            self.event("initialized; in event mode");
        } else {
            self.phase = Phase::StepComplete;
            self.event("initialized");
        }
        Ok(Status::Ok)
    }

    pub(crate) fn terminate(&mut self) -> CallResult {
        if self.model_exchange() {
            self.require(Call::TerminateModelExchange)?;
        } else {
            self.require(Call::TerminateCoSimulation)?;
        }
        self.phase = Phase::Terminated;
        self.event("terminated");
        Ok(Status::Ok)
    }

    pub(crate) fn reset(&mut self) -> CallResult {
        self.reset_values();
        let on = self.logging_on_at_instantiation;
        self.logger.reset(on);
        self.event("reset to the instantiated state");
        Ok(Status::Ok)
    }

    /// The variable with value reference `vr` for this instance: the interface's, and `time`
    /// when the front end declares it.
    #[inline]
    pub(super) fn lookup(&self, vr: u32) -> Option<Bound> {
        if let Some(bound) = self.variables.get(vr as usize).copied().flatten() {
            return Some(bound);
        }
        self.time_variable
            .filter(|time| time.value_reference == vr)
            .map(|variable| Bound {
                variable,
                binding: Binding::Time,
            })
    }

    #[inline]
    pub(super) fn bound(&self, vr: u32, kind: &[Kind]) -> Result<Bound, String> {
        let bound = self
            .lookup(vr)
            .ok_or_else(|| format!("unknown value reference {vr}"))?;
        if !kind.contains(&bound.variable.kind) {
            return Err(format!(
                "value reference {vr} is {} of type {:?}",
                bound.variable.name, bound.variable.kind
            ));
        }
        Ok(bound)
    }

    pub(super) fn simulation_mut(&mut self) -> Result<&mut Simulation, String> {
        self.simulation
            .as_mut()
            .map(|(_, s)| s)
            .ok_or_else(|| "the instance is not initialized".to_owned())
    }

    /// Makes `variable` the instance's independent variable (FMI 3.0's `time`).
    pub(crate) fn declare_time_variable(&mut self, variable: &'static Variable) {
        self.time_variable = Some(variable);
    }

    /// The instance's time: the start time plus the time simulated since.
    pub(crate) fn time(&self) -> f64 {
        let elapsed = self.simulation.as_ref().map_or(0.0, |(_, s)| s.time());
        match self.phase {
            Phase::Instantiated | Phase::InitializationMode => self.start_time,
            _ => self.start_time + elapsed,
        }
    }
}

/// Refuses to hand out a non-finite value under a status that would call it valid.
pub(super) fn require_finite(
    values: &[f64],
    name: impl Fn(usize) -> &'static str,
) -> Result<(), String> {
    // The culprit is sought on error only.
    if all_finite(values) {
        return Ok(());
    }
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(format!(
            "{} is not finite ({:?}); the simulation cannot go on",
            name(k),
            values[k]
        )),
    }
}

pub(super) fn variable_name(vr: u32) -> &'static str {
    lookup(vr).map_or("?", |b| &b.variable.name)
}

/// Name of state `k` of the state vector.
pub(super) fn state_name(k: usize) -> &'static str {
    STATE_VECTOR
        .get(k)
        .map_or("?", |s| variable_name(s.value_reference))
}
