//! What a call of the integrators is given and gives back: the tolerances and step limits,
//! the counters of the work, the errors (`rkm.rs`, docs/model.md §16).

use std::fmt;

use crate::numfmt::G;

/// Tolerances and step-size limits. Step sizes are in the system's time unit (seconds for
/// the FMU, whose [`System`](super::System) returns `dy/dt` per second).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance (dimensionless, 0 < rtol < 1).
    pub rtol: f64,
    /// Absolute tolerance (in the units of the state components; per unit for the FMU).
    pub atol: f64,
    /// Smallest step the controller may ask for (time unit of the system, s for the FMU).
    /// A step of this size that is still rejected ends the call with an error. A last
    /// sub-step shortened to land on `t_end` may be smaller.
    pub h_min: f64,
    /// Largest step (time unit of the system, s for the FMU).
    pub h_max: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances { rtol: 1e-6, atol: 1e-8, h_min: 1e-10, h_max: 1.0 }
    }
}

impl Tolerances {
    /// Checks that all values are finite and positive, `rtol < 1` and `h_min ≤ h_max`.
    pub fn validate(&self) -> Result<(), String> {
        let fields = [("rtol", self.rtol), ("atol", self.atol), ("h_min", self.h_min), ("h_max", self.h_max)];
        for (name, value) in fields {
            if !value.is_finite() || value <= 0.0 {
                return Err(format!("solver tolerance {name} = {value} must be finite and > 0"));
            }
        }
        if self.rtol >= 1.0 {
            return Err(format!("solver tolerance rtol = {} must be < 1", self.rtol));
        }
        if self.h_min > self.h_max {
            return Err(format!("solver step limits: h_min = {} must not exceed h_max = {}", self.h_min, self.h_max));
        }
        Ok(())
    }
}

/// Counters of the solver's work.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    /// Number of right-hand-side evaluations (including event bisection and the starting
    /// step heuristic).
    pub n_rhs: u64,
    /// Number of accepted steps.
    pub n_accepted: u64,
    /// Number of rejected steps (error test failed or non-finite value).
    pub n_rejected: u64,
    /// Number of located events (one per [`System::on_event`](super::System::on_event) call).
    pub n_events: u64,
    /// Size of the last accepted step (time unit of the system, s for the FMU); 0 if none.
    pub h_last: f64,
}

impl Stats {
    /// One line for a log.
    pub fn summary(&self) -> String {
        format!(
            "{} rhs evaluations, {} accepted steps, {} rejected steps, {} events, last step h = {:.6e}",
            self.n_rhs, self.n_accepted, self.n_rejected, self.n_events, self.h_last
        )
    }

    /// Adds the counts of `other` and takes its `h_last` if it accepted a step.
    pub(super) fn absorb(&mut self, other: &Stats) {
        self.n_rhs += other.n_rhs;
        self.n_accepted += other.n_accepted;
        self.n_rejected += other.n_rejected;
        self.n_events += other.n_events;
        if other.n_accepted > 0 {
            self.h_last = other.h_last;
        }
    }
}

/// Why an integration stopped early. Every variant carries the time `t` at which it
/// stopped; the caller's `t` and `y` are at the last accepted point.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverError {
    /// The error test (or a non-finite-free step) needs a step smaller than `h_min`: `h` is
    /// the step size the controller asked for, `t` the last accepted time.
    StepTooSmall { t: f64, h: f64 },
    /// State component `index` became non-finite at `t` and a step of `h_min` did not cure it
    /// (or the state or the first stage `f(t, y)` at the accepted point `t` is non-finite).
    NonFinite { t: f64, index: usize },
    /// [`System::rhs`](super::System::rhs) returned an error at stage time `t`, or the call itself was invalid
    /// (tolerances, interval or number of events), described by `message`.
    Model { t: f64, message: String },
    /// More than `steps` step attempts in one call; `t` is the last accepted time.
    TooManySteps { t: f64, steps: u64 },
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::StepTooSmall { t, h } => write!(
                f,
                "RKM step refused at t = {}: the error test needs step h = {}, below the minimum step h_min",
                G(*t),
                G(*h)
            ),
            SolverError::NonFinite { t, index } => write!(
                f,
                "RKM step refused at t = {}: state component {index} is not finite (NaN or infinity), \
                 even with the minimum step h_min",
                G(*t)
            ),
            SolverError::Model { t, message } => write!(f, "RKM stopped at t = {}: {message}", G(*t)),
            SolverError::TooManySteps { t, steps } => {
                write!(f, "RKM stopped at t = {}: more than {steps} steps in one integration call", G(*t))
            }
        }
    }
}

impl std::error::Error for SolverError {}
