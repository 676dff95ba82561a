"""Published KVLCC2 maneuvering results (docs/mmg.md §6.1), with their provenance and the
tolerances the tests and scripts/run-trial's report hold the FMU to.

KVLCC2 at Fn = 0.142 (15.5 kn full scale; the L7 model, L = 7.0 m, 1.179 m/s), 35 deg turning and
10/10, 20/20 zig-zag, both sides:
* "mmg": the MMG standard-method simulation of Yasukawa & Yoshimura (2015), "Introduction of MMG
  standard method for ship maneuvering predictions", J Mar Sci Technol 20:37-52 (open access,
  https://doi.org/10.1007/s00773-014-0293-y), its Table 4 (turning) and Table 5 (zig-zag). The
  paper itself could not be read here: these are quotations, the same figures in two independent
  ones: the table of a Polish Maritime Research article that sets them beside MARIN's tests
  (https://journal.mostwiedzy.pl/pmr/article/download/421/353/483, as transcribed in the public
  repository coletebou/NautiSim, packages/physics/src/validation/references.ts), and the KVLCC2
  test of the public repository scottcampbelldata/margoengine (packages/physics/tests/ship.test.js,
  "their table 4 ... table 5"; it quotes the 10/10 pair and the 20/20 first overshoot only).
  Rounded to 0.01 L and 0.1 deg; the simulation's propeller rpm is not quoted.
* "free": MARIN's free-running model tests of KVLCC2 (L7 model, scale 1:45.714, propeller at a
  constant 91.7 rpm full scale = 10.3 rps model scale, rudder 2.35-2.40 deg/s full scale), the
  SIMMAN 2008 workshop's data files MARIN_FREE_KVLCC2_tc_35_m.dat, _tc_-35_, _zz_10_, _zz_-10_,
  _zz_20_, _zz_-20_ (full-scale time histories, SIMMAN sign convention: rudder + to port), read
  first-hand as redistributed in the public repository
  martinlarsalbert/System-identification-of-Vessel-Manoeuvring-Models (data/01_raw/kvlcc2/); the
  figures are measured from them by scripts/electricship/simman_indicators.py (IMO definitions: turning from
  the rudder execute; overshoots from heading 0, the course the tests' check angles refer to).
  The quoted table above gives the same zig-zag figures (within its 0.1 deg rounding) but larger
  advances (3.25 / 3.11 L): they are measured from the start of the record, 6.2 s / 3.9 s (0.15 /
  0.10 L) before the rudder execute; its tactical diameters agree (3.34 / 3.08 L).
* "hsva" (10/10 only): HSVA's free-running tests of the same model for SIMMAN 2008 (10.23 rps
  model = 90.8 rpm full scale, files HSVA_CPMC_KVLCC2_Z_10_10_S.dat / _P.dat and HSVA's model test
  report, same repository, data/01_raw/kvlcc2_hsva/); HSVA ran no 35 deg turn and no 20/20
  (its 20 deg runs are 20/10 and 20/5).

Turning: advance and tactical diameter in ship lengths (MARIN's transfer, for information:
1.35 L starboard, 1.20 L port; the 2015 simulation's transfer and steady diameter are not
quoted). Zig-zag: first and second overshoot angles in degrees; "starboard" is the test whose
first rudder is to starboard, "port" the other.
"""
from __future__ import annotations

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)


SOURCE = ("Yasukawa & Yoshimura 2015 MMG simulation (Tables 4-5, quoted); MARIN and HSVA free-running tests, "
          "SIMMAN 2008 data files measured by scripts/electricship/simman_indicators.py; KVLCC2 L7 at Fn 0.142")

TURNING = {  # 35 deg rudder: (advance_L, tactical_diameter_L)
    "starboard": {"mmg": (3.31, 3.36), "free": (3.10, 3.33)},
    "port": {"mmg": (3.26, 3.26), "free": (3.03, 3.06)},
}
TRANSFER_FREE = {"starboard": 1.35, "port": 1.20}  # MARIN, L: for information (no simulated value quoted)

ZIGZAG = {  # (angle_deg, side of the first rudder): (overshoot1_deg, overshoot2_deg)
    (10, "starboard"): {"mmg": (5.2, 15.8), "free": (8.2, 21.9)},
    (10, "port"): {"mmg": (7.6, 10.2), "free": (9.5, 15.0)},
    (20, "starboard"): {"mmg": (10.9, 16.8), "free": (13.7, 14.9)},
    (20, "port"): {"mmg": (14.5, 12.4), "free": (15.1, 13.3)},
}
ZIGZAG_HSVA = {(10, "starboard"): (9.7, 20.5), (10, "port"): (9.7, 17.8)}  # HSVA's 10/10 (no 20/20 run)

# Tolerances, stated before comparing (docs/mmg.md §6.1), kept when the free-running figures were
# re-measured from MARIN's data files:
# * turning lengths, relative, against either source: 10 %. The published MMG simulation itself
#   differs from the free-running tests by up to 7.6 % (port advance, 3.26 vs 3.03 L; against the
#   quoted table's free-running figures: 5.8 %), the repeat scatter of the free-running tests is
#   about +-0.1 L (3 %), and the simulation's propeller rpm is not quoted (docs/mmg.md §6.1: the
#   advance moves 4 % per 10 % of rpm);
TURNING_REL = 0.10
# * overshoots against the MMG simulation, absolute: 2.5 deg (the second overshoot is sensitive to
#   the rpm and to the timing of the rudder execution: 0.6 deg per 10 % of rpm on the 10/10 test);
OVERSHOOT_MMG_DEG = 2.5
# * overshoots against the free-running tests (MARIN, and HSVA's 10/10): the MMG standard method
#   under-predicts them (by up to 6.1 deg against MARIN, 7.6 deg against HSVA); the FMU must be no
#   farther from the free-running value than the published simulation is, plus the 2.5 deg above.
OVERSHOOT_FREE_EXTRA_DEG = 2.5


def turning_rows(side: str, advance_l: float, tactical_l: float) -> list[tuple[str, float, float, float, float]]:
    """(indicator, FMU, published MMG, published free-running, tolerance as a fraction) of a
    35 deg turn to `side`."""
    ref = TURNING[side]
    return [(name, got, ref["mmg"][i], ref["free"][i], TURNING_REL)
            for i, (name, got) in enumerate((("advance_L", advance_l), ("tactical_diameter_L", tactical_l)))]


def zigzag_rows(angle: int, side: str, o1: float, o2: float) -> list[tuple[str, float, float, float, float, float]]:
    """(indicator, FMU, MMG, free-running, |FMU - MMG| allowed, |FMU - free| allowed) in degrees."""
    ref = ZIGZAG[(angle, side)]
    rows = []
    for i, (name, got) in enumerate((("overshoot1_deg", o1), ("overshoot2_deg", o2))):
        mmg, free = ref["mmg"][i], ref["free"][i]
        rows.append((name, got, mmg, free, OVERSHOOT_MMG_DEG, abs(mmg - free) + OVERSHOOT_FREE_EXTRA_DEG))
    return rows


def hsva_rows(angle: int, side: str, o1: float, o2: float) -> list[tuple[str, float, float, float]]:
    """(indicator, FMU, HSVA free-running, |FMU - HSVA| allowed) in degrees; empty where HSVA ran no
    such test (only the 10/10)."""
    if (angle, side) not in ZIGZAG_HSVA:
        return []
    return [(name, got, ZIGZAG_HSVA[(angle, side)][i],
             abs(ZIGZAG[(angle, side)]["mmg"][i] - ZIGZAG_HSVA[(angle, side)][i]) + OVERSHOOT_FREE_EXTRA_DEG)
            for i, (name, got) in enumerate((("overshoot1_deg", o1), ("overshoot2_deg", o2)))]


def report_lines(maneuver: str, angle: float | None, side: str, ind: dict) -> list[str]:
    """The lines of scripts/run-trial's report that compare the FMU's indicators (JSON keys)
    with the published ones; none when the maneuver is not tabulated."""
    lines = [f"published KVLCC2 results ({SOURCE}; docs/mmg.md §6.1):"]
    if maneuver == "turning" and round(angle or 35) == 35 and ind["advance_L"] is not None and ind["tactical_diameter_L"] is not None:
        for name, got, mmg, free, tol in turning_rows(side, ind["advance_L"], ind["tactical_diameter_L"]):
            lines.append(f"  {name:20s} FMU {got:.3f} | MMG {mmg:.2f} ({100 * (got / mmg - 1):+.1f} %) | "
                         f"free-running {free:.2f} ({100 * (got / free - 1):+.1f} %) | tolerance {100 * tol:.0f} %")
        if ind.get("transfer_L") is not None:
            free = TRANSFER_FREE[side]
            lines.append(f"  {'transfer_L':20s} FMU {ind['transfer_L']:.3f} | free-running {free:.2f} "
                         f"({100 * (ind['transfer_L'] / free - 1):+.1f} %) | for information, no tolerance")
        return lines
    if maneuver == "zigzag" and (round(angle or 10), side) in ZIGZAG and None not in (ind["overshoot1_deg"], ind["overshoot2_deg"]):
        for name, got, mmg, free, t_mmg, t_free in zigzag_rows(round(angle or 10), side, ind["overshoot1_deg"], ind["overshoot2_deg"]):
            lines.append(f"  {name:20s} FMU {got:.2f} | MMG {mmg:.1f} ({got - mmg:+.2f}, tolerance {t_mmg:.1f}) | "
                         f"free-running {free:.1f} ({got - free:+.2f}, tolerance {t_free:.1f}) deg")
        for name, got, hsva, tol in hsva_rows(round(angle or 10), side, ind["overshoot1_deg"], ind["overshoot2_deg"]):
            lines.append(f"  {name:20s} FMU {got:.2f} | HSVA free-running {hsva:.1f} ({got - hsva:+.2f}, tolerance {tol:.1f}) deg")
        return lines
    return []
