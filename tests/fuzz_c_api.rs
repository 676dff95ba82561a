//! A property test of the C API, driven by a model of the FMI 2.0 Co-Simulation state
//! machine: seeded random call sequences over several instances, with hostile values (NaN,
//! ±inf, huge, zero and negative steps, misaligned communication points, truncated and
//! corrupted state blobs, stale, junk and foreign state handles). Checked on every call:
//!
//! * nothing crashes or hangs (every `fmi2DoStep` is bounded by `solver.max_steps`, which
//!   the generator sets to at most 3,000 so that a step of 1e300 s ends quickly);
//! * a call the state machine forbids returns `fmi2Error`; every status is one that the
//!   function may return, and the model's state follows the standard's transitions (error →
//!   `error`, a discarded step → `stepFailed`, `fmi2SetFMUstate` → the saved state);
//! * refusals the model can predict are refusals: a non-finite value set, a step that is not
//!   finite and positive, a communication point off the slave's time, a changed blob, a
//!   freed, junk or foreign state handle;
//! * after an `fmi2OK` step every Real output is finite;
//! * at the end, with every instance freed, the registry holds no instance and no state.
//!
//! The model's table is written here from the standard (FMI 2.0.4 §4.2.4, the table of the
//! calling sequence), not taken from the FMU. Cases and seed: `FUZZ_CASES` (default 500) and
//! `FUZZ_SEED` (default 1); `scripts/fuzz --cases N` runs longer.
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

use std::ptr::null_mut;

use electric_ship::fmi::types::*;
use electric_ship::fmi::variables::{Causality, Kind, VARIABLES};
use electric_ship::fmi::*;

mod common;

use common::fuzz::{add_tally, assert_reached, case_seed, cases_and_seed, count_status, hostile, junk_address, CaseGuard, Rng, Tally};

/// The states of the model (FMI 2.0.4 §4.2.4; the asynchronous ones never occur).
#[derive(Clone, Copy, Debug, PartialEq)]
enum S {
    Instantiated,
    Init,
    Complete,
    Failed,
    Terminated,
    Error,
}

/// The calls the fuzzer makes.
#[derive(Clone, Copy, Debug, PartialEq)]
enum F {
    SetDebugLogging,
    Setup,
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    GetReal,
    SetReal,
    SetInteger,
    DoStep,
    GetStatus,
    GetRealStatus,
    GetState,
    SetState,
    FreeState,
    Serialize,
    Deserialize,
}

const ALL_F: [F; 17] = [
    F::SetDebugLogging,
    F::Setup,
    F::EnterInit,
    F::ExitInit,
    F::Terminate,
    F::Reset,
    F::GetReal,
    F::SetReal,
    F::SetInteger,
    F::DoStep,
    F::GetStatus,
    F::GetRealStatus,
    F::GetState,
    F::SetState,
    F::FreeState,
    F::Serialize,
    F::Deserialize,
];

/// May `f` be called in `s`? The standard's table for Co-Simulation.
fn legal(f: F, s: S) -> bool {
    use S::*;
    let initialized = matches!(s, Complete | Failed | Terminated);
    match f {
        F::SetDebugLogging => true,
        F::Setup | F::EnterInit => s == Instantiated,
        F::ExitInit => s == Init,
        F::Terminate => matches!(s, Complete | Failed),
        F::Reset | F::GetState | F::SetState | F::FreeState | F::Serialize | F::Deserialize => true,
        F::GetReal => s == Init || initialized || s == Error,
        F::SetReal | F::SetInteger => matches!(s, Instantiated | Init | Complete),
        F::DoStep => s == Complete,
        F::GetStatus | F::GetRealStatus => initialized,
    }
}

const OK: fmi2Status = 0;
const WARNING: fmi2Status = 1;
const DISCARD: fmi2Status = 2;
const ERROR: fmi2Status = 3;

/// An FMU state the fuzzer holds: its handle, the instance that made it, the model state it
/// saved and whether it was freed.
#[derive(Clone, Copy)]
struct Held {
    handle: fmi2FMUstate,
    owner: usize,
    saved: S,
    saved_time: f64,
    freed: bool,
}

struct Inst {
    c: fmi2Component,
    s: S,
    t: f64,
    /// `fmi2SetupExperiment` defined a stop time.
    stop: Option<f64>,
}

struct World {
    rng: Rng,
    insts: Vec<Inst>,
    held: Vec<Held>,
    blobs: Vec<(Vec<u8>, S, f64)>,
    outputs: Vec<u32>,
    inputs: Vec<u32>,
    calls: u64,
    /// Calls by function and status.
    tally: Tally,
}

impl World {
    fn new(seed: u64) -> World {
        let real = |c: Causality| {
            VARIABLES.iter().filter(move |v| v.causality == c && v.kind() == Kind::Real).map(|v| v.vr).collect()
        };
        World { rng: Rng(seed), insts: Vec::new(), held: Vec::new(), blobs: Vec::new(), outputs: real(Causality::Output), inputs: real(Causality::Input), calls: 0, tally: Default::default() }
    }

    fn instantiate(&mut self) {
        let name = format!("fuzz{}", self.insts.len());
        let name = std::ffi::CString::new(name).unwrap();
        let g = std::ffi::CString::new(guid()).unwrap();
        // No callbacks: the fuzzer checks statuses; logging is covered by tests/c_api.rs.
        let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, g.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0) };
        assert!(!c.is_null());
        self.bound_work(c);
        self.insts.push(Inst { c, s: S::Instantiated, t: 0.0, stop: None });
    }

    /// Sets the work bound of one step, small enough that a step of 1e300 s ends at once.
    fn bound_work(&mut self, c: fmi2Component) {
        let max = 1 + self.rng.below(3000) as i32;
        let vr = electric_ship::fmi::variables::find_by_name("solver.max_steps").unwrap().vr;
        assert_eq!(unsafe { fmi2SetInteger(c, &vr, 1, &max) }, OK);
    }

    /// Applies the standard's transition for status `st` of a legal call `f` that did not
    /// succeed; returns true if it handled it.
    fn on_failure(&mut self, i: usize, f: F, st: fmi2Status) -> bool {
        match st {
            ERROR => {
                self.insts[i].s = S::Error;
                true
            }
            DISCARD if f == F::DoStep => {
                self.insts[i].s = S::Failed;
                let mut t = f64::NAN;
                assert_eq!(unsafe { fmi2GetRealStatus(self.insts[i].c, 2, &mut t) }, OK);
                self.insts[i].t = t;
                true
            }
            _ => false,
        }
    }

    fn check_outputs(&mut self, i: usize) {
        let mut out = vec![0.0; self.outputs.len()];
        let st = unsafe { fmi2GetReal(self.insts[i].c, self.outputs.as_ptr(), self.outputs.len(), out.as_mut_ptr()) };
        assert_eq!(st, OK, "outputs after an OK step");
        for (v, x) in self.outputs.iter().zip(&out) {
            assert!(x.is_finite(), "output vr {v} = {x} after an OK step at t = {}", self.insts[i].t);
        }
    }

    /// A state handle to use: a live one, a freed one, one of another instance or junk.
    fn some_state(&mut self, i: usize) -> (fmi2FMUstate, bool) {
        let r = self.rng.below(10);
        if r < 6 && !self.held.is_empty() {
            let h = self.held[self.rng.below(self.held.len())];
            return (h.handle, !h.freed && h.owner == i);
        }
        if r < 8 {
            return (junk_address(&mut self.rng) as fmi2FMUstate, false);
        }
        (null_mut(), false)
    }

    fn step(&mut self) {
        let i = self.rng.below(self.insts.len());
        // Mostly the calls of a running slave; an instance in error is often reset and
        // initialized again, so that the sequences go on stepping.
        if matches!(self.insts[i].s, S::Error | S::Terminated) && self.rng.chance(0.5) {
            self.recover(i);
        }
        let f = if self.rng.chance(0.6) {
            self.rng.pick(&[F::DoStep, F::DoStep, F::DoStep, F::SetReal, F::GetState, F::SetState, F::Serialize, F::Deserialize])
        } else {
            self.rng.pick(&ALL_F)
        };
        let before = self.insts[i].s;
        let st = self.call(i, f);
        self.calls += 1;
        count_status(&mut self.tally, "fmi2", &format!("{f:?}"), st);
        if !legal(f, before) {
            assert_eq!(st, ERROR, "{f:?} in state {before:?} must be refused");
            self.insts[i].s = S::Error;
            return;
        }
        let allowed: &[fmi2Status] = match f {
            F::DoStep => &[OK, WARNING, DISCARD, ERROR], // WARNING: an empty step (h below the resolution of t)
            F::SetDebugLogging => &[OK, WARNING, ERROR],
            _ => &[OK, ERROR],
        };
        assert!(allowed.contains(&st), "{f:?} in {before:?}: status {st}");
    }

    /// Makes call `f` on instance `i` with generated arguments; checks what the model can
    /// predict and applies the transition. Returns the status.
    fn call(&mut self, i: usize, f: F) -> fmi2Status {
        let c = self.insts[i].c;
        let legal_now = legal(f, self.insts[i].s);
        let st = match f {
            F::SetDebugLogging => {
                let cats = [c"logEvents".as_ptr(), c"logFmiCalls".as_ptr(), c"logAll".as_ptr()];
                let n = self.rng.below(4);
                unsafe { fmi2SetDebugLogging(c, self.rng.below(2) as i32, n, cats.as_ptr()) }
            }
            F::Setup => {
                let tol = if self.rng.chance(0.5) { self.rng.pick(&[1e-6, 1e-3, 0.0, -1.0, f64::NAN, 2.0]) } else { 1e-6 };
                let stop = self.rng.pick(&[10.0, 1.0, f64::NAN, -1.0, 1e300]);
                let stop_defined = self.rng.chance(0.3);
                let st = unsafe { fmi2SetupExperiment(c, self.rng.below(2) as i32, tol, 0.0, stop_defined as i32, stop) };
                if st == OK {
                    self.insts[i].stop = stop_defined.then_some(stop);
                }
                st
            }
            F::EnterInit => unsafe { fmi2EnterInitializationMode(c) },
            F::ExitInit => unsafe { fmi2ExitInitializationMode(c) },
            F::Terminate => unsafe { fmi2Terminate(c) },
            F::Reset => {
                let st = unsafe { fmi2Reset(c) };
                if st == OK {
                    // the defaults are back, the work bound too: keep steps of 1e300 s short
                    self.bound_work(c);
                }
                st
            }
            F::GetReal => {
                let mut x = [0.0; 2];
                let vrs = [self.rng.pick(&self.outputs), self.rng.pick(&[0u32, 7, 999_999, self.outputs[0]])];
                unsafe { fmi2GetReal(c, vrs.as_ptr(), 2, x.as_mut_ptr()) }
            }
            F::SetReal => {
                let vr = self.rng.pick(&self.inputs);
                let x = if self.rng.chance(0.5) { hostile(&mut self.rng) } else { 0.1 * self.rng.below(10) as f64 };
                let st = unsafe { fmi2SetReal(c, &vr, 1, &x) };
                if legal_now && !x.is_finite() {
                    assert_eq!(st, ERROR, "a non-finite input {x} must be refused");
                }
                st
            }
            F::SetInteger => {
                let vr = electric_ship::fmi::variables::find_by_name("solver.max_steps").unwrap().vr;
                let x = self.rng.pick(&[0, -5, 1, 50, 3000, i32::MIN]);
                let st = unsafe { fmi2SetInteger(c, &vr, 1, &x) };
                if legal_now && x < 1 {
                    assert_eq!(st, ERROR, "solver.max_steps = {x} must be refused");
                }
                st
            }
            F::DoStep => return self.do_step(i),
            F::GetStatus => {
                let mut v = -1;
                unsafe { fmi2GetStatus(c, 0, &mut v) }
            }
            F::GetRealStatus => {
                let mut v = f64::NAN;
                let st = unsafe { fmi2GetRealStatus(c, 2, &mut v) };
                if st == OK {
                    assert!((v - self.insts[i].t).abs() <= 1e-9 * v.abs().max(1.0), "last successful time {v} vs {}", self.insts[i].t);
                }
                st
            }
            F::GetState => {
                let mut h = null_mut();
                let st = unsafe { fmi2GetFMUstate(c, &mut h) };
                if st == OK {
                    self.held.push(Held { handle: h, owner: i, saved: self.insts[i].s, saved_time: self.insts[i].t, freed: false });
                } else {
                    assert!(h.is_null());
                }
                st
            }
            F::SetState => {
                let (h, valid) = self.some_state(i);
                let st = unsafe { fmi2SetFMUstate(c, h) };
                if legal_now {
                    assert_eq!(st == OK, valid, "fmi2SetFMUstate of a {} handle: {st}", if valid { "valid" } else { "bad" });
                }
                if st == OK {
                    let held = self.held.iter().find(|x| x.handle == h).copied().unwrap();
                    self.insts[i].s = held.saved;
                    self.insts[i].t = held.saved_time;
                    return st;
                }
                st
            }
            F::FreeState => {
                let (mut h, valid) = self.some_state(i);
                let orig = h;
                let st = unsafe { fmi2FreeFMUstate(c, &mut h) };
                if legal_now {
                    assert_eq!(st == OK, valid || orig.is_null(), "fmi2FreeFMUstate: {st}");
                }
                if st == OK {
                    assert!(h.is_null());
                    if let Some(x) = self.held.iter_mut().find(|x| x.handle == orig) {
                        x.freed = true;
                    }
                }
                st
            }
            F::Serialize => return self.serialize(i),
            F::Deserialize => return self.deserialize(i),
        };
        self.transition(i, f, st);
        st
    }

    fn transition(&mut self, i: usize, f: F, st: fmi2Status) {
        if !legal(f, self.insts[i].s) {
            return;
        }
        if self.on_failure(i, f, st) {
            return;
        }
        let s = &mut self.insts[i];
        s.s = match (f, s.s) {
            (F::EnterInit, _) => S::Init,
            (F::ExitInit, _) => {
                s.t = 0.0;
                S::Complete
            }
            (F::Terminate, _) => S::Terminated,
            (F::Reset, _) => {
                s.t = 0.0;
                s.stop = None;
                S::Instantiated
            }
            (_, other) => other,
        };
    }

    fn do_step(&mut self, i: usize) -> fmi2Status {
        let t = self.insts[i].t;
        let legal_now = legal(F::DoStep, self.insts[i].s);
        let point = match self.rng.below(8) {
            0 => t + 0.5,
            1 => hostile(&mut self.rng),
            2 => t * (1.0 + 1e-12) + 1e-13,
            _ => t,
        };
        let h = if self.rng.chance(0.3) { hostile(&mut self.rng) } else { self.rng.pick(&[0.1, 0.05, 0.5, 1.0, 2.0]) };
        let st = unsafe { fmi2DoStep(self.insts[i].c, point, h, 1) };
        if !legal_now {
            return st;
        }
        let aligned = point.is_finite() && (point - t).abs() <= 1e-9 * t.abs().max(1.0);
        if !(aligned && h.is_finite() && h > 0.0) {
            assert_eq!(st, ERROR, "fmi2DoStep({point}, {h}) at t = {t} must be refused");
        }
        if let Some(stop) = self.insts[i].stop {
            if t + h > stop * (1.0 + 1e-9) + 1e-9 {
                assert_eq!(st, ERROR, "a step beyond stopTime {stop} must be refused");
            }
        }
        if st == WARNING {
            // only an empty step warns (external grid off): h below the resolution of t
            let mut t_new = f64::NAN;
            assert_eq!(unsafe { fmi2GetRealStatus(self.insts[i].c, 2, &mut t_new) }, OK);
            assert!(t + h == t && t_new == t, "a warning from fmi2DoStep({point}, {h}) at t = {t} -> {t_new}");
            return st;
        }
        if st == OK {
            let mut t_new = f64::NAN;
            assert_eq!(unsafe { fmi2GetRealStatus(self.insts[i].c, 2, &mut t_new) }, OK);
            assert!((t_new - (t + h)).abs() <= 1e-9 * t_new.abs().max(1.0), "t {t} + h {h} -> {t_new}");
            self.insts[i].t = t_new;
            self.check_outputs(i);
            return st;
        }
        self.on_failure(i, F::DoStep, st);
        st
    }

    fn serialize(&mut self, i: usize) -> fmi2Status {
        let c = self.insts[i].c;
        let legal_now = legal(F::Serialize, self.insts[i].s);
        let (h, valid) = self.some_state(i);
        let mut n = 0usize;
        let st = unsafe { fmi2SerializedFMUstateSize(c, h, &mut n) };
        if legal_now {
            assert_eq!(st == OK, valid, "fmi2SerializedFMUstateSize: {st}");
        }
        if st != OK {
            self.transition(i, F::Serialize, st);
            return st;
        }
        let extra = self.rng.pick(&[0usize, 0, 7]);
        let short = self.rng.chance(0.1);
        let mut buf = vec![0u8; n + extra];
        let size = if short { n - 1 } else { n + extra };
        let st = unsafe { fmi2SerializeFMUstate(c, h, buf.as_mut_ptr() as *mut fmi2Byte, size) };
        assert_eq!(st == OK, !short, "fmi2SerializeFMUstate with size {size} of {n}: {st}");
        if st == OK {
            let held = self.held.iter().find(|x| x.handle == h).copied().unwrap();
            buf.truncate(n);
            self.blobs.push((buf, held.saved, held.saved_time));
        }
        self.transition(i, F::Serialize, st);
        st
    }

    fn deserialize(&mut self, i: usize) -> fmi2Status {
        let c = self.insts[i].c;
        let legal_now = legal(F::Deserialize, self.insts[i].s);
        if self.blobs.is_empty() {
            let st = unsafe { fmi2DeSerializeFMUstate(c, std::ptr::null(), 0, &mut null_mut()) };
            self.transition(i, F::Deserialize, st);
            return st;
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
        let st = unsafe { fmi2DeSerializeFMUstate(c, b.as_ptr() as *const fmi2Byte, b.len(), &mut h) };
        if legal_now {
            assert_eq!(st == OK, intact, "fmi2DeSerializeFMUstate of a {} blob: {st}", if intact { "intact" } else { "changed" });
        }
        if st == OK {
            self.held.push(Held { handle: h, owner: i, saved, saved_time, freed: false });
        } else {
            assert!(h.is_null());
        }
        self.transition(i, F::Deserialize, st);
        st
    }

    /// fmi2Reset, then initialization (all legal: each must succeed).
    fn recover(&mut self, i: usize) {
        let c = self.insts[i].c;
        assert_eq!(unsafe { fmi2Reset(c) }, OK);
        self.bound_work(c);
        assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(c) }, OK);
        let s = &mut self.insts[i];
        (s.s, s.t, s.stop) = (S::Complete, 0.0, None);
    }

    fn free_all(&mut self) {
        for inst in self.insts.drain(..) {
            fmi2FreeInstance(inst.c);
        }
    }
}

#[test]
fn random_call_sequences_follow_the_state_machine() {
    let (cases, seed) = cases_and_seed(500);
    let mut calls = 0;
    let mut tally = Tally::new();
    for case in 0..cases {
        let _guard = CaseGuard { label: "fuzz", seed, case };
        let mut w = World::new(case_seed(seed, case));
        let n_inst = 1 + w.rng.below(3);
        for _ in 0..n_inst {
            w.instantiate();
        }
        // Bias towards a running slave: most cases start initialized.
        for i in 0..n_inst {
            if w.rng.chance(0.7) {
                assert_eq!(unsafe { fmi2EnterInitializationMode(w.insts[i].c) }, OK);
                assert_eq!(unsafe { fmi2ExitInitializationMode(w.insts[i].c) }, OK);
                w.insts[i].s = S::Complete;
            }
        }
        let n_calls = 20 + w.rng.below(40);
        for _ in 0..n_calls {
            w.step();
        }
        // Sometimes leave states unfreed: fmi2FreeInstance frees them.
        calls += w.calls;
        add_tally(&mut tally, &w.tally);
        w.free_all();
    }
    eprintln!("fuzz: calls by (function, status): {tally:?}");
    // The sequences reached what they are meant to test (with the default cases or more).
    if cases >= 200 {
        assert_reached(
            &tally,
            &[("DoStep", OK), ("DoStep", DISCARD), ("DoStep", ERROR), ("SetState", OK), ("SetState", ERROR),
            ("Deserialize", OK), ("Deserialize", ERROR), ("FreeState", OK), ("Serialize", OK), ("SetDebugLogging", WARNING)],
        );
    }
    assert_eq!(electric_ship::fmi::registry::live_counts(), (0, 0), "instances or states left after the frees");
    eprintln!("fuzz: {cases} cases, {calls} calls, seed {seed}: all statuses legal");
}
