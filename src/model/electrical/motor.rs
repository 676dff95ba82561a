//! Asynchronous motor (docs/model.md §4, (P26)–(P27)); its frequency converter (P25) and the
//! soft starters are `converter.rs`, re-exported here. The thruster motors on soft starters
//! (docs/model.md §11) use the same motor circuit.
//!
//! Per-unit bases of this file (each machine on its own rating, docs/model.md §1):
//! * frequency α on the rated frequency (50 Hz), sign = phase sequence (direction);
//! * voltage u on the motor's rated voltage (equal to the bus's rated voltage, 690 V, so the
//!   converter's voltage ratio γ maps bus per unit to motor per unit directly);
//! * speed ω̄ on the **rated** speed (not the synchronous speed), torque M̄ on the rated
//!   torque P_r/ω_r, current Ī on the rated current (the circuit's current at the rated
//!   point);
//! * the motor's admittance on its base apparent power [`RatedPoint::s_base_va`] (the
//!   apparent power the circuit draws at the rated point) and rated voltage.
//!
//! The circuit impedances are per unit on the motor's own impedance base at rated frequency.
//! Torque and current are normalised at the rated point (α = 1, u = 1, ω̄ = 1), so only the
//! impedance ratios matter for M̄ and Ī; the rated slip `s_r` is primary (it defines the rated
//! point and the speed base), and the defaults are chosen so that the circuit at `s_r` draws
//! 1.013 pu of its impedance-base current (the pu base is consistent to 1.3 %).

use crate::model::math::{non_negative, positive};
use crate::model::error::ModelError;
use crate::model::complex::C64;
use crate::units::{Bases, RPM_TO_RAD_PER_S};

/// Smallest |α + Z_s Y_f| accepted (it is ≥ R_s/X_m > 0 for valid parameters, see
/// [`operating_point`]; the guard only protects against R_s = 0 slipping past validation).
const D_MIN: f64 = 1e-12;

/// Parameters of one asynchronous motor with its shaft line (default: one Azipod propulsion
/// motor of the example vessel; sources in `docs/parameters.md`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorParams {
    /// Rated shaft power P_r (W). Default 1620 kW (paper Table 2).
    pub p_rated_w: f64,
    /// Rated line-to-line voltage (V). Default 690 V (the bus voltage).
    pub u_rated_v: f64,
    /// Rated frequency (Hz). Default 50 Hz.
    pub f_rated_hz: f64,
    /// Rated speed n_r (rpm). Default 247.5 rpm: a 24-pole direct-drive pod motor
    /// (synchronous 250 rpm at 50 Hz) at the rated slip of 1 %.
    pub n_rated_rpm: f64,
    /// Stator resistance R_s (per unit). Default 0.01.
    pub r_s: f64,
    /// Stator leakage reactance X_ls at rated frequency (per unit). Default 0.12.
    pub x_ls: f64,
    /// Magnetising reactance X_m at rated frequency (per unit). Default 3.0.
    pub x_m: f64,
    /// Rotor resistance referred to the stator R_r (per unit). Default 0.01.
    pub r_r: f64,
    /// Rotor leakage reactance X_lr at rated frequency (per unit). Default 0.12.
    pub x_lr: f64,
    /// Rated slip s_r (per unit of synchronous speed). Default 0.01. Primary: it defines the
    /// rated point at which M̄ = Ī = 1.
    pub s_r: f64,
    /// Moment of inertia J of motor rotor, shaft, propeller and entrained water, on the motor
    /// shaft (kg·m²). Default 2500 kg·m² (estimate; mechanical time constant
    /// J ω_r²/P_r ≈ 1.04 s).
    pub j_kg_m2: f64,
    /// Viscous friction torque at rated speed (per unit of rated torque), M̄_f = k ω̄.
    /// Default 0 (propulsion: bearing and seal losses are inside the propeller torque
    /// curve); a thruster typically sets 0.01–0.02.
    pub friction_pu: f64,
}

impl Default for MotorParams {
    fn default() -> Self {
        MotorParams {
            p_rated_w: 1620.0e3,
            u_rated_v: 690.0,
            f_rated_hz: 50.0,
            n_rated_rpm: 247.5,
            r_s: 0.01,
            x_ls: 0.12,
            x_m: 3.0,
            r_r: 0.01,
            x_lr: 0.12,
            s_r: 0.01,
            j_kg_m2: 2500.0,
            friction_pu: 0.0,
        }
    }
}

/// The normalisation of the circuit at the rated point (α = 1, u = 1, ω̄ = 1, β = s_r).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RatedPoint {
    /// Circuit torque at the rated point (circuit units: air-gap power per unit frequency).
    pub m_circuit: f64,
    /// Circuit current magnitude at the rated point (circuit units).
    pub i_circuit: f64,
    /// Scale factor k (W per circuit power unit), `k = P_r / (m_circuit (1 − s_r))`, so
    /// that the shaft power is exactly M̄ ω̄ P_r; the same k converts input P, Q and losses.
    pub k_w: f64,
    /// Motor base apparent power (VA) = k · i_circuit: the apparent power drawn at the
    /// rated point. The base of [`MotorPoint::y_in`].
    pub s_base_va: f64,
    /// Air-gap flux |E_m|/α at the rated point (per unit of the impedance base): the base
    /// of [`MotorPoint::flux_pu`].
    pub flux: f64,
    /// `1/i_circuit`, computed once: the admittances are `y · (1/i_circuit)` (the product
    /// the circuit's admittance was always scaled by, so the same bits).
    pub inv_i_circuit: f64,
}

impl MotorParams {
    /// Checks that the parameters can be used (names as the FMU's `propulsionMotor.*` and
    /// `thrusterMotor.*` parameters; the plant names the motor); the model functions assume
    /// it passed.
    pub fn validate(&self) -> Result<(), ModelError> {
        for (name, v) in [
            ("P_rated", self.p_rated_w),
            ("U_rated", self.u_rated_v),
            ("f_rated", self.f_rated_hz),
            ("n_rated [rpm]", self.n_rated_rpm),
            ("R_s", self.r_s),
            ("X_ls", self.x_ls),
            ("X_m", self.x_m),
            ("R_r", self.r_r),
            ("X_lr", self.x_lr),
            ("s_r", self.s_r),
            ("J", self.j_kg_m2),
        ] {
            positive(name, v)?;
        }
        if self.s_r >= 0.5 {
            return Err(ModelError::param("s_r", self.s_r, "must be < 0.5"));
        }
        non_negative("friction", self.friction_pu)?;
        Ok(())
    }

    /// Rated speed ω_r (rad/s).
    pub fn omega_rated_rad_s(&self) -> f64 {
        self.n_rated_rpm * RPM_TO_RAD_PER_S
    }

    /// Rated torque M_r = P_r / ω_r (N·m): the torque base.
    pub fn m_rated_nm(&self) -> f64 {
        self.p_rated_w / self.omega_rated_rad_s()
    }

    /// Mechanical time constant J ω_r² / P_r (s): the run-up time at rated torque.
    pub fn mech_time_constant_s(&self) -> f64 {
        let w = self.omega_rated_rad_s();
        self.j_kg_m2 * w * w / self.p_rated_w
    }

    /// The normalisation constants of the rated point.
    pub fn rated(&self) -> RatedPoint {
        let c = circuit(self, 1.0, 1.0, 1.0);
        let m_circuit = c.torque;
        let i_circuit = c.i.norm();
        let k_w = self.p_rated_w / (m_circuit * (1.0 - self.s_r));
        RatedPoint { m_circuit, i_circuit, k_w, s_base_va: k_w * i_circuit, flux: c.flux, inv_i_circuit: 1.0 / i_circuit }
    }

    /// Rated current (A) = s_base_va / (√3 U_r).
    pub fn i_rated_a(&self) -> f64 {
        self.rated().s_base_va / (3.0f64.sqrt() * self.u_rated_v)
    }
}

/// The T-circuit solved at one point, for α ≥ 0 (circuit units).
#[derive(Clone, Copy, Debug)]
struct Circuit {
    /// Slip frequency β (per unit of rated frequency).
    beta: f64,
    /// Stator current per unit stator voltage: the input admittance I/u.
    y: C64,
    /// Stator current.
    i: C64,
    /// Rotor current.
    i_r: C64,
    /// Air-gap flux E_m/α (per unit; 1 pu ≈ rated).
    flux: f64,
    /// Torque |E_m|² β R_r / (α² (R_r² + β² X_lr²)) = |ψ|² β R_r / (R_r² + β² X_lr²).
    torque: f64,
}

/// docs/model.md §4: steady-state T-circuit at frequency α ≥ 0, stator voltage u, speed ω̄.
///
/// Written through the air-gap flux ψ = E_m/α so that nothing divides by α or β:
/// magnetising current ψ/(jX_m), rotor current `E_m Y_r = ψ β/(R_r + jβX_lr)` (the design's
/// `Y_r = β/(α(R_r + jβX_lr))` times E_m = αψ), hence `I = ψ Y_f` with the flux admittance
/// `Y_f = −j/X_m + β/(R_r + jβX_lr)`, and the stator loop `u = (R_s + jαX_ls) I + αψ` gives
/// `ψ = u / D`, `D = α + (R_s + jαX_ls) Y_f`.
fn circuit(p: &MotorParams, alpha: f64, u: f64, omega: f64) -> Circuit {
    let beta = alpha - (1.0 - p.s_r) * omega;
    let rotor = C64::new(p.r_r, beta * p.x_lr);
    let y_rot = C64::real(beta) / rotor;
    let y_f = C64::new(0.0, -1.0 / p.x_m) + y_rot;
    let z_s = C64::new(p.r_s, alpha * p.x_ls);
    let mut d = C64::real(alpha) + z_s * y_f;
    let n = d.norm();
    if n < D_MIN {
        d = if n > 0.0 { d.scale(D_MIN / n) } else { C64::real(D_MIN) };
    }
    let psi = C64::real(u) / d;
    let y = y_f / d;
    let torque = psi.norm_sqr() * beta * p.r_r / rotor.norm_sqr();
    Circuit { beta, y, i: y.scale(u), i_r: psi * y_rot, flux: psi.norm(), torque }
}

/// One steady operating point of the motor (all finite for finite inputs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotorPoint {
    /// Electromagnetic torque M̄_M, per unit of rated torque (sign of the slip frequency:
    /// negative when generating).
    pub torque_pu: f64,
    /// Stator current magnitude Ī_M, per unit of rated current.
    pub i_pu: f64,
    /// Slip frequency β = α − (1 − s_r) ω̄ (per unit of rated frequency).
    pub beta: f64,
    /// Air-gap flux |E_m|/|α|, per unit of its rated-point value.
    pub flux_pu: f64,
    /// Electrical input active power P_M (W): shaft power + losses (negative when
    /// generating into the converter).
    pub p_in_w: f64,
    /// Electrical input reactive power Q_M (var), + = drawn (inductive).
    pub q_in_var: f64,
    /// Shaft power M̄ ω̄ P_r (W).
    pub p_shaft_w: f64,
    /// Copper losses |I|² R_s + |I_r|² R_r (W).
    pub losses_w: f64,
    /// Stator input admittance y = I/u, per unit on [`RatedPoint::s_base_va`] and the rated
    /// voltage: the complex power drawn is `S = P + jQ = s_base_va · u² · conj(y)`. It does
    /// not depend on u (the circuit is linear), so the bus can be solved with it before u is
    /// known. |y| = 1 at the rated point.
    pub y_in: C64,
}

/// docs/model.md §4: the motor's steady operating point at frequency `alpha` (per unit, sign =
/// direction), stator voltage magnitude `u` (per unit of rated voltage) and shaft speed
/// `omega` (per unit of **rated** speed). Slip frequency `β = α − (1 − s_r) ω̄`.
///
/// Torque `M̄ = |E_m|² β R_r / (α² (R_r² + β² X_lr²))` normalised by its rated-point value,
/// so (α, u, ω̄) = (1, 1, 1) gives M̄ = 1 and Ī = 1 exactly. Powers use the single factor
/// k of [`RatedPoint::k_w`]: `p_shaft_w = M̄ ω̄ P_r` exactly and
/// `p_in_w = p_shaft_w + losses_w` (energy balance of the circuit, no core or mechanical
/// losses inside the motor).
///
/// Robust everywhere: finite at α → 0 and β → 0 (the circuit is written through the flux,
/// see `circuit`), all zeros at u = 0; α = 0 is a DC stator (DC-injection braking of a
/// turning rotor). Negative α is the reversed phase sequence, evaluated as the mirror image
/// (|α|, −ω̄) with the torque negated; P and Q drawn are the same as for the mirror.
/// Generating (β of the sign opposite to α) gives negative torque and, beyond the losses,
/// negative input power. Non-finite inputs give non-finite outputs, without panicking.
pub fn operating_point(p: &MotorParams, alpha: f64, u: f64, omega: f64) -> MotorPoint {
    operating_point_rated(p, &p.rated(), alpha, u, omega)
}

/// [`operating_point`] with the rated point `rated` = `p.rated()` computed once by the caller
/// (it is a circuit solution of its own; the plant keeps it with its derived quantities).
pub fn operating_point_rated(p: &MotorParams, rated: &RatedPoint, alpha: f64, u: f64, omega: f64) -> MotorPoint {
    let (sgn, c) = if alpha < 0.0 { (-1.0, circuit(p, -alpha, u, -omega)) } else { (1.0, circuit(p, alpha, u, omega)) };
    point_of(p, rated, sgn, &c, u, omega)
}

/// The operating point from the circuit `c` solved at voltage `u` (direction `sgn`).
fn point_of(p: &MotorParams, rated: &RatedPoint, sgn: f64, c: &Circuit, u: f64, omega: f64) -> MotorPoint {
    let k = rated.k_w;
    // S = u conj(I) = u² conj(y) (u real).
    let p_in_c = u * u * c.y.re;
    let q_in_c = -u * u * c.y.im;
    let losses_c = c.i.norm_sqr() * p.r_s + c.i_r.norm_sqr() * p.r_r;
    let torque_pu = sgn * c.torque / rated.m_circuit;
    MotorPoint {
        torque_pu,
        i_pu: c.i.norm() / rated.i_circuit,
        beta: sgn * c.beta,
        flux_pu: c.flux / rated.flux,
        p_in_w: k * p_in_c,
        q_in_var: k * q_in_c,
        p_shaft_w: torque_pu * omega * p.p_rated_w,
        losses_w: k * losses_c,
        y_in: c.y.scale(rated.inv_i_circuit),
    }
}

/// The T-circuit solved at unit stator voltage for one (α, ω̄), kept so that the operating
/// point at the actual voltage needs no second solution: the circuit is linear in u, so the
/// currents and the flux scale with u and the torque with u² ([`operating_point_scaled`]).
#[derive(Clone, Copy, Debug)]
pub struct UnitCircuit {
    sgn: f64,
    c: Circuit,
}

impl UnitCircuit {
    /// A placeholder (all zero, the direction too) for a motor not evaluated: no circuit is
    /// solved for it. All bits zero, so an array of them is written by a few zeroing stores.
    pub const ZERO: UnitCircuit = UnitCircuit {
        sgn: 0.0,
        c: Circuit { beta: 0.0, y: C64::ZERO, i: C64::ZERO, i_r: C64::ZERO, flux: 0.0, torque: 0.0 },
    };
}

/// [`UnitCircuit`] of motor `p` at frequency `alpha` (per unit, sign = direction) and speed
/// `omega` (per unit of rated speed); its [`UnitCircuit::admittance`] is
/// [`motor_admittance_rated`].
pub fn unit_circuit(p: &MotorParams, alpha: f64, omega: f64) -> UnitCircuit {
    if alpha < 0.0 {
        UnitCircuit { sgn: -1.0, c: circuit(p, -alpha, 1.0, -omega) }
    } else {
        UnitCircuit { sgn: 1.0, c: circuit(p, alpha, 1.0, omega) }
    }
}

impl UnitCircuit {
    /// The input admittance, per unit on [`RatedPoint::s_base_va`] (as [`motor_admittance_rated`]).
    pub fn admittance(&self, rated: &RatedPoint) -> C64 {
        self.c.y.scale(rated.inv_i_circuit)
    }
}

/// [`operating_point_rated`] at stator voltage `u` (per unit, ≥ 0) from the circuit solved at
/// unit voltage for the same (α, ω̄): `I, I_r ∝ u`, flux ∝ u, torque ∝ u² (equal to the
/// direct solution to rounding).
#[inline] // kept in the plant's evaluation (3 calls each): out of line it costs measurably more (docs/performance.md §2)
pub fn operating_point_scaled(p: &MotorParams, rated: &RatedPoint, unit: &UnitCircuit, u: f64, omega: f64) -> MotorPoint {
    let c1 = &unit.c;
    let c = Circuit {
        beta: c1.beta,
        y: c1.y,
        i: c1.i.scale(u),
        i_r: c1.i_r.scale(u),
        flux: c1.flux * u.abs(),
        torque: c1.torque * u * u,
    };
    point_of(p, rated, unit.sgn, &c, u, omega)
}

/// The motor's input admittance alone (per unit on [`RatedPoint::s_base_va`]): the same as
/// [`operating_point`]`.y_in`, independent of the voltage.
pub fn motor_admittance(p: &MotorParams, alpha: f64, omega: f64) -> C64 {
    motor_admittance_rated(p, &p.rated(), alpha, omega)
}

/// [`motor_admittance`] with the rated point computed once by the caller.
pub fn motor_admittance_rated(p: &MotorParams, rated: &RatedPoint, alpha: f64, omega: f64) -> C64 {
    let c = if alpha < 0.0 { circuit(p, -alpha, 1.0, -omega) } else { circuit(p, alpha, 1.0, omega) };
    c.y.scale(rated.inv_i_circuit)
}

/// (P27) criterion of dynamic similarity `N_M = M_M0 L / (J_M ω_M0 v0)`
/// `= P_r (L/v0) / (J ω_r²)` (dimensionless).
pub fn n_m(p: &MotorParams, bases: &Bases) -> f64 {
    p.m_rated_nm() * bases.length / (p.j_kg_m2 * p.omega_rated_rad_s() * bases.speed)
}

/// (P26) shaft: `dω̄/dT = N_M (M̄_M − M̄_load − k_f ω̄)` in relative time, with the motor
/// torque `m_motor` and the load (propeller) torque `m_load` per unit of rated motor torque,
/// `omega` per unit of rated speed, `k_f` = [`MotorParams::friction_pu`].
pub fn shaft_derivative(p: &MotorParams, bases: &Bases, m_motor: f64, m_load: f64, omega: f64) -> f64 {
    shaft_rate(n_m(p, bases), p, m_motor, m_load, omega)
}

/// [`shaft_derivative`] with the criterion `n_m` = [`n_m`]`(p, bases)` computed once by the
/// caller (the plant keeps it with its derived quantities; the same value, so the same bits).
pub fn shaft_rate(n_m: f64, p: &MotorParams, m_motor: f64, m_load: f64, omega: f64) -> f64 {
    n_m * (m_motor - m_load - p.friction_pu * omega)
}

pub use super::converter::*;

#[cfg(test)]
mod tests;
