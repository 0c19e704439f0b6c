//! Per-level fracture risk: the compressive strength of each vertebral body, C1 to L5, and the
//! risk of a disc level as its compressive force over the strength of the weaker vertebral body
//! it joins; and the probability of spinal injury from the peak DRI.
//!
//! # The strength table and how it was built
//!
//! No per-level table of vertebral-body compressive strength for the whole spine of young adult
//! males could be reached. Two published numbers were, and the table is built from them alone:
//!
//! - **Thoracolumbar gradient.** Singer, Edmondston et al. (*Bone* 17(2):167–174, 1995; PubMed
//!   8554926) tested 306 isolated vertebral bodies, T1 to L5, from 18 spines over a wide age
//!   range: "the mean segmental increase in compressive strength was 0.17 kN" per level. Only this
//!   mean gradient is published in the abstract, not a value per level.
//! - **Lower-cervical anchor.** Duma, Kemper & Porta (*Biomed Sci Instrum* 44:135–140, 2008;
//!   PubMed 19141905) compressed C4–T1 segments of male cadavers dynamically (50 mm/s) to failure
//!   at 3,022 ± 45 N; the most severe injury was a compression fracture of a vertebral body.
//!
//! The table then reads:
//!
//! - C1 to C7 and T1: 3,022 N. The segment test fails at its weakest body, so 3,022 N is the
//!   strength of the lower cervical spine up to T1; the data resolve no level within the cervical
//!   spine, and the table holds that value for all of it (C1 and C2, whose shapes differ, included:
//!   an assumption).
//! - T1 to L5: 3,022 N + 170 N per level below T1, so T12 = 4,892 N, L1 = 5,062 N and
//!   L5 = 5,742 N. This puts Singer's mean gradient on the cervical anchor, which assumes that
//!   the gradient of that cohort holds for a 50th-percentile male.
//!
//! It follows the paper's statement that "the absolute failure load increases from the cervical
//! region to the lumbar region". It is an estimate whose uncertainty is at least the 1 kN standard
//! error with which density and endplate area predict a vertebra's strength (Brinckmann et al.,
//! *Spine* 14(6):606–610, 1989).
//!
//! # The ends of the column
//!
//! Disc `j` joins body `j` (above) and body `j + 1` (below), bodies numbered from 0 = Head to
//! 25 = Pelvis as in [`crate::subject::BODY_NAMES`]. The head and the pelvis are not vertebral
//! bodies: Head–C1 is rated by C1 alone and L5–S1 by L5 alone (the fractures this measure
//! predicts are vertebral-body compression fractures; the skull base and the sacrum are not in
//! the table).
//!
//! # Occupant size
//!
//! A strength is a force that a cross-section carries at a given failure stress, so under the
//! geometric similarity of [`crate::study::occupant`] (length scale λ, equal tissue properties)
//! it scales as an area, λ².

use crate::dri::DRI_LIMIT;
use crate::levels::{BODY_COUNT, DISC_COUNT};

/// Number of vertebrae in the table, C1 to L5.
pub const VERTEBRA_COUNT: usize = 24;

/// Compressive strength of the lower cervical spine (N): C4–T1 segments of male cadavers at
/// 50 mm/s, 3,022 ± 45 N (Duma, Kemper & Porta 2008).
pub const CERVICAL_STRENGTH: f64 = 3022.0;

/// Mean increase of vertebral-body compressive strength per level from T1 to L5 (N):
/// 0.17 kN (Singer, Edmondston et al. 1995).
pub const STRENGTH_GRADIENT: f64 = 170.0;

/// Index of T1 among the vertebrae (C1 = 0).
const T1: usize = 7;

/// Compressive strength of vertebra `v` (C1 = 0, …, L5 = 23) of the reference occupant (N).
const fn reference_strength(v: usize) -> f64 {
    if v <= T1 {
        CERVICAL_STRENGTH
    } else {
        CERVICAL_STRENGTH + STRENGTH_GRADIENT * (v - T1) as f64
    }
}

/// Compressive strengths of the vertebral bodies C1 to L5 of the reference (50th-percentile
/// male) occupant (N), top to bottom. How the table was built: see the module documentation.
pub const VERTEBRA_STRENGTHS: [f64; VERTEBRA_COUNT] = {
    let mut table = [0.0; VERTEBRA_COUNT];
    let mut v = 0;
    while v < VERTEBRA_COUNT {
        table[v] = reference_strength(v);
        v += 1;
    }
    table
};

/// The vertebra (C1 = 0, …, L5 = 23) that body `b` is, if it is one (Head = 0 and Pelvis = 25
/// are not).
fn vertebra_of_body(b: usize) -> Option<usize> {
    (1..BODY_COUNT - 1).contains(&b).then(|| b - 1)
}

/// The vertebra whose strength rates disc `j`: the weaker of the vertebral bodies it joins
/// (C1 for Head–C1, L5 for L5–S1). `None` for `j` ≥ 25.
pub fn weaker_vertebra(disc: usize) -> Option<usize> {
    if disc >= DISC_COUNT {
        return None;
    }
    [vertebra_of_body(disc), vertebra_of_body(disc + 1)]
        .into_iter()
        .flatten()
        .min_by(|&a, &b| VERTEBRA_STRENGTHS[a].total_cmp(&VERTEBRA_STRENGTHS[b]))
}

/// Strength (N) of disc `j`'s weaker adjacent vertebral body for the reference occupant;
/// `None` for `j` ≥ 25.
pub fn reference_disc_strength(disc: usize) -> Option<f64> {
    weaker_vertebra(disc).map(|v| VERTEBRA_STRENGTHS[v])
}

/// A strength of the reference occupant scaled to an occupant of length scale `lambda` (the λ
/// of [`crate::study::occupant::length_scale`]): as an area, λ².
pub fn scale_strength(reference: f64, lambda: f64) -> f64 {
    reference * lambda * lambda
}

/// Strengths (N) of the 25 disc levels for an occupant of length scale `lambda`.
pub fn disc_strengths(lambda: f64) -> [f64; DISC_COUNT] {
    std::array::from_fn(|j| {
        let v = weaker_vertebra(j).expect("every disc joins at least one vertebra");
        scale_strength(VERTEBRA_STRENGTHS[v], lambda)
    })
}

/// Risk of a disc level: its compressive force (N, compression positive) over the strength of
/// its weaker adjacent vertebral body (N); 0 in tension. 1 is the mean fracture load.
pub fn risk(disc_force: f64, strength: f64) -> f64 {
    disc_force.max(0.0) / strength
}

/// Probability of spinal injury at the DRI limit (Brinkley & Shaffer 1971).
pub const RISK_AT_DRI_LIMIT: f64 = 0.05;

/// Log-standard deviation of the DRI risk curve (assumed).
pub const DRI_RISK_LOG_SD: f64 = 0.1;

/// Φ⁻¹(0.95): the standard normal quantile of 1 − 5 %.
const Z_95: f64 = 1.644_853_626_951_472_2;

/// Median DRI of the risk curve (50 % spinal injury).
pub fn dri_at_half_risk() -> f64 {
    DRI_LIMIT * (Z_95 * DRI_RISK_LOG_SD).exp()
}

/// Probability of spinal injury at a peak DRI (0 for DRI ≤ 0): the log-normal curve
/// P = Φ((ln DRI − ln DRI₅₀) / σ) through 5 % at the DRI limit of 18 (see
/// [`crate::study::injury`] for its sources).
pub fn spinal_injury_probability(dri_max: f64) -> f64 {
    if dri_max <= 0.0 {
        return 0.0;
    }
    standard_normal_cdf((dri_max / dri_at_half_risk()).ln() / DRI_RISK_LOG_SD)
}

/// Φ(z) through erfc, accurate in both tails.
pub fn standard_normal_cdf(z: f64) -> f64 {
    0.5 * libm::erfc(-z / std::f64::consts::SQRT_2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::levels::{BODY_NAMES, DISC_NAMES};

    /// The table by hand from the two published numbers, in kN, written out level by level:
    /// 3.022 kN for C1–C7 and T1, then + 0.17 kN per level.
    const BY_HAND_KN: [(&str, f64); VERTEBRA_COUNT] = [
        ("C1", 3.022),
        ("C2", 3.022),
        ("C3", 3.022),
        ("C4", 3.022),
        ("C5", 3.022),
        ("C6", 3.022),
        ("C7", 3.022),
        ("T1", 3.022),
        ("T2", 3.192),
        ("T3", 3.362),
        ("T4", 3.532),
        ("T5", 3.702),
        ("T6", 3.872),
        ("T7", 4.042),
        ("T8", 4.212),
        ("T9", 4.382),
        ("T10", 4.552),
        ("T11", 4.722),
        ("T12", 4.892),
        ("L1", 5.062),
        ("L2", 5.232),
        ("L3", 5.402),
        ("L4", 5.572),
        ("L5", 5.742),
    ];

    #[test]
    fn table_matches_the_hand_computed_values() {
        for (v, (name, kn)) in BY_HAND_KN.iter().enumerate() {
            assert_eq!(BODY_NAMES[v + 1], *name);
            assert!(
                (VERTEBRA_STRENGTHS[v] - kn * 1000.0).abs() < 1e-9,
                "{name}: {:?} N, by hand {:?} kN",
                VERTEBRA_STRENGTHS[v],
                kn
            );
        }
    }

    #[test]
    fn thoracolumbar_gradient_is_singers_and_the_spine_never_weakens_downward() {
        // From T1 (index 7) to L5 (index 23): 16 steps of 0.17 kN, about +2.7 kN in all.
        for v in 8..VERTEBRA_COUNT {
            let step = VERTEBRA_STRENGTHS[v] - VERTEBRA_STRENGTHS[v - 1];
            assert!(
                (step - 170.0).abs() < 1e-9,
                "{}: step {step:?}",
                BODY_NAMES[v + 1]
            );
        }
        assert!((VERTEBRA_STRENGTHS[23] - VERTEBRA_STRENGTHS[7] - 2720.0).abs() < 1e-9);
        for v in 1..VERTEBRA_COUNT {
            assert!(VERTEBRA_STRENGTHS[v] >= VERTEBRA_STRENGTHS[v - 1]);
        }
        // Lumbar above cervical, as the paper's section IV says.
        const { assert!(VERTEBRA_STRENGTHS[19] > VERTEBRA_STRENGTHS[0]) };
    }

    #[test]
    fn each_disc_is_rated_by_its_weaker_vertebra_and_the_ends_by_the_one_they_have() {
        assert_eq!(weaker_vertebra(0), Some(0)); // Head–C1 → C1
        assert_eq!(weaker_vertebra(24), Some(23)); // L5–S1 → L5
        assert_eq!(weaker_vertebra(25), None);
        // T12–L1 joins T12 (4,892 N) and L1 (5,062 N): T12 is weaker.
        assert_eq!(DISC_NAMES[19], "T12_L1");
        assert_eq!(reference_disc_strength(19), Some(4892.0));
        // L4–L5: L4 (5,572 N).
        assert_eq!(reference_disc_strength(23), Some(5572.0));
        // L5–S1: L5 alone (5,742 N).
        assert_eq!(reference_disc_strength(24), Some(5742.0));
        assert_eq!(reference_disc_strength(0), Some(3022.0));
    }

    #[test]
    fn strength_scales_as_an_area() {
        // 95th-percentile male, 101.3 kg against 77.7 kg: λ = (101.3/77.7)^(1/3).
        // By hand: 101.3/77.7 = 1.303732…, cube root 1.092436…, squared 1.193417…
        let lambda: f64 = (101.3f64 / 77.7).cbrt();
        let strengths = disc_strengths(lambda);
        let l5_s1_by_hand = 5742.0 * 1.193_417;
        assert!(
            (strengths[24] - l5_s1_by_hand).abs() < 0.01,
            "{:?} vs {:?}",
            strengths[24],
            l5_s1_by_hand
        );
        // λ = 2 quadruples, λ = 1 leaves the table as it is.
        assert_eq!(scale_strength(3022.0, 2.0), 12_088.0);
        assert_eq!(disc_strengths(1.0)[19], 4892.0);
        // The study's own length scale gives the same λ.
        let study = crate::study::occupant::length_scale(77.7, 101.3).unwrap();
        assert_eq!(study, lambda);
    }

    #[test]
    fn risk_is_compression_over_strength_and_zero_in_tension() {
        assert_eq!(risk(2446.0, 4892.0), 0.5);
        assert_eq!(risk(4892.0, 4892.0), 1.0);
        assert_eq!(risk(-1000.0, 4892.0), 0.0);
        assert_eq!(risk(0.0, 4892.0), 0.0);
    }

    #[test]
    fn injury_probability_passes_through_its_published_point() {
        // 5 % at the DRI limit of 18 (Brinkley & Shaffer), 50 % at its median, 0 at rest.
        assert!((spinal_injury_probability(18.0) - RISK_AT_DRI_LIMIT).abs() < 1e-12);
        assert!((spinal_injury_probability(dri_at_half_risk()) - 0.5).abs() < 1e-15);
        assert_eq!(spinal_injury_probability(0.0), 0.0);
        assert_eq!(spinal_injury_probability(-3.0), 0.0);
        // DRI₅₀ = 18·exp(1.6449·0.1) = 21.218… by hand.
        assert!((dri_at_half_risk() - 21.2185).abs() < 1e-3);
    }
}
