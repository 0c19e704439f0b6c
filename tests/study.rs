//! Design studies: spec parsing and refusals, grid and Monte Carlo expansion, results independent
//! of threads and partitions and equal to the core's own simulation, occupant scaling, injury
//! measures and the summary's statistics.

use std::path::Path;
use std::sync::atomic::AtomicBool;

use spine_ejection::model::{Bottoming, ContactLaw};
use spine_ejection::study::injury::{
    Injury, LUMBAR_LOAD_LIMIT, dri_at_half_risk, spinal_injury_probability,
};
use spine_ejection::study::occupant::{self, PAPER_BODY_MASS, PERCENTILES};
use spine_ejection::study::spec::{Level, Spec};
use spine_ejection::study::summary::{Proportion, spearman, summarise};
use spine_ejection::study::{Column, Study};
use spine_ejection::{
    Cushion, ModelOptions, Pulse, Quantity, Solver, SpineModel, Subject, simulate,
};

fn spec(text: &str) -> Result<Spec, String> {
    Spec::from_toml_str(text, Path::new(".")).map_err(|e| e.to_string())
}

fn refused(text: &str, words: &[&str]) {
    let message = spec(text).expect_err("the spec is refused");
    for w in words {
        assert!(message.contains(w), "`{w}` not in: {message}");
    }
}

fn run_all(study: &Study) -> Vec<Vec<f64>> {
    study
        .run_range(0..study.run_count(), &AtomicBool::new(false), &|| {})
        .unwrap()
}

fn column(study: &Study, name: &str) -> usize {
    study
        .columns()
        .iter()
        .position(|c| c.name == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

#[test]
fn refusals_name_the_key() {
    refused("runs = \"grid\"\nsped = 1\n", &["`sped`", "unknown key"]);
    refused(
        "runs = \"grid\"\n[factors]\n\"L6_S1.k\" = [1e6]\n",
        &["`L6_S1.k`", "unknown factor"],
    );
    refused(
        "runs = \"grid\"\n[factors]\n\"L5_S1.k\" = [-1.0]\n",
        &["`L5_S1.k`", "outside"],
    );
    refused(
        "runs = \"grid\"\n[factors]\n\"Head.m\" = [\"heavy\"]\n",
        &["`Head.m`", "number"],
    );
    refused(
        "runs = \"grid\"\n[factors]\ncushion = [1]\n",
        &["`cushion`", "true or false"],
    );
    refused(
        "runs = \"grid\"\n[factors]\nalpha = []\n",
        &["`alpha`", "empty"],
    );
    refused(
        "runs = \"grid\"\n[factors]\nbeta = { normal = [0.002, 0.001] }\n",
        &["`beta`", "monte-carlo"],
    );
    refused(
        "runs = \"monte-carlo\"\nsamples = 10\nseed = 1\n[factors]\nbeta = { gamma = [1, 2] }\n",
        &["`beta`", "unknown distribution"],
    );
    refused(
        "runs = \"monte-carlo\"\nsamples = 10\nseed = 1\n[factors]\nalpha = { normal = [10, -1] }\n",
        &["`alpha`", "sd > 0"],
    );
    refused("runs = \"monte-carlo\"\nsamples = 10\n", &["`seed`"]);
    refused("runs = \"grid\"\nsamples = 10\n", &["`samples`"]);
    refused("runs = \"sobol\"\n", &["`runs`"]);
    refused("stop_time = 0.5\n", &["`runs`", "missing"]);
    refused(
        "runs = \"grid\"\nstop_time = 0.5\nstep = 0.3\n",
        &["`stop_time`", "whole number"],
    );
    refused(
        "runs = \"grid\"\n[factors]\ncritical_time = [0.2]\nspeed = [200]\ntail_distance = [10]\n",
        &["conflicts", "`critical_time`"],
    );
    refused(
        "runs = \"grid\"\n[factors]\nspeed = [200]\n",
        &["`speed`", "`tail_distance`"],
    );
    refused(
        "runs = \"grid\"\n[factors]\n\"newmark.step\" = [1e-4]\n",
        &["`newmark.step`", "newmark"],
    );
    refused(
        "runs = \"grid\"\n[factors]\n\"occupant.percentile\" = [30]\n",
        &["`occupant.percentile`", "5", "95"],
    );
    refused(
        "runs = \"grid\"\n[factors]\n\"occupant.mass\" = [300]\n",
        &["`occupant.mass`", "outside"],
    );
    refused(
        "runs = \"grid\"\n[factors]\n\"pulse.scale\" = [2]\n",
        &["`pulse.scale`", "`pulse.file`"],
    );
    refused("runs = \"grid\"\nsolver = \"rk4\"\n", &["`solver`"]);
}

#[test]
fn a_runtime_refusal_names_the_run() {
    // 6H/t_c² = 6·2/0.02² m/s² is far past ±500 g.
    let s = spec("runs = \"grid\"\n[factors]\ncritical_time = [0.25, 0.02]\ntail_height = [2.0]\n")
        .unwrap();
    let study = Study::new(s).unwrap();
    let e = study
        .run_range(0..2, &AtomicBool::new(false), &|| {})
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("run 1") && e.contains("peak seat acceleration"),
        "{e}"
    );
}

#[test]
fn unquoted_dotted_keys_are_factor_names() {
    let s = spec("runs = \"grid\"\n[factors]\ncushion.k = [1e5, 2e5]\nL5_S1.k = [1e6]\n").unwrap();
    let names: Vec<&str> = s.factors.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["cushion.k", "L5_S1.k"]);
}

#[test]
fn a_grid_is_the_full_factorial_last_factor_fastest() {
    let s = spec(
        "runs = \"grid\"\n[factors]\ncritical_time = [0.2, 0.25, 0.3]\ntail_height = [1.5, 2.0]\ncushion = [false, true]\n",
    )
    .unwrap();
    assert_eq!(s.run_count(), 12);
    let mut seen = Vec::new();
    for run in 0..12 {
        let l = s.levels_of_run(run).unwrap();
        let t = [0.2, 0.25, 0.3][run / 4];
        let h = [1.5, 2.0][(run / 2) % 2];
        let c = run % 2 == 1;
        assert_eq!(l, vec![Level::Number(t), Level::Number(h), Level::Bool(c)]);
        seen.push(l);
    }
    seen.dedup();
    assert_eq!(seen.len(), 12);
}

#[test]
fn monte_carlo_draws_depend_on_seed_and_run_only_and_follow_their_distribution() {
    let text = "runs = \"monte-carlo\"\nsamples = 4000\nseed = 7\n[factors]\n\
                critical_time = { uniform = [0.2, 0.3] }\n\"L5_S1.k\" = { normal = [1.47e6, 0.15e6] }\n\
                alpha = { lognormal = [3.0, 0.2] }\n\"occupant.percentile\" = [5, 50, 95]\n";
    let s = spec(text).unwrap();
    let draws: Vec<Vec<f64>> = (0..4000)
        .map(|r| {
            s.levels_of_run(r)
                .unwrap()
                .iter()
                .map(Level::as_f64)
                .collect()
        })
        .collect();
    // Any order of drawing gives each run the same values.
    for r in [3999, 17, 0, 2500] {
        let again: Vec<f64> = s
            .levels_of_run(r)
            .unwrap()
            .iter()
            .map(Level::as_f64)
            .collect();
        assert_eq!(again, draws[r]);
    }
    let other = spec(&text.replace("seed = 7", "seed = 8")).unwrap();
    assert_ne!(other.levels_of_run(0).unwrap(), s.levels_of_run(0).unwrap());
    let n = draws.len() as f64;
    let mean = |k: usize| draws.iter().map(|d| d[k]).sum::<f64>() / n;
    let sd = |k: usize| {
        let m = mean(k);
        (draws.iter().map(|d| (d[k] - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    };
    assert!(draws.iter().all(|d| (0.2..=0.3).contains(&d[0])));
    // Sample moments within 4 standard errors of the distributions'.
    assert!((mean(0) - 0.25).abs() < 4.0 * 0.1 / 12f64.sqrt() / n.sqrt());
    assert!((mean(1) - 1.47e6).abs() < 4.0 * 0.15e6 / n.sqrt());
    assert!((sd(1) / 0.15e6 - 1.0).abs() < 4.0 / (2.0 * n).sqrt());
    let log_mean = draws.iter().map(|d| d[2].ln()).sum::<f64>() / n;
    assert!((log_mean - 3.0).abs() < 4.0 * 0.2 / n.sqrt());
    for p in [5.0, 50.0, 95.0] {
        let share = draws.iter().filter(|d| d[3] == p).count() as f64 / n;
        assert!(
            (share - 1.0 / 3.0).abs() < 4.0 * (2.0f64 / 9.0 / n).sqrt(),
            "{p}: {share}"
        );
    }
}

#[test]
fn a_normal_is_truncated_to_the_valid_range() {
    // Mean 1 kg, sd 1 kg: a third of the raw draws would be below the 0.05 kg floor.
    let s = spec("runs = \"monte-carlo\"\nsamples = 500\nseed = 1\n[factors]\n\"L1.m\" = { normal = [1.0, 1.0] }\n").unwrap();
    for r in 0..500 {
        let x = s.levels_of_run(r).unwrap()[0].as_f64();
        assert!(x >= spine_ejection::limits::BODY_MASS.min, "{x}");
    }
}

const MIXED: &str = "runs = \"monte-carlo\"\nsamples = 24\nseed = 3\n[factors]\n\
    \"occupant.mass\" = { uniform = [50, 110] }\ntail_distance = { uniform = [8, 16] }\n\
    speed = { normal = [250, 30] }\ntail_height = [1.5, 2.0]\ncushion = [true, false]\n";

#[test]
fn results_do_not_depend_on_threads_or_partitions() {
    let study = Study::new(spec(MIXED).unwrap()).unwrap();
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
    };
    let one = pool(1).install(|| run_all(&study));
    let three = pool(3).install(|| run_all(&study));
    let cancel = AtomicBool::new(false);
    let mut parts = study.run_range(0..7, &cancel, &|| {}).unwrap();
    parts.extend(study.run_range(7..24, &cancel, &|| {}).unwrap());
    let bits =
        |rows: &[Vec<f64>]| -> Vec<u64> { rows.iter().flatten().map(|x| x.to_bits()).collect() };
    assert_eq!(one.len(), 24);
    assert_eq!(bits(&one), bits(&three));
    assert_eq!(bits(&one), bits(&parts));
    let run = column(&study, "run");
    assert!(one.iter().enumerate().all(|(i, r)| r[run] == i as f64));
}

/// The peaks of a study's run, column by column, are the extremes of the core's own simulated
/// history, bit for bit, with a cushion, gravity and a critical time that falls between output
/// samples.
#[test]
fn peaks_are_the_extremes_of_the_simulated_history() {
    let study = Study::new(
        spec(
            "runs = \"grid\"\nstop_time = 0.4\nstep = 1e-3\n[factors]\ncritical_time = [0.2374]\n\
              tail_height = [1.8]\ncushion = [true]\ngravity = [9.80665]\n",
        )
        .unwrap(),
    )
    .unwrap();
    let row = &run_all(&study)[0];
    let model = SpineModel::new(
        Subject::paper(),
        ModelOptions {
            cushion: Some(Cushion::VAN_TOEN_MEAN),
            gravity: 9.80665,
            ..Default::default()
        },
    )
    .unwrap();
    let pulse = Pulse::ramp(1.8, 0.2374).unwrap();
    let history = simulate(model, Solver::Exact, &pulse, 0.4, 1e-3).unwrap();
    for q in Quantity::all(true) {
        let values = history.outputs.iter().map(|o| o.get(q));
        let max = values.clone().fold(f64::NEG_INFINITY, f64::max);
        let min = values.fold(f64::INFINITY, f64::min);
        for (end, expected) in [("max", max), ("min", min)] {
            let got = row[column(&study, &format!("{}.{end}", q.name()))];
            assert_eq!(got.to_bits(), expected.to_bits(), "{}.{end}", q.name());
        }
    }
    let injury = Injury::assess(
        row[column(&study, "DRI_max.max")],
        row[column(&study, "L5_S1.force.max")],
    );
    for (name, value) in Injury::COLUMNS.iter().zip(injury.values()) {
        assert_eq!(row[column(&study, name)], value, "{name}");
    }
}

#[test]
fn occupant_scaling_keeps_damping_ratios_and_scales_frequencies_inversely_with_length() {
    let paper = Subject::paper();
    let reference = SpineModel::new(paper.clone(), ModelOptions::default())
        .unwrap()
        .modes();
    for target in [49.1, 101.3, 130.0] {
        let lambda = occupant::length_scale(PAPER_BODY_MASS, target).unwrap();
        let scaled = occupant::scale(&paper, PAPER_BODY_MASS, target).unwrap();
        let relative = |a: f64, b: f64| (a - b).abs() / b.abs();
        assert!(
            relative(
                scaled.total_mass(),
                paper.total_mass() * target / PAPER_BODY_MASS
            ) < 1e-14
        );
        let modes = SpineModel::new(scaled, ModelOptions::default())
            .unwrap()
            .modes();
        for i in 0..modes.frequencies_hz.len() {
            assert!(
                relative(
                    modes.frequencies_hz[i] * lambda,
                    reference.frequencies_hz[i]
                ) < 1e-9
            );
            assert!(relative(modes.damping_ratios[i], reference.damping_ratios[i]) < 1e-9);
        }
    }
    // The 50th-percentile male is the paper's subject itself.
    let mid = PERCENTILES.iter().find(|p| p.percentile == 50.0).unwrap();
    assert_eq!(
        occupant::scale(&paper, PAPER_BODY_MASS, mid.body_mass).unwrap(),
        paper
    );
}

/// Under a pulse much longer than every natural period the spine follows the seat
/// quasi-statically: each disc carries the weight above it, so the L5-S1 force scales with the
/// occupant's mass (λ³) while its compression scales as λ³/λ = λ².
#[test]
fn a_heavier_occupant_loads_the_lumbar_disc_in_proportion_to_mass() {
    let text = "runs = \"grid\"\nstop_time = 4.0\nstep = 1e-3\n[factors]\n\
                \"occupant.percentile\" = [5, 50, 95]\ncritical_time = [4.0]\ntail_height = [0.5]\n";
    let study = Study::new(spec(text).unwrap()).unwrap();
    let rows = run_all(&study);
    let force = column(&study, "L5_S1.force.max");
    let compression = column(&study, "L5_S1.compression.max");
    for (row, p) in rows.iter().zip(PERCENTILES) {
        let mass_ratio = p.body_mass / PAPER_BODY_MASS;
        let lambda = mass_ratio.cbrt();
        assert!(
            (row[force] / rows[1][force] / mass_ratio - 1.0).abs() < 2e-3,
            "{}",
            p.percentile
        );
        assert!(
            (row[compression] / rows[1][compression] / lambda.powi(2) - 1.0).abs() < 2e-3,
            "{}",
            p.percentile
        );
    }
}

#[test]
fn injury_measures_follow_their_criteria() {
    assert!((spinal_injury_probability(18.0) - 0.05).abs() < 1e-12);
    assert!((spinal_injury_probability(dri_at_half_risk()) - 0.5).abs() < 1e-15);
    assert_eq!(spinal_injury_probability(0.0), 0.0);
    let mut last = 0.0;
    for k in 1..60 {
        let p = spinal_injury_probability(k as f64);
        assert!(p >= last && p <= 1.0);
        last = p;
    }
    assert!((LUMBAR_LOAD_LIMIT - 6672.33).abs() < 0.01);
    let at = |dri, force| Injury::assess(dri, force);
    assert!(at(18.0, LUMBAR_LOAD_LIMIT).pass);
    assert!(at(18.01, 1000.0).dri_limit_exceeded && !at(18.01, 1000.0).pass);
    assert!(at(10.0, 6673.0).lumbar_limit_exceeded && !at(10.0, 6673.0).pass);
    assert_eq!(at(10.0, -50.0).lumbar_load, 0.0);
}

#[test]
fn wilson_interval_and_spearman_correlation() {
    // 0 of n: the upper bound is z²/(n + z²).
    let p = Proportion::wilson(0, 10);
    let z2 = 1.959_963_984_540_054f64.powi(2);
    assert_eq!(p.low, 0.0);
    assert!((p.high - z2 / (10.0 + z2)).abs() < 1e-12);
    // Symmetry: k of n and n − k of n mirror each other.
    let (a, b) = (Proportion::wilson(3, 20), Proportion::wilson(17, 20));
    assert!((a.low - (1.0 - b.high)).abs() < 1e-12 && (a.high - (1.0 - b.low)).abs() < 1e-12);
    let x: Vec<f64> = (0..50).map(|i| i as f64 * 0.1).collect();
    let monotone: Vec<f64> = x.iter().map(|v| v.exp()).collect();
    let reversed: Vec<f64> = x.iter().map(|v| -v.powi(3)).collect();
    assert!((spearman(&x, &monotone) - 1.0).abs() < 1e-12);
    assert!((spearman(&x, &reversed) + 1.0).abs() < 1e-12);
    // Ties get mean ranks: a two-level factor against a monotone response.
    let two: Vec<f64> = (0..50).map(|i| if i < 25 { 0.0 } else { 1.0 }).collect();
    let rho = spearman(&two, &x);
    assert!(
        (rho - 0.866_025_403_784_438_6 * (50.0f64 * 50.0 / (50.0 * 50.0 - 1.0)).sqrt()).abs()
            < 1e-3,
        "{rho}"
    );
}

#[test]
fn the_summary_ranks_the_critical_time_first_for_a_pulse_study() {
    let text = "runs = \"grid\"\n[factors]\ncritical_time = [0.18, 0.22, 0.26, 0.30]\ntail_height = [1.9, 2.0]\n";
    let study = Study::new(spec(text).unwrap()).unwrap();
    let rows = run_all(&study);
    let columns: Vec<Column> = study.columns().to_vec();
    let factors = vec!["critical_time".to_string(), "tail_height".to_string()];
    let summary = summarise(&columns, &factors, &rows);
    assert_eq!(summary.runs, 8);
    assert_eq!(summary.influence[0].factor, "critical_time");
    // A shorter ramp lifting the same height is harsher: DRI falls with t_c.
    assert!(summary.influence[0].rho_dri < -0.8);
    let exceeded = rows
        .iter()
        .filter(|r| r[column(&study, "DRI_max.max")] > 18.0)
        .count();
    assert_eq!(summary.dri_exceeded.count, exceeded);
}

#[test]
fn run_range_refuses_inverted_and_out_of_range_ranges() {
    let study = Study::new(spec(MIXED).unwrap()).unwrap();
    let cancel = AtomicBool::new(false);
    #[allow(clippy::reversed_empty_ranges)]
    for runs in [7..3, 0..25, 24..30, 30..40] {
        let e = study
            .run_range(runs.clone(), &cancel, &|| {})
            .expect_err("the range is refused, not clamped")
            .to_string();
        assert!(
            e.contains(&format!("{}..{}", runs.start, runs.end)) && e.contains("0..24"),
            "{e}"
        );
    }
    // The empty range at the end, and the whole study, are fine.
    assert!(study.run_range(24..24, &cancel, &|| {}).unwrap().is_empty());
    assert_eq!(study.run_range(20..24, &cancel, &|| {}).unwrap().len(), 4);
}

#[test]
fn simulate_samples_bounds_its_history_by_the_sample_count() {
    use spine_ejection::study::runner::{MAX_HISTORY_SAMPLES, simulate_samples};
    let n = MAX_HISTORY_SAMPLES + 1;
    let times: Vec<f64> = (0..n).map(|k| k as f64 * 1e-5).collect();
    let mut input = vec![0.0; n];
    // Past the bound the count alone is refused, before the samples are looked at.
    input[n - 1] = f64::NAN;
    let e = simulate_samples(&times, &input, &toml::Table::new(), Path::new("."))
        .expect_err("too many samples")
        .to_string();
    assert!(
        e.contains(&format!("{n} samples")) && e.contains("GB"),
        "{e}"
    );
    // Within it, a short run works.
    let (_, outputs) = simulate_samples(
        &times[..10],
        &input[..10],
        &toml::Table::new(),
        Path::new("."),
    )
    .unwrap();
    assert_eq!(outputs.len(), 10);
}

#[test]
fn refusals_print_numbers_in_their_shortest_form() {
    refused(
        "runs = \"grid\"\n[factors]\ncritical_time = [1e300]\n",
        &["`critical_time`", "1e300"],
    );
    refused(
        "runs = \"grid\"\nstep = 1e-300\n[factors]\ncritical_time = [0.25]\n",
        &["`stop_time`", "1e-300 s"],
    );
    let long = spec("runs = \"grid\"\n[factors]\ncritical_time = [1e300]\n").unwrap_err();
    assert!(!long.contains("0000000000"), "{long}");
    // A value of the wrong kind is shown as written, not in TOML's 301 digits.
    for (text, key) in [
        ("runs = 1e300\n", "`runs`"),
        ("runs = \"grid\"\nsolver = -1e300\n", "`solver`"),
        (
            "runs = \"grid\"\n[factors]\ncushion = [1e300]\n",
            "`cushion`",
        ),
        (
            "runs = \"monte-carlo\"\nsamples = 10\nseed = 1\n[factors]\nalpha = { uniform = [1e300, \"x\"] }\n",
            "`alpha`",
        ),
    ] {
        let message = spec(text).unwrap_err();
        assert!(
            message.contains(key) && message.contains("e300") && message.len() < 200,
            "{message}"
        );
    }
}

/// A factor that only a cushion uses turns the cushion on (`Parameter::implied_switches`): a
/// grid over the bottoming's stiffness alone runs two different cushions, with their columns,
/// and each row is the core's own simulation of that bottoming cushion.
#[test]
fn a_bottoming_factor_alone_runs_with_the_cushion() {
    let study = Study::new(
        spec(
            "runs = \"grid\"\nstop_time = 0.4\nstep = 1e-3\n[factors]\n\
             cushion.bottoming = [true]\ncushion.k_bottom = [1e6, 1e8]\n",
        )
        .unwrap(),
    )
    .unwrap();
    let rows = run_all(&study);
    let compression = column(&study, "cushion.compression.max");
    let force = column(&study, "L5_S1.force.max");
    assert_ne!(rows[0][force], rows[1][force]);
    for (row, k_bottom) in rows.iter().zip([1e6, 1e8]) {
        let model = SpineModel::new(
            Subject::paper(),
            ModelOptions {
                cushion: Some(Cushion::VAN_TOEN_MEAN),
                contact: ContactLaw {
                    separation: false,
                    bottoming: Some(Bottoming {
                        bottom_out: 0.03,
                        stiffness: k_bottom,
                    }),
                },
                ..Default::default()
            },
        )
        .unwrap();
        let history = simulate(
            model,
            Solver::Exact,
            &Pulse::ramp(2.0, 0.25).unwrap(),
            0.4,
            1e-3,
        )
        .unwrap();
        let expected = history
            .outputs
            .iter()
            .map(|o| o.get(Quantity::CushionCompression))
            .fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(row[compression], expected, "k_bottom = {k_bottom:?}");
    }
    // The bottoming's settings alone imply it, and the cushion.
    let implied = Study::new(
        spec(
            "runs = \"grid\"\nstop_time = 0.4\nstep = 1e-3\n[factors]\ncushion.k_bottom = [1e8]\n",
        )
        .unwrap(),
    )
    .unwrap();
    assert_eq!(
        run_all(&implied)[0][column(&implied, "cushion.compression.max")],
        rows[1][compression]
    );
}

/// A cushion factor with a level that turns its switch off would do nothing in those runs:
/// refused up front, naming both.
#[test]
fn a_cushion_factor_with_its_switch_off_is_refused_naming_both() {
    refused(
        "runs = \"grid\"\n[factors]\ncushion = [true, false]\n\"cushion.k_bottom\" = [1e6]\n",
        &["`cushion.k_bottom`", "`cushion = false`"],
    );
    refused(
        "runs = \"grid\"\n[factors]\ncushion = [false]\n\"cushion.separation\" = [true]\n",
        &["`cushion.separation`", "`cushion = false`"],
    );
    refused(
        "runs = \"grid\"\n[factors]\ncushion.bottoming = [false]\ncushion.bottom_out = [0.02]\n",
        &["`cushion.bottom_out`", "`cushion.bottoming = false`"],
    );
    // One parameter by two TOML keys would be two settings of it.
    refused(
        "runs = \"grid\"\n[factors]\n\"cushion.k\" = [1e5]\ncushion.k = [2e5]\n",
        &["`cushion.k`", "twice"],
    );
}

/// The backticked names of `text` between `<!-- {marker} -->` and `<!-- /{marker} -->`.
fn listed<'a>(text: &'a str, marker: &str) -> Vec<&'a str> {
    let open = format!("<!-- {marker} -->");
    let start = text.find(&open).expect("the opening marker") + open.len();
    let end = start + text[start..].find(&format!("<!-- /{marker} -->")).unwrap();
    text[start..end].split('`').skip(1).step_by(2).collect()
}

/// A column's output with its disc or body replaced by `<disc>` or `<body>`.
fn family(name: &str) -> String {
    use spine_ejection::levels::{BODY_NAMES, DISC_NAMES};
    match name.split_once('.') {
        Some((level, rest)) if DISC_NAMES.contains(&level) => format!("<disc>.{rest}"),
        Some((level, rest)) if BODY_NAMES.contains(&level) => format!("<body>.{rest}"),
        _ => name.to_string(),
    }
}

/// docs/studies.md lists a study's result columns as the table has them: the outputs' `.max`
/// and `.min` columns by family, in order, then the injury measures.
#[test]
fn the_documented_result_columns_are_the_studys() {
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/studies.md"))
            .unwrap();
    let study =
        Study::new(spec("runs = \"grid\"\n[factors]\ncushion = [true]\n").unwrap()).unwrap();
    let names: Vec<&str> = study.columns().iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names[..2], ["run", "cushion"]);
    let mut outputs: Vec<String> = Vec::new();
    for output in names[2..].iter().filter_map(|n| n.strip_suffix(".max")) {
        let family = family(output);
        if !outputs.contains(&family) {
            outputs.push(family);
        }
    }
    assert_eq!(listed(&doc, "outputs"), outputs);
    let injury: Vec<&str> = names
        .iter()
        .copied()
        .filter(|n| !n.ends_with(".max") && !n.ends_with(".min"))
        .skip(2)
        .collect();
    assert_eq!(listed(&doc, "injury"), injury);
    assert_eq!(
        names.len(),
        2 + 2 * Quantity::all(true).len() + injury.len()
    );
}

/// The README and Python's `simulate` give the sample cap the runner sets.
#[test]
fn the_documented_sample_cap_is_the_runners() {
    let digits = spine_ejection::study::runner::MAX_HISTORY_SAMPLES.to_string();
    let mut cap = String::new();
    for (k, digit) in digits.chars().enumerate() {
        if k > 0 && (digits.len() - k).is_multiple_of(3) {
            cap.push(',');
        }
        cap.push(digit);
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for (file, phrase) in [
        ("README.md", format!("than {cap} samples")),
        (
            "python/spine_ejection/__init__.py",
            format!("at most {cap} of them"),
        ),
    ] {
        let text = std::fs::read_to_string(root.join(file)).unwrap();
        assert!(text.contains(&phrase), "{file} does not say {phrase:?}");
    }
}
