//! What each product compiles, from cargo's own dependency graph (`cargo tree`, no build):
//! the FMU's shared library and the Python extension compile none of the command line's crates,
//! the Python extension not the FMI functions either, and the default members of the workspace
//! (a plain `cargo test`) need no libclang. The exported symbols themselves are checked by
//! tests/run-all.sh's `python` step (`nm -D` of the built module) and by fmu-tests'
//! fmi_signatures.

use std::path::Path;
use std::process::Command;

/// Crates only the command line uses (the root package's `cli` feature).
const CLI_CRATES: [&str; 4] = ["clap", "indicatif", "ctrlc", "plotters"];

/// `cargo tree --locked --prefix none --format '{p}|{f}'` with `arguments`, run in the
/// workspace root, as (package name, enabled features) per line. `--locked`: a stale lock file
/// fails here rather than being rewritten.
fn tree(arguments: &[&str]) -> Vec<(String, String)> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(&cargo)
        .args([
            "tree", "--locked", "--prefix", "none", "--format", "{p}|{f}",
        ])
        .args(arguments)
        .current_dir(Path::new(env!("CARGO_MANIFEST_DIR")))
        .output()
        .unwrap_or_else(|e| panic!("cannot start `{cargo} tree`: {e}"));
    assert!(
        output.status.success(),
        "`cargo tree {}` failed: {}",
        arguments.join(" "),
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout)
        .unwrap()
        .lines()
        .filter_map(|line| {
            let (package, features) = line.split_once('|')?;
            let name = package.split_whitespace().next()?.to_owned();
            Some((name, features.trim_end_matches(" (*)").to_owned()))
        })
        .collect()
}

fn names(tree: &[(String, String)]) -> Vec<&str> {
    tree.iter().map(|(name, _)| name.as_str()).collect()
}

/// The features cargo enables on `spine-ejection` in `tree`.
fn root_features(tree: &[(String, String)]) -> Vec<&str> {
    let (_, features) = tree
        .iter()
        .find(|(name, _)| name == "spine-ejection")
        .expect("spine-ejection is in the graph");
    features.split(',').filter(|f| !f.is_empty()).collect()
}

#[test]
fn the_fmu_library_compiles_the_fmi_functions_and_no_command_line_crate() {
    let graph = tree(&["-e", "normal", "-p", "spine-ejection-fmu"]);
    assert_eq!(root_features(&graph), ["fmi"]);
    let names = names(&graph);
    for crate_name in CLI_CRATES {
        assert!(!names.contains(&crate_name), "{crate_name} in {names:?}");
    }
}

#[test]
fn the_python_extension_compiles_neither_the_fmi_functions_nor_the_command_line() {
    let graph = tree(&["-e", "normal", "--manifest-path", "python/Cargo.toml"]);
    assert_eq!(root_features(&graph), Vec::<&str>::new());
    let names = names(&graph);
    assert!(names.contains(&"pyo3"), "{names:?}");
    for crate_name in CLI_CRATES {
        assert!(!names.contains(&crate_name), "{crate_name} in {names:?}");
    }
}

#[test]
fn the_command_line_is_a_default_feature() {
    let graph = tree(&["-e", "normal", "-p", "spine-ejection", "--depth", "1"]);
    let mut features = root_features(&graph);
    features.sort_unstable();
    assert_eq!(features, ["cli", "default", "fmi"]);
    assert!(names(&graph).contains(&"clap"));
}

#[test]
fn a_plain_cargo_test_builds_no_bindgen() {
    // Every edge kind (normal, build, dev) of the default members, as `cargo test` builds them.
    let graph = tree(&[
        "-p",
        "spine-ejection",
        "-p",
        "packaging",
        "-p",
        "spine-ejection-fmu",
    ]);
    let names = names(&graph);
    assert!(
        names.contains(&"criterion"),
        "dev-dependencies are in the graph: {names:?}"
    );
    for crate_name in ["bindgen", "clang-sys", "fmi-sys"] {
        assert!(!names.contains(&crate_name), "{crate_name} in {names:?}");
    }
}

/// The target directory `cargo metadata` gives for `manifest`, run from the repository root as
/// `pip install .` runs maturin, with CARGO_TARGET_DIR unset.
fn target_directory(manifest: &str) -> String {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(&cargo)
        .args([
            "metadata",
            "--no-deps",
            "--format-version",
            "1",
            "--manifest-path",
            manifest,
        ])
        .env_remove("CARGO_TARGET_DIR")
        .current_dir(Path::new(env!("CARGO_MANIFEST_DIR")))
        .output()
        .unwrap_or_else(|e| panic!("cannot start `{cargo} metadata`: {e}"));
    assert!(
        output.status.success(),
        "`cargo metadata --manifest-path {manifest}` failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let text = String::from_utf8(output.stdout).unwrap();
    let key = "\"target_directory\":\"";
    let start = text.find(key).expect("a target_directory") + key.len();
    text[start..start + text[start..].find('"').unwrap()].to_owned()
}

#[test]
fn pip_install_builds_the_python_extension_in_the_workspace_target_directory() {
    // So that the dependencies the workspace has built are not compiled a second time.
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    assert_eq!(
        target_directory("python/Cargo.toml"),
        root.join("target").to_str().unwrap()
    );
    assert_eq!(
        target_directory("Cargo.toml"),
        root.join("target").to_str().unwrap()
    );
}
