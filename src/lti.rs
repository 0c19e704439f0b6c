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
//!
//! The exponential takes bounded time ([`crate::expm`]) and every discretisation checks itself
//! against two exact solutions of the continuous system before it is used: the equilibrium under
//! a held input must be a fixed point of the step, and the particular solution of a ramp must be
//! carried to itself one step later.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};

use crate::expm::expm_balanced;
use crate::numerical::NumericalError;

/// How far a discretisation may miss the exact solutions it is checked against, relative to
/// their size: above the rounding of the most ill-conditioned subjects the ranges allow (masses
/// alternating 0.05 and 50 kg on discs alternating 10⁴ and 10⁸ N/m reach ~2e-8 in the modal
/// decomposition; the paper's subject ~1e-14), far below an error that would show in an output.
pub const SELF_CHECK_TOLERANCE: f64 = 1e-7;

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

/// Exact solutions of ṡ = A s + B u used to check a discretisation: the equilibrium under
/// u = 1 and the constant offset of the particular solution under u = t.
#[derive(Debug, Clone)]
pub struct Invariants {
    /// A s + B = 0.
    equilibrium: DVector<f64>,
    /// A s = equilibrium: s(t) = equilibrium·t + ramp_offset solves ṡ = A s + B t.
    ramp_offset: DVector<f64>,
}

impl Invariants {
    /// The equilibrium and ramp offset of ṡ = A s + B u; an error if A is singular or they
    /// are not finite.
    pub fn new(a: &DMatrix<f64>, b: &DVector<f64>) -> Result<Self, NumericalError> {
        let lu = a.clone().lu();
        let equilibrium = lu
            .solve(&(-b))
            .ok_or_else(|| NumericalError("the system matrix is singular".into()))?;
        let ramp_offset = lu
            .solve(&equilibrium)
            .ok_or_else(|| NumericalError("the system matrix is singular".into()))?;
        let all = equilibrium.iter().chain(ramp_offset.iter());
        if !all.clone().all(|x| x.is_finite()) {
            return Err(NumericalError(
                "the static equilibrium is not finite".into(),
            ));
        }
        Ok(Self {
            equilibrium,
            ramp_offset,
        })
    }
}

impl Discretization {
    /// The discretisation for `step`, checked against `invariants` of the same (A, B).
    pub fn new(
        a: &DMatrix<f64>,
        b: &DVector<f64>,
        step: f64,
        invariants: &Invariants,
    ) -> Result<Self, NumericalError> {
        let n = a.nrows();
        let mut augmented = DMatrix::zeros(n + 2, n + 2);
        augmented.view_mut((0, 0), (n, n)).copy_from(&(a * step));
        augmented.view_mut((0, n), (n, 1)).copy_from(&(b * step));
        augmented[(n, n + 1)] = 1.0;
        let e = expm_balanced(&augmented)?;
        let gamma_hold = e.view((0, n), (n, 1)).column(0).into_owned();
        let gamma_end = e.view((0, n + 1), (n, 1)).column(0).into_owned();
        let discretization = Self {
            step,
            phi: e.view((0, 0), (n, n)).into_owned(),
            gamma_start: gamma_hold - &gamma_end,
            gamma_end,
        };
        discretization.check(invariants)?;
        Ok(discretization)
    }

    /// The step size h this map advances by (s).
    pub fn step(&self) -> f64 {
        self.step
    }

    /// `next = Φ state + (Γ₁ − Γ₂) u_start + Γ₂ u_end`
    pub fn apply(&self, state: &DVector<f64>, u_start: f64, u_end: f64, next: &mut DVector<f64>) {
        next.gemv(1.0, &self.phi, state, 0.0);
        next.axpy(u_start, &self.gamma_start, 1.0);
        next.axpy(u_end, &self.gamma_end, 1.0);
    }

    fn check(&self, invariants: &Invariants) -> Result<(), NumericalError> {
        let h = self.step;
        let mut next = DVector::zeros(self.phi.nrows());
        // Held input u = 1 from the equilibrium: stays there.
        self.apply(&invariants.equilibrium, 1.0, 1.0, &mut next);
        let held = relative_miss(&next, &invariants.equilibrium);
        // Ramp u = t from its particular solution at t = 0: reaches it at t = h.
        self.apply(&invariants.ramp_offset, 0.0, h, &mut next);
        let target = &invariants.ramp_offset + &invariants.equilibrium * h;
        let ramp = relative_miss(&next, &target);
        let worst = held.max(ramp);
        if worst <= SELF_CHECK_TOLERANCE {
            Ok(())
        } else {
            Err(NumericalError(format!(
                "the exact discretisation of a {h:?} s step misses the static solution by a \
                 relative {worst:e}: the system is too ill-conditioned for this step"
            )))
        }
    }
}

/// max |got − expected| / max |expected| (absolute if expected is 0), NaN counted as a miss.
fn relative_miss(got: &DVector<f64>, expected: &DVector<f64>) -> f64 {
    let size = expected.amax();
    let miss = (got - expected).amax();
    if !miss.is_finite() {
        f64::INFINITY
    } else if size == 0.0 {
        miss
    } else {
        miss / size
    }
}

/// Which discretisation a step size `h` shares: `h` rounded to 40 significant bits (as bits),
/// equal for step sizes within 2⁻⁴¹ (4.5·10⁻¹³) of each other unless a rounding boundary lies
/// between them. An importer's t₁ − t₀ carries the rounding of t (an ulp of 0.5 s is 10⁻¹³ of
/// a 1 ms step), so step sizes that differ by rounding share one discretisation, and which one
/// depends on `h` alone, never on the steps taken before: a run gives the same bits whatever
/// ran before it on the same simulation.
pub fn step_key(h: f64) -> u64 {
    const DROPPED_BITS: u32 = 52 - 40;
    let half = 1u64 << (DROPPED_BITS - 1);
    (h.to_bits() + half) & !((1u64 << DROPPED_BITS) - 1)
}

/// The step size the discretisation of `h`'s [`step_key`] is computed for: of the step sizes
/// sharing it, the one with the fewest significant decimal digits. So a nominal step such as
/// 1e-3 is taken exactly, and the rounded variants of it share its discretisation (a shared
/// step moves the state by 10⁻¹² of one step's change at most, far below the solver's own
/// accuracy). Costs a few microseconds: for a discretisation that is about to be computed.
pub fn shared_step(h: f64) -> f64 {
    let key = step_key(h);
    (1..17)
        .filter_map(|digits| format!("{h:.*e}", digits - 1).parse::<f64>().ok())
        .find(|&short| step_key(short) == key)
        .unwrap_or(h)
}

/// Whether two step sizes share one discretisation ([`step_key`]).
pub fn same_step(a: f64, b: f64) -> bool {
    step_key(a) == step_key(b)
}

/// Relative difference below which two step sizes share one discretisation.
pub const STEP_SHARING_TOLERANCE: f64 = 1e-12;

/// How many step sizes a cache remembers: a fixed-step run uses one, an importer ending on a
/// short step two, variable-step importers a handful.
pub const CACHED_STEP_SIZES: usize = 16;

/// Discretisations per step size, shared between clones of a simulation (they are immutable).
/// When full, the least used entry is replaced (the newest among equals), so that cycling
/// through more sizes than it holds keeps all but one slot warm instead of evicting every entry
/// in turn.
#[derive(Debug, Clone)]
pub struct StepCache<T> {
    entries: Vec<CacheEntry<T>>,
    insertions: u64,
}

#[derive(Debug, Clone)]
struct CacheEntry<T> {
    key: u64,
    uses: u64,
    inserted: u64,
    value: Arc<T>,
}

impl<T> Default for StepCache<T> {
    fn default() -> Self {
        Self {
            entries: Vec::with_capacity(CACHED_STEP_SIZES),
            insertions: 0,
        }
    }
}

impl<T> StepCache<T> {
    /// The entry for `step` (within rounding), made by `make` on a miss for the step size
    /// [`shared_step`] gives.
    pub fn get_or_try_insert<E>(
        &mut self,
        step: f64,
        make: impl FnOnce(f64) -> Result<T, E>,
    ) -> Result<&Arc<T>, E> {
        let key = step_key(step);
        if let Some(i) = self.entries.iter().position(|e| e.key == key) {
            self.entries[i].uses += 1;
            return Ok(&self.entries[i].value);
        }
        let value = Arc::new(make(shared_step(step))?);
        if self.entries.len() == CACHED_STEP_SIZES {
            let least = (0..self.entries.len())
                .min_by_key(|&i| {
                    let e = &self.entries[i];
                    (e.uses, std::cmp::Reverse(e.inserted))
                })
                .unwrap_or(0);
            self.entries.swap_remove(least);
        }
        self.insertions += 1;
        self.entries.push(CacheEntry {
            key,
            uses: 1,
            inserted: self.insertions,
            value,
        });
        Ok(&self.entries[self.entries.len() - 1].value)
    }

    /// Number of step sizes held.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether no step size is held yet.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

/// Exact integrator of a dense system with its discretisations cached per step size.
#[derive(Debug, Clone)]
pub struct ExactIntegrator {
    a: DMatrix<f64>,
    b: DVector<f64>,
    invariants: Invariants,
    cache: StepCache<Discretization>,
    scratch: DVector<f64>,
}

impl ExactIntegrator {
    /// The integrator of ṡ = A s + B u; an error if A is singular or the system's equilibrium is
    /// not finite. Discretisations are made on first use of each step size.
    pub fn new(a: DMatrix<f64>, b: DVector<f64>) -> Result<Self, NumericalError> {
        let n = a.nrows();
        let invariants = Invariants::new(&a, &b)?;
        Ok(Self {
            a,
            b,
            invariants,
            cache: StepCache::default(),
            scratch: DVector::zeros(n),
        })
    }

    /// Advances `state` by `step` with the input going linearly from `u_start` to `u_end`. On an
    /// error (the discretisation failed its check, or the result is not finite) `state` is
    /// unchanged.
    pub fn advance(
        &mut self,
        state: &mut DVector<f64>,
        step: f64,
        u_start: f64,
        u_end: f64,
    ) -> Result<(), NumericalError> {
        let (a, b, invariants) = (&self.a, &self.b, &self.invariants);
        let d = self
            .cache
            .get_or_try_insert(step, |h| Discretization::new(a, b, h, invariants))?;
        d.apply(state, u_start, u_end, &mut self.scratch);
        if !self.scratch.iter().all(|x| x.is_finite()) {
            return Err(NumericalError(
                "the step would give a non-finite state".into(),
            ));
        }
        std::mem::swap(state, &mut self.scratch);
        Ok(())
    }

    /// Number of discretisations computed and kept (for tests of the cache).
    pub fn cached_step_sizes(&self) -> usize {
        self.cache.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_sizes_equal_within_rounding_are_the_same() {
        let h = 1e-3;
        assert!(same_step(h, 0.251 - 0.250));
        assert!(same_step(h, h * (1.0 + 2.0 * f64::EPSILON)));
        assert!(!same_step(h, h * (1.0 + 1e-12)));
    }

    #[test]
    fn cycling_through_more_sizes_than_the_cache_keeps_it_warm() {
        let mut cache = StepCache::default();
        let mut made = 0;
        for round in 0..10 {
            for k in 0..CACHED_STEP_SIZES + 1 {
                cache
                    .get_or_try_insert(1e-3 * (1.0 + k as f64), |_| {
                        made += 1;
                        Ok::<_, NumericalError>(k)
                    })
                    .unwrap();
            }
            assert!(made <= CACHED_STEP_SIZES + 1 + 2 * round, "{made}");
        }
        assert_eq!(cache.len(), CACHED_STEP_SIZES);
    }
}
