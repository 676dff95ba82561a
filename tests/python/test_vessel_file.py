"""Vessel files (docs/vessel-file.md): vessels/*.ssv loaded into the FMU give their presets'
parameters and runs, whatever the order of the writes; electricship/vessel_file.py refuses a bad file
with every problem named by file, line and parameter; run-trial, run-maneuver and the sweep run
the file's ship and name their outputs by it."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from electricship import vessel_file as vf

ROOT = Path(__file__).resolve().parents[2]

VESSELS = ROOT / "vessels"
SHIPPED = {"arcticaborg.ssv": 0, "kvlcc2.ssv": 1, "dp_vessel.ssv": 2}


def parameters(sim, variables) -> dict:
    """Every parameter and calculated parameter the instance reports."""
    return {n: sim.get(n) for n, v in variables.items() if v.causality in ("parameter", "calculatedParameter")}


def orders(values: dict, variables) -> dict:
    """The file's order (vessel.preset first), vessel.preset last, and by value reference (fmpy's)."""
    names = list(values)
    return {"file": names, "preset last": names[1:] + names[:1],
            "by value reference": sorted(names, key=lambda n: variables[n].valueReference)}


@pytest.mark.parametrize("file", SHIPPED)
def test_a_shipped_file_gives_its_presets_parameters_and_run_in_every_order(file, fmu_path, new_sim, variables):
    vessel = vf.load(str(VESSELS / file), str(fmu_path))
    assert vessel.preset == SHIPPED[file] and list(vessel.values)[0] == "vessel.preset"
    ref = new_sim()
    ref.initialize(values={"vessel.preset": SHIPPED[file]})
    want = parameters(ref, variables)
    for what, names in orders(vessel.values, variables).items():
        sim = new_sim()
        sim.initialize(values={n: vessel.values[n] for n in names})
        got = parameters(sim, variables)
        assert got == want, (file, what, {n: (got[n], want[n]) for n in got if got[n] != want[n]})
        for _ in range(5):
            sim.step(1.0)
    # and the short run ends where the preset's does, to the bit
    for _ in range(5):
        ref.step(1.0)
    for n in ("ship.x", "ship.y", "ship.psi", "ship.u", "genset[1].omega_pu", "propulsion[1].omega_pu"):
        assert sim.get(n) == ref.get(n), (file, n)


def test_the_files_differ_from_the_example_vessel_where_their_ships_do(fmu_path):
    a, k = (vf.load(str(VESSELS / f), str(fmu_path)).values for f in ("arcticaborg.ssv", "kvlcc2.ssv"))
    assert a["ship.L"] == 65.1 and k["ship.L"] == 320.0 and k["hull.model"] == 1
    assert sum(a[n] != k[n] for n in a) > 40


# ---------------------------------------------------------------------------------------------
# errors: each names the file, the line and the parameter


def edited(tmp_path, edit, base="kvlcc2.ssv", name="myship.ssv") -> Path:
    text = (VESSELS / base).read_text()
    new = edit(text)
    assert new != text, "the edit changed nothing"
    p = tmp_path / name
    p.write_text(new)
    return p


def line_of(path: Path, needle: str) -> int:
    for i, line in enumerate(path.read_text().splitlines(), 1):
        if needle in line:
            return i
    raise AssertionError(needle)


def problems(path: Path, fmu) -> list[str]:
    with pytest.raises(vf.VesselFileError) as exc:
        vf.load(str(path), str(fmu))
    assert str(path) in str(exc.value)
    return exc.value.problems


def entry(name: str) -> str:
    return f'<ssv:Parameter name="{name}" '


def value_of(name: str, old: str, new: str):
    """An edit of the value element of `name`'s entry: `old` replaced by `new` in its line."""
    def edit(text: str) -> str:
        out = []
        for line in text.splitlines(keepends=True):
            out.append(line.replace(old, new, 1) if entry(name) in line else line)
        return "".join(out)
    return edit


CASES = {
    "unknown name": (lambda t: t.replace(entry("hull.C66"), entry("hull.C666")), "hull.C666",
                     r"unknown parameter .*closest known names: hull\.C66"),
    "wrong type": (value_of("ship.L", '<ssv:Real value="320" unit="m"/>', '<ssv:Integer value="320"/>'), "ship.L",
                   r"wrong type: the FMU's ship\.L is Real, the file gives ssv:Integer"),
    "above max": (value_of("vessel.preset", 'value="1"', 'value="7"'), "vessel.preset",
                  r"value 7 is above the declared max = 2"),
    "below min": (value_of("plant.K_TR", 'value="0"', 'value="-0.1"'), "plant.K_TR",
                  r"value -0\.1 is below the declared min = 0"),
    "no unit": (value_of("ship.L", ' unit="m"', ""), "ship.L", r"no unit: the FMU's unit is 'm'"),
    "other unit": (value_of("ship.L", 'unit="m"', 'unit="ft"'), "ship.L",
                   r"unit 'ft' differs from the FMU's 'm' .*no unit is converted"),
    "not finite": (value_of("ship.L", 'value="320"', 'value="inf"'), "ship.L", r"value inf is not finite"),
    "not a number": (value_of("ship.L", 'value="320"', 'value="320 m"'), "ship.L", r"value '320 m' is not a number"),
    "NaN": (value_of("hull.C66", 'value="', 'value="NaN" x="'), "hull.C66", r"not finite"),
    "not a Boolean": (value_of("hull.estimate", 'value="false"', 'value="no"'), "hull.estimate",
                      r"value 'no' is not a Boolean"),
    "calculated parameter": (lambda t: t.replace(entry("hull.C66"), entry("effective.hull.C66")), "effective.hull.C66",
                             r"is a calculated parameter, not a parameter: the FMU computes it"),
    "output": (lambda t: t.replace(entry("ship.L"), entry("ship.x")), "ship.x", r"is an output, not a parameter"),
    "input": (lambda t: t.replace(entry("ship.L"), entry("propulsion[1].alpha_set")), "propulsion[1].alpha_set",
              r"is an input, not a parameter"),
    "run setting": (lambda t: t.replace(entry("hull.C66"), entry("solver.rtol")), "solver.rtol",
                    r"is a run setting \(solver\.\*\), not the ship's"),
}


@pytest.mark.parametrize("case", CASES)
def test_a_bad_entry_is_refused_naming_file_line_and_parameter(case, tmp_path, fmu_path):
    edit, name, reason = CASES[case]
    path = edited(tmp_path, edit)
    got = problems(path, fmu_path)
    line = line_of(path, entry(name))
    mine = [p for p in got if p.startswith(f"{path}:{line}: {name}: ")]
    assert len(mine) == 1, got
    assert re.search(reason, mine[0]), mine[0]


def test_a_parameter_given_twice_is_refused_with_both_lines(tmp_path, fmu_path):
    def twice(text):
        line = next(ln for ln in text.splitlines(keepends=True) if entry("ship.L") in ln)
        return text.replace("  </ssv:Parameters>", line + "  </ssv:Parameters>")
    path = edited(tmp_path, twice)
    first = line_of(path, entry("ship.L"))
    (p,) = problems(path, fmu_path)
    assert re.match(rf"{re.escape(str(path))}:\d+: ship\.L: given twice \(first at line {first}\)", p), p


def test_a_missing_parameter_is_named(tmp_path, fmu_path):
    path = edited(tmp_path, lambda t: "".join(ln for ln in t.splitlines(keepends=True) if entry("hull.C66") not in ln))
    (p,) = problems(path, fmu_path)
    assert p == (f"{path}: 1 parameter(s) missing: hull.C66 (a vessel file lists every parameter; "
                 "start from one of vessels/*.ssv)")


def test_malformed_xml_names_its_line(tmp_path, fmu_path):
    path = edited(tmp_path, lambda t: t.replace('<ssv:Real value="320" unit="m"/>', '<ssv:Real value="320" unit="m">', 1))
    (p,) = problems(path, fmu_path)
    assert p == f"{path}:{line_of(path, entry('ship.L'))}: not well-formed XML: mismatched tag", p


def test_a_unit_not_defined_in_the_file_is_refused(tmp_path, fmu_path):
    path = edited(tmp_path, lambda t: t.replace('    <ssc:Unit name="var"><ssc:BaseUnit kg="1" m="2" s="-3"/></ssc:Unit>\n', ""))
    got = problems(path, fmu_path)
    assert got and all("unit 'var' is not defined in the file's <ssv:Units>" in p for p in got), got
    assert any(p.startswith(f"{path}:{line_of(path, entry('plant.Q_hotel'))}: plant.Q_hotel: ") for p in got), got


def test_not_a_parameter_set(tmp_path, fmu_path):
    p = tmp_path / "x.ssv"
    p.write_text('<?xml version="1.0"?>\n<fmiModelDescription/>\n')
    (msg,) = problems(p, fmu_path)
    assert "not an SSP 1.0 <ssv:ParameterSet>" in msg


def test_every_problem_is_reported_at_once(tmp_path, fmu_path):
    path = edited(tmp_path, lambda t: value_of("ship.L", 'unit="m"', 'unit="ft"')(
        t.replace(entry("hull.C66"), entry("hull.C666"))))
    got = problems(path, fmu_path)
    assert len(got) == 3, got   # the unit, the unknown name and so hull.C66 missing
    assert any("ship.L: unit 'ft'" in p for p in got) and any("hull.C666: unknown" in p for p in got)
    assert any("missing: hull.C66 " in p for p in got)


def test_a_value_the_preset_would_replace_when_written_after_it_is_refused(tmp_path, fmu_path, variables):
    # KVLCC2's rudder rate edited to the example vessel's own value: a host that writes
    # vessel.preset = 1 after it would count it as "not set" (tests/vessel_files.rs shows it)
    example = variables["rudder.rate_max"].start
    k = vf.load(str(VESSELS / "kvlcc2.ssv"), str(fmu_path)).values["rudder.rate_max"]
    assert float(example) != k
    path = edited(tmp_path, value_of("rudder.rate_max", f'value="{vf_repr(k)}"', f'value="{example}"'))
    (p,) = problems(path, fmu_path)
    assert p.startswith(f"{path}: rudder.rate_max: value {float(example)} is the example vessel's (preset 0) and differs "
                        f"from preset 1's {k}: a host that writes vessel.preset after it would replace it"), p
    # another value is the user's, in every order (tests/vessel_files.rs)
    ok = edited(tmp_path, value_of("rudder.rate_max", f'value="{vf_repr(k)}"', 'value="0.03"'), name="mine.ssv")
    assert vf.load(str(ok), str(fmu_path)).values["rudder.rate_max"] == 0.03


def vf_repr(x: float) -> str:
    """A Real as write-vessel-files writes it (the shortest decimal that reads back)."""
    return repr(x) if 1e-4 <= abs(x) < 1e15 or x == 0 else f"{x:e}"


# ---------------------------------------------------------------------------------------------
# the scripts


def test_run_trial_runs_the_file_and_names_its_files_by_it(tmp_path, fmu_path):
    from electricship import run_trial

    own = edited(tmp_path, value_of("hull.C66", 'value="3.5593"', 'value="7"'), base="arcticaborg.ssv", name="myship.ssv")
    common = ["--maneuver", "turning", "--duration", "30", "--no-plots", "--fmu", str(fmu_path), "--out", str(tmp_path)]
    example, _, res_e = run_trial.indicators(common)
    shipped, _, res_s = run_trial.indicators(common + ["--vessel", str(VESSELS / "arcticaborg.ssv")])
    mine, _, res_m = run_trial.indicators(common + ["--vessel", str(own)])
    assert shipped == example and (res_s["ship.psi"] == res_e["ship.psi"]).all()
    assert mine["turning_diameter_L"] > example["turning_diameter_L"] * 1.1, (mine, example)   # more yaw damping
    args = run_trial.parser().parse_args(common + ["--vessel", str(own)])
    assert run_trial.run_name(args) == "trial_myship_turning_35_starboard"


def test_run_trial_stops_on_a_bad_file_with_its_problems(tmp_path, fmu_path):
    from electricship import run_trial

    bad = edited(tmp_path, lambda t: t.replace(entry("hull.C66"), entry("hull.C666")))
    with pytest.raises(SystemExit) as exc:
        run_trial.indicators(["--maneuver", "turning", "--vessel", str(bad), "--fmu", str(fmu_path)])
    assert f"{bad}:{line_of(bad, entry('hull.C666'))}: hull.C666: unknown parameter" in str(exc.value)


def test_run_maneuver_runs_the_file_and_names_its_files_by_it(tmp_path, fmu_path):
    from electricship import maneuver

    a = vf.load(str(VESSELS / "arcticaborg.ssv"), str(fmu_path)).values
    res_d, length, _ = maneuver.run(str(fmu_path), 0.15)
    res_f, length_f, _ = maneuver.run(str(fmu_path), 0.15, a)
    assert length == length_f == 65.1 and (res_d["ship.psi"] == res_f["ship.psi"]).all()
    res_c, _, _ = maneuver.run(str(fmu_path), 0.15, {**a, "hull.C66": 7.0})
    assert not math.isclose(float(res_c["ship.psi"][-1]), float(res_d["ship.psi"][-1]), rel_tol=1e-3)
    args = maneuver.parser().parse_args(["--vessel", "x/myship.ssv", "--n-online", "1"])
    assert maneuver.run_tag(args) == "_myship_sets1"


def test_the_sweep_runs_the_files_ship(fmu_path):
    from electricship import sweep_runs

    a = vf.load(str(VESSELS / "arcticaborg.ssv"), str(fmu_path)).values
    point = {"plant.K_TR": 0.15, "alpha": 0.3}
    plain, shipped = sweep_runs.run_point(str(fmu_path), point), sweep_runs.run_point(str(fmu_path), point, a)
    keep = lambda r: {k: repr(v) for k, v in r.items() if k != "instance_runs"}  # noqa: E731  (NaN == NaN)
    assert plain["error"] == "" and keep(shipped) == keep(plain)
    other = sweep_runs.run_point(str(fmu_path), point, {**a, "hull.C66": 7.0})
    assert other["D_C_L"] > plain["D_C_L"] * 1.1


def test_run_trial_reports_the_fmus_refusal_of_a_ship_that_cannot_start(fmu_path):
    # the DP vessel's sets (2 x 223 kW) cannot carry both pods at full telegraph under way: the FMU
    # refuses the steady start, and run-trial says so with the FMU's reason, not a traceback
    from electricship import run_trial

    with pytest.raises(SystemExit) as exc:
        run_trial.indicators(["--maneuver", "turning", "--vessel", str(VESSELS / "dp_vessel.ssv"), "--duration", "60",
                              "--fmu", str(fmu_path)])
    msg = str(exc.value)
    assert msg.startswith("scripts/run-trial: the FMU refused the turning run of dp_vessel: fmi2ExitInitializationMode"), msg
    assert "no steady state" in msg and "above xi_max = 1.1" in msg, msg
