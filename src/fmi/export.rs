//! The 44 FMI 2.0 functions (common, Co-Simulation and Model Exchange), exported with their C
//! names (the FMU-state functions in `export/fmu_state.rs`, the status inquiries and the
//! functions not provided in `export/status.rs`, the Model Exchange ones in `export/me.rs`).
//!
//! Each function only converts its arguments (null checks, slices, `fmi2Boolean` → `bool`,
//! enum integers → Rust enums) and forwards to a safe [`Instance`] method through one
//! helper, [`with_instance`], which
//! 1. looks the handle up in the registry ([`super::registry`]) without reading through it,
//!    and refuses a null, freed, foreign or junk handle (`fmi2Error`, nothing to log to) or an
//!    instance busy with another call (`fmi2Error`);
//! 2. refuses a function of the other interface (`fmi2DoStep` on a Model Exchange instance,
//!    `fmi2SetTime` on a Co-Simulation one) and consults the state machine ([`allowed`]),
//!    refusing an illegal call with a log line naming the function and the state;
//! 3. runs the body under `std::panic::catch_unwind`: a panic becomes `fmi2Error` and a log
//!    line, never an abort across the C boundary;
//! 4. logs a failure once, prefixed with the function name, and applies the standard's state
//!    change (Error → state `error`, Fatal → `fatal`, a discarded step → `stepFailed`).
//!
//! # FMU states
//! An `fmi2FMUstate` belongs to the instance that made it (by `fmi2GetFMUstate` or
//! `fmi2DeSerializeFMUstate`) and is freed with it by `fmi2FreeInstance`. Given to another
//! instance it is refused (`fmi2Error`, logged): FMI 2.0.4 §2.1.8 defines `fmi2GetFMUstate` as
//! a copy of "the internal FMU state" of the instance `c` and `fmi2SetFMUstate` as copying it
//! back; it never lets a state cross instances. The way to move a state to another instance
//! is the one the standard gives: `fmi2SerializeFMUstate` here, `fmi2DeSerializeFMUstate`
//! there.
//!
//! # Safety (common to every function here)
//! Instance and state handles are checked against the registry, so any value is safe there.
//! Every array argument must be null or point to at least as many elements as its length
//! argument says, and strings must be null or NUL-terminated: these are the standard's rules
//! for the caller, which no callee can check.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use std::ffi::CStr;

use libc::{c_char, c_int, size_t};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::guid;
use super::instance::{resource_path, Instance};
use super::logging::{log_raw, to_c_string, LogCategory, Logger};
use super::registry;
use super::state::{allowed, Function, Interface};
use super::types::*;
use super::variables::{Kind, Value};

pub(crate) mod fmu_state;
mod me;
mod status;
pub use fmu_state::*;
pub use me::*;
pub use status::*;

/// The message of a panic payload.
pub(crate) fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic with a non-string payload".to_string()
    }
}

/// Runs `body` on the instance behind the handle `c` for the entry point `f` (see the
/// module doc). Any value of `c` is safe: it is looked up, never read through.
pub fn with_instance(c: fmi2Component, f: Function, body: impl FnOnce(&mut Instance) -> FmiResult) -> fmi2Status {
    let Some(shared) = registry::lookup(c) else {
        return Status::Error.raw();
    };
    let Ok(mut guard) = registry::try_lock(&shared) else {
        return Status::Error.raw();
    };
    let inst: &mut Instance = &mut guard;
    let result = catch_unwind(AssertUnwindSafe(|| {
        if inst.logger.is_fmi3() {
            return Err(Failure::error("an FMI 3.0 instance (made by fmi3InstantiateCoSimulation): call the fmi3* functions"));
        }
        let own = f.interface();
        if own != Interface::Common && own != inst.interface {
            return Err(Failure::error(format!(
                "{} is a {} function: this instance was instantiated for {}",
                f.name(),
                own.name(),
                inst.interface.name()
            )));
        }
        if !allowed(f, inst.core.mode) {
            return Err(Failure::error(format!("illegal call in state {}", inst.core.mode.name())));
        }
        body(&mut *inst)
    }));
    match result {
        Ok(Ok(s)) => s.raw(),
        Ok(Err(fail)) => {
            let cat = LogCategory::for_status(fail.status);
            inst.logger.log(fail.status, cat, &format!("{}: {}", f.name(), fail.message));
            inst.on_failure(f, fail.status);
            fail.status.raw()
        }
        Err(payload) => {
            let msg = panic_message(payload.as_ref());
            inst.logger.log(
                Status::Error,
                LogCategory::StatusError,
                &format!("{}: internal error (panic: {msg}); the instance is now in state error", f.name()),
            );
            inst.on_failure(f, Status::Error);
            Status::Error.raw()
        }
    }
}

/// A slice of `n` elements at `p`; null is accepted only for `n == 0`.
///
/// # Safety
/// If non-null, `p` must point to `n` readable elements.
pub(crate) unsafe fn in_slice<'a, T>(p: *const T, n: usize, what: &str) -> FmiResult<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(Failure::error(format!("argument {what} is NULL but its length is {n}")));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(Failure::error(format!("argument {what}: length {n} is impossible")));
    }
    // SAFETY: non-null, length checked against isize::MAX; the caller guarantees n elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice of `n` elements at `p`; null is accepted only for `n == 0`.
///
/// # Safety
/// If non-null, `p` must point to `n` writable elements.
pub(crate) unsafe fn out_slice<'a, T>(p: *mut T, n: usize, what: &str) -> FmiResult<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(Failure::error(format!("argument {what} is NULL but its length is {n}")));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(Failure::error(format!("argument {what}: length {n} is impossible")));
    }
    // SAFETY: as in `in_slice`, for writing.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A C string argument as `&str`.
///
/// # Safety
/// If non-null, `p` must be NUL-terminated.
pub(crate) unsafe fn c_str<'a>(p: *const c_char, what: &str) -> FmiResult<&'a str> {
    if p.is_null() {
        return Err(Failure::error(format!("argument {what} is NULL")));
    }
    // SAFETY: non-null and NUL-terminated by the caller's contract.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| Failure::error(format!("argument {what} is not UTF-8")))
}

// ------------------------------------------------------------------------------------------
// Inquiry, instantiation, logging

/// `fmi2GetTypesPlatform`: `"default"`.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    VERSION.as_ptr()
}

/// `fmi2SetDebugLogging`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance(c, Function::SetDebugLogging, |inst| unsafe {
        set_debug_logging(inst, "fmi2SetDebugLogging", loggingOn != FMI2_FALSE, nCategories, categories)
    })
}

/// The body of `fmi2SetDebugLogging` and `fmi3SetDebugLogging` (`function` names it in the
/// warning): sets the categories of `categories[0..n]`; a name this FMU does not declare is
/// ignored with a warning, the others are set.
pub(crate) unsafe fn set_debug_logging(
    inst: &mut Instance,
    function: &str,
    logging_on: bool,
    n: size_t,
    categories: *const *const c_char,
) -> FmiResult {
    let cats = unsafe { in_slice(categories, n, "categories[]")? };
    let mut names = Vec::with_capacity(cats.len());
    for (i, p) in cats.iter().enumerate() {
        names.push(unsafe { c_str(*p, &format!("categories[{i}]"))? });
    }
    let unknown = inst.logger.set_debug_logging(logging_on, &names);
    if unknown.is_empty() {
        return Ok(Status::Ok);
    }
    inst.logger.log(
        Status::Warning,
        LogCategory::StatusWarning,
        &format!(
            "{function}: category {} not declared by this FMU, ignored (declared: {}); the others are set",
            unknown.iter().map(|n| format!("\"{n}\"")).collect::<Vec<_>>().join(", "),
            Logger::declared_names()
        ),
    );
    Ok(Status::Warning)
}

/// `fmi2Instantiate`: checks the instance name, the GUID and the interface type; accepts a
/// null `functions` or logger (then nothing is logged) and a null or unusable resource
/// location (the model needs no resources).
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: c_int,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = visible;
    let result = catch_unwind(AssertUnwindSafe(|| unsafe {
        // SAFETY: `functions` is null or points to the host's struct.
        let cbs = if functions.is_null() { None } else { Some(*functions) };
        let logger_cb = cbs.and_then(|f| f.logger);
        let env = cbs.map_or(std::ptr::null_mut(), |f| f.componentEnvironment);
        let name_for_log = if instanceName.is_null() {
            to_c_string("?")
        } else {
            CStr::from_ptr(instanceName).to_owned()
        };
        let refuse = |msg: &str| {
            log_raw(
                logger_cb,
                env,
                &name_for_log,
                Status::Error,
                LogCategory::StatusError,
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        };
        let name = match c_str(instanceName, "instanceName") {
            Ok(n) if !n.trim().is_empty() => n,
            Ok(_) => return refuse("instanceName is empty"),
            Err(e) => return refuse(&e.message),
        };
        let expected = guid();
        match c_str(fmuGUID, "fmuGUID") {
            Ok(g) if g == expected => {}
            Ok(g) => {
                return refuse(&format!(
                    "fmuGUID \"{g}\" does not match this binary's GUID \"{expected}\" (modelDescription.xml and binary differ)"
                ))
            }
            Err(e) => return refuse(&e.message),
        }
        let interface = match fmuType {
            FMI2_CO_SIMULATION => Interface::CoSimulation,
            FMI2_MODEL_EXCHANGE => Interface::ModelExchange,
            _ => {
                return refuse(&format!(
                    "fmuType = {fmuType}: must be fmi2ModelExchange ({FMI2_MODEL_EXCHANGE}) or fmi2CoSimulation ({FMI2_CO_SIMULATION})"
                ))
            }
        };
        let logger = Logger::new(logger_cb, env, name, loggingOn != FMI2_FALSE);
        let resource_dir = if fmuResourceLocation.is_null() {
            logger.log(Status::Ok, LogCategory::Events, "fmi2Instantiate: no resource location given (none needed)");
            None
        } else {
            match c_str(fmuResourceLocation, "fmuResourceLocation").map_err(|e| e.message).and_then(resource_path) {
                Ok(p) => Some(p),
                Err(m) => {
                    logger.log(
                        Status::Warning,
                        LogCategory::StatusWarning,
                        &format!("fmi2Instantiate: {m}; ignored, this FMU needs no resources"),
                    );
                    None
                }
            }
        };
        let inst = Instance::new_for(logger, resource_dir, interface);
        inst.log_event(&format!("fmi2Instantiate: {} instance \"{name}\" created (GUID {expected})", interface.name()));
        registry::insert(inst)
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`: frees the instance and every FMU state it still holds. A null,
/// freed or junk handle is a no-op (nothing can be returned or logged for it).
#[no_mangle]
pub extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    free_instance(c, "fmi2FreeInstance");
}

/// The body of `fmi2FreeInstance` and `fmi3FreeInstance` (`function` names it in the log
/// line): frees the instance and every FMU state it still holds; a null, freed or junk
/// handle is a no-op.
pub(crate) fn free_instance(c: fmi2Component, function: &str) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let Some(shared) = registry::remove(c) else { return };
        if let Ok(inst) = registry::try_lock(&shared) {
            let n = inst.states.len();
            inst.log_event(&format!("{function}: instance and its {n} unfreed FMU state(s) freed"));
        }
        // dropped here, or when a call still running on another thread returns
        drop(shared);
    }));
}

// ------------------------------------------------------------------------------------------
// Life cycle

/// `fmi2SetupExperiment`: a defined `tolerance` becomes `solver.rtol`; the stop time, if
/// defined, bounds `fmi2DoStep`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    with_instance(c, Function::SetupExperiment, |inst| {
        inst.setup_experiment(
            (toleranceDefined != FMI2_FALSE).then_some(tolerance),
            startTime,
            (stopTimeDefined != FMI2_FALSE).then_some(stopTime),
        )
    })
}

/// `fmi2EnterInitializationMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Function::EnterInitializationMode, |i| i.enter_initialization_mode())
}

/// `fmi2ExitInitializationMode`: builds the plant; a refused parameter set is `fmi2Error`.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Function::ExitInitializationMode, |i| i.exit_initialization_mode())
}

/// `fmi2Terminate`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, Function::Terminate, |i| i.terminate())
}

/// `fmi2Reset`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, Function::Reset, |i| i.reset())
}

// ------------------------------------------------------------------------------------------
// Getting and setting values

/// `fmi2GetReal`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance(c, Function::GetReal, |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let out = out_slice(value, nvr, "value[]")?;
            inst.get(vrs, Kind::Real, |i, v| {
                if let Value::Real(x) = v {
                    out[i] = x;
                }
            })
        })
    }
}

/// `fmi2GetInteger`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance(c, Function::GetInteger, |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let out = out_slice(value, nvr, "value[]")?;
            inst.get(vrs, Kind::Integer, |i, v| {
                if let Value::Integer(x) = v {
                    out[i] = x;
                }
            })
        })
    }
}

/// `fmi2GetBoolean`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance(c, Function::GetBoolean, |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let out = out_slice(value, nvr, "value[]")?;
            inst.get(vrs, Kind::Boolean, |i, v| {
                if let Value::Boolean(b) = v {
                    out[i] = if b { FMI2_TRUE } else { FMI2_FALSE };
                }
            })
        })
    }
}

/// `fmi2GetString`: there are no String variables, so any value reference is refused.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance(c, Function::GetString, |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let _ = out_slice(value, nvr, "value[]")?;
            inst.get(vrs, Kind::String, |_, _| {})
        })
    }
}

/// `fmi2SetReal`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance(c, Function::SetReal, |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let vals = in_slice(value, nvr, "value[]")?;
            inst.set(vrs, Kind::Real, |i| Value::Real(vals[i]))
        })
    }
}

/// `fmi2SetInteger`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance(c, Function::SetInteger, |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let vals = in_slice(value, nvr, "value[]")?;
            inst.set(vrs, Kind::Integer, |i| Value::Integer(vals[i]))
        })
    }
}

/// `fmi2SetBoolean`: every value must be `fmi2True` (1) or `fmi2False` (0); any other
/// integer is refused (`fmi2Error`, naming the element and the variable) and nothing of the
/// batch is written.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance(c, Function::SetBoolean, |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let vals = in_slice(value, nvr, "value[]")?;
            if let Some(i) = vals.iter().position(|&b| b != FMI2_TRUE && b != FMI2_FALSE) {
                let name = super::variables::find(vrs[i]).map_or("an unknown variable", |v| v.name);
                return Err(Failure::error(format!(
                    "value refused: value[{i}] = {} for {name} (value reference {}): an fmi2Boolean must be \
                     fmi2True ({FMI2_TRUE}) or fmi2False ({FMI2_FALSE})",
                    vals[i], vrs[i]
                )));
            }
            inst.set(vrs, Kind::Boolean, |i| Value::Boolean(vals[i] == FMI2_TRUE))
        })
    }
}

/// `fmi2SetString`: there are no String variables, so any value reference is refused.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance(c, Function::SetString, |inst| {
            let vrs = in_slice(vr, nvr, "vr[]")?;
            let _ = in_slice(value, nvr, "value[]")?;
            // The lookup of every value reference as a String fails before a value is read,
            // so the value closure is never called.
            inst.set(vrs, Kind::String, |_| Value::Boolean(false))
        })
    }
}

// ------------------------------------------------------------------------------------------
// Stepping and status

/// `fmi2DoStep`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    with_instance(c, Function::DoStep, |inst| inst.do_step(currentCommunicationPoint, communicationStepSize))
}

/// Test hook (not an FMI function, not exported to C, compiled only with the cargo feature
/// `test-hooks`, which the crate's tests enable and the shipped FMU leaves out): runs a body
/// that panics through the same wrapper as every entry point, to show that a panic becomes
/// `fmi2Error`.
#[cfg(feature = "test-hooks")]
#[doc(hidden)]
pub fn __test_panic_inside_call(c: fmi2Component) -> fmi2Status {
    with_instance(c, Function::SetDebugLogging, |_| panic!("deliberate panic of the test hook"))
}
