//! The FMI 3.0 `modelDescription.xml`, written from the one variable table
//! (`crate::fmi::variables`) by a second writer beside the FMI 2.0 one (`crate::fmi::xml`,
//! whose unit definitions, log categories and default experiment it shares).
//!
//! What differs from FMI 2.0 (FMI 3.0.2 §2.4):
//! * `fmiVersion="3.0"` and `instantiationToken` (the GUID of the FMI 2.0 description: both
//!   are derived from the same table, and the one binary checks either against it);
//! * `<CoSimulation>` with FMI 3.0's capability flags (`canGetAndSetFMUState`,
//!   `providesDirectionalDerivatives`, `hasEventMode`, …);
//! * one element per variable named by its type — the table's Real, Integer and Boolean rows
//!   are `<Float64>`, `<Int32>` and `<Boolean>` — with causality, variability, initial, unit,
//!   display unit, min, max and start from the same row as in FMI 2.0;
//! * `time`, the independent variable FMI 3.0 requires ("exactly one variable of an FMU must
//!   be defined as independent", §2.4.7.4), value reference [`TIME_VR`] (0, below every
//!   block of the table), unit `s`: the instance time, not a row of the table (it is the FMI
//!   3.0 binding's, like the instantiation token);
//! * `<ModelStructure>` with one `<Output>` per output and one `<InitialUnknown>` per output
//!   of initial calculated/approx and per calculated parameter ([`is_initial_unknown`]), by
//!   value reference.
//!
//! The file is reproducible (no generation date).

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::fmi::variables::{Causality, Initial, Kind, Var, VARIABLES};
use crate::fmi::xml::{
    empty, end, real_str, start, value_str, write_default_experiment, write_log_categories, write_unit_definitions, W,
};
use crate::fmi::{guid, MODEL_IDENTIFIER};

use super::TIME_VR;

/// FMI 3.0's element name of a table type.
pub fn type_element(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "Float64",
        Kind::Integer => "Int32",
        Kind::Boolean => "Boolean",
        Kind::String => "String",
    }
}

/// Is `v` an `<InitialUnknown>` of this Co-Simulation FMU (FMI 3.0.2 §2.4.8): an output with
/// initial approx or calculated, or a calculated parameter. (Continuous states and their
/// derivatives enter only for Model Exchange, with `<ContinuousStateDerivative>`, which this
/// description does not declare.)
pub fn is_initial_unknown(v: &Var) -> bool {
    (v.causality == Causality::Output && matches!(v.initial, Some(Initial::Approx | Initial::Calculated) | None))
        || v.causality == Causality::CalculatedParameter
}

/// The `<CoSimulation>` capability flags.
pub const CO_SIMULATION: &[(&str, &str)] = &[
    ("modelIdentifier", MODEL_IDENTIFIER),
    ("needsExecutionTool", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canGetAndSetFMUState", "true"),
    ("canSerializeFMUState", "true"),
    ("providesDirectionalDerivatives", "false"),
    ("providesAdjointDerivatives", "false"),
    ("providesPerElementDependencies", "false"),
    ("canHandleVariableCommunicationStepSize", "true"),
    ("maxOutputDerivativeOrder", "0"),
    ("providesIntermediateUpdate", "false"),
    ("mightReturnEarlyFromDoStep", "false"),
    ("canReturnEarlyAfterIntermediateUpdate", "false"),
    ("hasEventMode", "false"),
    ("providesEvaluateDiscreteStates", "false"),
];

fn write_variable(w: &mut W, v: &Var) -> std::io::Result<()> {
    let vr = v.vr.to_string();
    let int = v.kind() == Kind::Integer;
    let bound = |m: f64| if int { (m as i64).to_string() } else { real_str(m) };
    let (min, max) = (v.min.map(bound), v.max.map(bound));
    let start_value = v.start().map(value_str);
    let mut attrs: Vec<(&str, &str)> = vec![("name", v.name), ("valueReference", &vr)];
    if !v.description.is_empty() {
        attrs.push(("description", v.description));
    }
    attrs.push(("causality", v.causality.as_str()));
    attrs.push(("variability", v.variability.as_str()));
    if let Some(i) = v.initial {
        attrs.push(("initial", i.as_str()));
    }
    let optional = [("unit", v.unit), ("displayUnit", v.display_unit), ("min", min.as_deref()), ("max", max.as_deref()), ("start", start_value.as_deref())];
    attrs.extend(optional.into_iter().filter_map(|(k, x)| x.map(|x| (k, x))));
    empty(w, type_element(v.kind()), &attrs)
}

/// The whole FMI 3.0 `modelDescription.xml`.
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
    let token = guid();
    start(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "3.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("instantiationToken", &token),
            (
                "description",
                "Transient modes of the propulsion complex with thrusters of an electric ship \
                 (Yarovenko et al.), solved with the Runge-Kutta-Merson method",
            ),
            ("version", env!("CARGO_PKG_VERSION")),
            ("license", "MIT"),
            ("generationTool", "electric-ship write-model-description --fmi3"),
            ("variableNamingConvention", "structured"),
        ],
    )?;
    empty(&mut w, "CoSimulation", CO_SIMULATION)?;
    write_unit_definitions(&mut w)?;
    write_log_categories(&mut w)?;
    write_default_experiment(&mut w)?;

    start(&mut w, "ModelVariables", &[])?;
    let time_vr = TIME_VR.to_string();
    empty(
        &mut w,
        "Float64",
        &[
            ("name", "time"),
            ("valueReference", &time_vr),
            ("description", "Simulation time (the independent variable; set by fmi3EnterInitializationMode's startTime and fmi3DoStep)"),
            ("causality", "independent"),
            ("variability", "continuous"),
            ("unit", "s"),
        ],
    )?;
    for v in VARIABLES {
        write_variable(&mut w, v)?;
    }
    end(&mut w, "ModelVariables")?;

    // No `dependencies` attribute: the outputs may depend on every input (as in FMI 2.0).
    start(&mut w, "ModelStructure", &[])?;
    for v in VARIABLES.iter().filter(|v| v.causality == Causality::Output) {
        empty(&mut w, "Output", &[("valueReference", &v.vr.to_string())])?;
    }
    for v in VARIABLES.iter().filter(|v| is_initial_unknown(v)) {
        empty(&mut w, "InitialUnknown", &[("valueReference", &v.vr.to_string())])?;
    }
    end(&mut w, "ModelStructure")?;
    end(&mut w, "fmiModelDescription")?;

    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    Ok(String::from_utf8(bytes).unwrap_or_default())
}
