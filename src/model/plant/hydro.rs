//! The hydrodynamics of one evaluation: the hull model in use ([`HullModel`]: the paper's hull
//! (P29)–(P34) or the MMG hull), its own screw if it has one, the rudder (P35), and the hull's
//! derivatives and the trajectory from the forces of the pods, thrusters and rudder.

use super::electrical::Network;
use super::{external, layout, Eval, Plant, StateVec};
use crate::model::ship::hull_model::{self, HullModel, Screw};
use crate::model::hydro::inflow::Inflow;
use crate::model::hydro::{hull, rudder};

/// The hull model of one evaluation and the external forces gathered on it.
pub(super) struct Hydro<'a> {
    /// The hull model in use.
    pub(super) model: &'a dyn HullModel,
    /// Shaft speed (rev/s) of the propulsion motors.
    pub(super) n_shaft: f64,
    /// The hull model's own screw (MMG), else `None` (the pods' propellers).
    pub(super) own_screw: Option<Screw>,
    /// External forces on the hull (per unit): pods, thrusters, rudder.
    pub(super) f_ext: hull::Forces,
    /// The inflow of the rudder and the pods, and the drift angle (computed once).
    pub(super) inflow: Inflow,
}

impl Plant {
    /// The hull model and its own screw at state `y`, no forces yet.
    pub(super) fn hydro(&self, y: &StateVec, n: &Network) -> Hydro<'_> {
        let model: &dyn HullModel = match &self.d.mmg {
            Some(m) => m,
            None => &self.d.hull,
        };
        let n_shaft = hull_model::shaft_rps(&self.params.prop_motor, y);
        let own_screw = model.own_propeller(&n.hs, n_shaft);
        let inflow = Inflow::new(n.hs.vx, n.hs.vy, n.hs.omega);
        Hydro { model, n_shaft, own_screw, f_ext: hull::Forces::default(), inflow }
    }

    /// Step 5 for the rudder and step 6: the hull's derivatives and (with `full`) the
    /// trajectory's outputs.
    pub(super) fn rudder_and_hull(&self, y: &StateVec, n: &Network, mut hy: Hydro, ev: &mut Eval, full: bool) {
        use layout::*;
        let b = &self.d.bases;
        let hs = &n.hs;
        let ra = y[RUDDER];
        ev.dy[RUDDER] = rudder::rudder_rate(&self.params.rudder, b, ra, self.rudder_set());
        if !hy.model.own_rudder() {
            hy.f_ext += rudder::rudder_forces_at(&self.params.rudder, ra, &hy.inflow);
        }
        let act = hull_model::Actuators { n_rps: hy.n_shaft, delta: ra };
        let dh = if self.external_hull() {
            // the vessel model integrates the hull (external.rs)
            external::derivatives(hs)
        } else {
            hy.model.derivatives(hs, &hy.f_ext, &act, &hy.inflow)
        };
        ev.dy[HULL..HULL + hull::N].copy_from_slice(&dh.to_array());
        if !full {
            return;
        }
        let out = &mut ev.out;
        // every actuator: the units outside the hull model and its own screw and rudder (MMG)
        out.actuators = external::totals(&(hy.f_ext + hy.model.own_actuator_loads(hs, &act)), hs.psi, b);
        out.rudder_angle = ra;
        out.x_m = hs.x1 * b.length;
        out.y_m = hs.y1 * b.length;
        out.psi = hs.psi;
        out.u = hs.vx * b.speed;
        out.v = hs.vy * b.speed;
        out.r = hs.omega * b.yaw_rate();
        out.speed = n.v_pu * b.speed;
        out.drift = hy.inflow.beta; // = hull::drift_angle(v̄x, v̄y)
        out.blackout = if n.external { n.blocked } else { n.n_on == 0 };
    }
}
