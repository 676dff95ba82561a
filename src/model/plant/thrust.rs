//! The plant's side of the thrust controllers (docs/model.md §12a, `thrust_control.rs`): the
//! drives' set-points in thrust mode (`plant.thrust_control`), the thrusts available now and
//! the ratings the set-points are clamped to. With thrust control off every set-point is the
//! input as before.

use super::{Meas, Params, Plant, N_PROP, N_THR};
use super::derived::pod_limits;
use crate::model::hydro::thrust_control as tc;

/// The thrusts the thrust set-points are clamped to (N, magnitudes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrustRatings {
    /// A pod's rated ahead (bollard) useful thrust.
    pub pod_ahead_n: f64,
    /// A pod's rated astern useful thrust.
    pub pod_astern_n: f64,
    /// Each tunnel thruster's rated thrust T_Th (0: not fitted).
    pub thr_n: [f64; N_THR],
}

/// The ratings of the parameter set `p` (the thrusters sized by K_TR as the plant sizes
/// them); `None` where the parameters cannot be sized (the plant refuses them then).
pub fn thrust_ratings_of(p: &Params) -> Option<ThrustRatings> {
    let (thr, _, present, _) = super::derived::size_thrusters(p).ok()?;
    let f = p.propeller.k_p * p.ship.force_base(&p.prop_motor);
    let r = tc::pod_rating(&p.propeller, &pod_limits(p));
    Some(ThrustRatings {
        pod_ahead_n: r.rated_ahead * f,
        pod_astern_n: r.rated_astern * f,
        thr_n: std::array::from_fn(|h| if present[h] { tc::tunnel_rated_n(&thr[h]) } else { 0.0 }),
    })
}

impl Plant {
    /// Thrust control in use (`plant.thrust_control`).
    pub(super) fn thrust_mode(&self) -> bool {
        self.params.plant.thrust_control
    }

    /// A pod's nominal useful thrust K_P F_b (N): the base of its per-unit thrust.
    fn pod_thrust_base_n(&self) -> f64 {
        self.params.propeller.k_p * self.d.bases.force
    }

    /// The ratings the thrust set-points are clamped to (for the FMI layer's warning).
    pub fn thrust_ratings(&self) -> ThrustRatings {
        let f = self.pod_thrust_base_n();
        let r = &self.d.pod_rating;
        ThrustRatings {
            pod_ahead_n: r.rated_ahead * f,
            pod_astern_n: r.rated_astern * f,
            thr_n: std::array::from_fn(|h| if self.d.thr_present[h] { self.d.thr_rated_thrust_n[h] } else { 0.0 }),
        }
    }

    /// The converter frequency set-point of pod `j` before the trips: the input `alpha_set`,
    /// or in thrust mode the speed controller's (`thrust_control::pod_speed_ref`,
    /// `alpha_of_speed`) at the advance `v_a` (per unit).
    pub(super) fn alpha_command(&self, j: usize, v_a: f64) -> f64 {
        if !self.thrust_mode() {
            return self.inputs.alpha_set[j];
        }
        let p = &self.params;
        let t_pu = self.inputs.thrust_set[j] / self.pod_thrust_base_n();
        let w = tc::pod_speed_ref(&p.propeller, &self.d.pod_rating, &pod_limits(p), t_pu, v_a);
        tc::alpha_of_speed(&p.propeller, p.prop_motor.s_r, w, v_a)
    }

    /// Is a start of thruster `h` requested: `gamma_set` > 0, or in thrust mode a non-zero
    /// thrust set-point (NaN: not requested)?
    pub(super) fn thr_requested(&self, h: usize) -> bool {
        let t = self.inputs.thr_thrust_set[h];
        self.inputs.thr_gamma_set[h] > 0.0 || (self.thrust_mode() && t.abs() > 0.0)
    }

    /// The soft-starter command of thruster `h` while its start is released: `gamma_set`, or
    /// 1 in thrust mode while a thrust is asked.
    pub(super) fn thr_gamma_command(&self, h: usize) -> f64 {
        let t = self.inputs.thr_thrust_set[h];
        if self.thrust_mode() && t.abs() > 0.0 {
            1.0
        } else {
            self.inputs.thr_gamma_set[h]
        }
    }

    /// The pitch set-point of thruster `h` at its motor speed `omega_pu`: the input
    /// `pitch_set`, or in thrust mode the pitch of the thrust set-point
    /// (`thrust_control::tunnel_pitch`).
    pub(super) fn thr_pitch_command(&self, h: usize, omega_pu: f64) -> f64 {
        if self.thrust_mode() {
            tc::tunnel_pitch(&self.d.thr[h], self.inputs.thr_thrust_set[h], omega_pu)
        } else {
            self.inputs.thr_pitch_set[h]
        }
    }

    /// The useful thrust pod `j` can deliver now (N, magnitude) at the advance `v_a` (per
    /// unit) with its shaft power `p_shaft_w` (W) on the measurement `m`: 0 on a dead bus or
    /// a tripped converter; with the PMS in service its power limit is the smaller of
    /// `converter.P_lim` and the pod's present shaft power plus its share of the spare power
    /// (spare split equally between the converters not tripped, times the converter's η).
    pub(super) fn pod_available_n(&self, j: usize, v_a: f64, p_shaft_w: f64, m: &Meas) -> f64 {
        if self.sw.conv_tripped[j] || !m.live {
            return 0.0;
        }
        let p = &self.params;
        let mut lim = pod_limits(p);
        if p.pms.enabled && m.available_w > 0.0 {
            let n = (0..N_PROP).filter(|&i| !self.sw.conv_tripped[i]).count().max(1) as f64;
            let budget_w = p_shaft_w.max(0.0) + p.conv.eta * (m.available_w - m.load_w) / n;
            lim.p_max = lim.p_max.min((budget_w / p.prop_motor.p_rated_w).max(0.0));
        }
        let s = if self.inputs.thrust_set[j] < 0.0 { -1.0 } else { 1.0 };
        tc::pod_available(&p.propeller, &lim, s, v_a) * self.pod_thrust_base_n()
    }

    /// The thrust T_Th thruster `h` can deliver now (N, magnitude) at its motor speed
    /// `omega_pu`: its rated thrust at that speed once the pitch is released, 0 on a dead bus.
    pub(super) fn thr_available_n(&self, h: usize, omega_pu: f64, live: bool) -> f64 {
        tc::tunnel_available_n(&self.d.thr[h], omega_pu, live && self.thr_ready[h])
    }
}

#[cfg(test)]
mod tests {
    use crate::model::ship::{state::layout, params::PlantParams, state::StateVec};
    use crate::model::io::Inputs;
    use super::*;
    use crate::solver::{Rkm, Tolerances, System};

    fn thrust_plant() -> Plant {
        let params = Params { plant: PlantParams { thrust_control: true, ..PlantParams::default() }, ..Params::default() };
        Plant::new(params).unwrap()
    }

    fn run_to(plant: &mut Plant, y: &mut StateVec, t: &mut f64, t_end: f64) {
        let mut rkm = Rkm::<{ crate::model::ship::state::N_STATES }>::new(Tolerances::default());
        while *t < t_end - 1e-9 {
            let te = (*t + 0.1).min(t_end);
            let inputs = plant.inputs;
            plant.set_inputs(inputs, *t, y);
            rkm.integrate(plant, t, y, te).expect("step");
        }
    }

    #[test]
    fn frequency_mode_reads_the_frequency_inputs_only() {
        let mut plant = Plant::new(Params::default()).unwrap();
        plant.inputs = Inputs { alpha_set: [0.4, -0.2], thrust_set: [1e5, 1e5], thr_thrust_set: [1e4, 1e4], ..Inputs::default() };
        assert_eq!(plant.alpha_command(0, 0.3), 0.4);
        assert_eq!(plant.alpha_command(1, 0.3), -0.2);
        assert!(!plant.thr_requested(0));
        assert_eq!(plant.thr_pitch_command(0, 1.0), 0.0);
        assert_eq!(plant.thr_gamma_command(0), 0.0);
    }

    #[test]
    fn a_tripped_converter_or_a_dead_bus_has_no_thrust_available() {
        let mut plant = thrust_plant();
        let r = plant.thrust_ratings();
        plant.inputs.thrust_set = [0.5 * r.pod_ahead_n, 0.5 * r.pod_ahead_n];
        let mut y = plant.initial_state().unwrap();
        let mut t = 0.0;
        run_to(&mut plant, &mut y, &mut t, 10.0);
        let o = plant.outputs(t, &y);
        // under way (v_A > 0) the limit is another speed than at rest: more than is delivered
        assert!(o.prop[0].thrust_n > 0.4 * r.pod_ahead_n && o.prop[0].thrust_available_n > 1.5 * o.prop[0].thrust_n);
        // converter 1 tripped: its set-point is 0 and it has nothing available; the other pod
        // keeps its thrust and gets the whole spare power
        plant.sw.conv_tripped[0] = true;
        let o = plant.outputs(t, &y);
        assert_eq!(o.prop[0].thrust_available_n, 0.0);
        assert!(o.prop[1].thrust_available_n > 0.0);
        let mut dy = [0.0; crate::model::ship::state::N_STATES];
        plant.rhs(t, &y, &mut dy).unwrap();
        assert!(dy[layout::ALPHA] < 0.0, "the tripped converter's frequency ramps down");
        // a blackout: nothing available anywhere
        plant.sw.conv_tripped[0] = false;
        plant.inputs.n_online = 0;
        let mut y0 = y;
        plant.set_inputs(plant.inputs, t, &mut y0);
        let o = plant.outputs(t, &y0);
        assert!(o.blackout);
        assert_eq!(o.prop[0].thrust_available_n + o.prop[1].thrust_available_n + o.thr[0].thrust_available_n, 0.0);
    }
}
