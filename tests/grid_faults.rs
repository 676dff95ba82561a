//! Faults of an external grid through the C API (docs/grid-coupling.md §4): a dip to 0.3 pu
//! for 150 ms, a frequency excursion to 0.75 pu, a loss of supply and an over-voltage, fed to
//! `grid.U_pu`, `grid.f_pu` as a grid model would; the instance carries on through all of
//! them (no fmi2Error; a warning where a value leaves the plant's working range). The coupled
//! run with a grid-model FMU is tests/python/test_grid_coupling.py. Compiled only on x86_64
//! Linux (the logger's calling convention, tests/common/mod.rs).
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

use electric_ship::fmi::types::*;
use electric_ship::fmi::*;

mod common;
use common::*;

fn get_bool(f: &Fmu, name: &str) -> bool {
    let mut b = -1;
    ok(unsafe { fmi2GetBoolean(f.c, &vr(name), 1, &mut b) });
    b == FMI2_TRUE
}

#[test]
fn grid_faults_are_ridden_through_and_never_an_error() {
    let f = Fmu::new("faults");
    ok(f.setup(None));
    ok(unsafe { fmi2SetBoolean(f.c, &vr("grid.external"), 1, &FMI2_TRUE) });
    ok(f.set_real(&["propulsion[1].alpha_set", "propulsion[2].alpha_set"], &[0.5, 0.5]));
    unsafe {
        ok(fmi2EnterInitializationMode(f.c));
        ok(fmi2ExitInitializationMode(f.c));
    }
    let h = 0.01;
    let mut k = 0usize;
    // steps k .. k + n with the supply (u, f); returns the statuses
    let mut run = |f: &Fmu, n: usize, u: f64, fr: f64| -> Vec<fmi2Status> {
        ok(f.set_real(&["grid.U_pu", "grid.f_pu"], &[u, fr]));
        (0..n)
            .map(|_| {
                let s = f.step(k as f64 * h, h);
                k += 1;
                s
            })
            .collect()
    };
    let all_ok = |s: &[fmi2Status]| s.iter().all(|&x| x == OK_STATUS);
    assert!(all_ok(&run(&f, 1000, 1.0, 1.0)));
    let m0 = f.get_real("propulsion[1].M_pu");
    assert!(m0 > 0.1, "{m0}");
    // 0.3 pu for 150 ms: under-voltage, a loss of supply within the working range (fmi2OK)
    ok(f.set_real(&["grid.U_pu"], &[0.3]));
    assert!(get_bool(&f, "grid.supply_lost") && get_bool(&f, "pms.blackout"));
    assert_eq!(f.get_real("propulsion[1].M_pu"), 0.0);
    assert!((f.get_real("grid.P") - 0.09 * 300.0e3).abs() < 1e-6, "hotel impedance at 0.3 pu");
    assert!(all_ok(&run(&f, 15, 0.3, 1.0)));
    assert!(all_ok(&run(&f, 200, 1.0, 1.0)));
    assert!(!get_bool(&f, "grid.supply_lost") && f.get_real("propulsion[1].M_pu") > 0.0);
    // 0.75 pu frequency (formerly fmi2Error, below the declared min 0.8): a warning on the
    // first step, the drives disconnected, the value reported as given
    let s = run(&f, 50, 1.0, 0.75);
    assert_eq!(s[0], WARNING);
    assert!(all_ok(&s[1..]));
    let w = f.last(Status::Warning);
    assert!(w.contains("under-frequency beyond the working range") && w.contains("grid.f_pu = 0.75"), "{w}");
    assert!(get_bool(&f, "grid.supply_lost"));
    assert_eq!(f.get_real("propulsion[1].M_pu"), 0.0);
    assert_eq!(f.get_real("bus.f"), 37.5);
    assert!(all_ok(&run(&f, 200, 1.0, 1.0)));
    // loss of supply: U = 0 for 1 s
    assert!(all_ok(&run(&f, 100, 0.0, 1.0)));
    assert_eq!(f.get_real("grid.P"), 0.0);
    // over-voltage 1.6 pu (formerly fmi2Error, above the declared max 1.5)
    let s = run(&f, 20, 1.6, 1.0);
    assert_eq!(s[0], WARNING);
    assert!(f.last(Status::Warning).contains("over-voltage beyond the working range"));
    assert!((f.get_real("grid.P") - 2.56 * 300.0e3).abs() < 1e-6, "hotel impedance at 1.6 pu, not clamped");
    // back to normal: the drives pick the motors up again, no current surge
    let mut i_max: f64 = 0.0;
    for _ in 0..300 {
        let s = run(&f, 1, 1.0, 1.0);
        assert!(all_ok(&s));
        i_max = i_max.max(f.get_real("propulsion[1].I_pu"));
    }
    assert!(i_max <= 1.2 * 1.05, "current after the return {i_max}");
    assert!(f.get_real("propulsion[1].M_pu") > 0.5 * m0);
    assert!(f.messages().iter().all(|e| e.status != ERROR), "no fmi2Error");
    // NaN is still refused
    assert_eq!(f.set_real(&["grid.f_pu"], &[f64::NAN]), ERROR);
}

const OK_STATUS: fmi2Status = 0;
