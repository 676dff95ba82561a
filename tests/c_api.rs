//! Calls the exported FMI 2.0 C functions directly (through the rlib) as a host would (the
//! harness and its logger: tests/common/mod.rs): the lifecycle, refusals, status inquiries
//! and logging. The FMU state and several instances are in tests/c_api_state.rs. Compiled
//! only on x86_64 Linux (the logger's calling convention).
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

use std::ffi::{c_void, CStr, CString};
use std::sync::Mutex;

use electric_ship::fmi::types::*;
use electric_ship::fmi::*;

mod common;
use common::*;

// ------------------------------------------------------------------------------------
// Tests

#[test]
fn types_platform_and_version() {
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) }.to_str(), Ok("default"));
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetVersion()) }.to_str(), Ok("2.0"));
}

#[test]
fn full_lifecycle_with_logger() {
    let f = Fmu::new("ship1");
    let c = f.c;
    unsafe {
        ok(fmi2SetupExperiment(c, FMI2_TRUE, 1e-7, 0.0, FMI2_TRUE, 20.0));
        ok(f.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set"], &[0.3, 0.3]));
        ok(fmi2EnterInitializationMode(c));
        // Parameters and outputs can be read in initialization mode.
        assert_eq!(f.get_real("ship.L"), 65.1);
        assert_eq!(f.get_real("solver.rtol"), 1e-7);
        assert_eq!(f.get_real("ship.x"), 0.0);
        ok(fmi2ExitInitializationMode(c));
    }
    let t = run(&f, 0.0, 0.1, 100);
    // Relative time is t v0 / L, computed here from the published particulars.
    let t_rel = 10.0 * (13.0 * 1852.0 / 3600.0) / 65.1;
    assert!((f.get_real("ship.T") - t_rel).abs() < 1e-9 * t_rel);
    assert!((f.last_successful_time() - 10.0).abs() <= 1e-12);
    assert!((t - 10.0).abs() < 1e-12);
    let u = f.get_real("ship.u");
    assert!(u > 0.0 && f.get_real("ship.x") > 0.0, "the ship moves ahead: u = {u}");
    unsafe {
        ok(fmi2Terminate(c));
        // Getters still work after termination.
        assert_eq!(f.get_real("ship.u"), u);
    }
    let m = f.messages();
    assert!(m.iter().all(|e| e.instance == "ship1" && e.format == "%s"));
    assert!(m.iter().any(|e| e.category == "logEvents" && e.message.contains("fmi2ExitInitializationMode")));
    assert_eq!(m.iter().filter(|e| e.category == "logSolver" && e.message.starts_with("fmi2DoStep")).count(), 100);
    assert!(m.iter().all(|e| e.status == 0), "no warning or error: {m:?}");
}

#[test]
fn instantiate_refuses_wrong_guid_type_and_name() {
    let (c, log, _cb) = Fmu::with("x", "{00000000-0000-0000-0000-000000000000}", 1, false);
    assert!(c.is_null());
    let m = log.lock().unwrap().clone();
    assert_eq!(m.len(), 1);
    assert_eq!(m[0].status, ERROR);
    assert!(m[0].message.contains("does not match") && m[0].message.contains(&guid()), "{}", m[0].message);
    // An fmuType that is neither Model Exchange (0) nor Co-Simulation (1).
    let (c, log, _cb) = Fmu::with("x", &guid(), 2, false);
    assert!(c.is_null());
    assert!(log.lock().unwrap()[0].message.contains("fmi2ModelExchange (0) or fmi2CoSimulation (1)"));
    // Empty (white-space) instance name.
    let (c, log, _cb) = Fmu::with("  ", &guid(), 1, false);
    assert!(c.is_null());
    assert!(log.lock().unwrap()[0].message.contains("instanceName"));
    // Null name and null GUID.
    let g = CString::new(guid()).unwrap();
    let c = unsafe { fmi2Instantiate(std::ptr::null(), 1, g.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0) };
    assert!(c.is_null());
    let c = unsafe { fmi2Instantiate(c"n".as_ptr(), 1, std::ptr::null(), std::ptr::null(), std::ptr::null(), 0, 0) };
    assert!(c.is_null());
}

#[test]
fn null_callbacks_and_resource_locations() {
    let g = CString::new(guid()).unwrap();
    // No callbacks struct and no resource location: works, logs nothing, never crashes.
    let c = unsafe { fmi2Instantiate(c"quiet".as_ptr(), 1, g.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 1) };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 1.0, 0), ERROR); // illegal call: nothing to log to
        ok(fmi2Reset(c));
        fmi2FreeInstance(c);
    }
    // A struct with a null logger.
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    for loc in [
        c"file:///tmp/a%20b/resources",
        c"file:/tmp/x/resources",
        c"file://localhost/tmp/x",
        c"http://example.invalid/x",
    ] {
        let c = unsafe { fmi2Instantiate(c"n".as_ptr(), 1, g.as_ptr(), loc.as_ptr(), &cb, 0, 1) };
        assert!(!c.is_null());
        fmi2FreeInstance(c);
    }
    // An unusable location is a warning, not a refusal.
    let f = {
        let (c, log, cb) = Fmu::with("w", &guid(), 1, false);
        Fmu { c, log, _callbacks: cb }
    };
    assert!(f.messages().is_empty());
    let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
    let cb = fmi2CallbackFunctions {
        logger: Some(capturing_logger()),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: &*log as *const Log as *mut c_void,
    };
    let c = unsafe { fmi2Instantiate(c"n".as_ptr(), 1, g.as_ptr(), c"http://x/y".as_ptr(), &cb, 0, 0) };
    assert!(!c.is_null());
    fmi2FreeInstance(c);
    let m = log.lock().unwrap().clone();
    assert_eq!(m.len(), 1);
    assert_eq!(m[0].status, Status::Warning.raw());
    assert_eq!(m[0].category, "logStatusWarning");
    // Freeing null is a no-op.
    fmi2FreeInstance(std::ptr::null_mut());
}

#[test]
fn wrong_call_order_is_refused_and_moves_to_error() {
    let f = Fmu::new("order");
    unsafe {
        assert_eq!(fmi2ExitInitializationMode(f.c), ERROR);
        assert!(f.last(Status::Error).contains("fmi2ExitInitializationMode: illegal call in state instantiated"));
        // Now in the error state: setters are illegal, getters are allowed.
        assert_eq!(f.set_real(&["ship.L"], &[70.0]), ERROR);
        assert!(f.last(Status::Error).contains("fmi2SetReal: illegal call in state error"));
        assert_eq!(f.get_real("ship.L"), 65.1);
        assert_eq!(fmi2DoStep(f.c, 0.0, 0.1, 1), ERROR);
        // Reset brings it back.
        ok(fmi2Reset(f.c));
        f.init();
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert!(f.last(Status::Error).contains("fmi2SetupExperiment: illegal call in state stepComplete"));
        ok(fmi2Reset(f.c));
        f.init();
        ok(f.step(0.0, 0.5));
        ok(fmi2Terminate(f.c));
        assert_eq!(f.step(0.5, 0.5), ERROR);
        assert!(f.last(Status::Error).contains("illegal call in state terminated"));
    }
}

#[test]
fn nan_and_out_of_range_values_leave_everything_unchanged() {
    let f = Fmu::new("values");
    f.init();
    ok(f.set_real(&["propulsion[1].alpha_set"], &[0.2]));
    // A batch with one bad element: nothing is written.
    assert_eq!(f.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set"], &[0.5, f64::NAN]), ERROR);
    let msg = f.last(Status::Error);
    assert!(msg.contains("propulsion[2].alpha_set") && msg.contains("NaN"), "{msg}");
    assert_eq!(f.get_real("propulsion[1].alpha_set"), 0.2);
    assert_eq!(f.get_real("propulsion[2].alpha_set"), 0.0);
    // Back from the error state with Reset, then a range error.
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    assert_eq!(f.set_real(&["bowThruster.gamma_set"], &[1.5]), ERROR);
    let msg = f.last(Status::Error);
    assert!(msg.contains("bowThruster.gamma_set") && msg.contains("1.5") && msg.contains("max"), "{msg}");
    assert_eq!(f.get_real("bowThruster.gamma_set"), 0.0);
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    assert_eq!(f.set_real(&["rudder.angle_set"], &[f64::INFINITY]), ERROR);
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    let n = vr("plant.n_online");
    assert_eq!(unsafe { fmi2SetInteger(f.c, &n, 1, &3) }, ERROR);
    assert!(f.last(Status::Error).contains("plant.n_online = 3"));
    let mut k = -1;
    ok(unsafe { fmi2GetInteger(f.c, &n, 1, &mut k) });
    assert_eq!(k, 2);
}

#[test]
fn unknown_and_mistyped_value_references() {
    let f = Fmu::new("vr");
    f.init();
    let (s, x) = f.try_get_real(424_242);
    assert_eq!(s, ERROR);
    assert_eq!(x, -1.0, "nothing written");
    assert!(f.last(Status::Error).contains("unknown value reference 424242"));
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    let mut i = 0;
    assert_eq!(unsafe { fmi2GetInteger(f.c, &vr("ship.x"), 1, &mut i) }, ERROR);
    assert!(f.last(Status::Error).contains("ship.x (type Real), not of type Integer"));
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    // Strings: there are none.
    let mut s: fmi2String = std::ptr::null();
    assert_eq!(unsafe { fmi2GetString(f.c, &vr("ship.x"), 1, &mut s) }, ERROR);
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    let val = c"a".as_ptr();
    assert_eq!(unsafe { fmi2SetString(f.c, &vr("rudder.angle_set"), 1, &val) }, ERROR);
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    ok(unsafe { fmi2GetString(f.c, std::ptr::null(), 0, std::ptr::null_mut()) });
    ok(unsafe { fmi2SetString(f.c, std::ptr::null(), 0, std::ptr::null()) });
}

#[test]
fn null_pointers_are_refused() {
    let f = Fmu::new("null");
    f.init();
    let mut x = 0.0;
    assert_eq!(unsafe { fmi2GetReal(f.c, std::ptr::null(), 1, &mut x) }, ERROR);
    assert!(f.last(Status::Error).contains("vr[] is NULL"));
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    assert_eq!(unsafe { fmi2GetReal(f.c, &vr("ship.x"), 1, std::ptr::null_mut()) }, ERROR);
    assert!(f.last(Status::Error).contains("value[] is NULL"));
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    assert_eq!(unsafe { fmi2SetReal(f.c, &vr("rudder.angle_set"), 1, std::ptr::null()) }, ERROR);
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    // Zero-length arrays may be null.
    ok(unsafe { fmi2GetReal(f.c, std::ptr::null(), 0, std::ptr::null_mut()) });
    ok(unsafe { fmi2SetReal(f.c, std::ptr::null(), 0, std::ptr::null()) });
    // A null instance.
    assert_eq!(unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 1.0, 0) }, ERROR);
    assert_eq!(unsafe { fmi2GetReal(std::ptr::null_mut(), std::ptr::null(), 0, std::ptr::null_mut()) }, ERROR);
    // Status outputs.
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, 2, std::ptr::null_mut()) }, ERROR);
}

#[test]
fn parameters_fixed_after_initialization_outputs_never_settable() {
    let f = Fmu::new("params");
    ok(f.set_real(&["plant.K_TR"], &[0.15]));
    unsafe { ok(fmi2EnterInitializationMode(f.c)) };
    ok(f.set_real(&["ship.L"], &[70.0]));
    unsafe { ok(fmi2ExitInitializationMode(f.c)) };
    assert_eq!(f.get_real("plant.K_TR"), 0.15);
    assert_eq!(f.get_real("ship.L"), 70.0);
    assert_eq!(f.set_real(&["ship.L"], &[80.0]), ERROR);
    assert!(f.last(Status::Error).contains("ship.L is a fixed parameter"));
    assert_eq!(f.get_real("ship.L"), 70.0);
    unsafe { ok(fmi2Reset(f.c)) };
    assert_eq!(f.set_real(&["ship.x"], &[1.0]), ERROR);
    assert!(f.last(Status::Error).contains("ship.x has causality output"));
    // Reset restored the default parameters.
    unsafe { ok(fmi2Reset(f.c)) };
    unsafe { ok(fmi2EnterInitializationMode(f.c)) };
    assert_eq!(f.get_real("ship.L"), 65.1);
    assert_eq!(f.get_real("plant.K_TR"), 150.0 / 3240.0);
}

#[test]
fn model_error_at_exit_initialization() {
    let f = Fmu::new("model");
    // 0 is within the declared min = 0, but the model refuses a zero length.
    ok(f.set_real(&["ship.L"], &[0.0]));
    unsafe {
        ok(fmi2EnterInitializationMode(f.c));
        assert_eq!(fmi2ExitInitializationMode(f.c), ERROR);
    }
    let msg = f.last(Status::Error);
    assert!(msg.starts_with("fmi2ExitInitializationMode: the model refused its parameters: parameter ship.L = 0"), "{msg}");
    // Solver settings are checked there too.
    unsafe { ok(fmi2Reset(f.c)) };
    ok(f.set_real(&["solver.h_min", "solver.h_max"], &[1.0, 0.5]));
    unsafe {
        ok(fmi2EnterInitializationMode(f.c));
        assert_eq!(fmi2ExitInitializationMode(f.c), ERROR);
    }
    assert!(f.last(Status::Error).contains("h_min"));
}

#[test]
fn do_step_time_checks() {
    let f = Fmu::new("time");
    ok(f.setup(Some(6.0)));
    unsafe {
        ok(fmi2EnterInitializationMode(f.c));
        ok(fmi2ExitInitializationMode(f.c));
    }
    // 50 steps of 0.1 summed up end at 4.999999999999998, not 5: the host sums, the FMU
    // ends every step on the decimal grid (stepping.rs, snap_time), so it stands at 5.
    let t = run(&f, 0.0, 0.1, 50);
    assert_eq!(t, 4.999999999999998);
    assert_eq!(f.last_successful_time(), 5.0);
    // A host that computes the point as 50 · 0.1 passes exactly 5: accepted.
    ok(f.step(50.0 * 0.1, 0.5));
    assert_eq!(f.last_successful_time(), 5.5);
    // The host's 4.999999999999998 + 0.5 is snapped to the instance time 5.5 as well.
    let e = Fmu::new("time0");
    e.init();
    ok(e.step(0.0, 5.0));
    assert_eq!(e.last_successful_time(), 5.0);
    ok(e.step(4.999999999999998, 0.5));
    assert_eq!(e.last_successful_time(), 5.5);
    ok(e.step(4.999999999999998 + 0.5, 0.1));
    assert_eq!(e.last_successful_time(), 5.6);
    // A mismatched communication point is refused.
    assert_eq!(f.step(5.51, 0.1), ERROR);
    let msg = f.last(Status::Error);
    assert!(msg.contains("currentCommunicationPoint = 5.51 s does not match the instance time"), "{msg}");
    let g = Fmu::new("time2");
    ok(g.setup(Some(1.0)));
    unsafe {
        ok(fmi2EnterInitializationMode(g.c));
        ok(fmi2ExitInitializationMode(g.c));
    }
    // Beyond the stop time (outside the tolerance) is refused, inside it is accepted.
    ok(g.step(0.0, 0.5));
    ok(g.step(0.5, 0.5 + 1e-12));
    assert!((g.last_successful_time() - 1.0).abs() < 1e-15);
    let h = Fmu::new("time3");
    ok(h.setup(Some(1.0)));
    unsafe {
        ok(fmi2EnterInitializationMode(h.c));
        ok(fmi2ExitInitializationMode(h.c));
    }
    assert_eq!(h.step(0.0, 1.5), ERROR);
    assert!(h.last(Status::Error).contains("beyond stopTime = 1 s"));
    for (i, bad) in [0.0, -0.1, f64::NAN, f64::INFINITY].into_iter().enumerate() {
        let f = Fmu::new(&format!("h{i}"));
        f.init();
        assert_eq!(f.step(0.0, bad), ERROR, "h = {bad}");
        assert!(f.last(Status::Error).contains("communicationStepSize"));
    }
}

#[test]
fn solver_failure_is_a_discard_with_terminated_and_last_successful_time() {
    let f = Fmu::new("discard");
    // An impossible accuracy with a fixed step: the first sub-step fails its error test at
    // h_min, so the RKM refuses the step (StepTooSmall).
    ok(f.set_real(&["solver.rtol", "solver.atol", "solver.h_min", "solver.h_max"], &[1e-15, 1e-300, 0.1, 0.1]));
    ok(f.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set"], &[0.3, 0.3]));
    f.init();
    let before = f.output_bits();
    assert_eq!(f.step(0.0, 1.0), DISCARD);
    let msg = f.last(Status::Discard);
    assert!(msg.starts_with("fmi2DoStep: integration from t = 0 s to 1 s failed"), "{msg}");
    assert!(f.messages().iter().any(|e| e.category == "logStatusDiscard"));
    let mut term = FMI2_FALSE;
    ok(unsafe { fmi2GetBooleanStatus(f.c, 3, &mut term) });
    assert_eq!(term, FMI2_TRUE);
    // Nothing was accepted: the slave stopped at t = 0 and its outputs are those of t = 0.
    assert_eq!(f.last_successful_time(), 0.0);
    assert_eq!(f.output_bits(), before);
    let mut st = -1;
    ok(unsafe { fmi2GetStatus(f.c, 0, &mut st) });
    assert_eq!(st, DISCARD);
    // stepFailed: no further DoStep, Terminate is allowed.
    assert_eq!(f.step(0.0, 1.0), ERROR);
    assert!(f.last(Status::Error).contains("illegal call in state stepFailed"));
}

#[test]
fn status_inquiries() {
    let f = Fmu::new("status");
    // Not in initialization mode.
    unsafe { ok(fmi2EnterInitializationMode(f.c)) };
    let mut b = 0;
    assert_eq!(unsafe { fmi2GetBooleanStatus(f.c, 3, &mut b) }, ERROR);
    let f = Fmu::new("status2");
    f.init();
    let mut st = -1;
    ok(unsafe { fmi2GetStatus(f.c, 0, &mut st) });
    assert_eq!(st, 0);
    let mut t = -1.0;
    ok(unsafe { fmi2GetRealStatus(f.c, 2, &mut t) });
    assert_eq!(t, 0.0);
    ok(unsafe { fmi2GetBooleanStatus(f.c, 3, &mut b) });
    assert_eq!(b, FMI2_FALSE);
    // Kinds a function does not deliver are discarded (the state is unchanged).
    let mut s: fmi2String = std::ptr::null();
    assert_eq!(unsafe { fmi2GetStringStatus(f.c, 1, &mut s) }, DISCARD);
    assert!(f.last(Status::Discard).contains("no asynchronous step"));
    let mut i = 0;
    assert_eq!(unsafe { fmi2GetIntegerStatus(f.c, 0, &mut i) }, DISCARD);
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, 3, &mut t) }, DISCARD);
    assert_eq!(unsafe { fmi2GetStatus(f.c, 2, &mut st) }, DISCARD);
    ok(f.step(0.0, 0.1));
    // An integer that is no fmi2StatusKind is an error.
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, 7, &mut t) }, ERROR);
    assert!(f.last(Status::Error).contains("s = 7 is not an fmi2StatusKind"));
}

#[test]
fn unsupported_functions_return_error() {
    let f = Fmu::new("unsupported");
    f.init();
    let mut d = 0.0;
    let v = vr("ship.x");
    let k = vr("rudder.angle_set");
    assert_eq!(unsafe { fmi2GetDirectionalDerivative(f.c, &v, 1, &k, 1, &1.0, &mut d) }, ERROR);
    assert!(f.last(Status::Error).contains("providesDirectionalDerivative"));
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(f.c, &k, 1, &1, &1.0) }, ERROR);
    assert!(f.last(Status::Error).contains("canInterpolateInputs"));
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    assert_eq!(unsafe { fmi2GetRealOutputDerivatives(f.c, &v, 1, &1, &mut d) }, ERROR);
    assert!(f.last(Status::Error).contains("maxOutputDerivativeOrder"));
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    assert_eq!(unsafe { fmi2CancelStep(f.c) }, ERROR);
    assert!(f.last(Status::Error).contains("fmi2CancelStep: illegal call in state stepComplete"));
}

#[test]
fn debug_logging_categories() {
    let f = Fmu::new("cats");
    // An undeclared category (hosts pass their own, e.g. logFmiCalls) is ignored with a
    // warning, the listed declared ones are set and the instance stays usable; a '%' in the
    // name reaches the host as data, never as format.
    let bad = c"%s%n%x";
    let cats = [bad.as_ptr(), c"logFmiCalls".as_ptr(), c"logEvents".as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, FMI2_TRUE, 3, cats.as_ptr()) }, WARNING);
    let m = f.messages();
    let e = m.last().unwrap();
    assert_eq!(e.format, "%s");
    assert_eq!(e.status, WARNING);
    assert!(e.message.contains("category \"%s%n%x\", \"logFmiCalls\" not declared by this FMU, ignored"), "{}", e.message);
    f.clear();
    ok(f.setup(None));
    assert!(f.messages().iter().any(|e| e.category == "logEvents"), "logEvents was switched on");
    // Switch everything off: an error is then not logged either.
    ok(unsafe { fmi2SetDebugLogging(f.c, FMI2_FALSE, 0, std::ptr::null()) });
    f.clear();
    assert_eq!(unsafe { fmi2DoStep(f.c, 0.0, 1.0, 0) }, ERROR);
    assert!(f.messages().is_empty());
    unsafe { ok(fmi2Reset(f.c)) };
    // Only the solver category on.
    let solver = [c"logSolver".as_ptr()];
    ok(unsafe { fmi2SetDebugLogging(f.c, FMI2_TRUE, 1, solver.as_ptr()) });
    f.init();
    ok(f.step(0.0, 0.5));
    let m = f.messages();
    assert_eq!(m.len(), 1, "{m:?}");
    assert_eq!(m[0].category, "logSolver");
    // logAll on.
    let all = [c"logAll".as_ptr()];
    ok(unsafe { fmi2SetDebugLogging(f.c, FMI2_TRUE, 1, all.as_ptr()) });
    ok(unsafe { fmi2Terminate(f.c) });
    assert!(f.messages().iter().any(|e| e.category == "logEvents" && e.message.contains("fmi2Terminate")));
    // A null category pointer.
    let nul = [std::ptr::null()];
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, FMI2_TRUE, 1, nul.as_ptr()) }, ERROR);
    assert!(f.last(Status::Error).contains("categories[0] is NULL"));
}

#[test]
fn small_steps_that_advance_t_are_taken() {
    // Started at t = 100 (fmi2SetupExperiment's startTime), propulsion running.
    let f = Fmu::new("small");
    ok(unsafe { fmi2SetupExperiment(f.c, FMI2_FALSE, 0.0, 100.0, FMI2_FALSE, 0.0) });
    ok(f.set_real(&["propulsion[1].alpha_set"], &[0.5]));
    unsafe {
        ok(fmi2EnterInitializationMode(f.c));
        ok(fmi2ExitInitializationMode(f.c));
    }
    ok(f.step(100.0, 0.5));
    let w0 = f.get_real("propulsion[1].omega_pu");
    // A step of 1e-12 at t = 100.5 (was refused: "does not advance t"): taken exactly.
    ok(f.step(100.5, 1e-12));
    assert_eq!(f.last_successful_time(), 100.5 + 1e-12);
    let w1 = f.get_real("propulsion[1].omega_pu");
    // one sub-step of 1e-12 s: the state moves by its rate times 1e-12 s, nothing more
    assert!((w1 - w0).abs() < 1e-9 && w1.is_finite(), "{w0} -> {w1}");
    // The step back onto the decimal grid lands on it.
    ok(f.step(100.5 + 1e-12, 0.1 - 1e-12));
    assert_eq!(f.last_successful_time(), 100.6);
    // Below the resolution of t: an empty step, a warning (in %g form), the instance goes on.
    assert_eq!(f.step(100.6, 1e-300), WARNING);
    let msg = f.last(Status::Warning);
    assert!(msg.contains("communicationStepSize = 1e-300 s is below the resolution of t = 100.6 s"), "{msg}");
    assert!(msg.len() < 200, "{msg}");
    assert_eq!(f.last_successful_time(), 100.6);
    ok(f.step(100.6, 0.1));
    assert_eq!(f.last_successful_time(), 100.7);
    // At t = 1: h = 1e-15 (refused before, while 1e-12 was accepted).
    let g = Fmu::new("small1");
    g.init();
    ok(g.step(0.0, 1.0));
    ok(g.step(1.0, 1e-15));
    assert_eq!(g.last_successful_time(), 1.0 + 1e-15);
    // At t = 0 even 1e-300 advances t.
    let z = Fmu::new("small0");
    z.init();
    ok(z.step(0.0, 1e-300));
    assert_eq!(z.last_successful_time(), 1e-300);
    // Refusals print numbers in %g form too.
    assert_eq!(z.step(1e-300, -1e-300), ERROR);
    let msg = z.last(Status::Error);
    assert!(msg.contains("communicationStepSize = -1e-300 s: must be finite and > 0"), "{msg}");
}

#[test]
fn set_boolean_refuses_values_other_than_true_and_false() {
    let f = Fmu::new("bool");
    f.init();
    let vrs = [vr("maneuver.start"), vr("genset[1].trip_cmd")];
    for bad in [2, -1, i32::MAX] {
        assert_eq!(unsafe { fmi2SetBoolean(f.c, vrs.as_ptr(), 2, [FMI2_FALSE, bad].as_ptr()) }, ERROR, "{bad}");
        let msg = f.last(Status::Error);
        assert!(
            msg.contains(&format!("value[1] = {bad} for genset[1].trip_cmd"))
                && msg.contains("must be fmi2True (1) or fmi2False (0)"),
            "{msg}"
        );
        unsafe { ok(fmi2Reset(f.c)) };
        f.init();
    }
    // nothing of a refused batch is written; true and false are accepted
    let mut out = [7, 7];
    ok(unsafe { fmi2GetBoolean(f.c, vrs.as_ptr(), 2, out.as_mut_ptr()) });
    assert_eq!(out, [FMI2_FALSE, FMI2_FALSE]);
    ok(unsafe { fmi2SetBoolean(f.c, vrs.as_ptr(), 2, [FMI2_TRUE, FMI2_FALSE].as_ptr()) });
    ok(unsafe { fmi2GetBoolean(f.c, vrs.as_ptr(), 2, out.as_mut_ptr()) });
    assert_eq!(out, [FMI2_TRUE, FMI2_FALSE]);
}
