//! Steady-state initialisation (docs/model.md §16c): the operating point that the parameters,
//! the initial inputs and the initial speed define, solved by the damped Newton method of
//! [`crate::solver::newton`] on the plant's own right-hand side (with its pseudo-transient
//! continuation where a limiter saturated at the first guess leaves the Newton no direction),
//! so that a run that starts under way starts in equilibrium.
//!
//! * **When.** `init.steady` (default true) and the ship starts under way (`vessel.u_start` > 0)
//!   with a propulsion drive commanded (some `alpha_set` ≠ 0). At rest the start is the old one
//!   (drives stopped, the sets carrying the hotel load in their exact closed-form equilibrium,
//!   `genset::steady_state`): a start from rest is a run-up by the inputs' choice, and the
//!   paper's maneuver keeps its figures bit for bit. Under way with no drive commanded the ship
//!   coasts: there is no equilibrium under way, the old start is kept and the log says so.
//! * **Unknowns** ([`Plant::steady_unknowns`], one rule per line): every state, except the
//!   trajectory X̄1, Ȳ1, ψ (a moving ship's position and heading change at every equilibrium;
//!   the body-frame equations do not depend on them), the states of an absent thruster (they
//!   stay 0), the generator sets with an external grid (their derivatives are not computed)
//!   and the proportional AVR's unused integrator. The hull's speed is an unknown: the drives'
//!   set-points decide it; `vessel.u_start` is the Newton's first guess.
//! * **Discrete state.** The start interlocks, the PMS and the relays are decided at the guess,
//!   a commanded thruster that the guess has up to speed counted as running (its pitch
//!   interlock latched, its start released before the run); after the solve they are decided
//!   again at the solution, and the solve repeated until they agree.
//! * **Refusal.** No equilibrium (a load beyond the plant, the engine's rack at its limit) is a
//!   [`ModelError::NoSteadyState`] naming the Newton's reason and the plant's state at the
//!   last iterate.

use super::{layout, Plant, StateVec, N_STATES};
use crate::model::error::ModelError;
use crate::model::io::{N_PROP, N_THR};
use crate::model::electrical::genset;
use crate::model::hydro::{hull, thruster};
use crate::solver::{newton, System};

/// The Newton's tolerance: every solved derivative `|dy/dt|` at most this (per unit, or rad,
/// per second).
pub const TOL: f64 = 1e-9;
/// Most Newton iterations per solve.
pub const MAX_ITER: usize = 50;
/// Most solves until the discrete state agrees with the solution.
const MAX_ROUNDS: usize = 4;

/// What the steady-state initialisation did.
#[derive(Clone, Debug, PartialEq)]
pub enum Steady {
    /// `init.steady` = false or the ship starts at rest: the old start.
    Off,
    /// The old start, and why (for the log).
    Kept(String),
    /// Solved: the Newton's report (its last solve) and the solves made.
    Solved { report: newton::Report, rounds: usize },
}

impl Plant {
    /// Which states the steady-state solve determines; the others keep their start value.
    pub fn steady_unknowns(&self) -> [bool; N_STATES] {
        use layout::*;
        let mut u = [true; N_STATES];
        // the trajectory X̄1, Ȳ1, ψ: not equilibria of a moving ship
        u[HULL + 3..HULL + hull::N].fill(false);
        for h in (0..N_THR).filter(|&h| !self.d.thr_present[h]) {
            for base in [GAMMA_TH, PITCH, OMEGA_TH] {
                u[base + h] = false;
            }
        }
        // the tandem drive's motors turn one rigid shaft: motor 1's speed is the unknown, the
        // others follow it ([`Plant::steady_ties`])
        for (dst, _) in self.steady_ties() {
            u[dst] = false;
        }
        // the external hull (`external.rs`): the vessel's motion is an input, held
        if self.params.hull_external {
            u[HULL..HULL + hull::N].fill(false);
        }
        if self.params.grid.external {
            u[GEN..GEN + genset::N].fill(false);
        } else if !self.params.genset.avr_pi {
            u[GEN + 5] = false; // x_avr: no integrator (its derivative is 0)
        }
        u
    }

    /// States that the solve sets equal to another (`(state, equal to)`): the tandem shaft's
    /// motor speeds (each motor sees the mean torque, so their difference has no equation).
    pub fn steady_ties(&self) -> Vec<(usize, usize)> {
        if self.tandem() {
            (1..N_PROP).map(|j| (layout::OMEGA_M + j, layout::OMEGA_M)).collect()
        } else {
            Vec::new()
        }
    }

    /// The initial state and the discrete state at time `t` with the inputs held: the old start
    /// ([`Plant::initial_state`]), then with `init.steady` the steady operating point (module
    /// doc), then the discrete state at the start ([`Plant::set_inputs`]).
    pub fn initialize(&mut self, t: f64) -> Result<(StateVec, Steady), ModelError> {
        let mut y = self.initial_state()?;
        let steady = if !self.params.init_steady || self.params.u_start <= 0.0 {
            Steady::Off
        } else if !self.drive_commanded() {
            Steady::Kept(format!(
                "init.steady: vessel.u_start = {} m/s but no propulsion drive is commanded (alpha_set = 0, or thrust_set = 0 under plant.thrust_control): the ship coasts, no steady state under way; started as with init.steady = false",
                self.params.u_start
            ))
        } else {
            self.solve_steady(t, &mut y)?
        };
        let inputs = self.inputs;
        self.set_inputs(inputs, t, &mut y);
        Ok((y, steady))
    }

    /// Is a propulsion drive commanded: a converter frequency set-point, or under
    /// `plant.thrust_control` a pod's thrust set-point (finite and non-zero)?
    fn drive_commanded(&self) -> bool {
        let set = if self.thrust_mode() { &self.inputs.thrust_set } else { &self.inputs.alpha_set };
        set.iter().any(|&a| a != 0.0 && a.is_finite())
    }

    /// The Newton's first guess: the old start with the servos at their set-points and a
    /// commanded thruster at its starter's command and near its rated speed.
    pub(super) fn steady_guess(&self, y: &mut StateVec) {
        use layout::*;
        for j in 0..N_PROP {
            y[AZIMUTH + j] = if self.azimuth_set(j).is_finite() { self.azimuth_set(j) } else { 0.0 };
        }
        let r = self.rudder_set();
        y[RUDDER] = if r.is_finite() { r.clamp(-self.params.rudder.angle_max, self.params.rudder.angle_max) } else { 0.0 };
        for h in (0..N_THR).filter(|&h| self.d.thr_present[h]) {
            let g = self.inputs.thr_gamma_set[h];
            if g > 0.0 && g.is_finite() {
                let pd = self.d.thr[h].pd_max;
                y[GAMMA_TH + h] = g.min(1.0);
                y[OMEGA_TH + h] = 1.0 - self.d.thr_motor[h].s_r;
                let p = self.inputs.thr_pitch_set[h];
                y[PITCH + h] = if p.is_finite() { p.clamp(-pd, pd) } else { 0.0 };
            }
        }
    }

    /// A copy of the plant with its discrete state decided at `y` (time `t`): where a
    /// commanded thruster is up to speed its pitch interlock is latched and its start counts as
    /// released (it started before the run: the PMS's start interlock judges starts, and a
    /// released start stays released while it is commanded); then the other starts, the PMS
    /// and the relays ([`Plant::set_inputs`] on a copy of `y`).
    pub(super) fn steady_probe(&self, t: f64, y: &StateVec) -> Plant {
        let mut p = self.clone();
        for h in (0..N_THR).filter(|&h| self.d.thr_present[h]) {
            let running = thruster::ready(&self.d.thr[h], y[layout::OMEGA_TH + h], y[layout::GAMMA_TH + h]);
            p.thr_ready[h] = running;
            p.sw.thr_permit[h] = running && self.inputs.thr_gamma_set[h] > 0.0;
        }
        let mut yc = *y;
        p.set_inputs(self.inputs, t, &mut yc);
        p
    }

    /// The steady operating point from the old start `y` (module doc); `y` becomes it and the
    /// pitch interlocks are set to agree with it.
    fn solve_steady(&mut self, t: f64, y: &mut StateVec) -> Result<Steady, ModelError> {
        self.steady_guess(y);
        let unknown = self.steady_unknowns();
        let settings = newton::Settings { tol: TOL, max_iter: MAX_ITER };
        let ties = self.steady_ties();
        tie(&ties, y);
        let mut probe = self.steady_probe(t, y);
        for round in 1..=MAX_ROUNDS {
            let view = Tied { plant: &probe, ties: &ties };
            let report = newton::solve(&view, t, y, &unknown, &settings).map_err(|e| self.refusal(&probe, y, &e))?;
            tie(&ties, y);
            let next = self.steady_probe(t, y);
            if next.sw == probe.sw && next.thr_ready == probe.thr_ready {
                next.within_limits(y)?;
                self.thr_ready = next.thr_ready;
                self.sw.thr_permit = next.sw.thr_permit;
                return Ok(Steady::Solved { report, rounds: round });
            }
            probe = next;
        }
        Err(ModelError::NoSteadyState {
            component: "plant",
            reason: format!("init.steady: the discrete state (interlocks, PMS, relays) does not settle in {MAX_ROUNDS} solves"),
        })
    }

    /// Refuses a root outside the states' limits: the governor clips the rack's rate at
    /// `ξ_max` and the exciter the field at its ceiling, so a root beyond them satisfies the
    /// equations but is no operating point (the load is beyond the plant).
    fn within_limits(&self, y: &StateVec) -> Result<(), ModelError> {
        let g = &self.params.genset;
        let gs = genset::State::from_slice(&y[layout::GEN..layout::GEN + genset::N]).unwrap_or_default();
        let out = self.outputs(0.0, y);
        let bad = if self.params.grid.external {
            None
        } else if gs.xi > g.xi_max + 1e-9 {
            Some(format!("the engines' rack {:.4} is above xi_max = {}", gs.xi, g.xi_max))
        } else if gs.xi < 0.0 {
            Some(format!("the engines' rack {:.4} is below 0 (reverse power)", gs.xi))
        } else if gs.e_fd > g.e_fd_max + 1e-9 || gs.e_fd < g.e_fd_min - 1e-9 {
            Some(format!("the field voltage E_fd = {:.4} pu is outside the ceiling [{}, {}]", gs.e_fd, g.e_fd_min, g.e_fd_max))
        } else {
            None
        };
        match bad {
            None => Ok(()),
            Some(why) => Err(ModelError::NoSteadyState {
                component: "plant",
                reason: format!(
                    "init.steady: no operating point for these parameters, inputs and vessel.u_start: the load is beyond the plant: {why} ({:.0} kW on {} set(s) of {:.0} kW rated, bus {:.2} Hz); init.steady = false starts without it",
                    out.load_p_w / 1e3,
                    out.pms.n_online,
                    self.d.p_set_w / 1e3,
                    out.bus_f_hz
                ),
            }),
        }
    }

    /// The refusal of a failed solve: the Newton's reason and the plant at its last iterate.
    fn refusal(&self, probe: &Plant, y: &StateVec, e: &newton::Failure) -> ModelError {
        let out = probe.outputs(0.0, y);
        let g = &out.genset[0];
        let n_on = out.pms.n_online;
        let rated_w = f64::from(n_on.max(0)) * self.d.p_set_w;
        let verdict = if out.load_p_w > rated_w || g.rack_pu >= self.params.genset.xi_max {
            format!("the load is beyond the plant ({:.0} kW asked of {:.0} kW rated on the bus)", out.load_p_w / 1e3, rated_w / 1e3)
        } else {
            "the solve failed".to_string()
        };
        ModelError::NoSteadyState {
            component: "plant",
            reason: format!(
                "init.steady: no operating point for these parameters, inputs and vessel.u_start: {verdict}: {e} ({}); at the last iterate the load is {:.0} kW on {n_on} set(s) of {:.0} kW rated, rack {:.3} of {:.3}, E_fd {:.3} pu, bus {:.2} Hz, speed {:.2} m/s; init.steady = false starts without it",
                state_name(e),
                out.load_p_w / 1e3,
                self.d.p_set_w / 1e3,
                g.rack_pu,
                self.params.genset.xi_max,
                g.e_fd_pu,
                out.bus_f_hz,
                out.u,
            ),
        }
    }
}

/// Sets every tied state to the one it follows.
fn tie(ties: &[(usize, usize)], y: &mut StateVec) {
    for &(dst, src) in ties {
        y[dst] = y[src];
    }
}

/// The plant as the Newton sees it: the tied states follow theirs before every evaluation.
struct Tied<'a> {
    plant: &'a Plant,
    ties: &'a [(usize, usize)],
}

impl System<N_STATES> for Tied<'_> {
    fn rhs(&self, t: f64, y: &StateVec, dydt: &mut StateVec) -> Result<(), String> {
        let mut yt = *y;
        tie(self.ties, &mut yt);
        self.plant.rhs(t, &yt, dydt)
    }
}

/// The state a failure names, as docs/model.md §2.1 does.
fn state_name(e: &newton::Failure) -> &'static str {
    let j = match e {
        newton::Failure::NoDecrease { worst, .. } | newton::Failure::NotConverged { worst, .. } => *worst,
        newton::Failure::NotFinite { component } => *component,
        _ => return "no single state",
    };
    const NAMES: [&str; N_STATES] = [
        "genset speed", "genset rack", "governor feedback y_is", "E'_q", "E_fd", "AVR integrator",
        "converter 1 alpha", "converter 2 alpha", "motor 1 speed", "motor 2 speed", "pod 1 azimuth", "pod 2 azimuth",
        "bow starter gamma", "stern starter gamma", "bow pitch", "stern pitch", "bow motor speed", "stern motor speed",
        "rudder", "surge v_x", "sway v_y", "yaw rate", "X1", "Y1", "heading",
    ];
    NAMES.get(j).copied().unwrap_or("?")
}
