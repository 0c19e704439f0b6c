//! The values of every parameter of the table ([`crate::parameter`]), one field each, and what
//! they build: the validated model and solver. Every front end fills one: the FMUs from the
//! importer's calls, studies from their factors, the CLI from its options.

use std::sync::LazyLock;

use crate::Error;
use crate::levels::{BODY_COUNT, DISC_COUNT};
use crate::model::{Bottoming, ContactLaw, Cushion, ModelOptions, SpineModel};
use crate::newmark::NewmarkParameters;
use crate::occupant::{self, PAPER_BODY_MASS};
use crate::parameter::{OutOfRange, Parameter, SOLVER_EXACT, SOLVER_NEWMARK, Value};
use crate::simulation::{Simulation, Solver};
use crate::subject::Subject;

/// The value of every parameter of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameters {
    /// `<body>.m`, `<disc>.k`, `alpha` and `beta`.
    pub subject: Subject,
    /// `solver`, an item of the `Solver` enumeration ([`SOLVER_EXACT`], [`SOLVER_NEWMARK`]).
    pub solver: i32,
    /// `newmark.step`, largest internal Newmark step (s).
    pub newmark_step: f64,
    /// `newmark.gamma`, Newmark γ.
    pub newmark_gamma: f64,
    /// `newmark.beta`, Newmark β.
    pub newmark_beta: f64,
    /// `cushion`, whether the pelvis rides on a seat cushion.
    pub cushion: bool,
    /// `cushion.k`, cushion stiffness (N/m); used only with `cushion`.
    pub cushion_stiffness: f64,
    /// `cushion.c`, cushion damping (N·s/m); used only with `cushion`.
    pub cushion_damping: f64,
    /// `gravity`, gravity pre-load along the spine (m/s²).
    pub gravity: f64,
    /// `occupant.mass`, whole-body mass (kg) the subject is scaled to.
    pub occupant_mass: f64,
    /// `cushion.separation`, whether the cushion only pushes.
    pub cushion_separation: bool,
    /// `cushion.bottoming`, whether the cushion bottoms out.
    pub cushion_bottoming: bool,
    /// `cushion.bottom_out` (m); used only with `cushion.bottoming`.
    pub cushion_bottom_out: f64,
    /// `cushion.k_bottom` (N/m); used only with `cushion.bottoming`.
    pub cushion_k_bottom: f64,
    /// Not a parameter of the table: the whole-body mass (kg) of the person `subject` stands
    /// for, from which `occupant.mass` scales; the paper's 77.7 kg, or a study's `subject_mass`.
    pub reference_body_mass: f64,
}

/// Where a parameter's value is held, by its type.
#[derive(Debug)]
pub enum Slot<'a> {
    /// A Real parameter.
    Real(&'a mut f64),
    /// An Integer or enumeration parameter.
    Integer(&'a mut i32),
    /// A Boolean parameter.
    Boolean(&'a mut bool),
}

/// Why a list of settings ([`Parameters::apply`]) cannot hold, naming the settings at fault by
/// their positions in the list, so that each front end names them in its own terms (a CLI
/// option, a study factor, a Python keyword) through [`SettingError::message`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SettingError {
    /// The setting's value is outside the parameter's range.
    OutOfRange {
        /// The setting at fault.
        setting: usize,
        /// The range check's error.
        error: OutOfRange,
    },
    /// The setting's value is not of the parameter's type.
    WrongType {
        /// The setting at fault.
        setting: usize,
    },
    /// Two settings give one parameter different values.
    Disagree {
        /// The earlier setting.
        first: usize,
        /// The later one.
        second: usize,
    },
    /// A setting acts only under a switch ([`Parameter::implied_switches`]) that another
    /// setting turns off: the first would do nothing.
    SwitchedOff {
        /// The setting that needs the switch.
        setting: usize,
        /// The switch it needs.
        switch: Parameter,
        /// The setting that turns the switch off.
        off: usize,
    },
    /// A Newmark setting ([`Parameter::needs_newmark`]) with another solver.
    NeedsNewmark {
        /// The setting at fault.
        setting: usize,
    },
}

impl SettingError {
    /// The message, with `label(i)` naming setting `i` (`--k-bottom 1e9`, `` `cushion.k` ``).
    pub fn message(
        &self,
        settings: &[(Parameter, Value)],
        label: impl Fn(usize) -> String,
    ) -> String {
        let name = |i: usize| settings[i].0.name();
        match *self {
            SettingError::OutOfRange { setting, error } => format!("{}: {error}", label(setting)),
            SettingError::WrongType { setting } => {
                format!("{}: not a value of {}", label(setting), name(setting))
            }
            SettingError::Disagree { first, second } => format!(
                "{} and {} give {} different values",
                label(first),
                label(second),
                name(first)
            ),
            SettingError::SwitchedOff {
                setting,
                switch,
                off,
            } => switched_off(&label(setting), switch, &label(off)),
            SettingError::NeedsNewmark { setting } => format!(
                "{}: {} is used only by the Newmark solver; it needs solver = newmark",
                label(setting),
                name(setting)
            ),
        }
    }
}

/// The message of a setting `setting` that needs `switch`, which `off` turns off.
pub fn switched_off(setting: &str, switch: Parameter, off: &str) -> String {
    format!(
        "{setting} acts only with {} = true, but {off} turns it off: drop one of them",
        switch.name()
    )
}

impl Default for Parameters {
    fn default() -> Self {
        Self::from_start_values()
    }
}

impl Parameters {
    /// The table's start values: the paper's subject, the exact solver, average-acceleration
    /// Newmark, no cushion (Van Toen's values for one), no gravity.
    pub fn from_start_values() -> Parameters {
        static START: LazyLock<Parameters> = LazyLock::new(Parameters::build_start_values);
        START.clone()
    }

    fn build_start_values() -> Parameters {
        // Start from values that cannot pass validation, so a parameter the table gave no start
        // value would be caught rather than silently take the core's.
        let mut p = Parameters {
            subject: Subject {
                masses: [f64::NAN; BODY_COUNT],
                stiffnesses: [f64::NAN; DISC_COUNT],
                alpha: f64::NAN,
                beta: f64::NAN,
            },
            solver: 0,
            newmark_step: f64::NAN,
            newmark_gamma: f64::NAN,
            newmark_beta: f64::NAN,
            cushion: false,
            cushion_stiffness: f64::NAN,
            cushion_damping: f64::NAN,
            gravity: f64::NAN,
            occupant_mass: f64::NAN,
            cushion_separation: false,
            cushion_bottoming: false,
            cushion_bottom_out: f64::NAN,
            cushion_k_bottom: f64::NAN,
            reference_body_mass: PAPER_BODY_MASS,
        };
        for parameter in Parameter::all() {
            p.set(parameter, parameter.spec().start);
        }
        p
    }

    /// Where `parameter` is held: how a parameter of the table is applied to the model.
    /// `None` for the input, which is no parameter. Exhaustive, so a new parameter must be
    /// given a field.
    pub fn slot(&mut self, parameter: Parameter) -> Option<Slot<'_>> {
        Some(match parameter {
            Parameter::Stiffness(j) => Slot::Real(&mut self.subject.stiffnesses[j]),
            Parameter::Mass(i) => Slot::Real(&mut self.subject.masses[i]),
            Parameter::Alpha => Slot::Real(&mut self.subject.alpha),
            Parameter::Beta => Slot::Real(&mut self.subject.beta),
            Parameter::Solver => Slot::Integer(&mut self.solver),
            Parameter::NewmarkStep => Slot::Real(&mut self.newmark_step),
            Parameter::NewmarkGamma => Slot::Real(&mut self.newmark_gamma),
            Parameter::NewmarkBeta => Slot::Real(&mut self.newmark_beta),
            Parameter::Cushion => Slot::Boolean(&mut self.cushion),
            Parameter::CushionStiffness => Slot::Real(&mut self.cushion_stiffness),
            Parameter::CushionDamping => Slot::Real(&mut self.cushion_damping),
            Parameter::Gravity => Slot::Real(&mut self.gravity),
            Parameter::OccupantMass => Slot::Real(&mut self.occupant_mass),
            Parameter::CushionSeparation => Slot::Boolean(&mut self.cushion_separation),
            Parameter::CushionBottoming => Slot::Boolean(&mut self.cushion_bottoming),
            Parameter::CushionBottomOut => Slot::Real(&mut self.cushion_bottom_out),
            Parameter::CushionBottomStiffness => Slot::Real(&mut self.cushion_k_bottom),
            Parameter::SeatAcceleration => return None,
        })
    }

    /// The value of `parameter`; `None` for the input. Exhaustive, like [`Self::slot`].
    pub fn get(&self, parameter: Parameter) -> Option<Value> {
        let s = &self.subject;
        Some(match parameter {
            Parameter::Stiffness(j) => Value::Real(s.stiffnesses[j]),
            Parameter::Mass(i) => Value::Real(s.masses[i]),
            Parameter::Alpha => Value::Real(s.alpha),
            Parameter::Beta => Value::Real(s.beta),
            Parameter::Solver => Value::Integer(self.solver),
            Parameter::NewmarkStep => Value::Real(self.newmark_step),
            Parameter::NewmarkGamma => Value::Real(self.newmark_gamma),
            Parameter::NewmarkBeta => Value::Real(self.newmark_beta),
            Parameter::Cushion => Value::Boolean(self.cushion),
            Parameter::CushionStiffness => Value::Real(self.cushion_stiffness),
            Parameter::CushionDamping => Value::Real(self.cushion_damping),
            Parameter::Gravity => Value::Real(self.gravity),
            Parameter::OccupantMass => Value::Real(self.occupant_mass),
            Parameter::CushionSeparation => Value::Boolean(self.cushion_separation),
            Parameter::CushionBottoming => Value::Boolean(self.cushion_bottoming),
            Parameter::CushionBottomOut => Value::Real(self.cushion_bottom_out),
            Parameter::CushionBottomStiffness => Value::Real(self.cushion_k_bottom),
            Parameter::SeatAcceleration => return None,
        })
    }

    /// The value of a Real parameter; `None` for another type or the input.
    pub fn real(&self, parameter: Parameter) -> Option<f64> {
        match self.get(parameter)? {
            Value::Real(x) => Some(x),
            Value::Integer(_) | Value::Boolean(_) => None,
        }
    }

    /// Sets `parameter` to `value`; `false` (and nothing set) if the value is not of the
    /// parameter's type or `parameter` is the input. No range check: see [`Self::validate`].
    pub fn set(&mut self, parameter: Parameter, value: Value) -> bool {
        match (self.slot(parameter), value) {
            (Some(Slot::Real(x)), Value::Real(v)) => *x = v,
            (Some(Slot::Integer(i)), Value::Integer(v)) => *i = v,
            (Some(Slot::Boolean(b)), Value::Boolean(v)) => *b = v,
            _ => return false,
        }
        true
    }

    /// Applies `settings` in order, each checked against its range and type, then turns on
    /// every switch they imply ([`Parameter::implied_switches`]: a cushion setting turns the
    /// cushion on, `cushion.bottom_out` and `cushion.k_bottom` the bottoming too). Refused, and
    /// never a silent no-op: two settings of one parameter that disagree, a setting whose switch
    /// another setting turns off, a Newmark setting without the Newmark solver. The rule of the
    /// CLI, studies and Python; the FMUs keep each parameter independent, as FMI's setters are.
    pub fn apply(&mut self, settings: &[(Parameter, Value)]) -> Result<(), SettingError> {
        for (i, &(parameter, value)) in settings.iter().enumerate() {
            if let Value::Real(x) = value {
                parameter
                    .check(x)
                    .map_err(|error| SettingError::OutOfRange { setting: i, error })?;
            }
            if let Some(first) = settings[..i]
                .iter()
                .position(|&(p, v)| p == parameter && v != value)
            {
                return Err(SettingError::Disagree { first, second: i });
            }
            if !self.set(parameter, value) {
                return Err(SettingError::WrongType { setting: i });
            }
        }
        for (i, &(parameter, _)) in settings.iter().enumerate() {
            for switch in parameter.implied_switches() {
                if let Some(off) = settings
                    .iter()
                    .position(|&(p, v)| p == switch && v == Value::Boolean(false))
                {
                    return Err(SettingError::SwitchedOff {
                        setting: i,
                        switch,
                        off,
                    });
                }
                self.set(switch, Value::Boolean(true));
            }
        }
        if self.solver != SOLVER_NEWMARK
            && let Some(setting) = settings.iter().position(|(p, _)| p.needs_newmark())
        {
            return Err(SettingError::NeedsNewmark { setting });
        }
        Ok(())
    }

    /// The bits of every value, in table order, and of the fields beyond the table: equal keys,
    /// equal parameters (a cache key).
    pub fn key(&self) -> Vec<u64> {
        // Destructured, so that a new field beyond the table must be added here.
        let Parameters {
            reference_body_mass,
            subject: _,
            solver: _,
            newmark_step: _,
            newmark_gamma: _,
            newmark_beta: _,
            cushion: _,
            cushion_stiffness: _,
            cushion_damping: _,
            gravity: _,
            occupant_mass: _,
            cushion_separation: _,
            cushion_bottoming: _,
            cushion_bottom_out: _,
            cushion_k_bottom: _,
        } = self;
        Parameter::all()
            .map(|p| match self.get(p) {
                Some(Value::Real(x)) => x.to_bits(),
                Some(Value::Integer(i)) => u64::from(i as u32),
                Some(Value::Boolean(b)) => u64::from(b),
                None => u64::MAX,
            })
            .chain([reference_body_mass.to_bits()])
            .collect()
    }

    /// The subject the model is built from: the reference values scaled to `occupant.mass`
    /// ([`crate::occupant::scale`]; unchanged bit for bit at the reference mass). The error names
    /// a scaled value that leaves its range.
    pub fn occupant(&self) -> Result<Subject, Error> {
        occupant::scale(&self.subject, self.reference_body_mass, self.occupant_mass).map_err(|e| {
            match e {
                Error::OutOfRange(OutOfRange {
                    parameter,
                    value,
                    range,
                }) => Error::InvalidParameter(format!(
                    "occupant.mass = {:?} kg scales {} = {:?} to {value:?} {}, outside its range \
                     [{:?}, {:?}]",
                    self.occupant_mass,
                    parameter.name(),
                    self.real(parameter).unwrap_or(f64::NAN),
                    parameter.unit(),
                    range.min,
                    range.max
                )),
                other => other,
            }
        })
    }

    /// Checks every parameter against its range ([`Parameter::check`]), then the solver and its
    /// Newmark settings; the error names the first parameter at fault.
    pub fn validate(&self) -> Result<(), Error> {
        for parameter in Parameter::all() {
            if let Some(x) = self.real(parameter) {
                parameter.check(x)?;
            }
        }
        self.solver().map(|_| ())
    }

    /// The core solver the parameters select (with the Newmark check, for Newmark).
    pub fn solver(&self) -> Result<Solver, Error> {
        match self.solver {
            SOLVER_EXACT => Ok(Solver::Exact),
            SOLVER_NEWMARK => {
                let parameters = NewmarkParameters {
                    gamma: self.newmark_gamma,
                    beta: self.newmark_beta,
                };
                parameters.check(self.newmark_step)?;
                Ok(Solver::Newmark {
                    parameters,
                    max_step: self.newmark_step,
                })
            }
            other => Err(Error::InvalidParameter(format!(
                "solver must be {SOLVER_EXACT} (exact) or {SOLVER_NEWMARK} (newmark), got {other}"
            ))),
        }
    }

    /// The model options the parameters describe: the contact law only with the cushion, and
    /// the occupant's length scale for the vertebral strengths.
    pub fn options(&self) -> ModelOptions {
        let contact = ContactLaw {
            separation: self.cushion && self.cushion_separation,
            bottoming: (self.cushion && self.cushion_bottoming).then_some(Bottoming {
                bottom_out: self.cushion_bottom_out,
                stiffness: self.cushion_k_bottom,
            }),
        };
        ModelOptions {
            cushion: self.cushion.then_some(Cushion {
                stiffness: self.cushion_stiffness,
                damping: self.cushion_damping,
            }),
            gravity: self.gravity,
            contact,
            // As `occupant` scales the subject; a mass out of range is refused there first.
            length_scale: occupant::length_scale(self.reference_body_mass, self.occupant_mass)
                .unwrap_or(1.0),
        }
    }

    /// The core model the parameters describe: the subject scaled to the occupant, checked
    /// against the ranges.
    pub fn model(&self) -> Result<SpineModel, Error> {
        SpineModel::new(self.occupant()?, self.options())
    }

    /// A simulation at rest at t = 0, after validating every parameter.
    pub fn simulation(&self) -> Result<Simulation, Error> {
        self.validate()?;
        Simulation::new(self.model()?, self.solver()?)
    }
}
