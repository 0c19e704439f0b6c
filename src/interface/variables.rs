//! The variable table (the list of [`super::description`]), the mapping of each variable name
//! onto the core, and the guid.

use std::sync::LazyLock;

use super::units::REAL_TYPES;
use crate::outputs::Quantity;
use crate::parameter::Parameter;
use crate::subject::{BODY_COUNT, BODY_NAMES};

pub use super::types::{Causality, Kind, Start, Variability, Variable};

/// Every variable, in value-reference order.
pub static VARIABLES: LazyLock<Vec<Variable>> = LazyLock::new(super::description::variables);

/// Whether `pattern` stands in `text` at `at`.
const fn matches_at(text: &[u8], pattern: &[u8], at: usize) -> bool {
    if at + pattern.len() > text.len() {
        return false;
    }
    let mut i = 0;
    while i < pattern.len() {
        if text[at + i] != pattern[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The guid of the interface text of a model description (from `<ModelVariables` to the last
/// `</ModelStructure>`): the FNV-1a-128 hash of it, a CR before LF left out (a checkout with
/// Windows line ends has the same guid), as `{8-4-4-4-12}` hex digits; so the guid changes
/// whenever the interface does. `None` if the text has no such part. A `const fn`, so that the
/// library's own guid is computed when it is compiled.
pub const fn interface_guid_bytes(text: &[u8]) -> Option<[u8; 38]> {
    const START: &[u8] = b"<ModelVariables";
    const END: &[u8] = b"</ModelStructure>";
    let mut start = 0;
    while !matches_at(text, START, start) {
        if start >= text.len() {
            return None;
        }
        start += 1;
    }
    let mut end = text.len();
    loop {
        if end < start + END.len() {
            return None;
        }
        if matches_at(text, END, end - END.len()) {
            break;
        }
        end -= 1;
    }
    let mut hash: u128 = 0x6c62272e07bb014262b821756295c58d;
    let mut i = start;
    while i < end {
        if !(text[i] == b'\r' && i + 1 < end && text[i + 1] == b'\n') {
            hash = (hash ^ text[i] as u128).wrapping_mul(0x0000000001000000000000000000013B);
        }
        i += 1;
    }
    let mut guid = *b"{00000000-0000-0000-0000-000000000000}";
    let (mut at, mut digit) = (guid.len() - 2, 0);
    while digit < 32 {
        if guid[at] == b'-' {
            at -= 1;
        }
        guid[at] = b"0123456789abcdef"[(hash >> (4 * digit) & 0xf) as usize];
        at -= 1;
        digit += 1;
    }
    Some(guid)
}

/// [`interface_guid_bytes`] as text.
pub fn interface_guid(model_description: &str) -> Option<String> {
    interface_guid_bytes(model_description.as_bytes())
        .map(|guid| String::from_utf8_lossy(&guid).into_owned())
}

/// The guid (FMI 2.0) and instantiationToken (FMI 3.0): that of the committed
/// modelDescription.xml, which the packaging step writes from the description and a test keeps
/// equal to what it writes. Computed at compile time.
pub const GUID: &str = match interface_guid_bytes(include_bytes!("../../modelDescription.xml")) {
    Some(ref guid) => match std::str::from_utf8(guid) {
        Ok(text) => text,
        Err(_) => panic!("a guid is ASCII"),
    },
    None => panic!("modelDescription.xml has no interface text"),
};

/// A continuous state of the Model Exchange interface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum StateVariable {
    /// `<body>.x`, displacement relative to the seat (m).
    X(usize),
    /// `<body>.v`, velocity relative to the seat (m/s).
    V(usize),
    /// `DRI.x`, the DRI model's deflection δ (m).
    DriX,
    /// `DRI.v`, its rate (m/s).
    DriV,
}

/// Length of the continuous state vector: x and v of every body, then the DRI oscillator.
pub const STATE_COUNT: usize = 2 * BODY_COUNT + 2;

impl StateVariable {
    /// Position in the state vector (the order of ModelStructure/Derivatives).
    pub fn slot(self) -> usize {
        match self {
            StateVariable::X(i) => i,
            StateVariable::V(i) => BODY_COUNT + i,
            StateVariable::DriX => 2 * BODY_COUNT,
            StateVariable::DriV => 2 * BODY_COUNT + 1,
        }
    }

    fn parse(name: &str) -> Option<StateVariable> {
        match name {
            "DRI.x" => return Some(StateVariable::DriX),
            "DRI.v" => return Some(StateVariable::DriV),
            _ => {}
        }
        let (level, what) = name.split_once('.')?;
        let body = BODY_NAMES.iter().position(|b| *b == level)?;
        match what {
            "x" => Some(StateVariable::X(body)),
            "v" => Some(StateVariable::V(body)),
            _ => None,
        }
    }
}

/// What a variable means to the core.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    /// The independent variable (FMI 3.0 declares it; FMI 2.0 has time implicitly).
    Time,
    /// `seat_acceleration`, the input a(t) (m/s², positive up).
    SeatAcceleration,
    /// An output quantity of the core.
    Output(Quantity),
    /// A continuous state (Model Exchange; readable in both interfaces).
    State(StateVariable),
    /// `der(<state>)`, the time derivative of a continuous state.
    Derivative(StateVariable),
    /// A parameter of the table ([`crate::parameter`]).
    Parameter(Parameter),
    /// An event indicator of the contact cushion ([`super::events`]), by its index.
    EventIndicator(usize),
}

impl Binding {
    /// The core meaning of a variable name; `None` for a name the FMU does not know.
    pub fn of(name: &str) -> Option<Binding> {
        if name == "seat_acceleration" {
            return Some(Binding::SeatAcceleration);
        }
        if let Some(k) = super::events::INDICATOR_NAMES
            .iter()
            .position(|n| *n == name)
        {
            return Some(Binding::EventIndicator(k));
        }
        if let Some(parameter) = Parameter::parse(name) {
            return Some(Binding::Parameter(parameter));
        }
        if let Some(q) = Quantity::parse(name) {
            return Some(Binding::Output(q));
        }
        if let Some(state) = name
            .strip_prefix("der(")
            .and_then(|rest| rest.strip_suffix(')'))
        {
            return StateVariable::parse(state).map(Binding::Derivative);
        }
        StateVariable::parse(name).map(Binding::State)
    }
}

/// A variable with its core meaning.
#[derive(Debug, Clone, Copy)]
pub struct Bound {
    /// The variable as described.
    pub variable: &'static Variable,
    /// What it means to the core.
    pub binding: Binding,
}

/// Every variable, indexed by value reference (dense from 0 but for FMI 3.0's `time`).
pub static BY_VALUE_REFERENCE: LazyLock<Vec<Option<Bound>>> = LazyLock::new(|| {
    let end = VARIABLES
        .iter()
        .map(|v| v.value_reference as usize + 1)
        .max()
        .unwrap_or(0);
    let mut table = vec![None; end];
    for variable in VARIABLES.iter() {
        let binding = Binding::of(&variable.name).unwrap_or_else(|| {
            panic!(
                "the description declares {}, which the FMU does not implement",
                variable.name
            )
        });
        let slot = &mut table[variable.value_reference as usize];
        assert!(slot.is_none(), "{} reuses a value reference", variable.name);
        *slot = Some(Bound { variable, binding });
    }
    table
});

/// FMI 3.0's independent variable `time`: it takes the first free value reference, after the
/// variables of the first interface and before the parameters added since (FMI 2.0 declares no
/// time variable).
pub static TIME: LazyLock<Variable> = LazyLock::new(|| Variable {
    name: "time".into(),
    value_reference: BY_VALUE_REFERENCE
        .iter()
        .position(Option::is_none)
        .unwrap_or(BY_VALUE_REFERENCE.len()) as u32,
    description: "Simulation time".into(),
    causality: Causality::Independent,
    variability: Variability::Continuous,
    kind: Kind::Real,
    start: None,
    unit: "s",
    declared_type: None,
    range: None,
    derivative_of: None,
});

/// The variable with value reference `vr`, if any.
pub fn lookup(vr: u32) -> Option<Bound> {
    BY_VALUE_REFERENCE.get(vr as usize).copied().flatten()
}

/// The variable named `name`, if any.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.name == name)
}

/// A continuous state of the state vector, with its variables.
#[derive(Debug, Clone, Copy)]
pub struct StateEntry {
    /// Which state it is.
    pub state: StateVariable,
    /// Value reference of `<state>`.
    pub value_reference: u32,
    /// Value reference of `der(<state>)`.
    pub derivative: u32,
    /// The nominal of the state's declared type (1 without one).
    pub nominal: f64,
}

/// The state vector, in the order of the `der(...)` variables (that of the model descriptions'
/// ModelStructure). Panics if that order is not the one the FMU computes in
/// ([`StateVariable::slot`]).
pub static STATE_VECTOR: LazyLock<Vec<StateEntry>> = LazyLock::new(|| {
    let vector: Vec<StateEntry> = VARIABLES
        .iter()
        .filter_map(|d| Some((d.value_reference, d.derivative_of?)))
        .enumerate()
        .map(|(k, (derivative, state))| {
            let (s, d) = (lookup(state), lookup(derivative));
            match (s.map(|b| b.binding), d.map(|b| b.binding)) {
                (Some(Binding::State(s)), Some(Binding::Derivative(d)))
                    if s == d && s.slot() == k =>
                {
                    let nominal = lookup(state)
                        .and_then(|b| b.variable.declared_type)
                        .and_then(|t| REAL_TYPES.iter().find(|r| r.name == t))
                        .and_then(|r| r.nominal)
                        .unwrap_or(1.0);
                    StateEntry {
                        state: s,
                        value_reference: state,
                        derivative,
                        nominal,
                    }
                }
                _ => panic!(
                    "derivative {k} (value references {state}, {derivative}) is not state {k} \
                     of the FMU's state vector"
                ),
            }
        })
        .collect();
    assert_eq!(vector.len(), STATE_COUNT, "continuous states described");
    vector
});
