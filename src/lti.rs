//! Exact discretisation of a linear time-invariant system ṡ = A s + B u.
//!
//! For an input that is linear over a step of length h (a first-order hold, which includes a
//! held input), the step is exact through the matrix exponential of the augmented system
//!
//! ```text
//!     exp [ A·h  B·h  0 ]   [ Φ  Γ₁  Γ₂ ]
//!         [ 0    0    1 ] = [ 0  1   1  ]      s(h) = Φ s₀ + Γ₁ u₀ + Γ₂ (u₁ − u₀).
//!         [ 0    0    0 ]   [ 0  0   1  ]
//! ```

use nalgebra::{DMatrix, DVector};

/// The exact one-step map for one step size.
#[derive(Debug, Clone)]
pub struct Discretization {
    step: f64,
    phi: DMatrix<f64>,
    /// Γ₁ − Γ₂: weight of the input at the start of the step.
    gamma_start: DVector<f64>,
    /// Γ₂: weight of the input at the end of the step.
    gamma_end: DVector<f64>,
}

impl Discretization {
    pub fn new(a: &DMatrix<f64>, b: &DVector<f64>, step: f64) -> Self {
        let n = a.nrows();
        let mut augmented = DMatrix::zeros(n + 2, n + 2);
        augmented.view_mut((0, 0), (n, n)).copy_from(&(a * step));
        augmented.view_mut((0, n), (n, 1)).copy_from(&(b * step));
        augmented[(n, n + 1)] = 1.0;
        let e = augmented.exp();
        let gamma_hold = e.view((0, n), (n, 1)).column(0).into_owned();
        let gamma_end = e.view((0, n + 1), (n, 1)).column(0).into_owned();
        Self {
            step,
            phi: e.view((0, 0), (n, n)).into_owned(),
            gamma_start: gamma_hold - &gamma_end,
            gamma_end,
        }
    }

    /// `next = Φ state + (Γ₁ − Γ₂) u_start + Γ₂ u_end`
    pub fn apply(&self, state: &DVector<f64>, u_start: f64, u_end: f64, next: &mut DVector<f64>) {
        next.gemv(1.0, &self.phi, state, 0.0);
        next.axpy(u_start, &self.gamma_start, 1.0);
        next.axpy(u_end, &self.gamma_end, 1.0);
    }
}

/// How many step sizes an integrator remembers: a fixed-step run uses one, an importer that
/// ends on a short last step two; more than a few means the sizes vary freely.
const CACHED_STEP_SIZES: usize = 8;

/// Exact integrator with its discretisations cached per step size.
#[derive(Debug, Clone)]
pub struct ExactIntegrator {
    a: DMatrix<f64>,
    b: DVector<f64>,
    /// Most recently used first.
    cache: Vec<Discretization>,
    scratch: DVector<f64>,
}

impl ExactIntegrator {
    pub fn new(a: DMatrix<f64>, b: DVector<f64>) -> Self {
        let n = a.nrows();
        Self {
            a,
            b,
            cache: Vec::with_capacity(CACHED_STEP_SIZES),
            scratch: DVector::zeros(n),
        }
    }

    /// Advances `state` by `step` with the input going linearly from `u_start` to `u_end`.
    pub fn advance(&mut self, state: &mut DVector<f64>, step: f64, u_start: f64, u_end: f64) {
        let found = self.cache.iter().position(|d| d.step == step);
        let index = match found {
            Some(i) => i,
            None => {
                if self.cache.len() == CACHED_STEP_SIZES {
                    self.cache.pop();
                }
                self.cache
                    .insert(0, Discretization::new(&self.a, &self.b, step));
                0
            }
        };
        if index != 0 {
            self.cache[..=index].rotate_right(1);
        }
        self.cache[0].apply(state, u_start, u_end, &mut self.scratch);
        std::mem::swap(state, &mut self.scratch);
    }

    /// Number of discretisations computed and kept (for tests of the cache).
    pub fn cached_step_sizes(&self) -> usize {
        self.cache.len()
    }
}
