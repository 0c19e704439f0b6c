//! The rows of the parameter table: each parameter's identity ([`crate::parameter`]) with its
//! start value and description, which come from the model's own values (the paper's subject,
//! average-acceleration Newmark, Van Toen's cushion, the paper's body mass). The FMUs' model
//! descriptions, the Python docstring, studies and the CLI read them through
//! [`Parameter::spec`].

use crate::levels::{BODY_NAMES, between};
use crate::limits::Range;
use crate::model::Cushion;
use crate::newmark::NewmarkParameters;
use crate::parameter::{
    DEFAULT_BOTTOM_OUT, DEFAULT_K_BOTTOM, DEFAULT_NEWMARK_STEP, Parameter, SOLVER_EXACT, Value,
};
use crate::subject::{PAPER_BODY_MASS, Subject};

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    /// The interface name, e.g. `L5_S1.k`, `newmark.step`.
    pub name: String,
    /// The unit (that of the declared type), empty when dimensionless.
    pub unit: &'static str,
    /// The declared type of the model descriptions, e.g. `Stiffness` or the enumeration
    /// `Solver`; `None` for a plain Real or Boolean.
    pub declared_type: Option<&'static str>,
    /// The range from [`crate::limits`]; `None` for the solver and the cushion switch.
    pub range: Option<Range>,
    /// The start value, which also gives the type.
    pub start: Value,
    /// One line on what the parameter is.
    pub description: String,
}

impl Parameter {
    /// The parameter's row of the table: its identity ([`crate::parameter`]) with its start value
    /// and description. Exhaustive: a new parameter must be given both.
    pub fn spec(self) -> Spec {
        let paper = Subject::paper();
        let newmark = NewmarkParameters::default();
        let (start, description): (Value, String) = match self {
            Parameter::Stiffness(j) => (
                Value::Real(paper.stiffnesses[j]),
                format!(
                    "Axial stiffness of the disc between {} (N/m); paper Table II; the reference \
                     value occupant.mass scales (by lambda)",
                    between(j)
                ),
            ),
            Parameter::Mass(i) => (
                Value::Real(paper.masses[i]),
                format!(
                    "Mass of {} (kg); paper Table I, translational; the reference value \
                     occupant.mass scales (by lambda^3)",
                    BODY_NAMES[i]
                ),
            ),
            Parameter::Alpha => (
                Value::Real(paper.alpha),
                "Mass-proportional Rayleigh damping coefficient, C = alpha*M + beta*K (1/s); the \
                 reference value occupant.mass scales (by 1/lambda)"
                    .into(),
            ),
            Parameter::Beta => (
                Value::Real(paper.beta),
                "Stiffness-proportional Rayleigh damping coefficient, C = alpha*M + beta*K (s); \
                 the reference value occupant.mass scales (by lambda)"
                    .into(),
            ),
            Parameter::Solver => (
                Value::Integer(SOLVER_EXACT),
                "Integrator of the spine equations: exact (matrix exponential, exact for a \
                 piecewise-linear input) or newmark (Newmark-beta, sub-stepped to newmark.step). \
                 Co-Simulation only: in Model Exchange the importer's integrator advances the \
                 states, so it has no effect there"
                    .into(),
            ),
            Parameter::NewmarkStep => (
                Value::Real(DEFAULT_NEWMARK_STEP),
                "Largest internal step of the Newmark integrator (s); each communication step is \
                 split evenly"
                    .into(),
            ),
            Parameter::NewmarkGamma => (
                Value::Real(newmark.gamma),
                "Newmark gamma (0.5 with beta 0.25: average acceleration, unconditionally stable)"
                    .into(),
            ),
            Parameter::NewmarkBeta => (
                Value::Real(newmark.beta),
                "Newmark beta, 0 < beta <= 0.5".into(),
            ),
            Parameter::Cushion => (
                Value::Boolean(false),
                "Seat cushion option: a spring-damper between seat and pelvis, making the pelvis a \
                 moving body"
                    .into(),
            ),
            Parameter::CushionStiffness => (
                Value::Real(Cushion::VAN_TOEN_MEAN.stiffness),
                "Cushion (buttock tissue) stiffness, used when cushion = true (N/m); Van Toen et \
                 al. 2012 mean"
                    .into(),
            ),
            Parameter::CushionDamping => (
                Value::Real(Cushion::VAN_TOEN_MEAN.damping),
                "Cushion (buttock tissue) damping, used when cushion = true (N.s/m); Van Toen et \
                 al. 2012 mean"
                    .into(),
            ),
            Parameter::Gravity => (
                Value::Real(0.0),
                "Gravity along the spine (m/s2), >= 0: 0 as in the paper, 9.80665 for a pilot \
                 seated in 1 g; the model starts from the static equilibrium under it"
                    .into(),
            ),
            Parameter::OccupantMass => (
                Value::Real(PAPER_BODY_MASS),
                format!(
                    "Whole-body mass of the occupant (kg); at initialization the reference subject \
                     (<body>.m, <disc>.k, alpha, beta: a person of {PAPER_BODY_MASS} kg, the \
                     paper's subject as a 50th-percentile male) is scaled to it with lambda = \
                     (occupant.mass/{PAPER_BODY_MASS})^(1/3): masses by lambda^3, stiffnesses and \
                     beta by lambda, alpha by 1/lambda (Hybrid III scaling; 49.1 kg is the \
                     5th-percentile female, 101.3 kg the 95th-percentile male). The start value \
                     leaves the reference values unchanged."
                ),
            ),
            Parameter::CushionSeparation => (
                Value::Boolean(false),
                "Cushion contact: the cushion only pushes, so the occupant leaves it when its \
                 force k*delta + c*delta_dot would pull, and lands again (used with cushion = \
                 true; Co-Simulation locates lift-off and landing inside the step, Model \
                 Exchange reports them as state events; the Newmark solver refuses it)"
                    .into(),
            ),
            Parameter::CushionBottoming => (
                Value::Boolean(false),
                "Cushion bottoming: past a compression of cushion.bottom_out the stiffness \
                 cushion.k_bottom is added (used with cushion = true; Co-Simulation locates \
                 bottoming inside the step, Model Exchange reports it as a state event; the \
                 Newmark solver refuses it)"
                    .into(),
            ),
            Parameter::CushionBottomOut => (
                Value::Real(DEFAULT_BOTTOM_OUT),
                "Cushion compression past which it bottoms out (m), used with cushion.bottoming"
                    .into(),
            ),
            Parameter::CushionBottomStiffness => (
                Value::Real(DEFAULT_K_BOTTOM),
                "Stiffness added to the cushion past cushion.bottom_out (N/m), used with \
                 cushion.bottoming"
                    .into(),
            ),
            Parameter::SeatAcceleration => (
                Value::Real(0.0),
                "Vertical acceleration of the seat, positive up (+Gz, eyeballs down), m/s2; the \
                 occupant is strapped to it. With gravity > 0 it is the acceleration on top of \
                 the 1 g static state."
                    .into(),
            ),
        };
        Spec {
            name: self.name(),
            unit: self.unit(),
            declared_type: self.declared_type(),
            range: self.range(),
            start,
            description,
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::parameter::{Parameter, Value};

    #[test]
    fn every_row_has_a_description_and_starts_inside_its_range() {
        for p in Parameter::all().chain([Parameter::SeatAcceleration]) {
            let spec = p.spec();
            assert!(!spec.description.is_empty(), "{p:?}");
            if let (Some(range), Value::Real(x)) = (spec.range, spec.start) {
                assert!(range.contains(x), "{} start {x}", spec.name);
            }
        }
    }
}
