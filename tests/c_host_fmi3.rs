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

use std::path::{Path, PathBuf};
use std::process::Command;

use electric_ship::fmi::guid;
use electric_ship::fmi::variables::find_by_name;

#[test]
#[ignore = "needs the built FMU: scripts/build-fmu first"]
fn c_host_of_the_fmi3_interface_is_clean_under_valgrind() {
    let dir = std::env::temp_dir().join(format!("electric-ship-c-host-fmi3-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let fmu = std::env::var_os("ELECTRIC_SHIP_FMU3")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu/ElectricShip-fmi3.fmu"));
    let so = Command::new("unzip").arg("-p").arg(&fmu).arg("binaries/x86_64-linux/ElectricShip.so").output().expect("unzip");
    assert!(so.status.success() && !so.stdout.is_empty(), "no binaries/x86_64-linux/ElectricShip.so in {}", fmu.display());
    let lib = dir.join("ElectricShip.so");
    std::fs::write(&lib, &so.stdout).expect("write the library");

    let exe = dir.join("host_fmi3");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c-host/host_fmi3.c");
    let vr = |n: &str| find_by_name(n).unwrap_or_else(|| panic!("no variable {n}")).vr.to_string();
    let status = Command::new("cc")
        .args(["-std=c99", "-D_POSIX_C_SOURCE=200809L", "-O1", "-g", "-Wall", "-Wextra", "-Werror"])
        .arg(format!("-DALPHA1_VR={}", vr("propulsion[1].alpha_set")))
        .arg(format!("-DALPHA2_VR={}", vr("propulsion[2].alpha_set")))
        .arg(format!("-DMAX_STEPS_VR={}", vr("solver.max_steps")))
        .arg(format!("-DOUTPUT_VR={}", vr("ship.u")))
        .arg(format!("-DBOOL_VR={}", vr("genset[1].trip_cmd")))
        .arg("-o")
        .arg(&exe)
        .arg(&src)
        .arg("-ldl")
        .status()
        .expect("cc not found: a C compiler is needed for this test");
    assert!(status.success(), "cc failed on {}", src.display());

    let plain = Command::new(&exe).arg(&lib).arg(guid()).output().expect("run the host");
    assert!(plain.status.success(), "host failed:\n{}", String::from_utf8_lossy(&plain.stderr));
    let valgrind = Command::new("valgrind")
        .args(["--tool=memcheck", "--leak-check=full", "--error-exitcode=99"])
        .args(["--show-leak-kinds=definite,indirect", "--errors-for-leak-kinds=definite,indirect"])
        .arg(&exe)
        .arg(&lib)
        .arg(guid())
        .arg("3")
        .output()
        .expect("valgrind not found: scripts/setup installs the Debian package valgrind");
    let report = String::from_utf8_lossy(&valgrind.stderr).into_owned();
    let _ = std::fs::remove_dir_all(&dir);
    assert!(valgrind.status.success(), "valgrind found errors or leaks, or the host failed:\n{report}");
    assert!(report.contains("ERROR SUMMARY: 0 errors"), "{report}");
    assert!(report.contains("host_fmi3: 3 run(s)") && report.contains("0 failure(s)"), "{report}");
    if report.contains("LEAK SUMMARY") {
        assert!(report.contains("definitely lost: 0 bytes in 0 blocks"), "{report}");
        assert!(report.contains("indirectly lost: 0 bytes in 0 blocks"), "{report}");
    } else {
        assert!(report.contains("All heap blocks were freed"), "{report}");
    }
    let summary: Vec<&str> = report.lines().filter(|l| l.contains("lost:") || l.contains("ERROR SUMMARY") || l.contains("host_fmi3:")).collect();
    eprintln!("valgrind: {}", summary.join(" | "));
}
