use super::*;
use crate::model::electrical::motor;
use crate::model::hydro::thruster;
use crate::units::Bases;

fn lim() -> PodLimits {
    let c = motor::ConvParams::default();
    PodLimits { p_max: c.p_lim, m_max: c.i_lim }
}

#[test]
fn pod_rating_is_the_bollard_thrust_at_the_power_limit() {
    let p = propeller::Params::default();
    let r = pod_rating(&p, &lim());
    // at J = 0: M = a_Q w², P = a_Q w³ <= 1 gives w = (1/a_Q)^(1/3) = 0.8419; the torque
    // limit M <= 1.2 gives w = sqrt(1.2/a_Q) = 0.8462: the power binds
    let w = (1.0 / p.a_q).powf(1.0 / 3.0);
    assert!((r.k_ahead - p.a_t).abs() < 1e-12);
    assert!((r.k_astern - p.astern_factor * p.a_t).abs() < 1e-12);
    assert!((r.rated_ahead - p.a_t * w * w).abs() < 1e-9, "{}", r.rated_ahead);
    assert!((r.rated_ahead - 1.3418).abs() < 1e-3);
    assert!((r.rated_astern - p.astern_factor * p.a_t * w * w).abs() < 1e-9);
    // a tighter torque limit binds instead: w = sqrt(0.9 / a_Q)
    let r = pod_rating(&p, &PodLimits { p_max: 1.0, m_max: 0.9 });
    assert!((r.rated_ahead - p.a_t * 0.9 / p.a_q).abs() < 1e-9);
}

#[test]
fn speed_reference_inverts_the_bollard_characteristic() {
    let p = propeller::Params::default();
    let l = lim();
    let r = pod_rating(&p, &l);
    for frac in [0.05, 0.25, 0.5, 0.9, 1.0] {
        for s in [1.0, -1.0] {
            let t = s * frac * if s > 0.0 { r.rated_ahead } else { r.rated_astern };
            let w = pod_speed_ref(&p, &r, &l, t, 0.0);
            assert_eq!(w.signum(), s);
            let got = propeller::thrust_torque(&p, w, 0.0).0;
            assert!((got - t).abs() < 1e-9 * t.abs().max(1.0), "T_ref {t}: thrust at w = {w} is {got}");
        }
    }
    // beyond the rating: the clamp, the speed of the rated thrust
    let w_max = pod_speed_ref(&p, &r, &l, 10.0, 0.0);
    assert!((w_max - (1.0 / p.a_q).powf(1.0 / 3.0)).abs() < 1e-9);
    assert_eq!(pod_clamp(&r, 10.0), r.rated_ahead);
    assert_eq!(pod_clamp(&r, -10.0), -r.rated_astern);
    assert_eq!(pod_speed_ref(&p, &r, &l, 0.0, 0.3), 0.0);
    assert_eq!(pod_speed_ref(&p, &r, &l, f64::NAN, 0.3), 0.0);
}

#[test]
fn speed_reference_respects_power_and_torque_at_the_present_advance() {
    let p = propeller::Params::default();
    let l = lim();
    let r = pod_rating(&p, &l);
    // turning ahead while the ship goes astern (Q4) loads the screw more than at rest
    let v = -0.5;
    let w = pod_speed_ref(&p, &r, &l, r.rated_ahead, v);
    let (_, m) = propeller::thrust_torque(&p, w, v);
    assert!(m * w <= l.p_max + 1e-12 && m <= l.m_max + 1e-12);
    let (_, m2) = propeller::thrust_torque(&p, w * (1.0 + 1e-6), v);
    assert!(m2 * w * (1.0 + 1e-6) > l.p_max || m2 > l.m_max, "the limit is the largest such speed");
    assert!(w < pod_speed_ref(&p, &r, &l, r.rated_ahead, 0.0));
    // ahead under way the screw is lighter: rated speed is allowed, and the thrust there
    // is below the J = 0 value the set-point asked for (speed control's thrust loss)
    let w = pod_speed_limit(&p, &l, 1.0, 1.0);
    assert_eq!(w, 1.0);
    assert!(pod_available(&p, &l, 1.0, 1.0) < pod_available(&p, &l, 1.0, 0.0));
    // no power, no thrust
    assert_eq!(pod_available(&p, &PodLimits { p_max: 0.0, m_max: 1.2 }, 1.0, 0.0), 0.0);
    // half the power: the speed falls by 2^(1/3), the bollard thrust by 2^(2/3)
    let half = pod_available(&p, &PodLimits { p_max: 0.5, m_max: 1.2 }, 1.0, 0.0);
    assert!((half / r.rated_ahead - 0.5f64.powf(2.0 / 3.0)).abs() < 1e-9);
}

#[test]
fn slip_compensation_puts_the_motor_torque_on_the_propeller_torque() {
    let p = propeller::Params::default();
    let m = motor::MotorParams::default();
    let c = motor::ConvParams::default();
    // the rated point: alpha = 1 exactly
    assert!((alpha_of_speed(&p, m.s_r, 1.0, 1.0) - 1.0).abs() < 1e-12);
    assert_eq!(alpha_of_speed(&p, m.s_r, 0.0, 0.5), 0.0);
    for (w, v) in [(0.3, 0.0), (0.6, 0.0), (0.84, 0.0), (0.9, 0.5), (-0.6, 0.0), (-0.5, 0.3)] {
        let a = alpha_of_speed(&p, m.s_r, w, v);
        let mp = motor::operating_point(&m, a, motor::gamma_of_alpha(&c, a, true), w);
        let load = propeller::thrust_torque(&p, w, v).1;
        // the motor at (alpha, w) carries the load within 10 % of it (flux off rated at low
        // frequency and the circuit's curvature): a speed error of 10 % of the slip
        assert!((mp.torque_pu - load).abs() <= 0.1 * load.abs(), "w {w}, v {v}: motor {} load {load}", mp.torque_pu);
    }
}

fn bow() -> thruster::Params {
    thruster::Params::bow()
}

#[test]
fn tunnel_rated_thrust_is_the_thruster_model_at_full_pitch() {
    let tp = bow();
    let b = Bases { length: 65.1, speed: 6.69, force: 290e3 };
    let f = thruster::forces(&tp, &b, tp.pd_max, tp.n0, 0.0, 0.0);
    assert!((tunnel_rated_n(&tp) - f.t_th_n).abs() < 1e-9 * f.t_th_n, "{} vs {}", tunnel_rated_n(&tp), f.t_th_n);
    // and the thruster absorbs its rated power there (its design point)
    let p = 2.0 * std::f64::consts::PI * tp.n0 * f.torque_nm;
    assert!((p / tp.power_rated_w - 1.0).abs() < 1e-6, "{p}");
}

#[test]
fn tunnel_pitch_gives_the_thrust_asked_for() {
    let tp = bow();
    let b = Bases { length: 65.1, speed: 6.69, force: 290e3 };
    let rated = tunnel_rated_n(&tp);
    for frac in [0.02, 0.1, 0.3, 0.5, 0.8, 0.99] {
        for s in [1.0, -1.0] {
            let t = s * frac * rated;
            let pd = tunnel_pitch(&tp, t, 1.0);
            assert_eq!(pd.signum(), s);
            assert!(pd.abs() <= tp.pd_max);
            let f = thruster::forces(&tp, &b, pd, tp.n0, 0.0, 0.0);
            assert!((f.t_th_n - t).abs() < 1e-6 * rated, "{t}: {}", f.t_th_n);
        }
    }
    // at a speed off rated the pitch gives the thrust at that speed, n = 1.02 n_0
    let t = 0.5 * rated;
    let f = thruster::forces(&tp, &b, tunnel_pitch(&tp, t, 1.02), 1.02 * tp.n0, 0.0, 0.0);
    assert!((f.t_th_n - t).abs() < 1e-6 * rated, "{}", f.t_th_n);
    // at a speed above rated the rated thrust needs less than full pitch
    assert!(tunnel_pitch(&tp, rated, 1.02) < tp.pd_max);
    // the characteristic rises with the pitch: the inverse is unique
    let mut last = -1.0;
    for i in 0..=200 {
        let k = kp_bollard(&tp, tp.pd_max * i as f64 / 200.0);
        assert!(k > last, "k_p falls at step {i}");
        last = k;
    }
    assert_eq!(tunnel_pitch(&tp, 2.0 * rated, 1.0), tp.pd_max);
    assert_eq!(tunnel_pitch(&tp, -2.0 * rated, 1.0), -tp.pd_max);
    assert_eq!(tunnel_pitch(&tp, 0.0, 1.0), 0.0);
    assert_eq!(tunnel_pitch(&tp, f64::NAN, 1.0), 0.0);
    assert_eq!(tunnel_available_n(&tp, 1.0, false), 0.0);
    assert!((tunnel_available_n(&tp, 0.9, true) - 0.81 * rated).abs() < 1e-9 * rated);
}

#[test]
fn illinois_finds_the_pitch_in_few_evaluations() {
    let tp = bow();
    let top = kp_bollard(&tp, tp.pd_max);
    let mut worst = 0;
    for i in 1..100 {
        let target = top * i as f64 / 100.0;
        let n = std::cell::Cell::new(0);
        let x = invert_rising(
            |x| {
                n.set(n.get() + 1);
                kp_bollard(&tp, x) - target
            },
            0.0,
            tp.pd_max,
        );
        assert!((kp_bollard(&tp, x) - target).abs() <= 1e-12 * top, "{i}: {x}");
        worst = worst.max(n.get());
    }
    assert!(worst <= 16, "{worst} evaluations");
    eprintln!("Illinois: at most {worst} evaluations");
}

#[test]
fn four_quadrant_propeller_is_inverted_the_same_way() {
    let p = propeller::Params { four_quadrant: true, ..propeller::Params::default() };
    let l = lim();
    let r = pod_rating(&p, &l);
    assert!(r.k_ahead > 0.0 && r.k_astern > 0.0 && r.rated_ahead < r.k_ahead);
    for t in [0.3 * r.rated_ahead, r.rated_ahead, -0.6 * r.rated_astern] {
        let w = pod_speed_ref(&p, &r, &l, t, 0.0);
        let (got, m) = propeller::thrust_torque(&p, w, 0.0);
        assert!((got - t).abs() < 1e-9 * t.abs(), "{t}: {got}");
        assert!((m * w).abs() <= l.p_max * (1.0 + 1e-9) && m.abs() <= l.m_max * (1.0 + 1e-9));
    }
}
