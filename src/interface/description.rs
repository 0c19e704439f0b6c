//! The one description of the FMU's interface, in Rust: identity, units, types, log categories,
//! the default experiment and every variable with its value reference, unit, range, start value
//! and description. The variable table of [`super::variables`] is this list; the packaging step
//! writes modelDescription.xml (FMI 2.0) and fmi3/modelDescription.xml from it, with the
//! dependencies of [`super::structure`], and a test requires the committed files to be what it
//! writes.
//!
//! Names come from the core (bodies, discs, outputs), and the input and every parameter from the
//! parameter table ([`crate::parameter`]: names, types, start values, ranges and descriptions),
//! so none of them is written twice.

use crate::dri::{DRI_OMEGA, DRI_ZETA};
use crate::limits::Range;
use crate::outputs::Quantity;
use crate::subject::{BODY_COUNT, BODY_NAMES};
use crate::{levels::between, parameter::Parameter};

use super::types::{Causality, Kind, Start, Variability, Variable};
use super::units::unit_of;
pub use super::units::{ENUMERATION_TYPES, EnumerationType, REAL_TYPES, RealType, UNITS, Unit};

/// The `modelName` of both model descriptions.
pub const MODEL_NAME: &str = "SpineEjection";
/// The library's name in the FMU, for both interfaces and both FMI versions.
pub const MODEL_IDENTIFIER: &str = "SpineEjection";
/// The model descriptions' `description` of the model.
pub const DESCRIPTION: &str = "Lumped-mass model of the human spine under aircraft seat ejection \
     (Unnikrishnan and Shankar): head, 24 vertebrae and pelvis joined by 25 axial spring-damper \
     discs, driven by the seat acceleration";
/// The model's `version`: the crate's version.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
/// The model's `license`: the crate's licence expression.
pub const LICENSE: &str = env!("CARGO_PKG_LICENSE");
/// The `generationTool`: the writer of the model descriptions.
pub const GENERATION_TOOL: &str = "spine-ejection packaging (src/interface/description.rs)";

/// DefaultExperiment start time (s); the default experiment is the paper's 0.5 s at 1 ms.
pub const DEFAULT_START_TIME: f64 = 0.0;
/// DefaultExperiment stop time (s).
pub const DEFAULT_STOP_TIME: f64 = 0.5;
/// DefaultExperiment step size (s).
pub const DEFAULT_STEP_SIZE: f64 = 1e-3;

pub use crate::parameter::{DEFAULT_NEWMARK_STEP, SOLVER_EXACT, SOLVER_NEWMARK};

pub use super::events::NUMBER_OF_EVENT_INDICATORS;
use super::events::{INDICATOR_DESCRIPTIONS, INDICATOR_NAMES};

/// Log categories: (name, description).
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    (
        "logEvents",
        "Mode changes of the instance: instantiation, initialization, reset, termination",
    ),
    ("logStatusWarning", "Calls that returned Warning"),
    (
        "logStatusError",
        "Calls that returned Error, with the reason (always logged)",
    ),
    ("logAll", "Everything above"),
];

/// Builds the list in value-reference order, skipping the given number of value references
/// (those of FMI 3.0's `time`).
struct List(Vec<Variable>, u32);

impl List {
    fn push(
        &mut self,
        name: String,
        description: String,
        (causality, variability): (Causality, Variability),
        declared_type: Option<&'static str>,
        start: Option<Start>,
        range: Option<Range>,
    ) -> u32 {
        let value_reference = self.0.len() as u32 + self.1;
        let enumeration = ENUMERATION_TYPES
            .iter()
            .any(|t| Some(t.name) == declared_type);
        let kind = match start {
            Some(Start::Boolean(_)) => Kind::Boolean,
            Some(Start::Integer(_)) if enumeration => Kind::Enumeration,
            Some(Start::Integer(_)) => Kind::Integer,
            _ => Kind::Real,
        };
        self.0.push(Variable {
            name,
            value_reference,
            description,
            causality,
            variability,
            kind,
            start,
            unit: declared_type.map_or("", unit_of),
            declared_type,
            range,
            derivative_of: None,
        });
        value_reference
    }

    fn output(
        &mut self,
        quantity: Quantity,
        description: String,
        declared_type: Option<&'static str>,
    ) {
        let name = quantity.name();
        self.push(name, description, OUTPUT, declared_type, None, None);
    }

    fn parameter(
        &mut self,
        name: &str,
        description: String,
        declared_type: Option<&'static str>,
        start: Start,
        range: Option<Range>,
    ) {
        self.push(
            name.into(),
            description,
            PARAMETER,
            declared_type,
            Some(start),
            range,
        );
    }
}

const OUTPUT: (Causality, Variability) = (Causality::Output, Variability::Continuous);
const PARAMETER: (Causality, Variability) = (Causality::Parameter, Variability::Fixed);
const LOCAL: (Causality, Variability) = (Causality::Local, Variability::Continuous);

/// Every variable of the interface, in this order, value references dense from 0: the input,
/// the outputs, the parameters of the first interface, the continuous states (the state
/// vector's order) and their derivatives; then, after the value reference of FMI 3.0's `time`,
/// the parameters added since ([`Parameter::APPENDED_FROM`]).
pub fn variables() -> Vec<Variable> {
    let mut list = List(Vec::new(), 0);
    let input = Parameter::SeatAcceleration.spec();
    list.push(
        input.name,
        input.description,
        (Causality::Input, Variability::Continuous),
        input.declared_type,
        Some(input.start),
        input.range,
    );
    // The outputs added since the first interface are declared after the parameters of the
    // contact law (below), so that no earlier value reference moves.
    let mut added = Vec::new();
    for quantity in Quantity::all(true) {
        let (description, declared_type) = match quantity {
            Quantity::CushionForce
            | Quantity::Risk(_)
            | Quantity::RiskMax
            | Quantity::RiskLevel
            | Quantity::DriInjuryProbability => {
                added.push(quantity);
                continue;
            }
            Quantity::Compression(j) => (
                format!(
                    "Compression of the disc between {}, positive when the disc shortens (m)",
                    between(j)
                ),
                Some("Compression"),
            ),
            Quantity::DiscForce(j) => (
                format!(
                    "Axial force in the disc between {}, k*(compression + beta*rate), positive \
                     in compression (N)",
                    between(j)
                ),
                Some("Force"),
            ),
            Quantity::BodyForce(i) => {
                let rigid = if i + 1 == BODY_COUNT {
                    " (m_Pelvis * seat_acceleration with a rigid seat)"
                } else {
                    ""
                };
                (
                    format!(
                        "Net vertical force on {}, m*(absolute acceleration), positive up \
                         (N){rigid}",
                        BODY_NAMES[i]
                    ),
                    Some("Force"),
                )
            }
            Quantity::SeatForce => (
                "Force of the seat on the occupant, positive up: the rate of change of the \
                 occupant's momentum, plus the weight when gravity > 0 (N)"
                    .into(),
                Some("Force"),
            ),
            Quantity::HeadAcceleration => (
                "Absolute vertical acceleration of the head, positive up (m/s2)".into(),
                Some("Acceleration"),
            ),
            Quantity::Dri => (
                format!(
                    "Dynamic Response Index of the seat acceleration: omega_n^2*delta/g of the \
                     standard SDOF model (omega_n = {DRI_OMEGA} rad/s, zeta = {DRI_ZETA})"
                ),
                None,
            ),
            Quantity::DriMax => (
                "Running maximum of DRI since the start; ejection-seat standards set DRI <= 18. \
                 Co-Simulation: the exact continuous-time maximum, found inside every step. \
                 Model Exchange: the largest of the current DRI and the maxima, over every \
                 accepted integrator step (CompletedIntegratorStep, event mode), of the cubic \
                 Hermite interpolant of the DRI states between the step's ends, so as accurate \
                 as the importer's solver"
                    .into(),
                None,
            ),
            Quantity::CushionCompression => (
                "Compression of the seat cushion, positive when it shortens (m); 0 when \
                 cushion = false"
                    .into(),
                Some("Compression"),
            ),
        };
        list.output(quantity, description, declared_type);
    }
    for parameter in Parameter::all().take(Parameter::APPENDED_FROM) {
        let spec = parameter.spec();
        list.parameter(
            &spec.name,
            spec.description,
            spec.declared_type,
            spec.start,
            spec.range,
        );
    }

    let pelvis = BODY_COUNT - 1;
    let mut states = Vec::new();
    for (i, body) in BODY_NAMES.iter().enumerate() {
        let rigid = if i == pelvis {
            " With the rigid seat (cushion = false) the pelvis is strapped to the seat and this \
             state is identically 0 (its derivative is 0 and a value set for it is ignored); it \
             moves with cushion = true."
        } else {
            ""
        };
        let name = format!("{body}.x");
        let description = format!(
            "Displacement of {body} relative to the seat, positive up (m); continuous \
             state.{rigid}"
        );
        states.push((
            list.push(name, description, LOCAL, Some("Displacement"), None, None),
            "Velocity",
        ));
    }
    for (i, body) in BODY_NAMES.iter().enumerate() {
        let rigid = if i == pelvis {
            " Identically 0 with the rigid seat (cushion = false); it moves with cushion = true."
        } else {
            ""
        };
        let name = format!("{body}.v");
        let description = format!(
            "Velocity of {body} relative to the seat, positive up (m/s); continuous \
             state.{rigid}"
        );
        states.push((
            list.push(name, description, LOCAL, Some("Velocity"), None, None),
            "Acceleration",
        ));
    }
    let dri_x = list.push(
        "DRI.x".into(),
        "Deflection delta of the DRI model (m), positive in compression; continuous state; \
         DRI = omega_n^2*delta/g"
            .into(),
        LOCAL,
        Some("Displacement"),
        None,
        None,
    );
    states.push((dri_x, "Velocity"));
    let dri_v = list.push(
        "DRI.v".into(),
        "Deflection rate of the DRI model (m/s); continuous state".into(),
        LOCAL,
        Some("Velocity"),
        None,
        None,
    );
    states.push((dri_v, "Acceleration"));
    for (state, rate_type) in states {
        let state_name = list.0[state as usize].name.clone();
        list.push(
            format!("der({state_name})"),
            format!("Time derivative of {state_name}"),
            LOCAL,
            Some(rate_type),
            None,
            None,
        );
        let at = list.0.len() - 1;
        list.0[at].derivative_of = Some(state);
    }
    // FMI 3.0's `time` keeps the first value reference after the variables above; the
    // parameters added since follow it.
    list.1 = 1;
    let appended = |list: &mut List, parameters: &mut dyn Iterator<Item = Parameter>| {
        for parameter in parameters {
            let spec = parameter.spec();
            list.parameter(
                &spec.name,
                spec.description,
                spec.declared_type,
                spec.start,
                spec.range,
            );
        }
    };
    let before_added_outputs = ADDED_OUTPUTS_AFTER - Parameter::APPENDED_FROM;
    appended(
        &mut list,
        &mut Parameter::all()
            .skip(Parameter::APPENDED_FROM)
            .take(before_added_outputs),
    );
    for quantity in added {
        let (description, declared_type) = added_output(quantity);
        // Every output is a Real, `risk_level` too: co-simulation masters (cofmupy 1.0.0) read
        // each output with fmi2GetReal / fmi3GetFloat64. It is `continuous`, as `risk_max`: in
        // Model Exchange both change at accepted integrator steps, which are not events, and
        // only `continuous` allows that (FMI 2.0 section 2.2.7, FMI 3.0 section 2.4.7.4:
        // a `discrete` variable changes only at events).
        list.output(quantity, description, declared_type);
    }
    for (name, description) in INDICATOR_NAMES.iter().zip(INDICATOR_DESCRIPTIONS) {
        let declared_type = if name.ends_with("force") {
            "Force"
        } else {
            "Compression"
        };
        list.push(
            (*name).into(),
            description.into(),
            LOCAL,
            Some(declared_type),
            None,
            None,
        );
    }
    appended(&mut list, &mut Parameter::all().skip(ADDED_OUTPUTS_AFTER));
    list.0
}

/// The table position after which the added outputs (cushion force, fracture risk, injury
/// probability) and the event indicators are declared: after the contact law's parameters.
/// A parameter added later goes after them, so that their value references stay.
const ADDED_OUTPUTS_AFTER: usize = match Parameter::CushionBottomStiffness.index() {
    Some(k) => k + 1,
    None => panic!("cushion.k_bottom is in the table"),
};

/// The description and declared type of an output added after the first interface.
fn added_output(quantity: Quantity) -> (String, Option<&'static str>) {
    match quantity {
        Quantity::CushionForce => (
            "Force of the seat cushion on the pelvis, positive pushing up (N): k*delta + \
             c*rate [+ k_bottom*(delta - bottom_out) beyond bottom_out], 0 once the pelvis \
             leaves the cushion with cushion.separation; 0 when cushion = false"
                .into(),
            Some("Force"),
        ),
        Quantity::Risk(j) => (
            format!(
                "Fracture risk of the level between {}: the compressive disc force over the \
                 compressive strength of the weaker adjacent vertebral body (scaled with the \
                 occupant as an area), 0 in tension; 1 where the force reaches that strength",
                between(j)
            ),
            None,
        ),
        Quantity::RiskMax => (
            "Running maximum of the levels' fracture risks over the levels and time. \
             Co-Simulation: located inside every step, as DRI_max. Model Exchange: over the \
             accepted integrator steps' end points"
                .into(),
            None,
        ),
        Quantity::RiskLevel => (
            "Index (0 = Head_C1 ... 24 = L5_S1) of the level that set risk_max, as a \
             floating-point whole number; -1 while no level has been in compression"
                .into(),
            None,
        ),
        Quantity::DriInjuryProbability => (
            "Probability of spinal injury at DRI_max, the log-normal risk curve through 5 % at \
             DRI = 18 that the studies use"
                .into(),
            None,
        ),
        _ => unreachable!("not an added output: {quantity:?}"),
    }
}
