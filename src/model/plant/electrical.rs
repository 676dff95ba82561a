//! The electrical network of one evaluation (docs/model.md §8): every load as an admittance at
//! the bus (converters (P25) with their motors, thruster motors on their soft starters, the
//! hotel load), the bus in closed form (P24) or taken from the external grid's inputs, the
//! generator sets (P22)–(P23), and what the protection and the PMS measure.

use super::{layout, Eval, Meas, Plant, StateVec, MAX_SETS, N_PROP, N_THR};
use crate::model::complex::C64;
use crate::model::io::GensetOut;
use crate::model::electrical::{genset, grid, motor, pms};
use crate::model::hydro::{hull, tandem};

/// The operating point of the network in one evaluation, shared by the drives and the hydrodynamics.
#[derive(Clone, Copy, Debug)]
pub(super) struct Network {
    /// Hull state.
    pub(super) hs: hull::State,
    /// Ship speed |v| (per unit).
    pub(super) v_pu: f64,
    /// Generator-set (aggregate) state.
    pub(super) gs: genset::State,
    /// The bus is supplied by an external grid.
    pub(super) external: bool,
    /// The external supply is lost: converters blocked, thruster starters dropped out.
    pub(super) blocked: bool,
    /// Sets on the bus.
    pub(super) n_on: usize,
    /// Bus frequency (per unit).
    pub(super) bus_freq: f64,
    /// Bus voltage (per unit) and its square.
    pub(super) u_bus: f64,
    pub(super) u2: f64,
    /// Total load admittance (VA at U = 1).
    pub(super) y_total_va: C64,
    /// Propulsion converters' voltage ratio γ_j (P25) and their motors' admittances.
    pub(super) prop_gamma: [f64; N_PROP],
    pub(super) prop_y: [C64; N_PROP],
    /// Thruster motors' admittances (at full voltage).
    pub(super) thr_y: [C64; N_THR],
    /// The motors' circuits at unit voltage, reused for their operating points (`drives.rs`).
    pub(super) prop_c: [motor::UnitCircuit; N_PROP],
    pub(super) thr_c: [motor::UnitCircuit; N_THR],
    /// Converter frequency set-points after the trips (a tripped converter ramps to 0).
    pub(super) alpha_set: [f64; N_PROP],
}

impl Plant {
    /// Steps 1–4 of an evaluation: the loads as admittances, the bus, the generator sets'
    /// derivatives and outputs, the bus outputs and the measurement of the protection and the
    /// PMS (written into `ev`; the outputs only with `full`); then steps 5–6
    /// ([`Plant::drives_and_hull`]) on the network's operating point, which stays in this frame
    /// (returning it would copy its 0.6 kB once per evaluation).
    pub(super) fn network(&self, y: &StateVec, ev: &mut Eval, full: bool) {
        use layout::*;
        let p = &self.params;
        let u = &self.inputs;
        let hs = hull::State::from_slice(&y[HULL..HULL + hull::N]).unwrap_or_default();
        let v_pu = (hs.vx * hs.vx + hs.vy * hs.vy).sqrt();
        let gs = genset::State::from_slice(&y[GEN..GEN + genset::N]).unwrap_or_default();
        let external = p.grid.external;
        // External supply lost (grid.rs): converters blocked, thruster starters dropped out.
        let supply = grid::supply(&p.grid, u.grid_u_pu, u.grid_f_pu);
        let blocked = external && supply.lost;
        let bus_freq = if external { supply.f_pu } else { gs.omega_d };
        // a tripped converter's inverter is blocked: no voltage, the frequency ramps to 0
        let alpha_set: [f64; N_PROP] = std::array::from_fn(|j| if self.sw.conv_tripped[j] { 0.0 } else { self.alpha_command(j, hs.vx) });
        let mut n = Network {
            hs,
            v_pu,
            gs,
            external,
            blocked,
            n_on: self.n_online(),
            bus_freq,
            u_bus: 0.0,
            u2: 0.0,
            y_total_va: C64::ZERO,
            prop_gamma: [0.0; N_PROP],
            prop_y: [C64::ZERO; N_PROP],
            thr_y: [C64::ZERO; N_THR],
            // placeholders, each overwritten by `loads` (an absent thruster's is never read)
            prop_c: [motor::UnitCircuit::ZERO; N_PROP],
            thr_c: [motor::UnitCircuit::ZERO; N_THR],
            alpha_set,
        };
        self.loads(y, &mut n);
        let bus = if external {
            n.u_bus = supply.u_pu;
            None
        } else {
            let bus = self.bus(&n);
            // a dead bus (no set on it) has no voltage
            n.u_bus = if n.n_on == 0 { 0.0 } else { bus.u_g };
            Some(bus)
        };
        n.u2 = n.u_bus * n.u_bus;
        if let Some(bus) = bus {
            self.gensets(&n, &bus, ev, full);
        }
        if full {
            self.bus_outputs(&n, ev);
        }
        // = `ev.out.load_p_w` (`bus_outputs`)
        ev.meas = self.measure(&n, bus.as_ref(), n.y_total_va.re * n.u2);
        self.drives_and_hull(y, &n, ev, full);
    }

    /// Step 2: every load as an admittance (per unit of the bus, at U_G = 1) into
    /// `n.y_total_va`, the converters' γ and the motors' admittances.
    fn loads(&self, y: &StateVec, n: &mut Network) {
        use layout::*;
        let p = &self.params;
        let d = &self.d;
        let s_gen = p.genset.s_gen_va;
        let y_hotel = d.y_hotel.scale(self.hotel_scale());
        n.y_total_va = C64::new(y_hotel.re * s_gen, y_hotel.im * s_gen); // VA at U = 1
        for j in 0..N_PROP {
            let alpha = y[ALPHA + j];
            let om = y[OMEGA_M + j];
            let idle = self.tandem() && tandem::idle(&n.alpha_set, j);
            let enabled = !n.blocked && !self.sw.conv_tripped[j] && !idle && motor::drive_enabled(n.alpha_set[j], alpha, om);
            let gamma = motor::gamma_of_alpha(&p.conv, alpha, enabled);
            n.prop_c[j] = motor::unit_circuit(&p.prop_motor, alpha, om);
            let ym = n.prop_c[j].admittance(&d.prop_rated);
            let yin = motor::input_admittance_with(&p.conv, d.conv_tan_phi, ym, gamma);
            n.prop_gamma[j] = gamma;
            n.prop_y[j] = ym;
            n.y_total_va += yin.scale(d.prop_rated.s_base_va);
        }
        for h in 0..N_THR {
            if !d.thr_present[h] {
                continue;
            }
            n.thr_c[h] = motor::unit_circuit(&d.thr_motor[h], n.bus_freq, y[OMEGA_TH + h]);
            let ym = n.thr_c[h].admittance(&d.thr_rated[h]);
            n.thr_y[h] = ym;
            let g_th = if n.blocked { 0.0 } else { y[GAMMA_TH + h] };
            n.y_total_va += motor::soft_starter_admittance(ym, g_th).scale(d.thr_rated[h].s_base_va);
        }
    }

    /// Step 3: the internal bus in closed form (docs/model.md §8, (P24)), the load shared by
    /// the sets on the bus.
    fn bus(&self, n: &Network) -> genset::Bus {
        let p = &self.params;
        if n.n_on == 0 {
            genset::solve_bus(&p.genset, &n.gs, C64::ZERO)
        } else {
            let y_set = n.y_total_va.scale(1.0 / (p.genset.s_gen_va * n.n_on as f64));
            genset::solve_bus(&p.genset, &n.gs, y_set)
        }
    }

    /// Step 4: the generator sets' derivatives (P22)–(P23) and (with `full`) their outputs.
    fn gensets(&self, n: &Network, bus: &genset::Bus, ev: &mut Eval, full: bool) {
        let p = &self.params;
        let gs = &n.gs;
        let s_gen = p.genset.s_gen_va;
        if !n.external {
            let dg = genset::derivatives(&p.genset, &self.d.bases, gs, bus, p.plant.omega_set, p.plant.u_set);
            ev.dy[layout::GEN..layout::GEN + genset::N].copy_from_slice(&dg.to_array());
        }
        if !full {
            return;
        }
        for k in 0..MAX_SETS {
            let online = k < n.n_on;
            ev.out.genset[k] = GensetOut {
                omega_pu: gs.omega_d,
                m_d_pu: genset::engine_torque(&p.genset, gs.xi),
                m_g_pu: if online { bus.m_g } else { 0.0 },
                i_pu: if online { bus.i_g } else { 0.0 },
                p_w: if online { bus.p_g * s_gen } else { 0.0 },
                q_var: if online { bus.q_g * s_gen } else { 0.0 },
                rack_pu: gs.xi,
                e_fd_pu: gs.e_fd,
                online,
                tripped: false,
            };
        }
    }

    /// The bus's outputs: voltage, frequency, the hotel and total loads, the admittance seen
    /// by an external grid.
    fn bus_outputs(&self, n: &Network, ev: &mut Eval) {
        let p = &self.params;
        let s_gen = p.genset.s_gen_va;
        let y_hotel = self.d.y_hotel.scale(self.hotel_scale());
        let out = &mut ev.out;
        out.bus_u_pu = n.u_bus;
        out.bus_f_hz = n.bus_freq * p.genset.f_rated_hz;
        out.hotel_p_w = y_hotel.re * s_gen * n.u2;
        out.load_p_w = n.y_total_va.re * n.u2;
        out.load_q_var = -n.y_total_va.im * n.u2;
        (out.grid_g_s, out.grid_b_s) = grid::admittance_siemens(n.y_total_va, p.genset.u_rated_v);
        out.grid_supply_lost = n.blocked;
    }

    /// What the protection and the PMS measure: the relays' quantities, the load and the
    /// available power (the converter currents follow in the drives).
    fn measure(&self, n: &Network, bus: Option<&genset::Bus>, load_w: f64) -> Meas {
        let p = &self.params;
        let d = &self.d;
        let u = &self.inputs;
        let (n_on, external, blocked) = (n.n_on, n.external, n.blocked);
        let live = if external { !blocked } else { n_on > 0 };
        let mut meas = Meas { n_on, live, sets: !external, ..Meas::default() };
        meas.load_w = load_w;
        meas.relay.u = n.u_bus;
        meas.relay.f = n.bus_freq;
        meas.relay.xi = n.gs.xi;
        if let (Some(bus), false) = (bus, external) {
            if n_on > 0 {
                meas.relay.i_g = bus.i_g;
                meas.relay.p = bus.p_g * p.genset.s_gen_va / d.p_set_w;
            }
        }
        // the capacity the PMS knows (a set's loss is seen pms.T_detect late); none on a dead bus
        let n_pms = if n_on == 0 { 0 } else if self.sw.n_pms >= 0 { self.sw.n_pms as usize } else { n_on };
        // with an external grid the capacity is the grid model's (input grid.P_available, 0 = none)
        let (n_cap, p_cap_w) = if !external {
            (n_pms, d.p_set_w)
        } else if u.grid_p_available_w > 0.0 && !blocked {
            (1, u.grid_p_available_w)
        } else {
            (0, 0.0)
        };
        meas.available_w = pms::available_power(&p.pms, n_cap, p_cap_w);
        meas.excess = pms::excess(&p.pms, meas.load_w, n_cap, p_cap_w);
        meas
    }
}
