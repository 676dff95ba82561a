//! Tests of `genset.rs`.

use super::*;
use crate::units::KNOT;

fn bases() -> Bases {
    Bases { length: 65.1, speed: 13.0 * KNOT, force: 290.0e3 }
}

fn rk4_step(p: &Params, b: &Bases, x: &State, y: C64, h: f64) -> State {
    let f = |s: &[f64; N]| {
        let st = State::from_array(*s);
        derivatives(p, b, &st, &solve_bus(p, &st, y), 1.0, 1.0).to_array()
    };
    let x0 = x.to_array();
    let add = |a: &[f64; N], k: &[f64; N], c: f64| {
        let mut r = *a;
        for i in 0..N {
            r[i] += c * k[i];
        }
        r
    };
    let k1 = f(&x0);
    let k2 = f(&add(&x0, &k1, h / 2.0));
    let k3 = f(&add(&x0, &k2, h / 2.0));
    let k4 = f(&add(&x0, &k3, h));
    let mut r = x0;
    for i in 0..N {
        r[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    State::from_array(r)
}

/// Simulates `t_end` seconds from `x0` with the load `y` from t = 0; returns
/// (t (s), ω̄_D, U_G) samples.
fn simulate(p: &Params, x0: State, y: C64, t_end: f64) -> Vec<(f64, f64, f64)> {
    let b = bases();
    let h_s = 1.0e-3;
    let h = h_s / b.time();
    let mut x = x0;
    let mut out = vec![(0.0, x.omega_d, solve_bus(p, &x, y).u_g)];
    let n = (t_end / h_s).round() as usize;
    for k in 1..=n {
        x = rk4_step(p, &b, &x, y, h);
        out.push((k as f64 * h_s, x.omega_d, solve_bus(p, &x, y).u_g));
    }
    out
}

#[test]
fn terminal_voltage_by_hand() {
    // E'_q = 1, X'_d = 0.25, Y = 0.8 − j0.6:
    // 1 + jX'_dY = 1 + j0.25(0.8 − j0.6) = 1.15 + j0.2, |.|² = 1.3625
    // I = Y/(1.15 + j0.2) = (0.8 − j0.6)(1.15 − j0.2)/1.3625 = (0.8 − j0.85)/1.3625
    let p = Params { x_dp: 0.25, ..Params::default() };
    let x = State { omega_d: 1.0, eq_p: 1.0, ..State::default() };
    let bus = solve_bus(&p, &x, C64::new(0.8, -0.6));
    let u = 1.0 / 1.3625f64.sqrt();
    assert!((bus.u_g - u).abs() < 1e-12, "U_G {}", bus.u_g);
    assert!((bus.u_g - 0.856_706).abs() < 1e-6);
    let (iq, id) = (0.8 / 1.3625, 0.85 / 1.3625);
    assert!((bus.i_q - iq).abs() < 1e-12 && (bus.i_d - id).abs() < 1e-12);
    // Inductive load: I_d demagnetising, U_G < E'_q.
    assert!(bus.i_d > 0.0 && bus.u_g < 1.0);
    assert!((bus.u_q - (1.0 - 0.25 * id)).abs() < 1e-12);
    assert!((bus.u_d - 0.25 * iq).abs() < 1e-12);
    // P = G U², Q = B U² (a different formula from U·I*).
    assert!((bus.p_g - 0.8 * u * u).abs() < 1e-12);
    assert!((bus.q_g - 0.6 * u * u).abs() < 1e-12);
    assert!((bus.i_g - (0.8f64.hypot(0.6) * u)).abs() < 1e-12);
    // Engine-base torque at ω̄ = 1: P̄ S_G / P_D.
    assert!((bus.m_g - bus.p_g * 2250.0 / 1950.0).abs() < 1e-12);
    // Capacitive load: magnetising, U_G > E'_q.
    let cap = solve_bus(&p, &x, C64::new(0.0, 0.5));
    assert!(cap.i_d < 0.0);
    // 1/|1 + j0.25·j0.5| = 1/0.875
    assert!((cap.u_g - 1.0 / 0.875).abs() < 1e-12);
    // No load.
    let nl = solve_bus(&p, &x, C64::ZERO);
    assert_eq!((nl.u_g, nl.i_g, nl.p_g, nl.m_g), (1.0, 0.0, 0.0, 0.0));
    // Torque at reduced speed: M̄_G = P̄_G S/(P_D ω̄).
    let slow = solve_bus(&p, &State { omega_d: 0.9, ..x }, C64::new(0.8, -0.6));
    assert!((slow.m_g - 0.8 * u * u * 2250.0 / (1950.0 * 0.9)).abs() < 1e-12);
}

#[test]
fn n_d_by_hand() {
    // J from H = 1.8 s: N_D = P_D (L/v0) / (J ω0²) = P_D (L/v0) / (2 H S_G).
    let p = Params::default();
    let tb = 65.1 / (13.0 * 1852.0 / 3600.0);
    let expect = 1950.0 / (2.0 * 1.8 * 2250.0) * tb;
    assert!((n_d(&p, &bases()) - expect).abs() < 1e-12);
    assert!((n_d(&p, &bases()) - 2.3434).abs() < 1e-4);
    assert!((p.h_inertia_s() - 1.8).abs() < 1e-12);
    assert!((p.j_kg_m2 - 738.63).abs() < 0.01);
    assert!((p.i_rated_a() - 2250.0e3 / (3.0f64.sqrt() * 690.0)).abs() < 1e-9);
}

#[test]
fn steady_state_has_zero_derivatives() {
    let b = bases();
    let y = C64::new(0.3, -0.2);
    let cases = [
        Params::default(),
        Params { k_fb: 0.04, xi_ref: 0.0, ..Params::default() },
        Params { avr_pi: false, ..Params::default() },
    ];
    for p in cases {
        let x = steady_state(&p, &b, y, 1.0, 1.0).expect("steady state");
        let bus = solve_bus(&p, &x, y);
        let d = derivatives(&p, &b, &x, &bus, 1.0, 1.0).to_array();
        for (i, v) in d.iter().enumerate() {
            assert!(v.abs() < 1e-12, "d[{i}] = {v} for {p:?}");
        }
        // Rack = generator torque on the engine base.
        assert!((x.xi - bus.m_g).abs() < 1e-12);
        if p.avr_pi {
            assert!((bus.u_g - 1.0).abs() < 1e-12);
        } else {
            // Proportional AVR: steady-state error E_fd/K_A.
            assert!((1.0 - bus.u_g - x.e_fd / p.k_a).abs() < 1e-12);
            assert!(1.0 - bus.u_g > 0.05);
        }
        if p.k_fb > 0.0 {
            // Droop: ω̄ = ω̄_set − K_fb ξ.
            assert!((x.omega_d - (1.0 - 0.04 * x.xi)).abs() < 1e-12);
        } else {
            assert_eq!(x.omega_d, 1.0);
        }
    }
    // Unloaded set: rack 0, E_fd = E'_q = U_set.
    let x = steady_state(&Params::default(), &b, C64::ZERO, 1.0, 1.0).unwrap();
    assert_eq!((x.xi, x.eq_p, x.e_fd), (0.0, 1.0, 1.0));
}

#[test]
fn steady_state_rejects_overload_and_reverse_power() {
    let (p, b) = (Params::default(), bases());
    // 1.2 × the engine's power as a resistive load: rack 1.2 > 1.1.
    let g = 1.2 * 1950.0 / 2250.0;
    assert!(steady_state(&p, &b, C64::real(g), 1.0, 1.0).is_err());
    // Just within: rack 1.05.
    let x = steady_state(&p, &b, C64::real(1.05 * 1950.0 / 2250.0), 1.0, 1.0).unwrap();
    assert!((x.xi - 1.05).abs() < 1e-12);
    assert!(steady_state(&p, &b, C64::real(-0.1), 1.0, 1.0).is_err());
    assert!(steady_state(&p, &b, C64::new(f64::NAN, 0.0), 1.0, 1.0).is_err());
    // Excitation ceiling: a 3 pu inductive load needs E_fd > 5.
    assert!(steady_state(&p, &b, C64::new(0.0, -3.0), 1.0, 1.0).is_err());
}

#[test]
fn rack_limits_hold_without_windup() {
    let (p, b) = (Params::default(), bases());
    let y = C64::real(0.5);
    // Rack at the upper limit with the speed low: the rack must not move up.
    let x = State { omega_d: 0.9, xi: p.xi_max, y_is: 0.0, eq_p: 1.0, e_fd: 1.0, x_avr: 1.0 };
    let d = derivatives(&p, &b, &x, &solve_bus(&p, &x, y), 1.0, 1.0);
    assert_eq!(d.xi, 0.0);
    assert_eq!(engine_torque(&p, 1.3), 1.1);
    assert_eq!(engine_torque(&p, -0.2), 0.0);
    // Rack at 0 with the speed high: stays.
    let x0 = State { omega_d: 1.05, xi: 0.0, ..x };
    assert_eq!(derivatives(&p, &b, &x0, &solve_bus(&p, &x0, y), 1.0, 1.0).xi, 0.0);
    // Far from the set-point the rate limit binds: |dξ/dt| = 5 /s → 5·L/v0 per unit T.
    let x1 = State { omega_d: 0.6, xi: 0.5, ..x };
    let d1 = derivatives(&p, &b, &x1, &solve_bus(&p, &x1, y), 1.0, 1.0);
    assert!((d1.xi - 5.0 * b.time()).abs() < 1e-9);
    // (P22) at the limit: dω̄/dT = N_D (1.1 − M̄_G).
    let bus = solve_bus(&p, &x, y);
    assert!((d.omega_d - n_d(&p, &b) * (1.1 - bus.m_g)).abs() < 1e-12);
}

/// Class load test (voltage): 50 % of rated kVA at pf 0.4 switched onto an unloaded set.
/// Class limits (docs/model.md §15): dip ≤ 15 %, back within ±3 % of rated in 1.5 s.
#[test]
fn class_test_voltage_dip_50pct_kva_pf04() {
    let (p, b) = (Params::default(), bases());
    let x0 = steady_state(&p, &b, C64::ZERO, 1.0, 1.0).unwrap();
    let (s, pf) = (0.5, 0.4);
    let y = C64::new(s * pf, -s * (1.0f64 - pf * pf).sqrt());
    let r = simulate(&p, x0, y, 6.0);
    let u_min = r.iter().map(|v| v.2).fold(f64::INFINITY, f64::min);
    // Immediate dip from the transient reactance alone: 1/|1 + jX'_d Y| (E'_q = 1).
    let u0 = 1.0 / (C64::ONE + (y * 0.25).mul_j()).norm();
    assert!((r[0].2 - u0).abs() < 1e-12);
    assert!((u0 - 0.8963).abs() < 1e-4);
    assert!(1.0 - u_min <= 0.15, "dip {}", 1.0 - u_min);
    // E'_q first decays at (X_d − X'_d) I_d / T'_d0 until the field forcing acts; the
    // exciter (T_A = 0.1 s) acts within ≈ 2 T_A, which bounds the further sag.
    let bus0 = solve_bus(&p, &x0, y);
    let sag_rate = (p.x_d - p.x_dp) * bus0.i_d / p.t_d0p_s;
    assert!(u_min < u0, "no further sag at all: {u_min} vs {u0}");
    assert!(u_min > u0 - sag_rate * 2.0 * p.t_a_s * u0, "u_min {u_min} vs {u0}");
    let last_out = r.iter().filter(|v| (v.2 - 1.0).abs() > 0.03).map(|v| v.0).fold(0.0, f64::max);
    eprintln!("voltage test: dip {:.4} (initial {:.4}), outside ±3 % until {last_out:.3} s", 1.0 - u_min, 1.0 - u0);
    assert!(last_out <= 1.5, "voltage outside ±3 % until t = {last_out} s");
    // PI AVR: no steady-state error.
    assert!((r.last().unwrap().2 - 1.0).abs() < 1e-3);
}

/// Class load test (frequency): a 50 % active-power step (50 % of the engine's 1950 kW,
/// i.e. more than 50 % of the generator's 1800 kW) at pf 1 onto an unloaded set.
/// Class limits: dip ≤ 10 %, back within ±1 % in 5 s.
#[test]
fn class_test_frequency_dip_50pct_power() {
    let (p, b) = (Params::default(), bases());
    let x0 = steady_state(&p, &b, C64::ZERO, 1.0, 1.0).unwrap();
    let y = C64::real(0.5 * 1950.0 / 2250.0);
    let r = simulate(&p, x0, y, 15.0);
    let w_min = r.iter().map(|v| v.1).fold(f64::INFINITY, f64::min);
    // Bound from the first instants: the speed cannot fall faster than the initial
    // deceleration N_D·M̄_G (rack at 0), so after 0.1 s ω̄ ≥ 1 − 0.1 s · M̄_G/T_j.
    let t_j = 2.0 * 1.8 * 2250.0 / 1950.0;
    let m_g0 = solve_bus(&p, &x0, y).m_g;
    assert!((m_g0 - 0.5).abs() < 0.01);
    let w_01 = r.iter().find(|v| v.0 >= 0.1 - 1e-9).unwrap().1;
    assert!(w_01 >= 1.0 - 0.1 * m_g0 / t_j - 1e-9);
    assert!(1.0 - w_min <= 0.10, "dip {}", 1.0 - w_min);
    assert!(1.0 - w_min > 0.03, "dip {} implausibly small", 1.0 - w_min);
    let last_out = r.iter().filter(|v| (v.1 - 1.0).abs() > 0.01).map(|v| v.0).fold(0.0, f64::max);
    eprintln!("frequency test: dip {:.4}, outside ±1 % until {last_out:.3} s", 1.0 - w_min);
    assert!(last_out <= 5.0, "frequency outside ±1 % until t = {last_out} s");
    // Isochronous governor: no steady-state speed error; rack = generator torque.
    assert!((r.last().unwrap().1 - 1.0).abs() < 1e-3);
}

#[test]
fn state_array_round_trip() {
    let x = State { omega_d: 1.0, xi: 0.2, y_is: 0.01, eq_p: 1.1, e_fd: 1.9, x_avr: 1.8 };
    assert_eq!(State::from_array(x.to_array()), x);
    assert_eq!(State::from_slice(&[1.0, 0.2, 0.01, 1.1, 1.9, 1.8, 99.0]), Some(x));
    assert_eq!(State::from_slice(&[1.0, 0.2]), None);
}

/// The AVR's integrator rate is continuous across the ceiling (back-calculation, no jump
/// as with conditional integration), and equals the PI law within the ceiling.
#[test]
fn avr_integrator_rate_is_continuous_at_the_limits() {
    let p = Params::default();
    let at = |x_avr: f64, err: f64| avr_output(&p, &State { x_avr, ..State::from_array([0.0; 6]) }, err);
    for (limit, err) in [(p.e_fd_min, -0.04), (p.e_fd_max, 0.04)] {
        // x_avr that puts the unlimited output v = K_A err + x_avr on the limit.
        let x0 = limit - p.k_a * err;
        let (below, above) = (at(x0 - 1e-9, err), at(x0 + 1e-9, err));
        assert!((below.1 - above.1).abs() < 1e-8, "jump {below:?} / {above:?} at {limit}");
        // Pushing outward (conditional integration would give 0 on one side, K_A err/T_I on the other).
        assert!((below.1 - p.k_a * err / p.t_i_s).abs() < 1e-8);
    }
    // Within the ceiling: the PI law as designed, output unlimited.
    let (u_r, d) = at(2.0, 0.01);
    assert_eq!((u_r, d), (2.0 + p.k_a * 0.01, p.k_a * 0.01 / p.t_i_s));
    // On the lower limit: the integrator relaxes to the limit, (E_fd_min − x_avr)/T_I.
    let (u_r, d) = at(2.0, -0.2);
    assert_eq!(u_r, p.e_fd_min);
    assert!((d - (p.e_fd_min - 2.0) / p.t_i_s).abs() < 1e-12);
}

/// No windup: after 10 s of a voltage overshoot that holds u_r on E_fd_min, the integrator
/// has been pulled to the limit (not below it), and u_r leaves the limit as soon as the
/// error turns positive.
#[test]
fn avr_does_not_wind_up_on_the_lower_limit() {
    let p = Params::default();
    let mut x = State { x_avr: 2.4, ..State::from_array([0.0; 6]) };
    let h = 1e-3;
    for _ in 0..10_000 {
        x.x_avr += h * avr_output(&p, &x, -0.2).1;
    }
    // Exact: x_avr(t) = E_fd_min + (2.4 − E_fd_min) e^(−t/T_I); explicit Euler within 1e-4.
    let exact = p.e_fd_min + (2.4 - p.e_fd_min) * (-10.0 / p.t_i_s).exp();
    assert!((x.x_avr - exact).abs() < 1e-4 && x.x_avr >= p.e_fd_min, "{}", x.x_avr);
    // An unlimited integrator would have run to 2.4 − 10 s · K_A · 0.2/T_I = −47.6 (wound
    // up, u_r held on the limit long after); here a small positive error lifts u_r at once.
    let (u_r, _) = avr_output(&p, &x, 0.01);
    assert!(u_r > p.e_fd_min + 0.2, "{u_r}");
}

#[test]
fn validate_rejects_bad_parameters() {
    assert!(Params::default().validate().is_ok());
    assert!(Params { x_d: 0.2, ..Params::default() }.validate().is_err());
    assert!(Params { e_fd_min: 6.0, ..Params::default() }.validate().is_err());
    assert!(Params { t_sp_s: 0.0, ..Params::default() }.validate().is_err());
    assert!(Params { j_kg_m2: f64::NAN, ..Params::default() }.validate().is_err());
}
