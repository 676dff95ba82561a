use super::*;

/// Bounds that let every fit through (a test of the fits themselves).
fn open<const M: usize>() -> Bounds<M> {
    Bounds { hi: [f64::NEG_INFINITY; M], lo: [f64::INFINITY; M] }
}

/// max over [t0, t2] of |(t − t0)(t − t1)(t − t2)|, on a fine grid (the interpolation error's
/// node polynomial).
fn node_max(t: [f64; 3]) -> f64 {
    (0..=10_000)
        .map(|k| t[0] + (t[2] - t[0]) * k as f64 / 10_000.0)
        .map(|s| ((s - t[0]) * (s - t[1]) * (s - t[2])).abs())
        .fold(0.0, f64::max)
}

/// A smooth peak x(t) = a·cos(w(t − tp)) + c between non-uniform samples: the located maximum
/// is within the parabola's interpolation bound max|x'''|/6 · max|ω| of the true peak a + c,
/// the sampled one is not (it misses it by ≈ ½|x''|Δ²). The same for a minimum (−x).
#[test]
fn a_smooth_peak_between_samples_is_located_within_the_parabolas_bound() {
    let (a, w, c, tp) = (1.3, 2.0, 0.4, 0.517);
    let times = [0.0, 0.11, 0.25, 0.36, 0.44, 0.61, 0.70, 0.83, 0.97, 1.05];
    for sign in [1.0, -1.0] {
        let x = |t: f64| sign * (a * (w * (t - tp)).cos() + c);
        let mut win = Window::<1>::default();
        let (mut sampled, mut located) = (f64::NAN, f64::NAN);
        let mut triple = None;
        for (k, &t) in times.iter().enumerate() {
            let v = x(t);
            let cand = win.push(t, &[v], Some(&open()))[0];
            sampled = if sign > 0.0 { v.max(sampled) } else { v.min(sampled) };
            located = if sign > 0.0 { v.max(located).max(cand) } else { v.min(located).min(cand) };
            if cand.is_finite() {
                assert!(triple.is_none(), "one candidate only, at the peak (t = {t})");
                triple = Some([times[k - 2], times[k - 1], t]);
            }
        }
        let tr = triple.expect("the peak between 0.44 and 0.61 is fitted");
        assert!(tr[0] < tp && tp < tr[2]);
        let truth = sign * (a + c);
        let bound = a * w.powi(3) / 6.0 * node_max(tr);
        let (err_loc, err_smp) = ((located - truth).abs(), (sampled - truth).abs());
        println!("sign {sign}: true {truth}, located {located} (error {err_loc:.2e}), sampled {sampled} (error {err_smp:.2e}), bound {bound:.2e}");
        assert!(err_loc <= bound, "located {located}, error {err_loc:e} > bound {bound:e}");
        assert!(err_smp > 3.0 * bound, "the sampled value should miss the peak by more than the bound");
        assert!(err_smp > 10.0 * err_loc);
    }
}

/// A jump at an instant (a breaker opened: a second sample at the same time with another
/// value) ends the arc: no peak is invented across it, although a parabola through the last
/// sample before and the two after would rise above every sample.
#[test]
fn a_jump_invents_no_peak() {
    let mut win = Window::<1>::default();
    let mut located = 0.0f64;
    for (t, v) in [(0.0, 0.1), (1.0, 0.2), (2.0, 0.3), (2.0, 0.05), (3.0, 0.06), (4.0, 0.065)] {
        located = located.max(v).max(win.push(t, &[v], Some(&open()))[0]);
    }
    assert_eq!(located, 0.3, "the sampled maximum, nothing located");
    let naive = vertex([1.0, 2.0, 3.0], [0.2, 0.3, 0.06]).expect("the fit across the jump passes the other guards");
    assert!(naive > 0.3 + 1e-3, "across the jump a parabola would invent {naive}");
}

/// A kink (the dynamics change at a discrete event, the values continuous) with a cut there:
/// no candidate across it; without the cut the parabola would rise above the corner.
#[test]
fn a_cut_at_a_kink_invents_no_peak() {
    let run = |cut: bool| {
        let mut win = Window::<1>::default();
        let mut located = 0.0f64;
        for (t, v) in [(0.0, 0.0), (1.0, 0.1), (2.0, 0.2), (3.0, 0.0), (4.0, -0.2)] {
            located = located.max(v).max(win.push(t, &[v], Some(&open()))[0]);
            if cut && t == 2.0 {
                win.cut();
            }
        }
        located
    };
    assert_eq!(run(true), 0.2);
    assert!(run(false) > 0.2 + 1e-3, "without the cut: {}", run(false));
}

/// A non-finite (or undefined) value restarts the signal: no fit uses a sample before it.
#[test]
fn a_non_finite_value_restarts_the_arc() {
    let mut win = Window::<2>::default();
    let peak = |t: f64| 1.0 - (t - 2.4) * (t - 2.4);
    let mut got = [false; 2];
    for t in [0.0, 1.0, 2.0, 3.0, 4.0] {
        let x = [peak(t), if t == 2.0 { f64::NAN } else { peak(t) }];
        let cand = win.push(t, &x, Some(&open()));
        for i in 0..2 {
            got[i] |= cand[i].is_finite();
        }
    }
    assert_eq!(got, [true, false], "signal 0 is located, signal 1 (NaN at t = 2) is not");
}

/// The guards on the fit itself: a plateau (a clamp at its limit) is never fitted; a tiny step
/// next to a long one (Λ ≈ 25) is dropped, the same peak with fair spacing is not; a repeat at
/// the same instant is ignored; `locate` false returns nothing.
#[test]
fn the_fits_guards() {
    assert_eq!(vertex([0.0, 1.0, 2.0], [0.5, 1.0, 1.0]), None, "plateau");
    assert_eq!(vertex([0.0, 1.0, 2.0], [1.0, 1.0, 1.0]), None, "flat");
    let x = |t: f64| -(t - 0.5) * (t - 0.5);
    assert!(vertex([0.0, 1.0, 1.02], [x(0.0), x(1.0), x(1.02)]).is_none(), "ill-conditioned");
    let v = vertex([0.0, 0.7, 1.4], [x(0.0), x(0.7), x(1.4)]).expect("fair spacing");
    assert!(v.abs() < 1e-15, "a parabola is fitted exactly: {v}");
    let mut win = Window::<1>::default();
    for t in [0.0, 0.7] {
        win.push(t, &[x(t)], Some(&open()));
    }
    assert!(win.push(0.7, &[x(0.7)], Some(&open()))[0].is_nan(), "a repeat");
    assert_eq!(win.push(1.4, &[x(1.4)], Some(&open()))[0], v, "the repeat did not count as a sample");
    let mut off = Window::<1>::default();
    for t in [0.0, 0.7, 1.4] {
        assert!(off.push(t, &[x(t)], None)[0].is_nan());
    }
}

#[test]
fn round_trip_and_invalid_state() {
    let mut win = Window::<3>::default();
    win.push(0.0, &[1.0, 2.0, f64::NAN], Some(&open()));
    win.push(0.5, &[1.5, 2.5, 3.0], Some(&open()));
    let mut a = vec![0.0; Window::<3>::LEN];
    win.to_array(&mut a);
    assert_eq!(Window::<3>::from_array(&a, "test").unwrap(), win);
    let mut bad = a.clone();
    bad[2 + 6] = 3.0;
    assert!(Window::<3>::from_array(&bad, "test").is_err(), "a count of 3");
    let mut bad = a.clone();
    bad[0] = 0.5;
    assert!(Window::<3>::from_array(&bad, "test").is_err(), "count 2 with t0 ≥ t1");
    bad[0] = f64::NAN;
    assert!(Window::<3>::from_array(&bad, "test").is_err());
    assert!(Window::<3>::from_array(&a[1..], "test").is_err());
}

/// A fit is made only where it could pass the tracker's extremes: a peak below the tracked
/// maximum by more than the samples' spread is not fitted (no result changes: the vertex lies
/// within that spread), one that could pass it is; a minimum only where the minimum is tracked.
#[test]
fn fits_only_where_they_could_pass_the_extremes() {
    let x = |t: f64| 1.0 - (t - 0.9) * (t - 0.9);
    let run = |hi: f64, lo: f64| {
        let mut win = Window::<1>::default();
        let b = Bounds { hi: [hi], lo: [lo] };
        [0.0, 0.7, 1.4].map(|t| win.push(t, &[x(t)], Some(&b))[0])[2]
    };
    // samples 0.19, 0.96, 0.75: spread 0.77, vertex 1 at t = 0.9
    assert!((run(0.96, f64::INFINITY) - 1.0).abs() < 1e-12, "could pass the sampled maximum");
    assert!((run(1.5, f64::INFINITY) - 1.0).abs() < 1e-12, "within the spread of it");
    assert!(run(1.74, f64::INFINITY).is_nan(), "0.96 + 0.77 < 1.74: not fitted");
    assert!(run(f64::NAN, f64::INFINITY).is_nan(), "an untracked side");
    let y = |t: f64| -x(t);
    let mut win = Window::<1>::default();
    let b = Bounds { hi: [f64::INFINITY], lo: [-0.96] };
    let got = [0.0, 0.7, 1.4].map(|t| win.push(t, &[y(t)], Some(&b))[0])[2];
    assert!((got + 1.0).abs() < 1e-12, "a minimum: {got}");
}

#[test]
fn any_located_sees_one_candidate_among_nans() {
    let mut out = [f64::NAN; 7];
    assert!(!any_located(&out));
    for i in 0..7 {
        out = [f64::NAN; 7];
        out[i] = -0.0;
        assert!(any_located(&out), "candidate {i}");
    }
}
