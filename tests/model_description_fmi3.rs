//! The FMI 3.0 `modelDescription.xml` (`electric_ship::fmi3::xml`) parses back (quick-xml) to
//! the one variable table: every row once, as `<Float64>`, `<Int32>` or `<Boolean>` with its
//! value reference, causality, variability, initial, unit, display unit, min, max and start;
//! `time` as the one independent variable; the ModelStructure's Output and InitialUnknown
//! lists the FMI 2.0 description's sets by value reference; the instantiation token the
//! binary's GUID; the elements in the order of the FMI 3.0 schema; the unit definitions, log
//! categories and default experiment the FMI 2.0 description's, byte for byte. (The schema
//! itself is checked by tests/python/test_fmi3.py with the standard's XSD.)

use std::collections::{HashMap, HashSet};

use electric_ship::fmi::variables::{Causality, Initial, Kind, VARIABLES};
use electric_ship::fmi::{guid, xml};
use electric_ship::fmi3::{self, xml::type_element, TIME_VR};
use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};

/// One parsed element: its name, attributes and depth (0 = the root).
struct Elem {
    name: String,
    attrs: HashMap<String, String>,
    depth: usize,
}

fn attrs(e: &BytesStart) -> HashMap<String, String> {
    e.attributes()
        .map(|a| {
            let a = a.expect("attribute");
            let key: &str = a.key.as_ref();
            (key.to_string(), a.normalized_value(XmlVersion::Explicit1_0).expect("value").into_owned())
        })
        .collect()
}

fn parse(text: &str) -> Vec<Elem> {
    let mut r = Reader::from_str(text);
    let (mut depth, mut out) = (0, Vec::new());
    loop {
        match r.read_event().expect("well-formed XML") {
            Event::Start(e) => {
                out.push(Elem { name: AsRef::<str>::as_ref(&e.name()).to_string(), attrs: attrs(&e), depth });
                depth += 1;
            }
            Event::Empty(e) => out.push(Elem { name: AsRef::<str>::as_ref(&e.name()).to_string(), attrs: attrs(&e), depth }),
            Event::End(_) => depth -= 1,
            Event::Eof => break,
            _ => {}
        }
    }
    assert_eq!(depth, 0, "unbalanced XML");
    out
}

/// The elements directly under the element named `parent` (at depth 1).
fn children<'a>(elems: &'a [Elem], parent: &str) -> Vec<&'a Elem> {
    let start = elems.iter().position(|e| e.depth == 1 && e.name == parent).unwrap_or_else(|| panic!("no <{parent}>"));
    elems[start + 1..].iter().take_while(|e| e.depth > 1).filter(|e| e.depth == 2).collect()
}

#[test]
fn root_token_and_element_order() {
    let text = fmi3::xml::model_description();
    let elems = parse(&text);
    let root = &elems[0];
    assert_eq!(root.name, "fmiModelDescription");
    assert_eq!(root.attrs["fmiVersion"], "3.0");
    assert_eq!(root.attrs["instantiationToken"], guid());
    assert!(!root.attrs.contains_key("guid"), "FMI 3.0 has no guid attribute");
    // the schema's sequence (fmi3ModelDescription.xsd), no element twice, nothing else
    let order: Vec<&str> = elems.iter().filter(|e| e.depth == 1).map(|e| e.name.as_str()).collect();
    assert_eq!(order, ["CoSimulation", "UnitDefinitions", "LogCategories", "DefaultExperiment", "ModelVariables", "ModelStructure"]);
    let cs = &elems.iter().find(|e| e.name == "CoSimulation").expect("CoSimulation").attrs;
    assert_eq!(cs["modelIdentifier"], "ElectricShip");
    for (k, v) in [("canGetAndSetFMUState", "true"), ("canSerializeFMUState", "true"), ("hasEventMode", "false"), ("canHandleVariableCommunicationStepSize", "true")] {
        assert_eq!(cs[k], v, "{k}");
    }
    assert!(!cs.contains_key("canNotUseMemoryManagementFunctions"), "an FMI 2.0 attribute");
}

#[test]
fn every_row_of_the_table_once_with_its_attributes() {
    let text = fmi3::xml::model_description();
    let elems = parse(&text);
    let vars = children(&elems, "ModelVariables");
    assert_eq!(vars.len(), VARIABLES.len() + 1, "the table's rows and time");
    let time = vars[0];
    assert_eq!((time.name.as_str(), time.attrs["name"].as_str(), time.attrs["valueReference"].as_str()), ("Float64", "time", "0"));
    assert_eq!(time.attrs["causality"], "independent");
    assert!(!time.attrs.contains_key("start") && !time.attrs.contains_key("initial"), "FMI 3.0 §2.4.7.5 forbids both");
    assert_eq!(vars.iter().filter(|e| e.attrs["causality"] == "independent").count(), 1);
    assert!(VARIABLES.iter().all(|v| v.vr != TIME_VR), "a row uses time's value reference");
    let vrs: HashSet<&str> = vars.iter().map(|e| e.attrs["valueReference"].as_str()).collect();
    assert_eq!(vrs.len(), vars.len(), "value references unique");
    for (e, v) in vars[1..].iter().zip(VARIABLES) {
        assert_eq!(e.name, type_element(v.kind()), "{}", v.name);
        assert_eq!(e.attrs["name"], v.name);
        assert_eq!(e.attrs["valueReference"], v.vr.to_string(), "{}", v.name);
        assert_eq!(e.attrs["causality"], v.causality.as_str(), "{}", v.name);
        assert_eq!(e.attrs["variability"], v.variability.as_str(), "{}", v.name);
        assert_eq!(e.attrs.get("initial").map(String::as_str), v.initial.map(|i| i.as_str()), "{}", v.name);
        assert_eq!(e.attrs.get("unit").map(String::as_str), v.unit, "{}", v.name);
        assert_eq!(e.attrs.get("displayUnit").map(String::as_str), v.display_unit, "{}", v.name);
        let num = |k: &str| e.attrs.get(k).map(|s| s.parse::<f64>().unwrap_or_else(|_| panic!("{} {k} = {s}", v.name)));
        assert_eq!(num("min"), v.min, "{}", v.name);
        assert_eq!(num("max"), v.max, "{}", v.name);
        // the start value reads back to the table's (the model's default), bit for bit
        let start = e.attrs.get("start");
        match v.start() {
            None => assert!(start.is_none(), "{}", v.name),
            Some(electric_ship::fmi::variables::Value::Real(x)) => {
                assert_eq!(start.expect("start").parse::<f64>().expect("Float64").to_bits(), x.to_bits(), "{}", v.name)
            }
            Some(electric_ship::fmi::variables::Value::Integer(i)) => assert_eq!(start.expect("start").parse::<i32>().ok(), Some(i), "{}", v.name),
            Some(electric_ship::fmi::variables::Value::Boolean(b)) => assert_eq!(start.expect("start").as_str(), if b { "true" } else { "false" }, "{}", v.name),
        }
        if v.kind() != Kind::Real {
            assert!(!e.attrs.contains_key("unit"), "{}: only Float64 has a unit here", v.name);
        }
    }
}

#[test]
fn model_structure_lists_outputs_and_initial_unknowns_by_value_reference() {
    let text = fmi3::xml::model_description();
    let elems = parse(&text);
    let structure = children(&elems, "ModelStructure");
    let listed = |name: &str| -> Vec<u32> {
        structure.iter().filter(|e| e.name == name).map(|e| e.attrs["valueReference"].parse().expect("vr")).collect()
    };
    let outputs: Vec<u32> = VARIABLES.iter().filter(|v| v.causality == Causality::Output).map(|v| v.vr).collect();
    assert!(!outputs.is_empty());
    assert_eq!(listed("Output"), outputs);
    let initial: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| {
            (v.causality == Causality::Output && matches!(v.initial, Some(Initial::Calculated | Initial::Approx)))
                || v.causality == Causality::CalculatedParameter
        })
        .map(|v| v.vr)
        .collect();
    assert_eq!(listed("InitialUnknown"), initial);
    // the schema's order: every Output before the first InitialUnknown, nothing else
    let names: Vec<&str> = structure.iter().map(|e| e.name.as_str()).collect();
    let first_iu = names.iter().position(|n| *n == "InitialUnknown").unwrap_or(names.len());
    assert!(names[..first_iu].iter().all(|n| *n == "Output") && names[first_iu..].iter().all(|n| *n == "InitialUnknown"));
}

/// The text of the element `name` (from `<name>` to `</name>`, or the empty `<name …/>`).
fn block<'a>(text: &'a str, name: &str) -> &'a str {
    let a = text.find(&format!("<{name}")).unwrap_or_else(|| panic!("no <{name}>"));
    let close = format!("</{name}>");
    let b = text[a..].find(&close).map(|i| a + i + close.len()).unwrap_or_else(|| a + text[a..].find("/>").expect("end") + 2);
    &text[a..b]
}

#[test]
fn shared_elements_are_the_fmi2_descriptions() {
    let (two, three) = (xml::model_description(), fmi3::xml::model_description());
    for name in ["UnitDefinitions", "LogCategories", "DefaultExperiment"] {
        assert_eq!(block(&two, name), block(&three, name), "{name}");
    }
    assert!(block(&three, "UnitDefinitions").contains("<Unit name=\"s\">"), "time's unit is defined");
    assert_eq!(three, fmi3::xml::model_description(), "reproducible");
}
