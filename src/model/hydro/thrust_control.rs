//! Local thrust controllers (docs/model.md §12a): a thrust set-point per pod and per tunnel
//! thruster turned into the drive's own set-point, as DP thrusters are run (Smogeli &
//! Sørensen, "Antispin thruster control for ships", IEEE TCST 2009; Smogeli, "Control of
//! marine propellers: from normal to extreme conditions", NTNU 2006).
//!
//! * Pods (variable speed, fixed pitch): **shaft speed control**. The thrust set-point T_ref
//!   becomes a speed reference through the propeller's nominal characteristic at J = 0
//!   (Smogeli 2006, §4.2: `n_ref = sign(T_ref) √(|T_ref| / (ρ D⁴ K_T0))`), here in per unit
//!   `ω̄_ref = sign(P̄_e) √(|P̄_e| / k_0)` with `k_0` the per-unit bollard thrust at ω̄ = ±1
//!   ([`PodRating`]). The reference is limited so that the propeller's torque at the present
//!   advance stays within the converter's current limit (M̄ ≤ I_lim, see [`PodLimits`]) and
//!   its power within P_lim, and to the rated speed. The converter tracks it: its frequency
//!   set-point is the reference plus the slip of the propeller's torque at the reference
//!   ([`alpha_of_speed`], slip compensation), so the induction motor's own torque–slip line
//!   (a proportional speed loop of gain 1/s_r) holds the speed; the converter's frequency
//!   ramp is the reference's rate limit.
//! * Tunnel thrusters (constant speed, CPP): **pitch control**. The soft starter starts the
//!   motor when a thrust is asked; the pitch set-point follows from the thrust set-point by
//!   the thruster's bollard thrust-vs-pitch characteristic (P11), (P15), (P16) at rated speed
//!   ([`tunnel_pitch`]), within ±PD_max, where the thruster absorbs its rated power.
//!
//! Thrusts are per unit of the pod's nominal useful thrust K_P F_b (the pods) or in N (the
//! tunnel thrusters). Nothing here is FMI; the plant calls it (`plant/drives.rs`).

use crate::model::math::clamp;
use super::{propeller, thruster};

/// Iterations of the bisections (2⁻⁴⁸ of the interval: below the f64 resolution of the
/// results that matter).
const BISECT: usize = 48;

/// The drive's limits that bound a pod's speed reference (per unit of the motor's ratings).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PodLimits {
    /// Shaft power limit (per unit of rated motor power): `converter.P_lim`, or less where the
    /// PMS's spare power is less ([`pod_available`]).
    pub p_max: f64,
    /// Shaft torque limit (per unit of rated motor torque): `converter.I_lim`. The torque of
    /// the motor near rated flux is nearly proportional to its current (at the rated point
    /// both are 1; with the default circuit M̄ = 1.22 at Ī = 1.2), so the current limit is a
    /// torque limit of I_lim within 2 %.
    pub m_max: f64,
}

/// The pod's nominal characteristic: per-unit bollard thrust at ω̄ = +1 and ω̄ = −1
/// (magnitudes) and the rated thrusts, the bollard thrust at the static limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PodRating {
    /// P̄_e(ω̄ = 1, v̄_A = 0) (1): a_T for the straight-line model.
    pub k_ahead: f64,
    /// −P̄_e(ω̄ = −1, v̄_A = 0) (1): astern factor × a_T for the straight-line model.
    pub k_astern: f64,
    /// Rated ahead thrust: the bollard thrust at the speed the limits allow (1).
    pub rated_ahead: f64,
    /// Rated astern thrust (magnitude, 1).
    pub rated_astern: f64,
}

/// The rating of a pod with propeller `p` within the limits `lim`.
pub fn pod_rating(p: &propeller::Params, lim: &PodLimits) -> PodRating {
    let k_ahead = propeller::thrust_torque(p, 1.0, 0.0).0;
    let k_astern = -propeller::thrust_torque(p, -1.0, 0.0).0;
    let wa = pod_speed_limit(p, lim, 1.0, 0.0);
    let ws = pod_speed_limit(p, lim, -1.0, 0.0);
    PodRating { k_ahead, k_astern, rated_ahead: k_ahead * wa * wa, rated_astern: k_astern * ws * ws }
}

/// Does the shaft speed `w` ≥ 0 in direction `s` (±1) at the advance `v` (per unit) keep the
/// propeller's torque and power within `lim`?
fn within(p: &propeller::Params, lim: &PodLimits, s: f64, v: f64, w: f64) -> bool {
    let m = s * propeller::thrust_torque(p, s * w, v).1; // motoring torque > 0
    m <= lim.m_max && m * w <= lim.p_max
}

/// The largest shaft speed |ω̄| ≤ 1 (rated) in direction `s` (±1) at which the propeller's
/// torque and power at the advance `v_a` (per unit) stay within `lim` (bisection; the
/// torque and the power rise with the speed above their least value, which is ≤ 0 at ω̄ = 0).
pub fn pod_speed_limit(p: &propeller::Params, lim: &PodLimits, s: f64, v_a: f64) -> f64 {
    if within(p, lim, s, v_a, 1.0) {
        return 1.0;
    }
    bisect_speed(p, lim, s, v_a, 1.0)
}

/// The largest speed in [0, `hi`] within `lim`, `hi` not within (bisection).
fn bisect_speed(p: &propeller::Params, lim: &PodLimits, s: f64, v_a: f64, hi: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, hi);
    if !(lim.p_max > 0.0 && lim.m_max > 0.0) {
        return 0.0;
    }
    for _ in 0..BISECT {
        let mid = 0.5 * (lo + hi);
        if within(p, lim, s, v_a, mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The thrust set-point `t_pu` (per unit of K_P F_b, + ahead) clamped to the rating: the
/// clamp the FMI layer warns of. A non-finite set-point (which the FMI layer refuses) is 0.
pub fn pod_clamp(r: &PodRating, t_pu: f64) -> f64 {
    if t_pu.is_nan() {
        return 0.0;
    }
    clamp(t_pu, -r.rated_astern, r.rated_ahead)
}

/// The speed reference ω̄_ref (per unit of rated speed, signed) for the thrust set-point
/// `t_pu` (per unit, + ahead; clamped by [`pod_clamp`]) at the advance `v_a` (per unit): the
/// J = 0 map `sign(T) √(|T|/k_0)`, then the limits `lim` at the present advance.
pub fn pod_speed_ref(p: &propeller::Params, r: &PodRating, lim: &PodLimits, t_pu: f64, v_a: f64) -> f64 {
    let t = pod_clamp(r, t_pu);
    if t == 0.0 {
        return 0.0;
    }
    let (s, k) = if t > 0.0 { (1.0, r.k_ahead) } else { (-1.0, r.k_astern) };
    let w = (t.abs() / k).sqrt().min(1.0);
    let w = if within(p, lim, s, v_a, w) { w } else { bisect_speed(p, lim, s, v_a, w) };
    s * w
}

/// The converter's frequency set-point α_set for the speed reference `omega_ref` at the
/// advance `v_a` (per unit): `(1 − s_r) ω̄_ref + s_r M̄_P(ω̄_ref, v̄_A)`, the synchronous
/// frequency of the reference plus the slip that carries the propeller's torque there (near
/// rated flux M̄ ≈ β/s_r: at the rated point β = s_r gives M̄ = 1). 0 for a zero reference.
pub fn alpha_of_speed(p: &propeller::Params, s_r: f64, omega_ref: f64, v_a: f64) -> f64 {
    if omega_ref == 0.0 {
        return 0.0;
    }
    let m = propeller::thrust_torque(p, omega_ref, v_a).1;
    (1.0 - s_r) * omega_ref + s_r * m
}

/// The thrust (per unit, magnitude, ≥ 0) the pod can deliver now in direction `s` (±1) at
/// the advance `v_a` within `lim` (whose `p_max` carries the PMS's share, see the plant):
/// the propeller's thrust at [`pod_speed_limit`].
pub fn pod_available(p: &propeller::Params, lim: &PodLimits, s: f64, v_a: f64) -> f64 {
    let w = pod_speed_limit(p, lim, s, v_a);
    (s * propeller::thrust_torque(p, s * w, v_a).0).max(0.0)
}

/// The thrust coefficient k_p (P11) with its blend at pitch `x` = |P/D| and the bollard
/// advance of (P9), (P10), (P14): `λ = −λ_s(x) √ζ_k` (no inflow).
fn kp_bollard(tp: &thruster::Params, x: f64) -> f64 {
    thruster::kp(tp, x, -thruster::lambda_s(x) * tp.zeta_k.sqrt())
}

/// `ρ n_0² D⁴ (1 + t_Th)` (N): T_Th = k_p × this at rated speed, (P15), (P16).
fn thrust_scale(tp: &thruster::Params) -> f64 {
    tp.rho * tp.n0 * tp.n0 * tp.d.powi(4) * (1.0 + tp.t_th)
}

/// The tunnel thruster's rated thrust T_Th at |P/D| = PD_max and rated speed, at rest (N):
/// the thruster is sized to absorb its rated power there (`thruster::design`).
pub fn tunnel_rated_n(tp: &thruster::Params) -> f64 {
    kp_bollard(tp, tp.pd_max) * thrust_scale(tp)
}

/// The pitch set-point P/D (signed) for the thrust set-point `t_n` (N, + to starboard) at the
/// motor speed `omega_pu` (per unit of rated; read as at least `ready_drop_speed`, below which
/// the interlock holds the pitch at 0 anyway): the pitch at which the bollard characteristic
/// at that speed gives |T_Th| = |t_n|, the set-point first clamped to the rated thrust, the
/// pitch to ±PD_max; the k_p of (P11) with its blend rises with the pitch on [0, PD_max]
/// ([`invert_rising`]). The speed corrects the thrust for the motor's slip (a lightly loaded
/// thruster motor runs 1–2 % above rated speed, 2–4 % more thrust).
pub fn tunnel_pitch(tp: &thruster::Params, t_n: f64, omega_pu: f64) -> f64 {
    let rated = tunnel_rated_n(tp);
    if t_n.is_nan() {
        return 0.0;
    }
    let t = clamp(t_n, -rated, rated);
    if t == 0.0 {
        return 0.0;
    }
    let w = omega_pu.max(tp.ready_drop_speed);
    let target = t.abs() / (thrust_scale(tp) * w * w);
    if target >= kp_bollard(tp, tp.pd_max) {
        return t.signum() * tp.pd_max;
    }
    t.signum() * invert_rising(|x| kp_bollard(tp, x) - target, 0.0, tp.pd_max)
}

/// The root of `f`, rising on [`a`, `b`] with f(a) < 0 ≤ f(b), by the Illinois variant of
/// regula falsi (superlinear; 6–10 evaluations to 1e-14 of the interval for the smooth k_p
/// here, against 48 of a bisection); it keeps the bracket, so it cannot leave [a, b].
fn invert_rising(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let (mut fa, mut fb) = (f(a), f(b));
    let tol = 1e-14 * (b - a);
    let mut side = 0;
    for _ in 0..BISECT {
        let x = if fb > fa { (a * fb - b * fa) / (fb - fa) } else { 0.5 * (a + b) };
        let x = if x > a && x < b { x } else { 0.5 * (a + b) };
        let fx = f(x);
        if fx < 0.0 {
            a = x;
            fa = fx;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = x;
            fb = fx;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
        if b - a <= tol || fx == 0.0 {
            return x;
        }
    }
    0.5 * (a + b)
}

/// The thrust the tunnel thruster can deliver now (N, magnitude): its rated thrust at the
/// present motor speed `omega_pu` (per unit; T ∝ n²) while its pitch servo is released
/// (`ready`: the motor is up to speed on its soft starter), else 0.
pub fn tunnel_available_n(tp: &thruster::Params, omega_pu: f64, ready: bool) -> f64 {
    if ready {
        let w = clamp(omega_pu, 0.0, 1.0);
        tunnel_rated_n(tp) * w * w
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests;
