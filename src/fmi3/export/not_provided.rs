//! The FMI 3.0 functions this FMU does not provide (the capability flags and the absent
//! interface types say so), each present, because hosts resolve every symbol of the
//! standard's header, and each refusing with `fmi3Error` and a log line that says why (after
//! the instance and state checks of every entry point). As any fmi3Error, the refusal moves
//! the instance to the error state, from which `fmi3Reset` or `fmi3SetFMUState` recover it.
//!
//! Each function is one row of the `refused!` table below: its name, its arguments after
//! `instance` (the signature of the standard's header) and the reason it logs.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

use libc::size_t;

use crate::fmi::types::Failure;

use super::super::state;
use super::super::types::*;
use super::with_instance;

/// The body of every function here: `fmi3Error` with `reason`.
fn not_provided(instance: fmi3Instance, name: &'static str, reason: &'static str) -> fmi3Status {
    with_instance(instance, state::NOT_PROVIDED.named(name), |_| Err(Failure::error(reason)))
}

/// Generates, for each row `name(args) => reason`, the `#[no_mangle] extern "C"` function
/// `name(instance, args) -> fmi3Status` that refuses with `reason`, and the list
/// [`NOT_PROVIDED_FUNCTIONS`] of the names in the order of the rows.
macro_rules! refused {
    ($($name:ident($($arg:ident: $ty:ty),* $(,)?) => $reason:literal;)*) => {
        $(
            #[doc = concat!("`", stringify!($name), "`: ", $reason, ".")]
            #[no_mangle]
            pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
                $(let _ = $arg;)*
                not_provided(instance, stringify!($name), $reason)
            }
        )*

        /// The names of the functions here (for the tests that call each).
        pub const NOT_PROVIDED_FUNCTIONS: &[&str] = &[$(stringify!($name)),*];
    };
}

refused! {
    fmi3EnterEventMode() =>
        "this FMU has no Event Mode (hasEventMode=\"false\"; instantiate with eventModeUsed = false)";
    fmi3GetNumberOfVariableDependencies(valueReference: fmi3ValueReference, nDependencies: *mut size_t) =>
        "variable dependencies are not provided: every output depends on every input (no dependencies attribute in ModelStructure)";
    fmi3GetVariableDependencies(
        dependent: fmi3ValueReference,
        elementIndicesOfDependent: *mut size_t,
        independents: *mut fmi3ValueReference,
        elementIndicesOfIndependents: *mut size_t,
        dependencyKinds: *mut fmi3DependencyKind,
        nDependencies: size_t,
    ) => "variable dependencies are not provided: every output depends on every input (no dependencies attribute in ModelStructure)";
    fmi3GetDirectionalDerivative(
        unknowns: *const fmi3ValueReference,
        nUnknowns: size_t,
        knowns: *const fmi3ValueReference,
        nKnowns: size_t,
        seed: *const fmi3Float64,
        nSeed: size_t,
        sensitivity: *mut fmi3Float64,
        nSensitivity: size_t,
    ) => "directional derivatives are not provided (providesDirectionalDerivatives=\"false\")";
    fmi3GetAdjointDerivative(
        unknowns: *const fmi3ValueReference,
        nUnknowns: size_t,
        knowns: *const fmi3ValueReference,
        nKnowns: size_t,
        seed: *const fmi3Float64,
        nSeed: size_t,
        sensitivity: *mut fmi3Float64,
        nSensitivity: size_t,
    ) => "adjoint derivatives are not provided (providesAdjointDerivatives=\"false\")";
    fmi3EnterConfigurationMode() => "this FMU has no structural parameters, so no Configuration Mode";
    fmi3ExitConfigurationMode() => "this FMU has no structural parameters, so no Configuration Mode";
    fmi3GetIntervalDecimal(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: size_t,
        intervals: *mut fmi3Float64,
        qualifiers: *mut fmi3IntervalQualifier,
    ) => "this FMU has no clocks";
    fmi3GetIntervalFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: size_t,
        counters: *mut u64,
        resolutions: *mut u64,
        qualifiers: *mut fmi3IntervalQualifier,
    ) => "this FMU has no clocks";
    fmi3GetShiftDecimal(valueReferences: *const fmi3ValueReference, nValueReferences: size_t, shifts: *mut fmi3Float64) =>
        "this FMU has no clocks";
    fmi3GetShiftFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: size_t,
        counters: *mut u64,
        resolutions: *mut u64,
    ) => "this FMU has no clocks";
    fmi3SetIntervalDecimal(valueReferences: *const fmi3ValueReference, nValueReferences: size_t, intervals: *const fmi3Float64) =>
        "this FMU has no clocks";
    fmi3SetIntervalFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: size_t,
        counters: *const u64,
        resolutions: *const u64,
    ) => "this FMU has no clocks";
    fmi3SetShiftDecimal(valueReferences: *const fmi3ValueReference, nValueReferences: size_t, shifts: *const fmi3Float64) =>
        "this FMU has no clocks";
    fmi3SetShiftFraction(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: size_t,
        counters: *const u64,
        resolutions: *const u64,
    ) => "this FMU has no clocks";
    fmi3EvaluateDiscreteStates() => "not provided (providesEvaluateDiscreteStates=\"false\")";
    fmi3UpdateDiscreteStates(
        discreteStatesNeedUpdate: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
        valuesOfContinuousStatesChanged: *mut fmi3Boolean,
        nextEventTimeDefined: *mut fmi3Boolean,
        nextEventTime: *mut fmi3Float64,
    ) => "this FMU has no Event Mode (hasEventMode=\"false\"): the discrete states are updated inside fmi3DoStep";
    fmi3EnterContinuousTimeMode() => "a Model Exchange function: this FMU provides only Co-Simulation";
    fmi3CompletedIntegratorStep(
        noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
        enterEventMode: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
    ) => "a Model Exchange function: this FMU provides only Co-Simulation";
    fmi3SetTime(time: fmi3Float64) => "a Model Exchange function: this FMU provides only Co-Simulation";
    fmi3SetContinuousStates(continuousStates: *const fmi3Float64, nContinuousStates: size_t) =>
        "a Model Exchange function: this FMU provides only Co-Simulation";
    fmi3GetContinuousStateDerivatives(derivatives: *mut fmi3Float64, nContinuousStates: size_t) =>
        "a Model Exchange function: this FMU provides only Co-Simulation";
    fmi3GetEventIndicators(eventIndicators: *mut fmi3Float64, nEventIndicators: size_t) =>
        "a Model Exchange function: this FMU provides only Co-Simulation";
    fmi3GetContinuousStates(continuousStates: *mut fmi3Float64, nContinuousStates: size_t) =>
        "a Model Exchange function: this FMU provides only Co-Simulation";
    fmi3GetNominalsOfContinuousStates(nominals: *mut fmi3Float64, nContinuousStates: size_t) =>
        "a Model Exchange function: this FMU provides only Co-Simulation";
    fmi3GetNumberOfEventIndicators(nEventIndicators: *mut size_t) =>
        "a Model Exchange function: this FMU provides only Co-Simulation";
    fmi3GetNumberOfContinuousStates(nContinuousStates: *mut size_t) =>
        "a Model Exchange function: this FMU provides only Co-Simulation";
    fmi3EnterStepMode() =>
        "this FMU has no Event Mode (hasEventMode=\"false\"): fmi3ExitInitializationMode enters Step Mode";
    fmi3GetOutputDerivatives(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: size_t,
        orders: *const fmi3Int32,
        values: *mut fmi3Float64,
        nValues: size_t,
    ) => "output derivatives are not provided (maxOutputDerivativeOrder=\"0\")";
    fmi3ActivateModelPartition(clockReference: fmi3ValueReference, activationTime: fmi3Float64) =>
        "a Scheduled Execution function: this FMU provides only Co-Simulation";
}
