//! The person being modelled: segment masses, disc stiffnesses and Rayleigh damping.
//!
//! The built-in subject is the paper's (Tables I and II). Another subject can be loaded from a
//! JSON or TOML file whose masses and stiffnesses are keyed by anatomical level name.

use indexmap::IndexMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::Error;
use crate::parameter::Parameter;

// The levels' names and counts, named here with the subject whose arrays they size.
pub use crate::levels::{BODY_COUNT, BODY_NAMES, DISC_COUNT, DISC_NAMES};

/// Paper Table I, translational masses (kg).
const PAPER_MASSES: [f64; BODY_COUNT] = [
    4.5, 0.815, 0.815, 0.815, 0.815, 0.815, 0.9, 1.2, 2.114, 1.829, 1.915, 1.819, 1.93, 1.948,
    1.308, 1.326, 1.417, 1.352, 0.3184, 0.3329, 0.2842, 0.3420, 0.4325, 0.5621, 0.4659, 16.877,
];

/// Paper Table II, axial stiffnesses k_x (10⁶ N/m).
const PAPER_STIFFNESSES_MN_PER_M: [f64; DISC_COUNT] = [
    0.55, 0.33, 0.7, 0.76, 0.794, 0.967, 1.014, 1.334, 0.7, 1.2, 1.5, 2.1, 1.9, 1.8, 1.5, 1.5, 1.5,
    1.5, 1.5, 1.8, 2.13, 2.0, 2.0, 1.87, 1.47,
];

/// The paper's mass-proportional Rayleigh coefficient α (1/s), in C = αM + βK.
pub const PAPER_ALPHA: f64 = 19.475;
/// The paper's stiffness-proportional Rayleigh coefficient β (s), in C = αM + βK.
pub const PAPER_BETA: f64 = 2.65e-3;

/// Whole-body mass (kg) of the person the paper's subject stands for: a 50th-percentile male
/// (the reference mass of the occupant scaling).
pub const PAPER_BODY_MASS: f64 = 77.7;

/// Masses, stiffnesses and damping of one person.
#[derive(Debug, Clone, PartialEq)]
pub struct Subject {
    /// Body masses (kg), top to bottom, `BODY_NAMES` order.
    pub masses: [f64; BODY_COUNT],
    /// Disc axial stiffnesses (N/m), `DISC_NAMES` order.
    pub stiffnesses: [f64; DISC_COUNT],
    /// Mass-proportional Rayleigh coefficient (1/s).
    pub alpha: f64,
    /// Stiffness-proportional Rayleigh coefficient (s).
    pub beta: f64,
}

/// The file form of a subject: levels by name, top to bottom, so a file reads like the paper's
/// tables.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SubjectFile {
    /// 1/s
    alpha: f64,
    /// s
    beta: f64,
    /// kg, by body name
    masses: IndexMap<String, f64>,
    /// N/m, by disc name
    stiffnesses: IndexMap<String, f64>,
}

impl Default for Subject {
    fn default() -> Self {
        Self::paper()
    }
}

impl Subject {
    /// The paper's subject (Tables I and II, α = 19.475 s⁻¹, β = 2.65 ms).
    pub fn paper() -> Self {
        Self {
            masses: PAPER_MASSES,
            stiffnesses: PAPER_STIFFNESSES_MN_PER_M.map(|k| k * 1e6),
            alpha: PAPER_ALPHA,
            beta: PAPER_BETA,
        }
    }

    /// Loads a subject from a `.json` or `.toml` file and validates it.
    pub fn from_file(path: &Path) -> Result<Self, Error> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::Io(format!("cannot read subject file {}: {e}", path.display())))?;
        match path.extension().and_then(|e| e.to_str()) {
            Some("json") => Self::from_json_str(&text),
            Some("toml") => Self::from_toml_str(&text),
            _ => Err(Error::InvalidSubject(format!(
                "subject file {} must end in .json or .toml",
                path.display()
            ))),
        }
    }

    /// Parses a subject from the JSON file form and validates it.
    pub fn from_json_str(text: &str) -> Result<Self, Error> {
        let file: SubjectFile = serde_json::from_str(text)
            .map_err(|e| Error::InvalidSubject(format!("malformed JSON subject: {e}")))?;
        Self::from_file_form(file)
    }

    /// Parses a subject from the TOML file form and validates it.
    pub fn from_toml_str(text: &str) -> Result<Self, Error> {
        let file: SubjectFile = toml::from_str(text)
            .map_err(|e| Error::InvalidSubject(format!("malformed TOML subject: {e}")))?;
        Self::from_file_form(file)
    }

    /// The subject in the TOML file form (a template for a user's own subject).
    pub fn to_toml_string(&self) -> String {
        toml::to_string(&self.to_file_form()).expect("a subject always serialises")
    }

    /// The subject in the JSON file form.
    pub fn to_json_string(&self) -> String {
        serde_json::to_string_pretty(&self.to_file_form()).expect("a subject always serialises")
    }

    fn to_file_form(&self) -> SubjectFile {
        let named = |names: &[&str], values: &[f64]| {
            names
                .iter()
                .zip(values)
                .map(|(n, v)| (n.to_string(), *v))
                .collect()
        };
        SubjectFile {
            alpha: self.alpha,
            beta: self.beta,
            masses: named(&BODY_NAMES, &self.masses),
            stiffnesses: named(&DISC_NAMES, &self.stiffnesses),
        }
    }

    fn from_file_form(file: SubjectFile) -> Result<Self, Error> {
        let subject = Self {
            masses: by_level("masses", &BODY_NAMES, &file.masses)?,
            stiffnesses: by_level("stiffnesses", &DISC_NAMES, &file.stiffnesses)?,
            alpha: file.alpha,
            beta: file.beta,
        };
        subject.validate()?;
        Ok(subject)
    }

    /// Checks every mass, stiffness and damping coefficient against its range from
    /// [`crate::limits`]; the error names the parameter.
    pub fn validate(&self) -> Result<(), Error> {
        for (i, &m) in self.masses.iter().enumerate() {
            Parameter::Mass(i).check(m)?;
        }
        for (j, &k) in self.stiffnesses.iter().enumerate() {
            Parameter::Stiffness(j).check(k)?;
        }
        Parameter::Alpha.check(self.alpha)?;
        Ok(Parameter::Beta.check(self.beta)?)
    }

    /// Mass of body `i` and everything above it (kg).
    pub fn mass_above(&self, body: usize) -> f64 {
        self.masses[..=body].iter().sum()
    }

    /// Mass of all 26 bodies, head to pelvis (kg).
    pub fn total_mass(&self) -> f64 {
        self.masses.iter().sum()
    }
}

/// Reads one value per level from a by-name table: every level present, no unknown name.
fn by_level<const N: usize>(
    field: &str,
    names: &[&str; N],
    table: &IndexMap<String, f64>,
) -> Result<[f64; N], Error> {
    if let Some(unknown) = table.keys().find(|k| !names.contains(&k.as_str())) {
        return Err(Error::InvalidSubject(format!(
            "{field}: unknown level name `{unknown}` (expected one of {})",
            names.join(", ")
        )));
    }
    let missing: Vec<&str> = names
        .iter()
        .copied()
        .filter(|n| !table.contains_key(*n))
        .collect();
    if !missing.is_empty() {
        return Err(Error::InvalidSubject(format!(
            "{field}: expected {N} levels, got {}; missing {}",
            table.len(),
            missing.join(", ")
        )));
    }
    Ok(names.map(|n| table[n]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_subject_matches_tables() {
        let s = Subject::paper();
        assert_eq!(s.masses[0], 4.5);
        assert_eq!(s.masses[8], 2.114);
        assert_eq!(s.masses[25], 16.877);
        assert_eq!(s.stiffnesses[1], 0.33e6);
        assert_eq!(s.stiffnesses[24], 1.47e6);
        assert!((s.total_mass() - 47.248).abs() < 1e-9, "{}", s.total_mass());
        s.validate().unwrap();
    }

    #[test]
    fn round_trips_through_both_file_forms() {
        let s = Subject::paper();
        assert_eq!(Subject::from_toml_str(&s.to_toml_string()).unwrap(), s);
        assert_eq!(Subject::from_json_str(&s.to_json_string()).unwrap(), s);
    }

    fn edited_toml(edit: impl Fn(&mut toml::Table)) -> String {
        let mut table: toml::Table = toml::from_str(&Subject::paper().to_toml_string()).unwrap();
        edit(&mut table);
        toml::to_string(&table).unwrap()
    }

    fn error_of(text: &str) -> String {
        Subject::from_toml_str(text).unwrap_err().to_string()
    }

    #[test]
    fn rejects_invalid_files_naming_the_field() {
        let negative_mass = edited_toml(|t| {
            t["masses"]["T4"] = toml::Value::Float(-1.0);
        });
        assert!(error_of(&negative_mass).contains("masses.T4"));

        let zero_stiffness = edited_toml(|t| {
            t["stiffnesses"]["L5_S1"] = toml::Value::Float(0.0);
        });
        assert!(error_of(&zero_stiffness).contains("stiffnesses.L5_S1"));

        let nan_stiffness = edited_toml(|t| {
            t["stiffnesses"]["C1_C2"] = toml::Value::Float(f64::NAN);
        });
        assert!(error_of(&nan_stiffness).contains("stiffnesses.C1_C2"));

        let missing = edited_toml(|t| {
            t["masses"].as_table_mut().unwrap().remove("L3");
        });
        let e = error_of(&missing);
        assert!(e.contains("masses") && e.contains("missing L3"), "{e}");

        let unknown = edited_toml(|t| {
            t["masses"]
                .as_table_mut()
                .unwrap()
                .insert("T13".into(), toml::Value::Float(1.0));
        });
        assert!(error_of(&unknown).contains("unknown level name `T13`"));

        let negative_alpha = edited_toml(|t| {
            t["alpha"] = toml::Value::Float(-0.5);
        });
        assert!(error_of(&negative_alpha).contains("alpha"));

        assert!(error_of("alpha = ").contains("malformed TOML"));
        let bad_json = Subject::from_json_str("{\"alpha\": 1}").unwrap_err();
        assert!(bad_json.to_string().contains("malformed JSON"));
    }
}
