//! A damped Newton method for an equilibrium `f(t, y) = 0` of a [`System`] on a chosen subset of
//! its components (the steady-state initialisation, docs/model.md §16c).
//!
//! The unknowns are the components `j` with `unknown[j]`; the equations are the same
//! components of the right-hand side (a state that is held keeps its value and its derivative
//! is not asked to vanish: a trajectory coordinate of a moving ship, an absent unit). The
//! Jacobian is the solver's own forward difference ([`fdjac`](super::fdjac), N right-hand
//! sides), reduced to the unknowns and factorised by nalgebra's dense LU with partial
//! pivoting. Each Newton step is damped by halving (Armijo's test on the Euclidean norm of the
//! unknowns' residual, at most [`MAX_HALVINGS`] times); the iteration stops when the largest
//! residual `max_j |f_j|` is at most `tol`. Where the Newton method finds no direction from the
//! start (a limiter saturated there zeroes a row of the Jacobian), pseudo-transient
//! continuation ([`continuation`]) takes over from the same start.

#![allow(clippy::needless_range_loop)] // component indices, as the formulas write them

use super::System;

/// Most halvings of one Newton step before the iteration is given up.
pub const MAX_HALVINGS: usize = 30;

/// The settings of one solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Convergence: the largest residual `|f_j|` of the unknowns (units of `dy/dt`).
    pub tol: f64,
    /// Most Newton iterations (Jacobians).
    pub max_iter: usize,
}

/// What a converged solve did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Report {
    /// Newton iterations (Jacobians formed and factorised).
    pub iterations: usize,
    /// The largest residual `max_j |f_j|` of the unknowns at the start and at the solution.
    pub residual_start: f64,
    pub residual: f64,
    /// The unknown with the largest residual at the start.
    pub worst_start: usize,
    /// Right-hand-side evaluations.
    pub n_rhs: u64,
    /// The damped Newton method failed from the start and [`continuation`] found the root.
    pub continuation: bool,
}

/// Why a solve failed; `at` is the iterate where it stopped (the caller may diagnose it).
#[derive(Clone, Debug, PartialEq)]
pub enum Failure {
    /// The right-hand side returned an error.
    Rhs(String),
    /// The reduced Jacobian is singular at iteration `iteration`.
    Singular { iteration: usize },
    /// No damped step decreased the residual (a local minimum of |f| that is not a root:
    /// no equilibrium near the start).
    NoDecrease { iteration: usize, residual: f64, worst: usize },
    /// Not converged in `max_iter` iterations.
    NotConverged { residual: f64, worst: usize },
    /// A residual is not a number.
    NotFinite { component: usize },
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::Rhs(m) => write!(f, "the right-hand side failed: {m}"),
            Failure::Singular { iteration } => write!(f, "singular Jacobian at Newton iteration {iteration}"),
            Failure::NoDecrease { iteration, residual, worst } => write!(
                f,
                "no damped Newton step decreases the residual at iteration {iteration} (largest residual {residual:.3e} in state {worst}): no equilibrium near the start"
            ),
            Failure::NotConverged { residual, worst } => {
                write!(f, "not converged (largest residual {residual:.3e} in state {worst})")
            }
            Failure::NotFinite { component } => write!(f, "the residual of state {component} is not a number"),
        }
    }
}

/// The largest residual of the unknowns and where it is; `Err` for a NaN.
fn max_residual<const N: usize>(f: &[f64; N], unknown: &[bool; N]) -> Result<(f64, usize), Failure> {
    let mut worst = (0.0, 0);
    for j in (0..N).filter(|&j| unknown[j]) {
        if !f[j].is_finite() {
            return Err(Failure::NotFinite { component: j });
        }
        if f[j].abs() > worst.0 {
            worst = (f[j].abs(), j);
        }
    }
    Ok(worst)
}

/// Euclidean norm of the unknowns' residual.
fn norm<const N: usize>(f: &[f64; N], unknown: &[bool; N]) -> f64 {
    (0..N).filter(|&j| unknown[j]).map(|j| f[j] * f[j]).sum::<f64>().sqrt()
}

/// The start of both methods: the unknowns' indices, `f(t, y)` and the report with its first
/// residual (one right-hand side).
fn start<S: System<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    unknown: &[bool; N],
) -> Result<(Vec<usize>, [f64; N], Report), Failure> {
    let idx: Vec<usize> = (0..N).filter(|&j| unknown[j]).collect();
    let mut f = [0.0; N];
    sys.rhs(t, y, &mut f).map_err(Failure::Rhs)?;
    let (r0, w0) = max_residual(&f, unknown)?;
    let rep = Report { residual_start: r0, worst_start: w0, residual: r0, n_rhs: 1, ..Report::default() };
    Ok((idx, f, rep))
}

/// The step `Δ` of both methods on the unknowns `idx`: `(shift·I − J) Δ = f`, with `J` the
/// forward-difference Jacobian at `(t, y)` (`f = f(t, y)`; `jac` its storage) — the Newton
/// step for `shift` = 0, the continuation's for `shift` = 1/δ. `iteration` names a singular
/// matrix.
#[allow(clippy::too_many_arguments)]
fn reduced_step<S: System<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    f: &[f64; N],
    idx: &[usize],
    shift: f64,
    jac: &mut [[f64; N]; N],
    rep: &mut Report,
) -> Result<nalgebra::DVector<f64>, Failure> {
    super::fdjac::columns_fd(sys, t, y, f, jac, &mut rep.n_rhs).map_err(Failure::Rhs)?;
    let m = idx.len();
    let a = nalgebra::DMatrix::from_fn(m, m, |r, c| if r == c { shift } else { 0.0 } - jac[idx[r]][idx[c]]);
    let b = nalgebra::DVector::from_fn(m, |r, _| f[idx[r]]);
    a.lu().solve(&b).ok_or(Failure::Singular { iteration: rep.iterations })
}

/// Solves `f_j(t, y) = 0` for the components `j` with `unknown[j]`, starting from `y` (the
/// others are held): the damped Newton method ([`newton`]); where it fails from this start
/// (a limiter saturated at the start leaves a row of the Jacobian zero: no useful direction),
/// pseudo-transient continuation from the same start ([`continuation`]). On success `y` is
/// the solution; on failure `y` is the last iterate of the continuation and the error is the
/// Newton's. A start that already satisfies `tol` is returned unchanged, bit for bit.
pub fn solve<S: System<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &mut [f64; N],
    unknown: &[bool; N],
    s: &Settings,
) -> Result<Report, Failure> {
    let y0 = *y;
    match newton(sys, t, y, unknown, s) {
        Ok(r) => Ok(r),
        Err(Failure::Rhs(m)) => Err(Failure::Rhs(m)),
        Err(e) => {
            *y = y0;
            let r = continuation(sys, t, y, unknown, s).map_err(|_| e)?;
            Ok(Report { continuation: true, ..r })
        }
    }
}

/// First pseudo-time step of [`continuation`] (in the time unit of `f`).
pub const PTC_DT0: f64 = 1e-2;
/// Most steps of [`continuation`].
pub const PTC_MAX_STEPS: usize = 400;

/// Pseudo-transient continuation (Kelley and Keyes, "Convergence analysis of pseudo-transient
/// continuation", SIAM J. Numer. Anal. 35 (1998) 508–523): Newton steps on
/// `(y − y_k)/δ_k = f(y)`, `(I/δ_k − J) Δ = f(y_k)` with the forward-difference Jacobian, the
/// pseudo-time step grown by the residual's decrease (switched evolution relaxation,
/// `δ_{k+1} = δ_k ‖f_k‖/‖f_{k+1}‖`, at most ×10 per step), so that far from the root it
/// follows the system's own stable dynamics and near it becomes the Newton method. Stops at
/// `tol` as [`newton`]; its steps count as iterations.
pub fn continuation<S: System<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &mut [f64; N],
    unknown: &[bool; N],
    s: &Settings,
) -> Result<Report, Failure> {
    let (idx, mut f, mut rep) = start(sys, t, y, unknown)?;
    let mut jac = Box::new([[0.0; N]; N]);
    let mut dt = PTC_DT0;
    let mut n_old = norm(&f, unknown);
    while rep.residual > s.tol {
        if rep.iterations == PTC_MAX_STEPS {
            let (residual, worst) = max_residual(&f, unknown)?;
            return Err(Failure::NotConverged { residual, worst });
        }
        rep.iterations += 1;
        let dy = reduced_step(sys, t, y, &f, &idx, 1.0 / dt, &mut jac, &mut rep)?;
        for (r, &j) in idx.iter().enumerate() {
            y[j] += dy[r];
        }
        rep.n_rhs += 1;
        sys.rhs(t, y, &mut f).map_err(Failure::Rhs)?;
        rep.residual = max_residual(&f, unknown)?.0;
        let n_new = norm(&f, unknown);
        dt *= (n_old / n_new).min(10.0);
        dt = dt.clamp(PTC_DT0 * 1e-3, 1e15);
        n_old = n_new;
    }
    Ok(rep)
}

/// The damped Newton method of [`solve`]: halving steps (Armijo's test on the Euclidean norm).
pub fn newton<S: System<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &mut [f64; N],
    unknown: &[bool; N],
    s: &Settings,
) -> Result<Report, Failure> {
    let (idx, mut f, mut rep) = start(sys, t, y, unknown)?;
    let rhs = |y: &[f64; N], f: &mut [f64; N], n: &mut u64| {
        *n += 1;
        sys.rhs(t, y, f).map_err(Failure::Rhs)
    };
    let mut jac = Box::new([[0.0; N]; N]);
    let mut trial = [0.0; N];
    let mut ft = [0.0; N];
    while rep.residual > s.tol {
        if rep.iterations == s.max_iter {
            let (residual, worst) = max_residual(&f, unknown)?;
            return Err(Failure::NotConverged { residual, worst });
        }
        rep.iterations += 1;
        // J Δ = −f as (0·I − J) Δ = f: the same pivots and, negation being exact, the same Δ
        let dy = reduced_step(sys, t, y, &f, &idx, 0.0, &mut jac, &mut rep)?;
        let n0 = norm(&f, unknown);
        let mut lambda = 1.0;
        let mut halvings = 0;
        loop {
            trial.copy_from_slice(y);
            for (r, &j) in idx.iter().enumerate() {
                trial[j] = y[j] + lambda * dy[r];
            }
            rhs(&trial, &mut ft, &mut rep.n_rhs)?;
            let n1 = norm(&ft, unknown);
            if n1.is_finite() && n1 <= (1.0 - 1e-4 * lambda) * n0 {
                break;
            }
            halvings += 1;
            if halvings > MAX_HALVINGS {
                let (residual, worst) = max_residual(&f, unknown)?;
                return Err(Failure::NoDecrease { iteration: rep.iterations, residual, worst });
            }
            lambda *= 0.5;
        }
        y.copy_from_slice(&trial);
        f = ft;
        rep.residual = max_residual(&f, unknown)?.0;
    }
    Ok(rep)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x' = 1 − x² y, y' = x − y³ − c, z' = 1 (z held): a root depends on c.
    struct Two {
        c: f64,
    }

    impl System<3> for Two {
        fn rhs(&self, _t: f64, y: &[f64; 3], d: &mut [f64; 3]) -> Result<(), String> {
            d[0] = 1.0 - y[0] * y[0] * y[1];
            d[1] = y[0] - y[1].powi(3) - self.c;
            d[2] = 1.0;
            Ok(())
        }
    }

    const S: Settings = Settings { tol: 1e-12, max_iter: 30 };
    const MASK: [bool; 3] = [true, true, false];

    #[test]
    fn finds_the_root_and_holds_the_masked_state() {
        let sys = Two { c: 0.0 };
        let mut y = [3.0, 0.2, 7.5];
        let r = solve(&sys, 0.0, &mut y, &MASK, &S).expect("converges");
        let mut d = [0.0; 3];
        sys.rhs(0.0, &y, &mut d).unwrap();
        assert!(d[0].abs() <= 1e-12 && d[1].abs() <= 1e-12, "{d:?}");
        // the root of c = 0 is x = y = 1
        assert!((y[0] - 1.0).abs() < 1e-10 && (y[1] - 1.0).abs() < 1e-10, "{y:?}");
        assert_eq!(y[2], 7.5, "the held state keeps its value");
        assert!(r.iterations >= 2 && r.residual <= 1e-12 && r.residual_start > 1.0, "{r:?}");
    }

    #[test]
    fn a_start_at_the_root_is_kept_bit_for_bit() {
        let sys = Two { c: 0.0 };
        let mut y = [1.0, 1.0, 0.0];
        let r = solve(&sys, 0.0, &mut y, &MASK, &S).expect("converges");
        assert_eq!((r.iterations, y), (0, [1.0, 1.0, 0.0]));
    }

    #[test]
    fn a_saturated_start_is_solved_by_the_continuation() {
        // x' = clamp(2 − x, ±0.1), y' = x − y from x = 10: the saturated limiter gives the
        // Jacobian a zero row (Newton: singular); the continuation reaches x = y = 2
        struct Limited;
        impl System<2> for Limited {
            fn rhs(&self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) -> Result<(), String> {
                d[0] = (2.0 - y[0]).clamp(-0.1, 0.1);
                d[1] = y[0] - y[1];
                Ok(())
            }
        }
        let mut y = [10.0, 0.0];
        assert!(matches!(newton(&Limited, 0.0, &mut y.clone(), &[true, true], &S), Err(Failure::Singular { .. })));
        let r = solve(&Limited, 0.0, &mut y, &[true, true], &S).expect("continuation");
        assert!(r.continuation && r.residual <= 1e-12, "{r:?}");
        assert!((y[0] - 2.0).abs() < 1e-10 && (y[1] - 2.0).abs() < 1e-10, "{y:?}");
    }

    #[test]
    fn no_root_is_a_failure_not_a_panic() {
        // x' = 1 + x², y' = −y: x has no root
        struct NoRoot;
        impl System<2> for NoRoot {
            fn rhs(&self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) -> Result<(), String> {
                d[0] = 1.0 + y[0] * y[0];
                d[1] = -y[1];
                Ok(())
            }
        }
        let mut y = [0.5, 1.0];
        let e = solve(&NoRoot, 0.0, &mut y, &[true, true], &S).expect_err("no root");
        assert!(matches!(e, Failure::NoDecrease { worst: 0, .. } | Failure::NotConverged { worst: 0, .. }), "{e}");
        // a singular Jacobian: x' = y², y' = y² at y = 0, x free
        struct Flat;
        impl System<2> for Flat {
            fn rhs(&self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) -> Result<(), String> {
                d[0] = 1.0 + y[1] * y[1];
                d[1] = 1.0 + y[1] * y[1];
                Ok(())
            }
        }
        let e = solve(&Flat, 0.0, &mut [0.0, 0.0], &[true, true], &S).expect_err("singular");
        assert!(matches!(e, Failure::Singular { iteration: 1 }), "{e}");
    }
}
