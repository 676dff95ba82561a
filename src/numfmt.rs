//! Numbers in messages: [`G`], the `%g`-like form of an `f64` that every log line of the FMU
//! uses for the values it reports (times, step sizes, refused values).
//!
//! Rust's `{}` prints an `f64` in fixed-point notation only: `1e-300` becomes a string of 302
//! digits, `1e300` one of 301. `G` prints the same shortest digits that read back to the same
//! double (what `{}` and `{:e}` print), switching to exponent notation as C's `%g` does, with
//! the threshold of `%.17g` (17 significant digits, the most an `f64` needs):
//! * fixed-point when the decimal exponent `X` satisfies `−4 ≤ X < 17`: `100`, `0.0001`,
//!   `14.999999999999725`, `1e16` as `10000000000000000`;
//! * otherwise exponent notation with C's exponent (sign, at least two digits): `1e-300`,
//!   `1e-05`, `-2.5e-07`, `1e+17`;
//! * `0`, `-0`, `NaN`, `inf`, `-inf` as Rust writes them.
//!
//! Unlike `%g` no digit is ever dropped (the printed number reads back to the same double).

use std::fmt;

/// An `f64` displayed in the `%g`-like form of the module documentation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct G(pub f64);

impl fmt::Display for G {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if !x.is_finite() || x == 0.0 {
            return write!(f, "{x}");
        }
        let sci = format!("{x:e}"); // shortest round-trip digits: "d.ddde±X"
        let Some((mantissa, exp)) = sci.split_once('e') else { return write!(f, "{x}") };
        let Ok(e) = exp.parse::<i32>() else { return write!(f, "{x}") };
        if (-4..17).contains(&e) {
            write!(f, "{x}")
        } else {
            let sign = if e < 0 { '-' } else { '+' };
            write!(f, "{mantissa}e{sign}{:02}", e.unsigned_abs())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::G;

    #[test]
    fn g_form_of_numbers() {
        let cases: [(f64, &str); 18] = [
            (1e-300, "1e-300"),
            (100.0, "100"),
            (14.999999999999725, "14.999999999999725"),
            (0.0001, "0.0001"),
            (1e-5, "1e-05"),
            (-2.5e-7, "-2.5e-07"),
            (1e-12, "1e-12"),
            (1e16, "10000000000000000"),
            (1e17, "1e+17"),
            (1.2345e20, "1.2345e+20"),
            (f64::MAX, "1.7976931348623157e+308"),
            (5e-324, "5e-324"),
            (0.1, "0.1"),
            (-0.5, "-0.5"),
            (0.0, "0"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ];
        for (x, want) in cases {
            assert_eq!(G(x).to_string(), want, "{x:e}");
        }
        // No digit dropped: the text reads back to the same double.
        for x in [1.0 / 3.0, 1e-300 / 3.0, 2f64.powi(70) / 3.0, 100.000000000001, -std::f64::consts::PI * 1e-9] {
            let s = G(x).to_string();
            assert_eq!(s.parse::<f64>().unwrap(), x, "{s}");
            assert!(s.len() <= 24, "{s}");
        }
    }
}
