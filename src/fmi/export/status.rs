//! The status inquiries of the C API (`fmi2CancelStep`, `fmi2Get*Status`), the directional
//! derivatives (Model Exchange's) and the functions the FMU does not provide (the capability
//! flags say so), each refusing with a log line.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use libc::{c_int, size_t};

use super::super::instance::Instance;
use super::super::state::Function;
use super::super::types::*;
use super::{in_slice, out_slice, with_instance};

/// `fmi2CancelStep`: allowed only while a step is pending, which never happens.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with_instance(c, Function::CancelStep, |_| {
        Err(Failure::error("no asynchronous step to cancel (canRunAsynchronuously=\"false\")"))
    })
}

fn status_kind(s: c_int) -> FmiResult<StatusKind> {
    StatusKind::from_raw(s).ok_or_else(|| Failure::error(format!("s = {s} is not an fmi2StatusKind")))
}

/// The body of the `fmi2Get*Status` functions that answer: checks the kind `s` and the
/// pointer `value`, then writes `get(instance, kind)` to it.
///
/// # Safety
/// `value` is null or valid for one write of `T`.
unsafe fn answer_status<T>(
    c: fmi2Component,
    f: Function,
    s: c_int,
    value: *mut T,
    get: impl FnOnce(&mut Instance, StatusKind) -> FmiResult<T>,
) -> fmi2Status {
    with_instance(c, f, |inst| {
        let kind = status_kind(s)?;
        if value.is_null() {
            return Err(Failure::error("argument value is NULL"));
        }
        let v = get(inst, kind)?;
        // SAFETY: non-null, and valid for one write by the caller's contract
        unsafe { *value = v };
        Ok(Status::Ok)
    })
}

/// `fmi2GetStatus`: `fmi2DoStepStatus` gives the status of the last `fmi2DoStep`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: c_int, value: *mut fmi2Status) -> fmi2Status {
    unsafe { answer_status(c, Function::GetStatus, s, value, |inst, kind| Ok(inst.get_status(kind)?.raw())) }
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: c_int, value: *mut fmi2Real) -> fmi2Status {
    unsafe { answer_status(c, Function::GetRealStatus, s, value, |inst, kind| inst.get_real_status(kind)) }
}

/// `fmi2GetIntegerStatus`: FMI 2.0 defines no Integer status, so every kind is discarded.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: c_int, value: *mut fmi2Integer) -> fmi2Status {
    let _ = value;
    with_instance(c, Function::GetIntegerStatus, |_| {
        let kind = status_kind(s)?;
        Err(Failure::discard(format!("{} has no Integer value (FMI 2.0 defines no Integer status)", kind.name())))
    })
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: c_int, value: *mut fmi2Boolean) -> fmi2Status {
    unsafe {
        answer_status(c, Function::GetBooleanStatus, s, value, |inst, kind| {
            Ok(if inst.get_boolean_status(kind)? { FMI2_TRUE } else { FMI2_FALSE })
        })
    }
}

/// `fmi2GetStringStatus`: `fmi2PendingStatus` is discarded (no step is ever pending).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: c_int, value: *mut fmi2String) -> fmi2Status {
    let _ = value;
    with_instance(c, Function::GetStringStatus, |_| {
        let kind = status_kind(s)?;
        Err(Instance::wrong_status_kind(kind, "fmi2GetStringStatus"))
    })
}

// ------------------------------------------------------------------------------------------
// Not provided (the capability flags say so)

/// `fmi2GetDirectionalDerivative`: Model Exchange only, the state derivatives with respect to
/// the states (`fmi/me.rs`); Co-Simulation refuses (`providesDirectionalDerivative="false"`
/// there).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: size_t,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: size_t,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance(c, Function::GetDirectionalDerivative, |inst| {
            let unknowns = in_slice(vUnknown_ref, nUnknown, "vUnknown_ref[]")?;
            let knowns = in_slice(vKnown_ref, nKnown, "vKnown_ref[]")?;
            let dv_known = in_slice(dvKnown, nKnown, "dvKnown[]")?;
            let dv_unknown = out_slice(dvUnknown, nUnknown, "dvUnknown[]")?;
            inst.me_directional_derivative(unknowns, knowns, dv_known, dv_unknown)
        })
    }
}

/// `fmi2SetRealInputDerivatives`: not supported (`canInterpolateInputs="false"`).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    with_instance(c, Function::SetRealInputDerivatives, |_| {
        Err(Failure::error("inputs are held over a step, not interpolated (canInterpolateInputs=\"false\")"))
    })
}

/// `fmi2GetRealOutputDerivatives`: not provided (`maxOutputDerivativeOrder="0"`).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let _ = (vr, nvr, order, value);
    with_instance(c, Function::GetRealOutputDerivatives, |_| {
        Err(Failure::error("output derivatives are not provided (maxOutputDerivativeOrder=\"0\")"))
    })
}
