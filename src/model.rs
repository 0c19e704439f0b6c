//! The equations of motion, M ẍ + C ẋ + K x = −M·1·u(t), in coordinates relative to the seat.
//!
//! u is the seat acceleration plus gravity (zero by default, as in the paper). Without a cushion
//! the pelvis is strapped rigidly to the seat and the unknowns are the 25 bodies above it; with
//! the cushion option the pelvis rides on a spring-damper and becomes a 26th unknown.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

use crate::Error;
use crate::fracture::disc_strengths;
use crate::levels::{BODY_COUNT, DISC_COUNT};
use crate::limits::SEAT_ACCELERATION;
use crate::parameter::Parameter;
use crate::subject::Subject;
use crate::tridiagonal::SymmetricTridiagonal;

/// A linear seat cushion (buttock tissue) between the seat and the pelvis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cushion {
    /// Spring stiffness (N/m).
    pub stiffness: f64,
    /// Damper coefficient (N·s/m).
    pub damping: f64,
}

impl Cushion {
    /// Mean buttock-tissue stiffness and damping under vertical impact attributed to Van Toen
    /// et al. (2012), second-hand (the spine-sim repository; not in the paper's abstract).
    pub const VAN_TOEN_MEAN: Cushion = Cushion {
        stiffness: 180.5e3,
        damping: 3.13e3,
    };
}

/// Bottoming out of the cushion: extra stiffness beyond a compression.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bottoming {
    /// Compression (m) beyond which the extra stiffness acts; positive.
    pub bottom_out: f64,
    /// Stiffness added beyond `bottom_out` (N/m); positive.
    pub stiffness: f64,
}

impl Bottoming {
    /// `Ok` if both values are finite and positive.
    pub fn check(&self) -> Result<(), Error> {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if ok(self.bottom_out) && ok(self.stiffness) {
            Ok(())
        } else {
            Err(Error::InvalidParameter(format!(
                "bottoming needs a finite positive bottom_out and k_bottom, got {:?} m and \
                 {:?} N/m",
                self.bottom_out, self.stiffness
            )))
        }
    }
}

/// Which non-linear parts of the cushion law are on ([`crate::contact`] solves them). Both off
/// is the linear cushion.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactLaw {
    /// The cushion only pushes: the pelvis may leave it.
    pub separation: bool,
    /// The cushion bottoms out.
    pub bottoming: Option<Bottoming>,
}

impl ContactLaw {
    /// Whether this is the linear cushion (both options off).
    pub fn is_linear(&self) -> bool {
        !self.separation && self.bottoming.is_none()
    }
}

/// Extensions beyond the paper; the default is the paper's model. Build it with
/// `..Default::default()` (or [`ModelOptions::new`]) so that options added later keep their
/// defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelOptions {
    /// The seat cushion under the pelvis; `None` for the paper's pelvis fixed to the seat.
    pub cushion: Option<Cushion>,
    /// Gravity along the spine (m/s²); the model starts from static equilibrium under it.
    pub gravity: f64,
    /// The cushion's contact law: separation (it only pushes) and bottoming, both off by
    /// default (the linear cushion). Either needs a cushion; see [`crate::contact`].
    pub contact: ContactLaw,
    /// Length scale λ of the occupant against the reference (50th-percentile male) one, for the
    /// vertebral strengths, which scale as an area (λ², [`crate::fracture::scale_strength`]);
    /// 1 for the reference occupant.
    pub length_scale: f64,
}

impl Default for ModelOptions {
    fn default() -> Self {
        Self {
            cushion: None,
            gravity: 0.0,
            contact: ContactLaw::default(),
            length_scale: 1.0,
        }
    }
}

impl ModelOptions {
    /// The options with `cushion` and `gravity`, the others at their defaults.
    pub fn new(cushion: Option<Cushion>, gravity: f64) -> Self {
        Self {
            cushion,
            gravity,
            ..Self::default()
        }
    }
}

/// Range of the occupant length scale λ: a 5th-percentile female (about 0.87) to a
/// 95th-percentile male (about 1.09) with margin on both sides.
pub const LENGTH_SCALE_RANGE: (f64, f64) = (0.5, 2.0);

/// Standard gravity (m/s²), defined with the pulses' units; kept here for the model's users.
pub use crate::pulse::STANDARD_GRAVITY;

#[derive(Debug, Clone)]
/// The assembled chain: the moving bodies' masses and the tridiagonal K and C of M ẍ + C ẋ +
/// K x = −M·1·u, for one subject and set of options.
pub struct SpineModel {
    subject: Subject,
    options: ModelOptions,
    /// Masses of the moving bodies (kg).
    mass: Vec<f64>,
    /// Their reciprocals, for the accelerations on the hot path.
    inverse_mass: Vec<f64>,
    stiffness: SymmetricTridiagonal,
    damping: SymmetricTridiagonal,
    /// Reciprocals of the disc levels' strengths (1/N), scaled with the occupant: the risk of
    /// a level is its compressive force times this.
    inverse_strength: [f64; DISC_COUNT],
}

/// Undamped modes of the model with their Rayleigh damping ratios.
#[derive(Debug, Clone)]
pub struct Modes {
    /// Natural frequencies (Hz), ascending.
    pub frequencies_hz: Vec<f64>,
    /// Mass-normalised mode shapes, one column per mode.
    pub shapes: DMatrix<f64>,
    /// Modal damping ratios φᵀCφ / (2ω) (exact for Rayleigh damping; with a cushion, the
    /// diagonal of the non-proportional modal damping matrix).
    pub damping_ratios: Vec<f64>,
}

impl SpineModel {
    /// Assembles the model after checking the subject and options against their ranges; the
    /// error names the first parameter out of range.
    pub fn new(subject: Subject, options: ModelOptions) -> Result<Self, Error> {
        subject.validate()?;
        Parameter::Gravity.check(options.gravity)?;
        if let Some(c) = options.cushion {
            Parameter::CushionStiffness.check(c.stiffness)?;
            Parameter::CushionDamping.check(c.damping)?;
        }
        let law = options.contact;
        if !law.is_linear() && options.cushion.is_none() {
            return Err(Error::InvalidParameter(
                "cushion separation and bottoming need a cushion".into(),
            ));
        }
        if let Some(b) = law.bottoming {
            b.check()?;
        }
        let lambda = options.length_scale;
        if !(lambda >= LENGTH_SCALE_RANGE.0 && lambda <= LENGTH_SCALE_RANGE.1) {
            return Err(Error::InvalidParameter(format!(
                "the occupant length scale must lie in [{:?}, {:?}], got {lambda:?}",
                LENGTH_SCALE_RANGE.0, LENGTH_SCALE_RANGE.1
            )));
        }
        let n = if options.cushion.is_some() {
            BODY_COUNT
        } else {
            DISC_COUNT
        };
        let mass = subject.masses[..n].to_vec();
        // The discs alone: the part of K that β multiplies.
        let mut spine = SymmetricTridiagonal {
            diagonal: vec![0.0; n],
            off_diagonal: vec![0.0; n - 1],
        };
        for (j, &k) in subject.stiffnesses.iter().enumerate() {
            spine.diagonal[j] += k;
            if j + 1 < n {
                spine.diagonal[j + 1] += k;
                spine.off_diagonal[j] = -k;
            }
        }
        let mut damping = spine
            .scaled(subject.beta)
            .plus_scaled_diagonal(&mass, subject.alpha);
        let mut stiffness = spine;
        if let Some(c) = options.cushion {
            stiffness.diagonal[n - 1] += c.stiffness;
            damping.diagonal[n - 1] += c.damping;
        }
        Ok(Self {
            subject,
            options,
            inverse_mass: mass.iter().map(|m| 1.0 / m).collect(),
            mass,
            stiffness,
            damping,
            inverse_strength: disc_strengths(lambda).map(|s| 1.0 / s),
        })
    }

    /// Reciprocals of the disc levels' compressive strengths (1/N, `DISC_NAMES` order): of the
    /// weaker adjacent vertebral body ([`crate::fracture`]), scaled with the occupant's
    /// [`ModelOptions::length_scale`].
    pub fn inverse_strengths(&self) -> &[f64; DISC_COUNT] {
        &self.inverse_strength
    }

    /// The paper's model: its subject, rigid seat, no gravity.
    pub fn paper() -> Self {
        Self::new(Subject::paper(), ModelOptions::default()).expect("the paper's data are valid")
    }

    /// Number of degrees of freedom (25, or 26 with a cushion).
    pub fn dof(&self) -> usize {
        self.mass.len()
    }

    /// The subject the model was built from.
    pub fn subject(&self) -> &Subject {
        &self.subject
    }

    /// The extensions the model was built with.
    pub fn options(&self) -> &ModelOptions {
        &self.options
    }

    /// Masses of the moving bodies (kg), top to bottom: head to L5, and the pelvis with a
    /// cushion.
    pub fn masses(&self) -> &[f64] {
        &self.mass
    }

    /// The stiffness matrix K (N/m): the discs, plus the cushion on the pelvis.
    pub fn stiffness(&self) -> &SymmetricTridiagonal {
        &self.stiffness
    }

    /// The damping matrix C (N·s/m): αM + βK of the discs, plus the cushion on the pelvis.
    pub fn damping(&self) -> &SymmetricTridiagonal {
        &self.damping
    }

    /// M as a dense matrix (kg).
    pub fn mass_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_diagonal(&DVector::from_column_slice(&self.mass))
    }

    /// K as a dense matrix (N/m).
    pub fn stiffness_matrix(&self) -> DMatrix<f64> {
        self.stiffness.to_dense()
    }

    /// C as a dense matrix (N·s/m).
    pub fn damping_matrix(&self) -> DMatrix<f64> {
        self.damping.to_dense()
    }

    /// First-order form ṡ = A s + B u with s = (x, ẋ).
    pub fn state_space(&self) -> (DMatrix<f64>, DVector<f64>) {
        let n = self.dof();
        let inv_m = DMatrix::from_diagonal(&DVector::from_column_slice(&self.inverse_mass));
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n))
            .copy_from(&(-&inv_m * self.stiffness_matrix()));
        a.view_mut((n, n), (n, n))
            .copy_from(&(-&inv_m * self.damping_matrix()));
        let mut b = DVector::zeros(2 * n);
        b.rows_mut(n, n).fill(-1.0);
        (a, b)
    }

    /// Relative accelerations ẍ = −M⁻¹(K x + C ẋ) − u.
    pub fn acceleration(&self, x: &[f64], v: &[f64], u: f64, out: &mut [f64]) {
        self.stiffness.mul_vec(x, out);
        self.damping.mul_vec_add(v, out);
        for (a, inverse_m) in out.iter_mut().zip(&self.inverse_mass) {
            *a = -*a * inverse_m - u;
        }
    }

    /// Static displacement under a constant excitation u: K x = −M·1·u.
    pub fn static_displacement(&self, u: f64) -> Vec<f64> {
        let mut x: Vec<f64> = self.mass.iter().map(|m| -m * u).collect();
        self.stiffness
            .factor()
            .expect("K of a chain tied to the seat is positive definite")
            .solve_in_place(&mut x);
        x
    }

    /// Undamped natural frequencies, mass-normalised shapes and modal damping ratios, from the
    /// symmetric form M^-½ K M^-½.
    pub fn modes(&self) -> Modes {
        let n = self.dof();
        let inv_sqrt_m = DVector::from_iterator(n, self.mass.iter().map(|m| 1.0 / m.sqrt()));
        let scale = |a: DMatrix<f64>| {
            DMatrix::from_fn(n, n, |i, j| a[(i, j)] * inv_sqrt_m[i] * inv_sqrt_m[j])
        };
        let eigen = SymmetricEigen::new(scale(self.stiffness_matrix()));
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
        let omega: Vec<f64> = order.iter().map(|&i| eigen.eigenvalues[i].sqrt()).collect();
        let shapes = DMatrix::from_fn(n, n, |r, c| {
            eigen.eigenvectors[(r, order[c])] * inv_sqrt_m[r]
        });
        let modal_damping = shapes.transpose() * self.damping_matrix() * &shapes;
        Modes {
            frequencies_hz: omega.iter().map(|w| w / std::f64::consts::TAU).collect(),
            damping_ratios: (0..n)
                .map(|i| modal_damping[(i, i)] / (2.0 * omega[i]))
                .collect(),
            shapes,
        }
    }
}

/// A disc compressed or stretched by more than this (m) is past any motion of a spine: a disc
/// is about 1 cm tall and the seated spine from head to pelvis about 0.6 m.
pub const IMPOSSIBLE_COMPRESSION: f64 = 1.0;

/// A disc compressing or extending faster than this (m/s) is past any motion of a spine: five
/// times the whole velocity an ejection seat gives its occupant (about 20 m/s).
pub const IMPOSSIBLE_COMPRESSION_RATE: f64 = 100.0;

/// How many times its static compression under the declared largest seat acceleration (plus
/// gravity) a disc must pass, and that compression times the disc's own rate √(k/m) its
/// compression rate, before its state is taken as a diverged integration, where these exceed
/// [`IMPOSSIBLE_COMPRESSION`] and [`IMPOSSIBLE_COMPRESSION_RATE`] (extreme masses and
/// stiffnesses).
pub const STATIC_MARGIN: f64 = 10.0;

/// A disc whose state no motion of a spine reaches ([`SpineModel::disc_past_bound`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PastBound {
    /// The disc (`DISC_NAMES` order).
    pub disc: usize,
    /// Its compression (m), or its compression rate (m/s).
    pub value: f64,
    /// The bound `value` passes (m, or m/s).
    pub bound: f64,
    /// Whether `value` is the compression rate rather than the compression.
    pub rate: bool,
}

impl SpineModel {
    /// The largest compression (or stretch, m) and compression rate (m/s) disc `j` may show
    /// before its state is taken as a diverged integration: [`IMPOSSIBLE_COMPRESSION`] and
    /// [`IMPOSSIBLE_COMPRESSION_RATE`], or [`STATIC_MARGIN`] times its static compression under
    /// the declared largest seat acceleration plus gravity (and that times √(k/m) of the disc
    /// and the body on it), if larger.
    pub fn compression_bounds(&self, j: usize) -> (f64, f64) {
        let load =
            (SEAT_ACCELERATION.max + self.options.gravity) * self.mass[..=j].iter().sum::<f64>();
        let k = self.subject.stiffnesses[j];
        let compression = STATIC_MARGIN * load / k;
        (
            IMPOSSIBLE_COMPRESSION.max(compression),
            IMPOSSIBLE_COMPRESSION_RATE.max(compression * (k / self.mass[j]).sqrt()),
        )
    }

    /// The first disc whose compression or compression rate at the relative displacements `x`
    /// and velocities `v` passes its [`Self::compression_bounds`]: the state of an integration
    /// that has diverged, not of any motion.
    pub fn disc_past_bound(&self, x: &[f64], v: &[f64]) -> Option<PastBound> {
        let difference = |s: &[f64], j: usize| {
            let at = |i: usize| s.get(i).copied().unwrap_or(0.0);
            at(j + 1) - at(j)
        };
        (0..DISC_COUNT).find_map(|j| {
            let (compression, rate) = (difference(x, j), difference(v, j));
            let (most, fastest) = self.compression_bounds(j);
            // A NaN is past every bound.
            let past = |value: f64, bound: f64, rate: bool| {
                let within = value.abs() <= bound;
                (!within).then_some(PastBound {
                    disc: j,
                    value,
                    bound,
                    rate,
                })
            };
            past(compression, most, false).or_else(|| past(rate, fastest, true))
        })
    }
}

/// Rayleigh coefficients (α, β) giving damping ratio ζ₁ at f₁ and ζ₂ at f₂ (Hz), from
/// ζ(ω) = α/(2ω) + βω/2.
pub fn rayleigh_coefficients(
    f1: f64,
    zeta1: f64,
    f2: f64,
    zeta2: f64,
) -> Result<(f64, f64), Error> {
    let valid = [f1, zeta1, f2, zeta2]
        .iter()
        .all(|v| v.is_finite() && *v >= 0.0);
    if !valid || f1 <= 0.0 || f2 <= 0.0 || f1 == f2 {
        return Err(Error::InvalidParameter(format!(
            "Rayleigh fit needs two distinct positive frequencies and non-negative ratios, got \
             f1={f1:?}, zeta1={zeta1:?}, f2={f2:?}, zeta2={zeta2:?}"
        )));
    }
    let (w1, w2) = (std::f64::consts::TAU * f1, std::f64::consts::TAU * f2);
    let beta = 2.0 * (zeta2 * w2 - zeta1 * w1) / (w2 * w2 - w1 * w1);
    let alpha = 2.0 * zeta1 * w1 - beta * w1 * w1;
    Ok((alpha, beta))
}
