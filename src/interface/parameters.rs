//! The parameters in the interface's terms: the core's [`Parameters`] (one field per parameter
//! of the table) and the core's errors named as the FMU names its variables.

use crate::Error;
use crate::limits::Range;
use crate::parameter::OutOfRange;
use crate::simulation::Simulation;

pub use crate::parameters::Parameters;

use super::variables::by_name;

/// A core error as the interface reports it: a value out of range names the FMI variable, its
/// unit and the model description's min/max.
#[cold]
pub(crate) fn message(error: &Error) -> String {
    match error {
        Error::OutOfRange(OutOfRange {
            parameter,
            value,
            range,
        }) => match by_name(&parameter.name()) {
            Some(variable) => out_of_range(&variable.name, variable.unit, *range, *value),
            None => error.to_string(),
        },
        other => other.to_string(),
    }
}

fn out_of_range(name: &str, unit: &str, range: Range, x: f64) -> String {
    let unit = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    format!(
        "{name} = {x:?}{unit} is outside its range [{:?}, {:?}]{unit} (modelDescription.xml \
         min/max)",
        range.min, range.max
    )
}

/// Checks every parameter (ranges, solver, Newmark); the message names the FMI variable.
pub(crate) fn validate(parameters: &Parameters) -> Result<(), String> {
    parameters.validate().map_err(|e| message(&e))
}

/// A simulation at rest at t = 0, after validating every parameter.
pub(crate) fn simulation(parameters: &Parameters) -> Result<Simulation, String> {
    parameters.simulation().map_err(|e| message(&e))
}
