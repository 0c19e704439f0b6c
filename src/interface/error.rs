//! Why a call on an instance failed: the one error type of the interface layer, which the FMI
//! 2.0 and FMI 3.0 front ends log in the same words.

use std::fmt;

/// Why a call on an instance failed. The front end logs [`CallError::logged`] through the
/// importer's callback, naming the FMI function, and leaves the instance in the state FMI
/// prescribes after an error; the first error is kept, so that a call refused later names it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CallError {
    /// The state machine does not allow the call in the instance's state; the message names
    /// the state and the states the call is allowed in.
    NotAllowed(String),
    /// The call was refused (an argument, a pointer, a value out of range) or failed (the
    /// model); the message says which.
    Failed(String),
    /// A panic caught at the C boundary: an internal error of the FMU, with the panic's text.
    Internal(String),
}

impl CallError {
    /// The message the importer is sent when FMI function `function` fails with this error:
    /// `function: why`. No message of the interface names its function itself.
    pub fn logged(&self, function: &str) -> String {
        format!("{function}: {self}")
    }
}

impl fmt::Display for CallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CallError::NotAllowed(why) | CallError::Failed(why) => f.write_str(why),
            CallError::Internal(panic) => write!(f, "internal error: {panic}"),
        }
    }
}

impl std::error::Error for CallError {}

/// A message from the interface's own checks (which build their messages as `String`s) is a
/// refused or failed call.
impl From<String> for CallError {
    fn from(why: String) -> Self {
        CallError::Failed(why)
    }
}

impl From<&str> for CallError {
    fn from(why: &str) -> Self {
        CallError::Failed(why.to_owned())
    }
}

#[cfg(test)]
mod tests {
    use super::CallError;

    #[test]
    fn the_logged_message_names_the_function_once() {
        let refused = CallError::NotAllowed("not allowed in state Instantiated".into());
        assert_eq!(
            refused.logged("fmi2DoStep"),
            "fmi2DoStep: not allowed in state Instantiated"
        );
        let failed = CallError::from("value is NULL");
        assert_eq!(failed, CallError::Failed("value is NULL".into()));
        assert_eq!(
            failed.logged("fmi3GetFloat64"),
            "fmi3GetFloat64: value is NULL"
        );
        let panic = CallError::Internal("index out of bounds".into());
        assert_eq!(
            panic.logged("fmi2SetReal"),
            "fmi2SetReal: internal error: index out of bounds"
        );
    }
}
