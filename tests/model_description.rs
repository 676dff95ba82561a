//! The committed `modelDescription/modelDescription.xml` is exactly what the variable table
//! produces, and it parses back (quick-xml) to the table: every variable's name, value
//! reference, causality, variability, initial, type and start; the ModelStructure lists; the
//! GUID; the capability flags; the default experiment.

use std::collections::HashMap;

use electric_ship::fmi::variables::{Causality, Initial, Kind, Value, VARIABLES};
use electric_ship::fmi::{guid, xml};
use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};

const COMMITTED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/modelDescription.xml");

fn attrs(e: &BytesStart) -> HashMap<String, String> {
    e.attributes()
        .map(|a| {
            let a = a.expect("attribute");
            let key: &str = a.key.as_ref();
            (key.to_string(), a.normalized_value(XmlVersion::Explicit1_0).expect("value").into_owned())
        })
        .collect()
}

/// One parsed element: its name, attributes and the names of its ancestors.
#[derive(Debug)]
struct Elem {
    name: String,
    attrs: HashMap<String, String>,
    path: Vec<String>,
}

fn parse(xml_text: &str) -> Vec<Elem> {
    let mut r = Reader::from_str(xml_text);
    let mut stack: Vec<String> = Vec::new();
    let mut out = Vec::new();
    loop {
        match r.read_event().expect("well-formed XML") {
            Event::Start(e) => {
                let name = AsRef::<str>::as_ref(&e.name()).to_string();
                out.push(Elem { name: name.clone(), attrs: attrs(&e), path: stack.clone() });
                stack.push(name);
            }
            Event::Empty(e) => {
                let name = AsRef::<str>::as_ref(&e.name()).to_string();
                out.push(Elem { name, attrs: attrs(&e), path: stack.clone() });
            }
            Event::End(_) => {
                stack.pop();
            }
            Event::Eof => break,
            _ => {}
        }
    }
    assert!(stack.is_empty(), "unbalanced XML");
    out
}

#[test]
fn committed_file_is_what_the_table_produces() {
    let committed = std::fs::read_to_string(COMMITTED).unwrap_or_default();
    let generated = xml::model_description();
    assert!(
        committed == generated,
        "{COMMITTED} differs from what the variable table produces.\n\
         Regenerate it with `cargo run --bin write-model-description` and commit the result."
    );
}

#[test]
fn variables_round_trip() {
    let elems = parse(&xml::model_description());
    let svs: Vec<&Elem> = elems.iter().filter(|e| e.name == "ScalarVariable").collect();
    assert_eq!(svs.len(), VARIABLES.len());
    for (i, (sv, v)) in svs.iter().zip(VARIABLES).enumerate() {
        assert_eq!(sv.attrs["name"], v.name);
        assert_eq!(sv.attrs["valueReference"], v.vr.to_string(), "{}", v.name);
        assert_eq!(sv.attrs["causality"], v.causality.as_str(), "{}", v.name);
        assert_eq!(sv.attrs["variability"], v.variability.as_str(), "{}", v.name);
        assert_eq!(sv.attrs.get("initial").map(String::as_str), v.initial.map(|x| x.as_str()), "{}", v.name);
        // The type element follows its ScalarVariable.
        let pos = elems.iter().position(|e| std::ptr::eq(e, *sv)).unwrap();
        let ty = &elems[pos + 1];
        assert_eq!(ty.name, v.kind().as_str(), "{}", v.name);
        assert_eq!(ty.path.last().map(String::as_str), Some("ScalarVariable"));
        match (v.start(), ty.attrs.get("start")) {
            (None, None) => {}
            (Some(Value::Real(x)), Some(s)) => assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{}", v.name),
            (Some(Value::Integer(x)), Some(s)) => assert_eq!(s.parse::<i32>().unwrap(), x, "{}", v.name),
            (Some(Value::Boolean(x)), Some(s)) => assert_eq!(s == "true", x, "{}", v.name),
            (a, b) => panic!("{}: start {a:?} vs {b:?}", v.name),
        }
        assert!(i < VARIABLES.len());
    }
}

#[test]
fn header_flags_and_default_experiment() {
    let elems = parse(&xml::model_description());
    let root = &elems[0];
    assert_eq!(root.name, "fmiModelDescription");
    assert_eq!(root.attrs["fmiVersion"], "2.0");
    assert_eq!(root.attrs["guid"], guid());
    assert_eq!(root.attrs["variableNamingConvention"], "structured");
    let cs = elems.iter().find(|e| e.name == "CoSimulation").unwrap();
    assert_eq!(cs.attrs["modelIdentifier"], "ElectricShip");
    for (flag, value) in [
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canInterpolateInputs", "false"),
        ("canRunAsynchronuously", "false"),
        ("providesDirectionalDerivative", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
    ] {
        assert_eq!(cs.attrs[flag], value, "{flag}");
    }
    // Model Exchange in the same file, the same binary; an event indicator per event function
    let me = elems.iter().find(|e| e.name == "ModelExchange").unwrap();
    assert_eq!(me.attrs["modelIdentifier"], "ElectricShip");
    assert_eq!(me.attrs["completedIntegratorStepNotNeeded"], "false");
    assert_eq!(me.attrs["providesDirectionalDerivative"], "true");
    assert_eq!(root.attrs["numberOfEventIndicators"], electric_ship::model::plant::events::N.to_string());
    let order: Vec<&str> = elems.iter().map(|e| e.name.as_str()).filter(|n| *n == "ModelExchange" || *n == "CoSimulation").collect();
    assert_eq!(order, ["ModelExchange", "CoSimulation"], "the schema's order");
    let de = elems.iter().find(|e| e.name == "DefaultExperiment").unwrap();
    assert_eq!(de.attrs["startTime"], "0");
    // 40 L / v0 with L = 65.1 m and v0 = 13 kn = 13 · 1852 / 3600 m/s: 389.367 s.
    let stop: f64 = de.attrs["stopTime"].parse().unwrap();
    let expected = 40.0 * 65.1 / (13.0 * 1852.0 / 3600.0);
    assert!((stop - expected).abs() < 1e-9, "{stop} vs {expected}");
    assert!((stop - 389.367).abs() < 1e-3);
    let cats: Vec<&str> = elems.iter().filter(|e| e.name == "Category").map(|e| e.attrs["name"].as_str()).collect();
    for c in ["logEvents", "logSolver", "logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal", "logAll"] {
        assert!(cats.contains(&c), "{c}");
    }
}

#[test]
fn model_structure_follows_the_rules() {
    let elems = parse(&xml::model_description());
    let indices = |section: &str| -> Vec<usize> {
        elems
            .iter()
            .filter(|e| e.name == "Unknown" && e.path.last().map(String::as_str) == Some(section))
            .map(|e| e.attrs["index"].parse().unwrap())
            .collect()
    };
    // Outputs: exactly the variables with causality output, by 1-based index, ascending.
    let outputs: Vec<usize> =
        VARIABLES.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).map(|(i, _)| i + 1).collect();
    assert!(!outputs.is_empty());
    assert_eq!(indices("Outputs"), outputs);
    // Derivatives: the rows with a derivative= attribute, in table order; each names its state.
    let derivatives: Vec<usize> =
        VARIABLES.iter().enumerate().filter(|(_, v)| v.derivative_of.is_some()).map(|(i, _)| i + 1).collect();
    assert_eq!(derivatives.len(), electric_ship::model::N_STATES);
    assert_eq!(indices("Derivatives"), derivatives);
    let states: Vec<usize> = derivatives
        .iter()
        .map(|&i| {
            let vr = VARIABLES[i - 1].derivative_of.unwrap();
            VARIABLES.iter().position(|v| v.vr == vr).unwrap() + 1
        })
        .collect();
    let attr: Vec<usize> = elems.iter().filter_map(|e| e.attrs.get("derivative")).map(|d| d.parse().unwrap()).collect();
    assert_eq!(attr, states, "derivative= names the state's 1-based index");
    // InitialUnknowns (FMI 2.0 §2.2.8): outputs with initial approx or calculated, calculated
    // parameters, and the continuous states and their derivatives (initial calculated).
    let initial: Vec<usize> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(i, v)| {
            (v.causality == Causality::Output && matches!(v.initial, Some(Initial::Calculated | Initial::Approx)))
                || v.causality == Causality::CalculatedParameter
                || derivatives.contains(&(i + 1))
                || states.contains(&(i + 1))
        })
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(indices("InitialUnknowns"), initial);
    // No dependencies attribute: "depends on all" (stated on purpose).
    assert!(elems.iter().filter(|e| e.name == "Unknown").all(|e| !e.attrs.contains_key("dependencies")));
}

#[test]
fn units_are_declared_in_the_file() {
    let elems = parse(&xml::model_description());
    let mut units: HashMap<String, Vec<String>> = HashMap::new();
    let mut current = String::new();
    for e in &elems {
        if e.name == "Unit" {
            current = e.attrs["name"].clone();
            units.insert(current.clone(), vec![]);
        }
        if e.name == "DisplayUnit" {
            units.get_mut(&current).unwrap().push(e.attrs["name"].clone());
        }
    }
    for e in elems.iter().filter(|e| e.name == "Real") {
        if let Some(u) = e.attrs.get("unit") {
            let du = &units[u];
            if let Some(d) = e.attrs.get("displayUnit") {
                assert!(du.contains(d), "{d} under {u}");
            }
        }
    }
    // A display factor worked out by hand: 1 m/s = 3600 / 1852 kn = 1.943844… kn.
    let kn = elems.iter().find(|e| e.name == "DisplayUnit" && e.attrs["name"] == "kn").unwrap();
    assert!((kn.attrs["factor"].parse::<f64>().unwrap() - 1.943_844_492_440_6).abs() < 1e-12);
    // No Integer or Boolean carries a unit.
    for e in elems.iter().filter(|e| e.name == "Integer" || e.name == "Boolean") {
        assert!(!e.attrs.contains_key("unit"));
    }
    assert!(VARIABLES.iter().any(|v| v.kind() == Kind::Integer));
}

#[test]
fn committed_variable_reference_is_what_the_table_produces() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/variables.md");
    let committed = std::fs::read_to_string(path).expect("docs/variables.md is missing");
    assert!(
        committed == xml::variables_markdown(),
        "docs/variables.md is stale: run `cargo run --bin write-model-description` and commit it"
    );
    // every variable is listed once
    for v in VARIABLES {
        assert_eq!(committed.matches(&format!("| `{}` |", v.name)).count(), 1, "{}", v.name);
    }
}
