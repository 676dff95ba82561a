//! Protection of the generator sets and the propulsion converters (docs/model.md §15): definite-time
//! relays with their settings, the trip codes, the record of trips and the plant's event log.
//!
//! Plain per-unit code, no FMI. Every relay is a **definite-time element**: it *picks up*
//! when its measured quantity crosses the setting (over-elements: `x ≥ s`, under-elements:
//! `x ≤ s`), *drops out* when the quantity returns past the reset level (a reset ratio of
//! 0.98 of the setting, the usual hysteresis of a numerical relay), and *operates* (opens its
//! breaker) when it has stayed picked up for its delay. Both thresholds are event functions
//! of the integrator ([`pickup_g`], [`timer_g`]): the solver locates the pick-up instant
//! t_p and the operate instant t_p + delay inside its step (bisection, `solver/rkm.rs`), so a
//! trip time does not depend on the communication step. The timer is written through the
//! pick-up instant (`g = t − t_p − delay`), which is the timer state `dτ/dt = 1` of a relay
//! integrated exactly; it needs no extra continuous state.
//!
//! Per-unit quantities the relays of a set see (identical sets share the load equally, so every
//! set on the bus sees the same): current on the generator's rated current, active power on
//! the set's rated power P_r (the engine's rated power P_D: the generator's kVA rating is
//! guarded by the over-current stages), frequency on the rated frequency, voltage on the rated
//! voltage, rack on the engine's rated torque. The converter relays see their motor's current
//! on its rated current.
//!
//! Default settings (class-typical; sources in the field comments):
//! * ABS Rules for Building and Classing Marine Vessels, Pt 4 Ch 8 Sec 2, 9.11 "Protection of
//!   generators": long-time delay over-current "not exceeding 15 % above the full-load
//!   rating"; short-time delay trips for short circuit, coordinated with the feeders; reverse
//!   power "in the range 8 % to 15 % of the rated power" for diesel engines.
//! * DEIF PPM-300 designer's handbook (a marine power-management controller), default
//!   parameters: overload 110 % of nominal power; reverse power 8 % for 5 s.
//! * Typical marine generator relay ranges (I> 0.7–2 I_n with 1–10 s, I>> 2–10 I_n with
//!   0.1–1 s); under/over-frequency, under/over-voltage with delays that ride through the
//!   transients the class rules allow (frequency ±10 % recovering in 5 s, voltage −15 %/+20 %
//!   recovering in 1.5 s).

use crate::model::error::ModelError;
pub use super::relays::{
    converter_element, converter_unit, decode, pickup_g, quantity, reset_level, set_elements, timer_g, trip_code, unit_name, update,
    Action, Element, Function, Measured, Quantity, Relay, SetRelay, N_SET_ELEMENTS, SET_RELAYS,
};
pub use super::relay_settings::{Params, RACK_PICKUP_MARGIN};

impl Params {
    /// Checks the settings: positive finite pick-ups and non-negative finite delays,
    /// under-settings below 1 and over-settings above 1, the reset ratio in (0.5, 1].
    pub fn validate(&self) -> Result<(), ModelError> {
        super::relays::validate_settings(self, [("protection.conv_I_pu", self.conv_i_pu), ("protection.conv_delay", self.conv_delay_s)])?;
        if !(self.reset_ratio > 0.5 && self.reset_ratio <= 1.0) {
            return Err(ModelError::BadParameter { name: "protection.reset_ratio", value: self.reset_ratio, reason: "must be in (0.5, 1]" });
        }
        Ok(())
    }
}

/// The record of trips since the start of the run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Trips {
    /// Number of trips.
    pub n: i32,
    /// First trip code (0 = none).
    pub first_code: i32,
    /// First trip time (s).
    pub first_time: f64,
    /// Latest trip code (0 = none).
    pub last_code: i32,
    /// Latest trip time (s).
    pub last_time: f64,
}

impl Trips {
    /// Records a trip.
    pub fn record(&mut self, code: i32, t: f64) {
        if self.n == 0 {
            self.first_code = code;
            self.first_time = t;
        }
        self.n += 1;
        self.last_code = code;
        self.last_time = t;
    }

    /// The record as outputs (times −1 while there is no trip).
    pub fn outputs(&self) -> crate::model::io::ProtectionOut {
        let any = self.n > 0;
        crate::model::io::ProtectionOut {
            tripped: any,
            n_trips: self.n,
            first_code: self.first_code,
            first_time: if any { self.first_time } else { -1.0 },
            last_code: self.last_code,
            last_time: if any { self.last_time } else { -1.0 },
        }
    }
}

// ---------------------------------------------------------------------------------------
// The plant's event log: a small fixed-size queue that the FMI layer drains after every
// communication step and writes to its logger.

/// What happened.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EventKind {
    /// A unit's breaker was opened: trip code (100 · unit + function).
    Trip { code: i32 },
    /// A thruster start is blocked for want of spare power (`h` = 0 bow, 1 stern), with the
    /// spare and the needed power (W).
    StartBlocked { h: usize, spare_w: f64, need_w: f64 },
    /// A blocked thruster start goes ahead.
    StartReleased { h: usize },
    /// The PMS starts standby set `k` (0-based); it connects after the start-up delay.
    StandbyStart { k: usize },
    /// Set `k` (0-based) was connected to the bus (by the PMS or the operator's `n_online`).
    Connected { k: usize },
    /// Set `k` (0-based) was disconnected by the operator (`n_online` lowered).
    Disconnected { k: usize },
    /// No set is left on the bus.
    Blackout,
    /// The PMS's power limit starts acting on the propulsion (load P (W), available P (W)).
    LimitOn { load_w: f64, available_w: f64 },
    /// The PMS's power limit stops acting.
    LimitOff,
}

/// One event with its time (s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventRecord {
    /// Time (s).
    pub t: f64,
    /// What happened.
    pub kind: EventKind,
}

impl std::fmt::Display for EventRecord {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let thr = |h: usize| if h == 0 { "bow thruster" } else { "stern thruster" };
        write!(f, "t = {:.6} s: ", self.t)?;
        match self.kind {
            EventKind::Trip { code } => match decode(code) {
                Some((unit, func)) => write!(f, "trip {code}: {} opened by {}", unit_name(unit), func.name()),
                None => write!(f, "trip {code}"),
            },
            EventKind::StartBlocked { h, spare_w, need_w } => write!(
                f,
                "{} start blocked by the power management: spare power {:.0} kW < {:.0} kW needed",
                thr(h),
                spare_w / 1e3,
                need_w / 1e3
            ),
            EventKind::StartReleased { h } => write!(f, "{} start released: spare power sufficient", thr(h)),
            EventKind::StandbyStart { k } => write!(f, "power management starts standby generator set {}", k + 1),
            EventKind::Connected { k } => write!(f, "generator set {} connected to the bus", k + 1),
            EventKind::Disconnected { k } => write!(f, "generator set {} disconnected (plant.n_online)", k + 1),
            EventKind::Blackout => write!(f, "blackout: no generator set on the bus"),
            EventKind::LimitOn { load_w, available_w } => write!(
                f,
                "power management limits the propulsion: load {:.0} kW, available {:.0} kW",
                load_w / 1e3,
                available_w / 1e3
            ),
            EventKind::LimitOff => write!(f, "power management: propulsion limit released"),
        }
    }
}

/// Capacity of the event log between two drains.
pub const EVENT_LOG_CAPACITY: usize = 32;

/// A fixed-size queue of event records (no allocation in the model path).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventLog {
    records: [EventRecord; EVENT_LOG_CAPACITY],
    len: usize,
    /// Records dropped because the queue was full.
    pub lost: u32,
}

impl Default for EventLog {
    fn default() -> Self {
        EventLog { records: [EventRecord { t: 0.0, kind: EventKind::Blackout }; EVENT_LOG_CAPACITY], len: 0, lost: 0 }
    }
}

impl EventLog {
    /// Appends a record (counts it as lost when full).
    pub fn push(&mut self, t: f64, kind: EventKind) {
        if self.len < EVENT_LOG_CAPACITY {
            self.records[self.len] = EventRecord { t, kind };
            self.len += 1;
        } else {
            self.lost += 1;
        }
    }

    /// The records in order.
    pub fn records(&self) -> &[EventRecord] {
        &self.records[..self.len]
    }

    /// Number of records.
    pub fn len(&self) -> usize {
        self.len
    }

    /// No records?
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trips_record_first_and_last() {
        let mut t = Trips::default();
        assert_eq!(t.outputs().first_time, -1.0);
        assert!(!t.outputs().tripped);
        t.record(210, 100.0);
        t.record(105, 104.5);
        let o = t.outputs();
        assert!(o.tripped);
        assert_eq!((o.n_trips, o.first_code, o.first_time, o.last_code, o.last_time), (2, 210, 100.0, 105, 104.5));
    }

    #[test]
    fn event_log_is_bounded() {
        let mut log = EventLog::default();
        for i in 0..(EVENT_LOG_CAPACITY + 3) {
            log.push(i as f64, EventKind::Blackout);
        }
        assert_eq!(log.len(), EVENT_LOG_CAPACITY);
        assert_eq!(log.lost, 3);
        let r = EventRecord { t: 101.25, kind: EventKind::Trip { code: 205 } };
        assert_eq!(r.to_string(), "t = 101.250000 s: trip 205: generator set 2 opened by under-frequency f<");
    }

    #[test]
    fn validate_rejects_bad_settings() {
        assert!(Params::default().validate().is_ok());
        assert!(Params { f_under_pu: 1.0, ..Params::default() }.validate().is_err());
        assert!(Params { u_over_pu: 0.9, ..Params::default() }.validate().is_err());
        assert!(Params { i1_delay_s: -1.0, ..Params::default() }.validate().is_err());
        assert!(Params { i2_pu: f64::NAN, ..Params::default() }.validate().is_err());
        assert!(Params { reset_ratio: 1.01, ..Params::default() }.validate().is_err());
    }
}
