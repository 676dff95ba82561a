//! The event functions of the plant ([`System::events`](crate::solver::System::events)), in
//! the order of the constants below: relays' pick-up (`g ≥ 0` picked up) and timers (`g ≥ 0`
//! operates), the standby start-up delay, the PMS learning of a lost set, the spare power
//! reaching a blocked thruster start's need, the quality-of-supply bands, the maneuver tracker.

use super::{layout, Meas, Plant, StateVec, N_PROP, N_SET_ELEMENTS, N_THR};
use crate::model::maneuver;
use crate::model::electrical::{pms, protection, quality};
use crate::model::hydro::thruster;

/// Pick-up of each element of the sets' relay (the rows of `relays::SET_RELAYS`).
pub const PICKUP: usize = 0;
/// Timer (operate) of each element of the sets' relay.
pub const TIMER: usize = PICKUP + N_SET_ELEMENTS;
/// Pick-up of each converter's over-current element.
pub const CONV_PICKUP: usize = TIMER + N_SET_ELEMENTS;
/// Timer of each converter's over-current element.
pub const CONV_TIMER: usize = CONV_PICKUP + N_PROP;
/// Start-up delay of the standby set.
pub const STANDBY: usize = CONV_TIMER + N_PROP;
/// The PMS learning of a set that left the bus (`pms.T_detect` after it).
pub const PMS_DETECT: usize = STANDBY + 1;
/// Spare power reaching a blocked thruster start's need, per thruster.
pub const THR_START: usize = PMS_DETECT + 1;
/// Frequency leaving / re-entering its recovery band.
pub const F_BAND: usize = THR_START + N_THR;
/// Voltage leaving / re-entering its recovery band.
pub const U_BAND: usize = F_BAND + 1;
/// The thrusters' pitch interlock switching (`thruster::ready_g`), per thruster.
pub const THR_READY: usize = U_BAND + 1;
/// The maneuver tracker's functions (`maneuver::Tracker::events`).
pub const MANEUVER: usize = THR_READY + N_THR;
/// Number of event functions.
pub const N: usize = MANEUVER + maneuver::N_EVENTS;

impl Plant {
    /// The event functions at time `t` and state `y` from the measured quantities `m` of one
    /// evaluation of `y`.
    pub(super) fn events_of(&self, t: f64, y: &StateVec, m: &Meas, g: &mut [f64]) {
        self.events_but_maneuver(t, y, m, &mut g[..MANEUVER]);
        self.maneuver_events(t, y, &mut g[MANEUVER..]);
    }

    /// The maneuver tracker's event functions (`g[MANEUVER..]` of [`Plant::events_of`]): they
    /// depend on the tracker's state, which every accepted point updates.
    pub(super) fn maneuver_events(&self, t: f64, y: &StateVec, g: &mut [f64]) {
        g.copy_from_slice(&self.tracker.events(&self.params.maneuver, &self.track_point(t, y)));
    }

    /// The event functions before `MANEUVER` (`g` of that length): a function of `t`, of the
    /// evaluation's key (`handoff::Key`: the state, inputs, switchgear, pitch interlock) through
    /// `m` and the switchgear, and of the quality tracker's `f_out` only.
    pub(super) fn events_but_maneuver(&self, t: f64, y: &StateVec, m: &Meas, g: &mut [f64]) {
        let prot = &self.params.protection;
        let rr = prot.reset_ratio;
        let set_active = prot.enabled && m.sets && m.n_on > 0;
        for (i, e) in self.d.set_elements.iter().enumerate() {
            let r = &self.sw.relays[i];
            g[PICKUP + i] = if set_active { protection::pickup_g(e, rr, r.picked, protection::quantity(e, &m.relay)) } else { -1.0 };
            g[TIMER + i] = protection::timer_g(r, e.delay_s, t);
        }
        let ce = protection::converter_element(prot);
        for j in 0..N_PROP {
            let r = &self.sw.conv_relays[j];
            let active = prot.enabled && !self.sw.conv_tripped[j] && m.live;
            g[CONV_PICKUP + j] = if active { protection::pickup_g(&ce, rr, r.picked, m.i_conv[j]) } else { -1.0 };
            g[CONV_TIMER + j] = protection::timer_g(r, ce.delay_s, t);
        }
        let pp = &self.params.pms;
        g[STANDBY] = self.sw.standby.g(pp, t);
        let n_on = self.n_online() as i32;
        g[PMS_DETECT] = if self.sw.n_pms >= 0 && self.sw.n_pms != n_on { t - self.sw.t_topo - pp.t_detect_s } else { -1.0 };
        for h in 0..N_THR {
            let waiting = self.sw.thr_blocked[h] && !self.sw.thr_permit[h] && m.live && pp.enabled;
            let need = pms::start_power_needed(pp, self.d.thr_motor[h].p_rated_w);
            g[THR_START + h] = if waiting { m.available_w - m.load_w - need } else { -1.0 };
        }
        let (gf, gu) = quality::band_g(&self.params.quality, &self.sample(t, m), self.quality.f_out);
        g[F_BAND] = gf;
        g[U_BAND] = gu;
        for h in 0..N_THR {
            g[THR_READY + h] = if self.d.thr_present[h] {
                thruster::ready_g(&self.d.thr[h], y[layout::OMEGA_TH + h], y[layout::GAMMA_TH + h], self.thr_ready[h])
            } else {
                -1.0
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::electrical::protection::{decode, SET_RELAYS};
    use crate::model::{layout, Params};
    use crate::solver::System;

    /// The event functions of the sets' relay follow the table: the speed of the sets (the bus
    /// frequency) pulled below the under-frequency setting picks up exactly that row's block,
    /// its timer runs out at the row's delay and the trip carries the row's code and name.
    #[test]
    fn the_relay_table_drives_events_timers_and_trip_codes() {
        let mut plant = Plant::new(Params::default()).unwrap();
        assert_eq!(plant.n_events(), N, "one pick-up and one timer per row, then the rest");
        assert_eq!(CONV_PICKUP, 2 * SET_RELAYS.len());
        let mut y = plant.initial_state().unwrap();
        let i_uf = SET_RELAYS.iter().position(|r| r.name == "under-frequency f<").unwrap();
        let row = &SET_RELAYS[i_uf];
        let delay = (row.delay.1)(&plant.params.protection);
        y[layout::GEN] = 0.85; // 42.5 Hz, below the 0.90 setting
        let mut g = [0.0; N];
        plant.events(0.0, &y, &mut g);
        let picked: Vec<usize> = (0..SET_RELAYS.len()).filter(|&i| g[PICKUP + i] >= 0.0).collect();
        assert_eq!(picked, vec![i_uf], "only the under-frequency row picks up: {:?}", &g[..CONV_PICKUP]);
        plant.discrete_update(1.0, &mut y);
        assert!(plant.sw.relays[i_uf].picked);
        plant.events(1.0 + 0.5 * delay, &y, &mut g);
        assert!((g[TIMER + i_uf] + 0.5 * delay).abs() < 1e-12, "timer g = t − t_p − delay");
        plant.discrete_update(1.0 + delay, &mut y);
        let trips = plant.sw.trips;
        assert_eq!(trips.first_time, 1.0 + delay);
        let (unit, f) = decode(trips.first_code).unwrap();
        assert_eq!((unit, f.number(), f.name()), (1, row.number, row.name));
    }
}
