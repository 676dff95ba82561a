//! The C types of FMI 3.0 (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h` of the standard's
//! v3.0.2 headers) as they cross the boundary.
//!
//! `fmi3Boolean` is C's `bool` (one byte). It is received as `u8`, which has the same size and
//! passing convention, and checked: a Rust `bool` holding anything but 0 or 1 would be
//! undefined behaviour, while a `u8` from a careless host is just a refused value.
#![allow(non_camel_case_types)]

use libc::{c_char, c_void};

/// `fmi3Instance`: an opaque handle, never an address (the registry of `crate::fmi`).
pub type fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`: the host's pointer, handed back to its logger.
pub type fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`: an opaque handle of a saved FMU state, never an address.
pub type fmi3FMUState = *mut c_void;
/// `fmi3ValueReference` (`uint32_t`).
pub type fmi3ValueReference = u32;
/// `fmi3Float64`.
pub type fmi3Float64 = f64;
/// `fmi3Int32`.
pub type fmi3Int32 = i32;
/// `fmi3Boolean` (C `bool`, received as a byte: see the module documentation).
pub type fmi3Boolean = u8;
/// `fmi3String`.
pub type fmi3String = *const c_char;
/// `fmi3Byte`.
pub type fmi3Byte = u8;
/// `fmi3Binary`.
pub type fmi3Binary = *const fmi3Byte;
/// `fmi3Clock` (C `bool`).
pub type fmi3Clock = u8;
/// `fmi3Status` (a C enum: `int`), the values 0–4 of `crate::fmi::Status`.
pub type fmi3Status = libc::c_int;
/// `fmi3DependencyKind` (a C enum).
pub type fmi3DependencyKind = libc::c_int;
/// `fmi3IntervalQualifier` (a C enum).
pub type fmi3IntervalQualifier = libc::c_int;

/// `fmi3True`.
pub const FMI3_TRUE: fmi3Boolean = 1;
/// `fmi3False`.
pub const FMI3_FALSE: fmi3Boolean = 0;

/// `fmi3Version`, returned by `fmi3GetVersion`.
pub const VERSION: &std::ffi::CStr = c"3.0";

/// `fmi3IntermediateUpdateCallback` (never called: `providesIntermediateUpdate="false"`).
pub type fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    fmi3InstanceEnvironment,
    fmi3Float64,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
);
/// `fmi3ClockUpdateCallback` (Scheduled Execution, not provided).
pub type fmi3ClockUpdateCallback = unsafe extern "C" fn(fmi3InstanceEnvironment);
/// `fmi3LockPreemptionCallback` / `fmi3UnlockPreemptionCallback` (Scheduled Execution).
pub type fmi3PreemptionCallback = unsafe extern "C" fn();
