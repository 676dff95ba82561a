//! The plant's set-up: the checks of the whole parameter set and the quantities derived once
//! from it (bases, the hull's similarity criteria, the thrusters sized by K_TR, the hotel load).

use super::{Params, N_PROP, N_SET_ELEMENTS, N_THR};
use crate::model::complex::C64;
use crate::model::error::ModelError;
use crate::model::math;
use crate::model::electrical::{genset, motor, protection};
use crate::model::hydro::{hull, thrust_control, thruster};
use crate::model::ship::hull_model;
use crate::units::{Bases, RPM_PER_REV_PER_S};

/// Quantities derived once from the parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Derived {
    pub(super) bases: Bases,
    pub(super) hull: hull::Params,
    /// The MMG hull when `hull.model` = 1 (`hull_model.rs`), else the paper's `hull`.
    pub(super) mmg: Option<hull_model::MmgHull>,
    pub(super) thr: [thruster::Params; N_THR],
    pub(super) thr_motor: [motor::MotorParams; N_THR],
    pub(super) thr_present: [bool; N_THR],
    /// Rated point of each thruster motor (its `s_base_va` is the base of its admittance).
    pub(super) thr_rated: [motor::RatedPoint; N_THR],
    /// Rated point of a propulsion motor (its `s_base_va` is the base of its admittance).
    pub(super) prop_rated: motor::RatedPoint,
    /// (P27) criterion N_M of a propulsion motor and of each thruster motor (1), for
    /// `motor::shaft_rate` (computed once instead of in every evaluation).
    pub(super) prop_n_m: f64,
    pub(super) thr_n_m: [f64; N_THR],
    /// The elements of the sets' relay (`protection::set_elements`: the table's settings
    /// read through its accessors), for the event functions and the relays' update.
    pub(super) set_elements: [protection::Element; N_SET_ELEMENTS],
    /// The thrusters' parameter-only factors of `thruster::forces_with`.
    pub(super) thr_factors: [thruster::Factors; N_THR],
    /// `1/(L/v0)` (1/s): relative-time derivatives to physical seconds (`Plant::rhs_of`).
    pub(super) inv_time: f64,
    /// tan φ_in of the propulsion converters' input (`motor::tan_phi_in`).
    pub(super) conv_tan_phi: f64,
    /// Hotel load admittance per unit of one set's kVA at rated voltage.
    pub(super) y_hotel: C64,
    /// Rated power of one set P_r (W): the engine's rated power (`protection.rs`).
    pub(super) p_set_w: f64,
    /// A set running at no load at the set-points (the state of a standby set at its
    /// connection).
    pub(super) set_noload: genset::State,
    /// The pods' thrust characteristic and rated thrusts (`thrust_control.rs`).
    pub(super) pod_rating: thrust_control::PodRating,
    /// Rated thrust T_Th of each tunnel thruster (N; `thrust_control::tunnel_rated_n`).
    pub(super) thr_rated_thrust_n: [f64; N_THR],
}


fn bad(name: &'static str, value: f64, reason: &'static str) -> ModelError {
    ModelError::BadParameter { name, value, reason }
}

/// Checks the parameters of the whole complex (each component's own checks, the ship's
/// particulars, the plant-level settings).
pub(super) fn validate(params: &Params) -> Result<(), ModelError> {
    let s = params.ship;
    let pos = |name, v: f64| if v > 0.0 && v.is_finite() { Ok(()) } else { Err(bad(name, v, "must be finite and > 0")) };
    pos("ship.L", s.length)?;
    pos("ship.B", s.beam)?;
    pos("ship.T_draft", s.draft)?;
    pos("ship.displacement", s.displacement)?;
    pos("ship.v0", s.v0)?;
    if !(s.eta_d > 0.0 && s.eta_d <= 1.0) {
        return Err(bad("ship.eta_D", s.eta_d, "must be in (0, 1]"));
    }
    params.genset.validate()?;
    params.prop_motor.validate().map_err(|e| e.within("propulsionMotor"))?;
    params.conv.validate()?;
    params.grid.validate()?;
    params.propeller.validate()?;
    params.thr_motor.validate().map_err(|e| e.within("thrusterMotor"))?;
    params.soft_starter.validate()?;
    // the force base is the useful thrust of all units: their shares must add up to 1
    // (docs/model.md §1, C_11 = 1 = Σ K_Pj P̄_ej at the nominal point)
    if (params.propeller.k_p * N_PROP as f64 - 1.0).abs() > 1e-12 {
        return Err(bad("propeller.K_P", params.propeller.k_p, "must be 1/2: two equal units share the force base"));
    }
    for p in &params.pod {
        p.validate()?;
    }
    params.rudder.validate()?;
    params.maneuver.validate()?;
    params.protection.validate()?;
    params.pms.validate()?;
    params.quality.validate()?;
    let pl = params.plant;
    pos("plant.thr_T_mech", pl.thr_t_mech_s)?;
    math::non_negative("plant.P_hotel", pl.p_hotel_w)?;
    if !pl.q_hotel_var.is_finite() {
        return Err(bad("plant.Q_hotel", pl.q_hotel_var, "must be finite"));
    }
    pos("plant.omega_set", pl.omega_set)?;
    pos("plant.U_set", pl.u_set)?;
    Ok(())
}

/// The quantities derived once from the (checked) parameters: the bases, the hull's similarity
/// criteria, the thrusters sized by their shares K_TR (docs/model.md §11), the hotel load.
pub(super) fn derive(params: &Params) -> Result<Derived, ModelError> {
    let s = params.ship;
    let pl = params.plant;
    let force = s.force_base(&params.prop_motor);
    let bases = Bases { length: s.length, speed: s.v0, force };
    let mut hull = params.hull;
    hull.recompute_criteria(&bases);
    hull.validate()?;
    let mmg = hull_model::from_params(params, &bases)?;

    let (thr, thr_motor, thr_present, thr_rated) = size_thrusters(params)?;
    let s_gen = params.genset.s_gen_va;
    let y_hotel = C64::new(pl.p_hotel_w / s_gen, -pl.q_hotel_var / s_gen);
    let set_noload = genset::steady_state(&params.genset, &bases, C64::ZERO, pl.omega_set, pl.u_set)?;
    Ok(Derived {
        bases,
        hull,
        mmg,
        thr,
        thr_motor,
        thr_present,
        thr_rated,
        prop_rated: params.prop_motor.rated(),
        prop_n_m: motor::n_m(&params.prop_motor, &bases),
        thr_n_m: thr_motor.map(|m| motor::n_m(&m, &bases)),
        set_elements: protection::set_elements(&params.protection, params.genset.xi_max),
        thr_factors: thr.map(|t| thruster::Factors::new(&t, &bases)),
        inv_time: 1.0 / bases.time(),
        conv_tan_phi: motor::tan_phi_in(&params.conv),
        y_hotel,
        p_set_w: params.genset.p_engine_w,
        set_noload,
        pod_rating: thrust_control::pod_rating(&params.propeller, &pod_limits(params)),
        thr_rated_thrust_n: thr.map(|t| thrust_control::tunnel_rated_n(&t)),
    })
}

/// The static limits of a pod's speed reference: `converter.P_lim` and the torque of
/// `converter.I_lim` (`PodLimits`).
pub(super) fn pod_limits(p: &Params) -> thrust_control::PodLimits {
    thrust_control::PodLimits { p_max: p.conv.p_lim, m_max: p.conv.i_lim }
}

/// The thrusters sized by their shares K_TR, K_TR_stern of the propulsion power (docs/model.md
/// §11) and their motors re-rated to them: (thrusters, motors, present, rated points).
#[allow(clippy::type_complexity)]
pub(super) fn size_thrusters(
    params: &Params,
) -> Result<([thruster::Params; N_THR], [motor::MotorParams; N_THR], [bool; N_THR], [motor::RatedPoint; N_THR]), ModelError> {
    let pl = params.plant;
    let p_prop_total = N_PROP as f64 * params.prop_motor.p_rated_w;
    let shares = [pl.k_tr, pl.k_tr_stern];
    let mut thr = params.thruster;
    let mut thr_motor = [params.thr_motor; N_THR];
    let mut thr_present = [false; N_THR];
    let mut thr_rated = [params.thr_motor.rated(); N_THR];
    for h in 0..N_THR {
        if shares[h] == 0.0 {
            continue;
        }
        let name = if h == 0 { "plant.K_TR" } else { "plant.K_TR_stern" };
        if !(shares[h] > 0.0 && shares[h] <= 1.0) {
            return Err(bad(name, shares[h], "must be in [0, 1]"));
        }
        thr[h] = thruster::sized(shares[h], p_prop_total, &params.thruster[h])?;
        let mut m = params.thr_motor;
        m.p_rated_w = thr[h].power_rated_w;
        m.n_rated_rpm = thr[h].n0 * RPM_PER_REV_PER_S;
        let w = m.omega_rated_rad_s();
        m.j_kg_m2 = pl.thr_t_mech_s * m.p_rated_w / (w * w);
        thr_motor[h] = m;
        thr_present[h] = true;
        thr_rated[h] = m.rated();
    }
    Ok((thr, thr_motor, thr_present, thr_rated))
}
