//! Suction of a tunnel thruster under way: the interaction of the jet with the ship's forward
//! speed, (P17)–(P21) of Yarovenko, Chernikov, Schumylo and Zaritska, "Mathematical model of
//! transient modes of electric ships' propulsion complexes with thrusters", extended above the
//! fits' range m ≤ 1 by a recovery toward the undisturbed thrust (docs/model.md §11.4).
//!
//! The speed ratio is `m = v/v_s` (P17) with the ship's speed through the water v and the jet
//! speed v_s. The default jet speed is the momentum value `v_s = √(T_Th/(ρ A_0))` (the
//! thrust as the jet's momentum flux, T = ρ A_0 v_s²): the published tunnel-thruster tests
//! give the ratios against ship speed over jet outflow speed (Beveridge 1971, reviewing
//! Taniguchi 1964 and Chislett and Bjørheden 1966; Nienhuis 1992), and with this outflow speed
//! the paper's 3–5 kn statement holds (docs/model.md §11.4). `thruster::forces` chooses it;
//! this file only maps m to the two ratios.
//!
//! * `m ≤ 1`: the paper's fits as printed, (P19) for `T̄⁰ = (T_Th − ΔT)/T_Th` (clipped to
//!   [0, 1]; it gives 1.037 at m = 0) and (P21) for the suction point `h̄_c`.
//! * `1 < m < m_rec`: the suction share `s = 1 − T̄⁰` falls from its (P19) value and slope at
//!   m = 1 to 0 with zero slope at `m_rec` (a cubic Hermite segment: C¹ at both ends); the
//!   suction point is held at (P21)'s value at m = 1 (0.053 L forward of G).
//! * `m ≥ m_rec`: no suction, `T̄⁰ = 1`: the undisturbed thrust and moment.
//!
//! Default `m_rec = 1.5`, from Chislett and Bjørheden (1966) (model tests at the Hydro- og
//! Aerodynamisk Laboratorium, Lyngby; Int. Shipbuilding Progress 14, 1967): for a 60 000 dwt
//! tanker with a 1500 hp bow thruster the turning moment falls to 50 % at 4 kn and "reaches
//! the zero speed value" at 15 kn. At this model's sizing (25 m/s tip speed, v_s = 5.12 m/s
//! for every thruster so sized) 4 kn is m = 0.40, where (P18)+(P21) give 0.55 for a bow
//! thruster at 0.45 L, and 15 kn is m = 1.51. The tanker's jet speed is not published in that
//! summary: the mapping from knots to m assumes its thruster was sized like this model's.

use crate::model::math::clamp;

/// Default `m_rec`: the speed ratio at which the suction has vanished (1), see the module doc.
pub const M_REC_DEFAULT: f64 = 1.5;

/// Largest speed ratio reported (1): m is held here as v_s → 0 with the ship under way (far
/// beyond any `m_rec`, so the ratios are already the undisturbed ones; the thrust is 0 there).
pub const M_MAX: f64 = 10.0;

/// (P17) `m = v/v_s` (1) from the ship's speed `v` (m/s, magnitude) and the jet speed `v_s`
/// (m/s): 0 at `v = 0` whatever `v_s`, held to [`M_MAX`] (v_s → 0 with v > 0 gives M_MAX).
pub fn speed_ratio(v: f64, v_s: f64) -> f64 {
    if v.is_nan() || v <= 0.0 {
        0.0
    } else if v < v_s * M_MAX {
        v / v_s
    } else {
        M_MAX
    }
}

/// (P19) as printed, `−1.7191 m⁴ + 1.6259 m³ + 2.3692 m² − 2.8864 m + 1.0373` (1), unclipped.
pub fn t0_fit(m: f64) -> f64 {
    (((-1.7191 * m + 1.6259) * m + 2.3692) * m - 2.8864) * m + 1.0373
}

/// Slope d(P19)/dm (1).
fn t0_fit_slope(m: f64) -> f64 {
    ((-6.8764 * m + 4.8777) * m + 4.7384) * m - 2.8864
}

/// Relative resulting side force `T̄⁰` (1) in [0, 1] at the speed ratio `m`: (P19) on
/// [0, 1], the recovery on (1, m_rec), 1 from `m_rec` on (`m_rec > 1`; see the module doc).
pub fn t0_rel(m: f64, m_rec: f64) -> f64 {
    if m <= 1.0 {
        return clamp(t0_fit(m.max(0.0)), 0.0, 1.0);
    }
    if m >= m_rec {
        return 1.0;
    }
    // Cubic Hermite on t ∈ [0, 1] for s = 1 − T̄⁰: s(0) = s_1, s'(0) = −(P19)'(1), s(1) = 0,
    // s'(1) = 0 (derivatives per unit of m, scaled by the interval h = m_rec − 1).
    let h = m_rec - 1.0;
    let t = (m - 1.0) / h;
    let s1 = 1.0 - t0_fit(1.0);
    let ds1 = -t0_fit_slope(1.0) * h;
    let h00 = (1.0 + 2.0 * t) * (1.0 - t) * (1.0 - t);
    let h10 = t * (1.0 - t) * (1.0 - t);
    clamp(1.0 - (h00 * s1 + h10 * ds1), 0.0, 1.0)
}

/// (P21) Distance of the suction force's point from G toward the thruster, as a fraction of
/// L: `h̄_c = 0.461 − 0.408 m` (1), `m` held to [0, 1] (above, the point stays where the fit
/// leaves it, 0.053, while the suction itself vanishes). Unsigned; `thruster::forces` gives it
/// the side of the thruster and keeps it between the thruster and G.
pub fn h_c_rel(m: f64) -> f64 {
    0.461 - 0.408 * clamp(m, 0.0, 1.0)
}

/// (P20) The paper's direct fit of the relative moment `M̄⁰ = M/(T_Th h_h)` (1) of a bow
/// thruster: `−4.1084 m⁴ + 6.0548 m³ − 0.3785 m² − 1.699 m + 1.0403`, `m` held to [0, 1].
/// Not used by `thruster::forces` (the suction-point form (P18) with (P21) holds for any
/// thruster position); kept for comparison. Its least value is 0.5806 (at m = 0.425).
pub fn m0_rel_p20(m: f64) -> f64 {
    let m = clamp(m, 0.0, 1.0);
    (((-4.1084 * m + 6.0548) * m - 0.3785) * m - 1.699) * m + 1.0403
}

/// (P18) The relative moment `M̄⁰ = (T_Th h_h − ΔT h_c)/(T_Th h_h)` (1) of a thruster at the
/// unsigned distance `h_h` (fraction of L) from G, from the suction model at `m`.
pub fn m0_rel(m: f64, m_rec: f64, h_h: f64) -> f64 {
    let h_c = h_c_rel(m).min(h_h);
    1.0 - (1.0 - t0_rel(m, m_rec)) * h_c / h_h
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    /// (P19) and (P21) as printed on [0, 1], values by hand.
    #[test]
    fn fits_as_printed() {
        assert_eq!(t0_rel(0.0, 1.5), 1.0); // 1.0373 clipped
        // m = 0.5: −0.1074438 + 0.2032375 + 0.5923 − 1.4432 + 1.0373 = 0.2821937.
        assert!(close(t0_rel(0.5, 1.5), 0.2821937, 1e-7));
        // m = 1: −1.7191 + 1.6259 + 2.3692 − 2.8864 + 1.0373 = 0.4269.
        assert!(close(t0_rel(1.0, 1.5), 0.4269, 1e-12));
        assert!(close(h_c_rel(0.5), 0.257, 1e-12) && close(h_c_rel(3.0), 0.053, 1e-12));
        assert!(close(m0_rel_p20(0.5), 0.59625, 1e-5));
        // The slope against a central difference of the printed polynomial.
        for m in [0.2, 0.7, 1.0] {
            let d = (t0_fit(m + 1e-6) - t0_fit(m - 1e-6)) / 2e-6;
            assert!(close(t0_fit_slope(m), d, 1e-7), "{m}");
        }
    }

    /// Above m = 1: C¹ at both joints, no suction from m_rec on, and the least T̄⁰ of the
    /// recovery not below (P19)'s value at m = 1 by more than the small bump of the segment.
    #[test]
    fn recovery_above_the_fits() {
        for m_rec in [1.2, 1.5, 3.0] {
            let e = 1e-7;
            assert!(close(t0_rel(1.0 + e, m_rec), t0_rel(1.0, m_rec), 1e-6));
            let right = (t0_rel(1.0 + 2.0 * e, m_rec) - t0_rel(1.0 + e, m_rec)) / e;
            assert!(close(right, t0_fit_slope(1.0), 1e-4), "{right}");
            let left = (t0_rel(m_rec - e, m_rec) - t0_rel(m_rec - 2.0 * e, m_rec)) / e;
            assert!(left.abs() < 1e-4, "{left}");
            assert_eq!(t0_rel(m_rec, m_rec), 1.0);
            assert_eq!(t0_rel(M_MAX, m_rec), 1.0);
            let mut last = t0_rel(1.0, m_rec);
            let mut least = last;
            for i in 1..=1000 {
                let m = 1.0 + (m_rec - 1.0) * i as f64 / 1000.0;
                let t = t0_rel(m, m_rec);
                least = least.min(t);
                if m > 1.0 + 0.2 * (m_rec - 1.0) {
                    assert!(t >= last, "m_rec {m_rec}, m {m}: not recovering");
                }
                last = t;
            }
            assert!(least > 0.4269 - 0.02 * (m_rec - 1.0), "{least}");
            // The moment of a bow thruster at 0.45 L comes back to 1 with the force.
            assert!(close(m0_rel(m_rec, m_rec, 0.45), 1.0, 1e-12));
        }
    }

    /// The paper's statement at 3, 4 and 5 kn with the momentum jet speed of this model's
    /// thrusters (5.12 m/s, `thruster::tests::p8_vs_p11`): force 0.25 … 0.44, moment ≤ 0.60,
    /// the least moment between 3 and 5 kn.
    #[test]
    fn paper_statement_at_3_to_5_knots() {
        let v_s = 5.12;
        let kn = 1852.0 / 3600.0;
        for v_kn in [3.0, 4.0, 5.0] {
            let m = speed_ratio(v_kn * kn, v_s);
            let (f, mm) = (t0_rel(m, M_REC_DEFAULT), m0_rel(m, M_REC_DEFAULT, 0.45));
            assert!((0.25..=0.44).contains(&f), "{v_kn} kn: force {f}");
            assert!(mm <= 0.60, "{v_kn} kn: moment {mm}");
        }
        let (mut worst, mut at) = (f64::INFINITY, 0.0);
        for i in 0..=1500 {
            let v_kn = i as f64 * 0.01;
            let mm = m0_rel(speed_ratio(v_kn * kn, v_s), M_REC_DEFAULT, 0.45);
            if mm < worst {
                (worst, at) = (mm, v_kn);
            }
        }
        assert!((3.0..=5.0).contains(&at), "least moment {worst} at {at} kn");
        // (P20) never goes below 0.58: the paper's "≤ 50 %" cannot be met by its own fit.
        let least_p20 = (0..=1000).map(|i| m0_rel_p20(i as f64 / 1000.0)).fold(f64::INFINITY, f64::min);
        assert!(close(least_p20, 0.5806, 1e-4), "{least_p20}");
    }

    #[test]
    fn speed_ratio_limits() {
        assert_eq!(speed_ratio(0.0, 0.0), 0.0);
        assert_eq!(speed_ratio(f64::NAN, 1.0), 0.0);
        assert_eq!(speed_ratio(1.0, 0.0), M_MAX);
        assert_eq!(speed_ratio(1.0, 1e-300), M_MAX);
        assert!(close(speed_ratio(2.0, 4.0), 0.5, 1e-15));
    }
}
