//! The FMU state through the exported FMI 2.0 C functions, called as a host would (the
//! harness: tests/common/mod.rs): get/set and serialized state continue bit-identically,
//! foreign blobs are refused; several instances, across threads, are independent; a panic
//! inside a call becomes an error. The lifecycle, the refusals and the logging are in
//! tests/c_api.rs. Compiled only on x86_64 Linux (the logger's calling convention).
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

use electric_ship::fmi::types::*;
use electric_ship::fmi::*;

mod common;
use common::*;


#[test]
fn fmu_state_get_set_continues_bit_identically() {
    let f = Fmu::new("state");
    ok(f.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set"], &[0.3, 0.25]));
    f.init();
    let t = run(&f, 0.0, 0.2, 25);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    ok(unsafe { fmi2GetFMUstate(f.c, &mut s) });
    assert!(!s.is_null());
    let at_snapshot = f.output_bits();
    let energies = ["genset[1].E", "genset[2].E", "propulsion[1].E_in", "bowThruster.E_in", "hotel.E"];
    let e_snapshot: Vec<f64> = energies.iter().map(|n| f.get_real(n)).collect();
    ok(f.set_real(&["bowThruster.gamma_set", "bowThruster.pitch_set"], &[1.0, 0.8]));
    let t1 = run(&f, t, 0.2, 25);
    let first = f.output_bits();
    assert_ne!(first, at_snapshot, "the state advanced");
    let e_first: Vec<f64> = energies.iter().map(|n| f.get_real(n)).collect();
    assert!(e_snapshot[0] > 0.0 && e_snapshot[3] == 0.0 && e_first[3] > 0.0, "{e_snapshot:?} {e_first:?}");
    assert!(e_first.iter().zip(&e_snapshot).all(|(a, b)| a >= b) && e_first[0] > e_snapshot[0]);
    // Back to the snapshot (inputs included), same inputs again: the same bits (the
    // energies, discrete state, rewound with the rest).
    ok(unsafe { fmi2SetFMUstate(f.c, s) });
    assert_eq!(f.output_bits(), at_snapshot);
    assert_eq!(energies.iter().map(|n| f.get_real(n)).collect::<Vec<_>>(), e_snapshot);
    assert!((f.last_successful_time() - t).abs() < 1e-12);
    assert_eq!(f.get_real("bowThruster.gamma_set"), 0.0);
    ok(f.set_real(&["bowThruster.gamma_set", "bowThruster.pitch_set"], &[1.0, 0.8]));
    let t2 = run(&f, t, 0.2, 25);
    assert_eq!(t1, t2);
    assert_eq!(f.output_bits(), first);
    // Getting into an existing state reuses it.
    let old = s;
    ok(unsafe { fmi2GetFMUstate(f.c, &mut s) });
    assert_eq!(s, old);
    // A state restores the state machine too: from the error state back to stepComplete.
    assert_eq!(f.step(99.0, 0.1), ERROR);
    ok(unsafe { fmi2SetFMUstate(f.c, s) });
    ok(f.step(t2, 0.1));
    ok(unsafe { fmi2FreeFMUstate(f.c, &mut s) });
    assert!(s.is_null());
    // Freeing a null state is a no-op; setting one is an error.
    ok(unsafe { fmi2FreeFMUstate(f.c, &mut s) });
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, std::ptr::null_mut()) }, ERROR);
}

fn serialize(f: &Fmu) -> Vec<u8> {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    ok(unsafe { fmi2GetFMUstate(f.c, &mut s) });
    let mut n = 0usize;
    ok(unsafe { fmi2SerializedFMUstateSize(f.c, s, &mut n) });
    let mut buf = vec![0u8; n];
    ok(unsafe { fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr() as *mut fmi2Byte, n) });
    ok(unsafe { fmi2FreeFMUstate(f.c, &mut s) });
    buf
}

fn deserialize(f: &Fmu, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let st = unsafe { fmi2DeSerializeFMUstate(f.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s) };
    (st, s)
}

#[test]
fn serialized_state_continues_bit_identically_in_another_instance() {
    let a = Fmu::new("a");
    ok(a.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set", "rudder.angle_set"], &[0.3, 0.3, 0.1]));
    a.init();
    let t = run(&a, 0.0, 0.25, 20);
    let blob = serialize(&a);
    assert_eq!(&blob[0..8], b"ESHIPFMU");
    run(&a, t, 0.25, 20);
    let a_end = a.output_bits();

    let b = Fmu::new("b");
    let (st, mut s) = deserialize(&b, &blob);
    ok(st);
    ok(unsafe { fmi2SetFMUstate(b.c, s) });
    ok(unsafe { fmi2FreeFMUstate(b.c, &mut s) });
    assert_eq!(b.get_real("rudder.angle_set"), 0.1);
    run(&b, t, 0.25, 20);
    assert_eq!(b.output_bits(), a_end);
    // The same blob serializes back to the same bytes.
    let c = Fmu::new("c");
    let (st, mut s) = deserialize(&c, &blob);
    ok(st);
    ok(unsafe { fmi2SetFMUstate(c.c, s) });
    ok(unsafe { fmi2FreeFMUstate(c.c, &mut s) });
    assert_eq!(serialize(&c), blob);
}

#[test]
fn foreign_truncated_and_wrong_version_blobs_are_refused() {
    let a = Fmu::new("blob");
    a.init();
    run(&a, 0.0, 0.5, 4);
    let blob = serialize(&a);
    let f = Fmu::new("target");
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("truncated", blob[..blob.len() - 1].to_vec(), "payload length"),
        ("header only", blob[..20].to_vec(), "header"),
        ("foreign", {
            let mut b = blob.clone();
            b[0] = b'X';
            b
        }, "wrong magic"),
        ("wrong version", {
            let mut b = blob.clone();
            b[8] = b[8].wrapping_add(1);
            b
        }, "format version"),
        ("other GUID", {
            let mut b = blob.clone();
            b[12] ^= 0xff;
            b
        }, "another GUID"),
        ("too long", {
            let mut b = blob.clone();
            b.push(0);
            b
        }, "payload length"),
    ];
    for (what, bytes, expect) in cases {
        let (st, s) = deserialize(&f, &bytes);
        assert_eq!(st, ERROR, "{what}");
        assert!(s.is_null(), "{what}");
        let msg = f.last(Status::Error);
        assert!(msg.contains("serialized state refused") && msg.contains(expect), "{what}: {msg}");
    }
    // A wrong size to SerializeFMUstate is refused too.
    let g = Fmu::new("size");
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    ok(unsafe { fmi2GetFMUstate(g.c, &mut s) });
    let mut buf = vec![0u8; 8];
    assert_eq!(unsafe { fmi2SerializeFMUstate(g.c, s, buf.as_mut_ptr() as *mut fmi2Byte, 8) }, ERROR);
    ok(unsafe { fmi2FreeFMUstate(g.c, &mut s) });
}

#[test]
fn two_instances_are_independent_also_across_threads() {
    let a = Fmu::new("one");
    let b = Fmu::new("two");
    ok(a.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set"], &[0.3, 0.3]));
    a.init();
    b.init();
    run(&a, 0.0, 0.5, 10);
    run(&b, 0.0, 0.5, 10);
    assert!(a.get_real("ship.u") > 0.0);
    assert_eq!(b.get_real("ship.u"), 0.0, "no thrust in b");
    // An error in one leaves the other untouched.
    assert_eq!(a.step(0.0, 1.0), ERROR);
    ok(b.step(5.0, 0.5));
    assert!(b.messages().iter().all(|e| e.status == 0));

    // The same run in two threads at once, and in one instance moved to another thread,
    // gives the same bits as a run on this thread.
    let reference = {
        let f = Fmu::new("ref");
        ok(f.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set"], &[0.4, 0.2]));
        f.init();
        run(&f, 0.0, 0.1, 100);
        f.output_bits()
    };
    let moved = Fmu::new("moved");
    ok(moved.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set"], &[0.4, 0.2]));
    let handles: Vec<_> = (0..2)
        .map(|i| {
            std::thread::spawn(move || {
                let f = Fmu::new(&format!("thread{i}"));
                ok(f.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set"], &[0.4, 0.2]));
                f.init();
                run(&f, 0.0, 0.1, 100);
                f.output_bits()
            })
        })
        .collect();
    let moved_result = std::thread::spawn(move || {
        moved.init();
        run(&moved, 0.0, 0.1, 100);
        moved.output_bits()
    });
    for h in handles {
        assert_eq!(h.join().unwrap(), reference);
    }
    assert_eq!(moved_result.join().unwrap(), reference);
}

#[test]
fn a_panic_inside_a_call_becomes_an_error() {
    let f = Fmu::new("panic");
    f.init();
    let s = __test_panic_inside_call(f.c);
    assert_eq!(s, ERROR);
    let msg = f.last(Status::Error);
    assert!(msg.contains("internal error (panic: deliberate panic of the test hook)"), "{msg}");
    // The instance is in the error state, still usable for Reset.
    assert_eq!(f.step(0.0, 0.1), ERROR);
    assert!(f.last(Status::Error).contains("illegal call in state error"));
    unsafe { ok(fmi2Reset(f.c)) };
    f.init();
    ok(f.step(0.0, 0.1));
}
