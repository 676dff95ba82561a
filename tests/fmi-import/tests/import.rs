//! Loads the built `target/fmu/ElectricShip.fmu` (or `$ELECTRIC_SHIP_FMU`) with the rust-fmi
//! importer (the `fmi` crate, 0.8) — a second, independent FMI 2.0 master beside fmpy — and runs
//! short co-simulations through it. `scripts/test` builds the FMU before this test runs; without
//! a built FMU (a plain `cargo test --workspace` on a fresh clone) each test is skipped with a
//! message naming `scripts/build-fmu`.
//!
//! Every assertion compares with a number worked out here independently of the model: the
//! relative time `T = t·v0/L`, `speed = hypot(u, v)`, the position as the integral of the
//! velocity, read-back of what was set, and bit-identical repetition.

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, Fmi2ModelDescription, ScalarVariableElement, Variability};
use fmi::fmi2::Fmi2Error;
use fmi::traits::{FmiImport, FmiStatus};

const ALPHA: [&str; 2] = ["propulsion[1].alpha_set", "propulsion[2].alpha_set"];
/// Exact: 1 kn = 1852 m / 3600 s.
const KNOT: f64 = 1852.0 / 3600.0;

/// The FMU to load, or `None` (the test is skipped, with a message naming the command) when it
/// has not been built and `ELECTRIC_SHIP_FMU` is not set. With `ELECTRIC_SHIP_FMU` set (as
/// `scripts/test` does) a missing file is a failure.
fn fmu_path() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("ELECTRIC_SHIP_FMU") {
        let path = PathBuf::from(p);
        assert!(path.is_file(), "ELECTRIC_SHIP_FMU = {} does not exist: run scripts/build-fmu", path.display());
        return Some(path);
    }
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu/ElectricShip.fmu");
    if path.is_file() {
        Some(path)
    } else {
        eprintln!(
            "SKIPPED: {} is not built; run scripts/build-fmu first, then cargo test -p fmi-import-test \
             (scripts/test does both)",
            path.display()
        );
        None
    }
}

fn import() -> Option<Fmi2Import> {
    Some(fmi::import::from_path::<Fmi2Import>(fmu_path()?).expect("rust-fmi imports the FMU"))
}

fn vr(md: &Fmi2ModelDescription, name: &str) -> u32 {
    md.model_variable_by_name(name)
        .unwrap_or_else(|_| panic!("{name} is not in modelDescription.xml"))
        .value_reference
}

fn real_start(md: &Fmi2ModelDescription, name: &str) -> f64 {
    match &md.model_variable_by_name(name).expect("declared").elem {
        ScalarVariableElement::Real(r) => r.start.expect("start value"),
        other => panic!("{name} is not a Real: {other:?}"),
    }
}

fn get(inst: &mut InstanceCS, vr: u32) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[vr], &mut v).expect("fmi2GetReal");
    v[0]
}

/// Instantiate, set up an experiment from 0, set both converters' set-points in
/// initialization mode and leave it.
fn started(import: &Fmi2Import, name: &str, alpha: f64) -> InstanceCS {
    let md = import.model_description();
    let mut inst = import
        .instantiate_cs(name, false, true)
        .expect("fmi2Instantiate");
    inst.setup_experiment(None, 0.0, None)
        .expect("fmi2SetupExperiment");
    Common::enter_initialization_mode(&mut inst).expect("fmi2EnterInitializationMode");
    let vrs = [vr(md, ALPHA[0]), vr(md, ALPHA[1])];
    inst.set_real(&vrs, &[alpha, alpha])
        .expect("fmi2SetReal in initialization mode");
    Common::exit_initialization_mode(&mut inst).expect("fmi2ExitInitializationMode");
    inst
}

/// Every Real output and local, exactly.
fn all_reals(inst: &mut InstanceCS, md: &Fmi2ModelDescription) -> Vec<u64> {
    let vrs: Vec<u32> = md
        .get_model_variables()
        .filter(|v| {
            matches!(v.elem, ScalarVariableElement::Real(_))
                && matches!(v.causality, Causality::Output | Causality::Local)
        })
        .map(|v| v.value_reference)
        .collect();
    let mut values = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut values).expect("fmi2GetReal");
    values.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn model_description_through_rust_fmi() {
    let Some(import) = import() else { return };
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "ElectricShip");
    assert_eq!(md.variable_naming_convention.as_deref(), Some("structured"));
    // Model Exchange in the same FMU (docs/fmi-reference.md): the 25 continuous states of
    // docs/model.md section 2.1 as Derivatives, and the plant's event functions
    let me = md.model_exchange.as_ref().expect("a ModelExchange element");
    assert_eq!(me.model_identifier, "ElectricShip");
    assert_eq!(md.num_states(), 25);
    assert!(md.num_event_indicators() > 0);
    let cs = md.co_simulation.as_ref().expect("a CoSimulation element");
    assert_eq!(cs.model_identifier, "ElectricShip");
    assert_eq!(cs.can_handle_variable_communication_step_size, Some(true));
    assert_eq!(cs.can_get_and_set_fmu_state, Some(true));
    assert_eq!(cs.can_serialize_fmu_state, Some(true));

    for name in ALPHA.iter().chain(&[
        "propulsion[1].azimuth_set",
        "rudder.angle_set",
        "bowThruster.gamma_set",
        "bowThruster.pitch_set",
        "sternThruster.gamma_set",
        "plant.n_online",
        "maneuver.start",
    ]) {
        let v = md.model_variable_by_name(name).expect(name);
        assert_eq!(v.causality, Causality::Input, "{name}");
    }
    for name in [
        "ship.x",
        "ship.y",
        "ship.psi",
        "ship.u",
        "ship.v",
        "ship.r",
        "ship.speed",
        "ship.T",
        "bus.f",
        "propulsion[1].thrust",
        "bowThruster.side_force",
        "pms.blackout",
    ] {
        let v = md.model_variable_by_name(name).expect(name);
        assert_eq!(v.causality, Causality::Output, "{name}");
    }
    let l = md.model_variable_by_name("ship.L").expect("ship.L");
    assert_eq!(l.causality, Causality::Parameter);
    assert!(matches!(
        l.variability,
        Some(Variability::Fixed) | Some(Variability::Tunable)
    ));

    // The default experiment is the paper's maneuver: T = t·v0/L from 0 to 40.
    let (len, v0) = (real_start(md, "ship.L"), real_start(md, "ship.v0"));
    assert!((len - 65.1).abs() < 1e-12);
    assert!((v0 - 13.0 * KNOT).abs() < 1e-9);
    let de = md.default_experiment.as_ref().expect("a DefaultExperiment");
    let stop = de.stop_time.expect("stopTime");
    assert!(
        (stop - 40.0 * len / v0).abs() < 1e-6 * stop,
        "stopTime {stop}"
    );
}

#[test]
fn short_run_gathers_way() {
    let Some(import) = import() else { return };
    let md = import.model_description();
    let mut inst = started(&import, "rust-fmi", 0.3);
    assert_eq!(Common::get_version(&inst), "2.0");
    assert_eq!(inst.get_types_platform(), "default");

    let [x, y, psi, u, v, speed, t_rel] = [
        "ship.x",
        "ship.y",
        "ship.psi",
        "ship.u",
        "ship.v",
        "ship.speed",
        "ship.T",
    ]
    .map(|n| vr(md, n));
    let len = get(&mut inst, vr(md, "ship.L"));
    let v0 = get(&mut inst, vr(md, "ship.v0"));
    assert_eq!(get(&mut inst, x), 0.0);
    assert_eq!(get(&mut inst, u), 0.0);

    let h = 0.5;
    let n = 60; // 30 s
    let mut x_trap = 0.0;
    let mut xdot_prev = 0.0;
    for k in 0..n {
        let t = k as f64 * h;
        inst.do_step(t, h, true)
            .unwrap_or_else(|e| panic!("fmi2DoStep at t = {t}: {e:?}"));
        let (psi_k, u_k, v_k) = (get(&mut inst, psi), get(&mut inst, u), get(&mut inst, v));
        let xdot = u_k * psi_k.cos() - v_k * psi_k.sin();
        x_trap += 0.5 * (xdot_prev + xdot) * h;
        xdot_prev = xdot;

        let t_end = (k + 1) as f64 * h;
        let rel = get(&mut inst, t_rel);
        assert!(
            (rel - t_end * v0 / len).abs() <= 1e-12 * rel.max(1.0),
            "ship.T = {rel} at t = {t_end}"
        );
        let s = get(&mut inst, speed);
        assert!(
            (s - u_k.hypot(v_k)).abs() <= 1e-12 * s.max(1e-3),
            "speed {s}"
        );
    }

    let (u_end, x_end) = (get(&mut inst, u), get(&mut inst, x));
    assert!(u_end > 0.0, "the ship gathers way: u = {u_end}");
    assert!(x_end > 0.0);
    // Trapezoid rule over 0.5 s samples of a smooth velocity.
    assert!(
        (x_trap - x_end).abs() <= 1e-2 * x_end,
        "x = {x_end} m, ∫u dt = {x_trap} m"
    );
    // Symmetric propulsion, no rudder, no thrusters: a straight course.
    assert!(get(&mut inst, y).abs() <= 1e-9 * x_end.max(1.0));
    assert!(get(&mut inst, psi).abs() <= 1e-9);

    // What was set is what is read back.
    assert_eq!(get(&mut inst, vr(md, ALPHA[0])), 0.3);
    assert_eq!(get(&mut inst, vr(md, ALPHA[1])), 0.3);

    // After fmi2Terminate the final values can still be read.
    let before = all_reals(&mut inst, md);
    Common::terminate(&mut inst).expect("fmi2Terminate");
    assert_eq!(all_reals(&mut inst, md), before);
}

/// Each refusal moves its instance to the error state (FMI 2.0 §2.1.3), so each gets its own.
#[test]
fn calls_out_of_order_are_refused() {
    let Some(import) = import() else { return };
    let md = import.model_description();

    // fmi2DoStep before initialization; the values stay readable in the error state.
    let mut early = import
        .instantiate_cs("early", false, true)
        .expect("fmi2Instantiate");
    assert!(matches!(
        early.do_step(0.0, 0.5, true),
        Err(Fmi2Error::Error)
    ));
    let mut v = [f64::NAN];
    early
        .get_real(&[vr(md, ALPHA[0])], &mut v)
        .expect("fmi2GetReal in the error state");
    assert_eq!(v[0], 0.0);

    // fmi2DoStep in initialization mode.
    let mut init = import
        .instantiate_cs("init", false, true)
        .expect("fmi2Instantiate");
    init.setup_experiment(None, 0.0, None)
        .expect("fmi2SetupExperiment");
    Common::enter_initialization_mode(&mut init).expect("fmi2EnterInitializationMode");
    assert!(matches!(
        init.do_step(0.0, 0.5, true),
        Err(Fmi2Error::Error)
    ));

    // fmi2ExitInitializationMode twice.
    let mut twice = started(&import, "twice", 0.3);
    assert!(matches!(
        Common::exit_initialization_mode(&mut twice),
        Err(Fmi2Error::Error)
    ));

    // An output cannot be set, and the refusal changes nothing.
    let mut output = started(&import, "output", 0.3);
    let before = all_reals(&mut output, md);
    assert!(matches!(
        output.set_real(&[vr(md, "ship.speed")], &[1.0]),
        Err(Fmi2Error::Error)
    ));
    assert_eq!(all_reals(&mut output, md), before);
}

#[test]
fn communication_points() {
    let Some(import) = import() else { return };
    let md = import.model_description();
    let v0_over_l = real_start(md, "ship.v0") / real_start(md, "ship.L");

    // A master that summed its steps arrives at 4.999999999999998 for 5: served.
    let mut summed = started(&import, "summed", 0.3);
    summed.do_step(0.0, 5.0, true).expect("fmi2DoStep 0 -> 5");
    summed
        .do_step(4.999999999999998, 1.0, true)
        .expect("fmi2DoStep at 4.999999999999998 when the FMU is at 5");
    let rel = get(&mut summed, vr(md, "ship.T"));
    assert!(
        (rel - 6.0 * v0_over_l).abs() <= 1e-12 * rel,
        "ship.T = {rel}"
    );

    // A point that is not the FMU's time is refused and changes nothing.
    let mut wrong = started(&import, "wrong", 0.3);
    wrong.do_step(0.0, 5.0, true).expect("fmi2DoStep 0 -> 5");
    let before = all_reals(&mut wrong, md);
    assert!(matches!(
        wrong.do_step(4.0, 1.0, true),
        Err(Fmi2Error::Error)
    ));
    assert_eq!(all_reals(&mut wrong, md), before);
}

#[test]
fn fmu_state_round_trip_is_bit_identical() {
    let Some(import) = import() else { return };
    let md = import.model_description();
    let h = 0.5;
    let steps = |inst: &InstanceCS, from: usize, to: usize| {
        for k in from..to {
            inst.do_step(k as f64 * h, h, true).expect("fmi2DoStep");
        }
    };

    // Run A: straight to t = 10 s.
    let mut a = started(&import, "a", 0.3);
    steps(&a, 0, 20);
    let reference = all_reals(&mut a, md);

    // Run B: to 5 s, save, to 10 s, restore, to 10 s again.
    let mut b = started(&import, "b", 0.3);
    steps(&b, 0, 10);
    let at_5 = all_reals(&mut b, md);
    assert_ne!(at_5, reference, "the run must move between 5 s and 10 s");
    let state = b.get_fmu_state().expect("fmi2GetFMUstate");
    let blob = b
        .serialize_fmu_state(&state)
        .expect("fmi2SerializeFMUstate");
    steps(&b, 10, 20);
    assert_eq!(all_reals(&mut b, md), reference);

    b.set_fmu_state(&state).ok().expect("fmi2SetFMUstate");
    assert_eq!(all_reals(&mut b, md), at_5);
    steps(&b, 10, 20);
    assert_eq!(all_reals(&mut b, md), reference);

    // The serialized state, in a fresh instance.
    let mut c = started(&import, "c", 0.0);
    let restored = c
        .deserialize_fmu_state(&blob)
        .expect("fmi2DeSerializeFMUstate");
    c.set_fmu_state(&restored).ok().expect("fmi2SetFMUstate");
    assert_eq!(all_reals(&mut c, md), at_5);
    steps(&c, 10, 20);
    assert_eq!(all_reals(&mut c, md), reference);

    // A truncated blob is refused.
    assert!(c.deserialize_fmu_state(&blob[..blob.len() / 2]).is_err());
}
