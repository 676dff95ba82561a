//! Step-size control of the integrators (docs/model.md §16): the I and PI laws and the choice
//! of a step that lands on the end of the communication interval (see `rkm.rs`'s module doc).

/// Safety factor of the step-size control.
pub(super) const SAFETY: f64 = 0.9;
/// Exponent of the step-size control, 1/(p+1) with p = 4.
pub(super) const EXPONENT: f64 = 0.2;
/// Weight β of the previous error in the PI step control (Hairer's DOPRI5 choice, HNW I
/// §IV.2, "PI control"); the error's own exponent is `EXPONENT − 0.75·β`.
pub const PI_BETA: f64 = 0.08;
/// The previous error norm assumed before the first accepted step, and its floor.
pub(super) const ERR_PREV_MIN: f64 = 1e-4;
/// Smallest factor by which one step may shrink the step size.
pub(super) const FAC_MIN: f64 = 0.2;
/// Largest factor by which one step may grow the step size.
pub(super) const FAC_MAX: f64 = 5.0;
/// A remaining interval up to this multiple of the proposal is taken in one step.
pub(super) const STRETCH: f64 = 1.1;

/// Chooses the next step from the remaining interval `rem`, the proposal `h` and `h_max`:
/// `(rem, true)` if `rem ≤ 1.1·h` and `rem ≤ h_max` (last step, lands on `t_end`);
/// `(rem/2, false)` if `rem < 2·h`; `(h, false)` otherwise.
pub(super) fn plan_step(rem: f64, h: f64, h_max: f64) -> (f64, bool) {
    if rem <= STRETCH * h && rem <= h_max {
        (rem, true)
    } else if rem < 2.0 * h {
        (0.5 * rem, false)
    } else {
        (h, false)
    }
}

/// Step-size factor `clamp(0.9·e^(−x), 0.2, 5)` for the error norm `e` and the method's
/// exponent `x` (1/5 for Merson).
pub(super) fn step_factor(e: f64, x: f64) -> f64 {
    if e <= 0.0 {
        FAC_MAX
    } else {
        (SAFETY * e.powf(-x)).clamp(FAC_MIN, FAC_MAX)
    }
}

/// PI step-size factor `clamp(0.9·e^(−(x − 0.75β))·e_prev^β, 0.2, 5)` after an accepted
/// step with error norm `e`, the previous accepted one having had `e_prev` (β = 0.08 with
/// PI control, 0 without: the I law; `x` the method's exponent, 1/5 for Merson).
/// The proportional part damps the oscillation between accepted and rejected steps that
/// the pure `e^(−1/5)` law shows where stability, not accuracy, limits the step (HNW II
/// §IV.2; Gustafsson 1991).
pub(super) fn pi_factor(e: f64, e_prev: f64, x: f64, beta: f64) -> f64 {
    if e <= 0.0 {
        FAC_MAX
    } else {
        // the I law (β = 0) without the library call: pow(x, ±0) = 1 for every x (C's Annex
        // F), and the product with 1 is exact, so the same bits
        let memory = if beta == 0.0 { 1.0 } else { e_prev.powf(beta) };
        (SAFETY * e.powf(-(x - 0.75 * beta)) * memory).clamp(FAC_MIN, FAC_MAX)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The I law (β = 0) skips `e_prev^β`; the factor keeps the bits of the formula with the
    /// library's `pow(e_prev, 0)`, whatever `e_prev` is (0, subnormal, huge, ∞, NaN).
    #[test]
    fn i_law_without_pow_keeps_the_bits() {
        let prev = [0.0, 5e-324, 1e-10, 0.3, 1.0, 7.0, 1e300, f64::INFINITY, f64::NAN];
        for k in 0..400 {
            let e = 1.07f64.powi(k - 200);
            for &p in &prev {
                let x = 0.2;
                let formula = (SAFETY * e.powf(-(x - 0.75 * 0.0)) * p.powf(0.0)).clamp(FAC_MIN, FAC_MAX);
                assert_eq!(pi_factor(e, p, x, 0.0).to_bits(), formula.to_bits(), "e = {e:e}, e_prev = {p:e}");
            }
        }
    }
}
