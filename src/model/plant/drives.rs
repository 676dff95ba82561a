//! The drives of one evaluation: the propulsion converters' frequency control (P25) with the
//! PMS's power limit, the asynchronous propulsion motors (P26)–(P27) on their propellers and
//! pods, the thruster motors on their soft starters with the thrusters' pitch servos (P28).

use super::electrical::Network;
use super::hydro::Hydro;
use super::{layout, Eval, Plant, StateVec, N_PROP, N_THR};
use crate::model::io::{PropulsionOut, ThrusterOut};
use crate::model::electrical::{grid, motor};
use crate::model::hydro::{hull, propeller, rudder, tandem, thruster};
use crate::model::ship::hull_model;

impl Plant {
    /// Do the propulsion motors drive the hull model's own screw in tandem (the MMG hull with
    /// `mmg.D_P` > 0, docs/mmg.md §3)?
    pub(super) fn tandem(&self) -> bool {
        self.d.mmg.as_ref().is_some_and(|m| m.ship.c.d_p > 0.0)
    }

    /// Step 5 for the propulsion units: converter frequency, motor, propeller, pod; their
    /// forces into `hy.f_ext` (unless the hull model carries its own screw); their outputs
    /// with `full`.
    pub(super) fn propulsion(&self, y: &StateVec, n: &Network, hy: &mut Hydro, ev: &mut Eval, full: bool) {
        use layout::*;
        let p = &self.params;
        let d = &self.d;
        let b = &d.bases;
        let hs = &n.hs;
        let cmd = motor::PowerCommand { excess: ev.meas.excess, fast_rate_per_s: p.pms.fast_rate_per_s };
        let point = |j: usize| {
            let u_m = n.prop_gamma[j] * n.u_bus;
            motor::operating_point_scaled(&p.prop_motor, &d.prop_rated, &n.prop_c[j], u_m, y[OMEGA_M + j])
        };
        // the tandem drive turns one rigid shaft: every motor sees the motors' mean torque
        // (the operating points computed for it again in the loop: no array of them is built
        // and copied in the common case without a tandem shaft)
        let m_tandem = hy.own_screw.map(|_| tandem::shaft_torque(&std::array::from_fn(|j| point(j).torque_pu)));
        for j in 0..N_PROP {
            let mp = point(j);
            let alpha = y[ALPHA + j];
            let om = y[OMEGA_M + j];
            let gamma = n.prop_gamma[j];
            let (p_e, m_p) = match hy.own_screw {
                Some(tq) => hull_model::tandem_share(&p.propeller, &p.prop_motor, b, tq),
                None => propeller::thrust_torque(&p.propeller, om, hs.vx),
            };
            ev.dy[ALPHA + j] = motor::alpha_rate_pms(&p.conv, b, alpha, n.alpha_set[j], mp.i_pu, mp.torque_pu * om, mp.beta, &cmd);
            ev.meas.i_conv[j] = mp.i_pu;
            ev.dy[OMEGA_M + j] = motor::shaft_rate(d.prop_n_m, &p.prop_motor, m_tandem.unwrap_or(mp.torque_pu), m_p, om);
            // no supply (the external grid lost, grid.rs, or a blackout of the internal bus),
            // or idle on the tandem shaft (tandem.rs): the blocked inverter follows the rotor
            // (flying restart)
            if !ev.meas.live || (m_tandem.is_some() && tandem::idle(&n.alpha_set, j)) {
                let k_r = 1.0 - p.prop_motor.s_r;
                ev.dy[ALPHA + j] = grid::flying_restart_rate(b, p.conv.tau_alpha_s, alpha, k_r * om, k_r * ev.dy[OMEGA_M + j]);
            }
            let az = y[AZIMUTH + j];
            ev.dy[AZIMUTH + j] = rudder::azimuth_rate(&p.pod[j], b, az, self.azimuth_set(j));
            let thrust_pu = p.propeller.k_p * p_e;
            // the pod's force on the hull (thrust and strut), none when the hull model's own
            // screw propels it (tandem.rs)
            let f_pod = if hy.own_screw.is_none() {
                rudder::pod_forces_at(&p.pod[j], az, thrust_pu, &hy.inflow)
            } else {
                hull::Forces::default()
            };
            hy.f_ext += f_pod;
            if !full {
                continue;
            }
            let p_in = motor::input_admittance_with(&p.conv, d.conv_tan_phi, n.prop_y[j], gamma).re * d.prop_rated.s_base_va * n.u2;
            let (useful_n, mut gross_n) = propeller::thrust_si(&p.propeller, p_e, b);
            if let Some(sc) = hy.own_screw {
                gross_n = sc.thrust_n / N_PROP as f64;
            }
            let prop_i_rated_a = d.prop_rated.s_base_va / (3.0f64.sqrt() * p.prop_motor.u_rated_v);
            ev.out.prop[j] = PropulsionOut {
                omega_pu: om,
                m_pu: mp.torque_pu,
                m_prop_pu: m_p,
                i_pu: mp.i_pu,
                alpha_pu: alpha,
                gamma_pu: gamma,
                p_shaft_w: mp.p_shaft_w,
                p_in_w: p_in,
                p_loss_w: p_in - mp.p_shaft_w,
                thrust_n: useful_n,
                thrust_gross_n: gross_n,
                v_a: propeller::advance_speed(&p.propeller, hs.vx * b.speed),
                i_a: mp.i_pu * prop_i_rated_a,
                f_hz: alpha * p.prop_motor.f_rated_hz,
                azimuth: az,
                tripped: false,
                p_brake_w: motor::brake_power_pu(&p.conv, n.prop_y[j], gamma) * d.prop_rated.s_base_va * n.u2,
                fx_n: f_pod.x * b.force,
                fy_n: f_pod.y * b.force,
                x_attack_m: p.pod[j].x_pod * b.length,
                y_attack_m: p.pod[j].y_pod * b.length,
                thrust_available_n: if self.thrust_mode() { self.pod_available_n(j, hs.vx, mp.p_shaft_w, &ev.meas) } else { 0.0 },
            };
        }
    }

    /// Step 5 for the tunnel thrusters: soft starter, pitch servo, motor on the thruster's
    /// load (P9)–(P21); their side force and yaw moment into `hy.f_ext`; their outputs with
    /// `full`.
    pub(super) fn thrusters(&self, y: &StateVec, n: &Network, hy: &mut Hydro, ev: &mut Eval, full: bool) {
        use layout::*;
        let p = &self.params;
        let d = &self.d;
        let b = &d.bases;
        let hs = &n.hs;
        let v_ship = n.v_pu * b.speed;
        for h in 0..N_THR {
            if !d.thr_present[h] {
                continue;
            }
            let tp = &d.thr[h];
            let tm = &d.thr_motor[h];
            let gam = y[GAMMA_TH + h];
            let om = y[OMEGA_TH + h];
            let pd = y[PITCH + h];
            let gam_on = if n.blocked { 0.0 } else { gam };
            let mp = motor::operating_point_scaled(tm, &d.thr_rated[h], &n.thr_c[h], gam_on * n.u_bus, om);
            let n_rps = om * tp.n0;
            let v_ax = thruster::v_axial(tp, hs.vy * b.speed, hs.omega * b.yaw_rate(), b.length);
            let fr = thruster::forces_with(tp, &d.thr_factors[h], b, pd, n_rps, v_ship, v_ax);
            ev.dy[GAMMA_TH + h] = motor::soft_start_rate(&p.soft_starter, b, gam, self.thr_command(h));
            ev.dy[PITCH + h] = thruster::pitch_rate(tp, b, pd, self.thr_pitch_command(h, om), self.thr_ready[h]);
            ev.dy[OMEGA_TH + h] = motor::shaft_rate(d.thr_n_m[h], tm, mp.torque_pu, fr.torque_pu, om);
            if n.blocked {
                ev.dy[GAMMA_TH + h] = grid::starter_dropout_rate(b, p.soft_starter.tau_s, gam);
            }
            hy.f_ext += hull::Forces { x: 0.0, y: fr.side_force_pu, n: fr.yaw_moment_pu };
            if !full {
                continue;
            }
            ev.out.thr[h] = ThrusterOut {
                omega_pu: om,
                m_pu: mp.torque_pu,
                m_prop_pu: fr.torque_pu,
                i_pu: mp.i_pu,
                i_a: mp.i_pu * d.thr_rated[h].s_base_va / (3.0f64.sqrt() * tm.u_rated_v),
                pitch: pd,
                gamma: gam,
                thrust_n: fr.t_th_n,
                side_force_n: fr.side_force_n,
                yaw_moment_n_m: fr.yaw_moment_nm,
                m_ratio: fr.m,
                p_in_w: motor::soft_starter_admittance(n.thr_y[h], gam_on).re * d.thr_rated[h].s_base_va * n.u2,
                p_shaft_w: mp.p_shaft_w,
                p_loss_w: mp.losses_w,
                start_blocked: false,
                x_attack_m: attack_point(fr.side_force_n, fr.yaw_moment_nm, fr.t_th_n, tp.x_h * b.length),
                thrust_available_n: if self.thrust_mode() { self.thr_available_n(h, om, ev.meas.live && !n.blocked) } else { 0.0 },
            };
        }
    }
}

/// Point of attack (m from G along x) of a thruster's side force `side_n` with yaw moment
/// `moment_nm` (the suction's shift included): their ratio, or the tunnel's position
/// `x_tunnel_m` where the side force is below 5 % of the thrust `thrust_n` (none: a pure couple
/// has no point, and the ratio grows without bound as the suction cancels the thrust).
fn attack_point(side_n: f64, moment_nm: f64, thrust_n: f64, x_tunnel_m: f64) -> f64 {
    let x = moment_nm / side_n;
    if side_n.abs() >= 0.05 * thrust_n.abs() && side_n != 0.0 && x.is_finite() {
        x
    } else {
        x_tunnel_m
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_attack_point_is_the_moment_over_the_force_or_the_tunnel_for_a_couple() {
        assert_eq!(super::attack_point(1000.0, 25_000.0, 2000.0, 29.0), 25.0);
        assert_eq!(super::attack_point(-1000.0, -25_000.0, -2000.0, 29.0), 25.0);
        assert_eq!(super::attack_point(10.0, 25_000.0, 2000.0, 29.0), 29.0);
        assert_eq!(super::attack_point(0.0, 0.0, 0.0, 29.0), 29.0);
    }
}
