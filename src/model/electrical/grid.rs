//! Coupling to an external grid model (docs/grid-coupling.md;
//! docs/model.md §8; the user's document is `docs/grid-coupling.md`).
//!
//! With [`Params::external`] the generator sets are out of the model: the bus voltage
//! magnitude and frequency are inputs (per unit of the plant's ratings: the generators'
//! rated voltage and frequency, 690 V and 50 Hz for the example vessel), and the plant gives
//! out what its loads draw: active and reactive power, and the same load as an admittance.
//!
//! Sign conventions at the boundary (load convention, the ship is the consumer):
//! * `grid.P` > 0: active power drawn from the bus;
//! * `grid.Q` > 0: reactive power drawn, inductive (lagging) — a motor's magnetising power;
//! * `grid.G`, `grid.B`: the equivalent load admittance `Y = G − jB` (S) of a balanced
//!   three-phase load, per phase of the star equivalent, so that with the line-to-line
//!   voltage U (V) `P = G U²` and `Q = B U²`; B > 0 inductive.
//!
//! Supply values (docs/grid-coupling.md §4): the FMU refuses only what is not a voltage or a
//! frequency at all (NaN, ±∞, negative). Every finite value ≥ 0 reaches the model and is
//! classified by [`supply`]: below [`Params::u_min_pu`] (U = 0 included) the supply is lost
//! by under-voltage; above [`U_MAX_PU`] or with a frequency outside
//! [[`F_MIN_PU`], [`F_MAX_PU`]] it is abnormal — outside the range in which the plant's
//! drives and the quasi-stationary models work — and the drives' protection disconnects them
//! exactly as on a loss of supply ([`Fault`]). The hotel load, an impedance, stays on and
//! draws `G U²` at the voltage given; `bus.U_pu`, `bus.f` report the values given.
//!
//! The supply state depends on the held input only, so it changes at communication points,
//! never inside an integration sub-step: the discontinuous law below needs no event location.

use crate::model::complex::C64;
use crate::model::error::ModelError;
use crate::units::Bases;

/// Lowest bus frequency at which the drives stay connected, per unit of rated frequency.
/// The class rules' transient band is ±10 % and the under-frequency protection of a ship's
/// sets acts at −5 … −10 %, so ±20 % leaves that protection room to act while the
/// quasi-stationary models stay valid (the hotel load is a constant impedance at rated
/// frequency: its reactance error is |f − 1|); below it the supply counts as lost
/// ([`Fault::UnderFrequency`]).
pub const F_MIN_PU: f64 = 0.8;
/// Highest bus frequency at which the drives stay connected, per unit
/// ([`Fault::OverFrequency`] above).
pub const F_MAX_PU: f64 = 1.2;
/// Highest bus voltage at which the drives stay connected, per unit of rated voltage: the
/// machine models have no magnetic saturation, so a voltage far above rated gives unphysical
/// currents; class rules' transient band is −15 %/+20 %, a drive's DC-link over-voltage trip
/// lies at 1.2–1.35 of nominal. Above it the supply counts as lost ([`Fault::OverVoltage`]).
pub const U_MAX_PU: f64 = 1.5;

/// Why the external supply counts as lost.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fault {
    /// `U < grid.U_min` (U = 0 included): the drives' under-voltage trip, within the plant's
    /// working range (a dip or a dead bus).
    UnderVoltage,
    /// `U > U_MAX_PU`: the drives' DC-link over-voltage trip, the feeders' over-voltage
    /// protection; outside the working range.
    OverVoltage,
    /// `f < F_MIN_PU` with the voltage present: outside the working range.
    UnderFrequency,
    /// `f > F_MAX_PU` with the voltage present: outside the working range.
    OverFrequency,
    /// A value that is not a finite number (the FMU refuses these before they get here).
    NotFinite,
}

impl Fault {
    /// Is the value outside the range the plant is built to work in (not a mere dip below
    /// `grid.U_min`)? The FMU logs such a supply as a warning.
    pub fn out_of_range(self) -> bool {
        !matches!(self, Fault::UnderVoltage)
    }

    /// What trips, for the log.
    pub fn describe(self) -> &'static str {
        match self {
            Fault::UnderVoltage => "under-voltage",
            Fault::OverVoltage => "over-voltage beyond the working range",
            Fault::UnderFrequency => "under-frequency beyond the working range",
            Fault::OverFrequency => "over-frequency beyond the working range",
            Fault::NotFinite => "not a finite number",
        }
    }
}

/// Parameters of the external-grid coupling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// true: the generator sets are out and the bus voltage and frequency are inputs.
    pub external: bool,
    /// Under-voltage level of the supply (per unit of rated voltage): below it the external
    /// supply counts as lost ([`Supply::lost`]). Default 0.65: the DC-link under-voltage trip
    /// of a diode-front-end drive lies typically at 0.65–0.75 of the nominal DC voltage
    /// (i.e. of the nominal bus voltage), and a motor contactor's under-voltage release at
    /// 0.35–0.7; one level for both keeps the interface simple.
    pub u_min_pu: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params { external: false, u_min_pu: 0.65 }
    }
}

impl Params {
    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), ModelError> {
        if !(self.u_min_pu >= 0.0 && self.u_min_pu < 1.0) {
            return Err(ModelError::BadParameter { name: "grid.U_min", value: self.u_min_pu, reason: "must be in [0, 1)" });
        }
        Ok(())
    }
}

/// The state of the external supply for one communication step.
///
/// `lost` (a [`Fault`]: U < U_min, U > [`U_MAX_PU`], f outside [[`F_MIN_PU`], [`F_MAX_PU`]],
/// or not a number): the supply is gone for the drives —
/// * the converters block their inverters (no voltage to the propulsion motors, no power
///   drawn) and keep their output frequency on the rotor's ([`flying_restart_rate`]), so
///   that they pick the turning motor up without a current surge when the supply returns
///   (automatic restart with flying start, as ships' propulsion drives are set up);
/// * the thruster motors' starters drop out ([`starter_dropout_rate`]): the soft starter
///   returns to zero and, while the start command stays on, starts the motor again when the
///   supply returns (the pitch interlock re-engages meanwhile, docs/model.md §11);
/// * the hotel load stays on as the constant impedance it is (it draws `G U²`, at any U);
/// * `pms.blackout` and `grid.supply_lost` are true.
///
/// Otherwise every load sees the voltage as it is: the motors' torque falls as U² at a
/// given slip (P25 with the converter's voltage ratio γ, the thrusters' soft starters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Supply {
    /// Bus voltage, per unit of rated voltage (the input; 0 if it is not a finite number).
    pub u_pu: f64,
    /// Bus frequency, per unit of rated frequency (the input; 1 if it is not a finite
    /// number, which also makes the supply lost).
    pub f_pu: f64,
    /// The supply is lost (see above): `fault.is_some()`.
    pub lost: bool,
    /// Why it is lost.
    pub fault: Option<Fault>,
}

/// The supply state for the held inputs: voltage `u_pu` and frequency `f_pu` (per unit).
/// A value that is not a finite number counts as no supply (the FMU refuses such values
/// before they get here; the model path must not produce NaN from them either). Under-voltage
/// comes first: a dead bus has no frequency.
pub fn supply(p: &Params, u_pu: f64, f_pu: f64) -> Supply {
    let fault = if !(u_pu.is_finite() && f_pu.is_finite()) {
        Some(Fault::NotFinite)
    } else if u_pu < p.u_min_pu {
        Some(Fault::UnderVoltage)
    } else if u_pu > U_MAX_PU {
        Some(Fault::OverVoltage)
    } else if f_pu < F_MIN_PU {
        Some(Fault::UnderFrequency)
    } else if f_pu > F_MAX_PU {
        Some(Fault::OverFrequency)
    } else {
        None
    };
    Supply {
        u_pu: if u_pu.is_finite() { u_pu } else { 0.0 },
        f_pu: if f_pu.is_finite() { f_pu } else { 1.0 },
        lost: fault.is_some(),
        fault,
    }
}

/// dα/dT of a converter whose inverter is blocked (relative time): the output frequency
/// tracks the rotor's electrical frequency `alpha_rotor` = (1 − s_r) ω̄_M — the drive's speed
/// measurement for the flying restart, so that on return of the voltage the slip is ≈ 0 and
/// the drive picks the turning motor up without a current surge. Written as the rotor
/// frequency's own rate `d_alpha_rotor` (d/dT) plus a correction of the initial difference
/// (the operating slip at the moment of the block) with the converter's approach time
/// constant `tau_alpha_s` (s): `d(α − α_r)/dt = −(α − α_r)/τ`, no lag behind a decelerating
/// rotor.
pub fn flying_restart_rate(bases: &Bases, tau_alpha_s: f64, alpha: f64, alpha_rotor: f64, d_alpha_rotor: f64) -> f64 {
    d_alpha_rotor + bases.rate((alpha_rotor - alpha) / tau_alpha_s)
}

/// dγ_Th/dT of a thruster soft starter whose contactor has dropped out (relative time):
/// γ_Th returns to zero with the starter's time constant `tau_s` (s).
pub fn starter_dropout_rate(bases: &Bases, tau_s: f64, gamma: f64) -> f64 {
    bases.rate(-gamma / tau_s)
}

/// The bus load `y_va` (complex power in VA drawn at 1 pu voltage, `S = conj(y_va) U²`,
/// i.e. `y_va = P − jQ` at U = 1) as the admittance `(G, B)` in siemens at the rated
/// line-to-line voltage `u_rated_v` (V): `G = Re y_va / U_r²`, `B = −Im y_va / U_r²`.
pub fn admittance_siemens(y_va: C64, u_rated_v: f64) -> (f64, f64) {
    let u2 = u_rated_v * u_rated_v;
    (y_va.re / u2, -y_va.im / u2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::plant::{layout, Params as PlantParams, Plant, StateVec, N_STATES};
    use crate::solver::{Rkm, System, Tolerances};

    const U_R: f64 = 690.0;

    fn external() -> Plant {
        let mut p = PlantParams::default();
        p.grid.external = true;
        Plant::new(p).unwrap()
    }

    /// The nominal straight run (docs/model.md §1), its inputs set in `plant` and its state
    /// returned: α_set = α = ω̄_M = 1, v̄ = 1; bow thruster on its soft starter at γ = 1, ω̄ = 0.97.
    fn running(plant: &mut Plant) -> StateVec {
        plant.inputs.alpha_set = [1.0, 1.0];
        plant.inputs.thr_gamma_set[0] = 1.0;
        let mut y = plant.initial_state().unwrap();
        for j in 0..2 {
            y[layout::ALPHA + j] = 1.0;
            y[layout::OMEGA_M + j] = 1.0;
        }
        y[layout::GAMMA_TH] = 1.0;
        y[layout::OMEGA_TH] = 0.97;
        y[layout::HULL] = 1.0;
        y
    }

    /// The external-grid plant on the nominal run ([`running`]).
    fn external_running() -> (Plant, StateVec) {
        let mut plant = external();
        let y = running(&mut plant);
        (plant, y)
    }

    #[test]
    fn external_mode_takes_the_sets_out_and_draws_the_hotel_load() {
        let mut plant = external();
        let y = plant.initial_state().unwrap();
        let o = plant.outputs(0.0, &y);
        for g in &o.genset {
            assert!(!g.online && g.p_w == 0.0 && g.i_pu == 0.0 && g.omega_pu == 0.0, "{g:?}");
        }
        assert_eq!((o.bus_u_pu, o.bus_f_hz), (1.0, 50.0));
        // Drives standing and disabled: only the hotel load, 300 kW + 225 kvar at 1 pu.
        assert!((o.load_p_w - 300.0e3).abs() < 1e-6 && (o.load_q_var - 225.0e3).abs() < 1e-6);
        assert!((o.grid_g_s - 300.0e3 / (U_R * U_R)).abs() < 1e-12);
        assert!((o.grid_b_s - 225.0e3 / (U_R * U_R)).abs() < 1e-12);
        assert!(!o.blackout && !o.grid_supply_lost);
        // A constant impedance: at 0.9 pu it draws 0.81 of it, G and B unchanged.
        plant.inputs.grid_u_pu = 0.9;
        let o9 = plant.outputs(0.0, &y);
        assert!((o9.load_p_w - 0.81 * 300.0e3).abs() < 1e-6);
        assert!((o9.load_q_var - 0.81 * 225.0e3).abs() < 1e-6);
        assert_eq!((o9.grid_g_s, o9.grid_b_s), (o.grid_g_s, o.grid_b_s));
        assert!((o9.load_p_w - o9.grid_g_s * (0.9 * U_R).powi(2)).abs() < 1e-6);
        // The sets' states are frozen: every derivative of the initial state is zero.
        let mut dy = [1.0; N_STATES];
        plant.rhs(0.0, &y, &mut dy).unwrap();
        assert!(dy.iter().all(|d| d.abs() < 1e-12), "{dy:?}");
    }

    #[test]
    fn external_bus_gives_the_same_plant_as_the_internal_one_at_the_same_u_and_f() {
        // The internal plant with the sets at ω̄_D = 0.95 (bus frequency 0.95) and its own bus
        // voltage; the external plant fed with exactly that U and f must draw the same power
        // and give the same torques (two paths through the code, one physics).
        let mut internal = Plant::new(PlantParams::default()).unwrap();
        let mut yi = running(&mut internal);
        yi[layout::GEN] = 0.95;
        let oi = internal.outputs(0.0, &yi);
        assert!(oi.bus_u_pu < 0.99 && oi.bus_u_pu > 0.5, "{}", oi.bus_u_pu);
        let (mut ext, ye) = external_running();
        ext.inputs.grid_u_pu = oi.bus_u_pu;
        ext.inputs.grid_f_pu = 0.95;
        let oe = ext.outputs(0.0, &ye);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + b.abs());
        assert!(close(oe.load_p_w, oi.load_p_w) && close(oe.load_q_var, oi.load_q_var));
        // The sets deliver what the loads draw (internal): Σ P_G = grid.P.
        assert!(close(oi.genset[0].p_w + oi.genset[1].p_w, oi.load_p_w));
        assert!(close(oe.prop[0].m_pu, oi.prop[0].m_pu) && close(oe.thr[0].m_pu, oi.thr[0].m_pu));
        assert!((oe.bus_f_hz - 47.5).abs() < 1e-12);
        // The thruster motor runs direct on the bus: at f = 1 its slip, and so its torque,
        // would be quite different (β = 0.95 − 0.98·0.97 = 0.0094 vs 0.0494).
        ext.inputs.grid_f_pu = 1.0;
        let o1 = ext.outputs(0.0, &ye);
        assert!(o1.thr[0].m_pu > 2.0 * oe.thr[0].m_pu, "{} vs {}", o1.thr[0].m_pu, oe.thr[0].m_pu);
        // The propulsion motors see their converter's frequency, not the bus's.
        assert!(close(o1.prop[0].m_pu, oe.prop[0].m_pu));
    }

    #[test]
    fn drive_torque_and_power_scale_as_u_squared() {
        let (mut plant, y) = external_running();
        let o1 = plant.outputs(0.0, &y);
        // At the nominal point with U = 1 the pod motors give their rated torque (docs/model.md §1).
        assert!((o1.prop[0].m_pu - 1.0).abs() < 1e-9, "{}", o1.prop[0].m_pu);
        for u in [0.7, 0.85, 1.1] {
            plant.inputs.grid_u_pu = u;
            let o = plant.outputs(0.0, &y);
            assert!(!o.grid_supply_lost);
            // the circuits are linear: torque, power and the thruster torque go with U²
            assert!((o.prop[0].m_pu - u * u * o1.prop[0].m_pu).abs() < 1e-9);
            assert!((o.thr[0].m_pu - u * u * o1.thr[0].m_pu).abs() < 1e-9);
            assert!((o.load_p_w - u * u * o1.load_p_w).abs() < 1e-6 * o1.load_p_w);
            assert_eq!((o.grid_g_s, o.grid_b_s), (o1.grid_g_s, o1.grid_b_s));
        }
    }

    #[test]
    fn supply_lost_blocks_the_drives_and_drops_the_thruster_starter() {
        let (mut plant, y) = external_running();
        let p = plant.params;
        for u in [0.0, 0.3, 0.6] {
            plant.inputs.grid_u_pu = u;
            let o = plant.outputs(0.0, &y);
            assert!(o.grid_supply_lost && o.blackout);
            assert_eq!((o.prop[0].m_pu, o.prop[1].m_pu, o.thr[0].m_pu), (0.0, 0.0, 0.0));
            assert_eq!((o.prop[0].p_in_w, o.thr[0].p_in_w), (0.0, 0.0));
            // only the hotel impedance is left on the bus
            assert!((o.load_p_w - 300.0e3 * u * u).abs() < 1e-6);
            assert!((o.grid_g_s - 300.0e3 / (U_R * U_R)).abs() < 1e-12);
            let mut dy = [0.0; N_STATES];
            plant.rhs(0.0, &y, &mut dy).unwrap();
            // starter dropped out: dγ/dt = −γ/τ_s = −1/0.1 s
            assert!((dy[layout::GAMMA_TH] - (-10.0)).abs() < 1e-12);
            // the pod motors coast against the propeller torque 1 pu:
            // dω̄/dt = −1/T_mech, T_mech = J ω_r²/P_r = 2500 (247.5 π/30)² / 1.62e6 = 1.0366 s
            let w_r = 247.5 * std::f64::consts::PI / 30.0;
            let t_mech = 2500.0 * w_r * w_r / 1.62e6;
            assert!((t_mech - 1.0366).abs() < 1e-4);
            assert!((dy[layout::OMEGA_M] + 1.0 / t_mech).abs() < 1e-9, "{}", dy[layout::OMEGA_M]);
            // flying restart: α tracks (1 − s_r) ω̄: 0.99 dω̄/dt + (0.99 − 1)/0.2 s
            let d_alpha = 0.99 * (-1.0 / t_mech) - 0.05;
            assert!((dy[layout::ALPHA] - d_alpha).abs() < 1e-9, "{}", dy[layout::ALPHA]);
        }
        // Just above the level: supplied.
        plant.inputs.grid_u_pu = p.grid.u_min_pu;
        assert!(!plant.outputs(0.0, &y).grid_supply_lost);
        // The internal mode ignores the grid inputs.
        let mut internal = Plant::new(PlantParams::default()).unwrap();
        internal.inputs.grid_u_pu = 0.0;
        assert!(!internal.outputs(0.0, &y).grid_supply_lost);
    }

    #[test]
    fn grid_capacity_input_drives_the_pms_power_limit() {
        // The nominal run draws ≈ 3.8 MW; without grid.P_available the PMS does not limit.
        let (mut plant, y) = external_running();
        let o0 = plant.outputs(0.0, &y);
        assert!(!o0.pms.limiting && o0.pms.available_w == 0.0);
        let mut dy0 = [0.0; N_STATES];
        plant.rhs(0.0, &y, &mut dy0).unwrap();
        // Ample capacity: no limit, same derivatives.
        plant.inputs.grid_p_available_w = 10.0 * o0.load_p_w;
        let o1 = plant.outputs(0.0, &y);
        assert!(!o1.pms.limiting && (o1.pms.available_w - 10.0 * o0.load_p_w).abs() < 1e-6);
        assert!((o1.pms.spare_w - 9.0 * o0.load_p_w).abs() < 1e-6);
        let mut dy1 = [0.0; N_STATES];
        plant.rhs(0.0, &y, &mut dy1).unwrap();
        assert_eq!(dy0, dy1);
        // Half the load: the PMS limits, the converters back off (α falls).
        plant.inputs.grid_p_available_w = 0.5 * o0.load_p_w;
        let o2 = plant.outputs(0.0, &y);
        assert!(o2.pms.limiting && o2.pms.spare_w < 0.0);
        let mut dy2 = [0.0; N_STATES];
        plant.rhs(0.0, &y, &mut dy2).unwrap();
        assert!(dy2[layout::ALPHA] < 0.0 && dy2[layout::ALPHA] < dy0[layout::ALPHA] - 0.1, "{}", dy2[layout::ALPHA]);
        // Supply lost: no capacity.
        plant.inputs.grid_u_pu = 0.3;
        let o3 = plant.outputs(0.0, &y);
        assert!(!o3.pms.limiting && o3.pms.available_w == 0.0);
    }

    #[test]
    fn non_finite_supply_values_give_finite_results() {
        let (mut plant, y) = external_running();
        for (u, f) in [(f64::NAN, 1.0), (1.0, f64::NAN), (f64::INFINITY, 1.0), (1.0, f64::NEG_INFINITY)] {
            plant.inputs.grid_u_pu = u;
            plant.inputs.grid_f_pu = f;
            let o = plant.outputs(0.0, &y);
            assert!(o.grid_supply_lost);
            assert!(o.load_p_w.is_finite() && o.prop[0].m_pu.is_finite() && o.thr[0].m_pu.is_finite());
            let mut dy = [0.0; N_STATES];
            plant.rhs(0.0, &y, &mut dy).unwrap();
            assert!(dy.iter().all(|d| d.is_finite()));
        }
    }

    /// Runs `plant` from (t, y) to `t_end` in steps of 0.1 s; returns the largest pod-motor
    /// current seen at the step ends.
    fn run(plant: &mut Plant, y: &mut StateVec, t: &mut f64, t_end: f64) -> f64 {
        let mut rkm = Rkm::<N_STATES>::new(Tolerances { rtol: 1e-6, atol: 1e-8, h_min: 1e-9, h_max: 0.5 });
        let mut i_max = 0.0f64;
        while *t < t_end - 1e-9 {
            let te = (*t + 0.1).min(t_end);
            rkm.integrate(plant, t, y, te).expect("step");
            i_max = i_max.max(plant.outputs(*t, y).prop[0].i_pu);
        }
        i_max
    }

    #[test]
    fn a_two_second_outage_is_ridden_through_with_a_flying_restart() {
        // Half speed ahead, settled; the supply is lost for 2 s and comes back.
        let mut plant = external();
        plant.inputs.alpha_set = [0.5, 0.5];
        let mut y = plant.initial_state().unwrap();
        for j in 0..2 {
            y[layout::ALPHA + j] = 0.5;
            y[layout::OMEGA_M + j] = 0.5;
        }
        y[layout::HULL] = 0.5;
        let mut t = 0.0;
        run(&mut plant, &mut y, &mut t, 30.0);
        let before = plant.outputs(t, &y);
        assert!(before.prop[0].i_pu < 1.0 && before.prop[0].m_pu > 0.1, "{:?}", before.prop[0]);
        plant.inputs.grid_u_pu = 0.0;
        run(&mut plant, &mut y, &mut t, 32.0);
        let out = plant.outputs(t, &y);
        assert!(out.prop[0].m_pu == 0.0 && out.grid_supply_lost);
        // the motor slowed down, and the converter's frequency followed the rotor's
        // α_r = (1 − s_r) ω̄: the difference e = α − α_r obeys e' = −e/τ (τ = 0.2 s), so the
        // slip at the moment of the loss, β_0, is left as β_0 e^(−2 s/τ) = β_0 e^(−10)
        let om = y[layout::OMEGA_M];
        assert!(om < 0.95 * before.prop[0].omega_pu, "{om}");
        let beta0 = before.prop[0].alpha_pu - 0.99 * before.prop[0].omega_pu;
        assert!(beta0 > 1e-3, "operating slip {beta0}");
        let beta = y[layout::ALPHA] - 0.99 * om;
        assert!((beta - beta0 * (-10.0f64).exp()).abs() < 1e-6, "slip frequency {beta}, β_0 {beta0}");
        plant.inputs.grid_u_pu = 1.0;
        let i_max = run(&mut plant, &mut y, &mut t, 60.0);
        // no current surge on the return (the current limit is 1.2 pu with a 5 % band), and
        // the drive is back at its set-point
        assert!(i_max <= 1.2 * 1.05, "current after the restart {i_max}");
        assert!((y[layout::ALPHA] - 0.5).abs() < 1e-3, "alpha {}", y[layout::ALPHA]);
        let after = plant.outputs(t, &y);
        assert!((after.prop[0].omega_pu - before.prop[0].omega_pu).abs() < 0.02);
    }

    #[test]
    fn supply_outside_the_working_range_is_lost_and_ridden_through() {
        // Over-voltage and a frequency outside ±20 % disconnect the drives as a loss does; the
        // hotel impedance stays on at the voltage given (not clamped).
        let (mut plant, y) = external_running();
        let cases = [(1.6, 1.0, Fault::OverVoltage), (1.0, 0.75, Fault::UnderFrequency), (1.0, 0.0, Fault::UnderFrequency), (1.0, 1.25, Fault::OverFrequency), (3.0, 2.0, Fault::OverVoltage)];
        for (u, f, fault) in cases {
            let s = supply(&plant.params.grid, u, f);
            assert_eq!((s.lost, s.fault, s.u_pu, s.f_pu), (true, Some(fault), u, f));
            assert!(fault.out_of_range());
            plant.inputs.grid_u_pu = u;
            plant.inputs.grid_f_pu = f;
            let o = plant.outputs(0.0, &y);
            assert!(o.grid_supply_lost && o.blackout, "{u} {f}");
            assert_eq!((o.prop[0].m_pu, o.prop[1].m_pu, o.thr[0].m_pu), (0.0, 0.0, 0.0));
            assert!((o.load_p_w - 300.0e3 * u * u).abs() < 1e-6 * u * u, "{}", o.load_p_w);
            assert_eq!((o.bus_u_pu, o.bus_f_hz), (u, 50.0 * f));
            let mut dy = [0.0; N_STATES];
            plant.rhs(0.0, &y, &mut dy).unwrap();
            assert!((dy[layout::GAMMA_TH] - (-10.0)).abs() < 1e-12, "starter dropped out");
            assert!(dy.iter().all(|d| d.is_finite()));
        }
        // At the edges of the range: supplied.
        for (u, f) in [(U_MAX_PU, 1.0), (1.0, F_MIN_PU), (1.0, F_MAX_PU)] {
            plant.inputs.grid_u_pu = u;
            plant.inputs.grid_f_pu = f;
            assert!(!plant.outputs(0.0, &y).grid_supply_lost, "{u} {f}");
        }
        // A dead bus is an under-voltage whatever its frequency; a dip is not out of range.
        let dead = supply(&plant.params.grid, 0.0, 0.0);
        assert_eq!(dead.fault, Some(Fault::UnderVoltage));
        assert!(!Fault::UnderVoltage.out_of_range());
    }

    #[test]
    fn supply_is_lost_below_u_min_and_on_nan() {
        let p = Params::default();
        assert!(supply(&p, 0.0, 1.0).lost);
        assert!(supply(&p, 0.649, 1.0).lost);
        assert!(!supply(&p, 0.65, 1.0).lost);
        assert!(!supply(&p, 1.0, 0.9).lost);
        let nan = supply(&p, f64::NAN, 1.0);
        assert!(nan.lost && nan.u_pu == 0.0);
        let inf = supply(&p, 1.0, f64::INFINITY);
        assert!(inf.lost && inf.f_pu == 1.0 && inf.u_pu == 1.0);
        // U_min = 0: only a non-finite value is lost (U = 0 is then "on" and draws nothing).
        let p0 = Params { u_min_pu: 0.0, ..p };
        assert!(!supply(&p0, 0.0, 1.0).lost);
    }

    #[test]
    fn validate_range() {
        assert!(Params::default().validate().is_ok());
        assert!(Params { u_min_pu: 1.0, ..Params::default() }.validate().is_err());
        assert!(Params { u_min_pu: -0.1, ..Params::default() }.validate().is_err());
        assert!(Params { u_min_pu: f64::NAN, ..Params::default() }.validate().is_err());
    }

    #[test]
    fn admittance_by_hand() {
        // 300 kW + 225 kvar at 690 V: G = 3e5/690² = 0.630 S, B = 2.25e5/690² = 0.4726 S.
        let (g, b) = admittance_siemens(C64::new(300.0e3, -225.0e3), 690.0);
        assert!((g - 0.630_119).abs() < 1e-6, "{g}");
        assert!((b - 0.472_590).abs() < 1e-6, "{b}");
        // P = G U² at 0.9 pu: 300 kW × 0.81.
        assert!((g * (0.9f64 * 690.0).powi(2) - 243.0e3).abs() < 1e-6);
    }

    #[test]
    fn restart_rates_by_hand() {
        let b = Bases { length: 65.1, speed: 13.0 * 1852.0 / 3600.0, force: 290.0e3 };
        // α = 0.5, rotor at 0.3 and decelerating at 0.1 per unit T:
        // −0.1 + (0.3 − 0.5)/0.2 s = −1 /s → × L/v0 per unit T.
        let r = flying_restart_rate(&b, 0.2, 0.5, 0.3, -0.1);
        assert!((r - (-0.1 - b.time())).abs() < 1e-12);
        let g = starter_dropout_rate(&b, 0.1, 0.8);
        assert!((g - (-8.0 * b.time())).abs() < 1e-12);
    }
}
