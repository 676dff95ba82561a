//! The external-hull mode (`hull.external`, docs/model.md §13b): the FMU is the power and
//! propulsion plant of a vessel model it does not contain.
//!
//! * The vessel's motion comes in (`Inputs::vessel`: u, v in the body frame or, with
//!   `vessel.velocity_frame` = 1, the earth frame north/east; r; ψ) and is written into the
//!   hull's state at every communication point ([`Plant::impose_vessel`]). The hull's
//!   velocities and heading then carry no dynamics (derivatives 0): they are held over the
//!   communication step like every other input, and the advance speed of the pods' propellers,
//!   the pods' and rudder's inflow, the thrusters' axial inflow and suction see them.
//! * The position X̄1, Ȳ1 integrates the held velocities rotated by the held heading (dead
//!   reckoning, (P29)–(P31)'s kinematic rows only), so `ship.x`, `ship.y` and the maneuver
//!   indicators stay coherent with the inputs; the vessel model's own position is the one
//!   of record.
//! * Every actuator's delivered force goes out (`ActuatorsOut`, per pod and thruster in
//!   `PropulsionOut`, `ThrusterOut`); the same sums are given in the closed-ship mode, where
//!   they are what the FMU's own hull gets.
//!
//! With the MMG hull (`hull.model` = 1) the screw and the rudder are part of the hull model's
//! own loads; in external mode (and in the totals of the closed ship) they count as actuator
//! loads: the MMG loads less the bare hull's ([`hull_model::HullModel::own_actuator_loads`]),
//! about the MMG origin, midship, which is then the reference point of the hull's state and of
//! every moment.

use super::{layout, Params, Plant, StateVec};
use crate::model::error::ModelError;
use crate::model::hydro::hull::{self, Forces};
use crate::model::io::{ActuatorsOut, VesselIn};
use crate::model::math::finite_or_zero;
use crate::units::Bases;

/// Largest |vessel.u|, |vessel.v| accepted (m/s, the declared range of the inputs): 20 m/s
/// = 39 kn, above the service speed of any ship this model's hull forms and propeller data
/// describe; beyond it the FMU refuses the value (fmi2Error, logged).
pub const U_MAX_M_S: f64 = 20.0;
/// Largest |vessel.r| accepted (rad/s, declared range): 0.5 rad/s = 28.6 °/s, several times
/// the yaw rate of a small vessel's hardest turn.
pub const R_MAX_RAD_S: f64 = 0.5;
/// Largest |vessel.psi| accepted (rad, declared range): an unwrapped heading of 1000 turns.
pub const PSI_MAX_RAD: f64 = 2000.0 * std::f64::consts::PI;

/// `vessel.velocity_frame` = 0: u, v are surge and sway (body frame).
pub const FRAME_BODY: i32 = 0;
/// `vessel.velocity_frame` = 1: u, v are the north and east velocities (earth frame).
pub const FRAME_NED: i32 = 1;

/// Checks the external-hull parameters.
pub(super) fn validate(p: &Params) -> Result<(), ModelError> {
    if !matches!(p.velocity_frame, FRAME_BODY | FRAME_NED) {
        return Err(ModelError::BadParameter {
            name: "vessel.velocity_frame",
            value: f64::from(p.velocity_frame),
            reason: "must be 0 (body frame: surge, sway) or 1 (earth frame: north, east)",
        });
    }
    Ok(())
}

/// The vessel's motion in the hull's per-unit state: (v̄x, v̄y, Ω̄, ψ), body frame. A
/// non-finite value reads as 0 (the FMI layer refuses one before it gets here).
pub(super) fn vessel_pu(v: &VesselIn, frame: i32, b: &Bases) -> (f64, f64, f64, f64) {
    let (u, w, r, psi) = (finite_or_zero(v.u), finite_or_zero(v.v), finite_or_zero(v.r), finite_or_zero(v.psi));
    let (u_b, v_b) = if frame == FRAME_NED {
        // earth (north, east) to body: the transpose of the rotation by ψ
        let (s, c) = psi.sin_cos();
        (u * c + w * s, -u * s + w * c)
    } else {
        (u, w)
    };
    (u_b / b.speed, v_b / b.speed, r / b.yaw_rate(), psi)
}

/// `d(state)/dT` of the hull in external mode: velocities and heading held, the position by
/// dead reckoning of the held velocities (the kinematic rows of (P29)–(P31)).
pub(super) fn derivatives(s: &hull::State) -> hull::State {
    let (vx, vy, psi) = (finite_or_zero(s.vx), finite_or_zero(s.vy), finite_or_zero(s.psi));
    let (sn, cs) = psi.sin_cos();
    hull::State { x1: vx * cs - vy * sn, y1: vx * sn + vy * cs, ..hull::State::default() }
}

/// The actuators' forces `f` (per unit: x, y on F_b, n on F_b L/2) in SI, body and earth frame
/// at heading `psi`.
pub(super) fn totals(f: &Forces, psi: f64, b: &Bases) -> ActuatorsOut {
    let (x, y) = (f.x * b.force, f.y * b.force);
    let (s, c) = finite_or_zero(psi).sin_cos();
    ActuatorsOut { x_n: x, y_n: y, n_n_m: f.n * b.moment(), f_north_n: x * c - y * s, f_east_n: x * s + y * c }
}

impl Plant {
    /// Is the hull external (`hull.external`)?
    pub(super) fn external_hull(&self) -> bool {
        self.params.hull_external
    }

    /// External hull: writes the vessel's motion of the held inputs into the hull's state
    /// (velocities and heading; the dead-reckoned position stays). Nothing otherwise.
    pub(super) fn impose_vessel(&self, y: &mut StateVec) {
        if !self.external_hull() {
            return;
        }
        let (vx, vy, om, psi) = vessel_pu(&self.inputs.vessel, self.params.velocity_frame, &self.d.bases);
        let h = layout::HULL;
        y[h] = vx;
        y[h + 1] = vy;
        y[h + 2] = om;
        y[h + 5] = psi;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::KNOT;

    fn bases() -> Bases {
        Bases { length: 65.1, speed: 13.0 * KNOT, force: 290.0e3 }
    }

    #[test]
    fn earth_frame_velocities_are_rotated_into_the_body_frame() {
        let b = bases();
        // heading east (ψ = 90°), moving east at 2 m/s and south at 1 m/s: surge 2, sway +1
        // (south is to starboard when heading east)
        let v = VesselIn { u: -1.0, v: 2.0, r: 0.01, psi: std::f64::consts::FRAC_PI_2 };
        let (vx, vy, om, psi) = vessel_pu(&v, FRAME_NED, &b);
        assert!((vx * b.speed - 2.0).abs() < 1e-12 && (vy * b.speed - 1.0).abs() < 1e-12, "{vx} {vy}");
        assert!((om * b.yaw_rate() - 0.01).abs() < 1e-15 && psi == v.psi);
        let (bx, by, _, _) = vessel_pu(&v, FRAME_BODY, &b);
        assert_eq!((bx * b.speed, by * b.speed), (-1.0, 2.0));
    }

    #[test]
    fn totals_rotate_into_the_earth_frame_and_carry_the_moment_base() {
        let b = bases();
        let t = totals(&Forces { x: 1.0, y: 0.5, n: 0.2 }, std::f64::consts::PI, &b);
        assert!((t.f_north_n + b.force).abs() < 1e-6 && (t.f_east_n + 0.5 * b.force).abs() < 1e-6, "{t:?}");
        assert!((t.n_n_m - 0.2 * b.force * b.length / 2.0).abs() < 1e-6);
    }

    #[test]
    fn the_held_motion_has_no_dynamics_and_the_position_is_dead_reckoned() {
        let s = hull::State { vx: 0.5, vy: 0.1, omega: 0.3, psi: 0.0, x1: 7.0, y1: 8.0 };
        let d = derivatives(&s);
        assert_eq!((d.vx, d.vy, d.omega, d.psi), (0.0, 0.0, 0.0, 0.0));
        assert_eq!((d.x1, d.y1), (0.5, 0.1));
    }

    #[test]
    fn a_bad_frame_is_refused() {
        let p = Params { velocity_frame: 2, ..Params::default() };
        let e = validate(&p).expect_err("frame 2");
        assert!(e.to_string().contains("vessel.velocity_frame"), "{e}");
        assert!(validate(&Params { hull_external: true, velocity_frame: FRAME_NED, ..Params::default() }).is_ok());
    }

    /// The closed ship's state with the drives running, turning and drifting, and the bow
    /// thruster on: the external plant given the same motion as inputs sees the same
    /// forces (advance speed, inflow, suction from the inputs) and its hull holds them.
    #[test]
    fn the_external_plant_given_the_closed_ships_motion_delivers_the_same_forces() {
        let p = Params { plant: crate::model::plant::PlantParams { k_tr: 0.15, ..Default::default() }, ..Params::default() };
        same_forces(p, true);
    }

    /// The same with the MMG hull (KVLCC2: its screw driven in tandem, its rudder at 10°): its
    /// own screw's and rudder's loads are in the totals.
    #[test]
    fn with_the_mmg_hull_its_own_screw_and_rudder_count_as_actuators() {
        let mut p = crate::model::ship::vessel::kvlcc2();
        p.plant.k_tr = 0.05;
        let (_, oc) = same_forces(p, false);
        // the pods carry no force (the tandem screw propels), the thruster is off: X is the
        // screw's, Y the rudder's
        assert!(oc.prop.iter().all(|o| o.fx_n == 0.0 && o.fy_n == 0.0) && oc.thr[0].side_force_n == 0.0);
        assert!(oc.actuators.x_n > 1e5, "the screw's useful thrust: {:?}", oc.actuators);
        assert!(oc.actuators.y_n.abs() > 1e4, "the rudder's force: {:?}", oc.actuators);
    }

    /// Builds the closed and the external plant of `p`, puts the closed one in a turning,
    /// drifting state with the drives (and, with `thruster`, the bow thruster) running, gives
    /// the external one the same motion in the earth frame, and checks that both deliver the
    /// same forces and that the external hull holds its motion. Returns the closed plant and its
    /// outputs.
    fn same_forces(p: Params, thruster: bool) -> (Plant, crate::model::io::Outputs) {
        use crate::model::io::N_PROP;
        use crate::model::plant::N_STATES;
        use crate::solver::System;
        let closed = Plant::new(p).expect("closed");
        let mut ext = Plant::new(Params { hull_external: true, velocity_frame: FRAME_NED, ..p }).expect("external");
        let mut y = closed.initial_state().expect("y0");
        for j in 0..N_PROP {
            y[layout::ALPHA + j] = 0.8;
            y[layout::OMEGA_M + j] = 0.8;
            y[layout::AZIMUTH + j] = 0.3;
        }
        y[layout::RUDDER] = 0.17;
        if thruster {
            y[layout::GAMMA_TH] = 1.0;
            y[layout::OMEGA_TH] = 0.98;
            y[layout::PITCH] = 1.0;
        }
        let h = layout::HULL;
        y[h..h + 6].copy_from_slice(&[0.45, 0.06, 0.2, 3.0, 1.0, 0.7]);
        let oc = closed.outputs(0.0, &y);
        let (s, c) = oc.psi.sin_cos();
        let vessel = VesselIn { u: oc.u * c - oc.v * s, v: oc.u * s + oc.v * c, r: oc.r, psi: oc.psi };
        let mut ye = y;
        ye[h..h + 3].fill(0.0);
        ye[h + 5] = 0.0;
        let inputs = crate::model::io::Inputs { vessel, ..ext.inputs };
        ext.set_inputs(inputs, 0.0, &mut ye);
        let oe = ext.outputs(0.0, &ye);
        let close = |a: f64, e: f64, what: &str| assert!((a - e).abs() <= 1e-9 * (1.0 + e.abs()), "{what}: {a} vs {e}");
        close(oe.actuators.x_n, oc.actuators.x_n, "X");
        close(oe.actuators.y_n, oc.actuators.y_n, "Y");
        close(oe.actuators.n_n_m, oc.actuators.n_n_m, "N");
        close(oe.thr[0].side_force_n, oc.thr[0].side_force_n, "side force");
        close(oe.prop[0].v_a, oc.prop[0].v_a, "advance speed");
        close(oe.prop[0].thrust_n, oc.prop[0].thrust_n, "thrust");
        assert!(!thruster || oc.thr[0].side_force_n.abs() > 1e3, "{:?}", oc.thr[0]);
        assert!(oc.actuators.n_n_m.abs() > 1e4, "{:?}", oc.actuators);
        // the pods' and thrusters' forces and points of attack add up to the totals
        let n_sum: f64 = (0..N_PROP).map(|j| oe.prop[j].x_attack_m * oe.prop[j].fy_n - oe.prop[j].y_attack_m * oe.prop[j].fx_n).sum::<f64>()
            + oe.thr[0].x_attack_m * oe.thr[0].side_force_n;
        if thruster {
            close(n_sum, oe.actuators.n_n_m, "moment of the point forces");
        }
        close(oe.actuators.f_north_n, oe.actuators.x_n * c - oe.actuators.y_n * s, "north");
        // the closed hull accelerates under these forces; the external one holds its motion
        let (mut dc, mut de) = ([0.0; N_STATES], [0.0; N_STATES]);
        closed.rhs(0.0, &y, &mut dc).expect("rhs");
        ext.rhs(0.0, &ye, &mut de).expect("rhs");
        assert!(dc[h + 2].abs() > 1e-4, "closed yaw acceleration {}", dc[h + 2]);
        assert_eq!((de[h], de[h + 1], de[h + 2], de[h + 5]), (0.0, 0.0, 0.0, 0.0));
        close(de[h + 3], dc[h + 3], "dead reckoning north");
        close(de[h + 4], dc[h + 4], "dead reckoning east");
        (closed, oc)
    }
}
