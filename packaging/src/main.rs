//! `cargo run --release -p packaging`: builds the release cdylib of `spine-ejection` and zips it,
//! with the repository's modelDescription.xml and the rendered documentation, into
//! `<target>/fmu/SpineEjection.fmu`.
//!
//! The target directory is the one cargo itself uses (`cargo metadata`), so CARGO_TARGET_DIR and
//! `build.target-dir` are honoured. The documentation's variable tables are rendered from
//! modelDescription.xml, the single source of truth for the interface.

mod archive;
mod doc;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The root package whose cdylib is the FMU binary.
const ROOT_PACKAGE: &str = "spine-ejection";
/// File name of the cdylib cargo writes on Linux.
const CDYLIB_NAME: &str = "libspine_ejection.so";
/// FMI 2.0 platform folder of a 64-bit Linux binary.
const PLATFORM: &str = "linux64";

fn main() -> ExitCode {
    match run() {
        Ok(path) => {
            println!("wrote {}", path.display());
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("packaging: error: {message}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root: the parent of this crate's manifest directory.
fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("packaging/ lies inside the workspace")
        .to_path_buf()
}

/// The cargo that runs us (cargo sets CARGO for `cargo run`), else the one on PATH.
fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

fn run() -> Result<PathBuf, String> {
    if std::env::args().len() > 1 {
        return Err("takes no arguments: run it as `cargo run --release -p packaging`".into());
    }
    let root = workspace_root();
    let model_description = root.join("modelDescription.xml");
    let template = root.join("documentation").join("index.html");
    // Read the inputs first, so that a missing file is reported before a long build.
    let xml = read_text(&model_description, "the FMU's model description")?;
    let template_text = read_text(&template, "the documentation template")?;
    let interface =
        doc::Interface::parse(&xml).map_err(|e| format!("{}: {e}", model_description.display()))?;
    let html = doc::render(&template_text, &interface)
        .map_err(|e| format!("{}: {e}", template.display()))?;

    build_cdylib(&root)?;
    let target = target_directory(&root)?;
    let library = target.join("release").join(CDYLIB_NAME);
    if !library.is_file() {
        return Err(format!(
            "the release build succeeded but {} does not exist; does {ROOT_PACKAGE} still declare \
             crate-type = [\"cdylib\", ...] in its [lib] section?",
            library.display()
        ));
    }
    let binary =
        std::fs::read(&library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;

    let fmu = target
        .join("fmu")
        .join(format!("{}.fmu", interface.model_identifier));
    let entries = [
        archive::Entry::new("modelDescription.xml", xml.into_bytes()),
        archive::Entry::new(
            format!("binaries/{PLATFORM}/{}.so", interface.model_identifier),
            binary,
        )
        .executable(),
        archive::Entry::new("documentation/index.html", html.into_bytes()),
    ];
    archive::write(&fmu, &entries)?;
    Ok(fmu)
}

fn read_text(path: &Path, what: &str) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("cannot read {what} {}: {e}", path.display()))
}

/// `cargo build --release --lib -p spine-ejection`, its output passed through.
fn build_cdylib(root: &Path) -> Result<(), String> {
    let cargo = cargo();
    let status = Command::new(&cargo)
        .args(["build", "--release", "--lib", "-p", ROOT_PACKAGE])
        .current_dir(root)
        .status()
        .map_err(|e| format!("cannot start `{cargo} build`: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "`cargo build --release --lib -p {ROOT_PACKAGE}` failed ({status}); see its errors above"
        ))
    }
}

/// The target directory cargo uses for this workspace.
fn target_directory(root: &Path) -> Result<PathBuf, String> {
    let cargo = cargo();
    let output = Command::new(&cargo)
        .args(["metadata", "--format-version", "1", "--no-deps"])
        .current_dir(root)
        .output()
        .map_err(|e| format!("cannot start `{cargo} metadata`: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "`cargo metadata` failed ({}): {}",
            output.status,
            String::from_utf8_lossy(&output.stderr).trim()
        ));
    }
    parse_target_directory(&output.stdout)
}

fn parse_target_directory(metadata: &[u8]) -> Result<PathBuf, String> {
    let value: serde_json::Value = serde_json::from_slice(metadata)
        .map_err(|e| format!("`cargo metadata` printed something that is not JSON: {e}"))?;
    value
        .get("target_directory")
        .and_then(|t| t.as_str())
        .map(PathBuf::from)
        .ok_or_else(|| "`cargo metadata` gave no target_directory".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn target_directory_comes_from_cargo_metadata() {
        let json = br#"{"packages":[],"target_directory":"/tmp/some target","version":1}"#;
        assert_eq!(
            parse_target_directory(json).unwrap(),
            PathBuf::from("/tmp/some target")
        );
        assert!(
            parse_target_directory(b"{}")
                .unwrap_err()
                .contains("target_directory")
        );
        assert!(
            parse_target_directory(b"warning: oops")
                .unwrap_err()
                .contains("not JSON")
        );
    }

    #[test]
    fn real_cargo_metadata_names_a_target_directory() {
        let target = target_directory(&workspace_root()).unwrap();
        assert!(target.is_absolute(), "{}", target.display());
        if let Ok(dir) = std::env::var("CARGO_TARGET_DIR") {
            let dir = PathBuf::from(dir);
            let expected = if dir.is_absolute() {
                dir
            } else {
                workspace_root().join(dir)
            };
            assert_eq!(target, expected);
        }
    }

    #[test]
    fn the_repository_template_renders_against_the_repository_model_description() {
        let root = workspace_root();
        let Ok(xml) = std::fs::read_to_string(root.join("modelDescription.xml")) else {
            // Before the FMI layer exists there is nothing to render; packaging itself fails
            // with a clear message in that case.
            return;
        };
        let template = std::fs::read_to_string(root.join("documentation/index.html")).unwrap();
        let interface = doc::Interface::parse(&xml).unwrap();
        assert_eq!(interface.model_identifier, "SpineEjection");
        let html = doc::render(&template, &interface).unwrap();
        for name in [
            "seat_acceleration",
            "L5_S1.compression",
            "Head.m",
            "seat_force",
        ] {
            assert!(html.contains(&format!("<code>{name}</code>")), "{name}");
        }
        assert!(
            !html.contains("<!-- fmu:"),
            "a placeholder was left unrendered"
        );
    }
}
