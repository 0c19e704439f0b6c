//! The `eject` command, run as a user runs it: its table and its CSV against the library.

mod cli_support;

use cli_support::{scratch, stdout_of};

use std::path::Path;

use spine_ejection::model::STANDARD_GRAVITY;
use spine_ejection::pulse::AccelerationUnit;
use spine_ejection::subject::{BODY_NAMES, DISC_NAMES};
use spine_ejection::{
    Cushion, History, ModelOptions, Pulse, Quantity, Solver, SpineModel, Subject, simulate,
};

fn default_history() -> History {
    simulate(
        SpineModel::paper(),
        Solver::Exact,
        &Pulse::ramp(2.0, 0.25).unwrap(),
        0.5,
        1e-4,
    )
    .unwrap()
}

fn peak(history: &History, q: Quantity) -> f64 {
    history
        .outputs
        .iter()
        .map(|o| o.get(q))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The table row that starts with `name`, split into cells.
fn row<'a>(text: &'a str, name: &str) -> Vec<&'a str> {
    text.lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .find(|cells| cells.first() == Some(&name))
        .unwrap_or_else(|| panic!("no row for {name}"))
}

fn number(cell: &str) -> f64 {
    cell.parse()
        .unwrap_or_else(|_| panic!("`{cell}` is not a number"))
}

#[test]
fn default_eject_prints_every_level_with_the_library_peaks() {
    let text = stdout_of(&["eject"]);
    let history = default_history();
    for (j, disc) in DISC_NAMES.iter().enumerate() {
        let cells = row(&text, disc);
        let compression_mm = peak(&history, Quantity::Compression(j)) * 1e3;
        let force_kn = peak(&history, Quantity::DiscForce(j)) / 1e3;
        assert!(
            (number(cells[1]) - compression_mm).abs() <= 5e-4 + 1e-9,
            "{disc}: printed {} mm, library {compression_mm} mm",
            cells[1]
        );
        assert!(
            (number(cells[4]) - force_kn).abs() <= 5e-4 + 1e-9,
            "{disc}: printed {} kN, library {force_kn} kN",
            cells[4]
        );
    }
    for (i, body) in BODY_NAMES.iter().enumerate() {
        let cells = row(&text, body);
        let force_kn = peak(&history, Quantity::BodyForce(i)) / 1e3;
        assert!(
            (number(cells[2]) - force_kn).abs() <= 5e-4 + 1e-9,
            "{body}: printed {} kN, library {force_kn} kN",
            cells[2]
        );
    }
    let dri = peak(&history, Quantity::DriMax);
    let dri_row = row(&text, "DRI_max");
    assert!(
        (number(dri_row[1]) - dri).abs() <= 5e-3 + 1e-9,
        "{dri_row:?}"
    );
    assert!(text.contains("DRI ≤ 18"), "the design limit is noted");
    let seat = peak(&history, Quantity::SeatForce) / 1e3;
    let seat_line = text
        .lines()
        .find(|l| l.starts_with("peak seat force"))
        .expect("a seat force line");
    assert!(
        seat_line.contains(&format!("{seat:.3} kN")),
        "{seat_line} vs {seat}"
    );
    // 47.25 kg (the paper's Table I) is the modelled part of a 77.7 kg person, said as such.
    assert!(
        seat_line.contains("modelled head, spine and pelvis: 47.25 kg of a 77.7 kg occupant"),
        "{seat_line}"
    );
    // The largest compression named in the summary is the library's.
    let largest = (0..DISC_NAMES.len())
        .max_by(|&a, &b| {
            peak(&history, Quantity::Compression(a))
                .total_cmp(&peak(&history, Quantity::Compression(b)))
        })
        .unwrap();
    let summary = row(&text, "largest");
    assert!(
        text.lines()
            .any(|l| l.starts_with("largest disc compression") && l.contains(DISC_NAMES[largest])),
        "{summary:?}"
    );
    // The scenario is the paper's: peak 19.58 g.
    assert!(text.contains("peak 19.58 g"), "{text}");
}

/// Reads a CSV written by `eject --csv` into its header and rows of numbers.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut reader = csv::Reader::from_path(path).expect("the CSV exists");
    let header = reader
        .headers()
        .unwrap()
        .iter()
        .map(str::to_string)
        .collect();
    let rows = reader
        .records()
        .map(|r| r.unwrap().iter().map(number).collect())
        .collect();
    (header, rows)
}

fn expected_header(cushion: bool) -> Vec<String> {
    ["time".to_string(), "seat_acceleration".to_string()]
        .into_iter()
        .chain(Quantity::all(cushion).into_iter().map(Quantity::name))
        .collect()
}

/// Every cell of the CSV equals the library's history (to the last bits).
fn assert_csv_matches(path: &Path, history: &History, cushion: bool) {
    let (header, rows) = read_csv(path);
    assert_eq!(header, expected_header(cushion));
    assert_eq!(rows.len(), history.time.len());
    let quantities = Quantity::all(cushion);
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()) + 1e-300;
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), header.len());
        assert!(close(row[0], history.time[k]), "time at row {k}");
        assert!(
            close(row[1], history.seat_acceleration[k]),
            "seat_acceleration at row {k}"
        );
        for (c, q) in quantities.iter().enumerate() {
            let expected = history.outputs[k].get(*q);
            assert!(
                close(row[c + 2], expected),
                "{} at row {k}: CSV {} vs library {expected}",
                q.name(),
                row[c + 2]
            );
        }
    }
}

#[test]
fn csv_of_the_default_scenario_is_the_library_history() {
    let path = scratch("cli_eject", "default.csv");
    let text = stdout_of(&["eject", "--csv", path.to_str().unwrap()]);
    assert!(text.contains("history written to"));
    let (header, _) = read_csv(&path);
    let joined = header.join(",");
    assert!(
        joined.starts_with("time,seat_acceleration,Head_C1.compression,C1_C2.compression,"),
        "{joined}"
    );
    for name in [
        "T1.force",
        "L5_S1.force",
        "seat_force",
        "head_acceleration",
        "DRI",
        "DRI_max",
    ] {
        assert!(header.iter().any(|h| h == name), "{name} missing");
    }
    assert_csv_matches(&path, &default_history(), false);
}

#[test]
fn options_reach_the_model_pulse_and_solver() {
    // Ramp from H and t_c, Newmark with its own internal step, another output step.
    let path = scratch("cli_eject", "newmark.csv");
    stdout_of(&[
        "eject",
        "--tail-height",
        "3",
        "--critical-time",
        "0.2",
        "--stop-time",
        "0.3",
        "--step",
        "0.001",
        "--solver",
        "newmark",
        "--newmark-step",
        "0.00025",
        "--csv",
        path.to_str().unwrap(),
    ]);
    let history = simulate(
        SpineModel::paper(),
        Solver::newmark(0.00025),
        &Pulse::ramp(3.0, 0.2).unwrap(),
        0.3,
        0.001,
    )
    .unwrap();
    assert_csv_matches(&path, &history, false);

    // t_c from the tail distance and the speed.
    let path = scratch("cli_eject", "distance.csv");
    stdout_of(&[
        "eject",
        "--tail-distance",
        "12",
        "--speed",
        "300",
        "--stop-time",
        "0.6",
        "--step",
        "0.001",
        "--csv",
        path.to_str().unwrap(),
    ]);
    let t_c = spine_ejection::ejection::Ejection::new(12.0, 300.0)
        .critical_time()
        .unwrap();
    let history = simulate(
        SpineModel::paper(),
        Solver::Exact,
        &Pulse::ramp(2.0, t_c).unwrap(),
        0.6,
        0.001,
    )
    .unwrap();
    assert_csv_matches(&path, &history, false);

    // Cushion and gravity: a 26th moving body and a `cushion.compression` column.
    let path = scratch("cli_eject", "cushion.csv");
    stdout_of(&[
        "eject",
        "--cushion-k",
        "200000",
        "--gravity",
        "9.80665",
        "--step",
        "0.001",
        "--csv",
        path.to_str().unwrap(),
    ]);
    let model = SpineModel::new(
        Subject::paper(),
        ModelOptions {
            cushion: Some(Cushion {
                stiffness: 200e3,
                damping: Cushion::VAN_TOEN_MEAN.damping,
            }),
            gravity: STANDARD_GRAVITY,
            ..Default::default()
        },
    )
    .unwrap();
    let history = simulate(
        model,
        Solver::Exact,
        &Pulse::ramp(2.0, 0.25).unwrap(),
        0.5,
        0.001,
    )
    .unwrap();
    assert_csv_matches(&path, &history, true);
}

#[test]
fn pulse_and_subject_files_are_used() {
    let pulse_path = scratch("cli_eject", "pulse_g.csv");
    std::fs::write(
        &pulse_path,
        "time,acceleration\n0,0\n0.05,10\n0.1,15\n0.15,0\n",
    )
    .unwrap();
    // A heavier head, from the template the CLI prints.
    let template = stdout_of(&["subject"]);
    let heavier = template.replace("Head = 4.5", "Head = 5.5");
    assert_ne!(heavier, template, "the template holds `Head = 4.5`");
    let subject_path = scratch("cli_eject", "heavy_head.toml");
    std::fs::write(&subject_path, &heavier).unwrap();

    let path = scratch("cli_eject", "pulse.csv");
    let text = stdout_of(&[
        "eject",
        "--pulse",
        pulse_path.to_str().unwrap(),
        "--pulse-unit",
        "g",
        "--subject",
        subject_path.to_str().unwrap(),
        "--step",
        "0.0005",
        "--csv",
        path.to_str().unwrap(),
    ]);
    assert!(text.contains("peak 15.00 g"), "{text}");
    let subject = Subject::from_file(&subject_path).unwrap();
    assert_eq!(subject.masses[0], 5.5);
    let pulse = Pulse::from_csv(&pulse_path, AccelerationUnit::StandardGravity).unwrap();
    let model = SpineModel::new(subject, ModelOptions::default()).unwrap();
    // Default stop time: 0.5 s (the pulse is shorter than a quarter of it).
    let history = simulate(model, Solver::Exact, &pulse, 0.5, 0.0005).unwrap();
    assert_csv_matches(&path, &history, false);
}

#[test]
fn a_measured_pulse_is_filtered_before_use() {
    // The paper's ramp sampled at 10 kHz with 400 Hz vibration on top, in g.
    let pulse_path = scratch("cli_eject", "noisy_pulse_g.csv");
    let mut text = String::from("time,acceleration_g\n");
    for k in 0..=3000 {
        let t = k as f64 * 1e-4;
        let ramp = if t <= 0.25 { 78.3 * t } else { 0.0 };
        let noise = 1.5 * (std::f64::consts::TAU * 400.0 * t).sin();
        text.push_str(&format!("{t},{}\n", ramp + noise));
    }
    std::fs::write(&pulse_path, text).unwrap();
    let path = scratch("cli_eject", "filtered.csv");
    let report = stdout_of(&[
        "eject",
        "--pulse",
        pulse_path.to_str().unwrap(),
        "--pulse-unit",
        "g",
        "--filter-cfc",
        "60",
        "--step",
        "0.0001",
        "--csv",
        path.to_str().unwrap(),
    ]);
    assert!(report.contains("CFC 60"), "{report}");
    let pulse = Pulse::from_csv(&pulse_path, AccelerationUnit::StandardGravity)
        .unwrap()
        .filtered(spine_ejection::filter::ChannelFrequencyClass::Cfc60)
        .unwrap();
    let history = simulate(SpineModel::paper(), Solver::Exact, &pulse, 0.6, 1e-4).unwrap();
    assert_csv_matches(&path, &history, false);
    // The filter took the vibration out: mid-ramp the input is the clean ramp within 0.1 g.
    let (_, rows) = read_csv(&path);
    let mid_ramp = rows[1000][1] / STANDARD_GRAVITY;
    assert!((mid_ramp - 7.83).abs() < 0.1, "{mid_ramp} g at 0.1 s");
}

/// The `DRI_max` line of an `eject` report.
fn dri_line(report: &str) -> String {
    report
        .lines()
        .find(|l| l.trim_start().starts_with("DRI_max"))
        .unwrap_or_else(|| panic!("no DRI_max line in {report}"))
        .to_string()
}

#[test]
fn a_pulse_file_without_a_header_keeps_its_first_sample() {
    // 500 m/s² at t = 0, falling to 0 at 0.1 s: the first row carries the whole pulse.
    let headerless = scratch("cli_eject", "headerless.csv");
    std::fs::write(&headerless, "0,500\n0.1,0\n0.2,0\n").unwrap();
    let with_header = scratch("cli_eject", "with_header.csv");
    std::fs::write(&with_header, "time,acceleration\n0,500\n0.1,0\n0.2,0\n").unwrap();
    let a = stdout_of(&["eject", "--pulse", headerless.to_str().unwrap()]);
    let b = stdout_of(&["eject", "--pulse", with_header.to_str().unwrap()]);
    assert_eq!(dri_line(&a), dri_line(&b));
    // The reference: the same table built in memory, not read from any file.
    let pulse = Pulse::table(vec![0.0, 0.1, 0.2], vec![500.0, 0.0, 0.0]).unwrap();
    let history = simulate(SpineModel::paper(), Solver::Exact, &pulse, 0.5, 1e-4).unwrap();
    let dri = history.outputs.last().unwrap().dri_max;
    assert!(dri > 18.0, "the pulse exceeds the limit: DRI_max {dri}");
    assert!(dri_line(&a).contains(&format!("{dri:.2}")), "{a}");
    // A comment before the first data row does not make that row a header either.
    std::fs::write(&headerless, "# measured\n0,500\n0.1,0\n0.2,0\n").unwrap();
    let c = stdout_of(&["eject", "--pulse", headerless.to_str().unwrap()]);
    assert_eq!(dri_line(&a), dri_line(&c));
}

/// The stroke colour (RGB) of the legend line drawn just before the legend text `name`.
fn legend_colour(svg: &str, name: &str) -> [f64; 3] {
    let before = &svg[..svg
        .find(&format!(">\n{name}\n</text>"))
        .unwrap_or_else(|| panic!("no legend entry {name}"))];
    let at = before.rfind("stroke=\"#").expect("a stroked legend line") + 9;
    let hex = &before[at..at + 6];
    [0, 2, 4].map(|i| u8::from_str_radix(&hex[i..i + 2], 16).unwrap() as f64)
}

#[test]
fn figures_name_the_pulse_and_tell_adjacent_levels_apart() {
    let dir = scratch("cli_eject", "figures_ramp");
    stdout_of(&["eject", "--plots", dir.to_str().unwrap()]);
    for figure in [
        "fig5_compression.svg",
        "fig6_force.svg",
        "seat_pulse_dri.svg",
    ] {
        let svg = std::fs::read_to_string(dir.join(figure)).unwrap();
        assert!(
            svg.contains("t_c = 0.25 s"),
            "{figure} does not name the pulse"
        );
    }
    // Fig. 6(b): every thoracic level's colour is far (in RGB) from the one before it.
    let svg = std::fs::read_to_string(dir.join("fig6_force.svg")).unwrap();
    for k in 2..=12 {
        let (a, b) = (
            legend_colour(&svg, &format!("T{}", k - 1)),
            legend_colour(&svg, &format!("T{k}")),
        );
        let distance = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - y).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(distance > 150.0, "T{} and T{k}: {a:?} and {b:?}", k - 1);
    }

    // A filtered file: named with its filter, and both the raw and the filtered pulse drawn.
    let pulse = scratch("cli_eject", "figure_pulse.csv");
    let mut text = String::from("time,acceleration\n");
    for k in 0..=2000 {
        let t = k as f64 * 1e-4;
        text.push_str(&format!(
            "{t},{}\n",
            if t <= 0.1 { 1000.0 * t } else { 0.0 }
        ));
    }
    std::fs::write(&pulse, text).unwrap();
    let dir = scratch("cli_eject", "figures_file");
    stdout_of(&[
        "eject",
        "--pulse",
        pulse.to_str().unwrap(),
        "--filter-cfc",
        "60",
        "--plots",
        dir.to_str().unwrap(),
    ]);
    let svg = std::fs::read_to_string(dir.join("seat_pulse_dri.svg")).unwrap();
    for text in [
        "figure_pulse.csv",
        "CFC 60",
        "seat, unfiltered",
        "seat, filtered",
    ] {
        assert!(svg.contains(text), "`{text}` not in the pulse figure");
    }
}

/// The 95th-percentile occupant on the cushion with gravity, as the CLI builds it: through the
/// parameter table.
fn percentile_95_on_the_cushion() -> SpineModel {
    spine_ejection::Parameters {
        occupant_mass: 101.3,
        cushion: true,
        gravity: 9.81,
        ..spine_ejection::Parameters::from_start_values()
    }
    .model()
    .unwrap()
}

#[test]
fn eject_prints_the_per_level_risk_table_and_the_level_at_risk() {
    let text = stdout_of(&[
        "eject",
        "--percentile",
        "95",
        "--cushion",
        "--gravity",
        "9.81",
    ]);
    let model = percentile_95_on_the_cushion();
    let history = simulate(
        model,
        Solver::Exact,
        &Pulse::ramp(2.0, 0.25).unwrap(),
        0.5,
        1e-4,
    )
    .unwrap();
    let risks = &text[text.find("Fracture risk").expect("a risk table")..];
    // λ² of the 95th-percentile male against the 77.7 kg reference, by hand: 1.193417.
    let area = 1.193_417;
    for (j, disc) in DISC_NAMES.iter().enumerate() {
        let cells = row(risks, disc);
        let force_kn = peak(&history, Quantity::DiscForce(j)).max(0.0) / 1e3;
        let risk = peak(&history, Quantity::Risk(j));
        assert!(
            (number(cells[1]) - force_kn).abs() <= 5e-4,
            "{disc}: {cells:?}"
        );
        assert!((number(cells[3]) - risk).abs() <= 5e-4, "{disc}: {cells:?}");
        // The weaker vertebra's strength: the upper one (C1 for Head_C1, L5 for L5_S1), 3.022 kN
        // to T1 (the eighth), + 0.17 kN a level below, times λ².
        let weaker = j.saturating_sub(1).saturating_sub(7) as f64;
        let strength_kn = (3.022 + 0.17 * weaker) * area;
        assert!(
            (number(cells[2]) - strength_kn).abs() <= 1e-3,
            "{disc}: strength {} kN, by hand {strength_kn:?}",
            cells[2]
        );
    }
    let last = history.outputs.last().unwrap();
    let level = DISC_NAMES[last.risk_level as usize];
    let line = text
        .lines()
        .find(|l| l.starts_with("level at risk:"))
        .expect("the level at risk");
    assert_eq!(
        line,
        format!("level at risk: {level} (risk {:.3})", last.risk_max)
    );
    // The most loaded disc is not the most endangered level.
    assert_ne!(level, "L5_S1");
    assert!(text.contains("DRI injury probability"));
    assert!(text.contains("peak cushion force"));
}

#[test]
fn separation_and_bottoming_options_reach_the_model() {
    let path = scratch("cli_eject", "contact.csv");
    stdout_of(&[
        "eject",
        "--separation",
        "--bottom-out",
        "0.02",
        "--k-bottom",
        "2e6",
        "--cushion-k",
        "60000",
        "--gravity",
        "9.81",
        "--csv",
        path.to_str().unwrap(),
    ]);
    let options = ModelOptions {
        cushion: Some(Cushion {
            stiffness: 60e3,
            damping: Cushion::VAN_TOEN_MEAN.damping,
        }),
        gravity: 9.81,
        contact: spine_ejection::contact::ContactLaw {
            separation: true,
            bottoming: Some(spine_ejection::contact::Bottoming {
                bottom_out: 0.02,
                stiffness: 2e6,
            }),
        },
        ..Default::default()
    };
    let model = SpineModel::new(Subject::paper(), options).unwrap();
    let history = simulate(
        model,
        Solver::Exact,
        &Pulse::ramp(2.0, 0.25).unwrap(),
        0.5,
        1e-4,
    )
    .unwrap();
    // The cushion bottoms out: its force passes the linear law's at the peak compression.
    let deepest = peak(&history, Quantity::CushionCompression);
    assert!(deepest > 0.02, "{deepest:?}");
    assert_csv_matches(&path, &history, true);
    // The same cushion by `--set` alone: each cushion setting implies the cushion, and the
    // bottoming's settings the bottoming, as the dedicated options do.
    let by_name = scratch("cli_eject", "contact_by_name.csv");
    stdout_of(&[
        "eject",
        "--set",
        "cushion.separation=true",
        "--set",
        "cushion.bottom_out=0.02",
        "--set",
        "cushion.k_bottom=2e6",
        "--set",
        "cushion.k=60000",
        "--set",
        "gravity=9.81",
        "--csv",
        by_name.to_str().unwrap(),
    ]);
    assert_csv_matches(&by_name, &history, true);
    // Newmark refuses the contact law with a clear message.
    let refused = cli_support::run(&["eject", "--separation", "--solver", "newmark"]);
    assert!(!refused.status.success());
    let message = String::from_utf8_lossy(&refused.stderr);
    assert!(message.contains("exact solver only"), "{message}");
}

#[test]
fn seat_force_line_names_the_whole_occupant_it_is_part_of() {
    // The Hybrid III 95th-percentile male is 101.3 kg; the modelled bodies scale by mass.
    let text = stdout_of(&["eject", "--percentile", "95", "--step", "0.001"]);
    let seat_line = text
        .lines()
        .find(|l| l.starts_with("peak seat force"))
        .expect("a seat force line");
    let modelled = 47.248 * 101.3 / 77.7;
    assert!(
        seat_line.contains(&format!("{modelled:.2} kg of a 101.3 kg occupant")),
        "{seat_line}"
    );
}

#[test]
fn the_shipped_pulse_runs_filtered_as_the_readme_shows() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/sled.csv");
    let args = |filter: &[&'static str]| {
        let mut a = vec![
            "eject",
            "--pulse",
            file.to_str().unwrap(),
            "--pulse-unit",
            "g",
        ];
        a.extend_from_slice(filter);
        a.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let run = |a: Vec<String>| stdout_of(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let raw = run(args(&[]));
    let filtered = run(args(&["--filter-cfc", "60"]));
    // The file (its header says so) is a 15 g haversine with 0.65 g of vibration at 180 and
    // 430 Hz: CFC 60 takes the peak back to within 0.1 g of 15 g, the raw one is above it.
    let peak_g = |text: &str| {
        let line = text
            .lines()
            .find(|l| l.starts_with("peak seat acceleration"))
            .unwrap();
        number(line.split_whitespace().nth(3).unwrap())
    };
    assert!(peak_g(&raw) > 15.3, "{raw}");
    assert!((peak_g(&filtered) - 15.0).abs() < 0.1, "{filtered}");
    assert!(filtered.contains("SAE J211 CFC 60"), "{filtered}");
    // Its DRI is the library's on the same filtered pulse.
    let pulse = Pulse::from_csv(&file, AccelerationUnit::StandardGravity)
        .unwrap()
        .filtered(spine_ejection::filter::ChannelFrequencyClass::from_number(60).unwrap())
        .unwrap();
    let history = simulate(SpineModel::paper(), Solver::Exact, &pulse, 0.6, 1e-4).unwrap();
    let dri = peak(&history, Quantity::DriMax);
    assert!(
        (number(row(&filtered, "DRI_max")[1]) - dri).abs() <= 5e-3 + 1e-9,
        "{dri} vs {filtered}"
    );
}

#[test]
fn the_cushion_line_says_how_the_cushion_acts() {
    let linear = stdout_of(&["eject", "--cushion", "--step", "0.001"]);
    let line = |text: &str| {
        text.lines()
            .find(|l| l.trim_start().starts_with("cushion "))
            .unwrap()
            .to_string()
    };
    assert!(
        line(&linear).contains("linear (pulls as well as pushes)"),
        "{linear}"
    );
    let seat = stdout_of(&["eject", "--separation", "--bottoming", "--step", "0.001"]);
    let seat = line(&seat);
    assert!(seat.contains("pushes only"), "{seat}");
    // The declared defaults: bottoming out past 30 mm, stiffening by 1e6 N/m.
    assert!(
        seat.contains("bottoms out past 0.03 m (+1000000 N/m)"),
        "{seat}"
    );
}

/// `n` with thousands separators, as the documents print it.
fn with_commas(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (k, c) in digits.chars().enumerate() {
        if k > 0 && (digits.len() - k).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

#[test]
fn the_documents_quote_the_real_sample_cap() {
    let cap = with_commas(spine_ejection::study::runner::MAX_HISTORY_SAMPLES);
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for file in ["README.md", "python/spine_ejection/__init__.py"] {
        let text = std::fs::read_to_string(root.join(file)).unwrap();
        assert!(
            text.contains(&format!("{cap} samples")) || text.contains(&format!("most {cap} of")),
            "{file} does not quote the cap of {cap} samples"
        );
    }
}
