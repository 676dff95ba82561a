//! The FMI 3.0 functions this FMU does not provide (the capability flags and the absent
//! interface types say so), each present, because hosts resolve every symbol of the
//! standard's header, and each refusing with `fmi3Error` and a log line that says why (after
//! the instance and state checks of every entry point). As any fmi3Error, the refusal moves
//! the instance to the error state, from which `fmi3Reset` or `fmi3SetFMUState` recover it.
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

/// The names of the functions here (for the tests that call each).
pub const NOT_PROVIDED_FUNCTIONS: &[&str] = &[
    "fmi3EnterEventMode",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3ActivateModelPartition",
];

/// `fmi3EnterEventMode`: this FMU has no Event Mode (hasEventMode="false"; instantiate with eventModeUsed = false).
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(
    instance: fmi3Instance,
) -> fmi3Status {
    not_provided(instance, "fmi3EnterEventMode", "this FMU has no Event Mode (hasEventMode=\"false\"; instantiate with eventModeUsed = false)")
}

/// `fmi3GetNumberOfVariableDependencies`: variable dependencies are not provided: every output depends on every input (no dependencies attribute in ModelStructure).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut size_t,
) -> fmi3Status {
    let _ = (valueReference, nDependencies);
    not_provided(instance, "fmi3GetNumberOfVariableDependencies", "variable dependencies are not provided: every output depends on every input (no dependencies attribute in ModelStructure)")
}

/// `fmi3GetVariableDependencies`: variable dependencies are not provided: every output depends on every input (no dependencies attribute in ModelStructure).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut size_t,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut size_t,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: size_t,
) -> fmi3Status {
    let _ = (dependent, elementIndicesOfDependent, independents, elementIndicesOfIndependents, dependencyKinds, nDependencies);
    not_provided(instance, "fmi3GetVariableDependencies", "variable dependencies are not provided: every output depends on every input (no dependencies attribute in ModelStructure)")
}

/// `fmi3GetDirectionalDerivative`: directional derivatives are not provided (providesDirectionalDerivatives="false").
#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: size_t,
    knowns: *const fmi3ValueReference,
    nKnowns: size_t,
    seed: *const fmi3Float64,
    nSeed: size_t,
    sensitivity: *mut fmi3Float64,
    nSensitivity: size_t,
) -> fmi3Status {
    let _ = (unknowns, nUnknowns, knowns, nKnowns, seed, nSeed, sensitivity, nSensitivity);
    not_provided(instance, "fmi3GetDirectionalDerivative", "directional derivatives are not provided (providesDirectionalDerivatives=\"false\")")
}

/// `fmi3GetAdjointDerivative`: adjoint derivatives are not provided (providesAdjointDerivatives="false").
#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: size_t,
    knowns: *const fmi3ValueReference,
    nKnowns: size_t,
    seed: *const fmi3Float64,
    nSeed: size_t,
    sensitivity: *mut fmi3Float64,
    nSensitivity: size_t,
) -> fmi3Status {
    let _ = (unknowns, nUnknowns, knowns, nKnowns, seed, nSeed, sensitivity, nSensitivity);
    not_provided(instance, "fmi3GetAdjointDerivative", "adjoint derivatives are not provided (providesAdjointDerivatives=\"false\")")
}

/// `fmi3EnterConfigurationMode`: this FMU has no structural parameters, so no Configuration Mode.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(
    instance: fmi3Instance,
) -> fmi3Status {
    not_provided(instance, "fmi3EnterConfigurationMode", "this FMU has no structural parameters, so no Configuration Mode")
}

/// `fmi3ExitConfigurationMode`: this FMU has no structural parameters, so no Configuration Mode.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(
    instance: fmi3Instance,
) -> fmi3Status {
    not_provided(instance, "fmi3ExitConfigurationMode", "this FMU has no structural parameters, so no Configuration Mode")
}

/// `fmi3GetIntervalDecimal`: this FMU has no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, intervals, qualifiers);
    not_provided(instance, "fmi3GetIntervalDecimal", "this FMU has no clocks")
}

/// `fmi3GetIntervalFraction`: this FMU has no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    counters: *mut u64,
    resolutions: *mut u64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, counters, resolutions, qualifiers);
    not_provided(instance, "fmi3GetIntervalFraction", "this FMU has no clocks")
}

/// `fmi3GetShiftDecimal`: this FMU has no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    shifts: *mut fmi3Float64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, shifts);
    not_provided(instance, "fmi3GetShiftDecimal", "this FMU has no clocks")
}

/// `fmi3GetShiftFraction`: this FMU has no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    counters: *mut u64,
    resolutions: *mut u64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, counters, resolutions);
    not_provided(instance, "fmi3GetShiftFraction", "this FMU has no clocks")
}

/// `fmi3SetIntervalDecimal`: this FMU has no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    intervals: *const fmi3Float64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, intervals);
    not_provided(instance, "fmi3SetIntervalDecimal", "this FMU has no clocks")
}

/// `fmi3SetIntervalFraction`: this FMU has no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    counters: *const u64,
    resolutions: *const u64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, counters, resolutions);
    not_provided(instance, "fmi3SetIntervalFraction", "this FMU has no clocks")
}

/// `fmi3SetShiftDecimal`: this FMU has no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    shifts: *const fmi3Float64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, shifts);
    not_provided(instance, "fmi3SetShiftDecimal", "this FMU has no clocks")
}

/// `fmi3SetShiftFraction`: this FMU has no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    counters: *const u64,
    resolutions: *const u64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, counters, resolutions);
    not_provided(instance, "fmi3SetShiftFraction", "this FMU has no clocks")
}

/// `fmi3EvaluateDiscreteStates`: not provided (providesEvaluateDiscreteStates="false").
#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(
    instance: fmi3Instance,
) -> fmi3Status {
    not_provided(instance, "fmi3EvaluateDiscreteStates", "not provided (providesEvaluateDiscreteStates=\"false\")")
}

/// `fmi3UpdateDiscreteStates`: this FMU has no Event Mode (hasEventMode="false"): the discrete states are updated inside fmi3DoStep.
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    let _ = (discreteStatesNeedUpdate, terminateSimulation, nominalsOfContinuousStatesChanged, valuesOfContinuousStatesChanged, nextEventTimeDefined, nextEventTime);
    not_provided(instance, "fmi3UpdateDiscreteStates", "this FMU has no Event Mode (hasEventMode=\"false\"): the discrete states are updated inside fmi3DoStep")
}

/// `fmi3EnterContinuousTimeMode`: a Model Exchange function: this FMU provides only Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(
    instance: fmi3Instance,
) -> fmi3Status {
    not_provided(instance, "fmi3EnterContinuousTimeMode", "a Model Exchange function: this FMU provides only Co-Simulation")
}

/// `fmi3CompletedIntegratorStep`: a Model Exchange function: this FMU provides only Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    let _ = (noSetFMUStatePriorToCurrentPoint, enterEventMode, terminateSimulation);
    not_provided(instance, "fmi3CompletedIntegratorStep", "a Model Exchange function: this FMU provides only Co-Simulation")
}

/// `fmi3SetTime`: a Model Exchange function: this FMU provides only Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(
    instance: fmi3Instance,
    time: fmi3Float64,
) -> fmi3Status {
    let _ = (time,);
    not_provided(instance, "fmi3SetTime", "a Model Exchange function: this FMU provides only Co-Simulation")
}

/// `fmi3SetContinuousStates`: a Model Exchange function: this FMU provides only Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: size_t,
) -> fmi3Status {
    let _ = (continuousStates, nContinuousStates);
    not_provided(instance, "fmi3SetContinuousStates", "a Model Exchange function: this FMU provides only Co-Simulation")
}

/// `fmi3GetContinuousStateDerivatives`: a Model Exchange function: this FMU provides only Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: size_t,
) -> fmi3Status {
    let _ = (derivatives, nContinuousStates);
    not_provided(instance, "fmi3GetContinuousStateDerivatives", "a Model Exchange function: this FMU provides only Co-Simulation")
}

/// `fmi3GetEventIndicators`: a Model Exchange function: this FMU provides only Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: size_t,
) -> fmi3Status {
    let _ = (eventIndicators, nEventIndicators);
    not_provided(instance, "fmi3GetEventIndicators", "a Model Exchange function: this FMU provides only Co-Simulation")
}

/// `fmi3GetContinuousStates`: a Model Exchange function: this FMU provides only Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: size_t,
) -> fmi3Status {
    let _ = (continuousStates, nContinuousStates);
    not_provided(instance, "fmi3GetContinuousStates", "a Model Exchange function: this FMU provides only Co-Simulation")
}

/// `fmi3GetNominalsOfContinuousStates`: a Model Exchange function: this FMU provides only Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: size_t,
) -> fmi3Status {
    let _ = (nominals, nContinuousStates);
    not_provided(instance, "fmi3GetNominalsOfContinuousStates", "a Model Exchange function: this FMU provides only Co-Simulation")
}

/// `fmi3GetNumberOfEventIndicators`: a Model Exchange function: this FMU provides only Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    nEventIndicators: *mut size_t,
) -> fmi3Status {
    let _ = (nEventIndicators,);
    not_provided(instance, "fmi3GetNumberOfEventIndicators", "a Model Exchange function: this FMU provides only Co-Simulation")
}

/// `fmi3GetNumberOfContinuousStates`: a Model Exchange function: this FMU provides only Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut size_t,
) -> fmi3Status {
    let _ = (nContinuousStates,);
    not_provided(instance, "fmi3GetNumberOfContinuousStates", "a Model Exchange function: this FMU provides only Co-Simulation")
}

/// `fmi3EnterStepMode`: this FMU has no Event Mode (hasEventMode="false"): fmi3ExitInitializationMode enters Step Mode.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(
    instance: fmi3Instance,
) -> fmi3Status {
    not_provided(instance, "fmi3EnterStepMode", "this FMU has no Event Mode (hasEventMode=\"false\"): fmi3ExitInitializationMode enters Step Mode")
}

/// `fmi3GetOutputDerivatives`: output derivatives are not provided (maxOutputDerivativeOrder="0").
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: size_t,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: size_t,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, orders, values, nValues);
    not_provided(instance, "fmi3GetOutputDerivatives", "output derivatives are not provided (maxOutputDerivativeOrder=\"0\")")
}

/// `fmi3ActivateModelPartition`: a Scheduled Execution function: this FMU provides only Co-Simulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    clockReference: fmi3ValueReference,
    activationTime: fmi3Float64,
) -> fmi3Status {
    let _ = (clockReference, activationTime);
    not_provided(instance, "fmi3ActivateModelPartition", "a Scheduled Execution function: this FMU provides only Co-Simulation")
}
