//! The energies integrated inside the plant (docs/model.md §16b.2, `energy.rs`): exact on a
//! constant power, equal to a fine quadrature of the sampled power, independent of the
//! communication step where the host's own trapezoid of its samples is not, and part of the
//! discrete state.

use super::*;
use crate::model::tracking::energy::EnergyOut;
use crate::solver::{Rkm, Tolerances};

/// A run as the FMI layer makes it (inputs applied at every communication point `k dt`), the
/// trip command of set 2 from `t_trip` on; returns the outputs at every communication point.
fn run(inputs: Inputs, t_trip: f64, t_end: f64, dt: f64) -> (Plant, Vec<(f64, Outputs)>) {
    run_tol(inputs, t_trip, t_end, dt, Tolerances::default())
}

fn run_tol(inputs: Inputs, t_trip: f64, t_end: f64, dt: f64, tol: Tolerances) -> (Plant, Vec<(f64, Outputs)>) {
    let params = Params { pms: crate::model::electrical::pms::Params { enabled: false, ..Default::default() }, ..Params::default() };
    let mut plant = Plant::new(params).unwrap();
    plant.inputs = inputs;
    let mut y = plant.initial_state().unwrap();
    let mut rkm = Rkm::<N_STATES>::new(tol);
    let (mut t, mut k) = (0.0, 0u64);
    let mut inputs = inputs;
    plant.set_inputs(inputs, t, &mut y);
    let mut samples = vec![(t, plant.outputs(t, &y))];
    while t < t_end - 1e-12 {
        k += 1;
        inputs.trip_cmd[1] = t >= t_trip - 1e-12;
        plant.set_inputs(inputs, t, &mut y);
        let te = (k as f64 * dt).min(t_end);
        rkm.integrate(&mut plant, &mut t, &mut y, te).expect("step");
        samples.push((t, plant.outputs(t, &y)));
    }
    plant.take_events();
    (plant, samples)
}

/// The host's way: the trapezoid of its samples of the powers.
fn host_trapezoid(s: &[(f64, Outputs)]) -> EnergyOut {
    let mut e = EnergyOut::default();
    for w in s.windows(2) {
        let ((t0, a), (t1, b)) = (&w[0], &w[1]);
        let tr = |p: f64, q: f64| 0.5 * (p + q) * (t1 - t0);
        for k in 0..MAX_SETS {
            e.gen_j[k] += tr(a.genset[k].p_w, b.genset[k].p_w);
        }
        for j in 0..N_PROP {
            e.prop_in_j[j] += tr(a.prop[j].p_in_w, b.prop[j].p_in_w);
        }
        for h in 0..N_THR {
            e.thr_in_j[h] += tr(a.thr[h].p_in_w, b.thr[h].p_in_w);
        }
        e.hotel_j += tr(a.hotel_p_w, b.hotel_p_w);
    }
    e
}

fn total_gen(e: &EnergyOut) -> f64 {
    e.gen_j.iter().sum()
}

/// Both drives at 0.87 and the bow thruster from rest: a varying load.
fn loaded() -> Inputs {
    let mut i = Inputs { alpha_set: [0.87; N_PROP], ..Inputs::default() };
    i.thr_gamma_set[0] = 1.0;
    i
}

#[test]
fn hotel_load_alone_on_a_steady_bus_gives_p_times_t() {
    let (plant, s) = run(Inputs::default(), f64::INFINITY, 100.0, 1.0);
    let (t, o) = s.last().unwrap();
    let p = o.hotel_p_w;
    assert!((p - 300e3).abs() < 1e-6 * 300e3, "{p}");
    // the initial steady state is exact to ~1e-12 in the derivatives, but the integrator's
    // tolerance lets the power drift by ~5e-8 of itself over the run (0.014 W): E = P T
    // within that drift times T, plus rounding
    let drift = s.iter().map(|(_, o)| (o.hotel_p_w - p).abs()).fold(0.0, f64::max);
    assert!(drift < 1e-6 * p, "{drift}");
    let bound = drift * t + 1e-13 * p * t;
    let e = plant.energy.outputs();
    assert!((e.hotel_j - p * t).abs() <= bound, "{} vs {} (bound {bound})", e.hotel_j, p * t);
    // the sets deliver exactly the hotel load (no other load, lossless bus)
    let g_drift = s.iter().map(|(_, o)| (o.genset[0].p_w + o.genset[1].p_w - p).abs()).fold(0.0, f64::max);
    assert!((total_gen(&e) - p * t).abs() <= g_drift * t + 1e-13 * p * t, "{} vs {}", total_gen(&e), p * t);
    assert_eq!((e.prop_in_j, e.thr_in_j), ([0.0; N_PROP], [0.0; N_THR]));
}

#[test]
fn a_varying_load_matches_a_fine_quadrature_of_its_samples() {
    let (plant, s) = run(loaded(), f64::INFINITY, 20.0, 0.002);
    let (fine, e) = (host_trapezoid(&s), plant.energy.outputs());
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    eprintln!("20 s from rest: sets {:.9e} J (0.002 s samples {:.9e} J), pods {:.6e} J, bow {:.6e} J", total_gen(&e), total_gen(&fine), e.prop_in_j[0], e.thr_in_j[0]);
    eprintln!("rel: sets {:.2e} pod1 {:.2e} bow {:.2e} hotel {:.2e}", rel(total_gen(&e), total_gen(&fine)), rel(e.prop_in_j[0], fine.prop_in_j[0]), rel(e.thr_in_j[0], fine.thr_in_j[0]), rel(e.hotel_j, fine.hotel_j));
    assert!(e.prop_in_j[0] > 1e6 && e.thr_in_j[0] > 1e5, "a real load: {e:?}");
    // (measured: 1.9e-9, 2.2e-9, 2.3e-10, 2.3e-10; the host's trapezoid of 0.002 s samples
    // is the coarser of the two: the FMU's points include every communication point)
    assert!(rel(total_gen(&e), total_gen(&fine)) < 1e-8, "{}", rel(total_gen(&e), total_gen(&fine)));
    for j in 0..N_PROP {
        assert!(rel(e.prop_in_j[j], fine.prop_in_j[j]) < 1e-8);
    }
    assert!(rel(e.thr_in_j[0], fine.thr_in_j[0]) < 1e-8 && rel(e.hotel_j, fine.hotel_j) < 1e-8);
}

/// With a trip of set 2 by command at 20 s and the remaining set's under-frequency trip
/// located inside a step (PMS off: blackout), 40 s at communication steps 0.05 s and 1 s.
#[test]
fn the_energies_do_not_depend_on_the_communication_step_the_host_trapezoid_does() {
    let (fine, s_fine) = run(loaded(), 20.0, 40.0, 0.05);
    let (coarse, s_coarse) = run(loaded(), 20.0, 40.0, 1.0);
    let (a, b) = (fine.energy.outputs(), coarse.energy.outputs());
    let (h_fine, h_coarse) = (host_trapezoid(&s_fine), host_trapezoid(&s_coarse));
    let rel = |x: f64, y: f64| (x - y).abs() / y.abs();
    let fmu = rel(total_gen(&b), total_gen(&a));
    let host = rel(total_gen(&h_coarse), total_gen(&a));
    eprintln!(
        "sets: FMU {:.9e} J (0.05 s) {:.9e} J (1 s), rel {fmu:.2e}; host trapezoid {:.9e} J (0.05 s) {:.9e} J (1 s), rel {host:.2e}",
        total_gen(&a), total_gen(&b), total_gen(&h_fine), total_gen(&h_coarse)
    );
    eprintln!("bow: FMU {:.9e} / {:.9e} J, host 1 s {:.9e} J", a.thr_in_j[0], b.thr_in_j[0], h_coarse.thr_in_j[0]);
    assert!(s_fine.last().unwrap().1.blackout, "the scenario ends in a blackout");
    // (measured 2.5e-7: the run itself differs at the solver's tolerance, rtol 1e-6)
    assert!(fmu < 1e-6, "{fmu}");
    // the bow thruster's start transient (its power falls at 3 MW/s near 6.4 s) is where the
    // trapezoid over the integrator's steps errs most: 1.9e-5 of its energy between the
    // two runs (it shrinks with the tolerance: `the_thruster_s_difference_is_the_tolerance_s`)
    assert!(rel(b.thr_in_j[0], a.thr_in_j[0]) < 5e-5, "{a:?} {b:?}");
    assert_eq!((a.thr_in_j[1], b.thr_in_j[1]), (0.0, 0.0));
    for j in 0..N_PROP {
        assert!(rel(b.prop_in_j[j], a.prop_in_j[j]) < 1e-6);
    }
    assert!(host > 100.0 * fmu.max(1e-9), "the host's 1 s trapezoid is off by {host:.2e} only");
}

#[test]
fn the_energies_are_discrete_state() {
    let (plant, _) = run(loaded(), 20.0, 25.0, 0.5);
    let d = plant.discrete();
    let mut other = Plant::new(plant.params).unwrap();
    other.set_discrete(&d).unwrap();
    assert_eq!(other.energy, plant.energy);
    assert_eq!(other.energy.outputs(), plant.energy.outputs());
    assert!(total_gen(&other.energy.outputs()) > 1e7);
    let mut bad = d;
    bad[ENERGY_AT] = 2.0;
    assert!(other.set_discrete(&bad).is_err(), "an invalid flag is refused");
}




/// The difference between communication steps 0.05 s and 1 s of the bow thruster's energy
/// over its start (20 s from rest) shrinks with the integrator's tolerance (the steps and
/// their trapezoid's error with them): measured 5.3e-5 at rtol 1e-6, 2.9e-6 at 1e-8.
#[test]
fn the_thruster_s_difference_is_the_tolerance_s() {
    let diff = |rtol: f64| {
        let tol = Tolerances { rtol, atol: rtol / 100.0, ..Tolerances::default() };
        let (a, _) = run_tol(loaded(), f64::INFINITY, 20.0, 0.05, tol);
        let (b, _) = run_tol(loaded(), f64::INFINITY, 20.0, 1.0, tol);
        let (x, y) = (a.energy.outputs().thr_in_j[0], b.energy.outputs().thr_in_j[0]);
        ((x - y) / x).abs()
    };
    let (d6, d8) = (diff(1e-6), diff(1e-8));
    assert!(d6 < 1e-4 && d8 < d6 / 5.0, "{d6:.2e} at rtol 1e-6, {d8:.2e} at 1e-8");
}
