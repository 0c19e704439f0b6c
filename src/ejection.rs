//! The paper's safe ejection parameters (section III): the drag on the ejected pilot, the
//! critical time to clear the tail, and the ramp pulse that lifts the seat over the tail in it.

use crate::Error;

/// Drag coefficient of a seated man (paper).
pub const DRAG_COEFFICIENT: f64 = 1.0;
/// Air density (kg/m³, paper).
pub const AIR_DENSITY: f64 = 1.202;
/// Frontal area of a seated man (m², paper).
pub const FRONTAL_AREA: f64 = 0.8;
/// Ejected mass (kg): pilot with seat and equipment. The paper gives none; with 100 kg, tail
/// distances of 10–15 m at 300 m/s give t_c = 0.24–0.29 s, around the paper's choice of 0.25 s.
pub const EJECTED_MASS: f64 = 100.0;

/// Inputs of the critical-time problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ejection {
    /// Distance from cockpit to tail, L (m).
    pub tail_distance: f64,
    /// Flight speed, V (m/s).
    pub speed: f64,
    /// Ejected mass, m (kg).
    pub mass: f64,
    /// Drag coefficient, C_d (dimensionless).
    pub drag_coefficient: f64,
    /// Air density, ρ (kg/m³).
    pub air_density: f64,
    /// Frontal area, A (m²).
    pub frontal_area: f64,
}

impl Ejection {
    /// The paper's drag data with the default ejected mass.
    pub fn new(tail_distance: f64, speed: f64) -> Self {
        Self {
            tail_distance,
            speed,
            mass: EJECTED_MASS,
            drag_coefficient: DRAG_COEFFICIENT,
            air_density: AIR_DENSITY,
            frontal_area: FRONTAL_AREA,
        }
    }

    /// b = C_d ρ A / (2m) (1/m), from v̇ = −bv².
    pub fn drag_constant(&self) -> Result<f64, Error> {
        positive("mass", self.mass)?;
        positive("drag coefficient", self.drag_coefficient)?;
        positive("air density", self.air_density)?;
        positive("frontal area", self.frontal_area)?;
        Ok(self.drag_coefficient * self.air_density * self.frontal_area / (2.0 * self.mass))
    }

    /// Critical time t_c (s): when drag has set the pilot back by the tail distance, from
    /// Z − ln(1 + Z) = bL with Z = bV·t_c.
    pub fn critical_time(&self) -> Result<f64, Error> {
        positive("tail distance", self.tail_distance)?;
        positive("speed", self.speed)?;
        let b = self.drag_constant()?;
        let z = solve_z(b * self.tail_distance)?;
        Ok(z / (b * self.speed))
    }
}

/// Z − ln(1 + Z), accurate for tiny Z where the two terms cancel.
pub fn z_minus_log1p(z: f64) -> f64 {
    if z.abs() < 0.05 {
        // Σ_{k≥2} (−1)^k z^k / k, to well below an ulp for |z| < 0.05.
        let mut term = z * z;
        let mut sum = 0.0;
        for k in 2..=16 {
            sum += term / k as f64 * if k % 2 == 0 { 1.0 } else { -1.0 };
            term *= z;
        }
        sum
    } else {
        z - z.ln_1p()
    }
}

/// The positive root of Z − ln(1 + Z) = c for c > 0.
///
/// The left side is convex and increasing for Z > 0, and Z₀ = c + √(2c) lies above the root for
/// every c > 0, so Newton's method descends to it monotonically from there.
pub fn solve_z(c: f64) -> Result<f64, Error> {
    positive("bL", c)?;
    let mut z = c + (2.0 * c).sqrt();
    for _ in 0..200 {
        let residual = z_minus_log1p(z) - c;
        let step = residual * (1.0 + z) / z;
        let next = z - step;
        if !next.is_finite() || next <= 0.0 || next >= z {
            return Ok(z);
        }
        z = next;
        if step.abs() <= 4.0 * f64::EPSILON * z {
            return Ok(z);
        }
    }
    Ok(z)
}

/// Ramp rate k₀ = 6H/t_c³ (m/s³) that lifts the seat by `height` in `critical_time` from rest.
pub fn ramp_rate(height: f64, critical_time: f64) -> Result<f64, Error> {
    positive("tail height", height)?;
    positive("critical time", critical_time)?;
    Ok(6.0 * height / critical_time.powi(3))
}

fn positive(what: &str, value: f64) -> Result<(), Error> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter(format!(
            "{what} must be finite and positive, got {value:?}"
        )))
    }
}
