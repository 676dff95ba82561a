//! Tunnel thrusters, hydrodynamics and pitch servo (docs/model.md §11, paper (P1)–(P21)).
//! Index 0 = bow (ThB), 1 = stern (ThA). The drive motor and soft starter live with the other
//! machines (docs/model.md §4, §11 "Drive"); this file takes the propeller speed and gives the
//! propeller's thrust, torque, and the side force and yaw moment it puts on the hull.
//!
//! Hoffmann's method [14], as the paper condenses it, each call in this order:
//! 1. jet advance `λ_s = 0.3015 |P/D|` (P10);
//! 2. advance `λ = −λ_s √ζ_k` (P9, P14) plus the axial inflow from sway and yaw (below),
//!    clipped to `±lambda_max`;
//! 3. `k_p` (P11), `k_Q` (P12) on |P/D|, blended to `k_p = 0`, `k_Q = k_Q0` at zero pitch;
//! 4. `P_Th = k_p ρ n² D⁴` (P15), `M_Th = k_Q ρ n² D⁵`, `T_Th = P_Th (1 + t_Th)` (P16);
//! 5. forward-speed interaction `m = v/v_s` (P17), `T̄⁰(m)` (P19), `h̄_c(m)` (P21), side force
//!    `T_Th T̄⁰` and moment `T_Th h_h − ΔT h_c` (P18) with `ΔT = T_Th (1 − T̄⁰)`; the fits and
//!    their recovery above m = 1 live in `suction`.
//!
//! As written, (P10)–(P16) are explicit: the paper's "successive approximations" (the
//! refinement of k_Q after λ is known) need no loop here, because λ does not depend on the
//! thrust. The momentum jet speed (`momentum_vs`, the default) depends on T_Th but enters only
//! `m`, which acts after the thrust is known, so that too is explicit.
//!
//! Sign conventions. `P/D > 0` pushes the hull to starboard (+Y), so the jet leaves the tunnel
//! to port. Forces are + to starboard, yaw moments + bow to starboard (about G, `N = x F_y`).
//! The propeller speed `n` is normally ≥ 0 (a CPP thruster turns one way); a reversed `n`
//! reverses the thrust (the effective thrust direction is `sign(P/D)·sign(n)`), and the torque
//! always has the sign of `n` (it opposes the rotation).
//!
//! Axial inflow, the sign chosen. `v_axial = v_y + r x_h L` is the transverse velocity of the
//! hull at the tunnel through the water (+ = to starboard). When the hull there moves the way
//! the thrust points, the water, seen from the hull, enters the tunnel from the side the thrust
//! points to and flows through it with the jet: the screw advances, exactly as a main
//! propeller does when its ship moves ahead. (P3)–(P5) count such an inflow `v` along the jet
//! as positive advance, so `λ_a = +sign(P/D)·sign(n)·v_axial/(|n| D)`. DIFFERS (sign) from
//! the commonly printed `−sign(P/D)(v_y + Ω x_h)/(nD)`, which holds only if `(v_y + Ω x_h)` is
//! read as the water's velocity relative to the hull. Note that the fit (P11) has
//! `∂k_p/∂λ = +0.05 > 0` (the paper uses it for the loss term: more tunnel resistance, more
//! negative λ, less thrust), so an advancing screw gains a little thrust here, whereas
//! momentum theory (P5) would have it lose some; the effect is ~1 % at realistic sway
//! (`Δλ ≈ 0.06` for 0.5 m/s at nD = 8 m/s). We follow the paper's fit.
//!
//! Known inconsistency, kept (docs/model.md §11): the momentum form (P8),
//! `k_p = (π/8) λ_s² (1 + ζ_k)`, gives 0.043 at P/D = 1, ζ_k = 0.2, about 7× less than the fit
//! (P11) gives (0.296). So λ_s of (P10) is not a momentum-consistent jet speed. The thrust is
//! (P11)'s; the jet speed in m is, by default (`momentum_vs`), the momentum value
//! `√(T_Th/(ρ A_0))` (5.12 m/s for every thruster of this model's sizing), the jet speed the
//! published tunnel-thruster tests use. With it the paper's statement holds: at 3, 4, 5 kn
//! (m = 0.30, 0.40, 0.50) the side force is 0.41, 0.32, 0.28 of T_Th and the moment 0.56,
//! 0.55, 0.59 of T_Th h_h, the least moment at 3.6 kn. (P10)'s `λ_s n D` (2.40 m/s) puts
//! those speeds at m = 0.64 … 1.07 and gives moments 0.69 … 0.94 (docs/model.md §11.4).
//!
//! (P13) is garbled: `M_Th = 9550 (k_Q 2π D⁵ n³)/n` mixes the power form `2π k_Q ρ n³ D⁵` (with
//! ρ missing) and the kW/rpm conversion `M[N·m] = 9550 P[kW]/n[rpm]`. We use the standard
//! `M_Th = k_Q ρ n² D⁵`.

use crate::model::math::{clamp, finite_or_zero, non_negative, sgn};
use super::suction;
pub use super::suction::{h_c_rel, m0_rel_p20, t0_rel};
use crate::model::error::ModelError;
use crate::units::Bases;
use std::f64::consts::PI;

/// Example vessel: propulsion motors' total power (W), the base of `K_TR` (Table 1).
pub const PLANT_POWER_W: f64 = 3240.0e3;
/// Example vessel: the bow thruster as built (W).
pub const REF_POWER_W: f64 = 150.0e3;
/// Reference blade-tip speed π n D at rated speed (m/s): 25 m/s is typical of CPP tunnel
/// thrusters (limited by cavitation and noise in a tunnel close to the surface).
pub const REF_TIP_SPEED: f64 = 25.0;

/// Parameters of one tunnel thruster (screw, tunnel and pitch servo).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Propeller (tunnel) diameter D (m).
    pub d: f64,
    /// Rated propeller speed n_0 (rev/s), at rated motor speed (ω̄_Th = 1).
    pub n0: f64,
    /// Tunnel resistance coefficient ζ_k (1), (P6)–(P9): inlet, outlet, grids and wall
    /// friction of the tunnel, in dynamic heads of the jet; 0.1 … 0.3 for usual tunnels.
    pub zeta_k: f64,
    /// Absorption coefficient t_Th (1), (P16): T_Th = P_Th (1 + t_Th), the share the tunnel
    /// and the hull add to the screw's own thrust; ≈ 0.1.
    pub t_th: f64,
    /// Position of the tunnel along X as a fraction of L, signed (1): bow +0.45, stern −0.42.
    pub x_h: f64,
    /// Largest pitch ratio |P/D| (1), the set-point's clamp and the sizing point.
    pub pd_max: f64,
    /// Pitch servo rate limit (P/D per s).
    pub pitch_rate: f64,
    /// Pitch servo time constant of the first-order link inside the rate limit (s).
    pub pitch_tau: f64,
    /// Zero-pitch torque coefficient k_Q0 (1): the drag torque of the blades at P/D = 0.
    pub kq0: f64,
    /// |P/D| at and above which (P11)/(P12) are used as printed (1); below, the C¹ blend to
    /// `k_p = 0`, `k_Q = k_Q0` at P/D = 0.
    pub pd_blend: f64,
    /// Clip of the advance λ to `[−lambda_max, +lambda_max]` (1): the range of the fits.
    pub lambda_max: f64,
    /// Water density ρ (kg/m³).
    pub rho: f64,
    /// `true` (default): v_s of (P17) is the momentum value `√(|T_Th|/(ρ A_0))`, the jet
    /// speed of the published tunnel-thruster data (`suction`); `false`: (P10)'s `λ_s n D`.
    pub momentum_vs: bool,
    /// Speed ratio m at and above which the suction has vanished (1, > 1): the recovery
    /// above the fits' range (`suction`, docs/model.md §11.4).
    pub m_rec: f64,
    /// Rated power of the thruster motor (W); with n_0 it sets the torque base.
    pub power_rated_w: f64,
    /// Interlock: motor speed at which the pitch servo is released (per unit of rated).
    pub ready_speed: f64,
    /// Interlock with a latch: motor speed below which a released servo is blocked again
    /// (per unit of rated).
    pub ready_drop_speed: f64,
    /// Interlock: soft-starter output γ_Th at which the start counts as finished (1).
    pub ready_gamma: f64,
}

impl Default for Params {
    /// The example vessel's bow thruster (150 kW, sized at 25 m/s tip speed).
    fn default() -> Self {
        Params::bow()
    }
}

impl Params {
    /// Everything but size and position: the shared reference data.
    fn generic(x_h: f64) -> Params {
        let mut p = Params {
            d: 1.0,
            n0: 1.0,
            zeta_k: 0.2,
            t_th: 0.1,
            x_h,
            pd_max: 1.0,
            pitch_rate: 0.13,
            pitch_tau: 1.0,
            kq0: 0.004,
            pd_blend: 0.8,
            lambda_max: 0.3,
            rho: 1025.0,
            momentum_vs: true,
            m_rec: suction::M_REC_DEFAULT,
            power_rated_w: REF_POWER_W,
            ready_speed: 0.95,
            ready_drop_speed: 0.8,
            ready_gamma: 0.99,
        };
        let (d, n0) = design_point(&p, REF_POWER_W, REF_TIP_SPEED);
        p.d = d;
        p.n0 = n0;
        p
    }

    /// The example vessel's bow thruster ThB: 150 kW at x_h = +0.45.
    pub fn bow() -> Params {
        Params::generic(0.45)
    }

    /// A stern thruster ThA of the same size at x_h = −0.42 (the example vessel has none
    /// fitted; the size is the bow unit's until `sized` is applied).
    pub fn stern() -> Params {
        Params::generic(-0.42)
    }

    /// Disc area A_0 = π D²/4 (m²).
    pub fn disc_area(&self) -> f64 {
        PI * self.d * self.d / 4.0
    }

    /// Rated torque of the thruster at the propeller shaft, `P_rated / (2π n_0)` (N·m): the
    /// base of `Forces::torque_pu`.
    pub fn torque_base_nm(&self) -> f64 {
        self.power_rated_w / (2.0 * PI * self.n0)
    }

    /// Checks the parameters; the blend needs the fits positive at its joint.
    pub fn validate(&self) -> Result<(), ModelError> {
        let bad = |name, value, reason| Err(ModelError::BadParameter { name, value, reason });
        let pos = |x: f64| x > 0.0 && x.is_finite();
        if !pos(self.d) {
            return bad("thruster.D", self.d, "must be finite and > 0");
        }
        if !pos(self.n0) {
            return bad("thruster.n0", self.n0, "must be finite and > 0");
        }
        if !(self.zeta_k >= 0.0 && self.zeta_k <= 1.0) {
            return bad("thruster.zeta_k", self.zeta_k, "must be in [0, 1]");
        }
        if !(self.t_th > -1.0 && self.t_th <= 1.0) {
            return bad("thruster.t_Th", self.t_th, "must be in (-1, 1]");
        }
        if !(self.x_h.is_finite() && self.x_h.abs() <= 0.5) {
            return bad("thruster.x_h", self.x_h, "must be in [-0.5, 0.5] (fraction of L)");
        }
        if !(self.pd_max > 0.0 && self.pd_max <= 2.0) {
            return bad("thruster.PD_max", self.pd_max, "must be in (0, 2]");
        }
        if !pos(self.pitch_rate) {
            return bad("thruster.pitch_rate", self.pitch_rate, "must be finite and > 0");
        }
        if !pos(self.pitch_tau) {
            return bad("thruster.pitch_tau", self.pitch_tau, "must be finite and > 0");
        }
        if !pos(self.lambda_max) {
            return bad("thruster.lambda_max", self.lambda_max, "must be finite and > 0");
        }
        non_negative("thruster.kQ0", self.kq0)?;
        if !(self.pd_blend > 0.0 && self.pd_blend <= 2.0) {
            return bad("thruster.pd_blend", self.pd_blend, "must be in (0, 2]");
        }
        // At the joint, with the most negative advance, the fits must exceed the
        // zero-pitch values, or the blend would dip below them.
        let lm = self.lambda_max;
        if !pos(kp_fit(self.pd_blend, -lm)) {
            return bad("thruster.pd_blend", self.pd_blend, "the k_p fit (P11) is not positive there");
        }
        if !pos(kq_fit(self.pd_blend, -lm) - self.kq0) {
            return bad("thruster.kQ0", self.kq0, "must be below the k_Q fit (P12) at pd_blend");
        }
        if !(self.m_rec > 1.0 && self.m_rec <= suction::M_MAX) {
            return bad("thruster.m_rec", self.m_rec, "must be in (1, 10]");
        }
        if !pos(self.rho) {
            return bad("thruster.rho", self.rho, "must be finite and > 0");
        }
        if !pos(self.power_rated_w) {
            return bad("thruster.power", self.power_rated_w, "must be finite and > 0");
        }
        if !(self.ready_speed > 0.0 && self.ready_speed <= 1.0) {
            return bad("thruster.ready_speed", self.ready_speed, "must be in (0, 1]");
        }
        if !(self.ready_drop_speed >= 0.0 && self.ready_drop_speed <= self.ready_speed) {
            return bad("thruster.ready_drop_speed", self.ready_drop_speed, "must be in [0, ready_speed]");
        }
        if !(self.ready_gamma > 0.0 && self.ready_gamma <= 1.0) {
            return bad("thruster.ready_gamma", self.ready_gamma, "must be in (0, 1]");
        }
        Ok(())
    }
}

/// `D = √(P π² / (2 k_Q ρ U_t³))`, `n = U_t / (π D)`: the diameter and speed at which the
/// screw absorbs `power_w` at |P/D| = PD_max and tip speed `tip_speed`, from
/// `P = 2π k_Q ρ n³ D⁵` with `n = U_t/(πD)`, k_Q from (P12) at the bollard advance (P14).
fn design_point(p: &Params, power_w: f64, tip_speed: f64) -> (f64, f64) {
    let lam = -lambda_s(p.pd_max) * p.zeta_k.sqrt();
    let kq = kq(p, p.pd_max, lam);
    let d = (power_w * PI * PI / (2.0 * kq * p.rho * tip_speed.powi(3))).sqrt();
    (d, tip_speed / (PI * d))
}

/// A thruster of `power_w` designed from first principles at `tip_speed` (m/s), with the
/// rest of the data (PD_max, ζ_k, ρ, …) from `base`: see `design_point`. For 150 kW at
/// 25 m/s this gives D = 0.963 m, n_0 = 8.26 rev/s (496 rpm).
pub fn design(power_w: f64, tip_speed: f64, base: &Params) -> Result<Params, ModelError> {
    if !(power_w > 0.0 && power_w.is_finite()) {
        let reason = "must be finite and > 0";
        return Err(ModelError::BadParameter { name: "thruster.power", value: power_w, reason });
    }
    if !(tip_speed > 0.0 && tip_speed.is_finite()) {
        let reason = "must be finite and > 0";
        return Err(ModelError::BadParameter { name: "thruster.tip_speed", value: tip_speed, reason });
    }
    base.validate()?;
    let (d, n0) = design_point(base, power_w, tip_speed);
    Ok(Params { d, n0, power_rated_w: power_w, ..*base })
}

/// docs/model.md §11 sizing: the thruster of power `K_TR × plant_power_w` obtained from
/// `reference` at constant tip speed and constant PD_max: `D ∝ √P`, `n_0 ∝ 1/D`. Then
/// `P ∝ n³D⁵ ∝ D²` as required, thrust ∝ n²D⁴ ∝ D² ∝ P, and `v_s = λ_s n D` (hence `m`) is
/// unchanged. For the example vessel `plant_power_w` = `PLANT_POWER_W` (2 × 1620 kW).
pub fn sized(k_tr: f64, plant_power_w: f64, reference: &Params) -> Result<Params, ModelError> {
    if !(k_tr > 0.0 && k_tr <= 1.0) {
        return Err(ModelError::BadParameter { name: "plant.K_TR", value: k_tr, reason: "must be in (0, 1]" });
    }
    if !(plant_power_w > 0.0 && plant_power_w.is_finite()) {
        let reason = "must be finite and > 0";
        return Err(ModelError::BadParameter { name: "plant.power", value: plant_power_w, reason });
    }
    reference.validate()?;
    let power = k_tr * plant_power_w;
    let d = reference.d * (power / reference.power_rated_w).sqrt();
    let n0 = reference.n0 * reference.d / d;
    Ok(Params { d, n0, power_rated_w: power, ..*reference })
}

/// (P10) Relative jet advance `λ_s = v_s/(nD) = 0.3015 |P/D|` (1).
pub fn lambda_s(pd: f64) -> f64 {
    0.3015 * pd.abs()
}

/// (P11) as printed: `k_p = 0.0314 x² + 0.3417 x − 0.0706 + 0.05 λ` at `x = |P/D|`.
/// Positive only above x ≈ 0.20 (at λ = 0).
pub fn kp_fit(x: f64, lambda: f64) -> f64 {
    0.0314 * x * x + 0.3417 * x - 0.0706 + 0.05 * lambda
}

/// (P12) as printed: `k_Q = 0.0434 x² + 0.025 x − 0.0179 + 0.005 λ` at `x = |P/D|`.
/// Positive only above x ≈ 0.42 (at λ = 0).
pub fn kq_fit(x: f64, lambda: f64) -> f64 {
    0.0434 * x * x + 0.025 * x - 0.0179 + 0.005 * lambda
}

/// Thrust coefficient k_p (1) at `x = |P/D|` and advance `lambda`: (P11) for
/// `x ≥ pd_blend`. DIFFERS: below, where the fit falls to −0.0706 at zero pitch (no screw
/// does), the quadratic `g(x) = c_1 x + c_2 x²` with `g(0) = 0` and value and slope equal to
/// the fit's at `x_b = pd_blend`: `c_2 = (f′ x_b − f)/x_b²`, `c_1 = (2f − f′ x_b)/x_b`
/// (`f = kp_fit(x_b, λ)`, `f′ = 0.0628 x_b + 0.3417`). Linear in x near zero, as a lifting
/// blade's thrust is in its pitch angle; with the sign of P/D applied outside, the signed
/// k_p is C¹ through zero too. For x_b = 0.8 it lies above the fit by at most 0.0104
/// (10 %) on 0.5 ≤ x ≤ 0.8, where the fit is still positive and plausible.
pub fn kp(p: &Params, x: f64, lambda: f64) -> f64 {
    let xb = p.pd_blend;
    if x >= xb {
        return kp_fit(x, lambda);
    }
    let f = kp_fit(xb, lambda);
    let df = 0.0628 * xb + 0.3417;
    let c2 = (df * xb - f) / (xb * xb);
    let c1 = (2.0 * f - df * xb) / xb;
    x * (c1 + c2 * x)
}

/// Torque coefficient k_Q (1) at `x = |P/D|` and advance `lambda`: (P12) for
/// `x ≥ pd_blend`. DIFFERS: below, where the fit falls to −0.0179 at zero pitch, the cubic
/// `g(x) = k_Q0 + c_2 x² + c_3 x³` with `g′(0) = 0` (k_Q is even in P/D: C¹ through zero)
/// and value and slope equal to the fit's at `x_b`: with `Δ = f − k_Q0`,
/// `c_3 = (f′ x_b − 2Δ)/x_b³`, `c_2 = (3Δ − f′ x_b)/x_b²` (`f′ = 0.0868 x_b + 0.025`). It is
/// a cubic Hermite segment; with the defaults (x_b = 0.8, k_Q0 = 0.004) and the viscous
/// advance the end slope is 2.98× the chord slope, inside the Fritsch–Carlson bound 3, so it
/// rises monotonically (at the clip λ = −0.3 the ratio is 3.16 and it dips by 3·10⁻⁶ near
/// x = 0.05, negligible).
pub fn kq(p: &Params, x: f64, lambda: f64) -> f64 {
    let xb = p.pd_blend;
    if x >= xb {
        return kq_fit(x, lambda);
    }
    let delta = kq_fit(xb, lambda) - p.kq0;
    let df = 0.0868 * xb + 0.025;
    let c3 = (df * xb - 2.0 * delta) / xb.powi(3);
    let c2 = (3.0 * delta - df * xb) / (xb * xb);
    p.kq0 + x * x * (c2 + c3 * x)
}

/// Transverse velocity of the hull at the tunnel through the water (m/s, + to starboard):
/// `v_y + r x_h L`, from the sway speed `v_y` (m/s), yaw rate `r` (rad/s, + bow to
/// starboard) and ship length `length` (m).
pub fn v_axial(p: &Params, v_y: f64, r: f64, length: f64) -> f64 {
    v_y + r * p.x_h * length
}

/// Hydrodynamic state of one thruster at one instant (the result of `forces`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Forces {
    /// Jet advance λ_s (1), (P10).
    pub lambda_s: f64,
    /// Advance λ (1), (P9)/(P14) plus the axial inflow, clipped to ±lambda_max.
    pub lambda: f64,
    /// Thrust coefficient k_p (1, ≥ 0; the sign is applied to the thrust).
    pub kp: f64,
    /// Torque coefficient k_Q (1, > 0).
    pub kq: f64,
    /// Propeller thrust P_Th (N, + to starboard), (P15).
    pub p_th_n: f64,
    /// Thruster thrust T_Th = P_Th (1 + t_Th) (N, + to starboard), (P16).
    pub t_th_n: f64,
    /// Propeller load torque M_Th (N·m), with the sign of n (it opposes the rotation).
    pub torque_nm: f64,
    /// Propeller load torque per unit of `Params::torque_base_nm`.
    pub torque_pu: f64,
    /// Jet speed v_s (m/s) used in m: (P10) `λ_s |n| D`, or the momentum value.
    pub v_s: f64,
    /// Speed ratio m = v/v_s (1), (P17), held to `suction::M_MAX` (the fits use [0, 1], the
    /// recovery (1, m_rec)).
    pub m: f64,
    /// Relative resulting side force T̄⁰ (1), (P19) and the recovery above m = 1, in [0, 1].
    pub t0_rel: f64,
    /// Signed position of the suction force ΔT (fraction of L, + forward), (P21).
    pub h_c: f64,
    /// Resulting side force on the hull T_Th − ΔT = T_Th T̄⁰ (N, + to starboard).
    pub side_force_n: f64,
    /// Yaw moment about G, `T_Th x_h L − ΔT h_c L` (N·m, + bow to starboard), (P18).
    pub yaw_moment_nm: f64,
    /// Side force per unit of the force base F_b.
    pub side_force_pu: f64,
    /// Yaw moment per unit of the moment base F_b L/2 (the factor 2 of docs/model.md §1).
    pub yaw_moment_pu: f64,
}

/// docs/model.md §11, (P9)–(P21): thrust, torque, side force and yaw moment of one thruster.
///
/// * `pd` — pitch ratio P/D (1, signed: + thrust to starboard);
/// * `n_rps` — propeller speed n (rev/s);
/// * `v_ship` — ship's speed through the water v (m/s; its magnitude is used);
/// * `v_axial` — transverse velocity of the hull at the tunnel (m/s, + to starboard),
///   `v_axial(p, v_y, r, L)`.
///
/// Nothing divides by `n`: thrust and torque are `k ρ (|n|D)² D^{2,3}` with a bounded `k`,
/// and the inflow term `v_axial/(|n|D)` is clipped to `±lambda_max` (at n = 0 it is ±∞ and
/// clips to the bound, or 0 without inflow). As `v_s → 0` (n → 0 or P/D → 0) with `v > 0`,
/// `m → ∞` and is held at `suction::M_MAX` = 10 (no suction there); at `v = 0`, `m = 0` (the no-speed value)
/// whatever `v_s`. Both limits multiply a thrust that is itself 0 there, so the forces are
/// continuous. The suction point is on the thruster's side of G, no farther from G than the
/// thruster: `h_c = sign(x_h) min(h̄_c(m), |x_h|)` (the paper: "applied in the area between
/// the Th and the center of the ship"); (P21) is the bow thruster's, mirrored for a stern
/// one. The clip acts for the bow thruster (0.45) only at m < 0.027, where ΔT < 0.04 T_Th,
/// and for a stern one at −0.42 at m < 0.10, where ΔT < 0.23 T_Th. A non-finite input is
/// read as 0.
pub fn forces(p: &Params, bases: &Bases, pd: f64, n_rps: f64, v_ship: f64, v_axial: f64) -> Forces {
    forces_with(p, &Factors::new(p, bases), bases, pd, n_rps, v_ship, v_axial)
}

/// The parameter-only factors of [`forces`] for one thruster and the bases, computed once
/// (the plant keeps them with its derived quantities) by the operations `forces` used on
/// every call, so the forces have the same bits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Factors {
    /// √ζ_K (1), of the viscous advance (P14).
    sqrt_zeta_k: f64,
    /// D³ (m³), of the torque.
    d3: f64,
    /// ρ A_disc (kg/m), of the momentum jet speed.
    rho_area: f64,
    /// [`Params::torque_base_nm`] (N·m).
    torque_base_nm: f64,
    /// The yaw-moment base F_b L/2 (N·m).
    moment_nm: f64,
}

impl Factors {
    /// The factors of thruster `p` on the bases `bases`.
    pub fn new(p: &Params, bases: &Bases) -> Factors {
        Factors {
            sqrt_zeta_k: p.zeta_k.sqrt(),
            d3: p.d.powi(3),
            rho_area: p.rho * p.disc_area(),
            torque_base_nm: p.torque_base_nm(),
            moment_nm: bases.moment(),
        }
    }
}

/// [`forces`] with its parameter-only [`Factors`] `k` computed once by the caller
/// (`Factors::new(p, bases)`).
pub fn forces_with(p: &Params, k: &Factors, bases: &Bases, pd: f64, n_rps: f64, v_ship: f64, v_axial: f64) -> Forces {
    let pd = finite_or_zero(pd);
    let n = finite_or_zero(n_rps);
    let v = finite_or_zero(v_ship).abs();
    let v_ax = finite_or_zero(v_axial);

    let x = pd.abs();
    let s = sgn(pd) * sgn(n); // thrust direction, + to starboard
    let u = n.abs() * p.d; // |n| D (m/s)

    // 1.–2. Advance: viscous part (P9, P14), plus the inflow along the jet.
    let lambda_s = lambda_s(x);
    let lam_v = -lambda_s * k.sqrt_zeta_k;
    let q = s * v_ax;
    let lam_a = if q == 0.0 { 0.0 } else { q / u };
    let lambda = clamp(lam_v + lam_a, -p.lambda_max, p.lambda_max);

    // 3. Coefficients on |P/D|.
    let kp = kp(p, x, lambda);
    let kq = kq(p, x, lambda);

    // 4. (P15), torque, (P16): ρ n² D⁴ = ρ (|n|D)² D².
    let rho_u2 = p.rho * u * u;
    let p_th_n = s * kp * rho_u2 * p.d * p.d;
    let torque_nm = sgn(n) * kq * rho_u2 * k.d3;
    let t_th_n = p_th_n * (1.0 + p.t_th);

    // 5. Forward-speed interaction (P17)–(P21).
    let v_s = if p.momentum_vs { (t_th_n.abs() / k.rho_area).sqrt() } else { lambda_s * u };
    let m = suction::speed_ratio(v, v_s);
    let t0 = t0_rel(m, p.m_rec);
    let h_c = sgn(p.x_h) * h_c_rel(m).min(p.x_h.abs());
    let delta_t = t_th_n * (1.0 - t0);
    let side_force_n = t_th_n - delta_t;
    let yaw_moment_nm = (t_th_n * p.x_h - delta_t * h_c) * bases.length;

    Forces {
        lambda_s,
        lambda,
        kp,
        kq,
        p_th_n,
        t_th_n,
        torque_nm,
        torque_pu: torque_nm / k.torque_base_nm,
        v_s,
        m,
        t0_rel: t0,
        h_c,
        side_force_n,
        yaw_moment_nm,
        side_force_pu: side_force_n / bases.force,
        yaw_moment_pu: yaw_moment_nm / k.moment_nm,
    }
}

/// Pitch servo with interlock, `d(P/D)/dT` (per unit of relative time T): a rate-limited
/// first-order link, `clamp((target − pd)/τ, −r, r)` in P/D per second, converted with
/// `Bases::rate`. The target is the set-point clamped to ±PD_max while `ready`, else 0 (the
/// interlock of docs/model.md §11 holds the pitch at zero until the motor is up to speed and the
/// soft starter has finished). The link is continuous in `pd`; the only discontinuity is
/// the `ready` switch itself (acceptable for the adaptive solver; see `ready_latched` to
/// avoid chattering). A NaN set-point is read as 0.
pub fn pitch_rate(p: &Params, bases: &Bases, pd: f64, pd_set: f64, ready: bool) -> f64 {
    let target = if ready { clamp(finite_or_nan_zero(pd_set), -p.pd_max, p.pd_max) } else { 0.0 };
    let per_s = clamp((target - finite_or_zero(pd)) / p.pitch_tau, -p.pitch_rate, p.pitch_rate);
    bases.rate(per_s)
}

/// NaN as 0; ±∞ kept (they clip to ±PD_max).
fn finite_or_nan_zero(x: f64) -> f64 {
    if x.is_nan() {
        0.0
    } else {
        x
    }
}

/// Interlock: the motor is up to speed (`omega_motor_pu ≥ ready_speed`, per unit of rated)
/// and the soft starter has finished (`gamma_th ≥ ready_gamma`). NaN gives `false`.
pub fn ready(p: &Params, omega_motor_pu: f64, gamma_th: f64) -> bool {
    omega_motor_pu >= p.ready_speed && gamma_th >= p.ready_gamma
}

/// Interlock with a latch, for a caller that keeps `was_ready` as a discrete state (updated
/// at event or communication points): once released, the servo stays released while the
/// motor speed stays above `ready_drop_speed` and the starter output above `ready_gamma`,
/// so that a speed dip under load (slip, bus-voltage sag) does not make the pitch chatter.
pub fn ready_latched(p: &Params, omega_motor_pu: f64, gamma_th: f64, was_ready: bool) -> bool {
    if was_ready {
        omega_motor_pu >= p.ready_drop_speed && gamma_th >= p.ready_gamma
    } else {
        ready(p, omega_motor_pu, gamma_th)
    }
}

/// Event function of [`ready_latched`] for a caller that locates the interlock's switching
/// (`g ≥ 0` released): `min(ω̄_motor − threshold, γ_th − ready_gamma)` with the threshold
/// `ready_speed` while held and `ready_drop_speed` while released, so that its sign is
/// `ready_latched(p, ω̄_motor, γ_th, was_ready)` and a crossing is the latch changing. NaN
/// gives −1 (held).
pub fn ready_g(p: &Params, omega_motor_pu: f64, gamma_th: f64, was_ready: bool) -> f64 {
    let threshold = if was_ready { p.ready_drop_speed } else { p.ready_speed };
    let g = (omega_motor_pu - threshold).min(gamma_th - p.ready_gamma);
    if g.is_nan() || omega_motor_pu.is_nan() || gamma_th.is_nan() {
        -1.0
    } else {
        g
    }
}

#[cfg(test)]
mod tests;
