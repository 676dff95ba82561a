//! The MMG standard method (docs/mmg.md §1–§3): hull, propeller and rudder forces of a
//! single-screw, single-rudder ship after Yasukawa, H., Yoshimura, Y. (2015), "Introduction of
//! MMG standard method for ship maneuvering predictions", J Mar Sci Technol 20:37–52. The
//! equation numbers (Y1)… below are that paper's (1)…; SI units throughout, the prime system
//! of the paper: forces on ½ρL d U², moments on ½ρL² d U², v′ = v_m/U, r′ = r L/U.
//!
//! Axes: origin at midship, x forward, y to starboard, z down; r > 0 turns the bow to
//! starboard; δ > 0 turns the ship to starboard (the FMU's `rudder.angle` convention).
//! β = atan(−v_m/u) is the drift angle at midship.
//!
//! Motion (Y4): (m+m_x) u̇ − (m+m_y) v_m r − x_G m r² = X,
//! (m+m_y) v̇_m + (m+m_x) u r + x_G m ṙ = Y, (I_zG + x_G² m + J_z) ṙ + x_G m (v̇_m + u r) = N_m.
//! Hull (Y8)–(Y10), propeller (Y11)–(Y16), rudder (Y17)–(Y27): see each function.

use crate::model::error::ModelError;

/// The MMG coefficients of one ship (prime system unless a unit is given).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Longitudinal position of G from midship x_G (m, + forward).
    pub x_g: f64,
    /// Yaw radius of gyration k_zz as a fraction of L (1): I_zG = m (k_zz L)².
    pub k_zz: f64,
    /// Added masses m′_x, m′_y (on ½ρL²d) and added moment J′_z (on ½ρL⁴d).
    pub m_x: f64,
    /// m′_y (1).
    pub m_y: f64,
    /// J′_z (1).
    pub j_z: f64,
    /// Resistance coefficient R′_0 (1) at straight run.
    pub r0: f64,
    /// X′_vv, X′_vr, X′_rr, X′_vvvv (1).
    pub x_vv: f64,
    /// X′_vr (1).
    pub x_vr: f64,
    /// X′_rr (1).
    pub x_rr: f64,
    /// X′_vvvv (1).
    pub x_vvvv: f64,
    /// Y′_v … Y′_rrr (1).
    pub y_v: f64,
    /// Y′_r (1).
    pub y_r: f64,
    /// Y′_vvv (1).
    pub y_vvv: f64,
    /// Y′_vvr (1).
    pub y_vvr: f64,
    /// Y′_vrr (1).
    pub y_vrr: f64,
    /// Y′_rrr (1).
    pub y_rrr: f64,
    /// N′_v … N′_rrr (1).
    pub n_v: f64,
    /// N′_r (1).
    pub n_r: f64,
    /// N′_vvv (1).
    pub n_vvv: f64,
    /// N′_vvr (1).
    pub n_vvr: f64,
    /// N′_vrr (1).
    pub n_vrr: f64,
    /// N′_rrr (1).
    pub n_rrr: f64,
    /// Propeller diameter D_P (m).
    pub d_p: f64,
    /// Open-water K_T = k_0 + k_1 J + k_2 J² (1).
    pub k0: f64,
    /// k_1 (1).
    pub k1: f64,
    /// k_2 (1).
    pub k2: f64,
    /// K_Q/K_T (1): not part of the standard (which needs no torque); sets the motor load.
    pub kq_per_kt: f64,
    /// Thrust deduction t_P (1).
    pub t_p: f64,
    /// Wake fraction at straight run w_P0 (1).
    pub w_p0: f64,
    /// Propeller position x′_P (1, on L).
    pub x_p: f64,
    /// Wake-change constants C_1, C_2 (β_P > 0), C_2 (β_P < 0) of (Y15).
    pub c1: f64,
    /// C_2 for β_P > 0 (1).
    pub c2_pos: f64,
    /// C_2 for β_P < 0 (1).
    pub c2_neg: f64,
    /// Rudder area A_R (m²) and span H_R (m).
    pub a_r: f64,
    /// Rudder span H_R (m).
    pub h_r: f64,
    /// Rudder lift-gradient coefficient f_α (1).
    pub f_alpha: f64,
    /// Steering resistance deduction t_R (1).
    pub t_r: f64,
    /// Rudder force increase factor a_H (1).
    pub a_h: f64,
    /// Position of the additional lateral force x′_H (1, on L).
    pub x_h: f64,
    /// Rudder position x′_R (1, on L).
    pub x_r: f64,
    /// Wake ratio propeller/rudder ε (1).
    pub eps: f64,
    /// Experimental constant κ of u_R (1).
    pub kappa: f64,
    /// Effective rudder position l′_R (1).
    pub l_r: f64,
    /// Flow-straightening γ_R for β_R > 0 and β_R < 0 (1).
    pub gamma_pos: f64,
    /// γ_R for β_R < 0 (1).
    pub gamma_neg: f64,
}

/// The first `(name, value)` that is not finite or fails `ok`, as the error with `reason`.
fn check(list: &[(&'static str, f64)], ok: fn(f64) -> bool, reason: &'static str) -> Result<(), ModelError> {
    match list.iter().find(|(_, v)| !(v.is_finite() && ok(*v))) {
        Some(&(name, value)) => Err(ModelError::BadParameter { name, value, reason }),
        None => Ok(()),
    }
}

impl Params {
    /// KVLCC2 (Yasukawa & Yoshimura 2015, Tables 1–4; the L7 model's coefficients, used at
    /// full scale as the paper does). Full-scale particulars in [`crate::model::ship::vessel`].
    pub fn kvlcc2() -> Params {
        Params {
            x_g: 11.2,
            k_zz: 0.25,
            m_x: 0.022,
            m_y: 0.223,
            j_z: 0.011,
            r0: 0.022,
            x_vv: -0.040,
            x_vr: 0.002,
            x_rr: 0.011,
            x_vvvv: 0.771,
            y_v: -0.315,
            y_r: 0.083,
            y_vvv: -1.607,
            y_vvr: 0.379,
            y_vrr: -0.391,
            y_rrr: 0.008,
            n_v: -0.137,
            n_r: -0.049,
            n_vvv: -0.030,
            n_vvr: -0.294,
            n_vrr: 0.055,
            n_rrr: -0.013,
            d_p: 9.86,
            k0: 0.2931,
            k1: -0.2753,
            k2: -0.1385,
            kq_per_kt: 0.12,
            t_p: 0.220,
            w_p0: 0.40,
            x_p: -0.48,
            c1: 2.0,
            c2_pos: 1.6,
            c2_neg: 1.1,
            a_r: 112.5,
            h_r: 15.80,
            f_alpha: 2.747,
            t_r: 0.387,
            a_h: 0.312,
            x_h: -0.464,
            x_r: -0.5,
            eps: 1.09,
            kappa: 0.50,
            l_r: -0.710,
            gamma_pos: 0.640,
            gamma_neg: 0.395,
        }
    }

    /// Checks that the set can be integrated.
    pub fn validate(&self) -> Result<(), ModelError> {
        check(&[("mmg.k_zz", self.k_zz), ("mmg.H_R", self.h_r), ("mmg.f_alpha", self.f_alpha)], |v| v > 0.0, "must be finite and > 0")?;
        // D_P = 0: no MMG screw (the plant's pods propel the hull); A_R = 0: no MMG rudder
        let non_negative = [
            ("mmg.m_x", self.m_x),
            ("mmg.m_y", self.m_y),
            ("mmg.J_z", self.j_z),
            ("mmg.R0", self.r0),
            ("mmg.D_P", self.d_p),
            ("mmg.A_R", self.a_r),
        ];
        check(&non_negative, |v| v >= 0.0, "must be finite and >= 0")?;
        check(&[("mmg.t_P", self.t_p), ("mmg.w_P0", self.w_p0), ("mmg.t_R", self.t_r)], |v| (0.0..1.0).contains(&v), "must be in [0, 1)")?;
        let all = [
            self.x_g, self.x_vv, self.x_vr, self.x_rr, self.x_vvvv, self.y_v, self.y_r, self.y_vvv, self.y_vvr,
            self.y_vrr, self.y_rrr, self.n_v, self.n_r, self.n_vvv, self.n_vvr, self.n_vrr, self.n_rrr, self.k0,
            self.k1, self.k2, self.kq_per_kt, self.x_p, self.c1, self.c2_pos, self.c2_neg, self.a_h, self.x_h,
            self.x_r, self.eps, self.kappa, self.l_r, self.gamma_pos, self.gamma_neg,
        ];
        check(&all.map(|v| ("mmg.*", v)), |_| true, "every MMG coefficient must be finite")
    }

    /// Open-water thrust coefficient K_T(J) = k_0 + k_1 J + k_2 J² (Y13).
    pub fn k_t(&self, j: f64) -> f64 {
        self.k0 + self.k1 * j + self.k2 * j * j
    }
}

/// The ship the MMG forces act on: particulars (SI) and the coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ship {
    /// Length between perpendiculars L (m).
    pub length: f64,
    /// Draft d (m).
    pub draft: f64,
    /// Mass m (kg).
    pub mass: f64,
    /// Water density ρ (kg/m³).
    pub rho: f64,
    /// The coefficients.
    pub c: Params,
}

/// Body velocities at midship (m/s, rad/s).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motion {
    /// Surge u (m/s).
    pub u: f64,
    /// Sway at midship v_m (m/s, + starboard).
    pub v: f64,
    /// Yaw rate r (rad/s, + bow to starboard).
    pub r: f64,
}

/// Forces (N) and moments about midship (N m) of the MMG components.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads {
    /// Total surge force X (N).
    pub x: f64,
    /// Total sway force Y (N).
    pub y: f64,
    /// Total yaw moment about midship N_m (N m).
    pub n: f64,
    /// Propeller thrust T (N).
    pub thrust: f64,
    /// Propeller torque Q (N m).
    pub torque: f64,
    /// Rudder normal force F_N (N).
    pub f_n: f64,
}

impl Ship {
    fn q(&self) -> f64 {
        0.5 * self.rho * self.length * self.draft
    }

    /// Hull forces (Y8)–(Y10): X_H, Y_H, N_H, written as U² X′(v′, r′) multiplied out so that
    /// nothing is divided by U at rest (every term → 0 with U).
    pub fn hull(&self, m: &Motion) -> (f64, f64, f64) {
        let c = &self.c;
        let (u, v, rl) = (m.u, m.v, m.r * self.length);
        let uu = (u * u + v * v).sqrt();
        let inv = if uu > 1e-9 { 1.0 / uu } else { 0.0 };
        // U² v′^a r′^b = v^a (rL)^b U^(2−a−b)
        let x = -c.r0 * uu * uu + c.x_vv * v * v + c.x_vr * v * rl + c.x_rr * rl * rl + c.x_vvvv * v.powi(4) * inv * inv;
        let cubic = |k: [f64; 4]| (k[0] * v.powi(3) + k[1] * v * v * rl + k[2] * v * rl * rl + k[3] * rl.powi(3)) * inv;
        let y = c.y_v * v * uu + c.y_r * rl * uu + cubic([c.y_vvv, c.y_vvr, c.y_vrr, c.y_rrr]);
        let n = c.n_v * v * uu + c.n_r * rl * uu + cubic([c.n_vvv, c.n_vvr, c.n_vrr, c.n_rrr]);
        let q = self.q();
        (q * x, q * y, q * self.length * n)
    }

    /// Effective wake in maneuvering (Y15): 1 − w_P = (1 − w_P0)[1 + (1 − e^{−C_1|β_P|})(C_2 − 1)],
    /// β_P = β − x′_P r′.
    pub fn one_minus_wake(&self, m: &Motion) -> f64 {
        let c = &self.c;
        let uu = (m.u * m.u + m.v * m.v).sqrt();
        if uu < 1e-9 {
            return 1.0 - c.w_p0;
        }
        let beta = (-m.v).atan2(m.u);
        let beta_p = beta - c.x_p * m.r * self.length / uu;
        let c2 = if beta_p > 0.0 { c.c2_pos } else { c.c2_neg };
        (1.0 - c.w_p0) * (1.0 + (1.0 - (-c.c1 * beta_p.abs()).exp()) * (c2 - 1.0))
    }

    /// Propeller (Y11)–(Y16) at n (rev/s) and the rudder (Y17)–(Y27) at δ (rad): the total
    /// loads with the hull's. The standard covers n ≥ 0 ahead; for n ≤ 0 the screw gives
    /// neither thrust nor torque and the rudder sees the bare wake flow.
    pub fn loads(&self, m: &Motion, n_rps: f64, delta: f64) -> Loads {
        let c = &self.c;
        let (xh, yh, nh) = self.hull(m);
        let u_p = self.one_minus_wake(m) * m.u;
        let n = n_rps.max(0.0);
        let d = c.d_p;
        // K_T n² written without J = u_P/(nD) so that n → 0 stays finite (J → ∞ is not used)
        let (kt, kq_n2) = if n > 1e-6 && d > 0.0 {
            let kt = c.k_t(u_p / (n * d));
            (kt, c.kq_per_kt * kt * n * n)
        } else {
            (0.0, 0.0)
        };
        let thrust = self.rho * n * n * d.powi(4) * kt;
        let torque = self.rho * d.powi(5) * kq_n2;
        // (Y23) u_R = ε u_P √(η{1 + κ(√(1 + 8K_T/(πJ²)) − 1)}² + 1 − η), written with u_P, n
        let eta = d / c.h_r;
        let jet = (u_p * u_p + 8.0 * kt.max(0.0) * n * n * d * d / std::f64::consts::PI).sqrt();
        let slip = u_p + c.kappa * (jet - u_p);
        let u_r = c.eps * (eta * slip * slip + (1.0 - eta) * u_p * u_p).sqrt();
        // (Y24)–(Y26) v_R = U γ_R β_R, β_R = β − l′_R r′
        let uu = (m.u * m.u + m.v * m.v).sqrt();
        let v_r = if uu > 1e-9 {
            let beta_r = (-m.v).atan2(m.u) - c.l_r * m.r * self.length / uu;
            uu * if beta_r > 0.0 { c.gamma_pos } else { c.gamma_neg } * beta_r
        } else {
            0.0
        };
        // (Y21)–(Y22) F_N = ½ρA_R U_R² f_α sin α_R, α_R = δ − atan(v_R/u_R)
        let alpha_r = delta - v_r.atan2(u_r);
        let f_n = 0.5 * self.rho * c.a_r * (u_r * u_r + v_r * v_r) * c.f_alpha * alpha_r.sin();
        // (Y17)–(Y19)
        let xr = -(1.0 - c.t_r) * f_n * delta.sin();
        let yr = -(1.0 + c.a_h) * f_n * delta.cos();
        let nr = -(c.x_r + c.a_h * c.x_h) * self.length * f_n * delta.cos();
        Loads { x: xh + (1.0 - c.t_p) * thrust + xr, y: yh + yr, n: nh + nr, thrust, torque, f_n }
    }

    /// Accelerations (u̇, v̇_m, ṙ) of (Y4) under the loads `x, y, n_m` (N, N, N m about
    /// midship), the 2×2 sway–yaw system solved in closed form.
    pub fn accelerations(&self, m: &Motion, x: f64, y: f64, n_m: f64) -> (f64, f64, f64) {
        let c = &self.c;
        let q = self.q();
        let l = self.length;
        let (mass, mx, my) = (self.mass, c.m_x * q * l, c.m_y * q * l);
        let jz = c.j_z * q * l.powi(3);
        let izg = mass * (c.k_zz * l).powi(2);
        let xg = c.x_g;
        let du = (x + (mass + my) * m.v * m.r + xg * mass * m.r * m.r) / (mass + mx);
        // [m+m_y, x_G m; x_G m, I] [v̇; ṙ] = [Y − (m+m_x) u r; N − x_G m u r]
        let i_tot = izg + xg * xg * mass + jz;
        let b1 = y - (mass + mx) * m.u * m.r;
        let b2 = n_m - xg * mass * m.u * m.r;
        let det = (mass + my) * i_tot - (xg * mass).powi(2);
        let dv = (b1 * i_tot - xg * mass * b2) / det;
        let dr = ((mass + my) * b2 - xg * mass * b1) / det;
        (du, dv, dr)
    }

    /// The propeller speed (rev/s) at which the ship is in surge equilibrium at speed `u`
    /// (m/s) straight ahead: R′_0 ½ρLdu² = (1 − t_P) ρ n² D⁴ K_T(J), solved in closed form
    /// (a quadratic in n).
    pub fn self_propulsion_rps(&self, u: f64) -> f64 {
        let c = &self.c;
        let resistance = c.r0 * self.q() * u * u;
        let u_p = (1.0 - c.w_p0) * u;
        let d = c.d_p;
        let k = resistance / ((1.0 - c.t_p) * self.rho * d.powi(4));
        let (a, b, cc) = (c.k0, c.k1 * u_p / d, c.k2 * u_p * u_p / (d * d) - k);
        (-b + (b * b - 4.0 * a * cc).sqrt()) / (2.0 * a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kvlcc2() -> Ship {
        Ship { length: 320.0, draft: 20.8, mass: 312_600.0 * 1025.0, rho: 1025.0, c: Params::kvlcc2() }
    }

    #[test]
    fn straight_run_at_the_self_propulsion_rpm_is_in_equilibrium() {
        let s = kvlcc2();
        let u = 15.5 * crate::units::KNOT;
        let n = s.self_propulsion_rps(u);
        let l = s.loads(&Motion { u, v: 0.0, r: 0.0 }, n, 0.0);
        assert!(l.x.abs() < 1e-6 * l.thrust, "X = {} N at n = {n}", l.x);
        assert!(l.y.abs() < 1e-9 && l.n.abs() < 1e-9);
        // J at the self-propulsion point inside the open-water fit's range (K_T > 0)
        let j = (1.0 - s.c.w_p0) * u / (n * s.c.d_p);
        assert!(s.c.k_t(j) > 0.1 && j > 0.1 && j < 0.6, "J = {j}");
    }

    #[test]
    fn starboard_rudder_gives_a_starboard_yaw_moment_and_mirror_symmetry_holds_at_zero_drift() {
        let s = kvlcc2();
        let u = 7.97;
        let n = s.self_propulsion_rps(u);
        let m = Motion { u, v: 0.0, r: 0.0 };
        let plus = s.loads(&m, n, 0.3);
        let minus = s.loads(&m, n, -0.3);
        assert!(plus.n > 0.0 && plus.y < 0.0, "{plus:?}");
        assert!((plus.n + minus.n).abs() < 1e-9 * plus.n.abs());
        assert!((plus.x - minus.x).abs() < 1e-9 * plus.x.abs().max(1.0));
    }

    #[test]
    fn loads_are_finite_at_rest_and_with_the_screw_stopped() {
        let s = kvlcc2();
        for (m, n) in [(Motion::default(), 0.0), (Motion::default(), 1.5), (Motion { u: 3.0, v: -1.0, r: 0.01 }, 0.0)] {
            let l = s.loads(&m, n, 0.5);
            assert!(l.x.is_finite() && l.y.is_finite() && l.n.is_finite(), "{l:?}");
        }
    }

    #[test]
    fn bad_coefficients_are_refused_by_name() {
        let name = |p: Params| match p.validate() {
            Err(ModelError::BadParameter { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        let k = Params::kvlcc2();
        assert_eq!(name(Params { h_r: 0.0, ..k }), "mmg.H_R");
        assert_eq!(name(Params { d_p: -1.0, ..k }), "mmg.D_P");
        assert_eq!(name(Params { t_p: 1.0, ..k }), "mmg.t_P");
        assert_eq!(name(Params { n_vvr: f64::NAN, ..k }), "mmg.*");
        assert!(Params { d_p: 0.0, a_r: 0.0, ..k }.validate().is_ok());
    }

    #[test]
    fn the_sway_yaw_solution_satisfies_both_equations() {
        let s = kvlcc2();
        let m = Motion { u: 6.0, v: -0.4, r: 0.004 };
        let (y, n) = (1.0e6, -2.0e8);
        let (_, dv, dr) = s.accelerations(&m, 0.0, y, n);
        let c = &s.c;
        let q = s.q();
        let l = s.length;
        let (mx, my, jz) = (c.m_x * q * l, c.m_y * q * l, c.j_z * q * l.powi(3));
        let izg = s.mass * (c.k_zz * l).powi(2);
        let r1 = (s.mass + my) * dv + (s.mass + mx) * m.u * m.r + c.x_g * s.mass * dr - y;
        let r2 = (izg + c.x_g * c.x_g * s.mass + jz) * dr + c.x_g * s.mass * (dv + m.u * m.r) - n;
        assert!(r1.abs() < 1e-6 * y.abs() && r2.abs() < 1e-6 * n.abs(), "{r1} {r2}");
    }
}
