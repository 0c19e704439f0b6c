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

/// Everything that depends on the step size h: Newmark's constants (Bathe's a₀…a₇) and the
/// effective stiffness K + a₁ C + a₀ M, factored once.
#[derive(Debug, Clone)]
struct StepSize {
    step: f64,
    factor: TridiagonalFactor,
    /// 1/(βh²)
    a0: f64,
    /// γ/(βh)
    a1: f64,
    /// 1/(βh)
    a2: f64,
    /// 1/(2β) − 1
    a3: f64,
    /// γ/β − 1
    a4: f64,
    /// h (γ/(2β) − 1)
    a5: f64,
    /// h (1 − γ)
    a6: f64,
    /// h γ
    a7: f64,
}

impl StepSize {
    fn new(
        model: &SpineModel,
        NewmarkParameters { gamma, beta }: NewmarkParameters,
        h: f64,
    ) -> Self {
        let a0 = 1.0 / (beta * h * h);
        let a1 = gamma / (beta * h);
        let factor = model
            .stiffness()
            .plus_scaled(model.damping(), a1)
            .plus_scaled_diagonal(model.masses(), a0)
            .factor()
            .expect("K + γ/(βh)C + M/(βh²) is positive definite for valid data");
        Self {
            step: h,
            factor,
            a0,
            a1,
            a2: 1.0 / (beta * h),
            a3: 0.5 / beta - 1.0,
            a4: gamma / beta - 1.0,
            a5: h * (0.5 * gamma / beta - 1.0),
            a6: h * (1.0 - gamma),
            a7: h * gamma,
        }
    }
}

#[derive(Debug, Clone)]
pub struct NewmarkIntegrator {
    parameters: NewmarkParameters,
    step_size: Option<StepSize>,
    acceleration: Vec<f64>,
    predictor: Vec<f64>,
    rhs: Vec<f64>,
}

impl NewmarkIntegrator {
    pub fn new(parameters: NewmarkParameters, dof: usize) -> Result<Self, Error> {
        parameters.validate()?;
        Ok(Self {
            parameters,
            step_size: None,
            acceleration: vec![0.0; dof],
            predictor: vec![0.0; dof],
            rhs: vec![0.0; dof],
        })
    }

    pub fn parameters(&self) -> NewmarkParameters {
        self.parameters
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
        if self.step_size.as_ref().is_none_or(|s| s.step != h) {
            self.step_size = Some(StepSize::new(model, self.parameters, h));
        }
        let c = self.step_size.as_ref().expect("just set");
        model.acceleration(x, v, u_start, &mut self.acceleration);
        for i in 0..x.len() {
            self.predictor[i] = c.a1 * x[i] + c.a4 * v[i] + c.a5 * self.acceleration[i];
        }
        model.damping().mul_vec(&self.predictor, &mut self.rhs);
        for (i, m) in model.masses().iter().enumerate() {
            self.rhs[i] += m * (c.a0 * x[i] + c.a2 * v[i] + c.a3 * self.acceleration[i] - u_end);
        }
        let mut next_x = std::mem::take(&mut self.rhs);
        c.factor.solve_in_place(&mut next_x);
        for i in 0..x.len() {
            let a_start = self.acceleration[i];
            let a_end = c.a0 * (next_x[i] - x[i]) - c.a2 * v[i] - c.a3 * a_start;
            v[i] += c.a6 * a_start + c.a7 * a_end;
        }
        x.copy_from_slice(&next_x);
        self.rhs = next_x;
    }
}
