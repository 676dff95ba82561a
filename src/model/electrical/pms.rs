//! Power management (docs/model.md §15): available power, the heavy-consumer (thruster) start
//! interlock, the fast load reduction of the propulsion, and the automatic start of a standby
//! generator set. Plain per-unit code, no FMI; the plant (`plant/switchgear.rs`) applies the decisions.
//!
//! * **Available power** `P_av = P_limit · n_on · P_r` (W): the rated power of the sets on
//!   the bus times the share the PMS lets them carry; **spare power** `P_av − P_load`.
//! * **Load limit of the propulsion** (blackout prevention; "fast load reduction"): the PMS
//!   sends the propulsion converters a power-limit command. It is written as the excess of
//!   the plant's load over the hold level, in units of a band of the online capacity,
//!   [`excess`] `x = (P_load − (P_limit − band) · n_on P_r) / (band · n_on P_r)`: for
//!   `0 < x < 1` the converters hold their frequency ramp (the load stays below
//!   `P_limit · n_on P_r`), for `x > 1` they back off at their ramp rate, and for `x > 1.5`
//!   (the load more than half a band above the limit: a set has tripped or the sets are
//!   overloaded) at the fast rate `fast_rate` (`motor::alpha_rate_pms`). A drive's torque
//!   limit acts within milliseconds; the fast back-off of the converter frequency (1 pu/s by
//!   default, a hundred times the slip of a loaded motor per second) brings the load back
//!   within the band in a few tens of milliseconds and then follows the decelerating shafts.
//!   Thrusters and the hotel load are not shed: they have priority, the propulsion gives way.
//!   The PMS learns of a set leaving the bus `T_detect` after its breaker opened (scan and
//!   signalling time of the fast load-reduction signal); until then it limits to the capacity
//!   it knew. A set joining the bus counts at once.
//! * **Heavy-consumer start interlock**: a thruster's soft starter is held at 0 while its
//!   start is requested and the spare power is below the thruster's rated power times
//!   `(1 + start_margin)`; the start goes ahead as soon as it is not ([`start_permitted`]).
//! * **Standby start** (`auto_start`): when a set trips, the bus blacks out, or a thruster
//!   start is blocked, the PMS starts the next standby set (not on the bus, not tripped); it
//!   connects after `start_delay` (start, run-up, synchronising). Load-dependent starting is
//!   not modelled.

use crate::model::error::ModelError;

/// Settings of the power management.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Power management in service. Default true.
    pub enabled: bool,
    /// Automatic start of a standby set. Default true.
    pub auto_start: bool,
    /// Start-up delay of a standby set, from the start command to the breaker closing (s).
    /// Default 30 s (SOLAS II-1/41 and the class rules require a standby set to start and
    /// connect automatically within 45 s of a blackout; 20–40 s is usual).
    pub start_delay_s: f64,
    /// Share of the rated power of the sets on the bus that the PMS lets them carry (1).
    /// Default 1.0.
    pub p_limit: f64,
    /// Width of the limit's band as a share of the online capacity (1). Default 0.05.
    pub band: f64,
    /// Rate of the fast back-off of the converter frequency (per unit of rated frequency per
    /// second). Default 1.0 /s.
    pub fast_rate_per_s: f64,
    /// A thruster start needs spare power of its rated power times (1 + start_margin).
    /// Default 0.1.
    pub start_margin: f64,
    /// Time from a set's breaker opening to the PMS's power limit acting on it (s): the PMS's
    /// scan and the signalling of the fast load-reduction command to the drives. Default
    /// 0.1 s (PMS controllers scan at 10–100 ms; hard-wired load-reduction signals act within
    /// 100–200 ms).
    pub t_detect_s: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            enabled: true,
            auto_start: true,
            start_delay_s: 30.0,
            p_limit: 1.0,
            band: 0.05,
            fast_rate_per_s: 1.0,
            start_margin: 0.1,
            t_detect_s: 0.1,
        }
    }
}

impl Params {
    /// Checks the settings.
    pub fn validate(&self) -> Result<(), ModelError> {
        let check = |name: &'static str, v: f64, ok: bool, reason: &'static str| {
            if ok && v.is_finite() {
                Ok(())
            } else {
                Err(ModelError::BadParameter { name, value: v, reason })
            }
        };
        check("pms.start_delay", self.start_delay_s, self.start_delay_s >= 0.0, "must be finite and >= 0")?;
        check("pms.P_limit", self.p_limit, self.p_limit > 0.0, "must be finite and > 0")?;
        check("pms.band", self.band, self.band > 0.0 && self.band < self.p_limit, "must be in (0, pms.P_limit)")?;
        check("pms.fast_rate", self.fast_rate_per_s, self.fast_rate_per_s > 0.0, "must be finite and > 0")?;
        check("pms.start_margin", self.start_margin, self.start_margin >= 0.0, "must be finite and >= 0")?;
        check("pms.T_detect", self.t_detect_s, self.t_detect_s >= 0.0, "must be finite and >= 0")?;
        Ok(())
    }
}

/// Available power `P_limit · n_on · P_r` (W) with `p_set_w` = a set's rated power P_r (W).
pub fn available_power(p: &Params, n_on: usize, p_set_w: f64) -> f64 {
    p.p_limit * n_on as f64 * p_set_w
}

/// The PMS's power-limit command as the excess `x` of the load `load_w` (W) over the hold
/// level, in bands of the online capacity (module doc); `-1` when there is nothing to limit
/// (PMS off, or no set on the bus).
pub fn excess(p: &Params, load_w: f64, n_on: usize, p_set_w: f64) -> f64 {
    if !p.enabled || n_on == 0 {
        return -1.0;
    }
    let cap = n_on as f64 * p_set_w;
    let x = (load_w - (p.p_limit - p.band) * cap) / (p.band * cap);
    if x.is_nan() {
        -1.0
    } else {
        x
    }
}

/// Spare power a thruster start needs (W): its rated power times (1 + start_margin).
pub fn start_power_needed(p: &Params, p_thruster_w: f64) -> f64 {
    p_thruster_w * (1.0 + p.start_margin)
}

/// May a requested thruster start go ahead? With the PMS in service only if the bus is
/// live and the spare power covers [`start_power_needed`]; without it whenever the bus is
/// live.
pub fn start_permitted(p: &Params, live: bool, spare_w: f64, need_w: f64) -> bool {
    live && (!p.enabled || spare_w >= need_w)
}

/// A standby start in progress.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Standby {
    /// A start is in progress.
    pub starting: bool,
    /// The set being started (0-based).
    pub set: usize,
    /// When the start command was given (s).
    pub t_start: f64,
}

impl Standby {
    /// The event function of the start-up delay: `t − t_start − delay` while starting
    /// (its zero is the breaker closing), −1 otherwise.
    pub fn g(&self, p: &Params, t: f64) -> f64 {
        if self.starting {
            t - self.t_start - p.start_delay_s
        } else {
            -1.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn available_and_excess_by_hand() {
        let p = Params::default();
        // one 1950 kW set, limit 1.0, band 5 %: hold from 1852.5 kW, back-off above 1950 kW,
        // fast above 1998.75 kW (x = 1.5)
        assert_eq!(available_power(&p, 1, 1950e3), 1950e3);
        assert!((excess(&p, 1852.5e3, 1, 1950e3) - 0.0).abs() < 1e-12);
        assert!((excess(&p, 1950e3, 1, 1950e3) - 1.0).abs() < 1e-12);
        assert!((excess(&p, 2047.5e3, 1, 1950e3) - 2.0).abs() < 1e-12);
        // two sets: the paper's maneuver load (~1 MW) is far below
        assert!(excess(&p, 1.0e6, 2, 1950e3) < -10.0);
        assert_eq!(excess(&p, 3.0e6, 0, 1950e3), -1.0);
        assert_eq!(excess(&Params { enabled: false, ..p }, 3.0e6, 1, 1950e3), -1.0);
        assert_eq!(excess(&p, f64::NAN, 1, 1950e3), -1.0);
    }

    #[test]
    fn start_interlock() {
        let p = Params::default();
        let need = start_power_needed(&p, 486e3);
        assert!((need - 534.6e3).abs() < 1e-6);
        assert!(start_permitted(&p, true, 600e3, need));
        assert!(!start_permitted(&p, true, 500e3, need));
        assert!(!start_permitted(&p, false, 5e6, need), "no start on a dead bus");
        assert!(start_permitted(&Params { enabled: false, ..p }, true, -1e6, need));
    }

    #[test]
    fn standby_timer() {
        let p = Params::default();
        let s = Standby { starting: true, set: 1, t_start: 60.0 };
        assert_eq!(s.g(&p, 90.0), 0.0);
        assert!(s.g(&p, 89.0) < 0.0);
        assert_eq!(Standby::default().g(&p, 1e6), -1.0);
        assert!(Params { band: 1.5, ..p }.validate().is_err());
        assert!(Params::default().validate().is_ok());
    }
}
