//! Quality of supply (docs/model.md §15): the worst frequency and voltage deviations of the bus,
//! their recovery times, and the extremes that are the margins to the protection settings,
//! judged against the class limits.
//!
//! Class limits (defaults, docs/model.md §15): transient frequency deviation ±10 % of rated,
//! recovering within 5 s; transient voltage −15 %/+20 % of rated, recovering within 1.5 s.
//! "Recovered" means back inside a band around rated, a parameter:
//! * by default the **permanent tolerance of the supply** (IACS UR E5 "Voltage and frequency
//!   variations", the consumers' side): frequency ±5 %, voltage −10 %/+6 %. A deviation may
//!   leave it only transiently, for at most 5 s (frequency) or 1.5 s (voltage). This judges a
//!   maneuver: a slow sag of 1–4 % while the governor follows a propulsion ramp is within the
//!   permanent tolerance and is no transient;
//! * for the **generator-set load tests** (IACS UR M3, ISO 8528-5 practice; the genset tests
//!   of `genset.rs`) set the bands to ±1 % (frequency) and ±3 % (voltage): a load step must
//!   come back within them in 5 s and 1.5 s. The governor is isochronous and the AVR
//!   integral, so the steady state is the rated value itself.
//!
//! A recovery time is the duration of one excursion outside the band: from the instant the
//! deviation leaves the band to the instant it re-enters. Both instants are located by the
//! integrator (event functions [`band_g`]); the longest excursion of the run is reported, and
//! one still open counts up to the present. The extremes are sampled at every accepted step and
//! at every located event, and a smooth extreme between samples is located by the vertex of
//! the parabola through the last three (`peak.rs`, docs/model.md §16b; `Params::locate`).

use crate::model::io::{QualityOut, N_PROP};
use crate::model::error::ModelError;
use crate::model::tracking::peak::{self, Bounds, Window};

/// Class limits and recovery bands (per unit of the ratings, times in s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Frequency recovery band ±(1). Default 0.05 (UR E5 permanent tolerance; 0.01 for a
    /// genset load test).
    pub f_band: f64,
    /// Voltage recovery band below rated (1). Default 0.10 (UR E5; 0.03 for a load test).
    pub u_band_low: f64,
    /// Voltage recovery band above rated (1). Default 0.06 (UR E5; 0.03 for a load test).
    pub u_band_high: f64,
    /// Largest transient frequency deviation (1). Default 0.10.
    pub f_dev_limit: f64,
    /// Largest transient voltage dip (1). Default 0.15.
    pub u_dip_limit: f64,
    /// Largest transient voltage rise (1). Default 0.20.
    pub u_rise_limit: f64,
    /// Longest frequency recovery time (s). Default 5 s.
    pub f_recovery_limit_s: f64,
    /// Longest voltage recovery time (s). Default 1.5 s.
    pub u_recovery_limit_s: f64,
    /// Locate a smooth extreme between samples (`peak.rs`, docs/model.md §16b), here and in
    /// the extremes since `maneuver.start`. Default true; false keeps the sampled extremes
    /// only (the tests and the tolerance probe compare the two; not an FMU parameter).
    pub locate: bool,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            f_band: 0.05,
            u_band_low: 0.10,
            u_band_high: 0.06,
            f_dev_limit: 0.10,
            u_dip_limit: 0.15,
            u_rise_limit: 0.20,
            f_recovery_limit_s: 5.0,
            u_recovery_limit_s: 1.5,
            locate: true,
        }
    }
}

impl Params {
    /// All finite and > 0.
    pub fn validate(&self) -> Result<(), ModelError> {
        let fields = [
            ("quality.f_band", self.f_band),
            ("quality.U_band_low", self.u_band_low),
            ("quality.U_band_high", self.u_band_high),
            ("quality.f_dev_limit", self.f_dev_limit),
            ("quality.U_dip_limit", self.u_dip_limit),
            ("quality.U_rise_limit", self.u_rise_limit),
            ("quality.f_recovery_limit", self.f_recovery_limit_s),
            ("quality.U_recovery_limit", self.u_recovery_limit_s),
        ];
        for (name, value) in fields {
            if !(value > 0.0 && value.is_finite()) {
                return Err(ModelError::BadParameter { name, value, reason: "must be finite and > 0" });
            }
        }
        Ok(())
    }
}

/// One sample of the supply.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub t: f64,
    /// The bus is supplied (a set on the bus, or the external grid).
    pub live: bool,
    /// Bus frequency, per unit.
    pub f: f64,
    /// Bus voltage, per unit.
    pub u: f64,
    /// Generator current of a set on the bus, per unit (0 if none).
    pub i_g: f64,
    /// Fuel rack of the sets on the bus, per unit (0 if none).
    pub xi: f64,
    /// Active power of a set on the bus, per unit of P_r (0 if none).
    pub p: f64,
    /// Propulsion-motor currents, per unit.
    pub i_conv: [f64; N_PROP],
    /// The sets are in the model (false with an external grid: no set quantities).
    pub sets: bool,
}

/// Band event functions `(g_f, g_u)`: `|f − 1| − f_band` and
/// `max(1 − U − U_band_low, U − 1 − U_band_high)` (≥ 0 outside the band). While the bus is dead
/// the frequency is not measured and `g_f` keeps the sign of the current state (`+1` outside,
/// `−1` inside), so the excursion neither opens nor closes.
pub fn band_g(p: &Params, s: &Sample, f_out: bool) -> (f64, f64) {
    let gf = if s.live { (s.f - 1.0).abs() - p.f_band } else if f_out { 1.0 } else { -1.0 };
    let gu = (1.0 - s.u - p.u_band_low).max(s.u - 1.0 - p.u_band_high);
    (if gf.is_nan() { -1.0 } else { gf }, if gu.is_nan() { -1.0 } else { gu })
}

/// Number of signals in the located-peak window: frequency (NaN while the bus is dead),
/// voltage, the set's current, rack and power (NaN unless sets are on a live bus), each
/// propulsion motor's current.
const M: usize = 5 + N_PROP;
/// Number of the record's own values in [`Tracker::to_array`].
const N_RECORD: usize = 16;
/// Number of values in [`Tracker::to_array`]: the record, then the located-peak window.
pub const N_DISCRETE: usize = N_RECORD + Window::<M>::LEN;

/// The window's signals of a sample.
fn signals(s: &Sample) -> [f64; M] {
    let on = s.sets && s.live;
    let set = |v: f64| if on { v } else { f64::NAN };
    let mut x = [f64::NAN; M];
    x[..5].copy_from_slice(&[if s.live { s.f } else { f64::NAN }, s.u, set(s.i_g), set(s.xi), set(s.p)]);
    x[5..].copy_from_slice(&s.i_conv);
    x
}

/// The running quality-of-supply record.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tracker {
    /// At least one sample taken.
    pub started: bool,
    /// At least one live-bus sample taken (the frequency extremes are defined).
    f_started: bool,
    f_min: f64,
    f_max: f64,
    u_min: f64,
    u_max: f64,
    i_max: f64,
    xi_max: f64,
    p_max: f64,
    p_min: f64,
    i_conv_max: f64,
    f_dev_max: f64,
    u_dev_max: f64,
    /// Outside the frequency band since `f_exit`.
    pub f_out: bool,
    f_exit: f64,
    f_rec_max: f64,
    /// Outside the voltage band since `u_exit`.
    pub u_out: bool,
    u_exit: f64,
    u_rec_max: f64,
    blackout: bool,
    /// The last two samples, for the located extremes (`peak.rs`).
    win: Window<M>,
}

fn flag(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

impl Tracker {
    /// Takes one sample (at an accepted step or a located event); with `p.locate` a smooth
    /// extreme between the last three samples is located (`peak.rs`) and counts like one.
    pub fn update(&mut self, p: &Params, s: &Sample) {
        if !(s.t.is_finite() && s.u.is_finite() && s.f.is_finite()) {
            // no arc spans a non-finite sample
            self.win.push(f64::NAN, &[f64::NAN; M], None);
            return;
        }
        if !self.started {
            self.started = true;
            self.u_min = s.u;
            self.u_max = s.u;
            self.i_max = s.i_g;
            self.xi_max = s.xi;
            self.p_max = s.p;
            self.p_min = s.p;
            self.i_conv_max = s.i_conv.iter().fold(0.0, |a: f64, b| a.max(*b));
        }
        let x = signals(s);
        self.take(&x);
        let reach = p.locate.then(|| self.bounds());
        let located = self.win.push(s.t, &x, reach.as_ref());
        if peak::any_located(&located) {
            // (most samples locate nothing: all NaN, which `take` ignores)
            self.take(&located);
        }
        if !s.live {
            self.blackout = true;
        }
        let (gf, gu) = band_g(p, s, self.f_out);
        let f_out = if self.f_out { gf > 0.0 } else { gf >= 0.0 };
        if f_out && !self.f_out {
            self.f_exit = s.t;
        } else if !f_out && self.f_out {
            self.f_rec_max = self.f_rec_max.max(s.t - self.f_exit);
        }
        self.f_out = f_out;
        let u_out = if self.u_out { gu > 0.0 } else { gu >= 0.0 };
        if u_out && !self.u_out {
            self.u_exit = s.t;
        } else if !u_out && self.u_out {
            self.u_rec_max = self.u_rec_max.max(s.t - self.u_exit);
        }
        self.u_out = u_out;
    }

    /// The plant's discrete state changed after the last sample: no located extreme spans it.
    pub fn cut(&mut self) {
        self.win.cut();
    }

    /// The extremes so far per signal of [`signals`] (before the first live sample the
    /// frequency's are not yet defined: no fit can span that sample anyway).
    fn bounds(&self) -> Bounds<M> {
        let mut b = Bounds { hi: [self.i_conv_max; M], lo: [f64::NEG_INFINITY; M] };
        b.hi[..5].copy_from_slice(&[self.f_max, self.u_max, self.i_max, self.xi_max, self.p_max]);
        (b.lo[0], b.lo[1], b.lo[4]) = (self.f_min, self.u_min, self.p_min);
        b
    }

    /// The extremes with the values `a` (a sample or the located candidates, in the order of
    /// [`signals`]; NaN takes no part).
    fn take(&mut self, a: &[f64; M]) {
        let [f, u, i_g, xi, p] = [a[0], a[1], a[2], a[3], a[4]];
        if u.is_finite() {
            self.u_min = self.u_min.min(u);
            self.u_max = self.u_max.max(u);
            self.u_dev_max = self.u_dev_max.max((u - 1.0).abs());
        }
        for i in a[5..].iter().filter(|v| v.is_finite()) {
            self.i_conv_max = self.i_conv_max.max(*i);
        }
        if i_g.is_finite() {
            self.i_max = self.i_max.max(i_g);
        }
        if xi.is_finite() {
            self.xi_max = self.xi_max.max(xi);
        }
        if p.is_finite() {
            self.p_max = self.p_max.max(p);
            self.p_min = self.p_min.min(p);
        }
        if f.is_finite() {
            if !self.f_started {
                self.f_started = true;
                self.f_min = f;
                self.f_max = f;
            }
            self.f_min = self.f_min.min(f);
            self.f_max = self.f_max.max(f);
            self.f_dev_max = self.f_dev_max.max((f - 1.0).abs());
        }
    }

    /// The outputs at time `t`, with `now` (the present, not yet recorded sample) merged in,
    /// per unit except the frequencies (Hz, rated `f_rated_hz`).
    pub fn outputs(&self, p: &Params, now: &Sample, f_rated_hz: f64) -> QualityOut {
        let mut q = *self;
        q.update(p, now);
        let f_rec = if q.f_out { q.f_rec_max.max(now.t - q.f_exit) } else { q.f_rec_max };
        let u_rec = if q.u_out { q.u_rec_max.max(now.t - q.u_exit) } else { q.u_rec_max };
        let (f_min, f_max) = if q.f_started { (q.f_min, q.f_max) } else { (0.0, 0.0) };
        let within = q.f_started
            && !q.blackout
            && q.f_dev_max <= p.f_dev_limit
            && 1.0 - q.u_min <= p.u_dip_limit
            && q.u_max - 1.0 <= p.u_rise_limit
            && f_rec <= p.f_recovery_limit_s
            && u_rec <= p.u_recovery_limit_s;
        QualityOut {
            f_min_hz: f_min * f_rated_hz,
            f_max_hz: f_max * f_rated_hz,
            u_min_pu: q.u_min,
            u_max_pu: q.u_max,
            i_ratio_max: q.i_max,
            rack_max: q.xi_max,
            p_max_pu: q.p_max,
            p_min_pu: q.p_min,
            i_conv_max_pu: q.i_conv_max,
            f_dev_max: q.f_dev_max,
            u_dev_max: q.u_dev_max,
            f_recovery_s: f_rec,
            u_recovery_s: u_rec,
            within_limits: within,
        }
    }

    /// The tracker as numbers (for the FMU state).
    pub fn to_array(&self) -> [f64; N_DISCRETE] {
        let mut a = [0.0; N_DISCRETE];
        let record = [
            flag(self.started) + 2.0 * flag(self.f_started) + 4.0 * flag(self.f_out) + 8.0 * flag(self.u_out) + 16.0 * flag(self.blackout),
            self.f_min,
            self.f_max,
            self.u_min,
            self.u_max,
            self.i_max,
            self.xi_max,
            self.p_max,
            self.p_min,
            self.i_conv_max,
            self.f_dev_max,
            self.u_dev_max,
            self.f_exit,
            self.f_rec_max,
            self.u_exit,
            self.u_rec_max,
        ];
        a[..N_RECORD].copy_from_slice(&record);
        self.win.to_array(&mut a[N_RECORD..]);
        a
    }

    /// Inverse of [`Tracker::to_array`].
    pub fn from_array(a: &[f64; N_DISCRETE]) -> Result<Tracker, ModelError> {
        if a[..N_RECORD].iter().any(|v| !v.is_finite()) {
            return Err(ModelError::BadState { what: "quality tracker", detail: "a value is not finite".into() });
        }
        let win = Window::from_array(&a[N_RECORD..], "quality tracker's window")?;
        if !(0.0..32.0).contains(&a[0]) || a[0].fract() != 0.0 {
            return Err(ModelError::BadState { what: "quality tracker", detail: format!("invalid flags {}", a[0]) });
        }
        let fl = a[0] as u8;
        Ok(Tracker {
            started: fl & 1 != 0,
            f_started: fl & 2 != 0,
            f_out: fl & 4 != 0,
            u_out: fl & 8 != 0,
            blackout: fl & 16 != 0,
            f_min: a[1],
            f_max: a[2],
            u_min: a[3],
            u_max: a[4],
            i_max: a[5],
            xi_max: a[6],
            p_max: a[7],
            p_min: a[8],
            i_conv_max: a[9],
            f_dev_max: a[10],
            u_dev_max: a[11],
            f_exit: a[12],
            f_rec_max: a[13],
            u_exit: a[14],
            u_rec_max: a[15],
            win,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(t: f64, f: f64, u: f64) -> Sample {
        Sample { t, live: true, f, u, i_g: 0.5, xi: 0.5, p: 0.4, i_conv: [0.3, 0.3], sets: true }
    }

    #[test]
    fn a_dip_and_its_recovery() {
        // Load-test bands (±1 %, ±3 %). Voltage dips to 0.88 at t = 1 … leaves the ±3 % band at
        // 1.0, back at 1.8: recovery time 0.8 s, dip 12 %: within the limits.
        // the samples' own extremes (location off: these samples make peaks between them)
        let p = Params { f_band: 0.01, u_band_low: 0.03, u_band_high: 0.03, locate: false, ..Params::default() };
        let mut q = Tracker::default();
        q.update(&p, &s(0.0, 1.0, 1.0));
        q.update(&p, &s(1.0, 0.995, 0.97));
        assert!(q.u_out, "exactly on the band edge counts as outside");
        q.update(&p, &s(1.2, 0.98, 0.88));
        let open = q.outputs(&p, &s(1.5, 0.985, 0.92), 50.0);
        assert!((open.u_recovery_s - 0.5).abs() < 1e-12, "open excursion counts up to now");
        assert!((open.f_recovery_s - 0.3).abs() < 1e-12, "frequency left its ±1 % band at 1.2");
        q.update(&p, &s(1.8, 1.0, 0.975));
        let o = q.outputs(&p, &s(2.0, 1.0, 1.0), 50.0);
        assert!((o.u_recovery_s - 0.8).abs() < 1e-12);
        assert!((o.f_recovery_s - 0.6).abs() < 1e-12);
        assert!((o.u_min_pu - 0.88).abs() < 1e-15 && (o.u_dev_max - 0.12).abs() < 1e-12);
        assert!((o.f_min_hz - 49.0).abs() < 1e-12 && (o.f_dev_max - 0.02).abs() < 1e-12);
        assert!(o.within_limits);
        // A 1.6 s voltage excursion breaks the 1.5 s limit.
        q.update(&p, &s(3.0, 1.0, 1.05));
        let o = q.outputs(&p, &s(4.6, 1.0, 1.0), 50.0);
        assert!((o.u_recovery_s - 1.6).abs() < 1e-12);
        assert!(!o.within_limits);
        // The default (UR E5) bands: −10 %/+6 %, ±5 %. The samples put the dip below 0.90 from
        // 1.2 to 1.5 (0.3 s), the swell above 1.06 from 2.0 to 2.5 (0.5 s, the longest), the
        // frequency outside ±5 % from 1.2 to 1.5.
        let d = Params { locate: false, ..Params::default() };
        let mut q = Tracker::default();
        for (t, f, u) in [(0.0, 1.0, 1.0), (1.0, 0.96, 0.97), (1.2, 0.94, 0.88), (1.5, 0.96, 0.92), (2.0, 1.0, 1.07), (2.5, 1.0, 1.0)] {
            q.update(&d, &s(t, f, u));
        }
        let o = q.outputs(&d, &s(3.0, 1.0, 1.0), 50.0);
        assert!((o.u_recovery_s - 0.5).abs() < 1e-12, "{}", o.u_recovery_s);
        assert!((o.f_recovery_s - 0.3).abs() < 1e-12, "{}", o.f_recovery_s);
        assert!(o.within_limits);
        assert!((band_g(&d, &s(0.0, 1.0, 0.95), false).1 + 0.05).abs() < 1e-12);
        assert!((band_g(&d, &s(0.0, 1.0, 1.07), false).1 - 0.01).abs() < 1e-12);
    }

    #[test]
    fn blackout_is_outside_the_limits_and_holds_the_frequency_state() {
        let p = Params::default();
        let mut q = Tracker::default();
        q.update(&p, &s(0.0, 1.0, 1.0));
        q.update(&p, &Sample { t: 1.0, live: false, f: 0.2, u: 0.0, ..Sample::default() });
        let o = q.outputs(&p, &Sample { t: 2.0, live: false, f: 0.2, u: 0.0, ..Sample::default() }, 50.0);
        assert_eq!(o.f_min_hz, 50.0, "the dead bus's frequency is not measured");
        assert_eq!(o.u_min_pu, 0.0);
        assert!(!o.within_limits);
        assert!((o.u_recovery_s - 1.0).abs() < 1e-12);
        assert_eq!(o.f_recovery_s, 0.0);
        assert_eq!(band_g(&p, &Sample { live: false, ..Sample::default() }, false).0, -1.0);
    }

    #[test]
    fn round_trip() {
        let p = Params::default();
        let mut q = Tracker::default();
        q.update(&p, &s(0.0, 1.0, 1.0));
        q.update(&p, &s(1.0, 0.95, 0.9));
        assert_eq!(Tracker::from_array(&q.to_array()).unwrap(), q);
        let mut bad = q.to_array();
        bad[0] = 0.5;
        assert!(Tracker::from_array(&bad).is_err());
    }
}
