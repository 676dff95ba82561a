//! The whole propulsion complex assembled from its components (docs/model.md §8–§14), solved as §9.
//!
//! One right-hand-side evaluation, in this order:
//! 1. control links: converter frequency α (ramp + current limit), FC law γ(α) (P25), pod
//!    azimuth and rudder servos, thruster soft starters and pitch servos (P28);
//! 2. every electrical load as an admittance at the bus (converters, thruster motors on their
//!    soft starters, hotel load), summed per generator set;
//! 3. the bus in closed form (docs/model.md §8, (P24)) — or, with `grid.external`, the bus voltage
//!    and frequency taken from the inputs;
//! 4. machines: generator sets (P22)–(P23), propulsion motors (P26)–(P27), thruster motors;
//! 5. propellers (docs/model.md §10), thrusters (P9)–(P21), pods and rudder (P35);
//! 6. hull (P29)–(P34) and the trajectory — or, with `hull.external`, the vessel's motion held
//!    from the inputs and the track dead-reckoned (`external.rs`, docs/model.md §13b).
//!
//! Where each part lives: steps 1–4 and the measurement of the protection and the PMS in
//! `electrical.rs`, the drives (converters, propulsion and thruster motors, soft starters,
//! pitch servos, propellers, pods) in `drives.rs`, the hull model, rudder and trajectory in
//! `hydro.rs`, the external-hull mode in `external.rs`; the event functions in `events.rs`; breakers, relays and the PMS's discrete
//! actions with their serialization in `switchgear.rs`; the parameter checks and the derived
//! quantities in `derived.rs`.
//!
//! All of it in per-unit and relative time T = t v0/L; [`Plant`] implements the solver's
//! `System` in physical seconds (the FMU's time) by one factor v0/L.
//!
//! Protection and power management (docs/model.md §15; `protection.rs`, `pms.rs`, `quality.rs`):
//! the relays' pick-up and operate thresholds, the standby set's start-up delay, the thruster
//! start interlock and the quality-of-supply bands are event functions of the integrator
//! ([`System::events`]), so every switching instant is located inside the step; the
//! discrete consequences (a breaker opens, a set connects, a start is released) are applied
//! at the located instant in [`System::on_accepted`], which the solver calls right after the
//! event (and after every other accepted step). Breaker positions, relay timers, the record of
//! trips and the quality tracker are discrete state ([`Plant::discrete`]). The generator sets
//! stay one aggregate: a set that leaves the bus leaves the others its load (the per-set load
//! is the total divided by the sets on the bus); a set that joins it is averaged in at its
//! synchronised no-load state.

use crate::model::io::{Inputs, Outputs, PmsOut, MAX_SETS, N_PROP, N_THR};
use crate::model::maneuver::{self, Tracker};
use crate::model::electrical::protection::{EventLog, N_SET_ELEMENTS};
use crate::model::electrical::{genset, protection, quality};
use crate::model::hydro::{hull, thruster};
use crate::model::ship::hull_model;
use crate::model::error::ModelError;
use crate::model::tracking::{energy, extremes};
use crate::model::ship::hull_model::HullModel;
use crate::solver::System;
use crate::units::Bases;

mod derived;
mod drives;
mod electrical;
mod external;
mod handoff;
pub mod events;
mod hydro;
mod steady;
mod switchgear;
mod thrust;
pub use steady::Steady;
pub use crate::model::ship::params::{GridParams, Params, PlantParams, ShipParams};
pub use crate::model::ship::state::{layout, StateVec, N_STATES};
pub use external::{FRAME_BODY, FRAME_NED, PSI_MAX_RAD, R_MAX_RAD_S, U_MAX_M_S};
pub use thrust::{thrust_ratings_of, ThrustRatings};
use derived::Derived;
use switchgear::Switchgear;

/// Number of discrete-state values ([`Plant::discrete`]).
pub const N_DISCRETE: usize = N_THR + crate::model::maneuver::N_DISCRETE + Switchgear::N + quality::N_DISCRETE + extremes::N_DISCRETE + energy::N_DISCRETE;
/// Offset of the energy tracker in [`Plant::discrete`] (the last).
const ENERGY_AT: usize = N_DISCRETE - energy::N_DISCRETE;
/// Offset of the extremes tracker in [`Plant::discrete`].
const EXTREMES_AT: usize = ENERGY_AT - extremes::N_DISCRETE;


/// What the protection and the PMS measure in one evaluation.
#[derive(Clone, Copy, Debug, Default)]
struct Meas {
    /// Sets on the bus.
    n_on: usize,
    /// The bus is supplied (a set on the bus, or the external grid).
    live: bool,
    /// The sets are in the model (no external grid).
    sets: bool,
    /// The quantities a set's relay sees.
    relay: protection::Measured,
    /// Propulsion-motor currents, per unit.
    i_conv: [f64; N_PROP],
    /// Active power of all loads (W).
    load_w: f64,
    /// Available power (W).
    available_w: f64,
    /// PMS power-limit excess (bands), −1 when the PMS does not act.
    excess: f64,
}

/// Everything one evaluation computes (derivatives in relative time and the mode
/// indicators); shared by the right-hand side and the outputs so they cannot disagree.
#[derive(Clone, Copy, Debug, Default)]
struct Eval {
    dy: StateVec,
    out: Outputs,
    meas: Meas,
}

/// The plant: parameters, held inputs, derived quantities and the discrete state.
#[derive(Clone, Debug, PartialEq)]
pub struct Plant {
    /// Parameters (fixed after initialization).
    pub params: Params,
    /// Bridge signals, held over a communication step.
    pub inputs: Inputs,
    d: Derived,
    /// Pitch interlock released, per thruster (discrete, updated at accepted steps).
    thr_ready: [bool; N_THR],
    /// Maneuver indicators (discrete, updated at accepted steps).
    tracker: Tracker,
    /// Breakers, relays, trips, the PMS's discrete state.
    sw: Switchgear,
    /// Quality of supply.
    quality: quality::Tracker,
    /// Extremes since `maneuver.start` (`extremes.rs`).
    extremes: extremes::Tracker,
    /// Electrical energies since the start of the run (`energy.rs`).
    energy: energy::Tracker,
    /// Events since the last [`Plant::take_events`] (not part of the FMU state: the FMI
    /// layer drains it after every step).
    log: EventLog,
    /// Warnings of the parameter set (the hull estimate's ranges), for the FMI layer's log.
    warnings: Vec<String>,
    /// The event functions' evaluation at an accepted point, for its discrete update.
    handoff: handoff::Handoff,
}

impl Plant {
    /// Checks the parameters and derives the bases, the thruster sizing and the hull's
    /// similarity criteria (`derived.rs`).
    pub fn new(params: Params) -> Result<Plant, ModelError> {
        let (params, warnings) = crate::model::ship::hull_estimate::apply(&params)?;
        derived::validate(&params)?;
        external::validate(&params)?;
        let d = derived::derive(&params)?;
        if params.plant.thrust_control && d.mmg.as_ref().is_some_and(|m| m.ship.c.d_p > 0.0) {
            let reason = "needs the pods' own propellers: not with the hull model's screw (mmg.D_P > 0)";
            return Err(ModelError::BadParameter { name: "plant.thrust_control", value: 1.0, reason });
        }
        Ok(Plant {
            params,
            inputs: Inputs::default(),
            d,
            thr_ready: [false; N_THR],
            tracker: Tracker::default(),
            sw: Switchgear::default(),
            quality: quality::Tracker::default(),
            extremes: extremes::Tracker::default(),
            energy: energy::Tracker::default(),
            log: EventLog::default(),
            warnings,
            handoff: handoff::Handoff::default(),
        })
    }

    /// Warnings about the parameters (a particular outside an estimate's range …).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The per-unit bases.
    pub fn bases(&self) -> &Bases {
        &self.d.bases
    }

    /// The thruster actually simulated (after the K_TR sizing), `h` = 0 bow, 1 stern.
    pub fn thruster(&self, h: usize) -> Option<&thruster::Params> {
        self.d.thr_present.get(h).and_then(|&p| if p { Some(&self.d.thr[h]) } else { None })
    }

    /// The hull coefficients in use (with N_X, N_Ω, C_λ2, C_λ21 from the mass data).
    pub fn hull(&self) -> &hull::Params {
        &self.d.hull
    }

    /// Is set `k` (0-based) on the bus? Sets 1 … `n_online` (the operator's selection) and
    /// the sets the PMS has connected, unless their breaker was tripped.
    pub fn on_bus(&self, k: usize) -> bool {
        k < MAX_SETS && !self.sw.tripped[k] && ((k as i32) < self.inputs.n_online || self.sw.pms_on[k])
    }

    /// Number of sets on the bus, `min(plant.n_online + sets the PMS connected, sets not
    /// tripped)`.
    fn n_online(&self) -> usize {
        (0..MAX_SETS).filter(|&k| self.on_bus(k)).count()
    }

    /// Hotel-load scale, the input clipped to ≥ 0 (NaN → 0).
    fn hotel_scale(&self) -> f64 {
        let s = self.inputs.hotel_scale;
        if s > 0.0 && s.is_finite() {
            s
        } else {
            0.0
        }
    }

    /// The soft-starter command of thruster `h` after the start interlock: the input while
    /// the start is released, 0 while it is not.
    fn thr_command(&self, h: usize) -> f64 {
        if self.sw.thr_permit[h] {
            self.thr_gamma_command(h)
        } else {
            0.0
        }
    }

    /// The initial state: ship at rest at the origin, drives stopped, the generator sets at
    /// rated speed carrying the hotel load in an exact steady state (docs/model.md §16a).
    pub fn initial_state(&self) -> Result<StateVec, ModelError> {
        let mut y = [0.0; N_STATES];
        let n = self.n_online().max(1) as f64;
        let pl = &self.params.plant;
        let y_h = self.d.y_hotel.scale(self.hotel_scale() / n);
        let g = genset::steady_state(&self.params.genset, &self.d.bases, y_h, pl.omega_set, pl.u_set)?;
        y[layout::GEN..layout::GEN + genset::N].copy_from_slice(&g.to_array());
        hull_model::approach_state(&self.params, &self.inputs, &mut y);
        self.impose_vessel(&mut y);
        Ok(y)
    }

    /// The discrete state (pitch interlocks, maneuver tracker, switchgear and relays, quality
    /// tracker, extremes, energies) as numbers, for the FMU state. The event log is not included: it is empty at
    /// every communication point (the FMI layer drains it after each step).
    pub fn discrete(&self) -> [f64; N_DISCRETE] {
        let mut d = [0.0; N_DISCRETE];
        for (x, &r) in d.iter_mut().zip(&self.thr_ready) {
            *x = if r { 1.0 } else { 0.0 };
        }
        const M: usize = N_THR + crate::model::maneuver::N_DISCRETE;
        d[N_THR..M].copy_from_slice(&self.tracker.to_array());
        d[M..M + Switchgear::N].copy_from_slice(&self.sw.to_array());
        d[M + Switchgear::N..EXTREMES_AT].copy_from_slice(&self.quality.to_array());
        d[EXTREMES_AT..ENERGY_AT].copy_from_slice(&self.extremes.to_array());
        d[ENERGY_AT..].copy_from_slice(&self.energy.to_array());
        d
    }

    /// Restores the discrete state written by [`Plant::discrete`].
    pub fn set_discrete(&mut self, d: &[f64; N_DISCRETE]) -> Result<(), ModelError> {
        const M: usize = N_THR + crate::model::maneuver::N_DISCRETE;
        let mut t = [0.0; crate::model::maneuver::N_DISCRETE];
        t.copy_from_slice(&d[N_THR..M]);
        let tracker = Tracker::from_array(&t)?;
        let mut w = [0.0; Switchgear::N];
        w.copy_from_slice(&d[M..M + Switchgear::N]);
        let sw = Switchgear::from_array(&w)?;
        let mut q = [0.0; quality::N_DISCRETE];
        q.copy_from_slice(&d[M + Switchgear::N..EXTREMES_AT]);
        let quality = quality::Tracker::from_array(&q)?;
        let mut x = [0.0; extremes::N_DISCRETE];
        x.copy_from_slice(&d[EXTREMES_AT..ENERGY_AT]);
        let ext = extremes::Tracker::from_array(&x)?;
        let mut en = [0.0; energy::N_DISCRETE];
        en.copy_from_slice(&d[ENERGY_AT..]);
        let energy = energy::Tracker::from_array(&en)?;
        for (r, &x) in self.thr_ready.iter_mut().zip(d.iter()) {
            *r = x != 0.0;
        }
        self.tracker = tracker;
        self.sw = sw;
        self.quality = quality;
        self.extremes = ext;
        self.energy = energy;
        self.log = EventLog::default();
        Ok(())
    }

    /// Applies inputs held from time `t` on (a communication point) and their discrete
    /// consequences at once: a change of `n_online` connects or disconnects sets (a set
    /// joining the bus is averaged into the aggregate), a trip command opens a breaker, a
    /// thruster start request is released or blocked by the PMS; the relays and the quality
    /// tracker take a sample at `t`. The FMI layer calls this before every `fmi2DoStep` and at
    /// the end of initialization. With the inputs unchanged since the last accepted point it
    /// starts from the evaluation kept there, and keeps its own last one for the next step
    /// (`handoff.rs`: the same evaluation bit for bit).
    pub fn set_inputs(&mut self, inputs: Inputs, t: f64, y: &mut StateVec) {
        if inputs != self.inputs {
            self.cut_extremes();
        }
        self.inputs = inputs;
        // external hull: the vessel's motion of the new inputs, held over the step
        self.impose_vessel(y);
        self.discrete_update_from(t, y, true, true);
    }

    /// Takes the events recorded since the last call (trips, blocked starts, connections,
    /// blackout …), leaving the log empty.
    pub fn take_events(&mut self) -> EventLog {
        std::mem::take(&mut self.log)
    }

    /// Mode indicators at time `t` (s) and state `y`.
    /// With `hull.external` the vessel's motion is that of the inputs held now, also before
    /// the step that writes it into the state (a master reads the forces for the velocities
    /// it has just set: direct feedthrough).
    pub fn outputs(&self, t: f64, y: &StateVec) -> Outputs {
        let mut held = *y;
        self.impose_vessel(&mut held);
        let y = &held;
        let e = self.evaluate(y);
        let mut out = e.out;
        out.t_rel = self.d.bases.to_relative_time(t);
        out.maneuver = self.tracker.indicators(self.d.bases.length, self.d.bases.time(), self.azimuth_set(0));
        out.maneuver.rudder_cmd = self.rudder_set();
        out.maneuver.zigzag_by_rudder = self.zigzag_by_rudder();
        out.protection = self.sw.trips.outputs();
        out.quality = self.quality.outputs(&self.params.quality, &self.sample(t, &e.meas), self.params.genset.f_rated_hz);
        out.extremes = self.extremes.outputs();
        out.energy = self.energy.outputs();
        let m = &e.meas;
        out.pms = PmsOut {
            n_online: m.n_on as i32,
            available_w: m.available_w,
            spare_w: m.available_w - m.load_w,
            limiting: m.excess > 0.0,
            thruster_blocked: self.sw.thr_blocked.iter().any(|&b| b),
            standby_starting: self.sw.standby.starting,
        };
        for k in 0..MAX_SETS {
            out.genset[k].tripped = self.sw.tripped[k];
        }
        for j in 0..N_PROP {
            out.prop[j].tripped = self.sw.conv_tripped[j];
        }
        for h in 0..N_THR {
            out.thr[h].start_blocked = self.sw.thr_blocked[h];
        }
        out
    }

    /// Does the zig-zag (`maneuver.kind` = 1) steer by the rudder? Yes when the hull model
    /// carries the rudder itself (the MMG hull with a rudder area A_R > 0: KVLCC2, whose
    /// screw is on the centreline and whose pods' azimuth does nothing); else it steers by
    /// the pods' azimuth (the example vessel).
    pub fn zigzag_by_rudder(&self) -> bool {
        self.d.mmg.as_ref().is_some_and(|m| m.own_rudder())
    }

    /// Pod `j`'s azimuth set-point: the zig-zag's command while the model executes it
    /// (`maneuver.kind` = 1) by azimuth, else the bridge input.
    fn azimuth_set(&self, j: usize) -> f64 {
        let input = self.inputs.azimuth_set[j];
        if self.zigzag_by_rudder() {
            input
        } else {
            self.tracker.steering_set(&self.params.maneuver, input)
        }
    }

    /// The rudder's set-point: the zig-zag's command while the model executes it by rudder
    /// ([`Plant::zigzag_by_rudder`]), else the bridge input `rudder.angle_set`.
    fn rudder_set(&self) -> f64 {
        let input = self.inputs.rudder_set;
        if self.zigzag_by_rudder() {
            self.tracker.steering_set(&self.params.maneuver, input)
        } else {
            input
        }
    }

    /// The maneuver tracker's view of the state at time `t`.
    fn track_point(&self, t: f64, y: &StateVec) -> maneuver::Point {
        let hs = &y[layout::HULL..layout::HULL + hull::N];
        let t_rel = self.d.bases.to_relative_time(t);
        maneuver::Point { t_rel, x: hs[3], y: hs[4], psi: hs[5], r: hs[2], u: hs[0], p_brake_w: 0.0 }
    }

    /// The maneuver tracker takes the point at time `t` (accepted steps, located events and
    /// communication points), with the braking power from `out`, the outputs of the
    /// evaluation of `y` that `discrete_update` makes anyway. Returns whether the steering
    /// set-points changed (the zig-zag's switch: a break for the located extremes).
    fn track(&mut self, t: f64, y: &StateVec, out: &Outputs) -> bool {
        let mut q = self.track_point(t, y);
        if self.tracker.started() || self.inputs.maneuver_start {
            q.p_brake_w = out.prop.iter().map(|o| o.p_brake_w).sum();
        }
        let steer = |p: &Plant| -> [u64; 1 + N_PROP] {
            std::array::from_fn(|i| if i == 0 { p.rudder_set() } else { p.azimuth_set(i - 1) }.to_bits())
        };
        let before = steer(self);
        self.tracker.update(&self.params.maneuver, self.inputs.maneuver_start, &q);
        steer(self) != before
    }

    /// The quality, extremes and energy trackers take the sample of one evaluation at time `t`.
    fn sample_extremes(&mut self, t: f64, m: &Meas, out: &Outputs) {
        self.energy.update(t, out);
        let s = self.sample(t, m);
        self.quality.update(&self.params.quality, &s);
        let f_r = self.params.genset.f_rated_hz;
        self.extremes.update(self.inputs.maneuver_start, t, m.live, out, f_r, self.params.quality.locate);
    }

    /// The plant's discrete state changed after the last sample (a breaker, trip, relay, PMS
    /// action, interlock, input or steering switch): no located extreme spans it (`peak.rs`).
    fn cut_extremes(&mut self) {
        self.quality.cut();
        self.extremes.cut();
    }

    /// The quality-of-supply sample of a measurement at time `t`.
    fn sample(&self, t: f64, m: &Meas) -> quality::Sample {
        let on = m.sets && m.n_on > 0;
        quality::Sample {
            t,
            live: m.live,
            f: m.relay.f,
            u: m.relay.u,
            i_g: if on { m.relay.i_g } else { 0.0 },
            xi: if on { m.relay.xi } else { 0.0 },
            p: if on { m.relay.p } else { 0.0 },
            i_conv: m.i_conv,
            sets: m.sets,
        }
    }

    /// One evaluation of the whole complex at state `y` (derivatives in relative time), in the
    /// order of the module doc: the network (`electrical.rs`), the drives (`drives.rs`), the
    /// hydrodynamics (`hydro.rs`).
    fn evaluate(&self, y: &StateVec) -> Eval {
        let mut ev = Eval::default();
        self.evaluate_into(y, &mut ev, true);
        ev
    }

    /// [`Plant::evaluate`] into a caller's buffer `ev` (whatever it held). With `full` every
    /// field of `ev` is that of `evaluate`; without, only the derivatives `ev.dy` and the
    /// measurement `ev.meas` are written (the same values bit for bit: the outputs' own
    /// arithmetic is skipped, none of it enters them) and `ev.out` holds stale values.
    fn evaluate_into(&self, y: &StateVec, ev: &mut Eval, full: bool) {
        // field by field: `*ev = Eval::default()` built the 1.5 kB default in a temporary and
        // copied it (a memset and two memcpy per full evaluation)
        ev.dy = [0.0; N_STATES];
        if full {
            ev.out = Outputs::default();
            ev.meas = Meas::default();
        }
        self.network(y, ev, full);
    }

    /// Steps 5–6 of [`Plant::evaluate_into`] on the network's operating point `n` (called by
    /// [`Plant::network`]): the drives, the thrusters, the rudder and the hull.
    fn drives_and_hull(&self, y: &StateVec, n: &electrical::Network, ev: &mut Eval, full: bool) {
        let mut hy = self.hydro(y, n);
        self.propulsion(y, n, &mut hy, ev, full);
        self.thrusters(y, n, &mut hy, ev, full);
        self.rudder_and_hull(y, n, hy, ev, full);
    }
}

impl System<N_STATES> for Plant {
    /// `dy/dt` in physical seconds: the model's `dy/dT` times `v0 / L`.
    fn rhs(&self, _t: f64, y: &StateVec, dydt: &mut StateVec) -> Result<(), String> {
        let mut e = self.handoff.lend_scratch();
        self.evaluate_into(y, &mut e, false);
        self.rhs_of(&e, dydt);
        self.handoff.restore_scratch(e);
        Ok(())
    }

    /// One evaluation for both (the solver asks for them at every accepted point).
    fn rhs_and_events(&self, t: f64, y: &StateVec, dydt: &mut StateVec, g: &mut [f64]) -> Result<(), String> {
        // the discrete update's last evaluation if it was at this point (`handoff.rs`)
        let (mut slot, kept) = self.lend_slot(Some(y));
        if !kept {
            slot.evaluate(self, y, false);
        }
        self.rhs_of(&slot.eval, dydt);
        // and the event functions of `events` at this point if nothing they depend on changed
        let (fixed, rest) = g.split_at_mut(events::MANEUVER);
        match slot.take_events(self, t) {
            Some(kept_g) => fixed.copy_from_slice(kept_g),
            None => self.events_but_maneuver(t, y, &slot.eval.meas, fixed),
        }
        self.maneuver_events(t, y, rest);
        self.handoff.restore(slot);
        Ok(())
    }

    /// The event functions of `events::*`: relays' pick-up (`g ≥ 0` picked up) and timers
    /// (`g ≥ 0` operates), the standby start-up delay, the spare power reaching a blocked
    /// thruster start's need, and the quality-of-supply bands.
    fn n_events(&self) -> usize {
        events::N
    }

    fn events(&self, t: f64, y: &StateVec, g: &mut [f64]) {
        let (mut slot, _) = self.lend_slot(None);
        slot.evaluate(self, y, true);
        self.events_of(t, y, &slot.eval.meas, g);
        slot.keep_events(self, t, &g[..events::MANEUVER]);
        // the solver calls `on_accepted` next, at this state if the step ends here
        slot.set_key(self, y);
        slot.keep();
        self.handoff.restore(slot);
    }

    /// Nothing to do here: the solver calls [`System::on_accepted`] right after the events
    /// at the same instant, and that applies every discrete consequence.
    fn on_event(&mut self, _t: f64, _y: &mut StateVec, _index: usize) {}

    /// Discrete updates at accepted steps (and at located events): the pitch interlocks
    /// (docs/model.md §11), the maneuver indicators, then the protection, power management and
    /// quality of supply (`discrete_update`).
    fn on_accepted(&mut self, t: f64, y: &mut StateVec) {
        self.accepted(t, y);
    }

    /// `rhs` ignores `t`: `evaluate_into` reads only the state and the discrete state; the
    /// time enters the event functions (`events_of`: timers) and the discrete update only.
    fn autonomous(&self) -> bool {
        true
    }
}

impl Plant {
    /// `dy/dt` in physical seconds from one evaluation: the model's `dy/dT` times `v0 / L`.
    fn rhs_of(&self, e: &Eval, dydt: &mut StateVec) {
        let k = self.d.inv_time; // = 1.0 / self.d.bases.time()
        for (o, i) in dydt.iter_mut().zip(e.dy.iter()) {
            *o = i * k;
        }
    }

    /// The body of [`System::on_accepted`].
    fn accepted(&mut self, t: f64, y: &mut StateVec) {
        let ready = self.thr_ready;
        for h in 0..N_THR {
            if self.d.thr_present[h] {
                self.thr_ready[h] = thruster::ready_latched(
                    &self.d.thr[h],
                    y[layout::OMEGA_TH + h],
                    y[layout::GAMMA_TH + h],
                    self.thr_ready[h],
                );
            }
        }
        if ready != self.thr_ready {
            self.cut_extremes();
        }
        self.discrete_update_from(t, y, true, true);
    }
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod peak_tests;
#[cfg(test)]
mod energy_tests;
#[cfg(test)]
mod steady_tests;
