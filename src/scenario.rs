//! The paper's maneuver (docs/model.md, "The paper's maneuver"; Yarovenko, Chernikov,
//! Schumylo, Zaritska, "Mathematical model of transient modes of electric ships' propulsion
//! complexes with thrusters"), driven natively through the model and the solver the way a
//! co-simulation master drives the FMU: T = 0 … 40 (≈ 389 s for the default ship),
//! propulsion at α = 0.3, the bow thruster started (γ = 1, P/D = 1) and the maneuver
//! indicators armed at T = 15, one `integrate` call per communication step.
//!
//! Shared by the benchmarks (`benches/`, `scripts/bench`) and the solver tests, so both
//! measure the same run.

use crate::model::{Outputs, Params, Plant, StateVec, N_STATES};
use crate::solver::{Rkm, Stats, Tolerances};

/// Relative time at which the thruster starts and the indicators are armed.
pub const T_MANEUVER: f64 = 15.0;
/// Relative end time of the run.
pub const T_END: f64 = 40.0;

/// What one run gives.
#[derive(Clone, Debug)]
pub struct Run {
    /// Simulated time (s).
    pub t_end_s: f64,
    /// The solver's counters over the run.
    pub stats: Stats,
    /// The outputs at the end (track, heading, the tracked electrical extremes).
    pub out: Outputs,
}

/// Runs the maneuver with thruster coefficient `k_tr`, tolerances `tol`, the solver set up
/// by `setup` (method, step cap) and communication step `dt_s` (s, > 0).
pub fn paper_maneuver(k_tr: f64, tol: Tolerances, dt_s: f64, setup: impl Fn(&mut Rkm<N_STATES>)) -> Result<Run, String> {
    paper_maneuver_observed(k_tr, tol, dt_s, setup, |_, _, _, _| {})
}

/// [`paper_maneuver`] calling `observe(t, plant, y, solver)` after every communication step.
pub fn paper_maneuver_observed(
    k_tr: f64,
    tol: Tolerances,
    dt_s: f64,
    setup: impl Fn(&mut Rkm<N_STATES>),
    observe: impl FnMut(f64, &Plant, &StateVec, &Rkm<N_STATES>),
) -> Result<Run, String> {
    let mut params = Params::default();
    params.plant.k_tr = k_tr;
    run(params, tol, dt_s, setup, observe)
}

/// [`paper_maneuver`] with the electrical extremes only sampled (at the accepted steps,
/// located events and communication points), not located between the samples
/// (`quality.locate` false, docs/model.md §16b): for comparison with the located ones.
pub fn paper_maneuver_sampled(k_tr: f64, tol: Tolerances, dt_s: f64, setup: impl Fn(&mut Rkm<N_STATES>)) -> Result<Run, String> {
    let mut params = Params::default();
    params.plant.k_tr = k_tr;
    params.quality.locate = false;
    run(params, tol, dt_s, setup, |_, _, _, _| {})
}

/// The maneuver with the plant's parameters `params`.
fn run(
    params: Params,
    tol: Tolerances,
    dt_s: f64,
    setup: impl Fn(&mut Rkm<N_STATES>),
    mut observe: impl FnMut(f64, &Plant, &StateVec, &Rkm<N_STATES>),
) -> Result<Run, String> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(format!("communication step {dt_s} s must be finite and > 0"));
    }
    let mut plant = Plant::new(params).map_err(|e| e.to_string())?;
    let mut y = plant.initial_state().map_err(|e| e.to_string())?;
    let tb = plant.bases().time();
    let mut rkm = Rkm::new(tol);
    setup(&mut rkm);
    plant.inputs.alpha_set = [0.3, 0.3];
    let (t_man, t_end) = (T_MANEUVER * tb, T_END * tb);
    let mut t = 0.0;
    let mut n: u64 = 0;
    while t < t_end {
        if t >= t_man - 1e-9 && !plant.inputs.maneuver_start {
            // As the FMI layer does at a communication point: the inputs and their discrete
            // consequences (the start interlock's decision) at once, at t.
            let mut inputs = plant.inputs;
            inputs.thr_gamma_set[0] = 1.0;
            inputs.thr_pitch_set[0] = 1.0;
            inputs.maneuver_start = true;
            plant.set_inputs(inputs, t, &mut y);
        }
        n += 1;
        let te = (n as f64 * dt_s).min(t_end);
        rkm.integrate(&mut plant, &mut t, &mut y, te).map_err(|e| e.to_string())?;
        observe(t, &plant, &y, &rkm);
    }
    Ok(Run { t_end_s: t, stats: rkm.stats(), out: plant.outputs(t, &y) })
}
