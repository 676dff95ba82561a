//! Runge–Kutta–Merson 4(5) with adaptive step-size control, event location and a step-size
//! proposal that carries over between calls (docs/model.md §16).
//!
//! One call of [`Rkm::integrate`] advances a [`System`] over one communication interval
//! `[t, t_end]` in sub-steps chosen by the error estimate of Merson's method:
//!
//! * **Error norm** (mixed absolute/relative):
//!   `‖err‖ = max_i |err_i| / (atol + rtol·max(|y_i|, |y1_i|))`; a step is accepted if `‖err‖ ≤ 1`.
//! * **Step control** (PI by default for RKM, Gustafsson's controller in Hairer's form, HNW II
//!   §IV.2): after an accepted step `h_new = h · clamp(0.9 · ‖err‖^(−(1/5 − 0.75β)) · ‖err_prev‖^β, 0.2, 5)`
//!   with β = 0.08 and `err_prev` the error norm of the previous accepted step (floored at
//!   1e-4); after a rejected one `h_new = h · clamp(0.9 · ‖err‖^(−1/5), 0.2, 5)`; then
//!   limited to `[h_min, h_max]`. After a rejection the next accepted step may not grow
//!   (Hairer's `facmax = 1` after a reject, HNW I §II.4). Where stability rather than
//!   accuracy limits the step (the paper's maneuver: the motors' slip mode), the pure
//!   `‖err‖^(−1/5)` law oscillates around the limit; the PI law damps it (the rejected shares
//!   on the paper's maneuver: docs/performance.md §4, bounded by `tests/solver_steps.rs`).
//!   β must stay below 0.2/1.75 ≈ 0.114, else a run of tiny errors would shrink the step. PI
//!   control is RKM's default; [`Rkm::set_pi_control`]`(false)` (`solver.pi_control = false`)
//!   selects β = 0, the I law `h · clamp(0.9 · ‖err‖^(−1/5), 0.2, 5)` after every step. The
//!   stiff option defaults to the I law ([`Method::default_pi_control`]; its step is held by
//!   accuracy, and PI takes more steps there, docs/performance.md §5).
//! * **Starting step**: the first call (or the first after [`Rkm::reset`]) takes Hairer's
//!   starting-step heuristic (HNW I §II.4, "Starting step size", steps (a)–(f), with p = 4;
//!   one extra right-hand-side evaluation), clamped to `[h_min, h_max]`. Every later call
//!   starts from the proposal left by the previous one, so step control is not restarted at
//!   each communication point.
//! * **Landing on `t_end`**: with `rem = t_end − t` and proposal `h`: if `rem ≤ 1.1·h` (and
//!   `rem ≤ h_max`) the remaining interval is taken in one step and `t` is set to `t_end`
//!   exactly; else if `rem < 2·h` it is split into two halves; otherwise a step of `h` is
//!   taken. A step shortened this way does not shrink the proposal carried to the next call
//!   unless its own error asks for a smaller step.
//! * **Failures**: a step whose stages or result hold a non-finite value is rejected and
//!   retried with a quarter of the step; a step of `h_min` that is still rejected ends the
//!   call with [`SolverError::StepTooSmall`] (or [`SolverError::NonFinite`]). A non-finite
//!   first stage `f(t, y)` cannot be cured by a smaller step and is reported at once. An `Err`
//!   from [`System::rhs`] ends the call with [`SolverError::Model`]. More than
//!   [`Rkm::max_steps`] step attempts in one call give [`SolverError::TooManySteps`]. On every
//!   error `t` and `y` are left at the last accepted point.
//! * **Events**: with `n_events() > 0`, the event functions are evaluated at the start and
//!   end of every step that passed the error test. A sign change (strictly `< 0` to `≥ 0`, or
//!   `> 0` to `≤ 0`) of any `g_i` starts a bisection on the step size (re-stepping from the
//!   step start, which reuses the first stage) until the bracket is narrower than
//!   `max(h_min, 1e-9·|t| + 1e-12)` or after 50 halvings; the step is then accepted up to the
//!   right end of the bracket (just past the first crossing), [`System::on_event`] is called
//!   for every function that changed sign there, and integration continues. A function that
//!   is exactly 0 at the start of a step does not trigger (so an event handler that puts the
//!   state on the switching surface, as a bouncing ball's `h = 0`, is not re-triggered), and
//!   two sign changes of one function inside one step cancel and go unseen.
//!   [`System::on_accepted`] follows every accepted step (after any `on_event`).
//!
//! All work arrays (the five stages, the stage argument, the result, the error, the state at
//! an event, the event-function values) have fixed sizes: nothing is allocated per step.

use super::rosenbrock;
use nalgebra::{Const, DimMin};
use super::{Method, System, MAX_EVENTS};

pub use super::merson::{MERSON_A, MERSON_B, MERSON_C, MERSON_E};
pub use super::settings::{SolverError, Stats, Tolerances};
pub use super::control::PI_BETA;
use super::control::{plan_step, pi_factor, step_factor, ERR_PREV_MIN, EXPONENT};
use super::scan::{any_crossing, crossed, first_non_finite, max_ordered, non_finite_bit};

/// Factor applied to the step size after a step that produced a non-finite value.
const FAC_NON_FINITE: f64 = 0.25;
/// Largest number of halvings of the bracket when locating an event.
const MAX_BISECTIONS: usize = 50;
/// Default cap on step attempts (accepted + rejected) in one [`Rkm::integrate`] call.
pub const DEFAULT_MAX_STEPS: u64 = 10_000_000;



/// Outcome of one step attempt.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Trial {
    /// The step was computed; the value is the error norm (accept if ≤ 1).
    Done(f64),
    /// A stage or the result has a non-finite component `index`.
    NonFinite(usize),
}

/// The Runge–Kutta–Merson integrator for a system of dimension `N`. Its buffers are
/// fixed-size arrays held from construction; it is `Clone`, so it can be part of a saved
/// FMU state together with the step-size proposal.
#[derive(Clone, Debug, PartialEq)]
pub struct Rkm<const N: usize>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// Tolerances and step limits.
    tol: Tolerances,
    /// Cap on step attempts in one `integrate` call.
    max_steps: u64,
    /// The stepping method (RKM, the default, or the stiff option).
    method: Method,
    /// The stiff option's kept Jacobian, its refresh policy and stages.
    ros: rosenbrock::Work<N>,
    /// Step-size proposal for the next step (system time unit); `None` before the first call.
    h: Option<f64>,
    /// Error norm of the last accepted step (floored at 1e-4), the memory of the PI control.
    err_prev: f64,
    /// β of the step control: [`PI_BETA`] (PI control, RKM's default) or 0 (the I law).
    beta: f64,
    /// Counters since construction or [`Rkm::reset`].
    stats: Stats,
    /// Stage derivatives k1..k5.
    k: [[f64; N]; 5],
    /// Argument of the current stage.
    ytmp: [f64; N],
    /// Order-4 result of the last step attempt.
    y1: [f64; N],
    /// Error estimate of the last step attempt.
    err: [f64; N],
    /// State at the right end of an event bracket.
    y_event: [f64; N],
}

impl<const N: usize> Rkm<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    /// A solver with the given tolerances (checked by [`Rkm::integrate`], see
    /// [`Tolerances::validate`]), RKM with PI step control, and no step-size proposal yet.
    pub fn new(tol: Tolerances) -> Self {
        Rkm {
            tol,
            max_steps: DEFAULT_MAX_STEPS,
            method: Method::Rkm,
            ros: rosenbrock::Work::default(),
            h: None,
            err_prev: ERR_PREV_MIN,
            beta: PI_BETA,
            stats: Stats::default(),
            k: [[0.0; N]; 5],
            ytmp: [0.0; N],
            y1: [0.0; N],
            err: [0.0; N],
            y_event: [0.0; N],
        }
    }

    /// The tolerances in use.
    pub fn tolerances(&self) -> Tolerances {
        self.tol
    }

    /// Replaces the tolerances; the step-size proposal is kept (and limited to the new
    /// `[h_min, h_max]` at the next step).
    pub fn set_tolerances(&mut self, tol: Tolerances) {
        self.tol = tol;
    }

    /// Counters since construction or the last [`Rkm::reset`].
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Forgets the step-size proposal and the counters (e.g. after a jump in the state).
    pub fn reset(&mut self) {
        self.h = None;
        self.err_prev = ERR_PREV_MIN;
        self.stats = Stats::default();
        self.ros.invalidate();
    }

    /// Whether the PI step control is on (by default with RKM, off with ROS34PW2).
    pub fn pi_control(&self) -> bool {
        self.beta > 0.0
    }

    /// Switches the PI step control on (β = [`PI_BETA`]) or off (β = 0, the I law).
    pub fn set_pi_control(&mut self, on: bool) {
        self.beta = if on { PI_BETA } else { 0.0 };
    }

    /// Words of [`Rkm::stiff_state`].
    pub const STIFF_WORDS: usize = rosenbrock::Work::<N>::WORDS;

    /// The stiff method's carried state ([`rosenbrock::Work::save`]: its kept Jacobian and
    /// the refresh policy's state); [`Rkm::STIFF_WORDS`] words.
    pub fn stiff_state(&self) -> Vec<f64> {
        self.ros.save()
    }

    /// Restores [`Rkm::stiff_state`].
    pub fn set_stiff_state(&mut self, words: &[f64]) -> Result<(), String> {
        self.ros.restore(words)
    }

    /// The stepping method in use.
    pub fn method(&self) -> Method {
        self.method
    }

    /// Selects the stepping method and its default step control
    /// ([`Method::default_pi_control`]; [`Rkm::set_pi_control`] after it overrides that);
    /// the step-size proposal and the PI memory are kept.
    pub fn set_method(&mut self, method: Method) {
        self.method = method;
        self.set_pi_control(method.default_pi_control());
        self.ros.invalidate();
    }

    /// The PI controller's memory: the error norm of the last accepted step (≥ 1e-4; 1e-4
    /// before the first). Part of the carried state, like [`Rkm::step_proposal`].
    pub fn controller_memory(&self) -> f64 {
        self.err_prev
    }

    /// Restores [`Rkm::controller_memory`] (a saved FMU state); a value that is not finite
    /// or below 1e-4 is taken as 1e-4.
    pub fn set_controller_memory(&mut self, err_prev: f64) {
        self.err_prev = if err_prev.is_finite() { err_prev.max(ERR_PREV_MIN) } else { ERR_PREV_MIN };
    }

    /// The step size the next step will start from (system time unit), `None` before the
    /// first call or after [`Rkm::reset`].
    pub fn step_proposal(&self) -> Option<f64> {
        self.h
    }

    /// Sets the step-size proposal, as read by [`Rkm::step_proposal`] (restoring a saved or
    /// deserialized FMU state, so that the continuation is bit-identical). `None` starts
    /// the next call with the starting-step heuristic, as after [`Rkm::reset`].
    pub fn set_step_proposal(&mut self, h: Option<f64>) {
        self.h = h;
    }

    /// Cap on step attempts (accepted + rejected, event bisection not counted) in one
    /// [`Rkm::integrate`] call; [`DEFAULT_MAX_STEPS`] unless changed.
    pub fn max_steps(&self) -> u64 {
        self.max_steps
    }

    /// Sets the cap on step attempts in one [`Rkm::integrate`] call.
    pub fn set_max_steps(&mut self, max_steps: u64) {
        self.max_steps = max_steps;
    }

    /// Takes one Merson step of the given size `h` from `(t, y)` without step control or
    /// events, writing the order-4 result into `y1` and the error estimate into `err`. For
    /// tests and analysis (convergence order, error estimate); counts into [`Rkm::stats`].
    pub fn step_fixed<S: System<N>>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64; N],
        h: f64,
        y1: &mut [f64; N],
        err: &mut [f64; N],
    ) -> Result<(), SolverError> {
        let mut st = Stats::default();
        let result = self.eval_k1(sys, t, y, &mut [], &mut st).and_then(|()| self.step(sys, t, y, h, &mut st.n_rhs));
        self.stats.n_rhs += st.n_rhs;
        match result? {
            Trial::NonFinite(index) => Err(SolverError::NonFinite { t, index }),
            Trial::Done(_) => {
                *y1 = self.y1;
                *err = self.err;
                Ok(())
            }
        }
    }

    /// Integrates from `*t` to `t_end` (`t_end > *t`; `t_end == *t` does nothing), updating
    /// `t` and `y` in place. The last sub-step is clipped to land exactly on `t_end` (`*t` is
    /// assigned `t_end`, no round-off drift). Returns the stats of this call; on an error
    /// `*t` and `*y` hold the last accepted point.
    pub fn integrate<S: System<N>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64; N],
        t_end: f64,
    ) -> Result<Stats, SolverError> {
        let mut call = Stats::default();
        let result = self.run(sys, t, y, t_end, &mut call);
        self.stats.absorb(&call);
        result.map(|()| call)
    }

    /// The integration loop of [`Rkm::integrate`]; `st` collects this call's counters.
    fn run<S: System<N>>(
        &mut self,
        sys: &mut S,
        t: &mut f64,
        y: &mut [f64; N],
        t_end: f64,
        st: &mut Stats,
    ) -> Result<(), SolverError> {
        let tol = self.tol;
        let t_start = *t;
        tol.validate().map_err(|message| SolverError::Model { t: t_start, message })?;
        if !t_start.is_finite() || !t_end.is_finite() || t_end < t_start {
            return Err(SolverError::Model {
                t: t_start,
                message: format!("invalid integration interval from t = {t_start} to t_end = {t_end}"),
            });
        }
        if t_end == t_start {
            return Ok(());
        }
        if let Some(index) = first_non_finite(y) {
            return Err(SolverError::NonFinite { t: t_start, index });
        }
        let ne = sys.n_events();
        if ne > MAX_EVENTS {
            return Err(SolverError::Model {
                t: t_start,
                message: format!("the system declares {ne} event functions, more than MAX_EVENTS = {MAX_EVENTS}"),
            });
        }
        let mut g0 = [0.0; MAX_EVENTS];
        let mut g1 = [0.0; MAX_EVENTS];
        self.eval_k1(sys, t_start, y, &mut g0[..ne], st)?;
        let h_guess = match self.h {
            Some(h) => h,
            None => self.initial_step(sys, t_start, y, st)?,
        };
        // A guess that is not a positive finite number (overflowing scales) starts at h_min.
        let mut h_prop =
            if h_guess.is_finite() && h_guess > 0.0 { h_guess.clamp(tol.h_min, tol.h_max) } else { tol.h_min };
        self.h = Some(h_prop);

        let mut steps: u64 = 0;
        let mut rejected = false;
        loop {
            let (h, last) = plan_step(t_end - *t, h_prop, tol.h_max);
            if !last && *t + h <= *t {
                // h is below the resolution of t: the step would not advance time.
                return Err(SolverError::StepTooSmall { t: *t, h });
            }
            if steps >= self.max_steps {
                return Err(SolverError::TooManySteps { t: *t, steps });
            }
            steps += 1;
            match self.step(sys, *t, y, h, &mut st.n_rhs)? {
                Trial::NonFinite(index) => {
                    st.n_rejected += 1;
                    rejected = true;
                    self.ros.rejected();
                    if h <= tol.h_min {
                        return Err(SolverError::NonFinite { t: *t, index });
                    }
                    h_prop = (h * FAC_NON_FINITE).max(tol.h_min);
                    self.h = Some(h_prop);
                }
                Trial::Done(e) if e > 1.0 => {
                    st.n_rejected += 1;
                    rejected = true;
                    self.ros.rejected();
                    let h_new = h * step_factor(e, self.exponent());
                    if h <= tol.h_min {
                        return Err(SolverError::StepTooSmall { t: *t, h: h_new });
                    }
                    h_prop = h_new.max(tol.h_min);
                    self.h = Some(h_prop);
                }
                Trial::Done(e) => {
                    // Accepted by the error test. Next proposal first (from this full step).
                    let mut fac = pi_factor(e, self.err_prev, self.exponent(), self.beta);
                    self.err_prev = e.max(ERR_PREV_MIN);
                    if rejected {
                        fac = fac.min(1.0);
                    }
                    let mut h_next = h * fac;
                    if h < h_prop && fac >= 1.0 {
                        // A step shortened to reach t_end does not shrink the proposal.
                        h_next = h_next.max(h_prop);
                    }
                    h_prop = h_next.clamp(tol.h_min, tol.h_max);

                    // Events inside the step: bisection on the step size.
                    let mut h_acc = h;
                    let mut at_end = last;
                    let mut event = false;
                    if ne > 0 {
                        let t1 = if last { t_end } else { *t + h };
                        sys.events(t1, &self.y1, &mut g1[..ne]);
                        if any_crossing(&g0[..ne], &g1[..ne]) {
                            h_acc = self.locate_event(sys, *t, y, h, &g0[..ne], &mut g1[..ne], st)?;
                            at_end = last && h_acc == h;
                            event = true;
                        }
                    }

                    // Commit.
                    let mut t_new = if at_end { t_end } else { *t + h_acc };
                    if t_new >= t_end {
                        t_new = t_end;
                        at_end = true;
                    }
                    *t = t_new;
                    *y = if event { self.y_event } else { self.y1 };
                    st.n_accepted += 1;
                    st.h_last = h_acc;
                    self.ros.accepted(event);
                    self.h = Some(h_prop);
                    rejected = false;
                    if event {
                        for i in 0..ne {
                            if crossed(g0[i], g1[i]) {
                                sys.on_event(*t, y, i);
                                st.n_events += 1;
                            }
                        }
                    }
                    sys.on_accepted(*t, y);
                    if at_end {
                        return Ok(());
                    }
                    if let Some(index) = first_non_finite(y) {
                        return Err(SolverError::NonFinite { t: *t, index });
                    }
                    self.eval_k1(sys, *t, y, &mut g0[..ne], st)?;
                }
            }
        }
    }

    /// First stage `k1 = f(t, y)` and the event functions there into `g` (one
    /// [`System::rhs_and_events`] call; `g` empty: the right-hand side alone); a non-finite
    /// `k1` is reported at once (a smaller step cannot change it).
    fn eval_k1<S: System<N>>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64; N],
        g: &mut [f64],
        st: &mut Stats,
    ) -> Result<(), SolverError> {
        st.n_rhs += 1;
        let k0 = &mut self.k[0];
        let r = if g.is_empty() { sys.rhs(t, y, k0) } else { sys.rhs_and_events(t, y, k0, g) };
        r.map_err(|message| SolverError::Model { t, message })?;
        match first_non_finite(&self.k[0]) {
            Some(index) => Err(SolverError::NonFinite { t, index }),
            None => Ok(()),
        }
    }

    /// The error-control exponent of the method: 1/5 (Merson), 1/3 (ROS34PW2).
    fn exponent(&self) -> f64 {
        match self.method {
            Method::Rkm => EXPONENT,
            Method::Rosenbrock => rosenbrock::EXPONENT,
        }
    }

    /// One step of the selected method of size `h` from `(t, y)`, with `f(t, y)` already in
    /// `k[0]`: the result `y1`, the error estimate `err` and the error norm.
    fn step<S: System<N>>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64; N],
        h: f64,
        n_rhs: &mut u64,
    ) -> Result<Trial, SolverError> {
        if self.method == Method::Rosenbrock {
            let (f0, rest) = self.k.split_at_mut(1);
            let r = rosenbrock::step(
                &mut self.ros,
                sys,
                t,
                y,
                &f0[0],
                h,
                &mut self.y1,
                &mut self.err,
                &mut self.ytmp,
                &mut rest[0],
                n_rhs,
            );
            return match r.map_err(|(t, message)| SolverError::Model { t, message })? {
                Some(index) => Ok(Trial::NonFinite(index)),
                None => Ok(self.error_norm(y)),
            };
        }
        // Merson: stages k2..k5 (k1 = f(t, y) is in k[0]), the order-4 result and the error.
        for s in 1..5 {
            let (done, rest) = self.k.split_at_mut(s);
            let a = &MERSON_A[s];
            for (i, yt) in self.ytmp.iter_mut().enumerate() {
                let sum: f64 = done.iter().zip(a.iter()).map(|(kj, aj)| aj * kj[i]).sum();
                *yt = y[i] + h * sum;
            }
            let ks = &mut rest[0];
            call_rhs(sys, t + MERSON_C[s] * h, &self.ytmp, ks, n_rhs)?;
            if let Some(index) = first_non_finite(ks) {
                return Ok(Trial::NonFinite(index));
            }
        }
        for (i, (y1, err)) in self.y1.iter_mut().zip(self.err.iter_mut()).enumerate() {
            let (mut db, mut de) = (0.0, 0.0);
            for (s, ks) in self.k.iter().enumerate() {
                db += MERSON_B[s] * ks[i];
                de += MERSON_E[s] * ks[i];
            }
            *y1 = y[i] + h * db;
            *err = h * de;
        }
        Ok(self.error_norm(y))
    }

    /// The error norm of the step attempt in `y1`, `err` (from `y`), or the first
    /// non-finite component. One pass without a branch per component (the test of finiteness
    /// folded as in [`first_non_finite`]); the search for the index only when one is not
    /// finite. The maximum is taken in the same order as a component-by-component loop, so
    /// the norm's bits do not depend on the fusion.
    ///
    /// The maxima by [`max_ordered`] (one compare-and-select) rather than `f64::max` (which
    /// also handles NaN): the norm is used only when `y`, `y1` and `err` are all finite (`y` is
    /// checked at the start and after every accepted step), and then every operand is ≥ +0
    /// (absolute values, and quotients of them by a scale ≥ atol > 0, `Tolerances::validate`)
    /// and not NaN, where both give the same bits.
    fn error_norm(&self, y: &[f64; N]) -> Trial {
        let tol = &self.tol;
        let mut norm: f64 = 0.0;
        let mut bad = 0u64;
        for (&y0, (&y1, &err)) in y.iter().zip(self.y1.iter().zip(self.err.iter())) {
            bad |= non_finite_bit(y1) | non_finite_bit(err);
            let scale = tol.atol + tol.rtol * max_ordered(y0.abs(), y1.abs());
            norm = max_ordered(norm, err.abs() / scale);
        }
        if bad >> 63 != 0 {
            let i = self.y1.iter().zip(self.err.iter()).position(|(a, e)| !a.is_finite() || !e.is_finite());
            return Trial::NonFinite(i.unwrap_or(0));
        }
        Trial::Done(norm)
    }

    /// Hairer's starting step (HNW I §II.4, "Starting step size" (a)–(f), p = 4), with the
    /// RMS norm scaled by `atol + rtol·|y0_i|`. Needs `k1 = f(t, y)` in `k[0]`; evaluates
    /// `f` once more. The caller clamps the result to `[h_min, h_max]`.
    fn initial_step<S: System<N>>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64; N],
        st: &mut Stats,
    ) -> Result<f64, SolverError> {
        let tol = self.tol;
        if N == 0 {
            return Ok(tol.h_max);
        }
        let scale = |i: usize| tol.atol + tol.rtol * y[i].abs();
        let rms = |v: &dyn Fn(usize) -> f64| ((0..N).map(|i| v(i) * v(i)).sum::<f64>() / N as f64).sqrt();
        let d0 = rms(&|i| y[i] / scale(i));
        let d1 = rms(&|i| self.k[0][i] / scale(i));
        let h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 }.min(tol.h_max);
        for (i, yt) in self.ytmp.iter_mut().enumerate() {
            *yt = y[i] + h0 * self.k[0][i];
        }
        let (k0, rest) = self.k.split_at_mut(1);
        call_rhs(sys, t + h0, &self.ytmp, &mut rest[0], &mut st.n_rhs)?;
        let (k0, k1) = (&k0[0], &rest[0]);
        let d2 = rms(&|i| (k1[i] - k0[i]) / scale(i)) / h0;
        if !d2.is_finite() {
            return Ok(h0);
        }
        let dm = d1.max(d2);
        let h1 = if dm <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / dm).powf(EXPONENT) };
        Ok((100.0 * h0).min(h1))
    }
}

/// Calls `sys.rhs`, counting the evaluation and mapping its error to [`SolverError::Model`].
fn call_rhs<S: System<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    dydt: &mut [f64; N],
    n_rhs: &mut u64,
) -> Result<(), SolverError> {
    *n_rhs += 1;
    sys.rhs(t, y, dydt).map_err(|message| SolverError::Model { t, message })
}

mod locate;

#[cfg(test)]
mod tests;
