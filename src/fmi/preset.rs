//! `vessel.preset`: switching the whole parameter set to a vessel (`model::vessel`) while the
//! user's own parameter values keep precedence, whatever the order of the sets.
//!
//! Rule (docs/mmg.md §4): a parameter counts as set by the user when its value differs
//! from the current preset's value. Setting `vessel.preset` = k replaces every parameter
//! that the user has not set by preset k's value and keeps every one the user has set; a
//! parameter set after the preset simply overwrites it. So the result is the same when an
//! SSP parameter set or a master writes `vessel.preset` before or after the other values
//! (one limit: a value the user sets equal to the old preset's own value cannot be told from
//! "not set" and takes the new preset's value). Setting the preset it already has changes
//! nothing. The model's parameters only change here, before initialization; the plant is
//! built from them at `fmi2ExitInitializationMode`.

use super::variables::{Causality, Data, VARIABLES};
use crate::model::ship::vessel;

/// Value reference of `vessel.preset`.
pub const VR_PRESET: u32 = 15000;

/// Applies preset `k` to `d` (an unknown `k` was refused by the variable's declared range;
/// here it leaves `d` unchanged).
pub fn apply(d: &mut Data, k: i32) {
    let old = d.params.vessel_preset;
    if k == old {
        return;
    }
    let (Ok(old_p), Ok(new_p)) = (vessel::preset(old), vessel::preset(k)) else {
        return;
    };
    let old_base = Data { params: old_p, ..*d };
    let mut out = Data { params: new_p, ..*d };
    for v in VARIABLES.iter().filter(|v| v.causality == Causality::Parameter && v.is_settable() && v.vr != VR_PRESET) {
        let user = v.get(d);
        if user != v.get(&old_base) {
            // the raw setter: the caller's Var::set empties the cache (variables/effective.rs)
            v.write(&mut out, user);
        }
    }
    out.params.vessel_preset = k;
    *d = out;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::{find_by_name, Value};

    fn set(d: &mut Data, name: &str, v: Value) {
        find_by_name(name).expect(name).set(d, v);
    }

    #[test]
    fn user_values_win_before_and_after_the_preset() {
        let mut before = Data::default();
        set(&mut before, "rudder.rate_max", Value::Real(0.05));
        set(&mut before, "vessel.preset", Value::Integer(1));
        let mut after = Data::default();
        set(&mut after, "vessel.preset", Value::Integer(1));
        set(&mut after, "rudder.rate_max", Value::Real(0.05));
        assert_eq!(before, after);
        assert_eq!(before.params.rudder.rate_max, 0.05);
        // everything else is KVLCC2's
        let mut k = vessel::kvlcc2();
        k.rudder.rate_max = 0.05;
        assert_eq!(before.params, k);
    }

    #[test]
    fn the_dp_vessel_preset_sets_its_parameters_and_keeps_the_users() {
        let mut d = Data::default();
        set(&mut d, "pms.start_delay", Value::Real(12.0));
        set(&mut d, "vessel.preset", Value::Integer(2));
        let mut dp = crate::model::ship::vessel_dp::dp_vessel();
        assert_ne!(dp.pms.start_delay_s, 12.0);
        dp.pms.start_delay_s = 12.0;
        assert_eq!(d.params, dp);
    }

    #[test]
    fn back_to_the_example_vessel_restores_its_defaults() {
        let mut d = Data::default();
        set(&mut d, "vessel.preset", Value::Integer(1));
        set(&mut d, "vessel.preset", Value::Integer(0));
        assert_eq!(d, Data::default());
    }
}
