//! Parameters of the whole complex: ship particulars, plant-level settings, and the aggregate
//! [`Params`] with the example vessel "Arcticaborg" as its `Default` (sources in
//! docs/parameters.md).

use crate::model::io::{N_PROP, N_THR};
use crate::model::electrical::{genset, motor, pms, protection, quality};
use crate::model::hydro::{hull, mmg, mmg_regress, propeller, rudder, thruster};
use crate::model::maneuver;
use crate::units::KNOT;

/// Ship particulars and the force base.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShipParams {
    /// Length between perpendiculars L (m).
    pub length: f64,
    /// Beam B (m).
    pub beam: f64,
    /// Mean draft T (m).
    pub draft: f64,
    /// Displacement (mass) m (kg).
    pub displacement: f64,
    /// Nominal speed v0 (m/s).
    pub v0: f64,
    /// Quasi-propulsive efficiency η_D (1): the force base is F_b = η_D Σ P_M / v0, the
    /// useful thrust of both propellers when both motors deliver their rated power at v0.
    pub eta_d: f64,
}

impl Default for ShipParams {
    /// "Arcticaborg" (paper Table 2): 65.1 m, 16.4 m, 2.9 m, 2043 t, 13 kn; η_D = 0.5986, set
    /// so that F_b = 290 kN, the force base on which the default hull and pod coefficients
    /// were estimated (`hull::FORCE_BASE_N`). With the B4-55 open-water data of
    /// `propeller.rs` (η_0 = 0.585 at J = 0.6) and the hull efficiency (1−t)/(1−w) = 0.965 it
    /// implies a relative rotative efficiency η_R ≈ 1.06 (typical 1.0–1.07 for twin screws).
    fn default() -> Self {
        let v0 = 13.0 * KNOT;
        let eta_d = hull::FORCE_BASE_N * v0 / (N_PROP as f64 * motor::MotorParams::default().p_rated_w);
        ShipParams { length: 65.1, beam: 16.4, draft: 2.9, displacement: 2043.0e3, v0, eta_d }
    }
}

impl ShipParams {
    /// The force base F_b = η_D · N_PROP · P_M / v0 (N) for propulsion motors `motor`.
    pub fn force_base(&self, motor: &motor::MotorParams) -> f64 {
        self.eta_d * N_PROP as f64 * motor.p_rated_w / self.v0
    }
}

/// Plant-level parameters: sizing, ship-wide consumers and set-points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantParams {
    /// Bow-thruster power share K_TR (paper Table 1): thruster power / total propulsion
    /// motor power (1). Default 150 kW / 3240 kW = 0.0463 (Table 1 rounds it to 0.05).
    pub k_tr: f64,
    /// Stern-thruster power share (1); 0 = no stern thruster (the example vessel).
    pub k_tr_stern: f64,
    /// Hotel load active power at rated voltage (W), constant impedance. Default 300 kW.
    pub p_hotel_w: f64,
    /// Hotel load reactive power at rated voltage (var), constant impedance. Default
    /// 225 kvar (power factor 0.8).
    pub q_hotel_var: f64,
    /// Speed set-point of the governors, per unit of rated engine speed.
    pub omega_set: f64,
    /// Voltage set-point of the AVRs, per unit of rated voltage.
    pub u_set: f64,
    /// Mechanical time constant of a thruster drive J ω_r²/P_r (s), kept when K_TR rescales
    /// the thruster. Default 1.0 s.
    pub thr_t_mech_s: f64,
    /// Thrust control (docs/model.md §12a): the pods and tunnel thrusters take thrust
    /// set-points in N (`Inputs::thrust_set`, `Inputs::thr_thrust_set`) through their local
    /// thrust controllers instead of the frequency and pitch set-points. Default false.
    pub thrust_control: bool,
}

impl Default for PlantParams {
    fn default() -> Self {
        PlantParams {
            k_tr: 150.0e3 / thruster::PLANT_POWER_W,
            k_tr_stern: 0.0,
            p_hotel_w: 300.0e3,
            q_hotel_var: 225.0e3,
            omega_set: 1.0,
            u_set: 1.0,
            thr_t_mech_s: 1.0,
            thrust_control: false,
        }
    }
}

/// Coupling to an external grid model (docs/grid-coupling.md): see
/// [`grid`](crate::model::electrical::grid).
pub use crate::model::electrical::grid::Params as GridParams;

/// `hull.model` = 0: the paper's hull (P29)–(P34) with the pods and the paper's rudder (P35).
pub const PAPER: i32 = 0;
/// `hull.model` = 1: the MMG standard method, with its own propeller (unless `mmg.D_P` = 0:
/// then the plant's pods propel it) and rudder (unless `mmg.A_R` = 0: then the paper's (P35)).
pub const MMG: i32 = 1;

/// All parameters of the complex, with the example vessel's values as defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Ship particulars.
    pub ship: ShipParams,
    /// Plant-level parameters.
    pub plant: PlantParams,
    /// One generator set (all sets identical).
    pub genset: genset::Params,
    /// Propulsion motor (both circuits).
    pub prop_motor: motor::MotorParams,
    /// Frequency converter (both circuits).
    pub conv: motor::ConvParams,
    /// Main propeller (both circuits).
    pub propeller: propeller::Params,
    /// Pods (azimuthing propulsion units), one per circuit.
    pub pod: [rudder::PodParams; N_PROP],
    /// Rudder (absent on the podded example vessel: area 0).
    pub rudder: rudder::Params,
    /// Thruster motor per-unit data (rating and inertia follow the thruster's sizing).
    pub thr_motor: motor::MotorParams,
    /// Soft starter of the thruster motors.
    pub soft_starter: motor::SoftStarterParams,
    /// Thrusters: reference designs (bow, stern) that K_TR rescales (docs/model.md §11).
    pub thruster: [thruster::Params; N_THR],
    /// Hull coefficients (N_X, N_Ω, C_λ2, C_λ21 are recomputed from the mass data).
    pub hull: hull::Params,
    /// External grid.
    pub grid: GridParams,
    /// Maneuver indicators.
    pub maneuver: maneuver::Params,
    /// Protection settings (generator sets, converters).
    pub protection: protection::Params,
    /// Power management.
    pub pms: pms::Params,
    /// Class limits of the quality of supply.
    pub quality: quality::Params,
    /// The preset these values started from (`vessel.rs`; 0 = Arcticaborg, 1 = KVLCC2).
    pub vessel_preset: i32,
    /// Hull model (`hull_model.rs`): 0 = the paper's (P29)–(P34), 1 = MMG standard method.
    pub hull_model: i32,
    /// MMG coefficients (used with `hull_model` = 1); default `mmg_regress::arcticaborg_mmg`.
    pub mmg: mmg::Params,
    /// Surge speed at the start (m/s); > 0 starts the ship running straight with the
    /// propulsion drives at their α_set (an approach run). Default 0: at rest.
    pub u_start: f64,
    /// Estimate the hull coefficients the user has not set from the particulars when the
    /// plant is built (`hull_estimate.rs`). Default false: the example vessel's hull as is.
    pub hull_estimate: bool,
    /// The regression of the estimate's nonlinear MMG derivatives (`mmg_regress::NonlinearFamily`):
    /// 0 = Yoshimura & Masumoto (2012), 1 = Lee et al. (1998), 2 = Lee et al. with Yoshimura &
    /// Masumoto's N′_vvr, N′_rrr. Default 2 (decided on the S-175, docs/mmg.md §5a).
    pub hull_estimate_nonlinear: i32,
    /// External hull (docs/model.md §13b): the FMU integrates no hull; the vessel's motion
    /// comes in (`Inputs::vessel`) and the actuators' forces go out. Default false.
    pub hull_external: bool,
    /// Frame of `Inputs::vessel` u, v: 0 = body (surge, sway), 1 = earth (north, east).
    pub velocity_frame: i32,
    /// Start a run under way in its steady operating point (`steady.rs`, docs/model.md §16c).
    /// Default true; false keeps the start of the drives at their set-points on the sets
    /// carrying the hotel load only.
    pub init_steady: bool,
}

impl Default for Params {
    fn default() -> Self {
        // Thruster motors: a cage motor for direct-on-line duty on a soft starter (its speed
        // referred to the propeller shaft through the gear, 60 n_0 rpm)
        // (higher rotor resistance than the pod motors: rated slip 2 %, starting torque
        // ≈ 0.4 of rated at full voltage), 1.5 % friction and seal drag.
        let thr_motor = motor::MotorParams { r_r: 0.02, s_r: 0.02, friction_pu: 0.015, ..motor::MotorParams::default() };
        Params {
            ship: ShipParams::default(),
            plant: PlantParams::default(),
            genset: genset::Params::default(),
            prop_motor: motor::MotorParams::default(),
            conv: motor::ConvParams::default(),
            propeller: propeller::Params::default(),
            pod: rudder::arcticaborg_pods(),
            rudder: rudder::Params::default(),
            thr_motor,
            soft_starter: motor::SoftStarterParams::default(),
            thruster: [thruster::Params::bow(), thruster::Params::stern()],
            // C_66 calibrated against D_C(K_TR = 0.15) = 4.0 L (electricship.calibrate)
            hull: hull::Params { c66: hull::C66_CALIBRATED, ..hull::Params::default() },
            grid: GridParams::default(),
            maneuver: maneuver::Params::default(),
            protection: protection::Params::default(),
            pms: pms::Params::default(),
            quality: quality::Params::default(),
            vessel_preset: 0,
            hull_model: PAPER,
            mmg: mmg_regress::arcticaborg_mmg(),
            u_start: 0.0,
            hull_estimate: false,
            hull_estimate_nonlinear: 2,
            hull_external: false,
            velocity_frame: 0,
            init_steady: true,
        }
    }
}

