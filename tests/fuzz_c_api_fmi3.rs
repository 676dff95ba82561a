//! A property test of the FMI 3.0 C API (`src/fmi3/`), the counterpart of
//! `tests/fuzz_c_api.rs` for the fmi3* functions: seeded random call sequences over several
//! instances with hostile values (NaN, ±inf, huge, zero and negative steps, misaligned
//! communication points, wrong `nValues`, the independent variable set, Boolean bytes other
//! than 0 and 1, truncated and corrupted state blobs, stale, junk and foreign state handles,
//! functions the FMU does not provide). Checked on every call:
//!
//! * nothing crashes or hangs (`solver.max_steps` is set to at most 3,000, so that a step of
//!   1e300 s ends quickly);
//! * a call the state machine forbids returns `fmi3Error`; every status is one the function
//!   may return, and the model's state follows FMI 3.0's transitions (error → `error`, a
//!   discarded step leaves the instance in Step Mode at the time before the call,
//!   `fmi3SetFMUState` → the saved state);
//! * refusals the model can predict are refusals: a non-finite value set, `nValues` other
//!   than `nValueReferences`, a set of `time`, a Boolean byte of 2, a step that is not finite
//!   and positive, a communication point off the instance's time, a changed blob, a bad state
//!   handle, every function not provided;
//! * after an fmi3OK step `lastSuccessfulTime` is the end of the step, `time` reads it, the
//!   other out-arguments are false and every Float64 output is finite;
//! * at the end, with every instance freed, the registry holds no instance and no state.
//!
//! The model's table is written here from the standard (FMI 3.0.2 §4.2, Co-Simulation
//! without Event Mode), not taken from the FMU. Cases and seed: `FUZZ_CASES` (default 300)
//! and `FUZZ_SEED` (default 1); `scripts/fuzz --cases N` runs this test and the FMI 2.0 one.
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

use std::ptr::null_mut;

use electric_ship::fmi::guid;
use electric_ship::fmi::variables::{find_by_name, Causality, Kind, VARIABLES};
use electric_ship::fmi3::types::*;
use electric_ship::fmi3::*;

mod common;

use common::fuzz::{add_tally, assert_reached, case_seed, cases_and_seed, count_status, hostile, junk_address, CaseGuard, Rng, Tally};

/// The states of the model (FMI 3.0.2 Co-Simulation without Event Mode).
#[derive(Clone, Copy, Debug, PartialEq)]
enum S {
    Instantiated,
    Init,
    Step,
    Terminated,
    Error,
}

/// The calls the fuzzer makes.
#[derive(Clone, Copy, Debug, PartialEq)]
enum F {
    SetDebugLogging,
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    GetFloat64,
    SetFloat64,
    SetInt32,
    SetBoolean,
    DoStep,
    GetState,
    SetState,
    FreeState,
    Serialize,
    Deserialize,
    NotProvided,
}

const ALL_F: [F; 16] = [
    F::SetDebugLogging,
    F::EnterInit,
    F::ExitInit,
    F::Terminate,
    F::Reset,
    F::GetFloat64,
    F::SetFloat64,
    F::SetInt32,
    F::SetBoolean,
    F::DoStep,
    F::GetState,
    F::SetState,
    F::FreeState,
    F::Serialize,
    F::Deserialize,
    F::NotProvided,
];

/// May `f` be called in `s`? FMI 3.0's Co-Simulation table (getters also in `error`, as the
/// FMU documents).
fn legal(f: F, s: S) -> bool {
    use S::*;
    match f {
        F::SetDebugLogging | F::Reset | F::GetState | F::SetState | F::FreeState | F::Serialize | F::Deserialize => true,
        F::NotProvided => true,
        F::EnterInit => s == Instantiated,
        F::ExitInit => s == Init,
        F::Terminate | F::DoStep => s == Step,
        F::GetFloat64 => true,
        F::SetFloat64 | F::SetInt32 | F::SetBoolean => matches!(s, Instantiated | Init | Step),
    }
}

const OK: fmi3Status = 0;
const WARNING: fmi3Status = 1;
const DISCARD: fmi3Status = 2;
const ERROR: fmi3Status = 3;

/// An FMU state the fuzzer holds: its handle, the instance that made it, the model state it
/// saved and whether it was freed.
#[derive(Clone, Copy)]
struct Held {
    handle: fmi3FMUState,
    owner: usize,
    saved: S,
    saved_time: f64,
    freed: bool,
}

struct Inst {
    c: fmi3Instance,
    s: S,
    t: f64,
    /// `fmi3EnterInitializationMode` defined a stop time.
    stop: Option<f64>,
}

struct World {
    rng: Rng,
    insts: Vec<Inst>,
    held: Vec<Held>,
    blobs: Vec<(Vec<u8>, S, f64)>,
    outputs: Vec<u32>,
    inputs: Vec<u32>,
    booleans: Vec<u32>,
    calls: u64,
    /// Calls by function and status.
    tally: Tally,
}

fn max_steps_vr() -> u32 {
    find_by_name("solver.max_steps").map(|v| v.vr).unwrap_or(u32::MAX)
}

/// A function not provided, called with null arguments (each refuses before reading any).
unsafe fn call_not_provided(c: fmi3Instance, k: usize) -> fmi3Status {
    use std::ptr::null;
    fn n<T>() -> *mut T {
        null_mut()
    }
    unsafe {
        match k % 8 {
            0 => fmi3EnterEventMode(c),
            1 => fmi3SetTime(c, 1.0),
            2 => fmi3GetDirectionalDerivative(c, null(), 0, null(), 0, null(), 0, n(), 0),
            3 => fmi3UpdateDiscreteStates(c, n(), n(), n(), n(), n(), n()),
            4 => fmi3EnterStepMode(c),
            5 => fmi3GetNumberOfContinuousStates(c, n()),
            6 => fmi3EnterConfigurationMode(c),
            _ => fmi3GetOutputDerivatives(c, null(), 0, null(), n(), 0),
        }
    }
}

impl World {
    fn new(seed: u64) -> World {
        let of = |c: Causality, k: Kind| VARIABLES.iter().filter(|v| v.causality == c && v.kind() == k).map(|v| v.vr).collect();
        World {
            rng: Rng(seed),
            insts: Vec::new(),
            held: Vec::new(),
            blobs: Vec::new(),
            outputs: of(Causality::Output, Kind::Real),
            inputs: of(Causality::Input, Kind::Real),
            booleans: of(Causality::Input, Kind::Boolean),
            calls: 0,
            tally: Default::default(),
        }
    }

    fn instantiate(&mut self) {
        let name = std::ffi::CString::new(format!("fuzz{}", self.insts.len())).unwrap();
        let token = std::ffi::CString::new(guid()).unwrap();
        // No logger: the fuzzer checks statuses; the messages are tests/python/test_fmi3.py's.
        let c = unsafe {
            fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), std::ptr::null(), 0, 0, 0, 0, std::ptr::null(), 0, null_mut(), None, None)
        };
        assert!(!c.is_null());
        self.bound_work(c);
        self.insts.push(Inst { c, s: S::Instantiated, t: 0.0, stop: None });
    }

    /// Sets the work bound of one step, small enough that a step of 1e300 s ends at once.
    fn bound_work(&mut self, c: fmi3Instance) {
        let max = 1 + self.rng.below(3000) as i32;
        assert_eq!(unsafe { fmi3SetInt32(c, &max_steps_vr(), 1, &max, 1) }, OK);
    }

    /// The instance time as `time` (value reference 0) reads it.
    fn time_of(&self, i: usize) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { fmi3GetFloat64(self.insts[i].c, &TIME_VR, 1, &mut t, 1) }, OK);
        t
    }

    fn check_outputs(&mut self, i: usize) {
        let mut out = vec![0.0; self.outputs.len()];
        let n = self.outputs.len();
        let st = unsafe { fmi3GetFloat64(self.insts[i].c, self.outputs.as_ptr(), n, out.as_mut_ptr(), n) };
        assert_eq!(st, OK, "outputs after an OK step");
        for (v, x) in self.outputs.iter().zip(&out) {
            assert!(x.is_finite(), "output vr {v} = {x} after an OK step at t = {}", self.insts[i].t);
        }
    }

    /// A state handle to use: a live one, a freed one, one of another instance or junk.
    fn some_state(&mut self, i: usize) -> (fmi3FMUState, bool) {
        let r = self.rng.below(10);
        if r < 6 && !self.held.is_empty() {
            let h = self.held[self.rng.below(self.held.len())];
            return (h.handle, !h.freed && h.owner == i);
        }
        if r < 8 {
            return (junk_address(&mut self.rng) as fmi3FMUState, false);
        }
        (null_mut(), false)
    }

    fn step(&mut self) {
        let i = self.rng.below(self.insts.len());
        if matches!(self.insts[i].s, S::Error | S::Terminated) && self.rng.chance(0.5) {
            self.recover(i);
        }
        let f = if self.rng.chance(0.6) {
            self.rng.pick(&[F::DoStep, F::DoStep, F::DoStep, F::SetFloat64, F::GetState, F::SetState, F::Serialize, F::Deserialize])
        } else {
            self.rng.pick(&ALL_F)
        };
        let before = self.insts[i].s;
        let st = self.call(i, f);
        self.calls += 1;
        count_status(&mut self.tally, "fmi3", &format!("{f:?}"), st);
        if !legal(f, before) {
            assert_eq!(st, ERROR, "{f:?} in state {before:?} must be refused");
            self.insts[i].s = S::Error;
            return;
        }
        let allowed: &[fmi3Status] = match f {
            F::DoStep => &[OK, WARNING, DISCARD, ERROR], // WARNING: an empty step (h below the resolution of t)
            F::SetDebugLogging => &[OK, WARNING, ERROR],
            F::NotProvided => &[ERROR],
            _ => &[OK, ERROR],
        };
        assert!(allowed.contains(&st), "{f:?} in {before:?}: status {st}");
        if st == ERROR {
            self.insts[i].s = S::Error;
        }
    }

    /// Makes call `f` on instance `i` with generated arguments; checks what the model can
    /// predict and applies the transition. Returns the status.
    fn call(&mut self, i: usize, f: F) -> fmi3Status {
        let c = self.insts[i].c;
        let legal_now = legal(f, self.insts[i].s);
        let st = match f {
            F::SetDebugLogging => {
                let cats = [c"logEvents".as_ptr(), c"logFmiCalls".as_ptr(), c"logAll".as_ptr()];
                let n = self.rng.below(4);
                unsafe { fmi3SetDebugLogging(c, self.rng.below(2) as u8, n, cats.as_ptr()) }
            }
            F::EnterInit => {
                let tol = if self.rng.chance(0.5) { self.rng.pick(&[1e-6, 1e-3, 0.0, -1.0, f64::NAN, 2.0]) } else { 1e-6 };
                let stop = self.rng.pick(&[10.0, 1.0, f64::NAN, -1.0, 1e300]);
                let stop_defined = self.rng.chance(0.3);
                let st = unsafe { fmi3EnterInitializationMode(c, self.rng.below(2) as u8, tol, 0.0, stop_defined as u8, stop) };
                if st == OK {
                    self.insts[i].stop = stop_defined.then_some(stop);
                }
                st
            }
            F::ExitInit => unsafe { fmi3ExitInitializationMode(c) },
            F::Terminate => unsafe { fmi3Terminate(c) },
            F::Reset => {
                let st = unsafe { fmi3Reset(c) };
                if st == OK {
                    self.bound_work(c);
                }
                st
            }
            F::GetFloat64 => {
                let mut x = [0.0; 2];
                let vrs = [self.rng.pick(&self.outputs), self.rng.pick(&[TIME_VR, 7, 999_999, self.outputs[0]])];
                let n_values = self.rng.pick(&[2usize, 2, 2, 1]);
                let st = unsafe { fmi3GetFloat64(c, vrs.as_ptr(), 2, x.as_mut_ptr(), n_values) };
                if legal_now && n_values != 2 {
                    assert_eq!(st, ERROR, "nValues {n_values} for 2 value references must be refused");
                }
                st
            }
            F::SetFloat64 => {
                let vr = if self.rng.chance(0.1) { TIME_VR } else { self.rng.pick(&self.inputs) };
                let x = if self.rng.chance(0.5) { hostile(&mut self.rng) } else { 0.1 * self.rng.below(10) as f64 };
                let st = unsafe { fmi3SetFloat64(c, &vr, 1, &x, 1) };
                if legal_now && (!x.is_finite() || vr == TIME_VR) {
                    assert_eq!(st, ERROR, "setting vr {vr} to {x} must be refused");
                }
                st
            }
            F::SetInt32 => {
                let x = self.rng.pick(&[0, -5, 1, 50, 3000, i32::MIN]);
                let st = unsafe { fmi3SetInt32(c, &max_steps_vr(), 1, &x, 1) };
                if legal_now && x < 1 {
                    assert_eq!(st, ERROR, "solver.max_steps = {x} must be refused");
                }
                st
            }
            F::SetBoolean => {
                let vr = self.rng.pick(&self.booleans);
                let b = self.rng.pick(&[0u8, 0, 1, 2, 255]);
                let st = unsafe { fmi3SetBoolean(c, &vr, 1, &b, 1) };
                if legal_now && b > 1 {
                    assert_eq!(st, ERROR, "a Boolean byte {b} must be refused");
                }
                st
            }
            F::DoStep => return self.do_step(i),
            F::GetState => {
                let mut h = null_mut();
                let st = unsafe { fmi3GetFMUState(c, &mut h) };
                if st == OK {
                    self.held.push(Held { handle: h, owner: i, saved: self.insts[i].s, saved_time: self.insts[i].t, freed: false });
                } else {
                    assert!(h.is_null());
                }
                st
            }
            F::SetState => {
                let (h, valid) = self.some_state(i);
                let st = unsafe { fmi3SetFMUState(c, h) };
                if legal_now {
                    assert_eq!(st == OK, valid, "fmi3SetFMUState of a {} handle: {st}", if valid { "valid" } else { "bad" });
                }
                if st == OK {
                    let held = self.held.iter().find(|x| x.handle == h).copied().unwrap();
                    (self.insts[i].s, self.insts[i].t) = (held.saved, held.saved_time);
                    if held.saved != S::Instantiated {
                        assert_eq!(self.time_of(i), held.saved_time, "time after fmi3SetFMUState");
                    }
                }
                return st;
            }
            F::FreeState => {
                let (mut h, valid) = self.some_state(i);
                let orig = h;
                let st = unsafe { fmi3FreeFMUState(c, &mut h) };
                if legal_now {
                    assert_eq!(st == OK, valid || orig.is_null(), "fmi3FreeFMUState: {st}");
                }
                if st == OK {
                    assert!(h.is_null());
                    if let Some(x) = self.held.iter_mut().find(|x| x.handle == orig) {
                        x.freed = true;
                    }
                }
                return st;
            }
            F::Serialize => return self.serialize(i),
            F::Deserialize => return self.deserialize(i),
            F::NotProvided => {
                let k = self.rng.below(8);
                let st = unsafe { call_not_provided(c, k) };
                assert_eq!(st, ERROR, "function {k} not provided must be refused");
                st
            }
        };
        self.transition(i, f, st);
        st
    }

    fn transition(&mut self, i: usize, f: F, st: fmi3Status) {
        if !legal(f, self.insts[i].s) || st != OK {
            return;
        }
        let s = &mut self.insts[i];
        s.s = match f {
            F::EnterInit => S::Init,
            F::ExitInit => {
                s.t = 0.0;
                S::Step
            }
            F::Terminate => S::Terminated,
            F::Reset => {
                (s.t, s.stop) = (0.0, None);
                S::Instantiated
            }
            _ => s.s,
        };
    }

    fn do_step(&mut self, i: usize) -> fmi3Status {
        let t = self.insts[i].t;
        let legal_now = legal(F::DoStep, self.insts[i].s);
        let point = match self.rng.below(8) {
            0 => t + 0.5,
            1 => hostile(&mut self.rng),
            2 => t * (1.0 + 1e-12) + 1e-13,
            _ => t,
        };
        let h = if self.rng.chance(0.3) { hostile(&mut self.rng) } else { self.rng.pick(&[0.1, 0.05, 0.5, 1.0, 2.0]) };
        let (mut event, mut terminate, mut early, mut last) = (7u8, 7u8, 7u8, f64::NAN);
        let st = unsafe { fmi3DoStep(self.insts[i].c, point, h, 1, &mut event, &mut terminate, &mut early, &mut last) };
        if !legal_now {
            return st;
        }
        let aligned = point.is_finite() && (point - t).abs() <= 1e-9 * t.abs().max(1.0);
        if !(aligned && h.is_finite() && h > 0.0) {
            assert_eq!(st, ERROR, "fmi3DoStep({point}, {h}) at t = {t} must be refused");
        }
        if let Some(stop) = self.insts[i].stop {
            if t + h > stop * (1.0 + 1e-9) + 1e-9 {
                assert_eq!(st, ERROR, "a step beyond stopTime {stop} must be refused");
            }
        }
        match st {
            OK | WARNING => {
                assert_eq!((event, terminate, early), (0, 0, 0), "out-arguments of an fmi3DoStep that returned {st}");
                let expected = if st == WARNING { t } else { t + h };
                assert!(st == OK || t + h == t, "a warning from fmi3DoStep({point}, {h}) at t = {t}");
                assert!((last - expected).abs() <= 1e-9 * last.abs().max(1.0), "t {t} + h {h} -> lastSuccessfulTime {last}");
                assert_eq!(self.time_of(i), last, "time reads lastSuccessfulTime");
                self.insts[i].t = last;
                if st == OK {
                    self.check_outputs(i);
                }
            }
            DISCARD => assert_eq!(self.time_of(i), t, "a discarded step is undone: the time before the call"),
            _ => self.insts[i].s = S::Error,
        }
        st
    }

    fn serialize(&mut self, i: usize) -> fmi3Status {
        let c = self.insts[i].c;
        let legal_now = legal(F::Serialize, self.insts[i].s);
        let (h, valid) = self.some_state(i);
        let mut n = 0usize;
        let st = unsafe { fmi3SerializedFMUStateSize(c, h, &mut n) };
        if legal_now {
            assert_eq!(st == OK, valid, "fmi3SerializedFMUStateSize: {st}");
        }
        if st != OK {
            return st;
        }
        let extra = self.rng.pick(&[0usize, 0, 7]);
        let short = self.rng.chance(0.1);
        let mut buf = vec![0u8; n + extra];
        let size = if short { n - 1 } else { n + extra };
        let st = unsafe { fmi3SerializeFMUState(c, h, buf.as_mut_ptr(), size) };
        assert_eq!(st == OK, !short, "fmi3SerializeFMUState with size {size} of {n}: {st}");
        if st == OK {
            let held = self.held.iter().find(|x| x.handle == h).copied().unwrap();
            buf.truncate(n);
            self.blobs.push((buf, held.saved, held.saved_time));
        }
        st
    }

    fn deserialize(&mut self, i: usize) -> fmi3Status {
        let c = self.insts[i].c;
        let legal_now = legal(F::Deserialize, self.insts[i].s);
        if self.blobs.is_empty() {
            return unsafe { fmi3DeserializeFMUState(c, std::ptr::null(), 0, &mut null_mut()) };
        }
        let (blob, saved, saved_time) = self.blobs[self.rng.below(self.blobs.len())].clone();
        let mut b = blob.clone();
        match self.rng.below(5) {
            0 => b.truncate(self.rng.below(b.len())),
            1 => {
                let k = self.rng.below(b.len() * 8);
                b[k / 8] ^= 1 << (k % 8);
            }
            2 => b.push(self.rng.below(256) as u8),
            _ => {}
        }
        let intact = b == blob;
        let mut h = null_mut();
        let st = unsafe { fmi3DeserializeFMUState(c, b.as_ptr(), b.len(), &mut h) };
        if legal_now {
            assert_eq!(st == OK, intact, "fmi3DeserializeFMUState of a {} blob: {st}", if intact { "intact" } else { "changed" });
        }
        if st == OK {
            self.held.push(Held { handle: h, owner: i, saved, saved_time, freed: false });
        } else {
            assert!(h.is_null());
        }
        st
    }

    /// fmi3Reset, then initialization (all legal: each must succeed).
    fn recover(&mut self, i: usize) {
        let c = self.insts[i].c;
        assert_eq!(unsafe { fmi3Reset(c) }, OK);
        self.bound_work(c);
        assert_eq!(unsafe { fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, OK);
        let s = &mut self.insts[i];
        (s.s, s.t, s.stop) = (S::Step, 0.0, None);
    }

    fn free_all(&mut self) {
        for inst in self.insts.drain(..) {
            fmi3FreeInstance(inst.c);
        }
    }
}

#[test]
fn random_fmi3_call_sequences_follow_the_state_machine() {
    let (cases, seed) = cases_and_seed(300);
    let mut calls = 0;
    let mut tally = Tally::new();
    for case in 0..cases {
        let _guard = CaseGuard { label: "fuzz (FMI 3.0)", seed, case };
        let mut w = World::new(case_seed(seed, case));
        let n_inst = 1 + w.rng.below(3);
        for _ in 0..n_inst {
            w.instantiate();
        }
        // Bias towards a running instance: most cases start in Step Mode.
        for i in 0..n_inst {
            if w.rng.chance(0.7) {
                assert_eq!(unsafe { fmi3EnterInitializationMode(w.insts[i].c, 0, 0.0, 0.0, 0, 0.0) }, OK);
                assert_eq!(unsafe { fmi3ExitInitializationMode(w.insts[i].c) }, OK);
                w.insts[i].s = S::Step;
            }
        }
        let n_calls = 20 + w.rng.below(40);
        for _ in 0..n_calls {
            w.step();
        }
        // Sometimes states are left unfreed: fmi3FreeInstance frees them.
        calls += w.calls;
        add_tally(&mut tally, &w.tally);
        w.free_all();
    }
    eprintln!("fuzz (FMI 3.0): calls by (function, status): {tally:?}");
    if cases >= 200 {
        assert_reached(
            &tally,
            &[("DoStep", OK), ("DoStep", DISCARD), ("DoStep", ERROR), ("SetState", OK), ("SetState", ERROR),
            ("Deserialize", OK), ("Deserialize", ERROR), ("FreeState", OK), ("Serialize", OK), ("SetDebugLogging", WARNING),
            ("SetBoolean", ERROR), ("GetFloat64", OK), ("NotProvided", ERROR)],
        );
    }
    assert_eq!(electric_ship::fmi::registry::live_counts(), (0, 0), "instances or states left after the frees");
    eprintln!("fuzz (FMI 3.0): {cases} cases, {calls} calls, seed {seed}: all statuses legal");
}
