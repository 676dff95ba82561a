//! The continuous state as variables (`state.*`, value references [`STATE_VR`] + i) and its
//! derivatives (`der(state.*)`, [`DER_VR`] + i), i = the index of `plant::layout`
//! (docs/model.md §2.1): what a Model Exchange host integrates.
//!
//! The model integrates per-unit quantities in physical seconds; at the FMU's boundary each
//! state is that quantity times the base its row's unit names: `m/s` the speed base v0, `m`
//! the length base L, `rad/s` the yaw-rate base v0/L, anything else (`1`, `rad`) 1. Its
//! derivative carries the same factor. The factor is therefore read from the table, not
//! typed twice.

use super::{find, Data, Var};
use crate::model::{Plant, StateVec, N_STATES};
use crate::solver::System;
use crate::units::Bases;

/// Value reference of `state.*` index 0.
pub const STATE_VR: u32 = 20000;
/// Value reference of `der(state.*)` index 0.
pub const DER_VR: u32 = 20100;

/// The values behind the state and derivative variables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateValues {
    /// The continuous state in the table's units.
    pub x: [f64; N_STATES],
    /// Its derivatives (the table's units per second).
    pub dx: [f64; N_STATES],
}

impl Default for StateValues {
    fn default() -> Self {
        StateValues { x: [0.0; N_STATES], dx: [0.0; N_STATES] }
    }
}

/// The row of state `i`.
pub fn state_var(i: usize) -> Option<&'static Var> {
    find(STATE_VR + i as u32)
}

/// The factor from the model's state `i` to the FMU's (see the module documentation).
pub fn scale(i: usize, b: &Bases) -> f64 {
    match state_var(i).and_then(|v| v.unit) {
        Some("m/s") => b.speed,
        Some("m") => b.length,
        Some("rad/s") => b.yaw_rate(),
        _ => 1.0,
    }
}

/// The factors of every state.
pub fn scales(b: &Bases) -> [f64; N_STATES] {
    std::array::from_fn(|i| scale(i, b))
}

/// Writes the state `y` of `plant` and its derivatives into `d.states`, in the FMU's units
/// (the right-hand side with the plant's inputs as they are).
pub fn fill(d: &mut Data, plant: &Plant, t: f64, y: &StateVec) {
    let k = scales(plant.bases());
    let mut dy = [0.0; N_STATES];
    if plant.rhs(t, y, &mut dy).is_err() {
        dy = [f64::NAN; N_STATES];
    }
    for i in 0..N_STATES {
        d.states.x[i] = y[i] * k[i];
        d.states.dx[i] = dy[i] * k[i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::{Causality, Initial, Variability};

    /// Every state has its row and a derivative row that names it; the factors follow the
    /// units (the hull's velocities and track in SI, per-unit and angles as they are).
    #[test]
    fn every_state_has_a_row_and_a_derivative_row() {
        for i in 0..N_STATES {
            let s = state_var(i).unwrap_or_else(|| panic!("no row for state {i}"));
            let d = find(DER_VR + i as u32).unwrap_or_else(|| panic!("no derivative row for state {i}"));
            assert_eq!(d.derivative_of, Some(s.vr), "{}", d.name);
            assert_eq!(d.name, format!("der({})", s.name));
            for v in [s, d] {
                assert_eq!((v.causality, v.variability, v.initial), (Causality::Local, Variability::Continuous, Some(Initial::Calculated)));
                assert!(v.unit.is_some() && !v.description.is_empty(), "{}", v.name);
            }
        }
        assert!(find(STATE_VR + N_STATES as u32).is_none() && find(DER_VR + N_STATES as u32).is_none());
        let b = Bases { length: 65.1, speed: 6.6, force: 1.0 };
        let k = scales(&b);
        use crate::model::layout::HULL;
        assert_eq!(&k[HULL..HULL + 6], &[6.6, 6.6, 6.6 / 65.1, 65.1, 65.1, 1.0]);
        assert!(k[..HULL].iter().all(|&x| x == 1.0));
    }
}
