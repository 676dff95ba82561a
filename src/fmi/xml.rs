//! Writes `modelDescription.xml` from the variable table with quick-xml.
//!
//! The file is reproducible (no generation date): the same table always gives the same
//! bytes, which `tests/model_description.rs` compares with the committed file.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

use crate::model::Params;

use super::logging::{CATEGORIES, LOG_ALL, LOG_ALL_DESCRIPTION};
use super::variables::{Causality, Initial, Kind, Value, Var, UNITS, VARIABLES};
use super::{guid, MODEL_IDENTIFIER};

/// Communication step of the default experiment (s).
pub const DEFAULT_STEP_SIZE: f64 = 0.1;
/// Length of the default experiment in units of relative time T (the paper's maneuver ends
/// at T = 40).
pub const DEFAULT_STOP_T: f64 = 40.0;

/// `stopTime` of the default experiment: 40 · L / v0 for the default ship (s).
pub fn default_stop_time() -> f64 {
    let s = Params::default().ship;
    DEFAULT_STOP_T * s.length / s.v0
}

/// Formats a Real attribute: the shortest decimal that reads back to the same f64, in
/// exponent form outside 1e-4 ≤ |x| < 1e15 (`1e-10` rather than `0.0000000001`).
pub fn real_str(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (1e-4..1e15).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

pub(crate) fn value_str(v: Value) -> String {
    match v {
        Value::Real(x) => real_str(x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

pub(crate) type W = Writer<Vec<u8>>;

pub(crate) fn empty(w: &mut W, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    let mut e = BytesStart::new(name);
    for a in attrs {
        e.push_attribute(*a);
    }
    w.write_event(Event::Empty(e))
}

pub(crate) fn start(w: &mut W, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    let mut e = BytesStart::new(name);
    for a in attrs {
        e.push_attribute(*a);
    }
    w.write_event(Event::Start(e))
}

pub(crate) fn end(w: &mut W, name: &str) -> std::io::Result<()> {
    w.write_event(Event::End(BytesEnd::new(name)))
}

fn write_variable(w: &mut W, v: &Var) -> std::io::Result<()> {
    let vr = v.vr.to_string();
    let mut attrs: Vec<(&str, &str)> = vec![("name", v.name), ("valueReference", &vr)];
    if !v.description.is_empty() {
        attrs.push(("description", v.description));
    }
    attrs.push(("causality", v.causality.as_str()));
    attrs.push(("variability", v.variability.as_str()));
    if let Some(i) = v.initial {
        attrs.push(("initial", i.as_str()));
    }
    start(w, "ScalarVariable", &attrs)?;

    let min = v.min.map(|m| if v.kind() == Kind::Integer { (m as i64).to_string() } else { real_str(m) });
    let max = v.max.map(|m| if v.kind() == Kind::Integer { (m as i64).to_string() } else { real_str(m) });
    let start_value = v.start().map(value_str);
    let derivative = v.derivative_of.and_then(index_of).map(|i| (i + 1).to_string());
    let mut t: Vec<(&str, &str)> = Vec::new();
    if let Some(d) = &derivative {
        t.push(("derivative", d));
    }
    if let Some(u) = v.unit {
        t.push(("unit", u));
    }
    if let Some(d) = v.display_unit {
        t.push(("displayUnit", d));
    }
    if let Some(m) = &min {
        t.push(("min", m));
    }
    if let Some(m) = &max {
        t.push(("max", m));
    }
    if let Some(s) = &start_value {
        t.push(("start", s));
    }
    empty(w, v.kind().as_str(), &t)?;
    end(w, "ScalarVariable")
}

/// The 0-based position in ModelVariables of the variable with value reference `vr`.
fn index_of(vr: u32) -> Option<usize> {
    VARIABLES.iter().position(|v| v.vr == vr)
}

/// Is `v` a continuous state (the state of a derivative row)?
pub fn is_state(v: &Var) -> bool {
    VARIABLES.iter().any(|d| d.derivative_of == Some(v.vr))
}

/// Is `v` an InitialUnknown (FMI 2.0 §2.2.8): an output with initial approx or calculated, a
/// calculated parameter, or a continuous state or state derivative with initial approx or
/// calculated (all of them here: the initialization computes the state).
pub fn is_initial_unknown(v: &Var) -> bool {
    let computed = matches!(v.initial, Some(Initial::Approx) | Some(Initial::Calculated) | None);
    (v.causality == Causality::Output && computed)
        || v.causality == Causality::CalculatedParameter
        || ((v.derivative_of.is_some() || is_state(v)) && computed)
}

/// The whole `modelDescription.xml`.
pub fn model_description() -> String {
    match write_model_description() {
        Ok(s) => s,
        // Writing into a Vec cannot fail; keep the signature infallible for callers.
        Err(e) => format!("<!-- error: {e} -->"),
    }
}

fn write_model_description() -> std::io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let guid = guid();
    let version = env!("CARGO_PKG_VERSION");
    let n_events = crate::model::plant::events::N.to_string();
    start(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("guid", &guid),
            (
                "description",
                "Transient modes of the propulsion complex with thrusters of an electric ship \
                 (Yarovenko et al.), solved with the Runge-Kutta-Merson method",
            ),
            ("version", version),
            ("license", "MIT"),
            ("generationTool", "electric-ship write-model-description"),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", &n_events),
        ],
    )?;
    empty(
        &mut w,
        "ModelExchange",
        &[
            ("modelIdentifier", MODEL_IDENTIFIER),
            ("needsExecutionTool", "false"),
            ("completedIntegratorStepNotNeeded", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "true"),
        ],
    )?;
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", MODEL_IDENTIFIER),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ],
    )?;

    write_unit_definitions(&mut w)?;
    write_log_categories(&mut w)?;
    write_default_experiment(&mut w)?;

    start(&mut w, "ModelVariables", &[])?;
    for v in VARIABLES {
        write_variable(&mut w, v)?;
    }
    end(&mut w, "ModelVariables")?;

    start(&mut w, "ModelStructure", &[])?;
    // Indices are 1-based positions in ModelVariables. No `dependencies` attribute: the
    // outputs may depend on every input (the standard's meaning of an absent attribute).
    let outputs: Vec<usize> = (0..VARIABLES.len()).filter(|i| VARIABLES[*i].causality == Causality::Output).collect();
    start(&mut w, "Outputs", &[])?;
    for i in &outputs {
        let idx = (i + 1).to_string();
        empty(&mut w, "Unknown", &[("index", &idx)])?;
    }
    end(&mut w, "Outputs")?;
    // The state derivatives, in the order of the states (their `derivative=` rows). No
    // `dependencies`: a derivative may depend on every state and input (the standard's
    // meaning of an absent attribute).
    let derivatives: Vec<usize> = (0..VARIABLES.len()).filter(|i| VARIABLES[*i].derivative_of.is_some()).collect();
    if !derivatives.is_empty() {
        start(&mut w, "Derivatives", &[])?;
        for i in &derivatives {
            let idx = (i + 1).to_string();
            empty(&mut w, "Unknown", &[("index", &idx)])?;
        }
        end(&mut w, "Derivatives")?;
    }
    let initial: Vec<usize> = (0..VARIABLES.len()).filter(|i| is_initial_unknown(&VARIABLES[*i])).collect();
    if !initial.is_empty() {
        start(&mut w, "InitialUnknowns", &[])?;
        for i in &initial {
            let idx = (i + 1).to_string();
            empty(&mut w, "Unknown", &[("index", &idx)])?;
        }
        end(&mut w, "InitialUnknowns")?;
    }
    end(&mut w, "ModelStructure")?;
    end(&mut w, "fmiModelDescription")?;

    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    Ok(String::from_utf8(bytes).unwrap_or_default())
}

/// `UnitDefinitions` from [`UNITS`] (the same element in FMI 2.0 and 3.0).
pub(crate) fn write_unit_definitions(w: &mut W) -> std::io::Result<()> {
    start(w, "UnitDefinitions", &[])?;
    for u in UNITS {
        start(w, "Unit", &[("name", u.name)])?;
        let exps = [("kg", u.base.kg), ("m", u.base.m), ("s", u.base.s), ("A", u.base.a), ("rad", u.base.rad)];
        let vals: Vec<(&str, String)> = exps.iter().filter(|(_, e)| *e != 0).map(|(n, e)| (*n, e.to_string())).collect();
        let attrs: Vec<(&str, &str)> = vals.iter().map(|(n, e)| (*n, e.as_str())).collect();
        empty(w, "BaseUnit", &attrs)?;
        for d in u.display {
            let f = real_str(d.factor);
            empty(w, "DisplayUnit", &[("name", d.name), ("factor", &f)])?;
        }
        end(w, "Unit")?;
    }
    end(w, "UnitDefinitions")?;
    Ok(())
}

/// `LogCategories`: every category and `logAll` (the same element in FMI 2.0 and 3.0).
pub(crate) fn write_log_categories(w: &mut W) -> std::io::Result<()> {
    start(w, "LogCategories", &[])?;
    for c in CATEGORIES {
        empty(w, "Category", &[("name", c.name()), ("description", c.description())])?;
    }
    empty(w, "Category", &[("name", LOG_ALL), ("description", LOG_ALL_DESCRIPTION)])?;
    end(w, "LogCategories")?;
    Ok(())
}

/// `DefaultExperiment`: the paper's maneuver (the same element in FMI 2.0 and 3.0).
pub(crate) fn write_default_experiment(w: &mut W) -> std::io::Result<()> {
    let stop = real_str(default_stop_time());
    let tol = real_str(crate::solver::Tolerances::default().rtol);
    let step = real_str(DEFAULT_STEP_SIZE);
    empty(
        w,
        "DefaultExperiment",
        &[("startTime", "0"), ("stopTime", &stop), ("tolerance", &tol), ("stepSize", &step)],
    )?;
    Ok(())
}

/// The variable reference as a Markdown document (`docs/variables.md`), written from the same
/// table as the XML: name, causality, type, unit, start, min/max, description.
pub fn variables_markdown() -> String {
    use super::variables::{Causality, VARIABLES};
    let mut s = String::new();
    s.push_str("# ElectricShip.fmu — variables\n\n");
    s.push_str("Generated from the variable table (`src/fmi/variables/table.rs`) by\n");
    s.push_str("`cargo run --bin write-model-description`; a test fails when this file is stale.\n");
    s.push_str("Start values are the example vessel's (\"Arcticaborg\").\n");
    let sections = [
        (Causality::Input, "Inputs"),
        (Causality::Output, "Outputs"),
        (Causality::Parameter, "Parameters"),
        (Causality::CalculatedParameter, "Calculated parameters"),
        (Causality::Local, "Continuous states and their derivatives (what a Model Exchange host integrates)"),
    ];
    for (c, title) in sections {
        s.push_str(&format!("\n## {title}\n\n| name | vr | type | unit | start | min | max | description |\n|---|---|---|---|---|---|---|---|\n"));
        for v in VARIABLES.iter().filter(|v| v.causality == c) {
            let start = v.start().map(value_str).unwrap_or_default();
            let opt = |x: Option<f64>| x.map(real_str).unwrap_or_default();
            s.push_str(&format!(
                "| `{}` | {} | {} | {} | {} | {} | {} | {} |\n",
                v.name,
                v.vr,
                v.kind().as_str(),
                v.unit.unwrap_or(""),
                start,
                opt(v.min),
                opt(v.max),
                v.description.replace('|', "/")
            ));
        }
    }
    s
}
