//! The ten FMI 2.0 Model Exchange functions, exported with their C names; each a thin wrapper
//! (argument checks, slices, `fmi2Boolean`) around a safe method of `fmi/me.rs`, through the
//! same [`with_instance`] as every other entry point (registry, state machine, interface,
//! panics caught, failures logged).
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use libc::size_t;

use super::super::state::Function;
use super::super::types::*;
use super::{in_slice, out_slice, with_instance};

/// `fmi2EventInfo` (FMI 2.0.4 §3.2.2).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct fmi2EventInfo {
    /// Call `fmi2NewDiscreteStates` again.
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// The FMU asks to end the simulation.
    pub terminateSimulation: fmi2Boolean,
    /// The nominals of the continuous states changed.
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// The continuous states changed.
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// `nextEventTime` is defined.
    pub nextEventTimeDefined: fmi2Boolean,
    /// The next time event (s).
    pub nextEventTime: fmi2Real,
}

fn b(x: bool) -> fmi2Boolean {
    if x {
        FMI2_TRUE
    } else {
        FMI2_FALSE
    }
}

/// `fmi2EnterEventMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Function::EnterEventMode, |i| i.me_enter_event_mode())
}

/// `fmi2NewDiscreteStates`: the discrete update at the current time; `eventInfo` is written
/// only when the call succeeds.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, eventInfo: *mut fmi2EventInfo) -> fmi2Status {
    with_instance(c, Function::NewDiscreteStates, |i| {
        if eventInfo.is_null() {
            return Err(Failure::error("argument eventInfo is NULL"));
        }
        let (status, e) = i.me_new_discrete_states()?;
        let info = fmi2EventInfo {
            newDiscreteStatesNeeded: b(e.new_discrete_states_needed),
            terminateSimulation: b(e.terminate_simulation),
            nominalsOfContinuousStatesChanged: b(e.nominals_changed),
            valuesOfContinuousStatesChanged: b(e.values_changed),
            nextEventTimeDefined: b(e.next_event_time.is_some()),
            nextEventTime: e.next_event_time.unwrap_or(0.0),
        };
        // SAFETY: non-null, and valid for one write by the caller's contract
        unsafe { *eventInfo = info };
        Ok(status)
    })
}

/// `fmi2EnterContinuousTimeMode`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Function::EnterContinuousTimeMode, |i| i.me_enter_continuous_time_mode())
}

/// `fmi2CompletedIntegratorStep`.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    with_instance(c, Function::CompletedIntegratorStep, |i| {
        if enterEventMode.is_null() || terminateSimulation.is_null() {
            return Err(Failure::error("argument enterEventMode or terminateSimulation is NULL"));
        }
        let (status, event, terminate) = i.me_completed_step()?;
        // SAFETY: both non-null, and valid for one write by the caller's contract
        unsafe {
            *enterEventMode = b(event);
            *terminateSimulation = b(terminate);
        }
        Ok(status)
    })
}

/// `fmi2SetTime`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    with_instance(c, Function::SetTime, |i| i.me_set_time(time))
}

/// `fmi2SetContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: size_t) -> fmi2Status {
    unsafe { with_instance(c, Function::SetContinuousStates, |i| i.me_set_states(in_slice(x, nx, "x[]")?)) }
}

/// `fmi2GetDerivatives`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: size_t) -> fmi2Status {
    unsafe { with_instance(c, Function::GetDerivatives, |i| i.me_derivatives(out_slice(derivatives, nx, "derivatives[]")?)) }
}

/// `fmi2GetEventIndicators`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: size_t) -> fmi2Status {
    unsafe {
        with_instance(c, Function::GetEventIndicators, |i| i.me_event_indicators(out_slice(eventIndicators, ni, "eventIndicators[]")?))
    }
}

/// `fmi2GetContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: size_t) -> fmi2Status {
    unsafe { with_instance(c, Function::GetContinuousStates, |i| i.me_get_states(out_slice(x, nx, "x[]")?)) }
}

/// `fmi2GetNominalsOfContinuousStates`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: size_t) -> fmi2Status {
    unsafe { with_instance(c, Function::GetNominalsOfContinuousStates, |i| i.me_nominals(out_slice(x_nominal, nx, "x_nominal[]")?)) }
}
