//! Frequency converter (docs/model.md §4, (P25)): its frequency control with the current,
//! power and PMS limits, the voltage ratio γ(α), its input admittance at the bus; and the
//! thrusters' soft starters (docs/model.md §11). The motor circuit they feed is `motor.rs`
//! (which re-exports this file's items). Per-unit bases as in `motor.rs`.

use crate::model::complex::C64;
use crate::model::error::ModelError;
use crate::model::math::{clamp, positive, sgn};
use crate::units::Bases;

/// Parameters of a frequency converter (defaults: a 6/12-pulse diode front end with a PWM
/// inverter; sources in `docs/parameters.md`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConvParams {
    /// Efficiency η (input active power = motor power / η). Default 0.975.
    pub eta: f64,
    /// Displacement power factor of the front end cos φ_in. Default 0.96.
    pub cos_phi_in: f64,
    /// Low-frequency voltage boost γ_0 (per unit). Default 0.003 ≈ R_s/X_m: at α = 0 the
    /// standing motor carries about its rated magnetising current (flux ≈ rated).
    pub gamma0: f64,
    /// Frequency ramp rate limit |dα/dt| (per unit of rated frequency per second). Default
    /// 0.1 /s (0 → rated in 10 s).
    pub alpha_rate_per_s: f64,
    /// Time constant of the proportional approach to α_set near the set-point (s), so the
    /// ramp ends without chattering. Default 0.2 s.
    pub tau_alpha_s: f64,
    /// Motor current limit I_lim (per unit of rated motor current). Default 1.2.
    pub i_lim: f64,
    /// Width of the current-limit band as a fraction of I_lim. Between I_lim and
    /// I_lim (1 + band) the ramp fades out (holds); above it α backs off toward the rotor
    /// frequency at up to the ramp rate. Default 0.05.
    pub i_band: f64,
    /// Motor shaft power limit P_lim (per unit of rated motor power), applied like the current
    /// limit (same band): the drive's power limitation, which keeps the propulsion within
    /// what the generator sets can deliver. Default 1.0 (rated power).
    pub p_lim: f64,
    /// Regenerative (active) front end. Default false: a diode front end cannot return
    /// power to the bus; braking power goes to the braking chopper/resistor.
    pub regenerative: bool,
    /// Largest regenerated (generating) shaft power the drive accepts, per unit of rated
    /// motor power: the braking resistor's rating with a diode front end, the regeneration
    /// limit with an active one. Applied like P_lim (same band): beyond it the frequency ramp
    /// that increases the braking slip holds, then α backs off toward the rotor. Default 0.3.
    pub p_brake: f64,
}

impl Default for ConvParams {
    fn default() -> Self {
        ConvParams {
            eta: 0.975,
            cos_phi_in: 0.96,
            gamma0: 0.003,
            alpha_rate_per_s: 0.1,
            tau_alpha_s: 0.2,
            i_lim: 1.2,
            i_band: 0.05,
            p_lim: 1.0,
            regenerative: false,
            p_brake: 0.3,
        }
    }
}

impl ConvParams {
    /// Checks that the parameters can be used.
    pub fn validate(&self) -> Result<(), ModelError> {
        let bad = |name, v, reason| Err(ModelError::param(name, v, reason));
        for (name, v) in [("converter.eta", self.eta), ("converter.cos_phi_in", self.cos_phi_in)] {
            if !(v > 0.0 && v <= 1.0) {
                return bad(name, v, "must be in (0, 1]");
            }
        }
        for (name, v) in [
            ("converter.alpha_rate", self.alpha_rate_per_s),
            ("converter.tau_alpha", self.tau_alpha_s),
            ("converter.I_lim", self.i_lim),
            ("converter.I_band", self.i_band),
            ("converter.P_lim", self.p_lim),
            ("converter.P_brake_pu", self.p_brake),
        ] {
            positive(name, v)?;
        }
        if !(self.gamma0 >= 0.0 && self.gamma0 < 1.0) {
            return bad("converter.gamma0", self.gamma0, "must be in [0, 1)");
        }
        Ok(())
    }
}

/// docs/model.md §4: the drive is enabled while it is commanded (α_set ≠ 0), its frequency has
/// not yet ramped to zero, or the motor still turns (|ω̄| > 0.001); a standing, disabled
/// motor gets no voltage.
pub fn drive_enabled(alpha_set: f64, alpha: f64, omega: f64) -> bool {
    alpha_set != 0.0 || alpha.abs() > 1e-9 || omega.abs() > 1e-3
}

/// Functional converter FC, docs/model.md §4: voltage ratio γ = U_M/U_G (P25) as a function of
/// the frequency: constant flux with low-frequency boost `γ = min(1, γ_0 + (1 − γ_0)|α|)`
/// while `enabled`, 0 when not; above α = 1 γ is held at 1 (field weakening).
pub fn gamma_of_alpha(c: &ConvParams, alpha: f64, enabled: bool) -> f64 {
    if enabled {
        (c.gamma0 + (1.0 - c.gamma0) * alpha.abs()).min(1.0)
    } else {
        0.0
    }
}

/// The power management's power-limit command to a converter (`pms.rs`): the excess of the
/// plant's load over the PMS's hold level in bands (`pms::excess`), and the rate of the fast
/// back-off (per unit of rated frequency per second).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerCommand {
    /// Excess x (1): ≤ 0 no action, (0, 1) hold the ramp, (1, 1.5) back off at up to the ramp
    /// rate, ≥ [`PMS_FAST_FROM`] = 1.5 back off at up to `fast_rate_per_s` (full at x = 2.5).
    pub excess: f64,
    /// Fast back-off rate (1/s).
    pub fast_rate_per_s: f64,
}

impl PowerCommand {
    /// No command (PMS off).
    pub const NONE: PowerCommand = PowerCommand { excess: f64::NEG_INFINITY, fast_rate_per_s: 0.0 };
}

/// Excess (in bands) from which the PMS back-off turns fast ([`PowerCommand::excess`]).
/// Between the hold (x ≤ 1, where a held ramp comes to rest) and here the back-off is at the
/// ramp rate, so that a drive held at the limit is not stiff; above it the fast rate brings the
/// load back within half a band above the limit and follows the decelerating shaft.
pub const PMS_FAST_FROM: f64 = 1.5;

/// Slip frequency (per unit) below which the PMS back-off fades out linearly: a drive that
/// carries little torque has little power to give and must not chatter about β = 0.
pub const PMS_BETA_FADE: f64 = 2e-3;

/// dα/dT of the converter's frequency in relative time ("taking into account feedback",
/// docs/model.md §4): α follows `alpha_set` at up to the ramp rate, with a proportional approach
/// `(α_set − α)/τ_α` near the set-point (no chattering); the motor current `i_motor` (per
/// unit) limits it: between I_lim and I_lim(1 + band) the part of the ramp that increases
/// the slip |β| fades out (the ramp holds), above the band α backs off toward the rotor's
/// frequency (reducing |β|) at up to the ramp rate. `beta` is the motor's slip frequency
/// [`MotorPoint::beta`]. The motoring shaft power `p_motor` (per unit of rated power) is
/// limited to P_lim in the same way (the drive's power limitation).
///
/// The power management's power-limit command `cmd` (docs/model.md §15, the fast
/// load reduction; [`PowerCommand::NONE`] without one): the command's excess x joins the
/// current and power limits in holding the slip-increasing part of the ramp (`hold = clamp(max(x_i, x_p, x), 0, 1)`); above
/// x = 1 α backs off toward the rotor's frequency at up to the ramp rate (full at x = 1.5), and
/// above x = [`PMS_FAST_FROM`] at up to `cmd.fast_rate_per_s` (full one band higher), only
/// while the motor is motoring, faded out linearly for |β| < [`PMS_BETA_FADE`]. The drive's
/// own limits back off as above; the larger back-off wins. Continuous in all arguments.
#[allow(clippy::too_many_arguments)]
pub fn alpha_rate_pms(
    c: &ConvParams,
    bases: &Bases,
    alpha: f64,
    alpha_set: f64,
    i_motor: f64,
    p_motor: f64,
    beta: f64,
    cmd: &PowerCommand,
) -> f64 {
    let r = c.alpha_rate_per_s;
    let ramp = clamp((alpha_set - alpha) / c.tau_alpha_s, -r, r);
    let x_i = (i_motor - c.i_lim) / (c.i_band * c.i_lim);
    let x_p = (p_motor - c.p_lim) / (c.i_band * c.p_lim);
    // regenerated power beyond the braking resistor's rating (issue 8: braking resistor)
    let x_br = (-p_motor - c.p_brake) / (c.i_band * c.p_brake);
    let x_drive = x_i.max(x_p).max(x_br);
    let x_pms = if p_motor > 0.0 { cmd.excess } else { f64::NEG_INFINITY };
    let hold = clamp(x_drive.max(x_pms), 0.0, 1.0);
    let back_drive = clamp(x_drive - 1.0, 0.0, 1.0) * r;
    let back_pms = if x_pms > 1.0 {
        let fast = (cmd.fast_rate_per_s - r).max(0.0);
        let fade = clamp(beta.abs() / PMS_BETA_FADE, 0.0, 1.0);
        (clamp((x_pms - 1.0) / (PMS_FAST_FROM - 1.0), 0.0, 1.0) * r + clamp(x_pms - PMS_FAST_FROM, 0.0, 1.0) * fast) * fade
    } else {
        0.0
    };
    let mut rate = if ramp * beta > 0.0 { ramp * (1.0 - hold) } else { ramp };
    rate -= back_drive.max(back_pms) * sgn(beta);
    bases.rate(rate)
}

/// Converter input (docs/model.md §4) as an admittance at the bus voltage, per unit on the
/// **motor's** base [`RatedPoint::s_base_va`]: with `U_M = γ U_G` (P25) the motor draws
/// `P_M = γ² U_G² Re(y_M)` (per unit), so `y_bus = (P_in − j Q_in)/U_G²` is independent of
/// U_G: `P_in = γ² Re(y_M)/η` (motoring), `γ² Re(y_M) η` (regenerating with an active front
/// end) or 0 (regenerating into the braking chopper of a diode front end), and
/// `Q_in = |P_in| tan φ_in` (lagging). The motor's reactive power is supplied by the DC
/// link, not the bus. Rebase to the generator by `S_motor / S_G`.
pub fn input_admittance(c: &ConvParams, y_motor: C64, gamma: f64) -> C64 {
    input_admittance_with(c, tan_phi_in(c), y_motor, gamma)
}

/// tan φ_in = √(1 − cos²φ_in)/cos φ_in (1) of the converter's input ([`input_admittance`]).
pub fn tan_phi_in(c: &ConvParams) -> f64 {
    (1.0 - c.cos_phi_in * c.cos_phi_in).max(0.0).sqrt() / c.cos_phi_in
}

/// [`input_admittance`] with `tan_phi` = [`tan_phi_in`]`(c)` computed once by the caller (the
/// plant keeps it with its derived quantities: the same value, so the same bits).
pub fn input_admittance_with(c: &ConvParams, tan_phi: f64, y_motor: C64, gamma: f64) -> C64 {
    let p_m = gamma * gamma * y_motor.re;
    let p_in = if p_m >= 0.0 {
        p_m / c.eta
    } else if c.regenerative {
        p_m * c.eta
    } else {
        0.0
    };
    C64::new(p_in, -p_in.abs() * tan_phi)
}

/// Power dissipated in the braking chopper of a non-regenerative converter, per unit of the
/// motor base and of U_G² (multiply by `s_base_va · U_G²` for watts): `−γ² Re(y_M) η` while
/// the motor generates, else 0.
pub fn brake_power_pu(c: &ConvParams, y_motor: C64, gamma: f64) -> f64 {
    let p_m = gamma * gamma * y_motor.re;
    if p_m < 0.0 && !c.regenerative {
        -p_m * c.eta
    } else {
        0.0
    }
}

/// Soft starter of a thruster motor (docs/model.md §11): `U_Th = γ_Th U_G` at bus frequency, a
/// lossless thyristor voltage controller, so the bus sees the motor's own admittance
/// scaled by γ_Th² (per unit on the motor base): `y_bus = γ_Th² y_M`.
pub fn soft_starter_admittance(y_motor: C64, gamma_th: f64) -> C64 {
    y_motor.scale(gamma_th * gamma_th)
}

/// Parameters of a thruster motor's soft starter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SoftStarterParams {
    /// Ramp time of γ_Th from 0 to 1 (s). Default 8 s (typical soft-start ramps 5–10 s).
    pub t_ramp_s: f64,
    /// Time constant of the proportional approach to the command near it (s). Default 0.1 s.
    pub tau_s: f64,
}

impl Default for SoftStarterParams {
    fn default() -> Self {
        SoftStarterParams { t_ramp_s: 8.0, tau_s: 0.1 }
    }
}

impl SoftStarterParams {
    /// Checks the parameters: the ramp time and the follow-up time constant must be finite and
    /// > 0 (both divide).
    pub fn validate(&self) -> Result<(), ModelError> {
        positive("softStarter.T_ramp", self.t_ramp_s)?;
        positive("softStarter.tau", self.tau_s)
    }
}

/// dγ_Th/dT of a soft starter in relative time: γ_Th follows the command `gamma_set`
/// (clipped to [0, 1]) at up to 1/t_ramp per second (the same ramp down: a soft stop), with a
/// proportional approach `(γ_set − γ)/τ` near it.
pub fn soft_start_rate(sp: &SoftStarterParams, bases: &Bases, gamma: f64, gamma_set: f64) -> f64 {
    let r = 1.0 / sp.t_ramp_s;
    let target = clamp(gamma_set, 0.0, 1.0);
    bases.rate(clamp((target - gamma) / sp.tau_s, -r, r))
}
