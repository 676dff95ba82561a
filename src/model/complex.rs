//! A small complex-number type for the phasor arithmetic of the electrical components
//! (docs/model.md §8–§4). Only what the network and machine equations need; no dependency.
//!
//! Nothing here panics: division by zero follows IEEE 754 (it gives infinities or NaN),
//! and the callers guard the denominators that can vanish.

use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub};

/// `√(a² + b²)`: the plain formula (the model's per-unit and SI magnitudes are far from
/// the limits of `f64`), with libm's `hypot` — exact to the last bit, but several times
/// slower, and called in every right-hand side — only where the squares over- or underflow.
pub fn modulus(a: f64, b: f64) -> f64 {
    let s = (a * a + b * b).sqrt();
    if s.is_finite() && s > 1e-150 {
        s
    } else {
        a.hypot(b)
    }
}

/// A complex number `re + j·im` (a phasor in per unit, or a per-unit admittance).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct C64 {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl C64 {
    /// 0.
    pub const ZERO: C64 = C64 { re: 0.0, im: 0.0 };
    /// 1.
    pub const ONE: C64 = C64 { re: 1.0, im: 0.0 };
    /// The imaginary unit j.
    pub const J: C64 = C64 { re: 0.0, im: 1.0 };

    /// `re + j·im`.
    pub const fn new(re: f64, im: f64) -> C64 {
        C64 { re, im }
    }

    /// A real number.
    pub const fn real(re: f64) -> C64 {
        C64 { re, im: 0.0 }
    }

    /// `r·e^{jθ}` (θ in rad).
    pub fn from_polar(r: f64, theta: f64) -> C64 {
        C64 { re: r * theta.cos(), im: r * theta.sin() }
    }

    /// Complex conjugate `re − j·im`.
    pub fn conj(self) -> C64 {
        C64 { re: self.re, im: -self.im }
    }

    /// Modulus `|z|` ([`modulus`]: `√(re² + im²)`, `hypot` only where that over- or
    /// underflows).
    pub fn norm(self) -> f64 {
        modulus(self.re, self.im)
    }

    /// `|z|²`.
    pub fn norm_sqr(self) -> f64 {
        self.re * self.re + self.im * self.im
    }

    /// Argument `atan2(im, re)` in (−π, π] (rad).
    pub fn arg(self) -> f64 {
        self.im.atan2(self.re)
    }

    /// `k·z` for a real `k`.
    pub fn scale(self, k: f64) -> C64 {
        C64 { re: k * self.re, im: k * self.im }
    }

    /// `1/z` (IEEE 754 infinities or NaN at `z = 0`).
    pub fn inv(self) -> C64 {
        let d = self.norm_sqr();
        C64 { re: self.re / d, im: -self.im / d }
    }

    /// `j·z` (a rotation by +90°), exact.
    pub fn mul_j(self) -> C64 {
        C64 { re: -self.im, im: self.re }
    }

    /// True when both parts are finite.
    pub fn is_finite(self) -> bool {
        self.re.is_finite() && self.im.is_finite()
    }
}

impl Add for C64 {
    type Output = C64;
    fn add(self, o: C64) -> C64 {
        C64 { re: self.re + o.re, im: self.im + o.im }
    }
}

impl AddAssign for C64 {
    fn add_assign(&mut self, o: C64) {
        self.re += o.re;
        self.im += o.im;
    }
}

impl Sub for C64 {
    type Output = C64;
    fn sub(self, o: C64) -> C64 {
        C64 { re: self.re - o.re, im: self.im - o.im }
    }
}

impl Neg for C64 {
    type Output = C64;
    fn neg(self) -> C64 {
        C64 { re: -self.re, im: -self.im }
    }
}

impl Mul for C64 {
    type Output = C64;
    fn mul(self, o: C64) -> C64 {
        C64 { re: self.re * o.re - self.im * o.im, im: self.re * o.im + self.im * o.re }
    }
}

impl Mul<f64> for C64 {
    type Output = C64;
    fn mul(self, k: f64) -> C64 {
        self.scale(k)
    }
}

impl Div for C64 {
    type Output = C64;
    /// `a/b = a·conj(b)/|b|²`.
    fn div(self, o: C64) -> C64 {
        let d = o.norm_sqr();
        C64 {
            re: (self.re * o.re + self.im * o.im) / d,
            im: (self.im * o.re - self.re * o.im) / d,
        }
    }
}

impl Div<f64> for C64 {
    type Output = C64;
    fn div(self, k: f64) -> C64 {
        C64 { re: self.re / k, im: self.im / k }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: C64, re: f64, im: f64) -> bool {
        (a.re - re).abs() < 1e-12 && (a.im - im).abs() < 1e-12
    }

    #[test]
    fn arithmetic_by_hand() {
        let a = C64::new(3.0, 4.0);
        let b = C64::new(1.0, -2.0);
        assert!(close(a + b, 4.0, 2.0));
        assert!(close(a - b, 2.0, 6.0));
        // (3 + 4j)(1 − 2j) = 3 − 6j + 4j − 8j² = 11 − 2j
        assert!(close(a * b, 11.0, -2.0));
        // (3 + 4j)/(1 − 2j) = (3 + 4j)(1 + 2j)/5 = (3 + 6j + 4j − 8)/5 = −1 + 2j
        assert!(close(a / b, -1.0, 2.0));
        assert!(close(a.conj(), 3.0, -4.0));
        assert!(close(-a, -3.0, -4.0));
        assert!(close(a.scale(0.5), 1.5, 2.0));
        assert!(close(a * 2.0, 6.0, 8.0));
        assert!(close(a / 2.0, 1.5, 2.0));
        // 1/(3 + 4j) = (3 − 4j)/25
        assert!(close(a.inv(), 0.12, -0.16));
        assert!(close(a.mul_j(), -4.0, 3.0));
        assert!(close(a.mul_j(), (C64::J * a).re, (C64::J * a).im));
        let mut c = a;
        c += b;
        assert!(close(c, 4.0, 2.0));
    }

    #[test]
    fn norm_arg_polar() {
        let a = C64::new(3.0, 4.0);
        assert!((a.norm() - 5.0).abs() < 1e-15);
        assert!((a.norm_sqr() - 25.0).abs() < 1e-15);
        assert!((a.arg() - (4.0f64).atan2(3.0)).abs() < 1e-15);
        let p = C64::from_polar(2.0, std::f64::consts::FRAC_PI_6);
        assert!(close(p, 3.0f64.sqrt(), 1.0));
        let q = C64::from_polar(5.0, a.arg());
        assert!(close(q, 3.0, 4.0));
        // z·conj(z) = |z|²
        assert!(close(a * a.conj(), 25.0, 0.0));
    }

    #[test]
    fn division_by_zero_does_not_panic() {
        let z = C64::ONE / C64::ZERO;
        assert!(!z.is_finite());
        assert!(C64::ONE.is_finite());
    }
}
