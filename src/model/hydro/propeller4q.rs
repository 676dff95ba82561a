//! Four-quadrant open-water characteristics of the main propellers (docs/model.md §10.1),
//! used when `propeller.four_quadrant` is set: thrust and torque over the whole range of the
//! hydrodynamic pitch angle β = atan2(v_A, 0.7 π n D),
//!
//! ```text
//! T = ½ ρ C_T*(β) (v_A² + (0.7 π n D)²) π D²/4,   Q = ½ ρ C_Q*(β) (v_A² + (0.7 π n D)²) π D³/4,
//! C*(β) = Σ_{k=0}^{20} A_k cos kβ + B_k sin kβ,
//! ```
//!
//! the Fourier form in which the Wageningen B-series four-quadrant measurements are published
//! (van Lammeren, van Manen & Oosterveld 1969, "The Wageningen B-screw series", Trans. SNAME
//! 77; 21-term fits for many screws in Roddy, Hess & Faller 2006, "Neural network predictions
//! of the 4-quadrant Wageningen propeller series", NSWCCD-50-TR-2006/004). The coefficient set
//! below is the one used with the thruster data of Smogeli 2006 ("Control of marine
//! propellers", NTNU) in the public NTNU-MCS/MarPowSim code
//! (Example/DrillingRigMSStoolbox/Files/thrusterInit.m), which does not name the screw; other
//! public codes carry the same digits, apparently from Smogeli's thesis (Appendix A, Table A.3),
//! so no independent transcription of the four-quadrant tables was found and quadrants 2–4
//! are unverified (docs/model.md §10.1). In the first quadrant the set agrees with the
//! Wageningen polynomials of Oosterveld & van Oossanen (1975) for B4-70 at P/D = 1.0 within
//! 0.0141 in K_T and 0.00094 in K_Q over J = 0 … 0.9, and that screw is their best fit
//! (electricship.propeller4q_check): K_T(0) = 0.4451, K_Q(0) = 0.0666 (the K_T0, K_Q0 the source
//! states), K_T = 0 between J = 1.0 and 1.1 (`tests::first_quadrant_values`).
//!
//! In per unit of the nominal point (ω̄ = v̄_A = 1 at the advance ratio J_0): with
//! v_A/(n_0 D) = J_0 v̄_A and n/n_0 = ω̄,
//!
//! ```text
//! P̄_e = C_T*(β) (J_0² v̄_A² + (0.7π ω̄)²) / (C_T*(β_0) (J_0² + (0.7π)²)),  β = atan2(J_0 v̄_A, 0.7π ω̄),
//! ```
//!
//! the same for M̄_P with C_Q*. The nominal point is exact; every quantity is continuous through
//! ω̄ = 0 and v̄_A = 0 (a smooth function of β times a speed squared; 0 at rest, no division by
//! n). A locked screw (ω̄ = 0) moving ahead gets a drag, C_T*(90°) < 0. The sign conventions
//! are the first-quadrant model's (`propeller.rs`): the load torque has the sign of ω̄ when it
//! opposes the rotation.

use std::f64::consts::PI;

/// Number of Fourier terms (k = 0 … 20).
pub const N_TERMS: usize = 21;

/// A_k of C_T*.
#[rustfmt::skip]
const A_T: [f64; N_TERMS] = [
    2.5350E-02, 1.7820E-01, 1.4674E-02, 2.8054E-02, -1.6328E-02, -5.3041E-02, 6.0605E-04,
    3.6823E-02, -2.5429E-03, -1.7680E-02, 2.7331E-03, 2.1436E-02, -2.4782E-03, 1.2317E-03,
    5.0980E-03, 7.8076E-03, -3.7816E-03, 3.5353E-03, 5.3014E-03, 2.1940E-03, -2.8306E-03,
];
/// B_k of C_T*.
#[rustfmt::skip]
const B_T: [f64; N_TERMS] = [
    0.0, -7.4777E-01, -1.3822E-02, 1.0077E-01, -1.1318E-02, 4.7186E-02, 1.0666E-02,
    -9.0239E-03, -7.8452E-03, 2.3941E-02, 8.0787E-03, -1.4942E-04, -3.1925E-03, 9.2620E-03,
    1.5527E-03, -6.5683E-03, -6.1655E-04, 5.1033E-03, -6.0263E-04, -8.2244E-03, -6.3789E-04,
];
/// A_k of C_Q*.
#[rustfmt::skip]
const A_Q: [f64; N_TERMS] = [
    2.4645E-03, 2.6718E-02, 1.6056E-03, 6.5822E-03, -2.2497E-03, -7.8062E-03, 2.4126E-04,
    6.1475E-03, -1.6065E-03, -3.3291E-03, 1.2311E-03, 3.1123E-03, -1.2559E-03, 1.3948E-03,
    8.8397E-04, 5.0358E-05, -7.9990E-04, 1.3345E-03, 1.1928E-03, -1.3556E-04, -7.0825E-04,
];
/// B_k of C_Q*.
#[rustfmt::skip]
const B_Q: [f64; N_TERMS] = [
    0.0, -1.1081E-01, 1.5909E-04, 1.6455E-02, -2.0601E-03, 8.5343E-03, 8.7856E-04,
    -3.1327E-03, -9.6650E-04, 4.3190E-03, 1.2453E-03, 9.5986E-05, -7.9986E-04, 1.5073E-03,
    2.4595E-04, -1.6918E-03, 5.1603E-04, 1.1504E-03, -4.7976E-04, -1.4566E-03, 2.3280E-04,
];

/// 0.7 π: the blade section speed at 0.7 R per n D.
const K07: f64 = 0.7 * PI;

/// `(C_T*(β), C_Q*(β))`.
pub fn coefficients(beta: f64) -> (f64, f64) {
    let (mut ct, mut cq) = (0.0, 0.0);
    for k in 0..N_TERMS {
        let (s, c) = (k as f64 * beta).sin_cos();
        ct += A_T[k] * c + B_T[k] * s;
        cq += A_Q[k] * c + B_Q[k] * s;
    }
    (ct, cq)
}

/// Open-water `(K_T, K_Q)` at an advance ratio `j` ≥ 0 (ahead), for the checks and docs:
/// `K = C*(β) (π/8) (J² + (0.7π)²)`.
pub fn kt_kq(j: f64) -> (f64, f64) {
    let (ct, cq) = coefficients(j.atan2(K07));
    let f = PI / 8.0 * (j * j + K07 * K07);
    (ct * f, cq * f)
}

/// `(P̄_e, M̄_P)` per unit of the nominal point (ω̄ = v̄_A = 1 at advance ratio `j0` > 0), from
/// the shaft speed `omega_pu` and the advance speed `v_a_pu` (both signed; finite).
pub fn thrust_torque(j0: f64, omega_pu: f64, v_a_pu: f64) -> (f64, f64) {
    let (y, x) = (j0 * v_a_pu, K07 * omega_pu);
    let v2 = y * y + x * x;
    if v2 == 0.0 {
        return (0.0, 0.0);
    }
    let (ct0, cq0) = coefficients(j0.atan2(K07));
    let n2 = j0 * j0 + K07 * K07;
    let (ct, cq) = coefficients(y.atan2(x));
    (ct * v2 / (ct0 * n2), cq * v2 / (cq0 * n2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_quadrant_values() {
        // the source's K_T0, K_Q0 and a B4-70-like zero-thrust advance ratio
        let (kt0, kq0) = kt_kq(0.0);
        assert!((kt0 - 0.4451).abs() < 1e-4 && (kq0 - 0.0666).abs() < 1e-4, "{kt0} {kq0}");
        let (kt1, _) = kt_kq(1.0);
        let (kt11, _) = kt_kq(1.1);
        assert!(kt1 > 0.0 && kt11 < 0.0, "K_T(1.0) = {kt1}, K_T(1.1) = {kt11}");
        // monotone fall over the ahead range
        let mut last = f64::INFINITY;
        for i in 0..=10 {
            let (kt, _) = kt_kq(0.1 * i as f64);
            assert!(kt < last);
            last = kt;
        }
    }

    #[test]
    fn nominal_point_is_exact_and_continuous_through_zero() {
        let (t, q) = thrust_torque(0.6, 1.0, 1.0);
        assert!((t - 1.0).abs() < 1e-12 && (q - 1.0).abs() < 1e-12);
        assert_eq!(thrust_torque(0.6, 0.0, 0.0), (0.0, 0.0));
        // through ω̄ = 0 at speed, and through v̄_A = 0 at a turning screw: no jump
        for v in [-1.0, 0.5, 1.0] {
            let (a, qa) = thrust_torque(0.6, 1e-9, v);
            let (b, qb) = thrust_torque(0.6, -1e-9, v);
            assert!((a - b).abs() < 1e-7 && (qa - qb).abs() < 1e-7, "v = {v}");
        }
        for w in [-1.0, 0.4, 1.0] {
            let (a, _) = thrust_torque(0.6, w, 1e-9);
            let (b, _) = thrust_torque(0.6, w, -1e-9);
            assert!((a - b).abs() < 1e-7, "w = {w}");
        }
    }

    #[test]
    fn quadrant_signs() {
        // Q1 bollard: thrust and torque ahead; Q2 crash stop (ω̄ < 0, ahead speed): thrust
        // astern (braking the ship), torque negative (opposes −ω: the motor must drive it);
        // locked screw moving ahead: drag (thrust astern)
        let (t1, q1) = thrust_torque(0.6, 1.0, 0.0);
        assert!(t1 > 1.0 && q1 > 1.0);
        let (t2, q2) = thrust_torque(0.6, -1.0, 1.0);
        assert!(t2 < 0.0 && q2 < 0.0, "{t2} {q2}");
        let (t0, _) = thrust_torque(0.6, 0.0, 1.0);
        assert!(t0 < 0.0, "{t0}");
        // Q3 astern bollard: thrust astern, weaker than ahead
        let (t3, q3) = thrust_torque(0.6, -1.0, 0.0);
        assert!(t3 < 0.0 && -t3 < t1 && q3 < 0.0);
    }
}
