#!/usr/bin/env python3
"""Usage: scripts/propeller4q_check.py [--json]     (--json: the figures as one JSON object)

Checks the four-quadrant propeller's Fourier coefficients (src/model/hydro/propeller4q.rs,
docs/model.md §10.1) in the first quadrant against an independent source: the Wageningen
B-series open-water regression polynomials of Oosterveld & van Oossanen (1975), "Further
computer-analyzed data of the Wageningen B-screw series", ISP 22 (K_T: 39 terms, K_Q: 47 terms,
Rn = 2e6; the same table as Bernitsas, Ray & Kinley 1981, "K_T, K_Q and efficiency curves for
the Wageningen B-series propellers", Univ. of Michigan report 237).

It reads A_T, B_T, A_Q, B_Q from src/model/hydro/propeller4q.rs, evaluates
K = C*(beta) (pi/8) (J^2 + (0.7 pi)^2), beta = atan(J / 0.7 pi), for J = 0 ... 1.0, and prints
(1) the table beside the polynomial's B4-70 at P/D = 1.0, with the largest differences over
J = 0 ... 0.9 (K_T, K_Q: dimensionless), and (2) which four-bladed B-screw the Fourier set fits
best: the least-squares fit of K_T and 10 K_Q over J = 0 ... 0.9 on a grid of P/D = 0.60 ...
1.40 (step 0.01) and A_E/A_0 = 0.40 ... 1.00 (step 0.05). The second to fourth quadrants are not
checked: no independent transcription of the four-quadrant tables was at hand (docs/model.md
§10.1). Plain Python (no numpy); writes nothing.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys

from electricship.paths import ROOT

SOURCE = os.path.join(ROOT, "src", "model", "hydro", "propeller4q.rs")
K07 = 0.7 * math.pi
J_FIT = [0.05 * i for i in range(19)]          # 0 ... 0.9

# Oosterveld & van Oossanen (1975): K = sum C J^s (P/D)^t (A_E/A_0)^u Z^v; rows (C, s, t, u, v).
KT_POLY = [
    (0.00880496, 0, 0, 0, 0), (-0.204554, 1, 0, 0, 0), (0.166351, 0, 1, 0, 0), (0.158114, 0, 2, 0, 0),
    (-0.147581, 2, 0, 1, 0), (-0.481497, 1, 1, 1, 0), (0.415437, 0, 2, 1, 0), (0.0144043, 0, 0, 0, 1),
    (-0.0530054, 2, 0, 0, 1), (0.0143481, 0, 1, 0, 1), (0.0606826, 1, 1, 0, 1), (-0.0125894, 0, 0, 1, 1),
    (0.0109689, 1, 0, 1, 1), (-0.133698, 0, 3, 0, 0), (0.00638407, 0, 6, 0, 0), (-0.00132718, 2, 6, 0, 0),
    (0.168496, 3, 0, 1, 0), (-0.0507214, 0, 0, 2, 0), (0.0854559, 2, 0, 2, 0), (-0.0504475, 3, 0, 2, 0),
    (0.010465, 1, 6, 2, 0), (-0.00648272, 2, 6, 2, 0), (-0.00841728, 0, 3, 0, 1), (0.0168424, 1, 3, 0, 1),
    (-0.00102296, 3, 3, 0, 1), (-0.0317791, 0, 3, 1, 1), (0.018604, 1, 0, 2, 1), (-0.00410798, 0, 2, 2, 1),
    (-0.000606848, 0, 0, 0, 2), (-0.0049819, 1, 0, 0, 2), (0.0025983, 2, 0, 0, 2), (-0.000560528, 3, 0, 0, 2),
    (-0.00163652, 1, 2, 0, 2), (-0.000328787, 1, 6, 0, 2), (0.000116502, 2, 6, 0, 2), (0.000690904, 0, 0, 1, 2),
    (0.00421749, 0, 3, 1, 2), (0.0000565229, 3, 6, 1, 2), (-0.00146564, 0, 3, 2, 2),
]
KQ_POLY = [
    (0.00379368, 0, 0, 0, 0), (0.00886523, 2, 0, 0, 0), (-0.032241, 1, 1, 0, 0), (0.00344778, 0, 2, 0, 0),
    (-0.0408811, 0, 1, 1, 0), (-0.108009, 1, 1, 1, 0), (-0.0885381, 2, 1, 1, 0), (0.188561, 0, 2, 1, 0),
    (-0.00370871, 1, 0, 0, 1), (0.00513696, 0, 1, 0, 1), (0.0209449, 1, 1, 0, 1), (0.00474319, 2, 1, 0, 1),
    (-0.00723408, 2, 0, 1, 1), (0.00438388, 1, 1, 1, 1), (-0.0269403, 0, 2, 1, 1), (0.0558082, 3, 0, 1, 0),
    (0.0161886, 0, 3, 1, 0), (0.00318086, 1, 3, 1, 0), (0.015896, 0, 0, 2, 0), (0.0471729, 1, 0, 2, 0),
    (0.0196283, 3, 0, 2, 0), (-0.0502782, 0, 1, 2, 0), (-0.030055, 3, 1, 2, 0), (0.0417122, 2, 2, 2, 0),
    (-0.0397722, 0, 3, 2, 0), (-0.00350024, 0, 6, 2, 0), (-0.0106854, 3, 0, 0, 1), (0.00110903, 3, 3, 0, 1),
    (-0.000313912, 0, 6, 0, 1), (0.0035985, 3, 0, 1, 1), (-0.00142121, 0, 6, 1, 1), (-0.00383637, 1, 0, 2, 1),
    (0.0126803, 0, 2, 2, 1), (-0.00318278, 2, 3, 2, 1), (0.00334268, 0, 6, 2, 1), (-0.00183491, 1, 1, 0, 2),
    (0.000112451, 3, 2, 0, 2), (-0.0000297228, 3, 6, 0, 2), (0.000269551, 1, 0, 1, 2), (0.00083265, 2, 0, 1, 2),
    (0.00155334, 0, 2, 1, 2), (0.000302683, 0, 6, 1, 2), (-0.0001843, 0, 0, 2, 2), (-0.000425399, 0, 3, 2, 2),
    (0.0000869243, 3, 3, 2, 2), (-0.0004659, 0, 6, 2, 2), (0.0000554194, 1, 6, 2, 2),
]


def fourier_set(path: str = SOURCE) -> dict[str, list[float]]:
    """A_T, B_T, A_Q, B_Q as src/model/hydro/propeller4q.rs declares them."""
    text = open(path, encoding="utf-8").read()
    out = {}
    for name in ("A_T", "B_T", "A_Q", "B_Q"):
        m = re.search(r"const %s: \[f64; N_TERMS\] = \[(.*?)\];" % name, text, re.S)
        if m is None:
            raise SystemExit(f"propeller4q_check: {name} not found in {path}")
        out[name] = [float(x) for x in m.group(1).split(",") if x.strip()]
        if len(out[name]) != 21:
            raise SystemExit(f"propeller4q_check: {name} has {len(out[name])} terms, not 21")
    return out


def fourier_kt_kq(c: dict, j: float) -> tuple[float, float]:
    beta = math.atan2(j, K07)
    ct = sum(a * math.cos(k * beta) + b * math.sin(k * beta) for k, (a, b) in enumerate(zip(c["A_T"], c["B_T"])))
    cq = sum(a * math.cos(k * beta) + b * math.sin(k * beta) for k, (a, b) in enumerate(zip(c["A_Q"], c["B_Q"])))
    f = math.pi / 8 * (j * j + K07 * K07)
    return ct * f, cq * f


def poly(rows, j: float, pd: float, ae: float, z: int) -> float:
    return sum(c * j**s * pd**t * ae**u * z**v for c, s, t, u, v in rows)


def check() -> dict:
    c = fourier_set()
    four = {j: fourier_kt_kq(c, j) for j in J_FIT}
    table = []
    for i in range(11):
        j = 0.1 * i
        kt, kq = fourier_kt_kq(c, j)
        table.append({"J": round(j, 2), "KT": kt, "KT_B4_70": poly(KT_POLY, j, 1.0, 0.70, 4),
                      "KQ": kq, "KQ_B4_70": poly(KQ_POLY, j, 1.0, 0.70, 4)})
    d_kt = max(abs(four[j][0] - poly(KT_POLY, j, 1.0, 0.70, 4)) for j in J_FIT)
    d_kq = max(abs(four[j][1] - poly(KQ_POLY, j, 1.0, 0.70, 4)) for j in J_FIT)
    best = None
    for ip in range(81):
        pd = 0.60 + 0.01 * ip
        for ia in range(13):
            ae = 0.40 + 0.05 * ia
            r = sum((four[j][0] - poly(KT_POLY, j, pd, ae, 4)) ** 2
                    + (10 * (four[j][1] - poly(KQ_POLY, j, pd, ae, 4))) ** 2 for j in J_FIT)
            rms = math.sqrt(r / (2 * len(J_FIT)))
            if best is None or rms < best[0]:
                best = (rms, round(pd, 2), round(ae, 2))
    j_zero = next(0.001 * i for i in range(2000) if fourier_kt_kq(c, 0.001 * (i + 1))[0] < 0.0)
    return {"table": table, "max_dKT_B4_70_PD1": d_kt, "max_dKQ_B4_70_PD1": d_kq,
            "J_KT_zero": j_zero, "J_KT_zero_B4_70_PD1": next(
                0.001 * i for i in range(2000) if poly(KT_POLY, 0.001 * (i + 1), 1.0, 0.70, 4) < 0.0),
            "best_fit": {"P_D": best[1], "AE_A0": best[2], "rms": best[0]}}


def doc_body() -> str:
    """The docstring without its Usage paragraph: argparse writes the usage line."""
    return __doc__.split("\n\n", 1)[1].strip()


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog=".venv/bin/python -m electricship.propeller4q_check", description=doc_body(),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json", action="store_true", help="print the figures as one JSON object")
    return ap


def main(argv: list[str]) -> int:
    args = parser().parse_args(argv)
    r = check()
    if args.json:
        print(json.dumps(r))
        return 0
    print("Four-quadrant Fourier set (propeller4q.rs), first quadrant, against the Wageningen B-series")
    print("polynomials (Oosterveld & van Oossanen 1975) for B4-70, P/D = 1.0 (K_T, K_Q dimensionless):")
    print(f"{'J':>5s} {'K_T 4q':>8s} {'K_T B4-70':>10s} {'K_Q 4q':>8s} {'K_Q B4-70':>10s}")
    for row in r["table"]:
        print(f"{row['J']:5.2f} {row['KT']:8.4f} {row['KT_B4_70']:10.4f} {row['KQ']:8.5f} {row['KQ_B4_70']:10.5f}")
    print(f"largest difference over J = 0 ... 0.9: K_T {r['max_dKT_B4_70_PD1']:.4f}, K_Q {r['max_dKQ_B4_70_PD1']:.5f}")
    print(f"K_T = 0 at J = {r['J_KT_zero']:.3f} (the polynomial's B4-70 P/D 1.0: {r['J_KT_zero_B4_70_PD1']:.3f})")
    b = r["best_fit"]
    print(f"best-fitting four-bladed B-screw (least squares of K_T and 10 K_Q, J = 0 ... 0.9): "
          f"P/D = {b['P_D']:.2f}, A_E/A_0 = {b['AE_A0']:.2f} (rms {b['rms']:.4f})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
