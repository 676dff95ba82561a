//! The switchgear (docs/model.md §15): breakers, relays, the record of trips and the power
//! management's discrete state, its own serialization, and the discrete updates that act on it
//! ([`Plant::discrete_update`]): relays pick up, drop out or operate, trip commands, the bus
//! topology, the standby start, the thruster start interlock.

use super::{layout, Plant, StateVec, MAX_SETS, N_PROP, N_SET_ELEMENTS, N_THR};
use crate::model::error::ModelError;
use crate::model::electrical::protection::{self, Action, EventKind, Function, Relay, Trips};
use crate::model::electrical::{genset, pms};

/// Discrete state of the switchgear: breakers, relays, the record of trips, the PMS.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Switchgear {
    /// Set k's breaker was opened by a protection or a trip command (latched).
    pub(super) tripped: [bool; MAX_SETS],
    /// Set k was started and connected by the PMS (standby start).
    pub(super) pms_on: [bool; MAX_SETS],
    /// Set k was on the bus at the last update (for the connect/disconnect log).
    pub(super) on_prev: [bool; MAX_SETS],
    /// Converter j tripped (latched; the drive is disabled).
    pub(super) conv_tripped: [bool; N_PROP],
    /// The relay of the sets on the bus (one aggregate, like the sets).
    pub(super) relays: [Relay; N_SET_ELEMENTS],
    /// The converters' over-current elements.
    pub(super) conv_relays: [Relay; N_PROP],
    /// Record of the trips.
    pub(super) trips: Trips,
    /// Thruster h's start is released (its soft starter follows the command).
    pub(super) thr_permit: [bool; N_THR],
    /// Thruster h's start request is blocked by the PMS.
    pub(super) thr_blocked: [bool; N_THR],
    /// A standby start in progress.
    pub(super) standby: pms::Standby,
    /// Number of sets the aggregate state represents; −1 before the first update.
    pub(super) n_applied: i32,
    /// The PMS's limit acted at the last update (for the log).
    pub(super) limiting: bool,
    /// Sets on the bus as the PMS knows them (a drop is seen `pms.T_detect` late); −1 before
    /// the first update.
    pub(super) n_pms: i32,
    /// Time of the last change of the sets on the bus (s).
    pub(super) t_topo: f64,
}

impl Default for Switchgear {
    fn default() -> Self {
        Switchgear {
            tripped: [false; MAX_SETS],
            pms_on: [false; MAX_SETS],
            on_prev: [false; MAX_SETS],
            conv_tripped: [false; N_PROP],
            relays: [Relay::default(); N_SET_ELEMENTS],
            conv_relays: [Relay::default(); N_PROP],
            trips: Trips::default(),
            thr_permit: [false; N_THR],
            thr_blocked: [false; N_THR],
            standby: pms::Standby::default(),
            n_applied: -1,
            limiting: false,
            n_pms: -1,
            t_topo: 0.0,
        }
    }
}

/// Values of one relay in [`Switchgear::to_array`]: picked up, pick-up instant.
const RELAY_N: usize = 2;
/// Values of the record of trips: count, first code and time, last code and time.
const TRIPS_N: usize = 5;
/// Values of the standby start: starting, set, start time.
const STANDBY_N: usize = 3;

fn fl(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// Writes values in order into a fixed array; [`Writer::finish`] checks it was filled exactly.
struct Writer<'a> {
    a: &'a mut [f64],
    i: usize,
}

impl Writer<'_> {
    fn put(&mut self, v: f64) {
        if let Some(x) = self.a.get_mut(self.i) {
            *x = v;
        }
        self.i += 1;
    }
}

/// Reads values in order from a fixed array (past its end: NaN, refused by the caller).
struct Reader<'a> {
    a: &'a [f64],
    i: usize,
}

impl Reader<'_> {
    fn next(&mut self) -> f64 {
        let v = self.a.get(self.i).copied().unwrap_or(f64::NAN);
        self.i += 1;
        v
    }
}

impl Switchgear {
    /// Length of [`Switchgear::to_array`], field by field in the order written: per set its
    /// tripped, PMS-connected and previous-position flags; the converters' trips; the set and
    /// converter relays; the record of trips; per thruster its released and blocked flags; the
    /// standby start; n_applied, limiting, n_pms, t_topo.
    pub(super) const N: usize =
        3 * MAX_SETS + N_PROP + RELAY_N * (N_SET_ELEMENTS + N_PROP) + TRIPS_N + 2 * N_THR + STANDBY_N + 4;

    /// Writes the switchgear into `w`; returns the number of values written.
    fn write(&self, w: &mut Writer) -> usize {
        for k in 0..MAX_SETS {
            w.put(fl(self.tripped[k]));
            w.put(fl(self.pms_on[k]));
            w.put(fl(self.on_prev[k]));
        }
        for j in 0..N_PROP {
            w.put(fl(self.conv_tripped[j]));
        }
        for r in self.relays.iter().chain(self.conv_relays.iter()) {
            w.put(fl(r.picked));
            w.put(r.t_pick);
        }
        let t = &self.trips;
        for v in [f64::from(t.n), f64::from(t.first_code), t.first_time, f64::from(t.last_code), t.last_time] {
            w.put(v);
        }
        for h in 0..N_THR {
            w.put(fl(self.thr_permit[h]));
            w.put(fl(self.thr_blocked[h]));
        }
        w.put(fl(self.standby.starting));
        w.put(self.standby.set as f64);
        w.put(self.standby.t_start);
        w.put(f64::from(self.n_applied));
        w.put(fl(self.limiting));
        w.put(f64::from(self.n_pms));
        w.put(self.t_topo);
        w.i
    }

    /// The switchgear as numbers (part of [`Plant::discrete`]).
    pub(super) fn to_array(self) -> [f64; Switchgear::N] {
        let mut a = [0.0; Switchgear::N];
        self.write(&mut Writer { a: &mut a, i: 0 });
        a
    }

    /// Restores the switchgear written by [`Switchgear::to_array`], refusing values that are
    /// not finite or not an admissible count, code or set number.
    pub(super) fn from_array(a: &[f64; Switchgear::N]) -> Result<Switchgear, ModelError> {
        let bad = |detail: String| ModelError::BadState { what: "switchgear", detail };
        if a.iter().any(|v| !v.is_finite()) {
            return Err(bad("a value is not finite".into()));
        }
        let mut r = Reader { a, i: 0 };
        let int = |v: f64, lo: f64, hi: f64, what: &str| -> Result<i32, ModelError> {
            if v.fract() == 0.0 && v >= lo && v <= hi {
                Ok(v as i32)
            } else {
                Err(bad(format!("invalid {what} {v}")))
            }
        };
        let mut s = Switchgear::default();
        for k in 0..MAX_SETS {
            s.tripped[k] = r.next() != 0.0;
            s.pms_on[k] = r.next() != 0.0;
            s.on_prev[k] = r.next() != 0.0;
        }
        for j in 0..N_PROP {
            s.conv_tripped[j] = r.next() != 0.0;
        }
        for rl in s.relays.iter_mut().chain(s.conv_relays.iter_mut()) {
            rl.picked = r.next() != 0.0;
            rl.t_pick = r.next();
        }
        let n = int(r.next(), 0.0, 1e9, "trip count")?;
        let first_code = int(r.next(), 0.0, 1e6, "trip code")?;
        let first_time = r.next();
        let last_code = int(r.next(), 0.0, 1e6, "trip code")?;
        let last_time = r.next();
        s.trips = Trips { n, first_code, first_time, last_code, last_time };
        for h in 0..N_THR {
            s.thr_permit[h] = r.next() != 0.0;
            s.thr_blocked[h] = r.next() != 0.0;
        }
        s.standby.starting = r.next() != 0.0;
        s.standby.set = int(r.next(), 0.0, (MAX_SETS - 1) as f64, "standby set")? as usize;
        s.standby.t_start = r.next();
        s.n_applied = int(r.next(), -1.0, MAX_SETS as f64, "set count")?;
        s.limiting = r.next() != 0.0;
        s.n_pms = int(r.next(), -1.0, MAX_SETS as f64, "set count")?;
        s.t_topo = r.next();
        Ok(s)
    }
}

/// What the relays and trip commands did in one pass of [`Plant::discrete_update`].
#[derive(Clone, Copy, Debug, Default)]
struct Protected {
    /// Something changed (a breaker opened, a converter tripped).
    changed: bool,
    /// A set's breaker was opened.
    tripped: bool,
}

impl Plant {
    /// The discrete updates at time `t` (after a located event, every accepted step and at
    /// every communication point): relays pick up, drop out or operate; trip commands; the
    /// bus topology (connections averaged in, blackout); the standby start; the thruster
    /// start interlock; the quality and extremes trackers' samples. Repeated until nothing
    /// changes (a trip can black the bus out, which starts the standby …), at most eight
    /// passes; a change of the bus topology ends a pass at once, so that the PMS decides on the
    /// new bus.
    #[cfg(test)]
    pub(super) fn discrete_update(&mut self, t: f64, y: &mut StateVec) {
        self.discrete_update_from(t, y, false, false);
    }

    /// [`Plant::discrete_update`]; with `use_kept`, starting from the evaluation kept in the
    /// handoff's slot if it is that of `y` now; with `keep_last` (the solver's accepted points)
    /// the last pass's evaluation is kept for the next `rhs_and_events` (`handoff.rs`: taken
    /// only if nothing it depends on changed, so the same evaluation bit for bit).
    pub(super) fn discrete_update_from(&mut self, t: f64, y: &mut StateVec, use_kept: bool, keep_last: bool) {
        let (mut slot, mut have) = self.lend_slot(use_kept.then_some(&*y));
        let mut tripped_now = false;
        // the discrete state changed here: the located extremes' arcs end at this sample
        let mut cut = false;
        for pass in 0..8 {
            if keep_last {
                // the key of this pass's evaluation, before its discrete consequences
                slot.set_key(self, y);
            }
            if !have {
                slot.evaluate(self, y, true);
            }
            have = false;
            let e = &slot.eval;
            if pass == 0 {
                // The maneuver tracker first, at the state as it arrived (its steering
                // set-point enters no quantity used below).
                cut |= self.track(t, y, &e.out);
            }
            let m = e.meas;
            self.sample_extremes(t, &m, &e.out);
            let p = self.protect(t, &m);
            tripped_now |= p.tripped;
            let mut changed = p.changed;
            if self.topology(t, y) {
                // the PMS's decisions below need the measurement of the new topology
                cut = true;
                continue;
            }
            changed |= self.pms_update(t, tripped_now);
            changed |= self.thruster_interlock(t, &m);
            self.log_limit(t, &m);
            cut |= changed;
            if !changed {
                if keep_last {
                    slot.keep();
                }
                break;
            }
        }
        if cut {
            self.cut_extremes();
        }
        self.handoff.restore(slot);
    }

    /// The relays of the sets and converters and the trip commands, on the measurement `m`.
    fn protect(&mut self, t: f64, m: &super::Meas) -> Protected {
        let prot = self.params.protection;
        let rr = prot.reset_ratio;
        let mut r = Protected::default();
        // relays of the sets on the bus (one aggregate: all sets see the same quantities with
        // the same settings, so an element that operates trips every set on the bus)
        let set_active = prot.enabled && m.sets && m.n_on > 0;
        let els = self.d.set_elements; // a copy: `trip_set` below borrows the plant mutably
        for (i, e) in els.iter().enumerate() {
            let x = protection::quantity(e, &m.relay);
            if protection::update(&mut self.sw.relays[i], e, rr, t, x, set_active) == Action::Operate {
                for k in 0..MAX_SETS {
                    if self.on_bus(k) {
                        self.trip_set(k, e.function, t);
                        r = Protected { changed: true, tripped: true };
                    }
                }
            }
        }
        for k in 0..MAX_SETS {
            if self.inputs.trip_cmd[k] && !self.sw.tripped[k] {
                self.trip_set(k, Function::COMMAND, t);
                r = Protected { changed: true, tripped: true };
            }
        }
        let conv_el = protection::converter_element(&prot);
        for j in 0..N_PROP {
            let active = prot.enabled && !self.sw.conv_tripped[j] && m.live;
            if protection::update(&mut self.sw.conv_relays[j], &conv_el, rr, t, m.i_conv[j], active) == Action::Operate {
                self.sw.conv_tripped[j] = true;
                let code = protection::trip_code(protection::converter_unit(j), Function::CONVERTER_OVER_CURRENT);
                self.sw.trips.record(code, t);
                self.log.push(t, EventKind::Trip { code });
                r.changed = true;
            }
        }
        r
    }

    /// Opens set `k`'s breaker (latched) and records the trip.
    fn trip_set(&mut self, k: usize, f: Function, t: f64) {
        self.sw.tripped[k] = true;
        let code = protection::trip_code(k as i32 + 1, f);
        self.sw.trips.record(code, t);
        self.log.push(t, EventKind::Trip { code });
    }

    /// The bus topology: logs connections and disconnections, averages joining sets into the
    /// aggregate, drops the soft starters out at a blackout. Returns true when the sets on the
    /// bus changed (the pass ends: the PMS decides on the new bus).
    fn topology(&mut self, t: f64, y: &mut StateVec) -> bool {
        let n = self.n_online();
        for k in 0..MAX_SETS {
            let on = self.on_bus(k);
            if self.sw.n_applied >= 0 && on != self.sw.on_prev[k] {
                if on {
                    self.log.push(t, EventKind::Connected { k });
                } else if !self.sw.tripped[k] {
                    self.log.push(t, EventKind::Disconnected { k });
                }
            }
            self.sw.on_prev[k] = on;
        }
        if self.sw.n_applied < 0 {
            self.sw.n_applied = n as i32;
            self.sw.n_pms = n as i32;
            return false;
        }
        if n as i32 == self.sw.n_applied {
            return false;
        }
        // the PMS counts a set joining at once, a set leaving pms.T_detect later
        if n as i32 > self.sw.n_pms {
            self.sw.n_pms = n as i32;
        }
        self.sw.t_topo = t;
        let n_old = self.sw.n_applied as usize;
        if n > n_old {
            self.connect(y, n_old, n);
        }
        if n == 0 && !self.params.grid.external {
            // blackout: the soft starters' contactors drop out
            self.log.push(t, EventKind::Blackout);
            for h in 0..N_THR {
                y[layout::GAMMA_TH + h] = 0.0;
                self.sw.thr_permit[h] = false;
            }
        }
        self.sw.n_applied = n as i32;
        true
    }

    /// Sets joining the bus: the aggregate becomes the mean of the `n_old` sets it stood for
    /// and `n_new − n_old` sets at their synchronised no-load state (at the bus speed, or at
    /// the set-points when the bus was dead). The total engine torque, field and excitation
    /// are conserved, so a connection is no disturbance of its own.
    fn connect(&self, y: &mut StateVec, n_old: usize, n_new: usize) {
        let mut x0 = self.d.set_noload;
        if n_old > 0 {
            x0.omega_d = y[layout::GEN];
        }
        let x0 = x0.to_array();
        let w = n_old as f64 / n_new as f64;
        for i in 0..genset::N {
            y[layout::GEN + i] = w * y[layout::GEN + i] + (1.0 - w) * x0[i];
        }
    }

    /// The PMS: learns of a set's loss `pms.T_detect` late, connects the standby set at the
    /// end of its start-up delay, starts it after a trip (`tripped_now`) or for a blocked
    /// thruster start. Returns true when something changed.
    fn pms_update(&mut self, t: f64, tripped_now: bool) -> bool {
        let pp = self.params.pms;
        let n = self.n_online();
        let mut changed = false;
        if self.sw.n_pms != n as i32 && t - self.sw.t_topo >= pp.t_detect_s {
            self.sw.n_pms = n as i32;
            changed = true;
        }
        if self.sw.standby.starting && self.sw.standby.g(&pp, t) >= 0.0 {
            let k = self.sw.standby.set;
            self.sw.standby.starting = false;
            if !self.sw.tripped[k] && !self.on_bus(k) {
                self.sw.pms_on[k] = true;
                changed = true;
            }
        }
        let blocked = self.sw.thr_blocked.iter().any(|&b| b);
        if pp.enabled && pp.auto_start && !self.params.grid.external && !self.sw.standby.starting && (tripped_now || blocked) {
            if let Some(k) = (0..MAX_SETS).find(|&k| !self.on_bus(k) && !self.sw.tripped[k]) {
                self.sw.standby = pms::Standby { starting: true, set: k, t_start: t };
                self.log.push(t, EventKind::StandbyStart { k });
                changed = true;
            }
        }
        changed
    }

    /// The thruster start interlock on the measurement `m`: a start request is released when
    /// the spare power covers its need, else blocked. Returns true when something changed.
    fn thruster_interlock(&mut self, t: f64, m: &super::Meas) -> bool {
        let pp = self.params.pms;
        let mut changed = false;
        for h in 0..N_THR {
            if !self.d.thr_present[h] {
                continue;
            }
            let requested = self.thr_requested(h); // NaN: not requested
            if !requested {
                self.sw.thr_permit[h] = false;
                self.sw.thr_blocked[h] = false;
                continue;
            }
            if self.sw.thr_permit[h] {
                continue;
            }
            let need = pms::start_power_needed(&pp, self.d.thr_motor[h].p_rated_w);
            let spare = m.available_w - m.load_w;
            let rule = if self.params.grid.external { pms::Params { enabled: false, ..pp } } else { pp };
            if pms::start_permitted(&rule, m.live, spare, need) {
                self.sw.thr_permit[h] = true;
                if self.sw.thr_blocked[h] {
                    self.sw.thr_blocked[h] = false;
                    self.log.push(t, EventKind::StartReleased { h });
                }
                changed = true;
            } else if m.live && !self.sw.thr_blocked[h] {
                self.sw.thr_blocked[h] = true;
                self.log.push(t, EventKind::StartBlocked { h, spare_w: spare, need_w: need });
                changed = true;
            }
        }
        changed
    }

    /// Logs the PMS's power limit coming on or going off.
    fn log_limit(&mut self, t: f64, m: &super::Meas) {
        let limiting = m.excess > 0.0;
        if limiting != self.sw.limiting {
            self.sw.limiting = limiting;
            self.log.push(t, if limiting { EventKind::LimitOn { load_w: m.load_w, available_w: m.available_w } } else { EventKind::LimitOff });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn serialization_fills_its_own_length_and_round_trips() {
        let mut s = Switchgear::default();
        s.tripped[1] = true;
        s.relays[N_SET_ELEMENTS - 1] = Relay { picked: true, t_pick: 3.5 };
        s.conv_relays[N_PROP - 1] = Relay { picked: true, t_pick: 7.25 };
        s.trips = Trips { n: 2, first_code: 205, first_time: 1.5, last_code: 1111, last_time: 9.0 };
        s.thr_blocked[N_THR - 1] = true;
        s.t_topo = 42.0;
        let mut a = [f64::NAN; Switchgear::N + 1];
        assert_eq!(s.write(&mut Writer { a: &mut a, i: 0 }), Switchgear::N);
        assert!(a[..Switchgear::N].iter().all(|v| v.is_finite()) && a[Switchgear::N].is_nan());
        assert_eq!(Switchgear::from_array(&s.to_array()).unwrap(), s);
    }
}
