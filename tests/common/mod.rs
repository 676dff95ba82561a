//! The harness shared by the C-API tests: instances made through the exported functions
//! (through the rlib) as a host would, with a capturing logger.
//!
//! The logger: `fmi2CallbackLogger` is C-variadic, and a variadic function cannot be
//! defined in stable Rust. The FMU always calls it as `logger(env, name, status, category,
//! "%s", message)`, so the test logger is a non-variadic `extern "C" fn` with those six
//! arguments, transmuted to the variadic type. On x86_64 System V (Linux), variadic and
//! non-variadic calls pass the first six integer/pointer arguments in the same registers,
//! so the sixth parameter receives the message. The tests that use it compile only there.
#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

use electric_ship::fmi::types::*;
use electric_ship::fmi::variables::find_by_name;
use electric_ship::fmi::*;

pub mod c_host;
pub mod fuzz;

// ------------------------------------------------------------------------------------
// Harness

#[derive(Clone, Debug)]
pub struct Entry {
    pub instance: String,
    pub status: c_int,
    pub category: String,
    pub format: String,
    pub message: String,
}

pub type Log = Mutex<Vec<Entry>>;

pub unsafe fn string(p: *const c_char) -> String {
    if p.is_null() {
        "<null>".to_string()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn capture(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    let e = unsafe {
        Entry {
            instance: string(instance),
            status,
            category: string(category),
            format: string(format),
            message: string(message),
        }
    };
    log.lock().unwrap().push(e);
}

pub fn capturing_logger() -> fmi2CallbackLogger {
    type Six = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, *const c_char);
    // SAFETY: see the file documentation (x86_64 System V passes these six arguments in the
    // same registers for variadic and non-variadic calls).
    unsafe { std::mem::transmute::<Six, fmi2CallbackLogger>(capture as Six) }
}

/// One instance with its own log.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
    pub _callbacks: Box<fmi2CallbackFunctions>,
}

// The instance is used by one thread at a time (moved, never shared).
unsafe impl Send for Fmu {}

pub fn vr(name: &str) -> fmi2ValueReference {
    find_by_name(name).unwrap_or_else(|| panic!("no variable {name}")).vr
}

pub fn ok(s: fmi2Status) {
    assert_eq!(s, Status::Ok.raw());
}

pub const ERROR: fmi2Status = 3;
pub const WARNING: fmi2Status = 1;
pub const DISCARD: fmi2Status = 2;

impl Fmu {
    pub fn with(name: &str, guid_text: &str, fmu_type: c_int, logging_on: bool) -> (fmi2Component, Box<Log>, Box<fmi2CallbackFunctions>) {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(capturing_logger()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*log as *const Log as *mut c_void,
        });
        let name = CString::new(name).unwrap();
        let g = CString::new(guid_text).unwrap();
        let res = c"file:///tmp/ElectricShip/resources";
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                g.as_ptr(),
                res.as_ptr(),
                &*callbacks,
                FMI2_FALSE,
                if logging_on { FMI2_TRUE } else { FMI2_FALSE },
            )
        };
        (c, log, callbacks)
    }

    pub fn new(name: &str) -> Fmu {
        let (c, log, cb) = Fmu::with(name, &guid(), 1, true);
        assert!(!c.is_null());
        Fmu { c, log, _callbacks: cb }
    }

    pub fn messages(&self) -> Vec<Entry> {
        self.log.lock().unwrap().clone()
    }

    /// The last message of status `status` (fails if none).
    pub fn last(&self, status: Status) -> String {
        self.messages()
            .iter()
            .rev()
            .find(|e| e.status == status.raw())
            .map(|e| e.message.clone())
            .unwrap_or_else(|| panic!("no {status:?} message in {:?}", self.messages()))
    }

    pub fn clear(&self) {
        self.log.lock().unwrap().clear();
    }

    pub fn setup(&self, stop: Option<f64>) -> fmi2Status {
        unsafe {
            fmi2SetupExperiment(
                self.c,
                FMI2_FALSE,
                0.0,
                0.0,
                if stop.is_some() { FMI2_TRUE } else { FMI2_FALSE },
                stop.unwrap_or(0.0),
            )
        }
    }

    /// Setup, enter and exit initialization.
    pub fn init(&self) {
        ok(self.setup(None));
        ok(unsafe { fmi2EnterInitializationMode(self.c) });
        ok(unsafe { fmi2ExitInitializationMode(self.c) });
    }

    pub fn set_real(&self, names: &[&str], values: &[f64]) -> fmi2Status {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_real(&self, name: &str) -> f64 {
        let mut x = f64::NAN;
        ok(unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut x) });
        x
    }

    pub fn try_get_real(&self, v: u32) -> (fmi2Status, f64) {
        let mut x = -1.0;
        let s = unsafe { fmi2GetReal(self.c, &v, 1, &mut x) };
        (s, x)
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, FMI2_TRUE) }
    }

    /// All Real outputs, as bits.
    pub fn output_bits(&self) -> Vec<u64> {
        let vrs: Vec<u32> = electric_ship::fmi::variables::VARIABLES
            .iter()
            .filter(|v| v.causality == electric_ship::fmi::variables::Causality::Output && v.kind() == electric_ship::fmi::variables::Kind::Real)
            .map(|v| v.vr)
            .collect();
        let mut out = vec![0.0; vrs.len()];
        ok(unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) });
        out.iter().map(|x| x.to_bits()).collect()
    }

    pub fn last_successful_time(&self) -> f64 {
        let mut t = f64::NAN;
        ok(unsafe { fmi2GetRealStatus(self.c, 2, &mut t) });
        t
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        fmi2FreeInstance(self.c);
    }
}

/// Runs `n` steps of `h` from `t0`, the time accumulated as a host does; returns the end time.
pub fn run(f: &Fmu, t0: f64, h: f64, n: usize) -> f64 {
    let mut t = t0;
    for _ in 0..n {
        ok(f.step(t, h));
        t += h;
    }
    t
}

