//! The rows of the variable table ([`VARIABLES`]) and the macros that write them: one macro
//! per category of line, one line per variable (see the parent module for the rules).

use super::*;


// ---------------------------------------------------------------------------------------
// One macro per category of line. The field path is the last argument.

/// A Real input (continuous, no `initial`: the standard forbids it for inputs).
macro_rules! input_real {
    ($vr:literal, $name:literal, $($path:tt)+) => {
        Var::new($vr, $name,
            Access::Real { get: |d| d.$($path)+, set: Some(|d, v| d.$($path)+ = v) },
            Causality::Input, Variability::Continuous, None)
    };
}
/// An Integer input (discrete).
macro_rules! input_int {
    ($vr:literal, $name:literal, $($path:tt)+) => {
        Var::new($vr, $name,
            Access::Integer { get: |d| d.$($path)+, set: Some(|d, v| d.$($path)+ = v) },
            Causality::Input, Variability::Discrete, None)
    };
}
/// A Boolean input (discrete).
macro_rules! input_bool {
    ($vr:literal, $name:literal, $($path:tt)+) => {
        Var::new($vr, $name,
            Access::Boolean { get: |d| d.$($path)+, set: Some(|d, v| d.$($path)+ = v) },
            Causality::Input, Variability::Discrete, None)
    };
}
/// A Real parameter (fixed, exact).
macro_rules! param_real {
    ($vr:literal, $name:literal, $($path:tt)+) => {
        Var::new($vr, $name,
            Access::Real { get: |d| d.$($path)+, set: Some(|d, v| d.$($path)+ = v) },
            Causality::Parameter, Variability::Fixed, Some(Initial::Exact))
    };
}
/// An Integer parameter (fixed, exact).
macro_rules! param_int {
    ($vr:literal, $name:literal, $($path:tt)+) => {
        Var::new($vr, $name,
            Access::Integer { get: |d| d.$($path)+, set: Some(|d, v| d.$($path)+ = v) },
            Causality::Parameter, Variability::Fixed, Some(Initial::Exact))
    };
}
/// A Real parameter stored in the model in another unit: FMU value = field × factor.
macro_rules! param_real_scaled {
    ($vr:literal, $name:literal, $($path:tt).+, $factor:expr) => {
        Var::new($vr, $name,
            Access::Real { get: |d| d.$($path).+ * $factor, set: Some(|d, v| d.$($path).+ = units::unscaled(v, $factor)) },
            Causality::Parameter, Variability::Fixed, Some(Initial::Exact))
    };
}
/// A Boolean parameter (fixed, exact).
macro_rules! param_bool {
    ($vr:literal, $name:literal, $($path:tt)+) => {
        Var::new($vr, $name,
            Access::Boolean { get: |d| d.$($path)+, set: Some(|d, v| d.$($path)+ = v) },
            Causality::Parameter, Variability::Fixed, Some(Initial::Exact))
    };
}
/// An Integer parameter (tunable: it may change at a communication point).
macro_rules! param_int_tunable {
    ($vr:literal, $name:literal, $($path:tt)+) => {
        Var::new($vr, $name,
            Access::Integer { get: |d| d.$($path)+, set: Some(|d, v| d.$($path)+ = v) },
            Causality::Parameter, Variability::Tunable, Some(Initial::Exact))
    };
}
/// A Real output (continuous, calculated).
macro_rules! output_real {
    ($vr:literal, $name:literal, $($path:tt)+) => {
        Var::new($vr, $name, Access::Real { get: |d| d.$($path)+, set: None },
            Causality::Output, Variability::Continuous, Some(Initial::Calculated))
    };
}
/// An Integer output (discrete, calculated).
macro_rules! output_int {
    ($vr:literal, $name:literal, $($path:tt)+) => {
        Var::new($vr, $name, Access::Integer { get: |d| d.$($path)+, set: None },
            Causality::Output, Variability::Discrete, Some(Initial::Calculated))
    };
}
/// A Boolean output (discrete, calculated).
macro_rules! output_bool {
    ($vr:literal, $name:literal, $($path:tt)+) => {
        Var::new($vr, $name, Access::Boolean { get: |d| d.$($path)+, set: None },
            Causality::Output, Variability::Discrete, Some(Initial::Calculated))
    };
}

/// A continuous state of the model (`states.rs`): local, continuous, calculated.
macro_rules! state_real {
    ($vr:literal, $name:literal, $i:literal) => {
        Var::new($vr, $name, Access::Real { get: |d| d.states.x[$i], set: None },
            Causality::Local, Variability::Continuous, Some(Initial::Calculated))
    };
}
/// The derivative of the state `$name` with value reference `$state` (`states.rs`).
macro_rules! der_real {
    ($vr:literal, $state:literal, $name:literal, $i:literal) => {
        Var::new($vr, concat!("der(", $name, ")"), Access::Real { get: |d| d.states.dx[$i], set: None },
            Causality::Local, Variability::Continuous, Some(Initial::Calculated))
        .derivative($state)
        .desc(concat!("Time derivative of ", $name))
    };
}

/// The value in use of an estimated hull coefficient (calculated parameter, docs/mmg.md §5):
/// the parameter itself, or its estimate from the particulars when `hull.estimate` is true
/// and the user has not set it; read from the cache of the coefficients in use
/// (`effective.rs`). Its name is `effective.` + the parameter's, its unit the
/// parameter's, its description says so.
macro_rules! effective_real {
    ($vr:literal, $param:literal, $unit:literal, $($path:tt)+) => {
        Var::new($vr, concat!("effective.", $param),
            Access::Real { get: |d| d.effective.read(&d.params, |u| u.$($path)+), set: None },
            Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated))
        .unit($unit)
        .desc(concat!($param, " in use (", $unit, "): its estimate from the particulars if hull.estimate is true and ",
            $param, " was not set, else ", $param, " (docs/mmg.md section 5)"))
    };
}

const MAX_SETS_F: f64 = MAX_SETS as f64;
const EXT_U_MAX: f64 = crate::model::plant::U_MAX_M_S;
const EXT_R_MAX: f64 = crate::model::plant::R_MAX_RAD_S;
const EXT_PSI_MAX: f64 = crate::model::plant::PSI_MAX_RAD;

/// The thrust ratings of the parameters in `d` (all 0 where they cannot be sized).
fn ratings(d: &Data) -> crate::model::plant::ThrustRatings {
    crate::model::plant::thrust_ratings_of(&d.params)
        .unwrap_or(crate::model::plant::ThrustRatings { pod_ahead_n: 0.0, pod_astern_n: 0.0, thr_n: [0.0; 2] })
}

/// The variable table, sorted by value reference.
#[rustfmt::skip]
pub const VARIABLES: &[Var] = &[
    // ---- inputs: bridge signals (100–199) ----
    input_real!(100, "propulsion[1].alpha_set", inputs.alpha_set[0]).unit("1").desc("Converter frequency set-point of propulsion circuit 1, per unit of rated frequency (sign = direction of rotation)"),
    input_real!(101, "propulsion[2].alpha_set", inputs.alpha_set[1]).unit("1").desc("Converter frequency set-point of propulsion circuit 2, per unit of rated frequency (sign = direction of rotation)"),
    input_real!(102, "propulsion[1].azimuth_set", inputs.azimuth_set[0]).unit("rad").display("deg").desc("Azimuth set-point of pod 1 (0 = thrust ahead)"),
    input_real!(103, "propulsion[2].azimuth_set", inputs.azimuth_set[1]).unit("rad").display("deg").desc("Azimuth set-point of pod 2 (0 = thrust ahead)"),
    input_real!(104, "rudder.angle_set", inputs.rudder_set).unit("rad").display("deg").desc("Rudder angle set-point (+ turns the bow to starboard)"),
    input_real!(105, "bowThruster.gamma_set", inputs.thr_gamma_set[0]).unit("1").min(0.0).max(1.0).desc("Soft-starter voltage command of the bow thruster, 0 ... 1"),
    input_real!(106, "sternThruster.gamma_set", inputs.thr_gamma_set[1]).unit("1").min(0.0).max(1.0).desc("Soft-starter voltage command of the stern thruster, 0 ... 1"),
    input_real!(107, "bowThruster.pitch_set", inputs.thr_pitch_set[0]).unit("1").desc("Pitch ratio P/D set-point of the bow thruster, sign = thrust to starboard (+) or port (-)"),
    input_real!(108, "sternThruster.pitch_set", inputs.thr_pitch_set[1]).unit("1").desc("Pitch ratio P/D set-point of the stern thruster, sign = thrust to starboard (+) or port (-)"),
    input_int!(109, "plant.n_online", inputs.n_online).min(0.0).max(MAX_SETS_F).desc("Generator sets on the bus"),
    input_bool!(110, "maneuver.start", inputs.maneuver_start).desc("Marks the start of the maneuver that the maneuver.* indicators measure"),
    input_real!(111, "grid.U_pu", inputs.grid_u_pu).unit("1").min(0.0).desc("External grid: bus voltage magnitude, per unit of the plant's rated voltage genset.U_rated (used when grid.external); any finite value >= 0: below grid.U_min or above 1.5 the supply counts as lost (drives blocked, thruster starters dropped out; docs/grid-coupling.md section 4)"),
    input_real!(112, "grid.f_pu", inputs.grid_f_pu).unit("1").min(0.0).desc("External grid: bus frequency, per unit of the plant's rated frequency genset.f_rated (used when grid.external); any finite value >= 0: outside [0.8, 1.2] the supply counts as lost (docs/grid-coupling.md section 4)"),
    // ---- inputs: loads and imposed trips (150–199) ----
    input_real!(150, "plant.hotel_scale", inputs.hotel_scale).unit("1").min(0.0).max(10.0).desc("Scale of the hotel load: hotel admittance = hotel_scale * (plant.P_hotel - j plant.Q_hotel) / U_r^2 (constant impedance); a step of it is a load step"),
    input_bool!(151, "genset[1].trip_cmd", inputs.trip_cmd[0]).desc("Trip command of generator set 1: true opens its breaker (latched; trip function 10), as a fault outside the model would"),
    input_bool!(152, "genset[2].trip_cmd", inputs.trip_cmd[1]).desc("Trip command of generator set 2: true opens its breaker (latched; trip function 10), as a fault outside the model would"),
    // ---- inputs: the vessel's motion from an external vessel model (170–179; used with hull.external) ----
    input_real!(170, "vessel.u", inputs.vessel.u).unit("m/s").display("kn").min(-EXT_U_MAX).max(EXT_U_MAX).desc("External hull: the vessel's surge velocity (body x, forward), or with vessel.velocity_frame = 1 its north velocity; held over the communication step"),
    input_real!(171, "vessel.v", inputs.vessel.v).unit("m/s").display("kn").min(-EXT_U_MAX).max(EXT_U_MAX).desc("External hull: the vessel's sway velocity (body y, + to starboard), or with vessel.velocity_frame = 1 its east velocity; held over the communication step"),
    input_real!(172, "vessel.r", inputs.vessel.r).unit("rad/s").display("deg/s").min(-EXT_R_MAX).max(EXT_R_MAX).desc("External hull: the vessel's yaw rate (+ turns the bow to starboard); held over the communication step"),
    input_real!(173, "vessel.psi", inputs.vessel.psi).unit("rad").display("deg").min(-EXT_PSI_MAX).max(EXT_PSI_MAX).desc("External hull: the vessel's heading (0 = north, + clockwise, may be unwrapped): rotates vessel.u, vessel.v when vessel.velocity_frame = 1 and the forces into actuators.F_north, F_east"),
    // ---- inputs: thrust set-points of the thrust control (180–189; docs/model.md §12a) ----
    input_real!(180, "propulsion[1].thrust_set", inputs.thrust_set[0]).unit("N").display("kN").desc("Thrust set-point of pod 1 (useful thrust, N, + ahead along the pod's azimuth), used when plant.thrust_control; beyond the rated bollard thrust (astern: its astern value) it is clamped to it with a warning (docs/model.md section 12a)"),
    input_real!(181, "propulsion[2].thrust_set", inputs.thrust_set[1]).unit("N").display("kN").desc("Thrust set-point of pod 2 (useful thrust, N, + ahead along the pod's azimuth), used when plant.thrust_control; beyond the rated bollard thrust (astern: its astern value) it is clamped to it with a warning (docs/model.md section 12a)"),
    input_real!(182, "bowThruster.thrust_set", inputs.thr_thrust_set[0]).unit("N").display("kN").desc("Thrust set-point of the bow thruster (thrust T_Th, N, + to starboard), used when plant.thrust_control: non-zero starts the motor, the pitch follows; beyond the rated thrust (full pitch at rated speed) it is clamped to it with a warning"),
    input_real!(183, "sternThruster.thrust_set", inputs.thr_thrust_set[1]).unit("N").display("kN").desc("Thrust set-point of the stern thruster (thrust T_Th, N, + to starboard), used when plant.thrust_control: non-zero starts the motor, the pitch follows; beyond the rated thrust (full pitch at rated speed) it is clamped to it with a warning"),

    // ---- outputs: ship (1000–1099) ----
    output_real!(1000, "ship.x", outputs.x_m).unit("m").desc("Position of G, earth frame, north"),
    output_real!(1001, "ship.y", outputs.y_m).unit("m").desc("Position of G, earth frame, east"),
    output_real!(1002, "ship.psi", outputs.psi).unit("rad").display("deg").desc("Heading, unwrapped"),
    output_real!(1003, "ship.u", outputs.u).unit("m/s").display("kn").desc("Surge velocity, body frame"),
    output_real!(1004, "ship.v", outputs.v).unit("m/s").display("kn").desc("Sway velocity, body frame (+ to starboard)"),
    output_real!(1005, "ship.r", outputs.r).unit("rad/s").display("deg/s").desc("Yaw rate (+ turns the bow to starboard)"),
    output_real!(1006, "ship.speed", outputs.speed).unit("m/s").display("kn").desc("Speed through the water"),
    output_real!(1007, "ship.drift", outputs.drift).unit("rad").display("deg").desc("Drift angle"),
    output_real!(1008, "ship.T", outputs.t_rel).unit("1").desc("Relative time T = t v0 / L"),

    // ---- outputs: generator sets (1100 + 20 (k-1)) ----
    output_real!(1100, "genset[1].omega_pu", outputs.genset[0].omega_pu).unit("1").desc("Generator set 1: shaft speed, per unit of rated engine speed"),
    output_real!(1101, "genset[1].M_D_pu", outputs.genset[0].m_d_pu).unit("1").desc("Generator set 1: engine torque, per unit of rated engine torque"),
    output_real!(1102, "genset[1].M_G_pu", outputs.genset[0].m_g_pu).unit("1").desc("Generator set 1: generator electromagnetic torque, per unit of rated engine torque"),
    output_real!(1103, "genset[1].I_pu", outputs.genset[0].i_pu).unit("1").desc("Generator set 1: stator current, per unit of rated generator current"),
    output_real!(1104, "genset[1].P", outputs.genset[0].p_w).unit("W").display("kW").desc("Generator set 1: electrical active power"),
    output_real!(1105, "genset[1].Q", outputs.genset[0].q_var).unit("var").display("kvar").desc("Generator set 1: electrical reactive power"),
    output_real!(1106, "genset[1].rack_pu", outputs.genset[0].rack_pu).unit("1").desc("Generator set 1: fuel-rack position, per unit"),
    output_real!(1107, "genset[1].E_fd_pu", outputs.genset[0].e_fd_pu).unit("1").desc("Generator set 1: field voltage, per unit"),
    output_bool!(1108, "genset[1].online", outputs.genset[0].online).desc("Generator set 1: on the bus"),
    output_real!(1120, "genset[2].omega_pu", outputs.genset[1].omega_pu).unit("1").desc("Generator set 2: shaft speed, per unit of rated engine speed"),
    output_real!(1121, "genset[2].M_D_pu", outputs.genset[1].m_d_pu).unit("1").desc("Generator set 2: engine torque, per unit of rated engine torque"),
    output_real!(1122, "genset[2].M_G_pu", outputs.genset[1].m_g_pu).unit("1").desc("Generator set 2: generator electromagnetic torque, per unit of rated engine torque"),
    output_real!(1123, "genset[2].I_pu", outputs.genset[1].i_pu).unit("1").desc("Generator set 2: stator current, per unit of rated generator current"),
    output_real!(1124, "genset[2].P", outputs.genset[1].p_w).unit("W").display("kW").desc("Generator set 2: electrical active power"),
    output_real!(1125, "genset[2].Q", outputs.genset[1].q_var).unit("var").display("kvar").desc("Generator set 2: electrical reactive power"),
    output_real!(1126, "genset[2].rack_pu", outputs.genset[1].rack_pu).unit("1").desc("Generator set 2: fuel-rack position, per unit"),
    output_real!(1127, "genset[2].E_fd_pu", outputs.genset[1].e_fd_pu).unit("1").desc("Generator set 2: field voltage, per unit"),
    output_bool!(1128, "genset[2].online", outputs.genset[1].online).desc("Generator set 2: on the bus"),

    // ---- outputs: bus (1150–1199) ----
    output_real!(1150, "bus.U_pu", outputs.bus_u_pu).unit("1").desc("Bus voltage, per unit of rated voltage"),
    output_real!(1151, "bus.f", outputs.bus_f_hz).unit("Hz").desc("Bus frequency"),

    // ---- outputs: propulsion circuits (1200 + 20 (j-1)) ----
    output_real!(1200, "propulsion[1].omega_pu", outputs.prop[0].omega_pu).unit("1").desc("Propulsion motor 1: speed, per unit of rated motor speed"),
    output_real!(1201, "propulsion[1].M_pu", outputs.prop[0].m_pu).unit("1").desc("Propulsion motor 1: motor torque, per unit of rated motor torque"),
    output_real!(1202, "propulsion[1].M_prop_pu", outputs.prop[0].m_prop_pu).unit("1").desc("Propulsion motor 1: propeller torque, per unit of rated motor torque"),
    output_real!(1203, "propulsion[1].I_pu", outputs.prop[0].i_pu).unit("1").desc("Propulsion motor 1: current, per unit of rated motor current"),
    output_real!(1204, "propulsion[1].alpha_pu", outputs.prop[0].alpha_pu).unit("1").desc("Converter 1: output frequency, per unit of rated frequency"),
    output_real!(1205, "propulsion[1].gamma_pu", outputs.prop[0].gamma_pu).unit("1").desc("Converter 1: voltage ratio, per unit"),
    output_real!(1206, "propulsion[1].P_shaft", outputs.prop[0].p_shaft_w).unit("W").display("kW").desc("Propulsion motor 1: shaft power"),
    output_real!(1207, "propulsion[1].P_in", outputs.prop[0].p_in_w).unit("W").display("kW").desc("Converter 1: active power drawn from the bus"),
    output_real!(1208, "propulsion[1].thrust", outputs.prop[0].thrust_n).unit("N").display("kN").desc("Propeller 1: useful thrust"),
    output_real!(1209, "propulsion[1].azimuth", outputs.prop[0].azimuth).unit("rad").display("deg").desc("Pod 1: azimuth"),
    output_real!(1210, "propulsion[1].P_loss", outputs.prop[0].p_loss_w).unit("W").display("kW").desc("Propulsion circuit 1: motor copper plus converter losses (P_in = P_shaft + P_loss)"),
    output_real!(1211, "propulsion[1].T_prop", outputs.prop[0].thrust_gross_n).unit("N").display("kN").desc("Propeller 1: propeller thrust P_e / (1 - t), before the thrust deduction"),
    output_real!(1212, "propulsion[1].v_A", outputs.prop[0].v_a).unit("m/s").display("kn").desc("Propeller 1: advance speed (1 - w) u"),
    output_real!(1213, "propulsion[1].I", outputs.prop[0].i_a).unit("A").desc("Propulsion motor 1: rms line current"),
    output_real!(1214, "propulsion[1].f", outputs.prop[0].f_hz).unit("Hz").desc("Converter 1: output frequency"),
    output_real!(1220, "propulsion[2].omega_pu", outputs.prop[1].omega_pu).unit("1").desc("Propulsion motor 2: speed, per unit of rated motor speed"),
    output_real!(1221, "propulsion[2].M_pu", outputs.prop[1].m_pu).unit("1").desc("Propulsion motor 2: motor torque, per unit of rated motor torque"),
    output_real!(1222, "propulsion[2].M_prop_pu", outputs.prop[1].m_prop_pu).unit("1").desc("Propulsion motor 2: propeller torque, per unit of rated motor torque"),
    output_real!(1223, "propulsion[2].I_pu", outputs.prop[1].i_pu).unit("1").desc("Propulsion motor 2: current, per unit of rated motor current"),
    output_real!(1224, "propulsion[2].alpha_pu", outputs.prop[1].alpha_pu).unit("1").desc("Converter 2: output frequency, per unit of rated frequency"),
    output_real!(1225, "propulsion[2].gamma_pu", outputs.prop[1].gamma_pu).unit("1").desc("Converter 2: voltage ratio, per unit"),
    output_real!(1226, "propulsion[2].P_shaft", outputs.prop[1].p_shaft_w).unit("W").display("kW").desc("Propulsion motor 2: shaft power"),
    output_real!(1227, "propulsion[2].P_in", outputs.prop[1].p_in_w).unit("W").display("kW").desc("Converter 2: active power drawn from the bus"),
    output_real!(1228, "propulsion[2].thrust", outputs.prop[1].thrust_n).unit("N").display("kN").desc("Propeller 2: useful thrust"),
    output_real!(1229, "propulsion[2].azimuth", outputs.prop[1].azimuth).unit("rad").display("deg").desc("Pod 2: azimuth"),
    output_real!(1230, "propulsion[2].P_loss", outputs.prop[1].p_loss_w).unit("W").display("kW").desc("Propulsion circuit 2: motor copper plus converter losses (P_in = P_shaft + P_loss)"),
    output_real!(1231, "propulsion[2].T_prop", outputs.prop[1].thrust_gross_n).unit("N").display("kN").desc("Propeller 2: propeller thrust P_e / (1 - t), before the thrust deduction"),
    output_real!(1232, "propulsion[2].v_A", outputs.prop[1].v_a).unit("m/s").display("kn").desc("Propeller 2: advance speed (1 - w) u"),
    output_real!(1233, "propulsion[2].I", outputs.prop[1].i_a).unit("A").desc("Propulsion motor 2: rms line current"),
    output_real!(1234, "propulsion[2].f", outputs.prop[1].f_hz).unit("Hz").desc("Converter 2: output frequency"),

    // ---- outputs: tunnel thrusters (1300 bow, 1320 stern) ----
    output_real!(1300, "bowThruster.omega_pu", outputs.thr[0].omega_pu).unit("1").desc("Bow thruster motor: speed, per unit of rated speed"),
    output_real!(1301, "bowThruster.M_pu", outputs.thr[0].m_pu).unit("1").desc("Bow thruster motor: torque, per unit of rated torque"),
    output_real!(1302, "bowThruster.M_prop_pu", outputs.thr[0].m_prop_pu).unit("1").desc("Bow thruster: propeller torque, per unit of rated motor torque"),
    output_real!(1303, "bowThruster.I_pu", outputs.thr[0].i_pu).unit("1").desc("Bow thruster motor: current, per unit of rated current"),
    output_real!(1304, "bowThruster.pitch", outputs.thr[0].pitch).unit("1").desc("Bow thruster: pitch ratio P/D (signed)"),
    output_real!(1305, "bowThruster.gamma", outputs.thr[0].gamma).unit("1").desc("Bow thruster: soft-starter voltage ratio"),
    output_real!(1306, "bowThruster.thrust", outputs.thr[0].thrust_n).unit("N").display("kN").desc("Bow thruster: thrust (+ to starboard)"),
    output_real!(1307, "bowThruster.side_force", outputs.thr[0].side_force_n).unit("N").display("kN").desc("Bow thruster: resulting side force on the hull, suction included (+ to starboard)"),
    output_real!(1308, "bowThruster.yaw_moment", outputs.thr[0].yaw_moment_n_m).unit("N.m").display("kN.m").desc("Bow thruster: resulting yaw moment about G (+ bow to starboard)"),
    output_real!(1309, "bowThruster.m_ratio", outputs.thr[0].m_ratio).unit("1").desc("Bow thruster: speed ratio m = v / v_s (P17)"),
    output_real!(1310, "bowThruster.P_in", outputs.thr[0].p_in_w).unit("W").display("kW").desc("Bow thruster: active power drawn from the bus"),
    output_real!(1311, "bowThruster.P_shaft", outputs.thr[0].p_shaft_w).unit("W").display("kW").desc("bowThruster: motor shaft power"),
    output_real!(1312, "bowThruster.P_loss", outputs.thr[0].p_loss_w).unit("W").display("kW").desc("bowThruster: motor copper losses (the soft starter is lossless; P_in = P_shaft + P_loss)"),
    output_real!(1313, "bowThruster.I", outputs.thr[0].i_a).unit("A").desc("Bow thruster motor: rms line current (A), bowThruster.I_pu times the rated current of the motor as K_TR rates it"),
    output_real!(1320, "sternThruster.omega_pu", outputs.thr[1].omega_pu).unit("1").desc("Stern thruster motor: speed, per unit of rated speed"),
    output_real!(1321, "sternThruster.M_pu", outputs.thr[1].m_pu).unit("1").desc("Stern thruster motor: torque, per unit of rated torque"),
    output_real!(1322, "sternThruster.M_prop_pu", outputs.thr[1].m_prop_pu).unit("1").desc("Stern thruster: propeller torque, per unit of rated motor torque"),
    output_real!(1323, "sternThruster.I_pu", outputs.thr[1].i_pu).unit("1").desc("Stern thruster motor: current, per unit of rated current"),
    output_real!(1324, "sternThruster.pitch", outputs.thr[1].pitch).unit("1").desc("Stern thruster: pitch ratio P/D (signed)"),
    output_real!(1325, "sternThruster.gamma", outputs.thr[1].gamma).unit("1").desc("Stern thruster: soft-starter voltage ratio"),
    output_real!(1326, "sternThruster.thrust", outputs.thr[1].thrust_n).unit("N").display("kN").desc("Stern thruster: thrust (+ to starboard)"),
    output_real!(1327, "sternThruster.side_force", outputs.thr[1].side_force_n).unit("N").display("kN").desc("Stern thruster: resulting side force on the hull, suction included (+ to starboard)"),
    output_real!(1328, "sternThruster.yaw_moment", outputs.thr[1].yaw_moment_n_m).unit("N.m").display("kN.m").desc("Stern thruster: resulting yaw moment about G (+ bow to starboard)"),
    output_real!(1329, "sternThruster.m_ratio", outputs.thr[1].m_ratio).unit("1").desc("Stern thruster: speed ratio m = v / v_s (P17)"),
    output_real!(1330, "sternThruster.P_in", outputs.thr[1].p_in_w).unit("W").display("kW").desc("Stern thruster: active power drawn from the bus"),
    output_real!(1331, "sternThruster.P_shaft", outputs.thr[1].p_shaft_w).unit("W").display("kW").desc("sternThruster: motor shaft power"),
    output_real!(1332, "sternThruster.P_loss", outputs.thr[1].p_loss_w).unit("W").display("kW").desc("sternThruster: motor copper losses (the soft starter is lossless; P_in = P_shaft + P_loss)"),
    output_real!(1333, "sternThruster.I", outputs.thr[1].i_a).unit("A").desc("Stern thruster motor: rms line current (A), sternThruster.I_pu times the rated current of the motor as K_TR rates it"),

    // ---- outputs: rudder, grid, protection, maneuver (1400–1499) ----
    output_real!(1400, "rudder.angle", outputs.rudder_angle).unit("rad").display("deg").desc("Rudder angle (+ turns the bow to starboard)"),
    output_real!(1405, "hotel.P", outputs.hotel_p_w).unit("W").display("kW").desc("Hotel (ship-wide) load: active power at the bus voltage"),
    output_real!(1410, "grid.P", outputs.load_p_w).unit("W").display("kW").desc("Active power that the ship's loads draw from the bus"),
    output_real!(1411, "grid.Q", outputs.load_q_var).unit("var").display("kvar").desc("Reactive power that the ship's loads draw from the bus (+ = drawn, inductive)"),
    output_real!(1412, "grid.G", outputs.grid_g_s).unit("S").desc("The ship's load as an admittance Y = G - jB: conductance G (S, per phase of the star equivalent; grid.P = G U^2 with U the line-to-line voltage)"),
    output_real!(1413, "grid.B", outputs.grid_b_s).unit("S").desc("The ship's load as an admittance Y = G - jB: susceptance B (S, + = inductive; grid.Q = B U^2)"),
    output_bool!(1414, "grid.supply_lost", outputs.grid_supply_lost).desc("External grid: supply lost (grid.U_pu < grid.U_min): converters blocked, thruster starters dropped out"),
    output_bool!(1420, "protection.tripped", outputs.protection.tripped).desc("Any protective trip (or trip command) has operated"),
    output_bool!(1421, "pms.blackout", outputs.blackout).desc("Bus lost (blackout)"),
    output_real!(1430, "maneuver.advance", outputs.maneuver.advance).unit("m").desc("Advance at 90 deg of heading change, from maneuver.start; 0 until known"),
    output_real!(1431, "maneuver.transfer", outputs.maneuver.transfer).unit("m").desc("Transfer at 90 deg of heading change, from maneuver.start; 0 until known"),
    output_real!(1432, "maneuver.tactical_diameter", outputs.maneuver.tactical_diameter).unit("m").desc("Tactical diameter (180 deg of heading change), from maneuver.start; 0 until known"),
    output_real!(1433, "maneuver.turning_diameter", outputs.maneuver.turning_diameter).unit("m").desc("Turning (circulation) diameter of the steady turn; 0 until known"),

    // ---- outputs: protection, power management, quality of supply (1500–1599) ----
    output_int!(1500, "protection.trip_code", outputs.protection.first_code).desc("Code of the first trip, 100 * unit + function (units: 1, 2 generator sets, 11, 12 propulsion converters; functions: 1 I>, 2 I>>, 3 overload, 4 reverse power, 5 under-frequency, 6 over-frequency, 7 under-voltage, 8 over-voltage, 9 rack at its limit, 10 trip command, 11 converter over-current); 0 if none"),
    output_real!(1501, "protection.first_trip_time", outputs.protection.first_time).unit("s").desc("Time of the first trip; -1 if none"),
    output_int!(1502, "protection.n_trips", outputs.protection.n_trips).desc("Number of trips (one per unit tripped)"),
    output_int!(1503, "protection.last_trip_code", outputs.protection.last_code).desc("Code of the latest trip (coding as protection.trip_code); 0 if none"),
    output_real!(1504, "protection.last_trip_time", outputs.protection.last_time).unit("s").desc("Time of the latest trip; -1 if none"),
    output_bool!(1510, "genset[1].tripped", outputs.genset[0].tripped).desc("Generator set 1: breaker opened by a protection or a trip command (latched)"),
    output_bool!(1511, "genset[2].tripped", outputs.genset[1].tripped).desc("Generator set 2: breaker opened by a protection or a trip command (latched)"),
    output_bool!(1512, "propulsion[1].tripped", outputs.prop[0].tripped).desc("Converter 1 tripped by its over-current protection (latched; the drive is disabled)"),
    output_bool!(1513, "propulsion[2].tripped", outputs.prop[1].tripped).desc("Converter 2 tripped by its over-current protection (latched; the drive is disabled)"),
    output_bool!(1514, "bowThruster.start_blocked", outputs.thr[0].start_blocked).desc("Bow thruster: start request held back by the power management (too little spare power)"),
    output_bool!(1515, "sternThruster.start_blocked", outputs.thr[1].start_blocked).desc("Stern thruster: start request held back by the power management (too little spare power)"),
    output_real!(1520, "quality.f_min", outputs.quality.f_min_hz).unit("Hz").desc("Lowest bus frequency while the bus was live, since the start"),
    output_real!(1521, "quality.f_max", outputs.quality.f_max_hz).unit("Hz").desc("Highest bus frequency while the bus was live, since the start"),
    output_real!(1522, "quality.U_min_pu", outputs.quality.u_min_pu).unit("1").desc("Lowest bus voltage since the start, per unit of rated voltage (0 after a blackout)"),
    output_real!(1523, "quality.U_max_pu", outputs.quality.u_max_pu).unit("1").desc("Highest bus voltage since the start, per unit of rated voltage"),
    output_real!(1524, "quality.I_max_pu", outputs.quality.i_ratio_max).unit("1").desc("Highest generator current since the start, per unit of rated generator current (the over-current ratio I/I_r)"),
    output_real!(1525, "quality.rack_max_pu", outputs.quality.rack_max).unit("1").desc("Highest fuel-rack position since the start, per unit of rated engine torque"),
    output_real!(1526, "quality.P_max_pu", outputs.quality.p_max_pu).unit("1").desc("Highest active power of a set since the start, per unit of the set's rated power"),
    output_real!(1527, "quality.P_min_pu", outputs.quality.p_min_pu).unit("1").desc("Lowest active power of a set since the start, per unit of the set's rated power (negative = reverse power)"),
    output_real!(1528, "quality.I_conv_max_pu", outputs.quality.i_conv_max_pu).unit("1").desc("Highest propulsion-motor current since the start, per unit of rated motor current"),
    output_real!(1529, "quality.f_dev_max", outputs.quality.f_dev_max).unit("1").desc("Worst bus-frequency deviation max |f - f_r| / f_r since the start (class limit 0.10)"),
    output_real!(1530, "quality.U_dev_max", outputs.quality.u_dev_max).unit("1").desc("Worst bus-voltage deviation max |U - U_r| / U_r since the start (class limits -0.15 / +0.20)"),
    output_real!(1531, "quality.f_recovery_time", outputs.quality.f_recovery_s).unit("s").desc("Longest time the frequency stayed outside +-quality.f_band (an open excursion counts up to now; class limit 5 s)"),
    output_real!(1532, "quality.U_recovery_time", outputs.quality.u_recovery_s).unit("s").desc("Longest time the voltage stayed outside -quality.U_band_low / +quality.U_band_high (an open excursion counts up to now; class limit 1.5 s)"),
    output_bool!(1533, "quality.within_limits", outputs.quality.within_limits).desc("Frequency and voltage deviations and their recovery times within the class limits, and no blackout, since the start"),
    output_real!(1540, "pms.available_power", outputs.pms.available_w).unit("W").display("kW").desc("Available power: pms.P_limit * (sets on the bus) * protection.P_rated"),
    output_real!(1541, "pms.spare_power", outputs.pms.spare_w).unit("W").display("kW").desc("Spare power: available power minus the load of all consumers"),
    output_bool!(1542, "pms.limiting", outputs.pms.limiting).desc("The power management's power limit is acting on the propulsion converters (load above (P_limit - band) of the online capacity)"),
    output_bool!(1543, "pms.thruster_blocked", outputs.pms.thruster_blocked).desc("A thruster start is held back for want of spare power"),
    output_bool!(1544, "pms.standby_starting", outputs.pms.standby_starting).desc("A standby generator set is starting (its start-up delay is running)"),
    output_int!(1545, "pms.n_online", outputs.pms.n_online).desc("Generator sets on the bus"),

    // ---- outputs: extremes since maneuver.start (1600–1699; docs/model.md §16b) ----
    output_real!(1600, "maneuver.t_start", outputs.extremes.t_start).unit("s").desc("Time at which maneuver.start turned true: the start of the *_max/*_min extremes; -1 before"),
    output_real!(1601, "propulsion[1].I_max_pu", outputs.extremes.prop_i_max_pu[0]).unit("1").desc("Propulsion motor 1: highest current, per unit of rated motor current, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1602, "propulsion[2].I_max_pu", outputs.extremes.prop_i_max_pu[1]).unit("1").desc("Propulsion motor 2: highest current, per unit of rated motor current, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1603, "propulsion[1].M_max_pu", outputs.extremes.prop_m_max_pu[0]).unit("1").desc("Propulsion motor 1: highest |torque|, per unit of rated motor torque, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1604, "propulsion[2].M_max_pu", outputs.extremes.prop_m_max_pu[1]).unit("1").desc("Propulsion motor 2: highest |torque|, per unit of rated motor torque, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1605, "bowThruster.I_max_pu", outputs.extremes.thr_i_max_pu[0]).unit("1").desc("Bow thruster motor: highest current, per unit of rated current, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1606, "sternThruster.I_max_pu", outputs.extremes.thr_i_max_pu[1]).unit("1").desc("Stern thruster motor: highest current, per unit of rated current, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1607, "bowThruster.M_max_pu", outputs.extremes.thr_m_max_pu[0]).unit("1").desc("Bow thruster motor: highest |torque|, per unit of rated torque, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1608, "sternThruster.M_max_pu", outputs.extremes.thr_m_max_pu[1]).unit("1").desc("Stern thruster motor: highest |torque|, per unit of rated torque, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1609, "genset[1].I_max_pu", outputs.extremes.gen_i_max_pu[0]).unit("1").desc("Generator set 1: highest stator current, per unit of rated generator current, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1610, "genset[2].I_max_pu", outputs.extremes.gen_i_max_pu[1]).unit("1").desc("Generator set 2: highest stator current, per unit of rated generator current, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1611, "genset[1].P_max", outputs.extremes.gen_p_max_w[0]).unit("W").display("kW").desc("Generator set 1: highest active power, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1612, "genset[2].P_max", outputs.extremes.gen_p_max_w[1]).unit("W").display("kW").desc("Generator set 2: highest active power, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1613, "bus.U_min_pu", outputs.extremes.u_min_pu).unit("1").desc("Lowest bus voltage, per unit of rated voltage, since maneuver.start (at every accepted step and located event; 0 before); 0 after a blackout"),
    output_real!(1614, "bus.U_max_pu", outputs.extremes.u_max_pu).unit("1").desc("Highest bus voltage, per unit of rated voltage, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1615, "bus.f_min_pu", outputs.extremes.f_min_pu).unit("1").desc("Lowest bus frequency while the bus was live, per unit of rated frequency, since maneuver.start (at every accepted step and located event; 0 before)"),
    output_real!(1616, "bus.f_max_pu", outputs.extremes.f_max_pu).unit("1").desc("Highest bus frequency while the bus was live, per unit of rated frequency, since maneuver.start (at every accepted step and located event; 0 before)"),
    // ---- outputs: standard trials (1700–1799; docs/model.md §10) ----
    output_real!(1700, "maneuver.time_90", outputs.maneuver.time_90).unit("s").desc("Time from maneuver.start to 90 deg of heading change (located by the integrator); -1 until known"),
    output_real!(1701, "maneuver.time_180", outputs.maneuver.time_180).unit("s").desc("Time from maneuver.start to 180 deg of heading change (located by the integrator); -1 until known"),
    output_real!(1702, "maneuver.overshoot1", outputs.maneuver.overshoot1).unit("rad").display("deg").desc("Zig-zag (maneuver.kind = 1): first overshoot angle beyond maneuver.zigzag_heading (located at the yaw rate's zero); -1 until known"),
    output_real!(1703, "maneuver.overshoot2", outputs.maneuver.overshoot2).unit("rad").display("deg").desc("Zig-zag (maneuver.kind = 1): second overshoot angle; -1 until known"),
    output_real!(1704, "maneuver.time_overshoot1", outputs.maneuver.time_overshoot1).unit("s").desc("Zig-zag: time from maneuver.start to the first overshoot's heading extreme; -1 until known"),
    output_int!(1705, "maneuver.zigzag_switches", outputs.maneuver.zigzag_switches).desc("Zig-zag: number of reversals of the azimuth command so far (each located where the heading change reaches maneuver.zigzag_heading)"),
    output_real!(1706, "maneuver.azimuth_cmd", outputs.maneuver.azimuth_cmd).unit("rad").display("deg").desc("Azimuth set-point of the pods in force: the zig-zag's command while maneuver.kind = 1 executes, else propulsion[1].azimuth_set"),
    output_real!(1707, "maneuver.head_reach", outputs.maneuver.head_reach).unit("m").desc("Stop: travel along the initial course from maneuver.start until the surge speed reaches 0 (armed when moving ahead at the start); 0 until known"),
    output_real!(1708, "maneuver.lateral_deviation", outputs.maneuver.lateral_deviation).unit("m").desc("Stop: offset from the initial course when the surge speed reaches 0 (+ starboard); 0 until known"),
    output_real!(1709, "maneuver.time_to_stop", outputs.maneuver.time_to_stop).unit("s").desc("Stop: time from maneuver.start until the surge speed reaches 0 (located by the integrator); -1 until known"),
    output_real!(1710, "propulsion[1].P_brake", outputs.prop[0].p_brake_w).unit("W").display("kW").desc("Converter 1: power dissipated in its braking resistor (diode front end, motor generating)"),
    output_real!(1711, "propulsion[2].P_brake", outputs.prop[1].p_brake_w).unit("W").display("kW").desc("Converter 2: power dissipated in its braking resistor (diode front end, motor generating)"),
    output_real!(1712, "maneuver.P_brake_max", outputs.maneuver.p_brake_max_w).unit("W").display("kW").desc("Largest power in the propulsion converters' braking resistors (both together) at an accepted integrator step since maneuver.start"),
    // ---- outputs: the actuators' forces on the hull (1800–1899; docs/model.md section 13b) ----
    output_real!(1800, "actuators.X", outputs.actuators.x_n).unit("N").display("kN").desc("Sum of the actuators' forces on the hull (pods, tunnel thrusters, rudder; with hull.model = 1 the MMG screw and rudder), body x (forward)"),
    output_real!(1801, "actuators.Y", outputs.actuators.y_n).unit("N").display("kN").desc("Sum of the actuators' forces on the hull, body y (+ to starboard)"),
    output_real!(1802, "actuators.N", outputs.actuators.n_n_m).unit("N.m").display("kN.m").desc("Sum of the actuators' yaw moments about the hull's reference point, G (hull.model = 1: midship) (+ turns the bow to starboard)"),
    output_real!(1803, "actuators.F_north", outputs.actuators.f_north_n).unit("N").display("kN").desc("Sum of the actuators' forces, earth frame, towards north (rotated by the heading: vessel.psi with hull.external, else ship.psi)"),
    output_real!(1804, "actuators.F_east", outputs.actuators.f_east_n).unit("N").display("kN").desc("Sum of the actuators' forces, earth frame, towards east"),
    output_real!(1810, "propulsion[1].Fx", outputs.prop[0].fx_n).unit("N").display("kN").desc("Pod 1: force on the hull (thrust and strut), body x (forward)"),
    output_real!(1811, "propulsion[1].Fy", outputs.prop[0].fy_n).unit("N").display("kN").desc("Pod 1: force on the hull (thrust and strut), body y (+ to starboard)"),
    output_real!(1812, "propulsion[1].x_attack", outputs.prop[0].x_attack_m).unit("m").desc("Pod 1: point of attack of its force, body x from G (+ forward)"),
    output_real!(1813, "propulsion[1].y_attack", outputs.prop[0].y_attack_m).unit("m").desc("Pod 1: point of attack of its force, body y from G (+ to starboard)"),
    output_real!(1820, "propulsion[2].Fx", outputs.prop[1].fx_n).unit("N").display("kN").desc("Pod 2: force on the hull (thrust and strut), body x (forward)"),
    output_real!(1821, "propulsion[2].Fy", outputs.prop[1].fy_n).unit("N").display("kN").desc("Pod 2: force on the hull (thrust and strut), body y (+ to starboard)"),
    output_real!(1822, "propulsion[2].x_attack", outputs.prop[1].x_attack_m).unit("m").desc("Pod 2: point of attack of its force, body x from G (+ forward)"),
    output_real!(1823, "propulsion[2].y_attack", outputs.prop[1].y_attack_m).unit("m").desc("Pod 2: point of attack of its force, body y from G (+ to starboard)"),
    output_real!(1830, "bowThruster.x_attack", outputs.thr[0].x_attack_m).unit("m").desc("Bow thruster: point of attack of bowThruster.side_force, body x from G (+ forward): yaw_moment / side_force, the suction's shift included; the tunnel's position while the side force is below 5 % of the thrust"),
    output_real!(1831, "sternThruster.x_attack", outputs.thr[1].x_attack_m).unit("m").desc("Stern thruster: point of attack of sternThruster.side_force, body x from G (+ forward), as bowThruster.x_attack"),
    // ---- outputs: thrust control (1900–1909; docs/model.md §12a) ----
    output_real!(1900, "propulsion[1].thrust_available", outputs.prop[0].thrust_available_n).unit("N").display("kN").desc("Pod 1: useful thrust the drive can deliver now in the set-point's direction (N, >= 0), within the motor's torque (converter.I_lim) and power (converter.P_lim), the PMS's spare power and at the present advance; 0 on a dead bus or a tripped converter; 0 unless plant.thrust_control"),
    output_real!(1901, "propulsion[2].thrust_available", outputs.prop[1].thrust_available_n).unit("N").display("kN").desc("Pod 2: useful thrust the drive can deliver now in the set-point's direction (N, >= 0), within the motor's torque (converter.I_lim) and power (converter.P_lim), the PMS's spare power and at the present advance; 0 on a dead bus or a tripped converter; 0 unless plant.thrust_control"),
    output_real!(1902, "bowThruster.thrust_available", outputs.thr[0].thrust_available_n).unit("N").display("kN").desc("Bow thruster: thrust T_Th it can deliver now (N, >= 0): the rated thrust at the present motor speed once the motor is up and the pitch released, else 0 (not started, start blocked, dead bus); 0 unless plant.thrust_control"),
    output_real!(1903, "sternThruster.thrust_available", outputs.thr[1].thrust_available_n).unit("N").display("kN").desc("Stern thruster: thrust T_Th it can deliver now (N, >= 0): the rated thrust at the present motor speed once the motor is up and the pitch released, else 0 (not started, start blocked, dead bus, not fitted); 0 unless plant.thrust_control"),

    // ---- outputs: electrical energies since the start of the run (1910–1929; docs/model.md §16b.2) ----
    output_real!(1910, "genset[1].E", outputs.energy.gen_j[0]).unit("J").display("kWh").desc("Generator set 1: electrical energy delivered since the start of the run, the integral of genset[1].P (trapezoidal rule over every accepted integrator step and located event, independent of the communication step)"),
    output_real!(1911, "genset[2].E", outputs.energy.gen_j[1]).unit("J").display("kWh").desc("Generator set 2: electrical energy delivered since the start of the run, the integral of genset[2].P (trapezoidal rule over every accepted integrator step and located event, independent of the communication step)"),
    output_real!(1912, "propulsion[1].E_in", outputs.energy.prop_in_j[0]).unit("J").display("kWh").desc("Converter 1: energy drawn from the bus since the start of the run, the integral of propulsion[1].P_in (trapezoidal rule over every accepted integrator step and located event)"),
    output_real!(1913, "propulsion[2].E_in", outputs.energy.prop_in_j[1]).unit("J").display("kWh").desc("Converter 2: energy drawn from the bus since the start of the run, the integral of propulsion[2].P_in (trapezoidal rule over every accepted integrator step and located event)"),
    output_real!(1914, "bowThruster.E_in", outputs.energy.thr_in_j[0]).unit("J").display("kWh").desc("Bow thruster: energy drawn from the bus since the start of the run, the integral of bowThruster.P_in (trapezoidal rule over every accepted integrator step and located event)"),
    output_real!(1915, "sternThruster.E_in", outputs.energy.thr_in_j[1]).unit("J").display("kWh").desc("Stern thruster: energy drawn from the bus since the start of the run, the integral of sternThruster.P_in (trapezoidal rule over every accepted integrator step and located event)"),
    output_real!(1916, "hotel.E", outputs.energy.hotel_j).unit("J").display("kWh").desc("Hotel load: energy drawn from the bus since the start of the run, the integral of hotel.P (trapezoidal rule over every accepted integrator step and located event)"),
    // ---- parameters: ship (10000–10099) ----
    param_real!(10000, "ship.L", params.ship.length).unit("m").min(0.0).desc("Length between perpendiculars L (length base)"),
    param_real!(10001, "ship.v0", params.ship.v0).unit("m/s").display("kn").min(0.0).desc("Nominal speed v0 (speed base)"),
    Var::new(10002, "ship.F_b", Access::Real { get: |d| d.params.ship.force_base(&d.params.prop_motor), set: None }, Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated)).unit("N").display("kN").desc("Force base F_b = eta_D * 2 P_M / v0: nominal useful thrust of the main propellers = hull resistance at v0"),
    param_real!(10003, "ship.B", params.ship.beam).unit("m").min(0.0).desc("Beam B: a particular the default coefficients were estimated from (docs/parameters.md); the hull is re-estimated from it only with hull.estimate = true (docs/mmg.md section 5); used for the ship outline of the plots"),
    param_real!(10004, "ship.draft", params.ship.draft).unit("m").min(0.0).desc("Mean draft T: a particular the default coefficients were estimated from; the hull is re-estimated from it only with hull.estimate = true (docs/mmg.md section 5)"),
    param_real!(10005, "ship.displacement", params.ship.displacement).unit("kg").min(0.0).desc("Displacement as a mass: the mass the hull equations use is hull.m, estimated from this with hull.estimate = true (docs/mmg.md section 5)"),
    param_real!(10006, "ship.eta_D", params.ship.eta_d).unit("1").min(0.0).max(1.0).desc("Quasi-propulsive efficiency η_D (1): the force base is F_b = η_D Σ P_M / v0, the useful thrust of both propellers when both motors deliver their rated power at v0"),
    // ---- parameters: plant (10100–10199) ----
    param_real!(10100, "plant.K_TR", params.plant.k_tr).unit("1").min(0.0).max(1.0).desc("Bow-thruster power share K_TR (paper Table 1): thruster motor power / total propulsion motor power (3240 kW); the thruster is rescaled at constant tip speed"),
    param_real!(10101, "plant.K_TR_stern", params.plant.k_tr_stern).unit("1").min(0.0).max(1.0).desc("Stern-thruster power share (1); 0 = no stern thruster (the example vessel)"),
    param_real!(10102, "plant.P_hotel", params.plant.p_hotel_w).unit("W").display("kW").min(0.0).desc("Hotel load active power at rated voltage (W), constant impedance"),
    param_real!(10103, "plant.Q_hotel", params.plant.q_hotel_var).unit("var").display("kvar").desc("Hotel load reactive power at rated voltage (var), constant impedance"),
    param_real!(10104, "plant.omega_set", params.plant.omega_set).unit("1").min(0.0).desc("Speed set-point of the governors, per unit of rated engine speed"),
    param_real!(10105, "plant.U_set", params.plant.u_set).unit("1").min(0.0).desc("Voltage set-point of the AVRs, per unit of rated voltage"),
    param_real!(10106, "plant.thr_T_mech", params.plant.thr_t_mech_s).unit("s").min(0.0).desc("Mechanical time constant of a thruster drive J ω_r²/P_r (s), kept when K_TR rescales the thruster"),
    param_bool!(10107, "plant.thrust_control", params.plant.thrust_control).desc("Thrust control (docs/model.md section 12a): the pods take propulsion[j].thrust_set (N) through a shaft-speed controller and the tunnel thrusters bowThruster/sternThruster.thrust_set (N) through a pitch controller, instead of alpha_set, gamma_set and pitch_set; false (default) = the frequency and pitch set-points"),
    // ---- parameters: external grid (10200–10299) ----
    param_bool!(10200, "grid.external", params.grid.external).desc("true: the generator sets are out and the bus is supplied from outside (grid.U_pu, grid.f_pu)"),
    param_real!(10201, "grid.U_min", params.grid.u_min_pu).unit("1").min(0.0).max(1.0).desc("External grid: under-voltage level, per unit; below it the supply counts as lost (converters block and restart flying, thruster starters drop out and soft-start again, pms.blackout)"),
    // ---- parameters: genset (11000–) ----
    param_real!(11000, "genset.P_rated", params.genset.p_engine_w).unit("W").display("kW").min(0.0).desc("Engine rated power P_D (W)"),
    param_real_scaled!(11001, "genset.omega_rated", params.genset.n_rated_rpm, RPM_TO_RAD_PER_S).unit("rad/s").display("rpm").min(0.0).desc("Rated engine speed (1000 rpm)"),
    param_real!(11002, "genset.J", params.genset.j_kg_m2).unit("kg.m2").min(0.0).desc("Moment of inertia J_D of engine, flywheel, coupling and generator rotor, reduced to the engine shaft (kg·m²)"),
    param_real!(11003, "genset.T_sp", params.genset.t_sp_s).unit("s").min(0.0).desc("Servo-motor time constant T_sp (s)"),
    param_real!(11004, "genset.K_fb", params.genset.k_fb).unit("1").min(0.0).desc("Rigid (static) feedback gain K_fb (per unit speed per unit rack). 0 = isochronous (default); K_fb > 0 gives a static droop of K_fb per unit speed per unit rack"),
    param_real!(11005, "genset.xi_ref", params.genset.xi_ref).unit("1").desc("Rack position ξ_ref at which the droop characteristic passes through ω̄_set (per unit of rated torque)"),
    param_real!(11006, "genset.K_is", params.genset.k_is).unit("1").min(0.0).desc("Isodromic (flexible) feedback gain K_is (per unit speed per unit rack), the transient droop"),
    param_real!(11007, "genset.T_is", params.genset.t_is_s).unit("s").min(0.0).desc("Isodromic feedback time constant T_is (s), the reset time"),
    param_real!(11008, "genset.xi_max", params.genset.xi_max).unit("1").min(0.0).desc("Upper rack limit ξ_max (per unit of rated torque, the 10 % overload)"),
    param_real!(11009, "genset.rack_rate", params.genset.rack_rate_per_s).unit("1/s").min(0.0).desc("Rack rate limit (per unit of rated torque per second)"),
    param_real!(11010, "genset.S_rated", params.genset.s_gen_va).unit("VA").display("kVA").min(0.0).desc("Generator rated apparent power S_G (VA)"),
    param_real!(11011, "genset.U_rated", params.genset.u_rated_v).unit("V").min(0.0).desc("Rated line-to-line voltage (V)"),
    param_real!(11012, "genset.f_rated", params.genset.f_rated_hz).unit("Hz").min(0.0).desc("Rated frequency (Hz)"),
    param_real!(11013, "genset.pf_rated", params.genset.pf_rated).unit("1").min(0.0).max(1.0).desc("Rated power factor of the generator (informative: the rated electrical power S_G cos phi; the relays and the PMS rate a set by its engine power genset.P_rated)"),
    param_real!(11014, "genset.X_d", params.genset.x_d).unit("1").min(0.0).desc("Synchronous d-axis reactance X_d (per unit on S_G and the rated voltage)"),
    param_real!(11015, "genset.X_dp", params.genset.x_dp).unit("1").min(0.0).desc("Transient d-axis reactance X'_d (per unit)"),
    param_real!(11016, "genset.T_d0p", params.genset.t_d0p_s).unit("s").min(0.0).desc("d-axis open-circuit transient time constant T'_d0 (s)"),
    param_real!(11017, "genset.T_A", params.genset.t_a_s).unit("s").min(0.0).desc("Exciter time constant T_A (s)"),
    param_real!(11018, "genset.K_A", params.genset.k_a).unit("1").min(0.0).desc("Regulator (proportional) gain K_A (per unit field voltage per unit voltage error)"),
    param_bool!(11019, "genset.avr_PI", params.genset.avr_pi).desc("PI regulator (true, default: no steady-state voltage error) or proportional only (false: the paper's T_A dE_fd/dt = K_A (U_set − U_G) − E_fd, with a steady-state error U_set − U_G = E_fd / K_A)"),
    param_real!(11020, "genset.T_I", params.genset.t_i_s).unit("s").min(0.0).desc("Integral time T_I of the PI regulator (s): integral gain K_A / T_I. Default 1.0 s"),
    param_real!(11021, "genset.E_fd_min", params.genset.e_fd_min).unit("1").desc("Lower field-voltage ceiling E_fd_min (per unit)"),
    param_real!(11022, "genset.E_fd_max", params.genset.e_fd_max).unit("1").desc("Upper field-voltage ceiling E_fd_max (per unit)"),
    // ---- parameters: propulsionMotor (11100–) ----
    param_real!(11100, "propulsionMotor.P_rated", params.prop_motor.p_rated_w).unit("W").display("kW").min(0.0).desc("Rated shaft power P_r (W)"),
    param_real!(11101, "propulsionMotor.U_rated", params.prop_motor.u_rated_v).unit("V").min(0.0).desc("Rated line-to-line voltage (V)"),
    param_real!(11102, "propulsionMotor.f_rated", params.prop_motor.f_rated_hz).unit("Hz").min(0.0).desc("Rated frequency (Hz)"),
    param_real_scaled!(11103, "propulsionMotor.omega_rated", params.prop_motor.n_rated_rpm, RPM_TO_RAD_PER_S).unit("rad/s").display("rpm").min(0.0).desc("Rated motor speed (247.5 rpm)"),
    param_real!(11104, "propulsionMotor.R_s", params.prop_motor.r_s).unit("1").min(0.0).desc("Stator resistance R_s (per unit)"),
    param_real!(11105, "propulsionMotor.X_ls", params.prop_motor.x_ls).unit("1").min(0.0).desc("Stator leakage reactance X_ls at rated frequency (per unit)"),
    param_real!(11106, "propulsionMotor.X_m", params.prop_motor.x_m).unit("1").min(0.0).desc("Magnetising reactance X_m at rated frequency (per unit)"),
    param_real!(11107, "propulsionMotor.R_r", params.prop_motor.r_r).unit("1").min(0.0).desc("Rotor resistance referred to the stator R_r (per unit)"),
    param_real!(11108, "propulsionMotor.X_lr", params.prop_motor.x_lr).unit("1").min(0.0).desc("Rotor leakage reactance X_lr at rated frequency (per unit)"),
    param_real!(11109, "propulsionMotor.s_r", params.prop_motor.s_r).unit("1").min(0.0).max(0.5).desc("Rated slip s_r (per unit of synchronous speed)"),
    param_real!(11110, "propulsionMotor.J", params.prop_motor.j_kg_m2).unit("kg.m2").min(0.0).desc("Moment of inertia J of motor rotor, shaft, propeller and entrained water, on the motor shaft (kg·m²)"),
    param_real!(11111, "propulsionMotor.friction", params.prop_motor.friction_pu).unit("1").min(0.0).desc("Viscous friction torque at rated speed (per unit of rated torque), M̄_f = k ω̄. Default 0 (propulsion: bearing and seal losses are inside the propeller torque curve); a thruster typically sets 0.01–0.02"),
    // ---- parameters: converter (11200–) ----
    param_real!(11200, "converter.eta", params.conv.eta).unit("1").min(0.0).max(1.0).desc("Efficiency η (input active power = motor power / η)"),
    param_real!(11201, "converter.cos_phi_in", params.conv.cos_phi_in).unit("1").min(0.0).max(1.0).desc("Displacement power factor of the front end cos φ_in"),
    param_real!(11202, "converter.gamma0", params.conv.gamma0).unit("1").min(0.0).max(1.0).desc("Low-frequency voltage boost γ_0 (per unit)"),
    param_real!(11203, "converter.alpha_rate", params.conv.alpha_rate_per_s).unit("1/s").min(0.0).desc("Frequency ramp rate limit |dα/dt| (per unit of rated frequency per second)"),
    param_real!(11204, "converter.tau_alpha", params.conv.tau_alpha_s).unit("s").min(0.0).desc("Time constant of the proportional approach to α_set near the set-point (s), so the ramp ends without chattering"),
    param_real!(11205, "converter.I_lim", params.conv.i_lim).unit("1").min(0.0).desc("Motor current limit I_lim (per unit of rated motor current)"),
    param_real!(11206, "converter.I_band", params.conv.i_band).unit("1").min(0.0).desc("Width of the current-limit band as a fraction of I_lim"),
    param_bool!(11207, "converter.regenerative", params.conv.regenerative).desc("Regenerative (active) front end"),
    param_real!(11208, "converter.P_lim", params.conv.p_lim).unit("1").min(0.0).desc("Motor shaft power limit P_lim, per unit of rated motor power, applied like the current limit (the drive's power limitation)"),
    // ---- parameters: propeller (11300–) ----
    param_real!(11300, "propeller.a_T", params.propeller.a_t).unit("1").min(1.0).desc("Thrust coefficient a_T (1): per-unit bollard thrust at ω̄ = 1; b_T = a_T − 1"),
    param_real!(11301, "propeller.a_Q", params.propeller.a_q).unit("1").min(1.0).desc("Torque coefficient a_Q (1): per-unit bollard torque at ω̄ = 1; b_Q = a_Q − 1"),
    param_real!(11302, "propeller.wake", params.propeller.wake).unit("1").min(0.0).max(1.0).desc("Wake fraction w (1): v_A = (1 − w) v_x"),
    param_real!(11303, "propeller.t", params.propeller.thrust_deduction).unit("1").min(0.0).max(1.0).desc("Thrust deduction t (1): useful thrust P_e = (1 − t) × propeller thrust"),
    param_real!(11304, "propeller.astern_factor", params.propeller.astern_factor).unit("1").min(0.0).desc("Astern factor (1): thrust for reverse rotation (ω̄ < 0) relative to the mirrored ahead value; torque is mirrored unscaled"),
    param_real!(11305, "propeller.K_P", params.propeller.k_p).unit("1").min(0.0).max(1.0).desc("Share K_P of this propeller in the force base F_b = Σ P_ej0 (1)"),
    // ---- parameters: pod[1] (11400–) ----
    param_real!(11400, "pod[1].x", params.pod[0].x_pod).unit("1").desc("x̄_pod (1): steering axis along X as a fraction of L, signed (< 0 aft)"),
    param_real!(11401, "pod[1].y", params.pod[0].y_pod).unit("1").desc("ȳ_pod (1): transverse offset as a fraction of L, signed (+ starboard)"),
    param_real!(11402, "pod[1].C_RY", params.pod[0].c_ry).unit("1").min(0.0).desc("C_RY of strut and housing (1): sway force per rad at v̄ = 1, on F_b"),
    param_real!(11403, "pod[1].C_RX", params.pod[0].c_rx).unit("1").min(0.0).desc("C_RX of strut and housing (1): surge drag per rad of |β_RP| at v̄ = 1, on F_b"),
    param_real!(11404, "pod[1].K_R", params.pod[0].k_r).unit("1").min(0.0).desc("K_R (1): effectiveness of the azimuth as a rudder angle"),
    param_real!(11405, "pod[1].chi_C", params.pod[0].chi_c).unit("1").min(0.0).desc("χ_C (1): flow straightening at the pod"),
    param_real!(11406, "pod[1].eps", params.pod[0].eps).unit("1").min(0.0).desc("ε (1): = −x̄_pod (geometric)"),
    param_real!(11407, "pod[1].slew_rate", params.pod[0].slew_rate).unit("rad/s").display("deg/s").min(0.0).desc("Slewing rate limit (rad/s)"),
    param_real!(11408, "pod[1].tau", params.pod[0].tau).unit("s").min(0.0).desc("Slewing follow-up time constant τ (s)"),
    // ---- parameters: pod[2] (11420–) ----
    param_real!(11420, "pod[2].x", params.pod[1].x_pod).unit("1").desc("x̄_pod (1): steering axis along X as a fraction of L, signed (< 0 aft)"),
    param_real!(11421, "pod[2].y", params.pod[1].y_pod).unit("1").desc("ȳ_pod (1): transverse offset as a fraction of L, signed (+ starboard)"),
    param_real!(11422, "pod[2].C_RY", params.pod[1].c_ry).unit("1").min(0.0).desc("C_RY of strut and housing (1): sway force per rad at v̄ = 1, on F_b"),
    param_real!(11423, "pod[2].C_RX", params.pod[1].c_rx).unit("1").min(0.0).desc("C_RX of strut and housing (1): surge drag per rad of |β_RP| at v̄ = 1, on F_b"),
    param_real!(11424, "pod[2].K_R", params.pod[1].k_r).unit("1").min(0.0).desc("K_R (1): effectiveness of the azimuth as a rudder angle"),
    param_real!(11425, "pod[2].chi_C", params.pod[1].chi_c).unit("1").min(0.0).desc("χ_C (1): flow straightening at the pod"),
    param_real!(11426, "pod[2].eps", params.pod[1].eps).unit("1").min(0.0).desc("ε (1): = −x̄_pod (geometric)"),
    param_real!(11427, "pod[2].slew_rate", params.pod[1].slew_rate).unit("rad/s").display("deg/s").min(0.0).desc("Slewing rate limit (rad/s)"),
    param_real!(11428, "pod[2].tau", params.pod[1].tau).unit("s").min(0.0).desc("Slewing follow-up time constant τ (s)"),
    // ---- parameters: rudder (11500–) ----
    param_real!(11500, "rudder.C_RY", params.rudder.c_ry).unit("1").min(0.0).desc("C_RY (1): sway force per rad of β_RP at v̄ = 1, on F_b"),
    param_real!(11501, "rudder.C_RX", params.rudder.c_rx).unit("1").min(0.0).desc("C_RX (1): surge drag per rad of |β_RP| at v̄ = 1, on F_b"),
    param_real!(11502, "rudder.K_R", params.rudder.k_r).unit("1").min(0.0).desc("K_R (1): effectiveness of the rudder angle"),
    param_real!(11503, "rudder.chi_C", params.rudder.chi_c).unit("1").min(0.0).desc("χ_C (1): flow-straightening influence of hull and propellers on the rudder's drift"),
    param_real!(11504, "rudder.eps", params.rudder.eps).unit("1").min(0.0).desc("ε (1): yaw-rate term of (P35), = l_R/L (geometric)"),
    param_real!(11505, "rudder.x", params.rudder.x_r).unit("1").desc("X̄_R (1): rudder position along X as a fraction of L, signed (< 0 aft)"),
    param_real!(11506, "rudder.angle_max", params.rudder.angle_max).unit("rad").display("deg").min(0.0).desc("Rudder angle limit (rad)"),
    param_real!(11507, "rudder.rate_max", params.rudder.rate_max).unit("rad/s").display("deg/s").min(0.0).desc("Servo rate limit (rad/s)"),
    param_real!(11508, "rudder.tau", params.rudder.tau).unit("s").min(0.0).desc("Servo follow-up time constant τ (s): proportional band rate_max·τ"),
    // ---- parameters: thrusterMotor (11600–) ----
    param_real!(11600, "thrusterMotor.R_s", params.thr_motor.r_s).unit("1").min(0.0).desc("Stator resistance R_s (per unit)"),
    param_real!(11601, "thrusterMotor.X_ls", params.thr_motor.x_ls).unit("1").min(0.0).desc("Stator leakage reactance X_ls at rated frequency (per unit)"),
    param_real!(11602, "thrusterMotor.X_m", params.thr_motor.x_m).unit("1").min(0.0).desc("Magnetising reactance X_m at rated frequency (per unit)"),
    param_real!(11603, "thrusterMotor.R_r", params.thr_motor.r_r).unit("1").min(0.0).desc("Rotor resistance referred to the stator R_r (per unit)"),
    param_real!(11604, "thrusterMotor.X_lr", params.thr_motor.x_lr).unit("1").min(0.0).desc("Rotor leakage reactance X_lr at rated frequency (per unit)"),
    param_real!(11605, "thrusterMotor.s_r", params.thr_motor.s_r).unit("1").min(0.0).max(0.5).desc("Rated slip s_r (per unit of synchronous speed)"),
    param_real!(11606, "thrusterMotor.friction", params.thr_motor.friction_pu).unit("1").min(0.0).desc("Viscous friction torque at rated speed (per unit of rated torque), M̄_f = k ω̄. Default 0 (propulsion: bearing and seal losses are inside the propeller torque curve); a thruster typically sets 0.01–0.02"),
    // ---- parameters: softStarter (11700–) ----
    param_real!(11700, "softStarter.T_ramp", params.soft_starter.t_ramp_s).unit("s").min(0.0).desc("Ramp time of γ_Th from 0 to 1 (s)"),
    param_real!(11701, "softStarter.tau", params.soft_starter.tau_s).unit("s").min(0.0).desc("Time constant of the proportional approach to the command near it (s)"),
    // ---- parameters: bowThruster (11800–) ----
    param_real!(11800, "bowThruster.D_ref", params.thruster[0].d).unit("m").min(0.0).desc("Reference design (rescaled by K_TR at constant tip speed): Propeller (tunnel) diameter D (m)"),
    param_real!(11801, "bowThruster.n0_ref", params.thruster[0].n0).unit("Hz").min(0.0).desc("Reference design: Rated propeller speed n_0 (rev/s), at rated motor speed (ω̄_Th = 1)"),
    param_real!(11802, "bowThruster.P_ref", params.thruster[0].power_rated_w).unit("W").display("kW").min(0.0).desc("Reference design: Rated power of the thruster motor (W); with n_0 it sets the torque base"),
    param_real!(11803, "bowThruster.zeta_k", params.thruster[0].zeta_k).unit("1").min(0.0).desc("Tunnel resistance coefficient ζ_k (1), (P6)–(P9): inlet, outlet, grids and wall friction of the tunnel, in dynamic heads of the jet; 0.1 … 0.3 for usual tunnels"),
    param_real!(11804, "bowThruster.t_Th", params.thruster[0].t_th).unit("1").desc("Absorption coefficient t_Th (1), (P16): T_Th = P_Th (1 + t_Th), the share the tunnel and the hull add to the screw's own thrust; ≈ 0.1"),
    param_real!(11805, "bowThruster.x_h", params.thruster[0].x_h).unit("1").min(-0.5).max(0.5).desc("Position of the tunnel along X as a fraction of L, signed (1): bow +0.45, stern −0.42"),
    param_real!(11806, "bowThruster.pd_max", params.thruster[0].pd_max).unit("1").min(0.0).max(2.0).desc("Largest pitch ratio |P/D|: the clamp of the set-point (the K_TR sizing keeps the reference design's P/D; a larger pd_max loads the motor beyond its rating at full pitch)"),
    param_real!(11807, "bowThruster.pitch_rate", params.thruster[0].pitch_rate).unit("1/s").min(0.0).desc("Pitch servo rate limit (P/D per s)"),
    param_real!(11808, "bowThruster.pitch_tau", params.thruster[0].pitch_tau).unit("s").min(0.0).desc("Pitch servo time constant of the first-order link inside the rate limit (s)"),
    param_real!(11809, "bowThruster.k_Q0", params.thruster[0].kq0).unit("1").min(0.0).desc("Zero-pitch torque coefficient k_Q0 (1): the drag torque of the blades at P/D = 0"),
    param_real!(11810, "bowThruster.pd_blend", params.thruster[0].pd_blend).unit("1").min(0.0).desc("|P/D| at and above which (P11)/(P12) are used as printed (1); below, the C¹ blend to k_p = 0, k_Q = k_Q0 at P/D = 0"),
    param_real!(11811, "bowThruster.lambda_max", params.thruster[0].lambda_max).unit("1").min(0.0).desc("Clip of the advance λ to [−lambda_max, +lambda_max] (1): the range of the fits"),
    param_real!(11812, "bowThruster.rho", params.thruster[0].rho).unit("kg/m3").min(0.0).desc("Water density ρ (kg/m³)"),
    param_bool!(11813, "bowThruster.momentum_vs", params.thruster[0].momentum_vs).desc("true (default): v_s of (P17) is the momentum jet speed √(|T_Th|/(ρ A_0)), the one the published tunnel-thruster data use and the one with which the paper's 3-5 kn statement holds; false: (P10)'s λ_s n D"),
    param_real!(11814, "bowThruster.ready_speed", params.thruster[0].ready_speed).unit("1").min(0.0).desc("Interlock: motor speed at which the pitch servo is released (per unit of rated)"),
    param_real!(11815, "bowThruster.ready_drop_speed", params.thruster[0].ready_drop_speed).unit("1").min(0.0).desc("Interlock with a latch: motor speed below which a released servo is blocked again (per unit of rated)"),
    param_real!(11816, "bowThruster.ready_gamma", params.thruster[0].ready_gamma).unit("1").min(0.0).max(1.0).desc("Interlock: soft-starter output γ_Th at which the start counts as finished (1)"),
    // ---- parameters: thruster suction (11850–) ----
    param_real!(11850, "bowThruster.m_rec", params.thruster[0].m_rec).unit("1").min(1.0).max(10.0).desc("Bow thruster: Speed ratio m = v / v_s at and above which the suction force has vanished (1, > 1): above the range m <= 1 of the paper's fits (19), (21) the suction share 1 - T0 falls smoothly to 0 here (docs/model.md §11.4; 1.5 after Chislett and Bjørheden 1966)"),
    param_real!(11851, "sternThruster.m_rec", params.thruster[1].m_rec).unit("1").min(1.0).max(10.0).desc("Stern thruster: Speed ratio m = v / v_s at and above which the suction force has vanished (1, > 1): above the range m <= 1 of the paper's fits (19), (21) the suction share 1 - T0 falls smoothly to 0 here (docs/model.md §11.4; 1.5 after Chislett and Bjørheden 1966)"),
    // ---- parameters: sternThruster (11900–) ----
    param_real!(11900, "sternThruster.D_ref", params.thruster[1].d).unit("m").min(0.0).desc("Reference design (rescaled by K_TR at constant tip speed): Propeller (tunnel) diameter D (m)"),
    param_real!(11901, "sternThruster.n0_ref", params.thruster[1].n0).unit("Hz").min(0.0).desc("Reference design: Rated propeller speed n_0 (rev/s), at rated motor speed (ω̄_Th = 1)"),
    param_real!(11902, "sternThruster.P_ref", params.thruster[1].power_rated_w).unit("W").display("kW").min(0.0).desc("Reference design: Rated power of the thruster motor (W); with n_0 it sets the torque base"),
    param_real!(11903, "sternThruster.zeta_k", params.thruster[1].zeta_k).unit("1").min(0.0).desc("Tunnel resistance coefficient ζ_k (1), (P6)–(P9): inlet, outlet, grids and wall friction of the tunnel, in dynamic heads of the jet; 0.1 … 0.3 for usual tunnels"),
    param_real!(11904, "sternThruster.t_Th", params.thruster[1].t_th).unit("1").desc("Absorption coefficient t_Th (1), (P16): T_Th = P_Th (1 + t_Th), the share the tunnel and the hull add to the screw's own thrust; ≈ 0.1"),
    param_real!(11905, "sternThruster.x_h", params.thruster[1].x_h).unit("1").min(-0.5).max(0.5).desc("Position of the tunnel along X as a fraction of L, signed (1): bow +0.45, stern −0.42"),
    param_real!(11906, "sternThruster.pd_max", params.thruster[1].pd_max).unit("1").min(0.0).max(2.0).desc("Largest pitch ratio |P/D|: the clamp of the set-point (the K_TR sizing keeps the reference design's P/D; a larger pd_max loads the motor beyond its rating at full pitch)"),
    param_real!(11907, "sternThruster.pitch_rate", params.thruster[1].pitch_rate).unit("1/s").min(0.0).desc("Pitch servo rate limit (P/D per s)"),
    param_real!(11908, "sternThruster.pitch_tau", params.thruster[1].pitch_tau).unit("s").min(0.0).desc("Pitch servo time constant of the first-order link inside the rate limit (s)"),
    param_real!(11909, "sternThruster.k_Q0", params.thruster[1].kq0).unit("1").min(0.0).desc("Zero-pitch torque coefficient k_Q0 (1): the drag torque of the blades at P/D = 0"),
    param_real!(11910, "sternThruster.pd_blend", params.thruster[1].pd_blend).unit("1").min(0.0).desc("|P/D| at and above which (P11)/(P12) are used as printed (1); below, the C¹ blend to k_p = 0, k_Q = k_Q0 at P/D = 0"),
    param_real!(11911, "sternThruster.lambda_max", params.thruster[1].lambda_max).unit("1").min(0.0).desc("Clip of the advance λ to [−lambda_max, +lambda_max] (1): the range of the fits"),
    param_real!(11912, "sternThruster.rho", params.thruster[1].rho).unit("kg/m3").min(0.0).desc("Water density ρ (kg/m³)"),
    param_bool!(11913, "sternThruster.momentum_vs", params.thruster[1].momentum_vs).desc("true (default): v_s of (P17) is the momentum jet speed √(|T_Th|/(ρ A_0)), the one the published tunnel-thruster data use and the one with which the paper's 3-5 kn statement holds; false: (P10)'s λ_s n D"),
    param_real!(11914, "sternThruster.ready_speed", params.thruster[1].ready_speed).unit("1").min(0.0).desc("Interlock: motor speed at which the pitch servo is released (per unit of rated)"),
    param_real!(11915, "sternThruster.ready_drop_speed", params.thruster[1].ready_drop_speed).unit("1").min(0.0).desc("Interlock with a latch: motor speed below which a released servo is blocked again (per unit of rated)"),
    param_real!(11916, "sternThruster.ready_gamma", params.thruster[1].ready_gamma).unit("1").min(0.0).max(1.0).desc("Interlock: soft-starter output γ_Th at which the start counts as finished (1)"),
    // ---- parameters: hull (12000–) ----
    param_real!(12000, "hull.C11", params.hull.c11).unit("1").desc("C_11 (1): R̄_X at β = 0, v̄ = 1; = 1 by the nominal consistency Σ K_Pj P̄_ej = R̄_X"),
    param_real!(12001, "hull.C12", params.hull.c12).unit("1").desc("C_12 (1): −sin⁴1.5β term of (P32)"),
    param_real!(12002, "hull.C13", params.hull.c13).unit("1").desc("C_13 (1): (2β/π)³ term of (P32); chosen so that R̄_X(90°) = 0"),
    param_real!(12003, "hull.C21", params.hull.c21).unit("1").desc("C_21 (1): sin2β cosβ term of (P33); small-angle sway slope 2 C_21 per rad"),
    param_real!(12004, "hull.C22", params.hull.c22).unit("1").desc("C_22 (1): sin²β term of (P33) = cross-flow drag, R̄_Y(90°) at v̄ = 1"),
    param_real!(12005, "hull.C23", params.hull.c23).unit("1").desc("C_23 (1): sin⁴2β term of (P33)"),
    param_real!(12006, "hull.C24", params.hull.c24).unit("1").desc("C_24 (1): sway force from yaw rate, + C_24 Ω̄ v̄x (force on F_b per Ω̄ on v0/L)"),
    param_real!(12007, "hull.C61", params.hull.c61).unit("1").desc("C_61 (1): sin2β term of (P34), viscous part of the positional moment (on F_b L/2)"),
    param_real!(12008, "hull.C62", params.hull.c62).unit("1").desc("C_62 (1): sinβ term of (P34)"),
    param_real!(12009, "hull.C63", params.hull.c63).unit("1").desc("C_63 (1): sin³2β term of (P34)"),
    param_real!(12010, "hull.C64", params.hull.c64).unit("1").desc("C_64 (1): sin⁴2β term of (P34)"),
    param_real!(12011, "hull.C65", params.hull.c65).unit("1").desc("C_65 (1): linear yaw damping, − C_65 Ω̄ v̄ (moment on F_b L/2)"),
    param_real!(12012, "hull.C66", params.hull.c66).unit("1").desc("C_66 (1): quadratic cross-flow yaw damping, − C_66 Ω̄|Ω̄| (moment on F_b L/2)"),
    // ---- parameters: hull (12050–) ----
    param_real!(12050, "hull.m", params.hull.masses.mass).unit("kg").min(0.0).desc("Ship mass m (kg)"),
    param_real!(12051, "hull.lambda11", params.hull.masses.lambda11).unit("kg").min(0.0).desc("Surge added mass λ11 (kg)"),
    param_real!(12052, "hull.lambda22", params.hull.masses.lambda22).unit("kg").min(0.0).desc("Sway added mass λ22 (kg)"),
    param_real!(12053, "hull.J_z", params.hull.masses.j_z).unit("kg.m2").min(0.0).desc("Yaw moment of inertia J_Z about G (kg m²)"),
    param_real!(12054, "hull.lambda66", params.hull.masses.lambda66).unit("kg.m2").min(0.0).desc("Yaw added moment of inertia λ66 (kg m²)"),
    // ---- parameters: maneuver (12100–) ----
    param_real!(12100, "maneuver.fit_T_start", params.maneuver.fit_start).unit("1").min(0.0).desc("Start of the circle-fit window, relative time T (1)"),
    param_real!(12101, "maneuver.fit_T_end", params.maneuver.fit_end).unit("1").min(0.0).desc("End of the circle-fit window, relative time T (1)"),
    // ---- parameters: standard trials (12200–12299) ----
    Var::new(12200, "maneuver.kind", Access::Integer { get: |d| d.params.maneuver.kind, set: Some(|d, v| d.params.maneuver.kind = v) },
        Causality::Parameter, Variability::Fixed, Some(Initial::Exact)).min(0.0).max(1.0)
        .desc("What steers from maneuver.start on: 0 = the inputs (propulsion[j].azimuth_set, rudder.angle_set), 1 = the zig-zag test executed by the FMU (by the pods, or by the rudder when maneuver.zigzag_by_rudder)"),
    param_real!(12201, "maneuver.zigzag_azimuth", params.maneuver.zigzag_azimuth).unit("rad").display("deg").min(-std::f64::consts::PI).max(std::f64::consts::PI).desc("Zig-zag: pod azimuth, or rudder angle when maneuver.zigzag_by_rudder, of the first turn (rad; sign = side, + turns the bow to starboard; 10 deg)"),
    param_real!(12202, "maneuver.zigzag_heading", params.maneuver.zigzag_heading).unit("rad").display("deg").min(0.0).max(std::f64::consts::PI).desc("Zig-zag: heading change that reverses the azimuth or rudder command (rad; 10 deg)"),
    // ---- parameters: protection (13000–13099) ----
    param_bool!(13000, "protection.enabled", params.protection.enabled).desc("Relays of the generator sets and converters in service (trip commands act regardless)"),
    param_real!(13001, "protection.I1_pu", params.protection.i1_pu).unit("1").min(0.0).desc("Over-current stage I> pick-up, per unit of rated generator current (ABS 4-8-2/9.11.1: not above 1.15)"),
    param_real!(13002, "protection.I1_delay", params.protection.i1_delay_s).unit("s").min(0.0).desc("Over-current stage I> delay (definite time)"),
    param_real!(13003, "protection.I2_pu", params.protection.i2_pu).unit("1").min(0.0).desc("Over-current stage I>> (short-time) pick-up, per unit of rated generator current"),
    param_real!(13004, "protection.I2_delay", params.protection.i2_delay_s).unit("s").min(0.0).desc("Over-current stage I>> delay"),
    param_real!(13005, "protection.P_over_pu", params.protection.p_over_pu).unit("1").min(0.0).desc("Overload pick-up: active power of a set, per unit of protection.P_rated"),
    param_real!(13006, "protection.P_over_delay", params.protection.p_over_delay_s).unit("s").min(0.0).desc("Overload delay"),
    param_real!(13007, "protection.P_rev_pu", params.protection.p_rev_pu).unit("1").min(0.0).desc("Reverse-power pick-up (magnitude): picks up at P <= -P_rev_pu * protection.P_rated (8-15 % for diesels)"),
    param_real!(13008, "protection.P_rev_delay", params.protection.p_rev_delay_s).unit("s").min(0.0).desc("Reverse-power delay"),
    param_real!(13009, "protection.f_under_pu", params.protection.f_under_pu).unit("1").min(0.0).max(1.0).desc("Under-frequency pick-up, per unit of rated frequency"),
    param_real!(13010, "protection.f_under_delay", params.protection.f_under_delay_s).unit("s").min(0.0).desc("Under-frequency delay"),
    param_real!(13011, "protection.f_over_pu", params.protection.f_over_pu).unit("1").min(1.0).desc("Over-frequency pick-up, per unit of rated frequency"),
    param_real!(13012, "protection.f_over_delay", params.protection.f_over_delay_s).unit("s").min(0.0).desc("Over-frequency delay"),
    param_real!(13013, "protection.U_under_pu", params.protection.u_under_pu).unit("1").min(0.0).max(1.0).desc("Under-voltage pick-up, per unit of rated voltage"),
    param_real!(13014, "protection.U_under_delay", params.protection.u_under_delay_s).unit("s").min(0.0).desc("Under-voltage delay"),
    param_real!(13015, "protection.U_over_pu", params.protection.u_over_pu).unit("1").min(1.0).desc("Over-voltage pick-up, per unit of rated voltage"),
    param_real!(13016, "protection.U_over_delay", params.protection.u_over_delay_s).unit("s").min(0.0).desc("Over-voltage delay"),
    param_real!(13017, "protection.rack_delay", params.protection.rack_delay_s).unit("s").min(0.0).desc("Diesel-overload delay: the fuel rack at its limit genset.xi_max (within 0.001) for this long trips the set"),
    param_real!(13018, "protection.conv_I_pu", params.protection.conv_i_pu).unit("1").min(0.0).desc("Converter over-current pick-up, per unit of rated motor current"),
    param_real!(13019, "protection.conv_delay", params.protection.conv_delay_s).unit("s").min(0.0).desc("Converter over-current delay"),
    param_real!(13020, "protection.reset_ratio", params.protection.reset_ratio).unit("1").min(0.5).max(1.0).desc("Reset ratio of every element: an over-element drops out below reset_ratio * setting, an under-element above (2 - reset_ratio) * setting"),
    Var::new(13050, "protection.P_rated", Access::Real { get: |d| d.params.genset.p_engine_w, set: None }, Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated)).unit("W").display("kW").desc("Rated power P_r of one generator set, the base of the power relays and of the PMS: the engine's rated power"),
    // ---- parameters: power management (13100–13199) ----
    param_bool!(13100, "pms.enabled", params.pms.enabled).desc("Power management in service: propulsion power limit (fast load reduction), thruster start interlock, standby start"),
    param_bool!(13101, "pms.auto_start", params.pms.auto_start).desc("Automatic start of a standby generator set when a set trips or a thruster start is blocked"),
    param_real!(13102, "pms.start_delay", params.pms.start_delay_s).unit("s").min(0.0).desc("Start-up delay of a standby set, from the start command to its breaker closing"),
    param_real!(13103, "pms.P_limit", params.pms.p_limit).unit("1").min(0.0).desc("Share of the online sets' rated power the PMS lets them carry (the propulsion is limited to keep the load below it)"),
    param_real!(13104, "pms.band", params.pms.band).unit("1").min(0.0).desc("Band of the PMS's power limit, a share of the online capacity: hold from P_limit - band, back off above P_limit, fast above P_limit + band"),
    param_real!(13105, "pms.fast_rate", params.pms.fast_rate_per_s).unit("1/s").min(0.0).desc("Fast back-off rate of the converter frequency under the PMS's power limit, per unit of rated frequency per second"),
    param_real!(13106, "pms.start_margin", params.pms.start_margin).unit("1").min(0.0).desc("A thruster start needs spare power of its rated power times (1 + start_margin)"),
    param_real!(13107, "pms.T_detect", params.pms.t_detect_s).unit("s").min(0.0).desc("Time from a set's breaker opening to the PMS's power limit acting on the loss (scan and signalling of the fast load-reduction command)"),
    // ---- parameters: quality of supply (13200–13299) ----
    param_real!(13200, "quality.f_band", params.quality.f_band).unit("1").min(0.0).desc("Frequency recovery band (+-, per unit of rated frequency): 0.05 = the permanent tolerance of IACS UR E5; 0.01 for a genset load test"),
    param_real!(13201, "quality.U_band_low", params.quality.u_band_low).unit("1").min(0.0).desc("Voltage recovery band below rated (per unit): 0.10 = the permanent tolerance of IACS UR E5; 0.03 for a genset load test"),
    param_real!(13202, "quality.U_band_high", params.quality.u_band_high).unit("1").min(0.0).desc("Voltage recovery band above rated (per unit): 0.06 = the permanent tolerance of IACS UR E5; 0.03 for a genset load test"),
    param_real!(13203, "quality.f_dev_limit", params.quality.f_dev_limit).unit("1").min(0.0).desc("Class limit of the transient frequency deviation"),
    param_real!(13204, "quality.U_dip_limit", params.quality.u_dip_limit).unit("1").min(0.0).desc("Class limit of the transient voltage dip"),
    param_real!(13205, "quality.U_rise_limit", params.quality.u_rise_limit).unit("1").min(0.0).desc("Class limit of the transient voltage rise"),
    param_real!(13206, "quality.f_recovery_limit", params.quality.f_recovery_limit_s).unit("s").min(0.0).desc("Class limit of the frequency recovery time (outside quality.f_band)"),
    param_real!(13207, "quality.U_recovery_limit", params.quality.u_recovery_limit_s).unit("s").min(0.0).desc("Class limit of the voltage recovery time (outside quality.U_band_low/high)"),
    // ---- parameters: four-quadrant propeller, braking resistor (14000–14099) ----
    param_bool!(14000, "propeller.four_quadrant", params.propeller.four_quadrant).desc("Use the four-quadrant Wageningen B-series Fourier characteristics (docs/model.md §10.1) instead of the first-quadrant lines; needed for reversals (crash stop)"),
    param_real!(14001, "propeller.J0", params.propeller.j0).unit("1").min(0.0).max(1.0).desc("Advance ratio J_0 of the nominal point (omega = v_A = 1 per unit) of the four-quadrant model"),
    param_real!(14002, "converter.P_brake_pu", params.conv.p_brake).unit("1").min(0.0).desc("Largest regenerated shaft power a propulsion drive accepts, per unit of rated motor power: the braking resistor's rating (diode front end) or the regeneration limit (active front end)"),

    // ---- parameters: vessel preset, hull model, MMG standard method (15000–15999) ----
    Var::new(15000, "vessel.preset", Access::Integer { get: |d| d.params.vessel_preset, set: Some(crate::fmi::preset::apply) }, Causality::Parameter, Variability::Fixed, Some(Initial::Exact)).min(0.0).max(2.0).desc("Vessel preset: 0 = the example vessel Arcticaborg (paper hull, two pods), 1 = KVLCC2 full scale (MMG standard method, one screw and rudder), 2 = the DP vessel of the OSP dp-ship demo (OSOM: 107 m, two azimuth pods, bow tunnel thruster, plant sized to the demo). Replaces every parameter the user has not set (set values keep precedence in either order)"),
    param_int!(15001, "hull.model", params.hull_model).min(0.0).max(1.0).desc("Hull model: 0 = the paper (P29)-(P34) with pods and rudder (P35); 1 = MMG standard method (Yasukawa & Yoshimura 2015) with its own propeller and rudder"),
    param_real!(15002, "vessel.u_start", params.u_start).unit("m/s").display("kn").min(0.0).desc("Surge speed at the start (m/s); > 0 starts straight ahead with the propulsion drives at their alpha_set (approach run). 0 = at rest"),
    param_bool!(15003, "hull.estimate", params.hull_estimate).desc("Estimate the hull coefficients not set by the user from ship.L, B, draft, displacement, v0 when the FMU is initialized (Clarke et al. 1983, Soding 1982, cross-flow drag, Yoshimura & Masumoto 2012, Lee et al. 1998; docs/mmg.md section 5); the values in use are the calculated parameters effective.*. Default false: the preset's hull as is"),
    param_bool!(15004, "hull.external", params.hull_external).desc("External hull (docs/model.md section 13b): the FMU integrates no hull; the vessel's motion comes in (vessel.u, v, r, psi, held over each communication step) and the actuators' forces go out (actuators.*, propulsion[j].Fx, Fy, the thrusters' side_force; with hull.model = 1 the MMG screw's and rudder's loads in actuators.*). Default false: the closed ship"),
    param_int!(15005, "vessel.velocity_frame", params.velocity_frame).min(0.0).max(1.0).desc("Frame of vessel.u, vessel.v: 0 = body frame (surge, sway), 1 = earth frame (north, east velocities), rotated into the body frame by vessel.psi"),
    param_bool!(15020, "init.steady", params.init_steady).desc("Steady-state initialisation: a run that starts under way (vessel.u_start > 0, a drive commanded) starts in the operating point of its parameters and initial inputs, solved by a Newton method at fmi2ExitInitializationMode (every solved derivative within 1e-9 per unit/s; the speed is solved, vessel.u_start is the first guess; docs/model.md section 16c); an operating point that does not exist is refused. false: the old start (drives at alpha_set, the generator sets carrying the hotel load only). At rest the start is the same either way"),
    param_real!(15100, "mmg.x_G", params.mmg.x_g).unit("m").desc("Longitudinal position of G from midship x_G (m, + forward)"),
    param_real!(15101, "mmg.k_zz", params.mmg.k_zz).unit("1").desc("Yaw radius of gyration k_zz / L (1): I_zG = m (k_zz L)^2"),
    param_real!(15102, "mmg.m_x", params.mmg.m_x).unit("1").desc("Surge added mass m'_x on 1/2 rho L^2 d (1)"),
    param_real!(15103, "mmg.m_y", params.mmg.m_y).unit("1").desc("Sway added mass m'_y on 1/2 rho L^2 d (1)"),
    param_real!(15104, "mmg.J_z", params.mmg.j_z).unit("1").desc("Yaw added moment of inertia J'_z on 1/2 rho L^4 d (1)"),
    param_real!(15105, "mmg.R0", params.mmg.r0).unit("1").desc("Straight-run resistance coefficient R'_0 on 1/2 rho L d U^2 (1)"),
    param_real!(15106, "mmg.X_vv", params.mmg.x_vv).unit("1").desc("X'_vv (1)"),
    param_real!(15107, "mmg.X_vr", params.mmg.x_vr).unit("1").desc("X'_vr (1)"),
    param_real!(15108, "mmg.X_rr", params.mmg.x_rr).unit("1").desc("X'_rr (1)"),
    param_real!(15109, "mmg.X_vvvv", params.mmg.x_vvvv).unit("1").desc("X'_vvvv (1)"),
    param_real!(15110, "mmg.Y_v", params.mmg.y_v).unit("1").desc("Y'_v (1)"),
    param_real!(15111, "mmg.Y_r", params.mmg.y_r).unit("1").desc("Y'_r (1)"),
    param_real!(15112, "mmg.Y_vvv", params.mmg.y_vvv).unit("1").desc("Y'_vvv (1)"),
    param_real!(15113, "mmg.Y_vvr", params.mmg.y_vvr).unit("1").desc("Y'_vvr (1)"),
    param_real!(15114, "mmg.Y_vrr", params.mmg.y_vrr).unit("1").desc("Y'_vrr (1)"),
    param_real!(15115, "mmg.Y_rrr", params.mmg.y_rrr).unit("1").desc("Y'_rrr (1)"),
    param_real!(15116, "mmg.N_v", params.mmg.n_v).unit("1").desc("N'_v on 1/2 rho L^2 d U^2 (1)"),
    param_real!(15117, "mmg.N_r", params.mmg.n_r).unit("1").desc("N'_r (1)"),
    param_real!(15118, "mmg.N_vvv", params.mmg.n_vvv).unit("1").desc("N'_vvv (1)"),
    param_real!(15119, "mmg.N_vvr", params.mmg.n_vvr).unit("1").desc("N'_vvr (1)"),
    param_real!(15120, "mmg.N_vrr", params.mmg.n_vrr).unit("1").desc("N'_vrr (1)"),
    param_real!(15121, "mmg.N_rrr", params.mmg.n_rrr).unit("1").desc("N'_rrr (1)"),
    param_real!(15122, "mmg.D_P", params.mmg.d_p).unit("m").desc("Propeller diameter D_P (m)"),
    param_real!(15123, "mmg.k0", params.mmg.k0).unit("1").desc("Open-water K_T = k0 + k1 J + k2 J^2: k0 (1)"),
    param_real!(15124, "mmg.k1", params.mmg.k1).unit("1").desc("K_T coefficient k1 (1)"),
    param_real!(15125, "mmg.k2", params.mmg.k2).unit("1").desc("K_T coefficient k2 (1)"),
    param_real!(15126, "mmg.KQ_per_KT", params.mmg.kq_per_kt).unit("1").desc("K_Q / K_T (1): not part of the MMG standard; sets the motor load (torque Q = rho n^2 D^5 K_Q)"),
    param_real!(15127, "mmg.t_P", params.mmg.t_p).unit("1").desc("Thrust deduction t_P (1)"),
    param_real!(15128, "mmg.w_P0", params.mmg.w_p0).unit("1").desc("Wake fraction at straight run w_P0 (1)"),
    param_real!(15129, "mmg.x_P", params.mmg.x_p).unit("1").desc("Propeller position x'_P on L (1)"),
    param_real!(15130, "mmg.C1", params.mmg.c1).unit("1").desc("Wake change in maneuvering: C_1 (1)"),
    param_real!(15131, "mmg.C2_pos", params.mmg.c2_pos).unit("1").desc("Wake change: C_2 for beta_P > 0 (1)"),
    param_real!(15132, "mmg.C2_neg", params.mmg.c2_neg).unit("1").desc("Wake change: C_2 for beta_P < 0 (1)"),
    param_real!(15133, "mmg.A_R", params.mmg.a_r).unit("m2").desc("Rudder area A_R (m^2)"),
    param_real!(15134, "mmg.H_R", params.mmg.h_r).unit("m").desc("Rudder span H_R (m)"),
    param_real!(15135, "mmg.f_alpha", params.mmg.f_alpha).unit("1").desc("Rudder lift gradient coefficient f_alpha (1)"),
    param_real!(15136, "mmg.t_R", params.mmg.t_r).unit("1").desc("Steering resistance deduction t_R (1)"),
    param_real!(15137, "mmg.a_H", params.mmg.a_h).unit("1").desc("Rudder force increase factor a_H (1)"),
    param_real!(15138, "mmg.x_H", params.mmg.x_h).unit("1").desc("Position of the additional lateral force x'_H on L (1)"),
    param_real!(15139, "mmg.x_R", params.mmg.x_r).unit("1").desc("Rudder position x'_R on L (1)"),
    param_real!(15140, "mmg.eps", params.mmg.eps).unit("1").desc("Wake ratio propeller/rudder epsilon (1)"),
    param_real!(15141, "mmg.kappa", params.mmg.kappa).unit("1").desc("Constant kappa of the rudder inflow u_R (1)"),
    param_real!(15142, "mmg.l_R", params.mmg.l_r).unit("1").desc("Effective rudder position l'_R (1)"),
    param_real!(15143, "mmg.gamma_R_pos", params.mmg.gamma_pos).unit("1").desc("Flow straightening gamma_R for beta_R > 0 (1)"),
    param_real!(15144, "mmg.gamma_R_neg", params.mmg.gamma_neg).unit("1").desc("Flow straightening gamma_R for beta_R < 0 (1)"),
    param_int!(15160, "hull.estimate_nonlinear", params.hull_estimate_nonlinear).min(0.0).max(3.0).desc("Regression of the nonlinear MMG derivatives X'_vv ... N'_rrr that hull.estimate uses: 0 = Yoshimura & Masumoto 2012 with Lee et al. 1998's X'_rr, 1 = Lee et al. 1998 (Yoshimura & Masumoto's where Lee's form is ambiguous), 2 = as 1 with Yoshimura & Masumoto's N'_vvr and N'_rrr, 3 = per term the published regression nearest to KVLCC2's and KCS's captive values (default; validated out of sample on the S-175); docs/mmg.md sections 5, 5a, 5b"),
    // ---- calculated parameters: the hull coefficients in use after hull.estimate (15800–15899) ----
    effective_real!(15800, "hull.C11", "1", hull.c11),
    effective_real!(15801, "hull.C12", "1", hull.c12),
    effective_real!(15802, "hull.C13", "1", hull.c13),
    effective_real!(15803, "hull.C21", "1", hull.c21),
    effective_real!(15804, "hull.C22", "1", hull.c22),
    effective_real!(15805, "hull.C23", "1", hull.c23),
    effective_real!(15806, "hull.C24", "1", hull.c24),
    effective_real!(15807, "hull.C61", "1", hull.c61),
    effective_real!(15808, "hull.C62", "1", hull.c62),
    effective_real!(15809, "hull.C63", "1", hull.c63),
    effective_real!(15810, "hull.C64", "1", hull.c64),
    effective_real!(15811, "hull.C65", "1", hull.c65),
    effective_real!(15812, "hull.C66", "1", hull.c66),
    effective_real!(15813, "hull.m", "kg", hull.masses.mass),
    effective_real!(15814, "hull.lambda11", "kg", hull.masses.lambda11),
    effective_real!(15815, "hull.lambda22", "kg", hull.masses.lambda22),
    effective_real!(15816, "hull.J_z", "kg.m2", hull.masses.j_z),
    effective_real!(15817, "hull.lambda66", "kg.m2", hull.masses.lambda66),
    effective_real!(15820, "mmg.m_x", "1", mmg.m_x),
    effective_real!(15821, "mmg.m_y", "1", mmg.m_y),
    effective_real!(15822, "mmg.J_z", "1", mmg.j_z),
    effective_real!(15823, "mmg.R0", "1", mmg.r0),
    effective_real!(15824, "mmg.X_vv", "1", mmg.x_vv),
    effective_real!(15825, "mmg.X_vr", "1", mmg.x_vr),
    effective_real!(15826, "mmg.X_rr", "1", mmg.x_rr),
    effective_real!(15827, "mmg.X_vvvv", "1", mmg.x_vvvv),
    effective_real!(15828, "mmg.Y_v", "1", mmg.y_v),
    effective_real!(15829, "mmg.Y_r", "1", mmg.y_r),
    effective_real!(15830, "mmg.Y_vvv", "1", mmg.y_vvv),
    effective_real!(15831, "mmg.Y_vvr", "1", mmg.y_vvr),
    effective_real!(15832, "mmg.Y_vrr", "1", mmg.y_vrr),
    effective_real!(15833, "mmg.Y_rrr", "1", mmg.y_rrr),
    effective_real!(15834, "mmg.N_v", "1", mmg.n_v),
    effective_real!(15835, "mmg.N_r", "1", mmg.n_r),
    effective_real!(15836, "mmg.N_vvv", "1", mmg.n_vvv),
    effective_real!(15837, "mmg.N_vvr", "1", mmg.n_vvr),
    effective_real!(15838, "mmg.N_vrr", "1", mmg.n_vrr),
    effective_real!(15839, "mmg.N_rrr", "1", mmg.n_rrr),
    // ---- outputs: the zig-zag's steering (15900–15999) ----
    output_real!(15900, "maneuver.rudder_cmd", outputs.maneuver.rudder_cmd).unit("rad").display("deg").desc("Rudder set-point in force: the zig-zag's command while maneuver.kind = 1 executes on a vessel that steers by its rudder (maneuver.zigzag_by_rudder), else rudder.angle_set"),
    output_bool!(15901, "maneuver.zigzag_by_rudder", outputs.maneuver.zigzag_by_rudder).desc("The zig-zag (maneuver.kind = 1) commands the rudder, not the pods: true when the hull model carries its own rudder (hull.model = 1 with mmg.A_R > 0, e.g. vessel.preset = 1 KVLCC2)"),
    // ---- calculated parameters: thrust control's ratings (16000–16099; docs/model.md §12a) ----
    Var::new(16000, "propulsion.thrust_rated", Access::Real { get: |d| ratings(d).pod_ahead_n, set: None }, Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated)).unit("N").display("kN").desc("Rated ahead thrust of a pod (useful thrust, N): the bollard thrust at the speed converter.P_lim and converter.I_lim allow; propulsion[j].thrust_set is clamped to it (docs/model.md section 12a)"),
    Var::new(16001, "propulsion.thrust_rated_astern", Access::Real { get: |d| ratings(d).pod_astern_n, set: None }, Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated)).unit("N").display("kN").desc("Rated astern thrust of a pod (magnitude, N): propulsion[j].thrust_set is clamped to minus it"),
    Var::new(16002, "bowThruster.thrust_rated", Access::Real { get: |d| ratings(d).thr_n[0], set: None }, Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated)).unit("N").display("kN").desc("Rated thrust T_Th of the bow thruster (N): full pitch at rated speed, at rest; bowThruster.thrust_set is clamped to +- it"),
    Var::new(16003, "sternThruster.thrust_rated", Access::Real { get: |d| ratings(d).thr_n[1], set: None }, Causality::CalculatedParameter, Variability::Fixed, Some(Initial::Calculated)).unit("N").display("kN").desc("Rated thrust T_Th of the stern thruster (N; 0 = none fitted): sternThruster.thrust_set is clamped to +- it"),
    // ---- parameters: solver (19000–19099) ----
    param_real!(19000, "solver.rtol", tolerances.rtol).unit("1").min(0.0).max(1.0).desc("Runge-Kutta-Merson relative tolerance (fmi2SetupExperiment's tolerance overrides it when defined)"),
    param_real!(19001, "solver.atol", tolerances.atol).unit("1").min(0.0).desc("Runge-Kutta-Merson absolute tolerance, on the per-unit state"),
    param_real!(19002, "solver.h_min", tolerances.h_min).unit("s").min(0.0).desc("Smallest sub-step; below it the step is refused with fmi2Discard"),
    param_real!(19003, "solver.h_max", tolerances.h_max).unit("s").min(0.0).desc("Largest sub-step"),
    param_int_tunable!(19010, "solver.max_steps", step_limit.max_steps).min(1.0).desc("Bound on the work of one fmi2DoStep: at most this many integrator step attempts (accepted + rejected sub-steps), then fmi2Discard with a log line; the default 100000 is several times the attempts of the whole paper's maneuver (389 s; docs/performance.md section 4.2) and ends a call within a second of work"),
    param_int!(19020, "solver.method", solver_method).min(0.0).max(1.0).desc("Integration method: 0 = Runge-Kutta-Merson 4(5), the paper's (default); 1 = Rosenbrock-W ROS34PW2, linearly implicit, for the stiff electrical and shaft modes (docs/performance.md)"),
    param_bool!(19021, "solver.pi_control", solver_pi_control).desc("PI step-size control of RKM (solver.method = 0; default true: fewer rejected steps where stability limits the step); false selects the I law (docs/model.md section 16.3)"),
    param_bool!(19022, "solver.stiff_pi_control", solver_stiff_pi_control).desc("PI step-size control of ROS34PW2 (solver.method = 1); default false: the I law, which takes fewer steps where accuracy limits the step (docs/model.md section 16.3)"),
    // ---- inputs: external grid's capacity (19800–19899) ----
    input_real!(19800, "grid.P_available", inputs.grid_p_available_w).unit("W").min(0.0).desc("External grid: active power its online generator sets can give the ship's loads (W: their rating less the grid's other loads), from the grid model's power management; the ship's PMS limits the propulsion to pms.P_limit of it (0 = not given: no limit; used when grid.external)"),
    // ---- continuous states (20000–20099) and their derivatives (20100–20199): what a Model Exchange host integrates (states.rs) ----
    state_real!(20000, "state.genset.omega_D", 0).unit("1").desc("Generator sets (one aggregate): engine speed, per unit of rated speed (omega_D)"),
    state_real!(20001, "state.genset.xi_D", 1).unit("1").desc("Generator sets: fuel rack, per unit of the rated engine torque (xi_D)"),
    state_real!(20002, "state.genset.y_is", 2).unit("1").desc("Generator sets: isodromic feedback of the speed governor, per unit speed (y_is)"),
    state_real!(20003, "state.genset.Eq1", 3).unit("1").desc("Generator sets: transient EMF E'_q, per unit of rated voltage"),
    state_real!(20004, "state.genset.E_fd", 4).unit("1").desc("Generator sets: exciter field voltage E_fd, per unit of the air-gap-line field"),
    state_real!(20005, "state.genset.x_avr", 5).unit("1").desc("Generator sets: AVR integrator, per unit field voltage (0 with a P-only AVR)"),
    state_real!(20006, "state.propulsion[1].alpha", 6).unit("1").desc("Converter 1 output frequency alpha, per unit of rated frequency"),
    state_real!(20007, "state.propulsion[2].alpha", 7).unit("1").desc("Converter 2 output frequency alpha, per unit of rated frequency"),
    state_real!(20008, "state.propulsion[1].omega_M", 8).unit("1").desc("Propulsion motor 1 speed, per unit of rated motor speed"),
    state_real!(20009, "state.propulsion[2].omega_M", 9).unit("1").desc("Propulsion motor 2 speed, per unit of rated motor speed"),
    state_real!(20010, "state.propulsion[1].azimuth", 10).unit("rad").desc("Pod 1 azimuth"),
    state_real!(20011, "state.propulsion[2].azimuth", 11).unit("rad").desc("Pod 2 azimuth"),
    state_real!(20012, "state.bowThruster.gamma", 12).unit("1").desc("Bow thruster soft-starter voltage ratio"),
    state_real!(20013, "state.sternThruster.gamma", 13).unit("1").desc("Stern thruster soft-starter voltage ratio"),
    state_real!(20014, "state.bowThruster.pitch", 14).unit("1").desc("Bow thruster pitch ratio P/D, signed"),
    state_real!(20015, "state.sternThruster.pitch", 15).unit("1").desc("Stern thruster pitch ratio P/D, signed"),
    state_real!(20016, "state.bowThruster.omega", 16).unit("1").desc("Bow thruster motor speed, per unit of rated speed"),
    state_real!(20017, "state.sternThruster.omega", 17).unit("1").desc("Stern thruster motor speed, per unit of rated speed"),
    state_real!(20018, "state.rudder.delta", 18).unit("rad").desc("Rudder angle"),
    state_real!(20019, "state.ship.u", 19).unit("m/s").desc("Hull velocity along the body x axis (the per-unit state times v0)"),
    state_real!(20020, "state.ship.v", 20).unit("m/s").desc("Hull velocity along the body y axis (the per-unit state times v0)"),
    state_real!(20021, "state.ship.r", 21).unit("rad/s").desc("Yaw rate (the per-unit state times v0/L)"),
    state_real!(20022, "state.ship.x", 22).unit("m").desc("Track of G, earth-frame X (the per-unit state times L)"),
    state_real!(20023, "state.ship.y", 23).unit("m").desc("Track of G, earth-frame Y (the per-unit state times L)"),
    state_real!(20024, "state.ship.psi", 24).unit("rad").desc("Heading"),
    der_real!(20100, 20000, "state.genset.omega_D", 0).unit("1/s"),
    der_real!(20101, 20001, "state.genset.xi_D", 1).unit("1/s"),
    der_real!(20102, 20002, "state.genset.y_is", 2).unit("1/s"),
    der_real!(20103, 20003, "state.genset.Eq1", 3).unit("1/s"),
    der_real!(20104, 20004, "state.genset.E_fd", 4).unit("1/s"),
    der_real!(20105, 20005, "state.genset.x_avr", 5).unit("1/s"),
    der_real!(20106, 20006, "state.propulsion[1].alpha", 6).unit("1/s"),
    der_real!(20107, 20007, "state.propulsion[2].alpha", 7).unit("1/s"),
    der_real!(20108, 20008, "state.propulsion[1].omega_M", 8).unit("1/s"),
    der_real!(20109, 20009, "state.propulsion[2].omega_M", 9).unit("1/s"),
    der_real!(20110, 20010, "state.propulsion[1].azimuth", 10).unit("rad/s"),
    der_real!(20111, 20011, "state.propulsion[2].azimuth", 11).unit("rad/s"),
    der_real!(20112, 20012, "state.bowThruster.gamma", 12).unit("1/s"),
    der_real!(20113, 20013, "state.sternThruster.gamma", 13).unit("1/s"),
    der_real!(20114, 20014, "state.bowThruster.pitch", 14).unit("1/s"),
    der_real!(20115, 20015, "state.sternThruster.pitch", 15).unit("1/s"),
    der_real!(20116, 20016, "state.bowThruster.omega", 16).unit("1/s"),
    der_real!(20117, 20017, "state.sternThruster.omega", 17).unit("1/s"),
    der_real!(20118, 20018, "state.rudder.delta", 18).unit("rad/s"),
    der_real!(20119, 20019, "state.ship.u", 19).unit("m/s2"),
    der_real!(20120, 20020, "state.ship.v", 20).unit("m/s2"),
    der_real!(20121, 20021, "state.ship.r", 21).unit("rad/s2"),
    der_real!(20122, 20022, "state.ship.x", 22).unit("m/s"),
    der_real!(20123, 20023, "state.ship.y", 23).unit("m/s"),
    der_real!(20124, 20024, "state.ship.psi", 24).unit("rad/s"),
];

// The table is sorted by value reference, strictly: unique value references and binary
// search. Checked when the crate is compiled.
const _: () = {
    let mut i = 1;
    while i < VARIABLES.len() {
        assert!(VARIABLES[i - 1].vr < VARIABLES[i].vr, "VARIABLES must be sorted by strictly increasing vr");
        i += 1;
    }
};
