//! Newmark-β integration (the paper's method) on the banded matrices of the chain.

use crate::Error;
use crate::limits::NEWMARK_MAX_SUBSTEPS;
use crate::lti::{shared_step, step_key};
use crate::model::SpineModel;
use crate::parameter::Parameter;
use crate::tridiagonal::TridiagonalFactor;

/// Newmark's parameters. The default, average acceleration (γ = ½, β = ¼), is unconditionally
/// stable, second-order accurate and conserves the energy of undamped free vibration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewmarkParameters {
    /// γ, the weight of the end-of-step acceleration in the velocity update (dimensionless).
    pub gamma: f64,
    /// β, the weight of the end-of-step acceleration in the displacement update
    /// (dimensionless).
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
    /// Checks γ ≥ 0 and 0 < β ≤ ½, both finite.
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
                "Newmark parameters need gamma >= 0 and 0 < beta <= 1/2, got gamma={:?}, beta={:?}",
                self.gamma, self.beta
            )))
        }
    }

    /// The one Newmark-parameter check of every front end: γ, β and the internal step in their
    /// ranges, and 2β ≥ γ, which keeps the scheme unconditionally stable.
    pub fn check(&self, max_step: f64) -> Result<(), Error> {
        Parameter::NewmarkStep.check(max_step)?;
        Parameter::NewmarkGamma.check(self.gamma)?;
        Parameter::NewmarkBeta.check(self.beta)?;
        if 2.0 * self.beta < self.gamma {
            return Err(Error::InvalidParameter(format!(
                "newmark.beta = {:?} must be at least newmark.gamma / 2 = {:?} for unconditional \
                 stability (2 beta >= gamma)",
                self.beta,
                self.gamma / 2.0
            )));
        }
        Ok(())
    }
}

/// How many equal Newmark steps of at most `max_step` cover `h` (a step a hair above a whole
/// number of `max_step` does not take one more); more than [`NEWMARK_MAX_SUBSTEPS`] is an error.
pub fn substep_count(h: f64, max_step: f64) -> Result<usize, Error> {
    let substeps = (h / max_step * (1.0 - 1e-12)).ceil().max(1.0);
    if substeps > NEWMARK_MAX_SUBSTEPS {
        return Err(Error::InvalidInput(format!(
            "a {h:?} s step would take {substeps:.1e} Newmark steps of {max_step:?} s, more than \
             {NEWMARK_MAX_SUBSTEPS:e}: use shorter communication steps or the exact solver"
        )));
    }
    Ok(substeps as usize)
}

/// Newmark's constants for a step h (Bathe's a₀…a₇), with which a step of
/// M ẍ + C ẋ + K x = f solves (K + a₁ C + a₀ M) x' = f' + C (a₁ x + a₄ ẋ + a₅ ẍ)
/// + M (a₀ x + a₂ ẋ + a₃ ẍ), then ẍ' = a₀ (x' − x) − a₂ ẋ − a₃ ẍ and ẋ' = ẋ + a₆ ẍ + a₇ ẍ'.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Constants {
    /// 1/(βh²)
    pub a0: f64,
    /// γ/(βh)
    pub a1: f64,
    /// 1/(βh)
    pub a2: f64,
    /// 1/(2β) − 1
    pub a3: f64,
    /// γ/β − 1
    pub a4: f64,
    /// h (γ/(2β) − 1)
    pub a5: f64,
    /// h (1 − γ)
    pub a6: f64,
    /// h γ
    pub a7: f64,
}

impl Constants {
    pub fn new(NewmarkParameters { gamma, beta }: NewmarkParameters, h: f64) -> Self {
        Self {
            a0: 1.0 / (beta * h * h),
            a1: gamma / (beta * h),
            a2: 1.0 / (beta * h),
            a3: 0.5 / beta - 1.0,
            a4: gamma / beta - 1.0,
            a5: h * (0.5 * gamma / beta - 1.0),
            a6: h * (1.0 - gamma),
            a7: h * gamma,
        }
    }
}

/// Everything that depends on the step size h: Newmark's constants and the effective stiffness
/// K + a₁ C + a₀ M, factored once.
#[derive(Debug, Clone)]
struct StepSize {
    /// The communication step's [`step_key`] and its number of sub-steps.
    key: (u64, usize),
    factor: TridiagonalFactor,
    constants: Constants,
}

impl StepSize {
    fn new(
        model: &SpineModel,
        parameters: NewmarkParameters,
        h: f64,
        key: (u64, usize),
    ) -> Result<Self, Error> {
        let constants = Constants::new(parameters, h);
        let factor = model
            .stiffness()
            .plus_scaled(model.damping(), constants.a1)
            .plus_scaled_diagonal(model.masses(), constants.a0)
            .factor()
            .ok_or_else(|| {
                Error::Numerical(format!(
                    "the Newmark effective stiffness for a {h:?} s step is not positive definite"
                ).into())
            })?;
        Ok(Self {
            key,
            factor,
            constants,
        })
    }
}

/// Newmark-β on the chain. The sub-steps of one call carry the acceleration from one to the
/// next instead of recomputing it from the equation of motion; each call starts from the
/// equation of motion, so that a step is a function of (x, ẋ) and the input alone and a
/// restored state replays bit for bit.
#[derive(Debug, Clone)]
pub struct NewmarkIntegrator {
    parameters: NewmarkParameters,
    step_size: Option<StepSize>,
    x: Vec<f64>,
    v: Vec<f64>,
    /// ẍ at (x, v).
    acceleration: Vec<f64>,
    /// The forward-eliminated, pivot-scaled load of the step being taken.
    rhs: Vec<f64>,
}

impl NewmarkIntegrator {
    /// Any parameters with γ ≥ 0 and 0 < β ≤ ½ (the ranges of [`crate::limits`] are enforced by
    /// [`crate::Simulation`]; the integrator itself stays general for its convergence tests).
    pub fn new(parameters: NewmarkParameters, dof: usize) -> Result<Self, Error> {
        parameters.validate()?;
        Ok(Self {
            parameters,
            step_size: None,
            x: vec![0.0; dof],
            v: vec![0.0; dof],
            acceleration: vec![0.0; dof],
            rhs: vec![0.0; dof],
        })
    }

    /// The Newmark parameters the integrator steps with.
    pub fn parameters(&self) -> NewmarkParameters {
        self.parameters
    }

    /// The displacements after the last step.
    pub fn x(&self) -> &[f64] {
        &self.x
    }

    /// The velocities after the last step.
    pub fn v(&self) -> &[f64] {
        &self.v
    }

    /// One step of length `h` with excitation u going from `u_start` to `u_end`, in place.
    pub fn advance(
        &mut self,
        model: &SpineModel,
        x: &mut [f64],
        v: &mut [f64],
        h: f64,
        u_start: f64,
        u_end: f64,
    ) -> Result<(), Error> {
        self.advance_substeps(model, x, v, h, 1, u_start, u_end)?;
        x.copy_from_slice(&self.x);
        v.copy_from_slice(&self.v);
        Ok(())
    }

    /// `substeps` equal steps over `h` from (x, v), the input linear from `u_start` to `u_end`;
    /// the result is in [`Self::x`] and [`Self::v`]. A non-finite result is an error.
    #[allow(clippy::too_many_arguments)]
    pub fn advance_substeps(
        &mut self,
        model: &SpineModel,
        x: &[f64],
        v: &[f64],
        h: f64,
        substeps: usize,
        u_start: f64,
        u_end: f64,
    ) -> Result<(), Error> {
        // The sub-steps of the shared communication step, as on the modes.
        let key = (step_key(h), substeps);
        if self.step_size.as_ref().is_none_or(|s| s.key != key) {
            self.step_size = None;
            let dt = shared_step(h) / substeps as f64;
            self.step_size = Some(StepSize::new(model, self.parameters, dt, key)?);
        }
        self.x.copy_from_slice(x);
        self.v.copy_from_slice(v);
        model.acceleration(x, v, u_start, &mut self.acceleration);
        let input = |k: usize| u_start + (u_end - u_start) * k as f64 / substeps as f64;
        for k in 0..substeps {
            self.step(model, input(k + 1));
        }
        let finite = self.x.iter().chain(&self.v).chain(&self.acceleration);
        if !finite.into_iter().all(|z| z.is_finite()) {
            return Err(Error::Numerical(
                "the Newmark step would give a non-finite state".into(),
            ));
        }
        Ok(())
    }

    /// One step of the cached size from the own state, whose acceleration is known, to the
    /// input `u_end`. Two passes over the chain: the effective load C p + M q (p, q the
    /// predictors, C tridiagonal, M diagonal) with the forward elimination of LDLᵀ, then the
    /// back substitution with the Newmark updates of each body as soon as its x is final. The
    /// arithmetic per element is that of the textbook sequence (load, solve, update), in the
    /// same order, so the results are the same to the bit.
    fn step(&mut self, model: &SpineModel, u_end: f64) {
        let Some(size) = self.step_size.as_ref() else {
            return;
        };
        let c = &size.constants;
        let n = self.x.len();
        if n == 0 {
            return;
        }
        let x = &mut self.x[..n];
        let v = &mut self.v[..n];
        let acceleration = &mut self.acceleration[..n];
        let rhs = &mut self.rhs[..n];
        let mass = &model.masses()[..n];
        let damping = model.damping();
        let diagonal = &damping.diagonal[..n];
        let off = &damping.off_diagonal[..n - 1];
        let (multipliers, inverse_pivots) = size.factor.parts();
        let multipliers = &multipliers[..n - 1];
        let inverse_pivots = &inverse_pivots[..n];

        let predictor = |x: f64, v: f64, a: f64| c.a1 * x + c.a4 * v + c.a5 * a;
        let inertia = |i: usize, damping_load: f64| {
            damping_load + mass[i] * (c.a0 * x[i] + c.a2 * v[i] + c.a3 * acceleration[i] - u_end)
        };
        // Pass 1: load and forward elimination; `eliminated` is b[i] before the pivot scaling.
        let mut p_here = predictor(x[0], v[0], acceleration[0]);
        let mut eliminated;
        if n == 1 {
            eliminated = inertia(0, diagonal[0] * p_here);
        } else {
            let mut p_next = predictor(x[1], v[1], acceleration[1]);
            eliminated = inertia(0, diagonal[0] * p_here + off[0] * p_next);
            rhs[0] = eliminated * inverse_pivots[0];
            for i in 1..n - 1 {
                let p_before = p_here;
                p_here = p_next;
                p_next = predictor(x[i + 1], v[i + 1], acceleration[i + 1]);
                let load = diagonal[i] * p_here + off[i - 1] * p_before + off[i] * p_next;
                eliminated = inertia(i, load) - multipliers[i - 1] * eliminated;
                rhs[i] = eliminated * inverse_pivots[i];
            }
            let last = n - 1;
            let load = diagonal[last] * p_next + off[last - 1] * p_here;
            eliminated = inertia(last, load) - multipliers[last - 1] * eliminated;
        }
        // Pass 2: back substitution, each body updated once its new x is known.
        let mut update = |i: usize, x_new: f64| {
            let a_start = acceleration[i];
            let a_end = c.a0 * (x_new - x[i]) - c.a2 * v[i] - c.a3 * a_start;
            v[i] += c.a6 * a_start + c.a7 * a_end;
            acceleration[i] = a_end;
            x[i] = x_new;
        };
        let mut x_new = eliminated * inverse_pivots[n - 1];
        update(n - 1, x_new);
        for i in (0..n - 1).rev() {
            x_new = rhs[i] - multipliers[i] * x_new;
            update(i, x_new);
        }
    }
}
