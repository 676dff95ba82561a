//! The ship's motion relative to the water as the rudder and the pods read it (docs/model.md
//! §12, paper (P35)): v̄x, v̄y (on v0), Ω̄ (on v0/L) with non-finite values read as 0, v̄², |v̄|
//! and the drift angle β = atan2(v̄y, v̄x) (rad, −π … π, > 0 when moving to starboard).
//!
//! One evaluation of the plant reads it for the rudder, both pods and the drift output; it is
//! computed once per evaluation (one `atan2` instead of one per user) with exactly the
//! operations each user did itself, so the results are bit-identical.

use crate::model::math::finite_or_zero;

/// The inflow of one evaluation (per unit, see the module doc).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inflow {
    /// Surge velocity v̄x (per unit of v0), 0 if non-finite.
    pub vx: f64,
    /// Sway velocity v̄y (per unit of v0), 0 if non-finite.
    pub vy: f64,
    /// Yaw rate Ω̄ (per unit of v0/L), 0 if non-finite.
    pub omega: f64,
    /// v̄² = v̄x² + v̄y².
    pub v2: f64,
    /// |v̄|.
    pub v: f64,
    /// Drift angle β = atan2(v̄y, v̄x) (rad); 0 at rest.
    pub beta: f64,
}

impl Inflow {
    /// The inflow at (v̄x, v̄y, Ω̄); non-finite inputs are read as 0.
    pub fn new(vx: f64, vy: f64, omega: f64) -> Inflow {
        let (vx, vy, omega) = (finite_or_zero(vx), finite_or_zero(vy), finite_or_zero(omega));
        let v2 = vx * vx + vy * vy;
        Inflow { vx, vy, omega, v2, v: v2.sqrt(), beta: vy.atan2(vx) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_inputs_read_as_zero_and_beta_is_the_drift_angle() {
        let f = Inflow::new(f64::NAN, 0.5, f64::INFINITY);
        assert_eq!((f.vx, f.vy, f.omega, f.v2, f.v), (0.0, 0.5, 0.0, 0.25, 0.5));
        assert_eq!(f.beta, crate::model::hydro::hull::drift_angle(f64::NAN, 0.5));
        let g = Inflow::new(-1.0, -1.0, 0.2);
        assert!((g.beta + 0.75 * std::f64::consts::PI).abs() < 1e-15, "astern to port: β = −3π/4, got {}", g.beta);
    }
}
