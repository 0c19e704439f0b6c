//! `cargo run --release -p packaging`: builds the release cdylib `spine-ejection-fmu` (fmu/: the
//! model with its `fmi` feature only, no command-line crate) and zips it,
//! with its model description and the rendered documentation, into two FMUs:
//! `<target>/fmu/SpineEjection-fmi3.fmu` (FMI 3.0, fmi3/modelDescription.xml) and
//! `<target>/fmu/SpineEjection.fmu` (FMI 2.0, modelDescription.xml), printing `wrote <path>` for
//! each, the FMI 2.0 one last. One library exports both symbol sets.
//!
//! `cargo run --release -p packaging -- model-description` rewrites modelDescription.xml,
//! fmi3/modelDescription.xml and the variable list of docs/fmu.md from the interface's
//! description (see [`model_description`], [`variable_list`]); packaging refuses committed files
//! that are not what it writes.
//!
//! The target directory is the one cargo itself uses (`cargo metadata`), so CARGO_TARGET_DIR and
//! `build.target-dir` are honoured. The documentation's variable tables are rendered from the
//! same description as each FMU's model description.

mod archive;
mod doc;
mod model_description;
mod variable_list;

use model_description::{COMMAND, FMI2_PATH, FMI3_PATH, Written};

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The workspace member whose cdylib is the FMU binary (fmu/).
const FMU_PACKAGE: &str = "spine-ejection-fmu";
/// File name of the cdylib cargo writes on Linux.
const CDYLIB_NAME: &str = "libspine_ejection_fmu.so";
/// FMI 2.0 platform folder of a 64-bit Linux binary.
const PLATFORM_FMI2: &str = "linux64";
/// FMI 3.0 platform tuple of a 64-bit Linux binary.
const PLATFORM_FMI3: &str = "x86_64-linux";

fn main() -> ExitCode {
    match run() {
        Ok(written) => {
            for path in written {
                println!("wrote {}", path.display());
            }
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

fn run() -> Result<Vec<PathBuf>, String> {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    let root = workspace_root();
    match arguments.as_slice() {
        [] => package(&root),
        [command] if command == COMMAND => write_model_descriptions(&root),
        _ => Err(format!(
            "unexpected arguments {arguments:?}: `cargo run --release -p packaging` writes both \
             FMUs, `cargo run --release -p packaging -- {COMMAND}` rewrites {FMI2_PATH}, \
             {FMI3_PATH} and the variable list of {}",
            variable_list::FMU_MD_PATH
        )),
    }
}

/// docs/fmu.md with its variable list written from `written`.
fn fmu_md(root: &Path, written: &Written) -> Result<String, String> {
    let document = read_text(&root.join(variable_list::FMU_MD_PATH), "the FMU document")?;
    let list = variable_list::markdown(
        &doc::Interface::new(false, written),
        &doc::Interface::new(true, written),
    );
    variable_list::with_list(&document, &list)
}

fn write_model_descriptions(root: &Path) -> Result<Vec<PathBuf>, String> {
    let written = model_description::write()?;
    let fmu_md = fmu_md(root, &written)?;
    let mut paths = Vec::new();
    for (file, text) in [
        (FMI2_PATH, written.fmi2),
        (FMI3_PATH, written.fmi3),
        (variable_list::FMU_MD_PATH, fmu_md),
    ] {
        let path = root.join(file);
        let folder = path.parent().expect("a model description lies in a folder");
        std::fs::create_dir_all(folder)
            .map_err(|e| format!("cannot create {}: {e}", folder.display()))?;
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        paths.push(path);
    }
    Ok(paths)
}

/// One FMU to write: its file name, binary folder and name, model description and
/// documentation page.
struct Fmu {
    file_name: String,
    model_identifier: String,
    platform: &'static str,
    model_description: String,
    documentation: String,
}

impl Fmu {
    fn new(fmi3: bool, written: &Written, template: &str) -> Result<Self, String> {
        let interface = doc::Interface::new(fmi3, written);
        let documentation = doc::render(template, &interface)
            .map_err(|e| format!("documentation/index.template.html: {e}"))?;
        let id = &interface.model_identifier;
        Ok(Self {
            file_name: if fmi3 {
                format!("{id}-fmi3.fmu")
            } else {
                format!("{id}.fmu")
            },
            model_identifier: id.clone(),
            platform: if fmi3 { PLATFORM_FMI3 } else { PLATFORM_FMI2 },
            model_description: if fmi3 {
                written.fmi3.clone()
            } else {
                written.fmi2.clone()
            },
            documentation,
        })
    }
}

fn package(root: &Path) -> Result<Vec<PathBuf>, String> {
    let template_path = root.join("documentation").join("index.template.html");
    // Check the inputs first, so that a stale file is reported before a long build.
    let template = read_text(&template_path, "the documentation template")?;
    let written = model_description::write()?;
    for (file, text) in [(FMI2_PATH, &written.fmi2), (FMI3_PATH, &written.fmi3)] {
        let path = root.join(file);
        if read_text(&path, "the model description")? != *text {
            return Err(format!(
                "{} is not what the interface's description gives: run `cargo run --release -p \
                 packaging -- {COMMAND}` and commit the result",
                path.display()
            ));
        }
    }
    if read_text(&root.join(variable_list::FMU_MD_PATH), "the FMU document")?
        != fmu_md(root, &written)?
    {
        return Err(format!(
            "the variable list of {} is not what the interface's description gives: run `cargo \
             run --release -p packaging -- {COMMAND}` and commit the result",
            variable_list::FMU_MD_PATH
        ));
    }
    let fmus = [
        Fmu::new(true, &written, &template)?,
        Fmu::new(false, &written, &template)?,
    ];

    build_cdylib(root)?;
    let target = target_directory(root)?;
    let library = target.join("release").join(CDYLIB_NAME);
    if !library.is_file() {
        return Err(format!(
            "the release build succeeded but {} does not exist; does {FMU_PACKAGE} still declare \
             crate-type = [\"cdylib\"] in its [lib] section?",
            library.display()
        ));
    }
    let binary =
        std::fs::read(&library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;

    let mut written_paths = Vec::new();
    for fmu in fmus {
        let path = target.join("fmu").join(&fmu.file_name);
        let entries = [
            archive::Entry::new("modelDescription.xml", fmu.model_description.into_bytes()),
            archive::Entry::new(
                format!("binaries/{}/{}.so", fmu.platform, fmu.model_identifier),
                binary.clone(),
            )
            .executable(),
            archive::Entry::new("documentation/index.html", fmu.documentation.into_bytes()),
        ];
        archive::write(&path, &entries)?;
        written_paths.push(path);
    }
    Ok(written_paths)
}

fn read_text(path: &Path, what: &str) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("cannot read {what} {}: {e}", path.display()))
}

/// `cargo build --release --lib -p spine-ejection-fmu`, its output passed through. Built alone, the
/// package gets only the features it asks for (`spine-ejection` with `fmi`): the command line's
/// crates are not compiled, whatever else the workspace builds.
fn build_cdylib(root: &Path) -> Result<(), String> {
    let cargo = cargo();
    let status = Command::new(&cargo)
        .args(["build", "--release", "--lib", "-p", FMU_PACKAGE])
        .current_dir(root)
        .status()
        .map_err(|e| format!("cannot start `{cargo} build`: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "`cargo build --release --lib -p {FMU_PACKAGE}` failed ({status}); see its errors above"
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

    /// Both pages from the repository's template: each names its version, the FMI 3.0 one
    /// translates the template's FMI 2.0 wording and lists `time`.
    #[test]
    fn the_repository_template_renders_both_pages() {
        let root = workspace_root();
        let template =
            std::fs::read_to_string(root.join("documentation/index.template.html")).unwrap();
        let written = model_description::write().unwrap();
        let fmi2 = Fmu::new(false, &written, &template).unwrap();
        let fmi3 = Fmu::new(true, &written, &template).unwrap();
        assert_eq!(fmi2.file_name, "SpineEjection.fmu");
        assert_eq!(fmi3.file_name, "SpineEjection-fmi3.fmu");
        for (fmu, version) in [(&fmi2, "2.0"), (&fmi3, "3.0")] {
            let html = &fmu.documentation;
            assert!(html.contains(&format!("An FMI {version} FMU")), "{version}");
            for name in ["seat_acceleration", "L5_S1.compression", "Head.m", "solver"] {
                assert!(html.contains(&format!("<code>{name}</code>")), "{name}");
            }
            assert!(
                !html.contains("<!-- fmu:"),
                "a placeholder was left unrendered"
            );
        }
        assert!(
            !fmi2.documentation.contains("fmi3"),
            "an FMI 3.0 note on the FMI 2.0 page"
        );
        // The sections before "All variables" name every output and parameter family.
        let section = |html: &'_ str, id: &str| -> String {
            let start = html.find(&format!("<h2 id=\"{id}\">")).unwrap();
            let end = start + 4 + html[start + 4..].find("<h2 ").unwrap();
            html[start..end].to_string()
        };
        let html = &fmi2.documentation;
        let interface = section(html, "interface");
        for name in [
            "&lt;disc&gt;.risk",
            "risk_max",
            "risk_level",
            "cushion.force",
            "DRI_injury_probability",
        ] {
            assert!(
                interface.contains(&format!("<code>{name}</code>")),
                "{name}"
            );
        }
        let parameters = section(html, "parameters");
        for name in ["occupant.mass", "cushion.separation", "cushion.k_bottom"] {
            assert!(
                parameters.contains(&format!("<code>{name}</code>")),
                "{name}"
            );
        }
        // Out-of-range parameters are refused by their setter, the input is used with a Warning
        // (src/interface/values.rs, set_real).
        assert!(parameters.contains("is refused by the <code>fmi2SetReal</code>"));
        assert!(
            parameters.contains(
                "is used, and\n<code>fmi2SetReal</code> answers <code>fmi2Warning</code>"
            )
        );
        let states = spine_ejection::interface::variables::STATE_VECTOR.len();
        assert!(html.contains(&format!("integrates {states} continuous states")));
        let html = &fmi3.documentation;
        assert!(
            html.contains("<code>fmi2SetReal / fmi2GetReal</code> &rarr; <code>fmi3SetFloat64")
        );
        assert!(html.contains("<code>time</code> (value reference 251)"));
        assert!(html.contains("<code>fmi3SetDebugLogging</code>"));
        assert!(html.contains("Instantiation token"));
    }
}
