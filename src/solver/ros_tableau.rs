//! The ROS34PW2 tableau (J. Rang, L. Angermann, "New Rosenbrock W-methods of order 3 for
//! partial differential algebraic equations of index 1", BIT Numer. Math. 45 (2005) 761–787)
//! and its transformed form: the constants that both the method
//! ([`rosenbrock`](super::rosenbrock)) and its stages' arithmetic
//! (`ros_stages.rs`) read, so neither imports the other.

#![allow(clippy::excessive_precision)] // the digits as published

/// Diagonal γ of ROS34PW2.
pub const GAMMA: f64 = 4.358_665_215_084_590_0e-1;
/// `a_ij` (strictly lower triangular).
#[rustfmt::skip]
pub const A: [[f64; 4]; 4] = [
    [0.0, 0.0, 0.0, 0.0],
    [8.717_330_430_169_180_1e-1, 0.0, 0.0, 0.0],
    [8.445_706_001_536_942_3e-1, -1.129_906_423_648_418_5e-1, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];
/// `γ_ij` (strictly lower triangular; the diagonal is [`GAMMA`]).
#[rustfmt::skip]
pub const G: [[f64; 4]; 4] = [
    [0.0, 0.0, 0.0, 0.0],
    [-8.717_330_430_169_180_1e-1, 0.0, 0.0, 0.0],
    [-9.033_805_701_304_408_2e-1, 5.418_067_238_809_532_6e-2, 0.0, 0.0],
    [2.421_238_070_609_534_6e-1, -1.223_250_583_904_514_7, 5.452_602_553_351_021_4e-1, 0.0],
];
/// Weights `b_i` of the order-3 solution.
pub const B: [f64; 4] = [2.421_238_070_609_534_6e-1, -1.223_250_583_904_514_7, 1.545_260_255_335_102_0, 4.358_665_215_084_590_0e-1];
/// Weights `b̂_i` of the embedded order-2 solution.
pub const B_HAT: [f64; 4] = [3.781_090_314_581_936_9e-1, -9.604_229_221_242_317_8e-2, 0.5, 2.179_332_607_542_295_0e-1];
/// The tableau in the variables `u_i = Σ_{j≤i} γ_ij k_j` (`γ_ii = γ`; Γ = (γ_ij), `k = Γ⁻¹u`),
/// in which a stage needs no product with `J` (Hairer, Wanner, "Solving Ordinary
/// Differential Equations II", §IV.7, (7.25)–(7.27)):
///
/// ```text
/// (I − hγJ) u_i = hγ f(t + α_i h, y + Σ_{j<i} ã_ij u_j) + γ Σ_{j<i} c_ij u_j + h²γγ_i f_t
/// y1 = y + Σ m_i u_i,   err = Σ e_i u_i
/// ```
///
/// with `ã = AΓ⁻¹`, `c = diag(1/γ) − Γ⁻¹` (strictly lower), `m = bΓ⁻¹`, `e = (b − b̂)Γ⁻¹`.
/// The same `W` stands in both places of the original stage equation, so a W-method stays
/// one: with factors of `I − h'γJ` for a step `h` the method uses `W = (h'/h)·J`.
#[derive(Clone, Copy, Debug)]
pub struct Transformed {
    /// `ã_ij`.
    pub a: [[f64; 4]; 4],
    /// `c_ij` (j < i).
    pub c: [[f64; 4]; 4],
    /// `m_i`.
    pub m: [f64; 4],
    /// `e_i`.
    pub e: [f64; 4],
}

/// `Γ⁻¹` by forward substitution (Γ lower triangular, diagonal [`GAMMA`], below it [`G`]).
const fn gamma_inverse() -> [[f64; 4]; 4] {
    let mut inv = [[0.0; 4]; 4];
    let mut col = 0;
    while col < 4 {
        let mut i = 0;
        while i < 4 {
            let mut s = if i == col { 1.0 } else { 0.0 };
            let mut j = 0;
            while j < i {
                s -= G[i][j] * inv[j][col];
                j += 1;
            }
            inv[i][col] = s / GAMMA;
            i += 1;
        }
        col += 1;
    }
    inv
}

/// The [`Transformed`] tableau of ROS34PW2 from [`A`], [`G`], [`B`], [`B_HAT`].
const fn transformed() -> Transformed {
    let inv = gamma_inverse();
    let mut t = Transformed { a: [[0.0; 4]; 4], c: [[0.0; 4]; 4], m: [0.0; 4], e: [0.0; 4] };
    let mut i = 0;
    while i < 4 {
        let mut j = 0;
        while j < 4 {
            let mut k = 0;
            while k < 4 {
                t.a[i][j] += A[i][k] * inv[k][j];
                k += 1;
            }
            if j < i {
                t.c[i][j] = -inv[i][j];
            }
            t.m[j] += B[i] * inv[i][j];
            t.e[j] += (B[i] - B_HAT[i]) * inv[i][j];
            j += 1;
        }
        i += 1;
    }
    t
}

/// ROS34PW2 in the variables `u` ([`Transformed`]).
pub const TRANSFORMED: Transformed = transformed();

/// Nodes `α_i = Σ_j a_ij`.
pub(super) fn alpha(i: usize) -> f64 {
    A[i].iter().sum()
}

/// `γ_i = γ + Σ_{j<i} γ_ij`.
pub(super) fn gamma_sum(i: usize) -> f64 {
    GAMMA + G[i].iter().sum::<f64>()
}
