//! `vessel.preset` = 2: the DP vessel of the Open Simulation Platform's dp-ship demo (OSOM,
//! examples/osp/dp-ship/), with a plant sized to the demo's thrust demand.
//!
//! Particulars from OSOM's own parameters (its modelDescription.xml and the demo's README):
//! L = 107 m, B = 22 m, draught 5 m, mass 2 365 t; thrusters at OSOM's points of attack
//! `rb_T1_b` = (−53, −7) m (port main), `rb_T2_b` = (−53, +7) m (starboard main), `rb_T3_b` =
//! (+45, 0) m (bow tunnel), body frame from the reference point (x forward, y starboard). (The
//! demo's thrust allocation ThMPC assumes (−45, ∓7) m and +53 m; the vessel's own geometry is
//! taken here.) The service speed is not given by OSOM: 12 kn is assumed (a 107 m supply
//! vessel); it only sets the per-unit bases, not the DP behaviour.
//!
//! Sizing rule (stated; the measured demand is from the ideal-thruster demo, 600 s: station
//! keeping against OSOM's 0.2 m/s current and 1.5 m waves, then a 5 m move north,
//! `scripts/dp-demo --ideal-only`):
//! * **pods**: the bollard thrust at rated motor torque, `T_r = (a_T/a_Q) K_P F_b` (the
//!   propeller law of docs/model.md §10 at v_A = 0), is [`POD_MARGIN`] × the largest thrust
//!   ThMPC commanded of a main thruster ([`T_CMD_PEAK_N`]); `F_b = η_D N_PROP P_M / v0` with the
//!   example vessel's η_D, so `P_M = T_r v0 / ((a_T/a_Q) K_P η_D N_PROP)`;
//! * **bow tunnel thruster**: power share K_TR = [`K_TR`] of the propulsion power (ThMPC asks
//!   almost nothing of it in this demo: < 0.3 kN), at x = +45/107 L;
//! * **generator sets**: two; the move's peak electrical demand `P_peak = N_PROP P_shaft(T_move)
//!   / η_drive + P_hotel + P_bow,idle` (bollard law, [`T_MOVE_N`] per pod, [`ETA_DRIVE`], the bow
//!   thruster running idle, [`BOW_IDLE_SHARE`]) is carried by one
//!   set only up to [`ONE_SET_SHARE`]: `P_limit · P_set = ONE_SET_SHARE · P_peak`. So the move's
//!   peak needs both sets (with one set the PMS must limit the thrusters), two sets carry it
//!   with `2 · ONE_SET_SHARE − 1` to spare, and one set still carries the station keeping
//!   ([`T_HOLD_N`] per pod, 0.865 of the peak), so that after a set trips the vessel can
//!   recover its position once the move is over;
//! * hotel load [`HOTEL_SHARE`] of the propulsion power, power factor 0.8.

use super::params::Params;
use crate::model::hydro::{hull, propeller, rudder};
use crate::model::io::N_PROP;
use crate::units::KNOT;

/// `vessel.preset` of the DP vessel.
pub const DP_VESSEL: i32 = 2;
/// Length (m), OSOM `L_ship`.
pub const L: f64 = 107.0;
/// Beam (m), OSOM `B_ship`.
pub const B: f64 = 22.0;
/// Draught (m), the demo's README (Table 2).
pub const DRAFT: f64 = 5.0;
/// Mass (kg), OSOM `m_ship`.
pub const MASS: f64 = 2.365e6;
/// Assumed service speed (m/s): 12 kn.
pub const V0: f64 = 12.0 * KNOT;
/// Main thrusters' x (m from the reference point), OSOM `rb_T1_b[1]`, `rb_T2_b[1]`.
pub const X_MAIN_M: f64 = -53.0;
/// Main thrusters' |y| (m), OSOM `rb_T1_b[2]` = −7 (port), `rb_T2_b[2]` = +7 (starboard).
pub const Y_MAIN_M: f64 = 7.0;
/// Bow tunnel thruster's x (m), OSOM `rb_T3_b[1]`.
pub const X_BOW_M: f64 = 45.0;
/// Largest thrust ThMPC commanded of one main thruster in the ideal demo (N): 20 766 N
/// (F1c; F2c 20 753 N), during the first minute, when the vessel is caught from the current.
pub const T_CMD_PEAK_N: f64 = 20.8e3;
/// Largest thrust commanded of one main thruster during the move (t = 200 … 600 s) (N):
/// 16 070 N (F1c; F2c 16 052 N), sampled every 0.2 s.
pub const T_MOVE_N: f64 = 16.1e3;
/// Mean thrust commanded of one main thruster while holding station before the move
/// (t = 100 … 200 s) (N): 13 979 N (F1c; F2c 13 966 N).
pub const T_HOLD_N: f64 = 14.0e3;
/// Pod rating over the peak command (1).
pub const POD_MARGIN: f64 = 1.5;
/// Bow thruster power share (1).
pub const K_TR: f64 = 0.2;
/// Share of the move's peak demand one set carries at the PMS limit (1).
pub const ONE_SET_SHARE: f64 = 0.93;
/// Motor and converter efficiency of the set sizing (1): 0.953 measured in the coupled run
/// (pod 1 at 11.7 kN: P_shaft 52.5 kW, P_in 55.1 kW).
pub const ETA_DRIVE: f64 = 0.95;
/// The bow thruster running idle (zero pitch) over its rating (1): 11.4 kW of 114 kW measured
/// in the coupled run (blade drag k_Q0 and the motor's no-load losses).
pub const BOW_IDLE_SHARE: f64 = 0.1;
/// Hotel load over the propulsion power (1).
pub const HOTEL_SHARE: f64 = 0.1;

/// OSOM's particulars for the hull estimate (k_zz = 0.25 L, C_D = 0.9 as the example vessel).
pub fn particulars() -> hull::Particulars {
    hull::Particulars {
        length: L,
        beam: B,
        draft: DRAFT,
        displacement: MASS,
        v0: V0,
        rho: 1025.0,
        gyration_ratio: 0.25,
        cross_flow_cd: 0.9,
    }
}

/// Bollard thrust of one pod at rated motor torque over the force base share, `(a_T/a_Q) K_P`
/// (1), from the propeller law itself at v_A = 0.
fn bollard_thrust_per_force_base(p: &propeller::Params) -> f64 {
    let (t1, q1) = propeller::thrust_torque(p, 1.0, 0.0);
    p.k_p * t1 / q1
}

/// Shaft power (W) of a pod delivering useful thrust `t_n` (N) at rest, rated `p_m` (W), with
/// bollard thrust `t_r` (N) at rated torque: ω̄² = (T/T_r)/q₁, P = q₁ ω̄³ P_M.
pub fn bollard_shaft_power(p: &propeller::Params, p_m: f64, t_r: f64, t_n: f64) -> f64 {
    let (_, q1) = propeller::thrust_torque(p, 1.0, 0.0);
    let w = (t_n / t_r / q1).sqrt();
    q1 * w.powi(3) * p_m
}

/// The DP vessel's parameters (module doc).
pub fn dp_vessel() -> Params {
    let mut p = Params { vessel_preset: DP_VESSEL, ..Params::default() };
    let eta_d = p.ship.eta_d;
    // pods: rated so that the bollard thrust at rated torque is POD_MARGIN × the peak command
    let t_r = POD_MARGIN * T_CMD_PEAK_N;
    let p_m = t_r * V0 / (bollard_thrust_per_force_base(&p.propeller) * eta_d * N_PROP as f64);
    let m = &mut p.prop_motor;
    let t_mech = m.j_kg_m2 * m.omega_rated_rad_s().powi(2) / m.p_rated_w;
    m.p_rated_w = p_m;
    m.j_kg_m2 = t_mech * p_m / m.omega_rated_rad_s().powi(2);
    p.ship = super::params::ShipParams { length: L, beam: B, draft: DRAFT, displacement: MASS, v0: V0, eta_d };
    let part = particulars();
    let f_b = p.ship.force_base(&p.prop_motor);
    // the strut and housing scaled with the rating (area ∝ P^(2/3), geometric similarity)
    let area = rudder::POD_LATERAL_AREA_M2 * (p_m / 1620.0e3).powf(2.0 / 3.0);
    let stbd = rudder::PodParams::estimate(&part, f_b, X_MAIN_M / L, Y_MAIN_M / L, area, rudder::POD_ASPECT_RATIO);
    p.pod = [stbd.mirrored(), stbd];
    // bow tunnel thruster
    p.plant.k_tr = K_TR;
    p.plant.k_tr_stern = 0.0;
    p.thruster[0].x_h = X_BOW_M / L;
    // hotel load, then the sets (rated electrical power S cos φ = engine power, as the default)
    p.plant.p_hotel_w = HOTEL_SHARE * N_PROP as f64 * p_m;
    p.plant.q_hotel_var = 0.75 * p.plant.p_hotel_w;
    let p_set = ONE_SET_SHARE * peak_demand_w(&p) / p.pms.p_limit;
    let g = &mut p.genset;
    let w0 = g.n_rated_rpm * std::f64::consts::PI / 30.0;
    let h_s = g.j_kg_m2 * w0 * w0 / (2.0 * g.s_gen_va);
    let scale = p_set / g.p_engine_w;
    g.p_engine_w = p_set;
    g.s_gen_va *= scale;
    g.j_kg_m2 = 2.0 * h_s * g.s_gen_va / (w0 * w0);
    // the paper's hull estimated from the particulars, for the closed-ship mode
    p.hull = hull::estimate(&part, f_b);
    p
}

/// The electrical demand (W) of the sizing rule with thrust `t_n` (N) of each pod, for `p` =
/// [`dp_vessel`]: [`peak_demand_w`] at [`T_MOVE_N`], the station keeping at [`T_HOLD_N`].
pub fn demand_w(p: &Params, t_n: f64) -> f64 {
    let t_r = POD_MARGIN * T_CMD_PEAK_N;
    let bow_idle = BOW_IDLE_SHARE * p.plant.k_tr * N_PROP as f64 * p.prop_motor.p_rated_w;
    N_PROP as f64 * bollard_shaft_power(&p.propeller, p.prop_motor.p_rated_w, t_r, t_n) / ETA_DRIVE + p.plant.p_hotel_w + bow_idle
}

/// The move's peak electrical demand (W) of the sizing rule.
pub fn peak_demand_w(p: &Params) -> f64 {
    demand_w(p, T_MOVE_N)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Plant;

    #[test]
    fn the_pods_deliver_the_margin_over_the_peak_command_at_rated_torque() {
        let p = dp_vessel();
        let f_b = p.ship.force_base(&p.prop_motor);
        // the propeller law at rest, at the speed where its torque is the rated one
        let (_, q1) = propeller::thrust_torque(&p.propeller, 1.0, 0.0);
        let w = (1.0 / q1).sqrt();
        let (t, q) = propeller::thrust_torque(&p.propeller, w, 0.0);
        assert!((q - 1.0).abs() < 1e-12);
        let (useful, _) = propeller::thrust_si(&p.propeller, t, &crate::units::Bases { length: p.ship.length, speed: p.ship.v0, force: f_b });
        assert!((useful / T_CMD_PEAK_N - POD_MARGIN).abs() < 1e-9, "{useful}");
        // that point's shaft power is the rated power times the speed (torque 1)
        let p_r = bollard_shaft_power(&p.propeller, p.prop_motor.p_rated_w, useful, useful);
        assert!((p_r - w * p.prop_motor.p_rated_w).abs() < 1e-6 * p_r);
    }

    #[test]
    fn the_move_needs_both_sets_one_holds_station_and_the_bow_thruster_starts_only_with_two() {
        let p = dp_vessel();
        let cap1 = p.pms.p_limit * p.genset.p_engine_w;
        let peak = peak_demand_w(&p);
        let hold = demand_w(&p, T_HOLD_N);
        assert!(peak > cap1, "one set must not carry the move's peak: {peak} vs {cap1}");
        assert!(peak < 2.0 * cap1, "two sets carry it: {peak} vs {}", 2.0 * cap1);
        assert!(hold < cap1, "one set holds station: {hold} vs {cap1}");
        let need = crate::model::electrical::pms::start_power_needed(&p.pms, K_TR * N_PROP as f64 * p.prop_motor.p_rated_w);
        // two sets have room for the start even at the move's peak; one set holding station not
        assert!(2.0 * cap1 - peak >= need, "{} < {need}", 2.0 * cap1 - peak);
        assert!(cap1 - hold < need, "{} >= {need}", cap1 - hold);
    }

    #[test]
    fn the_layout_is_osoms_and_the_plant_builds() {
        let p = dp_vessel();
        assert_eq!((p.ship.length, p.ship.beam, p.ship.draft, p.ship.displacement), (107.0, 22.0, 5.0, 2.365e6));
        assert!((p.pod[0].x_pod * L + 53.0).abs() < 1e-12 && (p.pod[1].x_pod * L + 53.0).abs() < 1e-12);
        assert!((p.pod[0].y_pod * L + 7.0).abs() < 1e-12, "pod 1 is the port one");
        assert!((p.pod[1].y_pod * L - 7.0).abs() < 1e-12);
        assert!((p.thruster[0].x_h * L - 45.0).abs() < 1e-12);
        Plant::new(p).expect("the DP vessel's plant builds");
    }
}
