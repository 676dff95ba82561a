//! Tests of the steady-state initialisation (`steady.rs`).

use super::*;
use crate::model::ship::vessel;
use crate::solver::{Rkm, Tolerances};

/// A plant of `params` with both drives at `alpha` and `n_online` sets, initialized at t = 0.
fn started(params: Params, alpha: f64, n_online: i32) -> Result<(Plant, StateVec, Steady), ModelError> {
    let mut plant = Plant::new(params)?;
    plant.inputs.alpha_set = [alpha; N_PROP];
    plant.inputs.n_online = n_online;
    let (y, s) = plant.initialize(0.0)?;
    Ok((plant, y, s))
}

fn kvlcc2() -> Params {
    vessel::preset(vessel::KVLCC2).unwrap()
}

fn example_under_way() -> Params {
    let p = Params::default();
    Params { u_start: p.ship.v0, ..p }
}

/// The largest |dy/dt| over the solved states, and the state.
fn largest_solved_derivative(plant: &Plant, y: &StateVec) -> (f64, usize) {
    let mut d = [0.0; N_STATES];
    plant.rhs(0.0, y, &mut d).unwrap();
    let u = plant.steady_unknowns();
    (0..N_STATES).filter(|&i| u[i]).map(|i| (d[i].abs(), i)).fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a })
}

/// Bus frequency (Hz) and voltage (pu) bands over `t_end` s with the inputs held.
fn bands(plant: &mut Plant, y: &mut StateVec, t_end: f64) -> ([f64; 2], [f64; 2]) {
    let mut rkm = Rkm::<N_STATES>::new(Tolerances { rtol: 1e-6, atol: 1e-8, h_min: 1e-9, h_max: 0.5 });
    let (mut f, mut u) = ([f64::INFINITY, f64::NEG_INFINITY], [f64::INFINITY, f64::NEG_INFINITY]);
    let mut t = 0.0;
    while t < t_end - 1e-9 {
        let o = plant.outputs(t, y);
        f = [f[0].min(o.bus_f_hz), f[1].max(o.bus_f_hz)];
        u = [u[0].min(o.bus_u_pu), u[1].max(o.bus_u_pu)];
        let te = t + 0.1;
        rkm.integrate(plant, &mut t, y, te).expect("step");
    }
    (f, u)
}

#[test]
fn kvlcc2_starts_in_equilibrium_and_stays_in_its_bands() {
    let (mut plant, mut y, s) = started(kvlcc2(), 1.0, 2).unwrap();
    let Steady::Solved { report, .. } = s else { panic!("not solved: {s:?}") };
    let (d, i) = largest_solved_derivative(&plant, &y);
    assert!(d <= steady::TOL, "state {i}: dy/dt = {d:e}");
    assert!(report.residual_start > 1e-3 && report.iterations >= 1, "{report:?}");
    // the tandem drive's speed holds the ship near its 15.5 kn self-propulsion point
    let u = y[layout::HULL] * plant.bases().speed;
    assert!((u - vessel::KVLCC2_U0).abs() < 0.05 * vessel::KVLCC2_U0, "u = {u}");
    let (f, v) = bands(&mut plant, &mut y, 60.0);
    assert!(f[0] >= 49.95 && f[1] <= 50.05, "f {f:?}");
    assert!(v[0] >= 0.995 && v[1] <= 1.005, "U {v:?}");
}

#[test]
fn the_old_start_of_kvlcc2_is_kept_with_init_steady_false() {
    let (mut plant, mut y, s) = started(Params { init_steady: false, ..kvlcc2() }, 1.0, 2).unwrap();
    assert_eq!(s, Steady::Off);
    let mut old = Plant::new(kvlcc2()).unwrap();
    old.inputs = plant.inputs;
    assert_eq!(y, old.initial_state().unwrap(), "the old start, bit for bit");
    // and with it the old start's frequency dip (issue 19: 45.99 Hz)
    let (f, _) = bands(&mut plant, &mut y, 20.0);
    assert!(f[0] < 47.0, "f {f:?}");
}

#[test]
fn the_example_vessel_under_way_starts_in_equilibrium() {
    let (mut plant, mut y, s) = started(example_under_way(), 1.0, 2).unwrap();
    assert!(matches!(s, Steady::Solved { .. }), "{s:?}");
    let (d, i) = largest_solved_derivative(&plant, &y);
    assert!(d <= steady::TOL, "state {i}: dy/dt = {d:e}");
    let (f, v) = bands(&mut plant, &mut y, 30.0);
    assert!(f[0] >= 49.95 && f[1] <= 50.05 && v[0] >= 0.995 && v[1] <= 1.005, "f {f:?}, U {v:?}");
}

#[test]
fn a_start_at_rest_is_the_old_one_bit_for_bit() {
    // the paper's maneuver starts at rest with alpha_set = 0.3 from the first row
    let (_, y, s) = started(Params::default(), 0.3, 2).unwrap();
    assert_eq!(s, Steady::Off);
    let mut old = Plant::new(Params::default()).unwrap();
    old.inputs.alpha_set = [0.3; N_PROP];
    assert_eq!(y, old.initial_state().unwrap());
}

#[test]
fn an_operating_point_beyond_the_plant_is_refused_with_the_reason() {
    // 100 x the hotel load and the propulsion on KVLCC2's two sets (2 x 74.6 MW): 150 MW asked
    let mut plant = Plant::new(kvlcc2()).unwrap();
    plant.inputs.alpha_set = [1.0; N_PROP];
    plant.inputs.hotel_scale = 100.0;
    let e = plant.initialize(0.0).expect_err("refused").to_string();
    assert!(e.contains("no steady state") && e.contains("init.steady") && e.contains("beyond the plant"), "{e}");
}

#[test]
fn under_way_without_a_commanded_drive_keeps_the_old_start_and_says_why() {
    let (_, _, s) = started(kvlcc2(), 0.0, 2).unwrap();
    assert!(matches!(&s, Steady::Kept(w) if w.contains("coasts")), "{s:?}");
}

#[test]
fn the_trajectory_and_an_absent_thruster_are_not_solved() {
    let plant = Plant::new(kvlcc2()).unwrap();
    let u = plant.steady_unknowns();
    assert!(!u[layout::HULL + 3] && !u[layout::HULL + 4] && !u[layout::HULL + 5]);
    assert!(u[layout::HULL] && u[layout::HULL + 1] && u[layout::HULL + 2] && u[layout::GEN]);
    for h in 0..N_THR {
        assert_eq!(u[layout::OMEGA_TH + h], plant.thruster(h).is_some(), "thruster {h}");
    }
}


#[test]
fn kvlcc2_with_one_drive_off_starts_at_its_power_limit() {
    // the tandem shaft on one motor held at its power limit: the limiter is saturated at the
    // first guess (both drives' load on one), the continuation finds the point
    let mut plant = Plant::new(kvlcc2()).unwrap();
    plant.inputs.alpha_set = [1.0, 0.0];
    let (y, s) = plant.initialize(0.0).unwrap();
    let Steady::Solved { report, .. } = s else { panic!("{s:?}") };
    assert!(report.continuation, "{report:?}");
    let (d, i) = largest_solved_derivative(&plant, &y);
    assert!(d <= steady::TOL, "state {i}: dy/dt = {d:e}");
    let o = plant.outputs(0.0, &y);
    let p_pu = o.prop[0].m_pu * o.prop[0].omega_pu;
    assert!((p_pu - 1.05).abs() < 1e-3, "shaft power {p_pu} of rated (P_lim (1 + band) = 1.05)");
    assert_eq!(y[layout::OMEGA_M], y[layout::OMEGA_M + 1], "one shaft");
}

#[test]
fn a_thruster_running_at_the_start_is_solved_with_its_interlock_latched() {
    // the example vessel under way with the bow thruster on at full pitch from t = 0
    let mut plant = Plant::new(example_under_way()).unwrap();
    plant.inputs.alpha_set = [1.0; N_PROP];
    plant.inputs.thr_gamma_set[0] = 1.0;
    plant.inputs.thr_pitch_set[0] = 1.0;
    let (y, s) = plant.initialize(0.0).unwrap();
    assert!(matches!(s, Steady::Solved { .. }), "{s:?}");
    let (d, i) = largest_solved_derivative(&plant, &y);
    assert!(d <= steady::TOL, "state {i}: dy/dt = {d:e}");
    assert!(plant.thr_ready[0] && plant.sw.thr_permit[0], "interlock latched, start released");
    assert_eq!((y[layout::GAMMA_TH], y[layout::PITCH]), (1.0, 1.0));
    assert!(y[layout::OMEGA_TH] > 0.95 && y[layout::HULL + 2] != 0.0, "thruster up to speed, the ship turning");
}

/// The external hull (`hull.external`): the vessel's motion is an input, so the solve leaves the
/// hull's states at the imposed velocities and brings the plant (sets, converters, motors) to
/// rest at them; the free-running plant then holds its bus within the KVLCC2 bands' widths.
#[test]
fn the_external_hull_starts_the_plant_in_equilibrium_at_the_given_velocities() {
    let p = example_under_way();
    let v0 = p.ship.v0;
    let mut plant = Plant::new(Params { hull_external: true, ..p }).unwrap();
    plant.inputs.alpha_set = [0.8; N_PROP];
    plant.inputs.vessel.u = 0.9 * v0;
    plant.inputs.vessel.v = 0.3;
    let (mut y, s) = plant.initialize(0.0).unwrap();
    assert!(matches!(s, Steady::Solved { .. }), "{s:?}");
    let u = plant.steady_unknowns();
    assert!(!u[layout::HULL] && !u[layout::HULL + 1] && !u[layout::HULL + 2], "the hull's velocities are inputs");
    let b = *plant.bases();
    assert_eq!(y[layout::HULL] * b.speed, 0.9 * v0, "surge as imposed");
    assert!((y[layout::HULL + 1] * b.speed - 0.3).abs() < 1e-12, "sway as imposed");
    let (d, i) = largest_solved_derivative(&plant, &y);
    assert!(d <= steady::TOL, "state {i}: dy/dt = {d:e}");
    let (f, v) = bands(&mut plant, &mut y, 20.0);
    assert!(f[0] >= 49.95 && f[1] <= 50.05, "f {f:?}");
    assert!(v[0] >= 0.995 && v[1] <= 1.005, "U {v:?}");
}
