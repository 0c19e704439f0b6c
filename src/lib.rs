//! Lumped-mass model of the human spine under aircraft seat ejection (Unnikrishnan & Shankar):
//! head, 24 vertebrae and pelvis joined by 25 axial spring-damper discs, driven by the seat.
//!
//! The physics core knows nothing of FMI. [`interface`] is the model interface layer every
//! front end maps: the FMI 2.0 and FMI 3.0 C APIs (`fmi2`, `fmi3`, exported from the same
//! library), the command line and the Python package. The FMI front ends and their shared C
//! boundary helpers are the only places with `unsafe`; the compiler enforces it.
//!
//! Features: `fmi` (on by default) compiles the FMI front ends and their `#[no_mangle]` C
//! functions; the FMU's shared library (the `spine-ejection-fmu` crate) is built with it alone,
//! the Python extension without it. `cli` (on by default) is the command-line binary's crates.

// `unsafe` belongs to the C boundary only: the FMI front ends and their shared helpers allow it.
#![deny(unsafe_code)]

pub mod contact;
pub mod dri;
pub mod ejection;
pub mod expm;
#[cfg(feature = "fmi")]
#[allow(unsafe_code)]
#[deny(clippy::undocumented_unsafe_blocks)]
mod ffi;
pub mod filter;
#[cfg(feature = "fmi")]
#[allow(unsafe_code)]
#[deny(clippy::undocumented_unsafe_blocks)]
pub mod fmi2;
#[cfg(feature = "fmi")]
#[allow(unsafe_code)]
#[deny(clippy::undocumented_unsafe_blocks)]
pub mod fmi3;
pub mod fracture;
pub mod hermite;
// Parts of the interface layer (its phase tables, the logger's categories) serve the FMI front
// ends only; without them (the Python extension's build) they are unused, not dead.
#[cfg_attr(not(feature = "fmi"), allow(dead_code))]
pub mod interface;
pub mod lanes;
pub mod limits;
pub mod lti;
pub mod modal;
pub mod model;
pub mod newmark;
pub mod numerical;
pub mod occupant;
pub mod outputs;
pub mod parameter;
pub mod parameters;
pub mod peaks;
pub mod pulse;
pub mod risk;
pub mod simulation;
pub mod study;
pub mod subject;
pub mod tridiagonal;

pub use model::{Cushion, ModelOptions, SpineModel};
pub use outputs::{Outputs, Quantity};
pub use parameter::Parameter;
pub use parameters::Parameters;
pub use pulse::Pulse;
pub use simulation::{History, Simulation, Solver, State, simulate};
pub use subject::Subject;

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
    /// A ranged parameter or the input outside its range from [`limits`]; the front end may
    /// name `parameter` in its own convention.
    #[error("{parameter} = {value:?} is outside its range [{:?}, {:?}]", range.min, range.max)]
    OutOfRange {
        /// The parameter or input that is out of range.
        parameter: Parameter,
        /// The value it was given, in its SI unit.
        value: f64,
        /// The range it must lie in.
        range: limits::Range,
    },
    /// The numerics could not deliver a trustworthy result (a discretisation failed its own
    /// check, or a step would have produced a non-finite value); the state is unchanged.
    #[error("numerical failure: {0}")]
    Numerical(#[from] numerical::NumericalError),
    /// A file that cannot be read or written; the message names it.
    #[error("{0}")]
    Io(String),
}
