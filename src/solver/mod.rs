//! The Runge–Kutta–Merson 4(5) integrator (docs/model.md §16), generic over the state
//! dimension, with a stiff option (the Rosenbrock-W method ROS34PW2, [`Method`]).
//!
//! The system is separate from the stepper (russell_ode's habit): a [`System`] gives the
//! right-hand side, optional event functions and a hook for discrete updates after each
//! accepted step; [`rkm::Rkm`] owns its stage buffers from construction and the step-size
//! control, and allocates nothing per step.

pub mod control;
pub mod fdjac;
pub mod fdpattern;
pub mod merson;
pub mod newton;
pub mod rkm;
mod ros_stages;
pub mod ros_tableau;
mod scan;
pub mod rosenbrock;
pub mod settings;
pub mod wmatrix;
mod worder;

pub use rkm::{Rkm, SolverError, Stats, Tolerances};

/// The stepping method (`solver.method`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Method {
    /// 0: Runge–Kutta–Merson 4(5), the paper's method (the default).
    #[default]
    Rkm,
    /// 1: the Rosenbrock-W method ROS34PW2 ([`rosenbrock`]), linearly implicit: the fast
    /// electrical and shaft modes do not bound the step.
    Rosenbrock,
}

impl Method {
    /// The method of the integer code `solver.method` (0 or 1).
    pub fn from_code(code: i32) -> Result<Method, String> {
        match code {
            0 => Ok(Method::Rkm),
            1 => Ok(Method::Rosenbrock),
            _ => Err(format!("solver.method = {code}: must be 0 (RKM) or 1 (Rosenbrock ROS34PW2)")),
        }
    }

    /// Its integer code.
    pub fn code(self) -> i32 {
        match self {
            Method::Rkm => 0,
            Method::Rosenbrock => 1,
        }
    }

    /// Its default step control: PI for RKM (its step is held at the stability limit, where
    /// the I law oscillates), the I law for ROS34PW2 (its step is held by accuracy, and PI
    /// takes more steps there: docs/performance.md §5).
    pub fn default_pi_control(self) -> bool {
        self == Method::Rkm
    }
}

/// Largest number of event (zero-crossing) functions a [`System`] may declare.
pub const MAX_EVENTS: usize = 48;

/// A system of ordinary differential equations `dy/dt = f(t, y)` of dimension `N`.
pub trait System<const N: usize> {
    /// Writes `dy/dt` at `(t, y)` into `dydt`. An `Err` aborts the step (the solver reports
    /// it with the time at which it happened).
    fn rhs(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]) -> Result<(), String>;

    /// Number of event functions (at most [`MAX_EVENTS`]); 0 by default.
    fn n_events(&self) -> usize {
        0
    }

    /// Writes the event functions `g_i(t, y)` into `g[..n_events()]`. A sign change of
    /// `g_i` inside a step is an event; the solver locates it (bisection) and calls
    /// [`System::on_event`] at the located time.
    fn events(&self, _t: f64, _y: &[f64; N], _g: &mut [f64]) {}

    /// `rhs` and `events` at the same point in one call, as the solver asks at every
    /// accepted point (`g` has `n_events()` entries, ≥ 1). The default calls both; a system
    /// whose right-hand side and event functions come from one evaluation overrides it to
    /// evaluate once.
    fn rhs_and_events(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N], g: &mut [f64]) -> Result<(), String> {
        self.rhs(t, y, dydt)?;
        self.events(t, y, g);
        Ok(())
    }

    /// Called at a located event `index` with the state at the event time; the system may
    /// change its own discrete state (open a breaker) and the continuous state `y`.
    fn on_event(&mut self, _t: f64, _y: &mut [f64; N], _index: usize) {}

    /// Called after every accepted step, with the new time and state (discrete updates,
    /// timers, extremum trackers).
    fn on_accepted(&mut self, _t: f64, _y: &mut [f64; N]) {}

    /// An analytic Jacobian `jac[i][j] = ∂f_i/∂y_j` at `(t, y)` for the stiff method, if the
    /// system has one: writes it and returns `Ok(true)` (`∂f/∂t` is then taken as 0). The
    /// default returns `Ok(false)` and the solver forms a forward difference
    /// ([`rosenbrock::jacobian_fd`]).
    fn jacobian(&self, _t: f64, _y: &[f64; N], _jac: &mut [[f64; N]; N]) -> Result<bool, String> {
        Ok(false)
    }

    /// Whether [`System::rhs`] does not depend on `t` (the time may still enter the event
    /// functions). A system that says so gets `∂f/∂t = 0` exactly in the stiff method's
    /// refreshes, without the forward difference in `t` (one right-hand side per refresh);
    /// the default, `false`, keeps the difference.
    fn autonomous(&self) -> bool {
        false
    }
}
