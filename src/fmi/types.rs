//! The C types of FMI 2.0 (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`) and the status of a
//! call as a Rust value.
//!
//! Enumerations that the host passes in (`fmi2Type`, `fmi2StatusKind`) are received as
//! `c_int` and converted with a check: a C enum argument may hold any integer, and an
//! out-of-range value in a Rust enum would be undefined behaviour. The C types come from the
//! `libc` crate (`c_int`, `c_uint`, `c_char`, `c_void`, `size_t`), so they follow the target's
//! C ABI.
#![allow(non_camel_case_types, non_snake_case)]

use libc::{c_char, c_int, c_uint, c_void, size_t};

/// `fmi2Component`: an opaque instance handle, never an address (see `registry`).
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the host's pointer, handed back to the logger.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque handle of a saved FMU state, never an address (see `registry`).
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean`: `fmi2True` = 1, `fmi2False` = 0.
pub type fmi2Boolean = c_int;
/// `fmi2Char`.
pub type fmi2Char = c_char;
/// `fmi2String`.
pub type fmi2String = *const c_char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;
/// `fmi2Status` as it crosses the C boundary.
pub type fmi2Status = c_int;
/// `size_t`: the lengths of arrays and of serialized states.
pub type fmi2Size = size_t;

/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// `fmi2TypesPlatform`, returned by `fmi2GetTypesPlatform`.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// `fmi2Version`, returned by `fmi2GetVersion`.
pub const VERSION: &std::ffi::CStr = c"2.0";

/// `fmi2CallbackLogger`: printf-style and C-variadic. The FMU always passes the message as
/// the argument of a `"%s"` format, never as the format itself.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
/// `fmi2CallbackAllocateMemory` (never called: `canNotUseMemoryManagementFunctions="true"`).
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(size_t, size_t) -> *mut c_void;
/// `fmi2CallbackFreeMemory` (never called).
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
/// `fmi2StepFinished` (never called: no asynchronous steps).
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status);

/// `fmi2CallbackFunctions`. Every function pointer may be null here (`Option`).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    /// Message sink; null means "log nothing".
    pub logger: Option<fmi2CallbackLogger>,
    /// Unused.
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    /// Unused.
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    /// Unused.
    pub stepFinished: Option<fmi2StepFinished>,
    /// Handed back as the first argument of `logger`.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2Type` value of Co-Simulation.
pub const FMI2_CO_SIMULATION: c_int = 1;
/// `fmi2Type` value of Model Exchange.
pub const FMI2_MODEL_EXCHANGE: c_int = 0;

/// The status of a call (`fmi2Status`), ordered from best to worst.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(i32)]
pub enum Status {
    /// All well.
    Ok = 0,
    /// Things are not quite right, but the computation can continue.
    Warning = 1,
    /// The call was not successful; the FMU is as before the call (DoStep: only part of the
    /// step was computed) and the master may retry differently.
    Discard = 2,
    /// The call failed; the instance is in the error state: only `fmi2SetFMUstate`,
    /// `fmi2Reset`, `fmi2FreeInstance` and the getters remain.
    Error = 3,
    /// The instance is irreparably corrupted; only `fmi2FreeInstance` remains.
    Fatal = 4,
    /// An asynchronous step is running (never returned: `canRunAsynchronuously="false"`).
    Pending = 5,
}

impl Status {
    /// The C value.
    pub fn raw(self) -> fmi2Status {
        self as fmi2Status
    }

    /// Converts a C value; `None` if it is not an `fmi2Status`.
    pub fn from_raw(v: fmi2Status) -> Option<Status> {
        Some(match v {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            _ => return None,
        })
    }

    /// The name as the standard writes it (`fmi2OK`, …).
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }
}

/// `fmi2StatusKind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusKind {
    /// `fmi2DoStepStatus`.
    DoStepStatus,
    /// `fmi2PendingStatus`.
    PendingStatus,
    /// `fmi2LastSuccessfulTime`.
    LastSuccessfulTime,
    /// `fmi2Terminated`.
    Terminated,
}

impl StatusKind {
    /// Converts a C value; `None` if it is not an `fmi2StatusKind`.
    pub fn from_raw(v: c_int) -> Option<StatusKind> {
        Some(match v {
            0 => StatusKind::DoStepStatus,
            1 => StatusKind::PendingStatus,
            2 => StatusKind::LastSuccessfulTime,
            3 => StatusKind::Terminated,
            _ => return None,
        })
    }

    /// The name as the standard writes it.
    pub fn name(self) -> &'static str {
        match self {
            StatusKind::DoStepStatus => "fmi2DoStepStatus",
            StatusKind::PendingStatus => "fmi2PendingStatus",
            StatusKind::LastSuccessfulTime => "fmi2LastSuccessfulTime",
            StatusKind::Terminated => "fmi2Terminated",
        }
    }
}

/// A refused or failed call: the status (Discard, Error or Fatal) and the reason, which the
/// entry-point wrapper logs once, prefixed with the function name.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// `Discard`, `Error` or `Fatal`.
    pub status: Status,
    /// What was refused and why (names the variable and the value where there is one).
    pub message: String,
}

impl Failure {
    /// An `fmi2Error` with its reason.
    pub fn error(message: impl Into<String>) -> Failure {
        Failure { status: Status::Error, message: message.into() }
    }
    /// An `fmi2Discard` with its reason.
    pub fn discard(message: impl Into<String>) -> Failure {
        Failure { status: Status::Discard, message: message.into() }
    }
}

/// The result of a safe instance method: `Ok(Ok | Warning)` or a [`Failure`].
pub type FmiResult<T = Status> = Result<T, Failure>;
