//! `spine-ejection sweep`: the CSV's columns and rows, its independence of the thread count,
//! the summary and figures, and refusals that name the key.

mod cli_support;

use cli_support::{run, scratch, stdout_of};

const GRID: &str = "runs = \"grid\"\nstop_time = 0.5\nstep = 1e-3\n[factors]\n\
                    critical_time = [0.20, 0.25, 0.30]\ntail_height = [1.5, 2.0]\n";

fn sweep(name: &str, spec: &str, extra: &[&str]) -> (String, String) {
    let spec_path = scratch("cli_sweep", &format!("{name}.toml"));
    std::fs::write(&spec_path, spec).unwrap();
    let out = scratch("cli_sweep", &format!("{name}.csv"));
    let mut args = vec![
        "sweep",
        spec_path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    let stdout = stdout_of(&args);
    (stdout, std::fs::read_to_string(&out).unwrap())
}

#[test]
fn a_grid_gives_one_row_per_run_with_the_study_columns() {
    let plots = scratch("cli_sweep", "plots");
    let (stdout, csv) = sweep("grid", GRID, &["--plots", plots.to_str().unwrap()]);
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&header[..3], ["run", "critical_time", "tail_height"]);
    for name in [
        "Head_C1.compression.max",
        "L5_S1.compression.max",
        "L5_S1.compression.min",
        "seat_force.max",
        "T1.force.max",
        "head_acceleration.min",
        "DRI.max",
        "DRI_max.max",
        "spinal_injury_probability",
        "lumbar_load",
        "DRI_limit_exceeded",
        "lumbar_limit_exceeded",
        "pass",
    ] {
        assert!(header.contains(&name), "{name}");
    }
    assert!(!header.contains(&"cushion.compression.max"));
    for name in [
        "risk_max.max",
        "risk_level.max",
        "DRI_injury_probability.max",
        "T12_L1.risk.max",
    ] {
        assert!(header.contains(&name), "{name}");
    }
    // 3 + 2·(80 outputs of the rigid seat + cushion.force, 25 risks, risk_max, risk_level and
    // DRI_injury_probability) + 5 injury measures.
    assert_eq!(header.len(), 3 + 2 * (25 + 25 + 26 + 4 + 1 + 25 + 3) + 5);
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 6);
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), header.len());
        assert_eq!(row[0], i.to_string());
        // Numeric or boolean only.
        for v in row {
            assert!(
                v.parse::<f64>().is_ok() || *v == "true" || *v == "false",
                "{v}"
            );
        }
    }
    // Run 3 is the paper's scenario (t_c = 0.25 s, H = 2 m): the same DRI as `eject`.
    assert_eq!(rows[3][col("critical_time")], "0.25");
    let dri: f64 = rows[3][col("DRI_max.max")].parse().unwrap();
    let eject = stdout_of(&["eject"]);
    assert!(
        eject.contains(&format!("DRI_max                   {dri:.2}")),
        "{eject}"
    );
    assert!(stdout.contains("probability of exceeding"));
    assert!(stdout.contains("critical_time"));
    for figure in ["DRI_max_histogram.svg", "DRI_max_grid.svg"] {
        let svg = std::fs::read_to_string(plots.join(figure)).unwrap();
        assert!(svg.starts_with("<svg"), "{figure}");
    }
}

#[test]
fn the_csv_does_not_depend_on_the_thread_count() {
    let spec = "runs = \"monte-carlo\"\nsamples = 40\nseed = 5\nstop_time = 0.4\n[factors]\n\
                \"occupant.mass\" = { uniform = [50, 110] }\ncritical_time = { normal = [0.25, 0.03] }\n\
                \"cushion.separation\" = [true, false]\n\"cushion.k\" = { lognormal = [12.1, 0.3] }\n";
    let (_, one) = sweep("mc1", spec, &["--threads", "1"]);
    let (_, two) = sweep("mc2", spec, &["--threads", "2"]);
    assert_eq!(one, two);
    assert!(
        one.lines()
            .next()
            .unwrap()
            .contains("cushion.compression.max")
    );
    assert_eq!(one.lines().count(), 41);
}

#[test]
fn a_bad_spec_is_refused_naming_the_key() {
    let spec = scratch("cli_sweep", "bad.toml");
    std::fs::write(&spec, "runs = \"grid\"\n[factors]\n\"T13.m\" = [1.0]\n").unwrap();
    let out = scratch("cli_sweep", "bad.csv");
    let result = run(&[
        "sweep",
        spec.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!result.status.success());
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(
        stderr.contains("`T13.m`") && stderr.contains("unknown factor"),
        "{stderr}"
    );
    assert!(result.stdout.is_empty());
}

/// Starts a long sweep on 2 threads, sends it a real SIGINT after `delay`, and returns its
/// stderr and the CSV it wrote.
fn interrupted_sweep(name: &str, delay: std::time::Duration) -> (String, String) {
    use std::process::{Command, Stdio};
    // A million short runs: far more than finish in the test's few seconds.
    let spec = "runs = \"monte-carlo\"\nsamples = 1000000\nseed = 11\nstop_time = 0.2\n\
                step = 1e-3\n[factors]\ncritical_time = { uniform = [0.15, 0.35] }\n\
                tail_height = { uniform = [1.0, 3.0] }\n";
    let spec_path = scratch("cli_sweep", &format!("{name}.toml"));
    std::fs::write(&spec_path, spec).unwrap();
    let out = scratch("cli_sweep", &format!("{name}.csv"));
    let _ = std::fs::remove_file(&out);
    let child = Command::new(env!("CARGO_BIN_EXE_spine-ejection"))
        .args(["sweep", spec_path.to_str().unwrap(), "--out"])
        .arg(&out)
        .args(["--threads", "2"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    std::thread::sleep(delay);
    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(status.success(), "kill -INT failed");
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(!output.status.success(), "the sweep finished: {stderr}");
    (stderr, std::fs::read_to_string(&out).unwrap_or_default())
}

#[test]
fn an_interrupted_sweep_writes_exactly_the_runs_it_reports() {
    let mut counts = Vec::new();
    for (k, ms) in [700u64, 1500, 2600].into_iter().enumerate() {
        let (stderr, csv) =
            interrupted_sweep(&format!("sigint{k}"), std::time::Duration::from_millis(ms));
        // "interrupted: N of 1000000 runs completed and written to FILE"
        let reported: usize = stderr
            .split("interrupted: ")
            .nth(1)
            .and_then(|rest| rest.split(' ').next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("no run count in: {stderr}"));
        assert!(
            stderr.contains(&format!("{reported} of 1000000 runs")),
            "{stderr}"
        );
        let mut lines = csv.lines();
        assert!(
            lines.next().is_some_and(|h| h.starts_with("run,")),
            "no header"
        );
        let runs: Vec<usize> = lines
            .map(|l| l.split(',').next().unwrap().parse().unwrap())
            .collect();
        assert_eq!(runs.len(), reported, "after {ms} ms: {stderr}");
        for (i, run) in runs.iter().enumerate() {
            assert_eq!(
                *run, i,
                "after {ms} ms: run {run} on row {i}, a gap before it"
            );
        }
        counts.push(reported);
    }
    // The runs were under way: a signal later in the run leaves more written.
    assert!(counts[2] > 0, "{counts:?}");
}

fn refused(name: &str, spec: &str, extra: &[&str]) -> (String, std::process::Output) {
    let spec_path = scratch("cli_sweep", &format!("{name}.toml"));
    std::fs::write(&spec_path, spec).unwrap();
    let out = scratch("cli_sweep", &format!("{name}.csv"));
    let mut args = vec![
        "sweep",
        spec_path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    let result = run(&args);
    let stderr = String::from_utf8_lossy(&result.stderr).into_owned();
    assert!(!result.status.success(), "{args:?} succeeded");
    assert!(!stderr.contains("panicked"), "{stderr}");
    (stderr, result)
}

#[test]
fn threads_are_bounded_by_the_cores() {
    let cores = std::thread::available_parallelism().unwrap().get();
    let limit = 4 * cores;
    for n in [limit + 1, 100_000] {
        let started = std::time::Instant::now();
        let (stderr, _) = refused("threads", GRID, &["--threads", &n.to_string()]);
        assert!(
            stderr.contains("--threads") && stderr.contains(&format!("more than {limit}")),
            "{stderr}"
        );
        assert!(
            started.elapsed().as_secs() < 10,
            "refused only after starting threads"
        );
    }
    // The bound itself is accepted.
    let (_, csv) = sweep("threads_ok", GRID, &["--threads", &limit.to_string()]);
    assert_eq!(csv.lines().count(), 7);
    let help = stdout_of(&["sweep", "--help"]);
    assert!(help.contains("at most 4 per core"), "{help}");
}

#[test]
fn out_naming_the_spec_is_refused_and_the_spec_survives() {
    let spec_path = scratch("cli_sweep", "self.toml");
    std::fs::write(&spec_path, GRID).unwrap();
    // The same file under another spelling: compared as canonical paths.
    let dir = spec_path.parent().unwrap();
    let other = dir.join(".").join("self.toml");
    for out in [&spec_path, &other] {
        let result = run(&[
            "sweep",
            spec_path.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert!(!result.status.success());
        assert!(
            stderr.contains("--out") && stderr.contains("spec"),
            "{stderr}"
        );
        assert_eq!(std::fs::read_to_string(&spec_path).unwrap(), GRID);
    }
}

#[test]
fn a_study_too_large_for_memory_is_refused_not_aborted() {
    // The validator's largest study, under a 2 GB address-space limit: reserving its summary
    // fails, and the sweep says so instead of aborting on an allocation.
    let spec = "runs = \"monte-carlo\"\nsamples = 1000000000\nseed = 1\nstop_time = 0.2\nstep = 1e-3\n\
                [factors]\ncritical_time = { uniform = [0.15, 0.35] }\n";
    let spec_path = scratch("cli_sweep", "huge.toml");
    std::fs::write(&spec_path, spec).unwrap();
    let out = scratch("cli_sweep", "huge.csv");
    let script = format!(
        "ulimit -v 2000000 && exec '{}' sweep '{}' --out '{}' --threads 2",
        env!("CARGO_BIN_EXE_spine-ejection"),
        spec_path.display(),
        out.display()
    );
    let result = std::process::Command::new("sh")
        .args(["-c", &script])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("1000000000 runs") && stderr.contains("memory"),
        "{stderr}"
    );
}

#[test]
fn the_grid_figure_has_units_the_limit_line_and_names_the_study() {
    let plots = scratch("cli_sweep", "grid_plots");
    sweep("named_grid", GRID, &["--plots", plots.to_str().unwrap()]);
    let svg = std::fs::read_to_string(plots.join("DRI_max_grid.svg")).unwrap();
    for text in [
        "critical_time (s)",
        "DRI_max (dimensionless)",
        "tail_height = 1.5 m",
        "limit DRI = 18",
        "named_grid.toml",
    ] {
        assert!(svg.contains(text), "`{text}` not in the grid figure");
    }
    assert!(!svg.contains(">Design study<"), "the generic title is back");
    let histogram = std::fs::read_to_string(plots.join("DRI_max_histogram.svg")).unwrap();
    assert!(histogram.contains("named_grid.toml"));
}

/// The repository's `examples/` folder, where the README's spec and pulse ship.
fn example(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples")
        .join(name)
}

#[test]
fn the_shipped_study_runs_as_the_readme_shows() {
    let spec = example("study.toml");
    let out = scratch("cli_sweep", "shipped_study.csv");
    let stdout = stdout_of(&[
        "sweep",
        spec.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    // The README's figures for this study: 5 × 3 × 2 × 3 × 2 runs.
    assert!(stdout.contains("180 runs written to"), "{stdout}");
    assert!(
        stdout.contains("DRI_max            4.209 to 26.806"),
        "{stdout}"
    );
    assert!(
        stdout.contains("lumbar load        793.0 to 10500.0 N"),
        "{stdout}"
    );
    assert!(stdout.contains("24 of 180 runs"), "{stdout}");
    let csv = std::fs::read_to_string(&out).unwrap();
    assert_eq!(csv.lines().count(), 1 + 180);
    assert!(csv.lines().next().unwrap().contains("occupant.percentile"));
}

#[test]
fn every_shipped_example_is_named_in_the_readme_by_path() {
    let readme =
        std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md"))
            .unwrap();
    let mut data_files = 0;
    for entry in std::fs::read_dir(example("")).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        // The `.rs` files are cargo's examples (`cargo run --example`), not user data.
        if name.ends_with(".rs") {
            continue;
        }
        data_files += 1;
        assert!(
            readme.contains(&format!("examples/{name}")),
            "README.md does not name examples/{name}"
        );
    }
    assert!(data_files >= 2, "the study spec and the pulse ship");
}
