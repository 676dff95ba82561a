//! An evaluation handed on to the next user at the same point, instead of repeating it.
//!
//! At every accepted point the solver evaluates the event functions
//! ([`System::events`](crate::solver::System::events)), calls `on_accepted`, whose discrete
//! update evaluates the plant there again, and then (from the next step's start, possibly in
//! the next communication step) `rhs_and_events` evaluates it a third time. An evaluation
//! (`Plant::evaluate`) is a function of the state, the held inputs, the pitch interlock, the
//! switchgear and the steering set-points (the parameters and derived quantities are fixed
//! for a plant; `t` enters only the event functions, `events_of`, computed afresh but for
//! the handoff below). So `events` keeps its evaluation for the discrete update, and the discrete update
//! its last one for `rhs_and_events`, each with that [`Key`]; a user takes it (once) only when
//! the plant's key is the same bit for bit, so the results are bit-identical, and evaluates
//! afresh otherwise (a trip, a relay's timer, a new input, another state).
//!
//! The event functions before `events::MANEUVER` that `events` computed go along with its
//! evaluation ([`Slot::keep_events`]): besides the key they depend only on `t` and the quality
//! tracker's `f_out` (`Plant::events_but_maneuver`), so `rhs_and_events` takes them when its
//! evaluation is the kept one and both are the same bit for bit; any evaluation into the slot
//! forgets them ([`Slot::evaluate`]).

use super::switchgear::Switchgear;
use super::{events, Eval, Inputs, Plant, StateVec, N_PROP, N_THR};
use crate::model::electrical::pms::Standby;
use crate::model::electrical::protection::{Relay, Trips};
use std::cell::Cell;

/// Everything of the plant an evaluation depends on besides its fixed parameters.
#[derive(Clone, Copy, Default)]
pub(super) struct Key {
    y: StateVec,
    inputs: Inputs,
    thr_ready: [bool; N_THR],
    sw: Switchgear,
    /// The rudder's and the pods' set-points (they follow the maneuver tracker).
    steer: [f64; 1 + N_PROP],
}

/// `a` and `b` the same bit for bit (one pass without a branch per component).
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b.iter()).fold(0u64, |acc, (x, y)| acc | (x.to_bits() ^ y.to_bits())) == 0
}

/// `a == b` by the derived equalities (f64 fields by `==`: a NaN never matches), without a
/// branch per field. Every field is named, so one added to these structures fails to compile
/// until it is compared here too.
fn same_switchgear(a: &Switchgear, b: &Switchgear) -> bool {
    let Switchgear {
        tripped,
        pms_on,
        on_prev,
        conv_tripped,
        relays,
        conv_relays,
        trips,
        thr_permit,
        thr_blocked,
        standby,
        n_applied,
        limiting,
        n_pms,
        t_topo,
    } = a;
    let relay_same = |x: &Relay, y: &Relay| {
        let Relay { picked, t_pick } = x;
        (*picked == y.picked) & (*t_pick == y.t_pick)
    };
    // by index: the iterators' zip or fold cost more instructions (docs/performance.md §4.3)
    let mut relays_same = true;
    #[allow(clippy::needless_range_loop)]
    for i in 0..relays.len() {
        relays_same &= relay_same(&relays[i], &b.relays[i]);
    }
    #[allow(clippy::needless_range_loop)]
    for j in 0..conv_relays.len() {
        relays_same &= relay_same(&conv_relays[j], &b.conv_relays[j]);
    }
    let Trips { n, first_code, first_time, last_code, last_time } = trips;
    let Standby { starting, set, t_start } = standby;
    relays_same
        && *tripped == b.tripped
        && *pms_on == b.pms_on
        && *on_prev == b.on_prev
        && *conv_tripped == b.conv_tripped
        && *thr_permit == b.thr_permit
        && *thr_blocked == b.thr_blocked
        && *n_applied == b.n_applied
        && *limiting == b.limiting
        && *n_pms == b.n_pms
        && *t_topo == b.t_topo
        && *n == b.trips.n
        && *first_code == b.trips.first_code
        && *first_time == b.trips.first_time
        && *last_code == b.trips.last_code
        && *last_time == b.trips.last_time
        && *starting == b.standby.starting
        && *set == b.standby.set
        && *t_start == b.standby.t_start
}

impl Plant {
    /// Writes the key of an evaluation of `y` now into `k` (in place: the key is 0.5 kB).
    pub(super) fn write_key(&self, y: &StateVec, k: &mut Key) {
        k.y = *y;
        k.inputs = self.inputs;
        k.thr_ready = self.thr_ready;
        k.sw = self.sw;
        k.steer[0] = self.rudder_set();
        for j in 0..N_PROP {
            k.steer[1 + j] = self.azimuth_set(j);
        }
    }

    /// Is `k` the key of an evaluation of `y` now, bit for bit (a NaN anywhere in the inputs or
    /// the switchgear never matches)?
    fn key_is(&self, k: &Key, y: &StateVec) -> bool {
        same_bits(&k.y, y)
            && k.steer[0].to_bits() == self.rudder_set().to_bits()
            && (0..N_PROP).all(|j| k.steer[1 + j].to_bits() == self.azimuth_set(j).to_bits())
            && k.thr_ready == self.thr_ready
            && k.inputs == self.inputs
            && same_switchgear(&k.sw, &self.sw)
    }

    /// Borrows the handoff's buffer (give it back with [`Handoff::restore`]). With `now` = `y`,
    /// says whether the evaluation kept in it is that of `y` now; it is taken either way (the
    /// buffer comes back holding nothing unless [`Slot::keep`] is called).
    pub(super) fn lend_slot(&self, now: Option<&StateVec>) -> (Box<Slot>, bool) {
        // the buffer is always given back; a fresh one only if a user did not
        let mut slot = self.handoff.slot.take().unwrap_or_default();
        let same = slot.valid && now.is_some_and(|y| self.key_is(&slot.key, y));
        slot.valid = false;
        if !same {
            slot.g_at = None;
        }
        (slot, same)
    }
}

/// The evaluation kept at a point and the key it was made with.
pub(super) struct Slot {
    key: Key,
    /// `eval` was made with `key` and not yet taken.
    valid: bool,
    /// The evaluation; also the buffer the next evaluation of a user is written into.
    pub(super) eval: Eval,
    /// The event functions before `events::MANEUVER` of `eval` (by `System::events`), valid
    /// while `g_at` is set: the bits of their time and the quality tracker's `f_out` then.
    g: [f64; events::MANEUVER],
    g_at: Option<(u64, bool)>,
}

impl Default for Slot {
    fn default() -> Slot {
        Slot { key: Key::default(), valid: false, eval: Eval::default(), g: [0.0; events::MANEUVER], g_at: None }
    }
}

impl Slot {
    /// Evaluates `y` into `eval` (see [`Plant::evaluate_into`]); the event functions kept with
    /// the former evaluation are forgotten. Every evaluation into the slot goes through here.
    pub(super) fn evaluate(&mut self, plant: &Plant, y: &StateVec, full: bool) {
        self.g_at = None;
        plant.evaluate_into(y, &mut self.eval, full);
    }

    /// Keeps `g`, the event functions before `events::MANEUVER` of `eval` at time `t`.
    pub(super) fn keep_events(&mut self, plant: &Plant, t: f64, g: &[f64]) {
        self.g.copy_from_slice(g);
        self.g_at = Some((t.to_bits(), plant.quality.f_out));
    }

    /// The event functions kept by [`Slot::keep_events`] if they are those of `eval` at time
    /// `t` now (taken once). With `eval` taken as that of the plant's key now, they depend on
    /// nothing else (`Plant::events_but_maneuver`).
    pub(super) fn take_events(&mut self, plant: &Plant, t: f64) -> Option<&[f64]> {
        let at = self.g_at.take();
        (at == Some((t.to_bits(), plant.quality.f_out))).then_some(&self.g[..])
    }

    /// Writes the key of an evaluation of `y` by `plant` now (before the evaluation's
    /// discrete consequences, if any, change it); `eval` is kept only after [`Slot::keep`].
    pub(super) fn set_key(&mut self, plant: &Plant, y: &StateVec) {
        plant.write_key(y, &mut self.key);
    }

    /// Keeps `eval` for a user with the key last set.
    pub(super) fn keep(&mut self) {
        self.valid = true;
    }
}

/// A one-shot slot for one evaluation (not part of the plant's state: a clone starts empty,
/// and it takes no part in the plant's equality). The evaluation stays in one heap buffer,
/// allocated with the plant: users borrow the buffer ([`Plant::lend_slot`]) and give it back
/// ([`Handoff::restore`]) instead of copying the 1.5 kB evaluation and its key in and out.
pub(super) struct Handoff {
    slot: Cell<Option<Box<Slot>>>,
    /// The buffer of the evaluations that keep nothing (`System::rhs`).
    scratch: Cell<Option<Box<Eval>>>,
}

impl Default for Handoff {
    fn default() -> Handoff {
        Handoff { slot: Cell::new(Some(Box::default())), scratch: Cell::new(Some(Box::default())) }
    }
}

impl Handoff {
    /// Gives the buffer back.
    pub(super) fn restore(&self, slot: Box<Slot>) {
        self.slot.set(Some(slot));
    }

    /// Borrows the scratch buffer (give it back with [`Handoff::restore_scratch`]).
    pub(super) fn lend_scratch(&self) -> Box<Eval> {
        self.scratch.take().unwrap_or_default()
    }

    /// Gives the scratch buffer back.
    pub(super) fn restore_scratch(&self, e: Box<Eval>) {
        self.scratch.set(Some(e));
    }
}

#[cfg(test)]
impl Plant {
    /// Takes the kept evaluation if it is that of `y` now (a copy).
    fn take_kept(&self, y: &StateVec) -> Option<Eval> {
        let (slot, same) = self.lend_slot(Some(y));
        let e = same.then_some(slot.eval);
        self.handoff.restore(slot);
        e
    }

    /// Keeps a copy of `eval` as the evaluation of `y` now.
    fn keep_copy(&self, y: &StateVec, eval: &Eval) {
        let (mut slot, _) = self.lend_slot(None);
        slot.eval = *eval;
        slot.set_key(self, y);
        slot.keep();
        self.handoff.restore(slot);
    }
}

impl Clone for Handoff {
    fn clone(&self) -> Handoff {
        Handoff::default()
    }
}

impl PartialEq for Handoff {
    fn eq(&self, _: &Handoff) -> bool {
        true
    }
}

impl std::fmt::Debug for Handoff {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Handoff")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::plant::{layout, Params};
    use crate::solver::System;

    /// `same_switchgear` is the derived equality: one field changed at a time (every relay's
    /// two, the trips', the standby's and the rest), and a NaN that never matches.
    #[test]
    fn switchgear_compared_field_by_field() {
        let a = Switchgear::default();
        type Change = Box<dyn Fn(&mut Switchgear)>;
        let mut changes: Vec<Change> = vec![
            Box::new(|s| s.tripped[1] = true),
            Box::new(|s| s.pms_on[0] = true),
            Box::new(|s| s.on_prev[1] = true),
            Box::new(|s| s.conv_tripped[0] = true),
            Box::new(|s| s.trips.n = 1),
            Box::new(|s| s.trips.first_code = 3),
            Box::new(|s| s.trips.first_time = 1.0),
            Box::new(|s| s.trips.last_code = 3),
            Box::new(|s| s.trips.last_time = 1.0),
            Box::new(|s| s.thr_permit[1] = true),
            Box::new(|s| s.thr_blocked[0] = true),
            Box::new(|s| s.standby.starting = true),
            Box::new(|s| s.standby.set = 1),
            Box::new(|s| s.standby.t_start = 2.0),
            Box::new(|s| s.n_applied = 2),
            Box::new(|s| s.limiting = true),
            Box::new(|s| s.n_pms = 2),
            Box::new(|s| s.t_topo = 3.0),
            Box::new(|s| s.t_topo = f64::NAN),
        ];
        for i in 0..a.relays.len() {
            changes.push(Box::new(move |s| s.relays[i].picked = true));
            changes.push(Box::new(move |s| s.relays[i].t_pick = 0.5));
        }
        for j in 0..a.conv_relays.len() {
            changes.push(Box::new(move |s| s.conv_relays[j].picked = true));
            changes.push(Box::new(move |s| s.conv_relays[j].t_pick = 0.5));
        }
        assert!(same_switchgear(&a, &a));
        for (n, change) in changes.iter().enumerate() {
            let mut b = a;
            change(&mut b);
            assert_eq!(same_switchgear(&a, &b), a == b, "change {n}");
            assert!(!same_switchgear(&a, &b), "change {n} not seen");
            assert_eq!(same_switchgear(&b, &b), b == b, "change {n} with itself");
        }
    }

    /// The event functions `events` keeps are handed on to `rhs_and_events` only at the same
    /// time, and are then those of a fresh evaluation (a clone starts with an empty handoff);
    /// a relay picked up makes its timer depend on `t`.
    #[test]
    fn kept_event_functions_only_at_the_same_instant() {
        let mut plant = Plant::new(Params::default()).expect("default parameters");
        let mut y = plant.initial_state().expect("initial state");
        y[layout::GEN] = 0.85; // the under-frequency element picks up
        let n = plant.n_events();
        let (mut g, mut g_fresh) = (vec![0.0; n], vec![0.0; n]);
        let mut dy = [0.0; layout::N];
        for t in [0.0, 0.01] {
            plant.events(t, &y, &mut g);
            plant.on_accepted(t, &mut y);
        }
        assert!(plant.sw.relays.iter().any(|r| r.picked), "a timer runs");
        for dt in [0.0, 0.005] {
            plant.events(0.01, &y, &mut g);
            plant.on_accepted(0.01, &mut y);
            let kept = plant.handoff.slot.take().expect("slot");
            assert!(kept.g_at.is_some(), "kept at the accepted point");
            plant.handoff.restore(kept);
            let t = 0.01 + dt;
            plant.rhs_and_events(t, &y, &mut dy, &mut g).expect("rhs");
            plant.clone().rhs_and_events(t, &y, &mut dy, &mut g_fresh).expect("rhs");
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&g), bits(&g_fresh), "t = {t}");
        }
    }

    #[test]
    fn taken_once_and_only_with_the_same_key() {
        let mut plant = Plant::new(Params::default()).expect("default parameters");
        let y = plant.initial_state().expect("initial state");
        let e = plant.evaluate(&y);
        plant.keep_copy(&y, &e);
        assert!(plant.take_kept(&y).is_some());
        assert!(plant.take_kept(&y).is_none(), "one shot");
        let mut y2 = y;
        y2[layout::OMEGA_M] += 1e-300;
        plant.keep_copy(&y, &e);
        assert!(plant.take_kept(&y2).is_none(), "another state");
        plant.keep_copy(&y, &e);
        plant.inputs.alpha_set[0] = 0.5;
        assert!(plant.take_kept(&y).is_none(), "another input");
        plant.keep_copy(&y, &e);
        plant.sw.conv_tripped[1] = true;
        assert!(plant.take_kept(&y).is_none(), "another switchgear");
        plant.sw.conv_tripped[1] = false;
        plant.keep_copy(&y, &e);
        plant.thr_ready[0] = !plant.thr_ready[0];
        assert!(plant.take_kept(&y).is_none(), "another pitch interlock");
        plant.thr_ready[0] = !plant.thr_ready[0];
        plant.keep_copy(&y, &e);
        plant.inputs.rudder_set = 0.1;
        assert!(plant.take_kept(&y).is_none(), "another steering set-point");
        plant.inputs.rudder_set = 0.0;
        plant.inputs.alpha_set[0] = 0.0;
        plant.keep_copy(&y, &e);
        assert!(plant.take_kept(&y).is_some(), "the same again");
    }
}
