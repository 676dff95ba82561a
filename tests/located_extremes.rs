//! The electrical extremes located between samples (docs/model.md §16b) converge where the
//! sampled ones do not: on the paper's maneuver, RKM runs with other communication steps or
//! another step cap take their samples at other instants; the sampled extremes move with the
//! samples (a peak between two samples is read low by ≈ ½|x''|Δ²), the located ones much less.

use electric_ship::scenario::{paper_maneuver, paper_maneuver_sampled, Run};
use electric_ship::solver::Tolerances;

/// Every electrical extreme the FMU reports: the quality of supply since the start (§15) and
/// the extremes since `maneuver.start` (§16b); the stern thruster (absent) left out.
fn figures(run: &Run) -> Vec<(&'static str, f64)> {
    let (q, x) = (&run.out.quality, &run.out.extremes);
    vec![
        ("quality.f_min", q.f_min_hz),
        ("quality.f_max", q.f_max_hz),
        ("quality.U_min_pu", q.u_min_pu),
        ("quality.U_max_pu", q.u_max_pu),
        ("quality.I_max_pu", q.i_ratio_max),
        ("quality.rack_max_pu", q.rack_max),
        ("quality.P_max_pu", q.p_max_pu),
        ("quality.I_conv_max_pu", q.i_conv_max_pu),
        ("propulsion[1].I_max_pu", x.prop_i_max_pu[0]),
        ("propulsion[2].I_max_pu", x.prop_i_max_pu[1]),
        ("propulsion[1].M_max_pu", x.prop_m_max_pu[0]),
        ("propulsion[2].M_max_pu", x.prop_m_max_pu[1]),
        ("bowThruster.I_max_pu", x.thr_i_max_pu[0]),
        ("bowThruster.M_max_pu", x.thr_m_max_pu[0]),
        ("genset[1].I_max_pu", x.gen_i_max_pu[0]),
        ("genset[2].I_max_pu", x.gen_i_max_pu[1]),
        ("genset[1].P_max", x.gen_p_max_w[0]),
        ("genset[2].P_max", x.gen_p_max_w[1]),
        ("bus.U_min_pu", x.u_min_pu),
        ("bus.U_max_pu", x.u_max_pu),
        ("bus.f_min_pu", x.f_min_pu),
        ("bus.f_max_pu", x.f_max_pu),
    ]
}

/// Largest relative difference over the figures of two runs, printing each.
fn spread(label: &str, a: &Run, b: &Run) -> f64 {
    let mut worst = 0.0f64;
    for ((name, x), (_, y)) in figures(a).into_iter().zip(figures(b)) {
        let rel = (x - y).abs() / x.abs().max(1e-300);
        println!("  {label} {name}: {x:.9e} vs {y:.9e}, relative {rel:.2e}");
        worst = worst.max(rel);
    }
    worst
}

/// RKM at the default tolerance (rtol 1e−6): 0.1 s against ≈ 1 s communication steps, and
/// the default step cap (h_max 1 s: the step is held by stability, ≈ 0.03 s) against h_max
/// 0.02 s. For each pair, the largest relative difference over all the electrical extremes,
/// sampled and located; the located must agree better, by a factor 3 at least. The "1 s" step
/// is 146.1 s / 146 = 1.000685 s: the scenario arms the maneuver at the first communication
/// point at or after T = 15 (146.06 s), which is 146.1 s on the 0.1 s grid and on this one (on
/// a 1 s grid it would be 147 s: another run, whose extremes differ by up to 1.05e−3).
const RTOL: f64 = 1e-9;
#[test]
fn located_extremes_agree_better_across_communication_steps_and_step_caps() {
    let tol = Tolerances { rtol: RTOL, atol: RTOL / 100.0, ..Tolerances::default() };
    let capped = Tolerances { h_max: 0.005, ..tol };
    let dt_long = 146.1 / 146.0;
    let sampled = |tol: Tolerances, dt: f64| paper_maneuver_sampled(0.15, tol, dt, |_| {}).unwrap();
    let located = |tol: Tolerances, dt: f64| paper_maneuver(0.15, tol, dt, |_| {}).unwrap();
    let pairs = [("0.1 s vs 1.0007 s communication step", (tol, 0.1), (tol, dt_long)), ("h_max 1 s vs 0.005 s", (tol, 0.1), (capped, 0.1))];
    let mut found = Vec::new();
    for (what, (ta, da), (tb, db)) in pairs {
        let (sa, sb) = (sampled(ta, da), sampled(tb, db));
        assert_eq!(sa.out.extremes.t_start, sb.out.extremes.t_start, "{what}: the same maneuver");
        println!("{what}, sampled:");
        let s = spread("sampled", &sa, &sb);
        println!("{what}, located:");
        let l = spread("located", &located(ta, da), &located(tb, db));
        println!("{what}: largest relative difference sampled {s:.2e}, located {l:.2e}");
        found.push((what, s, l));
    }
    for (what, s, l) in found {
        assert!(l * 3.0 < s, "{what}: located {l:e} does not agree better than sampled {s:e}");
    }
}
