//! The units and declared types of the model descriptions: every unit the variables use, with
//! its SI base units and display units, the declared Real types and the `Solver` enumeration.
//! The variable list of `description.rs` gives each variable its declared type from here.

use crate::parameter::{SOLVER_EXACT, SOLVER_NEWMARK};
use crate::pulse::STANDARD_GRAVITY;

/// A unit: its SI base-unit exponents and its display units (name, factor).
#[derive(Debug)]
pub struct Unit {
    /// The unit's name as variables and types refer to it, e.g. `N.s/m`.
    pub name: &'static str,
    /// Exponents of the SI base units it is made of, e.g. `[("kg", 1), ("s", -1)]`.
    pub base: &'static [(&'static str, i32)],
    /// Display units: (name, factor), where a value in the display unit is factor times the
    /// value in this unit.
    pub display: &'static [(&'static str, f64)],
}

/// Every unit the variables use.
pub const UNITS: &[Unit] = &[
    Unit {
        name: "m",
        base: &[("m", 1)],
        display: &[("mm", 1000.0)],
    },
    Unit {
        name: "N",
        base: &[("kg", 1), ("m", 1), ("s", -2)],
        display: &[("kN", 1e-3)],
    },
    Unit {
        name: "m/s2",
        base: &[("m", 1), ("s", -2)],
        display: &[("g", 1.0 / STANDARD_GRAVITY)],
    },
    Unit {
        name: "s",
        base: &[("s", 1)],
        display: &[("ms", 1000.0)],
    },
    Unit {
        name: "kg",
        base: &[("kg", 1)],
        display: &[],
    },
    Unit {
        name: "N/m",
        base: &[("kg", 1), ("s", -2)],
        display: &[("N/mm", 1e-3), ("kN/m", 1e-3), ("MN/m", 1e-6)],
    },
    Unit {
        name: "N.s/m",
        base: &[("kg", 1), ("s", -1)],
        display: &[("kN.s/m", 1e-3)],
    },
    Unit {
        name: "m/s",
        base: &[("m", 1), ("s", -1)],
        display: &[],
    },
    Unit {
        name: "1/s",
        base: &[("s", -1)],
        display: &[],
    },
];

/// A declared Real type.
#[derive(Debug)]
pub struct RealType {
    /// The type's name, as a variable's `declaredType`.
    pub name: &'static str,
    /// The physical quantity, e.g. `Force`.
    pub quantity: &'static str,
    /// Its unit, a name from [`UNITS`].
    pub unit: &'static str,
    /// The display unit importers show by default, if any.
    pub display_unit: Option<&'static str>,
    /// Typical magnitude, in `unit`, that scales error control of states of this type (1 when
    /// `None`).
    pub nominal: Option<f64>,
}

const fn real_type(
    name: &'static str,
    quantity: &'static str,
    unit: &'static str,
    display_unit: Option<&'static str>,
) -> RealType {
    RealType {
        name,
        quantity,
        unit,
        display_unit,
        nominal: None,
    }
}

/// Every declared Real type the variables use.
pub const REAL_TYPES: &[RealType] = &[
    real_type("Acceleration", "Acceleration", "m/s2", Some("g")),
    real_type("Compression", "Length", "m", Some("mm")),
    real_type(
        "Damping",
        "TranslationalDampingConstant",
        "N.s/m",
        Some("kN.s/m"),
    ),
    RealType {
        nominal: Some(0.01),
        ..real_type("Displacement", "Length", "m", Some("mm"))
    },
    real_type("Force", "Force", "N", Some("kN")),
    real_type("Mass", "Mass", "kg", None),
    real_type("MassDampingCoefficient", "DampingCoefficient", "1/s", None),
    real_type(
        "Stiffness",
        "TranslationalSpringConstant",
        "N/m",
        Some("MN/m"),
    ),
    real_type("StiffnessDampingCoefficient", "Time", "s", Some("ms")),
    real_type("Time", "Time", "s", Some("ms")),
    RealType {
        nominal: Some(0.1),
        ..real_type("Velocity", "Velocity", "m/s", None)
    },
];

/// A declared enumeration: its items (name, value, description).
#[derive(Debug)]
pub struct EnumerationType {
    /// The type's name, as a variable's `declaredType`.
    pub name: &'static str,
    /// The items as (name, value, description).
    pub items: &'static [(&'static str, i32, &'static str)],
}

/// Every declared enumeration type: the `solver` choice.
pub const ENUMERATION_TYPES: &[EnumerationType] = &[EnumerationType {
    name: "Solver",
    items: &[
        (
            "exact",
            SOLVER_EXACT,
            "Matrix exponential of the augmented system, exact for a piecewise-linear input",
        ),
        (
            "newmark",
            SOLVER_NEWMARK,
            "Newmark-beta (the paper's method), sub-stepped to newmark.step",
        ),
    ],
}];

/// The unit of a declared Real type.
pub(super) fn unit_of(declared_type: &str) -> &'static str {
    REAL_TYPES
        .iter()
        .find(|t| t.name == declared_type)
        .map_or("", |t| t.unit)
}
