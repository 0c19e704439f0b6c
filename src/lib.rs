//! Lumped-mass model of the human spine under aircraft seat ejection (Unnikrishnan & Shankar):
//! head, 24 vertebrae and pelvis joined by 25 axial spring-damper discs, driven by the seat.
//!
//! The physics core knows nothing of FMI. [`interface`] is the model interface layer the FMI
//! 2.0 and FMI 3.0 C APIs (`fmi2`, `fmi3`, exported from the same library) map. The command
//! line and the Python package do not go through it: they drive the core directly
//! ([`Parameters`], [`Simulation`], [`simulate`], [`study`]), with the same parameter table and
//! ranges. The FMI front ends and their shared C boundary helpers are the only places with
//! `unsafe`; the compiler enforces it.
//!
//! Features: `fmi` (on by default) compiles the FMI front ends and their `#[no_mangle]` C
//! functions; the FMU's shared library (the `spine-ejection-fmu` crate) is built with it alone,
//! the Python extension without it. `cli` (on by default) is the command-line binary's crates.

// `unsafe` belongs to the C boundary only: the FMI front ends and their shared helpers allow it.
#![deny(unsafe_code)]

pub mod contact;
pub mod dri;
pub mod ejection;
mod error;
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
pub mod frequency;
pub mod hermite;
// Parts of the interface layer (its phase tables, the logger's categories) serve the FMI front
// ends only; without them (the Python extension's build) they are unused, not dead.
#[cfg_attr(not(feature = "fmi"), allow(dead_code))]
pub mod interface;
pub mod lanes;
pub mod levels;
pub mod limits;
pub mod lti;
pub mod modal;
pub mod model;
pub mod newmark;
pub mod numerical;
pub mod occupant;
pub mod outputs;
pub mod parameter;
pub mod parameter_table;
pub mod parameters;
pub mod peaks;
pub mod pulse;
pub mod risk;
pub mod simulation;
pub mod study;
pub mod subject;
pub mod tridiagonal;

pub use error::{Chattering, Error, StepTooLong};
pub use model::{Cushion, ModelOptions, SpineModel};
pub use outputs::{Outputs, Quantity};
pub use parameter::Parameter;
pub use parameters::Parameters;
pub use pulse::Pulse;
pub use simulation::{History, Simulation, Solver, State, simulate};
pub use subject::Subject;
