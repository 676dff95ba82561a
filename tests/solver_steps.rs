//! Step counts of the solver on the paper's maneuver (not timings: counts are repeatable).

use electric_ship::scenario::paper_maneuver;
use electric_ship::solver::{Method, Tolerances};

/// The PI step control (solver.pi_control) keeps the rejected share low where the motors'
/// slip mode holds the step at Merson's stability limit: measured 17 % of the step attempts
/// rejected with the I law, 0.1 % with PI (docs/performance.md; before the AVR's
/// back-calculation anti-windup 29 % and 16 %).
#[test]
fn rkm_rejected_share_on_the_paper_maneuver() {
    let share = |pi: bool| {
        let run = paper_maneuver(0.15, Tolerances::default(), 0.1, |r| r.set_pi_control(pi)).unwrap();
        assert!((run.t_end_s - 389.4).abs() < 0.1, "simulated {} s", run.t_end_s);
        let st = run.stats;
        (st.n_rejected as f64 / (st.n_accepted + st.n_rejected) as f64, st)
    };
    let (i_law, st_i) = share(false);
    let (pi, st_pi) = share(true);
    assert!(i_law > 0.1, "I law: rejected share {i_law:.3}: {}", st_i.summary());
    assert!(pi < 0.01, "PI: rejected share {pi:.4}: {}", st_pi.summary());
    assert!(st_pi.n_rhs < st_i.n_rhs, "PI {} vs I {}", st_pi.summary(), st_i.summary());
}

/// The figures compared between the methods: the track, the heading and the electrical
/// extremes the FMU tracks at every accepted step and located event.
fn figures(run: &electric_ship::scenario::Run) -> [(&'static str, f64); 9] {
    let o = &run.out;
    let q = &o.quality;
    [
        ("x_m", o.x_m),
        ("y_m", o.y_m),
        ("psi", o.psi),
        ("f_min_hz", q.f_min_hz),
        ("u_min_pu", q.u_min_pu),
        ("u_max_pu", q.u_max_pu),
        ("i_ratio_max", q.i_ratio_max),
        ("p_max_pu", q.p_max_pu),
        ("i_conv_max_pu", q.i_conv_max_pu),
    ]
}

/// The stiff option (rtol 1e-6) against RKM at tight tolerance (rtol 1e-9, atol 1e-11; RKM
/// completes it since the AVR's back-calculation anti-windup, docs/performance.md), both with
/// its default step control (RKM: PI, ROS34PW2: the I law): goal 1e-4 relative on the track,
/// the heading and the electrical extremes, the same events located. Measured: track and
/// heading ≤ 6.6e-9, the electrical extremes ≤ 6.7e-6 (located between samples,
/// docs/model.md §16b.1; 7.0e-5 while they were only sampled at accepted steps and located
/// events, before the LU window of docs/performance.md §5.1).
#[test]
fn rosenbrock_against_rkm_on_the_paper_maneuver() {
    let tight = Tolerances { rtol: 1e-9, atol: 1e-11, ..Tolerances::default() };
    let reference = paper_maneuver(0.15, tight, 0.1, |_| {}).unwrap();
    let ros = paper_maneuver(0.15, Tolerances::default(), 0.1, |r| r.set_method(Method::Rosenbrock)).unwrap();
    println!("RKM rtol 1e-9: {}\nROS34PW2 rtol 1e-6: {}", reference.stats.summary(), ros.stats.summary());
    for ((name, a), (_, b)) in figures(&reference).into_iter().zip(figures(&ros)) {
        let rel = (a - b).abs() / a.abs().max(1e-300);
        println!("{name}: RKM {a:.9e}, ROS34PW2 {b:.9e}, relative {rel:.2e}");
        assert!(rel < 1e-4, "{name}: RKM {a}, ROS34PW2 {b}, relative {rel:e} ≥ 1e-4");
    }
    assert_eq!(reference.stats.n_events, ros.stats.n_events);
    assert!(ros.stats.n_accepted * 2 < reference.stats.n_accepted, "{}", ros.stats.summary());
}

/// The track does not depend on the step sequence: RKM at rtol 1e-9 with the I law and with
/// PI control (different steps: 11,964 and 12,800 accepted) ends at the same x, y, ψ to 1e-6
/// relative (measured ≤ 2.3e-12). Before the AVR's back-calculation anti-windup and the located
/// pitch interlock (docs/performance.md) RKM stalled at this tolerance, and with the AVR
/// fixed alone the two runs' x differed by 1.7e-4.
#[test]
fn track_does_not_depend_on_the_step_sequence() {
    let tight = Tolerances { rtol: 1e-9, atol: 1e-11, ..Tolerances::default() };
    let i_law = paper_maneuver(0.15, tight, 0.1, |r| r.set_pi_control(false)).unwrap();
    let pi = paper_maneuver(0.15, tight, 0.1, |r| r.set_pi_control(true)).unwrap();
    assert_ne!(i_law.stats.n_accepted, pi.stats.n_accepted, "the step sequences should differ");
    for ((name, a), (_, b)) in figures(&i_law).into_iter().zip(figures(&pi)).take(3) {
        let rel = (a - b).abs() / a.abs();
        println!("{name}: I law {a:.12e}, PI {b:.12e}, relative {rel:.2e}");
        assert!(rel < 1e-6, "{name}: I law {a}, PI {b}, relative {rel:e}");
    }
}
