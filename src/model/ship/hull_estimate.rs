//! A hull from the ship's particulars (docs/mmg.md §5), applied when the plant is built
//! (`fmi2ExitInitializationMode`) if `hull.estimate` is true.
//!
//! Which coefficients: every hull coefficient that the user has not set. A coefficient counts
//! as set when its value differs from the value of the preset the parameters started from
//! (`vessel.preset`, `vessel.rs`); set values are kept, the others are replaced by the
//! estimate from `ship.L`, `ship.B`, `ship.draft`, `ship.displacement`, `ship.v0` and the
//! force base F_b (= the resistance at v0, the paper's base). With `hull.estimate` false (the
//! default) nothing changes: the example vessel keeps its calibrated hull.
//!
//! The formulas and their sources:
//! * paper hull (`hull.model` = 0): [`hull::estimate`] — Clarke, Gedling & Hine (1983) linear
//!   derivatives, Söding (1982) surge added mass, cross-flow drag (C_D = 0.9) for the
//!   nonlinear sway force and the quadratic yaw damping, R̄_X = 1 at v0 (the force base);
//! * MMG hull (`hull.model` = 1): added masses m′_x (Söding), m′_y, J′_z and the linear
//!   derivatives Y′_v, Y′_r, N′_v, N′_r from the same Clarke et al. forms, converted from the
//!   ½ρL³ (½ρL⁴, ½ρL⁵) bases to the MMG's ½ρL²d (½ρL⁴d) by the factor L/d, Y′_r with the
//!   ideal-fluid part m′_x added (the MMG's (m + m_x) u r is on the left of (Y4)); R′_0 =
//!   F_b/(½ρLd v0²); the nonlinear derivatives X′_vv … N′_rrr from the family that
//!   `hull.estimate_nonlinear` selects (`mmg_regress::NonlinearFamily`): Yoshimura & Masumoto
//!   (2012) with X′_rr from Lee et al. (1998) (0), Lee et al. (1998) (1), or Lee et al.
//!   with Yoshimura & Masumoto's N′_vvr, N′_rrr (2, default: the closest on the S-175).
//!
//! Ranges, per formula family ([`FAMILIES`]): each family is checked on the particulars its
//! formulas use — Clarke et al. on C_B, L/B, B/T; Yoshimura & Masumoto on C_B and L/B (their
//! regressions have no draft); Lee et al.'s X′_rr on C_B, L/B and B/T (its C_B d/B and L/d).
//! The regressions' own data ranges are unknown (no citable statement was found, docs/mmg.md
//! §5). The ranges are the spans over which each family was VALIDATED (docs/mmg.md §5a,
//! `scripts/validate-estimate`): the box of the published hulls on which the MMG hull with that
//! family estimated (the others the hull's published coefficients) turns (35°) with advance and
//! tactical diameter within 25 % of its published-coefficient hull — Clarke et al. on KVLCC2,
//! KCS and S-175, Yoshimura & Masumoto with Lee et al. on KVLCC2 only (on KCS and S-175 their
//! tactical diameter is 63 % and 70 % short), family 2 on KVLCC2 and KCS. Bounds are the hulls' values rounded outward to 0.01. Söding's surge added
//! mass, the cross-flow C_D and R′_0 (the paper's force base, not a regression) are not checked.
//! Families 1 and 2 have one entry each (`LEE_1998`, `LEE_1998_YAW_YOSHIMURA`); only the entries
//! of the family in use are checked. A particular outside a family's range gives one warning per family that the FMI layer logs
//! (category logStatusWarning); the estimate is still applied.
//!
//! The values in use are readable: [`InUse::of`] (the hull and MMG coefficients of
//! [`effective`]) is what the FMI layer exposes as the `calculatedParameter`s `effective.*`
//! (docs/mmg.md §5). They depend on the parameters only through [`Key`], so the FMI layer
//! computes them once per change of a parameter that enters it, not once per read.

use super::params::{Params, ShipParams};
use crate::model::hydro::mmg_regress::NonlinearFamily;
pub use crate::model::hydro::mmg_regress::{arcticaborg_mmg, mmg_estimate};
use crate::model::hydro::{hull, mmg};
use super::{hull_model, vessel};
use crate::model::error::ModelError;

/// The particulars a range can bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Particular {
    /// Block coefficient C_B = ∇/(L B T), 1.
    BlockCoefficient,
    /// Length over beam L/B, 1.
    LengthBeam,
    /// Beam over draft B/T, 1.
    BeamDraft,
}

impl Particular {
    /// The name used in the warnings.
    pub fn name(self) -> &'static str {
        match self {
            Self::BlockCoefficient => "C_B",
            Self::LengthBeam => "L/B",
            Self::BeamDraft => "B/T",
        }
    }

    /// The value of this particular for `part` (1).
    pub fn value(self, part: &hull::Particulars) -> f64 {
        match self {
            Self::BlockCoefficient => part.block_coefficient(),
            Self::LengthBeam => part.length / part.beam,
            Self::BeamDraft => part.beam / part.draft,
        }
    }
}

/// One formula family of the estimate and the span of particulars it was validated over.
#[derive(Clone, Copy, Debug)]
pub struct Family {
    /// The formulas and their authors, as the warning names them.
    pub name: &'static str,
    /// Where the range comes from: the validation that measured it (docs/mmg.md §5a).
    pub range_source: &'static str,
    /// The particulars checked: (particular, low, high), each 1; empty: validated on no hull,
    /// always warned about.
    pub ranges: &'static [(Particular, f64, f64)],
    /// `None`: always in use; else in use (and checked) only with that nonlinear family.
    pub nonlinear: Option<NonlinearFamily>,
}

/// The formula families checked (module doc). Söding's m′_x, the cross-flow C_D and R′_0 are not.
pub const FAMILIES: [Family; 5] = [
    Family {
        name: "Clarke, Gedling & Hine (1983) linear derivatives and sway/yaw added masses",
        range_source: "validated over KVLCC2, KCS and S-175: 35 deg turn's advance and tactical diameter within 25 % of \
                       the published-coefficient hull, scripts/validate-estimate, docs/mmg.md §5a; the regression's own \
                       data range is unknown",
        ranges: &[
            (Particular::BlockCoefficient, 0.56, 0.81),
            (Particular::LengthBeam, 5.51, 7.15),
            (Particular::BeamDraft, 2.78, 2.99),
        ],
        nonlinear: None,
    },
    Family {
        name: "Yoshimura & Masumoto (2012) nonlinear MMG derivatives",
        range_source: "validated over KVLCC2 only: on KCS (C_B 0.65, L/B 7.14) and S-175 (C_B 0.56, L/B 6.89) the \
                       tactical diameter is 63 % and 70 % short of the published-coefficient hull's; scripts/validate-estimate, \
                       docs/mmg.md §5a; the regression's own data range is unknown",
        ranges: &[(Particular::BlockCoefficient, 0.80, 0.81), (Particular::LengthBeam, 5.51, 5.52)],
        nonlinear: Some(NonlinearFamily::YoshimuraMasumoto2012),
    },
    Family {
        name: "Lee et al. (1998) X'_rr",
        range_source: "validated over KVLCC2 only, with Yoshimura & Masumoto's derivatives, scripts/validate-estimate, \
                       docs/mmg.md §5a; the regression's own data range is unknown",
        // its C_B d/B and L/d = (L/B)(B/T)
        ranges: &[
            (Particular::BlockCoefficient, 0.80, 0.81),
            (Particular::LengthBeam, 5.51, 5.52),
            (Particular::BeamDraft, 2.78, 2.79),
        ],
        nonlinear: Some(NonlinearFamily::YoshimuraMasumoto2012),
    },
    LEE_1998,
    LEE_1998_YAW_YOSHIMURA,
];

/// Lee et al. (1998)'s nonlinear family (`hull.estimate_nonlinear` = 1, `mmg_regress.rs`): the
/// span it was validated over (docs/mmg.md §5a).
const LEE_1998: Family = Family {
    name: "Lee et al. (1998) nonlinear MMG derivatives (hull.estimate_nonlinear = 1)",
    range_source: "validated on none: its 35 deg turn's tactical diameter is 77 % (KVLCC2) and 324 % (KCS) longer than \
                   the published-coefficient hull's, N'_rrr and N'_vvr as transcribed far too large; scripts/validate-estimate \
                   --family lee, docs/mmg.md §5a",
    // no validated span: a warning whatever the particulars
    ranges: &[],
    nonlinear: Some(NonlinearFamily::Lee1998),
};

/// `hull.estimate_nonlinear` = 2 (`mmg_regress.rs`): Lee et al. with Yoshimura & Masumoto's
/// N′_vvr, N′_rrr, and the span it was validated over (docs/mmg.md §5a).
const LEE_1998_YAW_YOSHIMURA: Family = Family {
    name: "Lee et al. (1998) nonlinear MMG derivatives with Yoshimura & Masumoto's N'_vvr, N'_rrr (hull.estimate_nonlinear = 2)",
    range_source: "validated over KVLCC2 and KCS (35 deg turn's advance and tactical diameter within 8 % of the \
                   published-coefficient hull, alone or with Clarke et al.'s), on which its two yaw terms were chosen; \
                   on the S-175 (C_B 0.56), not used in the choice, its tactical diameter is 38 % short; \
                   scripts/validate-estimate --family lee-ym-yaw, docs/mmg.md §5a; the regression's own data range is unknown",
    ranges: &[
        (Particular::BlockCoefficient, 0.65, 0.81),
        (Particular::LengthBeam, 5.51, 7.15),
        (Particular::BeamDraft, 2.78, 2.99),
    ],
    nonlinear: Some(NonlinearFamily::Lee1998YawYoshimura),
};

/// The particulars of the ship parameters (sea water, k_zz = 0.25 L, C_D = 0.9).
pub fn particulars(p: &Params) -> hull::Particulars {
    particulars_of(&p.ship)
}

/// The particulars of `s` (sea water, k_zz = 0.25 L, C_D = 0.9).
fn particulars_of(s: &ShipParams) -> hull::Particulars {
    hull::Particulars {
        length: s.length,
        beam: s.beam,
        draft: s.draft,
        displacement: s.displacement,
        v0: s.v0,
        rho: hull_model::RHO,
        gyration_ratio: 0.25,
        cross_flow_cd: 0.9,
    }
}

/// Warnings for particulars outside a family's range: one per family in use with the nonlinear
/// family `nl`, naming each particular outside, its value, the family's range and the range's source.
pub fn range_warnings(part: &hull::Particulars, nl: NonlinearFamily) -> Vec<String> {
    FAMILIES
        .iter()
        .filter(|fam| fam.nonlinear.is_none_or(|f| f == nl))
        .filter_map(|fam| {
            if fam.ranges.is_empty() {
                return Some(format!(
                    "hull.estimate: {} met the tolerance on no published hull ({}); the estimate is applied but is not \
                     validated there",
                    fam.name, fam.range_source
                ));
            }
            let outside: Vec<String> = fam
                .ranges
                .iter()
                .filter_map(|&(particular, lo, hi)| {
                    let v = particular.value(part);
                    (!(lo..=hi).contains(&v)).then(|| format!("{} = {v:.3} is outside {lo} ... {hi}", particular.name()))
                })
                .collect();
            (!outside.is_empty()).then(|| {
                format!(
                    "hull.estimate: {}, the span of {} ({}); the estimate is applied but is not validated there",
                    outside.join(", "),
                    fam.name,
                    fam.range_source
                )
            })
        })
        .collect()
}

type Field<T> = fn(&mut T) -> &mut f64;

/// Copies `est` into `out` for every field whose value in `out` equals the base's.
fn fill<T>(out: &mut T, base: &mut T, est: &mut T, fields: &[Field<T>]) -> usize {
    let mut n = 0;
    for f in fields {
        if *f(out) == *f(base) {
            *f(out) = *f(est);
            n += 1;
        }
    }
    n
}

const PAPER_FIELDS: [Field<hull::Params>; 18] = [
    |h| &mut h.c11,
    |h| &mut h.c12,
    |h| &mut h.c13,
    |h| &mut h.c21,
    |h| &mut h.c22,
    |h| &mut h.c23,
    |h| &mut h.c24,
    |h| &mut h.c61,
    |h| &mut h.c62,
    |h| &mut h.c63,
    |h| &mut h.c64,
    |h| &mut h.c65,
    |h| &mut h.c66,
    |h| &mut h.masses.mass,
    |h| &mut h.masses.lambda11,
    |h| &mut h.masses.lambda22,
    |h| &mut h.masses.j_z,
    |h| &mut h.masses.lambda66,
];

const MMG_NONLINEAR_FIELDS: [Field<mmg::Params>; 12] = [
    |m| &mut m.x_vv,
    |m| &mut m.x_vr,
    |m| &mut m.x_rr,
    |m| &mut m.x_vvvv,
    |m| &mut m.y_vvv,
    |m| &mut m.y_vvr,
    |m| &mut m.y_vrr,
    |m| &mut m.y_rrr,
    |m| &mut m.n_vvv,
    |m| &mut m.n_vvr,
    |m| &mut m.n_vrr,
    |m| &mut m.n_rrr,
];

const MMG_FIELDS: [Field<mmg::Params>; 8] = [
    |m| &mut m.m_x,
    |m| &mut m.m_y,
    |m| &mut m.j_z,
    |m| &mut m.r0,
    |m| &mut m.y_v,
    |m| &mut m.y_r,
    |m| &mut m.n_v,
    |m| &mut m.n_r,
];

/// What the estimate reads of the parameters: [`apply`] reads them only through this, so two
/// parameter sets with equal keys have the same coefficients in use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Key {
    /// `hull.estimate`.
    pub hull_estimate: bool,
    /// `hull.estimate_nonlinear`.
    pub hull_estimate_nonlinear: i32,
    /// `vessel.preset`: its values tell the coefficients the user has not set.
    pub vessel_preset: i32,
    /// The particulars (and η_D).
    pub ship: ShipParams,
    /// The force base F_b = η_D · N_PROP · P_M / v0 (N), `ShipParams::force_base`: of the
    /// propulsion motor only its rated power enters.
    pub force_base_n: f64,
    /// The paper hull's coefficients as set.
    pub hull: hull::Params,
    /// The MMG coefficients as set.
    pub mmg: mmg::Params,
}

impl Key {
    /// The key of `p`.
    pub fn of(p: &Params) -> Key {
        Key {
            hull_estimate: p.hull_estimate,
            hull_estimate_nonlinear: p.hull_estimate_nonlinear,
            vessel_preset: p.vessel_preset,
            ship: p.ship,
            force_base_n: p.ship.force_base(&p.prop_motor),
            hull: p.hull,
            mmg: p.mmg,
        }
    }
}

/// The hull coefficients in use: the paper hull's and the MMG's (per unit as the parameters,
/// the masses in kg and kg·m²), the `calculatedParameter`s `effective.*` of the FMI layer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InUse {
    /// The paper hull's coefficients in use.
    pub hull: hull::Params,
    /// The MMG coefficients in use.
    pub mmg: mmg::Params,
}

impl InUse {
    /// The coefficients in use for `p`: those of [`effective`]`(p)`.
    pub fn of(p: &Params) -> InUse {
        evaluate(&Key::of(p)).map_or(InUse { hull: p.hull, mmg: p.mmg }, |(u, _)| u)
    }
}

#[cfg(feature = "test-hooks")]
thread_local! {
    static EVALUATIONS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// Test hook (cargo feature `test-hooks` only): how many times this thread has evaluated the
/// coefficients in use ([`apply`], [`effective`], [`InUse::of`]).
#[cfg(feature = "test-hooks")]
#[doc(hidden)]
pub fn evaluations() -> u64 {
    EVALUATIONS.with(|n| n.get())
}

/// The coefficients in use for `k` (the estimate applied if `hull.estimate`), and the warnings
/// to log.
fn evaluate(k: &Key) -> Result<(InUse, Vec<String>), ModelError> {
    #[cfg(feature = "test-hooks")]
    EVALUATIONS.with(|n| n.set(n.get() + 1));
    let mut out = InUse { hull: k.hull, mmg: k.mmg };
    if !k.hull_estimate {
        return Ok((out, Vec::new()));
    }
    let part = particulars_of(&k.ship);
    part.validate()?;
    let family = NonlinearFamily::from_index(k.hull_estimate_nonlinear)?;
    let mut base = vessel::preset(k.vessel_preset)?;
    let f_b = k.force_base_n;
    let mut warnings = range_warnings(&part, family);
    let mut est = hull::estimate(&part, f_b);
    let n = fill(&mut out.hull, &mut base.hull, &mut est, &PAPER_FIELDS);
    if out.hull.c66 == est.c66 && base.hull.c66 != est.c66 {
        warnings.push(format!(
            "hull.estimate: hull.C66 = {:.4} is the a-priori cross-flow estimate, not a calibrated value (the example vessel's calibration is {:.3})",
            est.c66,
            hull::C66_CALIBRATED
        ));
    }
    let mut m_est = mmg_estimate(&part, f_b, &k.mmg);
    let mut m = fill(&mut out.mmg, &mut base.mmg, &mut m_est, &MMG_FIELDS);
    // X'_vr takes the m'_y in use (estimated or the user's)
    let mut nl = family.nonlinear(&part, out.mmg.m_y).applied_to(&out.mmg);
    m += fill(&mut out.mmg, &mut base.mmg, &mut nl, &MMG_NONLINEAR_FIELDS);
    warnings.push(format!(
        "hull.estimate: {n} paper-hull and {m} MMG coefficients estimated from L = {} m, B = {} m, T = {} m, C_B = {:.3} \
         (the others were set by the user and are kept); the values in use are the parameters effective.*",
        part.length,
        part.beam,
        part.draft,
        part.block_coefficient()
    ));
    Ok((out, warnings))
}

/// `p` with the estimate applied (if `hull.estimate`), and the warnings to log.
pub fn apply(p: &Params) -> Result<(Params, Vec<String>), ModelError> {
    let (u, warnings) = evaluate(&Key::of(p))?;
    Ok((Params { hull: u.hull, mmg: u.mmg, ..*p }, warnings))
}

/// The parameters in use after the estimate (`p` itself when `hull.estimate` is false or the
/// particulars are refused: the plant then refuses them with the reason).
pub fn effective(p: &Params) -> Params {
    apply(p).map_or(*p, |(out, _)| out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_the_flag_nothing_changes() {
        let p = Params::default();
        assert_eq!(apply(&p).unwrap(), (p, Vec::new()));
    }

    #[test]
    fn the_mmg_linear_estimate_is_close_to_kvlcc2s_captive_tests() {
        // Clarke et al. (1983) on KVLCC2's particulars against its measured MMG coefficients
        // (Yasukawa & Yoshimura 2015): within 25 % each (the regression's scatter)
        let p = vessel::kvlcc2();
        let est = mmg_estimate(&particulars(&p), p.ship.force_base(&p.prop_motor), &p.mmg);
        let want = mmg::Params::kvlcc2();
        for (name, e, w) in [
            ("m_y", est.m_y, want.m_y),
            ("J_z", est.j_z, want.j_z),
            ("Y_v", est.y_v, want.y_v),
            ("Y_r", est.y_r, want.y_r),
            ("N_v", est.n_v, want.n_v),
            ("N_r", est.n_r, want.n_r),
            ("R0", est.r0, want.r0),
        ] {
            assert!(((e - w) / w).abs() < 0.25, "{name}: estimate {e:.4}, measured {w:.4}");
        }
    }

    #[test]
    fn user_set_coefficients_survive_and_the_rest_follow_the_particulars() {
        let mut p = Params { hull_estimate: true, ..Params::default() };
        p.ship.beam = 14.0;
        p.hull.c65 = 0.123; // set by the user
        let (out, warnings) = apply(&p).unwrap();
        assert_eq!(out.hull.c65, 0.123);
        let est = hull::estimate(&particulars(&p), p.ship.force_base(&p.prop_motor));
        assert_eq!(out.hull.c21, est.c21);
        assert_eq!(out.hull.masses.lambda22, est.masses.lambda22);
        assert_ne!(out.hull.masses.lambda22, Params::default().hull.masses.lambda22);
        // B/T = 4.83 for the example vessel's draft: outside Clarke's 2.78 ... 2.99, and C66 warned
        assert!(warnings.iter().any(|w| w.contains("B/T")), "{warnings:?}");
        assert!(warnings.iter().any(|w| w.contains("C66")), "{warnings:?}");
    }

    #[test]
    fn on_kvlcc2_an_explicit_mmg_derivative_wins_and_the_nonlinear_ones_follow_the_regression() {
        let mut p = Params { hull_estimate: true, ..vessel::kvlcc2() };
        // the default family: Lee et al. with Yoshimura & Masumoto's N'_vvr, N'_rrr (docs/mmg.md §5a)
        assert_eq!(p.hull_estimate_nonlinear, 2);
        p.mmg.y_vvv = -1.0; // set by the user (KVLCC2's own is -1.607)
        p.mmg.m_y = 0.2; // set by the user: X'_vr must take it
        let (out, warnings) = apply(&p).unwrap();
        assert_eq!(out.mmg.y_vvv, -1.0);
        assert_eq!(out.mmg.m_y, 0.2);
        let nl = NonlinearFamily::Lee1998YawYoshimura.nonlinear(&particulars(&p), 0.2);
        assert_eq!((out.mmg.x_vr, out.mmg.n_vvr, out.mmg.y_vrr), (nl.x[1], nl.n[1], nl.y[2]));
        assert_ne!(out.mmg.y_vrr, crate::model::hydro::mmg_regress::nonlinear(&particulars(&p), 0.2).y[2]); // Lee's, not Y&M's
        assert_ne!(out.mmg.n_vvr, vessel::kvlcc2().mmg.n_vvr);
        // KVLCC2 is inside every range: no range warning, only the summary
        assert!(!warnings.iter().any(|w| w.contains("outside")), "{warnings:?}");
        assert!(warnings.iter().any(|w| w.contains("18 MMG coefficients estimated")), "{warnings:?}");
        assert_eq!(effective(&p), out);
    }

    /// The families whose range warnings name `particular`.
    fn warned_families(warnings: &[String], particular: &str) -> Vec<&'static str> {
        FAMILIES
            .iter()
            .filter(|f| warnings.iter().any(|w| w.contains(&format!("{particular} = ")) && w.contains(f.name)))
            .map(|f| f.name)
            .collect()
    }

    #[test]
    fn a_slender_hull_is_warned_about_on_l_over_b_for_the_families_that_use_it() {
        let mut p = Params { hull_estimate: true, hull_estimate_nonlinear: 0, ..vessel::kvlcc2() };
        p.ship.beam = 35.0; // L/B = 9.14 > 7.15, C_B kept by scaling the displacement
        p.ship.displacement *= 35.0 / 58.0;
        let (_, warnings) = apply(&p).unwrap();
        assert!(warnings.iter().any(|w| w.contains("L/B = 9.143 is outside 5.51 ... 7.15")), "{warnings:?}");
        // every family uses L/B; B/T = 35/20.8 = 1.68 < 2.78 as well: Clarke's and Lee's only
        let all: Vec<_> = FAMILIES[..3].iter().map(|f| f.name).collect();
        assert_eq!(warned_families(&warnings, "L/B"), all, "{warnings:?}");
        assert_eq!(warned_families(&warnings, "B/T"), [FAMILIES[0].name, FAMILIES[2].name], "{warnings:?}");
        assert!(warned_families(&warnings, "C_B").is_empty(), "{warnings:?}");
    }

    #[test]
    fn kcs_is_inside_clarkes_validated_span_and_outside_the_nonlinear_ones_with_one_warning_each() {
        // KCS full scale (Fukui et al. 2016, docs/mmg.md §5a): C_B 0.6505, L/B 7.14, B/T 2.98
        let (l, b, t) = (230.0, 0.3067 * 105.0, 0.1029 * 105.0);
        let mut p = Params { hull_estimate: true, hull_estimate_nonlinear: 0, ..vessel::kvlcc2() };
        p.ship.length = l;
        p.ship.beam = b;
        p.ship.draft = t;
        p.ship.displacement = 1025.0 * 0.6505 * l * b * t;
        let (_, warnings) = apply(&p).unwrap();
        let of = |f: &Family| warnings.iter().filter(|w| w.contains(f.name)).cloned().collect::<Vec<_>>();
        assert!(of(&FAMILIES[0]).is_empty(), "{warnings:?}");
        for fam in &FAMILIES[1..3] {
            let w = of(fam);
            assert_eq!(w.len(), 1, "{warnings:?}");
            assert!(w[0].contains("C_B = 0.650 is outside 0.8 ... 0.81, L/B = 7.142 is outside 5.51 ... 5.52"), "{w:?}");
        }
    }

    #[test]
    fn lees_family_replaces_the_nonlinear_derivatives_and_is_always_warned_about() {
        let p = Params { hull_estimate: true, ..vessel::kvlcc2() };
        let lee = Params { hull_estimate_nonlinear: 1, ..p };
        assert_ne!(Key::of(&p), Key::of(&lee));
        let ((out, w0), (out_lee, w1)) = (apply(&p).unwrap(), apply(&lee).unwrap());
        let want = crate::model::hydro::mmg_regress::NonlinearFamily::Lee1998.nonlinear(&particulars(&p), out_lee.mmg.m_y);
        assert_eq!((out_lee.mmg.n_rrr, out_lee.mmg.y_vrr), (want.n[3], want.y[2]));
        assert_ne!(out_lee.mmg.n_rrr, out.mmg.n_rrr);
        assert_eq!((out_lee.mmg.y_v, out_lee.mmg.n_r), (out.mmg.y_v, out.mmg.n_r)); // Clarke's either way
        // KVLCC2: no warning of Yoshimura & Masumoto's with Lee's family, one of Lee's (validated on no hull)
        assert!(!w0.iter().any(|w| w.contains(LEE_1998.name)), "{w0:?}");
        assert_eq!(w1.iter().filter(|w| w.contains(LEE_1998.name) && w.contains("on no published hull")).count(), 1, "{w1:?}");
        assert!(!w1.iter().any(|w| w.contains("outside")), "{w1:?}");
        let bad = Params { hull_estimate_nonlinear: 3, ..p };
        assert!(apply(&bad).is_err());
    }

    #[test]
    fn a_wide_shallow_hull_warns_on_b_over_t_for_clarke_and_lee_only() {
        // KVLCC2 at draft 13 m (C_B kept): B/T = 4.46 > 2.99, L/B 5.52 and C_B 0.81 inside every range;
        // Yoshimura & Masumoto's formulas have no draft, so no warning of theirs
        let mut p = Params { hull_estimate: true, hull_estimate_nonlinear: 0, ..vessel::kvlcc2() };
        p.ship.displacement *= 13.0 / p.ship.draft;
        p.ship.draft = 13.0;
        let (_, warnings) = apply(&p).unwrap();
        assert_eq!(warned_families(&warnings, "B/T"), [FAMILIES[0].name, FAMILIES[2].name], "{warnings:?}");
        assert_eq!(warnings.iter().filter(|w| w.contains("outside")).count(), 2, "{warnings:?}");
        let w = warnings.iter().find(|w| w.contains(FAMILIES[2].name)).unwrap();
        assert!(w.contains("B/T = 4.462 is outside 2.78 ... 2.79") && w.contains("validated over KVLCC2 only"), "{w}");
        // one warning per family, naming every particular outside
        assert_eq!(warnings.iter().filter(|w| w.contains(FAMILIES[0].name)).count(), 1, "{warnings:?}");
    }
}
