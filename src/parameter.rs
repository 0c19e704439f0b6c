//! The identity of every parameter of the model interface: its name, unit, declared type,
//! range (from [`crate::limits`]), place in the table and the one range check. Its row's start
//! value and description, which take the model's own values, are [`Parameter::spec`]
//! ([`crate::parameter_table`]); how each is applied to the model is
//! [`crate::parameters::Parameters::slot`], one exhaustive match.
//!
//! Everything else derives from this table: the FMI variables and both model descriptions
//! (`src/interface/description.rs`), the interface bindings and get/set, the FMU-state field
//! order (`src/interface/snapshot.rs`), the study factor keys and model cache key
//! (`src/study`), the CLI's `--set NAME=VALUE`, the Python keyword list and the FMU
//! documentation page (written from the model description). [`Parameter::index`] is an
//! exhaustive match, so a new variant does not compile until it has a place in the table.
//!
//! The input `seat_acceleration` is also a [`Parameter`] variant, for its range and the core's
//! messages, but not a parameter of the table ([`Parameter::all`] leaves it out).

use std::fmt;

use crate::levels::{BODY_COUNT, BODY_NAMES, DISC_COUNT, DISC_NAMES};
use crate::limits::{self, Range};

/// The `Solver` item `exact`: the exact modal solver.
pub const SOLVER_EXACT: i32 = 1;
/// The `Solver` item `newmark`: Newmark-β, sub-stepped to `newmark.step`.
pub const SOLVER_NEWMARK: i32 = 2;

/// The default internal step of the Newmark integrator (s): a 1 ms communication step in five.
pub const DEFAULT_NEWMARK_STEP: f64 = 2e-4;

/// Default `cushion.bottom_out` (m): see [`limits::CUSHION_BOTTOM_OUT`].
pub const DEFAULT_BOTTOM_OUT: f64 = 0.03;

/// Default `cushion.k_bottom` (N/m): see [`limits::CUSHION_K_BOTTOM`].
pub const DEFAULT_K_BOTTOM: f64 = 1.0e6;

/// A parameter of the model interface (a member of a family for `<body>.m` and `<disc>.k`), or
/// the input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Parameter {
    /// `<disc>.k`: axial stiffness of disc `j` (N/m, `DISC_NAMES` order).
    Stiffness(usize),
    /// `<body>.m`: mass of body `i` (kg, `BODY_NAMES` order).
    Mass(usize),
    /// `alpha`: mass-proportional Rayleigh coefficient α (1/s).
    Alpha,
    /// `beta`: stiffness-proportional Rayleigh coefficient β (s).
    Beta,
    /// `solver`: the integrator, an item of the `Solver` enumeration.
    Solver,
    /// `newmark.step`: largest internal Newmark step (s).
    NewmarkStep,
    /// `newmark.gamma`: Newmark γ (dimensionless).
    NewmarkGamma,
    /// `newmark.beta`: Newmark β (dimensionless).
    NewmarkBeta,
    /// `cushion`: whether the pelvis rides on a seat cushion.
    Cushion,
    /// `cushion.k`: cushion stiffness (N/m).
    CushionStiffness,
    /// `cushion.c`: cushion damping (N·s/m).
    CushionDamping,
    /// `gravity`: gravity pre-load along the spine (m/s²).
    Gravity,
    /// `occupant.mass`: whole-body mass (kg) the reference subject (`<body>.m`, `<disc>.k`,
    /// `alpha`, `beta`) is scaled to at initialisation, by the Hybrid III scaling.
    OccupantMass,
    /// `cushion.separation`: whether the cushion only pushes (the occupant may leave it).
    CushionSeparation,
    /// `cushion.bottoming`: whether the cushion bottoms out past `cushion.bottom_out`.
    CushionBottoming,
    /// `cushion.bottom_out`: the compression (m) past which the cushion bottoms out.
    CushionBottomOut,
    /// `cushion.k_bottom`: the stiffness (N/m) added past `cushion.bottom_out`.
    CushionBottomStiffness,
    /// `seat_acceleration`, the input (m/s²); not in the table.
    SeatAcceleration,
}

/// A parameter's value, of its declared type.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// A Real (FMI 3.0 Float64), in the parameter's unit.
    Real(f64),
    /// An Integer or an enumeration item (FMI 3.0 Int32).
    Integer(i32),
    /// A Boolean.
    Boolean(bool),
}

/// Position of the first fixed (non-family) parameter in the table.
const FIXED: usize = DISC_COUNT + BODY_COUNT;

/// The parameters after the two families, in table order: what [`Parameter::at`] reads and
/// [`Parameter::COUNT`] counts. Not a match, so the compiler cannot name a variant missing here:
/// a new parameter is added to this list by hand; the check below refuses a list out of
/// [`Parameter::index`] order.
const FIXED_ORDER: [Parameter; 15] = [
    Parameter::Alpha,
    Parameter::Beta,
    Parameter::Solver,
    Parameter::NewmarkStep,
    Parameter::NewmarkGamma,
    Parameter::NewmarkBeta,
    Parameter::Cushion,
    Parameter::CushionStiffness,
    Parameter::CushionDamping,
    Parameter::Gravity,
    Parameter::OccupantMass,
    Parameter::CushionSeparation,
    Parameter::CushionBottoming,
    Parameter::CushionBottomOut,
    Parameter::CushionBottomStiffness,
];

// At compile time: entry k of FIXED_ORDER is the parameter that `index` places at FIXED + k.
const _: () = {
    let mut k = 0;
    while k < FIXED_ORDER.len() {
        match FIXED_ORDER[k].index() {
            Some(i) if i == FIXED + k => {}
            _ => panic!("FIXED_ORDER disagrees with Parameter::index"),
        }
        k += 1;
    }
};

/// A ranged parameter or the input outside its range from [`crate::limits`]; the front end may
/// name `parameter` in its own convention.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("{parameter} = {value:?} is outside its range [{:?}, {:?}]", range.min, range.max)]
pub struct OutOfRange {
    /// The parameter or input that is out of range.
    pub parameter: Parameter,
    /// The value it was given, in its SI unit.
    pub value: f64,
    /// The range it must lie in.
    pub range: Range,
}

impl Parameter {
    /// Number of parameters in the table.
    pub const COUNT: usize = FIXED + FIXED_ORDER.len();

    /// Table position of the first parameter added after the first interface: from here on the
    /// model descriptions declare the parameters after every other variable (and after FMI 3.0's
    /// `time`), so that no earlier value reference moves.
    pub const APPENDED_FROM: usize = FIXED + 10;

    /// Position in the table (the FMU-state order, and the order the model descriptions declare
    /// the parameters in); `None` for the input. Exhaustive: a new parameter must be placed.
    pub const fn index(self) -> Option<usize> {
        Some(match self {
            Parameter::Stiffness(j) => j,
            Parameter::Mass(i) => DISC_COUNT + i,
            Parameter::Alpha => FIXED,
            Parameter::Beta => FIXED + 1,
            Parameter::Solver => FIXED + 2,
            Parameter::NewmarkStep => FIXED + 3,
            Parameter::NewmarkGamma => FIXED + 4,
            Parameter::NewmarkBeta => FIXED + 5,
            Parameter::Cushion => FIXED + 6,
            Parameter::CushionStiffness => FIXED + 7,
            Parameter::CushionDamping => FIXED + 8,
            Parameter::Gravity => FIXED + 9,
            Parameter::OccupantMass => FIXED + 10,
            Parameter::CushionSeparation => FIXED + 11,
            Parameter::CushionBottoming => FIXED + 12,
            Parameter::CushionBottomOut => FIXED + 13,
            Parameter::CushionBottomStiffness => FIXED + 14,
            Parameter::SeatAcceleration => return None,
        })
    }

    /// The parameter at `index` in the table (the inverse of [`Parameter::index`], which a test
    /// checks); `None` past the end.
    pub const fn at(index: usize) -> Option<Parameter> {
        if index < DISC_COUNT {
            Some(Parameter::Stiffness(index))
        } else if index < FIXED {
            Some(Parameter::Mass(index - DISC_COUNT))
        } else if index < Parameter::COUNT {
            Some(FIXED_ORDER[index - FIXED])
        } else {
            None
        }
    }

    /// Every parameter of the table, in table order.
    pub fn all() -> impl Iterator<Item = Parameter> {
        (0..Parameter::COUNT).filter_map(Parameter::at)
    }

    /// The parameter named `name` in the interface convention (`Head.m`, `L5_S1.k`, `alpha`,
    /// `cushion.k`, …); `None` for another name, the input's included.
    pub fn parse(name: &str) -> Option<Parameter> {
        if let Some((level, what)) = name.split_once('.') {
            let family = match what {
                "m" => BODY_NAMES
                    .iter()
                    .position(|b| *b == level)
                    .map(Parameter::Mass),
                "k" => DISC_NAMES
                    .iter()
                    .position(|d| *d == level)
                    .map(Parameter::Stiffness),
                _ => None,
            };
            if family.is_some() {
                return family;
            }
        }
        Parameter::all()
            .skip(FIXED)
            .find(|p| p.fixed_name() == Some(name))
    }

    /// The name of a parameter outside the two families.
    const fn fixed_name(self) -> Option<&'static str> {
        Some(match self {
            Parameter::Stiffness(_) | Parameter::Mass(_) => return None,
            Parameter::Alpha => "alpha",
            Parameter::Beta => "beta",
            Parameter::Solver => "solver",
            Parameter::NewmarkStep => "newmark.step",
            Parameter::NewmarkGamma => "newmark.gamma",
            Parameter::NewmarkBeta => "newmark.beta",
            Parameter::Cushion => "cushion",
            Parameter::CushionStiffness => "cushion.k",
            Parameter::CushionDamping => "cushion.c",
            Parameter::Gravity => "gravity",
            Parameter::OccupantMass => "occupant.mass",
            Parameter::CushionSeparation => "cushion.separation",
            Parameter::CushionBottoming => "cushion.bottoming",
            Parameter::CushionBottomOut => "cushion.bottom_out",
            Parameter::CushionBottomStiffness => "cushion.k_bottom",
            Parameter::SeatAcceleration => "seat_acceleration",
        })
    }

    /// The interface name: `L5_S1.k`, `Head.m`, `alpha`, …, as the FMUs, studies, the CLI's
    /// `--set` and Python name it.
    pub fn name(self) -> String {
        match (self, self.fixed_name()) {
            (Parameter::Stiffness(j), _) => format!("{}.k", DISC_NAMES[j]),
            (Parameter::Mass(i), _) => format!("{}.m", BODY_NAMES[i]),
            (_, Some(name)) => name.to_string(),
            (_, None) => unreachable!("only the families have no fixed name"),
        }
    }

    /// The range from `limits` the value must lie in; `None` for the solver and the cushion
    /// switch, whose values are checked otherwise.
    pub fn range(self) -> Option<Range> {
        Some(match self {
            Parameter::Mass(_) => limits::BODY_MASS,
            Parameter::Stiffness(_) => limits::DISC_STIFFNESS,
            Parameter::Alpha => limits::ALPHA,
            Parameter::Beta => limits::BETA,
            Parameter::CushionStiffness => limits::CUSHION_STIFFNESS,
            Parameter::CushionDamping => limits::CUSHION_DAMPING,
            Parameter::Gravity => limits::GRAVITY,
            Parameter::NewmarkStep => limits::NEWMARK_STEP,
            Parameter::NewmarkGamma => limits::NEWMARK_GAMMA,
            Parameter::NewmarkBeta => limits::NEWMARK_BETA,
            Parameter::OccupantMass => limits::OCCUPANT_MASS,
            Parameter::CushionBottomOut => limits::CUSHION_BOTTOM_OUT,
            Parameter::CushionBottomStiffness => limits::CUSHION_K_BOTTOM,
            Parameter::SeatAcceleration => limits::SEAT_ACCELERATION,
            Parameter::Solver
            | Parameter::Cushion
            | Parameter::CushionSeparation
            | Parameter::CushionBottoming => return None,
        })
    }

    /// The one range check: `Ok` if `value` lies in the parameter's range, else the structured
    /// error, which each front end names in its own terms.
    pub fn check(self, value: f64) -> Result<(), OutOfRange> {
        match self.range() {
            Some(range) if !range.contains(value) => Err(OutOfRange {
                parameter: self,
                value,
                range,
            }),
            _ => Ok(()),
        }
    }

    /// The switch this parameter acts under, which a setting of it therefore turns on in the
    /// CLI, studies and Python (the FMUs keep each parameter independent): `cushion` for every
    /// cushion setting, `cushion.bottoming` for the two the bottoming uses; `None` otherwise.
    /// The one place this rule is written: [`crate::parameters::Parameters::apply`] applies it.
    pub const fn switch(self) -> Option<Parameter> {
        match self {
            Parameter::CushionStiffness
            | Parameter::CushionDamping
            | Parameter::CushionSeparation
            | Parameter::CushionBottoming => Some(Parameter::Cushion),
            Parameter::CushionBottomOut | Parameter::CushionBottomStiffness => {
                Some(Parameter::CushionBottoming)
            }
            _ => None,
        }
    }

    /// Every switch a setting of this parameter turns on: its [`Self::switch`], that switch's
    /// own, and so on outwards (`cushion.k_bottom`: `cushion.bottoming`, then `cushion`).
    pub fn implied_switches(self) -> impl Iterator<Item = Parameter> {
        std::iter::successors(self.switch(), |s| s.switch())
    }

    /// Whether a setting of this parameter turns the cushion on.
    pub fn implies_cushion(self) -> bool {
        self.implied_switches().any(|s| s == Parameter::Cushion)
    }

    /// Whether the parameter is used only by the Newmark solver (`newmark.*`).
    pub const fn needs_newmark(self) -> bool {
        matches!(
            self,
            Parameter::NewmarkStep | Parameter::NewmarkGamma | Parameter::NewmarkBeta
        )
    }

    /// The declared type of the model descriptions, e.g. `Stiffness` or the enumeration
    /// `Solver`; `None` for a plain Real or Boolean. Exhaustive.
    pub const fn declared_type(self) -> Option<&'static str> {
        Some(match self {
            Parameter::Stiffness(_)
            | Parameter::CushionStiffness
            | Parameter::CushionBottomStiffness => "Stiffness",
            Parameter::Mass(_) | Parameter::OccupantMass => "Mass",
            Parameter::Alpha => "MassDampingCoefficient",
            Parameter::Beta => "StiffnessDampingCoefficient",
            Parameter::Solver => "Solver",
            Parameter::NewmarkStep => "Time",
            Parameter::CushionDamping => "Damping",
            Parameter::Gravity | Parameter::SeatAcceleration => "Acceleration",
            Parameter::CushionBottomOut => "Compression",
            Parameter::NewmarkGamma
            | Parameter::NewmarkBeta
            | Parameter::Cushion
            | Parameter::CushionSeparation
            | Parameter::CushionBottoming => return None,
        })
    }

    /// The unit, that of the declared type; empty when dimensionless. It matches declared
    /// type names, not parameters: a new declared type needs its arm here, which the compiler
    /// does not ask for.
    pub fn unit(self) -> &'static str {
        match self.declared_type() {
            Some("Stiffness") => "N/m",
            Some("Mass") => "kg",
            Some("MassDampingCoefficient") => "1/s",
            Some("StiffnessDampingCoefficient" | "Time") => "s",
            Some("Damping") => "N.s/m",
            Some("Acceleration") => "m/s2",
            Some("Compression") => "m",
            _ => "",
        }
    }
}

/// The subject-file and scenario convention: `masses.Head`, `stiffnesses.L5_S1`, `alpha`, …
impl fmt::Display for Parameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Parameter::Mass(i) => write!(f, "masses.{}", BODY_NAMES[*i]),
            Parameter::Stiffness(j) => write!(f, "stiffnesses.{}", DISC_NAMES[*j]),
            other => f.write_str(&other.name()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_a_bijection_with_distinct_names_that_parse_back() {
        let all: Vec<Parameter> = Parameter::all().collect();
        assert_eq!(all.len(), Parameter::COUNT);
        let mut names = std::collections::HashSet::new();
        for (k, p) in all.iter().enumerate() {
            assert_eq!(p.index(), Some(k), "{p:?}");
            assert_eq!(Parameter::parse(&p.name()), Some(*p), "{p:?}");
            assert!(names.insert(p.name()), "{p:?}");
        }
        assert_eq!(Parameter::at(Parameter::COUNT), None);
        assert_eq!(Parameter::SeatAcceleration.index(), None);
        assert_eq!(Parameter::parse("seat_acceleration"), None);
        assert_eq!(Parameter::parse("T13.m"), None);
        assert_eq!(Parameter::parse("critical_time"), None);
    }

    #[test]
    fn every_cushion_setting_and_nothing_else_implies_the_cushion() {
        let implying: Vec<String> = Parameter::all()
            .filter(|p| p.implies_cushion())
            .map(Parameter::name)
            .collect();
        assert_eq!(
            implying,
            [
                "cushion.k",
                "cushion.c",
                "cushion.separation",
                "cushion.bottoming",
                "cushion.bottom_out",
                "cushion.k_bottom"
            ]
        );
        let switches: Vec<Parameter> = Parameter::CushionBottomStiffness
            .implied_switches()
            .collect();
        assert_eq!(switches, [Parameter::CushionBottoming, Parameter::Cushion]);
        assert_eq!(Parameter::Cushion.switch(), None);
    }
}
