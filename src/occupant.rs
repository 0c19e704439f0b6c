//! Occupants of other sizes: the paper's subject (or a subject file) scaled to a body mass by
//! the dimensional-analysis scaling used to size the Hybrid III family of crash dummies.
//!
//! With equal density and geometric similarity, a total-mass ratio λ_m gives the length scale
//! λ = λ_m^(1/3) (Eppinger, Marcus & Morgan 1984, SAE 840885; Mertz et al. 1989, SAE 890756).
//! With equal tissue moduli the quantities scale as
//!
//! - mass m ∝ λ³ (volume),
//! - axial stiffness k = E·A/L ∝ λ²/λ = λ,
//! - time ∝ √(m/k) = λ: natural frequencies ∝ 1/λ,
//! - Rayleigh α (1/s) ∝ 1/λ and β (s) ∝ λ, so every mode keeps its damping ratio
//!   ζ = α/(2ω) + βω/2.
//!
//! The standard sizes are the Hybrid III family's total masses (49 CFR 572 subparts O and E;
//! Mertz et al. 1989 for all three): 5th-percentile female 49.1 kg, 50th-percentile male 77.7 kg,
//! 95th-percentile male 101.3 kg. The paper's segments (47.3 kg head to pelvis, the seated part
//! of the body) are taken as those of a 50th-percentile male.

use crate::Error;
use crate::subject::Subject;

/// A standard occupant size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Percentile {
    /// Size percentile of the population (%), e.g. 5, 50 or 95.
    pub percentile: f64,
    /// Who the size stands for, e.g. "5th-percentile female (Hybrid III small female)".
    pub description: &'static str,
    /// Whole-body mass (kg).
    pub body_mass: f64,
}

/// The Hybrid III family (Mertz et al. 1989; 49 CFR 572).
pub const PERCENTILES: [Percentile; 3] = [
    Percentile {
        percentile: 5.0,
        description: "5th-percentile female (Hybrid III small female)",
        body_mass: 49.1,
    },
    Percentile {
        percentile: 50.0,
        description: "50th-percentile male (Hybrid III mid-size male)",
        body_mass: 77.7,
    },
    Percentile {
        percentile: 95.0,
        description: "95th-percentile male (Hybrid III large male)",
        body_mass: 101.3,
    },
];

pub use crate::subject::PAPER_BODY_MASS;

pub use crate::limits::OCCUPANT_MASS;

/// The body mass of a standard percentile (5, 50 or 95).
pub fn percentile_body_mass(percentile: f64) -> Result<f64, Error> {
    PERCENTILES
        .iter()
        .find(|p| p.percentile == percentile)
        .map(|p| p.body_mass)
        .ok_or_else(|| {
            Error::InvalidParameter(format!(
                "`occupant.percentile`: must be 5, 50 or 95, got {percentile}"
            ))
        })
}

/// Length scale λ = (target / reference)^(1/3) between two body masses.
pub fn length_scale(reference_body_mass: f64, target_body_mass: f64) -> Result<f64, Error> {
    for (what, m) in [
        ("reference body mass", reference_body_mass),
        ("`occupant.mass`", target_body_mass),
    ] {
        if !OCCUPANT_MASS.contains(m) {
            return Err(Error::InvalidParameter(format!(
                "{what}: {m:?} kg is outside [{:?}, {:?}] kg",
                OCCUPANT_MASS.min, OCCUPANT_MASS.max
            )));
        }
    }
    Ok((target_body_mass / reference_body_mass).cbrt())
}

/// `subject` (a person of `reference_body_mass`) scaled to `target_body_mass`.
pub fn scale(
    subject: &Subject,
    reference_body_mass: f64,
    target_body_mass: f64,
) -> Result<Subject, Error> {
    let lambda = length_scale(reference_body_mass, target_body_mass)?;
    let scaled = Subject {
        masses: subject.masses.map(|m| m * lambda.powi(3)),
        stiffnesses: subject.stiffnesses.map(|k| k * lambda),
        alpha: subject.alpha / lambda,
        beta: subject.beta * lambda,
    };
    scaled.validate()?;
    Ok(scaled)
}
