//! The calculated parameters `effective.*` (the hull coefficients in use, docs/mmg.md §5)
//! through the exported FMI 2.0 C functions, as a host reads them (the harness:
//! tests/common/mod.rs): they are evaluated once per change of the parameters they depend on
//! and stored (src/fmi/variables/effective.rs), so a set after a read must be seen by the next
//! read — checked against a fresh instance given the same sets — and a read must not evaluate
//! them again (counted by the test hook `hull_estimate::evaluations`). Compiled only on x86_64
//! Linux (the logger's calling convention).
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

use electric_ship::fmi::types::*;
use electric_ship::fmi::variables::{Kind, VARIABLES};
use electric_ship::fmi::*;
use electric_ship::model::ship::hull_estimate::evaluations;

mod common;
use common::*;

/// A value to set.
#[derive(Clone, Copy, Debug)]
enum V {
    R(f64),
    I(i32),
    B(bool),
}

fn set(f: &Fmu, name: &str, x: V) {
    let r = vr(name);
    ok(unsafe {
        match x {
            V::R(v) => fmi2SetReal(f.c, &r, 1, &v),
            V::I(v) => fmi2SetInteger(f.c, &r, 1, &v),
            V::B(v) => fmi2SetBoolean(f.c, &r, 1, &fmi2Boolean::from(v)),
        }
    });
}

fn effective_vrs() -> Vec<u32> {
    VARIABLES.iter().filter(|v| v.name.starts_with("effective.")).map(|v| v.vr).collect()
}

/// Every `effective.*` in one fmi2GetReal, as bits.
fn effective_bits(f: &Fmu) -> Vec<u64> {
    let vrs = effective_vrs();
    assert_eq!(vrs.len(), 38);
    let mut out = vec![f64::NAN; vrs.len()];
    ok(unsafe { fmi2GetReal(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) });
    out.iter().map(|x| x.to_bits()).collect()
}

/// An instance in initialization mode with `sets` applied.
fn in_initialization(name: &str, sets: &[(&str, V)]) -> Fmu {
    let f = Fmu::new(name);
    ok(f.setup(None));
    ok(unsafe { fmi2EnterInitializationMode(f.c) });
    for &(n, x) in sets {
        set(&f, n, x);
    }
    f
}

/// The sets of the tests, in order: each changes what the coefficients in use depend on.
const SETS: [(&str, V); 10] = [
    ("hull.estimate", V::B(true)),
    ("ship.B", V::R(14.0)),
    ("hull.C65", V::R(0.123)),
    ("mmg.m_y", V::R(0.2)),
    ("propulsionMotor.P_rated", V::R(2.0e6)),
    ("mmg.N_rrr", V::R(-0.0)),
    ("vessel.preset", V::I(1)), // KVLCC2, the user's B = 14 m kept: C_B = 3.4, refused, no estimate
    ("ship.B", V::R(58.0)),     // KVLCC2's beam: estimated again
    ("ship.v0", V::R(7.0)),
    ("hull.estimate", V::B(false)),
];

#[test]
fn a_set_after_a_read_is_seen_by_the_next_read() {
    let a = in_initialization("read-after-every-set", &[]);
    let mut before = effective_bits(&a);
    for k in 0..SETS.len() {
        set(&a, SETS[k].0, SETS[k].1);
        let read = effective_bits(&a);
        let fresh = in_initialization("fresh", &SETS[..=k]);
        assert_eq!(read, effective_bits(&fresh), "after setting {} (the sets {:?})", SETS[k].0, &SETS[..=k]);
        // the sets are chosen so that each changes a value in use: the comparison has teeth
        assert_ne!(read, before, "setting {} changed no effective.*", SETS[k].0);
        before = read;
    }
    // and through fmi2ExitInitializationMode
    let fresh = in_initialization("fresh", &SETS);
    for f in [&a, &fresh] {
        ok(unsafe { fmi2ExitInitializationMode(f.c) });
    }
    assert_eq!(effective_bits(&a), effective_bits(&fresh));
}

#[test]
fn a_restored_or_deserialized_state_reads_its_own_coefficients() {
    let a = in_initialization("state", &SETS[..1]);
    let saved = effective_bits(&a);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    ok(unsafe { fmi2GetFMUstate(a.c, &mut s) });
    set(&a, "ship.B", V::R(14.0));
    assert_ne!(effective_bits(&a), saved);
    ok(unsafe { fmi2SetFMUstate(a.c, s) });
    assert_eq!(effective_bits(&a), saved, "fmi2SetFMUstate");
    // serialized, and restored into an instance whose coefficients were read with other parameters
    let mut n = 0usize;
    ok(unsafe { fmi2SerializedFMUstateSize(a.c, s, &mut n) });
    let mut buf = vec![0u8; n];
    ok(unsafe { fmi2SerializeFMUstate(a.c, s, buf.as_mut_ptr() as *mut fmi2Byte, n) });
    ok(unsafe { fmi2FreeFMUstate(a.c, &mut s) });
    let b = in_initialization("other", &SETS[..2]);
    assert_ne!(effective_bits(&b), saved);
    let mut t: fmi2FMUstate = std::ptr::null_mut();
    ok(unsafe { fmi2DeSerializeFMUstate(b.c, buf.as_ptr() as *const fmi2Byte, n, &mut t) });
    ok(unsafe { fmi2SetFMUstate(b.c, t) });
    assert_eq!(effective_bits(&b), saved, "fmi2DeSerializeFMUstate");
    ok(unsafe { fmi2FreeFMUstate(b.c, &mut t) });
}

#[test]
fn reads_take_the_stored_coefficients_and_only_their_parameters_renew_them() {
    // the counter is per thread: this test's FMI calls run on its own thread
    let f = in_initialization("counted", &SETS[..2]);
    let n0 = evaluations();
    effective_bits(&f);
    assert_eq!(evaluations(), n0 + 1, "the first read evaluates once for all 38");
    let all: Vec<u32> = VARIABLES.iter().filter(|v| v.kind() == Kind::Real).map(|v| v.vr).collect();
    let mut out = vec![0.0; all.len()];
    // before initialization the outputs come from a plant built for them (Core::ensure_outputs),
    // which applies the estimate: once, until a set
    ok(unsafe { fmi2GetReal(f.c, all.as_ptr(), all.len(), out.as_mut_ptr()) });
    assert_eq!(evaluations(), n0 + 2, "the outputs' plant");
    let n0 = n0 + 1;
    for _ in 0..10 {
        effective_bits(&f);
        for r in effective_vrs() {
            let mut x = 0.0;
            ok(unsafe { fmi2GetReal(f.c, &r, 1, &mut x) });
        }
        ok(unsafe { fmi2GetReal(f.c, all.as_ptr(), all.len(), out.as_mut_ptr()) });
    }
    assert_eq!(evaluations(), n0 + 1, "further reads evaluate nothing");
    // an input and parameters outside the coefficients' dependencies keep them
    set(&f, "rudder.angle_set", V::R(0.1));
    set(&f, "rudder.K_R", V::R(0.5));
    set(&f, "solver.rtol", V::R(1e-5));
    set(&f, "propulsionMotor.R_s", V::R(0.02));
    effective_bits(&f);
    assert_eq!(evaluations(), n0 + 1, "sets outside the dependencies keep the stored values");
    set(&f, "ship.displacement", V::R(1.9e6));
    effective_bits(&f);
    effective_bits(&f);
    assert_eq!(evaluations(), n0 + 2, "a particular's set renews them once");
    // initialization builds the plant from the estimate (one evaluation) and keeps the stored ones
    ok(unsafe { fmi2ExitInitializationMode(f.c) });
    assert_eq!(evaluations(), n0 + 3);
    for k in 0..5 {
        ok(f.step(0.1 * f64::from(k), 0.1));
        ok(unsafe { fmi2GetReal(f.c, all.as_ptr(), all.len(), out.as_mut_ptr()) });
    }
    assert_eq!(evaluations(), n0 + 3, "stepping and recording every Real evaluate nothing");
}
