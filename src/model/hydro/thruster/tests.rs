//! Tests of `thruster.rs`.

use super::*;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

fn bases() -> Bases {
    Bases { length: 65.1, speed: 13.0 * 1852.0 / 3600.0, force: 290.0e3 }
}

/// A unit-diameter test screw at the bow with the default coefficients, but (P10)'s jet
/// speed (the hand calculations below use v_s = λ_s n D).
fn unit() -> Params {
    Params { d: 1.0, n0: 8.0, momentum_vs: false, ..Params::bow() }
}

#[test]
fn fits_at_pd_1() {
    let p = unit();
    // λ_s = 0.3015, λ = −0.3015 √0.2 = −0.134834899.
    let lam = -0.3015 * 0.2f64.sqrt();
    assert!(close(lam, -0.134834899, 1e-8));
    // k_p = 0.0314 + 0.3417 − 0.0706 + 0.05 λ = 0.3025 − 0.006741745
    assert!(close(kp(&p, 1.0, lam), 0.295758255, 1e-8));
    // k_Q = 0.0434 + 0.025 − 0.0179 + 0.005 λ = 0.0505 − 0.000674174
    assert!(close(kq(&p, 1.0, lam), 0.049825826, 1e-8));
    // The fits' zeros at λ = 0, from the quadratic formula.
    let zp = (-0.3417 + (0.3417f64.powi(2) + 4.0 * 0.0314 * 0.0706).sqrt()) / (2.0 * 0.0314);
    let zq = (-0.025 + (0.025f64.powi(2) + 4.0 * 0.0434 * 0.0179).sqrt()) / (2.0 * 0.0434);
    assert!(close(zp, 0.2028, 1e-3) && close(zq, 0.4158, 1e-3));
    assert!(kp_fit(zp, 0.0).abs() < 1e-12 && kq_fit(zq, 0.0).abs() < 1e-12);
}

/// P/D = 1, n = 8 rev/s, D = 1 m, ship at rest: every quantity by hand.
#[test]
fn forces_at_rest() {
    let p = unit();
    let b = bases();
    let f = forces(&p, &b, 1.0, 8.0, 0.0, 0.0);
    // ρ n² D⁴ = 1025 · 64 = 65600.
    let p_th = 0.295758255 * 65600.0; // 19401.74 N
    assert!(close(f.p_th_n, p_th, 1e-8), "{}", f.p_th_n);
    assert!(close(f.t_th_n, 1.1 * p_th, 1e-8)); // 21341.92 N
    assert!(close(f.torque_nm, 0.049825826 * 65600.0, 1e-8)); // 3268.57 N·m
    assert!(close(f.lambda_s, 0.3015, 1e-12) && close(f.v_s, 0.3015 * 8.0, 1e-12));
    // m = 0: T̄⁰ clipped from 1.0373 to 1, no suction force.
    assert_eq!((f.m, f.t0_rel), (0.0, 1.0));
    assert!(close(f.side_force_n, 1.1 * p_th, 1e-8));
    let yaw = 1.1 * p_th * 0.45 * 65.1; // 625 211 N·m
    assert!(close(f.yaw_moment_nm, yaw, 1e-8), "{}", f.yaw_moment_nm);
    assert!(close(f.side_force_pu, 1.1 * p_th / 290.0e3, 1e-8));
    assert!(close(f.yaw_moment_pu, yaw / (290.0e3 * 65.1 / 2.0), 1e-8));
}

/// The same screw with the ship at 2 m/s: m = 2/(0.3015·8) = 0.829187.
#[test]
fn forces_at_2_m_per_s() {
    let p = unit();
    let f = forces(&p, &bases(), 1.0, 8.0, 2.0, 0.0);
    let m = 2.0 / 2.412;
    assert!(close(f.m, m, 1e-12));
    // (P19) at m = 0.829187 (Horner by hand): 0.387156.
    assert!(close(f.t0_rel, 0.387156, 1e-5), "{}", f.t0_rel);
    // (P21): 0.461 − 0.408·0.829187 = 0.122692.
    assert!(close(f.h_c, 0.122692, 1e-5));
    let t = 21341.9157;
    assert!(close(f.side_force_n, t * 0.387156, 1e-5)); // 8262.7 N
    // T x_h L − T(1 − T̄⁰) h_c L = 21341.9157·65.1·(0.45 − 0.612844·0.122692)
    assert!(close(f.yaw_moment_nm, 520744.5, 1e-5), "{}", f.yaw_moment_nm);
}

/// Sway in the direction of the thrust adds advance: λ = λ_v + 0.5/8.
#[test]
fn axial_inflow_sign() {
    let p = unit();
    let b = bases();
    let lam_v = -0.134834899;
    let f = forces(&p, &b, 1.0, 8.0, 0.0, 0.5);
    assert!(close(f.lambda, lam_v + 0.0625, 1e-8));
    assert!(close(f.kp, 0.3025 + 0.05 * (lam_v + 0.0625), 1e-8));
    // Thrust to port, same motion: the inflow is against the jet.
    let g = forces(&p, &b, -1.0, 8.0, 0.0, 0.5);
    assert!(close(g.lambda, lam_v - 0.0625, 1e-8));
    // From yaw: r = 0.01 rad/s at x_h = 0.45 of 65.1 m gives 0.29295 m/s.
    assert!(close(v_axial(&p, 0.2, 0.01, 65.1), 0.2 + 0.29295, 1e-12));
    // Clipped to ±λ_max.
    let h = forces(&p, &b, 1.0, 0.5, 0.0, 10.0);
    assert_eq!(h.lambda, 0.3);
}

#[test]
fn low_pitch_blend() {
    let p = unit();
    for lam in [-0.3, -0.1, 0.0, 0.2] {
        assert_eq!(kp(&p, 0.0, lam), 0.0);
        assert!(close(kq(&p, 0.0, lam), p.kq0, 1e-15));
        let xb = p.pd_blend;
        let h = 1e-6;
        // Continuity at the joint.
        assert!((kp(&p, xb - 1e-12, lam) - kp_fit(xb, lam)).abs() < 1e-10);
        assert!((kq(&p, xb - 1e-12, lam) - kq_fit(xb, lam)).abs() < 1e-10);
        // C¹: one-sided slopes against the fits' analytic slopes.
        let dl_p = (kp(&p, xb - 1e-9, lam) - kp(&p, xb - h - 1e-9, lam)) / h;
        let dl_q = (kq(&p, xb - 1e-9, lam) - kq(&p, xb - h - 1e-9, lam)) / h;
        assert!((dl_p - (0.0628 * xb + 0.3417)).abs() < 1e-5, "{dl_p}");
        assert!((dl_q - (0.0868 * xb + 0.025)).abs() < 1e-5, "{dl_q}");
        // C¹ at zero for the even k_Q: slope → 0.
        assert!(((kq(&p, h, lam) - p.kq0) / h).abs() < 1e-6);
    }
    // Blend coefficients by hand at λ = 0: f = 0.222856, f' = 0.39194,
    // c2 = (0.313552 − 0.222856)/0.64 = 0.1417125, c1 = (0.445712 − 0.313552)/0.8 = 0.1652.
    assert!(close(kp(&p, 0.5, 0.0), 0.1652 * 0.5 + 0.1417125 * 0.25, 1e-9));
    // Monotone and positive along the viscous advance, as a screw should be.
    let mut last: (f64, f64) = (0.0, 0.0);
    for i in 1..=120 {
        let x = i as f64 * 0.01;
        let lam = -lambda_s(x) * p.zeta_k.sqrt();
        let now = (kp(&p, x, lam), kq(&p, x, lam));
        assert!(now.0 > last.0 && now.1 > last.1.max(p.kq0 - 1e-15), "x = {x}");
        last = now;
    }
    // P/D = 0 at speed: no thrust, the zero-pitch torque k_Q0 ρ n² D⁵.
    let f = forces(&p, &bases(), 0.0, 8.0, 1.0, 0.3);
    assert_eq!(f.t_th_n, 0.0);
    assert!(close(f.torque_nm, 0.004 * 65600.0, 1e-12));
}

#[test]
fn pitch_sign_symmetry() {
    let p = unit();
    let b = bases();
    for (n, v, vax) in [(8.0, 0.0, 0.0), (8.0, 2.0, 0.3), (5.0, 1.0, -0.4), (8.0, 1.0, 0.0)] {
        for pd in [0.3, 0.8, 1.0] {
            let a = forces(&p, &b, pd, n, v, vax);
            // Mirror the motion too (the inflow is relative to the thrust direction).
            let c = forces(&p, &b, -pd, n, v, -vax);
            assert_eq!(a.t_th_n, -c.t_th_n);
            assert_eq!(a.side_force_n, -c.side_force_n);
            assert_eq!(a.yaw_moment_nm, -c.yaw_moment_nm);
            assert_eq!(a.torque_nm, c.torque_nm);
            assert!(a.torque_nm > 0.0 && a.t_th_n > 0.0);
        }
    }
}

/// The suction-point form (P18)+(P21) against the direct fit (P20), bow thruster at
/// h̄_h = 0.45, over 0 ≤ m ≤ 1: |M/(T_Th h_h) − M̄⁰| < 0.1. Worse further aft.
#[test]
fn suction_moment_matches_p20() {
    let p = Params { x_h: 0.45, ..unit() };
    let b = bases();
    let n = 8.0;
    let vs = 0.3015 * n; // P/D = 1
    let mut worst: f64 = 0.0;
    for i in 0..=100 {
        let m = i as f64 / 100.0;
        let f = forces(&p, &b, 1.0, n, m * vs, 0.0);
        assert!((f.m - m).abs() < 1e-12);
        let ratio = f.yaw_moment_nm / (f.t_th_n * 0.45 * b.length);
        worst = worst.max((ratio - m0_rel_p20(m)).abs());
    }
    assert!(worst < 0.1, "worst {worst}");
    // At m = 0.5 by hand: T̄⁰ = 0.282194, h̄_c = 0.257, M̄ = 1 − 0.717806·0.257/0.45
    // = 0.590053; (P20) = 0.59625.
    let f = forces(&p, &b, 1.0, n, 0.5 * vs, 0.0);
    let ratio = f.yaw_moment_nm / (f.t_th_n * 0.45 * b.length);
    assert!(close(ratio, 0.590053, 1e-5), "{ratio}");
    assert!(close(m0_rel_p20(0.5), 0.59625, 1e-5));
    // A stern thruster: the suction point is aft of G, and the moment is reduced.
    let s = Params { x_h: -0.42, ..unit() };
    let f = forces(&s, &b, 1.0, n, 0.5 * vs, 0.0);
    assert!(close(f.h_c, -0.257, 1e-12));
    let expect = f.t_th_n * b.length * (-0.42 - 0.717806 * -0.257);
    assert!(close(f.yaw_moment_nm, expect, 1e-5));
    assert!(f.yaw_moment_nm < 0.0); // thrust to starboard at the stern: bow to port
}

#[test]
fn n_to_zero_is_finite() {
    let p = unit();
    let b = bases();
    for n in [0.0, 1e-300, -1e-300, 1e-12] {
        for (v, vax) in [(0.0, 0.0), (1.5, 0.7), (0.0, -2.0)] {
            let f = forces(&p, &b, 1.0, n, v, vax);
            for x in [f.lambda, f.kp, f.kq, f.t_th_n, f.torque_nm, f.m, f.side_force_n, f.yaw_moment_nm] {
                assert!(x.is_finite(), "n={n} v={v} vax={vax}: {f:?}");
            }
            assert!(f.t_th_n.abs() < 1e-15 && f.torque_nm.abs() < 1e-15);
            assert!(f.lambda.abs() <= p.lambda_max);
        }
    }
    // v_s = 0 with the ship under way: m held at M_MAX, no suction.
    let f = forces(&p, &b, 1.0, 0.0, 1.5, 0.0);
    assert_eq!((f.m, f.t0_rel), (suction::M_MAX, 1.0));
    // At P/D = 0 too.
    assert_eq!(forces(&p, &b, 0.0, 8.0, 1.5, 0.0).m, suction::M_MAX);
    // Non-finite inputs read as 0.
    let f = forces(&p, &b, f64::NAN, 8.0, f64::NAN, f64::INFINITY);
    assert_eq!(f.t_th_n, 0.0);
    assert!(f.torque_nm.is_finite() && f.yaw_moment_nm.is_finite());
    // Reverse rotation reverses the thrust; the torque has the sign of n.
    let r = forces(&p, &b, 1.0, -8.0, 0.0, 0.0);
    let a = forces(&p, &b, 1.0, 8.0, 0.0, 0.0);
    assert_eq!((r.t_th_n, r.torque_nm), (-a.t_th_n, -a.torque_nm));
}

#[test]
fn reference_design() {
    let p = Params::bow();
    // k_Q at P/D_max = 1, bollard: 0.049825826; D = √(150e3 π²/(2·0.0498258·1025·25³)).
    let d = (150.0e3 * PI * PI / (2.0 * 0.049825826 * 1025.0 * 15625.0)).sqrt();
    assert!(close(p.d, d, 1e-8) && close(p.d, 0.9631, 1e-4), "{}", p.d);
    assert!(close(p.n0, 25.0 / (PI * d), 1e-8) && close(p.n0, 8.2625, 1e-4), "{}", p.n0);
    // The rated point absorbs rated power: 2π k_Q ρ n³ D⁵ = 150 kW, torque_pu = 1.
    let f = forces(&p, &bases(), 1.0, p.n0, 0.0, 0.0);
    assert!(close(2.0 * PI * p.n0 * f.torque_nm, 150.0e3, 1e-10));
    assert!(close(f.torque_pu, 1.0, 1e-10));
    // Thrust per kW, T/P = k_p/(2 k_Q U_t) for T = P_Th: 0.295758/(2·0.0498258·25)
    // = 118.7 N/kW; T_Th: 130.6 N/kW (tunnel thrusters: ~110 … 140 N/kW).
    assert!(close(f.p_th_n / 150.0, 0.295758255 / (2.0 * 0.049825826 * 25.0) * 1e3, 1e-7));
    assert!(close(f.t_th_n / 150.0, 130.6, 1e-3), "{}", f.t_th_n / 150.0);
    // design() agrees with the Default's construction.
    let q = design(150.0e3, 25.0, &Params::bow()).unwrap();
    assert!(close(q.d, p.d, 1e-14) && close(q.n0, p.n0, 1e-14));
    assert!(p.validate().is_ok() && Params::stern().validate().is_ok());
}

#[test]
fn sizing_by_k_tr() {
    let r = Params::bow();
    let b = bases();
    let base = sized(0.05, PLANT_POWER_W, &r).unwrap();
    for k in [0.05, 0.15, 0.20, 0.24] {
        let s = sized(k, PLANT_POWER_W, &r).unwrap();
        // D ∝ √K_TR, tip speed constant.
        assert!(close(s.d / base.d, (k / 0.05f64).sqrt(), 1e-12));
        assert!(close(PI * s.n0 * s.d, 25.0, 1e-12));
        assert!(close(s.power_rated_w, k * 3240.0e3, 1e-12));
        // The same as designing the thruster from scratch at that power.
        let dsg = design(k * 3240.0e3, 25.0, &r).unwrap();
        assert!(close(s.d, dsg.d, 1e-12) && close(s.n0, dsg.n0, 1e-12));
        // v_s invariant, thrust ∝ power, rated torque_pu = 1.
        let f = forces(&s, &b, 1.0, s.n0, 1.0, 0.0);
        let f0 = forces(&base, &b, 1.0, base.n0, 1.0, 0.0);
        assert!(close(f.v_s, f0.v_s, 1e-12) && close(f.m, f0.m, 1e-12));
        assert!(close(f.t_th_n / f0.t_th_n, k / 0.05, 1e-12));
        assert!(close(f.torque_pu, 1.0, 1e-10));
    }
    // K_TR = 0.15: 486 kW, D = 0.9631·√(486/150) = 1.7336 m, n_0 = 4.590 rev/s.
    let s = sized(0.15, PLANT_POWER_W, &r).unwrap();
    assert!(close(s.d, 1.7336, 1e-4) && close(s.n0, 4.5902, 1e-4));
    assert!(sized(0.0, PLANT_POWER_W, &r).is_err());
    assert!(sized(f64::NAN, PLANT_POWER_W, &r).is_err());
    assert!(sized(0.1, -1.0, &r).is_err());
}

/// The documented inconsistency: (P8) against (P11) at P/D = 1, ζ_k = 0.2.
#[test]
fn p8_vs_p11() {
    let ls: f64 = 0.3015;
    let kp8 = PI / 8.0 * ls * ls * 1.2; // 0.042837
    let kp11 = kp(&unit(), 1.0, -ls * 0.2f64.sqrt());
    assert!(close(kp8, 0.042837, 1e-4));
    assert!(close(kp11 / kp8, 6.904, 1e-3), "{}", kp11 / kp8);
    // Momentum v_s switch: √(T_Th/(ρ A_0)) for the example thruster ≈ 5.12 m/s.
    let p = Params { momentum_vs: true, ..Params::bow() };
    let f = forces(&p, &bases(), 1.0, p.n0, 0.0, 0.0);
    assert!(close(f.v_s, (f.t_th_n / (1025.0 * PI * p.d * p.d / 4.0)).sqrt(), 1e-12));
    assert!(close(f.v_s, 5.12, 1e-3), "{}", f.v_s);
}

#[test]
fn pitch_servo_and_interlock() {
    let p = Params::bow();
    let b = bases();
    let tb = b.time(); // s per unit of T
    // Far from the target: the rate limit, 0.13 P/D per s, in per unit of T.
    assert!(close(pitch_rate(&p, &b, 0.0, 1.0, true), 0.13 * tb, 1e-12));
    assert!(close(pitch_rate(&p, &b, 0.5, -1.0, true), -0.13 * tb, 1e-12));
    // Near it: first order, (0.9 − 0.85)/1 s.
    assert!(close(pitch_rate(&p, &b, 0.85, 0.9, true), 0.05 * tb, 1e-12));
    // Set-point clamped to ±PD_max = 1: from 0.95 toward 1, not 3.
    assert!(close(pitch_rate(&p, &b, 0.95, 3.0, true), 0.05 * tb, 1e-12));
    // Not ready: toward zero whatever the set-point.
    assert!(close(pitch_rate(&p, &b, 0.5, 1.0, false), -0.13 * tb, 1e-12));
    assert!(close(pitch_rate(&p, &b, -0.05, 1.0, false), 0.05 * tb, 1e-12));
    assert_eq!(pitch_rate(&p, &b, 0.0, 1.0, false), 0.0);
    assert_eq!(pitch_rate(&p, &b, 0.0, f64::NAN, true), 0.0);
    // 0 → PD_max: rate limit until the error is r τ = 0.13, i.e. for 0.87/0.13 =
    // 6.692 s, then e^{−t/τ}: 0.99 PD_max after 6.692 + ln 13 = 9.257 s. Euler in T.
    let dt_s = 1e-4;
    let (mut pd, mut t_s) = (0.0, 0.0);
    while pd < 0.99 {
        pd += pitch_rate(&p, &b, pd, 1.0, true) * dt_s / tb;
        t_s += dt_s;
    }
    assert!((t_s - (0.87 / 0.13 + 13f64.ln())).abs() < 2e-3, "{t_s}");
    // Interlock.
    assert!(!ready(&p, 0.5, 1.0));
    assert!(!ready(&p, 0.97, 0.5));
    assert!(ready(&p, 0.97, 1.0));
    assert!(!ready(&p, f64::NAN, 1.0));
    assert!(ready_latched(&p, 0.9, 1.0, true));
    assert!(!ready_latched(&p, 0.9, 1.0, false));
    assert!(!ready_latched(&p, 0.7, 1.0, true));
    assert!(!ready_latched(&p, 0.99, 0.5, true));
}

#[test]
fn validation() {
    let ok = Params::bow();
    assert!(ok.validate().is_ok());
    assert!(Params { d: 0.0, ..ok }.validate().is_err());
    assert!(Params { zeta_k: f64::NAN, ..ok }.validate().is_err());
    assert!(Params { x_h: 0.7, ..ok }.validate().is_err());
    assert!(Params { pd_blend: 0.15, ..ok }.validate().is_err()); // k_p fit < 0 there
    assert!(Params { kq0: 0.05, ..ok }.validate().is_err()); // above the k_Q fit at 0.8
    assert!(Params { ready_drop_speed: 0.99, ..ok }.validate().is_err());
    assert!(Params { m_rec: 1.0, ..ok }.validate().is_err()); // the recovery needs m_rec > 1
    assert!(Params { m_rec: f64::NAN, ..ok }.validate().is_err());
    assert!(design(-1.0, 25.0, &ok).is_err());
}

/// The event function's sign is the latch's next value, at and around both thresholds.
#[test]
fn ready_g_sign_is_the_latch() {
    let p = Params::default();
    for was in [false, true] {
        for w in [0.0, 0.79, 0.8, 0.81, 0.9, 0.95, 0.96, 1.0, f64::NAN] {
            for g in [0.0, 0.98, 0.99, 1.0, f64::NAN] {
                assert_eq!(ready_g(&p, w, g, was) >= 0.0, ready_latched(&p, w, g, was), "{was} {w} {g}");
            }
        }
    }
}

