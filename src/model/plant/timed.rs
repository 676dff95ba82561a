//! Two questions a host integrator asks of the plant between its own steps (docs/model.md
//! §16d): has the switching changed, and when does the next timer run out?
//!
//! * [`Plant::switching`]: the part of the discrete state that changes only at events — the
//!   pitch interlocks and the switchgear (breakers, relays and their pick-up instants, trips,
//!   PMS, thruster start interlocks, the standby start) — as numbers; two equal values mean no
//!   switching in between. The trackers (maneuver, quality, extremes, energies) are left out:
//!   they take a sample at every accepted point.
//! * [`Plant::next_timer`]: the earliest instant after `t` at which one of the timed event
//!   functions of `events.rs` (a relay's operate time, a converter relay's, the standby set's
//!   start-up delay, the PMS learning of a lost set) reaches 0: the first double at which the
//!   discrete update's own test (`g ≥ 0`) holds, so an update made there operates.

use super::{events, Plant, Switchgear, N_THR};
use crate::model::electrical::protection;

/// Length of [`Plant::switching`].
pub const N_SWITCHING: usize = N_THR + Switchgear::N;

/// The first double `≥ t0` at which `reached(t)` holds, starting from the rounded sum `t0`
/// (at most a few units in the last place later); `None` if it never does within 16 of them.
fn first_reached(t0: f64, reached: impl Fn(f64) -> bool) -> Option<f64> {
    let mut t = t0;
    for _ in 0..16 {
        if reached(t) {
            return Some(t);
        }
        t = t.next_up();
    }
    None
}

impl Plant {
    /// The pitch interlocks and the switchgear as numbers (see the module documentation).
    pub fn switching(&self) -> [f64; N_SWITCHING] {
        let mut s = [0.0; N_SWITCHING];
        for (x, &r) in s.iter_mut().zip(&self.thr_ready) {
            *x = if r { 1.0 } else { 0.0 };
        }
        s[N_THR..].copy_from_slice(&self.sw.to_array());
        s
    }

    /// The earliest instant `> t` at which a timed event function reaches 0 (see the module
    /// documentation), if one is running.
    pub fn next_timer(&self, t: f64) -> Option<f64> {
        let mut next: Option<f64> = None;
        let mut take = |c: Option<f64>| {
            if let Some(c) = c.filter(|&c| c > t) {
                next = Some(next.map_or(c, |n: f64| n.min(c)));
            }
        };
        for (i, e) in self.d.set_elements.iter().enumerate() {
            let r = self.sw.relays[i];
            if r.picked {
                take(first_reached(r.t_pick + e.delay_s, |x| protection::timer_g(&r, e.delay_s, x) >= 0.0));
            }
        }
        let ce = protection::converter_element(&self.params.protection);
        for r in self.sw.conv_relays.iter().filter(|r| r.picked) {
            take(first_reached(r.t_pick + ce.delay_s, |x| protection::timer_g(r, ce.delay_s, x) >= 0.0));
        }
        let pp = &self.params.pms;
        let sb = self.sw.standby;
        if sb.starting {
            take(first_reached(sb.t_start + pp.start_delay_s, |x| sb.g(pp, x) >= 0.0));
        }
        let n_on = self.n_online() as i32;
        if self.sw.n_pms >= 0 && self.sw.n_pms != n_on {
            let t_topo = self.sw.t_topo;
            take(first_reached(t_topo + pp.t_detect_s, |x| x - t_topo >= pp.t_detect_s && x - t_topo - pp.t_detect_s >= 0.0));
        }
        next
    }

    /// Is event function `i` (of `events.rs`) one of the timed ones [`Plant::next_timer`]
    /// reports (a function of the time only while it runs)?
    pub fn is_timer(i: usize) -> bool {
        use events::*;
        (TIMER..CONV_PICKUP).contains(&i) || (CONV_TIMER..STANDBY + 1).contains(&i) || i == PMS_DETECT
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::electrical::protection::SET_RELAYS;
    use crate::model::{layout, Params};
    use crate::solver::System;

    /// A picked-up under-frequency element's timer: `next_timer` is where its event function
    /// first reaches 0, and the discrete update made there trips the sets; nothing runs before
    /// the pick-up; the switching changes with the pick-up and with the trip.
    #[test]
    fn the_next_timer_is_where_the_relay_operates() {
        let mut plant = Plant::new(Params::default()).unwrap();
        let mut y = plant.initial_state().unwrap();
        plant.discrete_update(0.0, &mut y);
        assert_eq!(plant.next_timer(0.0), None, "nothing picked up at the start");
        let s0 = plant.switching();
        let i_uf = SET_RELAYS.iter().position(|r| r.name == "under-frequency f<").unwrap();
        let delay = (SET_RELAYS[i_uf].delay.1)(&plant.params.protection);
        y[layout::GEN] = 0.85;
        let t_p = 1.3;
        plant.discrete_update(t_p, &mut y);
        assert_ne!(plant.switching(), s0, "the pick-up is a switching");
        let te = plant.next_timer(t_p).expect("the timer runs");
        assert!((te - (t_p + delay)).abs() <= 4.0 * f64::EPSILON * te, "{te} vs {}", t_p + delay);
        let mut g = [0.0; events::N];
        plant.events(te, &y, &mut g);
        assert!(g[events::TIMER + i_uf] >= 0.0 && Plant::is_timer(events::TIMER + i_uf));
        plant.events(te.next_down(), &y, &mut g);
        assert!(g[events::TIMER + i_uf] < 0.0, "the first double at which it holds");
        let s1 = plant.switching();
        plant.discrete_update(te, &mut y);
        assert_eq!(plant.sw.trips.first_time, te, "the update at next_timer trips");
        assert_ne!(plant.switching(), s1);
        assert!(!Plant::is_timer(events::PICKUP) && !Plant::is_timer(events::F_BAND));
    }
}
