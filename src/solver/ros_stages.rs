//! The vector arithmetic of a ROS34PW2 stage ([`rosenbrock`](super::rosenbrock)) in the
//! variables `u` of [`Transformed`]: each stage's argument and its linear system's
//! right-hand side in one pass over the components, the sums in the tableau's order.

#![allow(clippy::needless_range_loop)] // component indices, as the formulas write them

use super::ros_tableau::{GAMMA, TRANSFORMED};
#[cfg(doc)]
use super::ros_tableau::Transformed;

/// The argument of stage `s ≥ 1`: `y + Σ_{j<s} ã_sj u_j` into `out` (one pass).
#[inline]
pub(super) fn stage_argument<const N: usize>(s: usize, y: &[f64; N], u: &[[f64; N]; 4], out: &mut [f64; N]) {
    let a = &TRANSFORMED.a[s];
    let [u0, u1, u2, _] = u;
    match s {
        1 => {
            for i in 0..N {
                out[i] = y[i] + a[0] * u0[i];
            }
        }
        2 => {
            for i in 0..N {
                out[i] = y[i] + a[0] * u0[i] + a[1] * u1[i];
            }
        }
        _ => {
            for i in 0..N {
                out[i] = y[i] + a[0] * u0[i] + a[1] * u1[i] + a[2] * u2[i];
            }
        }
    }
}

/// The right-hand side of stage `s`'s linear system into `u[s]`:
/// `hγ f + γ Σ_{j<s} c_sj u_j + ft · f_t` (`ft = h²γγ_s`; one pass). `FT` false: `f_t` is 0
/// (an autonomous system, [`System::autonomous`](super::System::autonomous)) and its term
/// is left out (`v + ft·0 = v` but for the sign of a zero `v`).
#[inline]
pub(super) fn stage_rhs<const N: usize, const FT: bool>(
    s: usize,
    hg: f64,
    ft: f64,
    f: &[f64; N],
    f_t: &[f64; N],
    u: &mut [[f64; N]; 4],
) {
    let c = &TRANSFORMED.c[s];
    let [u0, u1, u2, u3] = u;
    let with_ft = |v: f64, i: usize| if FT { v + ft * f_t[i] } else { v };
    match s {
        0 => {
            for i in 0..N {
                u0[i] = with_ft(hg * f[i] + GAMMA * 0.0, i);
            }
        }
        1 => {
            for i in 0..N {
                u1[i] = with_ft(hg * f[i] + GAMMA * (0.0 + c[0] * u0[i]), i);
            }
        }
        2 => {
            for i in 0..N {
                u2[i] = with_ft(hg * f[i] + GAMMA * (0.0 + c[0] * u0[i] + c[1] * u1[i]), i);
            }
        }
        _ => {
            for i in 0..N {
                let acc = 0.0 + c[0] * u0[i] + c[1] * u1[i] + c[2] * u2[i];
                u3[i] = with_ft(hg * f[i] + GAMMA * acc, i);
            }
        }
    }
}
