//! Maneuvering indicators measured on the track (docs/model.md §16a; IMO MSC.137(76) terms):
//! from the moment `maneuver.start` turns true, the advance and the transfer at 90° of heading
//! change, the tactical diameter at 180°, and the turning (circulation) diameter D_C as the
//! diameter of the least-squares circle through the track of G over a window of relative
//! time (default 30 ≤ T ≤ 40, the paper's definition).
//!
//! The tracker is discrete state: it is updated at accepted integrator steps, with the
//! crossings of 90° and 180° interpolated linearly between two accepted points, so the results
//! do not depend on the communication step. Positions are per unit of L (the outputs convert
//! to metres). The circle is the algebraic (Kåsa) least-squares fit, each accepted point
//! weighted by the time step that led to it (a time-uniform sampling of the arc).
//!
//! Standard trials (IMO MSC.137(76); docs/model.md §16a.1): the times to 90° and 180° of heading
//! change; the zig-zag test executed by the model itself when [`Params::kind`] asks for it
//! ([`self::zigzag`]: the pods' azimuth command, its reversals and the overshoot angles);
//! the stopping indicators (head reach along the initial course, lateral deviation across it
//! and the time from the start until the surge speed falls to zero, armed when the ship is
//! moving ahead at the start). The 90°/180° crossings, the zig-zag's switches and extremes and
//! the stop are event functions of the integrator ([`Tracker::events`]), located inside the
//! step as the relays' trip times are.

pub mod zigzag;

use crate::model::error::ModelError;
use self::zigzag::ZigZag;
use std::f64::consts::{FRAC_PI_2, PI};

/// `maneuver.kind`: the bridge inputs drive the ship (the master's table).
pub const KIND_INPUTS: i32 = 0;
/// `maneuver.kind`: the model executes the zig-zag test from `maneuver.start` on.
pub const KIND_ZIGZAG: i32 = 1;

/// Settings of the indicators.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Start of the circle-fit window, relative time T (1). Default 30.
    pub fit_start: f64,
    /// End of the circle-fit window, relative time T (1). Default 40.
    pub fit_end: f64,
    /// What drives the pods from `maneuver.start` on: [`KIND_INPUTS`] (default) or
    /// [`KIND_ZIGZAG`].
    pub kind: i32,
    /// Zig-zag: pod azimuth of the first turn δ_z (rad; sign = side, + bow to starboard).
    /// Default 10°.
    pub zigzag_azimuth: f64,
    /// Zig-zag: heading change that reverses the azimuth ψ_z (rad, > 0). Default 10°.
    pub zigzag_heading: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            fit_start: 30.0,
            fit_end: 40.0,
            kind: KIND_INPUTS,
            zigzag_azimuth: 10f64.to_radians(),
            zigzag_heading: 10f64.to_radians(),
        }
    }
}

impl Params {
    /// The window must be finite and non-empty.
    pub fn validate(&self) -> Result<(), ModelError> {
        crate::model::math::non_negative("maneuver.fit_T_start", self.fit_start)?;
        if !(self.fit_end.is_finite() && self.fit_end > self.fit_start) {
            return Err(ModelError::BadParameter { name: "maneuver.fit_T_end", value: self.fit_end, reason: "must be finite and > maneuver.fit_T_start" });
        }
        if !(self.kind == KIND_INPUTS || self.kind == KIND_ZIGZAG) {
            return Err(ModelError::BadParameter { name: "maneuver.kind", value: f64::from(self.kind), reason: "must be 0 (inputs) or 1 (zig-zag)" });
        }
        if !(self.zigzag_azimuth.is_finite() && self.zigzag_azimuth != 0.0 && self.zigzag_azimuth.abs() <= PI) {
            return Err(ModelError::BadParameter { name: "maneuver.zigzag_azimuth", value: self.zigzag_azimuth, reason: "must be finite, non-zero and within ±π" });
        }
        if !(self.zigzag_heading.is_finite() && self.zigzag_heading > 0.0 && self.zigzag_heading < PI) {
            return Err(ModelError::BadParameter { name: "maneuver.zigzag_heading", value: self.zigzag_heading, reason: "must be finite and in (0, π)" });
        }
        Ok(())
    }

    fn zigzag(&self) -> zigzag::Settings {
        zigzag::Settings { azimuth: self.zigzag_azimuth, heading: self.zigzag_heading }
    }
}

/// One point of the track as the tracker sees it (model units).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Point {
    /// Relative time T (1).
    pub t_rel: f64,
    /// Position of G north, per unit of L.
    pub x: f64,
    /// Position of G east, per unit of L.
    pub y: f64,
    /// Heading (rad, unwrapped, + bow to starboard).
    pub psi: f64,
    /// Yaw rate, per unit of v0/L (+ bow to starboard).
    pub r: f64,
    /// Surge velocity, per unit of v0.
    pub u: f64,
    /// Power in the propulsion converters' braking resistors, both together (W).
    pub p_brake_w: f64,
}

impl Point {
    fn is_finite(&self) -> bool {
        [self.t_rel, self.x, self.y, self.psi, self.r, self.u, self.p_brake_w].iter().all(|v| v.is_finite())
    }
}

/// Number of event functions of [`Tracker::events`].
pub const N_EVENTS: usize = 3 + zigzag::N_EVENTS;

/// Number of values in [`Tracker::to_array`].
pub const N_DISCRETE: usize = 27 + zigzag::N_DISCRETE;

/// The running measurement.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tracker {
    started: bool,
    /// Origin: position (per unit of L), heading (rad) and relative time when the maneuver
    /// started.
    x0: f64,
    y0: f64,
    psi0: f64,
    t0: f64,
    /// Previous accepted point (T, x, y, psi), relative to nothing (absolute).
    prev: [f64; 4],
    has_prev: bool,
    /// Advance and transfer at 90°, tactical diameter at 180° (per unit of L), their
    /// relative times from the start, NaN-free: valid only when the flags say so.
    advance: f64,
    transfer: f64,
    tactical: f64,
    t90: f64,
    t180: f64,
    got90: bool,
    got180: bool,
    /// Stopping: armed when the ship moved ahead at the start; head reach and lateral
    /// deviation (per unit of L) and the relative time at which the surge speed reached 0.
    stop_armed: bool,
    got_stop: bool,
    head_reach: f64,
    lateral: f64,
    t_stop: f64,
    /// Largest braking-resistor power at an accepted step since the start (W).
    brake_max: f64,
    /// Weighted sums of the Kåsa fit over the window (coordinates relative to the origin):
    /// Σw, Σwx, Σwy, Σwxx, Σwxy, Σwyy, Σwxz, Σwyz, Σwz with z = x² + y².
    sums: [f64; 9],
    /// The zig-zag (used when `maneuver.kind` = 1).
    zz: ZigZag,
}

fn b(x: bool) -> f64 {
    if x {
        1.0
    } else {
        0.0
    }
}

impl Tracker {
    /// The tracker as numbers (for the FMU state).
    pub fn to_array(&self) -> [f64; N_DISCRETE] {
        let mut a = [0.0; N_DISCRETE];
        let flags = [self.started, self.has_prev, self.got90, self.got180, self.stop_armed, self.got_stop];
        a[0] = flags.iter().enumerate().map(|(i, &f)| b(f) * f64::from(1u32 << i)).sum();
        a[1..5].copy_from_slice(&[self.x0, self.y0, self.psi0, self.t0]);
        a[5..9].copy_from_slice(&self.prev);
        a[9..14].copy_from_slice(&[self.advance, self.transfer, self.tactical, self.t90, self.t180]);
        a[14..17].copy_from_slice(&[self.head_reach, self.lateral, self.t_stop]);
        a[17..26].copy_from_slice(&self.sums);
        a[26] = self.brake_max;
        a[27..].copy_from_slice(&self.zz.to_array());
        a
    }

    /// Inverse of [`Tracker::to_array`].
    pub fn from_array(a: &[f64; N_DISCRETE]) -> Result<Tracker, ModelError> {
        if a.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::BadState { what: "maneuver tracker", detail: "a value is not finite".into() });
        }
        if !(a[0] >= 0.0 && a[0] < 64.0 && a[0].fract() == 0.0) {
            return Err(ModelError::BadState { what: "maneuver tracker", detail: format!("invalid flags {}", a[0]) });
        }
        let flags = a[0] as u32;
        let f = |i: u32| flags & (1 << i) != 0;
        let mut z = [0.0; zigzag::N_DISCRETE];
        z.copy_from_slice(&a[27..]);
        let mut t = Tracker {
            started: f(0),
            x0: a[1],
            y0: a[2],
            psi0: a[3],
            t0: a[4],
            prev: [a[5], a[6], a[7], a[8]],
            has_prev: f(1),
            advance: a[9],
            transfer: a[10],
            tactical: a[11],
            t90: a[12],
            t180: a[13],
            got90: f(2),
            got180: f(3),
            stop_armed: f(4),
            got_stop: f(5),
            head_reach: a[14],
            lateral: a[15],
            t_stop: a[16],
            brake_max: a[26],
            sums: [0.0; 9],
            zz: ZigZag::from_array(&z)?,
        };
        t.sums.copy_from_slice(&a[17..26]);
        Ok(t)
    }

    /// The maneuver has started (`maneuver.start` was seen true).
    pub fn started(&self) -> bool {
        self.started
    }

    /// The zig-zag is executing: `maneuver.kind` = 1 and the maneuver has started.
    fn zigzag_active(&self, p: &Params) -> bool {
        p.kind == KIND_ZIGZAG && self.started
    }

    /// The steering set-point (rad) of the actuator the zig-zag drives (the pods' azimuth, or
    /// the rudder angle when the vessel steers by its rudder; the plant decides): the
    /// zig-zag's command while it executes, else the bridge input `input`.
    pub fn steering_set(&self, p: &Params, input: f64) -> f64 {
        if self.zigzag_active(p) {
            self.zz.command(&p.zigzag())
        } else {
            input
        }
    }

    /// Event functions at the point `q` (each crosses zero upwards when its indicator becomes
    /// known; −1 while inactive): 90° and 180° of heading change, the stop (surge speed
    /// through 0), then the zig-zag's switch and extreme.
    pub fn events(&self, p: &Params, q: &Point) -> [f64; N_EVENTS] {
        let mut g = [-1.0; N_EVENTS];
        if !self.started || !q.is_finite() {
            return g;
        }
        let dpsi = q.psi - self.psi0;
        if !self.got90 {
            g[0] = dpsi.abs() - FRAC_PI_2;
        }
        if !self.got180 {
            g[1] = dpsi.abs() - PI;
        }
        if self.stop_armed && !self.got_stop {
            g[2] = -q.u;
        }
        if self.zigzag_active(p) {
            g[3..].copy_from_slice(&self.zz.events(&p.zigzag(), dpsi, q.r));
        }
        g
    }

    /// Takes one accepted point `q`; `start` is the held `maneuver.start` input.
    pub fn update(&mut self, p: &Params, start: bool, q: &Point) {
        if !q.is_finite() {
            return;
        }
        if start && !self.started {
            *self = Tracker {
                started: true,
                x0: q.x,
                y0: q.y,
                psi0: q.psi,
                t0: q.t_rel,
                stop_armed: q.u > 0.0,
                ..Tracker::default()
            };
        }
        if self.started && self.has_prev {
            self.crossings(p, q);
        }
        if self.started {
            self.brake_max = self.brake_max.max(q.p_brake_w);
        }
        if self.zigzag_active(p) {
            self.zz.update(&p.zigzag(), q.t_rel - self.t0, q.psi - self.psi0, q.r);
        }
        self.prev = [q.t_rel, q.x, q.y, q.psi];
        self.has_prev = true;
    }

    /// The crossings of 90° and 180°, the stop and the circle fit's sums between the previous
    /// point and `q`.
    fn crossings(&mut self, p: &Params, q: &Point) {
        let (s0, c0) = self.psi0.sin_cos();
        let (x0, y0, t0) = (self.x0, self.y0, self.t0);
        let along = |x: f64, y: f64| (x - x0) * c0 + (y - y0) * s0;
        let across = |x: f64, y: f64| -(x - x0) * s0 + (y - y0) * c0;
        let dpsi = (q.psi - self.psi0).abs();
        let [pt, px, py, ppsi] = self.prev;
        let pd = (ppsi - self.psi0).abs();
        // side of the turn: the transfer and tactical diameter are counted positive towards it
        let side = if q.psi >= self.psi0 { 1.0 } else { -1.0 };
        let at = |w: f64| (px + w * (q.x - px), py + w * (q.y - py), pt + w * (q.t_rel - pt) - t0);
        let lerp = |level: f64| -> Option<(f64, f64, f64)> {
            (pd < level && dpsi >= level).then(|| {
                let (xi, yi, ti) = at((level - pd) / (dpsi - pd));
                (along(xi, yi), side * across(xi, yi), ti)
            })
        };
        if !self.got90 {
            if let Some((a, c, t)) = lerp(FRAC_PI_2) {
                (self.advance, self.transfer, self.t90, self.got90) = (a, c, t, true);
            }
        }
        if !self.got180 {
            if let Some((_, c, t)) = lerp(PI) {
                (self.tactical, self.t180, self.got180) = (c, t, true);
            }
        }
        if self.stop_armed && !self.got_stop && q.u <= 0.0 {
            // located by the event function: the point is at the stop to the bisection width
            let (xi, yi, ti) = at(1.0);
            // lateral deviation: signed, + to starboard of the initial course
            (self.head_reach, self.lateral, self.t_stop, self.got_stop) = (along(xi, yi), across(xi, yi), ti, true);
        }
        let dt = q.t_rel - pt;
        if dt > 0.0 && q.t_rel >= p.fit_start && q.t_rel <= p.fit_end + 1e-12 {
            let (rx, ry) = (q.x - x0, q.y - y0);
            let z = rx * rx + ry * ry;
            let terms = [1.0, rx, ry, rx * rx, rx * ry, ry * ry, rx * z, ry * z, z];
            for (s, t) in self.sums.iter_mut().zip(terms) {
                *s += dt * t;
            }
        }
    }

    /// Diameter (per unit of L) of the weighted least-squares circle of the window so far,
    /// if the fit is determined.
    pub fn circle_diameter(&self) -> Option<f64> {
        let [w, sx, sy, sxx, sxy, syy, sxz, syz, sz] = self.sums;
        if w <= 0.0 {
            return None;
        }
        // Normal equations of min Σ w (z + D x + E y + F)²:
        // [sxx sxy sx; sxy syy sy; sx sy w] [D E F]^T = -[sxz syz sz]^T
        let a = [[sxx, sxy, sx], [sxy, syy, sy], [sx, sy, w]];
        let r = [-sxz, -syz, -sz];
        let det = |m: &[[f64; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        let d0 = det(&a);
        let scale = sxx.abs().max(syy.abs()).max(w.abs());
        if d0.is_nan() || d0.abs() <= 1e-14 * scale * scale * scale {
            return None;
        }
        let mut sol = [0.0; 3];
        for (k, s) in sol.iter_mut().enumerate() {
            let mut m = a;
            for i in 0..3 {
                m[i][k] = r[i];
            }
            *s = det(&m) / d0;
        }
        let [dd, ee, ff] = sol;
        let r2 = dd * dd / 4.0 + ee * ee / 4.0 - ff;
        (r2 > 0.0 && r2.is_finite()).then(|| 2.0 * r2.sqrt())
    }

    /// The indicators (0 m until known; times and angles −1 until known), for a ship of
    /// length `length` (m) and time base `t_base` = L / v0 (s); `azimuth_cmd` is the pods'
    /// azimuth set-point in force (rad).
    pub fn indicators(&self, length: f64, t_base: f64, azimuth_cmd: f64) -> crate::model::io::ManeuverOut {
        let m = |ok: bool, v: f64| if ok { v * length } else { 0.0 };
        let s = |ok: bool, v: f64| if ok { v * t_base } else { -1.0 };
        crate::model::io::ManeuverOut {
            advance: m(self.got90, self.advance),
            transfer: m(self.got90, self.transfer),
            tactical_diameter: m(self.got180, self.tactical),
            turning_diameter: self.circle_diameter().map_or(0.0, |d| d * length),
            time_90: s(self.got90, self.t90),
            time_180: s(self.got180, self.t180),
            overshoot1: self.zz.first().unwrap_or(-1.0),
            overshoot2: self.zz.second().unwrap_or(-1.0),
            time_overshoot1: self.zz.time_first().map_or(-1.0, |t| t * t_base),
            zigzag_switches: i32::try_from(self.zz.switches).unwrap_or(i32::MAX),
            azimuth_cmd,
            head_reach: m(self.got_stop, self.head_reach),
            lateral_deviation: m(self.got_stop, self.lateral),
            time_to_stop: s(self.got_stop, self.t_stop),
            p_brake_max_w: self.brake_max,
            ..crate::model::io::ManeuverOut::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A ship on a straight course north to (0, 0) at T = 0, then on a circle of radius R
    /// turning to starboard: centre (0, R); heading ψ = s/R.
    fn circle_track(r: f64, steps: usize, t_end: f64) -> Tracker {
        let p = Params { fit_start: 2.0, fit_end: t_end, ..Params::default() };
        let mut t = Tracker::default();
        for i in 0..=steps {
            let trel = t_end * i as f64 / steps as f64;
            let psi = trel / r; // speed 1 (L per unit T)
            let (x, y) = (r * psi.sin(), r * (1.0 - psi.cos()));
            t.update(&p, true, &Point { t_rel: trel, x, y, psi, r: 1.0 / r, u: 1.0, p_brake_w: 0.0 });
        }
        t
    }

    #[test]
    fn circle_gives_its_own_indicators() {
        // On an exact circle from the start: advance = transfer = R at 90°, tactical = 2R.
        let r = 2.0;
        let t = circle_track(r, 4000, 4.0 * PI); // 2 full... T = 4π: 360°
        let ind = t.indicators(65.1, 1.0, 0.0);
        assert!((ind.advance / 65.1 - r).abs() < 1e-5, "advance {}", ind.advance / 65.1);
        assert!((ind.transfer / 65.1 - r).abs() < 1e-3, "transfer {}", ind.transfer / 65.1);
        assert!((ind.tactical_diameter / 65.1 - 2.0 * r).abs() < 1e-3);
        assert!((ind.turning_diameter / 65.1 - 2.0 * r).abs() < 1e-9, "D {}", ind.turning_diameter / 65.1);
    }

    #[test]
    fn port_turn_gives_positive_transfer_and_zero_until_known() {
        let p = Params::default();
        let mut t = Tracker::default();
        t.update(&p, false, &Point::default());
        assert_eq!(t.indicators(1.0, 1.0, 0.0).advance, 0.0);
        let r = 1.5;
        for i in 0..=2000 {
            let trel = 3.0 * PI * i as f64 / 2000.0;
            let psi = -trel / r;
            t.update(&p, true, &Point { t_rel: trel, x: r * (-psi).sin(), y: -r * (1.0 - psi.cos()), psi, r: -1.0 / r, u: 1.0, p_brake_w: 0.0 });
        }
        let ind = t.indicators(1.0, 1.0, 0.0);
        assert!((ind.transfer - r).abs() < 1e-3 && (ind.advance - r).abs() < 1e-3);
        // fit window 30..40 never reached: D_C unknown
        assert_eq!(ind.turning_diameter, 0.0);
    }

    #[test]
    fn round_trip_of_the_discrete_state() {
        let t = circle_track(3.0, 500, 10.0);
        let back = Tracker::from_array(&t.to_array()).unwrap();
        assert_eq!(back, t);
    }

    #[test]
    fn times_to_90_and_180_degrees_on_a_circle() {
        // speed 1, radius 2: ψ = T/2 reaches π/2 at T = π and π at T = 2π (time base 3 s)
        let t = circle_track(2.0, 4000, 4.0 * PI);
        let ind = t.indicators(1.0, 3.0, 0.0);
        assert!((ind.time_90 - 3.0 * PI).abs() < 1e-9, "t90 {}", ind.time_90);
        assert!((ind.time_180 - 6.0 * PI).abs() < 1e-9, "t180 {}", ind.time_180);
        // no stop, no zig-zag
        assert_eq!((ind.time_to_stop, ind.overshoot1, ind.zigzag_switches), (-1.0, -1.0, 0));
    }

    #[test]
    fn stop_gives_head_reach_and_lateral_deviation() {
        // decelerating on a course 30° from north with a steady drift to port: u = 1 − T/4,
        // position along s = T − T²/8, lateral −0.1 s; stops at T = 4 after s = 2
        let p = Params::default();
        let mut t = Tracker::default();
        let psi = 30f64.to_radians();
        let (sn, cs) = psi.sin_cos();
        let ev = |t: &Tracker, q: &Point| t.events(&p, q)[2];
        let mut last_g = -1.0;
        for i in 0..=600 {
            let tr = 0.01 * i as f64;
            let s = tr - tr * tr / 8.0;
            let (a, c) = (s, -0.1 * s);
            let q = Point { t_rel: tr, x: a * cs - c * sn, y: a * sn + c * cs, psi, r: 0.0, u: 1.0 - tr / 4.0, p_brake_w: 0.0 };
            t.update(&p, true, &q);
            last_g = ev(&t, &q);
        }
        let ind = t.indicators(10.0, 2.0, 0.0);
        assert!((ind.time_to_stop - 8.0).abs() < 1e-9, "t_stop {}", ind.time_to_stop);
        assert!((ind.head_reach - 20.0).abs() < 1e-9, "reach {}", ind.head_reach);
        assert!((ind.lateral_deviation + 2.0).abs() < 1e-9, "lateral {}", ind.lateral_deviation);
        // once known the stop's event function is inactive
        assert_eq!(last_g, -1.0);
    }

    #[test]
    fn zigzag_commands_the_azimuth_only_when_asked() {
        let mut p = Params::default();
        let mut t = Tracker::default();
        t.update(&p, true, &Point { u: 1.0, ..Point::default() });
        assert_eq!(t.steering_set(&p, 0.3), 0.3);
        p.kind = KIND_ZIGZAG;
        assert_eq!(t.steering_set(&p, 0.3), p.zigzag_azimuth);
        // the heading reaching ψ_z reverses the command
        let q = Point { t_rel: 1.0, psi: p.zigzag_heading + 1e-9, r: 0.1, u: 1.0, ..Point::default() };
        assert!(t.events(&p, &q)[3] > 0.0);
        t.update(&p, true, &q);
        assert_eq!(t.steering_set(&p, 0.3), -p.zigzag_azimuth);
        assert_eq!(t.indicators(1.0, 1.0, 0.0).zigzag_switches, 1);
    }

    #[test]
    fn bad_parameters_are_refused() {
        for p in [
            Params { kind: 2, ..Params::default() },
            Params { zigzag_azimuth: 0.0, ..Params::default() },
            Params { zigzag_heading: -0.1, ..Params::default() },
            Params { zigzag_heading: f64::NAN, ..Params::default() },
        ] {
            assert!(p.validate().is_err(), "{p:?}");
        }
        assert!(Params::default().validate().is_ok());
    }
}
