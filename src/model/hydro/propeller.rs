//! Main propellers (docs/model.md §10): useful thrust and load torque of a screw on an azimuthing
//! pod, in per unit of the nominal straight-run point, linear in the advance.
//!
//! The paper prints no propeller model (it refers to its earlier work [12]); this is the
//! standard quasi-steady open-water model with the K_T(J), K_Q(J) curves replaced by straight
//! lines, written in per unit so that the nominal point is exact:
//!
//! ```text
//! P̄_e = a_T ω̄|ω̄| − b_T |ω̄| v̄_A,      M̄_P = a_Q ω̄|ω̄| − b_Q |ω̄| v̄_A,
//! a_T − b_T = 1,  a_Q − b_Q = 1.
//! ```
//!
//! Derivation. With `K_T(J) ≈ K_T0 − k_T J` and `J = v_A/(nD)`, the thrust is
//! `T = ρD⁴(K_T0 n² − k_T n v_A/D)`. Dividing by the nominal `T_0 = ρD⁴ n_0² K_T(J_0)` gives
//! the form above with `a_T = K_T0/K_T(J_0)`, `b_T = k_T J_0/K_T(J_0)`, hence
//! `a_T − b_T = 1` identically; the same for torque. The defaults come from the chord of the
//! Wageningen B4-55, P/D = 1.0 open-water curves (Oosterveld & van Oossanen 1975 polynomials,
//! Re = 2·10⁶) between the bollard point J = 0 and the design point J_0 = 0.6, the range a
//! ship accelerating from rest sweeps:
//!
//! ```text
//! K_T(0) = 0.4243, K_T(0.6) = 0.2241  ⇒ a_T = 1.893, b_T = 0.893
//! K_Q(0) = 0.06129, K_Q(0.6) = 0.03657 ⇒ a_Q = 1.676, b_Q = 0.676
//! ```
//!
//! (Design targets: a_T ≈ 1.9, a_Q ≈ 1.7, docs/model.md §10.) `docs/parameters.md` has the table and the
//! cross-check of the example vessel's design point.
//!
//! Quadrants. The law is odd under `(ω̄, v̄_A) → (−ω̄, −v̄_A)`, so it is physically signed in
//! all four quadrants without case analysis:
//! * Q1 (ω̄ > 0, v̄_A ≥ 0), ahead: thrust ahead and a torque that opposes the rotation while
//!   `v̄_A < (a/b) ω̄` (J below the line's zero, 2.1 J_0 for thrust, 2.5 J_0 for torque);
//!   beyond, braking thrust and a turbining torque, as the real curves do.
//! * Q4 (ω̄ > 0, v̄_A < 0), turning ahead while the ship goes astern: thrust ahead (opposing
//!   the motion) and torque above the bollard values, growing with the astern speed.
//! * Q2 (ω̄ < 0, v̄_A > 0), crash stop: thrust astern (opposing the motion), growing with the
//!   ahead speed; torque negative, i.e. opposing the (negative) rotation.
//! * Q3 (ω̄ < 0, v̄_A ≤ 0), astern: the mirror of Q1.
//!
//! For ω̄ < 0 the thrust is scaled by the astern factor (blades running backwards: leading and
//! trailing edges swap); the torque is not. Every term carries |ω̄|, so at ω̄ = 0 both are 0
//! (continuous across the reversal, no division, no NaN). DIFFERS (from a real locked screw):
//! a non-rotating propeller is given no drag; the four-quadrant Fourier model that would add
//! it is a later extension (docs/model.md §10).

use crate::model::math::{finite_or_zero};
use crate::model::error::ModelError;
use crate::units::Bases;

/// Parameters of one main propeller (per-unit law of docs/model.md §10).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Thrust coefficient a_T (1): per-unit bollard thrust at ω̄ = 1; b_T = a_T − 1.
    pub a_t: f64,
    /// Torque coefficient a_Q (1): per-unit bollard torque at ω̄ = 1; b_Q = a_Q − 1.
    pub a_q: f64,
    /// Wake fraction w (1): v_A = (1 − w) v_x. Constant, so v̄_A = v̄_x.
    pub wake: f64,
    /// Thrust deduction t (1): useful thrust P_e = (1 − t) × propeller thrust.
    pub thrust_deduction: f64,
    /// Astern factor (1): thrust for reverse rotation (ω̄ < 0) relative to the mirrored
    /// ahead value; torque is mirrored unscaled.
    pub astern_factor: f64,
    /// Share K_P of this propeller in the force base F_b = Σ P_ej0 (1).
    pub k_p: f64,
    /// Use the four-quadrant Fourier characteristics (`propeller4q.rs`) instead of the
    /// straight lines. Default false (the calibrated first-quadrant model).
    pub four_quadrant: bool,
    /// Advance ratio J_0 of the nominal point (ω̄ = v̄_A = 1) for the four-quadrant model
    /// (1). Default 0.6, the design point of the lines' chord.
    pub j0: f64,
}

impl Default for Params {
    /// One of the two Azipod screws of the example vessel (`docs/parameters.md`).
    fn default() -> Self {
        Params {
            a_t: A_T_B455,
            a_q: A_Q_B455,
            wake: 0.15,
            thrust_deduction: 0.18,
            astern_factor: 0.7,
            k_p: 0.5,
            four_quadrant: false,
            j0: 0.6,
        }
    }
}

/// a_T of the B4-55, P/D = 1.0 chord J = 0 … 0.6: K_T(0)/K_T(0.6) = 0.42428/0.22411.
pub const A_T_B455: f64 = 1.893;
/// a_Q of the B4-55, P/D = 1.0 chord J = 0 … 0.6: K_Q(0)/K_Q(0.6) = 0.061292/0.036570.
pub const A_Q_B455: f64 = 1.676;

impl Params {
    /// b_T = a_T − 1 (1), so that the nominal point (ω̄ = v̄_A = 1) gives P̄_e = 1 exactly.
    pub fn b_t(&self) -> f64 {
        self.a_t - 1.0
    }

    /// b_Q = a_Q − 1 (1), so that the nominal point gives M̄_P = 1 exactly.
    pub fn b_q(&self) -> f64 {
        self.a_q - 1.0
    }

    /// Checks that the parameters describe a driven screw whose thrust and torque fall with
    /// the advance (b > 0).
    pub fn validate(&self) -> Result<(), ModelError> {
        let bad = |name, value, reason| Err(ModelError::BadParameter { name, value, reason });
        if !(self.a_t > 1.0 && self.a_t.is_finite()) {
            return bad("propeller.a_T", self.a_t, "must be finite and > 1 (b_T = a_T - 1 > 0)");
        }
        if !(self.a_q > 1.0 && self.a_q.is_finite()) {
            return bad("propeller.a_Q", self.a_q, "must be finite and > 1 (b_Q = a_Q - 1 > 0)");
        }
        if !(0.0..1.0).contains(&self.wake) {
            return bad("propeller.w", self.wake, "must be in [0, 1)");
        }
        if !(0.0..1.0).contains(&self.thrust_deduction) {
            return bad("propeller.t", self.thrust_deduction, "must be in [0, 1)");
        }
        if !(self.astern_factor > 0.0 && self.astern_factor <= 1.0) {
            return bad("propeller.astern_factor", self.astern_factor, "must be in (0, 1]");
        }
        if !(self.k_p > 0.0 && self.k_p <= 1.0) {
            return bad("propeller.K_P", self.k_p, "must be in (0, 1]");
        }
        if !(self.j0 > 0.0 && self.j0 <= 1.0) {
            return bad("propeller.J0", self.j0, "must be in (0, 1]: the nominal point must give ahead thrust");
        }
        Ok(())
    }
}

/// docs/model.md §10: useful thrust and load torque `(P̄_e, M̄_P)` of one propeller, per unit of
/// its own nominal values, from the shaft speed `omega_pu` (per unit of rated motor speed,
/// sign = direction of rotation) and the advance speed `v_a_pu` (per unit of its nominal
/// value, = v̄_x with a constant wake; + = ahead).
///
/// `P̄_e = a_T ω̄|ω̄| − b_T |ω̄| v̄_A`, times the astern factor for ω̄ < 0;
/// `M̄_P = a_Q ω̄|ω̄| − b_Q |ω̄| v̄_A` (the load torque in the motor's sign convention:
/// it opposes the rotation when it has the sign of ω̄). Quadrants: see the module doc.
/// A non-finite input is read as 0.
pub fn thrust_torque(p: &Params, omega_pu: f64, v_a_pu: f64) -> (f64, f64) {
    let w = finite_or_zero(omega_pu);
    let v = finite_or_zero(v_a_pu);
    if p.four_quadrant {
        return super::propeller4q::thrust_torque(p.j0, w, v);
    }
    let wa = w.abs();
    let thrust = p.a_t * w * wa - p.b_t() * wa * v;
    let torque = p.a_q * w * wa - p.b_q() * wa * v;
    let thrust = if w < 0.0 { p.astern_factor * thrust } else { thrust };
    (thrust, torque)
}

/// The two thrusts in N of a per-unit useful thrust `p_e_pu`: `(useful P_e, propeller T)`,
/// with `P_e = K_P F_b P̄_e` (the nominal useful thrust of this unit is its share of the force
/// base) and `T = P_e / (1 − t)`.
pub fn thrust_si(p: &Params, p_e_pu: f64, bases: &Bases) -> (f64, f64) {
    let useful = p.k_p * bases.force * p_e_pu;
    (useful, useful / (1.0 - p.thrust_deduction))
}

/// Advance speed v_A (m/s) of the propeller for a ship speed component `u` (m/s) along the
/// propeller axis: `v_A = (1 − w) u`. Its per-unit value on `(1 − w) v0` is `u / v0`.
pub fn advance_speed(p: &Params, u: f64) -> f64 {
    (1.0 - p.wake) * u
}

#[cfg(test)]
mod tests {
    use super::*;

    const EPS: f64 = 1e-12;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    /// Wageningen B-series open-water polynomials (Oosterveld & van Oossanen 1975, Re = 2e6;
    /// as tabulated by Bernitsas, Ray & Kinley 1981), used only to re-derive the defaults.
    /// KT_TERMS: rows (C, s, t, u, v) of C·J^s·(P/D)^t·(A_E/A_0)^u·Z^v.
    #[rustfmt::skip]
    const KT_TERMS: [(f64, i32, i32, i32, i32); 39] = [
        (0.00880496, 0, 0, 0, 0), (-0.204554, 1, 0, 0, 0), (0.166351, 0, 1, 0, 0),
        (0.158114, 0, 2, 0, 0), (-0.147581, 2, 0, 1, 0), (-0.481497, 1, 1, 1, 0),
        (0.415437, 0, 2, 1, 0), (0.0144043, 0, 0, 0, 1), (-0.0530054, 2, 0, 0, 1),
        (0.0143481, 0, 1, 0, 1), (0.0606826, 1, 1, 0, 1), (-0.0125894, 0, 0, 1, 1),
        (0.0109689, 1, 0, 1, 1), (-0.133698, 0, 3, 0, 0), (0.00638407, 0, 6, 0, 0),
        (-0.00132718, 2, 6, 0, 0), (0.168496, 3, 0, 1, 0), (-0.0507214, 0, 0, 2, 0),
        (0.0854559, 2, 0, 2, 0), (-0.0504475, 3, 0, 2, 0), (0.010465, 1, 6, 2, 0),
        (-0.00648272, 2, 6, 2, 0), (-0.00841728, 0, 3, 0, 1), (0.0168424, 1, 3, 0, 1),
        (-0.00102296, 3, 3, 0, 1), (-0.0317791, 0, 3, 1, 1), (0.018604, 1, 0, 2, 1),
        (-0.00410798, 0, 2, 2, 1), (-0.000606848, 0, 0, 0, 2), (-0.0049819, 1, 0, 0, 2),
        (0.0025983, 2, 0, 0, 2), (-0.000560528, 3, 0, 0, 2), (-0.00163652, 1, 2, 0, 2),
        (-0.000328787, 1, 6, 0, 2), (0.000116502, 2, 6, 0, 2), (0.000690904, 0, 0, 1, 2),
        (0.00421749, 0, 3, 1, 2), (5.65229e-05, 3, 6, 1, 2), (-0.00146564, 0, 3, 2, 2),
    ];
    /// KQ_TERMS: rows (C, s, t, u, v) of C·J^s·(P/D)^t·(A_E/A_0)^u·Z^v.
    #[rustfmt::skip]
    const KQ_TERMS: [(f64, i32, i32, i32, i32); 47] = [
        (0.00379368, 0, 0, 0, 0), (0.00886523, 2, 0, 0, 0), (-0.032241, 1, 1, 0, 0),
        (0.00344778, 0, 2, 0, 0), (-0.0408811, 0, 1, 1, 0), (-0.108009, 1, 1, 1, 0),
        (-0.0885381, 2, 1, 1, 0), (0.188561, 0, 2, 1, 0), (-0.00370871, 1, 0, 0, 1),
        (0.00513696, 0, 1, 0, 1), (0.0209449, 1, 1, 0, 1), (0.00474319, 2, 1, 0, 1),
        (-0.00723408, 2, 0, 1, 1), (0.00438388, 1, 1, 1, 1), (-0.0269403, 0, 2, 1, 1),
        (0.0558082, 3, 0, 1, 0), (0.0161886, 0, 3, 1, 0), (0.00318086, 1, 3, 1, 0),
        (0.015896, 0, 0, 2, 0), (0.0471729, 1, 0, 2, 0), (0.0196283, 3, 0, 2, 0),
        (-0.0502782, 0, 1, 2, 0), (-0.030055, 3, 1, 2, 0), (0.0417122, 2, 2, 2, 0),
        (-0.0397722, 0, 3, 2, 0), (-0.00350024, 0, 6, 2, 0), (-0.0106854, 3, 0, 0, 1),
        (0.00110903, 3, 3, 0, 1), (-0.000313912, 0, 6, 0, 1), (0.0035985, 3, 0, 1, 1),
        (-0.00142121, 0, 6, 1, 1), (-0.00383637, 1, 0, 2, 1), (0.0126803, 0, 2, 2, 1),
        (-0.00318278, 2, 3, 2, 1), (0.00334268, 0, 6, 2, 1), (-0.00183491, 1, 1, 0, 2),
        (0.000112451, 3, 2, 0, 2), (-2.97228e-05, 3, 6, 0, 2), (0.000269551, 1, 0, 1, 2),
        (0.00083265, 2, 0, 1, 2), (0.00155334, 0, 2, 1, 2), (0.000302683, 0, 6, 1, 2),
        (-0.0001843, 0, 0, 2, 2), (-0.000425399, 0, 3, 2, 2), (8.69243e-05, 3, 3, 2, 2),
        (-0.0004659, 0, 6, 2, 2), (5.54194e-05, 1, 6, 2, 2),
    ];

    fn poly(terms: &[(f64, i32, i32, i32, i32)], j: f64, pd: f64, ar: f64, z: f64) -> f64 {
        terms.iter().map(|&(c, s, t, u, v)| c * j.powi(s) * pd.powi(t) * ar.powi(u) * z.powi(v)).sum()
    }

    /// The defaults are the chord J = 0 … J_0 = 0.6 of the B4-55, P/D = 1.0 curves:
    /// a = K(0)/K(J_0), re-computed here from the full series polynomials.
    #[test]
    fn defaults_are_the_b455_chord() {
        let kt = |j| poly(&KT_TERMS, j, 1.0, 0.55, 4.0);
        let kq = |j| poly(&KQ_TERMS, j, 1.0, 0.55, 4.0);
        // Spot values of the series (published charts: K_T(0) ≈ 0.42, 10 K_Q(0) ≈ 0.61).
        assert!(close(kt(0.0), 0.4243, 1e-4) && close(kq(0.0), 0.06129, 1e-5));
        let p = Params::default();
        assert!(close(p.a_t, kt(0.0) / kt(0.6), 5e-4), "a_T = {} vs {}", p.a_t, kt(0.0) / kt(0.6));
        assert!(close(p.a_q, kq(0.0) / kq(0.6), 5e-4), "a_Q = {} vs {}", p.a_q, kq(0.0) / kq(0.6));
        // Design targets (docs/model.md §10): a_T ≈ 1.9, a_Q ≈ 1.7.
        assert!(close(p.a_t, 1.9, 0.01) && close(p.a_q, 1.7, 0.03));
        // Open-water efficiency at the design point, η_0 = J K_T/(2π K_Q) ≈ 0.585.
        let eta0 = 0.6 * kt(0.6) / (2.0 * std::f64::consts::PI * kq(0.6));
        assert!(close(eta0, 0.585, 1e-3), "{eta0}");
        assert!(p.validate().is_ok());
    }

    #[test]
    fn nominal_point_is_exact() {
        // Any a_T, a_Q: the identity a − b = 1 makes (1, 1) exact.
        for (a_t, a_q) in [(1.893, 1.676), (2.5, 1.2), (1.01, 3.0)] {
            let p = Params { a_t, a_q, ..Params::default() };
            let (t, q) = thrust_torque(&p, 1.0, 1.0);
            assert!(close(t, 1.0, EPS) && close(q, 1.0, EPS), "{t} {q}");
        }
    }

    #[test]
    fn bollard_gives_a() {
        let p = Params::default();
        let (t, q) = thrust_torque(&p, 1.0, 0.0);
        assert!(close(t, 1.893, EPS) && close(q, 1.676, EPS));
        // Half speed at bollard: a ω².
        let (t, q) = thrust_torque(&p, 0.5, 0.0);
        assert!(close(t, 1.893 * 0.25, EPS) && close(q, 1.676 * 0.25, EPS));
    }

    /// Homogeneous of degree 2: at ω̄ = v̄_A = 0.3 both are 0.3² (a − b) = 0.09, which equals
    /// the per-unit resistance v̄² at v̄ = 0.3 — why α_set = 0.3 settles near 0.3 v0.
    #[test]
    fn point_03_03_gives_009() {
        let p = Params::default();
        let (t, q) = thrust_torque(&p, 0.3, 0.3);
        assert!(close(t, 0.09, EPS) && close(q, 0.09, EPS), "{t} {q}");
        // Off the diagonal, by hand: 1.893·0.09 − 0.893·0.3·0.2 = 0.17037 − 0.05358.
        let (t, _) = thrust_torque(&p, 0.3, 0.2);
        assert!(close(t, 0.11679, 1e-12), "{t}");
    }

    #[test]
    fn four_quadrant_signs() {
        let p = Params::default();
        let (a_t, b_t, a_q, b_q, k) = (1.893, 0.893, 1.676, 0.676, 0.7);
        // Q1: ahead, moving ahead: thrust ahead, torque opposes +ω.
        let (t, q) = thrust_torque(&p, 0.8, 0.5);
        assert!(close(t, a_t * 0.64 - b_t * 0.4, EPS) && t > 0.0);
        assert!(close(q, a_q * 0.64 - b_q * 0.4, EPS) && q > 0.0);
        // Q4: ahead rotation, ship astern: thrust ahead (opposes motion), above bollard.
        let (t, q) = thrust_torque(&p, 0.8, -0.5);
        assert!(close(t, a_t * 0.64 + b_t * 0.4, EPS) && t > a_t * 0.64);
        assert!(close(q, a_q * 0.64 + b_q * 0.4, EPS) && q > 0.0);
        // Q2: crash stop, reverse rotation, ship ahead: thrust astern (opposes motion),
        // torque negative (opposes −ω).
        let (t, q) = thrust_torque(&p, -0.8, 0.5);
        assert!(close(t, -k * (a_t * 0.64 + b_t * 0.4), EPS) && t < 0.0);
        assert!(close(q, -(a_q * 0.64 + b_q * 0.4), EPS) && q < 0.0);
        // Q3: astern, moving astern: the mirror of Q1, thrust scaled by the astern factor.
        let (t, q) = thrust_torque(&p, -0.8, -0.5);
        assert!(close(t, -k * (a_t * 0.64 - b_t * 0.4), EPS) && t < 0.0);
        assert!(close(q, -(a_q * 0.64 - b_q * 0.4), EPS) && q < 0.0);
        // Beyond the zero-thrust advance of the line (v̄_A > a_T/b_T ω̄ = 2.12 ω̄): braking.
        let (t, q) = thrust_torque(&p, 0.4, 0.9);
        assert!(t < 0.0 && q > 0.0, "{t} {q}"); // torque zero only at 2.48 ω̄ = 0.99
        let (_, q) = thrust_torque(&p, 0.4, 1.0);
        assert!(q < 0.0); // turbining
    }

    #[test]
    fn zero_speed_and_non_finite() {
        let p = Params::default();
        for v in [-3.0, 0.0, 2.0] {
            let (t, q) = thrust_torque(&p, 0.0, v);
            assert_eq!((t, q), (0.0, 0.0));
        }
        // Continuous through the reversal: ±1e-9 gives values of order 1e-9.
        let (tp, _) = thrust_torque(&p, 1e-9, 1.0);
        let (tm, _) = thrust_torque(&p, -1e-9, 1.0);
        assert!(tp.abs() < 1e-8 && tm.abs() < 1e-8);
        let (t, q) = thrust_torque(&p, f64::NAN, 1.0);
        assert_eq!((t, q), (0.0, 0.0));
        let (t, q) = thrust_torque(&p, 1.0, f64::NAN);
        assert!(close(t, 1.893, EPS) && close(q, 1.676, EPS));
    }

    #[test]
    fn si_thrust_and_advance() {
        let p = Params::default();
        let b = Bases { length: 65.1, speed: 6.6878, force: 290.0e3 };
        let (pe, tt) = thrust_si(&p, 1.0, &b);
        assert!(close(pe, 145.0e3, 1e-6));
        assert!(close(tt, 145.0e3 / 0.82, 1e-6));
        assert!(close(advance_speed(&p, 6.0), 5.1, 1e-12));
    }

    /// The four-quadrant model against the lines at ahead conditions (ω̄ = 1, v̄_A = 0 … 1):
    /// both exact at the nominal point; the Fourier screw is curved and steeper (bollard
    /// thrust 2.036 vs a_T = 1.893), so they differ by up to 0.19 (thrust) and 0.17 (torque)
    /// per unit near v̄_A = 0.2 … 0.3, and by at most 0.050 (torque at v̄_A = 0.8) for v̄_A ≥ 0.8.
    #[test]
    fn four_quadrant_agrees_with_the_lines_ahead() {
        let lines = Params::default();
        let fq = Params { four_quadrant: true, ..lines };
        let (mut dt, mut dq, mut dt_near) = (0.0f64, 0.0f64, 0.0f64);
        for i in 0..=20 {
            let v = 0.05 * i as f64;
            let (a, qa) = thrust_torque(&lines, 1.0, v);
            let (b, qb) = thrust_torque(&fq, 1.0, v);
            dt = dt.max((a - b).abs());
            dq = dq.max((qa - qb).abs());
            if v >= 0.8 {
                dt_near = dt_near.max((a - b).abs().max((qa - qb).abs()));
            }
        }
        assert!(dt < 0.19 && dq < 0.175 && dt_near < 0.0501, "{dt} {dq} {dt_near}");
        let (t, q) = thrust_torque(&fq, 1.0, 1.0);
        assert!((t - 1.0).abs() < 1e-12 && (q - 1.0).abs() < 1e-12);
    }

    #[test]
    fn validation_rejects_bad_sets() {
        let ok = Params::default();
        assert!(Params { a_t: 1.0, ..ok }.validate().is_err());
        assert!(Params { a_q: 0.9, ..ok }.validate().is_err());
        assert!(Params { a_t: f64::NAN, ..ok }.validate().is_err());
        assert!(Params { wake: 1.0, ..ok }.validate().is_err());
        assert!(Params { thrust_deduction: -0.1, ..ok }.validate().is_err());
        assert!(Params { astern_factor: 0.0, ..ok }.validate().is_err());
        assert!(Params { k_p: 1.5, ..ok }.validate().is_err());
        assert!(Params { j0: 0.0, ..ok }.validate().is_err());
    }
}
