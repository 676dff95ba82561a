//! Tests of `hull.rs`.

use super::*;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn part() -> Particulars {
    Particulars::default()
}

#[test]
fn particulars_block_coefficient() {
    // 2043 t / 1.025 t/m³ = 1993.17 m³; L B T = 65.1·16.4·2.9 = 3096.16 m³.
    let p = part();
    assert!(close(p.volume(), 2043.0 / 1.025, 1e-9));
    assert!(close(p.block_coefficient(), 1993.1707 / 3096.156, 1e-5));
    assert!(close(p.block_coefficient(), 0.6438, 1e-4));
    assert!(p.validate().is_ok());
    let mut bad = p;
    bad.draft = 0.0;
    assert!(bad.validate().is_err());
    bad = p;
    bad.displacement = 5000.0e3; // C_B 1.58
    assert!(bad.validate().is_err());
}

#[test]
fn clarke_derivatives_by_hand() {
    // S = π (2.9/65.1)² = 0.0062342; B/T = 5.6552, B/L = 0.25192, T/L = 0.044547, C_B 0.64376.
    let d = clarke83(&part());
    let s = 0.006_234_245;
    assert!(close(d.y_v, -s * (1.0 + 0.4 * 0.643_757 * 5.655_172), 1e-8)); // −0.0153127
    assert!(close(d.y_v, -0.015_312_7, 1e-7));
    assert!(close(d.y_r, 0.002_482_41, 1e-7));
    assert!(close(d.n_v, -0.003_783_64, 1e-7));
    assert!(close(d.n_r, -0.002_054_04, 1e-7));
    assert!(close(d.y_vdot, -0.007_847_82, 1e-7));
    assert!(close(d.n_rdot, -0.000_387_079, 1e-8));
}

#[test]
fn mass_data_and_criteria() {
    let p = Params::default();
    // Söding: 2.7·1025·1993.17^(5/3)/65.1² = 206.1 t = 0.1009 m.
    assert!(close(p.masses.lambda11 / p.masses.mass, 0.100_90, 1e-4));
    // λ22 = 0.0078478·½·1025·65.1³ = 1.1096e6 kg; λ66 = 0.00038708·½ρL⁵ = 2.3195e8 kg m².
    assert!(close(p.masses.lambda22, 1.109_65e6, 1e2));
    assert!(close(p.masses.lambda66, 2.319_52e8, 1e4));
    // J_Z = 2.043e6·(0.25·65.1)² = 5.4114e8 kg m².
    assert!(close(p.masses.j_z, 2.043e6 * 16.275f64.powi(2), 1.0));
    let v0 = 13.0 * 1852.0 / 3600.0;
    let n_x = 65.1 * 290.0e3 / ((2.043e6 + p.masses.lambda11) * v0 * v0);
    assert!(close(p.n_x, n_x, 1e-12));
    assert!(close(p.n_x, 0.187_67, 1e-5));
    assert!(close(p.n_omega, 1.156_95, 1e-5));
    assert!(close(p.c_lambda2, 1.401_71, 1e-5));
    assert!(close(p.c_lambda21, 0.803_42, 1e-5));
    // C_λ2 − 1 = C_λ21/2 identically.
    assert!(close(p.c_lambda2 - 1.0, p.c_lambda21 / 2.0, 1e-12));
    let mut q = p;
    q.n_x = 0.0;
    q.recompute_criteria(&Bases { length: 65.1, speed: v0, force: 290.0e3 });
    assert!(close(q.n_x, p.n_x, 1e-15));
    assert!(p.validate().is_ok());
    q.c65 = -1.0;
    assert!(q.validate().is_err());
}

#[test]
fn coefficient_values() {
    // Independent numbers (K_F = 334.982, k_LT = 14.9224, see docs/parameters.md).
    let p = Params::default();
    let kf = prime_force_factor(&part(), FORCE_BASE_N);
    assert!(close(kf, 0.5 * 1025.0 * 65.1 * 65.1 * 6.687_778f64.powi(2) / 290.0e3, 1e-3));
    assert!(close(p.c11, 1.0, 0.0));
    assert!(close(p.c13, 0.5f64.sqrt(), 1e-15)); // −cos 135°
    assert!(close(p.c21, 2.564_74, 1e-4));
    assert!(close(p.c22, 13.430_2, 1e-3));
    assert!(close(p.c23, 0.751_19, 1e-4));
    assert!(close(p.c24, 1.319_94, 1e-4));
    assert!(close(p.c61, 0.873_05, 1e-4));
    assert!(close(p.c65, 1.376_13, 1e-4));
    assert!(close(p.c66, 0.839_38, 1e-4));
    assert_eq!((p.c12, p.c62, p.c63, p.c64), (0.0, 0.0, 0.0, 0.0));
}

#[test]
fn nominal_straight_run_resistance_is_one() {
    let p = Params::default();
    let f = resistance(&p, 1.0, 0.0, 0.0);
    assert!(close(f.x, -1.0, 1e-15));
    assert_eq!((f.y, f.n), (0.0, 0.0));
    // Quadratic in speed: at v̄ = 0.3, R̄_X = 0.09.
    assert!(close(resistance(&p, 0.3, 0.0, 0.0).x, -0.09, 1e-15));
}

#[test]
fn no_longitudinal_resistance_at_90_deg() {
    let p = Params::default();
    // cos 135° = −0.70711, sin⁴ 135° = 0.25, (2β/π)³ = 1: C11(−0.70711) − 0 + C13 = 0.
    assert!(close(r_x_form(&p, FRAC_PI_2), 0.0, 1e-12));
    let f = resistance(&p, 0.0, 1.0, 0.0);
    assert!(close(f.x, 0.0, 1e-12));
    // Pure sway: R̄_Y(90°) = C22 = C_D k_LT = 0.9·14.9224.
    assert!(close(f.y, -0.9 * 14.922_39, 1e-3));
    assert!(close(f.n, 0.0, 1e-12));
}

#[test]
fn forces_at_10_deg_drift_and_yaw_rate() {
    // β = 10°, Ω̄ = 0.3, v̄ = 1: v̄x = cos 10°, v̄y = sin 10°.
    let p = Params::default();
    let b = 10f64.to_radians();
    let f = resistance(&p, b.cos(), b.sin(), 0.3);
    let rx = p.c11 * 15f64.to_radians().cos() - p.c12 * 15f64.to_radians().sin().powi(4) + p.c13 / 729.0; // (2β/π)³ = (1/9)³
    let ry = p.c21 * 20f64.to_radians().sin() * b.cos()
        + p.c22 * b.sin().powi(2)
        + p.c23 * 20f64.to_radians().sin().powi(4);
    let mp = p.c61 * 20f64.to_radians().sin() + p.c62 * b.sin();
    assert!(close(f.x, -rx, 1e-12));
    assert!(close(f.y, -ry + p.c24 * 0.3 * b.cos(), 1e-12));
    assert!(close(f.n, mp - p.c65 * 0.3 - p.c66 * 0.09, 1e-12));
    // The same with the default numbers (worked in docs/parameters.md).
    assert!(close(f.x, -0.966_896, 1e-5));
    assert!(close(f.y, -0.889_149, 1e-5));
    assert!(close(f.n, -0.189_782, 1e-5));
}

#[test]
fn small_angle_slopes_match_clarke() {
    let part = part();
    let p = Params::default();
    let d = clarke83(&part);
    let q = 0.5 * part.rho * part.length.powi(3);
    let kf = 0.5 * part.rho * part.length.powi(2) * part.v0.powi(2) / FORCE_BASE_N;
    let m_p = part.displacement / q;
    let h = 1e-7;
    let dy_dv = (resistance(&p, 1.0, h, 0.0).y - resistance(&p, 1.0, -h, 0.0).y) / (2.0 * h);
    assert!(close(dy_dv, kf * d.y_v, 1e-5)); // Y'_v
    let dn_dv = (resistance(&p, 1.0, h, 0.0).n - resistance(&p, 1.0, -h, 0.0).n) / (2.0 * h);
    // Total N_v = viscous (hull forces) + Munk (the C_λ21 term, on the moment base).
    let munk = -p.c_lambda21 / p.n_x;
    assert!(close(dn_dv + munk, 2.0 * kf * d.n_v, 1e-5)); // N'_v
    let dn_dr = (resistance(&p, 1.0, 0.0, h).n - resistance(&p, 1.0, 0.0, -h).n) / (2.0 * h);
    assert!(close(dn_dr, 2.0 * kf * d.n_r, 1e-5)); // N'_r
    let dy_dr = (resistance(&p, 1.0, 0.0, h).y - resistance(&p, 1.0, 0.0, -h).y) / (2.0 * h);
    // Hull Y_r plus the centripetal −(m+λ11) u r = Clarke's Y'_r − m'.
    assert!(close(dy_dr - 1.0 / p.n_x, kf * (d.y_r - m_p), 1e-5));
    // Added masses: 1/N_X = (m+λ11) v0²/(L F_b) = (m' + m'_11) K_F.
    assert!(close(p.c_lambda2 / p.n_x, kf * (m_p - d.y_vdot), 1e-6));
}

#[test]
fn mirror_symmetry_port_starboard() {
    let p = Params::default();
    for &(vx, vy, om) in
        &[(1.0, 0.17, 0.3), (0.3, 0.05, -0.4), (0.1, 0.9, 0.2), (-0.8, 0.3, 0.1), (-0.2, 0.01, 1.0)]
    {
        let a = resistance(&p, vx, vy, om);
        let b = resistance(&p, vx, -vy, -om);
        assert!(close(a.x, b.x, 1e-14));
        assert!(close(a.y, -b.y, 1e-14));
        assert!(close(a.n, -b.n, 1e-14));
    }
}

#[test]
fn astern_is_the_fore_aft_mirror() {
    let p = Params::default();
    // Pure astern: resistance pushes forward with C11.
    let f = resistance(&p, -1.0, 0.0, 0.0);
    assert!(close(f.x, 1.0, 1e-15));
    assert!(close(f.y, 0.0, 1e-14) && close(f.n, 0.0, 1e-14));
    // β = 170° is the mirror of β = 10°: x and n change sign, y does not.
    let b = 10f64.to_radians();
    let ahead = resistance(&p, b.cos(), b.sin(), 0.0);
    let astern = resistance(&p, -b.cos(), b.sin(), 0.0);
    assert!(close(astern.x, -ahead.x, 1e-12));
    assert!(close(astern.y, ahead.y, 1e-12));
    assert!(close(astern.n, -ahead.n, 1e-12));
    // Continuous through 90°.
    let e = 1e-9;
    let l = resistance(&p, e, 1.0, 0.0);
    let r = resistance(&p, -e, 1.0, 0.0);
    assert!(close(l.x, r.x, 1e-7) && close(l.y, r.y, 1e-7) && close(l.n, r.n, 1e-7));
    // Sway force from yaw rate is odd in v̄x: C24 Ω̄ v̄x.
    let a = resistance(&p, 1.0, 0.0, 0.2);
    let s = resistance(&p, -1.0, 0.0, 0.2);
    assert!(close(a.y, p.c24 * 0.2, 1e-14) && close(s.y, -p.c24 * 0.2, 1e-14));
}

#[test]
fn rest_and_non_finite() {
    let p = Params::default();
    let f = resistance(&p, 0.0, 0.0, 0.5);
    assert_eq!((f.x, f.y), (0.0, 0.0));
    assert!(close(f.n, -p.c66 * 0.25, 1e-15));
    let g = resistance(&p, f64::NAN, f64::INFINITY, f64::NAN);
    assert_eq!((g.x, g.y, g.n), (0.0, 0.0, 0.0));
    assert_eq!(drift_angle(0.0, 0.0), 0.0);
    let d = derivatives(&p, &State { vx: f64::NAN, ..State::default() }, &Forces::default());
    assert!(d.to_array().iter().all(|v| v.is_finite()));
}

#[test]
fn pure_surge_nominal_is_steady() {
    let p = Params::default();
    let x = State { vx: 1.0, ..State::default() };
    let d = derivatives(&p, &x, &Forces { x: 1.0, y: 0.0, n: 0.0 });
    assert!(close(d.vx, 0.0, 1e-15) && d.vy == 0.0 && d.omega == 0.0);
    assert_eq!((d.x1, d.y1, d.psi), (1.0, 0.0, 0.0));
    // Without thrust: dv̄x/dT = −N_X.
    let d0 = derivatives(&p, &x, &Forces::default());
    assert!(close(d0.vx, -p.n_x, 1e-15));
}

#[test]
fn trajectory_kinematics() {
    let p = Params::default();
    // Heading east (ψ = 90°), moving ahead: the track goes east.
    let x = State { vx: 0.5, vy: 0.0, omega: 0.0, psi: FRAC_PI_2, ..State::default() };
    let d = derivatives(&p, &x, &Forces::default());
    assert!(close(d.x1, 0.0, 1e-15) && close(d.y1, 0.5, 1e-15));
    // Heading north, moving to starboard: east.
    let x = State { vx: 0.0, vy: 0.2, ..State::default() };
    let d = derivatives(&p, &x, &Forces::default());
    assert!(close(d.x1, 0.0, 1e-15) && close(d.y1, 0.2, 1e-15));
    // ψ = 30°, v̄x = 1, v̄y = 0.1: (cos30 − 0.1 sin30, sin30 + 0.1 cos30).
    let x = State { vx: 1.0, vy: 0.1, omega: 0.4, psi: 30f64.to_radians(), ..State::default() };
    let d = derivatives(&p, &x, &Forces::default());
    assert!(close(d.x1, 0.866_025_4 - 0.05, 1e-7) && close(d.y1, 0.5 + 0.086_602_54, 1e-7));
    assert_eq!(d.psi, 0.4);
    let s = State::from_slice(&x.to_array()).unwrap_or_default();
    assert_eq!(s, x);
    assert!(State::from_slice(&[1.0; 5]).is_none());
}

#[test]
fn coriolis_and_munk_conserve_kinetic_energy() {
    // Ideal fluid (all viscous terms 0): E ∝ v̄x²/N_X + C_λ2 v̄y²/N_X + Ω̄²/(2 N_Ω).
    let p = Params {
        c11: 0.0,
        c13: 0.0,
        c21: 0.0,
        c22: 0.0,
        c23: 0.0,
        c24: 0.0,
        c61: 0.0,
        c65: 0.0,
        c66: 0.0,
        ..Params::default()
    };
    let x = State { vx: 0.7, vy: -0.3, omega: 0.45, ..State::default() };
    let d = derivatives(&p, &x, &Forces::default());
    let de =
        x.vx * d.vx / p.n_x + p.c_lambda2 * x.vy * d.vy / p.n_x + x.omega * d.omega / (2.0 * p.n_omega);
    assert!(close(de, 0.0, 1e-14));
    // And the dimensional Fossen form: (J+λ66) ṙ = −(λ22−λ11) u v (SI), here u, v in m/s.
    let (l, v0) = (65.1, 13.0 * KNOT);
    let (u, v) = (x.vx * v0, x.vy * v0);
    let m = p.masses;
    let rdot = -(m.lambda22 - m.lambda11) * u * v / (m.j_z + m.lambda66);
    assert!(close(d.omega * v0 * v0 / (l * l), rdot, 1e-12));
    // (m+λ22) v̇ = −(m+λ11) u r.
    let r = x.omega * v0 / l;
    let vdot = -(m.mass + m.lambda11) * u * r / (m.mass + m.lambda22);
    assert!(close(d.vy * v0 * v0 / l, vdot, 1e-12));
}

#[test]
fn hull_alone_is_directionally_unstable() {
    let p = Params::default();
    let a = sway_yaw_jacobian(&p, &|_, _, _| Forces::default());
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    // det = (N_X N_Ω/C_λ2)·2 K_F²·C with Clarke's criterion C = Y'_v N'_r − N'_v (Y'_r − m').
    let d = clarke83(&part());
    let kf = prime_force_factor(&part(), FORCE_BASE_N);
    let m_p = part().displacement / (0.5 * 1025.0 * 65.1f64.powi(3));
    let c = d.y_v * d.n_r - d.n_v * (d.y_r - m_p);
    assert!(c < 0.0 && close(c, -1.382_37e-5, 1e-9));
    assert!(close(det, p.n_x * p.n_omega / p.c_lambda2 * 2.0 * kf * kf * c, 1e-5));
    assert!(close(det, -0.480_56, 1e-4));
    let (r1, i1, r2, _) = eigenvalues_2x2(&a);
    assert_eq!(i1, 0.0);
    assert!(close(r1, 0.194_31, 1e-4)); // unstable: doubling time ln2/0.1943 · 9.73 s = 35 s
    assert!(close(r2, -2.473_20, 1e-4));
}
