//! User errors end in a clear message on stderr and a non-zero exit status, never a panic.

mod cli_support;

use cli_support::{run, scratch, stdout_of};

/// Runs the binary, expects failure, returns stderr.
fn fails(args: &[&str]) -> String {
    let out = run(args);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        !out.status.success(),
        "{args:?} succeeded; stdout: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(
        !stderr.contains("panicked") && !stderr.contains("RUST_BACKTRACE"),
        "{args:?} panicked: {stderr}"
    );
    assert!(
        out.stdout.is_empty(),
        "{args:?} printed a result on failure"
    );
    stderr
}

fn assert_mentions(stderr: &str, words: &[&str]) {
    for w in words {
        assert!(stderr.contains(w), "`{w}` not in: {stderr}");
    }
}

#[test]
fn missing_pulse_file() {
    let path = scratch("cli_errors", "no_such_pulse.csv");
    let stderr = fails(&["eject", "--pulse", path.to_str().unwrap()]);
    assert_mentions(&stderr, &["error:", "pulse file", "no_such_pulse.csv"]);
}

#[test]
fn malformed_pulse_file() {
    let path = scratch("cli_errors", "bad_pulse.csv");
    std::fs::write(&path, "time,acceleration\n0,0\n0.1,ten\n").unwrap();
    let stderr = fails(&["eject", "--pulse", path.to_str().unwrap()]);
    assert_mentions(&stderr, &["error:", "line 3", "ten"]);
    std::fs::write(&path, "time,acceleration\n0,0\n0.1,1\n0.05,2\n").unwrap();
    let stderr = fails(&["eject", "--pulse", path.to_str().unwrap()]);
    assert_mentions(&stderr, &["error:", "increase"]);
}

#[test]
fn malformed_subject_files() {
    let path = scratch("cli_errors", "broken.toml");
    std::fs::write(&path, "alpha = [not toml").unwrap();
    let stderr = fails(&["eject", "--subject", path.to_str().unwrap()]);
    assert_mentions(&stderr, &["error:", "TOML"]);

    // A valid file except for one negative mass: the message names the field.
    let template = stdout_of(&["subject"]);
    let path = scratch("cli_errors", "negative_mass.toml");
    std::fs::write(&path, template.replace("T7 = ", "T7 = -")).unwrap();
    let stderr = fails(&["eject", "--subject", path.to_str().unwrap()]);
    assert_mentions(&stderr, &["error:", "masses.T7"]);
    let stderr = fails(&["modes", "--subject", path.to_str().unwrap()]);
    assert_mentions(&stderr, &["masses.T7"]);

    let stderr = fails(&[
        "eject",
        "--subject",
        scratch("cli_errors", "absent.json").to_str().unwrap(),
    ]);
    assert_mentions(&stderr, &["error:", "absent.json"]);
}

#[test]
fn invalid_numbers() {
    let stderr = fails(&["eject", "--critical-time", "-0.25"]);
    assert_mentions(&stderr, &["error:", "critical time", "-0.25"]);
    let stderr = fails(&["eject", "--tail-height", "0"]);
    assert_mentions(&stderr, &["error:", "tail height"]);
    let stderr = fails(&["eject", "--tail-distance", "10", "--speed", "-300"]);
    assert_mentions(&stderr, &["error:", "speed"]);
    let stderr = fails(&["eject", "--step", "0"]);
    assert_mentions(&stderr, &["error:", "--step"]);
    let stderr = fails(&["eject", "--stop-time", "0.5", "--step", "0.0003"]);
    assert_mentions(&stderr, &["error:", "whole number of steps"]);
    let stderr = fails(&["eject", "--gravity", "-1"]);
    assert_mentions(&stderr, &["error:", "gravity"]);
    let stderr = fails(&["eject", "--cushion-k", "-5"]);
    assert_mentions(&stderr, &["error:", "cushion.k"]);
    let stderr = fails(&["eject", "--critical-time", "abc"]);
    assert_mentions(&stderr, &["error:", "abc"]);
    let stderr = fails(&["critical-time", "--lengths", "10,-5"]);
    assert_mentions(&stderr, &["error:", "tail distance"]);
    let stderr = fails(&["critical-time", "--mass", "0"]);
    assert_mentions(&stderr, &["error:", "mass"]);
    let stderr = fails(&["critical-time", "--speed-min", "300", "--speed-max", "200"]);
    assert_mentions(&stderr, &["error:", "--speed-max"]);
}

#[test]
fn unknown_or_conflicting_options() {
    let stderr = fails(&["eject", "--solver", "runge-kutta"]);
    assert_mentions(&stderr, &["error:", "runge-kutta", "exact", "newmark"]);
    let stderr = fails(&["eject", "--newmark-step", "0.001"]);
    assert_mentions(&stderr, &["error:", "--solver newmark"]);
    let stderr = fails(&["eject", "--solver", "newmark", "--newmark-beta", "0.9"]);
    assert_mentions(&stderr, &["error:", "beta"]);
    let stderr = fails(&["eject", "--pulse", "p.csv", "--tail-height", "2"]);
    assert_mentions(&stderr, &["error:", "--tail-height"]);
    let stderr = fails(&["eject", "--speed", "300"]);
    assert_mentions(&stderr, &["error:", "--tail-distance"]);
    let stderr = fails(&["eject", "--pulse-unit", "g"]);
    assert_mentions(&stderr, &["error:", "--pulse"]);
    let stderr = fails(&["eject", "--pulse", "p.csv", "--pulse-unit", "furlongs"]);
    assert_mentions(&stderr, &["error:", "furlongs"]);
    let stderr = fails(&["launch"]);
    assert_mentions(&stderr, &["error:", "launch"]);
    let stderr = fails(&["modes", "--count", "0"]);
    assert_mentions(&stderr, &["error:", "--count"]);
}

#[test]
fn unwritable_outputs() {
    // A directory where the CSV file should be, a file where the plot directory should be.
    let dir = scratch("cli_errors", "a_directory");
    std::fs::create_dir_all(&dir).unwrap();
    let stderr = fails(&["eject", "--step", "0.01", "--csv", dir.to_str().unwrap()]);
    assert_mentions(&stderr, &["error:", "a_directory"]);
    let file = scratch("cli_errors", "a_file");
    std::fs::write(&file, "x").unwrap();
    let stderr = fails(&["plots", file.to_str().unwrap(), "--step", "0.01"]);
    assert_mentions(&stderr, &["error:", "a_file"]);
}

#[test]
fn filter_needs_a_valid_class_and_a_uniform_pulse_file() {
    let path = scratch("cli_errors", "uneven_pulse.csv");
    std::fs::write(&path, "time,acceleration\n0,0\n0.0001,1\n0.0003,2\n").unwrap();
    let file = path.to_str().unwrap();
    let stderr = fails(&["eject", "--pulse", file, "--filter-cfc", "100"]);
    assert_mentions(&stderr, &["error:", "60, 180, 600 or 1000"]);
    let stderr = fails(&["eject", "--pulse", file, "--filter-cfc", "60"]);
    assert_mentions(&stderr, &["error:", "uniform sampling"]);
    let stderr = fails(&["eject", "--filter-cfc", "60"]);
    assert_mentions(&stderr, &["--pulse"]);
}

#[test]
fn an_ambiguous_first_line_of_a_pulse_file_is_refused_naming_it() {
    let path = scratch("cli_errors", "ambiguous_pulse.csv");
    // One number and one word: a header with a numeric name, or data with a typo?
    for (text, line) in [
        ("0,acceleration\n0.1,1\n0.2,0\n", "line 1"),
        ("# a comment\ntime,5\n0.1,1\n0.2,0\n", "line 2"),
        // One field where the rows have two.
        ("time\n0,1\n0.1,0\n", "line 1"),
        ("0\n0,1\n0.1,0\n", "line 1"),
    ] {
        std::fs::write(&path, text).unwrap();
        let stderr = fails(&["eject", "--pulse", path.to_str().unwrap()]);
        assert_mentions(&stderr, &["error:", "ambiguous_pulse.csv", line, "header"]);
    }
}

#[test]
fn a_critical_time_too_short_is_named_not_reported_as_a_nan_acceleration() {
    for t in ["1e-300", "0.01"] {
        let stderr = fails(&["eject", "--critical-time", t]);
        assert_mentions(
            &stderr,
            &["critical time", t, "too short", "at least 0.0495 s"],
        );
        assert!(!stderr.contains("NaN"), "{stderr}");
    }
}

#[test]
fn numbers_in_messages_are_in_their_shortest_form() {
    let stderr = fails(&["eject", "--stop-time", "1e300"]);
    assert_mentions(&stderr, &["1e300 s", "too many"]);
    assert!(!stderr.contains("00000000000000000000"), "{stderr}");
}

#[test]
fn a_history_too_large_for_memory_is_refused_not_aborted() {
    // Beyond the bound: refused from the count alone.
    let stderr = fails(&["eject", "--step", "1e-8"]);
    assert_mentions(&stderr, &["50000000 output samples", "GB", "--step"]);
    // Within the bound, under a 2 GB address-space limit: the allocation is tried and refused.
    let script = format!(
        "ulimit -v 2000000 && exec '{}' eject --step 1.25e-7",
        env!("CARGO_BIN_EXE_spine-ejection")
    );
    let out = std::process::Command::new("sh")
        .args(["-c", &script])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert_mentions(&stderr, &["4000000 output samples", "cannot allocate"]);
}

/// Every option that sets a parameter goes through the parameter's one range check, as
/// `--set` does; the message names the option and the parameter.
#[test]
fn dedicated_options_are_checked_against_the_declared_ranges() {
    for (option, value, parameter) in [
        ("--k-bottom", "1.1e9", "cushion.k_bottom"),
        ("--k-bottom", "999", "cushion.k_bottom"),
        ("--bottom-out", "0.21", "cushion.bottom_out"),
        ("--bottom-out", "0.0009", "cushion.bottom_out"),
        ("--bottom-out", "1e-320", "cushion.bottom_out"),
        ("--cushion-k", "1e12", "cushion.k"),
        ("--cushion-c", "-1", "cushion.c"),
        ("--gravity", "1e3", "gravity"),
        ("--occupant-mass", "39", "occupant.mass"),
    ] {
        let stderr = fails(&["eject", "--step", "1e-3", option, value]);
        assert_mentions(&stderr, &[option, parameter, "outside its range"]);
        assert!(!stderr.contains("00000000000000000000"), "{stderr}");
    }
    let stderr = fails(&["eject", "--solver", "newmark", "--newmark-gamma", "7"]);
    assert_mentions(
        &stderr,
        &["--newmark-gamma", "newmark.gamma", "outside its range"],
    );
}

/// Two options that give one parameter different values, or a setting whose switch another
/// option turns off, are refused naming both, as `--percentile 5 --occupant-mass 80` is.
#[test]
fn contradictory_options_are_refused_naming_both() {
    for (args, named) in [
        (
            &["--occupant-mass", "90", "--set", "occupant.mass=80"][..],
            &["--occupant-mass", "--set occupant.mass=80"][..],
        ),
        (
            &["--percentile", "5", "--set", "occupant.mass=80"],
            &["--percentile 5", "--set occupant.mass=80"],
        ),
        (
            &["--separation", "--set", "cushion=false"],
            &["--separation", "--set cushion=false", "cushion = true"],
        ),
        (
            &["--bottoming", "--set", "cushion.bottoming=false"],
            &["--bottoming", "--set cushion.bottoming=false"],
        ),
        (
            &["--cushion", "--set", "cushion=false"],
            &["--cushion", "--set cushion=false"],
        ),
        (
            &["--cushion-k", "2e5", "--set", "cushion=false"],
            &["--cushion-k", "--set cushion=false", "cushion = true"],
        ),
        (
            &["--cushion-c", "2e3", "--set", "cushion.c=3e3"],
            &["--cushion-c", "--set cushion.c=3e3"],
        ),
        (
            &["--k-bottom", "1e7", "--set", "cushion.bottoming=false"],
            &[
                "--k-bottom",
                "--set cushion.bottoming=false",
                "cushion.bottoming = true",
            ],
        ),
        (
            &["--bottom-out", "0.02", "--set", "cushion=false"],
            &["--bottom-out", "--set cushion=false", "cushion = true"],
        ),
        (
            &["--gravity", "9.81", "--set", "gravity=0"],
            &["--gravity", "--set gravity=0"],
        ),
        (
            &["--solver", "newmark", "--set", "solver=exact"],
            &["--solver newmark", "--set solver=exact"],
        ),
        (
            &["--set", "cushion.k=1e5", "--set", "cushion.k=2e5"],
            &["--set cushion.k=1e5", "--set cushion.k=2e5"],
        ),
        (
            &["--set", "cushion.separation=true", "--set", "cushion=false"],
            &["--set cushion.separation=true", "--set cushion=false"],
        ),
        (
            &["--newmark-gamma", "0.6"],
            &["--newmark-gamma", "--solver newmark"],
        ),
        (
            &["--set", "newmark.beta=0.3"],
            &["--set newmark.beta=0.3", "--solver newmark"],
        ),
    ] {
        let mut all = vec!["eject", "--step", "1e-3"];
        all.extend_from_slice(args);
        let stderr = fails(&all);
        assert_mentions(&stderr, named);
    }
    // `modes` takes the same model options, under the same rule.
    let stderr = fails(&["modes", "--separation", "--set", "cushion=false"]);
    assert_mentions(&stderr, &["--separation", "--set cushion=false"]);
}
