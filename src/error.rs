//! The errors of the core.

use crate::numerical::NumericalError;
use crate::parameter::OutOfRange;

/// Errors of the core; each message names what was wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A subject file that does not parse or lacks or misnames a level.
    #[error("invalid subject: {0}")]
    InvalidSubject(String),
    /// A parameter or option that is not acceptable beyond its range (e.g. Newmark with
    /// 2β < γ, an unknown filter class, a stop time that is not a whole number of steps).
    #[error("invalid parameter: {0}")]
    InvalidParameter(String),
    /// A step or an input series that cannot be taken: a step size that is not positive, more
    /// Newmark sub-steps than allowed, sample times that do not increase.
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// A pulse table or file that is malformed: too few or non-finite samples, times that do
    /// not increase from t ≥ 0, a missing column.
    #[error("invalid pulse: {0}")]
    InvalidPulse(String),
    /// A state to restore that does not fit the model (wrong sizes) or holds a non-finite value.
    #[error("invalid state: {0}")]
    InvalidState(String),
    /// A ranged parameter or the input outside its range ([`crate::parameter::Parameter::check`]).
    #[error(transparent)]
    OutOfRange(#[from] OutOfRange),
    /// The numerics could not deliver a trustworthy result (a discretisation failed its own
    /// check, or a step would have produced a non-finite value); the state is unchanged.
    #[error("numerical failure: {0}")]
    Numerical(#[from] NumericalError),
    /// The contact cushion switched regime more often inside one step than the contact
    /// integrator locates ([`crate::contact::MAX_SWITCHES`]): chattering. The step is refused
    /// with the state unchanged; shorter steps may pass. A Co-Simulation step is discarded
    /// for it rather than failed.
    #[error("numerical failure: {0}")]
    Chattering(Chattering),
    /// A contact step longer than the contact integrator screens in bounded work
    /// ([`crate::contact::ContactIntegrator::longest_step`]). Refused at once with the state
    /// unchanged; a Co-Simulation step is discarded for it rather than failed.
    #[error("invalid input: {0}")]
    StepTooLong(StepTooLong),
    /// A file that cannot be read or written; the message names it.
    #[error("{0}")]
    Io(String),
}

/// The contact switched more often inside one step than [`crate::contact::MAX_SWITCHES`]
/// (chattering, Zeno contact): where, and how long the step was.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "the contact switches more than {max_switches} times in one step of {step:?} s \
     (chattering, refused at {at:?} s into it); take shorter steps"
)]
pub struct Chattering {
    /// The most switches one step may hold.
    pub max_switches: usize,
    /// The step's length (s).
    pub step: f64,
    /// How far into the step (s) the switch past the last one allowed was found.
    pub at: f64,
}

/// A contact step too long to screen for switches in bounded work: how long it was and the
/// longest step that is taken.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error(
    "a step of {step:?} s from the {regime} regime is too long for the contact cushion (its \
     switches are screened in pieces of at most {piece:?} s, at most {pieces} of them); take \
     steps of at most {longest:?} s"
)]
pub struct StepTooLong {
    /// The step's length (s).
    pub step: f64,
    /// The regime the step starts from.
    pub regime: &'static str,
    /// The longest piece screened whole (s).
    pub piece: f64,
    /// The most pieces one step is screened in.
    pub pieces: u64,
    /// The longest step taken (s).
    pub longest: f64,
}

#[cfg(test)]
mod tests {
    use crate::filter::{ChannelFrequencyClass, cfc_filter};
    use crate::newmark::{NewmarkParameters, substep_count};

    /// Numbers in the core's messages print in their shortest round-trip form (`1e300`,
    /// `1e-300`), never as hundreds of digits.
    #[test]
    fn numbers_in_core_errors_print_short() {
        let messages = [
            (substep_count(1e300, 2e-4).unwrap_err(), ["1e300", "0.0002"]),
            (
                NewmarkParameters {
                    gamma: 1e300,
                    beta: -5e-324,
                }
                .validate()
                .unwrap_err(),
                ["1e300", "-5e-324"],
            ),
            (
                crate::model::rayleigh_coefficients(1e300, -1.0, 1e-300, 0.0).unwrap_err(),
                ["1e300", "1e-300"],
            ),
            (
                crate::ejection::ramp_rate(-1e300, 1.0).unwrap_err(),
                ["-1e300", "-1e300"],
            ),
            (
                cfc_filter(
                    &[0.0, 1.0],
                    1e300,
                    ChannelFrequencyClass::from_number(60).unwrap(),
                )
                .unwrap_err(),
                ["1e-300", "Hz"],
            ),
        ];
        for (error, needles) in messages {
            let text = error.to_string();
            assert!(text.len() < 200, "{} characters: {text}", text.len());
            for needle in needles {
                assert!(text.contains(needle), "{needle} in {text}");
            }
        }
    }
}
