//! The exact step in modal coordinates.
//!
//! The mass-normalised undamped modes (K φ = ω² M φ, φᵀMφ = 1) turn the chain into
//! q̈ + ΦᵀCΦ q̇ + Ω² q = −(ΦᵀM1) u with x = Φ q. On the rigid seat the damping is Rayleigh,
//! C = αM + βK, so ΦᵀCΦ = diag(α + βω²) and the modes uncouple: a step is 25 independent 2×2
//! updates plus x = Φq, v = Φq̇, instead of a dense 50×50 product. With a cushion ΦᵀCΦ is not
//! diagonal and the step is one dense exponential, but in the energy coordinates (Ωq, q̇), where
//! the system matrix is a rotation plus a symmetric dissipation: its exponential is contractive
//! and well conditioned even for the stiffest, most damped subjects, where the exponential in
//! physical coordinates loses accuracy.
//!
//! Every exact discretisation here is the augmented exponential of
//! [`crate::lti::Discretization`] (bounded time, self-checked), computed in those balanced
//! coordinates; this treats the under-, critically and over-damped cases alike with no case
//! split. The uncoupled modes compute it on fixed-size 4×4 arrays, which makes a new subject's
//! set-up cheap.
//!
//! Newmark-β on the rigid seat runs here too: the scheme is linear and the modal transformation
//! is constant, so Newmark on the chain is Newmark on each uncoupled mode, and a communication
//! step of any number of Newmark sub-steps is one 2×2 map per mode like the exact step, built
//! once per step size by running the recurrence on its unit columns.
//!
//! The products with Φ and ΦᵀM run on padded fixed-size columns through a kernel chosen at run
//! time for the CPU (AVX-512 or AVX2 with fused multiply-adds, else a portable one), so one
//! binary is fast everywhere.

use std::sync::Arc;

use macro_rules_attribute::apply;
use multiversion::target::target_cfg_f;
use nalgebra::{DMatrix, DVector, SymmetricEigen};

use crate::Error;
use crate::lanes::{LANES, Lanes, Real, each_index};
use crate::levels::BODY_COUNT;
use crate::lti::{Discretization, Invariants, SELF_CHECK_TOLERANCE, StepCache};
use crate::model::SpineModel;
use crate::newmark::{Constants, NewmarkParameters, substep_count};
use crate::pulse::Piece;

/// Rows of a mode-shape column as stored for the products: the 25 or 26 bodies padded with
/// zeros to a fixed length (a multiple of 4), so that the loops have a constant trip count and
/// vectorise; the padded rows of every product are 0.
const PADDED: usize = 28;

/// A vector of the padded layout.
type Padded = [f64; PADDED];

// The padded layout holds every body, the pelvis included.
const _: () = assert!(PADDED >= BODY_COUNT);

/// Rows per pass of the portable product: 4 rows of x and of v keep their sums in SSE2's
/// registers.
const PORTABLE_ROWS: usize = 4;

/// Which implementation of the products runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Products {
    /// The fastest this CPU runs (AVX-512, AVX2 + FMA, or the portable one), detected once.
    Dispatched,
    /// Plain multiplies and adds, no fused multiply-add: the reference the others are tested
    /// against.
    Portable,
}

/// x = A q and v = A q̇ over rows `first..first + ROWS` of the columns of A, in one pass over
/// the columns with the sums in registers; `FUSED` rounds each multiply-add once. For one run
/// (`T = f64`) or several side by side ([`Lanes`]). Returns whether those rows are finite,
/// tested on the sums still in registers (loads of what was just stored, in other widths than
/// it was stored with, would wait for the stores).
#[inline(always)]
fn accumulate<T: Real, const ROWS: usize, const FUSED: bool>(
    columns: &[Padded],
    q: &[T],
    qd: &[T],
    first: usize,
    x: &mut [T; PADDED],
    v: &mut [T; PADDED],
) -> bool {
    let zero = T::splat(0.0);
    let (mut xs, mut vs) = ([zero; ROWS], [zero; ROWS]);
    for ((column, &qj), &vj) in columns.iter().zip(q).zip(qd) {
        let rows: &[f64; ROWS] = column[first..first + ROWS]
            .try_into()
            .expect("the block lies inside the padded column");
        for r in 0..ROWS {
            if FUSED {
                xs[r] = qj.mul_add_scalar(rows[r], xs[r]);
                vs[r] = vj.mul_add_scalar(rows[r], vs[r]);
            } else {
                xs[r] = xs[r] + qj * rows[r];
                vs[r] = vs[r] + vj * rows[r];
            }
        }
    }
    x[first..first + ROWS].copy_from_slice(&xs);
    v[first..first + ROWS].copy_from_slice(&vs);
    T::all_finite(&xs) & T::all_finite(&vs)
}

/// x = A q and v = A q̇, portable: blocks of rows, plain arithmetic.
fn combine_portable(
    columns: &[Padded],
    q: &[f64],
    qd: &[f64],
    x: &mut Padded,
    v: &mut Padded,
) -> bool {
    let mut finite = true;
    for first in (0..PADDED).step_by(PORTABLE_ROWS) {
        finite &= accumulate::<f64, PORTABLE_ROWS, false>(columns, q, qd, first, x, v);
    }
    finite
}

/// x = A q and v = A q̇ on the best kernel of this CPU: with AVX2 or AVX-512 all 28 rows of
/// both sums stay in registers (14 ymm or 8 zmm) while the columns stream once.
#[apply(crate::lanes::fused_targets!)]
fn combine_dispatched(
    columns: &[Padded],
    q: &[f64],
    qd: &[f64],
    x: &mut Padded,
    v: &mut Padded,
) -> bool {
    if target_cfg_f!(target_feature = "fma") {
        accumulate::<f64, PADDED, true>(columns, q, qd, 0, x, v)
    } else {
        combine_portable(columns, q, qd, x, v)
    }
}

/// x = A q and v = A q̇ over the first `q.len()` columns of A, and whether every x and v is
/// finite.
fn combine(
    products: Products,
    columns: &[Padded],
    q: &[f64],
    qd: &[f64],
    x: &mut Padded,
    v: &mut Padded,
) -> bool {
    match products {
        Products::Dispatched => combine_dispatched(columns, q, qd, x, v),
        Products::Portable => combine_portable(columns, q, qd, x, v),
    }
}

/// A padded vector of [`LANES`] runs side by side.
type PaddedLanes = [Lanes; PADDED];

/// [`combine`] for runs side by side, in the same operations per lane: blocks of rows whose
/// sums fit the registers (5 rows of x and of v in 10 zmm, the 25 bodies of the rigid seat in
/// five blocks; or 2 rows in 8 ymm) while the columns stream once per block.
fn combine_lanes(
    products: Products,
    columns: &[Padded],
    q: &[Lanes],
    qd: &[Lanes],
    x: &mut PaddedLanes,
    v: &mut PaddedLanes,
) {
    match products {
        Products::Dispatched => combine_lanes_dispatched(columns, q, qd, x, v),
        Products::Portable => combine_lanes_blocks::<2, false>(columns, q, qd, x, v),
    }
}

#[apply(crate::lanes::fused_targets!)]
fn combine_lanes_dispatched(
    columns: &[Padded],
    q: &[Lanes],
    qd: &[Lanes],
    x: &mut PaddedLanes,
    v: &mut PaddedLanes,
) {
    match (
        target_cfg_f!(target_feature = "avx512f"),
        target_cfg_f!(target_feature = "fma"),
    ) {
        (true, _) => combine_lanes_blocks::<5, true>(columns, q, qd, x, v),
        (false, true) => combine_lanes_blocks::<2, true>(columns, q, qd, x, v),
        (false, false) => combine_lanes_blocks::<2, false>(columns, q, qd, x, v),
    }
}

/// The blocks of `ROWS` rows that hold the modes' bodies (the rows after them stay 0; a last
/// block that would pass the padding ends on it instead, recomputing a few rows).
#[inline(always)]
fn combine_lanes_blocks<const ROWS: usize, const FUSED: bool>(
    columns: &[Padded],
    q: &[Lanes],
    qd: &[Lanes],
    x: &mut PaddedLanes,
    v: &mut PaddedLanes,
) {
    for first in (0..q.len()).step_by(ROWS) {
        let first = first.min(PADDED - ROWS);
        accumulate::<Lanes, ROWS, FUSED>(columns, q, qd, first, x, v);
    }
}

/// [`step_modes`] for runs side by side.
#[apply(crate::lanes::unfused_targets!)]
fn step_mode_lanes(
    step: &ModalStep,
    q: &PaddedLanes,
    qd: &PaddedLanes,
    u_start: Lanes,
    u_end: Lanes,
    next_q: &mut PaddedLanes,
    next_qd: &mut PaddedLanes,
) {
    update_modes(step, q, qd, u_start, u_end, next_q, next_qd);
}

/// The 2×2 step of every mode for one step size, as separate padded arrays so the update
/// vectorises: q' = p_qq q + p_qv q̇ + s_q u₀ + e_q u₁, q̇' = p_vq q + p_vv q̇ + s_v u₀ + e_v u₁.
#[derive(Debug, Clone)]
pub struct ModalStep {
    p_qq: Padded,
    p_qv: Padded,
    p_vq: Padded,
    p_vv: Padded,
    s_q: Padded,
    s_v: Padded,
    e_q: Padded,
    e_v: Padded,
}

/// The uncoupled update of every mode. No fused multiply-add, so every kernel gives the same
/// bits; the wider vectors still pay.
#[apply(crate::lanes::unfused_targets!)]
fn step_modes(
    step: &ModalStep,
    q: &Padded,
    qd: &Padded,
    u_start: f64,
    u_end: f64,
    next_q: &mut Padded,
    next_qd: &mut Padded,
) {
    update_modes(step, q, qd, u_start, u_end, next_q, next_qd);
}

/// [`step_modes`] of one run or of several side by side.
#[inline(always)]
fn update_modes<T: Real>(
    step: &ModalStep,
    q: &[T; PADDED],
    qd: &[T; PADDED],
    u_start: T,
    u_end: T,
    next_q: &mut [T; PADDED],
    next_qd: &mut [T; PADDED],
) {
    each_index!(T, PADDED, |i| {
        let (qi, vi) = (q[i], qd[i]);
        next_q[i] =
            qi * step.p_qq[i] + vi * step.p_qv[i] + u_start * step.s_q[i] + u_end * step.e_q[i];
        next_qd[i] =
            qi * step.p_vq[i] + vi * step.p_vv[i] + u_start * step.s_v[i] + u_end * step.e_v[i];
    });
}

/// A 4×4 matrix, row-major, for the augmented exponential of one mode.
type Matrix4 = [[f64; 4]; 4];

fn multiply(a: &Matrix4, b: &Matrix4) -> Matrix4 {
    let mut product = [[0.0; 4]; 4];
    for (row, a_row) in product.iter_mut().zip(a) {
        for (k, &a_rk) in a_row.iter().enumerate() {
            for (entry, &b_kc) in row.iter_mut().zip(&b[k]) {
                *entry += a_rk * b_kc;
            }
        }
    }
    product
}

/// ‖X‖∞ up to which the fixed-size exponential of a mode is used (at most 10 squarings): there it
/// equals the general [`Discretization`] to 10⁻¹³; beyond it, through a thousand radians and
/// more, the rounding of the squarings grows and the general one is used.
const FIXED_SIZE_MAX_NORM: f64 = 512.0;

/// Terms of the Taylor series of e^X − I at ‖X‖∞ ≤ ½: the next one is below 2⁻¹⁹/19! ≈ 10⁻²³.
const TAYLOR_TERMS: i32 = 18;

/// The exact first-order-hold step of one mode in the balanced coordinates y = (ωq, q̇),
/// ẏ = [[0, ω], [−ω, −c]] y + (0, −p) u: the same augmented exponential as
/// [`Discretization`] (exp of [[Ah, bh, 0], [0, 0, 1], [0, 0, 0]]), on fixed-size arrays with
/// no allocation, by e^X − I from a Taylor series on X scaled to ‖X‖∞ ≤ ½ and squared back as
/// e^{2X} − I = 2(e^X − I) + (e^X − I)², which keeps the small entries of short steps exact and
/// needs no case split between under-, critically and over-damped modes; for ‖X‖∞ above
/// [`FIXED_SIZE_MAX_NORM`] the general [`Discretization`] itself. Checked like a
/// [`Discretization`]: a held input stays at its equilibrium and a ramp follows its particular
/// solution, to [`SELF_CHECK_TOLERANCE`].
struct ModeStep {
    phi: [[f64; 2]; 2],
    gamma_start: [f64; 2],
    gamma_end: [f64; 2],
}

impl ModeStep {
    /// The step on fixed-size arrays, `None` when ‖X‖∞ is above [`FIXED_SIZE_MAX_NORM`].
    fn fixed_size(w: f64, c: f64, p: f64, h: f64) -> Result<Option<Self>, Error> {
        let mut x: Matrix4 = [
            [0.0, w * h, 0.0, 0.0],
            [-w * h, -c * h, -p * h, 0.0],
            [0.0, 0.0, 0.0, 1.0],
            [0.0; 4],
        ];
        let norm = x
            .iter()
            .map(|row| row.iter().map(|v| v.abs()).sum::<f64>())
            .fold(0.0, f64::max);
        if !norm.is_finite() {
            return Err(Error::Numerical(
                format!("the modal step of {h:?} s is not finite").into(),
            ));
        }
        if norm > FIXED_SIZE_MAX_NORM {
            return Ok(None);
        }
        let squarings = if norm > 0.5 {
            (norm / 0.5).log2().ceil() as i32
        } else {
            0
        };
        let scale = 0.5_f64.powi(squarings);
        for v in x.iter_mut().flatten() {
            *v *= scale;
        }
        let identity: Matrix4 =
            std::array::from_fn(|r| std::array::from_fn(|col| f64::from(r == col)));
        // Horner: e^X − I = X (I + X/2 (I + X/3 (…))).
        let mut series = identity;
        for k in (2..=TAYLOR_TERMS).rev() {
            let term = multiply(&x, &series);
            for (r, row) in series.iter_mut().enumerate() {
                for (col, entry) in row.iter_mut().enumerate() {
                    *entry = identity[r][col] + term[r][col] / f64::from(k);
                }
            }
        }
        let mut expm1 = multiply(&x, &series);
        for _ in 0..squarings {
            let square = multiply(&expm1, &expm1);
            for (row, square_row) in expm1.iter_mut().zip(&square) {
                for (entry, &s) in row.iter_mut().zip(square_row) {
                    *entry = 2.0 * *entry + s;
                }
            }
        }
        let e = |r: usize, col: usize| expm1[r][col] + identity[r][col];
        let gamma_end = [e(0, 3), e(1, 3)];
        let mode = Self {
            phi: [[e(0, 0), e(0, 1)], [e(1, 0), e(1, 1)]],
            gamma_start: [e(0, 2) - gamma_end[0], e(1, 2) - gamma_end[1]],
            gamma_end,
        };
        mode.check(w, c, p, h)?;
        Ok(Some(mode))
    }

    /// The step from the general [`Discretization`], its columns read off by applying it.
    fn general(w: f64, c: f64, p: f64, h: f64) -> Result<Self, Error> {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, w, -w, -c]);
        let b = DVector::from_column_slice(&[0.0, -p]);
        let d = Discretization::new(&a, &b, h, &Invariants::new(&a, &b)?)?;
        let mut next = DVector::zeros(2);
        let mut column = |y0: f64, y1: f64, u0: f64, u1: f64| {
            d.apply(&DVector::from_column_slice(&[y0, y1]), u0, u1, &mut next);
            [next[0], next[1]]
        };
        let [qq, vq] = column(1.0, 0.0, 0.0, 0.0);
        let [qv, vv] = column(0.0, 1.0, 0.0, 0.0);
        Ok(Self {
            phi: [[qq, qv], [vq, vv]],
            gamma_start: column(0.0, 0.0, 1.0, 0.0),
            gamma_end: column(0.0, 0.0, 0.0, 1.0),
        })
    }

    /// Newmark-β over `substeps` equal steps of h/substeps, the input linear from u₀ to u₁ and
    /// the acceleration from the equation of motion at the start: the recurrence of
    /// [`crate::newmark::NewmarkIntegrator`] on the mode's q̈ + c q̇ + ω² q = −p u, run on the
    /// unit columns (q₀, q̇₀, u₀, u₁) of the map it is linear in. Checked like the exact step:
    /// Newmark keeps a held input's equilibrium and follows a ramp's particular solution (its
    /// acceleration is 0) exactly too.
    fn newmark(
        w: f64,
        c: f64,
        p: f64,
        h: f64,
        parameters: NewmarkParameters,
        substeps: usize,
    ) -> Result<Self, Error> {
        let k = Constants::new(parameters, h / substeps as f64);
        let stiffness = w * w + k.a1 * c + k.a0;
        if !(stiffness.is_finite() && stiffness > 0.0) {
            return Err(Error::Numerical(
                format!(
                    "the Newmark effective stiffness for a {h:?} s step is not positive definite"
                )
                .into(),
            ));
        }
        let mut q = [1.0, 0.0, 0.0, 0.0];
        let mut v = [0.0, 1.0, 0.0, 0.0];
        let mut a = [-w * w, -c, -p, 0.0];
        for step in 1..=substeps {
            let fraction = step as f64 / substeps as f64;
            let u = [0.0, 0.0, 1.0 - fraction, fraction];
            for j in 0..4 {
                // The increment of q, solved for directly: the a₀q terms of the load and of the
                // effective stiffness cancel exactly instead of in rounding, which the
                // acceleration a₀(q' − q) would amplify by a₀ on short steps.
                let increment = (c * (k.a4 * v[j] + k.a5 * a[j]) + (k.a2 * v[j] + k.a3 * a[j])
                    - (w * w * q[j] + p * u[j]))
                    / stiffness;
                let a_new = k.a0 * increment - k.a2 * v[j] - k.a3 * a[j];
                v[j] += k.a6 * a[j] + k.a7 * a_new;
                a[j] = a_new;
                q[j] += increment;
            }
        }
        // In the balanced coordinates (ωq, q̇) of the other steps.
        let mode = Self {
            phi: [[q[0], w * q[1]], [v[0] / w, v[1]]],
            gamma_start: [w * q[2], v[2]],
            gamma_end: [w * q[3], v[3]],
        };
        mode.check(w, c, p, h)?;
        Ok(mode)
    }

    fn apply(&self, y: [f64; 2], u_start: f64, u_end: f64) -> [f64; 2] {
        std::array::from_fn(|r| {
            self.phi[r][0] * y[0]
                + self.phi[r][1] * y[1]
                + self.gamma_start[r] * u_start
                + self.gamma_end[r] * u_end
        })
    }

    /// The held input u = 1 from its equilibrium y = (−p/ω, 0) stays there; the ramp u = t from
    /// its particular solution y = (cp/ω³, −p/ω²) reaches it plus h times the equilibrium.
    fn check(&self, w: f64, c: f64, p: f64, h: f64) -> Result<(), Error> {
        let equilibrium = [-p / w, 0.0];
        let ramp_offset = [c * p / (w * w * w), -p / (w * w)];
        let ramp_target = [ramp_offset[0] + h * equilibrium[0], ramp_offset[1]];
        let miss = |got: [f64; 2], expected: [f64; 2]| {
            let size = expected[0].abs().max(expected[1].abs());
            let miss = (got[0] - expected[0])
                .abs()
                .max((got[1] - expected[1]).abs());
            if !miss.is_finite() {
                f64::INFINITY
            } else if size == 0.0 {
                miss
            } else {
                miss / size
            }
        };
        let held = miss(self.apply(equilibrium, 1.0, 1.0), equilibrium);
        let ramp = miss(self.apply(ramp_offset, 0.0, h), ramp_target);
        let worst = held.max(ramp);
        let all_finite = self
            .phi
            .iter()
            .flatten()
            .chain(&self.gamma_start)
            .chain(&self.gamma_end)
            .all(|v| v.is_finite());
        if all_finite && worst <= SELF_CHECK_TOLERANCE {
            Ok(())
        } else {
            Err(Error::Numerical(
                format!(
                    "the exact modal step of {h:?} s misses the static solution by a relative \
                 {worst:e}: the mode is too ill-conditioned for this step"
                )
                .into(),
            ))
        }
    }
}

/// How the uncoupled modes are discretised over a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scheme {
    /// Exact for an input linear over the step.
    Exact,
    /// Newmark-β with the acceleration from the equation of motion at the start of each step,
    /// sub-stepped so that no internal step exceeds `max_step` (s).
    Newmark {
        /// Newmark's γ and β.
        parameters: NewmarkParameters,
        /// The longest internal step (s).
        max_step: f64,
    },
}

/// How the modes are stepped.
#[derive(Debug, Clone)]
enum Damping {
    /// Rayleigh damping: α + βω² per mode, one 2×2 step per mode.
    Uncoupled {
        damping: Vec<f64>,
        cache: StepCache<ModalStep>,
    },
    /// Non-proportional damping: the dense system in energy coordinates y = (Ωq, q̇).
    Coupled {
        a: DMatrix<f64>,
        b: DVector<f64>,
        invariants: Invariants,
        cache: StepCache<Discretization>,
        y: DVector<f64>,
        y_next: DVector<f64>,
    },
}

/// Modes of the chain and their cached steps.
#[derive(Debug, Clone)]
pub struct ModalIntegrator {
    omega: Vec<f64>,
    damping: Damping,
    scheme: Scheme,
    products: Products,
    /// φᵀM1: how strongly the seat drives each mode.
    participation: Vec<f64>,
    /// Φ, one mass-normalised shape per column.
    shapes: Arc<DMatrix<f64>>,
    /// The same columns, padded for the product x = Φ q.
    columns: Arc<Vec<Padded>>,
    /// The columns of ΦᵀM, padded for the projection q = ΦᵀM x.
    projection_columns: Arc<Vec<Padded>>,
    /// ΦᵀM, to project a physical state onto the modes.
    projection: Arc<DMatrix<f64>>,
}

/// A modal state and the physical state it stands for.
#[derive(Debug, Clone, Copy)]
struct Point {
    q: Padded,
    qd: Padded,
    x: Padded,
    v: Padded,
}

/// The modal state (q, q̇) and the physical (x, ẋ) it stands for, padded with zeros; a step
/// writes the other of two points and flips to it, so nothing is copied.
#[derive(Debug, Clone)]
pub struct ModalState {
    dof: usize,
    points: [Point; 2],
    current: usize,
}

impl ModalState {
    /// The state at rest (all modal and physical displacements and velocities 0) for a chain of
    /// `n` bodies.
    pub fn zeros(n: usize) -> Self {
        let z = [0.0; PADDED];
        let point = Point {
            q: z,
            qd: z,
            x: z,
            v: z,
        };
        Self {
            dof: n.min(PADDED),
            points: [point; 2],
            current: 0,
        }
    }

    /// Modal displacements and velocities of the present point.
    pub fn modes(&self) -> (&[f64], &[f64]) {
        let point = &self.points[self.current];
        (&point.q[..self.dof], &point.qd[..self.dof])
    }

    /// Displacements after the last step (or as projected).
    #[inline]
    pub fn x(&self) -> &[f64] {
        &self.points[self.current].x[..self.dof]
    }

    /// Velocities after the last step (or as projected).
    #[inline]
    pub fn v(&self) -> &[f64] {
        &self.points[self.current].v[..self.dof]
    }

    /// Displacements and velocities of every body, the pelvis included (0 when the model
    /// has no degree of freedom for it): the padded arrays, no copy.
    pub(crate) fn bodies(&self) -> (&[f64; BODY_COUNT], &[f64; BODY_COUNT]) {
        let point = &self.points[self.current];
        let (Some(x), Some(v)) = (point.x.first_chunk(), point.v.first_chunk()) else {
            unreachable!("the padded layout holds every body")
        };
        (x, v)
    }

    /// The current point and the one a step writes.
    fn now_and_next(&mut self) -> (&Point, &mut Point) {
        let [first, second] = &mut self.points;
        if self.current == 0 {
            (first, second)
        } else {
            (second, first)
        }
    }
}

/// The modal states of [`LANES`] runs of one model side by side, and the physical states they
/// stand for, padded with zeros like [`ModalState`]; a step writes the other point and flips.
#[derive(Debug, Clone)]
pub struct ModalLanes {
    points: [LanePoint; 2],
    current: usize,
}

#[derive(Debug, Clone, Copy)]
struct LanePoint {
    q: PaddedLanes,
    qd: PaddedLanes,
    x: PaddedLanes,
    v: PaddedLanes,
}

impl ModalLanes {
    /// Whether every lane's displacements and velocities are finite.
    pub fn all_finite(&self) -> bool {
        let point = &self.points[self.current];
        Lanes::all_finite(&point.x) & Lanes::all_finite(&point.v)
    }

    /// The modal coordinates (q, q̇) of the first `n` modes in lane `lane`.
    pub(crate) fn lane_modes(&self, lane: usize, n: usize) -> (Vec<f64>, Vec<f64>) {
        let point = &self.points[self.current];
        (
            point.q[..n].iter().map(|m| m.0[lane]).collect(),
            point.qd[..n].iter().map(|m| m.0[lane]).collect(),
        )
    }

    /// Displacements and velocities of every body in every lane, the pelvis included (0 on
    /// the rigid seat).
    pub(crate) fn bodies(&self) -> (&[Lanes; BODY_COUNT], &[Lanes; BODY_COUNT]) {
        let point = &self.points[self.current];
        let (Some(x), Some(v)) = (point.x.first_chunk(), point.v.first_chunk()) else {
            unreachable!("the padded layout holds every body")
        };
        (x, v)
    }

    /// [`Self::bodies`] as they were before the last step, which wrote the other point and
    /// flipped (meaningless before the first step).
    pub(crate) fn bodies_before(&self) -> (&[Lanes; BODY_COUNT], &[Lanes; BODY_COUNT]) {
        let point = &self.points[1 - self.current];
        let (Some(x), Some(v)) = (point.x.first_chunk(), point.v.first_chunk()) else {
            unreachable!("the padded layout holds every body")
        };
        (x, v)
    }
}

impl ModalIntegrator {
    /// The modes of `model`: uncoupled on the rigid seat, coupled by the cushion. The
    /// decomposition is checked: mass-orthonormal shapes and the static response to a held input
    /// equal to the chain's own, else an error.
    pub fn new(model: &SpineModel) -> Result<Self, Error> {
        let n = model.dof();
        let mass = model.masses();
        let inv_sqrt_m: Vec<f64> = mass.iter().map(|m| 1.0 / m.sqrt()).collect();
        let k = model.stiffness_matrix();
        let scaled = DMatrix::from_fn(n, n, |i, j| k[(i, j)] * inv_sqrt_m[i] * inv_sqrt_m[j]);
        let eigen = SymmetricEigen::try_new(scaled, f64::EPSILON, 10_000).ok_or_else(|| {
            Error::Numerical("the eigenproblem of the chain did not converge".into())
        })?;
        let shapes = DMatrix::from_fn(n, n, |r, c| eigen.eigenvectors[(r, c)] * inv_sqrt_m[r]);
        let omega_squared = &eigen.eigenvalues;
        if !omega_squared.iter().all(|w| w.is_finite() && *w > 0.0) {
            return Err(Error::Numerical(
                "the chain's stiffness has a non-positive mode".into(),
            ));
        }
        let omega: Vec<f64> = omega_squared.iter().map(|w| w.sqrt()).collect();
        let projection = DMatrix::from_fn(n, n, |i, j| shapes[(j, i)] * mass[j]);
        let participation: Vec<f64> = (0..n).map(|i| projection.row(i).sum()).collect();
        let damping = if model.options().cushion.is_none() {
            let subject = model.subject();
            Damping::Uncoupled {
                damping: omega
                    .iter()
                    .map(|w| subject.alpha + subject.beta * w * w)
                    .collect(),
                cache: StepCache::default(),
            }
        } else {
            let modal_damping = shapes.transpose() * model.damping_matrix() * &shapes;
            let mut a = DMatrix::zeros(2 * n, 2 * n);
            for i in 0..n {
                a[(i, n + i)] = omega[i];
                a[(n + i, i)] = -omega[i];
                for j in 0..n {
                    // Symmetrised: ΦᵀCΦ is symmetric but for rounding.
                    a[(n + i, n + j)] = -0.5 * (modal_damping[(i, j)] + modal_damping[(j, i)]);
                }
            }
            let mut b = DVector::zeros(2 * n);
            for i in 0..n {
                b[n + i] = -participation[i];
            }
            let invariants = Invariants::new(&a, &b)?;
            Damping::Coupled {
                a,
                b,
                invariants,
                cache: StepCache::default(),
                y: DVector::zeros(2 * n),
                y_next: DVector::zeros(2 * n),
            }
        };
        if n > PADDED {
            return Err(Error::Numerical(
                format!("{n} modes exceed the padded layout").into(),
            ));
        }
        let columns = (0..n)
            .map(|j| {
                let mut column: Padded = [0.0; PADDED];
                column[..n].copy_from_slice(shapes.column(j).as_slice());
                column
            })
            .collect();
        let projection_columns = (0..n)
            .map(|r| {
                let mut column: Padded = [0.0; PADDED];
                column[..n].copy_from_slice(projection.column(r).as_slice());
                column
            })
            .collect();
        let integrator = Self {
            columns: Arc::new(columns),
            projection_columns: Arc::new(projection_columns),
            omega,
            damping,
            scheme: Scheme::Exact,
            products: Products::Dispatched,
            participation,
            shapes: Arc::new(shapes),
            projection: Arc::new(projection),
        };
        integrator.check(model)?;
        Ok(integrator)
    }

    /// Newmark-β on the modes of `model`, which must have Rayleigh damping (the rigid seat):
    /// with the cushion's the modes couple and Newmark runs on the chain.
    pub fn newmark(
        model: &SpineModel,
        parameters: NewmarkParameters,
        max_step: f64,
    ) -> Result<Self, Error> {
        parameters.validate()?;
        if !(max_step.is_finite() && max_step > 0.0) {
            return Err(Error::InvalidParameter(format!(
                "the Newmark step must be finite and positive, got {max_step:?}"
            )));
        }
        let mut integrator = Self::new(model)?;
        if !matches!(integrator.damping, Damping::Uncoupled { .. }) {
            return Err(Error::InvalidParameter(
                "Newmark in modal coordinates needs uncoupled modes (no cushion)".into(),
            ));
        }
        integrator.scheme = Scheme::Newmark {
            parameters,
            max_step,
        };
        Ok(integrator)
    }

    /// How the modes are discretised: exactly, or by Newmark.
    pub fn scheme(&self) -> Scheme {
        self.scheme
    }

    /// ΦᵀMΦ = I and Φ q_static = the chain's static displacement under u = 1.
    fn check(&self, model: &SpineModel) -> Result<(), Error> {
        let n = self.omega.len();
        let orthonormality = (&*self.projection * &*self.shapes - DMatrix::identity(n, n)).amax();
        let q_static = DVector::from_fn(n, |i, _| {
            -self.participation[i] / (self.omega[i] * self.omega[i])
        });
        let x_modal = &*self.shapes * q_static;
        let x_chain = DVector::from_vec(model.static_displacement(1.0));
        let static_miss = (x_modal - &x_chain).amax() / x_chain.amax();
        if orthonormality <= SELF_CHECK_TOLERANCE && static_miss <= SELF_CHECK_TOLERANCE {
            Ok(())
        } else {
            Err(Error::Numerical(
                format!(
                    "the modal decomposition is inaccurate (orthonormality {orthonormality:e}, \
                 static response {static_miss:e})"
                )
                .into(),
            ))
        }
    }

    /// Number of degrees of freedom (bodies), which is also the number of modes.
    pub fn dof(&self) -> usize {
        self.omega.len()
    }

    /// Undamped circular frequencies (rad/s), ascending.
    pub fn omega(&self) -> &[f64] {
        &self.omega
    }

    /// The same integrator on the given products (the portable ones are the reference the
    /// dispatched ones are tested against).
    pub fn with_products(mut self, products: Products) -> Self {
        self.products = products;
        self
    }

    /// Sets the modal state from physical displacements and velocities.
    pub fn project(&self, x: &[f64], v: &[f64], state: &mut ModalState) {
        let n = self.dof();
        let point = &mut state.points[state.current];
        point.x[..n].copy_from_slice(x);
        point.v[..n].copy_from_slice(v);
        // A non-finite result shows in the check of the next step.
        combine(
            self.products,
            &self.projection_columns,
            &point.x[..n],
            &point.v[..n],
            &mut point.q,
            &mut point.qd,
        );
    }

    /// Sets the modal state to `q`, `q̇` (saved from [`ModalState::modes`]), and its physical
    /// coordinates to what they combine to.
    pub fn restore(&self, q: &[f64], qd: &[f64], state: &mut ModalState) {
        let n = self.dof();
        let point = &mut state.points[state.current];
        point.q[..n].copy_from_slice(q);
        point.qd[..n].copy_from_slice(qd);
        let Point { q, qd, x, v } = point;
        // A non-finite result shows in the check of the next step, and of the outputs.
        combine(self.products, &self.columns, &q[..n], &qd[..n], x, v);
    }

    fn make_step(
        omega: &[f64],
        damping: &[f64],
        participation: &[f64],
        scheme: Scheme,
        h: f64,
    ) -> Result<ModalStep, Error> {
        let newmark = match scheme {
            Scheme::Exact => None,
            Scheme::Newmark {
                parameters,
                max_step,
            } => Some((parameters, substep_count(h, max_step)?)),
        };
        let z = [0.0; PADDED];
        let mut step = ModalStep {
            p_qq: z,
            p_qv: z,
            p_vq: z,
            p_vv: z,
            s_q: z,
            s_v: z,
            e_q: z,
            e_v: z,
        };
        for (i, ((&w, &c), &p)) in omega.iter().zip(damping).zip(participation).enumerate() {
            let mode = match newmark {
                Some((parameters, substeps)) => {
                    ModeStep::newmark(w, c, p, h, parameters, substeps)?
                }
                None => match ModeStep::fixed_size(w, c, p, h)? {
                    Some(mode) => mode,
                    None => ModeStep::general(w, c, p, h)?,
                },
            };
            step.p_qq[i] = mode.phi[0][0];
            step.p_qv[i] = mode.phi[0][1] / w;
            step.p_vq[i] = mode.phi[1][0] * w;
            step.p_vv[i] = mode.phi[1][1];
            step.s_q[i] = mode.gamma_start[0] / w;
            step.s_v[i] = mode.gamma_start[1];
            step.e_q[i] = mode.gamma_end[0] / w;
            step.e_v[i] = mode.gamma_end[1];
        }
        Ok(step)
    }

    /// Advances by `h` with the input linear from `u_start` to `u_end`; on an error (a failed
    /// discretisation or a non-finite result) `state` is unchanged.
    pub fn advance(
        &mut self,
        state: &mut ModalState,
        h: f64,
        u_start: f64,
        u_end: f64,
    ) -> Result<(), Error> {
        let n = self.omega.len();
        let (now, next) = state.now_and_next();
        let (omega, participation, scheme) = (&self.omega, &self.participation, self.scheme);
        match &mut self.damping {
            Damping::Uncoupled { damping, cache } => {
                let step = cache.get_or_try_insert(h, |h| {
                    Self::make_step(omega, damping, participation, scheme, h)
                })?;
                step_modes(
                    step,
                    &now.q,
                    &now.qd,
                    u_start,
                    u_end,
                    &mut next.q,
                    &mut next.qd,
                );
            }
            Damping::Coupled {
                a,
                b,
                invariants,
                cache,
                y,
                y_next,
            } => {
                let (a, b, invariants) = (&*a, &*b, &*invariants);
                let d = cache.get_or_try_insert(h, |h| Discretization::new(a, b, h, invariants))?;
                for i in 0..n {
                    y[i] = omega[i] * now.q[i];
                    y[n + i] = now.qd[i];
                }
                d.apply(y, u_start, u_end, y_next);
                for i in 0..n {
                    next.q[i] = y_next[i] / omega[i];
                    next.qd[i] = y_next[n + i];
                }
            }
        }
        let Point { q, qd, x, v } = next;
        // x and ẋ suffice: every row of each (the padded ones too) sums a product with every
        // mode, so a non-finite q or q̇ reaches all of them (∞·0 is NaN).
        if !combine(self.products, &self.columns, &q[..n], &qd[..n], x, v) {
            return Err(Error::Numerical(
                "the step would give a non-finite state".into(),
            ));
        }
        state.current = 1 - state.current;
        Ok(())
    }

    /// Every lane in the physical state (x, ẋ), its modes projected as [`Self::project`]
    /// projects them; `None` when the modes couple (the cushion), which runs side by side do
    /// not support.
    pub fn lanes_at(&self, x: &[f64], v: &[f64]) -> Option<Box<ModalLanes>> {
        if !matches!(self.damping, Damping::Uncoupled { .. }) {
            return None;
        }
        let mut one = ModalState::zeros(self.dof());
        self.project(x, v, &mut one);
        let point = &one.points[one.current];
        let splat = |p: &Padded| p.map(Lanes::splat);
        let lane_point = LanePoint {
            q: splat(&point.q),
            qd: splat(&point.qd),
            x: splat(&point.x),
            v: splat(&point.v),
        };
        Some(Box::new(ModalLanes {
            points: [lane_point; 2],
            current: 0,
        }))
    }

    /// Advances every lane by `h` with its input linear from `u_start` to `u_end`, but the
    /// lanes whose `pieces` are not empty: each of those through its pieces (which sum to `h`;
    /// inputs with the gravity offset, like `u_start`), as [`Self::advance`] would one after
    /// another. Then x and ẋ of every lane. On an error
    /// (a failed discretisation, coupled modes) `state` is unchanged. Finiteness is left to
    /// [`ModalLanes::all_finite`]: a non-finite value stays non-finite through every later step,
    /// so a run checks once, at its end.
    pub fn advance_lanes(
        &mut self,
        state: &mut ModalLanes,
        h: f64,
        u_start: Lanes,
        u_end: Lanes,
        pieces: &[Vec<Piece>; LANES],
    ) -> Result<(), Error> {
        let n = self.omega.len();
        let (omega, participation, scheme) = (&self.omega, &self.participation, self.scheme);
        let Damping::Uncoupled { damping, cache } = &mut self.damping else {
            return Err(Error::InvalidParameter(
                "runs side by side need uncoupled modes (no cushion)".into(),
            ));
        };
        let mut make = |h: f64| {
            cache
                .get_or_try_insert(h, |h| {
                    Self::make_step(omega, damping, participation, scheme, h)
                })
                .cloned()
        };
        let [first, second] = &mut state.points;
        let (now, next) = if state.current == 0 {
            (&*first, second)
        } else {
            (&*second, first)
        };
        let step = make(h)?;
        step_mode_lanes(
            &step,
            &now.q,
            &now.qd,
            u_start,
            u_end,
            &mut next.q,
            &mut next.qd,
        );
        for (lane, pieces) in pieces.iter().enumerate().filter(|(_, p)| !p.is_empty()) {
            let mut q: Padded = now.q.map(|m| m.0[lane]);
            let mut qd: Padded = now.qd.map(|m| m.0[lane]);
            let (mut next_q, mut next_qd) = ([0.0; PADDED], [0.0; PADDED]);
            for piece in pieces {
                let step = make(piece.h)?;
                step_modes(
                    &step,
                    &q,
                    &qd,
                    piece.start,
                    piece.end,
                    &mut next_q,
                    &mut next_qd,
                );
                (q, qd) = (next_q, next_qd);
            }
            for i in 0..PADDED {
                next.q[i].0[lane] = q[i];
                next.qd[i].0[lane] = qd[i];
            }
        }
        let LanePoint { q, qd, x, v } = next;
        combine_lanes(self.products, &self.columns, &q[..n], &qd[..n], x, v);
        state.current = 1 - state.current;
        Ok(())
    }

    /// Number of step sizes whose modal steps are kept.
    pub fn cached_step_sizes(&self) -> usize {
        match &self.damping {
            Damping::Uncoupled { cache, .. } => cache.len(),
            Damping::Coupled { cache, .. } => cache.len(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fixed-size step of one mode equals the general [`Discretization`] of the same 2×2
    /// system to 10⁻¹³ of each column's size wherever it is used, over the frequencies and
    /// Rayleigh damping the limits allow (ω from 0.1 to 10⁵ rad/s, ζ from 0 to 10⁴ with
    /// critical damping and its neighbours) and steps from 1 µs to 10⁶ s; the paper's subject
    /// at 1 ms uses it for every mode.
    #[test]
    fn mode_step_equals_the_general_discretisation() {
        let mut worst: f64 = 0.0;
        let mut compared = 0;
        let mut failures = Vec::new();
        for w in [0.1, 1.0, 30.0, 1.0e3, 3.0e4, 1.0e5] {
            for zeta in [0.0, 1e-3, 0.3, 1.0 - 1e-9, 1.0, 1.0 + 1e-9, 2.0, 1e2, 1e4] {
                let c = 2.0 * zeta * w;
                for h in [1e-6, 1e-4, 1e-3, 1e-1, 1.0, 1e3, 1e6] {
                    for p in [0.3, 8.0] {
                        let a = DMatrix::from_row_slice(2, 2, &[0.0, w, -w, -c]);
                        let b = DVector::from_column_slice(&[0.0, -p]);
                        let general =
                            Discretization::new(&a, &b, h, &Invariants::new(&a, &b).unwrap())
                                .unwrap();
                        let Some(mode) = ModeStep::fixed_size(w, c, p, h).unwrap() else {
                            continue;
                        };
                        let mut next = DVector::zeros(2);
                        let columns = [
                            ([1.0, 0.0], 0.0, 0.0, [mode.phi[0][0], mode.phi[1][0]]),
                            ([0.0, 1.0], 0.0, 0.0, [mode.phi[0][1], mode.phi[1][1]]),
                            ([0.0, 0.0], 1.0, 0.0, mode.gamma_start),
                            ([0.0, 0.0], 0.0, 1.0, mode.gamma_end),
                        ];
                        for (y, u0, u1, got) in columns {
                            general.apply(&DVector::from_column_slice(&y), u0, u1, &mut next);
                            let size = next.amax();
                            let miss = (got[0] - next[0]).abs().max((got[1] - next[1]).abs());
                            let relative = if size == 0.0 { miss } else { miss / size };
                            if relative > 1e-13 {
                                failures.push(format!(
                                    "ω {w}, ζ {zeta}, h {h}, p {p}: {relative:e} {got:?} {next:?}"
                                ));
                            }
                            worst = worst.max(relative);
                            compared += 1;
                        }
                    }
                }
            }
        }
        assert!(failures.is_empty(), "{}", failures.join("\n"));
        assert!(compared > 1000, "{compared} columns compared");
        assert!(worst.is_finite());
    }

    #[test]
    fn the_paper_subject_at_one_millisecond_uses_the_fixed_size_step() {
        let model = SpineModel::paper();
        let integrator = ModalIntegrator::new(&model).unwrap();
        let Damping::Uncoupled { damping, .. } = &integrator.damping else {
            panic!("the rigid seat's damping is Rayleigh");
        };
        for ((&w, &c), &p) in integrator
            .omega
            .iter()
            .zip(damping)
            .zip(&integrator.participation)
        {
            assert!(
                ModeStep::fixed_size(w, c, p, 1e-3).unwrap().is_some(),
                "ω {w}, c {c}"
            );
        }
    }
}
