//! Inputs (bridge signals) and outputs (mode indicators) of the propulsion complex, as the
//! model sees them. Angles in rad, ratios and set-points per unit, SI elsewhere: these are the
//! FMU's boundary quantities (docs/variables.md), converted to per-unit inside the model.

/// Largest number of generator sets the model carries (a vector of sets, docs/model.md §8).
pub const MAX_SETS: usize = 2;
/// Propulsion circuits (converter + motor + propeller + pod).
pub const N_PROP: usize = 2;
/// Tunnel thrusters: index 0 = bow (ThB), 1 = stern (ThA).
pub const N_THR: usize = 2;

/// Bridge signals, held constant over a communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Converter frequency set-point α_set per propulsion circuit, per unit of rated
    /// frequency (sign = direction of rotation).
    pub alpha_set: [f64; N_PROP],
    /// Pod azimuth set-point per propulsion circuit (rad, 0 = thrust ahead, + = thrust
    /// vectored so that it pushes the stern to port, i.e. turns the bow to starboard).
    pub azimuth_set: [f64; N_PROP],
    /// Rudder angle set-point (rad, + turns the bow to starboard).
    pub rudder_set: f64,
    /// Soft-starter voltage command γ_Th per thruster, 0 … 1.
    pub thr_gamma_set: [f64; N_THR],
    /// Pitch ratio P/D set-point per thruster, sign = thrust to starboard (+) or port (−).
    pub thr_pitch_set: [f64; N_THR],
    /// Generator sets on the bus.
    pub n_online: i32,
    /// Marks the start of the maneuver that the maneuver indicators measure.
    pub maneuver_start: bool,
    /// External grid voltage magnitude, per unit of the plant's rated voltage (used only
    /// when the grid is external).
    pub grid_u_pu: f64,
    /// External grid frequency, per unit of rated frequency (external grid only).
    pub grid_f_pu: f64,
    /// External grid: the active power its online generator sets can give the ship's loads
    /// (W: their rating less the grid's other loads), as the grid model's power management knows it; the ship's PMS limits the propulsion to
    /// `pms.P_limit` of it (docs/model.md §15, andes.md §3). 0 = not given: no limit (external grid only).
    pub grid_p_available_w: f64,
    /// Scale of the hotel load (1): the hotel admittance is `hotel_scale · (P_hotel − j
    /// Q_hotel)/U_r²` (docs/model.md §8, "an optional input that scales them"). Default 1.
    pub hotel_scale: f64,
    /// Trip command per generator set (an imposed trip, e.g. a fault outside the model):
    /// while true the set's breaker is opened and latched open (protection function 10).
    pub trip_cmd: [bool; MAX_SETS],
    /// Thrust set-point per pod (N, useful thrust, signed: + ahead along the pod's azimuth),
    /// used instead of `alpha_set` when `plant.thrust_control` is on (docs/model.md §12a).
    pub thrust_set: [f64; N_PROP],
    /// Thrust set-point per tunnel thruster (N, thruster thrust T_Th, + to starboard), used
    /// instead of `thr_pitch_set` when `plant.thrust_control` is on; a non-zero set-point
    /// also starts the motor (as `thr_gamma_set` = 1 does).
    pub thr_thrust_set: [f64; N_THR],
    /// The vessel's motion from an external vessel model (used with `hull.external`,
    /// docs/model.md §13b).
    pub vessel: VesselIn,
}

/// The vessel's motion as an external vessel model gives it (`hull.external`): SI, held over
/// a communication step like every input.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VesselIn {
    /// Surge velocity (m/s, body x forward), or the north velocity with the NED frame.
    pub u: f64,
    /// Sway velocity (m/s, body y to starboard), or the east velocity with the NED frame.
    pub v: f64,
    /// Yaw rate (rad/s, + turns the bow to starboard).
    pub r: f64,
    /// Heading (rad, 0 = north, + clockwise).
    pub psi: f64,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            alpha_set: [0.0; N_PROP],
            azimuth_set: [0.0; N_PROP],
            rudder_set: 0.0,
            thr_gamma_set: [0.0; N_THR],
            thr_pitch_set: [0.0; N_THR],
            n_online: MAX_SETS as i32,
            maneuver_start: false,
            grid_u_pu: 1.0,
            grid_f_pu: 1.0,
            grid_p_available_w: 0.0,
            hotel_scale: 1.0,
            trip_cmd: [false; MAX_SETS],
            thrust_set: [0.0; N_PROP],
            thr_thrust_set: [0.0; N_THR],
            vessel: VesselIn::default(),
        }
    }
}

/// Per generator set.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GensetOut {
    /// Shaft speed, per unit of rated engine speed.
    pub omega_pu: f64,
    /// Engine torque M_D, per unit of rated engine torque.
    pub m_d_pu: f64,
    /// Generator electromagnetic torque M_G, per unit of rated engine torque.
    pub m_g_pu: f64,
    /// Stator current I_G, per unit of rated generator current.
    pub i_pu: f64,
    /// Electrical active power (W).
    pub p_w: f64,
    /// Electrical reactive power (var).
    pub q_var: f64,
    /// Fuel-rack position ξ_D, per unit.
    pub rack_pu: f64,
    /// Field voltage E_fd, per unit.
    pub e_fd_pu: f64,
    /// Set on the bus.
    pub online: bool,
    /// Breaker opened by a protection or a trip command (latched).
    pub tripped: bool,
}

/// Per propulsion circuit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PropulsionOut {
    /// Motor speed ω_M, per unit of rated motor speed.
    pub omega_pu: f64,
    /// Motor torque M_M, per unit of rated motor torque.
    pub m_pu: f64,
    /// Propeller torque M_P, per unit of rated motor torque.
    pub m_prop_pu: f64,
    /// Motor current I_M, per unit of rated motor current.
    pub i_pu: f64,
    /// Converter output frequency α, per unit.
    pub alpha_pu: f64,
    /// Converter voltage ratio γ, per unit.
    pub gamma_pu: f64,
    /// Motor shaft power (W).
    pub p_shaft_w: f64,
    /// Converter input active power drawn from the bus (W).
    pub p_in_w: f64,
    /// Losses of the circuit (W): motor copper losses plus converter losses, so that
    /// `p_in_w = p_shaft_w + p_loss_w`.
    pub p_loss_w: f64,
    /// Useful thrust P_e (N).
    pub thrust_n: f64,
    /// Propeller (gross) thrust P_e / (1 − t) (N).
    pub thrust_gross_n: f64,
    /// Advance speed v_A = (1 − w) u (m/s).
    pub v_a: f64,
    /// Motor current (A, rms line current).
    pub i_a: f64,
    /// Converter output frequency (Hz).
    pub f_hz: f64,
    /// Pod azimuth (rad).
    pub azimuth: f64,
    /// Converter tripped by its over-current protection (latched; the drive is disabled).
    pub tripped: bool,
    /// Power dissipated in the converter's braking resistor (W; diode front end, motor
    /// generating; 0 otherwise).
    pub p_brake_w: f64,
    /// Useful thrust the drive can deliver now in the set-point's direction (N, magnitude):
    /// within the motor's torque and power, the converter's current and the PMS's spare
    /// power, at the present advance (thrust control only, else 0; docs/model.md §12a).
    pub thrust_available_n: f64,
    /// Force of the pod on the hull along body x (N): thrust and strut together.
    pub fx_n: f64,
    /// Force of the pod on the hull along body y (N, + to starboard).
    pub fy_n: f64,
    /// Point of attack of the pod's force, body x from G (m, + forward).
    pub x_attack_m: f64,
    /// Point of attack of the pod's force, body y from G (m, + starboard).
    pub y_attack_m: f64,
}

/// Per tunnel thruster.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ThrusterOut {
    /// Motor speed, per unit of rated thruster-motor speed.
    pub omega_pu: f64,
    /// Motor torque, per unit of rated thruster-motor torque.
    pub m_pu: f64,
    /// Propeller torque M_Th, per unit of rated thruster-motor torque.
    pub m_prop_pu: f64,
    /// Motor current, per unit of rated thruster-motor current.
    pub i_pu: f64,
    /// Motor rms line current (A): `i_pu` times the rated current s_base / (√3 U_r) of the
    /// motor as K_TR rates it.
    pub i_a: f64,
    /// Pitch ratio P/D (signed).
    pub pitch: f64,
    /// Soft-starter voltage ratio γ_Th.
    pub gamma: f64,
    /// Thruster thrust T_Th (N, signed, + to starboard).
    pub thrust_n: f64,
    /// Resulting side force on the hull, suction included (N, + to starboard).
    pub side_force_n: f64,
    /// Resulting yaw moment about G (N·m, + bow to starboard).
    pub yaw_moment_n_m: f64,
    /// Speed ratio m = v / v_s (P17).
    pub m_ratio: f64,
    /// Active power drawn from the bus (W).
    pub p_in_w: f64,
    /// Motor shaft power (W).
    pub p_shaft_w: f64,
    /// Motor copper losses (W; the soft starter is lossless): `p_in_w = p_shaft_w + p_loss_w`.
    pub p_loss_w: f64,
    /// A start request is held back by the power management (too little spare power).
    pub start_blocked: bool,
    /// Thrust T_Th the thruster can deliver now (N, magnitude): its rated thrust at the
    /// present speed once the motor is up and the pitch released, else 0 (thrust control
    /// only, else 0; docs/model.md §12a).
    pub thrust_available_n: f64,
    /// Point of attack of the side force, body x from G (m, + forward): yaw moment / side
    /// force, the suction's shift included; the tunnel's position when the side force is 0.
    pub x_attack_m: f64,
}

/// The sum of every actuator's force on the hull (pods, thrusters, rudder): what an external
/// vessel model takes in (`hull.external`), and in the closed ship what the FMU's own hull gets.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ActuatorsOut {
    /// Surge force, body frame (N).
    pub x_n: f64,
    /// Sway force, body frame (N, + to starboard).
    pub y_n: f64,
    /// Yaw moment about G (N·m, + bow to starboard).
    pub n_n_m: f64,
    /// Force towards north, earth frame (N).
    pub f_north_n: f64,
    /// Force towards east, earth frame (N).
    pub f_east_n: f64,
}

/// Maneuver indicators, measured from the moment `maneuver_start` turns true (m; 0 until
/// known).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ManeuverOut {
    /// Advance: travel along the initial course at 90° of heading change (m).
    pub advance: f64,
    /// Transfer: offset normal to the initial course at 90° of heading change (m).
    pub transfer: f64,
    /// Tactical diameter: offset normal to the initial course at 180° of heading change (m).
    pub tactical_diameter: f64,
    /// Turning (circulation) diameter D_C of the steady turn (m).
    pub turning_diameter: f64,
    /// Time from the start to 90° of heading change (s; −1 until known).
    pub time_90: f64,
    /// Time from the start to 180° of heading change (s; −1 until known).
    pub time_180: f64,
    /// Zig-zag first overshoot angle (rad; −1 until known).
    pub overshoot1: f64,
    /// Zig-zag second overshoot angle (rad; −1 until known).
    pub overshoot2: f64,
    /// Time from the start to the first overshoot's extreme (s; −1 until known).
    pub time_overshoot1: f64,
    /// Number of zig-zag reversals of the azimuth command.
    pub zigzag_switches: i32,
    /// The pods' azimuth set-point in force: the zig-zag's command or the input (rad).
    pub azimuth_cmd: f64,
    /// The rudder's set-point in force: the zig-zag's command when it steers by the rudder,
    /// or the input (rad).
    pub rudder_cmd: f64,
    /// The zig-zag steers by the rudder (the MMG hull's own rudder), not by the pods.
    pub zigzag_by_rudder: bool,
    /// Crash stop: head reach along the initial course when the surge speed reaches 0 (m; 0
    /// until known).
    pub head_reach: f64,
    /// Crash stop: lateral deviation from the initial course, + starboard (m; 0 until known).
    pub lateral_deviation: f64,
    /// Time from the start until the surge speed reaches 0 (s; −1 until known).
    pub time_to_stop: f64,
    /// Largest power in the propulsion converters' braking resistors (both together) at an
    /// accepted step since the start (W).
    pub p_brake_max_w: f64,
}

/// Mode indicators of the whole complex at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Position of G, earth frame north (m).
    pub x_m: f64,
    /// Position of G, earth frame east (m).
    pub y_m: f64,
    /// Heading, unwrapped (rad).
    pub psi: f64,
    /// Surge velocity (m/s).
    pub u: f64,
    /// Sway velocity (m/s).
    pub v: f64,
    /// Yaw rate (rad/s).
    pub r: f64,
    /// Speed through the water (m/s).
    pub speed: f64,
    /// Drift angle (rad).
    pub drift: f64,
    /// Relative time T = t v0 / L.
    pub t_rel: f64,
    /// Per generator set.
    pub genset: [GensetOut; MAX_SETS],
    /// Bus voltage, per unit of rated voltage.
    pub bus_u_pu: f64,
    /// Bus frequency (Hz).
    pub bus_f_hz: f64,
    /// The ship's load (`load_p_w`, `load_q_var`) as an admittance Y = G − jB: conductance G
    /// (S, per phase of the star equivalent at the line-to-line voltage: P = G U²).
    pub grid_g_s: f64,
    /// Susceptance B of the load (S, + = inductive: Q = B U²).
    pub grid_b_s: f64,
    /// With an external grid: the supply is lost (U < grid.U_min), see `grid::Supply`.
    pub grid_supply_lost: bool,
    /// Per propulsion circuit.
    pub prop: [PropulsionOut; N_PROP],
    /// Per thruster (0 bow, 1 stern).
    pub thr: [ThrusterOut; N_THR],
    /// Rudder angle (rad).
    pub rudder_angle: f64,
    /// Every actuator's force on the hull, summed.
    pub actuators: ActuatorsOut,
    /// Hotel (ship-wide) load active power at the bus voltage (W).
    pub hotel_p_w: f64,
    /// Active power drawn by all ship loads from the bus (W).
    pub load_p_w: f64,
    /// Reactive power drawn by all ship loads from the bus (var, + = inductive).
    pub load_q_var: f64,
    /// Protective trips (`protection.*`).
    pub protection: ProtectionOut,
    /// Power management (`pms.*`).
    pub pms: PmsOut,
    /// Quality of supply and the margins to the protection settings (`quality.*`).
    pub quality: QualityOut,
    /// The bus is lost (blackout): no generator set on the bus, or the external grid's supply
    /// lost (`grid.rs`).
    pub blackout: bool,
    /// Maneuver indicators.
    pub maneuver: ManeuverOut,
    /// Extremes since `maneuver.start` (`extremes.rs`).
    pub extremes: ExtremesOut,
    /// Electrical energies since the start of the run (`energy.rs`).
    pub energy: EnergyOut,
}

/// Protective trips since the start of the run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ProtectionOut {
    /// Any protective trip (or trip command) has operated.
    pub tripped: bool,
    /// Number of trips (one per unit tripped).
    pub n_trips: i32,
    /// Code of the first trip, 100 · unit + function (`protection::trip_code`); 0 if none.
    pub first_code: i32,
    /// Time of the first trip (s); −1 if none.
    pub first_time: f64,
    /// Code of the latest trip; 0 if none.
    pub last_code: i32,
    /// Time of the latest trip (s); −1 if none.
    pub last_time: f64,
}

/// Power management.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PmsOut {
    /// Generator sets on the bus.
    pub n_online: i32,
    /// Available power P_limit · (sets on the bus) · P_r (W).
    pub available_w: f64,
    /// Spare power: available power minus the load (W); negative while the PMS limits.
    pub spare_w: f64,
    /// The PMS's power-limit command is acting on the propulsion converters.
    pub limiting: bool,
    /// A thruster start is held back for want of spare power.
    pub thruster_blocked: bool,
    /// A standby set is being started (its start-up delay is running).
    pub standby_starting: bool,
}

/// Quality of supply and margins to the protection settings, since the start of the run
/// (extremes sampled at accepted integrator steps and at located events).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct QualityOut {
    /// Lowest bus frequency while the bus was live (Hz).
    pub f_min_hz: f64,
    /// Highest bus frequency while the bus was live (Hz).
    pub f_max_hz: f64,
    /// Lowest bus voltage, per unit of rated voltage (0 after a blackout).
    pub u_min_pu: f64,
    /// Highest bus voltage, per unit of rated voltage.
    pub u_max_pu: f64,
    /// Highest generator current, per unit of rated generator current (the over-current
    /// ratio I/I_r).
    pub i_ratio_max: f64,
    /// Highest fuel-rack position ξ, per unit of rated engine torque.
    pub rack_max: f64,
    /// Highest active power of a set, per unit of its rated power P_r.
    pub p_max_pu: f64,
    /// Lowest active power of a set, per unit of P_r (negative = reverse power).
    pub p_min_pu: f64,
    /// Highest propulsion-motor (converter output) current, per unit of rated motor current.
    pub i_conv_max_pu: f64,
    /// Worst frequency deviation max |f − f_r|/f_r (1).
    pub f_dev_max: f64,
    /// Worst voltage deviation max |U − U_r|/U_r (1).
    pub u_dev_max: f64,
    /// Longest time the frequency stayed outside its recovery band (`quality.f_band`) (s); an
    /// excursion still open counts up to now.
    pub f_recovery_s: f64,
    /// Longest time the voltage stayed outside its recovery band (`quality.U_band_low/high`) (s).
    pub u_recovery_s: f64,
    /// All of the above within the class limits (transient frequency ±10 % recovering in
    /// 5 s; voltage −15 %/+20 % recovering in 1.5 s) and no blackout.
    pub within_limits: bool,
}

/// The extremes as outputs (0 before `maneuver.start`), tracked by `extremes.rs`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ExtremesOut {
    /// Time at which the tracking started (s); −1 before `maneuver.start`.
    pub t_start: f64,
    /// Highest propulsion-motor current, per unit of rated motor current.
    pub prop_i_max_pu: [f64; N_PROP],
    /// Highest |torque| of a propulsion motor, per unit of rated motor torque.
    pub prop_m_max_pu: [f64; N_PROP],
    /// Highest thruster-motor current (0 bow, 1 stern), per unit of rated thruster-motor current.
    pub thr_i_max_pu: [f64; N_THR],
    /// Highest |torque| of a thruster motor, per unit of rated thruster-motor torque.
    pub thr_m_max_pu: [f64; N_THR],
    /// Highest stator current of a generator set, per unit of rated generator current.
    pub gen_i_max_pu: [f64; MAX_SETS],
    /// Highest active power of a generator set (W).
    pub gen_p_max_w: [f64; MAX_SETS],
    /// Lowest and highest bus voltage, per unit of rated voltage.
    pub u_min_pu: f64,
    /// See [`ExtremesOut::u_min_pu`].
    pub u_max_pu: f64,
    /// Lowest and highest bus frequency while the bus was live, per unit of rated frequency.
    pub f_min_pu: f64,
    /// See [`ExtremesOut::f_min_pu`].
    pub f_max_pu: f64,
}

/// The energies as outputs (J), since the first sample of the run, integrated by `energy.rs`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyOut {
    /// Energy delivered by generator set k (J).
    pub gen_j: [f64; MAX_SETS],
    /// Energy drawn from the bus by the converter of pod drive j (J).
    pub prop_in_j: [f64; N_PROP],
    /// Energy drawn from the bus by thruster h, 0 bow, 1 stern (J).
    pub thr_in_j: [f64; N_THR],
    /// Energy of the hotel load (J).
    pub hotel_j: f64,
}

