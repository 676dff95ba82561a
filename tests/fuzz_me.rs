//! A property test of the Model Exchange calls of the C API, driven by a model of the FMI 2.0
//! Model Exchange state machine (FMI 2.0.4 §3.2.3, written here from the standard, not taken
//! from the FMU): seeded random call sequences with hostile values (NaN, ±inf and huge times
//! and states, arrays of the wrong length, Co-Simulation calls on the Model Exchange
//! instance, FMU states set back). Checked on every call:
//!
//! * nothing crashes or hangs;
//! * a call the state machine forbids, a function of the other interface, a non-finite time or
//!   state and an array of the wrong length return `fmi2Error`, and the instance goes to
//!   `error` after every `fmi2Error`; `fmi2SetFMUstate` restores the saved mode;
//! * after an `fmi2OK` `fmi2GetDerivatives` or `fmi2GetEventIndicators` every value is finite.
//!
//! Cases and seed: `FUZZ_CASES` (default 300) and `FUZZ_SEED` (default 1).
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

use std::ptr::null_mut;

use electric_ship::fmi::me::N_EVENTS;
use electric_ship::fmi::types::*;
use electric_ship::fmi::*;
use electric_ship::model::N_STATES;

mod common;

use common::fuzz::{case_seed, cases_and_seed, Rng};

#[derive(Clone, Copy, Debug, PartialEq)]
enum S {
    Instantiated,
    Init,
    Event,
    Cont,
    Terminated,
    Error,
}

const OK: fmi2Status = 0;
const ERROR: fmi2Status = 3;

/// A hostile or ordinary number.
fn value(r: &mut Rng, ordinary: f64) -> f64 {
    match r.below(12) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => 1e300,
        4 => -1e300,
        _ => ordinary,
    }
}

/// Runs one case; counts the calls that returned fmi2OK, by call number, into `ok_calls`.
fn run_case(seed: u64, ok_calls: &mut [u32; 16]) {
    let mut r = Rng(seed);
    let c = unsafe {
        fmi2Instantiate(c"fz".as_ptr(), FMI2_MODEL_EXCHANGE, std::ffi::CString::new(guid()).unwrap().as_ptr(), null_mut(), std::ptr::null(), 0, 0)
    };
    assert!(!c.is_null());
    let mut s = S::Instantiated;
    let mut saved: Option<(fmi2FMUstate, S)> = None;
    let mut t = 0.0;
    for step in 0..60 {
        // mostly a call the state admits (so that the sequences get far), else any
        let admitted: &[usize] = match s {
            S::Instantiated => &[0, 1, 4, 14, 15],
            S::Init => &[2, 4, 8, 14, 15],
            S::Event => &[3, 5, 7, 8, 9, 10, 10, 11, 11, 14, 15],
            S::Cont => &[3, 5, 5, 6, 6, 7, 7, 8, 9, 12, 12, 14, 15],
            S::Terminated | S::Error => &[4, 7, 8, 14, 15],
        };
        let call = if r.chance(0.85) { admitted[r.below(admitted.len())] } else { r.below(16) };
        let ctx = format!("seed {seed}, call {step}: #{call} in {s:?}");
        // (status, legal in the model, the new state when legal and OK, may it fail for its values)
        let (status, legal, next, may_fail) = unsafe {
            match call {
                0 => (fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), s == S::Instantiated, s, false),
                1 => (fmi2EnterInitializationMode(c), s == S::Instantiated, S::Init, false),
                2 => (fmi2ExitInitializationMode(c), s == S::Init, S::Event, false),
                3 => (fmi2Terminate(c), matches!(s, S::Event | S::Cont), S::Terminated, false),
                4 => (fmi2Reset(c), true, S::Instantiated, false),
                5 => {
                    let ordinary = t + r.below(100) as f64 * 1e-3;
                    let x = value(&mut r, ordinary);
                    let st = fmi2SetTime(c, x);
                    if st == OK {
                        t = x;
                    }
                    (st, matches!(s, S::Event | S::Cont) && x.is_finite(), s, false)
                }
                6 => {
                    let n = if r.chance(0.2) { N_STATES - 1 } else { N_STATES };
                    let mut x: Vec<f64> = (0..N_STATES).map(|i| 0.1 + 0.9 * ((i * 7) % 10) as f64 / 10.0).collect();
                    let i = r.below(N_STATES);
                    let ordinary = x[i] * (1.0 + 1e-3 * r.below(3) as f64);
                    x[i] = value(&mut r, ordinary);
                    let finite = x.iter().all(|v| v.is_finite());
                    (fmi2SetContinuousStates(c, x.as_ptr(), n), s == S::Cont && n == N_STATES && finite, s, false)
                }
                7 => {
                    let mut d = vec![0.0; N_STATES];
                    let st = fmi2GetDerivatives(c, d.as_mut_ptr(), N_STATES);
                    if st == OK {
                        assert!(d.iter().all(|v| v.is_finite()), "{ctx}: a non-finite derivative with fmi2OK");
                    }
                    (st, matches!(s, S::Event | S::Cont | S::Terminated | S::Error), s, true)
                }
                8 => {
                    let n = if r.chance(0.2) { N_EVENTS + 1 } else { N_EVENTS };
                    let mut g = vec![0.0; n];
                    let st = fmi2GetEventIndicators(c, g.as_mut_ptr(), n);
                    if st == OK {
                        assert!(g.iter().all(|v| v.is_finite()), "{ctx}: a non-finite indicator with fmi2OK");
                    }
                    (st, matches!(s, S::Event | S::Cont | S::Terminated | S::Error | S::Init) && n == N_EVENTS, s, true)
                }
                9 => (fmi2EnterEventMode(c), matches!(s, S::Event | S::Cont), S::Event, false),
                10 => {
                    let mut info = electric_ship::fmi::fmi2EventInfo::default();
                    (fmi2NewDiscreteStates(c, &mut info), s == S::Event, s, true)
                }
                11 => (fmi2EnterContinuousTimeMode(c), s == S::Event, S::Cont, true),
                12 => {
                    let (mut e, mut term) = (0, 0);
                    (fmi2CompletedIntegratorStep(c, 1, &mut e, &mut term), s == S::Cont, s, true)
                }
                13 => (fmi2DoStep(c, t, 0.1, 1), false, s, false),
                14 => {
                    if let Some((old, _)) = saved.take() {
                        let mut h = old;
                        let _ = fmi2FreeFMUstate(c, &mut h);
                    }
                    let mut h: fmi2FMUstate = null_mut();
                    let st = fmi2GetFMUstate(c, &mut h);
                    if st == OK {
                        saved = Some((h, s));
                    }
                    (st, true, s, false)
                }
                _ => match saved {
                    Some((h, was)) => (fmi2SetFMUstate(c, h), true, was, false),
                    None => (fmi2GetEventIndicators(c, null_mut(), 0), false, s, false),
                },
            }
        };
        if status == OK {
            ok_calls[call] += 1;
        }
        if !legal {
            assert_eq!(status, ERROR, "{ctx}: refused");
            s = S::Error;
        } else if status == OK {
            s = next;
        } else {
            assert!(may_fail, "{ctx}: a legal call with ordinary values gave status {status}");
            assert_eq!(status, ERROR, "{ctx}");
            s = S::Error;
        }
    }
    fmi2FreeInstance(c);
}

#[test]
fn random_model_exchange_call_sequences_follow_the_state_machine() {
    let (cases, seed) = cases_and_seed(300);
    let mut ok_calls = [0u32; 16];
    for k in 0..cases {
        run_case(case_seed(seed, k), &mut ok_calls);
    }
    println!("fmi2OK per call (0 setup … 15 set FMU state): {ok_calls:?}");
    // every Model Exchange call was made where it succeeds, not only refused
    for call in [5, 6, 7, 8, 9, 10, 11, 12] {
        assert!(ok_calls[call] > 0, "call #{call} never succeeded: {ok_calls:?}");
    }
    assert_eq!(ok_calls[13], 0, "fmi2DoStep on a Model Exchange instance never succeeds");
}
