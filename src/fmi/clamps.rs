//! The warning of a thrust set-point beyond its rating (docs/model.md §12a): the model clamps
//! `propulsion[j].thrust_set`, `bowThruster.thrust_set` and `sternThruster.thrust_set` to the
//! drive's rated thrust (`Plant::thrust_ratings`); the FMI layer says so once per new value, in
//! a log line of status fmi2Warning, and the `fmi2DoStep` that first applies it returns
//! fmi2Warning (the step itself is computed with the clamped value). A NaN never gets here:
//! `fmi2SetReal` refuses it with fmi2Error.

use crate::model::plant::ThrustRatings;
use crate::model::{Inputs, N_PROP, N_THR};

/// The set-points watched, in this order: pod 1, pod 2, bow, stern.
pub const N: usize = N_PROP + N_THR;

/// The thrust inputs' names, as the variable table has them.
const NAMES: [&str; N] = ["propulsion[1].thrust_set", "propulsion[2].thrust_set", "bowThruster.thrust_set", "sternThruster.thrust_set"];

/// The bits of the values last warned about (a value warned once is not warned again until
/// it changes). Starts with no value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Warned([u64; N]);

impl Default for Warned {
    fn default() -> Self {
        Warned([f64::NAN.to_bits(); N])
    }
}

/// The warnings for the thrust set-points of `inputs` beyond `r`, for values not yet warned
/// about (recorded in `warned`); a set-point within its rating forgets its last warning.
pub fn warnings(r: &ThrustRatings, inputs: &Inputs, warned: &mut Warned) -> Vec<String> {
    let mut out = Vec::new();
    for (i, name) in NAMES.iter().enumerate() {
        let (v, hi, lo, what) = if i < N_PROP {
            (inputs.thrust_set[i], r.pod_ahead_n, r.pod_astern_n, "the pod's rated bollard thrust (astern: its astern value)")
        } else {
            let h = i - N_PROP;
            (inputs.thr_thrust_set[h], r.thr_n[h], r.thr_n[h], "the thruster's rated thrust (full pitch at rated speed)")
        };
        let limit = if v >= 0.0 { hi } else { lo };
        if v.is_nan() || v.abs() <= limit {
            warned.0[i] = f64::NAN.to_bits();
            continue;
        }
        if warned.0[i] == v.to_bits() {
            continue;
        }
        warned.0[i] = v.to_bits();
        let c = limit.copysign(v);
        out.push(format!("{name} = {v} N is beyond {what} of {limit:.1} N: clamped to {c:.1} N"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn warns_once_per_value_beyond_the_rating() {
        let r = ThrustRatings { pod_ahead_n: 200e3, pod_astern_n: 140e3, thr_n: [20e3, 0.0] };
        let mut w = Warned::default();
        let mut u = Inputs::default();
        assert!(warnings(&r, &u, &mut w).is_empty());
        u.thrust_set = [250e3, -150e3];
        u.thr_thrust_set = [-10e3, 1.0];
        let m = warnings(&r, &u, &mut w);
        assert_eq!(m.len(), 3, "{m:?}");
        assert!(m[0].contains("propulsion[1].thrust_set = 250000 N") && m[0].contains("clamped to 200000.0 N"), "{}", m[0]);
        assert!(m[1].contains("clamped to -140000.0 N"), "{}", m[1]);
        assert!(m[2].starts_with("sternThruster.thrust_set = 1 N") && m[2].contains("clamped to 0.0 N"), "{}", m[2]);
        assert!(warnings(&r, &u, &mut w).is_empty(), "the same values are not warned again");
        u.thrust_set[0] = 100e3;
        assert!(warnings(&r, &u, &mut w).is_empty());
        u.thrust_set[0] = 250e3;
        assert_eq!(warnings(&r, &u, &mut w).len(), 1, "beyond again after a value within");
    }
}
