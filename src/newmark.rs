//! Newmark-β integration (the paper's method) on the banded matrices of the chain.

use crate::Error;
use crate::model::SpineModel;
use crate::tridiagonal::TridiagonalFactor;

/// Newmark's parameters. The default, average acceleration (γ = ½, β = ¼), is unconditionally
/// stable, second-order accurate and conserves the energy of undamped free vibration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewmarkParameters {
    pub gamma: f64,
    pub beta: f64,
}

impl Default for NewmarkParameters {
    fn default() -> Self {
        Self {
            gamma: 0.5,
            beta: 0.25,
        }
    }
}

impl NewmarkParameters {
    pub fn validate(&self) -> Result<(), Error> {
        let ok = self.gamma.is_finite()
            && self.beta.is_finite()
            && self.gamma >= 0.0
            && self.beta > 0.0
            && self.beta <= 0.5;
        if ok {
            Ok(())
        } else {
            Err(Error::InvalidParameter(format!(
                "Newmark parameters need gamma >= 0 and 0 < beta <= 1/2, got gamma={}, beta={}",
                self.gamma, self.beta
            )))
        }
    }
}

/// Effective stiffness K + γ/(βh) C + 1/(βh²) M, factored for one step size.
#[derive(Debug, Clone)]
struct Factored {
    step: f64,
    factor: TridiagonalFactor,
}

#[derive(Debug, Clone)]
pub struct NewmarkIntegrator {
    parameters: NewmarkParameters,
    factored: Option<Factored>,
    acceleration: Vec<f64>,
    predictor: Vec<f64>,
    rhs: Vec<f64>,
}

impl NewmarkIntegrator {
    pub fn new(parameters: NewmarkParameters, dof: usize) -> Result<Self, Error> {
        parameters.validate()?;
        Ok(Self {
            parameters,
            factored: None,
            acceleration: vec![0.0; dof],
            predictor: vec![0.0; dof],
            rhs: vec![0.0; dof],
        })
    }

    pub fn parameters(&self) -> NewmarkParameters {
        self.parameters
    }

    fn factor_for(&mut self, model: &SpineModel, h: f64) -> &TridiagonalFactor {
        let stale = self.factored.as_ref().is_none_or(|f| f.step != h);
        if stale {
            let NewmarkParameters { gamma, beta } = self.parameters;
            let effective = model
                .stiffness()
                .plus_scaled(model.damping(), gamma / (beta * h))
                .plus_scaled_diagonal(model.masses(), 1.0 / (beta * h * h));
            let factor = effective
                .factor()
                .expect("K + γ/(βh)C + M/(βh²) is positive definite for valid data");
            self.factored = Some(Factored { step: h, factor });
        }
        &self.factored.as_ref().expect("just factored").factor
    }

    /// One step of length `h` with excitation u going from `u_start` to `u_end`. The starting
    /// acceleration comes from the equation of motion, so the state is just (x, ẋ).
    pub fn advance(
        &mut self,
        model: &SpineModel,
        x: &mut [f64],
        v: &mut [f64],
        h: f64,
        u_start: f64,
        u_end: f64,
    ) {
        let NewmarkParameters { gamma, beta } = self.parameters;
        model.acceleration(x, v, u_start, &mut self.acceleration);
        // Velocity-like combination multiplying C, and the one multiplying M.
        for i in 0..x.len() {
            self.predictor[i] = gamma / (beta * h) * x[i]
                + (gamma / beta - 1.0) * v[i]
                + h * (gamma / (2.0 * beta) - 1.0) * self.acceleration[i];
        }
        model.damping().mul_vec(&self.predictor, &mut self.rhs);
        for (i, m) in model.masses().iter().enumerate() {
            self.rhs[i] += m
                * (-u_end
                    + x[i] / (beta * h * h)
                    + v[i] / (beta * h)
                    + (0.5 / beta - 1.0) * self.acceleration[i]);
        }
        let mut next_x = std::mem::take(&mut self.rhs);
        self.factor_for(model, h).solve_in_place(&mut next_x);
        for i in 0..x.len() {
            let a0 = self.acceleration[i];
            let a1 =
                (next_x[i] - x[i]) / (beta * h * h) - v[i] / (beta * h) - (0.5 / beta - 1.0) * a0;
            v[i] += h * ((1.0 - gamma) * a0 + gamma * a1);
        }
        x.copy_from_slice(&next_x);
        self.rhs = next_x;
    }
}
