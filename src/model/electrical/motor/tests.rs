//! Tests of the motor circuit (`motor.rs`) and the converter and soft starter (`converter.rs`).

use super::*;
use crate::model::electrical::genset;
use crate::units::KNOT;

/// The operating point scaled from the unit-voltage circuit equals the direct solution.
#[test]
fn operating_point_scaled_equals_the_direct_solution() {
    let p = MotorParams::default();
    let rated = p.rated();
    for &alpha in &[-0.7, -0.01, 0.0, 0.02, 0.3, 1.0, 1.2] {
        for &omega in &[-0.5, 0.0, 0.29, 0.98, 1.1] {
            for &u in &[0.0, 0.05, 0.6, 1.0, 1.07] {
                let a = operating_point_rated(&p, &rated, alpha, u, omega);
                let unit = unit_circuit(&p, alpha, omega);
                let b = operating_point_scaled(&p, &rated, &unit, u, omega);
                let pairs = [
                    (a.torque_pu, b.torque_pu),
                    (a.i_pu, b.i_pu),
                    (a.beta, b.beta),
                    (a.flux_pu, b.flux_pu),
                    (a.p_in_w, b.p_in_w),
                    (a.q_in_var, b.q_in_var),
                    (a.losses_w, b.losses_w),
                    (a.y_in.re, b.y_in.re),
                    (a.y_in.im, b.y_in.im),
                ];
                for (x, z) in pairs {
                    assert!((x - z).abs() <= 1e-12 * (1.0 + x.abs()), "α {alpha} ω {omega} u {u}: {x} vs {z}");
                }
                assert_eq!(unit.admittance(&rated), motor_admittance_rated(&p, &rated, alpha, omega));
            }
        }
    }
}

/// The converter's rate without a power-management command.
fn alpha_rate(c: &ConvParams, b: &Bases, alpha: f64, set: f64, i: f64, p: f64, beta: f64) -> f64 {
    alpha_rate_pms(c, b, alpha, set, i, p, beta, &PowerCommand::NONE)
}

fn bases() -> Bases {
    Bases { length: 65.1, speed: 13.0 * KNOT, force: 290.0e3 }
}

/// Thevenin closed form of the torque at rated frequency and voltage, slip s (an
/// independent formula): T ∝ V_th² (R_r/s) / ((R_th + R_r/s)² + (X_th + X_lr)²).
fn thevenin(p: &MotorParams) -> (f64, f64, f64) {
    let zm = C64::new(0.0, p.x_m);
    let zs = C64::new(p.r_s, p.x_ls);
    let vth = (zm / (zs + zm)).norm();
    let zth = zm * zs / (zs + zm);
    (vth, zth.re, zth.im)
}

fn t_thevenin(p: &MotorParams, s: f64) -> f64 {
    let (v, r, x) = thevenin(p);
    let rr = p.r_r / s;
    v * v * rr / ((r + rr).powi(2) + (x + p.x_lr).powi(2))
}

#[test]
fn rated_point_is_one() {
    let p = MotorParams::default();
    let m = operating_point(&p, 1.0, 1.0, 1.0);
    assert!((m.torque_pu - 1.0).abs() < 1e-14);
    assert!((m.i_pu - 1.0).abs() < 1e-14);
    assert!((m.p_shaft_w - 1620.0e3).abs() < 1e-6);
    assert!((m.beta - 0.01).abs() < 1e-15);
    assert!((m.y_in.norm() - 1.0).abs() < 1e-14);
    // Torque from the Thevenin form at s = s_r, normalised at s_r: 1; and the circuit
    // torque equals the Thevenin torque (two different formulas).
    let r = p.rated();
    assert!((r.m_circuit - t_thevenin(&p, 0.01)).abs() < 1e-12);
    // Rated efficiency and power factor by hand (worked in the module's derivation):
    // Z_in = 0.01 + j0.12 + (j3 ∥ (1 + j0.12)) = 0.848 + j0.504: cos φ ≈ 0.860.
    let pf = m.p_in_w / m.p_in_w.hypot(m.q_in_var);
    assert!((pf - 0.8597).abs() < 1e-3, "pf {pf}");
    let eff = m.p_shaft_w / m.p_in_w;
    assert!((eff - 0.9783).abs() < 1e-3, "eff {eff}");
    // Series/parallel impedances (a different route from the flux form):
    // Z_in = Z_s + Z_m ∥ Z_r, Z_r = R_r/s_r + jX_lr, I = 1/Z_in, E_m = 1 − Z_s I.
    let zs = C64::new(p.r_s, p.x_ls);
    let zm = C64::new(0.0, p.x_m);
    let zr = C64::new(p.r_r / p.s_r, p.x_lr);
    let zin = zs + zm * zr / (zm + zr);
    let i = zin.inv();
    assert!((r.i_circuit - i.norm()).abs() < 1e-12);
    assert!((r.flux - (C64::ONE - zs * i).norm()).abs() < 1e-12);
    assert!((m.flux_pu - 1.0).abs() < 1e-14);
    // S = s_base u² conj(y)
    let s = r.s_base_va;
    assert!((s * m.y_in.re - m.p_in_w).abs() < 1e-6 && (-s * m.y_in.im - m.q_in_var).abs() < 1e-6);
    assert!((s - m.p_in_w.hypot(m.q_in_var)).abs() < 1e-6);
}

#[test]
fn breakdown_torque_matches_thevenin_closed_form() {
    let p = MotorParams::default();
    let (_, r_th, x_th) = thevenin(&p);
    let s_max = p.r_r / (r_th * r_th + (x_th + p.x_lr).powi(2)).sqrt();
    let t_max_closed = t_thevenin(&p, s_max) / t_thevenin(&p, p.s_r);
    // Scan the circuit over slip at α = 1, u = 1: ω̄ = (1 − s)/(1 − s_r).
    let mut best = (0.0, 0.0);
    for k in 1..=20000 {
        let s = k as f64 * 1e-5;
        let m = operating_point(&p, 1.0, 1.0, (1.0 - s) / (1.0 - p.s_r)).torque_pu;
        if m > best.0 {
            best = (m, s);
        }
    }
    assert!((best.0 - t_max_closed).abs() < 1e-6, "{} vs {}", best.0, t_max_closed);
    assert!((best.1 - s_max).abs() < 2e-5, "{} vs {}", best.1, s_max);
    assert!(best.0 > 2.0 && best.0 < 2.5, "breakdown ratio {}", best.0);
    assert!((s_max - 0.0424).abs() < 1e-3);
}

#[test]
fn zero_torque_at_synchronous_speed() {
    let p = MotorParams::default();
    let m = operating_point(&p, 1.0, 1.0, 1.0 / (1.0 - p.s_r));
    assert_eq!(m.beta, 0.0);
    assert_eq!(m.torque_pu, 0.0);
    // Only the magnetising current: u/|R_s + j(X_ls + X_m)|, over the rated current.
    let i0 = 1.0 / C64::new(p.r_s, p.x_ls + p.x_m).norm() / p.rated().i_circuit;
    assert!((m.i_pu - i0).abs() < 1e-12);
    // At half frequency and half voltage the synchronous point is at ω̄ = 0.5/(1 − s_r).
    let h = operating_point(&p, 0.5, 0.5, 0.5 / (1.0 - p.s_r));
    assert!(h.torque_pu.abs() < 1e-15);
}

#[test]
fn reverse_frequency_mirrors() {
    let p = MotorParams::default();
    for &(a, u, w) in &[(1.0, 1.0, 1.0), (0.3, 0.31, 0.2), (0.5, 0.5, 0.6), (0.05, 0.05, 0.0)] {
        let f = operating_point(&p, a, u, w);
        let r = operating_point(&p, -a, u, -w);
        assert_eq!(r.torque_pu, -f.torque_pu);
        assert_eq!(r.i_pu, f.i_pu);
        assert_eq!(r.p_in_w, f.p_in_w);
        assert_eq!(r.q_in_var, f.q_in_var);
        assert_eq!(r.beta, -f.beta);
        assert!((r.p_shaft_w - f.p_shaft_w).abs() < 1e-9);
    }
    // Reversed rotation at standstill gives reversed starting torque.
    assert!(operating_point(&p, -0.3, 0.3, 0.0).torque_pu < 0.0);
}

#[test]
fn finite_at_zero_frequency_and_zero_slip() {
    let p = MotorParams::default();
    // α = 0, u = 0: all zeros.
    let z = operating_point(&p, 0.0, 0.0, 0.0);
    assert_eq!((z.torque_pu, z.i_pu, z.p_in_w, z.q_in_var, z.p_shaft_w, z.losses_w), (0.0, 0.0, 0.0, 0.0, 0.0, 0.0));
    assert!(z.y_in.is_finite());
    // α = 0 (DC), standing rotor: I = u/R_s, no torque, P = u²/R_s in circuit units.
    let u = 0.003;
    let d = operating_point(&p, 0.0, u, 0.0);
    let r = p.rated();
    assert!((d.i_pu - u / p.r_s / r.i_circuit).abs() < 1e-12);
    assert_eq!(d.torque_pu, 0.0);
    assert!((d.p_in_w - r.k_w * u * u / p.r_s).abs() < 1e-9);
    assert!(d.q_in_var.abs() < 1e-12);
    // Flux at DC, standing: ψ = u/(R_s Y_f), |Y_f| = 1/X_m → |ψ| = u X_m / R_s = 0.9.
    let flux0 = circuit(&p, 0.0, u, 0.0).flux;
    assert!((flux0 - 0.9).abs() < 1e-12);
    // α = 0 with a turning rotor: DC braking torque opposes the rotation.
    let b = operating_point(&p, 0.0, u, 0.5);
    assert!(b.torque_pu < 0.0 && b.torque_pu.is_finite());
    // α → 0 is continuous with α = 0.
    let e = operating_point(&p, 1e-12, u, 0.0);
    assert!((e.i_pu - d.i_pu).abs() < 1e-9 && e.torque_pu.abs() < 1e-6);
    // Non-finite input: no panic.
    let n = operating_point(&p, f64::NAN, 1.0, 1.0);
    assert!(n.torque_pu.is_nan());
}

#[test]
fn energy_balance_and_generating() {
    let p = MotorParams::default();
    let pts = [(1.0, 1.0, 1.0), (0.3, 0.3, 0.25), (1.0, 1.0, 1.02), (0.5, 0.5, 0.0), (1.2, 1.0, 1.1), (0.0, 0.003, 0.4), (-0.7, 0.7, -0.69)];
    for &(a, u, w) in &pts {
        let m = operating_point(&p, a, u, w);
        let bal = m.p_in_w - (m.p_shaft_w + m.losses_w);
        assert!(bal.abs() < 1e-9 * (1.0 + m.p_in_w.abs()), "balance {bal} at {a} {u} {w}");
        assert!(m.losses_w >= 0.0);
        // Shaft power M̄ ω̄ P_r, in W.
        assert!((m.p_shaft_w - m.torque_pu * w * 1620.0e3).abs() < 1e-6);
    }
    // Generating: rotor above synchronous speed (β < 0): torque and input power < 0.
    let g = operating_point(&p, 1.0, 1.0, 1.02);
    assert!(g.beta < 0.0 && g.torque_pu < 0.0 && g.p_in_w < 0.0);
    assert!(g.q_in_var > 0.0);
    // Torque at a slip away from rated, by the Thevenin form: s = 0.02 at α = 1.
    let s = 0.02;
    let m = operating_point(&p, 1.0, 1.0, (1.0 - s) / (1.0 - p.s_r));
    assert!((m.torque_pu - t_thevenin(&p, s) / t_thevenin(&p, p.s_r)).abs() < 1e-12);
    // Torque ∝ u², current ∝ u, admittance independent of u.
    let a = operating_point(&p, 0.6, 0.6, 0.5);
    let b = operating_point(&p, 0.6, 0.3, 0.5);
    assert!((a.torque_pu - 4.0 * b.torque_pu).abs() < 1e-12);
    assert!((a.i_pu - 2.0 * b.i_pu).abs() < 1e-12);
    assert_eq!(a.y_in, b.y_in);
    assert_eq!(motor_admittance(&p, 0.6, 0.5), a.y_in);
    assert_eq!(motor_admittance(&p, -0.6, -0.5), a.y_in);
}

#[test]
fn mech_time_constant_by_hand() {
    let p = MotorParams::default();
    // Default mechanical time constant: 2500 ω_r² / 1620e3, ω_r = 247.5 π/30.
    let w = 247.5 * std::f64::consts::PI / 30.0;
    assert!((p.mech_time_constant_s() - 2500.0 * w * w / 1620.0e3).abs() < 1e-12);
    assert!((p.mech_time_constant_s() - 1.0366).abs() < 1e-3);
}

#[test]
fn n_m_and_shaft_by_hand() {
    let p = MotorParams { friction_pu: 0.02, ..MotorParams::default() };
    let b = bases();
    let w = 247.5 * std::f64::consts::PI / 30.0;
    let tb = 65.1 / (13.0 * 1852.0 / 3600.0);
    let expect = 1620.0e3 * tb / (2500.0 * w * w);
    assert!((n_m(&p, &b) - expect).abs() < 1e-12);
    assert!((n_m(&p, &b) - 9.390).abs() < 1e-2);
    // (P26) with friction 0.02 ω̄: at M̄ = 1, M̄_P = 0.5, ω̄ = 0.5 → N_M (0.5 − 0.01).
    assert!((shaft_derivative(&p, &b, 1.0, 0.5, 0.5) - expect * 0.49).abs() < 1e-12);
}

#[test]
fn gamma_law() {
    let c = ConvParams::default();
    assert_eq!(gamma_of_alpha(&c, 0.3, false), 0.0);
    assert!((gamma_of_alpha(&c, 0.0, true) - 0.003).abs() < 1e-15);
    assert!((gamma_of_alpha(&c, 0.5, true) - (0.003 + 0.997 * 0.5)).abs() < 1e-15);
    assert!((gamma_of_alpha(&c, -0.5, true) - (0.003 + 0.997 * 0.5)).abs() < 1e-15);
    assert_eq!(gamma_of_alpha(&c, 1.0, true), 1.0);
    assert_eq!(gamma_of_alpha(&c, 1.3, true), 1.0);
    assert!(!drive_enabled(0.0, 0.0, 0.0));
    assert!(drive_enabled(0.3, 0.0, 0.0));
    assert!(drive_enabled(0.0, 0.0, 0.2));
}

#[test]
fn alpha_ramp_and_current_limit() {
    let c = ConvParams::default();
    let b = bases();
    let tb = b.time();
    // Far below the set-point, current low: full ramp 0.1 /s.
    assert!((alpha_rate(&c, &b, 0.0, 0.3, 0.5, 0.0, 0.0) - 0.1 * tb).abs() < 1e-12);
    // power limit (band 5 % of P_lim = 1): at P = 1.03 the ramp is 40 % held, at 1.07
    // the hold is full and α backs off at 40 % of the ramp rate
    assert!((alpha_rate(&c, &b, 0.1, 0.3, 0.5, 1.03, 0.02) - 0.04 * tb).abs() < 1e-12);
    assert!((alpha_rate(&c, &b, 0.1, 0.3, 0.5, 1.07, 0.02) + 0.04 * tb).abs() < 1e-12);
    assert!((alpha_rate(&c, &b, 0.3, -0.3, 0.5, 0.0, 0.01) + 0.1 * tb).abs() < 1e-12);
    // Near it: proportional, (0.3 − 0.29)/0.2 = 0.05 /s.
    assert!((alpha_rate(&c, &b, 0.29, 0.3, 0.5, 0.0, 0.01) - 0.05 * tb).abs() < 1e-12);
    assert_eq!(alpha_rate(&c, &b, 0.3, 0.3, 0.5, 0.0, 0.01), 0.0);
    // Current in the band, half-way (I = 1.2·1.025): the slip-increasing ramp is halved.
    assert!((alpha_rate(&c, &b, 0.1, 0.3, 1.23, 0.0, 0.02) - 0.05 * tb).abs() < 1e-12);
    // At the top of the band: held.
    assert!(alpha_rate(&c, &b, 0.1, 0.3, 1.26, 0.0, 0.02).abs() < 1e-12);
    // A ramp that reduces the slip is not held.
    assert!((alpha_rate(&c, &b, 0.3, 0.0, 1.26, 0.0, 0.02) + 0.1 * tb).abs() < 1e-12);
    // Beyond the band: backs off toward the rotor frequency, −β direction, full at
    // I = 1.2·1.1.
    assert!((alpha_rate(&c, &b, 0.1, 0.3, 1.32, 0.0, 0.02) + 0.1 * tb).abs() < 1e-12);
    assert!((alpha_rate(&c, &b, 0.5, 0.3, 1.32, 0.0, -0.02) - 0.1 * tb).abs() < 1e-12);
    // Continuous across the band edges.
    let lo = alpha_rate(&c, &b, 0.1, 0.3, 1.26 - 1e-9, 0.0, 0.02);
    let hi = alpha_rate(&c, &b, 0.1, 0.3, 1.26 + 1e-9, 0.0, 0.02);
    assert!((lo - hi).abs() < 1e-6);
}

#[test]
fn pms_power_command() {
    let c = ConvParams::default();
    let b = bases();
    let tb = b.time();
    let cmd = |x: f64| PowerCommand { excess: x, fast_rate_per_s: 1.0 };
    // no command, or a negative excess: the plain alpha_rate
    for &(a, s, i, p, beta) in &[(0.1, 0.3, 0.5, 0.2, 0.004), (0.3, 0.3, 1.3, 1.07, 0.01), (0.5, 0.0, 0.4, 0.3, 0.005)] {
        let plain = alpha_rate(&c, &b, a, s, i, p, beta);
        assert_eq!(alpha_rate_pms(&c, &b, a, s, i, p, beta, &PowerCommand::NONE), plain);
        assert_eq!(alpha_rate_pms(&c, &b, a, s, i, p, beta, &cmd(-0.5)), plain);
    }
    // x = 0.5: the ramp (+0.1 /s) is half held; x = 1.25: held, backs off at half the ramp
    // rate; x = 2: ramp rate + half the extra fast rate (0.1 + 0.45 = 0.55 /s);
    // x ≥ 2.5: the full fast rate 1 /s
    let r = |x: f64| alpha_rate_pms(&c, &b, 0.5, 0.9, 0.6, 0.5, 0.006, &cmd(x)) / tb;
    assert!((r(0.5) - 0.05).abs() < 1e-12);
    assert!((r(1.25) + 0.05).abs() < 1e-12);
    assert!((r(2.0) + 0.55).abs() < 1e-12);
    assert!((r(4.0) + 1.0).abs() < 1e-12);
    // faded below |β| = 0.002: at β = 0.001, half of 1 /s
    let low = alpha_rate_pms(&c, &b, 0.5, 0.5, 0.3, 0.05, 0.001, &cmd(4.0)) / tb;
    assert!((low + 0.5).abs() < 1e-12, "{low}");
    // a generating drive (p ≤ 0) is not commanded
    let g = alpha_rate_pms(&c, &b, 0.5, 0.5, 0.3, -0.05, -0.001, &cmd(4.0));
    assert_eq!(g, alpha_rate(&c, &b, 0.5, 0.5, 0.3, -0.05, -0.001));
    // reverse rotation: backs off toward the rotor (α rises toward 0)
    let rev = alpha_rate_pms(&c, &b, -0.5, -0.9, 0.6, 0.5, -0.006, &cmd(4.0)) / tb;
    assert!((rev - 1.0).abs() < 1e-12);
}

/// The braking resistor's rating P_brake limits the generating power like P_lim the
/// motoring one: a ramp down that deepens the braking slip (β < 0 while α > 0) runs free
/// below the rating, is held inside the band and backs off toward the rotor beyond it.
#[test]
fn braking_resistor_limit() {
    let c = ConvParams { p_brake: 0.2, ..ConvParams::default() };
    let b = bases();
    let tb = b.time();
    let r = |p: f64| alpha_rate(&c, &b, 0.5, 0.0, 0.5, p, -0.01) / tb;
    assert!((r(-0.1) + 0.1).abs() < 1e-12); // below the rating: the full ramp down
    assert!((r(-0.205) + 0.05).abs() < 1e-12); // half into the band: half the ramp
    assert!((r(-0.25) - 0.1).abs() < 1e-12); // beyond: backs off toward the rotor (α up)
    assert!(ConvParams { p_brake: 0.0, ..c }.validate().is_err());
}

#[test]
fn converter_input_admittance() {
    let c = ConvParams::default();
    let y_m = C64::new(0.86, -0.51);
    let y = input_admittance(&c, y_m, 0.5);
    // P = 0.25·0.86/0.975, Q = P·tan(acos 0.96) = P·0.28/0.96.
    let p = 0.25 * 0.86 / 0.975;
    assert!((y.re - p).abs() < 1e-12);
    assert!((y.im + p * 0.28 / 0.96).abs() < 1e-12);
    // Generating with a diode front end: nothing returns to the bus; the chopper takes
    // P_M η.
    let g = C64::new(-0.4, -0.5);
    assert_eq!(input_admittance(&c, g, 1.0), C64::ZERO);
    let a = ConvParams { regenerative: true, ..c };
    assert!((input_admittance(&a, g, 1.0).re + 0.4 * 0.975).abs() < 1e-12);
    // Soft starter: γ² y.
    assert_eq!(soft_starter_admittance(y_m, 0.5), C64::new(0.215, -0.1275));
}

#[test]
fn drive_on_generator_balances_power() {
    // One propulsion drive at its rated point on one generator set at U_G = 1: the set
    // delivers exactly the converter's input power P_M/η.
    let (m, c, g) = (MotorParams::default(), ConvParams::default(), genset::Params::default());
    let mp = operating_point(&m, 1.0, 1.0, 1.0);
    let y_conv = input_admittance(&c, mp.y_in, 1.0);
    let y_set = y_conv.scale(m.rated().s_base_va / g.s_gen_va);
    let x = genset::steady_state(&g, &bases(), y_set, 1.0, 1.0).unwrap();
    let bus = genset::solve_bus(&g, &x, y_set);
    assert!((bus.u_g - 1.0).abs() < 1e-12);
    assert!((bus.p_g * g.s_gen_va - mp.p_in_w / 0.975).abs() < 1e-6);
}

/// A converter-fed run-up against a propeller-like load M̄_P = ω̄|ω̄| with a fast ramp
/// (1 /s, so that the current limit must act): the current stays at the limit band, and
/// the drive ends at the rated point (α = 1: M̄ = M̄_P = 1 at ω̄ = 1 exactly).
#[test]
fn run_up_respects_current_limit_and_ends_at_rated_point() {
    let m = MotorParams::default();
    let c = ConvParams { alpha_rate_per_s: 1.0, ..ConvParams::default() };
    let b = bases();
    let rhs = |x: [f64; 2]| {
        let (alpha, omega) = (x[0], x[1]);
        let g = gamma_of_alpha(&c, alpha, drive_enabled(1.0, alpha, omega));
        let mp = operating_point(&m, alpha, g, omega);
        let da = alpha_rate(&c, &b, alpha, 1.0, mp.i_pu, 0.0, mp.beta);
        let dw = shaft_derivative(&m, &b, mp.torque_pu, omega * omega.abs(), omega);
        ([da, dw], mp.i_pu)
    };
    let h = 1.0e-3 / b.time();
    let mut x = [0.0, 0.0];
    let mut i_max: f64 = 0.0;
    for _ in 0..30000 {
        let (k1, i) = rhs(x);
        i_max = i_max.max(i);
        let (k2, _) = rhs([x[0] + h / 2.0 * k1[0], x[1] + h / 2.0 * k1[1]]);
        let (k3, _) = rhs([x[0] + h / 2.0 * k2[0], x[1] + h / 2.0 * k2[1]]);
        let (k4, _) = rhs([x[0] + h * k3[0], x[1] + h * k3[1]]);
        for j in 0..2 {
            x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
    eprintln!("run-up: max current {i_max:.4} pu, end alpha {:.6}, omega {:.6}", x[0], x[1]);
    // Held within the band (the back-off starts at I_lim (1 + band) = 1.26).
    assert!(i_max > c.i_lim, "limit never reached: {i_max}");
    assert!(i_max < c.i_lim * (1.0 + 2.0 * c.i_band), "current {i_max}");
    assert!((x[0] - 1.0).abs() < 1e-6);
    assert!((x[1] - 1.0).abs() < 1e-6, "omega {}", x[1]);
}

#[test]
fn soft_starter_ramp() {
    let sp = SoftStarterParams::default();
    let b = bases();
    assert!((soft_start_rate(&sp, &b, 0.0, 1.0) - b.time() / 8.0).abs() < 1e-12);
    assert!((soft_start_rate(&sp, &b, 1.0, 0.0) + b.time() / 8.0).abs() < 1e-12);
    // Near the end: (1 − 0.995)/0.1 = 0.05 /s.
    assert!((soft_start_rate(&sp, &b, 0.995, 1.0) - 0.05 * b.time()).abs() < 1e-12);
    // Command clipped to 1.
    assert_eq!(soft_start_rate(&sp, &b, 1.0, 1.5), 0.0);
}

#[test]
fn validate_rejects_bad_parameters() {
    assert!(MotorParams::default().validate().is_ok());
    assert!(MotorParams { r_s: 0.0, ..MotorParams::default() }.validate().is_err());
    assert!(MotorParams { s_r: 0.6, ..MotorParams::default() }.validate().is_err());
    assert!(ConvParams::default().validate().is_ok());
    assert!(ConvParams { eta: 1.2, ..ConvParams::default() }.validate().is_err());
    assert!(ConvParams { i_band: 0.0, ..ConvParams::default() }.validate().is_err());
}
