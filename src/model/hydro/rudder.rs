//! The rudder (docs/model.md §12, paper (P35)) and the pods as rudders with vectored thrust.
//!
//! Units as the hull ([`crate::model::hydro::hull`]): forces on F_b, yaw moment on F_b L/2, speeds
//! on v0, Ω̄ on v0/L; angles in rad. Body axes X forward, Y starboard; + moment turns the bow
//! to starboard.
//!
//! # (P35) and its signs
//!
//! The paper: `β_RP = K_R β_R − χ_C (arctg β_dr − ε Ω̄/v̄)`, sway force `C_RY β_RP v̄²`,
//! yaw moment `C_RY X̄_R β_RP v̄²`, surge `−C_RX β_RP v̄²`. Here:
//! * the drift term is `−χ_C β_dr` with β_dr = atan2(v̄y, v̄x) (the hull's drift angle; "arctg
//!   β_dr" read as the angle itself, DIFFERS per docs/model.md §12). Its sign is fixed by the physics:
//!   moving to starboard (β > 0) the water crosses the rudder to port, so the fin's force
//!   (`C_RY β_RP`, C_RY > 0) must be to port, β_RP < 0. The yaw-rate term is the local drift at
//!   the rudder: `β + X̄_R Ω̄/v̄` with X̄_R = x_R/L signed (< 0 aft), i.e. ε = −X̄_R = l_R/L
//!   (geometric);
//! * DIFFERS (sign of the angle): the project's rudder angle δ is + for "bow to starboard"
//!   (docs/variables.md, `io::Inputs::rudder_set`). A rudder that turns the bow to starboard pushes
//!   the stern to port, which in the paper's forms is β_RP < 0; so the paper's β_R = −δ:
//!   `β_RP = −K_R δ − χ_C (β_dr − ε Ω̄/v̄)`;
//! * the yaw moment is `2 X̄_R C_RY β_RP v̄²` with the factor 2 of the moment base F_b L/2
//!   (docs/model.md §1) and X̄_R signed, so that a force to port aft turns the bow to starboard;
//! * Ω̄/v̄ is singular at rest: everything is written with the product
//!   `b = β_RP v̄² = −K_R δ v̄² − χ_C (β_dr v̄² − ε Ω̄ v̄)` ([`attack_product`]); no division;
//! * surge: DIFFERS, `−C_RX |β_RP| v̄²` (= −C_RX |b|): the drag opposes the motion for either
//!   sign of β_RP; C_RX keeps the paper's meaning (per rad);
//! * astern (|β| > π/2), DIFFERS (the paper's maneuvers are all ahead): the drift term uses the
//!   fore-and-aft mirrored angle `sign(β)(π − |β|)` (so it stays bounded, ≤ χ_C π/2, and still
//!   opposes the sway), and the deflection term reverses with the inflow, its factor going
//!   smoothly (C¹) from +1 at |β| = 90° to −1 at 180° as `−cos 2β`. Ahead both are exactly (P35).
//!
//! # Pods as rudders (docs/model.md §12)
//!
//! The example vessel has no rudder (`Params::default()` has C_RY = C_RX = 0). Each pod's strut
//! and housing act as a rudder whose angle is the pod's azimuth, and the pod's thrust is
//! vectored ([`pod_forces`]). Azimuth convention (`io::Inputs::azimuth_set`): + vectors the
//! thrust so that it pushes the stern to port, turning the bow to starboard:
//! `X = P cos az`, `Y = −P sin az`, applied at (x_pod, y_pod); the moment of all the pod's
//! forces about G is `N̄ = 2 (x̄_pod Ȳ − ȳ_pod X̄)` (moment base F_b L/2). For an aft pod
//! (x̄ = −0.45) at az > 0, Y < 0 and N̄ = +0.9 P sin az > 0. The −2 ȳ_pod X̄ part is the
//! moment of unequal thrusts of (P31) (paper's h_Pj = −2 ȳ_pod in these bases): a starboard
//! pod pushing ahead turns the bow to port. A positive azimuth also turns the strut's chord
//! like a rudder at δ = az (nose to port, tail to starboard), whose lift pushes the stern to
//! port too: the strut acts with δ = az in (P35). DIFFERS: the pod turns through 360°, where
//! the linear law would give unbounded lift; its angle enters as `δ_eff = ½ sin 2az`
//! (= az − ⅔az³ at small angles, π-periodic as the chord line is, 0 at 90°, at most 0.5 rad —
//! a lift coefficient ≈ 1.0 with the default slope, the plateau of a low-aspect-ratio foil).
//! The strut's drag at large azimuth (flow normal to the chord) is not modelled; the thrust
//! dominates there.
//!
//! # Actuators
//!
//! Rudder servo ([`rudder_rate`]) and pod slewing ([`azimuth_rate`]): rate-limited follow-up,
//! `dδ/dt = clamp((δ_target − δ)/τ, ±rate_max)` (a proportional band of rate_max·τ around the
//! target, so the angle settles instead of chattering); the rudder target is clamped to
//! ±angle_max, the pod error is taken the short way round (wrapped to (−π, π]).

use super::inflow::Inflow;
use crate::model::math::{self, finite_or_zero};
use crate::model::hydro::hull::{Forces, Particulars, FORCE_BASE_N};
use crate::model::error::ModelError;
use crate::units::Bases;
use std::f64::consts::{FRAC_PI_2, PI};

/// Lift-curve slope dC_L/dα (per rad) of a low-aspect-ratio foil, unswept, by Whicker &
/// Fehlner (1958, DTMB Report 933; as in PNA vol. III):
/// `dC_L/dα = 0.9·2π·a / (1.8 + sqrt(a² + 4))`, a = effective aspect ratio.
/// (a = 1.5: 1.973; Helmbold 2πa/(2 + sqrt(a²+4)) gives 2.094, Fujii 6.13a/(a+2.25) 2.452.)
pub fn lift_slope_whicker_fehlner(aspect_ratio: f64) -> f64 {
    let a = aspect_ratio;
    0.9 * 2.0 * PI * a / (1.8 + (a * a + 4.0).sqrt())
}

/// C_RY of a foil of lateral area A (m²) and effective aspect ratio a at the ship's speed:
/// `C_RY = ½ρ A v0² dC_L/dα / F_b` (per rad, force on F_b at v̄ = 1). The inflow speed is taken
/// equal to the ship's (for a pulling pod the strut sits in the slipstream, whose acceleration
/// roughly cancels the stern wake at the nominal loading).
pub fn c_ry_estimate(part: &Particulars, force_base_n: f64, area_m2: f64, aspect_ratio: f64) -> f64 {
    0.5 * part.rho * area_m2 * part.v0 * part.v0 * lift_slope_whicker_fehlner(aspect_ratio) / force_base_n
}

/// Reference deflection at which the linear-in-|β_RP| surge drag is matched to the
/// x-projection of the normal force, −F_N sin δ (MMG form): C_RX = C_RY sin(δ_ref) (rad).
pub const DRAG_MATCH_ANGLE: f64 = 0.2;

/// Parameters of a conventional rudder, (P35).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// C_RY (1): sway force per rad of β_RP at v̄ = 1, on F_b.
    pub c_ry: f64,
    /// C_RX (1): surge drag per rad of |β_RP| at v̄ = 1, on F_b.
    pub c_rx: f64,
    /// K_R (1): effectiveness of the rudder angle.
    pub k_r: f64,
    /// χ_C (1): flow-straightening influence of hull and propellers on the rudder's drift.
    pub chi_c: f64,
    /// ε (1): yaw-rate term of (P35), = l_R/L (geometric).
    pub eps: f64,
    /// X̄_R (1): rudder position along X as a fraction of L, signed (< 0 aft).
    pub x_r: f64,
    /// Rudder angle limit (rad).
    pub angle_max: f64,
    /// Servo rate limit (rad/s).
    pub rate_max: f64,
    /// Servo follow-up time constant τ (s): proportional band rate_max·τ.
    pub tau: f64,
}

impl Default for Params {
    /// The example vessel has no rudder (it steers with its pods): C_RY = C_RX = 0. The other
    /// values are those of a conventional stern rudder: K_R = 1, χ_C = 0.5 (MMG γ_R ≈ 0.4–0.6),
    /// X̄_R = −0.5, ε = 0.5, ±35°, SOLAS II-1/29 rate 65°/28 s = 2.32 °/s, τ = 0.5 s.
    fn default() -> Self {
        Params {
            c_ry: 0.0,
            c_rx: 0.0,
            k_r: 1.0,
            chi_c: 0.5,
            eps: 0.5,
            x_r: -0.5,
            angle_max: 35f64.to_radians(),
            rate_max: (65.0f64 / 28.0).to_radians(),
            tau: 0.5,
        }
    }
}

impl Params {
    /// A conventional rudder of area A (m²), effective aspect ratio a, at X̄_R (fraction of L,
    /// signed), other values as [`Params::default`].
    pub fn estimate(
        part: &Particulars,
        force_base_n: f64,
        area_m2: f64,
        aspect_ratio: f64,
        x_r: f64,
    ) -> Params {
        let c_ry = c_ry_estimate(part, force_base_n, area_m2, aspect_ratio);
        Params { c_ry, c_rx: c_ry * DRAG_MATCH_ANGLE.sin(), x_r, eps: -x_r, ..Params::default() }
    }

    /// Checks the set: coefficients finite and non-negative, limits and rates positive.
    pub fn validate(&self) -> Result<(), ModelError> {
        check(
            &[
                ("rudder.C_RY", self.c_ry),
                ("rudder.C_RX", self.c_rx),
                ("rudder.K_R", self.k_r),
                ("rudder.chi_C", self.chi_c),
                ("rudder.eps", self.eps),
            ],
            false,
        )?;
        check(&[("rudder.rate_max", self.rate_max), ("rudder.tau", self.tau)], true)?;
        if !(self.angle_max > 0.0 && self.angle_max <= FRAC_PI_2) {
            return Err(ModelError::BadParameter {
                name: "rudder.angle_max",
                value: self.angle_max,
                reason: "must be in (0, pi/2]",
            });
        }
        if !self.x_r.is_finite() {
            return Err(ModelError::BadParameter {
                name: "rudder.x_R",
                value: self.x_r,
                reason: "must be finite",
            });
        }
        Ok(())
    }
}

/// Every value finite and >= 0 (`positive = false`) or > 0 (`positive = true`).
fn check(values: &[(&'static str, f64)], positive: bool) -> Result<(), ModelError> {
    for &(name, value) in values {
        let ok = value.is_finite() && if positive { value > 0.0 } else { value >= 0.0 };
        if !ok {
            let reason = if positive { "must be finite and > 0" } else { "must be finite and >= 0" };
            return Err(ModelError::BadParameter { name, value, reason });
        }
    }
    Ok(())
}

/// (P35) as the product `b = β_RP v̄²` (rad, times v̄²), never dividing by v̄:
///
/// ```text
/// b = −K_R δ g(β) v̄² − χ_C (β_d v̄² − ε Ω̄ v̄)
/// ```
/// δ the rudder angle (+ bow to starboard, rad), β = atan2(v̄y, v̄x); ahead (|β| ≤ π/2)
/// g = 1 and β_d = β, exactly (P35); astern g = −cos 2β and β_d = sign(β)(π − |β|) (module
/// doc). Zero at rest. Non-finite inputs are read as 0.
pub fn attack_product(k_r: f64, chi_c: f64, eps: f64, delta: f64, vx: f64, vy: f64, omega: f64) -> f64 {
    attack_product_at(k_r, chi_c, eps, delta, &Inflow::new(vx, vy, omega))
}

/// [`attack_product`] at the inflow `f` computed once by the caller.
pub fn attack_product_at(k_r: f64, chi_c: f64, eps: f64, delta: f64, f: &Inflow) -> f64 {
    let (delta, v2, beta) = (finite_or_zero(delta), f.v2, f.beta);
    let a = beta.abs();
    let (g, beta_d) = if a <= FRAC_PI_2 { (1.0, beta) } else { astern(beta, a) };
    -k_r * delta * g * v2 - chi_c * (beta_d * v2 - eps * f.omega * f.v)
}

/// `(g, β_d)` of [`attack_product_at`] astern (|β| = `a` > π/2). Out of line: inlined, the
/// compiler computed its `cos 2β` in every evaluation, ahead or astern (one `cos` call per
/// evaluation of the plant).
#[cold]
#[inline(never)]
fn astern(beta: f64, a: f64) -> (f64, f64) {
    (-(2.0 * beta).cos(), beta.signum() * (PI - a))
}

/// (P35): the rudder's forces at angle δ (rad, + bow to starboard):
/// `x = −C_RX |b|`, `y = C_RY b`, `n = 2 X̄_R C_RY b`, with b = [`attack_product`].
pub fn rudder_forces(p: &Params, angle: f64, vx: f64, vy: f64, omega: f64) -> Forces {
    rudder_forces_at(p, angle, &Inflow::new(vx, vy, omega))
}

/// [`rudder_forces`] at the inflow `f` computed once by the caller.
pub fn rudder_forces_at(p: &Params, angle: f64, f: &Inflow) -> Forces {
    let b = attack_product_at(p.k_r, p.chi_c, p.eps, angle, f);
    let y = p.c_ry * b;
    Forces { x: -p.c_rx * b.abs(), y, n: 2.0 * p.x_r * y }
}

/// `x` limited to ±`limit` without `f64::clamp`, which panics on a NaN or negative bound
/// (the model path must not panic even on an unvalidated parameter set).
fn limit(x: f64, limit: f64) -> f64 {
    x.min(limit).max(-limit)
}

/// Follow-up with a rate limit: clamp(error/τ, ±rate) in rad/s, converted to d/dT; a
/// non-finite result (unvalidated τ or rate) gives 0.
fn follow_up(bases: &Bases, error: f64, rate: f64, tau: f64) -> f64 {
    finite_or_zero(bases.rate(limit(error / tau, rate)))
}

/// Rudder servo: dδ/dT (rad per unit of relative time) towards the set-point clamped to
/// ±angle_max, at most rate_max (rad/s); converted with `bases.rate` (× L/v0). A non-finite
/// set-point holds the angle; a non-finite angle gives 0.
pub fn rudder_rate(p: &Params, bases: &Bases, angle: f64, angle_set: f64) -> f64 {
    if !angle.is_finite() {
        return 0.0;
    }
    let target = if angle_set.is_finite() { limit(angle_set, p.angle_max) } else { angle };
    follow_up(bases, target - angle, p.rate_max, p.tau)
}

/// One azimuthing pod: its position, its strut and housing as a rudder, its slewing gear.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PodParams {
    /// x̄_pod (1): steering axis along X as a fraction of L, signed (< 0 aft).
    pub x_pod: f64,
    /// ȳ_pod (1): transverse offset as a fraction of L, signed (+ starboard).
    pub y_pod: f64,
    /// C_RY of strut and housing (1): sway force per rad at v̄ = 1, on F_b.
    pub c_ry: f64,
    /// C_RX of strut and housing (1): surge drag per rad of |β_RP| at v̄ = 1, on F_b.
    pub c_rx: f64,
    /// K_R (1): effectiveness of the azimuth as a rudder angle.
    pub k_r: f64,
    /// χ_C (1): flow straightening at the pod.
    pub chi_c: f64,
    /// ε (1): = −x̄_pod (geometric).
    pub eps: f64,
    /// Slewing rate limit (rad/s).
    pub slew_rate: f64,
    /// Slewing follow-up time constant τ (s).
    pub tau: f64,
}

/// Lateral area of one pod's strut and housing, example vessel (m²): 1.6 MW pulling pod,
/// housing ≈ 3.5 m × 1.1 m plus a strut ≈ 1.2 m × 2 m, less the overlap: ≈ 4 m².
pub const POD_LATERAL_AREA_M2: f64 = 4.0;
/// Effective aspect ratio of a pod's strut and housing (1): geometric span²/area ≈
/// 2.1²/4 = 1.1, the hull above raises it (a full end plate would double it to 2.2): 1.5.
pub const POD_ASPECT_RATIO: f64 = 1.5;

impl Default for PodParams {
    /// The example vessel's starboard pod: x̄ = −0.45, ȳ = +(B/4)/L = 4.1/65.1, strut and
    /// housing 4 m² at effective aspect ratio 1.5 (C_RY = 0.624), C_RX = C_RY sin 0.2,
    /// K_R = 1, χ_C = 0.5, ε = 0.45, slewing 6 °/s (1 rpm), τ = 0.5 s.
    fn default() -> Self {
        PodParams::estimate(
            &Particulars::default(),
            FORCE_BASE_N,
            -0.45,
            16.4 / 4.0 / 65.1,
            POD_LATERAL_AREA_M2,
            POD_ASPECT_RATIO,
        )
    }
}

impl PodParams {
    /// A pod at (x̄, ȳ) (fractions of L, signed) with strut/housing lateral area (m²) and
    /// effective aspect ratio; the rest as [`PodParams::default`].
    pub fn estimate(
        part: &Particulars,
        force_base_n: f64,
        x_pod: f64,
        y_pod: f64,
        area_m2: f64,
        aspect_ratio: f64,
    ) -> PodParams {
        let c_ry = c_ry_estimate(part, force_base_n, area_m2, aspect_ratio);
        PodParams {
            x_pod,
            y_pod,
            c_ry,
            c_rx: c_ry * DRAG_MATCH_ANGLE.sin(),
            k_r: 1.0,
            chi_c: 0.5,
            eps: -x_pod,
            slew_rate: 6f64.to_radians(),
            tau: 0.5,
        }
    }

    /// The same pod on the other side (ȳ → −ȳ).
    pub fn mirrored(self) -> PodParams {
        PodParams { y_pod: -self.y_pod, ..self }
    }

    /// Checks the set.
    pub fn validate(&self) -> Result<(), ModelError> {
        check(
            &[
                ("pod.C_RY", self.c_ry),
                ("pod.C_RX", self.c_rx),
                ("pod.K_R", self.k_r),
                ("pod.chi_C", self.chi_c),
                ("pod.eps", self.eps),
            ],
            false,
        )?;
        check(&[("pod.slew_rate", self.slew_rate), ("pod.tau", self.tau)], true)?;
        for (name, value) in [("pod.x", self.x_pod), ("pod.y", self.y_pod)] {
            if !value.is_finite() {
                return Err(ModelError::BadParameter { name, value, reason: "must be finite" });
            }
        }
        Ok(())
    }
}

/// The example vessel's two pods, `[port, starboard]`.
pub fn arcticaborg_pods() -> [PodParams; 2] {
    let stbd = PodParams::default();
    [stbd.mirrored(), stbd]
}

/// Forces of one pod: vectored thrust plus its strut and housing as a rudder at the azimuth.
///
/// `thrust_pu`: useful thrust, signed (+ along the pod's axis, ahead at az = 0), on F_b,
/// already times K_P. `azimuth` (rad): + pushes the stern to port. With
/// `b` = [`attack_product`] at δ_eff = ½ sin 2az:
///
/// ```text
/// X = P cos az − C_RX |b|,   Y = −P sin az + C_RY b,   N̄ = 2 (x̄_pod Y − ȳ_pod X)
/// ```
/// The strut's terms vanish at rest; the thrust does not.
pub fn pod_forces(pod: &PodParams, azimuth: f64, thrust_pu: f64, vx: f64, vy: f64, omega: f64) -> Forces {
    pod_forces_at(pod, azimuth, thrust_pu, &Inflow::new(vx, vy, omega))
}

/// [`pod_forces`] at the inflow `f` computed once by the caller.
pub fn pod_forces_at(pod: &PodParams, azimuth: f64, thrust_pu: f64, f: &Inflow) -> Forces {
    let az = finite_or_zero(azimuth);
    let p = finite_or_zero(thrust_pu);
    let delta_eff = 0.5 * math::sin(2.0 * az);
    let b = attack_product_at(pod.k_r, pod.chi_c, pod.eps, delta_eff, f);
    let (s, c) = math::sin_cos(az);
    let x = p * c - pod.c_rx * b.abs();
    let y = -p * s + pod.c_ry * b;
    Forces { x, y, n: 2.0 * (pod.x_pod * y - pod.y_pod * x) }
}

/// Pod slewing: d(az)/dT (rad per unit of relative time) towards `az_set` the short way
/// round (error wrapped to (−π, π]), at most slew_rate (rad/s). A non-finite set-point holds;
/// a non-finite azimuth gives 0.
pub fn azimuth_rate(p: &PodParams, bases: &Bases, az: f64, az_set: f64) -> f64 {
    if !(az.is_finite() && az_set.is_finite()) {
        return 0.0;
    }
    let mut e = math::rem_euclid(az_set - az, 2.0 * PI);
    if e > PI {
        e -= 2.0 * PI;
    }
    follow_up(bases, e, p.slew_rate, p.tau)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::hydro::hull::{self, eigenvalues_2x2, sway_yaw_jacobian};
    use crate::units::KNOT;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    fn bases() -> Bases {
        Bases { length: 65.1, speed: 13.0 * KNOT, force: FORCE_BASE_N }
    }

    /// A conventional rudder for the sign tests.
    fn rudder() -> Params {
        Params { c_ry: 0.3, c_rx: 0.06, ..Params::default() }
    }

    #[test]
    fn lift_slope_and_pod_coefficients() {
        // a = 1.5: 0.9·2π·1.5/(1.8 + 2.5) = 8.48230/4.3.
        assert!(close(lift_slope_whicker_fehlner(1.5), 8.482_300_2 / 4.3, 1e-7));
        // Large a tends to 0.9·2π.
        assert!(close(lift_slope_whicker_fehlner(1e6), 0.9 * 2.0 * PI, 1e-4));
        let pod = PodParams::default();
        // ½·1025·4·6.68778²·1.97263/290e3 = 0.62368.
        assert!(close(pod.c_ry, 0.623_684, 1e-5));
        assert!(close(pod.c_rx, 0.623_684 * 0.198_669, 1e-5));
        assert!(close(pod.y_pod, 4.1 / 65.1, 1e-15));
        assert_eq!(pod.eps, 0.45);
        let [port, stbd] = arcticaborg_pods();
        assert_eq!(port.y_pod, -stbd.y_pod);
        assert!(pod.validate().is_ok() && Params::default().validate().is_ok());
        assert!(PodParams { tau: 0.0, ..pod }.validate().is_err());
        assert!(Params { angle_max: 2.0, ..Params::default() }.validate().is_err());
        let r = Params::estimate(&Particulars::default(), FORCE_BASE_N, 4.0, 1.5, -0.5);
        assert!(close(r.c_ry, 0.623_684, 1e-5) && r.eps == 0.5);
    }

    #[test]
    fn rudder_to_starboard_turns_bow_to_starboard() {
        let p = rudder();
        let d = 10f64.to_radians(); // 0.174533
        let f = rudder_forces(&p, d, 1.0, 0.0, 0.0);
        // b = −K_R δ = −0.174533: y = 0.3 b, n = 2(−0.5)(0.3 b), x = −0.06 |b|.
        assert!(close(f.y, -0.3 * 0.174_533, 1e-6));
        assert!(close(f.n, 0.3 * 0.174_533, 1e-6));
        assert!(close(f.x, -0.06 * 0.174_533, 1e-6));
        // Quadratic in speed.
        let g = rudder_forces(&p, d, 0.5, 0.0, 0.0);
        assert!(close(g.y, f.y * 0.25, 1e-15));
        // The opposite rudder: mirror in y, n; same drag.
        let h = rudder_forces(&p, -d, 1.0, 0.0, 0.0);
        assert!(close(h.y, -f.y, 1e-15) && close(h.n, -f.n, 1e-15) && close(h.x, f.x, 1e-15));
    }

    #[test]
    fn rudder_drift_and_yaw_rate_terms() {
        let p = rudder();
        let b = 10f64.to_radians();
        // Drift to starboard, β = 10°, v̄ = 1: b = −χ β = −0.5·0.174533 → force to port,
        // moment bow to starboard (stabilising).
        let f = rudder_forces(&p, 0.0, b.cos(), b.sin(), 0.0);
        assert!(close(f.y, -0.3 * 0.5 * 0.174_533, 1e-6));
        assert!(close(f.n, 0.3 * 0.5 * 0.174_533, 1e-6));
        // Yaw rate Ω̄ = 0.3, v̄ = 1: b = χ ε Ω̄ = 0.5·0.5·0.3 = 0.075 → damping moment.
        let g = rudder_forces(&p, 0.0, 1.0, 0.0, 0.3);
        assert!(close(g.y, 0.3 * 0.075, 1e-15));
        assert!(close(g.n, -0.3 * 0.075, 1e-15));
        // At rest everything vanishes, also with a yaw rate and a deflected rudder.
        let z = rudder_forces(&p, 0.5, 0.0, 0.0, 0.7);
        assert_eq!((z.x, z.y, z.n), (0.0, 0.0, 0.0));
        // The example vessel has no rudder.
        let n = rudder_forces(&Params::default(), 0.5, 1.0, 0.1, 0.2);
        assert_eq!((n.x, n.y, n.n), (0.0, 0.0, 0.0));
        // Non-finite inputs give finite forces.
        let q = rudder_forces(&p, f64::NAN, f64::INFINITY, 1.0, f64::NAN);
        assert!(q.x.is_finite() && q.y.is_finite() && q.n.is_finite());
    }

    #[test]
    fn rudder_astern() {
        let p = rudder();
        let d = 10f64.to_radians();
        // Pure astern: the deflection lift reverses (g = −cos 2π = −1).
        let f = rudder_forces(&p, d, -1.0, 0.0, 0.0);
        assert!(close(f.y, 0.3 * 0.174_533, 1e-6));
        // Astern with sway to starboard (β = 170°): drift term on the mirror angle 10°.
        let b = 170f64.to_radians();
        let g = rudder_forces(&p, 0.0, b.cos(), b.sin(), 0.0);
        assert!(close(g.y, -0.3 * 0.5 * 0.174_533, 1e-6));
        // Continuous through 90°: g = 1 from both sides and β_d = π/2.
        let e = 1e-9;
        let l = rudder_forces(&p, d, e, 1.0, 0.0);
        let r = rudder_forces(&p, d, -e, 1.0, 0.0);
        assert!(close(l.y, r.y, 1e-8));
    }

    #[test]
    fn rudder_servo() {
        let p = Params::default();
        let b = bases();
        let tb = 65.1 / (13.0 * KNOT); // 9.7342 s
        let rmax = (65.0f64 / 28.0).to_radians(); // 0.040516 rad/s
        assert!(close(rudder_rate(&p, &b, 0.0, 20f64.to_radians()), rmax * tb, 1e-12));
        assert!(close(rmax * tb, 0.394_395, 1e-5));
        assert!(close(rudder_rate(&p, &b, 0.0, -20f64.to_radians()), -rmax * tb, 1e-12));
        // Set-point beyond 35° is clamped: from 34°, the error is 1°, 2 °/s < rate limit.
        let r = rudder_rate(&p, &b, 34f64.to_radians(), 50f64.to_radians());
        assert!(close(r, 2f64.to_radians() * tb, 1e-12));
        assert_eq!(rudder_rate(&p, &b, 35f64.to_radians(), 50f64.to_radians()), 0.0);
        assert_eq!(rudder_rate(&p, &b, 0.1, 0.1), 0.0);
        assert_eq!(rudder_rate(&p, &b, 0.1, f64::NAN), 0.0);
        assert_eq!(rudder_rate(&p, &b, f64::NAN, 0.1), 0.0);
        // An unvalidated set must not panic.
        let bad = Params { angle_max: f64::NAN, rate_max: -1.0, tau: 0.0, ..p };
        assert!(rudder_rate(&bad, &b, 0.0, 0.3).is_finite());
    }

    #[test]
    fn pod_thrust_vectoring_signs() {
        let stbd = PodParams::default();
        let az = 30f64.to_radians();
        // At rest: X = 0.5 cos 30° = 0.433013, Y = −0.25,
        // N̄ = 2(−0.45·(−0.25) − 0.062980·0.433013) = 0.170456.
        let f = pod_forces(&stbd, az, 0.5, 0.0, 0.0, 0.0);
        assert!(close(f.x, 0.433_013, 1e-6));
        assert!(close(f.y, -0.25, 1e-12));
        assert!(close(f.n, 2.0 * (0.1125 - 4.1 / 65.1 * 0.433_013), 1e-6));
        assert!(f.n > 0.0);
        // Both pods at the same azimuth and thrust: unequal-thrust moments cancel,
        // N̄ = 2·0.45·2·P sin az.
        let [port, stbd] = arcticaborg_pods();
        let sum = pod_forces(&port, az, 0.5, 0.0, 0.0, 0.0) + pod_forces(&stbd, az, 0.5, 0.0, 0.0, 0.0);
        assert!(close(sum.n, 0.9 * 2.0 * 0.25, 1e-12));
        assert!(close(sum.x, 2.0 * 0.433_013, 1e-6));
        // Starboard pod alone pushing ahead: bow to port, N̄ = −2 ȳ P.
        let s = pod_forces(&stbd, 0.0, 0.5, 0.0, 0.0, 0.0);
        assert!(close(s.n, -2.0 * 4.1 / 65.1 * 0.5, 1e-12) && s.n < 0.0);
        // Reverse thrust reverses the vector.
        let r = pod_forces(&stbd, az, -0.5, 0.0, 0.0, 0.0);
        assert!(close(r.x, -f.x, 1e-12) && close(r.y, -f.y, 1e-12) && close(r.n, -f.n, 1e-12));
    }

    #[test]
    fn pod_strut_as_rudder() {
        let pod = PodParams::default();
        let az = 10f64.to_radians();
        // No thrust, v̄ = 1: δ_eff = ½ sin 20° = 0.171010, b = −0.171010.
        let f = pod_forces(&pod, az, 0.0, 1.0, 0.0, 0.0);
        let b = -0.5 * 20f64.to_radians().sin();
        assert!(close(b, -0.171_010, 1e-6));
        assert!(close(f.y, pod.c_ry * b, 1e-12));
        assert!(close(f.x, -pod.c_rx * b.abs(), 1e-12));
        assert!(close(f.n, 2.0 * (-0.45 * f.y - pod.y_pod * f.x), 1e-12));
        assert!(f.y < 0.0 && f.n > 0.0); // strut lift also turns the bow to starboard
                                         // Azimuth 180° (thrust reversed by slewing): no strut lift from the angle.
        let g = pod_forces(&pod, PI, 1.0, 0.0, 0.0, 0.0);
        assert!(close(g.x, -1.0, 1e-12) && close(g.y, 0.0, 1e-12));
        let h = pod_forces(&pod, PI, 0.0, 1.0, 0.0, 0.0);
        assert!(close(h.y, 0.0, 1e-12));
        // Strut at rest: nothing but thrust.
        let z = pod_forces(&pod, az, 0.0, 0.0, 0.0, 0.8);
        assert_eq!((z.x, z.y, z.n), (0.0, 0.0, 0.0));
    }

    #[test]
    fn pod_slewing() {
        let p = PodParams::default();
        let b = bases();
        let tb = 65.1 / (13.0 * KNOT);
        let s = 6f64.to_radians() * tb; // 1.01936 per unit T
        assert!(close(azimuth_rate(&p, &b, 0.0, 1.0), s, 1e-12));
        assert!(close(s, 1.019_36, 1e-5));
        // 170° → −170°: the short way is +20°.
        assert!(close(azimuth_rate(&p, &b, 170f64.to_radians(), -170f64.to_radians()), s, 1e-12));
        // Within the band: 1° error, τ 0.5 s → 2 °/s.
        assert!(close(azimuth_rate(&p, &b, 0.0, -1f64.to_radians()), -2f64.to_radians() * tb, 1e-12));
        assert_eq!(azimuth_rate(&p, &b, 0.2, 0.2), 0.0);
        assert_eq!(azimuth_rate(&p, &b, 0.2, f64::NAN), 0.0);
    }

    #[test]
    fn pods_stabilise_the_hull() {
        let h = hull::Params::default();
        let [port, stbd] = arcticaborg_pods();
        let pods = |vx: f64, vy: f64, om: f64| {
            pod_forces(&port, 0.0, 0.0, vx, vy, om) + pod_forces(&stbd, 0.0, 0.0, vx, vy, om)
        };
        let a = sway_yaw_jacobian(&h, &pods);
        // Closed form: two pods add Ȳ_v = −2χC_RY, Ȳ_r = 2χεC_RY, N̄_v = 2·2x̄(−χ)C_RY,
        // N̄_r = 2·2x̄χεC_RY to the hull's −2C21, C24, 2C61 (+ Munk), −C65.
        let (c, chi, eps, x) = (stbd.c_ry, stbd.chi_c, stbd.eps, stbd.x_pod);
        let yv = -2.0 * h.c21 - 2.0 * chi * c;
        let yr = h.c24 + 2.0 * chi * eps * c;
        let nv = 2.0 * h.c61 - 4.0 * x * chi * c;
        let nr = -h.c65 + 4.0 * x * chi * eps * c;
        let k = h.n_x / h.c_lambda2;
        assert!(close(a[0][0], k * yv, 1e-6));
        assert!(close(a[0][1], -1.0 / h.c_lambda2 + k * yr, 1e-6));
        assert!(close(a[1][0], -(h.n_omega / h.n_x) * h.c_lambda21 + h.n_omega * nv, 1e-5));
        assert!(close(a[1][1], h.n_omega * nr, 1e-5));
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        assert!(close(det, 0.311_82, 1e-4));
        let (r1, _, r2, _) = eigenvalues_2x2(&a);
        assert!(close(r1, -0.123_18, 1e-4)); // stable: hull alone has +0.1943
        assert!(close(r2, -2.531_45, 1e-4));
        // Half the strut area (2 m² per pod) is not enough: det < 0.
        let small = PodParams::estimate(&Particulars::default(), FORCE_BASE_N, -0.45, stbd.y_pod, 2.0, 1.5);
        let sm = small.mirrored();
        let f2 = |vx: f64, vy: f64, om: f64| {
            pod_forces(&sm, 0.0, 0.0, vx, vy, om) + pod_forces(&small, 0.0, 0.0, vx, vy, om)
        };
        let a2 = sway_yaw_jacobian(&h, &f2);
        assert!(close(a2[0][0] * a2[1][1] - a2[0][1] * a2[1][0], -0.084_37, 1e-4));
    }
}
