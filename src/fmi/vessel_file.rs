//! Vessel files: one SSP 1.0 parameter set (`.ssv`) per ship, `vessels/<name>.ssv`
//! (docs/vessel-file.md).
//!
//! A vessel file lists `vessel.preset` first and then every other parameter of the vessel, by
//! its modelDescription name, with its unit and description: every parameter of the FMU but
//! the integrator's settings (`solver.*`, which belong to the run, not to the ship). The three
//! presets' files are written from the Rust presets by `cargo run --bin write-vessel-files`
//! (the FMU's `vessel.preset` stays the source); `tests/vessel_files.rs` checks that the
//! committed files are what this writes and that loading one gives its preset's parameters
//! whatever the order in which a host writes them.
//!
//! Why a complete file and the preset in it: the preset rule (docs/mmg.md §4, `preset.rs`)
//! keeps a parameter whose value differs from the current preset's. With every value listed
//! at preset k's value, a host that writes `vessel.preset` first overwrites the preset's
//! values with the same ones, and a host that writes it last keeps every value that differs
//! from the example vessel's and replaces the others by preset k's, which are equal: the same
//! parameters in every order.

use quick_xml::escape::escape;

use super::variables::{Causality, Data, Value, Var, UNITS, VARIABLES};
use super::xml::real_str;

/// The name of the preset parameter.
pub const PRESET: &str = "vessel.preset";

/// One shipped vessel file: `vessels/<file>`, written from preset `preset`.
#[derive(Clone, Copy, Debug)]
pub struct Shipped {
    /// File name under `vessels/`.
    pub file: &'static str,
    /// The preset it is written from (`vessel.preset`).
    pub preset: i32,
    /// What the ship is (the parameter set's description).
    pub title: &'static str,
}

/// The files of the three presets.
pub const SHIPPED: &[Shipped] = &[
    Shipped { file: "arcticaborg.ssv", preset: 0, title: "Arcticaborg, the paper's example vessel: L = 65.1 m, 13 kn, two 1620 kW azimuth pods, a 150 kW bow thruster, paper hull" },
    Shipped { file: "kvlcc2.ssv", preset: 1, title: "KVLCC2 tanker at full scale: L = 320 m, 15.5 kn, one screw (two motors in tandem) and rudder, MMG hull (Yasukawa & Yoshimura 2015)" },
    Shipped { file: "dp_vessel.ssv", preset: 2, title: "the DP vessel of the OSP dp-ship demo (OSOM): L = 107 m, two azimuth pods, bow tunnel thruster, hull estimated from the particulars" },
];

/// A run setting, not the ship's: the integrator's `solver.*` (not in a vessel file).
pub fn is_run_setting(name: &str) -> bool {
    name.starts_with("solver.")
}

/// The group of a parameter: its name up to the first `.` or `[` (`ship`, `pod`, `mmg`).
fn group(name: &str) -> &str {
    name.split(['.', '[']).next().unwrap_or(name)
}

/// The parameters of a vessel file, in the file's order: `vessel.preset` first, then every
/// other settable parameter that is not a run setting, by group (the preset's group, then the
/// others in the order of their first rows in the variable table), each in the table's order.
pub fn vessel_parameters() -> impl Iterator<Item = &'static Var> {
    let vessel = |v: &&Var| v.causality == Causality::Parameter && v.is_settable() && !is_run_setting(v.name);
    let mut groups: Vec<&str> = vec![group(PRESET)]; // the preset's group first, the preset leading it
    for v in VARIABLES.iter().filter(vessel) {
        if !groups.contains(&group(v.name)) {
            groups.push(group(v.name));
        }
    }
    let rank = move |v: &&Var| (v.name != PRESET, groups.iter().position(|g| *g == group(v.name)));
    let mut out: Vec<&'static Var> = VARIABLES.iter().filter(vessel).collect();
    out.sort_by_key(rank); // stable: the table's order within a group
    out.into_iter()
}

/// The data of the example vessel with `vessel.preset` = `k` set, as a host sets it.
pub fn preset_data(k: i32) -> Data {
    let mut d = Data::default();
    if let Some(v) = VARIABLES.iter().find(|v| v.name == PRESET) {
        v.set(&mut d, Value::Integer(k));
    }
    d
}

fn value_element(v: &Var, value: Value) -> String {
    match value {
        Value::Real(x) => match v.unit {
            Some(u) => format!("<ssv:Real value=\"{}\" unit=\"{}\"/>", real_str(x), escape(u)),
            None => format!("<ssv:Real value=\"{}\"/>", real_str(x)),
        },
        Value::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
        Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
    }
}

/// The SSP 1.0 unit definitions (`ssv:Units`) of the units the parameters use.
fn units_xml(out: &mut String) {
    out.push_str("  <ssv:Units>\n");
    for u in UNITS.iter().filter(|u| vessel_parameters().any(|v| v.unit == Some(u.name))) {
        let b = u.base;
        let exps = [("kg", b.kg), ("m", b.m), ("s", b.s), ("A", b.a), ("rad", b.rad)];
        let attrs: String = exps.iter().filter(|(_, e)| *e != 0).map(|(n, e)| format!(" {n}=\"{e}\"")).collect();
        out.push_str(&format!("    <ssc:Unit name=\"{}\"><ssc:BaseUnit{attrs}/></ssc:Unit>\n", escape(u.name)));
    }
    out.push_str("  </ssv:Units>\n");
}

/// The text of the vessel file of `s` (deterministic: the same table and presets give the
/// same bytes).
pub fn ssv(s: &Shipped) -> String {
    let d = preset_data(s.preset);
    let name = s.file.trim_end_matches(".ssv");
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(&format!(
        "<!-- ElectricShip vessel file (docs/vessel-file.md): {}.\n     \
         Written by the crate's program write-vessel-files from vessel.preset = {}; tests/vessel_files.rs checks it is not stale.\n     \
         For your own ship copy this file, rename it and edit the values: every entry is an FMU parameter by its\n     \
         modelDescription name, in the unit given (SI); scripts/electricship/vessel_file.py validates it. -->\n",
        escape(s.title),
        s.preset
    ));
    out.push_str(&format!(
        "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" version=\"1.0\" name=\"{name}\" description=\"{}\">\n",
        escape(s.title)
    ));
    out.push_str("  <ssv:Parameters>\n");
    let mut current = "";
    for v in vessel_parameters() {
        let g = group(v.name);
        if g != current {
            out.push_str(&format!("    <!-- {} -->\n", g.replace("--", "- -")));
            current = g;
        }
        out.push_str(&format!(
            "    <ssv:Parameter name=\"{}\" description=\"{}\">{}</ssv:Parameter>\n",
            escape(v.name),
            escape(v.description),
            value_element(v, v.get(&d))
        ));
    }
    out.push_str("  </ssv:Parameters>\n");
    units_xml(&mut out);
    out.push_str("</ssv:ParameterSet>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_files_list_the_preset_first_and_no_solver_setting() {
        let names: Vec<&str> = vessel_parameters().map(|v| v.name).collect();
        assert_eq!(names[0], PRESET);
        assert!(names.contains(&"ship.L") && names.contains(&"mmg.X_vv"), "{names:?}");
        assert!(!names.iter().any(|n| n.starts_with("solver.")));
        assert_eq!(names.iter().filter(|n| **n == PRESET).count(), 1);
    }

    #[test]
    fn no_comment_holds_a_double_hyphen() {
        // XML forbids "--" inside a comment: strict parsers (expat) refuse the file
        for s in SHIPPED {
            let text = ssv(s);
            for part in text.split("<!--").skip(1) {
                let comment = part.split("-->").next().unwrap_or("");
                assert!(!comment.contains("--"), "{}: {comment}", s.file);
            }
        }
    }

    #[test]
    fn a_preset_file_carries_its_preset_values() {
        let text = ssv(&SHIPPED[1]);
        assert!(text.contains("<ssv:Parameter name=\"vessel.preset\""));
        assert!(text.contains("<ssv:Integer value=\"1\"/>"));
        // KVLCC2's length, not the example vessel's 65.1 m
        assert!(text.contains("name=\"ship.L\"") && text.contains("<ssv:Real value=\"320\" unit=\"m\"/>"), "{text}");
    }
}
