//! FMI 2.0 Model Exchange through the C API, as a host calls it: the life cycle, a host
//! integrator (classical Runge–Kutta, fixed step) against the FMU's own Co-Simulation, the
//! event indicators against the plant's event functions, a trip command at an event, a timed
//! relay as a time event, and the misuse the state machine forbids.
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

mod common;

use common::*;
use electric_ship::fmi::me::N_EVENTS;
use electric_ship::fmi::types::*;
use electric_ship::fmi::*;
use electric_ship::model::{Params, Plant, N_STATES};
use electric_ship::solver::System;

const NX: usize = N_STATES;

fn me() -> Fmu {
    let (c, log, cb) = Fmu::with("me", &guid(), FMI2_MODEL_EXCHANGE, true);
    assert!(!c.is_null());
    Fmu { c, log, _callbacks: cb }
}

fn states(f: &Fmu) -> Vec<f64> {
    let mut x = vec![0.0; NX];
    ok(unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX) });
    x
}

fn derivatives(f: &Fmu, t: f64, x: &[f64]) -> Vec<f64> {
    ok(unsafe { fmi2SetTime(f.c, t) });
    ok(unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX) });
    let mut dx = vec![0.0; NX];
    ok(unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX) });
    dx
}

fn indicators(f: &Fmu) -> Vec<f64> {
    let mut g = vec![0.0; N_EVENTS];
    ok(unsafe { fmi2GetEventIndicators(f.c, g.as_mut_ptr(), N_EVENTS) });
    g
}

fn new_discrete_states(f: &Fmu) -> fmi2EventInfo {
    let mut info = fmi2EventInfo::default();
    ok(unsafe { fmi2NewDiscreteStates(f.c, &mut info) });
    info
}

/// Initialization, the first event iteration, continuous-time mode.
fn start(f: &Fmu) {
    f.init();
    let mut n = 0;
    while new_discrete_states(f).newDiscreteStatesNeeded == FMI2_TRUE {
        n += 1;
        assert!(n < 10, "the event iteration ends");
    }
    ok(unsafe { fmi2EnterContinuousTimeMode(f.c) });
}

/// One classical Runge–Kutta step of the host from (t, x) over h; the FMU left at the end.
fn rk4(f: &Fmu, t: f64, x: &mut [f64], h: f64) -> (bool, bool) {
    let k1 = derivatives(f, t, x);
    let x2: Vec<f64> = (0..NX).map(|i| x[i] + 0.5 * h * k1[i]).collect();
    let k2 = derivatives(f, t + 0.5 * h, &x2);
    let x3: Vec<f64> = (0..NX).map(|i| x[i] + 0.5 * h * k2[i]).collect();
    let k3 = derivatives(f, t + 0.5 * h, &x3);
    let x4: Vec<f64> = (0..NX).map(|i| x[i] + h * k3[i]).collect();
    let k4 = derivatives(f, t + h, &x4);
    for i in 0..NX {
        x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    ok(unsafe { fmi2SetTime(f.c, t + h) });
    ok(unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX) });
    let (mut event, mut terminate) = (FMI2_FALSE, FMI2_FALSE);
    ok(unsafe { fmi2CompletedIntegratorStep(f.c, FMI2_TRUE, &mut event, &mut terminate) });
    (event == FMI2_TRUE, terminate == FMI2_TRUE)
}

/// The host's own integrator gets the FMU's model: the drives run up (telegraph 0.3) for 5 s
/// under a fixed-step RK4 of 1 ms, and the states and outputs agree with Co-Simulation at
/// rtol 1e-10 to 1e-6 relative (the RK4's own error at 1 ms); the event indicators are the
/// plant's event functions at the same point.
#[test]
fn a_host_integrator_gets_the_co_simulation_result() {
    let f = me();
    ok(f.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set"], &[0.3, 0.3]));
    start(&f);
    let mut x = states(&f);
    let nominal = {
        let mut n = vec![0.0; NX];
        ok(unsafe { fmi2GetNominalsOfContinuousStates(f.c, n.as_mut_ptr(), NX) });
        n
    };
    let g0 = indicators(&f);
    let mut plant = Plant::new(Params::default()).unwrap();
    plant.inputs.alpha_set = [0.3, 0.3];
    let (y0, _) = plant.initialize(0.0).unwrap();
    let mut g = [0.0; N_EVENTS];
    plant.events(0.0, &y0, &mut g);
    assert_eq!(g0, g.to_vec(), "the indicators are the plant's event functions");
    assert!(x.iter().zip(&y0).zip(&nominal).all(|((a, b), n)| (a - b * n).abs() <= 1e-15 * n.abs().max(1.0)));
    let (h, n) = (1e-3, 5000);
    for k in 0..n {
        let (event, terminate) = rk4(&f, k as f64 * h, &mut x, h);
        assert!(!terminate);
        assert!(!event, "no step event while the drives run up (t = {} s)", k as f64 * h);
    }
    let cs = Fmu::new("cs");
    let rtol = vr("solver.rtol");
    ok(unsafe { fmi2SetReal(cs.c, &rtol, 1, &1e-10) });
    ok(cs.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set"], &[0.3, 0.3]));
    cs.init();
    run(&cs, 0.0, 0.1, 50);
    let mut worst: (f64, &str) = (0.0, "");
    for i in 0..NX {
        let v = electric_ship::fmi::variables::states::state_var(i).unwrap();
        let c = cs.get_real(v.name);
        let e = (x[i] - c).abs() / nominal[i].max(c.abs());
        if e > worst.0 {
            worst = (e, v.name);
        }
    }
    println!("ME (RK4, 1 ms) vs CS (rtol 1e-10) at t = 5 s: largest state difference {:.2e} ({})", worst.0, worst.1);
    assert!(worst.0 < 1e-6, "{worst:?}");
    for name in ["genset[1].P", "bus.f", "propulsion[1].I_pu", "ship.speed"] {
        let (a, b) = (f.get_real(name), cs.get_real(name));
        assert!((a - b).abs() <= 1e-6 * b.abs().max(1.0), "{name}: ME {a} vs CS {b}");
    }
}

/// A trip command set in event mode opens set 2's breaker at the event (the discrete update of
/// fmi2NewDiscreteStates); in continuous-time mode a change of a discrete input is not made
/// (fmi2Warning, its own value fmi2OK); the under-frequency relay's pick-up then runs a timer
/// that fmi2NewDiscreteStates gives as the next time event.
#[test]
fn a_trip_command_at_an_event_and_the_relay_timer_as_a_time_event() {
    let f = me();
    start(&f);
    let trip = vr("genset[2].trip_cmd");
    // in continuous-time mode: not changed
    assert_eq!(unsafe { fmi2SetBoolean(f.c, &trip, 1, &FMI2_TRUE) }, WARNING);
    assert!(f.last(Status::Warning).contains("genset[2].trip_cmd = Boolean(true) set in continuous-time mode at t = 0 s: a discrete input changes only in event mode; not changed"));
    ok(unsafe { fmi2SetBoolean(f.c, &trip, 1, &FMI2_FALSE) });
    let mut b = FMI2_TRUE;
    ok(unsafe { fmi2GetBoolean(f.c, &trip, 1, &mut b) });
    assert_eq!(b, FMI2_FALSE);
    let x = states(&f);
    let _ = derivatives(&f, 1.0, &x);
    ok(unsafe { fmi2EnterEventMode(f.c) });
    ok(unsafe { fmi2GetBoolean(f.c, &trip, 1, &mut b) });
    assert_eq!(b, FMI2_FALSE, "nothing was held over to event mode");
    ok(unsafe { fmi2SetBoolean(f.c, &trip, 1, &FMI2_TRUE) });
    let info = new_discrete_states(&f);
    assert_eq!(info.newDiscreteStatesNeeded, FMI2_TRUE, "the switching changed: iterate");
    let info2 = new_discrete_states(&f);
    assert_eq!(info2.newDiscreteStatesNeeded, FMI2_FALSE);
    let tripped = vr("genset[2].tripped");
    ok(unsafe { fmi2GetBoolean(f.c, &tripped, 1, &mut b) });
    assert_eq!(b, FMI2_TRUE);
    assert_eq!(f.get_real("protection.first_trip_time"), 1.0);
    ok(unsafe { fmi2EnterContinuousTimeMode(f.c) });
    // pull the sets' speed below the under-frequency setting: at the next event the relay picks
    // up, and its operate time is the next time event
    let mut y = states(&f);
    y[0] = 0.85;
    ok(unsafe { fmi2SetTime(f.c, 2.0) });
    ok(unsafe { fmi2SetContinuousStates(f.c, y.as_ptr(), NX) });
    ok(unsafe { fmi2EnterEventMode(f.c) });
    let info = new_discrete_states(&f);
    assert_eq!(info.nextEventTimeDefined, FMI2_TRUE);
    let delay = f.get_real("protection.f_under_delay");
    assert!((info.nextEventTime - (2.0 + delay)).abs() < 1e-12, "{} vs 2 + {delay}", info.nextEventTime);
    while new_discrete_states(&f).newDiscreteStatesNeeded == FMI2_TRUE {}
    ok(unsafe { fmi2EnterContinuousTimeMode(f.c) });
    ok(unsafe { fmi2SetTime(f.c, info.nextEventTime) });
    ok(unsafe { fmi2EnterEventMode(f.c) });
    let _ = new_discrete_states(&f);
    assert_eq!(f.get_real("protection.last_trip_time"), info.nextEventTime, "the relay operates at the time event");
}

/// The misuse the state machine forbids: refused with fmi2Error and a logged reason.
#[test]
fn misuse_is_refused_with_a_reason() {
    let bad = |f: &Fmu, s: fmi2Status, text: &str| {
        assert_eq!(s, ERROR, "expected fmi2Error for {text}");
        let m = f.last(Status::Error);
        assert!(m.contains(text), "{m}");
    };
    // fmi2SetTime before initialization
    let f = me();
    bad(&f, unsafe { fmi2SetTime(f.c, 1.0) }, "fmi2SetTime: illegal call in state instantiated");
    let f = me();
    start(&f);
    let x = states(&f);
    // wrong nx, NaN and inf states: refused, states unchanged
    bad(&f, unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX - 1) }, "nx = 24, but this FMU has 25");
    let f = me();
    start(&f);
    let mut y = states(&f);
    y[3] = f64::NAN;
    bad(&f, unsafe { fmi2SetContinuousStates(f.c, y.as_ptr(), NX) }, "x[3] (state.genset.Eq1) = NaN: not a finite number");
    let f = me();
    start(&f);
    y[3] = f64::INFINITY;
    bad(&f, unsafe { fmi2SetContinuousStates(f.c, y.as_ptr(), NX) }, "not a finite number");
    let f = me();
    start(&f);
    let mut g = vec![0.0; N_EVENTS + 1];
    bad(&f, unsafe { fmi2GetEventIndicators(f.c, g.as_mut_ptr(), N_EVENTS + 1) }, "ni = 36, but this FMU has 35");
    // SetContinuousStates and CompletedIntegratorStep in event mode
    let f = me();
    f.init();
    bad(&f, unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), NX) }, "illegal call in state eventMode");
    let f = me();
    f.init();
    let (mut e, mut t) = (0, 0);
    bad(&f, unsafe { fmi2CompletedIntegratorStep(f.c, FMI2_TRUE, &mut e, &mut t) }, "illegal call in state eventMode");
    // a non-finite time
    let f = me();
    start(&f);
    bad(&f, unsafe { fmi2SetTime(f.c, f64::NAN) }, "time = NaN");
    // a Co-Simulation call on a Model Exchange instance and the reverse
    let f = me();
    start(&f);
    bad(&f, f.step(0.0, 0.1), "fmi2DoStep is a CoSimulation function: this instance was instantiated for ModelExchange");
    let cs = Fmu::new("cs");
    cs.init();
    bad(&cs, unsafe { fmi2SetTime(cs.c, 0.0) }, "fmi2SetTime is a ModelExchange function: this instance was instantiated for CoSimulation");
    let cs = Fmu::new("cs");
    cs.init();
    let mut d = vec![0.0; NX];
    bad(&cs, unsafe { fmi2GetDerivatives(cs.c, d.as_mut_ptr(), NX) }, "ModelExchange function");
    // a Co-Simulation FMU state serialized into a Model Exchange instance
    let cs = Fmu::new("cs");
    cs.init();
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    ok(unsafe { fmi2GetFMUstate(cs.c, &mut s) });
    let mut size = 0;
    ok(unsafe { fmi2SerializedFMUstateSize(cs.c, s, &mut size) });
    let mut blob = vec![0u8; size];
    ok(unsafe { fmi2SerializeFMUstate(cs.c, s, blob.as_mut_ptr() as *mut _, size) });
    let f = me();
    start(&f);
    let mut t: fmi2FMUstate = std::ptr::null_mut();
    bad(&f, unsafe { fmi2DeSerializeFMUstate(f.c, blob.as_ptr() as *const _, size, &mut t) }, "which a ModelExchange instance never enters");
}

/// An FMU state of a Model Exchange instance restores time, state and mode: the derivatives
/// after fmi2SetFMUstate are those at the saved point, bit for bit.
#[test]
fn an_fmu_state_round_trips_in_model_exchange() {
    let f = me();
    ok(f.set_real(&["propulsion[1].alpha_set"], &[0.5]));
    start(&f);
    let mut x = states(&f);
    for k in 0..100 {
        rk4(&f, k as f64 * 1e-3, &mut x, 1e-3);
    }
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    ok(unsafe { fmi2GetFMUstate(f.c, &mut s) });
    let mut d0 = vec![0.0; NX];
    ok(unsafe { fmi2GetDerivatives(f.c, d0.as_mut_ptr(), NX) });
    for k in 100..200 {
        rk4(&f, k as f64 * 1e-3, &mut x, 1e-3);
    }
    ok(unsafe { fmi2SetFMUstate(f.c, s) });
    let mut d1 = vec![0.0; NX];
    ok(unsafe { fmi2GetDerivatives(f.c, d1.as_mut_ptr(), NX) });
    assert_eq!(d0.iter().map(|v| v.to_bits()).collect::<Vec<_>>(), d1.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
    let (mut e, mut t) = (0, 0);
    ok(unsafe { fmi2CompletedIntegratorStep(f.c, FMI2_TRUE, &mut e, &mut t) });
}

/// fmi2GetDirectionalDerivative (Model Exchange's `providesDirectionalDerivative="true"`): the
/// model's own forward-difference Jacobian in the FMU's units, checked column by column and in
/// a direction mixing all states against the host's central differences of fmi2GetDerivatives
/// (in SI, independent increments), under way and turning; CS refuses.
#[test]
fn directional_derivatives_match_finite_differences() {
    use electric_ship::fmi::variables::states::{DER_VR, STATE_VR};
    let f = me();
    // under way (the steady operating point at 5 m/s), pods turned 20 degrees, bow thruster on
    ok(f.set_real(&["vessel.u_start"], &[5.0]));
    ok(f.set_real(
        &["propulsion[1].alpha_set", "propulsion[2].alpha_set", "propulsion[1].azimuth_set", "propulsion[2].azimuth_set", "bowThruster.gamma_set", "bowThruster.pitch_set"],
        &[0.8, 0.8, 0.35, 0.35, 1.0, 1.0],
    ));
    start(&f);
    let mut x = states(&f);
    for k in 0..3000 {
        rk4(&f, k as f64 * 1e-3, &mut x, 1e-3);
    }
    let t = 3.0;
    let unknowns: Vec<u32> = (0..NX as u32).map(|i| DER_VR + i).collect();
    let nominal = {
        let mut n = vec![0.0; NX];
        ok(unsafe { fmi2GetNominalsOfContinuousStates(f.c, n.as_mut_ptr(), NX) });
        n
    };
    let central = |v: &[f64]| -> Vec<f64> {
        // a relative increment of 1e-6 of each state's nominal along v
        let e = 1e-6;
        let xp: Vec<f64> = (0..NX).map(|i| x[i] + e * v[i]).collect();
        let xm: Vec<f64> = (0..NX).map(|i| x[i] - e * v[i]).collect();
        let (dp, dm) = (derivatives(&f, t, &xp), derivatives(&f, t, &xm));
        let _ = derivatives(&f, t, &x);
        (0..NX).map(|i| (dp[i] - dm[i]) / (2.0 * e)).collect()
    };
    let directional = |knowns: &[u32], dv: &[f64]| -> Vec<f64> {
        let mut out = vec![0.0; NX];
        ok(unsafe { fmi2GetDirectionalDerivative(f.c, unknowns.as_ptr(), NX, knowns.as_ptr(), knowns.len(), dv.as_ptr(), out.as_mut_ptr()) });
        out
    };
    let mut worst = 0.0f64;
    let mut at = (0, 0, 0.0, 0.0);
    let mut directions: Vec<(Vec<u32>, Vec<f64>, Vec<f64>)> = (0..NX)
        .map(|j| {
            let mut v = vec![0.0; NX];
            v[j] = nominal[j];
            (vec![STATE_VR + j as u32], vec![nominal[j]], v)
        })
        .collect();
    let mixed: Vec<f64> = (0..NX).map(|j| nominal[j] * (0.3 + 0.05 * j as f64) * if j % 2 == 0 { 1.0 } else { -1.0 }).collect();
    directions.push(((0..NX as u32).map(|j| STATE_VR + j).collect(), mixed.clone(), mixed));
    let runs: Vec<(Vec<f64>, Vec<f64>)> = directions.iter().map(|(k, dv, v)| (directional(k, dv), central(v))).collect();
    // each row compared with its largest entry (the forward difference's rounding error of
    // row i is that of f_i, the same in every column: √ε relative to the row's terms)
    let row_scale: Vec<f64> = (0..NX).map(|i| runs[..NX].iter().map(|(_, b)| b[i].abs()).fold(1e-300, f64::max)).collect();
    for (d, (a, b)) in runs.iter().enumerate() {
        for i in 0..NX {
            let e = (a[i] - b[i]).abs() / row_scale[i];
            if e > worst {
                worst = e;
                at = (d, i, a[i], b[i]);
            }
        }
    }
    println!("directional derivatives vs central differences: largest difference {worst:.2e} of the row's largest entry (direction {}, row {}: {} vs {})", at.0, at.1, at.2, at.3);
    assert!(worst < 1e-5, "{worst:e}");
    // a known that is not a state, an unknown that is not a derivative: refused with the reason
    let alpha = vr("propulsion[1].alpha_set");
    let mut out = [0.0];
    let s = unsafe { fmi2GetDirectionalDerivative(f.c, unknowns.as_ptr(), 1, &alpha, 1, &1.0, out.as_mut_ptr()) };
    assert_eq!(s, ERROR);
    assert!(f.last(Status::Error).contains("propulsion[1].alpha_set) is not a state"));
    let cs = Fmu::new("cs");
    cs.init();
    let s = unsafe { fmi2GetDirectionalDerivative(cs.c, unknowns.as_ptr(), 1, &STATE_VR, 1, &1.0, out.as_mut_ptr()) };
    assert_eq!(s, ERROR);
    assert!(cs.last(Status::Error).contains("Model Exchange only"));
}
