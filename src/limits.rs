//! The physical and numerical range of every parameter and of the input.
//!
//! The one source of these numbers: the core validates subjects and options against them, and the
//! interface's description (`src/interface/description.rs`) declares them as the variables' `min`
//! and `max`. Inside these ranges the solvers are verified to stay accurate; outside they are
//! refused.

/// Whether every value is finite: a non-finite one has every exponent bit set, so its exponent
/// field plus one carries into the sign bit. The sums are or-ed as integers (adds, ands and ors,
/// which every x86-64 vectorises, and no dependency through a floating-point add), in chunks of
/// four so that even short arrays run in vectors; inlined, so that each caller's loop is fixed
/// in length and compiled for its own CPU features. The one finiteness check of the step's
/// states and of the outputs handed out.
#[inline(always)]
pub fn all_finite(values: &[f64]) -> bool {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    const EXPONENT_ONE: u64 = 1 << 52;
    let carry = |v: &f64| (v.to_bits() & EXPONENT) + EXPONENT_ONE;
    let (chunks, rest) = values.as_chunks::<4>();
    let mut any = [0u64; 4];
    for chunk in chunks {
        for (any, v) in any.iter_mut().zip(chunk) {
            *any |= carry(v);
        }
    }
    let any = rest
        .iter()
        .fold(any[0] | any[1] | any[2] | any[3], |any, v| any | carry(v));
    any >> 63 == 0
}

/// A closed interval `[min, max]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lower bound, in the quantity's unit.
    pub min: f64,
    /// Upper bound, in the quantity's unit.
    pub max: f64,
}

impl Range {
    /// Whether `x` is finite and inside the range, bounds included.
    pub fn contains(&self, x: f64) -> bool {
        x.is_finite() && x >= self.min && x <= self.max
    }
}

/// Mass of one body (kg). The paper's lightest segment is L1 (0.28 kg), its heaviest the pelvis
/// (16.9 kg); anthropometric tables (Zatsiorsky–Seluyanov, de Leva 1996) put a 95th-percentile
/// male's pelvis-and-thigh load near 25 kg and a head at 3–6 kg. 0.05–50 kg spans a fifth of the
/// lightest to three times the heaviest.
pub const BODY_MASS: Range = Range {
    min: 0.05,
    max: 50.0,
};

/// Axial stiffness of one disc (N/m). Reported axial stiffnesses of human discs range from about
/// 0.3 MN/m (cervical) to 3 MN/m (lumbar) (Pintar 1992; Yoganandan 1996; Markolf 1972); the paper's
/// Table II lies in 0.33–2.13 MN/m. 10⁴–10⁸ N/m allows a factor 30 below and above.
pub const DISC_STIFFNESS: Range = Range {
    min: 1.0e4,
    max: 1.0e8,
};

/// Mass-proportional Rayleigh coefficient α (1/s). The paper's 19.475 1/s; damping ratios of the
/// lowest modes reported for the seated spine (0.1–0.5) need α of order 10–100.
pub const ALPHA: Range = Range {
    min: 0.0,
    max: 1000.0,
};

/// Stiffness-proportional Rayleigh coefficient β (s). The paper's 2.65 ms; 0.05 s damps every mode
/// above 1 Hz supercritically, far past any tissue.
pub const BETA: Range = Range {
    min: 0.0,
    max: 0.05,
};

/// Cushion (buttock tissue and seat pad) stiffness (N/m): buttock tissue 68–430 kN/m, mean
/// 180.5 kN/m, attributed to Van Toen et al. 2012 but second-hand: the mean is the spine-sim
/// repository's, the abstract gives no buttock stiffness, and the spread is unverified
/// (docs/VALIDATION.md, Sources). Foams and rigid pans widen it to 10³–10⁸.
pub const CUSHION_STIFFNESS: Range = Range {
    min: 1.0e3,
    max: 1.0e8,
};

/// Cushion damping (N·s/m): 1.2–7.5 kN·s/m (mean 3.13) for buttock tissue, second-hand as
/// the stiffness above (attributed to Van Toen et al. 2012).
pub const CUSHION_DAMPING: Range = Range {
    min: 0.0,
    max: 1.0e5,
};

/// Compression (m) past which the cushion bottoms out: 1 mm to 0.2 m (thin tissue over a rigid
/// pan to a thick foam cushion). The default, 30 mm, is the soft tissue under the ischial
/// tuberosities that can still be compressed: about 39-41 mm unloaded and 14-23 mm seated, the
/// finite-element values tabulated in PMC10267746 (tissue cannot compress past its thickness).
/// No measured bottoming compression of an ejection-seat cushion was found.
pub const CUSHION_BOTTOM_OUT: Range = Range {
    min: 1.0e-3,
    max: 0.2,
};

/// Stiffness (N/m) added past `cushion.bottom_out`: from the softest cushion (10³) to a rigid
/// pan (10⁹). The default, 10⁶ N/m, about five times the mean buttock stiffness (180.5 kN/m,
/// second-hand, attributed to Van Toen et al. 2012), is an engineering choice: no published stiffness of bottomed-out
/// tissue or foam was found.
pub const CUSHION_K_BOTTOM: Range = Range {
    min: 1.0e3,
    max: 1.0e9,
};

/// Gravity pre-load along the spine (m/s²): 0 (the paper) to 10 g, past the 9 g a fighter pilot
/// sustains in a turn before ejecting.
pub const GRAVITY: Range = Range {
    min: 0.0,
    max: 100.0,
};

/// Seat acceleration input (m/s²): ejection seats reach 12–20 g and crash sleds 30–100 g; ±500 g
/// bounds any pulse a seat or a test rig produces.
pub const SEAT_ACCELERATION: Range = Range {
    min: -4903.325,
    max: 4903.325,
};

/// Whole-body mass of the occupant (kg), to which `occupant.mass` scales the reference subject:
/// the adult range of anthropometric surveys (ANSUR II spans about 45–140 kg, past the Hybrid
/// III 5th-percentile female's 49.1 kg and 95th-percentile male's 101.3 kg), where geometric
/// similarity is a fair assumption. Over it the length scale λ = (m/77.7 kg)^(1/3) stays within
/// 0.80–1.25, so the paper's segments scale to 0.15–33 kg and its discs to 0.26–2.7 MN/m, inside
/// [`BODY_MASS`] and [`DISC_STIFFNESS`].
pub const OCCUPANT_MASS: Range = Range {
    min: 40.0,
    max: 150.0,
};

/// Largest internal Newmark step (s): the model's highest natural frequency is some hundreds of
/// hertz, so steps beyond 10 ms cannot resolve it; below 1 µs rounding dominates.
pub const NEWMARK_STEP: Range = Range {
    min: 1.0e-6,
    max: 1.0e-2,
};

/// Newmark γ: 1/2 (no numerical damping) to 1 (strong damping); with 2β ≥ γ the scheme is
/// unconditionally stable.
pub const NEWMARK_GAMMA: Range = Range { min: 0.5, max: 1.0 };

/// Newmark β: 1/4 (average acceleration) to 1/2, the range of unconditional stability with γ.
pub const NEWMARK_BETA: Range = Range {
    min: 0.25,
    max: 0.5,
};

/// Most Newmark sub-steps one call may take: 10⁶ steps cost well under a second, so a
/// communication step longer than `NEWMARK_MAX_SUBSTEPS · newmark.step` is refused.
pub const NEWMARK_MAX_SUBSTEPS: f64 = 1.0e6;

#[cfg(test)]
mod tests {
    use super::all_finite;

    /// A NaN or an infinity anywhere, in the vectorised chunks or the remainder, is seen; zeros
    /// of both signs and the largest values are finite.
    #[test]
    fn all_finite_sees_every_position() {
        let finite: Vec<f64> = (0..81)
            .map(|i| match i % 4 {
                0 => -0.0,
                1 => f64::MAX,
                2 => -f64::MAX,
                _ => f64::MIN_POSITIVE,
            })
            .collect();
        assert!(all_finite(&finite));
        assert!(all_finite(&[]));
        for position in [0, 7, 8, 63, 64, 79, 80] {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut values = finite.clone();
                values[position] = bad;
                assert!(!all_finite(&values), "{bad} at {position}");
            }
        }
    }
}
