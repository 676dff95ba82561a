//! One interface for the hull models (docs/mmg.md §1–§3): the paper's (P29)–(P34) (`hull.rs`)
//! and the MMG standard method (`mmg.rs`), selected by `hull.model`. The plant calls either the
//! same way, on its per-unit hull state (speeds on v0, yaw rate on v0/L, relative time
//! T = t v0/L) with the external forces of the units the model does not carry itself
//! (x, y on F_b, n on F_b L/2).

use crate::model::hydro::hull::{self, Forces, State};
use crate::model::io::{Inputs, N_PROP};
use super::params::Params;
pub use super::params::{MMG, PAPER};
use super::state::{layout, StateVec};
use crate::model::hydro::{mmg, propeller, tandem};
use crate::model::electrical::motor;
use crate::model::error::ModelError;
use crate::model::hydro::inflow::Inflow;
use crate::units::Bases;

/// Water density of the MMG ship (kg/m³): sea water, as the example vessel's particulars.
pub const RHO: f64 = 1025.0;

/// The actuators a hull model may carry itself.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Actuators {
    /// Propeller speed n (rev/s).
    pub n_rps: f64,
    /// Rudder angle δ (rad, + turns the bow to starboard).
    pub delta: f64,
}

/// A screw carried by the hull model.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Screw {
    /// Propeller thrust T (N).
    pub thrust_n: f64,
    /// Useful thrust (1 − t_P) T (N).
    pub useful_n: f64,
    /// Propeller torque Q (N m).
    pub torque_nm: f64,
}

/// The hull model the parameters select: `None` for the paper's hull (`hull.model` = 0), the
/// MMG hull for 1; also checks `vessel.u_start`.
pub fn from_params(p: &Params, bases: &Bases) -> Result<Option<MmgHull>, ModelError> {
    crate::model::math::non_negative("vessel.u_start", p.u_start)?;
    match p.hull_model {
        PAPER => Ok(None),
        MMG => {
            p.mmg.validate()?;
            let ship = mmg::Ship { length: p.ship.length, draft: p.ship.draft, mass: p.ship.displacement, rho: RHO, c: p.mmg };
            Ok(Some(MmgHull { ship, bases: *bases }))
        }
        k => Err(ModelError::BadParameter { name: "hull.model", value: f64::from(k), reason: "must be 0 (paper) or 1 (MMG)" }),
    }
}

/// Shaft speed n (rev/s) of the MMG screw: the propulsion motors drive it in tandem on one
/// rigid shaft (`tandem.rs`), so their speed states are equal and this is their mean.
pub fn shaft_rps(m: &motor::MotorParams, y: &StateVec) -> f64 {
    let mean = (0..N_PROP).map(|j| y[layout::OMEGA_M + j]).sum::<f64>() / N_PROP as f64;
    mean * m.n_rated_rpm / 60.0
}

/// One motor's share of the tandem-driven screw: (P̄_e, M̄_P) in the plant's per-unit, the
/// useful thrust on K_P F_b (so that K_P P̄_e F_b = useful/N_PROP) and the torque Q/N_PROP on
/// the motor's rated torque P_r/ω_r.
pub fn tandem_share(prop: &propeller::Params, m: &motor::MotorParams, b: &Bases, s: Screw) -> (f64, f64) {
    let n = N_PROP as f64;
    let q_rated = m.p_rated_w / m.omega_rated_rad_s();
    (s.useful_n / (n * prop.k_p * b.force), s.torque_nm / (n * q_rated))
}

/// With `vessel.u_start` > 0: the ship running straight ahead at that speed and the propulsion
/// drives at their input α_set (converter frequency and motor speed; the tandem shaft of the
/// MMG screw at [`tandem::start_speed`]), so that an approach run starts in (near) equilibrium.
pub fn approach_state(p: &Params, u: &Inputs, y: &mut StateVec) {
    if p.u_start > 0.0 {
        y[layout::HULL] = p.u_start / p.ship.v0;
        y[layout::ALPHA..layout::ALPHA + N_PROP].copy_from_slice(&u.alpha_set);
        if p.hull_model == MMG && p.mmg.d_p > 0.0 {
            // the tandem drive's one shaft (tandem.rs)
            y[layout::OMEGA_M..layout::OMEGA_M + N_PROP].fill(tandem::start_speed(&u.alpha_set));
        } else {
            y[layout::OMEGA_M..layout::OMEGA_M + N_PROP].copy_from_slice(&u.alpha_set);
        }
    }
}

/// A hull model.
pub trait HullModel {
    /// `d(state)/dT` under the external forces `ext` and the actuators `act`; `inflow` is
    /// [`Inflow::new`] of the same state's velocities (computed once per evaluation).
    fn derivatives(&self, s: &State, ext: &Forces, act: &Actuators, inflow: &Inflow) -> State;
    /// The screw the model carries itself at `n_rps`; `None` when the propulsion is outside
    /// the hull model (the paper's pods).
    fn own_propeller(&self, s: &State, n_rps: f64) -> Option<Screw>;
    /// Does the model carry the rudder itself (so the paper's (P35) is not added)?
    fn own_rudder(&self) -> bool;
    /// The loads of the actuators the model carries itself (its screw and rudder) at state
    /// `s`, per unit as the external forces; zero when it carries none (the paper's hull).
    fn own_actuator_loads(&self, _s: &State, _act: &Actuators) -> Forces {
        Forces::default()
    }
}

impl HullModel for hull::Params {
    fn derivatives(&self, s: &State, ext: &Forces, _act: &Actuators, inflow: &Inflow) -> State {
        hull::derivatives_in(self, s, ext, inflow)
    }
    fn own_propeller(&self, _s: &State, _n_rps: f64) -> Option<Screw> {
        None
    }
    fn own_rudder(&self) -> bool {
        false
    }
}

/// The MMG hull on the plant's per-unit state: the state's v̄y is the sway velocity at
/// midship (the MMG origin) and X̄1, Ȳ1 track midship.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MmgHull {
    /// The ship and its coefficients (SI).
    pub ship: mmg::Ship,
    /// The plant's bases.
    pub bases: Bases,
}

impl MmgHull {
    /// The per-unit state as SI velocities at midship.
    pub fn motion(&self, s: &State) -> mmg::Motion {
        let b = &self.bases;
        let f = |x: f64| if x.is_finite() { x } else { 0.0 };
        mmg::Motion { u: f(s.vx) * b.speed, v: f(s.vy) * b.speed, r: f(s.omega) * b.yaw_rate() }
    }
}

impl HullModel for MmgHull {
    fn derivatives(&self, s: &State, ext: &Forces, act: &Actuators, _inflow: &Inflow) -> State {
        let b = &self.bases;
        let m = self.motion(s);
        let l = self.ship.loads(&m, act.n_rps, act.delta);
        let fin = |x: f64| if x.is_finite() { x } else { 0.0 };
        let x = l.x + fin(ext.x) * b.force;
        let y = l.y + fin(ext.y) * b.force;
        let n = l.n + fin(ext.n) * b.moment();
        let (du, dv, dr) = self.ship.accelerations(&m, x, y, n);
        let k = b.length / (b.speed * b.speed);
        let (sn, cs) = fin(s.psi).sin_cos();
        let (vx, vy) = (fin(s.vx), fin(s.vy));
        State {
            vx: du * k,
            vy: dv * k,
            omega: dr * k * b.length,
            x1: vx * cs - vy * sn,
            y1: vx * sn + vy * cs,
            psi: fin(s.omega),
        }
    }
    fn own_propeller(&self, s: &State, n_rps: f64) -> Option<Screw> {
        if self.ship.c.d_p <= 0.0 {
            return None;
        }
        let l = self.ship.loads(&self.motion(s), n_rps, 0.0);
        Some(Screw { thrust_n: l.thrust, useful_n: (1.0 - self.ship.c.t_p) * l.thrust, torque_nm: l.torque })
    }
    fn own_rudder(&self) -> bool {
        self.ship.c.a_r > 0.0
    }
    /// The MMG loads less the bare hull's: the screw's useful thrust (1 − t_P) T and the
    /// rudder's X_R, Y_R, N_R (about midship, with the hull's share a_H of the rudder force).
    fn own_actuator_loads(&self, s: &State, act: &Actuators) -> Forces {
        let b = &self.bases;
        let m = self.motion(s);
        let l = self.ship.loads(&m, act.n_rps, act.delta);
        let (xh, yh, nh) = self.ship.hull(&m);
        let f = |x: f64| if x.is_finite() { x } else { 0.0 };
        Forces { x: f((l.x - xh) / b.force), y: f((l.y - yh) / b.force), n: f((l.n - nh) / b.moment()) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unknown_hull_model_or_a_negative_start_speed_is_refused() {
        let b = Bases { length: 65.1, speed: 6.7, force: 2.9e5 };
        let p = Params::default();
        assert!(from_params(&Params { hull_model: 2, ..p }, &b).is_err());
        assert!(from_params(&Params { u_start: -1.0, ..p }, &b).is_err());
        assert!(from_params(&p, &b).unwrap().is_none());
        assert!(from_params(&Params { hull_model: MMG, ..p }, &b).unwrap().is_some());
    }

    #[test]
    fn the_mmg_adapter_scales_time_and_forces_like_the_bases() {
        let bases = Bases { length: 320.0, speed: 7.97, force: 4.0e6 };
        let ship = mmg::Ship { length: 320.0, draft: 20.8, mass: 3.2e8, rho: 1025.0, c: mmg::Params::kvlcc2() };
        let h = MmgHull { ship, bases };
        let s = State { vx: 0.8, vy: -0.05, omega: 0.3, psi: 0.2, ..State::default() };
        let act = Actuators { n_rps: 1.6, delta: 0.3 };
        let ext = Forces { x: 0.1, y: 0.02, n: -0.01 };
        let d = h.derivatives(&s, &ext, &act, &Inflow::new(s.vx, s.vy, s.omega));
        // the same accelerations in SI straight from mmg.rs
        let m = h.motion(&s);
        let l = ship.loads(&m, 1.6, 0.3);
        let (du, dv, dr) = ship.accelerations(&m, l.x + 0.1 * 4.0e6, l.y + 0.02 * 4.0e6, l.n - 0.01 * bases.moment());
        let t = bases.time();
        assert!((d.vx / t * bases.speed - du).abs() < 1e-12 * du.abs().max(1e-9));
        assert!((d.vy / t * bases.speed - dv).abs() < 1e-12 * dv.abs().max(1e-9));
        assert!((d.omega / t * bases.yaw_rate() - dr).abs() < 1e-12 * dr.abs().max(1e-12));
        assert_eq!(d.psi, 0.3);
    }
}
