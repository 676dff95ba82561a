//! Tests of the stiff option's method, its W matrix and its carried state.

use super::*;
use crate::solver::{Method, Rkm, Tolerances};

/// `y' = f(t, y)` given by a closure, with optional event `g(y) = y_0 − level`.
struct Ode<F: Fn(f64, &[f64; 2], &mut [f64; 2])> {
    f: F,
    level: Option<f64>,
    hits: Vec<f64>,
}

impl<F: Fn(f64, &[f64; 2], &mut [f64; 2])> System<2> for Ode<F> {
    fn rhs(&self, t: f64, y: &[f64; 2], d: &mut [f64; 2]) -> Result<(), String> {
        (self.f)(t, y, d);
        Ok(())
    }
    fn n_events(&self) -> usize {
        usize::from(self.level.is_some())
    }
    fn events(&self, _t: f64, y: &[f64; 2], g: &mut [f64]) {
        g[0] = y[0] - self.level.unwrap_or(0.0);
    }
    fn on_event(&mut self, t: f64, _y: &mut [f64; 2], _index: usize) {
        self.hits.push(t);
    }
}

fn ode<F: Fn(f64, &[f64; 2], &mut [f64; 2])>(f: F) -> Ode<F> {
    Ode { f, level: None, hits: Vec::new() }
}

fn rosenbrock(tol: Tolerances) -> Rkm<2> {
    let mut r = Rkm::new(tol);
    r.set_method(Method::Rosenbrock);
    r
}

/// y0' = y0 cos t (non-autonomous: f_t matters), y1' = −y1²; exact exp(sin t), 1/(1+t).
fn smooth_ode() -> Ode<impl Fn(f64, &[f64; 2], &mut [f64; 2])> {
    ode(|t, y, d| {
        d[0] = y[0] * t.cos();
        d[1] = -y[1] * y[1];
    })
}

/// The error of `y` at `t` against the exact solution of [`smooth_ode`] from (1, 1).
fn smooth_error(t: f64, y: &[f64; 2]) -> f64 {
    (y[0] - t.sin().exp()).abs().max((y[1] - 1.0 / (1.0 + t)).abs())
}

/// The observed order between successive halvings of the step is 3.
fn assert_third_order(errors: &[f64; 4]) {
    for m in 1..4 {
        let order = (errors[m - 1] / errors[m]).log2();
        assert!((2.7..=3.4).contains(&order), "observed order {order} (errors {errors:?})");
    }
}

#[test]
fn third_order_convergence_with_a_kept_jacobian() {
    // The Jacobian formed at t = 0 is kept for all fixed steps: a W-method keeps its
    // order with any W.
    let sys = smooth_ode();
    let t_end = 2.0_f64;
    let mut errors = [0.0; 4];
    for (m, e) in errors.iter_mut().enumerate() {
        let mut r = rosenbrock(Tolerances::default());
        let n = 10 * (1 << m);
        let h = t_end / n as f64;
        let mut y = [1.0, 1.0];
        let (mut y1, mut err) = ([0.0; 2], [0.0; 2]);
        for k in 0..n {
            r.step_fixed(&sys, k as f64 * h, &y, h, &mut y1, &mut err).unwrap();
            y = y1;
        }
        *e = smooth_error(t_end, &y);
    }
    assert_third_order(&errors);
}

#[test]
fn factors_serve_a_window_of_steps_and_the_order_holds() {
    // Steps alternate a and 1.1a (inside LU_WINDOW): the factors of the first step serve
    // all of them (W = (h_lu/h)·J, J kept from t = 0), the order stays 3.
    let sys = smooth_ode();
    let t_end = 2.0_f64;
    let mut errors = [0.0; 4];
    for (m, e) in errors.iter_mut().enumerate() {
        let pairs = 5 * (1 << m);
        let a = t_end / (2.1 * pairs as f64);
        let (mut w, mut t, mut y, mut n_rhs) = (Work::<2>::default(), 0.0, [1.0, 1.0], 0);
        let (mut y1, mut err, mut ytmp, mut fs, mut f0) = ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
        for k in 0..2 * pairs {
            let h = if k % 2 == 0 { a } else { 1.1 * a };
            (sys.f)(t, &y, &mut f0);
            let r = step(&mut w, &sys, t, &y, &f0, h, &mut y1, &mut err, &mut ytmp, &mut fs, &mut n_rhs);
            assert_eq!(r.unwrap(), None);
            assert_eq!(w.lu_h, a, "refactored at step {k}");
            (t, y) = (t + h, y1);
        }
        *e = smooth_error(t_end, &y);
        // a step beyond the window is factored afresh
        (sys.f)(t, &y, &mut f0);
        step(&mut w, &sys, t, &y, &f0, 1.2 * a, &mut y1, &mut err, &mut ytmp, &mut fs, &mut n_rhs).unwrap();
        assert_eq!(w.lu_h, 1.2 * a);
    }
    assert_third_order(&errors);
}

#[test]
fn stiff_mode_does_not_bound_the_step() {
    // y0' = −1e4 (y0 − cos t) − sin t: y0 = cos t after the transient; the explicit
    // method's step would be held at ≈ 3.5e-4 s (28,000 steps over 10 s).
    let mut sys = ode(|t, y, d| {
        d[0] = -1e4 * (y[0] - t.cos()) - t.sin();
        d[1] = 0.0;
    });
    let mut r = rosenbrock(Tolerances { rtol: 1e-6, atol: 1e-8, h_min: 1e-12, h_max: 1.0 });
    let (mut t, mut y) = (0.0, [2.0, 0.0]);
    r.integrate(&mut sys, &mut t, &mut y, 10.0).unwrap();
    let st = r.stats();
    assert!((y[0] - 10f64.cos()).abs() < 1e-5, "y0 = {} vs {}", y[0], 10f64.cos());
    assert!(st.n_accepted < 1000, "{}", st.summary());
}

#[test]
fn events_are_located() {
    // y0' = 1 from 0: crosses 0.55 at t = 0.55; communication steps of 0.1 s.
    let mut sys = ode(|_t, _y, d| {
        d[0] = 1.0;
        d[1] = 0.0;
    });
    sys.level = Some(0.55);
    let mut r = rosenbrock(Tolerances::default());
    let (mut t, mut y) = (0.0, [0.0, 0.0]);
    for k in 1..=10 {
        r.integrate(&mut sys, &mut t, &mut y, k as f64 * 0.1).unwrap();
    }
    assert_eq!(sys.hits.len(), 1, "{:?}", sys.hits);
    assert!((sys.hits[0] - 0.55).abs() < 1e-8, "event at {}", sys.hits[0]);
    assert!((y[0] - 1.0).abs() < 1e-12);
}

#[test]
fn carried_jacobian_round_trips_and_bad_words_are_refused() {
    let mut w = Work::<2> { valid: true, age: 7, f_t: [0.5, -1.0], ..Work::default() };
    w.jac = SMatrix::from_fn(|i, j| (3 * i + j) as f64 - 2.5);
    let words = w.save();
    assert_eq!(words.len(), Work::<2>::WORDS);
    let mut back = Work::<2>::default();
    back.restore(&words).unwrap();
    assert_eq!(back, w);
    let n = Work::<2>::WORDS;
    let pattern = [(n - 4, 0.5), (n - 3, 4.0), (n - 2, 2.0), (n - 1, -1.0)];
    for (k, bad) in [(0, 0.5), (1, -1.0), (1, 2.5), (2, -0.1), (2, f64::INFINITY), (3, f64::NAN)].into_iter().chain(pattern) {
        let mut broken = words.clone();
        broken[k] = bad;
        assert!(Work::<2>::default().restore(&broken).is_err(), "word {k} = {bad}");
    }
    assert!(Work::<2>::default().restore(&words[1..]).is_err());
}

#[test]
fn tableau_is_consistent_and_stiffly_accurate() {
    assert!((B.iter().sum::<f64>() - 1.0).abs() < 1e-14);
    assert!((B_HAT.iter().sum::<f64>() - 1.0).abs() < 1e-14);
    // stiffly accurate: b_j = a_4j + γ_4j (j < 4), b_4 = γ
    for j in 0..3 {
        assert!((B[j] - (A[3][j] + G[3][j])).abs() < 1e-14, "b_{j}");
    }
    assert_eq!(B[3], GAMMA);
    // order 2 and 3 conditions of a W-method with W = J (Hairer–Wanner II, Table IV.7.1),
    // with β_ij = α_ij + γ_ij, β_i = Σ_j β_ij.
    let beta = |i: usize| (0..i).map(|j| A[i][j] + G[i][j]).sum::<f64>();
    let o2: f64 = (0..4).map(|i| B[i] * beta(i)).sum();
    assert!((o2 - (0.5 - GAMMA)).abs() < 1e-12, "order 2: {o2}");
    let o3a: f64 = (0..4).map(|i| B[i] * alpha(i) * alpha(i)).sum();
    assert!((o3a - 1.0 / 3.0).abs() < 1e-12, "order 3 (α²): {o3a}");
    let o3b: f64 = (0..4)
        .map(|i| B[i] * (0..i).map(|j| (A[i][j] + G[i][j]) * beta(j)).sum::<f64>())
        .sum();
    let want = 1.0 / 6.0 - GAMMA + GAMMA * GAMMA;
    assert!((o3b - want).abs() < 1e-12, "order 3 (ββ): {o3b} vs {want}");
}
