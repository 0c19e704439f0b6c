//! The variables in families (`<disc>.compression` for the 25 discs' compressions, …), from the
//! same description as the model descriptions: the list of docs/fmu.md, between its markers, and
//! the input, output and parameter tables of the FMU's documentation page.

use std::fmt::Write;

use spine_ejection::interface::events::INDICATOR_NAMES;
use spine_ejection::levels::{BODY_NAMES, DISC_NAMES};

use crate::doc::{Interface, Variable, escape};

/// Where the variable list lies in docs/fmu.md, relative to the workspace root.
pub const FMU_MD_PATH: &str = "docs/fmu.md";
/// The line before the generated list in docs/fmu.md.
pub const BEGIN: &str = "<!-- BEGIN variables: written by `cargo run --release -p packaging -- \
                         model-description` from src/interface/description.rs; do not edit -->";
/// The line after it.
pub const END: &str = "<!-- END variables -->";

/// Variables that share a name pattern, a role, a type, a unit and a causality.
#[derive(Debug, Clone, PartialEq)]
pub struct Family<'a> {
    /// `<disc>.compression`, or the variable's own name.
    pub pattern: String,
    pub members: Vec<&'a Variable>,
}

impl Family<'_> {
    fn first(&self) -> &Variable {
        self.members[0]
    }

    /// "1–25", or "284", or "3, 7" when not consecutive.
    fn value_references(&self) -> String {
        let vrs: Vec<u64> = self
            .members
            .iter()
            .map(|v| {
                v.value_reference
                    .parse()
                    .expect("value references are numbers")
            })
            .collect();
        let consecutive = vrs.windows(2).all(|w| w[1] == w[0] + 1);
        match vrs.as_slice() {
            [one] => one.to_string(),
            [first, .., last] if consecutive => format!("{first}–{last}"),
            _ => vrs
                .iter()
                .map(u64::to_string)
                .collect::<Vec<_>>()
                .join(", "),
        }
    }

    /// The start value, or "a–b" when the members' start values differ.
    fn start(&self) -> String {
        let starts: Vec<&str> = self
            .members
            .iter()
            .filter_map(|v| v.start.as_deref())
            .collect();
        let numbers: Option<Vec<f64>> = starts.iter().map(|s| s.parse().ok()).collect();
        match (starts.first(), numbers) {
            (None, _) => String::new(),
            (Some(first), _) if starts.iter().all(|s| s == first) => first.to_string(),
            (_, Some(numbers)) => {
                let min = numbers.iter().copied().fold(f64::INFINITY, f64::min);
                let max = numbers.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                format!("{min}–{max}")
            }
            (Some(first), None) => format!("{first}, …"),
        }
    }

    fn range(&self) -> String {
        let v = self.first();
        match (&v.min, &v.max) {
            (Some(min), Some(max)) => format!("{min} … {max}"),
            (Some(min), None) => format!("≥ {min}"),
            (None, Some(max)) => format!("≤ {max}"),
            (None, None) => String::new(),
        }
    }

    /// The first member's description, named when the family has more than one member.
    fn description(&self) -> String {
        let v = self.first();
        if self.members.len() == 1 {
            v.description.clone()
        } else {
            format!("{}: {}", v.name, v.description)
        }
    }
}

/// A variable's name with its disc or body replaced by `<disc>` or `<body>`.
fn pattern(name: &str) -> String {
    if let Some(inner) = name.strip_prefix("der(").and_then(|n| n.strip_suffix(')')) {
        return format!("der({})", pattern(inner));
    }
    match name.split_once('.') {
        Some((level, rest)) if DISC_NAMES.contains(&level) => format!("<disc>.{rest}"),
        Some((level, rest)) if BODY_NAMES.contains(&level) => format!("<body>.{rest}"),
        _ => name.to_string(),
    }
}

/// The groups of the list, in this order: (title, which variables).
pub const GROUPS: [&str; 6] = [
    "Input",
    "Outputs",
    "Parameters",
    "Continuous states and their derivatives, Model Exchange",
    "Event indicators, Model Exchange",
    "Independent variable, FMI 3.0 only",
];

/// The group of `v` (an index into [`GROUPS`]).
fn group(v: &Variable, states: &[&str]) -> usize {
    if INDICATOR_NAMES.contains(&v.name.as_str()) {
        return 4;
    }
    if v.derivative_of.is_some() || states.contains(&v.value_reference.as_str()) {
        return 3;
    }
    match v.causality.as_str() {
        "input" => 0,
        "output" => 1,
        "parameter" => 2,
        "independent" => 5,
        other => panic!("{} has causality {other}, which no group lists", v.name),
    }
}

/// The families of each group, in value-reference order of their first members.
pub fn families(interface: &Interface) -> Vec<(&'static str, Vec<Family<'_>>)> {
    let states: Vec<&str> = interface
        .variables
        .iter()
        .filter_map(|v| v.derivative_of.as_deref())
        .collect();
    let mut groups: Vec<(&'static str, Vec<Family>)> =
        GROUPS.iter().map(|&title| (title, Vec::new())).collect();
    for v in &interface.variables {
        let families = &mut groups[group(v, &states)].1;
        let pattern = pattern(&v.name);
        let same = |f: &&mut Family| {
            f.pattern == pattern
                && f.first().type_name == v.type_name
                && f.first().unit == v.unit
                && f.first().variability == v.variability
        };
        match families.iter_mut().find(same) {
            Some(family) => family.members.push(v),
            None => families.push(Family {
                pattern,
                members: vec![v],
            }),
        }
    }
    groups.retain(|(_, families)| !families.is_empty());
    groups
}

fn count(families: &[Family]) -> usize {
    families.iter().map(|f| f.members.len()).sum()
}

/// Escapes a table cell of Markdown: the bar, the asterisk of a product (`k*delta`) and the
/// angle bracket of `<body>.m`, which would open an HTML tag.
fn cell(text: &str) -> String {
    text.replace('|', "\\|")
        .replace('*', "\\*")
        .replace('<', "&lt;")
}

/// The variable list of docs/fmu.md (between [`BEGIN`] and [`END`]), from both interfaces.
pub fn markdown(fmi2: &Interface, fmi3: &Interface) -> String {
    let mut out = String::new();
    let time = fmi3.variables.iter().find(|v| v.causality == "independent");
    let _ = write!(
        out,
        "Both model descriptions declare these {} variables",
        fmi2.variables.len()
    );
    if let Some(time) = time {
        let _ = write!(
            out,
            "; FMI 3.0 adds the independent variable `{}` (value reference {})",
            time.name, time.value_reference
        );
    }
    out.push_str(
        ". Types are FMI 2.0's, then FMI 3.0's where it differs. Ranges are `min … max`.\n",
    );
    let fmi3_type = |name: &str| {
        fmi3.variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.type_name.as_str())
    };
    for (title, families) in families(fmi3) {
        let _ = write!(out, "\n#### {title} ({})\n\n", count(&families));
        out.push_str(
            "| variable | value reference | type | variability | unit | start | range | \
             description |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n",
        );
        for family in &families {
            let v = family.first();
            let fmi2_type = fmi2
                .variables
                .iter()
                .find(|w| w.name == v.name)
                .map(|w| w.type_name.as_str());
            let type_name = match (fmi2_type, fmi3_type(&v.name)) {
                (Some(a), Some(b)) if a != b => format!("{a} / {b}"),
                (_, Some(b)) => b.to_string(),
                (a, None) => a.unwrap_or_default().to_string(),
            };
            let name = if family.members.len() > 1 {
                format!("`{}` ({})", family.pattern, family.members.len())
            } else {
                format!("`{}`", family.pattern)
            };
            let _ = writeln!(
                out,
                "| {name} | {} | {type_name} | {} | {} | {} | {} | {} |",
                family.value_references(),
                v.variability,
                v.unit.as_deref().unwrap_or(""),
                cell(&family.start()),
                cell(&family.range()),
                cell(&family.description())
            );
        }
    }
    out
}

/// `document` with the text between its [`BEGIN`] and [`END`] lines replaced by `list`.
pub fn with_list(document: &str, list: &str) -> Result<String, String> {
    let begin = document
        .find(BEGIN)
        .ok_or_else(|| format!("{FMU_MD_PATH} has no line {BEGIN}"))?;
    let after_begin = begin + BEGIN.len();
    let end = document[after_begin..]
        .find(END)
        .map(|k| after_begin + k)
        .ok_or_else(|| format!("{FMU_MD_PATH} has no line {END} after {BEGIN}"))?;
    Ok(format!(
        "{}\n{list}{}",
        &document[..after_begin],
        &document[end..]
    ))
}

/// The families of group `title` as an HTML table: name (count), unit, start, description.
pub fn html_table(interface: &Interface, title: &str) -> String {
    let groups = families(interface);
    let Some((_, families)) = groups.iter().find(|(t, _)| *t == title) else {
        return String::new();
    };
    let mut out = String::from(
        "<table>\n<tr><th scope=\"col\">variable</th><th scope=\"col\">unit</th>\
         <th scope=\"col\">start</th><th scope=\"col\">meaning and sign</th></tr>\n",
    );
    for family in families {
        let v = family.first();
        let mut name = format!("<code>{}</code>", escape(&family.pattern));
        if family.members.len() > 1 {
            let _ = write!(name, " ({})", family.members.len());
        }
        let mut description = escape(&family.description());
        let range = family.range();
        if !range.is_empty() {
            let _ = write!(description, " [{}]", escape(&range));
        }
        let _ = writeln!(
            out,
            "<tr><td>{name}</td><td>{}</td><td>{}</td><td>{description}</td></tr>",
            escape(v.unit.as_deref().unwrap_or("1")),
            escape(&family.start()),
        );
    }
    out.push_str("</table>");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    use std::sync::LazyLock;

    use spine_ejection::Quantity;
    use spine_ejection::interface::variables::{STATE_VECTOR, VARIABLES};
    use spine_ejection::parameter::Parameter;

    use crate::model_description::{self as md, Written};

    static WRITTEN: LazyLock<Written> = LazyLock::new(|| md::write().unwrap());

    fn root() -> std::path::PathBuf {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
    }

    #[test]
    fn the_committed_fmu_md_variable_list_is_the_written_one() {
        let path = root().join(FMU_MD_PATH);
        let committed = std::fs::read_to_string(&path).unwrap();
        let list = markdown(
            &Interface::new(false, &WRITTEN),
            &Interface::new(true, &WRITTEN),
        );
        assert!(
            with_list(&committed, &list).unwrap() == committed,
            "the variable list of {FMU_MD_PATH} is not what the description gives: rewrite it \
             with `cargo run --release -p packaging -- {}` and commit it",
            md::COMMAND
        );
    }

    /// Every variable is in exactly one family, and the groups count what the core declares.
    #[test]
    fn the_families_hold_every_variable_once() {
        let fmi3 = Interface::new(true, &WRITTEN);
        let groups = families(&fmi3);
        let counted: usize = groups.iter().map(|(_, f)| count(f)).sum();
        assert_eq!(counted, VARIABLES.len() + 1, "every variable and time");
        let of = |title: &str| {
            groups
                .iter()
                .find(|(t, _)| *t == title)
                .map_or(0, |(_, f)| count(f))
        };
        assert_eq!(of(GROUPS[0]), 1);
        assert_eq!(of(GROUPS[1]), Quantity::all(true).len());
        assert_eq!(of(GROUPS[2]), Parameter::all().count());
        assert_eq!(of(GROUPS[3]), 2 * STATE_VECTOR.len());
        assert_eq!(of(GROUPS[4]), INDICATOR_NAMES.len());
        assert_eq!(of(GROUPS[5]), 1);
        let outputs = &groups[1].1;
        let names: Vec<&str> = outputs.iter().map(|f| f.pattern.as_str()).collect();
        for name in [
            "<disc>.compression",
            "<disc>.risk",
            "risk_max",
            "risk_level",
            "cushion.force",
            "DRI_injury_probability",
        ] {
            assert!(names.contains(&name), "{name} in {names:?}");
        }
        let disc_risk = outputs.iter().find(|f| f.pattern == "<disc>.risk").unwrap();
        assert_eq!(disc_risk.members.len(), DISC_NAMES.len());
    }

    #[test]
    fn the_list_replaces_only_the_text_between_the_markers() {
        let document = format!("before\n{BEGIN}\nold\nlines\n{END}\nafter\n");
        assert_eq!(
            with_list(&document, "new\n").unwrap(),
            format!("before\n{BEGIN}\nnew\n{END}\nafter\n")
        );
        assert!(with_list("no markers", "x").unwrap_err().contains("BEGIN"));
    }

    #[test]
    fn patterns_name_the_level_kind() {
        assert_eq!(pattern("L5_S1.compression"), "<disc>.compression");
        assert_eq!(pattern("Head.m"), "<body>.m");
        assert_eq!(pattern("der(Pelvis.v)"), "der(<body>.v)");
        assert_eq!(pattern("cushion.k"), "cushion.k");
        assert_eq!(pattern("DRI.x"), "DRI.x");
    }
}
