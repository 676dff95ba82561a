//! The tandem drive of the MMG screw (docs/mmg.md §3): the propulsion motors sit on the one
//! rigid centreline shaft, so they turn at one speed. The shaft's equation is (P26) for the
//! whole shaft: inertia N_PROP J_M, the motors' torques summed against the propeller's torque
//! Q and every motor's friction; per motor that is
//! `dω̄/dT = N_M (mean_j M̄_M,j − M̄_P − k_f ω̄)` with `M̄_P` the share Q/N_PROP of one motor
//! ([`crate::model::ship::hull_model::tandem_share`]). Every motor's speed state gets this same
//! derivative, so states that start equal stay equal (bit for bit).
//!
//! A drive that is not commanded (α_set = 0, or its converter tripped) while another drive of
//! the shaft is commanded is **idle**: its inverter is blocked (γ = 0, no torque, no power
//! drawn or returned) and its motor is dragged round by the shaft (no clutch), adding only
//! its friction. Its output frequency tracks the rotor (the flying-restart speed measurement
//! of `grid::flying_restart_rate`), so a new command picks the turning shaft up without a
//! braking surge. When no drive is commanded, the drives stop the shaft together as a single
//! drive does (docs/model.md §4).

use crate::model::io::N_PROP;

/// Is drive `j` idle on the tandem shaft: not commanded (`alpha_set[j]` = 0) while another
/// drive is (`alpha_set` per unit of rated frequency, 0 for a tripped converter)?
pub fn idle(alpha_set: &[f64; N_PROP], j: usize) -> bool {
    alpha_set[j] == 0.0 && alpha_set.iter().any(|&a| a != 0.0)
}

/// The motors' torque on the shaft per motor (per unit of one motor's rated torque): the mean
/// of the motors' electromagnetic torques `m` (an idle motor's is 0).
pub fn shaft_torque(m: &[f64; N_PROP]) -> f64 {
    m.iter().sum::<f64>() / N_PROP as f64
}

/// The shaft's speed (per unit of rated motor speed) at the start of an approach run
/// (`vessel.u_start` > 0): the mean of the commanded drives' set-points (α_set ≠ 0), since an
/// idle drive only rides along; 0 when none is commanded.
pub fn start_speed(alpha_set: &[f64; N_PROP]) -> f64 {
    let on: Vec<f64> = alpha_set.iter().copied().filter(|&a| a != 0.0).collect();
    if on.is_empty() {
        0.0
    } else {
        on.iter().sum::<f64>() / on.len() as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_drive_is_idle_only_while_another_one_is_commanded() {
        assert!(idle(&[1.0, 0.0], 1));
        assert!(!idle(&[1.0, 0.0], 0));
        assert!(!idle(&[0.0, 0.0], 0), "no drive commanded: both stop the shaft");
        assert!(!idle(&[0.5, 0.5], 1));
        assert!(idle(&[0.0, -0.3], 0), "astern counts as commanded");
    }

    #[test]
    fn the_shaft_starts_at_the_commanded_drives_mean_set_point() {
        assert_eq!(start_speed(&[1.0, 0.0]), 1.0);
        assert_eq!(start_speed(&[0.75, 0.25]), 0.5);
        assert_eq!(start_speed(&[0.9, 0.9]), 0.9);
        assert_eq!(start_speed(&[0.0, 0.0]), 0.0);
        assert_eq!(shaft_torque(&[0.6, 0.0]), 0.3);
    }
}
