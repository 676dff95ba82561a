//! Two rules of `fmi2DoStep` that belong to the FMI layer, not to the integrator: the bound
//! on the work of one call (`solver.max_steps`) and the canonical step length, which makes
//! results independent of how the host rounds its communication points.
//!
//! # The work of one call
//! One `fmi2DoStep` makes at most `solver.max_steps` step attempts of the Runge–Kutta–Merson
//! integrator (accepted plus rejected sub-steps; the bisection that locates an event is not
//! counted); one more gives `fmi2Discard` with a log line that names the parameter, the slave
//! stops at the last accepted time (`fmi2LastSuccessfulTime`) as after any failed step.
//! The default, [`DEFAULT_MAX_STEPS`] = 100,000, is several times the attempts of the whole
//! paper's maneuver (389 s; the step is held near Merson's stability limit of the propulsion
//! motors' slip mode whatever the tolerance, so the attempts grow with the simulated time, not
//! with the tolerance): one call may cover a few thousand seconds of simulated time and ends
//! within a second of work, where a single step of 10⁶ s ran on without a bound. The counts and the cost per attempt: docs/performance.md §4.2.
//!
//! # The end of a step
//! The integrator's step-size control is deterministic but, working at its stability limit,
//! it amplifies a difference in the last bit of the interval's end into a different sequence
//! of accepted and rejected sub-steps, which moves results by the order of the tolerance: a
//! host that passes `h = t_(n+1) − t_n` computed from `t_n = n·0.1` (steps that differ in the
//! last bits) and one that passes `h = 0.1`, or sums `t += 0.1`, would get different results
//! (the differences measured: docs/fmi-reference.md, "The end of the step is snapped"). The
//! FMU therefore
//! 1. keeps its own time and snaps the host's `currentCommunicationPoint` to it when they
//!    agree within `time_tolerance` (1e-9 relative; FMI 2.0.4 §4.2.2 asks the master to pass
//!    the slave's current time, so a larger mismatch is refused): the host's accumulated
//!    `t += h` never reaches the integrator;
//! 2. ends the step at [`snap_time`]`(t + h)`: the decimal number of at most
//!    [`SNAP_DIGITS`] significant digits within [`SNAP_REL`] (64 units in the last place)
//!    of `t + h`, if there is one, else `t + h` itself. A step that differs from the ideal one
//!    by the host's rounding (a few units in the last place) ends at the same, correctly
//!    rounded decimal time, so the slave's time stays on the host's decimal grid (after 50
//!    steps of 0.1 it stands at exactly 5, where the host's sum is 4.999999999999998) and the
//!    results do not depend on the rounding: they are bit-identical (`tests/handles.rs`
//!    pins it). A time that is not such a decimal (steps of 1/3 s) is left as it is, and
//!    there the host's rounding still shows. What stays is the integration error itself: the
//!    snap picks another, equally valid sequence of sub-steps, which moves a result by the
//!    order of the tolerance once, the size of the differences the rounding used to cause
//!    between hosts.

//!
//! # Small steps
//! Masters take short steps to land on event times. Every `h > 0` with `t + h > t` (in
//! double precision: the host's own sum) is accepted ([`step_end`]):
//! 1. a snap (to the decimal grid or to the stop time) that would move the end of the step by
//!    more than [`SNAP_MAX_SHARE`] of `h` is not made — the end is then `t + h` as the host
//!    computes it. At t = 100 a step of 1e-12 ends at 100.000000000001 (the decimal snap's
//!    window there is 64 units in the last place, 1.4e-12, and used to pull the end back to
//!    100: the step was refused as not advancing t); at t = 1 a step of 1e-15 ends at
//!    1.000000000000001;
//! 2. the integrator takes an interval shorter than its step proposal in one sub-step of
//!    exactly that length (docs/model.md §16, "landing on t_end"), an explicit
//!    Runge–Kutta–Merson step (or one Rosenbrock step), and keeps its proposal for the next
//!    call: a step of 1e-12 s costs one sub-step and moves the state by its derivative times
//!    1e-12 s;
//! 3. an `h` so small that `t + h == t` (below half a unit in the last place of t, e.g. 1e-300
//!    at t = 100) does not advance the time, for the host either: the call returns
//!    `fmi2Warning` with a log line saying so, the time and the state are held, the instance
//!    carries on ([`StepEnd::Empty`]).

use crate::numfmt::G;

/// Default of `solver.max_steps` (see the module documentation for the choice).
pub const DEFAULT_MAX_STEPS: i32 = 100_000;

/// Most significant decimal digits of a time that [`snap_time`] snaps to.
pub const SNAP_DIGITS: i32 = 12;
/// Relative distance within which [`snap_time`] snaps: 64 units in the last place.
pub const SNAP_REL: f64 = 64.0 * f64::EPSILON;

/// Exact powers of ten, 10⁰ … 10²².
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19,
    1e20, 1e21, 1e22,
];

/// The bound on the work of one `fmi2DoStep` (`solver.max_steps`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepLimit {
    /// Step attempts (accepted + rejected) allowed in one `fmi2DoStep`; ≥ 1.
    pub max_steps: i32,
}

impl Default for StepLimit {
    fn default() -> Self {
        StepLimit { max_steps: DEFAULT_MAX_STEPS }
    }
}

/// Largest share of the step `h` by which a snap may move the end of a step (decimal grid or
/// stop time); a snap that would move it further is not made ("Small steps" above).
pub const SNAP_MAX_SHARE: f64 = 1e-3;

/// Where a communication step ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepEnd {
    /// At this time (> t).
    At(f64),
    /// Nowhere: `t + h == t` in double precision, the step is empty.
    Empty,
}

/// The end of the step from `t` over `h` (finite, > 0): [`snap_time`]`(t + h)`, or the stop
/// time when `t + h` lies within `stop_tolerance` of it, each only if it moves the end by at
/// most [`SNAP_MAX_SHARE`]` · h` and stays after `t`; else `t + h` itself. `Err` (the message)
/// when the end lies beyond `stop + stop_tolerance`.
pub fn step_end(t: f64, h: f64, stop: Option<(f64, f64)>) -> Result<StepEnd, String> {
    let raw = t + h;
    if raw <= t {
        return Ok(StepEnd::Empty);
    }
    let near = |c: f64| c > t && (c - raw).abs() <= SNAP_MAX_SHARE * h;
    let snapped = snap_time(raw);
    let mut end = if near(snapped) { snapped } else { raw };
    if let Some((stop, tol)) = stop {
        if end > stop + tol {
            return Err(format!("the step from t = {} s over {} s ends at {} s, beyond stopTime = {} s", G(t), G(h), G(end), G(stop)));
        }
        if (end - stop).abs() <= tol && near(stop) {
            end = stop;
        }
    }
    Ok(StepEnd::At(end))
}

/// The time `t` (s) snapped to the nearest decimal of at most [`SNAP_DIGITS`] significant
/// digits, if one lies within `SNAP_REL·|t|`, as the correctly rounded f64 of that decimal (an
/// exact integer divided or multiplied by an exact power of ten); otherwise `t` unchanged.
pub fn snap_time(t: f64) -> f64 {
    if !t.is_finite() || t == 0.0 {
        return t;
    }
    let window = SNAP_REL * t.abs();
    let e = t.abs().log10().floor() as i32;
    for d in 1..=SNAP_DIGITS {
        let p = d - 1 - e; // the candidate is an integer times 10^(−p)
        let c = match usize::try_from(p) {
            Ok(i) if i < POW10.len() => (t * POW10[i]).round() / POW10[i],
            Ok(_) => return t,
            Err(_) => match usize::try_from(-p) {
                Ok(i) if i < POW10.len() => (t / POW10[i]).round() * POW10[i],
                _ => return t,
            },
        };
        if (c - t).abs() <= window {
            return c;
        }
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snap_time_lands_on_the_decimal_grid() {
        // Sums of the host's rounded steps end on the correctly rounded decimal.
        let mut t = 0.0;
        let mut host = 0.0;
        for n in 1..=4000 {
            let h = n as f64 * 0.1 - (n - 1) as f64 * 0.1; // differs from 0.1 in the last bits
            t = snap_time(t + h);
            host += 0.1;
            assert_eq!(t, format!("{}.{}", n / 10, n % 10).parse::<f64>().unwrap(), "step {n}");
        }
        assert!((host - t).abs() > 0.0, "the host's sum drifted, the slave's time did not");
        for x in [0.3, 5.0, 389.7, 1e-3, 12345.6789, 0.05, 1e6 + 0.25, -2.5, 1.7e9 + 0.1] {
            assert_eq!(snap_time(x), x, "a decimal stays: {x}");
            for k in [-3.0, -1.0, 1.0, 3.0] {
                let noisy = x + k * x.abs() * f64::EPSILON;
                assert_eq!(snap_time(noisy), x, "{x} from {noisy:e}");
            }
        }
        // Not a short decimal, or too far from one: unchanged.
        for x in [1.0 / 3.0, std::f64::consts::PI, 5.0 + 1e-12, 2f64.powi(-40)] {
            assert_eq!(snap_time(x), x, "{x:e}");
        }
        assert_eq!(snap_time(0.0), 0.0);
        assert!(snap_time(f64::NAN).is_nan());
    }

    #[test]
    fn every_step_that_advances_t_is_taken() {
        // The cases: at t = 100 a step of 1e-12 was snapped back to 100, at t = 1 one
        // of 1e-15 to 1 (and both refused as not advancing t).
        assert_eq!(step_end(100.0, 1e-12, None), Ok(StepEnd::At(100.0 + 1e-12)));
        assert_eq!(step_end(1.0, 1e-15, None), Ok(StepEnd::At(1.0 + 1e-15)));
        assert_eq!(step_end(0.0, 1e-300, None), Ok(StepEnd::At(1e-300)));
        // Below the resolution of t: empty.
        assert_eq!(step_end(100.0, 1e-300, None), Ok(StepEnd::Empty));
        assert_eq!(step_end(1.0, 1e-17, None), Ok(StepEnd::Empty));
        // The host's rounding is still snapped away: 50 steps of 0.1 land on 5.
        let mut t = 0.0;
        for _ in 0..50 {
            let StepEnd::At(e) = step_end(t, 0.1, None).unwrap() else { panic!("empty") };
            t = e;
        }
        assert_eq!(t, 5.0);
        // A tiny step off the grid, then the step back onto it.
        let StepEnd::At(e) = step_end(100.0, 1e-12, None).unwrap() else { panic!("empty") };
        assert_eq!(step_end(e, 0.1 - 1e-12, None), Ok(StepEnd::At(100.1)));
        // The stop time: snapped to within its tolerance, refused beyond it, and a tiny step
        // at the stop time is not pulled back onto it.
        assert_eq!(step_end(0.5, 0.5 + 1e-12, Some((1.0, 1e-9))), Ok(StepEnd::At(1.0)));
        assert!(step_end(0.0, 1.5, Some((1.0, 1e-9))).unwrap_err().contains("beyond stopTime = 1 s"));
        assert_eq!(step_end(1.0, 1e-12, Some((1.0, 1e-9))), Ok(StepEnd::At(1.0 + 1e-12)));
        // A tiny step just before the stop time is not stretched to it.
        let before = 1.0 - 1e-10;
        assert_eq!(step_end(before, 1e-13, Some((1.0, 1e-9))), Ok(StepEnd::At(before + 1e-13)));
    }
}
