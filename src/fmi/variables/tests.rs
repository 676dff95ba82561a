//! Tests of the variable table.

use super::*;
use std::collections::HashSet;

#[test]
fn enums_print_the_xml_strings() {
    assert_eq!(Causality::CalculatedParameter.to_string(), "calculatedParameter");
    assert_eq!(Causality::Input.to_string(), "input");
    assert_eq!(Variability::Tunable.to_string(), "tunable");
    assert_eq!(Variability::Continuous.to_string(), "continuous");
    assert_eq!(Initial::Calculated.to_string(), "calculated");
    assert_eq!(Kind::Boolean.to_string(), "Boolean");
}

#[test]
fn names_and_value_references_are_unique() {
    let names: HashSet<&str> = VARIABLES.iter().map(|v| v.name).collect();
    assert_eq!(names.len(), VARIABLES.len());
    let vrs: HashSet<u32> = VARIABLES.iter().map(|v| v.vr).collect();
    assert_eq!(vrs.len(), VARIABLES.len());
}

#[test]
fn find_by_vr_returns_each_line() {
    for v in VARIABLES {
        assert_eq!(find(v.vr).map(|f| f.name), Some(v.name));
    }
    assert!(find(0).is_none());
    assert!(find(99_999).is_none());
}

/// The legal combinations of FMI 2.0 §2.2.7 (the table that fmpy and the FMU
/// manipulation toolbox check), written out independently of the macros.
#[test]
fn causality_variability_initial_are_legal() {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    for v in VARIABLES {
        let ok = matches!(
            (v.causality, v.variability, v.initial),
            (C::Parameter, V::Fixed | V::Tunable, Some(I::Exact) | None)
                | (C::CalculatedParameter, V::Fixed | V::Tunable, Some(I::Calculated) | Some(I::Approx) | None)
                | (C::Input, V::Discrete | V::Continuous, None)
                | (C::Output, V::Discrete | V::Continuous, Some(_) | None)
                | (C::Local, V::Continuous, Some(I::Calculated))
        );
        assert!(ok, "{}: illegal combination", v.name);
        if v.variability == V::Continuous {
            assert_eq!(v.kind(), Kind::Real, "{}: only Real may be continuous", v.name);
        }
        // Setters exactly on parameters and inputs.
        assert_eq!(v.is_settable(), matches!(v.causality, C::Parameter | C::Input), "{}", v.name);
    }
}

#[test]
fn units_and_display_units_are_declared() {
    for v in VARIABLES {
        if let Some(u) = v.unit {
            let def = UNITS.iter().find(|d| d.name == u).unwrap_or_else(|| panic!("{}: unit {u}", v.name));
            if let Some(du) = v.display_unit {
                assert!(def.display.iter().any(|d| d.name == du), "{}: display unit {du}", v.name);
            }
        } else {
            assert!(v.display_unit.is_none(), "{}", v.name);
        }
        if v.kind() != Kind::Real {
            assert!(v.unit.is_none(), "{}: unit on a non-Real", v.name);
        }
    }
}

/// Start values come from the model's defaults (checked against numbers written here
/// from the paper: L = 65.1 m, v0 = 13 kn, K_TR = 150 kW / 3240 kW as built, which Table 1
/// rounds to 0.05).
#[test]
fn start_values_are_the_model_defaults() {
    let start = |n: &str| find_by_name(n).and_then(|v| v.start());
    assert_eq!(start("ship.L"), Some(Value::Real(65.1)));
    match start("ship.v0") {
        Some(Value::Real(v0)) => assert!((v0 - 6.687_777_777_777_778).abs() < 1e-14, "{v0}"),
        other => panic!("ship.v0 start {other:?}"),
    }
    assert_eq!(start("plant.K_TR"), Some(Value::Real(150.0 / 3240.0)));
    assert_eq!(start("plant.n_online"), Some(Value::Integer(MAX_SETS as i32)));
    assert_eq!(start("grid.external"), Some(Value::Boolean(false)));
    assert_eq!(start("ship.x"), None);
    // Every input and parameter has a start that passes its own checks.
    for v in VARIABLES.iter().filter(|v| v.has_start()) {
        let s = v.start().unwrap();
        assert_eq!(v.check(s), Ok(()), "{}", v.name);
    }
}

#[test]
fn check_refuses_non_finite_and_out_of_range() {
    let g = find_by_name("bowThruster.gamma_set").unwrap();
    assert!(g.check(Value::Real(f64::NAN)).unwrap_err().contains("bowThruster.gamma_set"));
    assert!(g.check(Value::Real(f64::INFINITY)).is_err());
    assert!(g.check(Value::Real(1.0000001)).unwrap_err().contains("max"));
    assert!(g.check(Value::Real(-1e-12)).unwrap_err().contains("min"));
    assert_eq!(g.check(Value::Real(1.0)), Ok(()));
    let n = find_by_name("plant.n_online").unwrap();
    assert!(n.check(Value::Integer(MAX_SETS as i32 + 1)).is_err());
    assert_eq!(n.check(Value::Integer(0)), Ok(()));
}

#[test]
fn only_non_finite_or_negative_supply_values_are_refused() {
    // docs/grid-coupling.md §4: NaN/inf and negative values are refused; every other value,
    // however far outside the plant's working range, is a supply condition for the model.
    let u = find_by_name("grid.U_pu").unwrap();
    let f = find_by_name("grid.f_pu").unwrap();
    for v in [u, f] {
        assert!(v.check(Value::Real(f64::NAN)).unwrap_err().contains("not a finite number"));
        assert!(v.check(Value::Real(f64::NEG_INFINITY)).is_err());
        assert!(v.check(Value::Real(f64::INFINITY)).is_err());
        for x in [0.0, 0.3, 0.75, 1.25, 1.6, 3.0, 1e6] {
            assert_eq!(v.check(Value::Real(x)), Ok(()), "{} = {x}", v.name);
        }
    }
    assert_eq!(u.check(Value::Real(-0.01)).unwrap_err(), "grid.U_pu = -0.01: below the declared min = 0");
    assert_eq!(f.check(Value::Real(-1e-300)).unwrap_err(), "grid.f_pu = -1e-300: below the declared min = 0");
    assert_eq!((u.min, u.max, f.min, f.max), (Some(0.0), None, Some(0.0), None));
}

#[test]
fn setter_writes_the_field_the_getter_reads() {
    // vessel.preset is the one variable that changes others by design (preset.rs tests it)
    for v in VARIABLES.iter().filter(|v| v.is_settable() && v.vr != crate::fmi::preset::VR_PRESET) {
        let mut d = Data::default();
        let new = match v.kind() {
            Kind::Real => Value::Real(0.5),
            Kind::Integer => Value::Integer(1),
            Kind::Boolean => Value::Boolean(true),
            Kind::String => unreachable!(),
        };
        assert!(v.set(&mut d, new));
        assert_eq!(v.get(&d), new, "{}", v.name);
        // And no other variable changed.
        // (Calculated parameters are functions of the parameters and may change.)
        for w in VARIABLES.iter().filter(|w| w.vr != v.vr && w.causality != Causality::CalculatedParameter) {
            assert_eq!(w.get(&d), w.get(&Data::default()), "{} changed when setting {}", w.name, v.name);
        }
    }
}

#[test]
fn every_interface_name_is_present() {
    // docs/variables.md, written out here.
    let mut names = vec![
        "propulsion[1].alpha_set", "propulsion[2].alpha_set", "propulsion[1].azimuth_set",
        "propulsion[2].azimuth_set", "rudder.angle_set", "bowThruster.gamma_set",
        "sternThruster.gamma_set", "bowThruster.pitch_set", "sternThruster.pitch_set",
        "plant.n_online", "maneuver.start", "ship.x", "ship.y", "ship.psi", "ship.u", "ship.v",
        "ship.r", "ship.speed", "ship.drift", "ship.T", "bus.U_pu", "bus.f",
        "protection.tripped", "pms.blackout", "maneuver.advance", "maneuver.transfer",
        "maneuver.tactical_diameter", "maneuver.turning_diameter", "grid.external", "grid.U_pu",
        "grid.f_pu", "grid.P", "grid.Q", "ship.L", "ship.v0", "plant.K_TR", "solver.rtol",
        "solver.atol",
    ]
    .into_iter()
    .map(String::from)
    .collect::<Vec<_>>();
    for k in 1..=MAX_SETS {
        for f in ["omega_pu", "M_D_pu", "M_G_pu", "I_pu", "P"] {
            names.push(format!("genset[{k}].{f}"));
        }
    }
    for j in 1..=2 {
        for f in ["omega_pu", "M_pu", "I_pu", "thrust"] {
            names.push(format!("propulsion[{j}].{f}"));
        }
    }
    for t in ["bowThruster", "sternThruster"] {
        for f in ["omega_pu", "M_pu", "I_pu", "thrust", "side_force", "yaw_moment"] {
            names.push(format!("{t}.{f}"));
        }
    }
    for n in &names {
        assert!(find_by_name(n).is_some(), "missing {n}");
    }
    let kinds = [("plant.n_online", Kind::Integer), ("maneuver.start", Kind::Boolean), ("grid.external", Kind::Boolean), ("pms.blackout", Kind::Boolean)];
    for (n, k) in kinds {
        assert_eq!(find_by_name(n).unwrap().kind(), k, "{n}");
    }
}
