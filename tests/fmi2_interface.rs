//! modelDescription.xml against the core: variables, start values, units, output dependencies
//! (checked numerically), and the guid as the hash of the interface.

mod fmi_support;

use std::collections::{BTreeSet, HashMap};

use fmi_support::*;
use spine_ejection::dri::{DRI_OMEGA, DRI_ZETA};
use spine_ejection::fmi2::interface::{Binding, GUID, VARIABLES};
use spine_ejection::fmi2::*;
use spine_ejection::model::Cushion;
use spine_ejection::newmark::NewmarkParameters;
use spine_ejection::subject::{BODY_NAMES, DISC_NAMES, PAPER_ALPHA, PAPER_BETA};
use spine_ejection::{Quantity, Subject};

const XML: &str = include_str!("../modelDescription.xml");

struct XmlVariable {
    index: usize,
    name: String,
    causality: String,
    type_tag: String,
    start: Option<String>,
    unit: Option<String>,
    description: Option<String>,
}

fn xml_variables(doc: &roxmltree::Document) -> Vec<XmlVariable> {
    let units: HashMap<&str, &str> = doc
        .descendants()
        .filter(|n| n.has_tag_name("SimpleType"))
        .filter_map(|t| {
            let real = t.children().find(|c| c.has_tag_name("Real"))?;
            Some((t.attribute("name")?, real.attribute("unit")?))
        })
        .collect();
    doc.descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .enumerate()
        .map(|(k, sv)| {
            let e = sv.children().find(|c| c.is_element()).unwrap();
            XmlVariable {
                index: k + 1,
                name: sv.attribute("name").unwrap().to_owned(),
                causality: sv.attribute("causality").unwrap_or("local").to_owned(),
                type_tag: e.tag_name().name().to_owned(),
                start: e.attribute("start").map(str::to_owned),
                unit: e
                    .attribute("unit")
                    .or_else(|| {
                        e.attribute("declaredType")
                            .and_then(|t| units.get(t).copied())
                    })
                    .map(str::to_owned),
                description: sv.attribute("description").map(str::to_owned),
            }
        })
        .collect()
}

fn with_doc<T>(f: impl FnOnce(&roxmltree::Document) -> T) -> T {
    let doc = roxmltree::Document::parse(XML).unwrap();
    f(&doc)
}

#[test]
fn every_core_output_is_an_xml_output_and_vice_versa() {
    with_doc(|doc| {
        let vars = xml_variables(doc);
        let xml_outputs: Vec<&XmlVariable> =
            vars.iter().filter(|v| v.causality == "output").collect();
        let names: Vec<&str> = xml_outputs.iter().map(|v| v.name.as_str()).collect();
        // The outputs added later follow the first interface's, in the core's order.
        let core: Vec<String> = Quantity::all(true).iter().map(|q| q.name()).collect();
        assert_eq!(names, core.iter().map(String::as_str).collect::<Vec<_>>());
        for v in &xml_outputs {
            let q = Quantity::parse(&v.name).unwrap();
            let unit = v.unit.clone().unwrap_or_else(|| "1".into());
            assert_eq!(unit, q.unit(), "unit of {}", v.name);
            // Every output is a Real, risk_level (a level's index) too: masters such as
            // cofmupy 1.0.0 read each output with fmi2GetReal.
            assert_eq!(v.type_tag, "Real", "{}", v.name);
        }
        let inputs: Vec<&str> = vars
            .iter()
            .filter(|v| v.causality == "input")
            .map(|v| v.name.as_str())
            .collect();
        assert_eq!(inputs, ["seat_acceleration"]);
        assert!(
            vars.iter()
                .all(|v| v.description.as_deref().is_some_and(|d| !d.is_empty()))
        );
    });
}

// That the committed XMLs are what packaging writes from `VARIABLES` is checked once, byte
// for byte, by packaging's `the_committed_model_descriptions_are_the_written_ones`.

/// Every variable has a distinct meaning in the core.
#[test]
fn every_variable_has_its_own_binding() {
    let bindings: BTreeSet<String> = VARIABLES
        .iter()
        .map(|v| format!("{:?}", Binding::of(&v.name).expect(&v.name)))
        .collect();
    assert_eq!(bindings.len(), VARIABLES.len());
}

#[test]
fn xml_start_values_are_the_core_defaults() {
    with_doc(|doc| {
        let vars = xml_variables(doc);
        let start = |name: &str| -> String {
            vars.iter()
                .find(|v| v.name == name)
                .unwrap_or_else(|| panic!("{name}"))
                .start
                .clone()
                .unwrap_or_else(|| panic!("{name} has no start"))
        };
        let real = |name: &str| -> f64 { start(name).parse().unwrap() };
        let paper = Subject::paper();
        for (i, body) in BODY_NAMES.iter().enumerate() {
            assert_eq!(real(&format!("{body}.m")), paper.masses[i], "{body}.m");
        }
        for (j, disc) in DISC_NAMES.iter().enumerate() {
            assert_eq!(real(&format!("{disc}.k")), paper.stiffnesses[j], "{disc}.k");
        }
        assert_eq!(real("alpha"), PAPER_ALPHA);
        assert_eq!(real("beta"), PAPER_BETA);
        assert_eq!(real("alpha"), paper.alpha);
        assert_eq!(real("beta"), paper.beta);
        let newmark = NewmarkParameters::default();
        assert_eq!(real("newmark.gamma"), newmark.gamma);
        assert_eq!(real("newmark.beta"), newmark.beta);
        assert_eq!(real("cushion.k"), Cushion::VAN_TOEN_MEAN.stiffness);
        assert_eq!(real("cushion.c"), Cushion::VAN_TOEN_MEAN.damping);
        assert_eq!(real("gravity"), 0.0);
        assert_eq!(real("seat_acceleration"), 0.0);
        assert_eq!(start("cushion"), "false");
        assert!(real("newmark.step") > 0.0);
        // The solver starts as the exact one, by the enumeration's item name.
        let exact = doc
            .descendants()
            .find(|n| n.has_tag_name("Item") && n.attribute("name") == Some("exact"))
            .unwrap()
            .attribute("value")
            .unwrap();
        assert_eq!(start("solver"), exact);
        // And what the FMU builds from them is the core's paper model.
        let p = Parameters::from_start_values();
        assert_eq!(p.subject, paper);
        assert_eq!(p.solver().unwrap(), spine_ejection::Solver::Exact);
        assert_eq!(
            p.model().unwrap().options(),
            spine_ejection::SpineModel::paper().options()
        );
    });
}

/// (output index, dependencies) from a ModelStructure list.
fn unknowns(doc: &roxmltree::Document, list: &str) -> Vec<(usize, Vec<usize>)> {
    doc.descendants()
        .find(|n| n.has_tag_name(list))
        .unwrap()
        .children()
        .filter(|n| n.has_tag_name("Unknown"))
        .map(|u| {
            let deps = u
                .attribute("dependencies")
                .expect("explicit dependencies")
                .split_whitespace()
                .map(|d| d.parse().unwrap())
                .collect();
            (u.attribute("index").unwrap().parse().unwrap(), deps)
        })
        .collect()
}

/// The outputs whose value moves when only the input changes, at a state mid-pulse.
fn outputs_depending_on_the_input(cushion: bool, gravity: f64) -> BTreeSet<String> {
    let fmu = Fmu::new(false);
    assert_eq!(fmu.set_boolean("cushion", cushion), fmi2OK);
    assert_eq!(fmu.set_real("gravity", gravity), fmi2OK);
    fmu.initialize();
    run_scenario(&fmu, 1e-3, 0.1, true);
    let vrs = output_vrs();
    let before = fmu.get_reals(&vrs);
    let a = fmu.get_real("seat_acceleration");
    assert_eq!(fmu.set_real("seat_acceleration", a + 50.0), fmi2OK);
    let after = fmu.get_reals(&vrs);
    Quantity::base(true)
        .iter()
        .zip(before.iter().zip(&after))
        .filter(|(_, (b, a))| {
            // Beyond rounding: the accelerations of the moving bodies are computed as
            // -(Kx + Cv)/m - (a + g) and then + a, which leaves a few ulps.
            (*a - *b).abs() > 1e-9 * b.abs().max(1.0)
        })
        .map(|(q, _)| q.name())
        .collect()
}

#[test]
fn declared_output_dependencies_are_the_true_ones() {
    with_doc(|doc| {
        let vars = xml_variables(doc);
        let input = vars
            .iter()
            .find(|v| v.name == "seat_acceleration")
            .unwrap()
            .index;
        let name_of = |i: usize| vars[i - 1].name.clone();
        let outputs = unknowns(doc, "Outputs");
        let declared: BTreeSet<String> = outputs
            .iter()
            .filter(|(_, deps)| deps.contains(&input))
            .map(|(i, _)| name_of(*i))
            .collect();
        // The knowns are the input and the continuous states (whose dependencies
        // tests/fmi2_model_exchange.rs checks against the Jacobian).
        assert!(outputs.iter().all(|(_, d)| d.iter().all(|k| *k == input
            || (vars[k - 1].causality == "local" && !vars[k - 1].name.starts_with("der(")))));
        let rigid = outputs_depending_on_the_input(false, 0.0);
        assert_eq!(rigid, declared, "rigid seat: true feedthrough vs declared");
        assert_eq!(
            rigid,
            BTreeSet::from(["Pelvis.force".to_owned(), "seat_force".to_owned()])
        );
        assert_eq!(outputs_depending_on_the_input(false, 9.80665), declared);
        // With the cushion nothing feeds through; the declaration is a superset.
        let cushioned = outputs_depending_on_the_input(true, 0.0);
        assert!(cushioned.is_subset(&declared), "{cushioned:?}");
        assert!(cushioned.is_empty(), "{cushioned:?}");

        // InitialUnknowns: the outputs (all initial="calculated"), then the continuous states
        // and their derivatives (all calculated), in index order; for the outputs the same
        // input dependencies; only inputs and exact-initial parameters as knowns.
        let initial = unknowns(doc, "InitialUnknowns");
        let indices: Vec<usize> = initial.iter().map(|(i, _)| *i).collect();
        let derivatives = unknowns(doc, "Derivatives");
        let mut expected: Vec<usize> = outputs.iter().map(|(i, _)| *i).collect();
        // The locals but the event indicators: the states and their derivatives.
        let state_or_derivative =
            |v: &&XmlVariable| v.causality == "local" && !v.name.starts_with("cushion.indicator_");
        expected.extend(vars.iter().filter(state_or_derivative).map(|v| v.index));
        // In index order: the outputs added later come after the states' derivatives.
        expected.sort_unstable();
        assert_eq!(
            derivatives.len() * 2,
            vars.iter().filter(state_or_derivative).count()
        );
        assert_eq!(indices, expected);
        assert!(indices.windows(2).all(|w| w[0] < w[1]));
        for (i, deps) in &initial {
            for k in deps {
                let c = &vars[k - 1].causality;
                assert!(
                    c == "input" || c == "parameter",
                    "{} depends on {}",
                    name_of(*i),
                    name_of(*k)
                );
            }
        }
        for ((i, deps), (_, out_deps)) in initial.iter().zip(&outputs) {
            assert_eq!(
                deps.contains(&input),
                out_deps.contains(&input),
                "{}",
                name_of(*i)
            );
            for k in deps {
                let c = &vars[k - 1].causality;
                assert!(
                    c == "input" || c == "parameter",
                    "{} depends on {}",
                    name_of(*i),
                    name_of(*k)
                );
            }
        }
    });
}

/// FNV-1a, 128 bits, written out again as an independent check of the library's guid.
fn fnv1a_128(data: &[u8]) -> u128 {
    data.iter()
        .fold(0x6c62272e07bb014262b821756295c58d, |h: u128, &b| {
            (h ^ u128::from(b)).wrapping_mul(0x0000000001000000000000000000013B)
        })
}

#[test]
fn guid_is_the_hash_of_the_interface_and_changes_with_it() {
    let text = XML.replace("\r\n", "\n");
    let start = text.find("<ModelVariables").unwrap();
    let end = text.rfind("</ModelStructure>").unwrap() + "</ModelStructure>".len();
    let guid = |s: &str| {
        let h = format!("{:032x}", fnv1a_128(s.as_bytes()));
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &h[..8],
            &h[8..12],
            &h[12..16],
            &h[16..20],
            &h[20..]
        )
    };
    assert_eq!(guid(&text[start..end]), GUID);
    let changed = text[start..end].replacen("\"19.475\"", "\"19.5\"", 1);
    assert_ne!(changed, text[start..end]);
    assert_ne!(guid(&changed), GUID);
}

#[test]
fn the_document_declares_what_the_fmu_implements() {
    with_doc(|doc| {
        let root = doc.root_element();
        assert_eq!(root.attribute("fmiVersion"), Some("2.0"));
        assert_eq!(root.attribute("modelName"), Some("SpineEjection"));
        assert_eq!(
            root.attribute("variableNamingConvention"),
            Some("structured")
        );
        let cs = root
            .children()
            .find(|n| n.has_tag_name("CoSimulation"))
            .unwrap();
        assert_eq!(cs.attribute("modelIdentifier"), Some("SpineEjection"));
        assert_eq!(
            cs.attribute("canHandleVariableCommunicationStepSize"),
            Some("true")
        );
        assert_eq!(cs.attribute("canInterpolateInputs"), Some("true"));
        assert_eq!(cs.attribute("canGetAndSetFMUstate"), Some("true"));
        assert_eq!(cs.attribute("canSerializeFMUstate"), Some("true"));
        assert_eq!(cs.attribute("maxOutputDerivativeOrder"), Some("1"));
        assert_eq!(cs.attribute("providesDirectionalDerivative"), Some("true"));
        let me = root
            .children()
            .find(|n| n.has_tag_name("ModelExchange"))
            .unwrap();
        assert_eq!(me.attribute("modelIdentifier"), Some("SpineEjection"));
        assert_eq!(me.attribute("providesDirectionalDerivative"), Some("true"));
        assert_eq!(me.attribute("canGetAndSetFMUstate"), Some("true"));
        assert_eq!(root.attribute("numberOfEventIndicators"), Some("3"));
        let de = root
            .children()
            .find(|n| n.has_tag_name("DefaultExperiment"))
            .unwrap();
        assert_eq!(
            de.attribute("startTime").map(|s| s.parse::<f64>().unwrap()),
            Some(0.0)
        );
        assert_eq!(
            de.attribute("stopTime").map(|s| s.parse::<f64>().unwrap()),
            Some(0.5)
        );
        // Every unit used is defined; the display unit g is 1/g0.
        let units: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("Unit"))
            .map(|n| n.attribute("name").unwrap())
            .collect();
        for v in xml_variables(doc) {
            if let Some(u) = v.unit {
                assert!(units.contains(&u.as_str()), "{u}");
            }
        }
        let g = doc
            .descendants()
            .find(|n| n.has_tag_name("DisplayUnit") && n.attribute("name") == Some("g"))
            .unwrap();
        let factor: f64 = g.attribute("factor").unwrap().parse().unwrap();
        assert!((factor * spine_ejection::model::STANDARD_GRAVITY - 1.0).abs() < 1e-15);
        // The DRI described is the core's.
        let dri = xml_variables(doc)
            .into_iter()
            .find(|v| v.name == "DRI")
            .unwrap();
        let d = dri.description.unwrap();
        assert!(
            d.contains(&DRI_OMEGA.to_string()) && d.contains(&DRI_ZETA.to_string()),
            "{d}"
        );
    });
}
