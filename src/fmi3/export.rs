//! The FMI 3.0 Co-Simulation entry points of the life cycle (instantiate, initialize, step,
//! terminate, reset, free, logging); the getters and setters are in `export/values.rs`, the
//! FMU-state functions in `export/fmu_state.rs`, the functions not provided in
//! `export/not_provided.rs`.
//!
//! Every function converts its arguments and forwards to the same safe methods of
//! `crate::fmi::Instance` as the FMI 2.0 entry points, through one wrapper, [`with_instance`],
//! which does what the FMI 2.0 wrapper does: looks the handle up in the registry (a null,
//! freed, foreign or junk handle is `fmi3Error`, nothing to log to), locks the instance (a
//! call while another runs is `fmi3Error`), refuses an instance made by `fmi2Instantiate`
//! (and the FMI 2.0 functions refuse one made here), checks the FMI 3.0 state machine
//! ([`super::state`]), runs the body under `catch_unwind` (a panic is `fmi3Error`, logged,
//! never an unwinding across the C boundary), logs a failure once prefixed with the
//! function's name and moves the instance to `error` (`fmi3Error`) or `fatal` (`fmi3Fatal`).
//! An `fmi3Discard` leaves the state as it is: FMI 3.0.2 §2.2.4 defines it as "the FMU is in
//! the same state as before the call", which [`fmi3DoStep`] makes true by restoring it.
//!
//! # Safety (common to every function here)
//! Instance and state handles are checked against the registry, so any value is safe there.
//! Every array argument must be null or point to at least as many elements as its length
//! argument says, strings must be null or NUL-terminated, and out-arguments must be null or
//! writable: the standard's rules for the caller, which no callee can check.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use libc::{c_char, size_t};

use crate::fmi::export::{c_str, free_instance, panic_message, set_debug_logging};
use crate::fmi::guid;
use crate::fmi::logging::{log_raw_fmi3, Fmi3LogMessage, LogCategory, Logger};
use crate::fmi::registry;
use crate::fmi::types::{Failure, FmiResult, Status};
use crate::fmi::{Instance, ModelState};

use super::state::{self, Call};
use super::types::*;

mod fmu_state;
mod not_provided;
mod values;
pub use fmu_state::*;
pub use not_provided::*;
pub use values::*;

/// Runs `body` on the instance behind `c` for the function `call` (see the module doc).
pub fn with_instance(c: fmi3Instance, call: Call, body: impl FnOnce(&mut Instance) -> FmiResult) -> fmi3Status {
    let Some(shared) = registry::lookup(c) else {
        return Status::Error.raw();
    };
    let Ok(mut guard) = registry::try_lock(&shared) else {
        return Status::Error.raw();
    };
    let inst: &mut Instance = &mut guard;
    let result = catch_unwind(AssertUnwindSafe(|| {
        if !inst.logger.is_fmi3() {
            return Err(Failure::error("an FMI 2.0 instance (made by fmi2Instantiate): call the fmi2* functions"));
        }
        if !call.allowed(inst.core.mode) {
            return Err(Failure::error(format!("illegal call in state {}", state::name(inst.core.mode))));
        }
        body(&mut *inst)
    }));
    let fail = match result {
        Ok(Ok(s)) => return s.raw(),
        Ok(Err(fail)) => fail,
        Err(payload) => Failure::error(format!(
            "internal error (panic: {}); the instance is now in state error",
            panic_message(payload.as_ref())
        )),
    };
    inst.logger.log(fail.status, LogCategory::for_status(fail.status), &format!("{}: {}", call.name, fail.message));
    match fail.status {
        Status::Fatal => inst.core.mode = ModelState::Fatal,
        Status::Error if inst.core.mode != ModelState::Fatal => inst.core.mode = ModelState::Error,
        _ => {}
    }
    fail.status.raw()
}

/// Writes `value` to the out-argument `p`.
///
/// # Safety
/// `p` is null or valid for one write.
pub(crate) unsafe fn put<T>(p: *mut T, value: T, what: &str) -> FmiResult<()> {
    if p.is_null() {
        return Err(Failure::error(format!("argument {what} is NULL")));
    }
    // SAFETY: non-null; the caller's contract.
    unsafe { *p = value };
    Ok(())
}

// ------------------------------------------------------------------------------------------
// Inquiry, logging

/// `fmi3GetVersion`: `"3.0"`.
#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    VERSION.as_ptr()
}

/// `fmi3SetDebugLogging`: as `fmi2SetDebugLogging` (the same categories; an unknown name is
/// ignored with `fmi3Warning`).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: size_t,
    categories: *const fmi3String,
) -> fmi3Status {
    with_instance(instance, state::SET_DEBUG_LOGGING, |inst| unsafe {
        set_debug_logging(inst, "fmi3SetDebugLogging", loggingOn != FMI3_FALSE, nCategories, categories)
    })
}

// ------------------------------------------------------------------------------------------
// Instantiation

/// What `fmi3InstantiateCoSimulation` checks before it creates an instance: the name, the
/// token and the importer's choices this FMU cannot follow. `Err` is the reason to log.
///
/// # Safety
/// The strings are null or NUL-terminated.
unsafe fn check_instantiation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    eventModeUsed: fmi3Boolean,
) -> Result<&'static str, String> {
    let name = match unsafe { c_str(instanceName, "instanceName") } {
        Ok(n) if !n.trim().is_empty() => n,
        Ok(_) => return Err("instanceName is empty".into()),
        Err(e) => return Err(e.message),
    };
    let expected = guid();
    match unsafe { c_str(instantiationToken, "instantiationToken") } {
        Ok(g) if g == expected => {}
        Ok(g) => {
            return Err(format!(
                "instantiationToken \"{g}\" does not match this binary's \"{expected}\" (modelDescription.xml and binary differ)"
            ))
        }
        Err(e) => return Err(e.message),
    }
    if eventModeUsed != FMI3_FALSE {
        return Err("eventModeUsed = true: this FMU has no Event Mode (hasEventMode=\"false\"); instantiate with eventModeUsed = false".into());
    }
    Ok(name)
}

/// `fmi3InstantiateCoSimulation`: checks the instance name and the instantiation token (the
/// GUID of the FMI 2.0 model description: both are derived from the one variable table) and
/// refuses `eventModeUsed = true` (`hasEventMode="false"`). `earlyReturnAllowed` is accepted
/// (the FMU never returns early); required intermediate variables are ignored with a
/// warning (`providesIntermediateUpdate="false"`: the callback is never called). A null
/// `logMessage` logs nothing; the resource path (the model needs no resources) is kept for
/// diagnostics only. Returns null, with a log line if there is a logger, when refused.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: size_t,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<Fmi3LogMessage>,
    intermediateUpdate: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    let _ = (visible, earlyReturnAllowed, requiredIntermediateVariables, intermediateUpdate);
    let result = catch_unwind(AssertUnwindSafe(|| unsafe {
        let name = match check_instantiation(instanceName, instantiationToken, eventModeUsed) {
            Ok(n) => n,
            Err(m) => {
                let m = format!("fmi3InstantiateCoSimulation: {m}");
                log_raw_fmi3(logMessage, instanceEnvironment, Status::Error, LogCategory::StatusError, &m);
                return std::ptr::null_mut();
            }
        };
        let logger = Logger::new_fmi3(logMessage, instanceEnvironment, name, loggingOn != FMI3_FALSE);
        if nRequiredIntermediateVariables > 0 {
            logger.log(
                Status::Warning,
                LogCategory::StatusWarning,
                &format!(
                    "fmi3InstantiateCoSimulation: {nRequiredIntermediateVariables} required intermediate variable(s) ignored: \
                     this FMU never enters Intermediate Update Mode (providesIntermediateUpdate=\"false\")"
                ),
            );
        }
        let resource_dir = if resourcePath.is_null() {
            None
        } else {
            Some(PathBuf::from(CStr::from_ptr(resourcePath).to_string_lossy().into_owned()))
        };
        let inst = Instance::new(logger, resource_dir);
        inst.log_event(&format!("fmi3InstantiateCoSimulation: instance \"{name}\" created (instantiation token {})", guid()));
        registry::insert(inst)
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// The refusal of an interface type this FMU does not provide: null, with a log line.
fn refuse_interface(function: &str, what: &str, env: fmi3InstanceEnvironment, log: Option<Fmi3LogMessage>) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let m = format!("{function}: this FMU provides only Co-Simulation ({what} is not provided; use fmi3InstantiateCoSimulation)");
        log_raw_fmi3(log, env, Status::Error, LogCategory::StatusError, &m);
    }));
    std::ptr::null_mut()
}

/// `fmi3InstantiateModelExchange`: not provided (no `<ModelExchange>` element): null.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<Fmi3LogMessage>,
) -> fmi3Instance {
    let _ = (instanceName, instantiationToken, resourcePath, visible, loggingOn);
    refuse_interface("fmi3InstantiateModelExchange", "Model Exchange", instanceEnvironment, logMessage)
}

/// `fmi3InstantiateScheduledExecution`: not provided (no `<ScheduledExecution>`): null.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<Fmi3LogMessage>,
    clockUpdate: Option<fmi3ClockUpdateCallback>,
    lockPreemption: Option<fmi3PreemptionCallback>,
    unlockPreemption: Option<fmi3PreemptionCallback>,
) -> fmi3Instance {
    let _ = (instanceName, instantiationToken, resourcePath, visible, loggingOn, clockUpdate, lockPreemption, unlockPreemption);
    refuse_interface("fmi3InstantiateScheduledExecution", "Scheduled Execution", instanceEnvironment, logMessage)
}

/// `fmi3FreeInstance`: frees the instance and every FMU state it still holds; a null,
/// freed or junk handle is a no-op.
#[no_mangle]
pub extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    free_instance(instance, "fmi3FreeInstance");
}

// ------------------------------------------------------------------------------------------
// Life cycle

/// `fmi3EnterInitializationMode`: FMI 2.0's `fmi2SetupExperiment` and
/// `fmi2EnterInitializationMode` in one (a defined tolerance becomes `solver.rtol`, a
/// defined stop time bounds `fmi3DoStep`).
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    with_instance(instance, state::ENTER_INITIALIZATION_MODE, |inst| {
        inst.setup_experiment(
            (toleranceDefined != FMI3_FALSE).then_some(tolerance),
            startTime,
            (stopTimeDefined != FMI3_FALSE).then_some(stopTime),
        )?;
        inst.enter_initialization_mode()
    })
}

/// `fmi3ExitInitializationMode`: builds the plant (a refused parameter set is `fmi3Error`)
/// and enters Step Mode.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, state::EXIT_INITIALIZATION_MODE, |i| i.exit_initialization_mode())
}

/// `fmi3Terminate`.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, state::TERMINATE, |i| i.terminate())
}

/// `fmi3Reset`: back to Instantiated with every default restored.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, state::RESET, |i| i.reset())
}

// ------------------------------------------------------------------------------------------
// Stepping

/// The reason of a failed FMI 2.0 step without its FMI 2.0 ending ("the slave stopped at …
/// (fmi2LastSuccessfulTime) and asks to terminate"), which does not hold here: FMI 3.0's
/// step is undone.
fn step_failure_reason(message: &str) -> &str {
    message.split_once("; the slave stopped at").map_or(message, |(why, _)| why)
}

/// `fmi3DoStep`: the same step as `fmi2DoStep` (the communication point checked and snapped,
/// the end of the step snapped to the decimal grid, the work bounded by `solver.max_steps`,
/// docs/fmi-reference.md), so the results are the FMI 2.0 FMU's bit for bit. Out-arguments:
/// `eventHandlingNeeded` and `earlyReturn` are always false (no Event Mode, no early return),
/// `terminateSimulation` false, `lastSuccessfulTime` the end of the step. A failure of the
/// integrator (step size below its minimum, non-finite state, `solver.max_steps` reached) is
/// `fmi3Discard` with the reason logged, and the FMU is put back in the state before the call
/// (FMI 3.0's definition of fmi3Discard): the host may retry with shorter steps, or another
/// solver setting, from the same communication point.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    with_instance(instance, state::DO_STEP, |inst| {
        let outs = [(eventHandlingNeeded, "eventHandlingNeeded"), (terminateSimulation, "terminateSimulation"), (earlyReturn, "earlyReturn")];
        if let Some((_, what)) = outs.iter().find(|(p, _)| p.is_null()) {
            return Err(Failure::error(format!("argument {what} is NULL")));
        }
        if lastSuccessfulTime.is_null() {
            return Err(Failure::error("argument lastSuccessfulTime is NULL"));
        }
        let before = inst.core.clone();
        match inst.do_step(currentCommunicationPoint, communicationStepSize) {
            Ok(s) => {
                // SAFETY: all four checked non-null above; the caller's contract otherwise.
                unsafe {
                    for (p, what) in outs {
                        put(p, FMI3_FALSE, what)?;
                    }
                    put(lastSuccessfulTime, inst.core.time, "lastSuccessfulTime")?;
                }
                Ok(s)
            }
            Err(f) if f.status == Status::Discard => {
                inst.core = before;
                Err(Failure::discard(format!(
                    "{}; the step is undone: the FMU is at t = {} s as before the call",
                    step_failure_reason(&f.message),
                    crate::numfmt::G(inst.core.time)
                )))
            }
            Err(f) => Err(f),
        }
    })
}

/// Test hook (not an FMI function, not exported to C, compiled only with the cargo feature
/// `test-hooks`, as the FMI 2.0 layer's): a body that panics, run through the same wrapper as
/// every fmi3* entry point, to show that a panic becomes `fmi3Error`.
#[cfg(feature = "test-hooks")]
#[doc(hidden)]
pub fn __test_panic_inside_call3(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, state::SET_DEBUG_LOGGING, |_| panic!("deliberate panic of the test hook"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fmi2_ending_of_a_failed_step_is_cut() {
        let m = "integration from t = 0 s to 1 s failed: more than 5 steps; the slave stopped at t = 0.2 s (fmi2LastSuccessfulTime) and asks to terminate (fmi2Terminated)";
        assert_eq!(step_failure_reason(m), "integration from t = 0 s to 1 s failed: more than 5 steps");
        assert_eq!(step_failure_reason("other"), "other");
    }
}
