//! The FMU's documentation/index.html: the hand-written template in documentation/ with its
//! interface sections (FMI version, identity, capabilities, units, variables, feedthrough)
//! rendered from the description and ModelStructure the FMU's model description is written from,
//! FMI 2.0 or FMI 3.0, so that the page can never disagree with the interface it documents.

use std::collections::BTreeMap;
use std::fmt::Write;

use crate::model_description::{self as md, Written};
use crate::variable_list;

/// One variable, its attributes as written in the XML.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// 1-based position in ModelVariables (what an FMI 2.0 ModelStructure refers to).
    pub index: usize,
    pub name: String,
    pub value_reference: String,
    pub causality: String,
    pub variability: String,
    pub description: String,
    /// FMI 2.0: Real, Integer, Boolean, String or Enumeration; FMI 3.0: Float64, Int32, ….
    pub type_name: String,
    pub declared_type: Option<String>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub start: Option<String>,
    pub min: Option<String>,
    pub max: Option<String>,
    /// For a state derivative: the value reference of its state.
    pub derivative_of: Option<String>,
}

/// A unit of UnitDefinitions with its display units (name, factor, offset).
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    pub name: String,
    pub display: Vec<(String, f64, f64)>,
}

/// What of a model description the documentation shows.
#[derive(Debug, Clone, PartialEq)]
pub struct Interface {
    pub fmi_version: String,
    pub model_name: String,
    pub model_identifier: String,
    /// The guid (FMI 2.0) or instantiationToken (FMI 3.0).
    pub guid: String,
    pub description: String,
    pub version: Option<String>,
    pub generation_tool: Option<String>,
    /// Attributes of `<CoSimulation>` other than modelIdentifier, in document order.
    pub co_simulation: Vec<(String, String)>,
    /// Whether the FMU also declares `<ModelExchange>`.
    pub model_exchange: bool,
    pub default_experiment: Vec<(String, String)>,
    pub log_categories: Vec<(String, String)>,
    pub units: Vec<Unit>,
    pub variables: Vec<Variable>,
    /// Enumeration items of each declared type that has them: (name, value, description).
    pub enumerations: BTreeMap<String, Vec<(String, String, String)>>,
    /// The outputs of the ModelStructure: (output index, dependencies as indices; None when the
    /// attribute is absent, which means "depends on everything"). FMI 3.0's value references
    /// are turned into indices.
    pub output_dependencies: Vec<(usize, Option<Vec<usize>>)>,
}

impl Interface {
    /// The interface of the FMI 3.0 (`fmi3`) or FMI 2.0 model description that `written` holds,
    /// from the same description and ModelStructure the XML was written from.
    pub fn new(fmi3: bool, written: &Written) -> Self {
        use spine_ejection::interface::description as d;
        use spine_ejection::interface::variables::{Start, TIME, VARIABLES};

        let time = fmi3.then_some(&*TIME);
        let variables: Vec<Variable> = time
            .into_iter()
            .chain(VARIABLES.iter())
            .enumerate()
            .map(|(k, v)| {
                let declared = v
                    .declared_type
                    .and_then(|t| d::REAL_TYPES.iter().find(|r| r.name == t));
                let range = |bound: fn(&spine_ejection::limits::Range) -> f64| {
                    v.range.as_ref().map(|r| md::number(bound(r)))
                };
                Variable {
                    index: k + 1,
                    name: v.name.clone(),
                    value_reference: v.value_reference.to_string(),
                    causality: md::causality(v).into(),
                    variability: md::variability(v).into(),
                    description: v.description.clone(),
                    type_name: if fmi3 {
                        md::fmi3_type(v.kind)
                    } else {
                        md::fmi2_type(v.kind)
                    }
                    .into(),
                    declared_type: v.declared_type.map(str::to_string),
                    unit: (!v.unit.is_empty()).then(|| v.unit.to_string()),
                    display_unit: declared.and_then(|t| t.display_unit).map(str::to_string),
                    start: v.start.map(|s| match s {
                        Start::Real(x) => md::number(x),
                        Start::Integer(i) => i.to_string(),
                        Start::Boolean(b) => b.to_string(),
                    }),
                    min: range(|r| r.min),
                    max: range(|r| r.max),
                    derivative_of: v.derivative_of.map(|vr| vr.to_string()),
                }
            })
            .collect();
        // Value references are dense from 0, after FMI 3.0's time at the first free one.
        let position = |vr: u32| {
            variables
                .iter()
                .position(|v| v.value_reference == vr.to_string())
        };
        let output_dependencies = written
            .structure
            .outputs
            .iter()
            .filter_map(|o| {
                let index = position(o.unknown)? + 1;
                let knowns = o.knowns.iter().filter_map(|&k| position(k)).map(|p| p + 1);
                Some((index, Some(knowns.collect())))
            })
            .collect();
        let pairs = |list: &[(&str, &str)]| -> Vec<(String, String)> {
            list.iter()
                .map(|(a, b)| (a.to_string(), b.to_string()))
                .collect()
        };
        Interface {
            fmi_version: if fmi3 { "3.0" } else { "2.0" }.into(),
            model_name: d::MODEL_NAME.into(),
            model_identifier: d::MODEL_IDENTIFIER.into(),
            guid: written.guid.clone(),
            description: d::DESCRIPTION.into(),
            version: Some(d::VERSION.into()),
            generation_tool: Some(d::GENERATION_TOOL.into()),
            co_simulation: pairs(if fmi3 {
                spine_ejection::fmi3::CO_SIMULATION_CAPABILITIES
            } else {
                spine_ejection::fmi2::CO_SIMULATION_CAPABILITIES
            }),
            model_exchange: true,
            default_experiment: vec![
                ("startTime".into(), md::number(d::DEFAULT_START_TIME)),
                ("stopTime".into(), md::number(d::DEFAULT_STOP_TIME)),
                ("stepSize".into(), md::number(d::DEFAULT_STEP_SIZE)),
            ],
            log_categories: pairs(&d::LOG_CATEGORIES),
            units: d::UNITS
                .iter()
                .map(|u| Unit {
                    name: u.name.into(),
                    display: u
                        .display
                        .iter()
                        .map(|(name, factor)| (name.to_string(), *factor, 0.0))
                        .collect(),
                })
                .collect(),
            variables,
            enumerations: d::ENUMERATION_TYPES
                .iter()
                .map(|t| {
                    let items = t
                        .items
                        .iter()
                        .map(|(n, v, desc)| (n.to_string(), v.to_string(), desc.to_string()))
                        .collect();
                    (t.name.to_string(), items)
                })
                .collect(),
            output_dependencies,
        }
    }

    /// Whether this is an FMI 3.0 model description (else FMI 2.0).
    pub fn is_fmi3(&self) -> bool {
        self.fmi_version == "3.0"
    }

    /// The name of the FMI function `name` (`"DoStep"`) in this version: `fmi2DoStep`.
    fn function(&self, name: &str) -> String {
        format!("fmi{}{name}", if self.is_fmi3() { 3 } else { 2 })
    }

    /// Outputs that depend directly on an input (direct feedthrough), by name.
    pub fn feedthrough_outputs(&self) -> Vec<&str> {
        let inputs: Vec<usize> = self
            .variables
            .iter()
            .filter(|v| v.causality == "input")
            .map(|v| v.index)
            .collect();
        self.output_dependencies
            .iter()
            .filter(|(_, deps)| match deps {
                None => !inputs.is_empty(),
                Some(deps) => deps.iter().any(|d| inputs.contains(d)),
            })
            .filter_map(|(index, _)| self.variables.get(index - 1))
            .map(|v| v.name.as_str())
            .collect()
    }
}

/// The placeholders of the template, each replaced by its rendered section.
pub const PLACEHOLDERS: [&str; 10] = [
    "<!-- fmu:version -->",
    "<!-- fmu:version-note -->",
    "<!-- fmu:identity -->",
    "<!-- fmu:signals -->",
    "<!-- fmu:parameters -->",
    "<!-- fmu:state-count -->",
    "<!-- fmu:capabilities -->",
    "<!-- fmu:feedthrough -->",
    "<!-- fmu:units -->",
    "<!-- fmu:variables -->",
];

/// The template with every placeholder rendered; a template without one of them is an error.
pub fn render(template: &str, interface: &Interface) -> Result<String, String> {
    let mut html = template.to_string();
    for placeholder in PLACEHOLDERS {
        if !html.contains(placeholder) {
            return Err(format!("the template has no {placeholder} placeholder"));
        }
        let section = match placeholder {
            "<!-- fmu:version -->" => format!("FMI {}", escape(&interface.fmi_version)),
            "<!-- fmu:version-note -->" => version_note(interface),
            "<!-- fmu:identity -->" => identity(interface),
            "<!-- fmu:signals -->" => format!(
                "{}\n{}",
                variable_list::html_table(interface, variable_list::GROUPS[0]),
                variable_list::html_table(interface, variable_list::GROUPS[1])
            ),
            "<!-- fmu:parameters -->" => {
                variable_list::html_table(interface, variable_list::GROUPS[2])
            }
            "<!-- fmu:state-count -->" => interface
                .variables
                .iter()
                .filter(|v| v.derivative_of.is_some())
                .count()
                .to_string(),
            "<!-- fmu:capabilities -->" => capabilities(interface),
            "<!-- fmu:feedthrough -->" => feedthrough(interface),
            "<!-- fmu:units -->" => units(interface),
            _ => variables(interface),
        };
        html = html.replace(placeholder, &section);
    }
    Ok(html)
}

/// Escapes text for HTML element content and attribute values.
pub fn escape(text: &str) -> String {
    // The XML attribute escape, plus the apostrophe, which HTML attributes may be quoted with.
    md::escape(text).replace('\'', "&#39;")
}

fn identity(i: &Interface) -> String {
    let mut rows = vec![
        ("Model name", i.model_name.clone()),
        ("Model identifier", i.model_identifier.clone()),
        ("FMI version", i.fmi_version.clone()),
        (
            if i.is_fmi3() {
                "Instantiation token"
            } else {
                "GUID"
            },
            i.guid.clone(),
        ),
    ];
    if let Some(v) = &i.version {
        rows.push(("Version", v.clone()));
    }
    if let Some(g) = &i.generation_tool {
        rows.push(("Generated by", g.clone()));
    }
    rows.push((
        "Interfaces",
        if i.model_exchange {
            "Co-Simulation, Model Exchange".into()
        } else {
            "Co-Simulation".into()
        },
    ));
    if !i.default_experiment.is_empty() {
        let text = i
            .default_experiment
            .iter()
            .map(|(k, v)| format!("{k} = {v}"))
            .collect::<Vec<_>>()
            .join(", ");
        rows.push(("Default experiment", text));
    }
    rows.push(("Variables", variable_counts(i)));
    let mut out = String::from("<table class=\"facts\">\n");
    for (key, value) in rows {
        let _ = writeln!(
            out,
            "<tr><th scope=\"row\">{}</th><td><code>{}</code></td></tr>",
            escape(key),
            escape(&value)
        );
    }
    out.push_str("</table>");
    out
}

/// The FMI 2.0 functions the template's prose names, and their FMI 3.0 counterparts.
const FMI3_FUNCTIONS: [(&str, &str); 9] = [
    ("SetReal / fmi2GetReal", "SetFloat64 / fmi3GetFloat64"),
    ("SetBoolean / fmi2GetBoolean", "SetBoolean / fmi3GetBoolean"),
    (
        "SetInteger / fmi2GetInteger (the enumeration)",
        "SetInt64 / fmi3GetInt64",
    ),
    (
        "Instantiate",
        "InstantiateCoSimulation / fmi3InstantiateModelExchange",
    ),
    ("DoStep", "DoStep"),
    ("GetRealOutputDerivatives", "GetOutputDerivatives"),
    (
        "GetDirectionalDerivative",
        "GetDirectionalDerivative (and fmi3GetAdjointDerivative)",
    ),
    ("CompletedIntegratorStep", "CompletedIntegratorStep"),
    (
        "GetFMUstate, fmi2SerializeFMUstate, …",
        "GetFMUState, fmi3SerializeFMUState, …",
    ),
];

/// For FMI 3.0, what the FMI 2.0 wording of the template's prose means in this FMU.
fn version_note(i: &Interface) -> String {
    if !i.is_fmi3() {
        return String::new();
    }
    let mut out = String::from(
        "<div class=\"note\">\n<p>This is the FMI 3.0 FMU of the model. Its variables are the FMI 2.0 \
         FMU's, with the same names, value references, units, ranges and start values, so the \
         prose below, written in FMI 2.0's function names, holds with these FMI 3.0 ones:</p>\n\
         <ul>\n",
    );
    for (fmi2, fmi3) in FMI3_FUNCTIONS {
        let _ = writeln!(
            out,
            "<li><code>fmi2{}</code> &rarr; <code>fmi3{}</code></li>",
            escape(fmi2),
            escape(fmi3)
        );
    }
    out.push_str(
        "</ul>\n<p>FMI 3.0 has no input derivatives (<code>fmi2SetRealInputDerivatives</code>): in \
         co-simulation the input keeps the value set before <code>fmi3DoStep</code> over the step.",
    );
    if let Some(time) = i.variables.iter().find(|v| v.causality == "independent") {
        let _ = write!(
            out,
            " The independent variable <code>{}</code> (value reference {}), which FMI 3.0 \
             requires, is the only variable the FMI 2.0 FMU does not list.",
            escape(&time.name),
            escape(&time.value_reference)
        );
    }
    out.push_str("</p>\n</div>");
    out
}

fn capabilities(i: &Interface) -> String {
    let mut out = String::from(
        "<table class=\"facts\">\n<tr><th scope=\"col\">&lt;CoSimulation&gt; attribute</th>\
         <th scope=\"col\">value</th></tr>\n",
    );
    for (key, value) in &i.co_simulation {
        let _ = writeln!(
            out,
            "<tr><td><code>{}</code></td><td><code>{}</code></td></tr>",
            escape(key),
            escape(value)
        );
    }
    out.push_str("</table>");
    if !i.log_categories.is_empty() {
        let _ = write!(
            out,
            "\n<p>Log categories (for <code>{}</code>):</p>\n<ul>\n",
            i.function("SetDebugLogging")
        );
        for (name, description) in &i.log_categories {
            let _ = writeln!(
                out,
                "<li><code>{}</code>: {}</li>",
                escape(name),
                escape(description)
            );
        }
        out.push_str("</ul>");
    }
    out
}

fn feedthrough(i: &Interface) -> String {
    let outputs = i.feedthrough_outputs();
    if outputs.is_empty() {
        return "<p>According to the ModelStructure, no output depends directly on the input.</p>"
            .into();
    }
    let list = outputs
        .iter()
        .map(|o| format!("<code>{}</code>", escape(o)))
        .collect::<Vec<_>>()
        .join(", ");
    format!(
        "<p>Outputs declared in the ModelStructure with a direct dependency on the input \
         ({} of {}): {list}.</p>",
        outputs.len(),
        i.output_dependencies.len()
    )
}

fn units(i: &Interface) -> String {
    let mut out = String::from(
        "<table>\n<tr><th scope=\"col\">unit</th><th scope=\"col\">display units \
         (display value = factor &times; value + offset)</th></tr>\n",
    );
    for unit in &i.units {
        let display = if unit.display.is_empty() {
            "&mdash;".to_string()
        } else {
            unit.display
                .iter()
                .map(|(name, factor, offset)| {
                    let mut text = format!("<code>{}</code>: factor {factor}", escape(name));
                    if *offset != 0.0 {
                        let _ = write!(text, ", offset {offset}");
                    }
                    text
                })
                .collect::<Vec<_>>()
                .join("; ")
        };
        let _ = writeln!(
            out,
            "<tr><td><code>{}</code></td><td>{display}</td></tr>",
            escape(&unit.name)
        );
    }
    out.push_str("</table>");
    out
}

/// A section of the variable table: title, anchor, and which variables it holds.
type Group = (&'static str, &'static str, Box<dyn Fn(&Variable) -> bool>);

fn variables(i: &Interface) -> String {
    let feedthrough = i.feedthrough_outputs();
    let groups: [Group; 4] = [
        ("Input", "input", Box::new(|v| v.causality == "input")),
        ("Outputs", "outputs", Box::new(|v| v.causality == "output")),
        (
            "Parameters",
            "parameters",
            Box::new(|v| v.causality == "parameter"),
        ),
        (
            "Other variables",
            "other",
            Box::new(|v| !["input", "output", "parameter"].contains(&v.causality.as_str())),
        ),
    ];
    let mut out = String::new();
    for (title, id, select) in groups {
        let selected: Vec<&Variable> = i.variables.iter().filter(|v| select(v)).collect();
        if selected.is_empty() {
            continue;
        }
        let _ = writeln!(
            out,
            "<h3 id=\"variables-{id}\">{title} ({})</h3>",
            selected.len()
        );
        out.push_str(
            "<table class=\"variables\">\n<tr><th scope=\"col\">name</th>\
             <th scope=\"col\">type</th><th scope=\"col\">variability</th>\
             <th scope=\"col\">unit (display)</th><th scope=\"col\">start</th>\
             <th scope=\"col\">description</th></tr>\n",
        );
        for v in selected {
            let mut unit = v.unit.as_deref().map(escape).unwrap_or_default();
            if let Some(display) = &v.display_unit {
                let _ = write!(unit, " ({})", escape(display));
            }
            let mut description = escape(&v.description);
            if let Some(items) = v.declared_type.as_ref().and_then(|t| i.enumerations.get(t)) {
                let items = items
                    .iter()
                    .map(|(name, value, _)| {
                        format!("{} = <code>{}</code>", escape(value), escape(name))
                    })
                    .collect::<Vec<_>>()
                    .join(", ");
                let _ = write!(description, " ({items})");
            }
            match (&v.min, &v.max) {
                (Some(min), Some(max)) => {
                    let _ = write!(description, " [{} &hellip; {}]", escape(min), escape(max));
                }
                (Some(min), None) => {
                    let _ = write!(description, " [&ge; {}]", escape(min));
                }
                (None, Some(max)) => {
                    let _ = write!(description, " [&le; {}]", escape(max));
                }
                (None, None) => {}
            }
            if feedthrough.contains(&v.name.as_str()) {
                description.push_str(" <em>Direct feedthrough.</em>");
            }
            let _ = writeln!(
                out,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{unit}</td>\
                 <td>{}</td><td>{description}</td></tr>",
                escape(&v.name),
                escape(&v.type_name),
                escape(&v.variability),
                v.start.as_deref().map(escape).unwrap_or_default()
            );
        }
        out.push_str("</table>\n");
    }
    out
}

/// "N in all: …": the variables by role, from the table, so that the parts add up to N. Locals
/// are split into the continuous states and their derivatives (FMI 2.0 gives both causality
/// `local`); `time` (FMI 3.0) is the independent variable.
pub fn variable_counts(i: &Interface) -> String {
    let states: std::collections::HashSet<&str> = i
        .variables
        .iter()
        .filter_map(|v| v.derivative_of.as_deref())
        .collect();
    let role = |v: &Variable| -> &str {
        if v.derivative_of.is_some() {
            "derivatives"
        } else if states.contains(v.value_reference.as_str()) {
            "states"
        } else {
            match v.causality.as_str() {
                "input" => "inputs",
                "output" => "outputs",
                "parameter" => "parameters",
                "calculatedParameter" => "calculated parameters",
                "independent" => "independent",
                _ => "other locals",
            }
        }
    };
    let order = [
        "inputs",
        "outputs",
        "parameters",
        "calculated parameters",
        "states",
        "derivatives",
        "other locals",
        "independent",
    ];
    let parts: Vec<String> = order
        .iter()
        .filter_map(|&r| {
            let n = i.variables.iter().filter(|v| role(v) == r).count();
            let label = if n == 1 && r == "inputs" { "input" } else { r };
            (n > 0).then(|| format!("{n} {label}"))
        })
        .collect();
    format!("{} in all: {}", i.variables.len(), parts.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    use std::sync::LazyLock;

    use spine_ejection::Quantity;
    use spine_ejection::interface::variables::{STATE_VECTOR, VARIABLES};
    use spine_ejection::levels::DISC_COUNT;
    use spine_ejection::parameter::Parameter;

    static WRITTEN: LazyLock<Written> = LazyLock::new(|| md::write().unwrap());

    fn fmi2() -> Interface {
        Interface::new(false, &WRITTEN)
    }

    /// The parameters of the table.
    const PARAMETERS: usize = Parameter::COUNT;

    /// The core's outputs.
    fn outputs() -> usize {
        Quantity::all(true).len()
    }

    /// The signal and parameter tables name the outputs and parameters added since the first
    /// interface, and the state count is the state vector's.
    #[test]
    fn the_interface_tables_come_from_the_description() {
        let template = PLACEHOLDERS.join("\n");
        let html = render(&template, &fmi2()).unwrap();
        for name in [
            "seat_acceleration",
            "&lt;disc&gt;.risk",
            "risk_max",
            "risk_level",
            "DRI_injury_probability",
            "cushion.force",
            "occupant.mass",
            "cushion.k_bottom",
            "cushion.bottom_out",
            "&lt;body&gt;.m",
        ] {
            assert!(html.contains(&format!("<td><code>{name}</code>")), "{name}");
        }
        assert!(html.contains(&format!("<code>&lt;disc&gt;.risk</code> ({DISC_COUNT})")));
        let states = format!("\n{}\n", STATE_VECTOR.len());
        assert!(html.contains(&states), "the state count");
    }

    #[test]
    fn feedthrough_follows_the_model_structure() {
        assert_eq!(fmi2().feedthrough_outputs(), ["Pelvis.force", "seat_force"]);
        assert_eq!(
            Interface::new(true, &WRITTEN).feedthrough_outputs(),
            fmi2().feedthrough_outputs()
        );
    }

    #[test]
    fn renders_every_placeholder_with_escaped_text() {
        let template = format!("<html><body>{}</body></html>", PLACEHOLDERS.join("\n"));
        let html = render(&template, &fmi2()).unwrap();
        assert!(!html.contains("<!-- fmu:"));
        assert!(html.contains("<code>L5_S1.compression</code>"));
        assert!(html.contains("DRI &lt;= 18"), "descriptions are escaped");
        assert!(html.contains("<code>mm</code>: factor 1000"));
        assert!(html.contains(&format!(
            "<h3 id=\"variables-parameters\">Parameters ({PARAMETERS})</h3>"
        )));
        assert!(html.contains("1 = <code>exact</code>, 2 = <code>newmark</code>"));
        assert!(html.contains("<code>canInterpolateInputs</code></td><td><code>true</code>"));
        assert!(html.contains("<code>logAll</code>: Everything above"));
        assert!(html.contains(&format!(
            "(2 of {}): <code>Pelvis.force</code>, <code>seat_force</code>.",
            outputs()
        )));
        assert!(html.contains("stopTime = 0.5"));
    }

    /// The count's parts add up to its total, and the states and derivatives are listed.
    #[test]
    fn the_variable_count_adds_up() {
        for fmi3 in [false, true] {
            let interface = Interface::new(fmi3, &WRITTEN);
            let text = variable_counts(&interface);
            let (total, parts) = text.split_once(" in all: ").unwrap();
            let total: usize = total.parse().unwrap();
            assert_eq!(total, interface.variables.len());
            let sum: usize = parts
                .split(", ")
                .map(|p| p.split(' ').next().unwrap().parse::<usize>().unwrap())
                .sum();
            assert_eq!(sum, total, "{text}");
            let states = interface
                .variables
                .iter()
                .filter(|v| v.derivative_of.is_some());
            let n = states.count();
            assert!(n > 0);
            assert!(
                text.contains(&format!(", {n} states, {n} derivatives")),
                "{text}"
            );
        }
        let expected = format!(
            "{} in all: 1 input, {} outputs, {PARAMETERS} parameters, ",
            VARIABLES.len(),
            outputs()
        );
        assert!(variable_counts(&fmi2()).starts_with(&expected));
    }

    #[test]
    fn a_missing_placeholder_is_an_error() {
        let template = PLACEHOLDERS[1..].join("\n");
        let err = render(&template, &fmi2()).unwrap_err();
        assert!(err.contains(PLACEHOLDERS[0]), "{err}");
    }

    #[test]
    fn escape_covers_the_html_specials() {
        assert_eq!(
            escape(r#"<a href="x">&'"#),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;"
        );
    }
}
