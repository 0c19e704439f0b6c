//! The validation report: each test computes one or more tables of `docs/VALIDATION.md` with the
//! core library and compares them with the tables committed there between their marker comments
//! (`<!-- table:NAME begin -->` … `<!-- table:NAME end -->`). A stale document fails; with
//! `SPINE_REGENERATE_VALIDATION=1` the tests rewrite the tables instead:
//!
//! ```text
//! SPINE_REGENERATE_VALIDATION=1 cargo test --release --test validation
//! ```
//!
//! The published numbers are read from `validation/*.csv` (their sources: `validation/SOURCES.md`).
//! The closed-form DRI checks also assert their tolerances.

#[path = "validation/support.rs"]
mod support;

use spine_ejection::dri::{DRI_OMEGA, DRI_ZETA, DriModel, dri_of};
use spine_ejection::fracture::{spinal_injury_probability, weaker_vertebra};
use spine_ejection::model::STANDARD_GRAVITY;
use spine_ejection::study::injury::LUMBAR_LOAD_LIMIT;
use spine_ejection::subject::{BODY_NAMES, DISC_COUNT};
use spine_ejection::{Cushion, Pulse, Subject};

use support::{
    Occupant, Peaks, Seat, check_table, delta_v, disc_label, fixed, half_sine, impact, markdown,
    mid_male, number, occupants, published, run,
};

/// The linear cushion of every case: Van Toen et al.'s mean buttock tissue.
const CUSHION: Seat = Seat::Linear(Cushion::VAN_TOEN_MEAN);

/// The cushion with separation and bottoming: the same tissue as [`CUSHION`], which only pushes
/// and bottoms out past 30 mm (the FMU's defaults).
const CONTACT: Seat = Seat::Contact(Cushion::VAN_TOEN_MEAN);

/// Time simulated after a pulse ends (s): the slowest mode with the cushion (about 5 Hz)
/// reaches its first peak well within it.
const AFTER_PULSE: f64 = 0.1;

/// Region of a vertebra (C1 = 0 … L5 = 23).
fn region(vertebra: usize) -> &'static str {
    match vertebra {
        0..=6 => "cervical",
        7..=18 => "thoracic",
        _ => "lumbar",
    }
}

/// A disc level as printed with the vertebra that rates it, e.g. `T12–L1 (T12)`.
fn level_label(j: usize) -> String {
    let v = weaker_vertebra(j).expect("a disc");
    format!("{} ({})", disc_label(j), BODY_NAMES[v + 1])
}

/// The top `n` levels of a run by risk, as `T12–L1 0.93, …`.
fn top_levels(peaks: &Peaks, n: usize) -> String {
    peaks.risk_ranking()[..n]
        .iter()
        .map(|&j| format!("{} {}", disc_label(j), fixed(peaks.risk[j], 2)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// How many of the top `n` levels by risk lie in each region, rated by their weaker vertebra:
/// `C/T/L`.
fn top_regions(peaks: &Peaks, n: usize) -> String {
    let mut count = [0; 3];
    for &j in &peaks.risk_ranking()[..n] {
        let v = weaker_vertebra(j).expect("a disc");
        count[match region(v) {
            "cervical" => 0,
            "thoracic" => 1,
            _ => 2,
        }] += 1;
    }
    format!("{}/{}/{}", count[0], count[1], count[2])
}

fn kn(newtons: f64) -> String {
    fixed(newtons / 1000.0, 2)
}

fn ratio(model: f64, published: f64) -> String {
    fixed(model / published, 2)
}

fn g(acceleration: f64) -> String {
    fixed(acceleration / STANDARD_GRAVITY, 1)
}

// ---------------------------------------------------------------------------------------------
// The paper's own results

/// The paper's ramp from `validation/paper_ramp.csv`.
fn paper_ramp() -> (Pulse, f64, f64) {
    let rows = published("paper_ramp.csv");
    let row = &rows[0];
    let t_c = number(row, "t_c_s").expect("t_c");
    let height = number(row, "H_m").expect("H");
    let pulse = Pulse::ramp(height, t_c).expect("the paper's ramp");
    // The file's derived columns follow from the two it is built on.
    let Pulse::Ramp { rate, .. } = pulse else {
        unreachable!()
    };
    assert!((rate - number(row, "k0_m_per_s3").expect("k0")).abs() < 1e-9);
    assert!((rate * t_c - number(row, "peak_m_per_s2").expect("peak")).abs() < 1e-9);
    (pulse, t_c, rate * t_c)
}

#[test]
fn paper_ramp_against_the_papers_text() {
    let (pulse, t_c, peak) = paper_ramp();
    let occupant = mid_male();
    let peaks = run(&occupant, Seat::Rigid, 0.0, &pulse, 2.0 * t_c);
    let subject = Subject::paper();
    // Quasi-static limit: disc j carries the inertia of everything above it.
    let quasi_force: Vec<f64> = (0..DISC_COUNT)
        .map(|j| subject.masses[..=j].iter().sum::<f64>() * peak)
        .collect();
    let quasi_compression: Vec<f64> = (0..DISC_COUNT)
        .map(|j| quasi_force[j] / subject.stiffnesses[j])
        .collect();
    let quasi_body: Vec<f64> = subject.masses.iter().map(|m| m * peak).collect();

    // Regions as the paper's figures split them: discs by their upper vertebra (Head–C1 …
    // C7–T1 cervical, T1–T2 … T12–L1 thoracic, L1–L2 … L5–S1 lumbar), vertebrae C1–C7, T1–T12,
    // L1–L5.
    let regions = [
        ("cervical", 0..8, 1..8, "5(c), 6(c)"),
        ("thoracic", 8..20, 8..20, "5(b), 6(b)"),
        ("lumbar", 20..25, 20..25, "5(a), 6(a)"),
    ];
    let argmax = |range: std::ops::Range<usize>, values: &[f64]| {
        range
            .max_by(|&a, &b| values[a].total_cmp(&values[b]))
            .expect("a region")
    };
    let rows: Vec<Vec<String>> = regions
        .iter()
        .map(|(name, discs, bodies, figures)| {
            let d = argmax(discs.clone(), &peaks.compression);
            let dq = argmax(discs.clone(), &quasi_compression);
            let b = argmax(bodies.clone(), &peaks.body_force);
            let bq = argmax(bodies.clone(), &quasi_body);
            vec![
                name.to_string(),
                figures.to_string(),
                format!("{} {}", disc_label(d), fixed(peaks.compression[d] * 1e3, 2)),
                format!(
                    "{} {}",
                    disc_label(dq),
                    fixed(quasi_compression[dq] * 1e3, 2)
                ),
                format!("{} {}", BODY_NAMES[b], fixed(peaks.body_force[b], 0)),
                format!("{} {}", BODY_NAMES[bq], fixed(quasi_body[bq], 0)),
            ]
        })
        .collect();
    check_table(
        "paper-regions",
        &markdown(
            &[
                "region",
                "paper's figure",
                "largest compression, model (mm)",
                "quasi-static (mm)",
                "largest net force on a vertebra, model (N)",
                "quasi-static m·a (N)",
            ],
            &rows,
        ),
    );

    let ranked = |values: &[f64], range: std::ops::Range<usize>| {
        let mut order: Vec<usize> = range.collect();
        order.sort_by(|&a, &b| values[b].total_cmp(&values[a]));
        order
    };
    let by_compression = ranked(&peaks.compression, 0..DISC_COUNT);
    let by_compression_quasi = ranked(&quasi_compression, 0..DISC_COUNT);
    let by_force = ranked(&peaks.disc_force, 0..DISC_COUNT);
    let by_body = ranked(&peaks.body_force, 1..25);
    let by_body_quasi = ranked(&quasi_body, 1..25);
    let rank_of =
        |order: &[usize], j: usize| order.iter().position(|&k| k == j).expect("ranked") + 1;
    let mut rows: Vec<Vec<String>> = (0..5)
        .map(|r| {
            vec![
                (r + 1).to_string(),
                format!(
                    "{} {}",
                    disc_label(by_compression[r]),
                    fixed(peaks.compression[by_compression[r]] * 1e3, 2)
                ),
                disc_label(by_compression_quasi[r]),
                format!(
                    "{} {}",
                    disc_label(by_force[r]),
                    kn(peaks.disc_force[by_force[r]])
                ),
                format!(
                    "{} {}",
                    BODY_NAMES[by_body[r]],
                    fixed(peaks.body_force[by_body[r]], 0)
                ),
                BODY_NAMES[by_body_quasi[r]].to_string(),
            ]
        })
        .collect();
    // Where the levels the paper's text names come in the model's ranking.
    let c1_c2 = 1;
    let t1 = 8;
    rows.push(vec![
        "paper's text".into(),
        format!(
            "C1–C2 largest; model ranks it {} of 25",
            rank_of(&by_compression, c1_c2)
        ),
        format!(
            "C1–C2 ranks {} of 25",
            rank_of(&by_compression_quasi, c1_c2)
        ),
        "—".into(),
        format!("T1 largest; model ranks it {} of 24", rank_of(&by_body, t1)),
        format!("T1 ranks {} of 24", rank_of(&by_body_quasi, t1)),
    ]);
    check_table(
        "paper-ranking",
        &markdown(
            &[
                "rank",
                "disc compression, model (mm)",
                "quasi-static",
                "disc force, model (kN)",
                "net force on a vertebra, model (N)",
                "quasi-static",
            ],
            &rows,
        ),
    );
}

// ---------------------------------------------------------------------------------------------
// Yoganandan et al. 2021 (secondary): T12–L1 forces under half-sine pulses of equal ΔV

/// ΔV of the caudo-cephalad pulses (m/s): "about 12.5 m/s"; the sampled pulses of the secondary
/// source integrate to 12.48–12.76 m/s (see the document).
const YOGANANDAN_DELTA_V: f64 = 12.5;

/// T12–L1, the disc of the published force.
const T12_L1: usize = 19;

fn yoganandan() -> Vec<(f64, f64)> {
    published("yoganandan_2021_t12l1.csv")
        .iter()
        .map(|row| {
            (
                number(row, "pulse_duration_ms").expect("duration") * 1e-3,
                number(row, "peak_T12L1_kN").expect("force") * 1e3,
            )
        })
        .collect()
}

#[test]
fn yoganandan_t12_l1_forces() {
    let people = occupants();
    let mut seats = Vec::new();
    let mut sizes = Vec::new();
    for (duration, force) in yoganandan() {
        let pulse = half_sine(YOGANANDAN_DELTA_V, duration);
        let stop = duration + AFTER_PULSE;
        let peak_of =
            |occupant: &Occupant, seat| run(occupant, seat, 0.0, &pulse, stop).disc_force[T12_L1];
        // By seat and occupant; the scaled 50th percentile (λ = 1) is the paper's subject.
        let by_size =
            [Seat::Rigid, CUSHION, CONTACT].map(|seat| people.each_ref().map(|p| peak_of(p, seat)));
        let [rigid, cushion, contact] = by_size.map(|forces| forces[1]);
        let seated =
            run(&mid_male(), Seat::Rigid, STANDARD_GRAVITY, &pulse, stop).disc_force[T12_L1];
        seats.push(vec![
            fixed(duration * 1e3, 0),
            g(pulse.peak_magnitude()),
            kn(force),
            kn(rigid),
            ratio(rigid, force),
            kn(seated),
            ratio(seated, force),
            kn(cushion),
            ratio(cushion, force),
            kn(contact),
            ratio(contact, force),
        ]);
        let mut row = vec![fixed(duration * 1e3, 0), kn(force)];
        for f in by_size.iter().flatten() {
            row.push(format!("{} ({})", kn(*f), ratio(*f, force)));
        }
        sizes.push(row);
    }
    check_table(
        "yoganandan-seats",
        &markdown(
            &[
                "pulse (ms)",
                "half-sine peak (g)",
                "published T12–L1 (kN)",
                "rigid seat (kN)",
                "ratio",
                "rigid, seated under 1 g (kN)",
                "ratio",
                "linear cushion (kN)",
                "ratio",
                "cushion with separation and bottoming (kN)",
                "ratio",
            ],
            &seats,
        ),
    );
    check_table(
        "yoganandan-occupants",
        &markdown(
            &[
                "pulse (ms)",
                "published (kN)",
                "rigid, 5th",
                "rigid, 50th",
                "rigid, 95th",
                "cushion, 5th",
                "cushion, 50th",
                "cushion, 95th",
                "contact cushion, 5th",
                "contact cushion, 50th",
                "contact cushion, 95th",
            ],
            &sizes,
        ),
    );
}

// ---------------------------------------------------------------------------------------------
// Van Toen et al. 2012: backward falls onto the buttocks

/// Impact velocity of the falls (m/s): not in the abstract; the value of the secondary source.
const FALL_SPEED: f64 = 3.5;

/// Time simulated after contact (s).
const FALL_DURATION: f64 = 0.15;

/// The skin (the linear cushion) in series with a floor of stiffness `floor` (N/m), at low
/// frequency: k = k_s k_f / (k_s + k_f), c = c_s (k_f / (k_s + k_f))².
fn skin_on_floor(floor: f64) -> Cushion {
    let skin = Cushion::VAN_TOEN_MEAN;
    let share = floor / (skin.stiffness + floor);
    Cushion {
        stiffness: skin.stiffness * share,
        damping: skin.damping * share * share,
    }
}

#[test]
fn van_toen_falls_onto_the_buttocks() {
    let rows = published("van_toen_2012_falls.csv");
    let l4_l5 = 23;
    let fall = |occupant: &Occupant, seat| {
        impact(occupant, seat, STANDARD_GRAVITY, FALL_SPEED, FALL_DURATION)
    };
    let mut floors = Vec::new();
    // The paper's rigid seat: the pelvis stops dead; and the skin alone on an unyielding floor.
    for (name, seat, contact) in [
        ("pelvis arrested (rigid seat, no skin)", Seat::Rigid, None),
        ("skin alone (floor unyielding)", CUSHION, Some(CONTACT)),
    ] {
        let peaks = fall(&mid_male(), seat);
        let support = match seat {
            Seat::Linear(c) => format!("{} / {}", kn(c.stiffness), kn(c.damping)),
            _ => "—".into(),
        };
        floors.push(vec![
            name.into(),
            "—".into(),
            support,
            "—".into(),
            kn(peaks.disc_force[l4_l5]),
            "—".into(),
            contact.map_or("—".into(), |c| kn(fall(&mid_male(), c).disc_force[l4_l5])),
            "—".into(),
        ]);
    }
    for row in &rows {
        let floor = number(row, "floor_stiffness_N_per_m").expect("floor stiffness");
        let published = number(row, "peak_L4L5_kN").expect("L4/L5 force") * 1e3;
        let cushion = skin_on_floor(floor);
        let peaks = fall(&mid_male(), Seat::Linear(cushion));
        let contact = fall(&mid_male(), Seat::Contact(cushion)).disc_force[l4_l5];
        floors.push(vec![
            row["floor"].clone(),
            kn(floor),
            format!("{} / {}", kn(cushion.stiffness), kn(cushion.damping)),
            kn(published),
            kn(peaks.disc_force[l4_l5]),
            ratio(peaks.disc_force[l4_l5], published),
            kn(contact),
            ratio(contact, published),
        ]);
    }
    check_table(
        "van-toen-floors",
        &markdown(
            &[
                "floor",
                "floor k (kN/m)",
                "support in the model, k (kN/m) / c (kN·s/m)",
                "published L4–L5 (kN)",
                "model L4–L5 (kN)",
                "ratio",
                "with separation and bottoming (kN)",
                "ratio",
            ],
            &floors,
        ),
    );

    // The soft floor's gradient down the column.
    let soft = rows
        .iter()
        .find(|r| r["floor"] == "soft")
        .expect("a soft floor");
    let peaks = fall(
        &mid_male(),
        Seat::Linear(skin_on_floor(
            number(soft, "floor_stiffness_N_per_m").expect("k"),
        )),
    );
    let gradient: Vec<Vec<String>> = [
        ("ground (seat force)", "peak_ground_kN", None),
        ("L5–S1", "peak_L5S1_kN", Some(24)),
        ("L4–L5", "peak_L4L5_kN", Some(23)),
        ("L3–L4", "peak_L3L4_kN", Some(22)),
    ]
    .iter()
    .map(|(name, column, disc)| {
        let published = number(soft, column).expect("published") * 1e3;
        let model = disc.map_or(peaks.seat_force, |j| peaks.disc_force[j]);
        vec![
            name.to_string(),
            kn(published),
            kn(model),
            ratio(model, published),
        ]
    })
    .collect();
    check_table(
        "van-toen-gradient",
        &markdown(
            &["level", "published (kN)", "model (kN)", "ratio"],
            &gradient,
        ),
    );

    // Occupants, on the soft and the rigid floor.
    let people = occupants();
    let sizes: Vec<Vec<String>> = rows
        .iter()
        .filter(|r| r["floor"] == "soft" || r["floor"] == "rigid")
        .map(|row| {
            let floor = number(row, "floor_stiffness_N_per_m").expect("k");
            let published = number(row, "peak_L4L5_kN").expect("L4/L5 force") * 1e3;
            let mut cells = vec![row["floor"].clone(), kn(published)];
            for seat in [Seat::Linear, Seat::Contact].map(|s| s(skin_on_floor(floor))) {
                for p in &people {
                    let f = fall(p, seat).disc_force[l4_l5];
                    cells.push(format!("{} ({})", kn(f), ratio(f, published)));
                }
            }
            cells
        })
        .collect();
    check_table(
        "van-toen-occupants",
        &markdown(
            &[
                "floor",
                "published L4–L5 (kN)",
                "5th",
                "50th",
                "95th",
                "contact, 5th",
                "contact, 50th",
                "contact, 95th",
            ],
            &sizes,
        ),
    );
}

// ---------------------------------------------------------------------------------------------
// Rupp et al. 2021: whole-body PMHS, seat pulses by velocity and time to peak

fn rupp_pulses() -> Vec<(String, f64, f64, String)> {
    published("rupp_2021_pmhs.csv")
        .iter()
        .map(|row| {
            (
                row["condition"].clone(),
                number(row, "seat_dv_m_per_s").expect("ΔV"),
                number(row, "seat_ttp_ms").expect("TTP") * 1e-3,
                row["seat_cushion"].clone(),
            )
        })
        .collect()
}

#[test]
fn rupp_whole_body_seat_pulses() {
    let people = occupants();
    let mut rows = Vec::new();
    let mut sizes = Vec::new();
    for (condition, dv, ttp, cushion_stated) in rupp_pulses() {
        let pulse = half_sine(dv, ttp);
        let stop = ttp + AFTER_PULSE;
        // By seat and occupant; the scaled 50th percentile (λ = 1) is the paper's subject.
        let by_size = [Seat::Rigid, CUSHION, CONTACT]
            .map(|seat| people.each_ref().map(|p| run(p, seat, 0.0, &pulse, stop)));
        let [rigid, soft, contact] = [&by_size[0][1], &by_size[1][1], &by_size[2][1]];
        let top = |p: &Peaks| {
            let j = p.risk_ranking()[0];
            format!("{} {}", disc_label(j), fixed(p.risk[j], 2))
        };
        rows.push(vec![
            condition.clone(),
            fixed(dv, 1),
            fixed(ttp * 1e3, 1),
            cushion_stated,
            g(pulse.peak_magnitude()),
            fixed(rigid.dri_max, 1),
            fixed(100.0 * spinal_injury_probability(rigid.dri_max), 0),
            kn(rigid.disc_force[24]),
            top(rigid),
            kn(soft.disc_force[24]),
            top(soft),
            kn(contact.disc_force[24]),
            top(contact),
        ]);
        let mut cells = vec![condition];
        cells.extend(by_size.iter().flatten().map(top));
        sizes.push(cells);
    }
    check_table(
        "rupp",
        &markdown(
            &[
                "condition",
                "seat ΔV (m/s)",
                "time to peak (ms)",
                "cushion in the test",
                "half-sine peak (g)",
                "DRI",
                "P(spinal injury) from DRI (%)",
                "rigid: L5–S1 (kN)",
                "rigid: highest risk",
                "cushion: L5–S1 (kN)",
                "cushion: highest risk",
                "contact cushion: L5–S1 (kN)",
                "contact cushion: highest risk",
            ],
            &rows,
        ),
    );
    check_table(
        "rupp-occupants",
        &markdown(
            &[
                "condition",
                "rigid, 5th",
                "rigid, 50th",
                "rigid, 95th",
                "cushion, 5th",
                "cushion, 50th",
                "cushion, 95th",
                "contact cushion, 5th",
                "contact cushion, 50th",
                "contact cushion, 95th",
            ],
            &sizes,
        ),
    );
}

// ---------------------------------------------------------------------------------------------
// 14 CFR 25.562(b)(1): the certification triangle

/// The triangle: rise to the peak at the time to peak, fall back to zero at the time that
/// gives ΔV; (peak, rise, fall) in (m/s², s, s).
fn far_triangle() -> (Pulse, f64, f64, f64, f64) {
    let rows = published("far_25_562_pulse.csv");
    let row = &rows[0];
    let dv = number(row, "delta_v_m_per_s").expect("ΔV");
    assert!(
        (dv - number(row, "delta_v_ft_per_s").expect("ΔV") * 0.3048).abs() < 1e-9,
        "35 ft/s is 10.668 m/s"
    );
    let peak = number(row, "peak_g_min").expect("peak") * STANDARD_GRAVITY;
    let rise = number(row, "time_to_peak_s_max").expect("rise");
    let end = 2.0 * dv / peak;
    let pulse = Pulse::table(vec![0.0, rise, end], vec![0.0, peak, 0.0]).expect("a triangle");
    assert!((delta_v(&pulse) - dv).abs() < 1e-12);
    let pitch = number(row, "pitch_deg").expect("pitch");
    (pulse, peak, rise, end, pitch)
}

#[test]
fn far_25_562_triangle() {
    let (pulse, peak, rise, end, pitch) = far_triangle();
    let stop = 0.3;
    let along_spine = pitch.to_radians().cos();
    let reference = run(&mid_male(), Seat::Rigid, 0.0, &pulse, stop);
    check_table(
        "far-pulse",
        &markdown(
            &[
                "peak (g)",
                "rise (ms)",
                "fall (ms)",
                "ΔV (m/s)",
                "DRI",
                "P(spinal injury) (%)",
                "DRI × cos 30°",
            ],
            &[vec![
                g(peak),
                fixed(rise * 1e3, 1),
                fixed((end - rise) * 1e3, 1),
                fixed(delta_v(&pulse), 3),
                fixed(reference.dri_max, 2),
                fixed(100.0 * spinal_injury_probability(reference.dri_max), 1),
                fixed(reference.dri_max * along_spine, 2),
            ]],
        ),
    );
    let mut rows = Vec::new();
    for (seat_name, seat) in [
        ("rigid", Seat::Rigid),
        ("linear cushion", CUSHION),
        ("cushion with separation and bottoming", CONTACT),
    ] {
        for p in &occupants() {
            let peaks = run(p, seat, 0.0, &pulse, stop);
            let load = peaks.disc_force[24];
            let top = peaks.risk_ranking()[0];
            rows.push(vec![
                seat_name.into(),
                p.label.into(),
                kn(load),
                ratio(load, LUMBAR_LOAD_LIMIT),
                ratio(load * along_spine, LUMBAR_LOAD_LIMIT),
                format!("{} {}", disc_label(top), fixed(peaks.risk[top], 2)),
            ]);
        }
    }
    check_table(
        "far",
        &markdown(
            &[
                "seat",
                "occupant",
                "L5–S1 (kN)",
                "over 6.672 kN",
                "× cos 30° over 6.672 kN",
                "highest risk",
            ],
            &rows,
        ),
    );
}

// ---------------------------------------------------------------------------------------------
// Per-level risk ranking against the field distribution of fractures

#[test]
fn risk_ranking_against_field_fractures() {
    let (ramp, t_c, _) = paper_ramp();
    let mut cases: Vec<(String, Peaks, Peaks)> = Vec::new();
    let both = |pulse: &Pulse, stop: f64| {
        (
            run(&mid_male(), Seat::Rigid, 0.0, pulse, stop),
            run(&mid_male(), CUSHION, 0.0, pulse, stop),
        )
    };
    let (r, c) = both(&ramp, 2.0 * t_c);
    cases.push(("paper's ramp (19.6 g, 250 ms)".into(), r, c));
    for (duration, _) in yoganandan()
        .into_iter()
        .filter(|(d, _)| [0.05, 0.2].iter().any(|x| (d - x).abs() < 1e-9))
    {
        let pulse = half_sine(YOGANANDAN_DELTA_V, duration);
        let (r, c) = both(&pulse, duration + AFTER_PULSE);
        cases.push((
            format!(
                "half-sine 12.5 m/s, {} ms (Yoganandan)",
                fixed(duration * 1e3, 0)
            ),
            r,
            c,
        ));
    }
    let (condition, dv, ttp, _) = rupp_pulses().remove(0);
    let (r, c) = both(&half_sine(dv, ttp), ttp + AFTER_PULSE);
    cases.push((format!("Rupp condition {condition}"), r, c));
    let (far, ..) = far_triangle();
    let (r, c) = both(&far, 0.3);
    cases.push(("14 CFR 25.562 triangle".into(), r, c));
    let fall = impact(
        &mid_male(),
        Seat::Linear(skin_on_floor(400e3)),
        STANDARD_GRAVITY,
        FALL_SPEED,
        FALL_DURATION,
    );

    let mut rows = Vec::new();
    let mut regions = Vec::new();
    let region_max = |p: &Peaks| {
        let mut best = [0.0f64; 3];
        for j in 0..DISC_COUNT {
            let v = weaker_vertebra(j).expect("a disc");
            let r = match region(v) {
                "cervical" => 0,
                "thoracic" => 1,
                _ => 2,
            };
            best[r] = best[r].max(p.risk[j]);
        }
        best
    };
    let mut add = |name: &str, seat: &str, p: &Peaks| {
        let top = p.risk_ranking()[0];
        rows.push(vec![
            name.into(),
            seat.into(),
            disc_label(p.most_loaded_disc()),
            level_label(top),
            fixed(p.risk[top], 2),
            top_levels(p, 5),
            top_regions(p, 5),
        ]);
        let best = region_max(p);
        regions.push(vec![
            name.into(),
            seat.into(),
            fixed(best[0], 2),
            fixed(best[1], 2),
            fixed(best[2], 2),
        ]);
    };
    for (name, rigid, cushion) in &cases {
        add(name, "rigid", rigid);
        add(name, "cushion", cushion);
    }
    add("fall at 3.5 m/s, rigid floor (Van Toen)", "skin", &fall);
    check_table(
        "risk-ranking",
        &markdown(
            &[
                "pulse",
                "seat",
                "most loaded disc",
                "highest-risk level (rated by)",
                "risk",
                "top 5 levels by risk",
                "top 5: C/T/L",
            ],
            &rows,
        ),
    );
    for row in published("field_fractures.csv") {
        regions.push(vec![
            format!(
                "field: {} ({} fractures)",
                row["population"].replace('_', " "),
                row["fractures"]
            ),
            "—".into(),
            format!("{} %", row["cervical_pct"]),
            format!("{} %", row["thoracic_pct"]),
            format!("{} %", row["lumbar_pct"]),
        ]);
    }
    check_table(
        "risk-regions",
        &markdown(
            &[
                "pulse",
                "seat",
                "largest risk, cervical",
                "thoracic",
                "lumbar",
            ],
            &regions,
        ),
    );
}

// ---------------------------------------------------------------------------------------------
// Closed-form DRI checks

/// The closed form, independent of the core: ω = 52.9 rad/s, ζ = 0.224, g = 9.80665 m/s².
const OMEGA: f64 = 52.9;
const ZETA: f64 = 0.224;
const G0: f64 = 9.80665;

/// DRI per m/s of an impulse: the peak of δ = (ΔV/ω_d) e^{−ζωt} sin ω_d t is reached at
/// ω_d t = arccos ζ and is (ΔV/ω) exp(−ζ arccos ζ / √(1 − ζ²)); DRI = ω² δ / g.
fn impulse_dri_per_delta_v() -> f64 {
    OMEGA / G0 * (-ZETA * ZETA.acos() / (1.0 - ZETA * ZETA).sqrt()).exp()
}

/// The largest DRI of the core's DRI model from rest under `segments` (duration, start and end
/// acceleration, linear in between), then `rest` seconds at `level` in steps of 1 ms; with the
/// final state.
fn core_dri(segments: &[(f64, f64, f64)], rest: f64, level: f64) -> (f64, [f64; 2]) {
    let mut model = DriModel::default();
    let mut state = [0.0; 2];
    let mut peak = 0.0f64;
    for &(h, a_start, a_end) in segments {
        peak = peak.max(model.advance(&mut state, h, a_start, a_end));
    }
    for _ in 0..(rest / 1e-3).round() as usize {
        peak = peak.max(model.advance(&mut state, 1e-3, level, level));
    }
    (peak, state)
}

#[test]
fn dri_short_pulse_limit() {
    assert_eq!(
        (DRI_OMEGA, DRI_ZETA),
        (OMEGA, ZETA),
        "the standard DRI model"
    );
    let c = impulse_dri_per_delta_v();
    assert!((c - 3.95996).abs() < 5e-6, "c = {c:?}");
    let dv = 3.0;
    let mut rows = Vec::new();
    for shape in ["rectangle", "half-sine"] {
        for duration in [1e-3, 2e-3, 5e-3, 10e-3] {
            // The pulse, linear between samples: a rectangle as one step at constant
            // acceleration (its jumps fall on step ends), a half-sine as 200 segments.
            let (segments, variance) = if shape == "rectangle" {
                let a = dv / duration;
                (vec![(duration, a, a)], duration * duration / 12.0)
            } else {
                let Pulse::Table { time, acceleration } = half_sine_fine(dv, duration) else {
                    unreachable!()
                };
                // Variance of the density (π/2T) sin(πs/T) on [0, T]: E[s²] − (T/2)² =
                // T²(1/2 − 2/π²) − T²/4 = T²(1/4 − 2/π²).
                let pi2 = std::f64::consts::PI.powi(2);
                let segments: Vec<_> = (1..time.len())
                    .map(|k| (time[k] - time[k - 1], acceleration[k - 1], acceleration[k]))
                    .collect();
                (segments, duration * duration * (0.25 - 2.0 / pi2))
            };
            let applied: f64 = segments.iter().map(|(h, a0, a1)| 0.5 * (a0 + a1) * h).sum();
            let (dri, _) = core_dri(&segments, 0.2, 0.0);
            let closed = c * applied;
            // The response after the pulse is the impulse response convolved with it: expanded
            // about the pulse's centroid, the peak falls by ω²μ₂/2 to second order (μ₂ the
            // pulse's variance in time; the odd term vanishes for a symmetric pulse).
            let second_order = 1.0 - OMEGA * OMEGA * variance / 2.0;
            let r = dri / closed;
            // Within the second-order estimate to a tenth of the deviation it predicts, and so
            // within 1.2 % of the limit up to 10 ms.
            let deviation = 1.0 - second_order;
            assert!(
                (r - second_order).abs() <= 0.1 * deviation,
                "{shape} {duration:?} s: ratio {r:?}, second order {second_order:?}"
            );
            assert!((r - 1.0).abs() <= 0.012, "{shape} {duration:?} s: {r:?}");
            rows.push(vec![
                shape.into(),
                fixed(duration * 1e3, 0),
                fixed(applied, 3),
                fixed(dri, 3),
                fixed(closed, 3),
                fixed(r, 4),
                fixed(second_order, 4),
            ]);
        }
    }
    check_table(
        "dri-short",
        &markdown(
            &[
                "shape",
                "duration (ms)",
                "ΔV (m/s)",
                "DRI, core",
                "3.95996 · ΔV",
                "ratio",
                "1 − ω²μ₂/2",
            ],
            &rows,
        ),
    );
}

/// A half-sine of 200 segments whose piecewise-linear integral is `delta_v`.
fn half_sine_fine(delta_v: f64, duration: f64) -> Pulse {
    let n = 200;
    let shape: Vec<f64> = (0..=n)
        .map(|i| (std::f64::consts::PI * i as f64 / n as f64).sin())
        .collect();
    let dt = duration / n as f64;
    let amplitude = delta_v / (shape.iter().sum::<f64>() * dt);
    Pulse::table(
        (0..=n).map(|i| i as f64 * dt).collect(),
        shape.iter().map(|s| amplitude * s).collect(),
    )
    .expect("a valid pulse")
}

#[test]
fn dri_static_limit() {
    let mut rows = Vec::new();
    for (rise, level_g) in [(0.25, 10.0), (0.5, 10.0), (1.0, 10.0), (2.0, 15.0)] {
        let a = level_g * G0;
        let hold = 3.0;
        let (dri_max, state) = core_dri(&[(rise, 0.0, a)], hold, a);
        let at_end = dri_of(state[0]);
        let static_limit = a / G0;
        // The static limit: δ = a/ω², DRI = a/g, reached once the transient has decayed
        // (e^{−ζω·3 s} ≈ 4e-16).
        assert!(
            (at_end / static_limit - 1.0).abs() < 1e-9,
            "rise {rise:?} s: {at_end:?} against {static_limit:?}"
        );
        // A ramp of rise time T_r overshoots the static value by at most 2/(ωT_r) undamped
        // (the ramp-and-hold shock spectrum, 1 + |sin(ωT_r/2)|/(ωT_r/2)); damping lowers it.
        let bound = 1.0 + 2.0 / (OMEGA * rise);
        assert!(
            dri_max >= at_end && dri_max / static_limit <= bound,
            "rise {rise:?} s: DRI_max {dri_max:?}, bound {bound:?}"
        );
        rows.push(vec![
            fixed(rise * 1e3, 0),
            fixed(level_g, 1),
            fixed(static_limit, 3),
            format!("{:.9}", at_end),
            fixed(dri_max, 4),
            fixed(dri_max / static_limit, 4),
            fixed(bound, 4),
        ]);
    }
    check_table(
        "dri-static",
        &markdown(
            &[
                "rise (ms)",
                "hold level (g)",
                "a/g",
                "DRI after 3 s hold, core",
                "DRI_max, core",
                "DRI_max / (a/g)",
                "undamped bound 1 + 2/(ωT_r)",
            ],
            &rows,
        ),
    );
}

/// The frequency response against the measured resonance of seated people (section 9): where
/// the apparent mass peaks, on the rigid seat and the linear cushion, for the three occupants,
/// against the resonance frequencies `validation/seated_vibration_resonance.csv` holds as
/// verified (Fairley & Griffin 1989: about 6 Hz at 0.25 m/s² r.m.s., 4 Hz at 2.0 m/s²).
#[test]
fn frequency_response_against_seated_people() {
    use spine_ejection::frequency::{self, phase_degrees};
    let measured: Vec<f64> = published("seated_vibration_resonance.csv")
        .iter()
        .filter(|row| row["quantity"] == "apparent_mass_resonance" && row["status"] == "verified")
        .map(|row| number(row, "frequency_hz").expect("a resonance frequency"))
        .collect();
    assert_eq!(measured.len(), 2, "{measured:?}");
    let highest = measured.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let lowest = measured.iter().copied().fold(f64::INFINITY, f64::min);
    let grid = frequency::evenly_spaced(0.5, 30.0, 0.01).unwrap();
    let mut rows = Vec::new();
    let mut peaks = Vec::new();
    for seat in [Seat::Rigid, CUSHION] {
        for occupant in occupants() {
            let model = support::model(&occupant, seat, 0.0);
            let static_mass = frequency::static_apparent_mass(&model).unwrap();
            let responses = frequency::frequency_response(&model, &grid).unwrap();
            let peak_of = |value: &dyn Fn(&frequency::Response) -> f64| {
                responses
                    .iter()
                    .max_by(|a, b| value(a).total_cmp(&value(b)))
                    .copied()
                    .unwrap()
            };
            let m_peak = peak_of(&|r| r.apparent_mass.norm());
            let t_peak = peak_of(&|r| r.transmissibility.norm());
            let first_mode = model.modes();
            peaks.push((seat, occupant.label, m_peak.frequency_hz));
            rows.push(vec![
                match seat {
                    Seat::Rigid => "rigid".to_string(),
                    _ => "linear cushion".to_string(),
                },
                occupant.label.to_string(),
                fixed(static_mass, 2),
                fixed(first_mode.frequencies_hz[0], 2),
                fixed(first_mode.damping_ratios[0], 3),
                fixed(m_peak.frequency_hz, 2),
                fixed(m_peak.apparent_mass.norm() / static_mass, 3),
                fixed(phase_degrees(m_peak.apparent_mass), 1),
                fixed(t_peak.frequency_hz, 2),
                fixed(t_peak.transmissibility.norm(), 3),
                fixed(m_peak.frequency_hz / highest, 2),
                fixed(m_peak.frequency_hz / lowest, 2),
            ]);
        }
    }
    // The claims of section 9. On the rigid seat every occupant's apparent mass peaks at least
    // 1.35 times the highest resonance frequency measured in seated people (6 Hz, at the
    // lowest vibration magnitude); on the linear cushion none peaks inside the measured band,
    // the 95th-percentile man reaching its top edge. Every peak is at least 1.5 times the 4 Hz
    // measured at 2.0 m/s² r.m.s.
    for &(seat, label, f) in &peaks {
        let bound = match seat {
            Seat::Rigid => 1.35 * highest,
            _ => highest - 0.01,
        };
        assert!(
            f >= bound,
            "{label} {seat:?}: peak at {f} Hz, below {bound} Hz"
        );
        assert!(f >= 1.5 * lowest, "{label} {seat:?}: peak at {f} Hz");
    }
    check_table(
        "frequency-response",
        &markdown(
            &[
                "seat",
                "occupant",
                "M(0) (kg)",
                "first mode (Hz)",
                "ζ₁",
                "peak of abs M (Hz)",
                "abs M / M(0) at peak",
                "phase of M at peak (deg)",
                "peak of abs T (Hz)",
                "abs T at peak",
                "peak / 6 Hz",
                "peak / 4 Hz",
            ],
            &rows,
        ),
    );
}
