//! Small numerical helpers shared by the components (the habit of Fossen's `gnc.py`): each
//! never panics, whatever the input.

use super::error::ModelError;

/// `x` limited to `[lo, hi]` (`lo <= hi`); a NaN `x` gives `lo`. Unlike `f64::clamp` it
/// does not panic on unvalidated limits.
pub fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    x.max(lo).min(hi)
}

/// Sign with `sgn(0) = 0` (`f64::signum` gives ±1 at ±0); NaN gives 0.
pub fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Reads a non-finite input as 0, so that the model path returns finite values.
pub fn finite_or_zero(x: f64) -> f64 {
    if x.is_finite() {
        x
    } else {
        0.0
    }
}

/// `x.rem_euclid(m)` for a modulus `m > 0`, bit for bit, without the `fmod` call when
/// `|x| < m`: there `x % m` is `x` exactly (fmod is exact and the
/// quotient truncates to 0), so only the sign fix-up `r + m` of `f64::rem_euclid` remains.
pub fn rem_euclid(x: f64, m: f64) -> f64 {
    let r = if x.abs() < m { x } else { x % m };
    if r < 0.0 {
        r + m
    } else {
        r
    }
}

/// `x.sin_cos()`, bit for bit, with the exact value `(x, 1)` at `x = ±0` without the library
/// call (IEEE 754 and C's Annex F: sin(±0) = ±0, cos(±0) = 1): an angle that is exactly zero
/// (pods at zero azimuth, as in a straight run) costs one compare.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x == 0.0 {
        (x, 1.0)
    } else {
        x.sin_cos()
    }
}

/// `x.sin()`, bit for bit, with `sin(±0) = ±0` without the library call ([`sin_cos`]).
#[inline]
pub fn sin(x: f64) -> f64 {
    if x == 0.0 {
        x
    } else {
        x.sin()
    }
}

/// Checks that a parameter (by its name) is finite and > 0.
pub fn positive(name: &'static str, v: f64) -> Result<(), ModelError> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(ModelError::param(name, v, "must be finite and > 0"))
    }
}

/// Checks that parameter `name` = `v` is finite and ≥ 0 (the same error as [`positive`]).
pub fn non_negative(name: &'static str, v: f64) -> Result<(), ModelError> {
    if v >= 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(ModelError::param(name, v, "must be finite and >= 0"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn helpers_on_ordinary_and_odd_inputs() {
        assert_eq!(clamp(2.0, -1.0, 1.0), 1.0);
        assert_eq!(clamp(-2.0, -1.0, 1.0), -1.0);
        assert_eq!(clamp(0.25, -1.0, 1.0), 0.25);
        assert_eq!(clamp(f64::NAN, -1.0, 1.0), -1.0);
        assert_eq!((sgn(-3.0), sgn(0.0), sgn(-0.0), sgn(2.0), sgn(f64::NAN)), (-1.0, 0.0, 0.0, 1.0, 0.0));
        assert_eq!(finite_or_zero(f64::INFINITY), 0.0);
        assert_eq!(finite_or_zero(f64::NAN), 0.0);
        assert_eq!(finite_or_zero(-7.5), -7.5);
        assert_eq!(positive("x.a", 1.0), Ok(()));
        assert_eq!(positive("x.a", 0.0).unwrap_err().to_string(), "parameter x.a = 0: must be finite and > 0");
        assert!(positive("x.a", f64::NAN).is_err() && positive("x.a", f64::INFINITY).is_err());
    }

    /// `rem_euclid` has the bits of `f64::rem_euclid` on both sides of its shortcut: the
    /// signed zeros, values next to ±m, multiples of m, huge, tiny and non-finite inputs, and a
    /// sweep of [−20, 20).
    #[test]
    fn rem_euclid_has_the_bits_of_std() {
        let m = 2.0 * std::f64::consts::PI;
        let below = f64::from_bits(m.to_bits() - 1);
        let mut xs = vec![0.0, -0.0, m, -m, below, -below, 2.0 * m, -3.0 * m, 1e300, -1e300, 5e-324, -5e-324];
        xs.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MIN_POSITIVE, -f64::MIN_POSITIVE]);
        xs.extend((0..40_000).map(|i| -20.0 + i as f64 * 1e-3 + 1e-9));
        for &x in &xs {
            let (a, b) = (rem_euclid(x, m), x.rem_euclid(m));
            assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()), "x = {x:e}: {a:e} vs {b:e}");
        }
    }

    /// `sin_cos` and `sin` have the bits of the library's on both sides of their shortcut
    /// (the signed zeros, the smallest subnormals and normals, a sweep of [−20, 20)).
    #[test]
    fn sin_cos_has_the_bits_of_std() {
        let mut xs = vec![0.0, -0.0, 5e-324, -5e-324, f64::MIN_POSITIVE, -f64::MIN_POSITIVE, 1e-300, 1.0, -1.0];
        xs.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
        xs.extend((0..40_000).map(|i| -20.0 + i as f64 * 1e-3 + 1e-9));
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        for &x in &xs {
            let ((s, c), (s0, c0)) = (sin_cos(x), x.sin_cos());
            assert!(same(s, s0) && same(c, c0) && same(sin(x), x.sin()), "x = {x:e}");
        }
        assert_eq!((sin_cos(-0.0).0.to_bits(), sin(-0.0).to_bits()), ((-0.0f64).to_bits(), (-0.0f64).to_bits()));
    }
}
