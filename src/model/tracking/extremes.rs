//! Extremes of the mode indicators since `maneuver.start` (docs/model.md §16b): the highest
//! current and torque of every propulsion and thruster motor, the highest current and power of
//! every generator set, and the lowest and highest bus voltage and frequency.
//!
//! The tracker is discrete state, sampled by the plant at every accepted integrator step, at
//! every located event and at every communication point (`Plant::discrete_update`), so a
//! report built on it does not depend on how often the host samples the outputs; a smooth
//! extreme between samples is located by the vertex of the parabola through the last three
//! (`peak.rs`, with its guards), so it does not depend on where the integrator's steps fall
//! either (to third order in the step). It starts at the first sample
//! with `maneuver.start` true and then runs to the end; before that every extreme reads 0 and
//! the start time −1. The frequency extremes count only while the bus is live (a dead bus has
//! no frequency); the voltage counts always (0 after a blackout).

use crate::model::error::ModelError;
use crate::model::io::{Outputs, MAX_SETS, N_PROP, N_THR};
pub use crate::model::io::ExtremesOut;
use super::peak::{self, Bounds, Window};

/// Number of values of the extremes in [`Tracker::to_array`]: flags, then the fields of
/// [`ExtremesOut`].
const N_EXTREMES: usize = 2 + 2 * N_PROP + 2 * N_THR + 2 * MAX_SETS + 4;
/// Number of values in [`Tracker::to_array`]: the extremes, then the located-peak window.
pub const N_DISCRETE: usize = N_EXTREMES + Window::<M>::LEN;

/// The running extremes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tracker {
    started: bool,
    /// A live-bus frequency has been seen since the start.
    f_seen: bool,
    x: ExtremesOut,
    /// The last two samples, for the located extremes (`peak.rs`).
    win: Window<M>,
}

fn max_in(a: &mut f64, v: f64) {
    if v.is_finite() && v > *a {
        *a = v;
    }
}

/// Number of signals in the located-peak window: per propulsion motor current and |torque|,
/// per thruster motor current and |torque|, per set current and power, bus voltage and
/// frequency (NaN while the bus is dead).
const M: usize = 2 * N_PROP + 2 * N_THR + 2 * MAX_SETS + 2;

/// Offsets of the thrusters' and the sets' signals in [`signals`].
const THR: usize = 2 * N_PROP;
/// See [`THR`].
const SETS: usize = THR + 2 * N_THR;

/// The window's signals at one sample.
fn signals(live: bool, out: &Outputs, f_rated_hz: f64) -> [f64; M] {
    let mut x = [0.0; M];
    for (j, o) in out.prop.iter().enumerate() {
        (x[2 * j], x[2 * j + 1]) = (o.i_pu, o.m_pu.abs());
    }
    for (h, o) in out.thr.iter().enumerate() {
        (x[THR + 2 * h], x[THR + 2 * h + 1]) = (o.i_pu, o.m_pu.abs());
    }
    for (k, o) in out.genset.iter().enumerate() {
        (x[SETS + 2 * k], x[SETS + 2 * k + 1]) = (o.i_pu, o.p_w);
    }
    x[M - 2] = out.bus_u_pu;
    x[M - 1] = if live { out.bus_f_hz / f_rated_hz } else { f64::NAN };
    x
}

impl Tracker {
    /// One sample at time `t` (s) of the plant's outputs `out`; `start` is the held
    /// `maneuver.start` input, `live` whether the bus is supplied, `f_rated_hz` the rated
    /// frequency; with `locate` a smooth extreme between the last three samples is located
    /// (`peak.rs`) and counts like a sample.
    pub fn update(&mut self, start: bool, t: f64, live: bool, out: &Outputs, f_rated_hz: f64, locate: bool) {
        if !self.started {
            if !start {
                return;
            }
            self.started = true;
            self.x = ExtremesOut { t_start: t, u_min_pu: out.bus_u_pu, u_max_pu: out.bus_u_pu, ..ExtremesOut::default() };
        }
        let x = signals(live, out, f_rated_hz);
        self.take(&x);
        let reach = locate.then(|| self.bounds());
        let located = self.win.push(t, &x, reach.as_ref());
        if peak::any_located(&located) {
            // (most samples locate nothing: all NaN, which `take` ignores)
            self.take(&located);
        }
    }

    /// The extremes so far per signal of [`signals`] (the maxima; the voltage's and frequency's
    /// minima too).
    fn bounds(&self) -> Bounds<M> {
        let x = &self.x;
        let mut b = Bounds { hi: [f64::NAN; M], lo: [f64::NEG_INFINITY; M] };
        for j in 0..N_PROP {
            (b.hi[2 * j], b.hi[2 * j + 1]) = (x.prop_i_max_pu[j], x.prop_m_max_pu[j]);
        }
        for h in 0..N_THR {
            (b.hi[THR + 2 * h], b.hi[THR + 2 * h + 1]) = (x.thr_i_max_pu[h], x.thr_m_max_pu[h]);
        }
        for k in 0..MAX_SETS {
            (b.hi[SETS + 2 * k], b.hi[SETS + 2 * k + 1]) = (x.gen_i_max_pu[k], x.gen_p_max_w[k]);
        }
        (b.hi[M - 2], b.lo[M - 2], b.hi[M - 1], b.lo[M - 1]) = (x.u_max_pu, x.u_min_pu, x.f_max_pu, x.f_min_pu);
        b
    }

    /// The plant's discrete state changed after the last sample: no located extreme spans it.
    pub fn cut(&mut self) {
        self.win.cut();
    }

    /// The extremes with the values `a` (a sample or the located candidates, in the order of
    /// [`signals`]; NaN takes no part).
    fn take(&mut self, a: &[f64; M]) {
        let x = &mut self.x;
        for j in 0..N_PROP {
            max_in(&mut x.prop_i_max_pu[j], a[2 * j]);
            max_in(&mut x.prop_m_max_pu[j], a[2 * j + 1]);
        }
        for h in 0..N_THR {
            max_in(&mut x.thr_i_max_pu[h], a[THR + 2 * h]);
            max_in(&mut x.thr_m_max_pu[h], a[THR + 2 * h + 1]);
        }
        for k in 0..MAX_SETS {
            max_in(&mut x.gen_i_max_pu[k], a[SETS + 2 * k]);
            max_in(&mut x.gen_p_max_w[k], a[SETS + 2 * k + 1]);
        }
        let (u, f) = (a[M - 2], a[M - 1]);
        if u.is_finite() {
            x.u_min_pu = x.u_min_pu.min(u);
            x.u_max_pu = x.u_max_pu.max(u);
        }
        if f.is_finite() {
            if self.f_seen {
                x.f_min_pu = x.f_min_pu.min(f);
                x.f_max_pu = x.f_max_pu.max(f);
            } else {
                (x.f_min_pu, x.f_max_pu, self.f_seen) = (f, f, true);
            }
        }
    }

    /// The extremes as outputs.
    pub fn outputs(&self) -> ExtremesOut {
        if self.started {
            self.x
        } else {
            ExtremesOut { t_start: -1.0, ..ExtremesOut::default() }
        }
    }

    /// The tracker as numbers, for the FMU state.
    pub fn to_array(&self) -> [f64; N_DISCRETE] {
        let x = &self.x;
        let mut a = [0.0; N_DISCRETE];
        let flags = f64::from(u8::from(self.started) + 2 * u8::from(self.f_seen));
        let scalars = [flags, x.t_start, x.u_min_pu, x.u_max_pu, x.f_min_pu, x.f_max_pu];
        let arrays = [&x.prop_i_max_pu[..], &x.prop_m_max_pu, &x.thr_i_max_pu, &x.thr_m_max_pu, &x.gen_i_max_pu, &x.gen_p_max_w];
        for (o, v) in a.iter_mut().zip(scalars.iter().chain(arrays.into_iter().flatten())) {
            *o = *v;
        }
        self.win.to_array(&mut a[N_EXTREMES..]);
        a
    }

    /// Inverse of [`Tracker::to_array`].
    pub fn from_array(a: &[f64; N_DISCRETE]) -> Result<Tracker, ModelError> {
        let bad = |detail: String| ModelError::BadState { what: "extremes tracker", detail };
        if a[..N_EXTREMES].iter().any(|v| !v.is_finite()) {
            return Err(bad("a value is not finite".into()));
        }
        let win = Window::from_array(&a[N_EXTREMES..], "extremes tracker's window")?;
        if !(0.0..4.0).contains(&a[0]) || a[0].fract() != 0.0 {
            return Err(bad(format!("invalid flags {}", a[0])));
        }
        let fl = a[0] as u8;
        let mut x = ExtremesOut { t_start: a[1], u_min_pu: a[2], u_max_pu: a[3], f_min_pu: a[4], f_max_pu: a[5], ..ExtremesOut::default() };
        let mut rest = a[6..N_EXTREMES].iter().copied();
        let arrays: [&mut [f64]; 6] =
            [&mut x.prop_i_max_pu, &mut x.prop_m_max_pu, &mut x.thr_i_max_pu, &mut x.thr_m_max_pu, &mut x.gen_i_max_pu, &mut x.gen_p_max_w];
        for arr in arrays {
            for v in arr.iter_mut() {
                *v = rest.next().unwrap_or(0.0);
            }
        }
        Ok(Tracker { started: fl & 1 != 0, f_seen: fl & 2 != 0, x, win })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn out(i: f64, u: f64, f_hz: f64) -> Outputs {
        let mut o = Outputs { bus_u_pu: u, bus_f_hz: f_hz, ..Outputs::default() };
        o.prop[1].i_pu = i;
        o.prop[0].m_pu = -2.0 * i;
        o.thr[0].i_pu = 3.0 * i;
        o.genset[1].p_w = 1e6 * i;
        o
    }

    /// The sampled extremes (location off: these samples make a peak at t = 3).
    #[test]
    fn starts_with_maneuver_start_and_keeps_the_extremes() {
        let mut t = Tracker::default();
        t.update(false, 1.0, true, &out(5.0, 0.5, 40.0), 50.0, false);
        assert_eq!(t.outputs().t_start, -1.0, "nothing before maneuver.start");
        assert_eq!(t.outputs().prop_i_max_pu[1], 0.0);
        t.update(true, 2.0, true, &out(0.3, 0.98, 49.0), 50.0, false);
        t.update(true, 3.0, true, &out(0.4, 0.95, 50.5), 50.0, false);
        t.update(false, 4.0, false, &out(0.2, 1.01, 0.0), 50.0, false); // dead bus: no frequency
        let x = t.outputs();
        assert_eq!(x.t_start, 2.0);
        assert_eq!((x.prop_i_max_pu[1], x.prop_m_max_pu[0], x.thr_i_max_pu[0]), (0.4, 0.8, 0.4 * 3.0));
        assert_eq!(x.gen_p_max_w[1], 0.4e6);
        assert_eq!((x.u_min_pu, x.u_max_pu), (0.95, 1.01));
        assert_eq!((x.f_min_pu, x.f_max_pu), (49.0 / 50.0, 50.5 / 50.0));
        let back = Tracker::from_array(&t.to_array()).unwrap();
        assert_eq!(back, t);
        let mut bad = t.to_array();
        bad[0] = 0.5;
        assert!(Tracker::from_array(&bad).is_err());
    }

    /// A smooth peak between the samples is located (the parabola through three samples of a
    /// parabola is exact): current 1 at t = 2.6 between samples 0.964, 0.984, 0.804; the
    /// same samples with a cut after t = 3 (a discrete change there) keep the sampled values.
    #[test]
    fn a_peak_between_samples_is_located_unless_a_cut_lies_between() {
        let i = |t: f64| 1.0 - 0.1 * (t - 2.6) * (t - 2.6);
        let run = |cut: bool| {
            let mut tr = Tracker::default();
            for t in [2.0, 3.0, 4.0] {
                tr.update(true, t, true, &out(i(t), 1.0, 50.0), 50.0, true);
                if cut && t == 3.0 {
                    tr.cut();
                }
            }
            tr
        };
        let x = run(false).outputs();
        assert!((x.prop_i_max_pu[1] - 1.0).abs() < 1e-14, "{}", x.prop_i_max_pu[1]);
        assert!((x.prop_m_max_pu[0] - 2.0).abs() < 1e-14 && (x.thr_i_max_pu[0] - 3.0).abs() < 1e-14);
        assert!((x.gen_p_max_w[1] - 1e6).abs() < 1e-6);
        assert_eq!((x.u_min_pu, x.u_max_pu, x.f_min_pu), (1.0, 1.0, 1.0), "flat: nothing located");
        let c = run(true).outputs();
        assert_eq!((c.prop_i_max_pu[1], c.gen_p_max_w[1]), (i(3.0), 1e6 * i(3.0)));
        let tr = run(false);
        assert_eq!(Tracker::from_array(&tr.to_array()).unwrap(), tr, "the window round-trips");
    }
}
