//! The FMI state machine as one table: where each call is allowed.
//!
//! As Reference-FMUs' `fmi3Functions.c` does (a `MASK_fmi3DoStep`-style bit mask per function,
//! tested by `ASSERT_STATE` at the start of the call), each [`Call`] maps to one [`Mask`] of
//! the phases it may be made in, and [`check`] is the one test, consulted by
//! `Instance::require`. The mask is a constant for a given call and FMI version, so the test
//! is one AND on the hot path.
//!
//! The rules are the tables of FMI 2.0 (sections 3.2.3 for Model Exchange, 4.2.4 for
//! Co-Simulation) and the state descriptions of FMI 3.0 (sections 2.3, 3.2.1 and 4.2.1). An
//! FMI 3.0 instance never is in the Error state: an error leads to Terminated (FMI 3.0 section
//! 2.3.1). tests/fmi_state_machine.rs checks every function in every state against them.

use super::{CallError, FmiVersion};

/// The FMI states: Co-Simulation (fmi2DoStep is synchronous, so there is no step in
/// progress) and Model Exchange (event and continuous-time modes).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Instantiated (or reset), not yet initialising: parameters and start values may be set.
    Instantiated,
    /// Between entering and exiting initialisation mode.
    InitializationMode,
    /// Co-Simulation, initialised, between steps: ready for the next step.
    StepComplete,
    /// Co-Simulation after a discarded step: values may be read; the run can only be terminated
    /// or reset.
    StepFailed,
    /// Terminated: values may be read, time cannot advance; reset starts the run again.
    Terminated,
    /// After a call failed: values may still be read; reset or free the instance to go on.
    Error,
    /// Model Exchange event mode: discrete changes happen here.
    EventMode,
    /// Model Exchange continuous-time mode: the importer integrates the continuous states.
    ContinuousTimeMode,
}

/// Every phase, in declaration order (the order their names are listed in messages).
pub(crate) const ALL: [Phase; 8] = [
    Phase::Instantiated,
    Phase::InitializationMode,
    Phase::StepComplete,
    Phase::StepFailed,
    Phase::Terminated,
    Phase::Error,
    Phase::EventMode,
    Phase::ContinuousTimeMode,
];

/// A set of phases, one bit each.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Mask(u8);

impl Mask {
    /// The set of the given phases.
    pub(crate) const fn of(phases: &[Phase]) -> Mask {
        let mut bits = 0;
        let mut i = 0;
        while i < phases.len() {
            bits |= 1 << phases[i] as u8;
            i += 1;
        }
        Mask(bits)
    }

    /// Whether `phase` is in the set.
    #[inline]
    pub(crate) const fn contains(self, phase: Phase) -> bool {
        self.0 & (1 << phase as u8) != 0
    }
}

use Phase::{
    ContinuousTimeMode as CT, Error as ER, EventMode as EM, InitializationMode as IN,
    Instantiated as IS, StepComplete as SC, StepFailed as SF, Terminated as TE,
};

/// A call whose phases the table gives; functions with the same rule share one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Call {
    /// Allowed in every state: fmi2SetDebugLogging, the FMU-state functions, and the FMI 3.0
    /// functions this FMU answers the same way everywhere (clocks, variable dependencies,
    /// functions not provided).
    Any,
    /// fmi2SetupExperiment (and the experiment part of fmi3EnterInitializationMode).
    SetupExperiment,
    /// fmi2EnterInitializationMode, fmi3EnterInitializationMode.
    EnterInitializationMode,
    /// fmi2ExitInitializationMode, fmi3ExitInitializationMode.
    ExitInitializationMode,
    /// fmi2Terminate, fmi3Terminate of a Model Exchange instance.
    TerminateModelExchange,
    /// fmi2Terminate, fmi3Terminate of a Co-Simulation instance.
    TerminateCoSimulation,
    /// fmi2EnterEventMode, fmi3EnterEventMode (Model Exchange).
    EnterEventMode,
    /// fmi2NewDiscreteStates, fmi3UpdateDiscreteStates.
    NewDiscreteStates,
    /// fmi2EnterContinuousTimeMode, fmi3EnterContinuousTimeMode.
    EnterContinuousTimeMode,
    /// fmi2CompletedIntegratorStep, fmi3CompletedIntegratorStep.
    CompletedIntegratorStep,
    /// fmi2SetTime, fmi3SetTime.
    SetTime,
    /// fmi2SetContinuousStates, fmi3SetContinuousStates.
    SetContinuousStates,
    /// fmi2GetContinuousStates, fmi3GetContinuousStates.
    GetContinuousStates,
    /// fmi2GetDerivatives, fmi3GetContinuousStateDerivatives.
    GetDerivatives,
    /// fmi2GetEventIndicators, fmi3GetEventIndicators.
    GetEventIndicators,
    /// fmi2GetNominalsOfContinuousStates, fmi3GetNominalsOfContinuousStates.
    GetNominals,
    /// fmi3GetNumberOfContinuousStates, fmi3GetNumberOfEventIndicators.
    GetCounts,
    /// fmi2GetDirectionalDerivative, fmi3GetDirectionalDerivative, fmi3GetAdjointDerivative.
    GetDirectionalDerivative,
    /// fmi2GetRealOutputDerivatives, fmi3GetOutputDerivatives.
    GetOutputDerivatives,
    /// fmi2GetXXX and fmi3Get{VariableType}.
    GetValues,
    /// fmi2SetReal, fmi3SetFloat64 and fmi3SetFloat32: continuous values.
    SetContinuousValues,
    /// Integers, Booleans, Strings and Binaries: not in Model Exchange's continuous-time mode,
    /// where only continuous inputs may change (FMI 3.0 section 3.2.1).
    SetDiscreteValues,
    /// fmi2SetRealInputDerivatives.
    SetInputDerivatives,
    /// fmi2DoStep, fmi3DoStep.
    DoStep,
    /// fmi3EnterStepMode.
    EnterStepMode,
    /// fmi2GetStatus and its typed variants.
    GetStatus,
}

/// Where `call` is allowed by the standard `version`: the one table.
pub(crate) const fn allowed(version: FmiVersion, call: Call) -> Mask {
    use FmiVersion::{Fmi2, Fmi3};
    Mask::of(match (call, version) {
        (Call::Any, _) => &ALL,
        (Call::SetupExperiment | Call::EnterInitializationMode, _) => &[IS],
        (Call::ExitInitializationMode, _) => &[IN],
        (Call::TerminateModelExchange, _) => &[EM, CT],
        (Call::TerminateCoSimulation, _) => &[SC, SF],
        // FMI 2.0 also allows it in event mode (FMI 2.0 section 3.2.3), FMI 3.0 only from
        // continuous-time mode (FMI 3.0 sections 2.3.5 and 3.2.1).
        (Call::EnterEventMode, Fmi2) => &[EM, CT],
        (Call::EnterEventMode, Fmi3) => &[CT],
        (Call::NewDiscreteStates | Call::EnterContinuousTimeMode, _) => &[EM],
        (Call::CompletedIntegratorStep | Call::SetContinuousStates, _) => &[CT],
        // FMI 2.0: in Event Mode and Continuous-Time Mode (the table of FMI 2.0 section 3.2.3,
        // Reference-FMUs' `MASK_fmi2SetTime`): an importer may set the time at an event
        // instant. FMI 3.0: Continuous-Time Mode only (its Event Mode list, section 2.3.5, has
        // no fmi3SetTime).
        (Call::SetTime, Fmi2) => &[EM, CT],
        (Call::SetTime, Fmi3) => &[CT],
        // The continuous states, their derivatives, the event indicators (both versions) and
        // the nominals (FMI 3.0).
        (Call::GetContinuousStates | Call::GetEventIndicators, _)
        | (Call::GetDerivatives | Call::GetNominals, Fmi3) => &[IN, EM, CT, TE, ER],
        // fmi2GetDerivatives: not in Initialization Mode (FMI 2.0 section 3.2.3;
        // Reference-FMUs' `MASK_fmi2GetDerivatives`), unlike the continuous states and event
        // indicators.
        (Call::GetDerivatives, Fmi2) => &[EM, CT, TE, ER],
        // fmi2GetNominalsOfContinuousStates: in Instantiated, not in Initialization Mode (FMI
        // 2.0 section 3.2.3; Reference-FMUs' `MASK_fmi2GetNominalsOfContinuousStates`).
        (Call::GetNominals, Fmi2) => &[IS, EM, CT, TE, ER],
        // FMI 3.0.2 lists them in Instantiated (2.3.2) and Event Mode (2.3.5) only, but the
        // counts are constants and importers (the Reference FMUs' simulator, the `fmi` crate)
        // ask in the other modes too: answering there harms nothing, refusing would break them.
        (Call::GetCounts, _) => &[IS, IN, EM, CT, TE],
        (Call::GetDirectionalDerivative, _) | (Call::GetValues, Fmi2) => {
            &[IN, SC, SF, TE, ER, EM, CT]
        }
        // fmi3Get{VariableType}: also in Instantiated, for the start values (FMI 3.0 section
        // 2.3.2).
        (Call::GetValues, Fmi3) => &[IS, IN, SC, TE, EM, CT],
        (Call::GetOutputDerivatives, _) => &[SC, SF, TE, ER],
        (Call::SetContinuousValues, _) => &[IS, IN, SC, EM, CT],
        (Call::SetDiscreteValues, _) => &[IS, IN, SC, EM],
        (Call::SetInputDerivatives, _) => &[IS, IN, SC],
        (Call::DoStep, _) => &[SC],
        (Call::EnterStepMode, _) => &[EM],
        (Call::GetStatus, _) => &[SC, SF, TE],
    })
}

/// The standard's name of the state `phase` is: FMI 3.0 has one Step Mode where FMI 2.0
/// tells stepComplete from stepFailed, and no Error state.
pub(crate) fn state_name(version: FmiVersion, phase: Phase) -> Option<&'static str> {
    Some(match (version, phase) {
        (FmiVersion::Fmi3, Phase::StepComplete | Phase::StepFailed) => "StepMode",
        (FmiVersion::Fmi3, Phase::Error) => return None,
        (_, Phase::Instantiated) => "Instantiated",
        (_, Phase::InitializationMode) => "InitializationMode",
        (_, Phase::StepComplete) => "StepComplete",
        (_, Phase::StepFailed) => "StepFailed",
        (_, Phase::Terminated) => "Terminated",
        (_, Phase::Error) => "Error",
        (_, Phase::EventMode) => "EventMode",
        (_, Phase::ContinuousTimeMode) => "ContinuousTimeMode",
    })
}

/// Where an error leaves an instance: FMI 2.0's Error state (FMI 2.0 section 2.1.3); FMI 3.0
/// has none, its instance is Terminated (FMI 3.0 section 2.3.1).
pub(crate) const fn after_error(version: FmiVersion) -> Phase {
    match version {
        FmiVersion::Fmi2 => Phase::Error,
        FmiVersion::Fmi3 => Phase::Terminated,
    }
}

/// The one test of the state machine: whether `call` may be made in `phase`; if not, why, naming
/// the earlier error (`failure`) that put the instance where it is.
#[inline]
pub(crate) fn check(
    version: FmiVersion,
    phase: Phase,
    failure: Option<&str>,
    call: Call,
) -> Result<(), CallError> {
    let mask = allowed(version, call);
    if mask.contains(phase) {
        Ok(())
    } else {
        Err(CallError::NotAllowed(not_allowed(
            version, phase, failure, call, mask,
        )))
    }
}

#[cold]
fn not_allowed(
    version: FmiVersion,
    phase: Phase,
    failure: Option<&str>,
    call: Call,
    mask: Mask,
) -> String {
    let mut names: Vec<&str> = Vec::new();
    let allowed = ALL.iter().filter(|&&p| mask.contains(p));
    for name in allowed.filter_map(|&p| state_name(version, p)) {
        if !names.contains(&name) {
            names.push(name);
        }
    }
    // Where it may be called, apart from the state the instance is in: never read as "allowed
    // now".
    let only = format!("it is allowed only in {}", names.join(", "));
    let terminate = matches!(
        call,
        Call::TerminateModelExchange | Call::TerminateCoSimulation
    );
    match (failure, version) {
        // FMI 3.0 has no Error state: an fmi3Error puts the instance in Terminated (FMI 3.0
        // section 2.3.1, super state FMU State Settable). fmi3Terminate belongs to the super
        // state Initialized (section 2.3.4), not to Terminated (section 2.3.8), so a call there
        // is refused with fmi3Error, as section 2.2.4 requires for a call the state machine does
        // not allow and as Reference-FMUs' MASK_fmi3Terminate does; the run is over already.
        (Some(first), FmiVersion::Fmi3) if phase == after_error(version) && terminate => {
            format!(
                "not needed: the instance is terminated because of an earlier error ({first}), \
                 in state Terminated, where fmi3Terminate is not allowed ({only}); fmi3Reset, \
                 fmi3SetFMUState or fmi3FreeInstance go on from here"
            )
        }
        (Some(first), FmiVersion::Fmi3) if phase == after_error(version) => {
            format!(
                "not allowed in state Terminated: the instance is terminated because of an \
                 earlier error ({first}); {only}; fmi3Reset or a restored FMU state starts \
                 again"
            )
        }
        // FMI 2.0's Error state allows no fmi2Terminate (the tables of sections 3.2.3 and
        // 4.2.4; Reference-FMUs' MASK_fmi2Terminate).
        (Some(first), FmiVersion::Fmi2) if phase == after_error(version) => {
            format!(
                "not allowed in state Error, entered because of an earlier error ({first}); \
                 {only}; fmi2Reset or a restored FMU state starts again"
            )
        }
        _ => format!(
            "not allowed in state {}; {only}",
            state_name(version, phase).unwrap_or("Error"),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_mask_holds_exactly_its_phases() {
        let mask = Mask::of(&[Phase::StepComplete, Phase::ContinuousTimeMode]);
        for p in ALL {
            let expected = matches!(p, Phase::StepComplete | Phase::ContinuousTimeMode);
            assert_eq!(mask.contains(p), expected, "{p:?}");
        }
        assert!(
            ALL.iter()
                .all(|&p| allowed(FmiVersion::Fmi2, Call::Any).contains(p))
        );
    }
}
