//! FMI 2.0 Model Exchange (FMI 2.0.4 chapter 3): the host's own integrator advances the
//! continuous state; the FMU gives the right-hand side, the event indicators and the discrete
//! update. The same [`Plant`] as Co-Simulation, through the same `System` interface the
//! FMU's own Runge–Kutta–Merson uses:
//!
//! * the continuous states are the 25 of `plant::layout` (`state.*`, `variables/states.rs`:
//!   the hull's velocities and track in SI, the rest per unit), `fmi2GetDerivatives` is
//!   `System::rhs` scaled alike;
//! * the event indicators are `System::events`, the very g_i whose sign changes the
//!   Co-Simulation path locates by bisection (relay pick-ups and operate times, the standby
//!   start-up delay, the PMS learning of a lost set, blocked thruster starts, the quality
//!   bands, the pitch interlocks, the maneuver tracker's switches); `numberOfEventIndicators`
//!   is the plant's `n_events`;
//! * `fmi2NewDiscreteStates` makes the discrete update that follows a located event or a
//!   communication point in Co-Simulation (`Plant::set_inputs`, then `System::on_accepted`):
//!   breakers, relays, PMS, interlocks, the trackers' samples; `valuesOfContinuousStatesChanged`
//!   when it moved the state (a set joining the bus is averaged into the aggregate, a blackout
//!   drops the soft starters), `newDiscreteStatesNeeded` while the switching still changes,
//!   `nextEventTime` the next timer ([`Plant::next_timer`]: a relay's operate time, the
//!   standby start-up delay, the PMS detection delay; one due within the time tolerance of
//!   `fmi2SetTime`'s time, 1e-9 relative, is updated at once: a host lands on its own
//!   rounding of the time event), never `terminateSimulation` (the
//!   Co-Simulation path stops only when its own integration fails, which is the host's here);
//! * `fmi2CompletedIntegratorStep` is `System::on_accepted` at an accepted step (the trackers
//!   — extremes, quality of supply, energies, the maneuver — sample there as at the FMU's own
//!   accepted steps), unless an event indicator changed sign since the last accepted point:
//!   then the host has a state event to locate and the update waits for event mode. A
//!   switching or state change the update still makes there is a step event
//!   (`enterEventMode`).
//!
//! # Discrete inputs in continuous-time mode
//! A discrete (Integer, Boolean) input changes at events. The standard's table has no
//! `fmi2SetInteger` or `fmi2SetBoolean` in continuous-time mode at all; fmpy's CVode root
//! function sets every input at every call, at the times CVODE tries, also past a step of the
//! input table (CVODE steps past its output time and interpolates back), and sets the input
//! again in event mode after the event. So such a call is accepted, but a change it asks is
//! not made: `fmi2Warning`, logged once per continuous-time phase (category
//! `logStatusWarning`); setting the value it has is `fmi2OK`. Applying the change then, or at
//! the next event, would move the step of the host's table before the event: to the state
//! event CVODE found inside its overshooting step. A Real input (continuous) acts at once, its
//! discrete consequences (a thruster start request …) at the next accepted point or event.

use crate::model::plant::events;
use crate::model::{Plant, N_STATES};
use crate::numfmt::G;
use crate::solver::{System, MAX_EVENTS};

use super::instance::{time_tolerance, Instance};
use super::state::ModelState;
use super::types::{Failure, FmiResult, Status};
use super::logging::LogCategory;
use super::variables::{find, states, Value, Var};

/// The Model Exchange part of the FMU state.
#[derive(Clone, Copy, Debug)]
pub struct MeCore {
    /// The event functions at the last accepted point (event mode left, or a completed step).
    pub g_ref: [f64; MAX_EVENTS],
    /// Is `g_ref` set? (Not after an FMU state was set or deserialized: then the next
    /// accepted point takes it.)
    pub g_ref_valid: bool,
    /// A discrete update outside event mode moved the continuous state: the next
    /// `fmi2NewDiscreteStates` reports `valuesOfContinuousStatesChanged`.
    pub values_changed: bool,
    /// `fmi2NewDiscreteStates` calls in this event mode (the event iteration is cut at
    /// [`MAX_ITERATIONS`]).
    pub iterations: u32,
    /// A discrete input's change was refused in this continuous-time phase (and logged).
    pub ignored_logged: bool,
}

/// Calls of `fmi2NewDiscreteStates` in one event mode after which `newDiscreteStatesNeeded`
/// is false whatever the switching did (the discrete update iterates itself to a fixed point,
/// so a second call normally changes nothing).
pub const MAX_ITERATIONS: u32 = 8;

impl Default for MeCore {
    fn default() -> Self {
        MeCore {
            g_ref: [0.0; MAX_EVENTS],
            g_ref_valid: false,
            values_changed: false,
            iterations: 0,
            ignored_logged: false,
        }
    }
}

/// `fmi2EventInfo` as the safe layer gives it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    /// Call `fmi2NewDiscreteStates` again.
    pub new_discrete_states_needed: bool,
    /// Stop the simulation.
    pub terminate_simulation: bool,
    /// The nominals changed (never: they follow from the parameters).
    pub nominals_changed: bool,
    /// The continuous state changed.
    pub values_changed: bool,
    /// The next time event, if any.
    pub next_event_time: Option<f64>,
}

/// Number of event indicators (`numberOfEventIndicators`).
pub const N_EVENTS: usize = events::N;

/// Strict sign change (the Co-Simulation path's test, `solver/scan.rs`).
fn crossed(a: f64, b: f64) -> bool {
    (a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0)
}

/// Checks a host array's length against the `n` the FMU declares.
fn check_len(what: &str, n: usize, expected: usize) -> FmiResult<()> {
    if n == expected {
        Ok(())
    } else {
        Err(Failure::error(format!("{what} = {n}, but this FMU has {expected} (modelDescription.xml)")))
    }
}

impl Instance {
    /// The plant, built by `fmi2ExitInitializationMode`.
    fn me_plant(&mut self) -> FmiResult<&mut Plant> {
        let inputs = self.core.data.inputs;
        let p = self.core.plant.as_mut().ok_or_else(|| Failure::error("the model is not initialized (no plant)"))?;
        // Real inputs set in continuous-time mode act at once (the discrete consequences at
        // the next accepted point or event)
        p.inputs = inputs;
        Ok(p)
    }

    /// The event functions at the instance's time and state into `g[..N_EVENTS]`.
    fn me_events(&mut self, g: &mut [f64]) -> FmiResult<()> {
        let (t, y) = (self.core.time, self.core.y);
        self.me_plant()?.events(t, &y, &mut g[..N_EVENTS]);
        Ok(())
    }

    /// `fmi2SetTime`.
    pub fn me_set_time(&mut self, t: f64) -> FmiResult {
        if !t.is_finite() {
            return Err(Failure::error(format!("time = {}: not a finite number", G(t))));
        }
        self.core.time = t;
        self.core.outputs_valid = false;
        Ok(Status::Ok)
    }

    /// `fmi2SetContinuousStates`: `x` in the units of `state.*`; every value finite.
    pub fn me_set_states(&mut self, x: &[f64]) -> FmiResult {
        check_len("nx", x.len(), N_STATES)?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            let name = states::state_var(i).map_or("?", |v| v.name);
            return Err(Failure::error(format!("x[{i}] ({name}) = {}: not a finite number; the states are unchanged", G(x[i]))));
        }
        let k = states::scales(self.me_plant()?.bases());
        for i in 0..N_STATES {
            self.core.y[i] = x[i] / k[i];
        }
        self.core.outputs_valid = false;
        Ok(Status::Ok)
    }

    /// `fmi2GetContinuousStates` (in initialization mode: the initial state of the
    /// parameters as they are).
    pub fn me_get_states(&mut self, x: &mut [f64]) -> FmiResult {
        check_len("nx", x.len(), N_STATES)?;
        self.core.ensure_outputs()?;
        x.copy_from_slice(&self.core.data.states.x);
        Ok(Status::Ok)
    }

    /// `fmi2GetDerivatives`: the right-hand side at the instance's time and state.
    pub fn me_derivatives(&mut self, dx: &mut [f64]) -> FmiResult {
        check_len("nx", dx.len(), N_STATES)?;
        let (t, y) = (self.core.time, self.core.y);
        let p = self.me_plant()?;
        let k = states::scales(p.bases());
        let mut dy = [0.0; N_STATES];
        p.rhs(t, &y, &mut dy).map_err(|m| Failure::error(format!("the right-hand side failed at t = {} s: {m}", G(t))))?;
        for i in 0..N_STATES {
            dx[i] = dy[i] * k[i];
        }
        if let Some(i) = dx.iter().position(|v| !v.is_finite()) {
            let name = states::state_var(i).map_or("?", |v| v.name);
            return Err(Failure::error(format!("der({name}) = {} at t = {} s: the state is outside the model's domain", G(dx[i]), G(t))));
        }
        Ok(Status::Ok)
    }

    /// `fmi2GetNominalsOfContinuousStates`: 1 in the model's units, i.e. the factor of each
    /// state (v0, L, v0/L for the hull's, 1 for the others).
    pub fn me_nominals(&mut self, n: &mut [f64]) -> FmiResult {
        check_len("nx", n.len(), N_STATES)?;
        let k = match &self.core.plant {
            Some(p) => states::scales(p.bases()),
            None => {
                let p = Plant::new(self.core.data.params).map_err(|e| Failure::error(format!("the model refused its parameters: {e}")))?;
                states::scales(p.bases())
            }
        };
        n.copy_from_slice(&k);
        Ok(Status::Ok)
    }

    /// `fmi2GetEventIndicators` (in initialization mode the plant is not built yet: refused
    /// with the reason).
    pub fn me_event_indicators(&mut self, g: &mut [f64]) -> FmiResult {
        check_len("ni", g.len(), N_EVENTS)?;
        if self.core.plant.is_none() {
            return Err(Failure::error("the event indicators exist once the model is initialized (after fmi2ExitInitializationMode)"));
        }
        self.me_events(g)?;
        Ok(Status::Ok)
    }

    /// A discrete input `v` set to `x` in continuous-time mode (see "Discrete inputs in
    /// continuous-time mode"): its own value is `fmi2OK`, a change is not made (`fmi2Warning`).
    pub fn me_discrete_input_in_continuous_time(&mut self, v: &Var, x: Value) -> Status {
        if v.get(&self.core.data) == x {
            return Status::Ok;
        }
        if !self.core.me.ignored_logged {
            self.core.me.ignored_logged = true;
            self.logger.log(
                Status::Warning,
                LogCategory::StatusWarning,
                &format!(
                    "{} = {x:?} set in continuous-time mode at t = {} s: a discrete input changes only in event mode; not changed (further such calls in this continuous-time phase return fmi2Warning without a log line)",
                    v.name,
                    G(self.core.time)
                ),
            );
        }
        Status::Warning
    }

    /// `fmi2EnterEventMode`.
    pub fn me_enter_event_mode(&mut self) -> FmiResult {
        self.core.me.ignored_logged = false;
        self.core.outputs_valid = false;
        self.core.mode = ModelState::EventMode;
        self.core.me.iterations = 0;
        Ok(Status::Ok)
    }

    /// `fmi2EnterContinuousTimeMode`: the event functions here become the reference of the
    /// next completed step's sign test.
    pub fn me_enter_continuous_time_mode(&mut self) -> FmiResult {
        let mut g = [0.0; MAX_EVENTS];
        self.me_events(&mut g)?;
        self.core.me.g_ref = g;
        self.core.me.g_ref_valid = true;
        self.core.mode = ModelState::ContinuousTimeMode;
        Ok(Status::Ok)
    }

    /// `fmi2NewDiscreteStates` (see the module documentation).
    pub fn me_new_discrete_states(&mut self) -> FmiResult<(Status, EventInfo)> {
        let (t, y0) = (self.core.time, self.core.y);
        let inputs = self.core.data.inputs;
        let plant = self.core.plant.as_mut().ok_or_else(|| Failure::error("the model is not initialized (no plant)"))?;
        let before = plant.switching();
        let mut y = y0;
        plant.set_inputs(inputs, t, &mut y);
        plant.on_accepted(t, &mut y);
        // a timer due within the time tolerance of t is due now: a host's time event lands on
        // its own rounding of nextEventTime (fmpy: a few units in the last place before it)
        let mut next = plant.next_timer(t);
        for _ in 0..MAX_ITERATIONS {
            match next {
                Some(te) if te - t <= time_tolerance(t) => {
                    plant.on_accepted(te, &mut y);
                    next = plant.next_timer(te);
                }
                _ => break,
            }
        }
        let switched = plant.switching() != before;
        let log = plant.take_events();
        self.log_model_events(&log);
        let values_changed = y.iter().zip(&y0).any(|(a, b)| a.to_bits() != b.to_bits()) || self.core.me.values_changed;
        self.core.y = y;
        self.core.me.values_changed = false;
        self.core.me.g_ref_valid = false;
        self.core.me.iterations += 1;
        let switched = switched && self.core.me.iterations < MAX_ITERATIONS;
        self.core.outputs_valid = false;
        let info = EventInfo {
            new_discrete_states_needed: switched,
            terminate_simulation: false,
            nominals_changed: false,
            values_changed,
            next_event_time: next,
        };
        Ok((Status::Ok, info))
    }

    /// `fmi2CompletedIntegratorStep`: returns `(enterEventMode, terminateSimulation)` (see the
    /// module documentation).
    pub fn me_completed_step(&mut self) -> FmiResult<(Status, bool, bool)> {
        let mut g = [0.0; MAX_EVENTS];
        self.me_events(&mut g)?;
        let me = self.core.me;
        if me.g_ref_valid && (0..N_EVENTS).any(|i| crossed(me.g_ref[i], g[i])) {
            // a state event for the host to locate; the update is event mode's
            return Ok((Status::Ok, false, false));
        }
        let (t, y0) = (self.core.time, self.core.y);
        let plant = self.me_plant()?;
        let before = plant.switching();
        let mut y = y0;
        plant.on_accepted(t, &mut y);
        let switched = plant.switching() != before;
        let mut g_after = [0.0; MAX_EVENTS];
        plant.events(t, &y, &mut g_after[..N_EVENTS]);
        let log = plant.take_events();
        self.log_model_events(&log);
        let moved = y.iter().zip(&y0).any(|(a, b)| a.to_bits() != b.to_bits());
        let flipped = (0..N_EVENTS).any(|i| crossed(g[i], g_after[i]));
        self.core.y = y;
        self.core.me.values_changed |= moved;
        self.core.me.g_ref = g_after;
        self.core.me.g_ref_valid = true;
        self.core.outputs_valid = false;
        Ok((Status::Ok, moved || switched || flipped, false))
    }
}

impl Instance {
    /// `fmi2GetDirectionalDerivative` (Model Exchange): `dv_unknown = J · dv_known` with
    /// `J[i][j] = ∂der(state_i)/∂state_j`, the unknowns state derivatives and the knowns states
    /// (value references of `der(state.*)` and `state.*`). `J` is the model's own forward-
    /// difference Jacobian (`solver::fdjac::jacobian_fd`, the one the stiff option forms:
    /// increments √ε·max(|y_j|, 1) of the per-unit state), in the FMU's units.
    pub fn me_directional_derivative(&mut self, unknowns: &[u32], knowns: &[u32], dv_known: &[f64], dv_unknown: &mut [f64]) -> FmiResult {
        if self.interface != super::state::Interface::ModelExchange {
            return Err(Failure::error(
                "directional derivatives are provided in Model Exchange only (CoSimulation: providesDirectionalDerivative=\"false\")",
            ));
        }
        let index = |vr: u32, base: u32, what: &str| -> FmiResult<usize> {
            vr.checked_sub(base).map(|i| i as usize).filter(|&i| i < N_STATES).ok_or_else(|| {
                let name = find(vr).map_or("an unknown value reference", |v| v.name);
                Failure::error(format!("value reference {vr} ({name}) is not {what}: the directional derivatives are those of the state derivatives der(state.*) with respect to the states state.*"))
            })
        };
        let rows = unknowns.iter().map(|&vr| index(vr, states::DER_VR, "a state derivative")).collect::<FmiResult<Vec<_>>>()?;
        let cols = knowns.iter().map(|&vr| index(vr, states::STATE_VR, "a state")).collect::<FmiResult<Vec<_>>>()?;
        if let Some(j) = dv_known.iter().position(|v| !v.is_finite()) {
            return Err(Failure::error(format!("dvKnown[{j}] = {}: not a finite number", G(dv_known[j]))));
        }
        let (t, y) = (self.core.time, self.core.y);
        let p = self.me_plant()?;
        let k = states::scales(p.bases());
        let mut f0 = [0.0; N_STATES];
        p.rhs(t, &y, &mut f0).map_err(|m| Failure::error(format!("the right-hand side failed: {m}")))?;
        let mut jac = [[0.0; N_STATES]; N_STATES];
        let (mut f_t, mut n) = ([0.0; N_STATES], 0);
        crate::solver::fdjac::jacobian_fd(&*p, t, &y, &f0, &mut jac, &mut f_t, &mut n)
            .map_err(|m| Failure::error(format!("the Jacobian failed: {m}")))?;
        for (o, &i) in dv_unknown.iter_mut().zip(&rows) {
            *o = cols.iter().zip(dv_known).map(|(&j, &v)| jac[i][j] * k[i] / k[j] * v).sum();
        }
        Ok(Status::Ok)
    }
}
