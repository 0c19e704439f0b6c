//! The FMI 2.0 Co-Simulation interface of the `SpineEjection` FMU over the physics core.
//!
//! `modelDescription.xml` (repository root) is the single source of truth of the variables:
//! build.rs turns it into [`interface::VARIABLES`], and [`interface::Binding`] maps each name onto
//! the core (`Quantity::parse` for the outputs, `<body>.m` / `<disc>.k` patterns for the subject).
//! This module is the only place in the crate with `unsafe`: the exported C functions in
//! `exports` check every pointer and hand safe slices to the instance logic.

mod exports;
mod instance;
pub mod interface;
mod snapshot;
pub mod types;

pub use exports::*;
pub use instance::{Parameters, Phase, resource_path_from_uri};
pub use snapshot::{FORMAT_VERSION as STATE_FORMAT_VERSION, Snapshot};
pub use types::*;
