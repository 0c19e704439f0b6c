//! `critical-time`, `modes`, `frequency-response`, `subject` and `plots`, run through the binary.

mod cli_support;

use cli_support::{run, scratch, stdout_of};

use std::path::Path;

use spine_ejection::ejection::{self, Ejection};
use spine_ejection::frequency::{self, phase_degrees};
use spine_ejection::subject::{BODY_NAMES, DISC_NAMES};
use spine_ejection::{Cushion, ModelOptions, SpineModel, Subject};

/// Rows of a table whose first cell is a number: (first cell, the other cells).
fn numeric_rows(text: &str) -> Vec<(f64, Vec<f64>)> {
    text.lines()
        .filter_map(|line| {
            let cells: Vec<f64> = line
                .split_whitespace()
                .map(|c| c.parse::<f64>())
                .collect::<Result<_, _>>()
                .ok()?;
            let (first, rest) = cells.split_first()?;
            Some((*first, rest.to_vec()))
        })
        .collect()
}

#[test]
fn critical_time_table_solves_the_drag_equation() {
    let text = stdout_of(&["critical-time"]);
    let header = text
        .lines()
        .find(|l| l.starts_with("V (m/s)"))
        .expect("a header row");
    for l in ["L = 5 m", "L = 10 m", "L = 15 m", "L = 20 m"] {
        assert!(header.contains(l), "{header}");
    }
    let rows = numeric_rows(&text);
    let speeds: Vec<f64> = rows.iter().map(|r| r.0).collect();
    let expected: Vec<f64> = (0..=12).map(|i| 100.0 + 25.0 * i as f64).collect();
    assert_eq!(speeds, expected);
    let b = ejection::DRAG_COEFFICIENT * ejection::AIR_DENSITY * ejection::FRONTAL_AREA
        / (2.0 * ejection::EJECTED_MASS);
    let lengths = [5.0, 10.0, 15.0, 20.0];
    for (v, times) in &rows {
        assert_eq!(times.len(), lengths.len());
        for (l, t) in lengths.iter().zip(times) {
            // Printed to 1 µs: the residual of Z − ln(1 + Z) = bL is at most the slope
            // dφ/dt = bV·Z/(1 + Z) times half a microsecond.
            let z = b * v * t;
            let residual = z - (1.0 + z).ln() - b * l;
            let slope = b * v * z / (1.0 + z);
            assert!(
                residual.abs() <= slope * 0.5e-6 * 1.01,
                "V = {v}, L = {l}: t_c = {t}, residual {residual}"
            );
        }
        // Longer tails take longer to clear.
        assert!(times.windows(2).all(|w| w[1] > w[0]), "{times:?}");
    }
}

#[test]
fn critical_time_options_are_used() {
    let text = stdout_of(&[
        "critical-time",
        "--speed-min",
        "250",
        "--speed-max",
        "350",
        "--speed-step",
        "50",
        "--lengths",
        "12",
        "--mass",
        "120",
        "--air-density",
        "1.0",
    ]);
    let rows = numeric_rows(&text);
    assert_eq!(
        rows.iter().map(|r| r.0).collect::<Vec<_>>(),
        [250.0, 300.0, 350.0]
    );
    for (v, times) in rows {
        let mut e = Ejection::new(12.0, v);
        e.mass = 120.0;
        e.air_density = 1.0;
        let t = e.critical_time().unwrap();
        assert_eq!(times.len(), 1);
        assert!(
            (times[0] - t).abs() <= 0.5e-6 + 1e-12,
            "V = {v}: {} vs {t}",
            times[0]
        );
    }
}

#[test]
fn modes_match_the_library() {
    let text = stdout_of(&["modes"]);
    let modes = SpineModel::paper().modes();
    let rows = numeric_rows(&text);
    assert_eq!(rows.len(), 25);
    for (k, (mode, cells)) in rows.iter().enumerate() {
        assert_eq!(*mode as usize, k + 1);
        let (f, zeta) = (modes.frequencies_hz[k], modes.damping_ratios[k]);
        assert!(
            (cells[0] - f).abs() <= 0.5e-4 * 1.01,
            "mode {}: {} vs {f}",
            k + 1,
            cells[0]
        );
        assert!(
            (cells[2] - zeta).abs() <= 0.5e-5 * 1.01,
            "mode {}: ζ {} vs {zeta}",
            k + 1,
            cells[2]
        );
    }
    // First mode near 10 Hz with about a quarter of critical damping (MODEL.md).
    assert!((9.0..11.0).contains(&rows[0].1[0]), "{}", rows[0].1[0]);

    let text = stdout_of(&["modes", "--shapes", "--count", "3"]);
    for body in &BODY_NAMES[..25] {
        let line = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(body))
            .unwrap_or_else(|| panic!("no shape row for {body}"));
        assert_eq!(line.split_whitespace().count(), 1 + 3, "{line}");
    }
    // The first mode moves every body the same way, the head most.
    let head: Vec<&str> = text
        .lines()
        .find(|l| l.starts_with("Head "))
        .unwrap()
        .split_whitespace()
        .collect();
    assert_eq!(head[1], "1.0000");

    // With a cushion the pelvis moves: 26 modes, and a lower first frequency.
    let text = stdout_of(&["modes", "--cushion"]);
    let rows = numeric_rows(&text);
    assert_eq!(rows.len(), 26);
    assert!(rows[0].1[0] < modes.frequencies_hz[0]);
}

#[test]
fn frequency_response_table_matches_the_library() {
    let text = stdout_of(&["frequency-response"]);
    let rows = numeric_rows(&text);
    // 0.5 to 30 Hz every 0.5 Hz.
    assert_eq!(rows.len(), 60);
    let model = SpineModel::paper();
    for (k, (f, cells)) in rows.iter().enumerate() {
        assert_eq!(*f, 0.5 * (k + 1) as f64);
        let r = frequency::response(&model, *f).unwrap();
        let printed = [
            (cells[0], r.apparent_mass.norm(), 0.5e-3),
            (cells[1], phase_degrees(r.apparent_mass), 0.5e-2),
            (cells[2], r.apparent_mass.norm() / 47.248, 0.5e-4),
            (cells[3], r.transmissibility.norm(), 0.5e-4),
            (cells[4], phase_degrees(r.transmissibility), 0.5e-2),
        ];
        for (column, (shown, exact, half_unit)) in printed.into_iter().enumerate() {
            assert!(
                (shown - exact).abs() <= half_unit * 1.01,
                "{f} Hz, column {column}: {shown} vs {exact}"
            );
        }
    }
    assert!(text.contains("M(0) = 47.248 kg"), "{text}");

    // With the cushion the pelvis moves on the tissue and the resonance comes down.
    let text = stdout_of(&[
        "frequency-response",
        "--cushion",
        "--points",
        "5",
        "--to",
        "20",
    ]);
    let rows = numeric_rows(&text);
    let cushioned = SpineModel::new(
        Subject::paper(),
        ModelOptions::new(Some(Cushion::VAN_TOEN_MEAN), 0.0),
    )
    .unwrap();
    let expected = frequency::log_spaced(0.5, 20.0, 5).unwrap();
    assert_eq!(rows.len(), 5);
    for ((f, cells), f_expected) in rows.iter().zip(&expected) {
        assert!((f - f_expected).abs() <= 0.5e-4, "{f} vs {f_expected}");
        let r = frequency::response(&cushioned, *f_expected).unwrap();
        assert!((cells[0] - r.apparent_mass.norm()).abs() <= 0.5e-3 * 1.01);
    }
}

#[test]
fn frequency_response_writes_csv_and_figure() {
    let csv = scratch("cli_subcommands", "frequency.csv");
    let svg = scratch("cli_subcommands", "frequency.svg");
    let (csv_arg, svg_arg) = (csv.to_str().unwrap(), svg.to_str().unwrap());
    stdout_of(&[
        "frequency-response",
        "--from",
        "1",
        "--to",
        "20",
        "--step",
        "0.25",
        "--csv",
        csv_arg,
        "--plot",
        svg_arg,
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "frequency_hz,apparent_mass_kg,apparent_mass_phase_deg,normalised_apparent_mass,\
         transmissibility,transmissibility_phase_deg"
    );
    let model = SpineModel::paper();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 77);
    for row in &rows {
        // Shortest exact decimals: the values round-trip to the library's bits.
        let r = frequency::response(&model, row[0]).unwrap();
        assert_eq!(row[1], r.apparent_mass.norm());
        assert_eq!(row[2], phase_degrees(r.apparent_mass));
        assert_eq!(row[4], r.transmissibility.norm());
        assert_eq!(row[5], phase_degrees(r.transmissibility));
    }
    let figure = std::fs::read_to_string(&svg).unwrap();
    assert_well_formed(&figure, &svg);
    for label in [
        "normalised apparent mass",
        "Fairley",
        "people, 4 Hz",
        "people, 6 Hz",
    ] {
        assert!(figure.contains(label), "{label} missing from the figure");
    }
}

#[test]
fn frequency_response_refuses_what_has_none() {
    for args in [
        &["frequency-response", "--separation"][..],
        &["frequency-response", "--from", "5", "--to", "1"],
        &["frequency-response", "--points", "20", "--from", "0"],
        &["frequency-response", "--step", "0"],
        &["frequency-response", "--step", "1", "--points", "3"],
    ] {
        let out = run(args);
        assert!(!out.status.success(), "{args:?} succeeded");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}

#[test]
fn subject_template_round_trips() {
    let toml = stdout_of(&["subject"]);
    assert_eq!(Subject::from_toml_str(&toml).unwrap(), Subject::paper());
    let json = stdout_of(&["subject", "--json"]);
    assert_eq!(Subject::from_json_str(&json).unwrap(), Subject::paper());
    for name in BODY_NAMES.iter().chain(&DISC_NAMES) {
        assert!(toml.contains(&format!("{name} = ")), "{name} missing");
    }
}

/// Checks that `text` is well-formed XML as far as tags go: every element closed in order,
/// attributes quoted, entities known.
fn assert_well_formed(text: &str, file: &Path) {
    let mut stack: Vec<String> = Vec::new();
    let mut rest = text;
    let mut roots = 0;
    while let Some(start) = rest.find('<') {
        let content = &rest[..start];
        check_entities(content, file);
        let end = rest[start..]
            .find('>')
            .unwrap_or_else(|| panic!("{}: unclosed tag", file.display()))
            + start;
        let tag = &rest[start + 1..end];
        rest = &rest[end + 1..];
        if tag.starts_with('?') || tag.starts_with('!') {
            continue;
        }
        if let Some(name) = tag.strip_prefix('/') {
            let open = stack.pop();
            assert_eq!(open.as_deref(), Some(name.trim()), "{}", file.display());
            continue;
        }
        let self_closing = tag.ends_with('/');
        let tag = tag.trim_end_matches('/');
        let name = tag.split_whitespace().next().expect("a tag name");
        // Attribute values come in pairs of quotes.
        assert_eq!(
            tag.matches('"').count() % 2,
            0,
            "{}: <{tag}>",
            file.display()
        );
        check_entities(tag, file);
        if stack.is_empty() {
            roots += 1;
        }
        if !self_closing {
            stack.push(name.to_string());
        }
    }
    assert!(stack.is_empty(), "{}: unclosed {stack:?}", file.display());
    assert_eq!(roots, 1, "{}: one root element", file.display());
    assert!(
        rest.trim().is_empty(),
        "{}: text after the root",
        file.display()
    );
}

fn check_entities(text: &str, file: &Path) {
    for (i, _) in text.match_indices('&') {
        let tail = &text[i..];
        let ok = ["&amp;", "&lt;", "&gt;", "&quot;", "&apos;", "&#"]
            .iter()
            .any(|e| tail.starts_with(e));
        assert!(ok, "{}: bare & in {text}", file.display());
    }
}

#[test]
fn plots_writes_well_formed_figures() {
    let dir = scratch("cli_subcommands", "figures");
    let _ = std::fs::remove_dir_all(&dir);
    let text = stdout_of(&["plots", dir.to_str().unwrap()]);
    let expected: [(&str, &[&str]); 6] = [
        (
            "fig1_critical_time.svg",
            &[
                "L = 5 m",
                "L = 20 m",
                "critical time t_c (s)",
                "flight speed V (m/s)",
            ],
        ),
        (
            "fig2_ramp_pulses.svg",
            &["H = 1 m", "H = 3 m", "seat acceleration (g)"],
        ),
        (
            "fig5_compression.svg",
            &["lumbar", "thoracic", "cervical", "compression (mm)"],
        ),
        (
            "fig6_force.svg",
            &["lumbar", "thoracic", "cervical", "(kN)"],
        ),
        ("seat_pulse_dri.svg", &["DRI_max", "acceleration (g)"]),
        (
            "disc_force.svg",
            &["lumbar", "thoracic", "cervical", "disc force"],
        ),
    ];
    for (name, words) in expected {
        let path = dir.join(name);
        assert!(text.contains(name), "{name} not reported");
        let svg = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(svg.trim_start().starts_with("<svg"), "{name}");
        assert!(svg.trim_end().ends_with("</svg>"), "{name}");
        assert_well_formed(&svg, &path);
        assert!(
            svg.contains("<polyline") || svg.contains("<path"),
            "{name} has no lines"
        );
        for w in words {
            assert!(svg.contains(w), "{name}: no `{w}`");
        }
    }
    // Every disc is in the compression figure's legend, every vertebra in the force figure's.
    let fig5 = std::fs::read_to_string(dir.join("fig5_compression.svg")).unwrap();
    for disc in DISC_NAMES {
        assert!(
            fig5.contains(&format!("\n{disc}\n</text>")),
            "{disc} not in Fig. 5"
        );
    }
    let fig6 = std::fs::read_to_string(dir.join("fig6_force.svg")).unwrap();
    for body in &BODY_NAMES[..25] {
        assert!(
            fig6.contains(&format!("\n{body}\n</text>")),
            "{body} not in Fig. 6"
        );
    }
}

#[test]
fn disc_force_figure_shows_every_disc_and_fig6_is_not_read_as_spinal_load() {
    let dir = scratch("cli_subcommands", "disc_force_figure");
    let _ = std::fs::remove_dir_all(&dir);
    let text = stdout_of(&["eject", "--plots", dir.to_str().unwrap()]);
    assert!(text.contains("disc_force.svg"), "{text}");
    let svg = std::fs::read_to_string(dir.join("disc_force.svg")).unwrap();
    assert_well_formed(&svg, &dir.join("disc_force.svg"));
    assert!(
        svg.contains("Disc forces"),
        "no title naming the disc forces"
    );
    // Every disc is a series, its legend giving its peak: the library's, on the same grid.
    let history = spine_ejection::simulate(
        SpineModel::paper(),
        spine_ejection::Solver::Exact,
        &spine_ejection::Pulse::ramp(2.0, 0.25).unwrap(),
        0.5,
        1e-4,
    )
    .unwrap();
    for (j, disc) in DISC_NAMES.iter().enumerate() {
        let peak = history
            .outputs
            .iter()
            .map(|o| o.get(spine_ejection::Quantity::DiscForce(j)))
            .fold(f64::NEG_INFINITY, f64::max);
        let entry = format!("\n{disc} ({:.3} kN)\n</text>", peak / 1e3);
        assert!(
            svg.contains(&entry),
            "{entry:?} not in the disc-force figure"
        );
    }
    // The paper's ramp loads L5-S1 most: 5.722 kN (README, MODEL.md).
    assert!(svg.contains("\nL5_S1 (5.722 kN)\n</text>"));
    // Fig. 6 says that its net forces are not the load the spine carries.
    let fig6 = std::fs::read_to_string(dir.join("fig6_force.svg")).unwrap();
    assert!(
        fig6.contains("not the spinal load") && fig6.contains("disc_force.svg"),
        "Fig. 6's title does not tell its net forces from the spinal load"
    );
}

#[test]
fn eject_plots_writes_the_run_figures() {
    let dir = scratch("cli_subcommands", "run_figures");
    let _ = std::fs::remove_dir_all(&dir);
    stdout_of(&["eject", "--step", "0.001", "--plots", dir.to_str().unwrap()]);
    for name in [
        "fig5_compression.svg",
        "fig6_force.svg",
        "disc_force.svg",
        "seat_pulse_dri.svg",
    ] {
        let path = dir.join(name);
        let svg = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_well_formed(&svg, &path);
    }
}

#[test]
fn help_names_both_fmi_versions_and_modes_explains_overdamping() {
    let help = cli_support::stdout_of(&["--help"]);
    assert!(
        help.contains("FMI 2.0") && help.contains("FMI 3.0"),
        "{help}"
    );
    let modes = cli_support::stdout_of(&["modes"]);
    assert!(
        modes.contains("overdamped") && modes.contains("undamped frequency"),
        "{modes}"
    );
}
