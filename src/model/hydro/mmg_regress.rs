//! The MMG hull's nonlinear derivatives X′_vv … N′_rrr estimated from the particulars
//! (docs/mmg.md §5), in the prime system of the MMG standard (Yasukawa & Yoshimura 2015):
//! forces on ½ρL d U², moments on ½ρL² d U², v′ = v_m/U, r′ = r L/U.
//!
//! Source: Yoshimura, Y., Masumoto, Y. (2012), "Hydrodynamic database and manoeuvring
//! prediction method with medium high-speed merchant ships and fishing vessels", MARSIM 2012,
//! for eleven of the twelve; the regression variables are C_B B/L, L/B and C_B. The original
//! paper was not at hand: the formulas were read in two independent open-source
//! transcriptions, which agree term by term on these eleven (docs/mmg.md §5 names them).
//! X′_rr: only one transcription of Yoshimura & Masumoto's form was found, so X′_rr is taken
//! from Lee, Rhee et al. (1998), "The prediction of ship's manoeuvring performance in the
//! initial design stage", PRADS 1998, as both transcriptions quote it identically.
//!
//! X′_vr contains the sway added mass m′_y (Yoshimura & Masumoto's form): the caller passes the
//! m′_y in use (estimated or set by the user).
//!
//! The alternative family ([`NonlinearFamily::Lee1998`], `hull.estimate_nonlinear` = 1): Lee,
//! Rhee et al. (1998), as transcribed in the same two sources (docs/mmg.md §5): their X′_vv,
//! X′_rr, N′_rrr (both transcriptions agree), Y′_vvv (only one transcribes Lee's form), Y′_vvr,
//! Y′_vrr, N′_vvr, N′_vrr (only the other has them); where the two transcriptions disagree
//! (X′_vr, Y′_rrr, N′_vvv) or Lee has no term (X′_vvvv), Yoshimura & Masumoto's is kept.
//! [`NonlinearFamily::Lee1998YawYoshimura`] (= 2) takes Yoshimura & Masumoto's N′_vvr and N′_rrr too.

use super::hull::{self, Particulars};
use super::mmg;
use crate::model::error::ModelError;

/// The published regression the nonlinear derivatives come from (`hull.estimate_nonlinear`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NonlinearFamily {
    /// 0: Yoshimura & Masumoto (2012), X′_rr of Lee et al. (1998).
    YoshimuraMasumoto2012,
    /// 1: Lee et al. (1998), Yoshimura & Masumoto's where Lee's form is not unambiguous.
    Lee1998,
    /// 2: as 1 with Yoshimura & Masumoto's N′_vvr and N′_rrr: Lee's, as transcribed, are 10 ×
    /// and 32 × KCS's captive values (docs/mmg.md §5a; chosen on KVLCC2 and KCS). The default:
    /// on the S-175, not used in the choice, the closest of the three (tactical diameter −39 %
    /// against −69 % for 0, docs/mmg.md §5a).
    Lee1998YawYoshimura,
}

impl NonlinearFamily {
    /// The family of `hull.estimate_nonlinear` = `index`.
    pub fn from_index(index: i32) -> Result<Self, ModelError> {
        match index {
            0 => Ok(Self::YoshimuraMasumoto2012),
            1 => Ok(Self::Lee1998),
            2 => Ok(Self::Lee1998YawYoshimura),
            k => Err(ModelError::param(
                "hull.estimate_nonlinear",
                f64::from(k),
                "must be 0 (Yoshimura & Masumoto 2012), 1 (Lee et al. 1998) or 2 (Lee et al. with Yoshimura & \
                 Masumoto's N'_vvr, N'_rrr)",
            )),
        }
    }

    /// The twelve derivatives of this family for `part`, with the sway added mass `m_y`
    /// (m′_y on ½ρL²d, 1) in Yoshimura & Masumoto's X′_vr.
    pub fn nonlinear(self, part: &Particulars, m_y: f64) -> Nonlinear {
        let ym = nonlinear(part, m_y);
        match self {
            Self::YoshimuraMasumoto2012 => ym,
            Self::Lee1998 => lee1998(part, &ym),
            Self::Lee1998YawYoshimura => {
                let lee = lee1998(part, &ym);
                Nonlinear { n: [lee.n[0], ym.n[1], lee.n[2], ym.n[3]], ..lee }
            }
        }
    }
}

/// The twelve nonlinear MMG hull derivatives (1), in the order of `mmg::Params`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nonlinear {
    /// X′_vv, X′_vr, X′_rr, X′_vvvv.
    pub x: [f64; 4],
    /// Y′_vvv, Y′_vvr, Y′_vrr, Y′_rrr.
    pub y: [f64; 4],
    /// N′_vvv, N′_vvr, N′_vrr, N′_rrr.
    pub n: [f64; 4],
}

/// The nonlinear derivatives of a hull with particulars `part` and sway added mass `m_y`
/// (m′_y on ½ρL²d, 1).
pub fn nonlinear(part: &Particulars, m_y: f64) -> Nonlinear {
    let cb = part.block_coefficient();
    let l_b = part.length / part.beam;
    let cbl = cb / l_b; // C_B B/L
    let d_b = part.draft / part.beam;
    let l_d = part.length / part.draft;
    Nonlinear {
        x: [
            1.15 * cbl - 0.18,               // X′_vv (Yoshimura & Masumoto 2012)
            m_y - 1.91 * cbl + 0.08,         // X′_vr (Yoshimura & Masumoto 2012)
            (-0.0027 + 0.0076 * cb * d_b) * l_d, // X′_rr (Lee et al. 1998)
            -6.68 * cbl + 1.1,               // X′_vvvv (Yoshimura & Masumoto 2012)
        ],
        y: [
            -0.185 * l_b + 0.48,                 // Y′_vvv
            -0.75,                               // Y′_vvr
            -(0.26 * (1.0 - cb) * l_b + 0.11),   // Y′_vrr
            -0.051,                              // Y′_rrr
        ],
        n: [
            -(-0.69 * cb + 0.66),                // N′_vvv
            1.55 * cbl - 0.76,                   // N′_vvr
            -0.075 * (1.0 - cb) * l_b - 0.098,   // N′_vrr
            0.25 * cbl - 0.056,                  // N′_rrr
        ],
    }
}

/// Lee et al. (1998) (module doc), Yoshimura & Masumoto's `ym` for X′_vr, X′_vvvv, Y′_rrr and
/// N′_vvv. The forms are in the prime system of the MMG standard: the L/d factor converts Lee's
/// ½ρL³ (½ρL⁴) bases, as both transcriptions write it.
fn lee1998(part: &Particulars, ym: &Nonlinear) -> Nonlinear {
    let cb = part.block_coefficient();
    let cbl = cb * part.beam / part.length; // C_B B/L
    let d_b = part.draft / part.beam;
    let l_d = part.length / part.draft;
    Nonlinear {
        x: [
            0.0014 - 0.1975 * (1.0 - cb) * d_b * l_d, // X′_vv (a = b)
            ym.x[1],                                  // X′_vr: Yoshimura & Masumoto
            (-0.0027 + 0.0076 * cb * d_b) * l_d,      // X′_rr (a = b)
            ym.x[3],                                  // X′_vvvv: none in Lee
        ],
        y: [
            (-0.6469 * (1.0 - cb) * d_b + 0.0027) * l_d, // Y′_vvv (a only)
            0.1234 * cbl - 0.001452 * l_d,               // Y′_vvr (b only)
            -0.4346 * (1.0 - cb) * d_b * l_d,            // Y′_vrr (b only)
            ym.y[3],                                     // Y′_rrr: a ≠ b
        ],
        n: [
            ym.n[0],                                                // N′_vvv: a ≠ b
            (-1.722 + 22.997 * cbl - 77.268 * cbl * cbl) * l_d,     // N′_vvr (b only)
            (-0.0005 + 0.00594 * cb * d_b) * l_d,                   // N′_vrr (b only)
            -0.0572 * l_d + 0.03 * cb,                              // N′_rrr (a = b)
        ],
    }
}

impl Nonlinear {
    /// `base` with these twelve derivatives in place.
    pub fn applied_to(&self, base: &super::mmg::Params) -> super::mmg::Params {
        let (x, y, n) = (self.x, self.y, self.n);
        super::mmg::Params {
            x_vv: x[0],
            x_vr: x[1],
            x_rr: x[2],
            x_vvvv: x[3],
            y_vvv: y[0],
            y_vvr: y[1],
            y_vrr: y[2],
            y_rrr: y[3],
            n_vvv: n[0],
            n_vvr: n[1],
            n_vrr: n[2],
            n_rrr: n[3],
            ..*base
        }
    }
}

/// The MMG hull's added masses, linear derivatives and R′_0 estimated from the particulars
/// (`hull_estimate.rs`'s module doc); the other coefficients are `base`'s.
pub fn mmg_estimate(part: &hull::Particulars, force_base_n: f64, base: &mmg::Params) -> mmg::Params {
    let d = hull::clarke83(part);
    let k = part.length / part.draft;
    let q = 0.5 * part.rho * part.length * part.length * part.draft;
    let m_x = hull::added_mass_surge_soding(part) / q;
    mmg::Params {
        m_x,
        m_y: -d.y_vdot * k,
        j_z: -d.n_rdot * k,
        r0: force_base_n / (0.5 * part.rho * part.length * part.draft * part.v0 * part.v0),
        y_v: d.y_v * k,
        y_r: d.y_r * k + m_x,
        n_v: d.n_v * k,
        n_r: d.n_r * k,
        ..*base
    }
}

/// The example vessel's MMG hull (its `mmg.*` defaults, used with `hull.model` = 1): G at
/// midship, no MMG screw or rudder (its two pods propel and steer it), added masses, linear
/// derivatives and R′_0 from [`mmg_estimate`] on its particulars, the nonlinear derivatives and
/// the other coefficients KVLCC2's (no captive data of the example vessel exist).
pub fn arcticaborg_mmg() -> mmg::Params {
    let base = mmg::Params { x_g: 0.0, d_p: 0.0, a_r: 0.0, ..mmg::Params::kvlcc2() };
    mmg_estimate(&hull::Particulars::default(), hull::FORCE_BASE_N, &base)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::ship::{hull_estimate, vessel};
    use crate::model::hydro::mmg;

    /// Y′_H, N′_H of the MMG hull (Y8)–(Y10) at (v′, r′), U = 1.
    fn yn(c: &mmg::Params, v: f64, r: f64) -> (f64, f64) {
        let y = c.y_v * v + c.y_r * r + c.y_vvv * v.powi(3) + c.y_vvr * v * v * r + c.y_vrr * v * r * r + c.y_rrr * r.powi(3);
        let n = c.n_v * v + c.n_r * r + c.n_vvv * v.powi(3) + c.n_vvr * v * v * r + c.n_vrr * v * r * r + c.n_rrr * r.powi(3);
        (y, n)
    }

    /// KVLCC2's hull, every hull coefficient estimated from its particulars.
    fn kvlcc2_estimated() -> mmg::Params {
        let p = vessel::kvlcc2();
        let part = hull_estimate::particulars(&p);
        let lin = hull_estimate::mmg_estimate(&part, p.ship.force_base(&p.prop_motor), &p.mmg);
        nonlinear(&part, lin.m_y).applied_to(&lin)
    }

    #[test]
    fn the_cross_terms_that_the_regression_catches_on_kvlcc2() {
        // Y′_vrr and N′_rrr against KVLCC2's captive-model values (Yasukawa & Yoshimura 2015):
        // measured −0.383 / −0.391 and −0.0193 / −0.013; Y′_vrr within 10 %, N′_rrr's sign
        let e = kvlcc2_estimated();
        let k = mmg::Params::kvlcc2();
        assert!(((e.y_vrr - k.y_vrr) / k.y_vrr).abs() < 0.10, "Y'_vrr {} vs {}", e.y_vrr, k.y_vrr);
        assert!(e.n_rrr < 0.0 && e.n_rrr > 2.0 * k.n_rrr, "N'_rrr {} vs {}", e.n_rrr, k.n_rrr);
    }

    #[test]
    fn the_hull_force_of_a_turn_is_within_the_regressions_scatter_on_kvlcc2() {
        // Y′_H and N′_H (linear + nonlinear, everything estimated) against the captive-model
        // hull over the states of a hard turn (β up to 20°, r′ 0.2 … 0.6, turning to
        // starboard: v′ < 0, r′ > 0). Measured worst: see docs/mmg.md §5. Bound: 35 % of the
        // captive-model force on Y, 35 % of the largest captive moment on N (the moment
        // changes sign inside the range, so a relative bound per point is meaningless).
        // Measured worst: Y 33 % (β 20°, r′ 0.6: 0.199 / 0.298), N 0.33 of the largest
        // moment (β 20°, r′ 0.6): the bound is that measured scatter rounded up, a guard
        // against a broken formula, not a claim of accuracy.
        let e = kvlcc2_estimated();
        let k = mmg::Params::kvlcc2();
        let states: Vec<(f64, f64)> =
            [5.0f64, 10.0, 15.0, 20.0].iter().flat_map(|b| [0.2, 0.4, 0.6].map(|r| (-b.to_radians().sin(), r))).collect();
        let n_max = states.iter().map(|&(v, r)| yn(&k, v, r).1.abs()).fold(0.0, f64::max);
        for &(v, r) in &states {
            let ((ye, ne), (yk, nk)) = (yn(&e, v, r), yn(&k, v, r));
            assert!(((ye - yk) / yk).abs() < 0.35, "Y' at v' {v:.3}, r' {r}: estimate {ye:.4}, captive {yk:.4}");
            assert!((ne - nk).abs() < 0.35 * n_max, "N' at v' {v:.3}, r' {r}: estimate {ne:.4}, captive {nk:.4}");
        }
    }

    #[test]
    fn lee_1998_on_kcs_as_computed_by_hand_from_the_transcribed_forms() {
        // KCS full scale (docs/mmg.md §5a): L 230 m, B 32.2035 m, T 10.8045 m, C_B 0.6505, so
        // L/d 21.2874, d/B 0.335507, C_B B/L 0.0910799. By hand from the forms of docs/mmg.md §5,
        // e.g. N'_vrr = (-0.0005 + 0.00594 x 0.6505 x 0.335507) x 21.2874 = 0.01695
        let part = Particulars { length: 230.0, beam: 32.2035, draft: 10.8045, displacement: 0.6505 * 230.0 * 32.2035 * 10.8045 * 1025.0, ..Particulars::default() };
        let lee = NonlinearFamily::Lee1998.nonlinear(&part, 0.2);
        for (name, got, want) in [
            ("X'_vv", lee.x[0], -0.49159),
            ("X'_rr", lee.x[2], -0.02217),
            ("Y'_vvv", lee.y[0], -1.55729),
            ("Y'_vvr", lee.y[1], -0.01967),
            ("Y'_vrr", lee.y[2], -1.08483),
            ("N'_vvr", lee.n[1], -5.71389),
            ("N'_vrr", lee.n[2], 0.01695),
            ("N'_rrr", lee.n[3], -1.19813),
        ] {
            assert!((got - want).abs() < 6e-6, "{name}: {got:.6} vs {want} by hand");
        }
        // where the transcriptions disagree or Lee has no term: Yoshimura & Masumoto's
        let ym = NonlinearFamily::YoshimuraMasumoto2012.nonlinear(&part, 0.2);
        assert_eq!((lee.x[1], lee.x[3], lee.y[3], lee.n[0]), (ym.x[1], ym.x[3], ym.y[3], ym.n[0]));
        assert_eq!(ym, nonlinear(&part, 0.2));
        assert_ne!(lee.n[2], ym.n[2]);
        // family 2: Lee's but for Yoshimura & Masumoto's N'_vvr and N'_rrr
        let mixed = NonlinearFamily::Lee1998YawYoshimura.nonlinear(&part, 0.2);
        assert_eq!((mixed.x, mixed.y), (lee.x, lee.y));
        assert_eq!(mixed.n, [lee.n[0], ym.n[1], lee.n[2], ym.n[3]]);
    }

    #[test]
    fn an_unknown_family_is_refused_by_name() {
        assert_eq!(NonlinearFamily::from_index(1).unwrap(), NonlinearFamily::Lee1998);
        let e = NonlinearFamily::from_index(3).unwrap_err().to_string();
        assert!(e.contains("hull.estimate_nonlinear"), "{e}");
    }

    #[test]
    fn seiun_maru_as_an_independent_transcription_computed_it() {
        // A third source, an open-source table of the training ship Seiun Maru (L 105 m,
        // B 17.91 m, d 5.966 m, C_B 0.508, m′_y 0.1576) that quotes Yoshimura & Masumoto
        // (2012): six of its derivatives are the regression's values; they must agree to the
        // table's last digit (the other six of that table differ from the regression, see
        // docs/mmg.md §5).
        let part = Particulars { length: 105.0, beam: 17.91, draft: 5.966, displacement: 0.508 * 105.0 * 17.91 * 5.966 * 1025.0, ..Particulars::default() };
        let e = nonlinear(&part, 0.1576);
        for (name, got, want, digits) in [
            ("X'_vv", e.x[0], -0.0804, 4),
            ("X'_vr", e.x[1], 0.072, 3),
            ("Y'_vrr", e.y[2], -0.8599, 4),
            ("N'_vvv", e.n[0], -0.3095, 4),
            ("N'_vvr", e.n[1], -0.6257, 4),
            ("N'_vrr", e.n[2], -0.3143, 4),
        ] {
            let tol = 0.6 * 10f64.powi(-digits);
            assert!((got - want).abs() < tol, "{name}: {got:.5} vs the table's {want}");
        }
    }
}
