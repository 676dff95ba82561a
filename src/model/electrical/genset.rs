//! One diesel generator set: heat engine (P22)–(P23), isodromic speed governor DR, one-axis
//! synchronous generator with the terminal voltage (P24), and the automatic voltage regulator
//! GR (docs/model.md §8).
//!
//! Identical sets run in parallel on one bus and share the load equally, so the plant
//! integrates them as one aggregate: every function here takes the load **per set**
//! (the bus admittance divided by the number of sets online) and returns per-set quantities.
//!
//! Per-unit bases of this file:
//! * shaft speed ω̄_D on the rated engine speed (1000 rpm); with the reactances held at their
//!   rated-frequency values (below) the bus frequency is ω̄_D × 50 Hz;
//! * engine torque M̄_D, generator torque M̄_G and the rack ξ̄_D on the **engine** rated torque
//!   M_D0 = P_D / ω_D0;
//! * generator voltages on the rated voltage (690 V), currents on the rated current
//!   S_G / (√3 · 690 V), powers and admittances on the generator's **kVA** rating S_G;
//! * the field voltage E_fd on the air-gap-line base (E_fd = 1 gives 1 pu open-circuit
//!   voltage), as usual for the one-axis model.
//!
//! Time: time constants are data in seconds; [`derivatives`] computes the rates in 1/s and
//! converts them to relative time T = t·v0/L in one place (a factor `bases.time()`).
//!
//! Reactances and E'_q do not vary with frequency: the machine is modelled at rated
//! frequency (the quasi-stationary simplification of the one-axis model; the set's speed
//! stays within a few per cent of rated in every mode the class rules allow).

use crate::model::complex::{modulus, C64};
use crate::model::math::{non_negative, positive};
use crate::model::error::ModelError;
use crate::units::{Bases, RPM_TO_RAD_PER_S};

/// Floor on ω̄_D in M̄_G = P̄_G/ω̄_D (per unit of rated speed): keeps the torque finite if a
/// set is driven to a standstill (far outside the model's validity, where the protection
/// has long tripped the set).
pub const OMEGA_FLOOR: f64 = 0.05;

/// Smallest |1 + j X'_d Y| accepted by the network solution (only an unphysical capacitive
/// load Y ≈ j/X'_d, in series resonance with X'_d, comes near it).
const DEN_MIN: f64 = 1e-9;

/// Parameters of one generator set (defaults: the example vessel "Arcticaborg", one of
/// 2 × Wärtsilä 6L26, 1950 kW at 1000 rpm, with a 2250 kVA, 690 V, 50 Hz generator).
/// The source or derivation of every default is in `docs/parameters.md`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    // ---- heat engine ----
    /// Engine rated power P_D (W). Default 1950 kW (Wärtsilä 6L26, paper Table 2).
    pub p_engine_w: f64,
    /// Rated engine speed n_D0 (rpm). Default 1000 rpm (paper Table 2).
    pub n_rated_rpm: f64,
    /// Moment of inertia J_D of engine, flywheel, coupling and generator rotor, reduced to
    /// the engine shaft (kg·m²). Default 738.6 kg·m², i.e. an inertia constant H = 1.8 s on
    /// the generator kVA base (J = 2 H S_G / ω_D0²): estimate for a 2 MW-class medium-speed
    /// genset (typical H 1.5–2.5 s), see the parameter document.
    pub j_kg_m2: f64,
    // ---- speed governor DR (isodromic) ----
    /// Servo-motor time constant T_sp (s). Default 0.05 s (electro-hydraulic actuator).
    pub t_sp_s: f64,
    /// Rigid (static) feedback gain K_fb (per unit speed per unit rack). 0 = isochronous
    /// (default); K_fb > 0 gives a static droop of K_fb per unit speed per unit rack.
    pub k_fb: f64,
    /// Rack position ξ_ref at which the droop characteristic passes through ω̄_set
    /// (per unit of rated torque). Default 0 (no-load speed = set speed). Unused when K_fb = 0.
    pub xi_ref: f64,
    /// Isodromic (flexible) feedback gain K_is (per unit speed per unit rack), the transient
    /// droop. Default 0.10.
    pub k_is: f64,
    /// Isodromic feedback time constant T_is (s), the reset time. Default 2.0 s.
    pub t_is_s: f64,
    /// Upper rack limit ξ_max (per unit of rated torque, the 10 % overload). Default 1.1.
    pub xi_max: f64,
    /// Rack rate limit (per unit of rated torque per second). Default 5 /s (full stroke in
    /// 0.2 s; it does not bind in the class load-step tests).
    pub rack_rate_per_s: f64,
    // ---- synchronous generator ----
    /// Generator rated apparent power S_G (VA). Default 2250 kVA.
    pub s_gen_va: f64,
    /// Rated line-to-line voltage (V). Default 690 V.
    pub u_rated_v: f64,
    /// Rated frequency (Hz). Default 50 Hz.
    pub f_rated_hz: f64,
    /// Rated power factor (for the rated active power S_G·cos φ). Default 0.8.
    pub pf_rated: f64,
    /// Synchronous d-axis reactance X_d (per unit on S_G and the rated voltage). Default 2.0.
    pub x_d: f64,
    /// Transient d-axis reactance X'_d (per unit). Default 0.25.
    pub x_dp: f64,
    /// d-axis open-circuit transient time constant T'_d0 (s). Default 4.0 s.
    pub t_d0p_s: f64,
    // ---- AVR GR + exciter ----
    /// Exciter time constant T_A (s). Default 0.1 s (brushless exciter with static AVR).
    pub t_a_s: f64,
    /// Regulator (proportional) gain K_A (per unit field voltage per unit voltage error).
    /// Default 25.
    pub k_a: f64,
    /// PI regulator (true, default: no steady-state voltage error) or proportional only
    /// (false: the paper's `T_A dE_fd/dt = K_A (U_set − U_G) − E_fd`, with a steady-state
    /// error U_set − U_G = E_fd / K_A).
    pub avr_pi: bool,
    /// Integral time T_I of the PI regulator (s): integral gain K_A / T_I. Default 1.0 s.
    pub t_i_s: f64,
    /// Lower field-voltage ceiling E_fd_min (per unit). Default 0 (brushless exciter, no
    /// negative forcing).
    pub e_fd_min: f64,
    /// Upper field-voltage ceiling E_fd_max (per unit). Default 5.0 (≈ 2 × the rated-load
    /// field of this model, 2.44).
    pub e_fd_max: f64,
}

impl Default for Params {
    fn default() -> Self {
        let s_gen_va = 2250.0e3;
        let n_rated_rpm = 1000.0;
        let w0 = n_rated_rpm * RPM_TO_RAD_PER_S;
        let h_s = 1.8;
        Params {
            p_engine_w: 1950.0e3,
            n_rated_rpm,
            j_kg_m2: 2.0 * h_s * s_gen_va / (w0 * w0),
            t_sp_s: 0.05,
            k_fb: 0.0,
            xi_ref: 0.0,
            k_is: 0.10,
            t_is_s: 2.0,
            xi_max: 1.1,
            rack_rate_per_s: 5.0,
            s_gen_va,
            u_rated_v: 690.0,
            f_rated_hz: 50.0,
            pf_rated: 0.8,
            x_d: 2.0,
            x_dp: 0.25,
            t_d0p_s: 4.0,
            t_a_s: 0.1,
            k_a: 25.0,
            avr_pi: true,
            t_i_s: 1.0,
            e_fd_min: 0.0,
            e_fd_max: 5.0,
        }
    }
}

impl Params {
    /// Checks that the parameters can be used (names as the FMU's `genset.*` parameters); the
    /// model functions assume it passed.
    pub fn validate(&self) -> Result<(), ModelError> {
        for (name, v) in [
            ("genset.P_rated", self.p_engine_w),
            ("genset.n_rated [rpm]", self.n_rated_rpm),
            ("genset.J", self.j_kg_m2),
            ("genset.T_sp", self.t_sp_s),
            ("genset.T_is", self.t_is_s),
            ("genset.xi_max", self.xi_max),
            ("genset.rack_rate", self.rack_rate_per_s),
            ("genset.S_rated", self.s_gen_va),
            ("genset.U_rated", self.u_rated_v),
            ("genset.f_rated", self.f_rated_hz),
            ("genset.pf_rated", self.pf_rated),
            ("genset.X_dp", self.x_dp),
            ("genset.T_d0p", self.t_d0p_s),
            ("genset.T_A", self.t_a_s),
            ("genset.K_A", self.k_a),
            ("genset.T_I", self.t_i_s),
        ] {
            positive(name, v)?;
        }
        let bad = |name, v, reason| Err(ModelError::param(name, v, reason));
        non_negative("genset.K_fb", self.k_fb)?;
        non_negative("genset.K_is", self.k_is)?;
        if !self.xi_ref.is_finite() {
            return bad("genset.xi_ref", self.xi_ref, "must be finite");
        }
        if self.pf_rated > 1.0 {
            return bad("genset.pf_rated", self.pf_rated, "must be <= 1");
        }
        if !(self.x_d > self.x_dp && self.x_d.is_finite()) {
            return bad("genset.X_d", self.x_d, "must be finite and > genset.X_dp");
        }
        if !(self.e_fd_min.is_finite() && self.e_fd_max.is_finite() && self.e_fd_min < self.e_fd_max) {
            return bad("genset.E_fd_min", self.e_fd_min, "must be finite and < genset.E_fd_max (finite)");
        }
        Ok(())
    }

    /// Rated engine speed ω_D0 (rad/s).
    pub fn omega_rated_rad_s(&self) -> f64 {
        self.n_rated_rpm * RPM_TO_RAD_PER_S
    }

    /// Rated engine torque M_D0 = P_D / ω_D0 (N·m): the base of M̄_D, M̄_G and ξ̄_D.
    pub fn m_rated_nm(&self) -> f64 {
        self.p_engine_w / self.omega_rated_rad_s()
    }

    /// Rated generator current S_G / (√3 U_r) (A): the base of I_d, I_q, I_G.
    pub fn i_rated_a(&self) -> f64 {
        self.s_gen_va / (3.0f64.sqrt() * self.u_rated_v)
    }

    /// Inertia constant H = J ω_D0² / (2 S_G) (s) on the generator kVA base.
    pub fn h_inertia_s(&self) -> f64 {
        let w0 = self.omega_rated_rad_s();
        self.j_kg_m2 * w0 * w0 / (2.0 * self.s_gen_va)
    }
}

/// Dimension of [`State`].
pub const N: usize = 6;

/// Continuous state of one (aggregate) generator set, per unit (bases in the module doc).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    /// Shaft speed ω̄_D, per unit of rated engine speed.
    pub omega_d: f64,
    /// Fuel-rack position ξ̄_D, per unit of rated engine torque (M̄_D = ξ̄_D, (P23)).
    pub xi: f64,
    /// Isodromic-feedback signal y_is, per unit speed.
    pub y_is: f64,
    /// Transient EMF E'_q, per unit of rated voltage.
    pub eq_p: f64,
    /// Field voltage E_fd, per unit (air-gap-line base).
    pub e_fd: f64,
    /// AVR integrator x_avr, per unit field voltage (stays 0 with a proportional AVR).
    pub x_avr: f64,
}

impl State {
    /// `[omega_d, xi, y_is, eq_p, e_fd, x_avr]`.
    pub fn to_array(&self) -> [f64; N] {
        [self.omega_d, self.xi, self.y_is, self.eq_p, self.e_fd, self.x_avr]
    }

    /// From `[omega_d, xi, y_is, eq_p, e_fd, x_avr]`.
    pub fn from_array(a: [f64; N]) -> State {
        State { omega_d: a[0], xi: a[1], y_is: a[2], eq_p: a[3], e_fd: a[4], x_avr: a[5] }
    }

    /// From the first [`N`] elements of `s`; `None` if `s` is shorter.
    pub fn from_slice(s: &[f64]) -> Option<State> {
        let a: [f64; N] = s.get(..N)?.try_into().ok()?;
        Some(State::from_array(a))
    }
}

/// The solved network at one instant (per set; bases in the module doc).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Bus {
    /// Terminal (bus) voltage magnitude U_G (P24), per unit of rated voltage.
    pub u_g: f64,
    /// d-axis terminal voltage U_d = X'_d I_q, per unit.
    pub u_d: f64,
    /// q-axis terminal voltage U_q = E'_q − X'_d I_d, per unit.
    pub u_q: f64,
    /// d-axis current I_d, per unit of rated current; positive = demagnetising (an
    /// inductive load gives I_d > 0 and U_G < E'_q).
    pub i_d: f64,
    /// q-axis current I_q, per unit of rated current (in phase with E'_q).
    pub i_q: f64,
    /// Stator current magnitude I_G, per unit of rated current.
    pub i_g: f64,
    /// Active power delivered P̄_G = U_d I_d + U_q I_q = E'_q I_q, per unit of S_G.
    pub p_g: f64,
    /// Reactive power delivered Q̄_G = U_q I_d − U_d I_q, per unit of S_G (+ = lagging,
    /// delivered to an inductive load).
    pub q_g: f64,
    /// Generator electromagnetic torque M̄_G, per unit of **engine** rated torque.
    pub m_g: f64,
}

/// Closed-form network solution for one set feeding the per-set load admittance `y_load`
/// (per unit on S_G and the rated voltage; `Y = G − jB`, B > 0 inductive), docs/model.md §8 and
/// (P24).
///
/// Phasors are written on the q-axis reference (E' = E'_q real): with the transient saliency
/// neglected (E'_d = 0, X'_q = X'_d) the stator equations `U = E' − j X'_d I` and the load
/// `I = Y U` give
/// `I = Y E'_q / (1 + j X'_d Y)`, `I_q = Re I`, `I_d = −Im I` (positive demagnetising),
/// `U_q = E'_q − X'_d I_d`, `U_d = X'_d I_q`, `U_G = sqrt(U_d² + U_q²)` (P24).
///
/// Torque (DIFFERS from the paper's `K_G1 I² sinψ cosψ + K_G2 I_f I cosψ` form, as docs/model.md §8
/// prescribes): `M̄_G = P̄_G / ω̄_D` converted from the kVA base to the engine base here, in
/// this one place: `M̄_G = P̄_G · S_G / (P_D · ω̄_D)` (ω̄_D floored at [`OMEGA_FLOOR`]).
/// `y_load = 0` is the set at no load. A non-finite `y_load` gives a non-finite `Bus`, no
/// panic.
pub fn solve_bus(p: &Params, x: &State, y_load: C64) -> Bus {
    let mut den = C64::ONE + (y_load * p.x_dp).mul_j();
    let n = den.norm();
    if n < DEN_MIN {
        den = if n > 0.0 { den.scale(DEN_MIN / n) } else { C64::real(DEN_MIN) };
    }
    let i = y_load * x.eq_p / den;
    let i_q = i.re;
    let i_d = -i.im;
    let u_q = x.eq_p - p.x_dp * i_d;
    let u_d = p.x_dp * i_q;
    let p_g = u_d * i_d + u_q * i_q;
    let q_g = u_q * i_d - u_d * i_q;
    // kVA base -> engine torque base, the one place: M̄_G = P̄_G S_G / (P_D ω̄_D).
    let m_g = p_g * p.s_gen_va / (p.p_engine_w * x.omega_d.max(OMEGA_FLOOR));
    Bus { u_g: modulus(u_d, u_q), u_d, u_q, i_d, i_q, i_g: modulus(i_d, i_q), p_g, q_g, m_g }
}

/// (P22) criterion of dynamic similarity `N_D = M_D0 L / (J_D ω_D0 v0)`
/// `= P_D (L/v0) / (J_D ω_D0²)` (dimensionless).
pub fn n_d(p: &Params, bases: &Bases) -> f64 {
    let w0 = p.omega_rated_rad_s();
    p.m_rated_nm() * bases.length / (p.j_kg_m2 * w0 * bases.speed)
}

/// (P23) engine torque `M̄_D = ξ̄_D`, limited to `[0, ξ_max]` (per unit of rated torque).
pub fn engine_torque(p: &Params, xi: f64) -> f64 {
    xi.max(0.0).min(p.xi_max)
}

/// Output of the voltage regulator before the exciter, limited to the ceiling, and the rate
/// of the PI integrator (1/s), docs/model.md §8.4.
///
/// Anti-windup by **back-calculation** (tracking), Åström & Hägglund, "PID Controllers:
/// Theory, Design and Tuning" (ISA, 1995), §3.5: `dx_avr/dt = (K_A/T_I)(U_set − U_G) +
/// (sat(v) − v)/T_t` with `v = K_A (U_set − U_G) + x_avr` the unlimited output and the
/// tracking time `T_t = T_I`. Within the ceiling the second term is 0 (the PI law as
/// designed); on a limit it pulls the integrator back until v meets the limit. The rate is
/// continuous (Lipschitz) in the state. Not used: the switched forms — conditional
/// integration, and IEEE Std 421.5's non-windup limit of a PI block (the integrator held
/// while the output is on a limit and pushed outward) — whose right-hand side jumps at the
/// limit, so the state slides along it and an explicit step control chatters across it.
/// With `T_t = T_I` the saturated integrator relaxes to the limit, `dx_avr/dt = (sat(v) −
/// x_avr)/T_I`, whatever the error.
fn avr_output(p: &Params, x: &State, err: f64) -> (f64, f64) {
    if p.avr_pi {
        let v = p.k_a * err + x.x_avr;
        let u_r = v.max(p.e_fd_min).min(p.e_fd_max);
        let d_int = (p.k_a * err + (u_r - v)) / p.t_i_s;
        (u_r, d_int)
    } else {
        ((p.k_a * err).max(p.e_fd_min).min(p.e_fd_max), 0.0)
    }
}

/// Right-hand side of one set in **relative time**: returns d/dT of every state variable.
///
/// * (P22) `dω̄_D/dT = N_D (M̄_D − M̄_G)` with (P23) `M̄_D = ξ̄_D` on `[0, ξ_max]`;
/// * governor DR, docs/model.md §8 (rates in 1/s, then × L/v0):
///   servo `T_sp dξ/dt = (ω̄_set − ω̄_D) − K_fb (ξ − ξ_ref) − y_is`, limited to
///   `|dξ/dt| ≤ rack rate`, and held at 0 while ξ sits on a limit and pushes outward
///   (anti-windup: ξ itself is the integrator); isodromic feedback
///   `T_is dy_is/dt = K_is T_is dξ/dt − y_is`, driven by the limited rack rate.
///   With K_fb = 0 the only equilibrium has y_is = 0 and ω̄_D = ω̄_set (isochronous: no
///   steady-state speed error); below the servo's corner K_is/T_sp the governor is a PI
///   controller with proportional gain ≈ 1/K_is and reset time T_is. The design form is
///   therefore used as written; the defaults give a well-damped speed loop (class tests).
/// * generator `T'_d0 dE'_q/dt = E_fd − E'_q − (X_d − X'_d) I_d`;
/// * exciter `T_A dE_fd/dt = u_r − E_fd`, regulator `u_r = K_A (U_set − U_G) + x_avr`
///   with `dx_avr/dt = (K_A/T_I)(U_set − U_G)` (PI) or `u_r = K_A (U_set − U_G)` (P),
///   `u_r` limited to `[E_fd_min, E_fd_max]`, PI anti-windup by back-calculation
///   (`+ (u_r − v)/T_I` on the integrator, see `avr_output`).
///
/// `bus` must be [`solve_bus`] of the same `x`; `omega_set`, `u_set` per unit.
pub fn derivatives(p: &Params, bases: &Bases, x: &State, bus: &Bus, omega_set: f64, u_set: f64) -> State {
    let tb = bases.time();
    // (P22), (P23)
    let mut d_omega = n_d(p, bases) * (engine_torque(p, x.xi) - bus.m_g);
    // DIFFERS (outside the paper's range): a stalled engine does not turn backwards; at
    // ω̄_D = 0 the set stands still (the under-frequency protection trips it long before).
    if x.omega_d <= 0.0 && d_omega < 0.0 {
        d_omega = 0.0;
    }
    // Governor servo with rate limit and anti-windup (1/s).
    let servo = ((omega_set - x.omega_d) - p.k_fb * (x.xi - p.xi_ref) - x.y_is) / p.t_sp_s;
    let mut d_xi = servo.max(-p.rack_rate_per_s).min(p.rack_rate_per_s);
    if x.xi >= p.xi_max {
        d_xi = d_xi.min(0.0);
    }
    if x.xi <= 0.0 {
        d_xi = d_xi.max(0.0);
    }
    let d_y = p.k_is * d_xi - x.y_is / p.t_is_s;
    // One-axis generator (1/s).
    let d_eq = (x.e_fd - x.eq_p - (p.x_d - p.x_dp) * bus.i_d) / p.t_d0p_s;
    // AVR and exciter (1/s).
    let (u_r, d_int) = avr_output(p, x, u_set - bus.u_g);
    let d_efd = (u_r - x.e_fd) / p.t_a_s;
    // Seconds -> relative time, the one place.
    State {
        omega_d: d_omega,
        xi: d_xi * tb,
        y_is: d_y * tb,
        eq_p: d_eq * tb,
        e_fd: d_efd * tb,
        x_avr: if p.avr_pi { d_int * tb } else { 0.0 },
    }
}

/// The exact equilibrium of one set carrying the constant per-set load admittance `y_load`
/// (per unit on S_G) at the set-points `omega_set`, `u_set` (per unit), so that a simulation
/// can start in a steady state (all [`derivatives`] zero).
///
/// * Voltage: with the PI AVR `U_G = U_set` exactly, so `E'_q = U_set |1 + j X'_d Y|`;
///   with the proportional AVR the equilibrium has the steady-state error
///   `U_set − U_G = E_fd/K_A`, solved in closed form
///   `E'_q = K_A U_set / (1 + (X_d − X'_d) c_d + K_A/|1 + j X'_d Y|)` where `I_d = c_d E'_q`.
/// * Field: `E_fd = E'_q + (X_d − X'_d) I_d`, which must lie within the ceiling.
/// * Speed: isochronous (K_fb = 0) `ω̄_D = ω̄_set`; with droop, `ω̄_D` solves
///   `ω̄_set − ω̄_D = K_fb (ξ − ξ_ref)` with `ξ = P̄_G S_G/(P_D ω̄_D)` (a quadratic, upper root).
/// * Rack `ξ = M̄_G`, which must lie in `[0, ξ_max]` (else the set is overloaded or in
///   reverse power and has no steady state); `y_is = 0`.
pub fn steady_state(p: &Params, bases: &Bases, y_load: C64, omega_set: f64, u_set: f64) -> Result<State, ModelError> {
    p.validate()?;
    let none = |reason: String| Err(ModelError::NoSteadyState { component: "genset", reason });
    if !(bases.time() > 0.0 && bases.time().is_finite()) {
        return Err(ModelError::param("ship.L / ship.v0 [s]", bases.time(), "must be finite and > 0"));
    }
    if !y_load.is_finite() {
        return none(format!("load admittance ({}, {}) is not finite", y_load.re, y_load.im));
    }
    if !(u_set > 0.0 && u_set.is_finite()) {
        return Err(ModelError::param("plant.U_set", u_set, "must be finite and > 0"));
    }
    if !(omega_set > OMEGA_FLOOR && omega_set.is_finite()) {
        return Err(ModelError::param("plant.omega_set", omega_set, "must be finite and > 0.05"));
    }
    let den = C64::ONE + (y_load * p.x_dp).mul_j();
    if den.norm() < 1e-6 {
        return none("load admittance in series resonance with X'_d: no steady state".into());
    }
    // Current per unit E'_q.
    let i1 = y_load / den;
    let (c_q, c_d) = (i1.re, -i1.im);
    let g = 1.0 / den.norm();
    let eq_p = if p.avr_pi {
        u_set / g
    } else {
        let d = 1.0 + (p.x_d - p.x_dp) * c_d + p.k_a * g;
        if d.is_nan() || d <= 0.0 {
            return none("proportional AVR: no positive-E'_q equilibrium for this load".into());
        }
        p.k_a * u_set / d
    };
    let i_d = c_d * eq_p;
    let e_fd = eq_p + (p.x_d - p.x_dp) * i_d;
    let tol = 1e-12 * (1.0 + e_fd.abs());
    if e_fd > p.e_fd_max + tol || e_fd < p.e_fd_min - tol {
        return none(format!(
            "field voltage E_fd = {e_fd:.4} pu outside the ceiling [{}, {}]: load too large for the excitation",
            p.e_fd_min, p.e_fd_max
        ));
    }
    // Speed and rack: ξ ω = c.
    let c = eq_p * eq_p * c_q * p.s_gen_va / p.p_engine_w;
    let omega = if p.k_fb == 0.0 {
        omega_set
    } else {
        let a = omega_set + p.k_fb * p.xi_ref;
        let disc = a * a - 4.0 * p.k_fb * c;
        if disc < 0.0 {
            return none("droop characteristic does not meet the load: no steady state".into());
        }
        0.5 * (a + disc.sqrt())
    };
    if omega.is_nan() || omega <= OMEGA_FLOOR {
        return none(format!("equilibrium speed {omega:.4} pu is below {OMEGA_FLOOR}"));
    }
    let xi = c / omega;
    if xi < 0.0 {
        return none(format!("load delivers power to the set (rack {xi:.4} < 0): reverse power, no steady state"));
    }
    if xi > p.xi_max {
        return none(format!("rack {xi:.4} pu above xi_max = {}: engine overloaded, no steady state", p.xi_max));
    }
    Ok(State { omega_d: omega, xi, y_is: 0.0, eq_p, e_fd, x_avr: if p.avr_pi { e_fd } else { 0.0 } })
}

#[cfg(test)]
mod tests;
