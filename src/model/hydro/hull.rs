//! The hull in three degrees of freedom (docs/model.md §13, paper (P29)–(P34)).
//!
//! Units (docs/model.md §1): speeds on v0, yaw rate Ω̄ on v0/L, positions on L, relative time
//! T = t v0/L; forces on F_b (the nominal useful thrust, equal to the hull resistance at v0),
//! yaw moment on F_b L/2. Body axes X forward, Y to starboard, Z down; positive Ω̄ turns the
//! bow to starboard. Earth axes X1 north, Y1 east, heading ψ.
//!
//! # Equations of motion (P29)–(P31)
//!
//! ```text
//! dv̄x/dT = C_λ2 v̄y Ω̄ + N_X {ΣF̄x + x̄_hull}
//! dv̄y/dT = −(1/C_λ2) v̄x Ω̄ + (N_X/C_λ2) {ΣF̄y + ȳ_hull}
//! dΩ̄/dT  = −(N_Ω/N_X) C_λ21 v̄x v̄y + N_Ω {ΣN̄ + n̄_hull}
//! ```
//! with `x̄_hull = −R̄_X`, `ȳ_hull = −R̄_Y + C_24 Ω̄ v̄x`,
//! `n̄_hull = (M̄_PZ − M̄_DZ) − C_66 Ω̄|Ω̄|` (see [`resistance`]).
//!
//! Sign check of the Coriolis/Munk terms (Fossen, Handbook of Marine Craft Hydrodynamics and
//! Motion Control, 2021: M ν̇ + C_RB(ν)ν + C_A(ν)ν = τ, origin at G, M_A = diag(λ11, λ22, λ66)):
//! `(m+λ11) u̇ = (m+λ22) v r + X`, `(m+λ22) v̇ = −(m+λ11) u r + Y`,
//! `(J_Z+λ66) ṙ = −(λ22−λ11) u v + N`. Substituting u = v0 v̄x, v = v0 v̄y, r = Ω̄ v0/L,
//! t = T L/v0, X = F_b X̄, N = (F_b L/2) N̄ gives exactly (P29)–(P31) with
//! `N_X = L F_b/((m+λ11) v0²)`, `N_Ω = L³ F_b/(2(J_Z+λ66) v0²)`,
//! `C_λ2 = (m+λ22)/(m+λ11)`, `C_λ21 = 2(λ22−λ11)/(m+λ11)`, and
//! `(N_Ω/N_X) C_λ21 = L²(λ22−λ11)/(J_Z+λ66)`. So the paper's signs agree with the physics
//! under the stated axes; nothing differs here. (Test: with every viscous term zeroed, the
//! kinetic energy of ship + added masses is conserved.)
//!
//! # Resistance forms (P32)–(P34), evaluated on |β|
//!
//! The drift angle is `β = atan2(v̄y, v̄x)`: β > 0 when the ship moves to starboard, so that
//! `−R̄_Y` (R̄_Y > 0 for β > 0) opposes the sway. The paper's forms are written for
//! 0 ≤ β ≤ π/2; they are evaluated on `β_f = |β|` (ahead) or `β_f = π − |β|` (astern,
//! |β| > π/2, the fore-and-aft mirror), and the parts are given the symmetry of the physics
//! under the reflections y → −y and x → −x:
//! * `R̄_X`: even in v̄y, odd in v̄x (astern: the resistance pushes forward);
//! * `R̄_Y`: odd in v̄y (sign of β), even in v̄x;
//! * positional moment: odd in v̄y, odd in v̄x.
//!
//! The mirror is continuous at |β| = π/2 because C_13 makes R̄_X(90°) = 0 and C_62 = 0 makes
//! the positional moment vanish there (a fore-and-aft symmetric hull has no moment in pure
//! sway), and every form's slope is continuous there. At rest β is undefined: the positional
//! parts carry v̄² and vanish, only the yaw-rate damping remains. No division anywhere.
//!
//! DIFFERS (all per docs/model.md §13): yaw damping `C_65 Ω̄ v̄` instead of the printed `C_65 Ω̄ v̄²`
//! (with Ω̄ on v0/L the linear yaw damping N_r r = N'_r ½ρL⁴ U r is ∝ Ω̄ v̄); added
//! cross-flow yaw damping `−C_66 Ω̄|Ω̄|`; added sway force from yaw rate `C_24 Ω̄ v̄x`
//! (written with v̄x = v̄ cos β, equal to v̄ to second order in β, so that it is odd in v̄x as
//! Y_r is under the fore-and-aft mirror); the positional moment C_61…C_64 carries only the
//! viscous remainder of N'_v, the Munk moment being the C_λ21 term.
//!
//! # Coefficients
//!
//! [`estimate`] derives them from the main particulars: Clarke, Gedling & Hine (1983) linear
//! derivatives, Söding's (1982) surge added mass, cross-flow drag for the large-angle shape.
//! The mapping is written out in `docs/parameters.md` and in [`estimate`].

use crate::model::math::{finite_or_zero};
use crate::model::error::ModelError;
use super::inflow::Inflow;
use crate::units::{Bases, KNOT};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// Force base F_b of the example vessel (N): nominal useful thrust of the two pods at v0,
/// equal to the hull resistance at v0 (the value of `model::ShipParams::default()`).
/// Effective power F_b v0 = 1.94 MW = 0.60 × 3240 kW of propulsion motors.
pub const FORCE_BASE_N: f64 = 290.0e3;

/// C_66 calibrated (docs/model.md §13, §16a): the one free coefficient of the model, set by
/// `electricship.calibrate` so that the paper's maneuver at K_TR = 0.15 gives the published
/// circulation diameter D_C = 4.0 L (Fig. 6). The a-priori cross-flow estimate of
/// [`estimate`] is 0.8394; the calibration moved it by a factor 4.24 (7.24 before the
/// thruster suction took the momentum jet speed, docs/model.md §11.4). K_TR = 0.20 is not used
/// by the calibration (it stays a prediction). Rerun the script after any change of the
/// model that affects the turn, and update this value and docs/parameters.md.
pub const C66_CALIBRATED: f64 = 3.5593;

/// Main particulars of the ship and the two estimation choices that go with them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Particulars {
    /// Length between perpendiculars L (m).
    pub length: f64,
    /// Beam B (m).
    pub beam: f64,
    /// Mean draft T (m).
    pub draft: f64,
    /// Displacement as a mass, m = ρ∇ (kg).
    pub displacement: f64,
    /// Nominal speed v0 (m/s).
    pub v0: f64,
    /// Water density ρ (kg/m³).
    pub rho: f64,
    /// Yaw radius of gyration k_zz as a fraction of L (1); J_Z = m (k_zz L)².
    pub gyration_ratio: f64,
    /// Cross-flow drag coefficient C_D of the lateral plane L·T at 90° drift (1).
    pub cross_flow_cd: f64,
}

impl Default for Particulars {
    /// The example vessel "Arcticaborg" (docs/model.md §16a, example vessel particulars): L 65.1 m, B 16.4 m,
    /// T 2.9 m, 2043 t, 13 kn, sea water; k_zz = 0.25 L (Fossen's rule for smaller vessels);
    /// C_D = 0.9 (middle of the 0.8–1.0 range of ship sections in deep water).
    fn default() -> Self {
        Particulars {
            length: 65.1,
            beam: 16.4,
            draft: 2.9,
            displacement: 2043.0e3,
            v0: 13.0 * KNOT,
            rho: 1025.0,
            gyration_ratio: 0.25,
            cross_flow_cd: 0.9,
        }
    }
}

impl Particulars {
    /// Displaced volume ∇ = m/ρ (m³).
    pub fn volume(&self) -> f64 {
        self.displacement / self.rho
    }

    /// Block coefficient C_B = ∇/(L B T) (1); 0.644 for the example vessel.
    pub fn block_coefficient(&self) -> f64 {
        self.volume() / (self.length * self.beam * self.draft)
    }

    /// Checks that every particular is finite and positive.
    pub fn validate(&self) -> Result<(), ModelError> {
        let checks: [(&'static str, f64); 8] = [
            ("hull.L", self.length),
            ("hull.B", self.beam),
            ("hull.T", self.draft),
            ("hull.displacement", self.displacement),
            ("hull.v0", self.v0),
            ("hull.rho", self.rho),
            ("hull.gyration_ratio", self.gyration_ratio),
            ("hull.cross_flow_cd", self.cross_flow_cd),
        ];
        for (name, value) in checks {
            if !(value.is_finite() && value > 0.0) {
                return Err(ModelError::BadParameter { name, value, reason: "must be finite and > 0" });
            }
        }
        let cb = self.block_coefficient();
        if !(0.3..=1.0).contains(&cb) {
            return Err(ModelError::BadParameter {
                name: "hull.displacement",
                value: self.displacement,
                reason: "block coefficient m/(rho L B T) outside 0.3 ... 1.0",
            });
        }
        Ok(())
    }
}

/// Linear hydrodynamic derivatives in the prime system (SNAME axes, as [`Particulars`]):
/// forces on ½ρL²U², moments on ½ρL³U², v' = v/U, r' = rL/U, v̇' = v̇L/U², ṙ' = ṙL²/U².
/// So `Y_v = Y'_v ½ρL²U`, `Y_r = Y'_r ½ρL³U`, `N_v = N'_v ½ρL³U`, `N_r = N'_r ½ρL⁴U`,
/// `Y_v̇ = Y'_v̇ ½ρL³`, `N_ṙ = N'_ṙ ½ρL⁵` (1 each).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derivatives {
    /// Y'_v (1).
    pub y_v: f64,
    /// Y'_r (1).
    pub y_r: f64,
    /// N'_v (1), total (ideal-fluid Munk part included).
    pub n_v: f64,
    /// N'_r (1).
    pub n_r: f64,
    /// Y'_v̇ (1) = −λ22/(½ρL³).
    pub y_vdot: f64,
    /// Y'_ṙ (1).
    pub y_rdot: f64,
    /// N'_v̇ (1).
    pub n_vdot: f64,
    /// N'_ṙ (1) = −λ66/(½ρL⁵).
    pub n_rdot: f64,
}

/// Clarke, D., Gedling, P., Hine, G. (1983), "The application of manoeuvring criteria in hull
/// design using linear theory", Trans. RINA 125, 45–68 (the forms as Fossen's `clarke83`
/// in MSS / PythonVehicleSimulator uses them). With S = π (T/L)²:
///
/// ```text
/// −Y'_v/S = 1 + 0.40 C_B B/T              −Y'_v̇/S = 1 + 0.16 C_B B/T − 5.1 (B/L)²
/// −Y'_r/S = −1/2 + 2.2 B/L − 0.080 B/T    −Y'_ṙ/S = 0.67 B/L − 0.0033 (B/T)²
/// −N'_v/S = 1/2 + 2.4 T/L                 −N'_v̇/S = 1.1 B/L − 0.041 B/T
/// −N'_r/S = 1/4 + 0.039 B/T − 0.56 B/L    −N'_ṙ/S = 1/12 + 0.017 C_B B/T − 0.33 B/L
/// ```
/// (Y'/(T/L) and N'/(T/L) are the same derivatives on the bases ½ρLTU² and ½ρL²TU².)
pub fn clarke83(part: &Particulars) -> Derivatives {
    let (l, b, t) = (part.length, part.beam, part.draft);
    let cb = part.block_coefficient();
    let s = PI * (t / l).powi(2);
    let (bl, bt, tl) = (b / l, b / t, t / l);
    Derivatives {
        y_v: -s * (1.0 + 0.40 * cb * bt),
        y_r: -s * (-0.5 + 2.2 * bl - 0.080 * bt),
        n_v: -s * (0.5 + 2.4 * tl),
        n_r: -s * (0.25 + 0.039 * bt - 0.56 * bl),
        y_vdot: -s * (1.0 + 0.16 * cb * bt - 5.1 * bl * bl),
        y_rdot: -s * (0.67 * bl - 0.0033 * bt * bt),
        n_vdot: -s * (1.1 * bl - 0.041 * bt),
        n_rdot: -s * (1.0 / 12.0 + 0.017 * cb * bt - 0.33 * bl),
    }
}

/// Surge added mass λ11 = −X_u̇ (kg) by Söding (1982), as Fossen's MSS `addedMassSurge`:
/// `λ11 = 2.7 ρ ∇^(5/3) / L²`; 206 t = 0.101 m for the example vessel.
pub fn added_mass_surge_soding(part: &Particulars) -> f64 {
    2.7 * part.rho * part.volume().powf(5.0 / 3.0) / (part.length * part.length)
}

/// Parameters of the hull, per unit as the paper writes them (docs/model.md §1, §13), with the mass
/// data from which the similarity criteria are computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// C_11 (1): R̄_X at β = 0, v̄ = 1; = 1 by the nominal consistency Σ K_Pj P̄_ej = R̄_X.
    pub c11: f64,
    /// C_12 (1): −sin⁴1.5β term of (P32).
    pub c12: f64,
    /// C_13 (1): (2β/π)³ term of (P32); chosen so that R̄_X(90°) = 0.
    pub c13: f64,
    /// C_21 (1): sin2β cosβ term of (P33); small-angle sway slope 2 C_21 per rad.
    pub c21: f64,
    /// C_22 (1): sin²β term of (P33) = cross-flow drag, R̄_Y(90°) at v̄ = 1.
    pub c22: f64,
    /// C_23 (1): sin⁴2β term of (P33).
    pub c23: f64,
    /// C_24 (1): sway force from yaw rate, + C_24 Ω̄ v̄x (force on F_b per Ω̄ on v0/L).
    pub c24: f64,
    /// C_61 (1): sin2β term of (P34), viscous part of the positional moment (on F_b L/2).
    pub c61: f64,
    /// C_62 (1): sinβ term of (P34).
    pub c62: f64,
    /// C_63 (1): sin³2β term of (P34).
    pub c63: f64,
    /// C_64 (1): sin⁴2β term of (P34).
    pub c64: f64,
    /// C_65 (1): linear yaw damping, − C_65 Ω̄ v̄ (moment on F_b L/2).
    pub c65: f64,
    /// C_66 (1): quadratic cross-flow yaw damping, − C_66 Ω̄|Ω̄| (moment on F_b L/2).
    pub c66: f64,
    /// C_λ2 = (m + λ22)/(m + λ11) (1).
    pub c_lambda2: f64,
    /// C_λ21 = 2(λ22 − λ11)/(m + λ11) (1).
    pub c_lambda21: f64,
    /// N_X = L F_b/((m + λ11) v0²) (1).
    pub n_x: f64,
    /// N_Ω = L³ F_b/(2 (J_Z + λ66) v0²) (1).
    pub n_omega: f64,
    /// Mass data (SI) behind N_X, N_Ω, C_λ2, C_λ21.
    pub masses: MassData,
}

impl Default for Params {
    /// The example vessel: [`estimate`] on [`Particulars::default`] with [`FORCE_BASE_N`].
    fn default() -> Self {
        estimate(&Particulars::default(), FORCE_BASE_N)
    }
}

/// Mass data of the ship (SI), from which the similarity criteria are computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassData {
    /// Ship mass m (kg).
    pub mass: f64,
    /// Surge added mass λ11 (kg).
    pub lambda11: f64,
    /// Sway added mass λ22 (kg).
    pub lambda22: f64,
    /// Yaw moment of inertia J_Z about G (kg m²).
    pub j_z: f64,
    /// Yaw added moment of inertia λ66 (kg m²).
    pub lambda66: f64,
}

/// The similarity criteria `(N_X, N_Ω, C_λ2, C_λ21)` of (P29)–(P31) from the mass data and
/// the bases (L, v0, F_b):
/// `N_X = L F_b/((m+λ11) v0²)`, `N_Ω = L³ F_b/(2(J_Z+λ66) v0²)`,
/// `C_λ2 = (m+λ22)/(m+λ11)`, `C_λ21 = 2(λ22−λ11)/(m+λ11)`.
pub fn similarity_criteria(m: &MassData, b: &Bases) -> (f64, f64, f64, f64) {
    let v02 = b.speed * b.speed;
    let n_x = b.length * b.force / ((m.mass + m.lambda11) * v02);
    let n_omega = b.length.powi(3) * b.force / (2.0 * (m.j_z + m.lambda66) * v02);
    let c_lambda2 = (m.mass + m.lambda22) / (m.mass + m.lambda11);
    let c_lambda21 = 2.0 * (m.lambda22 - m.lambda11) / (m.mass + m.lambda11);
    (n_x, n_omega, c_lambda2, c_lambda21)
}

impl Params {
    /// Recomputes N_X, N_Ω, C_λ2, C_λ21 from the mass data for the bases. (The C_ij depend
    /// on F_b too: to change F_b, call [`estimate`] again.)
    pub fn recompute_criteria(&mut self, bases: &Bases) {
        let (n_x, n_omega, c2, c21) = similarity_criteria(&self.masses, bases);
        self.n_x = n_x;
        self.n_omega = n_omega;
        self.c_lambda2 = c2;
        self.c_lambda21 = c21;
    }

    /// Checks that the set can be integrated: criteria positive and finite, damping terms
    /// non-negative, every coefficient finite.
    pub fn validate(&self) -> Result<(), ModelError> {
        let bad = |name, value, reason| Err(ModelError::BadParameter { name, value, reason });
        for (name, value) in
            [("hull.N_X", self.n_x), ("hull.N_Omega", self.n_omega), ("hull.C_lambda2", self.c_lambda2)]
        {
            if !(value.is_finite() && value > 0.0) {
                return bad(name, value, "must be finite and > 0");
            }
        }
        for (name, value) in [("hull.m", self.masses.mass), ("hull.J_z", self.masses.j_z)] {
            if !(value.is_finite() && value > 0.0) {
                return bad(name, value, "must be finite and > 0 (a ship has mass and inertia)");
            }
        }
        for (name, value) in [("hull.C65", self.c65), ("hull.C66", self.c66), ("hull.C22", self.c22)] {
            if !(value.is_finite() && value >= 0.0) {
                return bad(name, value, "must be finite and >= 0 (damping)");
            }
        }
        for (name, value) in [
            ("hull.C11", self.c11),
            ("hull.C12", self.c12),
            ("hull.C13", self.c13),
            ("hull.C21", self.c21),
            ("hull.C23", self.c23),
            ("hull.C24", self.c24),
            ("hull.C61", self.c61),
            ("hull.C62", self.c62),
            ("hull.C63", self.c63),
            ("hull.C64", self.c64),
            ("hull.C_lambda21", self.c_lambda21),
        ] {
            if !value.is_finite() {
                return bad(name, value, "must be finite");
            }
        }
        Ok(())
    }
}

/// Force base factor K_F = ½ρL²v0²/F_b (1): a prime force Y' times K_F v̄² is a force on F_b;
/// a prime moment N' times 2 K_F v̄² is a moment on F_b L/2.
pub fn prime_force_factor(part: &Particulars, force_base_n: f64) -> f64 {
    0.5 * part.rho * part.length * part.length * part.v0 * part.v0 / force_base_n
}

/// Cross-flow factor k_LT = ½ρLTv0²/F_b (1): a force C_D ½ρLTv² on F_b is C_D k_LT v̄².
pub fn lateral_area_factor(part: &Particulars, force_base_n: f64) -> f64 {
    0.5 * part.rho * part.length * part.draft * part.v0 * part.v0 / force_base_n
}

/// Estimates the hull parameters from the main particulars and the force base F_b (N).
///
/// Mass data: m = displacement; λ11 by Söding (1982); λ22 = −Y'_v̇ ½ρL³ and
/// λ66 = −N'_ṙ ½ρL⁵ from Clarke et al. (1983); J_Z = m (k_zz L)².
///
/// Mapping of the prime derivatives ([`Derivatives`]) onto the paper's bases, with
/// K_F = ½ρL²v0²/F_b, k_LT = ½ρLTv0²/F_b, m'_11 = λ11/(½ρL³), m'_22 = λ22/(½ρL³):
/// * sway, small β: `−R̄_Y ≈ −2 C_21 β v̄²` must equal `Y'_v K_F β v̄²` ⇒ `C_21 = −Y'_v K_F/2`;
/// * cross-flow: `R̄_Y(90°) = C_22 = C_D k_LT` (the sin²β term is also the small-angle
///   cross-flow drag Y_v|v| v|v|);
/// * `C_23 = C_21 (1 − cos 45°)`: restores, at 45° where sin⁴2β peaks, the classical lift
///   shape C_21 sin 2β that the paper's C_21 sin 2β cos β undershoots;
/// * Munk: `N'_v,Munk = −(m'_22 − m'_11)` is the C_λ21 term; the viscous remainder
///   `N'_v − N'_v,Munk` maps as `2 C_61 + C_62 = 2 K_F (N'_v − N'_v,Munk)`, with `C_62 = 0`
///   (the moment must vanish at 90° for the astern mirror to be continuous), so
///   `C_61 = K_F (N'_v − N'_v,Munk)`; `C_63 = C_64 = 0`: cross-flow drag over a fore-and-aft
///   symmetric lateral plane gives no moment at any drift, and there are no captive data;
/// * yaw damping: `N'_r ½ρL⁴ U r` on F_b L/2 is `2 K_F N'_r Ω̄ v̄` ⇒ `C_65 = −2 K_F N'_r`;
/// * sway from yaw rate: `Y'_r ½ρL³ U r` on F_b is `K_F Y'_r Ω̄ v̄`, less the ideal-fluid part
///   −m'_11 already in the −(1/C_λ2) v̄x Ω̄ term ⇒ `C_24 = K_F (Y'_r + m'_11)` (so that the
///   linear model reproduces Clarke's Y'_r − m' exactly);
/// * cross-flow yaw damping: `N = −∫ ½ρ C_D T |x r| x r x dx = −½ρ C_D T r|r| L⁴/32` over
///   −L/2 … L/2, on F_b L/2 with r = Ω̄ v0/L ⇒ `C_66 = C_D k_LT/16`;
/// * surge: `C_11 = 1`; `C_12 = 0` (a least-squares fit of (P32) to the axial-flow shape
///   cos β|cos β| over 0…90° gives C_12 = −0.05, i.e. the sin⁴ term is not needed; with
///   C_12 = 0 the largest deviation is 0.043); `C_13` solves R̄_X(90°) = 0:
///   `C_11 cos 135° − C_12 sin⁴135° + C_13 = 0` ⇒ `C_13 = 0.7071 C_11 + 0.25 C_12`.
pub fn estimate(part: &Particulars, force_base_n: f64) -> Params {
    let d = clarke83(part);
    let q = 0.5 * part.rho;
    let l = part.length;
    let mass = part.displacement;
    let lambda11 = added_mass_surge_soding(part);
    let lambda22 = -d.y_vdot * q * l.powi(3);
    let lambda66 = -d.n_rdot * q * l.powi(5);
    let j_z = mass * (part.gyration_ratio * l).powi(2);
    let k_f = prime_force_factor(part, force_base_n);
    let k_lt = lateral_area_factor(part, force_base_n);
    let m11p = lambda11 / (q * l.powi(3));
    let m22p = lambda22 / (q * l.powi(3));
    let n_v_munk = -(m22p - m11p);
    let cd = part.cross_flow_cd;

    let c11 = 1.0;
    let c12 = 0.0;
    let b90 = 1.5 * FRAC_PI_2;
    let c13 = -(c11 * b90.cos() - c12 * b90.sin().powi(4));
    let c21 = -d.y_v * k_f / 2.0;
    let masses = MassData { mass, lambda11, lambda22, j_z, lambda66 };
    let bases = Bases { length: l, speed: part.v0, force: force_base_n };
    let (n_x, n_omega, c_lambda2, c_lambda21) = similarity_criteria(&masses, &bases);
    Params {
        c11,
        c12,
        c13,
        c21,
        c22: cd * k_lt,
        c23: c21 * (1.0 - FRAC_PI_4.cos()),
        c24: k_f * (d.y_r + m11p),
        c61: k_f * (d.n_v - n_v_munk),
        c62: 0.0,
        c63: 0.0,
        c64: 0.0,
        c65: -2.0 * k_f * d.n_r,
        c66: cd * k_lt / 16.0,
        c_lambda2,
        c_lambda21,
        n_x,
        n_omega,
        masses,
    }
}

/// Forces and moment on the ship in the per-unit bases: x, y on F_b (+ forward, + starboard),
/// n on F_b L/2 (+ bow to starboard).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Forces {
    /// Surge force, per unit of F_b.
    pub x: f64,
    /// Sway force, per unit of F_b.
    pub y: f64,
    /// Yaw moment about G, per unit of F_b L/2.
    pub n: f64,
}

/// The hull's own forces ([`resistance`]).
pub type HullForces = Forces;
/// The sum of propulsion, thrusters, rudder/pods acting on the hull ([`derivatives`]).
pub type ExternalForces = Forces;

impl std::ops::Add for Forces {
    type Output = Forces;
    fn add(self, o: Forces) -> Forces {
        Forces { x: self.x + o.x, y: self.y + o.y, n: self.n + o.n }
    }
}

impl std::ops::AddAssign for Forces {
    fn add_assign(&mut self, o: Forces) {
        *self = *self + o;
    }
}

/// Drift angle β = atan2(v̄y, v̄x) (rad, −π … π): > 0 when moving to starboard; 0 at rest.
pub fn drift_angle(vx: f64, vy: f64) -> f64 {
    finite_or_zero(vy).atan2(finite_or_zero(vx))
}

/// (P32) bracket: R̄_X/v̄² for 0 ≤ β ≤ π/2.
pub fn r_x_form(p: &Params, beta: f64) -> f64 {
    let b15 = 1.5 * beta;
    p.c11 * b15.cos() - p.c12 * b15.sin().powi(4) + p.c13 * (2.0 * beta / PI).powi(3)
}

/// (P33) bracket: R̄_Y/v̄² for 0 ≤ β ≤ π/2.
pub fn r_y_form(p: &Params, beta: f64) -> f64 {
    p.c21 * (2.0 * beta).sin() * beta.cos() + p.c22 * beta.sin().powi(2) + p.c23 * (2.0 * beta).sin().powi(4)
}

/// (P34) positional bracket: (M̄_PZ − M̄_DZ)_positional/v̄² for 0 ≤ β ≤ π/2 (viscous part;
/// > 0 for C_61 > 0 turns the bow towards the velocity, i.e. is stabilising).
pub fn m_pos_form(p: &Params, beta: f64) -> f64 {
    let s2 = (2.0 * beta).sin();
    p.c61 * s2 + p.c62 * beta.sin() + p.c63 * s2.powi(3) + p.c64 * s2.powi(4)
}

/// (P32)–(P34): the hull's forces on the ship at (v̄x, v̄y) (on v0) and Ω̄ (on v0/L):
///
/// ```text
/// x = −R̄_X,   y = −R̄_Y + C_24 Ω̄ v̄x,   n = M̄_pos − C_65 Ω̄ v̄ − C_66 Ω̄|Ω̄|
/// ```
/// R̄_X, R̄_Y, M̄_pos from the forms on β_f (module doc: |β| ahead, π − |β| astern) with the
/// symmetry signs. The paper's (P31) adds (M̄_PZ − M̄_DZ) with its −C_65 Ω̄ term inside; that
/// sign is kept, so C_65, C_66 > 0 oppose the yaw rate and C_61 > 0 is the stabilising
/// viscous moment. Non-finite inputs are read as 0.
pub fn resistance(p: &Params, vx: f64, vy: f64, omega: f64) -> HullForces {
    resistance_in(p, &Inflow::new(vx, vy, omega))
}

/// [`resistance`] from the inflow `f` of one evaluation (its v̄², |v̄| and β are computed once
/// per evaluation, with the operations `resistance` used itself: bit for bit the same).
pub fn resistance_in(p: &Params, f: &Inflow) -> HullForces {
    let (vx, om, v2, v, beta) = (f.vx, f.omega, f.v2, f.v, f.beta);
    let a = beta.abs();
    let side = if beta < 0.0 { -1.0 } else { 1.0 };
    let (bf, ahead) = if a <= FRAC_PI_2 { (a, 1.0) } else { (PI - a, -1.0) };
    let rx = ahead * r_x_form(p, bf) * v2;
    let ry = side * r_y_form(p, bf) * v2;
    let m_pos = side * ahead * m_pos_form(p, bf) * v2;
    Forces { x: -rx, y: -ry + p.c24 * om * vx, n: m_pos - p.c65 * om * v - p.c66 * om * om.abs() }
}

/// Dimension of the hull state.
pub const N: usize = 6;

/// Hull state: velocities in body axes and the track in earth axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    /// Surge velocity v̄x, per unit of v0.
    pub vx: f64,
    /// Sway velocity v̄y, per unit of v0 (+ to starboard).
    pub vy: f64,
    /// Yaw rate Ω̄, per unit of v0/L (+ bow to starboard).
    pub omega: f64,
    /// Position of G north X̄1, per unit of L.
    pub x1: f64,
    /// Position of G east Ȳ1, per unit of L.
    pub y1: f64,
    /// Heading ψ (rad, from north, + to starboard, unwrapped).
    pub psi: f64,
}

impl State {
    /// Flat layout `[v̄x, v̄y, Ω̄, X̄1, Ȳ1, ψ]`.
    pub fn to_array(&self) -> [f64; N] {
        [self.vx, self.vy, self.omega, self.x1, self.y1, self.psi]
    }

    /// Reads the first [`N`] values of `s` in the layout of [`State::to_array`]; `None` if
    /// `s` is shorter.
    pub fn from_slice(s: &[f64]) -> Option<State> {
        if s.len() < N {
            return None;
        }
        Some(State { vx: s[0], vy: s[1], omega: s[2], x1: s[3], y1: s[4], psi: s[5] })
    }
}

/// (P29)–(P31) and the trajectory: d/dT of the hull state under the external forces `f`
/// (propulsion, thrusters, rudder/pods; x, y on F_b, n on F_b L/2); the hull's own forces
/// come from [`resistance`].
///
/// ```text
/// dv̄x/dT = C_λ2 v̄y Ω̄ + N_X (f.x + x_h)
/// dv̄y/dT = −v̄x Ω̄/C_λ2 + (N_X/C_λ2)(f.y + y_h)
/// dΩ̄/dT  = −(N_Ω/N_X) C_λ21 v̄x v̄y + N_Ω (f.n + n_h)
/// dX̄1/dT = v̄x cos ψ − v̄y sin ψ,  dȲ1/dT = v̄x sin ψ + v̄y cos ψ,  dψ/dT = Ω̄
/// ```
/// The Coriolis/Munk signs are those of the rigid body + added mass equations (module doc).
pub fn derivatives(p: &Params, x: &State, f: &ExternalForces) -> State {
    derivatives_in(p, x, f, &Inflow::new(x.vx, x.vy, x.omega))
}

/// [`derivatives`] with the hull's forces from the inflow `inflow` of the same state
/// ([`resistance_in`]).
pub fn derivatives_in(p: &Params, x: &State, f: &ExternalForces, inflow: &Inflow) -> State {
    let h = resistance_in(p, inflow);
    let (vx, vy, om, psi) =
        (finite_or_zero(x.vx), finite_or_zero(x.vy), finite_or_zero(x.omega), finite_or_zero(x.psi));
    let (fx, fy, fnz) = (finite_or_zero(f.x) + h.x, finite_or_zero(f.y) + h.y, finite_or_zero(f.n) + h.n);
    let (s, c) = psi.sin_cos();
    State {
        vx: p.c_lambda2 * vy * om + p.n_x * fx,
        vy: -vx * om / p.c_lambda2 + p.n_x / p.c_lambda2 * fy,
        omega: -(p.n_omega / p.n_x) * p.c_lambda21 * vx * vy + p.n_omega * fnz,
        x1: vx * c - vy * s,
        y1: vx * s + vy * c,
        psi: om,
    }
}

/// Linearised sway–yaw system at straight run v̄x = 1: the 2×2 Jacobian
/// `∂(dv̄y/dT, dΩ̄/dT)/∂(v̄y, Ω̄)` of [`derivatives`] with the extra forces `extra(vx, vy, Ω̄)`
/// (e.g. the pods'), by central differences (the forms are C¹ at β = 0).
pub fn sway_yaw_jacobian(p: &Params, extra: &dyn Fn(f64, f64, f64) -> Forces) -> [[f64; 2]; 2] {
    let h = 1e-7;
    let rhs = |vy: f64, om: f64| {
        let x = State { vx: 1.0, vy, omega: om, ..State::default() };
        let d = derivatives(p, &x, &extra(1.0, vy, om));
        (d.vy, d.omega)
    };
    let (a_p, b_p) = rhs(h, 0.0);
    let (a_m, b_m) = rhs(-h, 0.0);
    let (c_p, d_p) = rhs(0.0, h);
    let (c_m, d_m) = rhs(0.0, -h);
    [[(a_p - a_m) / (2.0 * h), (c_p - c_m) / (2.0 * h)], [(b_p - b_m) / (2.0 * h), (d_p - d_m) / (2.0 * h)]]
}

/// Eigenvalues of a real 2×2 matrix as `(re1, im1, re2, im2)`, re1 ≥ re2.
pub fn eigenvalues_2x2(a: &[[f64; 2]; 2]) -> (f64, f64, f64, f64) {
    let tr = a[0][0] + a[1][1];
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    let disc = tr * tr / 4.0 - det;
    if disc >= 0.0 {
        let r = disc.sqrt();
        (tr / 2.0 + r, 0.0, tr / 2.0 - r, 0.0)
    } else {
        let i = (-disc).sqrt();
        (tr / 2.0, i, tr / 2.0, -i)
    }
}

#[cfg(test)]
mod tests;
