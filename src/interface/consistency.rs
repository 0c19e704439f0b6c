//! Saving and restoring an [`Instance`] as a [`Snapshot`], and what a snapshot must satisfy
//! beyond its checksum before it is restored.

use crate::simulation::Simulation;

use super::co_simulation::time_tolerance;
use super::instance::Instance;
use super::parameters;
use super::phase::Phase;
use super::snapshot::Snapshot;
use super::{CallResult, LogSink, Status};

impl<S: LogSink> Instance<S> {
    pub(crate) fn snapshot(&self) -> Snapshot {
        Snapshot {
            fmu_type: self.fmu_type,
            last_step_input_rate: self.last_step_input_rate,
            dri_commit: self.dri_commit,
            phase: self.phase,
            parameters: self.parameters.clone(),
            input: self.input,
            input_derivative: self.input_derivative,
            start_time: self.start_time,
            stop_time: self.stop_time,
            last_successful_time: self.last_successful_time,
            simulation: self.running().map(|s| s.state().clone()),
            modes: self.running().and_then(|s| s.modal_coordinates()),
        }
    }

    /// The simulation the instance runs: none before initialization, nor when the parameters
    /// changed since it was built (an error after a reset and new parameters left it stale).
    pub(super) fn running(&self) -> Option<&Simulation> {
        match self.phase {
            Phase::Instantiated | Phase::InitializationMode => None,
            _ => self
                .simulation
                .as_ref()
                .filter(|(p, _)| *p == self.parameters)
                .map(|(_, s)| s),
        }
    }

    /// What a snapshot must satisfy beyond its checksum: a state this interface can be in,
    /// times in order, parameters and input inside their ranges, and finite values throughout.
    pub(super) fn check_consistency(&self, snapshot: &Snapshot) -> Result<(), String> {
        let phases: &[Phase] = if self.model_exchange() {
            &[
                Phase::Instantiated,
                Phase::InitializationMode,
                Phase::EventMode,
                Phase::ContinuousTimeMode,
                Phase::Terminated,
                Phase::Error,
            ]
        } else {
            &[
                Phase::Instantiated,
                Phase::InitializationMode,
                Phase::StepComplete,
                Phase::StepFailed,
                Phase::Terminated,
                Phase::Error,
            ]
        };
        if !phases.contains(&snapshot.phase) {
            return Err(format!(
                "state {:?} does not exist for this interface",
                snapshot.phase
            ));
        }
        let start = snapshot.start_time;
        if !start.is_finite() {
            return Err(format!("startTime {start:?} is not finite"));
        }
        if let Some(stop) = snapshot.stop_time
            && !(stop.is_finite() && stop >= start)
        {
            return Err(format!("stopTime {stop:?} is before startTime {start:?}"));
        }
        let finite = [
            ("the input", snapshot.input),
            (
                "the input derivative",
                snapshot.input_derivative.unwrap_or(0.0),
            ),
            ("the last step's input rate", snapshot.last_step_input_rate),
            ("the last successful time", snapshot.last_successful_time),
            ("the DRI commit time", snapshot.dri_commit.0),
            ("the DRI commit state", snapshot.dri_commit.1[0]),
            ("the DRI commit rate", snapshot.dri_commit.1[1]),
        ];
        if let Some((what, x)) = finite.iter().find(|(_, x)| !x.is_finite()) {
            return Err(format!("{what} is not finite ({x:?})"));
        }
        // The input only has to be finite (checked above): one past its declared range is
        // used, with a warning when it is set.
        parameters::validate(&snapshot.parameters)?;
        if let Some(state) = &snapshot.simulation {
            let now = start + state.time;
            if !self.model_exchange()
                && (now - snapshot.last_successful_time).abs()
                    > time_tolerance(now, state.time, f64::MIN_POSITIVE)
            {
                return Err(format!(
                    "its time {now:?} differs from its last successful time {:?}",
                    snapshot.last_successful_time
                ));
            }
        }
        Ok(())
    }

    /// Restores a snapshot; on failure the instance is unchanged.
    pub(crate) fn restore(&mut self, snapshot: &Snapshot) -> CallResult {
        if snapshot.fmu_type != self.fmu_type {
            return Err(format!(
                "the FMU state was taken from an instance of the other interface (fmuType {:?}), \
                 this one is fmuType {:?}",
                snapshot.fmu_type, self.fmu_type
            )
            .into());
        }
        self.check_consistency(snapshot)
            .map_err(|e| format!("the FMU state is inconsistent: {e}"))?;
        if let Some(state) = &snapshot.simulation {
            let reuse = self
                .simulation
                .as_ref()
                .is_some_and(|(p, _)| *p == snapshot.parameters);
            if !reuse {
                let sim = parameters::simulation(&snapshot.parameters)?;
                self.simulation = Some((snapshot.parameters.clone(), sim));
            }
            let sim = &mut self.simulation.as_mut().expect("just set").1;
            sim.set_state(state.clone()).map_err(|e| e.to_string())?;
            if let Some((q, qd)) = &snapshot.modes {
                // Coordinates that do not combine to the state (another machine's kernels)
                // are dropped: the next step projects the state instead.
                sim.continue_from_modes(q, qd);
            }
        } else if !matches!(
            snapshot.phase,
            // Terminated and Error also when an error ended the run before initialization.
            Phase::Instantiated | Phase::InitializationMode | Phase::Terminated | Phase::Error
        ) {
            return Err("the FMU state has no simulation state for its phase".into());
        } else if let Some((_, sim)) = &mut self.simulation {
            // Before initialization the simulation is at rest.
            sim.reset();
        }
        self.phase = snapshot.phase;
        self.failure = None;
        self.parameters = snapshot.parameters.clone();
        self.input = snapshot.input;
        self.input_derivative = snapshot.input_derivative;
        self.last_step_input_rate = snapshot.last_step_input_rate;
        self.dri_commit = snapshot.dri_commit;
        self.start_time = snapshot.start_time;
        self.stop_time = snapshot.stop_time;
        self.last_successful_time = snapshot.last_successful_time;
        self.outputs_fresh = false;
        Ok(Status::Ok)
    }
}
