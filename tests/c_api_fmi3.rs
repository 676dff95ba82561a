//! The fmi3* functions called as a C host would (through the rlib): the host's
//! `fmi3LogMessageCallback` receives status, category and message (refusals prefixed with the
//! function's name); a null logger is fine; a panic inside a call is `fmi3Error`, logged, and
//! the instance recovers with `fmi3Reset`; junk and freed handles are refused without a
//! crash; `time` is read at its place in a batch; the FMI 2.0 and FMI 3.0 entry points of one
//! binary give the same values after the same steps.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use electric_ship::fmi::variables::find_by_name;
use electric_ship::fmi::{self, guid};
use electric_ship::fmi3::types::*;
use electric_ship::fmi3::*;

type Log = Mutex<Vec<(c_int, String, String)>>;

unsafe extern "C" fn capture(env: *mut c_void, status: c_int, category: *const c_char, message: *const c_char) {
    let log = unsafe { &*(env as *const Log) };
    let s = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    log.lock().unwrap().push((status, s(category), s(message)));
}

const OK: fmi3Status = 0;
const ERROR: fmi3Status = 3;

fn vr(name: &str) -> u32 {
    find_by_name(name).unwrap_or_else(|| panic!("no variable {name}")).vr
}

/// An instance in Step Mode at t = 0 with the given log (or none).
fn stepping(log: Option<&Log>) -> fmi3Instance {
    let (name, token) = (CString::new("c3").unwrap(), CString::new(guid()).unwrap());
    let env = log.map_or(null_mut(), |l| l as *const Log as *mut c_void);
    let cb: Option<electric_ship::fmi::logging::Fmi3LogMessage> = log.map(|_| capture as _);
    let c = unsafe { fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), null(), 0, 1, 0, 0, null(), 0, env, cb, None) };
    assert!(!c.is_null());
    assert_eq!(unsafe { fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0) }, OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, OK);
    c
}

fn step(c: fmi3Instance, t: f64, h: f64) -> (fmi3Status, f64) {
    let (mut a, mut b, mut e, mut last) = (0u8, 0u8, 0u8, f64::NAN);
    let st = unsafe { fmi3DoStep(c, t, h, 1, &mut a, &mut b, &mut e, &mut last) };
    (st, last)
}

#[test]
fn the_host_logger_gets_status_category_and_the_prefixed_reason() {
    let log: Log = Mutex::new(Vec::new());
    let c = stepping(Some(&log));
    let bad = 999_999u32;
    let mut x = 0.0;
    assert_eq!(unsafe { fmi3GetFloat64(c, &bad, 1, &mut x, 1) }, ERROR);
    let entries = log.lock().unwrap().clone();
    let (status, category, message) = entries.last().expect("a log line").clone();
    assert_eq!((status, category.as_str()), (ERROR, "logStatusError"));
    assert_eq!(message, "fmi3GetFloat64: unknown value reference 999999");
    // loggingOn = true: the life-cycle calls were logged as events, under FMI 3.0's names
    assert!(entries.iter().any(|(s, cat, m)| *s == OK && cat == "logEvents" && m.starts_with("fmi3InstantiateCoSimulation: instance \"c3\" created")));
    fmi3FreeInstance(c);
    // a refused instantiation is logged through the callback it was given
    let token = CString::new("{wrong}").unwrap();
    let env = &log as *const Log as *mut c_void;
    let none = unsafe { fmi3InstantiateCoSimulation(c"x".as_ptr(), token.as_ptr(), null(), 0, 0, 0, 0, null(), 0, env, Some(capture), None) };
    assert!(none.is_null());
    assert!(log.lock().unwrap().last().unwrap().2.contains("instantiationToken \"{wrong}\" does not match"));
}

#[test]
fn without_a_logger_nothing_is_logged_and_nothing_breaks() {
    let c = stepping(None);
    let bad = 7u32;
    let mut x = 0.0;
    assert_eq!(unsafe { fmi3GetFloat64(c, &bad, 1, &mut x, 1) }, ERROR);
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    fmi3FreeInstance(c);
}

#[test]
fn a_panic_inside_a_call_is_fmi3_error_and_the_instance_recovers() {
    let log: Log = Mutex::new(Vec::new());
    let c = stepping(Some(&log));
    assert_eq!(__test_panic_inside_call3(c), ERROR);
    assert!(log.lock().unwrap().iter().any(|(s, _, m)| *s == ERROR && m.contains("internal error (panic: deliberate panic of the test hook)")));
    assert_eq!(step(c, 0.0, 0.1).0, ERROR, "state error after the panic");
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    assert_eq!(unsafe { fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0) }, OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, OK);
    assert_eq!(step(c, 0.0, 0.1), (OK, 0.1));
    fmi3FreeInstance(c);
}

#[test]
fn junk_and_freed_handles_are_refused() {
    let c = stepping(None);
    fmi3FreeInstance(c);
    fmi3FreeInstance(c); // a no-op
    for h in [c, null_mut(), 0xdead_beef_usize as fmi3Instance, usize::MAX as fmi3Instance] {
        assert_eq!(unsafe { fmi3Terminate(h) }, ERROR);
        assert_eq!(step(h, 0.0, 0.1).0, ERROR);
        assert_eq!(unsafe { fmi3EnterEventMode(h) }, ERROR);
    }
    // an instance of the other API is refused, with the reason in its log
    let log: Log = Mutex::new(Vec::new());
    let c3 = stepping(Some(&log));
    let c2 = unsafe { fmi::fmi2Instantiate(c"two".as_ptr(), 1, CString::new(guid()).unwrap().as_ptr(), null(), null(), 0, 0) };
    assert!(!c2.is_null());
    assert_eq!(step(c2, 0.0, 0.1).0, ERROR);
    assert_eq!(unsafe { fmi::fmi2DoStep(c3, 0.0, 0.1, 1) }, ERROR);
    assert!(log.lock().unwrap().last().unwrap().2.ends_with("an FMI 3.0 instance (made by fmi3InstantiateCoSimulation): call the fmi3* functions"));
    assert_eq!(unsafe { fmi3Reset(c3) }, OK, "an instance in error recovers");
    fmi3FreeInstance(c3);
    fmi::fmi2FreeInstance(c2);
}

#[test]
fn time_is_read_at_its_place_in_a_batch_and_both_apis_agree() {
    let c3 = stepping(None);
    let c2 = unsafe { fmi::fmi2Instantiate(c"two".as_ptr(), 1, CString::new(guid()).unwrap().as_ptr(), null(), null(), 0, 0) };
    unsafe {
        assert_eq!(fmi::fmi2SetupExperiment(c2, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi::fmi2EnterInitializationMode(c2), OK);
        assert_eq!(fmi::fmi2ExitInitializationMode(c2), OK);
    }
    let alpha = [vr("propulsion[1].alpha_set"), vr("propulsion[2].alpha_set")];
    unsafe {
        assert_eq!(fmi3SetFloat64(c3, alpha.as_ptr(), 2, [0.3, 0.3].as_ptr(), 2), OK);
        assert_eq!(fmi::fmi2SetReal(c2, alpha.as_ptr(), 2, [0.3, 0.3].as_ptr()), OK);
    }
    let mut t = 0.0;
    for k in 0..30 {
        let (st, last) = step(c3, t, 0.1);
        assert_eq!(st, OK);
        assert_eq!(unsafe { fmi::fmi2DoStep(c2, k as f64 * 0.1, 0.1, 1) }, OK);
        t = last;
    }
    let vrs = [vr("ship.u"), TIME_VR, vr("genset[1].P"), TIME_VR];
    let mut three = [f64::NAN; 4];
    assert_eq!(unsafe { fmi3GetFloat64(c3, vrs.as_ptr(), 4, three.as_mut_ptr(), 4) }, OK);
    assert_eq!((three[1], three[3]), (3.0, 3.0), "time at both of its places");
    let mut two = [f64::NAN; 2];
    let vrs2 = [vrs[0], vrs[2]];
    assert_eq!(unsafe { fmi::fmi2GetReal(c2, vrs2.as_ptr(), 2, two.as_mut_ptr()) }, OK);
    assert!(three[0] > 0.0, "the ship moved");
    assert_eq!([three[0].to_bits(), three[2].to_bits()], [two[0].to_bits(), two[1].to_bits()]);
    fmi3FreeInstance(c3);
    fmi::fmi2FreeInstance(c2);
}
