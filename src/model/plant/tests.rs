//! Tests of the assembled plant (the components have their own beside them).

use super::*;
use crate::model::electrical::pms;
use crate::model::electrical::protection::EventKind;
use crate::solver::{Rkm, Tolerances};

fn run(plant: &mut Plant, y: &mut StateVec, t: &mut f64, t_end: f64, dt: f64) {
    let mut rkm = Rkm::<N_STATES>::new(Tolerances { rtol: 1e-6, atol: 1e-8, h_min: 1e-9, h_max: 0.5 });
    while *t < t_end - 1e-9 {
        let te = (*t + dt).min(t_end);
        rkm.integrate(plant, t, y, te).expect("step");
    }
}

#[test]
fn initial_state_is_an_exact_steady_state() {
    let plant = Plant::new(Params::default()).unwrap();
    let y = plant.initial_state().unwrap();
    let mut dy = [1.0; N_STATES];
    plant.rhs(0.0, &y, &mut dy).unwrap();
    for (i, d) in dy.iter().enumerate() {
        assert!(d.abs() < 1e-12, "state {i}: {d}");
    }
    let o = plant.outputs(0.0, &y);
    // the sets carry the hotel load, 300 kW at rated voltage, shared by two
    assert!((o.genset[0].p_w - 150.0e3).abs() < 1e-6 * 150.0e3, "{}", o.genset[0].p_w);
    assert!((o.bus_u_pu - 1.0).abs() < 1e-12 && (o.bus_f_hz - 50.0).abs() < 1e-12);
}

#[test]
fn nominal_point_is_an_equilibrium_of_the_propulsion_and_hull() {
    // docs/model.md §1: alpha = 1, omega_M = 1, v = v0 -> motor torque = propeller torque = 1,
    // thrust = resistance (the genset states are not at their loaded steady state here, so
    // only the propulsion and hull derivatives are checked).
    let mut plant = Plant::new(Params::default()).unwrap();
    plant.inputs.alpha_set = [1.0, 1.0];
    let mut y = plant.initial_state().unwrap();
    for j in 0..N_PROP {
        y[layout::ALPHA + j] = 1.0;
        y[layout::OMEGA_M + j] = 1.0;
    }
    y[layout::HULL] = 1.0;
    let e = plant.evaluate(&y);
    let u_g = e.out.bus_u_pu;
    // the bus sags a little under the new load before the AVR acts; at U_G = 1 the
    // torque would be exactly 1, so compare with U_G^2
    for j in 0..N_PROP {
        assert!((e.out.prop[j].m_pu - u_g * u_g).abs() < 1e-9, "{}", e.out.prop[j].m_pu);
        assert!((e.out.prop[j].m_prop_pu - 1.0).abs() < 1e-12);
    }
    assert!(e.dy[layout::HULL].abs() < 1e-12, "surge {}", e.dy[layout::HULL]);
    for k in 1..3 {
        assert!(e.dy[layout::HULL + k].abs() < 1e-12);
    }
}

#[test]
fn parameters_the_model_cannot_use_are_refused_at_construction() {
    let refused = |f: fn(&mut Params)| {
        let mut p = Params::default();
        f(&mut p);
        Plant::new(p).err().map(|e| e.to_string()).unwrap_or_default()
    };
    assert!(refused(|p| p.soft_starter.tau_s = 0.0).contains("softStarter.tau = 0"));
    assert!(refused(|p| p.soft_starter.t_ramp_s = f64::INFINITY).contains("softStarter.T_ramp"));
    assert!(refused(|p| p.propeller.k_p = 0.6).contains("propeller.K_P = 0.6"));
    assert!(refused(|p| p.hull.masses.mass = 0.0).contains("hull.m = 0"));
    assert!(refused(|p| p.hull.masses.j_z = 0.0).contains("hull.J_z = 0"));
    assert!(refused(|p| p.ship.length = 0.0).contains("ship.L = 0"));
    assert!(Plant::new(Params::default()).is_ok());
}

#[test]
fn full_ahead_from_rest_stays_within_the_generator_sets() {
    // Both converters to alpha = 1 from rest: the propeller near bollard asks for more
    // than rated power; the drives' power limit (P_lim = 1, band 5 %) must keep the two
    // sets (2 x 1950 kW, rack limit 1.1) on speed, with the 300 kW hotel load.
    let mut plant = Plant::new(Params::default()).unwrap();
    let mut y = plant.initial_state().unwrap();
    let mut t = 0.0;
    plant.inputs.alpha_set = [1.0, 1.0];
    let (mut w_min, mut p_max) = (f64::MAX, 0.0f64);
    for k in 1..=120 {
        run(&mut plant, &mut y, &mut t, k as f64, 1.0);
        let o = plant.outputs(t, &y);
        w_min = w_min.min(o.genset[0].omega_pu);
        p_max = p_max.max(o.prop[0].p_shaft_w / 1620.0e3);
    }
    // class limit of the transient frequency deviation: 10 %
    assert!(w_min > 0.90, "lowest genset speed {w_min}");
    assert!(p_max < 1.0 * 1.05 + 1e-9, "highest shaft power {p_max}");
    let o = plant.outputs(t, &y);
    assert!(o.u / plant.bases().speed > 0.8, "speed after 120 s {}", o.u);
}


// ---------------------------------------------------------------- protection and PMS

/// A run as the FMI layer makes it: inputs applied with `set_inputs` at every communication
/// point `t0 + k dt`, then one `integrate` per step, with the FMU's default tolerances.
struct Run {
    plant: Plant,
    rkm: Rkm<N_STATES>,
    y: StateVec,
    t: f64,
    events: Vec<protection::EventRecord>,
}

impl Run {
    fn new(params: Params, inputs: Inputs) -> Run {
        let mut plant = Plant::new(params).unwrap();
        plant.inputs = inputs;
        let mut y = plant.initial_state().unwrap();
        plant.set_inputs(inputs, 0.0, &mut y);
        let events = plant.take_events().records().to_vec();
        Run { plant, rkm: Rkm::new(Tolerances::default()), y, t: 0.0, events }
    }

    fn to(&mut self, t_end: f64, dt: f64) {
        let t0 = self.t;
        let mut k = 0u64;
        while self.t < t_end - 1e-12 {
            k += 1;
            let te = (t0 + k as f64 * dt).min(t_end);
            let inputs = self.plant.inputs;
            self.plant.set_inputs(inputs, self.t, &mut self.y);
            self.rkm.integrate(&mut self.plant, &mut self.t, &mut self.y, te).expect("step");
            self.events.extend_from_slice(self.plant.take_events().records());
        }
    }

    fn out(&self) -> Outputs {
        self.plant.outputs(self.t, &self.y)
    }

    fn trip_times(&self, code: i32) -> Vec<f64> {
        self.events.iter().filter_map(|e| matches!(e.kind, EventKind::Trip { code: c } if c == code).then_some(e.t)).collect()
    }
}

fn cruise_inputs(alpha: f64) -> Inputs {
    Inputs { alpha_set: [alpha; N_PROP], ..Inputs::default() }
}

/// Both drives at telegraph 0.87 and the bow thruster (150 kW, zero pitch) running, then set
/// 2 tripped by command at 60 s: the remaining set carries 2.6 MW on its 1.95 MW rating.
fn loaded_then_trip(pms_on: bool, dt: f64) -> Run {
    let params = Params { pms: pms::Params { enabled: pms_on, ..pms::Params::default() }, ..Params::default() };
    let mut inputs = cruise_inputs(0.87);
    inputs.thr_gamma_set[0] = 1.0;
    let mut r = Run::new(params, inputs);
    r.to(60.0, dt);
    r.plant.inputs.trip_cmd[1] = true;
    r
}

#[test]
fn without_pms_the_remaining_set_trips_on_under_frequency_and_the_bus_blacks_out() {
    let mut r = loaded_then_trip(false, 0.5);
    let before = r.out();
    // the load the remaining set inherits: far more than its rating
    assert!(before.load_p_w > 1.25 * 1950e3, "load {}", before.load_p_w);
    r.to(80.0, 0.5);
    let o = r.out();
    assert_eq!(r.trip_times(210), vec![60.0], "the imposed trip at the communication point");
    let uf = r.trip_times(105);
    assert_eq!(uf.len(), 1, "{:?}", r.events);
    assert!(o.blackout && o.protection.tripped && o.genset[0].tripped && o.genset[1].tripped);
    assert_eq!((o.protection.first_code, o.protection.last_code, o.protection.n_trips), (210, 105, 2));
    assert!((o.protection.last_time - uf[0]).abs() < 1e-12);
    // the bus is dead: no voltage, no motor torque, soft starters off (their contactors
    // dropped out, and the start is not released again on the dead bus); the hull coasts
    assert!(before.thr[0].gamma > 0.99);
    assert_eq!(o.bus_u_pu, 0.0);
    assert_eq!((o.thr[0].gamma, o.thr[0].m_pu), (0.0, 0.0));
    for j in 0..N_PROP {
        assert_eq!(o.prop[j].m_pu, 0.0);
        assert!(o.prop[j].thrust_n < 0.0, "a windmilling propeller drags: {}", o.prop[j].thrust_n);
    }
    assert!(o.u < before.u, "the ship slows: {} -> {}", before.u, o.u);
    assert!(!o.quality.within_limits && o.quality.u_min_pu == 0.0);
    assert!(r.events.iter().any(|e| e.kind == EventKind::Blackout && (e.t - uf[0]).abs() < 1e-12));
}

#[test]
fn a_trip_time_does_not_depend_on_the_communication_step() {
    // The under-frequency element picks up inside a step (located by bisection) and
    // operates f_under_delay = 2 s later (located again): the same trip time with 0.01 s
    // and 0.5 s communication steps.
    let mut fine = loaded_then_trip(false, 0.01);
    fine.to(70.0, 0.01);
    let mut coarse = loaded_then_trip(false, 0.5);
    coarse.to(70.0, 0.5);
    let (tf, tc) = (fine.trip_times(105), coarse.trip_times(105));
    assert_eq!((tf.len(), tc.len()), (1, 1));
    assert!((tf[0] - tc[0]).abs() < 1e-6, "{} vs {}", tf[0], tc[0]);
    // Independently: the frequency crosses 0.90 (found here by sampling a third run at 1 ms
    // and interpolating linearly) 2.0 s before the trip.
    let mut probe = loaded_then_trip(false, 0.5);
    let mut prev = (probe.t, probe.out().genset[0].omega_pu);
    let mut cross = None;
    while probe.t < tf[0] && cross.is_none() {
        let t_next = probe.t + 1e-3;
        probe.to(t_next, 1e-3);
        let w = probe.out().genset[0].omega_pu;
        if w <= 0.90 && prev.1 > 0.90 {
            cross = Some(prev.0 + (prev.1 - 0.90) / (prev.1 - w) * (probe.t - prev.0));
        }
        prev = (probe.t, w);
    }
    let t_cross = cross.expect("the frequency fell through 45 Hz");
    assert!(t_cross > 60.0 && t_cross < 62.0, "{t_cross}");
    assert!((tf[0] - (t_cross + 2.0)).abs() < 1e-4, "trip {} vs pick-up {} + 2 s", tf[0], t_cross);
}

#[test]
fn pms_sheds_the_propulsion_within_0_2_s_and_the_bus_survives() {
    let mut r = loaded_then_trip(true, 0.5);
    let before = r.out();
    let inputs = r.plant.inputs;
    r.plant.set_inputs(inputs, r.t, &mut r.y);
    let at_trip = r.out();
    // every load is an admittance: the remaining set takes the whole load at the bus voltage
    // of the instant (the voltage dips behind X'_d when the set's admittance doubles)
    let p_first = at_trip.genset[0].p_w;
    let scale = (at_trip.bus_u_pu / before.bus_u_pu).powi(2);
    assert!((p_first - before.load_p_w * scale).abs() < 1e-9 * p_first, "{p_first} vs {}", before.load_p_w * scale);
    let p_r = 1950e3;
    assert!(p_first > 1.05 * p_r, "{p_first}");
    // the load-reduction time: from the trip to the last instant the set carries more than
    // P_limit + band = 1.05 P_r (sampled at 1 ms over 2 s; the AVR restores the voltage
    // within ~0.3 s, so a reduction of the voltage alone would not last)
    let mut last_over = 0.0;
    let mut trace = Vec::new();
    for k in 1..=2000 {
        r.to(60.0 + k as f64 * 1e-3, 1e-3);
        let o = r.out();
        if o.genset[0].p_w > 1.05 * p_r {
            last_over = r.t - 60.0;
        }
        if k % 50 == 0 {
            trace.push((r.t - 60.0, o.genset[0].p_w / p_r, o.bus_u_pu, o.genset[0].omega_pu));
        }
    }
    eprintln!("PMS load reduction: {:.0} kW at the trip (U {:.3}); above 1.05 P_r until {:.3} s after it", p_first / 1e3, at_trip.bus_u_pu, last_over);
    eprintln!("(t, P/P_r, U, f) after the trip: {trace:.3?}");
    // not before the PMS knows of the trip (pms.T_detect = 0.1 s), and the drives then need
    // only the slip change: < 0.2 s in all
    let t_detect = Params::default().pms.t_detect_s;
    assert!(last_over >= t_detect - 1e-3, "reduced before the PMS could know: {last_over} s");
    assert!(last_over <= 0.2, "load reduction took {last_over} s");
    r.to(120.0, 0.5);
    let o = r.out();
    assert!(!o.blackout && o.genset[0].online && !o.genset[0].tripped);
    assert_eq!((o.protection.n_trips, o.protection.first_code), (1, 210));
    // held at the limit: between the hold level (P_limit − band) and P_limit, in steady state
    assert!(o.genset[0].p_w <= p_r * (1.0 + 1e-6) && o.genset[0].p_w >= 0.95 * p_r, "{}", o.genset[0].p_w);
    assert!(o.pms.limiting && o.pms.n_online == 1);
    assert!((o.pms.available_w - p_r).abs() < 1e-6);
    assert!(o.quality.f_min_hz > 45.0 && o.quality.within_limits, "{:?}", o.quality);
    assert!(r.events.iter().any(|e| matches!(e.kind, EventKind::LimitOn { .. })));
}

#[test]
fn blocked_thruster_start_goes_ahead_when_the_standby_set_connects() {
    // One set, full telegraph: the PMS holds the propulsion at the set's rating, so a
    // 486 kW thruster (K_TR 0.15) start at 60 s lacks spare power; the standby set 2 is
    // started and connects 30 s later (pms.start_delay), with both communication steps.
    for dt in [0.5, 0.01] {
        let params = Params { plant: PlantParams { k_tr: 0.15, ..PlantParams::default() }, ..Params::default() };
        let mut r = Run::new(params, Inputs { n_online: 1, ..cruise_inputs(1.0) });
        r.to(60.0, dt);
        r.plant.inputs.thr_gamma_set[0] = 1.0;
        r.plant.inputs.thr_pitch_set[0] = 1.0;
        r.to(89.0, dt);
        let o = r.out();
        assert!(o.thr[0].start_blocked && o.pms.thruster_blocked && o.pms.standby_starting);
        assert_eq!(o.thr[0].gamma, 0.0, "held at 0 while blocked");
        assert!(o.pms.spare_w < 0.1 * 1950e3, "spare {}", o.pms.spare_w);
        let need = 1.1 * r.plant.thruster(0).unwrap().power_rated_w;
        let blocked: Vec<_> = r.events.iter().filter(|e| matches!(e.kind, EventKind::StartBlocked { h: 0, .. })).collect();
        assert_eq!(blocked.len(), 1, "logged once");
        assert_eq!(blocked[0].t, 60.0);
        if let EventKind::StartBlocked { need_w, .. } = blocked[0].kind {
            assert!((need_w - need).abs() < 1e-6);
        }
        r.to(94.0, dt);
        // soft starter: 1/8 per second from the connection at 90 s
        let g94 = r.out().thr[0].gamma;
        assert!((g94 - 4.0 / 8.0).abs() < 0.01, "gamma at 94 s {g94} (dt {dt})");
        r.to(100.0, dt);
        let o = r.out();
        let conn: Vec<f64> = r.events.iter().filter_map(|e| matches!(e.kind, EventKind::Connected { k: 1 }).then_some(e.t)).collect();
        assert_eq!(conn.len(), 1);
        assert!((conn[0] - 90.0).abs() < 1e-6, "connected at {} (dt {dt})", conn[0]);
        assert!(r.events.iter().any(|e| e.kind == EventKind::StartReleased { h: 0 } && (e.t - conn[0]).abs() < 1e-9));
        assert!(o.genset[1].online && o.pms.n_online == 2 && !o.thr[0].start_blocked);
        assert!(o.thr[0].gamma > 0.99, "gamma {}", o.thr[0].gamma);
        assert_eq!(o.protection.n_trips, 0);
    }
}

#[test]
fn a_connecting_set_is_averaged_in_at_no_load() {
    // One set carrying the hotel load plus two drives, then n_online 1 -> 2: the two sets'
    // engine torque equals the one set's (rack halves: the incoming set's no-load rack is 0),
    // and the speed is continuous.
    let mut r = Run::new(Params::default(), Inputs { n_online: 1, ..cruise_inputs(0.5) });
    r.to(100.0, 0.5);
    let (xi1, w1) = (r.y[layout::GEN + 1], r.y[layout::GEN]);
    let (p1, u1) = (r.out().genset[0].p_w, r.out().bus_u_pu);
    let mut inputs = r.plant.inputs;
    inputs.n_online = 2;
    r.plant.set_inputs(inputs, r.t, &mut r.y);
    assert!((2.0 * r.y[layout::GEN + 1] - xi1).abs() < 1e-12);
    assert_eq!(r.y[layout::GEN], w1);
    // the loads are admittances: two sets deliver the one set's power at the new voltage
    // (the averaged E'_q moves it slightly)
    let o = r.out();
    let u_ratio2 = (o.bus_u_pu / u1).powi(2);
    assert!((2.0 * o.genset[0].p_w - p1 * u_ratio2).abs() < 1e-9 * p1, "{} vs {}", o.genset[0].p_w, p1);
    assert!((o.bus_u_pu - u1).abs() < 0.01);
    assert!(r.plant.take_events().records().iter().any(|e| e.kind == EventKind::Connected { k: 1 }));
}

#[test]
fn under_voltage_trip_at_exactly_its_delay() {
    // One unloaded set; at t = 5 s a 3 pu inductive hotel load (6.75 Mvar) is switched in:
    // U drops at once to 1/(1 + 0.25·3) = 0.571 and the exciter at its ceiling can only
    // bring it to 0.714 (closed form in the test's comment), below 0.80: the under-voltage
    // element picks up at 5 s and operates at 7 s; one set was on the bus: blackout.
    let params = Params { plant: PlantParams { p_hotel_w: 0.0, q_hotel_var: 3.0 * 2250e3, ..PlantParams::default() }, ..Params::default() };
    let mut r = Run::new(params, Inputs { n_online: 1, hotel_scale: 0.0, ..Inputs::default() });
    r.to(5.0, 0.5);
    r.plant.inputs.hotel_scale = 1.0;
    r.to(5.001, 0.001);
    let u0 = r.out().bus_u_pu;
    assert!((u0 - 1.0 / 1.75).abs() < 0.01, "{u0}");
    r.to(10.0, 0.5);
    assert_eq!(r.trip_times(107).len(), 1, "{:?}", r.events);
    // located to the solver's bracket, 1e-9 |t| + 1e-12
    assert!((r.trip_times(107)[0] - 7.0).abs() < 1e-8, "{:?}", r.trip_times(107));
    let o = r.out();
    assert!(o.blackout && o.protection.first_code == 107 && (o.protection.first_time - 7.0).abs() < 1e-8);
    assert!(o.quality.u_min_pu < 0.58 && !o.quality.within_limits);
}

#[test]
fn converter_over_current_trip_disables_the_drive() {
    // With the converter element set at 1.0 I_r, the drives' own current limit (1.2) is
    // above it during a full-ahead run-up: both converters trip 1 s after the current
    // passes 1.0, and their motors lose torque; the bus stays up.
    let params = Params { protection: protection::Params { conv_i_pu: 1.0, ..protection::Params::default() }, ..Params::default() };
    let mut r = Run::new(params, cruise_inputs(1.0));
    r.to(60.0, 0.5);
    let o = r.out();
    let t1 = r.trip_times(1111);
    let t2 = r.trip_times(1211);
    assert_eq!((t1.len(), t2.len()), (1, 1), "{:?}", r.events);
    assert!((t1[0] - t2[0]).abs() < 1e-9, "identical drives trip together");
    assert!(o.prop[0].tripped && o.prop[1].tripped && !o.blackout);
    assert_eq!((o.prop[0].gamma_pu, o.prop[0].m_pu), (0.0, 0.0));
    assert!(o.quality.i_conv_max_pu >= 1.0);
}

#[test]
fn discrete_state_round_trip_after_trips() {
    let mut r = loaded_then_trip(false, 0.5);
    r.to(65.0, 0.5);
    let d = r.plant.discrete();
    let mut other = Plant::new(Params::default()).unwrap();
    other.set_discrete(&d).unwrap();
    assert_eq!(other.discrete(), d);
    assert_eq!(other.sw, r.plant.sw);
    assert_eq!(other.quality, r.plant.quality);
    assert_eq!(other.energy, r.plant.energy);
    let mut bad = d;
    bad[N_THR + crate::model::maneuver::N_DISCRETE + 3 * MAX_SETS + N_PROP + 2 * N_SET_ELEMENTS + 2 * N_PROP] = 0.5;
    assert!(other.set_discrete(&bad).is_err(), "a fractional trip count is refused");
}

#[test]
fn a_tandem_drive_with_one_motor_off_turns_one_shaft_carried_by_the_other() {
    // KVLCC2 (docs/mmg.md §3, tandem.rs): drive 1 at α_set = 1, drive 2 off. The shaft is one
    // rigid body: both speed states stay equal bit for bit, the idle motor's inverter is
    // blocked (no torque, no current) and the running motor carries the whole propeller.
    let mut plant = Plant::new(crate::model::ship::vessel::kvlcc2()).unwrap();
    plant.inputs.alpha_set = [1.0, 0.0];
    let mut y = plant.initial_state().unwrap();
    assert_eq!(y[layout::OMEGA_M], 1.0);
    assert_eq!(y[layout::OMEGA_M + 1], 1.0);
    let mut t = 0.0;
    run(&mut plant, &mut y, &mut t, 30.0, 1.0);
    assert_eq!(y[layout::OMEGA_M].to_bits(), y[layout::OMEGA_M + 1].to_bits());
    let e = plant.evaluate(&y);
    let (run_, idle) = (&e.out.prop[0], &e.out.prop[1]);
    assert_eq!((idle.m_pu, idle.i_pu, idle.gamma_pu), (0.0, 0.0, 0.0), "{idle:?}");
    // quasi-steady shaft: the one motor's torque is both shares of the propeller's
    let imbalance = e.dy[layout::OMEGA_M] / crate::model::electrical::motor::n_m(&plant.params.prop_motor, plant.bases());
    assert!(imbalance.abs() < 1e-3, "{imbalance}");
    assert!((run_.m_pu - 2.0 * run_.m_prop_pu).abs() < 0.01 * run_.m_pu, "{run_:?}");
    // the idle converter tracks the rotor: drive 2 commanded again picks the shaft up
    // motoring, without a braking surge
    assert!((idle.alpha_pu - (1.0 - plant.params.prop_motor.s_r) * idle.omega_pu).abs() < 1e-3, "{idle:?}");
    let mut u = plant.inputs;
    u.alpha_set = [1.0, 1.0];
    plant.set_inputs(u, t, &mut y);
    let e = plant.evaluate(&y);
    assert!(e.out.prop[1].m_pu >= 0.0 && e.out.prop[1].i_pu < 0.5, "{:?}", e.out.prop[1]);
    run(&mut plant, &mut y, &mut t, 60.0, 1.0);
    assert_eq!(y[layout::OMEGA_M].to_bits(), y[layout::OMEGA_M + 1].to_bits());
    let o = plant.outputs(t, &y);
    let (m1, m2) = (o.prop[0].m_pu, o.prop[1].m_pu);
    assert!(m2 > 0.0 && (m1 - m2).abs() < 0.01 * m1, "the two share the shaft again: {m1} {m2}");
}
