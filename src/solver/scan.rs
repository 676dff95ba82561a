//! Branch-free scans the step makes over whole vectors: the sign changes of the event
//! functions and the first non-finite component of a stage (moved out of `rkm.rs`).

/// Strict sign change of one event function: `< 0` to `≥ 0`, or `> 0` to `≤ 0`.
pub(super) fn crossed(g0: f64, g1: f64) -> bool {
    (g0 < 0.0 && g1 >= 0.0) || (g0 > 0.0 && g1 <= 0.0)
}

/// Whether any event function changed sign between `g0` and `g1`.
/// All pairs tested without a branch per event function (most accepted steps cross none).
pub(super) fn any_crossing(g0: &[f64], g1: &[f64]) -> bool {
    g0.iter().zip(g1.iter()).fold(false, |acc, (&a, &b)| acc | crossed_bits(a, b))
}

/// [`crossed`] without short-circuit evaluation (the same truth table).
#[inline]
fn crossed_bits(g0: f64, g1: f64) -> bool {
    ((g0 < 0.0) & (g1 >= 0.0)) | ((g0 > 0.0) & (g1 <= 0.0))
}

/// Index of the first non-finite component, if any. The test of all components first, without
/// a branch per component (so it vectorizes), as the solver asks it of every stage: a value's
/// exponent bits plus one exponent unit reach the sign bit only when they are all ones (±inf
/// and NaN); the search only when one is not finite.
pub(super) fn first_non_finite(v: &[f64]) -> Option<usize> {
    let any = v.iter().fold(0u64, |a, &x| a | non_finite_bit(x)) >> 63 != 0;
    if any {
        v.iter().position(|x| !x.is_finite())
    } else {
        None
    }
}

/// Bit 63 set iff `x` is ±inf or NaN (its exponent bits plus one exponent unit reach the sign
/// bit only when they are all ones); lower bits are noise, or them and test bit 63.
#[inline]
pub(super) fn non_finite_bit(x: f64) -> u64 {
    const EXP: u64 = 0x7ff0_0000_0000_0000;
    const EXP_UNIT: u64 = 0x0010_0000_0000_0000;
    (x.to_bits() & EXP) + EXP_UNIT
}

/// The larger of `a` and `b`, `b` when they compare equal or either is NaN: `f64::max` for
/// operands that are not NaN and not zeros of opposite sign (one compare-and-select, as x86's
/// `maxsd`).
#[inline]
pub(super) fn max_ordered(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `max_ordered` gives `f64::max`'s bits wherever the error norm uses it (operands ≥ +0,
    /// finite or +∞, not NaN), on a grid of magnitudes with ties, subnormals and +∞.
    #[test]
    fn max_ordered_is_f64_max_on_non_negative_operands() {
        let mut v = vec![0.0, f64::MIN_POSITIVE, 5e-324, 1e-300, 0.5, 1.0, 1.0 + f64::EPSILON, 3.0, 1e300, f64::MAX, f64::INFINITY];
        v.extend((0..200).map(|i| 1.37f64.powi(i - 100)));
        for &a in &v {
            for &b in &v {
                assert_eq!(max_ordered(a, b).to_bits(), a.max(b).to_bits(), "max({a:e}, {b:e})");
            }
        }
    }
}
