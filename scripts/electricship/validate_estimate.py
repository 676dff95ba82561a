#!/usr/bin/env python3
"""hull.estimate validated across published hulls (docs/mmg.md section 5a).

For each hull of scripts/electricship/published_hulls.py (KVLCC2, KCS, Seiun Maru, S-175) the FMU runs with the MMG
hull (hull.model = 1, from vessel.preset = 1) twice: once with the published hull coefficients
("published") and once with only the particulars set and hull.estimate = true ("estimate"); the
ship's own rudder, screw and drive in both (the drive sized as the KVLCC2 preset's: rated at 1.5 x
the self-propulsion shaft power, its part-load speed the self-propulsion rpm, held; the force base
F_b = the published straight-run resistance at the approach speed, so the estimate's R'_0, which is
that base and not a regression, equals the published one). Maneuvers: a 35 deg starboard turning
circle (advance and tactical diameter, tracked inside the FMU, maneuver.*) and a 10/10 zig-zag
first to starboard executed inside the FMU (maneuver.kind = 1: first and second overshoot).
Also printed: the particulars C_B, L/B, B/T; the coefficients in use (effective.mmg.*) of both
runs side by side; and the hull's sway force Y'_H and yaw moment N'_H over a hard turn's states
(drift 5 ... 20 deg, r' 0.2 ... 0.6) for both sets (the worst difference: Y' relative to the
published value, N' relative to the largest published |N'| over the states).

Prints a table (or --json: one JSON object, lengths in ship lengths L, angles in degrees); writes
nothing. Each hull takes about 4 runs of the FMU (--no-zigzag: 2).

--family selects the regression of the estimate's nonlinear derivatives (hull.estimate_nonlinear,
docs/mmg.md section 5): yoshimura (0, Yoshimura & Masumoto 2012), lee (1, Lee et al. 1998) or lee-ym-yaw (2, Lee
et al. with Yoshimura & Masumoto's N'_vvr and N'_rrr: the FMU's default, and this script's).

Usage: scripts/validate-estimate [--hull kcs ...] [--family yoshimura|lee|lee-ym-yaw] [--keep linear|nonlinear]
                                 [--no-zigzag] [--json] [--fmu PATH]
"""
from __future__ import annotations

import argparse
import json
import math
import sys

from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)
    venv_python.ensure()

from electricship import published_hulls  # noqa: E402

RHO = 1025.0  # the FMU's sea water (kg/m3)
STEP_S = 2.0  # communication step (s): the indicators are tracked inside the FMU at every step
APPROACH_S = 60.0
POWER_MARGIN = 1.5  # motor rating over the self-propulsion shaft power, as the KVLCC2 preset
N_PROP, MAX_SETS = 2, 2  # two motors in tandem on the one shaft; two generator sets
HULL_KEYS = ("m_x", "m_y", "J_z", "R0", "X_vv", "X_vr", "X_rr", "X_vvvv", "Y_v", "Y_r", "Y_vvv", "Y_vvr", "Y_vrr",
             "Y_rrr", "N_v", "N_r", "N_vvv", "N_vvr", "N_vrr", "N_rrr")
# --keep: the published coefficients kept in the estimate run (the others estimated), to tell
# which formula family an estimate's miss comes from
GROUPS = {"linear": ("m_x", "m_y", "J_z", "Y_v", "Y_r", "N_v", "N_r"),
          "nonlinear": ("X_vv", "X_vr", "X_rr", "X_vvvv", "Y_vvv", "Y_vvr", "Y_vrr", "Y_rrr", "N_vvv", "N_vvr", "N_vrr",
                        "N_rrr")}
# --family: the value of hull.estimate_nonlinear (mmg_regress::NonlinearFamily)
FAMILIES = {"yoshimura": 0, "lee": 1, "lee-ym-yaw": 2}
DEFAULT_FAMILY = "lee-ym-yaw"  # the FMU's start value of hull.estimate_nonlinear
DRIFT_DEG = (5.0, 10.0, 15.0, 20.0)
R_PRIME = (0.2, 0.3, 0.4, 0.5, 0.6)


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="scripts/validate-estimate", description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 1)[1], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--hull", nargs="+", choices=tuple(published_hulls.HULLS), default=list(published_hulls.HULLS),
                    help="the hulls to run (default all)")
    ap.add_argument("--no-zigzag", action="store_true", help="turning circles only")
    ap.add_argument("--keep", choices=tuple(GROUPS), default=None,
                    help="diagnosis: in the estimate run keep the published linear (Clarke et al.: added masses, Y'_v, "
                         "Y'_r, N'_v, N'_r) or nonlinear (X'_vv ... N'_rrr) coefficients, estimate only the others")
    ap.add_argument("--family", choices=tuple(FAMILIES), default=DEFAULT_FAMILY,
                    help="the estimate's nonlinear regression: yoshimura = Yoshimura & Masumoto 2012, "
                         "lee = Lee et al. 1998, lee-ym-yaw = Lee et al. with Yoshimura & Masumoto's N'_vvr, N'_rrr "
                         "(hull.estimate_nonlinear 0 / 1 / 2; default lee-ym-yaw, as the FMU's)")
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of the table")
    ap.add_argument("--fmu", default=None, help="the FMU (default target/fmu/ElectricShip.fmu or $ELECTRIC_SHIP_FMU)")
    return ap


def self_propulsion(h: dict) -> tuple[float, float, float]:
    """(n in rev/s, K_Q/K_T, shaft power in W) at the approach speed with the published R'_0
    (thrust (1 - t_P) T = R'_0 1/2 rho L d U^2, the MMG standard's propeller)."""
    g, L, d, u = h["gear"], h["L"], h["d"], h["u0"]
    resistance = h["hull"]["R0"] * 0.5 * RHO * L * d * u * u
    up, dp = (1.0 - g["w_P0"]) * u, g["D_P"]
    k = resistance / ((1.0 - g["t_P"]) * RHO * dp ** 4)
    a, b, c = g["k0"], g["k1"] * up / dp, g["k2"] * up * up / (dp * dp) - k
    n = (-b + math.sqrt(b * b - 4.0 * a * c)) / (2.0 * a)
    j = up / (n * dp)
    kt = g["k0"] + g["k1"] * j + g["k2"] * j * j
    q = h.get("kq")
    kq_kt = (q[0] + q[1] * j + q[2] * j * j) / kt if q else g["KQ_per_KT"]
    torque = RHO * n * n * dp ** 5 * kq_kt * kt
    return n, kq_kt, 2.0 * math.pi * n * torque


def starts(h: dict, estimate: bool, defaults: dict, keep: str | None = None, family: str = DEFAULT_FAMILY) -> dict:
    """The FMU's start values of a run of hull `h`: its particulars, rudder, screw and drive,
    and the published hull coefficients unless `estimate` (then hull.estimate = true).
    `defaults`: the FMU's declared start values (the example vessel's motor and generator sets);
    `keep`: a key of GROUPS whose published coefficients the estimate run keeps; `family`: a key of
    FAMILIES, the estimate's nonlinear regression."""
    s = {"vessel.preset": 1, "hull.model": 1, "hull.estimate": estimate, "vessel.u_start": h["u0"],
         "propulsion[1].alpha_set": 1.0, "propulsion[2].alpha_set": 1.0}
    if estimate:
        s["hull.estimate_nonlinear"] = FAMILIES[family]
    if h.get("preset_only"):
        if estimate and keep:
            # a value equal to the preset's counts as not set (docs/mmg.md section 5): the preset's own
            # published values are marked as set by a relative change of 1e-12
            s.update({f"mmg.{k}": h["hull"][k] * (1.0 + 1e-12) for k in GROUPS[keep]})
        return s
    n, kq_kt, p_shaft = self_propulsion(h)
    s_r = defaults["propulsionMotor.s_r"]
    p_rated = POWER_MARGIN * p_shaft / N_PROP
    n_rated = n * (1.0 - s_r) / (1.0 - s_r / POWER_MARGIN)  # rev/s: the part-load speed is n
    w = 2.0 * math.pi * n_rated
    resistance = h["hull"]["R0"] * 0.5 * RHO * h["L"] * h["d"] * h["u0"] ** 2
    scale = 1.25 * N_PROP * p_rated / (MAX_SETS * defaults["genset.P_rated"])
    s.update({
        "ship.L": h["L"], "ship.B": h["B"], "ship.draft": h["d"], "ship.displacement": RHO * h["cb"] * h["L"] * h["B"] * h["d"],
        "ship.v0": h["u0"], "ship.eta_D": resistance * h["u0"] / (N_PROP * p_rated),
        "mmg.x_G": h["x_G"], "mmg.k_zz": h["k_zz"], "mmg.KQ_per_KT": kq_kt,
        "propulsionMotor.P_rated": p_rated, "propulsionMotor.omega_rated": w, "propulsionMotor.J": 2.0 * p_rated / (w * w),
        "genset.P_rated": scale * defaults["genset.P_rated"], "genset.S_rated": scale * defaults["genset.S_rated"],
        "genset.J": scale * defaults["genset.J"], "rudder.rate_max": math.radians(h["rudder_rate_deg_s"]),
    })
    s.update({f"mmg.{k}": v for k, v in h["gear"].items()})
    kept = h["hull"] if not estimate else {k: h["hull"][k] for k in GROUPS[keep]} if keep else {}
    s.update({f"mmg.{k}": v for k, v in kept.items()})
    return s


def _run(ship, values: dict, maneuver: str) -> dict:
    """One run: approach APPROACH_S, then the turning circle to 200 deg of heading change or the
    10/10 zig-zag to its second overshoot; the FMU's own indicators and the coefficients in use."""
    ship.reset()
    zz = maneuver == "zigzag"
    if zz:
        values = {**values, "maneuver.kind": 1, "maneuver.zigzag_azimuth": math.radians(10.0),
                  "maneuver.zigzag_heading": math.radians(10.0)}
    ship.initialize(values)
    length = ship.get("ship.L")
    coeffs = {k: ship.get(f"effective.mmg.{k}") for k in HULL_KEYS}
    while ship.t < APPROACH_S - 1e-9:
        ship.step(STEP_S)
    psi0 = ship.get("ship.psi")
    ship.set("maneuver.start", True)
    if not zz:
        ship.set("rudder.angle_set", math.radians(35.0))
    t_max = APPROACH_S + 200.0 * length / ship.get("ship.v0")
    while ship.t < t_max:
        ship.step(STEP_S)
        if zz and ship.get("maneuver.overshoot2") >= 0.0:
            break
        if not zz and ship.get("ship.psi") - psi0 > math.radians(200.0):
            break
    out = {"coeffs": coeffs, "length_m": length}
    if zz:
        out.update({k: (math.degrees(v) if v >= 0.0 else None)
                    for k, v in (("overshoot1_deg", ship.get("maneuver.overshoot1")),
                                 ("overshoot2_deg", ship.get("maneuver.overshoot2")))})
    else:
        done = ship.get("ship.psi") - psi0 > math.radians(180.0)
        out["advance_L"] = ship.get("maneuver.advance") / length
        out["tactical_diameter_L"] = ship.get("maneuver.tactical_diameter") / length if done else None
    return out


def hull_forces(c: dict) -> list[tuple[float, float, float, float]]:
    """(drift deg, r', Y'_H, N'_H) over the turn's states: the MMG standard's (Y5)/(N5) hull
    polynomials at v' = -sin(drift) (a starboard turn: r' > 0, the bow inside the circle)."""
    rows = []
    for b in DRIFT_DEG:
        v = -math.sin(math.radians(b))
        for r in R_PRIME:
            y = c["Y_v"] * v + c["Y_r"] * r + c["Y_vvv"] * v ** 3 + c["Y_vvr"] * v * v * r + c["Y_vrr"] * v * r * r + c["Y_rrr"] * r ** 3
            n = c["N_v"] * v + c["N_r"] * r + c["N_vvv"] * v ** 3 + c["N_vvr"] * v * v * r + c["N_vrr"] * v * r * r + c["N_rrr"] * r ** 3
            rows.append((b, r, y, n))
    return rows


def force_agreement(pub: dict, est: dict) -> dict:
    """Worst Y' difference relative to the published |Y'| at that state, and worst N' difference
    relative to the largest published |N'| over the states."""
    fp, fe = hull_forces(pub), hull_forces(est)
    n_max = max(abs(r[3]) for r in fp)
    y_rel = [(abs(e[2] - p[2]) / abs(p[2]), p[0], p[1], e[2], p[2]) for p, e in zip(fp, fe) if abs(p[2]) > 1e-9]
    worst = max(y_rel)
    return {"Y_worst_rel": worst[0], "Y_worst_at": [worst[1], worst[2]], "Y_worst_est_pub": [worst[3], worst[4]],
            "N_worst_of_max": max(abs(e[3] - p[3]) for p, e in zip(fp, fe)) / n_max}


def particulars(h: dict) -> dict:
    if h.get("preset_only"):
        L, B, d, cb = 320.0, 58.0, 20.8, 312600.0 / (320.0 * 58.0 * 20.8)
    else:
        L, B, d, cb = h["L"], h["B"], h["d"], h["cb"]
    return {"C_B": cb, "L/B": L / B, "B/T": B / d}


def validate(fmu: str, keys, zigzag: bool = True, keep: str | None = None, family: str = DEFAULT_FAMILY) -> dict:
    """The measured comparison for the hulls `keys` (see the module doc)."""
    import fmpy
    from electricship import fmu_instance

    md = fmpy.read_model_description(fmu, validate=False)
    defaults = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}
    ship = fmu_instance.ShipFmu(fmu, "validate")
    out = {}
    try:
        for key in keys:
            h = published_hulls.HULLS[key]
            res = {"name": h["name"], "independent": h["independent"], "particulars": particulars(h)}
            for label, est in (("published", False), ("estimate", True)):
                v = starts(h, est, defaults, keep, family)
                res[label] = _run(ship, v, "turning")
                if zigzag:
                    res[label].update({k: w for k, w in _run(ship, v, "zigzag").items() if k.startswith("overshoot")})
            res["forces"] = force_agreement(res["published"]["coeffs"], res["estimate"]["coeffs"])
            out[key] = res
    finally:
        ship.close()
    return out


def _rel(e, p):
    return None if e is None or p is None else (e - p) / p


def table(out: dict) -> list[str]:
    lines = []
    for key, r in out.items():
        p, e = r["published"], r["estimate"]
        pt = r["particulars"]
        lines.append(f"{r['name']} [{key}]{'' if r['independent'] else ' (NOT independent of the regression)'}: "
                     f"C_B {pt['C_B']:.3f}, L/B {pt['L/B']:.2f}, B/T {pt['B/T']:.2f}")
        for k, unit in (("advance_L", "L"), ("tactical_diameter_L", "L"), ("overshoot1_deg", "deg"), ("overshoot2_deg", "deg")):
            if k in p:
                d = _rel(e[k], p[k])
                fmt = (lambda x: "n/a" if x is None else f"{x:.2f}")
                lines.append(f"  {k:20s} published {fmt(p[k]):>7s} {unit:3s} estimate {fmt(e[k]):>7s} {unit:3s}"
                             + ("" if d is None else f"  ({100 * d:+.1f} %)"))
        f = r["forces"]
        lines.append(f"  hull forces over drift 5..20 deg, r' 0.2..0.6: Y'_H worst {100 * f['Y_worst_rel']:.0f} % "
                     f"(at drift {f['Y_worst_at'][0]:g} deg, r' {f['Y_worst_at'][1]:g}: {f['Y_worst_est_pub'][0]:.3f} / "
                     f"{f['Y_worst_est_pub'][1]:.3f}), N'_H worst {f['N_worst_of_max']:.2f} of the largest |N'_H|")
        lines.append("  coefficient    published  estimate")
        for k in HULL_KEYS:
            lines.append(f"  {k:12s} {p['coeffs'][k]:10.4f} {e['coeffs'][k]:9.4f}")
    return lines


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    from electricship import fmu_instance

    out = validate(args.fmu or fmu_instance.default_fmu(), args.hull, zigzag=not args.no_zigzag, keep=args.keep,
                   family=args.family)
    if args.json:
        print(json.dumps(out, indent=1))
    else:
        print("\n".join(table(out)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
