//! The seat cushion as a contact: it only pushes, the occupant may leave it and land again, and
//! it may bottom out.
//!
//! With δ the cushion compression (m, positive toward the seat, measured from the unloaded
//! cushion: δ = −x_pelvis) the force of the cushion on the pelvis (N, positive up) is
//!
//! ```text
//!     F = max(0, k·δ + c·δ̇ [+ k_bottom·(δ − bottom_out) once δ > bottom_out])   while δ > 0,
//!     F = 0                                                                     otherwise,
//! ```
//!
//! the `max(0, ·)` and the `δ > 0` only with [`ContactLaw::separation`], the bottoming term only
//! with [`ContactLaw::bottoming`]. The force is a function of the state, and the state space
//! splits into three regimes, each linear and time-invariant:
//!
//! - [`Regime::Airborne`]: no cushion force, and nothing else ties the occupant to the seat.
//!   The chain is free (K is singular: the rigid translation is a zero-stiffness mode). The
//!   Rayleigh term αM, which on the seat damps each body's velocity relative to the seat (a
//!   dashpot from every body to the seat frame, as the paper's model has it), damps each body's
//!   velocity relative to the occupant's centre of mass instead: αM(ẋ − 1·v̄), v̄ = Σmᵢẋᵢ/Σmᵢ
//!   ([`free_damping_frame`]). That is the damping matrix α(M − m mᵀ/Σm) + βK, symmetric and
//!   positive semi-definite, which damps every deformation and leaves the rigid translation
//!   free, so that its forces sum to zero and the airborne occupant's momentum changes by its
//!   weight and the seat's acceleration alone. Mass-proportional damping against a fixed frame
//!   resists rigid-body motion with forces no physical damper supplies (Charney 2008, "Unintended
//!   consequences of modeling damping in structures", J Struct Eng 134(4):581–592; Hall 2006,
//!   "Problems encountered from the use (or misuse) of Rayleigh damping", Earthquake Eng Struct
//!   Dyn 35:525–545); damping built from the relative velocities is the remedy both give.
//! - [`Regime::Contact`]: the linear cushion of [`crate::model::Cushion`].
//! - [`Regime::Bottomed`]: affine, the cushion plus k_bottom and the constant force
//!   −k_bottom·bottom_out.
//!
//! # The exact step with switches
//!
//! Each regime is solved exactly over a step with the input linear in time: the exponential of
//! the generator of the augmented state (s, u, u̇, 1), in the coordinates z = (σx, ẋ) with σ a
//! power of two near the chain's highest frequency (so that the conversion from and to (x, ẋ) is
//! exact and the generator is balanced). For each step size and regime one exponential is taken
//! at h/2^J, with J the smallest depth that brings the generator's norm times h/2^J to 1/2, and
//! squared back level by level as e^{2X} − I = 2(e^X − I) + (e^X − I)²: this yields, for the
//! cost of about one exponential, the exact propagators of every dyadic fraction h/2^j of the
//! step, cached per step size and regime (made on first use of the regime).
//!
//! A step without a switch is one product with the full-step propagator, then a test that the
//! end state lies in the regime and a screen on the cubic Hermite interpolant of each switching
//! function (its values and exact time derivatives at both ends) for an excursion out of the
//! regime and back inside the step. When either flags, the step is walked down the dyadic tree:
//! the first finest cell (h/2^J) at whose end the state leaves its regime (or whose screen
//! flags) is found with at most 2J products, and inside that cell, where the generator's norm
//! is at most 1/2, the exact solution is its Taylor series (20 terms, truncation below 10⁻²⁴).
//! The switching instant is found by bisection on that series, to 2⁻⁵⁰ of the cell, far below
//! the rounding of the solution itself; the state there is taken just past the boundary (the
//! first point the bisection classifies outside the old regime), so the new regime is always
//! consistent with its state. The rest of the cell follows in the new regime by its own series
//! (where further switches are found the same way), and the rest of the step by the new
//! regime's dyadic propagators.
//!
//! No piece longer than [`MAX_SCREENED_PIECE`], nor than 1/ω_pelvis with ω_pelvis the pelvis's
//! fastest rate in any regime of the law (√((K_nn + k_bottom)/m_pelvis) when bottomed), is
//! screened whole: a longer step is walked in dyadic pieces of at most that length. Over a
//! piece with ω·w ≤ 1 the cubic Hermite interpolant follows an oscillation of the switching
//! functions at ω to (ω·w)⁴/384 ≈ 0.3 % of its amplitude; over 1 ms a rigid bottoming pan
//! (k_bottom = 10⁹ N/m, ω ≈ 7.7·10³ rad/s) completes more than a cycle, in and out of the
//! bottomed regime between the piece's ends. Limitation: a switching function that leaves and
//! re-enters its regime within one piece with endpoints and cubic Hermite interpolant all inside
//! is not detected (an excursion shorter than the curvature of the function over the piece
//! shows).
//!
//! # Chattering
//!
//! At most [`MAX_SWITCHES`] switches are located inside one step. A step that needs more is
//! **refused**: [`ContactIntegrator::advance`] returns [`Error::Chattering`] naming the count and
//! the time reached, and leaves the state and regime unchanged. The caller may retry with
//! shorter steps; nothing is discarded silently. Every loop is bounded (the dyadic walk by J ≤
//! [`MAX_DEPTH`], the bisection by its iteration cap, the switches by [`MAX_SWITCHES`]), so a
//! chattering or Zeno contact ends in bounded time.
//!
//! # Model Exchange
//!
//! [`ContactIntegrator::event_indicators`] gives the switching functions (δ and the force of the
//! law with separation, δ − bottom_out with bottoming), all continuous functions of the state;
//! [`ContactIntegrator::derivatives`] the accelerations in a given regime; and
//! [`ContactIntegrator::event_update`] the regime an event moves to, by event iteration.

use std::sync::Arc;

use macro_rules_attribute::apply;

use nalgebra::{DMatrix, DVector};

use crate::expm::expm_minus_identity;
use crate::lti::{SELF_CHECK_TOLERANCE, StepCache};
use crate::model::{Cushion, SpineModel};
// The law's options are the model's ([`crate::ModelOptions::contact`]); named here as well.
pub use crate::model::{Bottoming, ContactLaw};
use crate::{Chattering, Error, StepTooLong};

/// Most switches located inside one step; a step that needs more is refused.
pub const MAX_SWITCHES: usize = 16;

/// Longest piece (s) whose switching functions are screened on one cubic Hermite interpolant:
/// over a longer piece the chain can oscillate (its slowest oscillation on the cushion is of
/// about 0.1 s) out of a regime and back between the piece's ends. A longer step is walked in
/// dyadic pieces of at most this length, so that a step of 1 s finds the switches that steps
/// of 1 ms do. 1 ms is well under the 50 ms below which steps were seen to agree.
pub const MAX_SCREENED_PIECE: f64 = 1e-3;

/// Most pieces one step is screened in: a longer step (over 262 s of 1 ms pieces, 34 s on a
/// rigid bottoming pan) is refused with [`Error::StepTooLong`], so that every step is bounded
/// work (some 10⁵ products of the state by a propagator).
pub const MAX_SCREENED_PIECES: u64 = 1 << 18;

/// Deepest dyadic level: a step of 2⁴⁰ finest cells.
pub const MAX_DEPTH: u32 = 40;

/// Terms of the Taylor series inside a finest cell, where ‖generator·θ‖₁ ≤ ½: the first term
/// left out is below 2⁻²¹/21! ≈ 10⁻²⁶ of the state.
const TAYLOR_TERMS: usize = 20;

/// Points a cell is sampled at, for the first one outside the regime, when only its screen
/// flagged.
const CELL_SAMPLES: usize = 16;

/// The force of `cushion` on the pelvis (N, positive up) under `law` at compression `delta`
/// (m) rising at `rate` (m/s): the module's formula, a function of the state alone.
pub fn law_force(cushion: Cushion, law: ContactLaw, delta: f64, rate: f64) -> f64 {
    let mut f = cushion.stiffness * delta + cushion.damping * rate;
    if let Some(b) = law.bottoming
        && delta > b.bottom_out
    {
        f += b.stiffness * (delta - b.bottom_out);
    }
    if law.separation && !(delta > 0.0 && f > 0.0) {
        0.0
    } else {
        f
    }
}

/// The regime (δ, δ̇) lies in under `law`, by the signs of the switching functions (as
/// [`ContactIntegrator::regime_at`]).
pub fn law_regime(cushion: Cushion, law: ContactLaw, delta: f64, rate: f64) -> Regime {
    let linear = cushion.stiffness * delta + cushion.damping * rate;
    let force = match law.bottoming {
        Some(b) if delta > b.bottom_out => linear + b.stiffness * (delta - b.bottom_out),
        _ => linear,
    };
    if law.separation && !(delta > 0.0 && force > 0.0) {
        Regime::Airborne
    } else if law.bottoming.is_some_and(|b| delta > b.bottom_out) {
        Regime::Bottomed
    } else {
        Regime::Contact
    }
}

/// The velocity relative to the seat (m/s) of the frame the Rayleigh term αM damps against at
/// (x, ẋ) of `model`, when that frame is not the seat: the occupant's centre of mass while
/// airborne. `None` while the seat supports the occupant (on the rigid seat, on the linear
/// cushion, on the contact cushion in contact or bottomed), where αM damps against the seat.
pub fn free_damping_frame(model: &SpineModel, x: &[f64], v: &[f64]) -> Option<f64> {
    let options = model.options();
    let n = model.dof();
    let cushion = options.cushion?;
    let airborne = options.contact.separation
        && law_regime(cushion, options.contact, -x[n - 1], -v[n - 1]) == Regime::Airborne;
    airborne.then(|| centre_of_mass_velocity(model.masses(), v))
}

/// Σmᵢvᵢ / Σmᵢ over the bodies.
pub fn centre_of_mass_velocity(masses: &[f64], v: &[f64]) -> f64 {
    let momentum: f64 = masses.iter().zip(v).map(|(m, v)| m * v).sum();
    momentum / masses.iter().sum::<f64>()
}

/// How stiff the model is for an explicit integrator: what a Model Exchange importer's fixed
/// step must respect.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExplicitLimit {
    /// The stiffest rate (1/s): the largest eigenvalue magnitude |λ| of the state matrix, over
    /// the regimes of the cushion's contact law.
    pub rate: f64,
    /// The longest step (s) forward Euler is stable at: the least 2·(−Re λ)/|λ|² over the
    /// eigenvalues λ ≠ 0 (|1 + hλ| ≤ 1), which is 2/|λ| for a real one; 0 when a mode has no
    /// damping (then no step is stable).
    pub euler_step: f64,
}

/// The [`ExplicitLimit`] of `model`, from the eigenvalues of its state matrix in each regime
/// of its contact law: the regimes' own systems ([`ContactIntegrator`]), so that airborne the
/// αM term damps against the centre of mass there too; the state matrix alone on the rigid
/// seat and the linear cushion (or if the contact's systems cannot be set up).
pub fn explicit_limit(model: &SpineModel) -> ExplicitLimit {
    let n = model.dof();
    let matrices: Vec<DMatrix<f64>> = match ContactIntegrator::new(model, model.options().contact) {
        // The generators in z = (σx, ẋ): similar to the state matrix of (x, ẋ), the same
        // eigenvalues.
        Ok(contact) => contact
            .systems
            .iter()
            .flatten()
            .map(|s| s.generator.view((0, 0), (2 * n, 2 * n)).into_owned())
            .collect(),
        Err(_) => vec![model.state_space().0],
    };
    let eigenvalues: Vec<_> = matrices
        .iter()
        .flat_map(|a| a.complex_eigenvalues().iter().copied().collect::<Vec<_>>())
        .collect();
    let rate = eigenvalues.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let euler_step = eigenvalues
        .iter()
        .filter(|l| l.norm() > 1e-9 * rate)
        .map(|l| (2.0 * -l.re / l.norm_sqr()).max(0.0))
        .fold(f64::INFINITY, f64::min);
    ExplicitLimit { rate, euler_step }
}

/// The regime of the cushion, each a linear time-invariant system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Regime {
    /// No cushion force (only with separation).
    Airborne,
    /// The linear cushion.
    Contact,
    /// The linear cushion plus the bottoming stiffness (only with bottoming).
    Bottomed,
}

impl Regime {
    /// The regime's name, as its messages give it.
    pub fn name(self) -> &'static str {
        match self {
            Regime::Airborne => "Airborne",
            Regime::Contact => "Contact",
            Regime::Bottomed => "Bottomed",
        }
    }

    fn index(self) -> usize {
        match self {
            Regime::Airborne => 0,
            Regime::Contact => 1,
            Regime::Bottomed => 2,
        }
    }
}

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// Switches located inside the step.
    pub switches: usize,
    /// Their instants, from the step's start (s); the first `switches` entries are set.
    pub switch_times: [f64; MAX_SWITCHES],
    /// The regime at the end of the step.
    pub regime: Regime,
    /// The force of the cushion on the pelvis at the end of the step (N, positive up).
    pub cushion_force: f64,
}

/// The exact propagator over one piece of length τ: next = Φ z + γ₀ u₀ + γ₁ u₁ + γ_c.
#[derive(Debug, Clone)]
struct Map {
    phi: DMatrix<f64>,
    gamma_start: DVector<f64>,
    gamma_end: DVector<f64>,
    constant: DVector<f64>,
}

impl Map {
    fn apply(&self, z: &DVector<f64>, u_start: f64, u_end: f64, next: &mut DVector<f64>) {
        propagate(
            self.phi.as_slice(),
            z.as_slice(),
            [u_start, u_end],
            [
                self.gamma_start.as_slice(),
                self.gamma_end.as_slice(),
                self.constant.as_slice(),
            ],
            next.as_mut_slice(),
        );
    }
}

/// next = Φ z + γ₀ u₀ + γ₁ u₁ + γ_c with Φ square and stored by columns: Φ z column by column,
/// as nalgebra's `gemv` sums it, in a kernel whose clones give the same bits (no fused
/// multiply-add) and which the widest vectors the CPU has run.
#[apply(crate::lanes::unfused_targets!)]
fn propagate(phi: &[f64], z: &[f64], u: [f64; 2], gamma: [&[f64]; 3], next: &mut [f64]) {
    let m = next.len();
    let (first, rest) = phi.split_at(m);
    let [start, end, constant] = gamma;
    for (y, a) in next.iter_mut().zip(first) {
        *y = a * z[0];
    }
    for (column, &zj) in rest.chunks_exact(m).zip(&z[1..]) {
        for (y, a) in next.iter_mut().zip(column) {
            *y += a * zj;
        }
    }
    for i in 0..m {
        next[i] += u[0] * start[i];
        next[i] += u[1] * end[i];
        next[i] += constant[i];
    }
}

/// The propagators of one regime for h/2^j, j = 0..=depth.
#[derive(Debug, Clone)]
struct Levels {
    depth: u32,
    maps: Vec<Map>,
}

/// One regime: its dense generator in z coordinates and its sparse rows.
#[derive(Debug, Clone)]
struct RegimeSystem {
    /// The (2n+3)² generator of (z, u, u̇, 1).
    generator: DMatrix<f64>,
    /// Per body i, the accelerations' coefficients on z₁ (σx) and ẋ at i−1, i, i+1.
    on_x: Vec<[f64; 3]>,
    on_v: Vec<[f64; 3]>,
    /// Constant acceleration of the pelvis (m/s²).
    pelvis_constant: f64,
    /// α in the airborne regime, 0 in the others: every body's acceleration has α·v̄ added,
    /// v̄ the centre of mass velocity (the αM term against the centre of mass, not the seat).
    frame_damping: f64,
    cache: StepCache<Levels>,
}

/// Compression-only contact with separation, landing and bottoming, solved exactly per regime
/// with the switching instants located inside a step. The state it advances is the model's
/// (x, ẋ) relative to the seat, and the regime.
#[derive(Debug, Clone)]
pub struct ContactIntegrator {
    law: ContactLaw,
    n: usize,
    sigma: f64,
    /// mᵢ/Σm, the weights of the centre of mass velocity.
    mass_fractions: Vec<f64>,
    cushion_stiffness: f64,
    cushion_damping: f64,
    /// One per regime, `None` where the law does not have it.
    systems: [Option<RegimeSystem>; 3],
    /// Largest ‖generator‖₁ of the regimes, which sets the depth of each step size.
    norm: f64,
    /// 1/ω_pelvis (s), the span of the pelvis's fastest oscillation in any regime.
    fastest_span: f64,
    /// Longest piece screened whole (s): [`MAX_SCREENED_PIECE`] or `fastest_span` if shorter.
    screened_piece: f64,
    gravity: f64,
    scratch: [DVector<f64>; 2],
}

/// The values (δ, δ̇) of the pelvis, from z.
#[inline]
fn compression(z: &[f64], n: usize, sigma: f64) -> (f64, f64) {
    (-z[n - 1] / sigma, -z[2 * n - 1])
}

/// Min and max over (0, 1) of the cubic Hermite interpolant of (g₀, d₀) and (g₁, d₁) on a piece
/// of length w (d the time derivatives).
fn hermite_range(g0: f64, d0: f64, g1: f64, d1: f64, w: f64) -> (f64, f64) {
    let (m0, m1) = (d0 * w, d1 * w);
    // p(s) = a s³ + b s² + m0 s + g0.
    let a = 2.0 * g0 + m0 - 2.0 * g1 + m1;
    let b = -3.0 * g0 - 2.0 * m0 + 3.0 * g1 - m1;
    let p = |s: f64| ((a * s + b) * s + m0) * s + g0;
    let (mut lo, mut hi) = (g0.min(g1), g0.max(g1));
    // p'(s) = 3a s² + 2b s + m0.
    let (qa, qb, qc) = (3.0 * a, 2.0 * b, m0);
    let mut consider = |s: f64| {
        if s > 0.0 && s < 1.0 {
            let v = p(s);
            lo = lo.min(v);
            hi = hi.max(v);
        }
    };
    if qa.abs() > 1e-300 {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let r = disc.sqrt();
            consider((-qb + r) / (2.0 * qa));
            consider((-qb - r) / (2.0 * qa));
        }
    } else if qb.abs() > 1e-300 {
        consider(-qc / qb);
    }
    (lo, hi)
}

/// Where a walk along a step stands.
struct Walk {
    h: f64,
    u_start: f64,
    u_end: f64,
    depth: u32,
    cells: u64,
    cell: f64,
}

impl Walk {
    /// The input at grid point i of the finest level.
    fn u_at(&self, i: u64) -> f64 {
        if i == 0 {
            self.u_start
        } else if i == self.cells {
            self.u_end
        } else {
            self.u_start + (self.u_end - self.u_start) * (i as f64 / self.cells as f64)
        }
    }

    fn slope(&self) -> f64 {
        (self.u_end - self.u_start) / self.h
    }
}

enum Cover {
    Covered,
    /// The state leaves its regime in this finest cell (or may); the state is at its start.
    Exit(u64),
}

/// The Taylor series of the exact solution from a point: z(θ) = Σ θᵏ/k! d_k.
struct Series {
    terms: Vec<DVector<f64>>,
}

impl Series {
    fn eval_component(&self, i: usize, theta: f64) -> f64 {
        let mut acc = self.terms[TAYLOR_TERMS][i];
        for k in (1..=TAYLOR_TERMS).rev() {
            acc = self.terms[k - 1][i] + (theta / k as f64) * acc;
        }
        acc
    }

    fn eval(&self, theta: f64, out: &mut DVector<f64>) {
        for i in 0..out.len() {
            out[i] = self.eval_component(i, theta);
        }
    }
}

impl ContactIntegrator {
    /// The contact cushion of `model` (which must have a cushion) under `law` (not the linear
    /// one: that is [`crate::simulation::Simulation`]'s exact path). An error if the law's
    /// parameters are not finite and positive or a regime's system cannot be set up.
    pub fn new(model: &SpineModel, law: ContactLaw) -> Result<Self, Error> {
        let Some(cushion) = model.options().cushion else {
            return Err(Error::InvalidParameter(
                "the contact law needs a model with a cushion".into(),
            ));
        };
        if law.is_linear() {
            return Err(Error::InvalidParameter(
                "the linear cushion runs on the model's exact path, not the contact one".into(),
            ));
        }
        if let Some(b) = law.bottoming {
            b.check()?;
        }
        let n = model.dof();
        let subject = model.subject();
        let masses = model.masses().to_vec();
        let k_contact = model.stiffness_matrix();
        let c_contact = model.damping_matrix();
        let max_rate = (0..n)
            .map(|i| k_contact[(i, i)] / masses[i])
            .fold(0.0, f64::max);
        let sigma = 2f64.powi(max_rate.sqrt().log2().round() as i32);
        let total: f64 = masses.iter().sum();
        let mass_fractions: Vec<f64> = masses.iter().map(|m| m / total).collect();
        let mut systems: [Option<RegimeSystem>; 3] = [None, None, None];
        for regime in [Regime::Airborne, Regime::Contact, Regime::Bottomed] {
            let (mut k, mut c, mut constant) = (k_contact.clone(), c_contact.clone(), 0.0);
            let mut frame_damping = 0.0;
            match regime {
                Regime::Airborne if law.separation => {
                    let disc = subject.stiffnesses[n - 2];
                    k[(n - 1, n - 1)] = disc;
                    c[(n - 1, n - 1)] = subject.beta * disc + subject.alpha * masses[n - 1];
                    frame_damping = subject.alpha;
                }
                Regime::Contact => {}
                Regime::Bottomed if law.bottoming.is_some() => {
                    let b = law.bottoming.expect("checked");
                    k[(n - 1, n - 1)] += b.stiffness;
                    constant = -b.stiffness * b.bottom_out / masses[n - 1];
                }
                _ => continue,
            }
            systems[regime.index()] = Some(Self::system(
                &k,
                &c,
                &masses,
                sigma,
                constant,
                (frame_damping, &mass_fractions),
            ));
        }
        let norm = systems
            .iter()
            .flatten()
            .map(|s| {
                s.generator
                    .column_iter()
                    .map(|col| col.iter().map(|v| v.abs()).sum::<f64>())
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        if !norm.is_finite() {
            return Err(Error::Numerical("the contact system is not finite".into()));
        }
        // The pelvis's diagonal rate in its stiffest regime: the switching functions are its
        // compression and force, and a stiff bottoming pan makes it the fastest motion they see.
        let pelvis_stiffness =
            k_contact[(n - 1, n - 1)] + law.bottoming.map_or(0.0, |b| b.stiffness);
        let fastest_span = (masses[n - 1] / pelvis_stiffness).sqrt();
        let screened_piece = MAX_SCREENED_PIECE.min(fastest_span);
        Ok(Self {
            law,
            n,
            sigma,
            mass_fractions,
            cushion_stiffness: cushion.stiffness,
            cushion_damping: cushion.damping,
            systems,
            norm,
            fastest_span,
            screened_piece,
            gravity: model.options().gravity,
            scratch: [DVector::zeros(2 * n), DVector::zeros(2 * n)],
        })
    }

    fn system(
        k: &DMatrix<f64>,
        c: &DMatrix<f64>,
        masses: &[f64],
        sigma: f64,
        constant: f64,
        (frame_damping, mass_fractions): (f64, &[f64]),
    ) -> RegimeSystem {
        let n = masses.len();
        let m = 2 * n + 3;
        let mut g = DMatrix::zeros(m, m);
        let mut on_x = vec![[0.0; 3]; n];
        let mut on_v = vec![[0.0; 3]; n];
        for i in 0..n {
            g[(i, n + i)] = sigma;
            for (slot, j) in [(0, i.wrapping_sub(1)), (1, i), (2, i + 1)] {
                if j < n {
                    let ax = -k[(i, j)] / (masses[i] * sigma);
                    let av = -c[(i, j)] / masses[i];
                    g[(n + i, j)] = ax;
                    g[(n + i, n + j)] = av;
                    on_x[i][slot] = ax;
                    on_v[i][slot] = av;
                }
            }
            for (j, fraction) in mass_fractions.iter().enumerate() {
                g[(n + i, n + j)] += frame_damping * fraction;
            }
            g[(n + i, 2 * n)] = -1.0;
        }
        g[(2 * n, 2 * n + 1)] = 1.0;
        g[(2 * n - 1, 2 * n + 2)] = constant;
        RegimeSystem {
            generator: g,
            on_x,
            on_v,
            pelvis_constant: constant,
            frame_damping,
            cache: StepCache::default(),
        }
    }

    /// The law this integrator follows.
    pub fn law(&self) -> ContactLaw {
        self.law
    }

    /// 1/ω_pelvis (s), ω_pelvis = √((K_nn + k_bottom)/m_pelvis) the pelvis's fastest rate in
    /// any regime of the law: the span over which a cubic through a piece's ends follows the
    /// contact's fastest motion.
    pub fn fastest_span(&self) -> f64 {
        self.fastest_span
    }

    /// The longest step taken (s): [`MAX_SCREENED_PIECES`] of the longest piece screened whole.
    pub fn longest_step(&self) -> f64 {
        MAX_SCREENED_PIECES as f64 * self.screened_piece
    }

    /// How many step sizes have their propagators cached, in the regime that has the most.
    pub fn cached_step_sizes(&self) -> usize {
        self.systems
            .iter()
            .flatten()
            .map(|s| s.cache.len())
            .max()
            .unwrap_or(0)
    }

    /// The depth J of the dyadic levels for step `h`.
    fn depth(norm: f64, h: f64) -> Result<u32, Error> {
        let x = norm * h / 0.5;
        let depth = if x > 1.0 { x.log2().ceil() as u32 } else { 0 };
        if depth > MAX_DEPTH {
            return Err(Error::InvalidInput(format!(
                "a step of {h:?} s is too long for the contact cushion (more than 2^{MAX_DEPTH} \
                 cells)"
            )));
        }
        Ok(depth)
    }

    fn levels(&mut self, regime: Regime, h: f64) -> Result<Arc<Levels>, Error> {
        let (n, sigma, norm) = (self.n, self.sigma, self.norm);
        let system = self.systems[regime.index()]
            .as_mut()
            .ok_or_else(|| Error::InvalidState(format!("the law has no {regime:?} regime")))?;
        let generator = &system.generator;
        system
            .cache
            .get_or_try_insert(h, |h| {
                // `h` is the shared step of its key: every regime gets the same depth.
                let depth = Self::depth(norm, h)?;
                let levels = Self::make_levels(generator, n, h, depth)?;
                Self::check(regime, generator, &levels.maps[0], n, h, sigma)?;
                Ok(levels)
            })
            .cloned()
    }

    fn make_levels(
        generator: &DMatrix<f64>,
        n: usize,
        h: f64,
        depth: u32,
    ) -> Result<Levels, Error> {
        let tau = h * 0.5f64.powi(depth as i32);
        let mut f = expm_minus_identity(&(generator * tau))?;
        let mut maps = Vec::with_capacity(depth as usize + 1);
        let mut tau_j = tau;
        for level in (0..=depth).rev() {
            if level < depth {
                f = &f * &f + f.scale(2.0);
                tau_j *= 2.0;
            }
            let mut phi = f.view((0, 0), (2 * n, 2 * n)).into_owned();
            for i in 0..2 * n {
                phi[(i, i)] += 1.0;
            }
            let g_u = f.view((0, 2 * n), (2 * n, 1)).column(0).into_owned();
            let gamma_end = f.view((0, 2 * n + 1), (2 * n, 1)).column(0) / tau_j;
            let constant = f.view((0, 2 * n + 2), (2 * n, 1)).column(0).into_owned();
            maps.push(Map {
                phi,
                gamma_start: g_u - &gamma_end,
                gamma_end,
                constant,
            });
        }
        maps.reverse();
        let finite = maps.iter().all(|m| {
            m.phi.iter().all(|v| v.is_finite())
                && m.gamma_start
                    .iter()
                    .chain(&m.gamma_end)
                    .chain(&m.constant)
                    .all(|v| v.is_finite())
        });
        if !finite {
            return Err(Error::Numerical(
                format!("the contact propagators of a {h:?} s step are not finite").into(),
            ));
        }
        Ok(Levels { depth, maps })
    }

    /// The full-step map against exact solutions of its regime: for the contact and bottomed
    /// regimes the equilibrium under a held input and the particular solution of a ramp; for the
    /// airborne one the rigid translation of the free chain, undamped (ξ̈ = −u), from rest under
    /// a held input and from a unit velocity under none.
    fn check(
        regime: Regime,
        generator: &DMatrix<f64>,
        map: &Map,
        n: usize,
        h: f64,
        sigma: f64,
    ) -> Result<(), Error> {
        let miss = |got: &DVector<f64>, expected: &DVector<f64>| {
            let size = expected.amax();
            let m = (got - expected).amax();
            if !m.is_finite() {
                f64::INFINITY
            } else if size == 0.0 {
                m
            } else {
                m / size
            }
        };
        let mut next = DVector::zeros(2 * n);
        let worst = if regime == Regime::Airborne {
            let rigid =
                |x: f64, v: f64| DVector::from_fn(2 * n, |i, _| if i < n { sigma * x } else { v });
            map.apply(&DVector::zeros(2 * n), 1.0, 1.0, &mut next);
            let held = miss(&next, &rigid(-0.5 * h * h, -h));
            map.apply(&rigid(0.0, 1.0), 0.0, 0.0, &mut next);
            let coasting = miss(&next, &rigid(h, 1.0));
            held.max(coasting)
        } else {
            let a = generator.view((0, 0), (2 * n, 2 * n)).into_owned();
            let b = generator
                .view((0, 2 * n), (2 * n, 1))
                .column(0)
                .into_owned();
            let f = generator
                .view((0, 2 * n + 2), (2 * n, 1))
                .column(0)
                .into_owned();
            let lu = a.lu();
            let singular = || Error::Numerical(format!("the {regime:?} system is singular").into());
            let equilibrium = lu.solve(&(-(&b + &f))).ok_or_else(singular)?;
            let drift = lu.solve(&(-&b)).ok_or_else(singular)?;
            let offset = lu.solve(&(&drift - &f)).ok_or_else(singular)?;
            map.apply(&equilibrium, 1.0, 1.0, &mut next);
            let held = miss(&next, &equilibrium);
            map.apply(&offset, 0.0, h, &mut next);
            let ramp = miss(&next, &(&offset + &drift * h));
            held.max(ramp)
        };
        if worst <= SELF_CHECK_TOLERANCE {
            Ok(())
        } else {
            Err(Error::Numerical(
                format!(
                    "the exact {regime:?} step of {h:?} s misses its exact solutions by a relative \
                 {worst:e}: the system is too ill-conditioned for this step"
                )
                .into(),
            ))
        }
    }

    // ---- the law as a function of the state ----

    fn force_of(&self, delta: f64, rate: f64) -> f64 {
        let mut f = self.cushion_stiffness * delta + self.cushion_damping * rate;
        if let Some(b) = self.law.bottoming
            && delta > b.bottom_out
        {
            f += b.stiffness * (delta - b.bottom_out);
        }
        f
    }

    /// The regime (δ, δ̇) lies in, by the signs of the switching functions.
    fn regime_of(&self, delta: f64, rate: f64) -> Regime {
        if self.law.separation && !(delta > 0.0 && self.force_of(delta, rate) > 0.0) {
            Regime::Airborne
        } else if self.law.bottoming.is_some_and(|b| delta > b.bottom_out) {
            Regime::Bottomed
        } else {
            Regime::Contact
        }
    }

    fn regime_of_z(&self, z: &[f64]) -> Regime {
        let (d, r) = compression(z, self.n, self.sigma);
        self.regime_of(d, r)
    }

    /// The regime of the state (x, ẋ), by the signs of the switching functions.
    pub fn regime_at(&self, x: &[f64], v: &[f64]) -> Regime {
        let n = self.n;
        self.regime_of(-x[n - 1], -v[n - 1])
    }

    /// The force of the cushion on the pelvis (N, positive up) at (x, ẋ) in `regime`.
    pub fn cushion_force(&self, x: &[f64], v: &[f64], regime: Regime) -> f64 {
        let n = self.n;
        let (delta, rate) = (-x[n - 1], -v[n - 1]);
        let linear = self.cushion_stiffness * delta + self.cushion_damping * rate;
        let f = match regime {
            Regime::Airborne => return 0.0,
            Regime::Contact => linear,
            Regime::Bottomed => {
                let b = self
                    .law
                    .bottoming
                    .map_or(0.0, |b| b.stiffness * (delta - b.bottom_out));
                linear + b
            }
        };
        if self.law.separation { f.max(0.0) } else { f }
    }

    /// Number of event indicators: δ and the force with separation, δ − bottom_out with
    /// bottoming.
    pub fn event_indicator_count(&self) -> usize {
        2 * usize::from(self.law.separation) + usize::from(self.law.bottoming.is_some())
    }

    /// The event indicators at (x, ẋ) into `out` ([`Self::event_indicator_count`] of them): δ
    /// and k·δ + c·δ̇ [+ k_bottom·max(0, δ − bottom_out)] with separation, then δ − bottom_out
    /// with bottoming. Each is a continuous function of the state; the regime is given by their
    /// signs ([`Self::regime_at`]).
    pub fn event_indicators(&self, x: &[f64], v: &[f64], out: &mut [f64]) {
        let n = self.n;
        let (delta, rate) = (-x[n - 1], -v[n - 1]);
        let mut k = 0;
        if self.law.separation {
            out[0] = delta;
            out[1] = self.force_of(delta, rate);
            k = 2;
        }
        if let Some(b) = self.law.bottoming {
            out[k] = delta - b.bottom_out;
        }
    }

    /// The relative accelerations ẍ at (x, ẋ) in `regime` under the excitation `u` (the seat
    /// acceleration plus gravity), into `out`; an error for a regime the law does not have.
    pub fn derivatives(
        &self,
        x: &[f64],
        v: &[f64],
        regime: Regime,
        u: f64,
        out: &mut [f64],
    ) -> Result<(), Error> {
        let n = self.n;
        let Some(system) = &self.systems[regime.index()] else {
            return Err(Error::InvalidState(format!(
                "the law has no {regime:?} regime"
            )));
        };
        let frame = system.frame_damping * self.centre_velocity(v);
        for (i, slot_out) in out.iter_mut().enumerate().take(n) {
            let mut a = frame - u;
            for (slot, j) in [(0, i.wrapping_sub(1)), (1, i), (2, i + 1)] {
                if j < n {
                    a += system.on_x[i][slot] * (self.sigma * x[j]) + system.on_v[i][slot] * v[j];
                }
            }
            *slot_out = a;
        }
        out[n - 1] += system.pelvis_constant;
        Ok(())
    }

    /// The pelvis acceleration in `regime` at z under `u`.
    fn pelvis_acceleration(&self, system: &RegimeSystem, z: &[f64], u: f64) -> f64 {
        let n = self.n;
        let i = n - 1;
        let frame = system.frame_damping * self.centre_velocity(&z[n..2 * n]);
        system.on_x[i][0] * z[i - 1]
            + system.on_x[i][1] * z[i]
            + system.on_v[i][0] * z[n + i - 1]
            + system.on_v[i][1] * z[n + i]
            - u
            + system.pelvis_constant
            + frame
    }

    /// The centre of mass velocity of the velocities `v`.
    fn centre_velocity(&self, v: &[f64]) -> f64 {
        self.mass_fractions.iter().zip(v).map(|(f, v)| f * v).sum()
    }

    /// The regime an event at (x, ẋ) moves to from `current`, by event iteration: the regime
    /// the switching functions' signs give, an indicator exactly at 0 taking the sign of its
    /// time derivative in the candidate regime (so that a state on a boundary goes where the
    /// motion takes it), repeated until the regime is consistent with the indicators. An error
    /// if it does not settle in four iterations.
    pub fn event_update(
        &self,
        x: &[f64],
        v: &[f64],
        current: Regime,
        u: f64,
    ) -> Result<Regime, Error> {
        let n = self.n;
        let (delta, rate) = (-x[n - 1], -v[n - 1]);
        let mut z = vec![0.0; 2 * n];
        for i in 0..n {
            z[i] = self.sigma * x[i];
            z[n + i] = v[i];
        }
        let mut candidate = if self.systems[current.index()].is_some() {
            current
        } else {
            Regime::Contact
        };
        for _ in 0..4 {
            let system = self.systems[candidate.index()]
                .as_ref()
                .expect("a regime of the law");
            let accel = -self.pelvis_acceleration(system, &z, u);
            // A first-order look just past the event: the signs there decide.
            let eps = 1e-9 * (delta.abs() + 1e-6) / (rate.abs() + 1e-12);
            let probe = |d: f64, r: f64| self.regime_of(d, r);
            let sign_regime = self.regime_of(delta, rate);
            let on_boundary = delta == 0.0
                || self.force_of(delta, rate) == 0.0
                || self.law.bottoming.is_some_and(|b| delta == b.bottom_out);
            let next = if on_boundary {
                probe(delta + rate * eps, rate + accel * eps)
            } else {
                sign_regime
            };
            if next == candidate {
                return Ok(candidate);
            }
            candidate = next;
        }
        Err(Error::Numerical(
            "the contact regime did not settle in event iteration".into(),
        ))
    }

    /// Static equilibrium under gravity in the regime it lies in (the contact regime unless the
    /// pre-compression passes bottom_out), with the regime.
    pub fn initial_state(&self) -> Result<(Vec<f64>, Vec<f64>, Regime), Error> {
        let n = self.n;
        let mut regime = Regime::Contact;
        let mut x = vec![0.0; n];
        for _ in 0..2 {
            let system = self.systems[regime.index()]
                .as_ref()
                .expect("contact always exists");
            let a = system.generator.view((n, 0), (n, n)).into_owned();
            let rhs = DVector::from_fn(n, |i, _| {
                self.gravity
                    - if i == n - 1 {
                        system.pelvis_constant
                    } else {
                        0.0
                    }
            });
            let z1 = a
                .lu()
                .solve(&rhs)
                .ok_or_else(|| Error::Numerical("the static equilibrium is singular".into()))?;
            x = z1.iter().map(|z| z / self.sigma).collect();
            let found = self.regime_of(-x[n - 1], 0.0);
            if found == regime || found == Regime::Airborne {
                break;
            }
            regime = found;
        }
        if !x.iter().all(|v| v.is_finite()) {
            return Err(Error::Numerical(
                "the static equilibrium is not finite".into(),
            ));
        }
        let regime = self.regime_of(-x[n - 1], 0.0);
        Ok((x, vec![0.0; n], regime))
    }

    // ---- stepping ----

    /// Whether z lies in `regime`.
    fn inside(&self, regime: Regime, z: &[f64]) -> bool {
        self.regime_of_z(z) == regime
    }

    /// Whether the Hermite interpolants over a piece from `z0` (input `u0`) to `z1` (`u1`) of
    /// length `w` suggest an excursion out of `regime` inside it.
    fn suspect(&self, regime: Regime, z0: &[f64], z1: &[f64], u0: f64, u1: f64, w: f64) -> bool {
        let system = self.systems[regime.index()]
            .as_ref()
            .expect("a regime of the law");
        let (k, c) = (self.cushion_stiffness, self.cushion_damping);
        let kb = match (regime, self.law.bottoming) {
            (Regime::Bottomed, Some(b)) => b.stiffness,
            _ => 0.0,
        };
        let ends = [(z0, u0), (z1, u1)].map(|(z, u)| {
            let (d, r) = compression(z, self.n, self.sigma);
            let rr = -self.pelvis_acceleration(system, z, u);
            let f = self.force_of(d, r);
            (d, r, f, k * r + c * rr + kb * r)
        });
        let [(d0, r0, f0, fd0), (d1, r1, f1, fd1)] = ends;
        let delta = hermite_range(d0, r0, d1, r1, w);
        let force = hermite_range(f0, fd0, f1, fd1, w);
        match regime {
            Regime::Airborne => delta.1 > 0.0 && force.1 > 0.0,
            Regime::Contact => {
                (self.law.separation && (delta.0 <= 0.0 || force.0 <= 0.0))
                    || self.law.bottoming.is_some_and(|b| delta.1 > b.bottom_out)
            }
            Regime::Bottomed => {
                (self.law.separation && force.0 <= 0.0)
                    || self.law.bottoming.is_some_and(|b| delta.0 <= b.bottom_out)
            }
        }
    }

    /// Advances (x, ẋ) and `regime` by `h` with the excitation u (seat acceleration plus
    /// gravity) linear from `u_start` to `u_end`, locating every switch inside the step. A
    /// `regime` inconsistent with the state is first replaced by the one the state lies in.
    /// On an error (a step that cannot be taken, a failed discretisation, a non-finite result,
    /// more than [`MAX_SWITCHES`] switches) the state and regime are unchanged.
    pub fn advance(
        &mut self,
        x: &mut [f64],
        v: &mut [f64],
        regime: &mut Regime,
        h: f64,
        u_start: f64,
        u_end: f64,
    ) -> Result<StepReport, Error> {
        let n = self.n;
        if !(h.is_finite() && h > 0.0) {
            return Err(Error::InvalidInput(format!(
                "step size must be finite and positive, got {h:?}"
            )));
        }
        if !(u_start.is_finite() && u_end.is_finite()) {
            return Err(Error::InvalidInput("the excitation is not finite".into()));
        }
        if x.len() != n || v.len() != n {
            return Err(Error::InvalidState(format!(
                "state has {} displacements and {} velocities, the model {n} degrees of freedom",
                x.len(),
                v.len()
            )));
        }
        // The regime the state lies in, which the step starts from (a `regime` inconsistent
        // with the state is replaced by it); a failure names it, not only the regime whose
        // propagator failed further into the step.
        let from = self.regime_at(x, v);
        if h > self.longest_step() {
            return Err(Error::StepTooLong(StepTooLong {
                step: h,
                regime: from.name(),
                piece: self.screened_piece,
                pieces: MAX_SCREENED_PIECES,
                longest: self.longest_step(),
            }));
        }
        let [mut z, mut next] =
            std::mem::replace(&mut self.scratch, [DVector::zeros(0), DVector::zeros(0)]);
        let result = self.step(x, v, regime, h, u_start, u_end, &mut z, &mut next);
        self.scratch = [z, next];
        let starting = |why| format!("a step of {h:?} s from the {from:?} regime: {why}");
        result.map_err(|e| match e {
            Error::Numerical(why) => Error::Numerical(starting(why.to_string()).into()),
            Error::InvalidInput(why) => Error::InvalidInput(starting(why)),
            other => other,
        })
    }

    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        x: &mut [f64],
        v: &mut [f64],
        regime: &mut Regime,
        h: f64,
        u_start: f64,
        u_end: f64,
        z: &mut DVector<f64>,
        next: &mut DVector<f64>,
    ) -> Result<StepReport, Error> {
        let n = self.n;
        let (zx, zv) = z.as_mut_slice().split_at_mut(n);
        for (zi, xi) in zx.iter_mut().zip(&*x) {
            *zi = self.sigma * xi;
        }
        zv[..n].copy_from_slice(v);
        let mut r = if self.systems[regime.index()].is_some() && self.inside(*regime, z.as_slice())
        {
            *regime
        } else {
            self.regime_of_z(z.as_slice())
        };
        let levels = self.levels(r, h)?;
        levels.maps[0].apply(z, u_start, u_end, next);
        let mut report = StepReport {
            switches: 0,
            switch_times: [0.0; MAX_SWITCHES],
            regime: r,
            cushion_force: 0.0,
        };
        let clean = h <= self.screened_piece
            && self.inside(r, next.as_slice())
            && !self.suspect(r, z.as_slice(), next.as_slice(), u_start, u_end, h);
        if !clean {
            let depth = levels.depth;
            let walk = Walk {
                h,
                u_start,
                u_end,
                depth,
                cells: 1u64 << depth,
                cell: h * 0.5f64.powi(depth as i32),
            };
            next.copy_from(z);
            let mut pos = 0u64;
            while pos < walk.cells {
                let j = if pos == 0 {
                    0
                } else {
                    depth - pos.trailing_zeros().min(depth)
                };
                match self.cover(r, j, pos, next, &walk)? {
                    Cover::Covered => pos += 1u64 << (depth - j),
                    Cover::Exit(i) => {
                        r = self.cell_walk(r, i, next, &walk, &mut report)?;
                        pos = i + 1;
                    }
                }
            }
        }
        if !next.as_slice().iter().all(|v| v.is_finite()) {
            return Err(Error::Numerical(
                "the step would give a non-finite state".into(),
            ));
        }
        let (nx, nv) = next.as_slice().split_at(n);
        for (xi, zi) in x.iter_mut().zip(nx) {
            *xi = zi / self.sigma;
        }
        v.copy_from_slice(&nv[..n]);
        *regime = r;
        report.regime = r;
        report.cushion_force = self.cushion_force(x, v, r);
        Ok(report)
    }

    /// Covers the block of level `j` starting at finest grid point `pos`, `z` the state there
    /// in `regime`: `z` at its end if the state stays in the regime, else at the start of the
    /// first finest cell where it leaves (or may).
    fn cover(
        &mut self,
        regime: Regime,
        j: u32,
        pos: u64,
        z: &mut DVector<f64>,
        walk: &Walk,
    ) -> Result<Cover, Error> {
        let levels = self.levels(regime, walk.h)?;
        let size = 1u64 << (walk.depth - j);
        let (u0, u1) = (walk.u_at(pos), walk.u_at(pos + size));
        let mut end = DVector::zeros(z.len());
        levels.maps[j as usize].apply(z, u0, u1, &mut end);
        let width = walk.cell * size as f64;
        if width <= self.screened_piece
            && self.inside(regime, end.as_slice())
            && !self.suspect(regime, z.as_slice(), end.as_slice(), u0, u1, width)
        {
            z.copy_from(&end);
            return Ok(Cover::Covered);
        }
        if j == walk.depth {
            return Ok(Cover::Exit(pos));
        }
        if let Cover::Exit(i) = self.cover(regime, j + 1, pos, z, walk)? {
            return Ok(Cover::Exit(i));
        }
        self.cover(regime, j + 1, pos + size / 2, z, walk)
    }

    /// The Taylor series of `regime`'s exact solution from z with the input `u` there, rising
    /// at `slope`.
    fn series(&self, regime: Regime, z: &DVector<f64>, u: f64, slope: f64) -> Series {
        let n = self.n;
        let system = self.systems[regime.index()]
            .as_ref()
            .expect("a regime of the law");
        let mut terms = Vec::with_capacity(TAYLOR_TERMS + 1);
        terms.push(z.clone());
        for k in 1..=TAYLOR_TERMS {
            let d = &terms[k - 1];
            let mut out = DVector::zeros(2 * n);
            let frame = system.frame_damping * self.centre_velocity(&d.as_slice()[n..]);
            for i in 0..n {
                out[i] = self.sigma * d[n + i];
                let mut a = frame;
                for (slot, j) in [(0, i.wrapping_sub(1)), (1, i), (2, i + 1)] {
                    if j < n {
                        a += system.on_x[i][slot] * d[j] + system.on_v[i][slot] * d[n + j];
                    }
                }
                out[n + i] = a - match k {
                    1 => u,
                    2 => slope,
                    _ => 0.0,
                };
            }
            if k == 1 {
                out[2 * n - 1] += system.pelvis_constant;
            }
            terms.push(out);
        }
        Series { terms }
    }

    /// Walks finest cell `i` from its start (state `z`, in `regime`) to its end, switching
    /// regimes where the state leaves them; returns the regime at the end, `z` there.
    fn cell_walk(
        &mut self,
        mut regime: Regime,
        i: u64,
        z: &mut DVector<f64>,
        walk: &Walk,
        report: &mut StepReport,
    ) -> Result<Regime, Error> {
        let n = self.n;
        let t_left = i as f64 * walk.cell;
        let mut offset = 0.0;
        let mut point = DVector::zeros(2 * n);
        loop {
            let remaining = walk.cell - offset;
            if remaining <= 0.0 {
                return Ok(regime);
            }
            let u = walk.u_at(i) + walk.slope() * offset;
            let series = self.series(regime, z, u, walk.slope());
            let inside = |theta: f64| {
                let zn = series.eval_component(n - 1, theta);
                let zv = series.eval_component(2 * n - 1, theta);
                self.regime_of(-zn / self.sigma, -zv) == regime
            };
            // The first sample outside the regime.
            let mut bracket = None;
            for m in 1..=CELL_SAMPLES {
                let theta = if m == CELL_SAMPLES {
                    remaining
                } else {
                    remaining * m as f64 / CELL_SAMPLES as f64
                };
                if !inside(theta) {
                    bracket = Some((remaining * (m - 1) as f64 / CELL_SAMPLES as f64, theta));
                    break;
                }
            }
            let Some((mut lo, mut hi)) = bracket else {
                series.eval(remaining, z);
                return Ok(regime);
            };
            for _ in 0..200 {
                if hi - lo <= remaining * 2f64.powi(-50) {
                    break;
                }
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if inside(mid) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            if report.switches == MAX_SWITCHES {
                return Err(Error::Chattering(Chattering {
                    max_switches: MAX_SWITCHES,
                    step: walk.h,
                    at: t_left + offset + hi,
                }));
            }
            series.eval(hi, &mut point);
            let new_regime = self.regime_of_z(point.as_slice());
            report.switch_times[report.switches] = t_left + offset + hi;
            report.switches += 1;
            z.copy_from(&point);
            offset += hi;
            regime = new_regime;
            if self.systems[regime.index()].is_none() {
                return Err(Error::Numerical(
                    format!("the contact moved to the {regime:?} regime the law does not have")
                        .into(),
                ));
            }
        }
    }
}
