//! The FMI 3.0 FMU's shared library (`binaries/x86_64-linux/ElectricShip.so` of
//! `ElectricShip-fmi3.fmu`) under a C host of the FMI 3.0 interface (tests/c-host/host_fmi3.c,
//! compiled here with `cc`, loading the library with dlopen), run under valgrind memcheck:
//! life cycles that leave FMU states for `fmi3FreeInstance` to free, and the misuse cases (a
//! stale and a junk state handle, a flipped bit in a blob, a Boolean byte of 2, wrong
//! `nValues`, a discarded and undone step of 1e6 s, functions and interface types not
//! provided, a wrong token, freed and junk instance handles). Goal: every status as expected,
//! 0 errors, 0 bytes definitely and 0 bytes indirectly lost.
//!
//! Like tests/c_host.rs it checks the packed binary, so it is `#[ignore]`d in a plain `cargo
//! test`: `scripts/build-fmu && cargo test -p electric-ship --test c_host_fmi3 -- --ignored`
//! (`ELECTRIC_SHIP_FMU3`, default target/fmu/ElectricShip-fmi3.fmu).
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

use std::process::Command;

use electric_ship::fmi::guid;

mod common;

use common::c_host::{assert_clean, build_c, library, memcheck};

#[test]
#[ignore = "needs the built FMU: scripts/build-fmu first"]
fn c_host_of_the_fmi3_interface_is_clean_under_valgrind() {
    let dir = std::env::temp_dir().join(format!("electric-ship-c-host-fmi3-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let lib = library(&dir, "ELECTRIC_SHIP_FMU3", "target/fmu/ElectricShip-fmi3.fmu", "binaries/x86_64-linux/ElectricShip.so");
    let vrs = [
        ("ALPHA1_VR", "propulsion[1].alpha_set"),
        ("ALPHA2_VR", "propulsion[2].alpha_set"),
        ("MAX_STEPS_VR", "solver.max_steps"),
        ("OUTPUT_VR", "ship.u"),
        ("BOOL_VR", "genset[1].trip_cmd"),
    ];
    let exe = build_c(&dir, "host_fmi3", &vrs);

    let plain = Command::new(&exe).arg(&lib).arg(guid()).output().expect("run the host");
    assert!(plain.status.success(), "host failed:\n{}", String::from_utf8_lossy(&plain.stderr));
    let valgrind = memcheck(&exe, &lib, "3", "definite,indirect");
    let report = String::from_utf8_lossy(&valgrind.stderr).into_owned();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(valgrind.status.success(), "valgrind found errors or leaks, or the host failed:\n{report}");
    assert!(report.contains("host_fmi3: 3 run(s)") && report.contains("0 failure(s)"), "{report}");
    assert_clean(&report, &["definitely", "indirectly"]);
    let summary: Vec<&str> = report.lines().filter(|l| l.contains("lost:") || l.contains("ERROR SUMMARY") || l.contains("host_fmi3:")).collect();
    eprintln!("valgrind: {}", summary.join(" | "));
}
