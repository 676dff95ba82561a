//! Electrical energies since the start of the run (docs/model.md §16b.2): the energy each
//! generator set delivered, the energy each pod drive and tunnel thruster drew from the bus
//! and the energy of the hotel load.
//!
//! The tracker is discrete state, sampled by the plant where the extremes are
//! (`Plant::sample_extremes`: every accepted integrator step, every located event, every
//! pass of a discrete update and every communication point), so the figures do not depend on
//! how often the host samples the outputs. Each energy is the trapezoidal rule over those
//! samples, `E += ½ (P_prev + P) (t − t_prev)`, of the active powers the outputs report
//! (`genset[k].P`, `propulsion[j].P_in`, `…Thruster.P_in`, `hotel.P`). A discrete change
//! (a trip, a connection, a new input) is sampled twice at the same instant, before and after
//! it: the interval of zero length between adds nothing, so a jump of the power costs no
//! error; between samples the power is smooth and the rule's error is −(t − t_prev)³ P''/12
//! per interval, second order in the integrator's step.

use crate::model::error::ModelError;
use crate::model::io::{Outputs, MAX_SETS, N_PROP, N_THR};
pub use crate::model::io::EnergyOut;

/// Number of integrated powers: the sets, the pod drives, the thrusters, the hotel load.
const N: usize = MAX_SETS + N_PROP + N_THR + 1;
/// Offsets of the pod drives' and the thrusters' powers in [`powers`].
const PROP: usize = MAX_SETS;
/// See [`PROP`].
const THR: usize = PROP + N_PROP;
/// Number of values in [`Tracker::to_array`]: the flag, the last sample's time, its powers,
/// the energies.
pub const N_DISCRETE: usize = 2 + 2 * N;

/// The running integrals.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tracker {
    /// A sample has been taken (`t`, `p` hold it).
    seen: bool,
    /// Time of the last sample (s).
    t: f64,
    /// Powers at the last sample (W), in the order of [`powers`].
    p: [f64; N],
    /// Energies so far (J), in the same order.
    e: [f64; N],
}

/// The integrated powers at one sample (W).
fn powers(out: &Outputs) -> [f64; N] {
    let mut p = [0.0; N];
    for (k, o) in out.genset.iter().enumerate() {
        p[k] = o.p_w;
    }
    for (j, o) in out.prop.iter().enumerate() {
        p[PROP + j] = o.p_in_w;
    }
    for (h, o) in out.thr.iter().enumerate() {
        p[THR + h] = o.p_in_w;
    }
    p[N - 1] = out.hotel_p_w;
    p
}

impl Tracker {
    /// One sample at time `t` (s) of the plant's outputs `out`: the trapezoid from the last
    /// sample to this one is added (nothing for the first sample, for a second sample at
    /// the same instant, or for a non-finite power, which is never the case of a valid
    /// evaluation but must not make the energy NaN for the rest of the run).
    pub fn update(&mut self, t: f64, out: &Outputs) {
        let p = powers(out);
        let dt = t - self.t;
        if self.seen && dt > 0.0 {
            for ((e, &p0), &p1) in self.e.iter_mut().zip(&self.p).zip(&p) {
                let de = 0.5 * (p0 + p1) * dt;
                if de.is_finite() {
                    *e += de;
                }
            }
        }
        (self.seen, self.t, self.p) = (true, t, p);
    }

    /// The energies as outputs.
    pub fn outputs(&self) -> EnergyOut {
        let e = &self.e;
        EnergyOut {
            gen_j: std::array::from_fn(|k| e[k]),
            prop_in_j: std::array::from_fn(|j| e[PROP + j]),
            thr_in_j: std::array::from_fn(|h| e[THR + h]),
            hotel_j: e[N - 1],
        }
    }

    /// The tracker as numbers, for the FMU state.
    pub fn to_array(&self) -> [f64; N_DISCRETE] {
        let mut a = [0.0; N_DISCRETE];
        (a[0], a[1]) = (f64::from(u8::from(self.seen)), self.t);
        a[2..2 + N].copy_from_slice(&self.p);
        a[2 + N..].copy_from_slice(&self.e);
        a
    }

    /// Inverse of [`Tracker::to_array`].
    pub fn from_array(a: &[f64; N_DISCRETE]) -> Result<Tracker, ModelError> {
        let bad = |detail: String| ModelError::BadState { what: "energy tracker", detail };
        if let Some(i) = a.iter().position(|v| !v.is_finite()) {
            return Err(bad(format!("value {i} is not finite ({})", a[i])));
        }
        if a[0] != 0.0 && a[0] != 1.0 {
            return Err(bad(format!("invalid flag {}", a[0])));
        }
        let mut tr = Tracker { seen: a[0] == 1.0, t: a[1], ..Tracker::default() };
        tr.p.copy_from_slice(&a[2..2 + N]);
        tr.e.copy_from_slice(&a[2 + N..]);
        Ok(tr)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn out(p_gen: f64, p_thr: f64, p_hotel: f64) -> Outputs {
        let mut o = Outputs { hotel_p_w: p_hotel, ..Outputs::default() };
        o.genset[1].p_w = p_gen;
        o.thr[0].p_in_w = p_thr;
        o.prop[1].p_in_w = 2.0 * p_thr;
        o
    }

    /// The trapezoid of a linear power is exact, a jump sampled twice at one instant costs
    /// nothing, and the first sample adds nothing.
    #[test]
    fn trapezoid_over_the_samples_with_a_jump() {
        let mut tr = Tracker::default();
        tr.update(1.0, &out(1e6, 0.0, 3e5));
        assert_eq!(tr.outputs(), EnergyOut::default(), "the first sample adds nothing");
        // a ramp of the thruster power 0 → 2e5 W over 1 … 3 s: 2e5 J; constant set power
        tr.update(2.0, &out(1e6, 1e5, 3e5));
        tr.update(3.0, &out(1e6, 2e5, 3e5));
        // a trip at t = 3: the set's power drops to 0, sampled again at the same instant
        tr.update(3.0, &out(0.0, 2e5, 3e5));
        tr.update(5.0, &out(0.0, 2e5, 3e5));
        let e = tr.outputs();
        assert_eq!(e.gen_j[1], 2e6, "1 MW for 2 s, then nothing after the trip");
        assert_eq!(e.thr_in_j[0], 2e5 + 4e5);
        assert_eq!(e.prop_in_j[1], 2.0 * (2e5 + 4e5));
        assert_eq!(e.hotel_j, 3e5 * 4.0);
        assert_eq!((e.gen_j[0], e.prop_in_j[0], e.thr_in_j[1]), (0.0, 0.0, 0.0));
        let back = Tracker::from_array(&tr.to_array()).unwrap();
        assert_eq!(back, tr);
        let mut bad = tr.to_array();
        bad[0] = 0.5;
        assert!(Tracker::from_array(&bad).is_err());
        bad[0] = 1.0;
        bad[N_DISCRETE - 1] = f64::NAN;
        assert!(Tracker::from_array(&bad).is_err());
    }

    /// A smooth power: the error of the rule over steps h is −h² T P''/12 (second order).
    #[test]
    fn smooth_power_converges_to_second_order() {
        let p = |t: f64| 1e6 * (1.0 + (0.5 * t).sin());
        let exact = 1e6 * (10.0 + 2.0 * (1.0 - (5.0f64).cos()));
        let run = |n: usize| {
            let mut tr = Tracker::default();
            for i in 0..=n {
                let t = 10.0 * i as f64 / n as f64;
                tr.update(t, &out(p(t), 0.0, 0.0));
            }
            tr.outputs().gen_j[1] - exact
        };
        let (e1, e2) = (run(50), run(100));
        assert!(e1.abs() > 1.0 && e1.abs() < 2e3, "{e1}");
        let ratio = e1 / e2;
        assert!((ratio - 4.0).abs() < 0.01, "error ratio {ratio} for halved steps");
    }
}
