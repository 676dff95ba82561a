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
use electric_ship::fmi::variables::find_by_name;

/// The FMU's binary, unpacked into `dir`.
fn library(dir: &Path) -> PathBuf {
    let fmu = std::env::var_os("ELECTRIC_SHIP_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu/ElectricShip.fmu"));
    assert!(fmu.exists(), "{} missing: build it with scripts/build-fmu", fmu.display());
    let out = Command::new("unzip")
        .arg("-p")
        .arg(&fmu)
        .arg("binaries/linux64/ElectricShip.so")
        .output()
        .expect("unzip not found (scripts/setup installs it)");
    assert!(out.status.success() && !out.stdout.is_empty(), "no binaries/linux64/ElectricShip.so in {}", fmu.display());
    let lib = dir.join("ElectricShip.so");
    std::fs::write(&lib, &out.stdout).expect("write the unpacked library");
    lib
}

/// Compiles the host into `dir`; returns its path.
fn build_host(dir: &Path) -> PathBuf {
    build_c(dir, "host")
}

/// Compiles tests/c-host/`name`.c into `dir`, with the value references it uses; returns its
/// path.
fn build_c(dir: &Path, name: &str) -> PathBuf {
    let exe = dir.join(name);
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/c-host/{name}.c"));
    let vr = |n: &str| find_by_name(n).unwrap_or_else(|| panic!("no variable {n}")).vr.to_string();
    let status = Command::new("cc")
        .args(["-std=c99", "-D_POSIX_C_SOURCE=200809L", "-O1", "-g", "-Wall", "-Wextra", "-Werror"])
        .arg(format!("-DALPHA1_VR={}", vr("propulsion[1].alpha_set")))
        .arg(format!("-DALPHA2_VR={}", vr("propulsion[2].alpha_set")))
        .arg(format!("-DMAX_STEPS_VR={}", vr("solver.max_steps")))
        .arg(format!("-DOUTPUT_VR={}", vr("ship.u")))
        .arg(format!("-DBOOL_VR={}", vr("maneuver.start")))
        .arg(format!("-DEFFECTIVE_VR={}", vr("effective.hull.C11")))
        .arg("-o")
        .arg(&exe)
        .arg(&src)
        .arg("-ldl")
        .status()
        .expect("cc not found: a C compiler is needed for this test");
    assert!(status.success(), "cc failed on {}", src.display());
    exe
}

/// `host lib GUID runs` under valgrind memcheck, leaks of the `kinds` shown and counted as
/// errors (exit code 99).
fn memcheck(host: &Path, lib: &Path, runs: &str, kinds: &str) -> std::process::Output {
    Command::new("valgrind")
        .args(["--tool=memcheck", "--leak-check=full", "--error-exitcode=99"])
        .arg(format!("--show-leak-kinds={kinds}"))
        .arg(format!("--errors-for-leak-kinds={kinds}"))
        .arg(host)
        .arg(lib)
        .arg(guid())
        .arg(runs)
        .output()
        .expect("valgrind not found: scripts/setup installs the Debian package valgrind")
}

#[test]
#[ignore = "needs the built FMU: scripts/test runs it after scripts/build-fmu"]
fn c_host_life_cycles_and_misuse_are_clean_under_valgrind() {
    let dir = std::env::temp_dir().join(format!("electric-ship-c-host-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let lib = library(&dir);
    let host = build_host(&dir);
    // First without valgrind: every status as expected.
    let out = Command::new(&host).arg(&lib).arg(guid()).output().expect("run the host");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "host failed:\n{}{stderr}", String::from_utf8_lossy(&out.stdout));

    let valgrind = memcheck(&host, &lib, "3", "definite,indirect");
    let report = String::from_utf8_lossy(&out.stderr).into_owned() + &String::from_utf8_lossy(&valgrind.stderr);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(valgrind.status.success(), "valgrind found errors or leaks:\n{report}");
    assert!(report.contains("ERROR SUMMARY: 0 errors"), "{report}");
    // Either no leak summary at all ("All heap blocks were freed") or zero definitely and
    // indirectly lost bytes.
    if report.contains("LEAK SUMMARY") {
        assert!(report.contains("definitely lost: 0 bytes in 0 blocks"), "{report}");
        assert!(report.contains("indirectly lost: 0 bytes in 0 blocks"), "{report}");
    } else {
        assert!(report.contains("All heap blocks were freed"), "{report}");
    }
    let summary: Vec<&str> = report.lines().filter(|l| l.contains("lost:") || l.contains("ERROR SUMMARY")).collect();
    eprintln!("valgrind: {}", summary.join(" | "));
}

#[test]
#[ignore = "needs the built FMU: scripts/test runs it after scripts/build-fmu"]
fn load_and_unload_five_times_loses_no_memory_under_valgrind() {
    let dir = std::env::temp_dir().join(format!("electric-ship-c-reload-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let lib = library(&dir);
    let host = build_c(&dir, "reload");
    let valgrind = memcheck(&host, &lib, "5", "definite,possible");
    let report = String::from_utf8_lossy(&valgrind.stdout).into_owned() + &String::from_utf8_lossy(&valgrind.stderr);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(report.contains("reload: 5 loads and unloads, 0 failures"), "{report}");
    assert!(valgrind.status.success(), "valgrind found errors or leaks:\n{report}");
    assert!(report.contains("ERROR SUMMARY: 0 errors"), "{report}");
    if report.contains("LEAK SUMMARY") {
        assert!(report.contains("definitely lost: 0 bytes in 0 blocks"), "{report}");
        assert!(report.contains("possibly lost: 0 bytes in 0 blocks"), "{report}");
    } else {
        assert!(report.contains("All heap blocks were freed"), "{report}");
    }
    let summary: Vec<&str> = report.lines().filter(|l| l.contains("lost:") || l.contains("ERROR SUMMARY")).collect();
    eprintln!("valgrind, 5 loads: {}", summary.join(" | "));
}
