//! The model interface layer: everything an FMU front end needs that is not a C ABI. The variable
//! table and what each variable means to the core ([`variables`]), parameters and their
//! validation, the instance state machine, outputs, Model Exchange states, derivatives and
//! directional derivatives, the DRI bookkeeping and the versioned FMU state ([`snapshot`]).
//!
//! The FMI 2.0 and FMI 3.0 front ends (`crate::fmi2`, `crate::fmi3`) only check pointers, turn
//! them into slices and map the FMI function onto one call of [`Instance`]; each reports its own
//! [`Status`] and sends messages through its own [`LogSink`].

mod co_simulation;
mod consistency;
pub mod description;
pub mod error;
pub mod events;
pub(crate) mod instance;
pub(crate) mod logger;
mod model_exchange;
mod output_cache;
pub mod parameters;
pub(crate) mod phase;
pub mod snapshot;
pub mod structure;
pub mod types;
mod units;
mod values;
pub mod variables;

pub use error::CallError;
pub use instance::Instance;
pub use parameters::Parameters;
pub use phase::Phase;
pub use snapshot::Snapshot;

use std::ffi::CStr;

/// The outcome of a call that did what it was asked, as FMI states it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Done as asked (`fmi2OK`, `fmi3OK`).
    Ok,
    /// Done, with something the importer should know logged (`fmi2Warning`, `fmi3Warning`).
    Warning,
    /// Not done, the instance still usable (`fmi2Discard`, `fmi3Discard`).
    Discard,
    /// Failed; the instance is in the error state (`fmi2Error`, `fmi3Error`).
    Error,
    /// Failed so that no instance can be trusted any more (`fmi2Fatal`, `fmi3Fatal`).
    Fatal,
}

/// A successful call's status, or the reason it failed (the front end logs it, naming the
/// function, and puts the instance in the error state).
pub type CallResult = Result<Status, CallError>;

/// Which FMI interface an instance was created for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InterfaceType {
    /// Model Exchange: the importer integrates the continuous states.
    ModelExchange = 0,
    /// Co-Simulation: the FMU steps itself (`DoStep`).
    CoSimulation = 1,
}

/// The FMI version a front end implements, for the few places where the two standards' state
/// machines differ.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0: an error leaves the instance in the Error state.
    Fmi2,
    /// FMI 3.0: an error leaves the instance Terminated.
    Fmi3,
}

/// Where an instance's messages go: the importer's callback, as a front end holds it. It is a
/// plain value, copied before each message, because the importer may free the instance from
/// inside the callback.
pub trait LogSink: Copy {
    /// Marks a live instance of this front end, so that a stale or foreign pointer (or one of
    /// the other FMI version) is refused rather than used.
    const MAGIC: u64;
    /// The standard whose state machine the instance follows.
    const VERSION: FmiVersion;
    /// Sends one message to the importer, as from instance `instance_name`.
    fn emit(&self, instance_name: &CStr, status: Status, category: &str, message: &str);
}

/// A Boolean as a front end's C type holds it (FMI 2.0 `int`, FMI 3.0 `bool` read as its byte).
pub trait BooleanValue: Copy {
    /// The C value of `b` (1 or 0).
    fn from_bool(b: bool) -> Self;
    /// Whether the C value means true (any nonzero `int` or byte).
    fn is_true(self) -> bool;
}

/// FMI 3.0's `bool` as the byte in the importer's memory: any byte but 0 is true.
impl BooleanValue for u8 {
    fn from_bool(b: bool) -> Self {
        u8::from(b)
    }
    fn is_true(self) -> bool {
        self != 0
    }
}

/// A Rust `bool` of the crate's own (never one read from foreign memory).
impl BooleanValue for bool {
    fn from_bool(b: bool) -> Self {
        b
    }
    fn is_true(self) -> bool {
        self
    }
}

impl BooleanValue for i32 {
    fn from_bool(b: bool) -> Self {
        b as i32
    }
    fn is_true(self) -> bool {
        self != 0
    }
}

/// An integer as a front end's C type holds it (FMI 2.0 `int`, FMI 3.0 `int64_t` for
/// enumerations).
pub trait IntegerValue: Copy {
    /// The C value of a model integer.
    fn from_i32(i: i32) -> Self;
    /// The value, or `None` when it does not fit the model's 32-bit integers.
    fn to_i32(self) -> Option<i32>;
    /// The value widened to 64 bits (for messages that quote it).
    fn to_i64(self) -> i64;
}

impl IntegerValue for i32 {
    fn from_i32(i: i32) -> Self {
        i
    }
    fn to_i32(self) -> Option<i32> {
        Some(self)
    }
    fn to_i64(self) -> i64 {
        i64::from(self)
    }
}

impl IntegerValue for i64 {
    fn from_i32(i: i32) -> Self {
        i64::from(i)
    }
    fn to_i32(self) -> Option<i32> {
        i32::try_from(self).ok()
    }
    fn to_i64(self) -> i64 {
        self
    }
}
