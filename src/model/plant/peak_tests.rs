//! The plant's breaks for the located extremes (docs/model.md §16b.1): a new input at a
//! communication point and a discrete change in the discrete update end every tracked
//! signal's arc (its window keeps only the last sample), an unchanged input does not.

use super::*;
use crate::solver::{Rkm, Tolerances};

/// The windows' sample counts (the last values of each tracker's array): the extremes' 14
/// signals, then the quality tracker's 7.
fn counts(p: &Plant) -> Vec<f64> {
    let (x, q) = (p.extremes.to_array(), p.quality.to_array());
    let m_x = 2 * N_PROP + 2 * N_THR + 2 * MAX_SETS + 2;
    let m_q = 5 + N_PROP;
    x[x.len() - m_x..].iter().chain(&q[q.len() - m_q..]).copied().collect()
}

fn longest(p: &Plant) -> f64 {
    counts(p).into_iter().fold(0.0, f64::max)
}

#[test]
fn new_inputs_and_trips_break_the_arcs_and_a_repeat_does_not() {
    let mut plant = Plant::new(Params::default()).unwrap();
    let mut y = plant.initial_state().unwrap();
    let mut rkm = Rkm::new(Tolerances::default());
    let mut inputs = plant.inputs;
    (inputs.alpha_set, inputs.maneuver_start) = ([0.5, 0.5], true);
    let mut t = 0.0;
    let mut step = |plant: &mut Plant, y: &mut StateVec, inputs: Inputs, t: &mut f64, te: f64| {
        plant.set_inputs(inputs, *t, y);
        rkm.integrate(plant, t, y, te).unwrap();
    };
    step(&mut plant, &mut y, inputs, &mut t, 0.5);
    assert_eq!(longest(&plant), 2.0, "every signal has its last two samples");
    plant.set_inputs(inputs, t, &mut y);
    assert_eq!(longest(&plant), 2.0, "the same inputs again: a repeat, no break");
    inputs.alpha_set = [0.2, 0.5];
    plant.set_inputs(inputs, t, &mut y);
    assert_eq!(longest(&plant), 1.0, "a new input: every arc ends at the last sample");
    step(&mut plant, &mut y, inputs, &mut t, 1.0);
    assert_eq!(longest(&plant), 2.0);
    // a trip command seen by the discrete update itself (the input compared nowhere else)
    plant.inputs.trip_cmd[0] = true;
    plant.discrete_update(t, &mut y);
    assert!(plant.sw.tripped[0], "the set tripped");
    assert_eq!(longest(&plant), 1.0, "a trip: every arc ends there");
}
