//! The FMU's shared library under a C host (tests/c-host/host.c, compiled here with `cc`,
//! loading the library with dlopen), run under valgrind memcheck: life cycles that leave FMU
//! states for `fmi2FreeInstance` to free, and the misuse cases of handles (a state freed
//! twice through a stale pointer, a freed, junk or foreign state set, freed and junk instance
//! handles, a flipped bit in a blob, an undeclared log category, a step of 1e6 s). Goal: 0
//! errors, 0 bytes definitely and 0 bytes indirectly lost. `scripts/setup` installs valgrind;
//! without it this test fails and says so.
//!
//! It checks the shipped binary, `binaries/linux64/ElectricShip.so` of the FMU that
//! `scripts/build-fmu` packs (`ELECTRIC_SHIP_FMU`, default target/fmu/ElectricShip.fmu), so
//! it is `#[ignore]`d in a plain `cargo test` (which builds no FMU) and run by `scripts/test`
//! after the FMU is built: `cargo test --test c_host -- --ignored`.
//!
//! A second host (tests/c-host/reload.c) loads and unloads the library five times, one life
//! cycle per load, as fmpy does at every `simulate_fmu`: whatever the library kept on the heap
//! in its globals after the last instance was freed would be lost at each dlclose. Goal: 0
//! bytes definitely and 0 bytes possibly lost (before the registries held no heap: 2,800 B
//! definitely lost over five loads, 48 B of the GUID and 512 B of the list of the variables
//! that affect the coefficients in use, per load).
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

use std::path::{Path, PathBuf};
use std::process::Command;

use electric_ship::fmi::guid;

mod common;

use common::c_host::{assert_clean, build_c, memcheck};

/// The FMU's binary, unpacked into `dir`.
fn library(dir: &Path) -> PathBuf {
    common::c_host::library(dir, "ELECTRIC_SHIP_FMU", "target/fmu/ElectricShip.fmu", "binaries/linux64/ElectricShip.so")
}

/// The value references the hosts of tests/c-host/ are compiled with.
const VRS: &[(&str, &str)] = &[
    ("ALPHA1_VR", "propulsion[1].alpha_set"),
    ("ALPHA2_VR", "propulsion[2].alpha_set"),
    ("MAX_STEPS_VR", "solver.max_steps"),
    ("OUTPUT_VR", "ship.u"),
    ("BOOL_VR", "maneuver.start"),
    ("EFFECTIVE_VR", "effective.hull.C11"),
];

#[test]
#[ignore = "needs the built FMU: scripts/test runs it after scripts/build-fmu"]
fn c_host_life_cycles_and_misuse_are_clean_under_valgrind() {
    let dir = std::env::temp_dir().join(format!("electric-ship-c-host-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let lib = library(&dir);
    let host = build_c(&dir, "host", VRS);
    // First without valgrind: every status as expected.
    let out = Command::new(&host).arg(&lib).arg(guid()).output().expect("run the host");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "host failed:\n{}{stderr}", String::from_utf8_lossy(&out.stdout));

    let valgrind = memcheck(&host, &lib, "3", "definite,indirect");
    let report = String::from_utf8_lossy(&out.stderr).into_owned() + &String::from_utf8_lossy(&valgrind.stderr);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(valgrind.status.success(), "valgrind found errors or leaks:\n{report}");
    assert_clean(&report, &["definitely", "indirectly"]);
    let summary: Vec<&str> = report.lines().filter(|l| l.contains("lost:") || l.contains("ERROR SUMMARY")).collect();
    eprintln!("valgrind: {}", summary.join(" | "));
}

#[test]
#[ignore = "needs the built FMU: scripts/test runs it after scripts/build-fmu"]
fn load_and_unload_five_times_loses_no_memory_under_valgrind() {
    let dir = std::env::temp_dir().join(format!("electric-ship-c-reload-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let lib = library(&dir);
    let host = build_c(&dir, "reload", VRS);
    let valgrind = memcheck(&host, &lib, "5", "definite,possible");
    let report = String::from_utf8_lossy(&valgrind.stdout).into_owned() + &String::from_utf8_lossy(&valgrind.stderr);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(report.contains("reload: 5 loads and unloads, 0 failures"), "{report}");
    assert!(valgrind.status.success(), "valgrind found errors or leaks:\n{report}");
    assert_clean(&report, &["definitely", "possibly"]);
    let summary: Vec<&str> = report.lines().filter(|l| l.contains("lost:") || l.contains("ERROR SUMMARY")).collect();
    eprintln!("valgrind, 5 loads: {}", summary.join(" | "));
}
