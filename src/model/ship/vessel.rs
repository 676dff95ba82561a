//! Vessel presets (docs/mmg.md §4), selected by `vessel.preset`:
//! * 0 — the example vessel "Arcticaborg" of the paper (Yarovenko et al.): the defaults of
//!   [`Params::default`], paper hull (P29)–(P34), two pods, bow thruster;
//! * 1 — KVLCC2 at full scale with the MMG standard method: particulars and MMG coefficients of
//!   Yasukawa & Yoshimura (2015), J Mar Sci Technol 20:37–52, Tables 1–4 (the same tanker as
//!   the SIMMAN 2008 workshop's KVLCC2; its free-running case: 15.5 kn approach, propeller
//!   at the self-propulsion rpm held constant, rudder rate 2.32 °/s). One propeller on the
//!   centreline with the rudder behind it; the two propulsion circuits of the plant drive
//!   that one shaft as a tandem pair (each motor carries half its torque), and the drive
//!   and the generator sets are sized to the propulsion power at that point (the
//!   hydrodynamics are what is validated; the electrical plant is a consistent load);
//! * 2 — the DP vessel of the Open Simulation Platform's dp-ship demo (OSOM: 107 m, 22 m, 5 m),
//!   two azimuth pods and a bow tunnel thruster, the plant sized to the demo's thrust demand
//!   (`vessel_dp.rs`).

use super::params::Params;
use crate::model::hydro::{hull, mmg};
use super::hull_model;
use crate::model::error::ModelError;
use crate::model::io::N_PROP;
use crate::units::KNOT;

/// `vessel.preset` of the example vessel.
pub const ARCTICABORG: i32 = 0;
/// `vessel.preset` of KVLCC2.
pub const KVLCC2: i32 = 1;

/// KVLCC2 full-scale particulars (Yasukawa & Yoshimura 2015, Table 1): L_pp 320 m, B 58 m,
/// d 20.8 m, ∇ 312 600 m³ (sea water 1025 kg/m³).
pub const KVLCC2_L: f64 = 320.0;
/// Beam B (m).
pub const KVLCC2_B: f64 = 58.0;
/// Draft d (m).
pub const KVLCC2_D: f64 = 20.8;
/// Displaced volume ∇ (m³).
pub const KVLCC2_VOLUME: f64 = 312_600.0;
/// Approach speed of the free-running tests (m/s): 15.5 kn.
pub const KVLCC2_U0: f64 = 15.5 * KNOT;
/// Motor rating over the self-propulsion shaft power (1): room for the torque rise in a
/// turn (speed loss lowers J) so that the drive holds the rpm, as the tests prescribe.
pub const KVLCC2_POWER_MARGIN: f64 = 1.5;

/// The parameters of preset `preset`, or an error naming the parameter.
pub fn preset(preset: i32) -> Result<Params, ModelError> {
    match preset {
        ARCTICABORG => Ok(Params::default()),
        KVLCC2 => Ok(kvlcc2()),
        super::vessel_dp::DP_VESSEL => Ok(super::vessel_dp::dp_vessel()),
        _ => Err(ModelError::BadParameter { name: "vessel.preset", value: f64::from(preset), reason: "must be 0 (Arcticaborg), 1 (KVLCC2) or 2 (DP vessel)" }),
    }
}

/// The KVLCC2 ship of the MMG model (SI).
pub fn kvlcc2_ship() -> mmg::Ship {
    let rho = 1025.0;
    mmg::Ship { length: KVLCC2_L, draft: KVLCC2_D, mass: rho * KVLCC2_VOLUME, rho, c: mmg::Params::kvlcc2() }
}

/// The KVLCC2 preset: see the module doc.
pub fn kvlcc2() -> Params {
    let mut p = Params::default();
    let ship = kvlcc2_ship();
    let u0 = KVLCC2_U0;
    let n_sp = ship.self_propulsion_rps(u0);
    let straight = ship.loads(&mmg::Motion { u: u0, v: 0.0, r: 0.0 }, n_sp, 0.0);
    let p_shaft = 2.0 * std::f64::consts::PI * n_sp * straight.torque;
    let resistance = ship.c.r0 * 0.5 * ship.rho * KVLCC2_L * KVLCC2_D * u0 * u0;

    p.vessel_preset = KVLCC2;
    p.hull_model = hull_model::MMG;
    p.mmg = ship.c;
    p.u_start = u0;

    // drive: two motors in tandem on the one shaft, rated at the margin, rated speed the
    // self-propulsion rpm; mechanical time constant J ω²/P = 2 s (propeller and entrained water)
    let m = &mut p.prop_motor;
    m.p_rated_w = KVLCC2_POWER_MARGIN * p_shaft / N_PROP as f64;
    // at α = 1 the motor carries 1/margin of its rated torque, so its slip is ≈ s_r/margin
    // instead of s_r: rate it so that this part-load speed is the self-propulsion rpm
    m.n_rated_rpm = 60.0 * n_sp * (1.0 - m.s_r) / (1.0 - m.s_r / KVLCC2_POWER_MARGIN);
    m.u_rated_v = 6600.0;
    let w = m.omega_rated_rad_s();
    m.j_kg_m2 = 2.0 * m.p_rated_w / (w * w);
    // the force base is the resistance at v0 (the paper's base, used by the thrusters)
    p.ship = super::params::ShipParams {
        length: KVLCC2_L,
        beam: KVLCC2_B,
        draft: KVLCC2_D,
        displacement: ship.mass,
        v0: u0,
        eta_d: resistance * u0 / (N_PROP as f64 * m.p_rated_w),
    };
    // generator sets: two, together 1.25 × the motors' rating (plus the hotel load)
    let g = &mut p.genset;
    let scale = 1.25 * N_PROP as f64 * p.prop_motor.p_rated_w / (crate::model::io::MAX_SETS as f64 * g.p_engine_w);
    let h_s = g.j_kg_m2 * (g.n_rated_rpm * std::f64::consts::PI / 30.0).powi(2) / (2.0 * g.s_gen_va);
    g.p_engine_w *= scale;
    g.s_gen_va *= scale;
    g.u_rated_v = 6600.0;
    g.j_kg_m2 = 2.0 * h_s * g.s_gen_va / (g.n_rated_rpm * std::f64::consts::PI / 30.0).powi(2);
    p.plant.p_hotel_w = 1.5e6;
    p.plant.q_hotel_var = 1.1e6;
    // no tunnel thrusters on the tanker
    p.plant.k_tr = 0.0;
    p.plant.k_tr_stern = 0.0;
    // steering gear of the free-running tests
    p.rudder.rate_max = 2.32f64.to_radians();
    p.rudder.angle_max = 35f64.to_radians();
    // the paper's hull estimated from the particulars, for hull.model = 0 on this ship
    let part = hull::Particulars {
        length: KVLCC2_L,
        beam: KVLCC2_B,
        draft: KVLCC2_D,
        displacement: ship.mass,
        v0: u0,
        rho: ship.rho,
        gyration_ratio: ship.c.k_zz,
        cross_flow_cd: 0.9,
    };
    p.hull = hull::estimate(&part, p.ship.force_base(&p.prop_motor));
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Plant;

    #[test]
    fn presets_build_plants_and_an_unknown_one_is_refused() {
        for k in [ARCTICABORG, KVLCC2, crate::model::ship::vessel_dp::DP_VESSEL] {
            let p = preset(k).expect("preset");
            Plant::new(p).expect("plant");
        }
        assert!(preset(3).is_err());
        assert_eq!(preset(0).unwrap(), Params::default());
    }

    #[test]
    fn the_zigzag_steers_kvlcc2_by_its_rudder_and_the_example_vessel_by_its_pods() {
        assert!(Plant::new(kvlcc2()).expect("plant").zigzag_by_rudder());
        assert!(!Plant::new(Params::default()).expect("plant").zigzag_by_rudder());
        // the MMG hull without a rudder (the example vessel's MMG defaults: A_R = 0) steers by the pods
        let p = Params { hull_model: hull_model::MMG, ..Params::default() };
        assert!(!Plant::new(p).expect("plant").zigzag_by_rudder());
    }

    #[test]
    fn kvlcc2_force_base_is_its_resistance_and_the_rpm_its_self_propulsion_point() {
        let p = kvlcc2();
        let ship = kvlcc2_ship();
        let r = ship.c.r0 * 0.5 * 1025.0 * 320.0 * 20.8 * KVLCC2_U0.powi(2);
        assert!((p.ship.force_base(&p.prop_motor) - r).abs() < 1e-6 * r);
        let n = ship.self_propulsion_rps(KVLCC2_U0);
        let l = ship.loads(&mmg::Motion { u: KVLCC2_U0, v: 0.0, r: 0.0 }, n, 0.0);
        assert!(l.x.abs() < 1e-6 * r);
        // the motors, rated at the margin, carry the self-propulsion torque at 1/margin
        let q_rated = p.prop_motor.p_rated_w / p.prop_motor.omega_rated_rad_s();
        let share = l.torque / (N_PROP as f64 * q_rated);
        assert!((share - 1.0 / KVLCC2_POWER_MARGIN).abs() < 0.01, "{share}");
    }
}
