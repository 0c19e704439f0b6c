//! The ModelStructure of both model descriptions, computed from the model through the interface
//! itself rather than written down: which knowns each output, state derivative and initial
//! unknown depends on.
//!
//! The model is linear, so the exact directional derivatives of a Model Exchange instance give
//! the Jacobian of the outputs and derivatives with respect to the input and the continuous
//! states; an entry is a dependency when it is more than rounding next to the largest of its row.
//! Initial unknowns depend on the parameters and the input whose change moves their value after
//! initialization. Every pattern is the union over the rigid seat and the cushion, with and
//! without gravity, so the rigid seat's unused pelvis states make a permitted superset.

use std::ffi::CStr;

use super::description::SOLVER_NEWMARK;
use super::instance::Instance;
use super::variables::StateVariable;
use super::variables::{Causality, GUID, Kind, STATE_VECTOR, Start, VARIABLES, by_name};
use super::{CallError, FmiVersion, InterfaceType, LogSink, Status};
use crate::outputs::Quantity;
use crate::pulse::STANDARD_GRAVITY;

/// An unknown and the knowns it depends on, by value reference, in ascending order.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Dependencies {
    /// Value reference of the unknown.
    pub unknown: u32,
    /// Value references of the knowns it depends on, ascending.
    pub knowns: Vec<u32>,
}

/// The three lists of a ModelStructure.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelStructure {
    /// Every output, on the input and the continuous states.
    pub outputs: Vec<Dependencies>,
    /// Every state derivative, in state-vector order, on the input and the continuous states.
    pub derivatives: Vec<Dependencies>,
    /// The outputs, the continuous states and their derivatives (all `calculated` at
    /// initialization), on the input and the parameters.
    pub initial_unknowns: Vec<Dependencies>,
}

/// A Jacobian entry is structural when it exceeds this part of the largest entry of its row:
/// what is left when terms cancel (the internal disc forces in seat_force) is a few ulps.
const STRUCTURAL: f64 = 1e-9;

/// The settings the union runs over: (cushion, gravity).
const SETTINGS: [(bool, f64); 4] = [
    (false, 0.0),
    (false, STANDARD_GRAVITY),
    (true, 0.0),
    (true, STANDARD_GRAVITY),
];

/// The seat acceleration at initialization (m/s²): not 0, so that what scales with it shows.
const INPUT: f64 = 10.0;

#[derive(Clone, Copy)]
struct Quiet;

impl LogSink for Quiet {
    const MAGIC: u64 = 0x5350_494e_4553_5452;
    const VERSION: FmiVersion = FmiVersion::Fmi2;
    fn emit(&self, _: &CStr, _: Status, _: &str, _: &str) {}
}

/// The variable of value reference `vr` (after FMI 3.0's `time` the list index is not `vr`).
fn variable(vr: u32) -> &'static super::variables::Variable {
    super::variables::lookup(vr)
        .unwrap_or_else(|| panic!("no variable has value reference {vr}"))
        .variable
}

fn vr(name: &str) -> u32 {
    by_name(name)
        .unwrap_or_else(|| panic!("the description has no {name}"))
        .value_reference
}

/// A change to one parameter or to the input before initialization.
#[derive(Debug, Clone, Copy)]
enum Change {
    Real(u32, f64),
    Integer(u32, i32),
    Boolean(u32, bool),
}

/// A Model Exchange instance initialized at `setting` with `changes` applied, in event mode.
fn initialized(setting: (bool, f64), changes: &[Change]) -> Result<Instance<Quiet>, CallError> {
    let mut instance = Instance::new(
        "structure",
        InterfaceType::ModelExchange,
        GUID,
        Ok(None),
        Quiet,
        false,
    )?;
    let (cushion, gravity) = setting;
    instance.set_boolean(&[vr("cushion")], &[cushion])?;
    instance.set_real(&[vr("gravity")], &[gravity])?;
    instance.enter_initialization_mode()?;
    instance.set_real(&[vr("seat_acceleration")], &[INPUT])?;
    for &change in changes {
        match change {
            Change::Real(vr, x) => instance.set_real(&[vr], &[x])?,
            Change::Integer(vr, i) => instance.set_integer(&[vr], &[i], &[Kind::Enumeration])?,
            Change::Boolean(vr, b) => instance.set_boolean(&[vr], &[b])?,
        };
    }
    instance.exit_initialization_mode()?;
    Ok(instance)
}

/// The input and the continuous states: the knowns of the outputs and derivatives.
fn continuous_knowns() -> Vec<u32> {
    let mut knowns = vec![vr("seat_acceleration")];
    knowns.extend(STATE_VECTOR.iter().map(|s| s.value_reference));
    knowns
}

/// For each unknown, the knowns with a structural Jacobian entry in any setting.
fn jacobian_pattern(unknowns: &[u32], knowns: &[u32]) -> Result<Vec<Dependencies>, CallError> {
    let mut pattern = vec![vec![false; knowns.len()]; unknowns.len()];
    for setting in SETTINGS {
        let mut instance = initialized(setting, &[])?;
        let mut jacobian = vec![vec![0.0; knowns.len()]; unknowns.len()];
        let mut column = vec![0.0; unknowns.len()];
        for (k, &known) in knowns.iter().enumerate() {
            instance.directional_derivative(unknowns, &[known], &[1.0], &mut column)?;
            for (row, &c) in jacobian.iter_mut().zip(&column) {
                row[k] = c;
            }
        }
        for (row, marks) in jacobian.iter().zip(&mut pattern) {
            let largest = row.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for (mark, x) in marks.iter_mut().zip(row) {
                *mark |= x.abs() > STRUCTURAL * largest;
            }
        }
    }
    Ok(dependencies(unknowns, knowns, &pattern))
}

fn dependencies(unknowns: &[u32], knowns: &[u32], pattern: &[Vec<bool>]) -> Vec<Dependencies> {
    unknowns
        .iter()
        .zip(pattern)
        .map(|(&unknown, marks)| {
            let mut knowns: Vec<u32> = knowns
                .iter()
                .zip(marks)
                .filter(|(_, on)| **on)
                .map(|(k, _)| *k)
                .collect();
            knowns.sort_unstable();
            Dependencies { unknown, knowns }
        })
        .collect()
}

/// The change of each parameter (and of the input) that initialization is probed with: a Real
/// by 1 % (from 0 to 1), the solver to the other method, the cushion switched.
fn probes(setting: (bool, f64)) -> Vec<(u32, Change)> {
    let mut probes = vec![(
        vr("seat_acceleration"),
        Change::Real(vr("seat_acceleration"), 2.0 * INPUT),
    )];
    for v in VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let value_reference = v.value_reference;
        let change = match (v.kind, v.start) {
            (Kind::Boolean, _) if v.name == "cushion" => {
                Change::Boolean(value_reference, !setting.0)
            }
            // The cushion's contact law: left at its start value (off), as Model Exchange refuses
            // it; on, it leaves the initial unknowns as they are unless the static compression
            // passes cushion.bottom_out.
            (Kind::Boolean, Some(Start::Boolean(b))) => Change::Boolean(value_reference, b),
            (Kind::Enumeration, _) => Change::Integer(value_reference, SOLVER_NEWMARK),
            (Kind::Real, _) if v.name == "gravity" => Change::Real(
                value_reference,
                if setting.1 == 0.0 {
                    1.0
                } else {
                    1.01 * setting.1
                },
            ),
            (Kind::Real, Some(Start::Real(x))) if x != 0.0 => {
                Change::Real(value_reference, 1.01 * x)
            }
            (Kind::Real, _) => Change::Real(value_reference, 1.0),
            (kind, _) => panic!("no probe for {} ({kind:?})", v.name),
        };
        probes.push((value_reference, change));
    }
    probes
}

fn values(instance: &mut Instance<Quiet>, unknowns: &[u32]) -> Result<Vec<f64>, CallError> {
    let mut values = vec![0.0; unknowns.len()];
    instance.get_real(unknowns, &mut values)?;
    Ok(values)
}

/// The outputs added after the first interface (the cushion force, the fracture risks and the
/// injury probability) are not affine in the knowns (a clamp at 0, a running maximum, an index),
/// so a Jacobian column does not show all their dependencies: they are given as a superset from
/// the outputs they are made of. The cushion force on the pelvis states (and through `DRI_max`
/// nothing else); a risk, `risk_max` and `risk_level` on every body's state (the levels'
/// loads); the injury probability as `DRI_max`.
fn added_output_pattern(quantity: Quantity, base: &[Dependencies]) -> Vec<u32> {
    let of = |name: &str| {
        base.iter()
            .find(|d| d.unknown == vr(name))
            .map(|d| d.knowns.clone())
            .unwrap_or_default()
    };
    let mut knowns = match quantity {
        Quantity::CushionForce => vec![vr("Pelvis.x"), vr("Pelvis.v")],
        Quantity::DriInjuryProbability => of("DRI_max"),
        _ => {
            let mut all = Vec::new();
            all.extend(
                STATE_VECTOR
                    .iter()
                    .filter(|s| matches!(s.state, StateVariable::X(_) | StateVariable::V(_)))
                    .map(|s| s.value_reference),
            );
            all
        }
    };
    knowns.sort_unstable();
    knowns
}

/// For each initial unknown, the knowns whose probe moves its value in any setting by more
/// than rounding: a part in 10⁹ of the largest value of its unit among all initial unknowns
/// (an acceleration that cancels to 0 at rest leaves a few ulps of the terms that cancel).
fn initial_pattern(unknowns: &[u32]) -> Result<Vec<Dependencies>, CallError> {
    let knowns: Vec<u32> = probes(SETTINGS[0]).iter().map(|(k, _)| *k).collect();
    let mut runs = Vec::new();
    for setting in SETTINGS {
        let base = values(&mut initialized(setting, &[])?, unknowns)?;
        let mut probed = Vec::new();
        for (_, change) in probes(setting) {
            probed.push(values(&mut initialized(setting, &[change])?, unknowns)?);
        }
        runs.push((base, probed));
    }
    let unit = |vr: u32| variable(vr).unit;
    let scale = |vr: u32| {
        let same_unit = unknowns
            .iter()
            .enumerate()
            .filter(|(_, u)| unit(**u) == unit(vr));
        same_unit
            .flat_map(|(i, _)| runs.iter().map(move |(base, _)| base[i].abs()))
            .fold(0.0f64, f64::max)
    };
    let scales: Vec<f64> = unknowns.iter().map(|&u| scale(u)).collect();
    let mut pattern = vec![vec![false; knowns.len()]; unknowns.len()];
    for (base, probed) in &runs {
        for (k, values) in probed.iter().enumerate() {
            for (i, marks) in pattern.iter_mut().enumerate() {
                marks[k] |= (values[i] - base[i]).abs() > STRUCTURAL * scales[i];
            }
        }
    }
    Ok(dependencies(unknowns, &knowns, &pattern))
}

/// The ModelStructure of the interface, computed from the model.
pub fn model_structure() -> Result<ModelStructure, String> {
    let outputs: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.value_reference)
        .collect();
    let derivatives: Vec<u32> = STATE_VECTOR.iter().map(|s| s.derivative).collect();
    let knowns = continuous_knowns();
    let added = |vr: u32| {
        matches!(
            variable(vr).name.as_str(),
            name if Quantity::parse(name).is_some_and(Quantity::is_added)
        )
    };
    let base: Vec<u32> = outputs.iter().copied().filter(|&o| !added(o)).collect();
    let base_pattern = jacobian_pattern(&base, &knowns).map_err(|e| e.to_string())?;
    let output_pattern = outputs
        .iter()
        .map(
            |&unknown| match base_pattern.iter().find(|d| d.unknown == unknown) {
                Some(d) => d.clone(),
                None => {
                    let quantity =
                        Quantity::parse(&variable(unknown).name).expect("an added output");
                    Dependencies {
                        unknown,
                        knowns: added_output_pattern(quantity, &base_pattern),
                    }
                }
            },
        )
        .collect();
    let mut initial: Vec<u32> = outputs.clone();
    initial.extend(STATE_VECTOR.iter().map(|s| s.value_reference));
    initial.extend(&derivatives);
    initial.sort_unstable();
    Ok(ModelStructure {
        outputs: output_pattern,
        derivatives: jacobian_pattern(&derivatives, &knowns).map_err(|e| e.to_string())?,
        initial_unknowns: initial_pattern(&initial).map_err(|e| e.to_string())?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interface::variables::lookup;
    use crate::subject::{BODY_NAMES, DISC_COUNT, DISC_NAMES};

    fn names(vrs: &[u32]) -> Vec<&'static str> {
        vrs.iter()
            .map(|&k| {
                lookup(k)
                    .expect("a described variable")
                    .variable
                    .name
                    .as_str()
            })
            .collect()
    }

    fn of(list: &[Dependencies], name: &str) -> Vec<&'static str> {
        let unknown = vr(name);
        names(&list.iter().find(|d| d.unknown == unknown).unwrap().knowns)
    }

    /// The chain's topology: a disc's compression on the two bodies it joins, der(x) = v, and
    /// only the pelvis and the seat force feel the seat acceleration directly. At rest under
    /// gravity disc j carries the weight of the bodies above it, so its compression depends on
    /// its stiffness, those masses, gravity and the occupant's mass, and on nothing else.
    #[test]
    fn dependencies_are_those_of_the_chain() {
        let s = model_structure().unwrap();
        for (j, disc) in DISC_NAMES.iter().enumerate() {
            let (upper, lower) = (BODY_NAMES[j], BODY_NAMES[j + 1]);
            let mut expected = vec![format!("{upper}.x"), format!("{lower}.x")];
            assert_eq!(of(&s.outputs, &format!("{disc}.compression")), expected);
            expected.extend([format!("{upper}.v"), format!("{lower}.v")]);
            assert_eq!(of(&s.outputs, &format!("{disc}.force")), expected);

            let mut at_rest = vec![format!("{disc}.k")];
            at_rest.extend(BODY_NAMES[..=j].iter().map(|b| format!("{b}.m")));
            // occupant.mass scales both.
            at_rest.extend(["gravity".into(), "occupant.mass".into()]);
            assert_eq!(
                of(&s.initial_unknowns, &format!("{disc}.compression")),
                at_rest
            );
        }
        for body in BODY_NAMES {
            assert_eq!(
                of(&s.derivatives, &format!("der({body}.x)")),
                [format!("{body}.v")]
            );
        }
        let feedthrough: Vec<&str> = s
            .outputs
            .iter()
            .filter(|d| d.knowns.contains(&vr("seat_acceleration")))
            .map(|d| VARIABLES[d.unknown as usize].name.as_str())
            .collect();
        assert_eq!(feedthrough, ["Pelvis.force", "seat_force"]);
        assert_eq!(of(&s.outputs, "DRI"), ["DRI.x"]);
        assert_eq!(
            of(&s.derivatives, "der(DRI.v)"),
            ["seat_acceleration", "DRI.x", "DRI.v"]
        );
        // The first interface's outputs, then the cushion force, the risks, risk_max, risk_level
        // and the injury probability.
        assert_eq!(s.outputs.len(), 4 * DISC_COUNT + 10);
    }
}
