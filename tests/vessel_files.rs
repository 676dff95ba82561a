//! The committed vessel files `vessels/*.ssv` are what `write-vessel-files` produces from the
//! Rust presets, and each, read back (quick-xml) and written into the FMU's data as a host
//! writes a parameter set, gives its preset's parameters whatever the order of the writes:
//! `vessel.preset` first (the file's order), last, and in the middle (fmpy's order: by value
//! reference).

use electric_ship::fmi::variables::{find_by_name, Causality, Data, Value, VARIABLES};
use electric_ship::fmi::vessel_file::{preset_data, ssv, Shipped, PRESET, SHIPPED};
use quick_xml::events::Event;
use quick_xml::{Reader, XmlVersion};

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/vessels");

fn committed(s: &Shipped) -> String {
    std::fs::read_to_string(format!("{DIR}/{}", s.file)).unwrap_or_default()
}

/// One entry of a parameter set: (name, value, unit).
type Entry = (String, Value, Option<String>);

/// The entries of a parameter set.
fn entries(text: &str) -> Vec<Entry> {
    let mut r = Reader::from_str(text);
    let mut out = Vec::new();
    let mut name = None;
    loop {
        match r.read_event().expect("well-formed XML") {
            Event::Start(e) | Event::Empty(e) => {
                let attr = |k: &str| {
                    e.attributes()
                        .map(|a| a.expect("attribute"))
                        .find(|a| AsRef::<str>::as_ref(&a.key) == k)
                        .map(|a| a.normalized_value(XmlVersion::Explicit1_0).expect("value").into_owned())
                };
                let tag = AsRef::<str>::as_ref(&e.name()).to_string();
                let value = attr("value");
                match tag.as_str() {
                    "ssv:Parameter" => name = attr("name"),
                    "ssv:Real" => out.push((name.take().expect("name"), Value::Real(value.expect("value").parse().expect("real")), attr("unit"))),
                    "ssv:Integer" => out.push((name.take().expect("name"), Value::Integer(value.expect("value").parse().expect("integer")), None)),
                    "ssv:Boolean" => out.push((name.take().expect("name"), Value::Boolean(value.expect("value") == "true"), None)),
                    _ => {}
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

/// The data after writing `entries` in their order into the example vessel's, as a host does
/// (each value checked against the variable's declared range first).
fn load(entries: &[Entry]) -> Data {
    let mut d = Data::default();
    for (name, value, _) in entries {
        let v = find_by_name(name).unwrap_or_else(|| panic!("unknown parameter {name}"));
        v.check(*value).unwrap_or_else(|e| panic!("{e}"));
        assert!(v.set(&mut d, *value), "{name}: not settable as {value:?}");
    }
    d
}

fn assert_same_parameters(got: &Data, want: &Data, what: &str) {
    for v in VARIABLES.iter().filter(|v| matches!(v.causality, Causality::Parameter | Causality::CalculatedParameter)) {
        assert_eq!(v.get(got), v.get(want), "{what}: {}", v.name);
    }
    assert_eq!(got.params, want.params, "{what}");
}

#[test]
fn committed_files_are_what_the_presets_produce() {
    for s in SHIPPED {
        assert!(
            committed(s) == ssv(s),
            "vessels/{} differs from what preset {} produces.\n\
             Regenerate the files with `cargo run --bin write-vessel-files` and commit them.",
            s.file,
            s.preset
        );
    }
}

#[test]
fn each_file_gives_its_presets_parameters_in_every_order() {
    for s in SHIPPED {
        let e = entries(&committed(s));
        assert_eq!(e[0].0, PRESET, "{}: vessel.preset first", s.file);
        assert_eq!(e[0].1, Value::Integer(s.preset));
        let want = preset_data(s.preset);
        for (what, order) in orders(&e) {
            assert_same_parameters(&load(&order), &want, &format!("{} in {what}", s.file));
        }
    }
}

#[test]
fn every_real_entry_names_its_declared_unit() {
    for s in SHIPPED {
        for (name, value, unit) in entries(&committed(s)) {
            if let Value::Real(_) = value {
                let v = find_by_name(&name).expect("known");
                assert_eq!(unit.as_deref(), v.unit, "{}: {name}", s.file);
            }
        }
    }
}

/// The three orders of the writes of `e` (its first entry is vessel.preset).
fn orders(e: &[Entry]) -> Vec<(&'static str, Vec<Entry>)> {
    let mut last = e[1..].to_vec();
    last.push(e[0].clone());
    let mut by_vr = e.to_vec();
    by_vr.sort_by_key(|(n, _, _)| find_by_name(n).map(|v| v.vr));
    vec![("the file's order", e.to_vec()), ("vessel.preset last", last), ("by value reference", by_vr)]
}

fn edited(e: &mut [Entry], name: &str, value: f64) {
    let entry = e.iter_mut().find(|(n, _, _)| n == name).expect(name);
    entry.1 = Value::Real(value);
}

#[test]
fn a_value_edited_in_a_preset_file_is_what_the_fmu_gets_in_every_order() {
    // a user's own KVLCC2: a slower rudder and a longer hull than the preset's
    let mut e = entries(&committed(&SHIPPED[1]));
    edited(&mut e, "rudder.rate_max", 0.03);
    edited(&mut e, "ship.L", 330.0);
    let mut want = preset_data(1);
    for (n, x) in [("rudder.rate_max", 0.03), ("ship.L", 330.0)] {
        find_by_name(n).expect(n).set(&mut want, Value::Real(x));
    }
    for (what, order) in orders(&e) {
        assert_same_parameters(&load(&order), &want, what);
    }
}

#[test]
fn a_value_edited_to_the_example_vessels_is_lost_when_the_preset_comes_last() {
    // the FMU's one limit (docs/mmg.md section 4) that scripts/electricship/vessel_file.py refuses on load:
    // KVLCC2's rudder rate edited to the example vessel's own value counts as "not set" when
    // vessel.preset = 1 is written after it, and takes the preset's
    let example = find_by_name("rudder.rate_max").expect("rudder.rate_max").get(&Data::default());
    let Value::Real(x) = example else { panic!("Real") };
    let mut e = entries(&committed(&SHIPPED[1]));
    edited(&mut e, "rudder.rate_max", x);
    let got: Vec<Value> = orders(&e).iter().map(|(_, o)| find_by_name("rudder.rate_max").expect("var").get(&load(o))).collect();
    assert_eq!(got[0], example, "preset first: the edited value");
    assert_eq!(got[1], find_by_name("rudder.rate_max").expect("var").get(&preset_data(1)), "preset last: the preset's");
    assert_ne!(got[0], got[1]);
}
