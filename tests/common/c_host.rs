//! The helpers shared by the C-host tests (tests/c_host.rs for the FMI 2.0 library,
//! tests/c_host_fmi3.rs for the FMI 3.0 one): unpack the shared library from the built FMU,
//! compile a host of tests/c-host/ with the value references it uses, run it under valgrind
//! memcheck and check the report.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use electric_ship::fmi::guid;
use electric_ship::fmi::variables::find_by_name;

/// The FMU named by the environment variable `env_var`, else `default` (relative to the
/// crate), unpacked: its `member` (the library's path inside the FMU) written into `dir`.
pub fn library(dir: &Path, env_var: &str, default: &str, member: &str) -> PathBuf {
    let fmu = std::env::var_os(env_var).map(PathBuf::from).unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join(default));
    assert!(fmu.exists(), "{} missing: build it with scripts/build-fmu", fmu.display());
    let out = Command::new("unzip").arg("-p").arg(&fmu).arg(member).output().expect("unzip not found (scripts/setup installs it)");
    assert!(out.status.success() && !out.stdout.is_empty(), "no {member} in {}", fmu.display());
    let lib = dir.join("ElectricShip.so");
    std::fs::write(&lib, &out.stdout).expect("write the unpacked library");
    lib
}

/// Compiles tests/c-host/`name`.c into `dir` with `-D<macro>=<value reference>` for each
/// (macro, variable name) of `vrs`; returns the executable's path.
pub fn build_c(dir: &Path, name: &str, vrs: &[(&str, &str)]) -> PathBuf {
    let exe = dir.join(name);
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/c-host/{name}.c"));
    let vr = |n: &str| find_by_name(n).unwrap_or_else(|| panic!("no variable {n}")).vr;
    let status = Command::new("cc")
        .args(["-std=c99", "-D_POSIX_C_SOURCE=200809L", "-O1", "-g", "-Wall", "-Wextra", "-Werror"])
        .args(vrs.iter().map(|(m, n)| format!("-D{m}={}", vr(n))))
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
pub fn memcheck(host: &Path, lib: &Path, runs: &str, kinds: &str) -> Output {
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

/// Checks valgrind's `report`: 0 errors and, for each of `lost` ("definitely", "indirectly",
/// "possibly"), 0 bytes lost, or no leak summary at all ("All heap blocks were freed").
pub fn assert_clean(report: &str, lost: &[&str]) {
    assert!(report.contains("ERROR SUMMARY: 0 errors"), "{report}");
    if report.contains("LEAK SUMMARY") {
        for kind in lost {
            assert!(report.contains(&format!("{kind} lost: 0 bytes in 0 blocks")), "{report}");
        }
    } else {
        assert!(report.contains("All heap blocks were freed"), "{report}");
    }
}
