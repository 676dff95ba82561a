"""Published MMG coefficient sets of real hulls, with their particulars, rudder, screw and sources:
the data scripts/validate-estimate runs against hull.estimate (docs/mmg.md section 5a).

Each entry gives the particulars (L, B, d in m, displaced volume in m3, x_G in m, + forward,
k_zz / L), the approach speed, the rudder rate, the hull coefficients ("hull": the MMG standard
method's R'_0, added masses and X'_vv ... N'_rrr in its prime system, Yasukawa & Yoshimura 2015,
J Mar Sci Technol 20:37-52) and the ship's own rudder and screw ("gear"), named as the FMU's
parameters mmg.*. KVLCC2 is the FMU's preset (vessel.preset = 1) and needs no entry values.
The open-water curve K_T = k0 + k1 J + k2 J^2 and, where published, the torque curve
K_Q = q0 + q1 J + q2 J^2 ("kq"; the FMU takes K_Q / K_T at the self-propulsion point).

Provenance, per hull ("source", "independent"): a set counts as an independent check of the
regressions only when its hull coefficients come from captive-model tests of that hull.
Facts and figures only are taken from the repositories named; every value below is written as
the source states it, with the conversions named.
"""
from __future__ import annotations

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

KN = 1852.0 / 3600.0
# S-175's (Y23) kappa: eta (1 + kappa (s - 1))^2 + 1 - eta = 1 + 0.631 (s^2 - 1), Son & Nomoto's slipstream
# with their kappa 0.631, at its self-propulsion point (scripts/validate_estimate.self_propulsion: J 0.785,
# K_T 0.170, s = sqrt(1 + 8 K_T/(pi J^2)) = 1.305, eta = D_P/H_R = 0.842)
S175_KAPPA = 0.773

HULLS = {
    "kvlcc2": {
        "name": "KVLCC2 (VLCC tanker, full scale)",
        "source": ("Yasukawa & Yoshimura (2015), J Mar Sci Technol 20:37-52, Tables 1-4: the FMU's vessel.preset = 1 "
                   "(src/model/ship/vessel.rs, mmg.rs Params::kvlcc2)"),
        "independent": True,
        "preset_only": True,
        "u0": 15.5 * KN,
        # the preset's hull coefficients (Tables 3-4 of Yasukawa & Yoshimura 2015), for --keep
        "hull": {
            "m_x": 0.022, "m_y": 0.223, "J_z": 0.011, "R0": 0.022,
            "X_vv": -0.040, "X_vr": 0.002, "X_rr": 0.011, "X_vvvv": 0.771,
            "Y_v": -0.315, "Y_r": 0.083, "Y_vvv": -1.607, "Y_vvr": 0.379, "Y_vrr": -0.391, "Y_rrr": 0.008,
            "N_v": -0.137, "N_r": -0.049, "N_vvv": -0.030, "N_vvr": -0.294, "N_vrr": 0.055, "N_rrr": -0.013,
        },
    },
    "kcs": {
        "name": "KCS (KRISO container ship, full scale 1:105 of the 2.19 m model)",
        "source": ("Fukui, Yokota, Yano, Kondo, Nakano & Yoshimura (2016), '4-DOF mathematical model for manoeuvring "
                   "simulation including roll motion', J. JASNAOE 24, 167-179, Tables 1, 3, 4 (captive-model tests of "
                   "the 2.19 m model), as quoted in scottcampbelldata/margoengine packages/physics/src/ship/kcs.ts "
                   "(commit 3b2e7f40dd1b9eb451dc7a7a320ccec8c04e4b68; its version at 4b963d462544f9452574ac89f7a0b5df7fb90959 "
                   "has the same 3-DOF values): their Y'_r - m'_x and X'_vr + m'_y returned to "
                   "the MMG standard's Y'_r and X'_vr there; the 3-DOF (upright) coefficients taken, the heel terms "
                   "dropped. Not from captive tests (filled there, named): m'_x (Brix), m'_y, J'_z (Clarke et al. "
                   "1983 - the estimate's own formula), x'_P -0.48 and the wake change C_1, C_2 (KVLCC2's), f_alpha "
                   "by Fujii's formula for the aspect ratio 2.168; the open-water curve is a quadratic fit there to "
                   "the SVA stock propeller VP1193 table of SIMMAN 2014; rudder rate 2.32 deg/s and the 24 kn "
                   "approach (Fn 0.26) from the SIMMAN 2008 KCS conditions"),
        "independent": True,
        "L": 230.0, "B": 0.3067 * 105.0, "d": 0.1029 * 105.0, "cb": 0.6505, "x_G": -0.0148 * 230.0, "k_zz": 0.25,
        "u0": 0.26 * (9.80665 * 230.0) ** 0.5,
        "hull": {
            "m_x": 0.005353, "m_y": 0.1786, "J_z": 0.010344, "R0": 0.0183,
            "X_vv": -0.0603, "X_vr": 0.1218 - 0.1786, "X_rr": -0.0162, "X_vvvv": -0.076,
            "Y_v": -0.2162, "Y_r": 0.0245 + 0.005353, "Y_vvv": -1.7028, "Y_vvr": -0.5658, "Y_vrr": -0.8564,
            "Y_rrr": -0.0105,
            "N_v": -0.1172, "N_r": -0.0443, "N_vvv": -0.171, "N_vvr": -0.5602, "N_vrr": -0.02, "N_rrr": -0.0369,
        },
        "gear": {
            "D_P": 0.0756 * 105.0, "k0": 0.50239, "k1": -0.33806, "k2": -0.13576, "t_P": 0.178, "w_P0": 0.353,
            "x_P": -0.48, "C1": 2.0, "C2_pos": 1.6, "C2_neg": 1.1,
            # A_R = L d / 53.57, span from the aspect ratio 2.168, Fujii's lift slope 6.13 A/(A + 2.25)
            "A_R": 230.0 * 0.1029 * 105.0 / 53.57, "H_R": (2.168 * 230.0 * 0.1029 * 105.0 / 53.57) ** 0.5,
            "f_alpha": 6.13 * 2.168 / (2.168 + 2.25), "t_R": 0.441, "a_H": 0.232, "x_H": -0.711, "x_R": -0.5,
            "eps": 0.9, "kappa": 0.713, "l_R": -0.774, "gamma_R_pos": 0.412, "gamma_R_neg": 0.412,
        },
        "kq": (0.072492, -0.039802, -0.021634),
        "rudder_rate_deg_s": 2.32,
    },
    "seiun_maru": {
        "name": "Seiun Maru (training ship, 105 m)",
        "source": ("nikpau/mmgdynamics src/mmgdynamics/calibrated_vessels.py (commit "
                   "e00cbfe60846abdae77fd1cfe101467a42b9757e), 'seiunmaru', which names Yoshimura & Masumoto (2012), "
                   "MARSIM 2012, for its hull derivatives, t_R, x'_H; Kijima et al. (1990) for w_P0; Quadvlieg (2013) "
                   "for a_H; Clarke et al. (1983) and Zhou et al. (1983) for the added masses. Seven of its twelve "
                   "nonlinear derivatives and N'_v equal the estimate's values on its particulars to within 0.0004 "
                   "(scripts/validate-estimate): the set is partly the regressions themselves, NOT an independent "
                   "check. Displacement: its mass over 1000 kg/m3 (C_B 0.508 as it states). Its open-water line "
                   "K_T = 0.4 - 0.4 J ('J_int', 'J_slo'); no torque curve (K_Q/K_T 0.12 assumed, motor load only); "
                   "no approach speed (Fn 0.20 chosen), no wake-change constants (KVLCC2's), no x_R (-0.5); the rudder "
                   "span from its D_P / H_R = 0.96"),
        "independent": False,
        "L": 105.0, "B": 17.91, "d": 5.966, "cb": 5701.565 / (105.0 * 17.91 * 5.966), "x_G": -2.249, "k_zz": 0.25,
        "u0": 0.20 * (9.80665 * 105.0) ** 0.5,
        "hull": {
            "m_x": 0.0167, "m_y": 0.1576, "J_z": 0.009, "R0": 0.016,
            "X_vv": -0.0804, "X_vr": 0.072, "X_rr": 0.022, "X_vvvv": 0.439,
            "Y_v": -0.317, "Y_r": 0.052, "Y_vvv": -1.604, "Y_vvr": -0.75, "Y_vrr": -0.8599, "Y_rrr": -0.051,
            "N_v": -0.1136, "N_r": -0.0795, "N_vvv": -0.3095, "N_vvr": -0.6257, "N_vrr": -0.3143, "N_rrr": -0.0502,
        },
        "gear": {
            "D_P": 4.7, "k0": 0.4, "k1": -0.4, "k2": 0.0, "KQ_per_KT": 0.12, "t_P": 0.21, "w_P0": 0.204,
            "x_P": -0.5, "C1": 2.0, "C2_pos": 1.6, "C2_neg": 1.1,
            "A_R": 13.405, "H_R": 4.7 / 0.96, "f_alpha": 2.88, "t_R": 0.341, "a_H": 0.236, "x_H": -0.4, "x_R": -0.5,
            "eps": 1.033, "kappa": 0.676, "l_R": -0.947, "gamma_R_pos": 0.394, "gamma_R_neg": 0.312,
        },
        "rudder_rate_deg_s": 2.32,
    },
    "s175": {
        "name": "S-175 (SR108 container ship, 175 m)",
        "source": ("Son & Nomoto (1981), 'On the coupled motion of steering and rolling of a high speed container "
                   "ship', J. Soc. Nav. Arch. Japan 150 (Naval Architecture and Ocean Engineering 20 (1982), 73-83): "
                   "captive-model tests of the S-175, as quoted in cybergalactic/MSS VESSELS/container.m (commit "
                   "03a0385f3b0e82ce767639dcd61499ea69473919; VESSELS/models/container.m at "
                   "7fdf92d65d43f565f74bf37dba4773a5af723e06 has the same values; other repositories quote MSS). "
                   "Its prime system is 1/2 rho L^2 U^2 (forces), 1/2 rho L^3 U^2 (moment), 1/2 rho L^3 (mass), "
                   "1/2 rho L^5 (inertia): every coefficient times L/d = 175/8.5 into the MMG standard's; Y'_r and "
                   "X'_vr are already the MMG standard's (the -(m+m_x) u r, (m+m_y) v r written apart there); "
                   "R'_0 = -X'_uu; its 4-DOF set's upright (3-DOF) terms taken, the heel terms dropped; X'_vvvv: "
                   "none there (0). d: the mean of its 8.0 / 9.0 m drafts; x_G 0, k_zz/L from its I'_z / m'. "
                   "Rudder: t_R = 1 - its c_RX; a_H, x'_H, epsilon, x'_R as there; its rudder inflow "
                   "v_R = gamma v' + c_Rr r' + c_Rrrr r'^3 + c_Rrrv r'^2 v' taken to the standard's linear "
                   "gamma_R (0.088) and l'_R = c_Rr / gamma (its two cubic terms dropped, named); its slipstream "
                   "u_R = eps u_P sqrt(1 + kappa 8 K_T/(pi J^2)) taken to (Y23) by the kappa that gives the same "
                   "u_R at the self-propulsion point (S175_KAPPA above); f_alpha by Fujii's formula for "
                   "its aspect ratio 1.8219. Not in the source (chosen, named): the approach speed (Fn 0.20), the "
                   "wake-change constants C_1, C_2 (KVLCC2's; its own wake law is quadratic in beta_P), no torque "
                   "curve (K_Q/K_T 0.12 assumed, motor load only), rudder rate 2.32 deg/s. Independent: a captive "
                   "set of that hull from 1981, not either regression's output (neither paper lists its ships' "
                   "values, so whether the S-175 is in their databases is not known here)"),
        "independent": True,
        "L": 175.0, "B": 25.4, "d": 8.5, "cb": 21222.0 / (175.0 * 25.4 * 8.5), "x_G": 0.0,
        "k_zz": (0.000456 / 0.00792) ** 0.5,
        "u0": 0.20 * (9.80665 * 175.0) ** 0.5,
        "hull": {k: v * 175.0 / 8.5 for k, v in {
            "m_x": 0.000238, "m_y": 0.007049, "J_z": 0.000419, "R0": 0.0004226,
            "X_vv": -0.00386, "X_vr": -0.00311, "X_rr": 0.00020, "X_vvvv": 0.0,
            "Y_v": -0.0116, "Y_r": 0.00242, "Y_vvv": -0.109, "Y_vvr": 0.0214, "Y_vrr": -0.0405, "Y_rrr": 0.00177,
            "N_v": -0.0038545, "N_r": -0.00222, "N_vvv": 0.001492, "N_vvr": -0.0424, "N_vrr": 0.00156,
            "N_rrr": -0.00229,
        }.items()},
        "gear": {
            "D_P": 6.533, "k0": 0.527, "k1": -0.455, "k2": 0.0, "KQ_per_KT": 0.12, "t_P": 0.175, "w_P0": 0.184,
            "x_P": -0.526, "C1": 2.0, "C2_pos": 1.6, "C2_neg": 1.1,
            "A_R": 33.0376, "H_R": (1.8219 * 33.0376) ** 0.5, "f_alpha": 6.13 * 1.8219 / (1.8219 + 2.25),
            "t_R": 1.0 - 0.71, "a_H": 0.237, "x_H": -0.48, "x_R": -0.5, "eps": 0.921, "kappa": S175_KAPPA,
            "l_R": -0.156 / 0.088, "gamma_R_pos": 0.088, "gamma_R_neg": 0.088,
        },
        "rudder_rate_deg_s": 2.32,
    },
}

# Searched and not used (docs/mmg.md section 5a): Esso Osaka (NAOE-5thLab/mmg-1p1r-simulator, its
# 3 m model's MMG_params.csv): a low-speed cross-flow hull model (X'_uu, cross-flow drag integrals),
# not the MMG standard's polynomial in v', r', so it cannot be run with the FMU's MMG hull as published;
# Esso Osaka in cybergalactic/MSS VESSELS/EssoOsaka.m (Abkowitz 1980, system identification from
# trials, rudder in the derivatives), MSS's Mariner and Esso Bernicia (Abkowitz-type models): not in
# the MMG form with a separable rudder; the other KVLCC2 sets found are Yasukawa & Yoshimura's again.
