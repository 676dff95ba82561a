//! The stiff option (`solver.method = 1`): the Rosenbrock-W method ROS34PW2, linearly
//! implicit, so the fast electrical and shaft modes (the motors' slip mode at ≈ −100 s⁻¹
//! on the paper's maneuver) no longer bound the step.
//!
//! Source of the method: J. Rang, L. Angermann, "New Rosenbrock W-methods of order 3 for
//! partial differential algebraic equations of index 1", BIT Numer. Math. 45 (2005)
//! 761–787, method ROS34PW2: 4 stages, order 3 with an embedded order-2 solution,
//! L-stable, stiffly accurate, and a W-method (order 3 with any approximation `W` of the
//! Jacobian), so a Jacobian may be kept over several steps. For `dy/dt = f(t, y)` and a
//! step `h` from `(t, y)`, with `J ≈ ∂f/∂y` and `f_t ≈ ∂f/∂t` at `(t, y)`:
//!
//! ```text
//! (I − hγJ) k_i = h f(t + α_i h, y + Σ_{j<i} a_ij k_j) + hJ Σ_{j<i} γ_ij k_j + h² γ_i f_t
//! y1 = y + Σ b_i k_i,   err = Σ (b_i − b̂_i) k_i,   γ_i = γ + Σ_{j<i} γ_ij
//! ```
//!
//! **The W matrix.** One LU factorisation of `I − h'γJ` serves every step `h` with `h/h'`
//! in `[1/`[`LU_WINDOW`]`, LU_WINDOW]` (1.15): a W-method keeps its order with any W, here
//! `W = (h'/h)·J`, whose stiff modes are still damped (|R(hλ)| ≤ 0.27 for hλ ≤ −27 across the
//! window, against 0.08 with W = J, from the tableau). Under the I law the step changes at
//! almost every step, so this saves most factorisations for a few more rejected steps (the
//! counts: docs/performance.md §5.1). The factors
//! are sparse, on the kept Jacobian's own pattern ([`Sparse`]), or dense with partial
//! pivoting (nalgebra, fixed size, on the stack) when the sparse factors would grow; the
//! stages in the variables of [`Transformed`] (no product with `J`); three new right-hand
//! sides per step (the first stage uses `f(t, y)`, which the caller has).
//!
//! **The Jacobian policy**, one, owned by [`Work`]: the Jacobian is the system's own
//! ([`System::jacobian`]) or a forward difference, by the column groups of the known
//! pattern or column by column ([`KnownPattern`] decides which: full at the first refresh,
//! after an event, a reset or a change of method, every 8th refresh and when a new entry
//! shows); it is kept while the steps succeed and refreshed after [`JAC_MAX_AGE`] accepted
//! steps, after every rejected step whose Jacobian was formed before it (measured: skipping
//! that refresh, or skipping it when the error ratio says the step was merely too long,
//! costs more steps than it saves), and after an event. A system whose right-hand side does
//! not depend on `t` ([`System::autonomous`], the plant) gets `f_t = 0` exactly, without the
//! forward difference in `t` (one right-hand side per refresh). The W matrix's symbolic
//! analysis (elimination order, fill, operation lists) is made on the known pattern when it
//! covers the new Jacobian ([`Sparse::rebuild_within`]), so it is redone only when the
//! pattern grows, and a refresh refills the values only; it is a function of the carried
//! Jacobian and pattern, so a restored state factors the same. Measured and not kept:
//! Schubert's sparse secant update of the kept Jacobian in place of the refresh after a
//! rejected step (more steps and rejections; docs/performance.md §5.4). The kept Jacobian,
//! its age, the factored step and the pattern are the carried state ([`Work::save`]).
//! Nothing is allocated per step.

#![allow(clippy::excessive_precision)] // the digits as published
#![allow(clippy::needless_range_loop)] // stage and component indices, as the formulas write them

use super::fdpattern::KnownPattern;
use super::ros_stages::{stage_argument, stage_rhs};
use super::ros_tableau::{alpha, gamma_sum};
pub use super::ros_tableau::{Transformed, A, B, B_HAT, G, GAMMA, TRANSFORMED};
pub use super::fdjac::jacobian_fd;
use super::wmatrix::Sparse;
use super::System;
use nalgebra::linalg::LU;
use nalgebra::{Const, DimMin, SMatrix, SVector};


/// Error-control exponent 1/(q+1), q = 2 the embedded order.
pub const EXPONENT: f64 = 1.0 / 3.0;
/// The LU factors of `I − h'γJ` serve every step `h` with `h/h'` in `[1/LU_WINDOW,
/// LU_WINDOW]` (the method then uses `W = (h'/h)·J`; the windows measured, and why 1.15:
/// docs/performance.md §5.4).
pub const LU_WINDOW: f64 = 1.15;
/// Accepted steps after which the Jacobian is refreshed even if all went well (the flat
/// optimum of the ages measured in docs/performance.md §5.4).
pub const JAC_MAX_AGE: u32 = 100;

/// The method's work space: the kept Jacobian and `f_t`, the LU factors of `I − hγJ` for
/// the last step size, the stage increments.
#[derive(Clone, Debug)]
pub struct Work<const N: usize>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// `J ≈ ∂f/∂y` at the point where it was formed.
    jac: SMatrix<f64, N, N>,
    /// `f_t ≈ ∂f/∂t` there.
    f_t: [f64; N],
    /// `jac` and `f_t` may be used.
    valid: bool,
    /// Accepted steps since `jac` was formed.
    age: u32,
    /// The stages in the variables u_1 … u_4 of [`Transformed`].
    k: [[f64; N]; 4],
    /// `jac` by rows with the symbolic LU of its pattern and, when `lu` is
    /// [`Factors::Sparse`], the numeric factors (`None` for `N` > 64: dense only).
    sparse: Option<Sparse<N>>,
    /// Which factors of `I − hγJ` with the kept `jac` and the step `lu_h` are held (a cache:
    /// the same h and J give the same factors, so it changes no result).
    lu: Factors<N>,
    /// The step size of `lu`.
    lu_h: f64,
    /// The known pattern by which refreshes are grouped ([`KnownPattern`]).
    pattern: KnownPattern<N>,
}

/// The factors of `I − hγJ` held by [`Work`].
#[derive(Clone, Debug)]
enum Factors<const N: usize>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// None yet (or `J` changed since).
    None,
    /// In [`Work::sparse`].
    Sparse,
    /// Dense with partial pivoting (the sparse elimination refused, or `N` > 64).
    Dense(LU<f64, Const<N>, Const<N>>),
}

impl<const N: usize> Factors<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    fn is_some(&self) -> bool {
        !matches!(self, Factors::None)
    }
}

impl<const N: usize> Default for Work<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    fn default() -> Self {
        Work {
            jac: SMatrix::zeros(),
            f_t: [0.0; N],
            valid: false,
            age: 0,
            k: [[0.0; N]; 4],
            sparse: None,
            lu: Factors::None,
            lu_h: 0.0,
            pattern: KnownPattern::default(),
        }
    }
}

/// Equal carried state (the Jacobian, `f_t`, its flag and age, the known pattern); the LU
/// cache and the stage scratch do not count.
impl<const N: usize> PartialEq for Work<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    fn eq(&self, o: &Self) -> bool {
        self.jac == o.jac && self.f_t == o.f_t && self.valid == o.valid && self.age == o.age && self.pattern == o.pattern
    }
}

impl<const N: usize> Work<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// After an accepted step (`event`: a located event changed the system's discrete state).
    pub fn accepted(&mut self, event: bool) {
        self.age = if event { JAC_MAX_AGE } else { self.age.saturating_add(1) };
        if event {
            self.pattern.due();
        }
        if self.age >= JAC_MAX_AGE {
            self.valid = false;
        }
    }

    /// After a rejected step: a Jacobian formed before this point is refreshed (once; one
    /// formed here is kept for the retries).
    pub fn rejected(&mut self) {
        if self.age > 0 {
            self.valid = false;
        }
    }

    /// Takes `jac` as the kept Jacobian (row-major) and drops the factors of the old one.
    fn set_jacobian(&mut self, jac: &[[f64; N]; N]) {
        self.jac = SMatrix::from_fn(|i, j| jac[i][j]);
        // (analysed on the known pattern when it covers J: once per pattern, not per J)
        let cover = self.pattern.rows();
        match self.sparse.as_mut() {
            Some(sp) => sp.rebuild_within(jac, cover),
            None if Sparse::<N>::supported() => {
                let mut sp = Sparse::new(jac);
                sp.rebuild_within(jac, cover);
                self.sparse = Some(sp);
            }
            None => {}
        }
        self.lu = Factors::None;
    }

    /// Factors `I − hγJ` into the cache: sparse if the fixed-order elimination accepts it,
    /// dense with partial pivoting otherwise.
    fn factor(&mut self, h: f64) {
        let c = h * GAMMA;
        let sparse_ok = self.sparse.as_mut().is_some_and(|sp| sp.factor(c));
        // (two assignments, not one of an `if`: the latter built the whole enum, dense
        // factors' room included, and copied it)
        if sparse_ok {
            self.lu = Factors::Sparse;
        } else {
            self.lu = Factors::Dense((SMatrix::<f64, N, N>::identity() - self.jac * c).lu());
        }
        self.lu_h = h;
    }

    /// Solves `(I − hγJ) u_s = b` in place (`b` in `k[s]`) with the cached factors; `false`
    /// if there are none or the dense matrix is singular.
    fn solve_stage(&mut self, s: usize) -> bool {
        let x = &mut self.k[s];
        match (&self.lu, self.sparse.as_mut()) {
            (Factors::Sparse, Some(sp)) => {
                sp.solve(x);
                true
            }
            (Factors::Dense(lu), _) => {
                let mut b = SVector::<f64, N>::from_column_slice(x);
                let ok = lu.solve_mut(&mut b);
                x.copy_from_slice(b.as_slice());
                ok
            }
            _ => false,
        }
    }

    /// Forgets the Jacobian (a jump of the state, a new start, a change of method): the
    /// next refresh is a full estimate.
    pub fn invalidate(&mut self) {
        self.valid = false;
        self.age = JAC_MAX_AGE;
        self.pattern.due();
    }

    /// Number of words of [`Work::save`]: the flag, the age, the factored step, `f_t`, the
    /// Jacobian and the known pattern.
    pub const WORDS: usize = 3 + N + N * N + KnownPattern::<N>::WORDS;

    /// The carried part (the kept Jacobian decides the next steps, so a restored FMU state
    /// must have it to continue bit-identically): `[valid, age, h_lu, f_t…, jac row-major…,
    /// pattern…]` (`h_lu` the step of the cached LU factors, 0 if none; the pattern as
    /// [`KnownPattern::save`]).
    pub fn save(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(Self::WORDS);
        out.push(f64::from(u8::from(self.valid)));
        out.push(f64::from(self.age));
        out.push(if self.lu.is_some() { self.lu_h } else { 0.0 });
        out.extend_from_slice(&self.f_t);
        for i in 0..N {
            for j in 0..N {
                out.push(self.jac[(i, j)]);
            }
        }
        out.extend(self.pattern.save());
        out
    }

    /// Restores what [`Work::save`] wrote (and refactors the cached LU for `h_lu`); refuses
    /// a flag other than 0 or 1, an age that is not a whole number below 2³², a negative or
    /// non-finite `h_lu`, non-finite entries of a valid Jacobian and an invalid pattern
    /// ([`KnownPattern::restore`]).
    pub fn restore(&mut self, w: &[f64]) -> Result<(), String> {
        if w.len() != Self::WORDS {
            return Err(format!("stiff solver state: {} words, expected {}", w.len(), Self::WORDS));
        }
        let valid = match w[0] {
            0.0 => false,
            1.0 => true,
            v => return Err(format!("stiff solver state: invalid Jacobian flag {v}")),
        };
        let age = w[1];
        if !((0.0..4_294_967_296.0).contains(&age) && age.fract() == 0.0) {
            return Err(format!("stiff solver state: invalid Jacobian age {age}"));
        }
        let h_lu = w[2];
        if !(h_lu.is_finite() && h_lu >= 0.0) {
            return Err(format!("stiff solver state: invalid factored step {h_lu}"));
        }
        let jac_end = 3 + N + N * N;
        if valid && w[3..jac_end].iter().any(|x| !x.is_finite()) {
            return Err("stiff solver state: non-finite Jacobian entry".to_string());
        }
        let mut pattern = KnownPattern::default();
        pattern.restore(&w[jac_end..])?;
        self.pattern = pattern;
        self.valid = valid;
        self.age = age as u32;
        self.f_t.copy_from_slice(&w[3..3 + N]);
        let mut jac = [[0.0; N]; N];
        for (i, row) in jac.iter_mut().enumerate() {
            row.copy_from_slice(&w[3 + N + i * N..3 + N + (i + 1) * N]);
        }
        self.set_jacobian(&jac);
        self.lu_h = 0.0;
        if valid && h_lu > 0.0 {
            self.factor(h_lu);
        }
        Ok(())
    }
}

/// Forms the Jacobian at `(t, y)` if the kept one is not valid ([`Work`] decides when):
/// the system's own, or a forward difference by the known pattern's column groups or
/// column by column ([`KnownPattern::estimate`] decides which).
fn ensure_jacobian<S: System<N>, const N: usize>(
    w: &mut Work<N>,
    sys: &S,
    t: f64,
    y: &[f64; N],
    f0: &[f64; N],
    n_rhs: &mut u64,
) -> Result<(), String>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    if w.valid {
        return Ok(());
    }
    let mut jac = [[0.0; N]; N];
    if !sys.jacobian(t, y, &mut jac)? {
        w.pattern.estimate(sys, (t, y, f0), (&mut jac, &mut w.f_t), n_rhs)?;
    } else {
        w.f_t = [0.0; N];
    }
    w.set_jacobian(&jac);
    w.valid = true;
    w.age = 0;
    Ok(())
}

/// What one Rosenbrock step gives: `Ok(None)` on success (result in `y1`, error estimate in
/// `err`), `Ok(Some(i))` if component `i` of a stage went non-finite or `I − hγJ` is
/// singular (`i = 0`), `Err` from the system.
#[allow(clippy::too_many_arguments)]
pub fn step<S: System<N>, const N: usize>(
    w: &mut Work<N>,
    sys: &S,
    t: f64,
    y: &[f64; N],
    f0: &[f64; N],
    h: f64,
    y1: &mut [f64; N],
    err: &mut [f64; N],
    ytmp: &mut [f64; N],
    fs: &mut [f64; N],
    n_rhs: &mut u64,
) -> Result<Option<usize>, (f64, String)>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    ensure_jacobian(w, sys, t, y, f0, n_rhs).map_err(|m| (t, m))?;
    // A step within the window of the factored one reuses its factors: a W-method keeps
    // its order with any W, here W = (h_lu/h)·J.
    if !w.lu.is_some() || h > LU_WINDOW * w.lu_h || h * LU_WINDOW < w.lu_h {
        w.factor(h);
    }
    let hg = h * GAMMA;
    // (f_t = 0 exactly: `KnownPattern::estimate` writes it so)
    let autonomous = sys.autonomous();
    for s in 0..4 {
        let f: &[f64; N] = if s == 0 {
            f0
        } else {
            stage_argument(s, y, &w.k, ytmp);
            let ts = t + alpha(s) * h;
            *n_rhs += 1;
            sys.rhs(ts, ytmp, fs).map_err(|m| (ts, m))?;
            fs
        };
        let ft = h * hg * gamma_sum(s);
        if autonomous {
            stage_rhs::<N, false>(s, hg, ft, f, &w.f_t, &mut w.k);
        } else {
            stage_rhs::<N, true>(s, hg, ft, f, &w.f_t, &mut w.k);
        }
        if !w.solve_stage(s) {
            return Ok(Some(0));
        }
        if let Some(i) = w.k[s].iter().position(|v| !v.is_finite()) {
            return Ok(Some(i));
        }
    }
    let tr = &TRANSFORMED;
    let [u0, u1, u2, u3] = &w.k;
    for i in 0..N {
        // (the sums in the stages' order from 0.0, as the loops before wrote them: the same bits)
        let db = 0.0 + tr.m[0] * u0[i] + tr.m[1] * u1[i] + tr.m[2] * u2[i] + tr.m[3] * u3[i];
        let de = 0.0 + tr.e[0] * u0[i] + tr.e[1] * u1[i] + tr.e[2] * u2[i] + tr.e[3] * u3[i];
        y1[i] = y[i] + db;
        err[i] = de;
    }
    Ok(None)
}

#[cfg(test)]
mod tests;
