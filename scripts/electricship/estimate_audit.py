#!/usr/bin/env python3
"""The estimate's nonlinear MMG derivatives audited term by term (docs/mmg.md section 5b).

For each of the twelve nonlinear hull derivatives X'_vv ... N'_rrr of the MMG standard method
(prime system of Yasukawa & Yoshimura 2015: forces on 1/2 rho L d U^2, moment on 1/2 rho L^2 d U^2,
v' = v_m/U, r' = r L/U) this lists every published regression found for it, as its transcriptions
write it (CANDIDATES: formula, source, transcriptions), evaluates each on the particulars of the
captive-model hulls of electricship.published_hulls (KVLCC2, KCS, S-175; Seiun Maru is not
independent of the regressions and is left out), and applies the selection rule fixed before the
S-175 was looked at:

    for each term, the candidate whose absolute difference from the captive value, summed over
    KVLCC2 and KCS (the SELECTION hulls), is least; the S-175 (VALIDATION hull) is not used.

The chosen set is the FMU's hull.estimate_nonlinear = 3 (src/model/mmg_regress.rs,
NonlinearFamily::Audited); tests/python/test_estimate_audit.py checks that the FMU's estimate is
this module's choice on every hull. Prints a markdown table (or --json); writes nothing.

Usage: .venv/bin/python -m electricship.estimate_audit [--json]
"""
from __future__ import annotations

import argparse
import json
import math
import sys

from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)

from electricship import published_hulls  # noqa: E402

TERMS = ("X_vv", "X_vr", "X_rr", "X_vvvv", "Y_vvv", "Y_vvr", "Y_vrr", "Y_rrr", "N_vvv", "N_vvr", "N_vrr", "N_rrr")
SELECTION = ("kvlcc2", "kcs")
VALIDATION = ("s175",)

# transcriptions (docs/mmg.md section 5): (a) nikpau/mmgdynamics dynamics.py calibrate(); (b) the MMG
# empirical-coefficient module quoting Sukas, Kinaci & Bal (2019); (k) the Kijima lines of (a) and of
# Bananawata/Projek-Manuver-Kapal hydrodynamic_derrivative.py; (m) scottcampbelldata/margoengine
# packages/physics/src/ship/empirical.ts (commit 3c2f579), which says it read Yoshimura & Masumoto's
# J. JASNAOE 14 (2011) 63-73 eqs. 4.1-4.7 and Kijima et al. (1990) eqs. 1-15 on J-STAGE.
YM, LEE, KIJ = "Yoshimura & Masumoto (2012)", "Lee et al. (1998)", "Kijima et al. (1990)"


def particulars(h: dict) -> dict:
    """The regressions' variables of hull `h` (published_hulls entry), with Clarke et al.'s m'_y
    (the estimate's, docs/mmg.md section 5) and x'_G."""
    if h.get("preset_only"):
        L, B, d, vol, x_g = 320.0, 58.0, 20.8, 312600.0, 11.2
    else:
        L, B, d, vol, x_g = h["L"], h["B"], h["d"], h["cb"] * h["L"] * h["B"] * h["d"], h["x_G"]
    cb = vol / (L * B * d)
    m_y = math.pi * (d / L) ** 2 * (1.0 + 0.16 * cb * B / d - 5.1 * (B / L) ** 2) * L / d
    return {"cb": cb, "lb": L / B, "db": d / B, "ld": L / d, "cbl": cb * B / L, "m_y": m_y, "x_g": x_g / L,
            "m": vol / (0.5 * L * L * d)}


# term -> [(label, source, transcriptions, formula(p))]; p = particulars()
CANDIDATES = {
    "X_vv": [
        ("YM", YM, "a, b, m", lambda p: 1.15 * p["cbl"] - 0.18),
        ("Lee", LEE, "a, b", lambda p: 0.0014 - 0.1975 * (1 - p["cb"]) * p["db"] * p["ld"]),
    ],
    "X_vr": [
        ("YM a,b", YM, "a, b", lambda p: p["m_y"] - 1.91 * p["cbl"] + 0.08),
        ("YM m", YM, "m", lambda p: -p["m_y"] + 1.91 * p["cbl"] - 0.08),
        ("Lee b", LEE, "b", lambda p: p["m"] + 0.1176 * p["m_y"] * (0.5 + p["cb"])),
    ],
    "X_rr": [
        ("Lee", LEE, "a, b", lambda p: (-0.0027 + 0.0076 * p["cb"] * p["db"]) * p["ld"]),
        ("YM", YM, "b, m", lambda p: -0.085 * p["cbl"] + 0.008 - p["x_g"] * p["m_y"]),
    ],
    "X_vvvv": [
        ("YM", YM, "a, b, m", lambda p: -6.68 * p["cbl"] + 1.1),
        ("Lee: none", LEE, "b (a: YM's)", lambda p: 0.0),
    ],
    "Y_vvv": [
        ("YM a,b", YM, "a, b", lambda p: -0.185 * p["lb"] + 0.48),
        ("YM m", YM, "m", lambda p: -(0.185 * p["lb"] + 0.48)),
        ("Lee", LEE, "a", lambda p: (-0.6469 * (1 - p["cb"]) * p["db"] + 0.0027) * p["ld"]),
    ],
    "Y_vvr": [
        ("YM", YM, "a, b, m", lambda p: -0.75),
        ("Lee", LEE, "b", lambda p: 0.1234 * p["cbl"] - 0.001452 * p["ld"]),
        ("Kijima", KIJ, "k, m", lambda p: 1.5 * p["db"] * p["cb"] - 0.65),
    ],
    "Y_vrr": [
        ("YM", YM, "a, b, m", lambda p: -(0.26 * (1 - p["cb"]) * p["lb"] + 0.11)),
        ("Lee", LEE, "b", lambda p: -0.4346 * (1 - p["cb"]) * p["db"] * p["ld"]),
        ("Kijima", KIJ, "k, m", lambda p: -5.95 * p["db"] * (1 - p["cb"])),
    ],
    "Y_rrr": [
        ("YM", YM, "a, b, m", lambda p: -0.051),
        ("Lee a", LEE, "a", lambda p: (-0.233 * p["cb"] * p["db"] + 0.0063) * p["ld"]),
        ("Lee b", LEE, "b", lambda p: -0.0233 * p["cbl"] + 0.0063 * p["ld"]),
    ],
    "N_vvv": [
        ("YM", YM, "a, b, m", lambda p: -(-0.69 * p["cb"] + 0.66)),
        ("Lee a", LEE, "a", lambda p: (0.0348 - 0.5283 * (1 - p["cb"]) * p["db"]) * p["ld"]),
        ("Lee b", LEE, "b", lambda p: (0.348 - 0.5283 * (1 - p["cb"]) / p["ld"]) * p["ld"]),
    ],
    "N_vvr": [
        ("YM", YM, "a, b, m", lambda p: 1.55 * p["cbl"] - 0.76),
        ("Lee", LEE, "b", lambda p: (-1.722 + 22.997 * p["cbl"] - 77.268 * p["cbl"] ** 2) * p["ld"]),
        ("Kijima", KIJ, "k, m", lambda p: -(57.5 * p["cbl"] ** 2 - 18.4 * p["cbl"] + 1.6)),
    ],
    "N_vrr": [
        ("YM a,b", YM, "a, b", lambda p: -0.075 * (1 - p["cb"]) * p["lb"] - 0.098),
        ("YM m", YM, "m", lambda p: -0.075 * (1 - p["cb"]) * p["lb"] + 0.098),
        ("Lee", LEE, "b", lambda p: (-0.0005 + 0.00594 * p["cb"] * p["db"]) * p["ld"]),
        ("Kijima", KIJ, "k, m", lambda p: 0.5 * p["db"] * p["cb"] - 0.05),
    ],
    "N_rrr": [
        ("YM", YM, "a, b, m", lambda p: 0.25 * p["cbl"] - 0.056),
        ("Lee", LEE, "a, b", lambda p: -0.0572 * p["ld"] + 0.03 * p["cb"]),
    ],
}

HULLS = SELECTION + VALIDATION


def audit() -> dict:
    """Per term: every candidate's value on each hull, the captive values, the selection score
    (sum of |estimate - captive| over SELECTION) and the chosen candidate."""
    parts = {k: particulars(published_hulls.HULLS[k]) for k in HULLS}
    out = {}
    for term in TERMS:
        captive = {k: published_hulls.HULLS[k]["hull"][term] for k in HULLS}
        rows = []
        for label, source, transcribed, f in CANDIDATES[term]:
            values = {k: f(parts[k]) for k in HULLS}
            score = sum(abs(values[k] - captive[k]) for k in SELECTION)
            rows.append({"label": label, "source": source, "transcriptions": transcribed, "values": values,
                         "selection_score": score,
                         "validation_error": {k: values[k] - captive[k] for k in VALIDATION}})
        chosen = min(rows, key=lambda r: r["selection_score"])["label"]
        out[term] = {"captive": captive, "candidates": rows, "chosen": chosen}
    return out


def chosen_values(hull_key: str) -> dict:
    """The chosen formulas' values on a published hull (what hull.estimate_nonlinear = 3 gives with
    Clarke et al.'s m'_y)."""
    p = particulars(published_hulls.HULLS[hull_key])
    a = audit()
    return {t: next(f for lab, _, _, f in CANDIDATES[t] if lab == a[t]["chosen"])(p) for t in TERMS}


def table(a: dict) -> list[str]:
    lines = ["| term | candidate (transcriptions) | KVLCC2 | KCS | S-175 | score on KVLCC2 + KCS | chosen |",
             "|---|---|---|---|---|---|---|"]
    for term, t in a.items():
        c = t["captive"]
        lines.append(f"| {term} | captive | {c['kvlcc2']:.3f} | {c['kcs']:.3f} | {c['s175']:.3f} | | |")
        for r in t["candidates"]:
            v = r["values"]
            lines.append(f"| | {r['label']} ({r['transcriptions']}) | {v['kvlcc2']:.3f} | {v['kcs']:.3f} | "
                         f"{v['s175']:.3f} | {r['selection_score']:.3f} | {'**yes**' if r['label'] == t['chosen'] else ''} |")
    return lines


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m electricship.estimate_audit", description=__doc__.split("\n\n")[0])
    ap.add_argument("--json", action="store_true", help="one JSON object instead of the table")
    args = ap.parse_args(argv)
    a = audit()
    print(json.dumps(a, indent=1) if args.json else "\n".join(table(a)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
