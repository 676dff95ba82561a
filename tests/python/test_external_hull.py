"""ElectricShip as the power and propulsion plant of a vessel model it does not contain
(``hull.external``, docs/model.md §13b).

The vessel model is the paper's hull (P29)-(P34) written with pythonfmu
(tests/python/vessel_models/paper_hull_fmu.py, plain Python, RK4), with the coefficients the
FMU uses read from its ``effective.hull.*``. An fmpy master loop (FMU2Slave, fixed
communication step h) couples it to ElectricShip with ``hull.external = true``:

    at t_k:  (u, v, r, ψ)_k of the hull FMU (its states)    ->  ElectricShip's vessel.*
             actuators.X, Y, N of ElectricShip (they depend on the velocities just set:
             advance speed, inflow, suction: direct feedthrough)  ->  the hull FMU's X, Y, N
             doStep(t_k, h) on both.

The hull's outputs are states, so this order closes the loop at every communication point
without iteration. The coupling error is the zero-order hold of the velocities (in
ElectricShip) and of the forces (in the hull) over one step: a first-order explicit coupling,
error O(h). The same maneuver on the closed ship (its own hull, integrated with the drives in
one solver) is the reference.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import ERROR, LogRecorder, make_callbacks, refused_and_recovered, Sim, status_of

MODELS = Path(__file__).resolve().parent / "vessel_models"
HULL_COEFFS = ("C11", "C12", "C13", "C21", "C22", "C23", "C24", "C61", "C62", "C63", "C64", "C65", "C66",
               "m", "lambda11", "lambda22", "J_z", "lambda66")
AZ = math.radians(35.0)
T_TURN, T_THRUSTER, T_END = 5.0, 20.0, 60.0
K_TR = 0.15
# the approach: both drives at 0.8 of rated frequency (0.51 of their power), so that the PMS has
# the spare power to start the 486 kW bow thruster; the ship starts at 0.8 v0, near equilibrium
ALPHA = 0.8


@pytest.fixture(scope="module")
def hull_model(tmp_path_factory):
    """The pythonfmu build of the paper hull: (model description, unzip directory, variables)."""
    dest = tmp_path_factory.mktemp("vessel_fmus")
    proc = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(MODELS / "paper_hull_fmu.py"),
                           "--dest", str(dest)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-4000:]
    path = dest / "PaperHull.fmu"
    md = read_model_description(str(path))
    unzip = extract(str(path), str(tmp_path_factory.mktemp("PaperHull")))
    return md, unzip, {v.name: v for v in md.modelVariables}, path


@pytest.fixture
def new_hull(hull_model):
    md, unzip, variables, _ = hull_model
    made = []

    def make(name="hull"):
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                          instanceName=name)
        slave.instantiate(callbacks=make_callbacks())
        sim = Sim(slave, variables)
        made.append(sim)
        return sim

    yield make
    for sim in reversed(made):
        sim.slave.fmi2FreeInstance(sim.slave.component)
        sim.slave.freeLibrary()


def ship_values(variables, external):
    """Both modes start from the same state, the drives at their set-points and the hull at u0
    (`init.steady` = false): the steady start (docs/model.md §16c) would put the closed ship at
    its solved speed and the external plant at the given u0, a difference of initial state, not
    of the coupling these tests measure; the steady start of the external plant is tested in
    src/model/plant/steady_tests.rs."""
    u0 = ALPHA * float(variables["ship.v0"].start)
    return {"hull.external": external, "plant.K_TR": K_TR, "vessel.u_start": u0, "init.steady": False,
            "propulsion[1].alpha_set": ALPHA, "propulsion[2].alpha_set": ALPHA, **({"vessel.u": u0} if external else {})}


def events(variables, h):
    """The maneuver on the grid of communication points: the approach at 0.8 v0 (both drives at
    alpha 0.8), both pods to 35 deg at T_TURN, the bow thruster full to starboard
    (486 kW at K_TR = 0.15) at T_THRUSTER."""
    pd_max = float(variables["bowThruster.pd_max"].start)
    return {round(T_TURN / h): {"propulsion[1].azimuth_set": AZ, "propulsion[2].azimuth_set": AZ, "maneuver.start": True},
            round(T_THRUSTER / h): {"bowThruster.gamma_set": 1.0, "bowThruster.pitch_set": pd_max}}


TRACK = ("x", "y", "psi", "u", "v", "r")
SHIP_SIGNALS = ("propulsion[1].P_in", "bowThruster.side_force", "bowThruster.m_ratio", "propulsion[1].v_A")


def run_closed(ship, variables, h):
    n = round(T_END / h)
    ev = events(variables, h)
    rows = []
    for k in range(n + 1):
        for name, value in ev.get(k, {}).items():
            ship.set(name, value)
        rows.append([ship.get(f"ship.{q}") for q in TRACK] + [ship.get(s) for s in SHIP_SIGNALS])
        if k < n:
            ship.slave.doStep(k * h, h)
    return np.array(rows)


def run_coupled(ship, hull, variables, h):
    """The master loop of the module docstring. Rows: the hull FMU's track (the vessel model's
    position of record), ElectricShip's signals, and ElectricShip's own dead-reckoned ship.x, y."""
    n = round(T_END / h)
    ev = events(variables, h)
    motion = [hull.vr(q) for q in ("u", "v", "r", "psi")]
    vessel = [ship.vr(f"vessel.{q}") for q in ("u", "v", "r", "psi")]
    forces = [ship.vr(f"actuators.{q}") for q in ("X", "Y", "N")]
    hull_in = [hull.vr(q) for q in ("X", "Y", "N")]
    rows = []
    for k in range(n + 1):
        for name, value in ev.get(k, {}).items():
            ship.set(name, value)
        ship.slave.setReal(vessel, hull.slave.getReal(motion))
        hull.slave.setReal(hull_in, ship.slave.getReal(forces))
        rows.append([hull.get(q) for q in TRACK] + [ship.get(s) for s in SHIP_SIGNALS]
                    + [ship.get("ship.x"), ship.get("ship.y")])
        if k < n:
            ship.slave.doStep(k * h, h)
            hull.slave.doStep(k * h, h)
    return np.array(rows)


def hull_parameters(ship):
    """The hull FMU's parameters: the coefficients ElectricShip uses."""
    values = {name: ship.get(f"effective.hull.{name}") for name in HULL_COEFFS}
    values.update(L=ship.get("ship.L"), v0=ship.get("ship.v0"), F_b=ship.get("ship.F_b"), u0=ship.get("ship.u"))
    return values


def coupled_run(new_sim, new_hull, variables, h):
    ship = new_sim(f"ext{h}")
    ship.initialize(values=ship_values(variables, True))
    hull = new_hull(f"hull{h}")
    hull.initialize(values=hull_parameters(ship))
    return run_coupled(ship, hull, variables, h)


@pytest.fixture(scope="module")
def closed_reference(md, unzip_dir, variables):
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip_dir, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="closed")
    slave.instantiate(callbacks=make_callbacks())
    ship = Sim(slave, variables)
    ship.initialize(values=ship_values(variables, False))
    rows = run_closed(ship, variables, 0.05)
    slave.fmi2FreeInstance(slave.component)
    slave.freeLibrary()
    return rows


def errors(coupled, closed, h, h_ref=0.05, first=0):
    """Largest differences over the run, the closed run sampled at the coupled run's points
    (those from the `first` on)."""
    step = round(h / h_ref)
    ref = closed[::step][first:]
    pos = np.hypot(coupled[:, 0] - ref[:, 0], coupled[:, 1] - ref[:, 1])
    return {"pos_m": float(pos.max()), "psi_deg": float(np.degrees(np.abs(coupled[:, 2] - ref[:, 2]).max())),
            "u": float(np.abs(coupled[:, 3] - ref[:, 3]).max()), "r": float(np.abs(coupled[:, 5] - ref[:, 5]).max()),
            "P_in_rel": float(np.abs(coupled[:, 6] - ref[:, 6]).max() / np.abs(ref[:, 6]).max()),
            "side_rel": float(np.abs(coupled[:, 7] - ref[:, 7]).max() / np.abs(ref[:, 7]).max()),
            "travel_m": float(np.hypot(np.diff(ref[:, 0]), np.diff(ref[:, 1])).sum()),
            "dr_step": float(np.abs(np.diff(ref[:, 5])).max()), "du_step": float(np.abs(np.diff(ref[:, 3])).max())}


def test_the_external_hull_mode_coupled_to_a_pythonfmu_hull_tracks_the_closed_ship(
        new_sim, new_hull, variables, closed_reference):
    """The 35 deg pod turn at 0.8 v0 with the bow thruster switched in under way, closed
    ship against ElectricShip (external hull) + the pythonfmu hull at h = 0.1 s and 0.05 s.

    Bound: the coupling is a first-order explicit (zero-order hold) scheme, so its error is
    proportional to h; its size is that of one step's change of the held signals carried over
    the run. The heading error is bounded by the run's length times the largest change of the
    yaw rate over one step (a held yaw rate is off by at most that), and the position error by
    the distance travelled times the heading error (in rad) plus the run's length times the
    largest surge change over one step. Measured (printed with -s) well inside these, and it
    halves with h (first order: the ratio for h = 0.1 / 0.05 is within 1.6 ... 2.5)."""
    closed = closed_reference
    assert np.degrees(closed[-1, 2] - closed[0, 2]) > 45.0, "the maneuver turns the ship"
    assert np.abs(closed[:, 7]).max() > 10e3, "the bow thruster pushes under way"
    e = {}
    for h in (0.1, 0.05):
        coupled = coupled_run(new_sim, new_hull, variables, h)
        e[h] = errors(coupled, closed, h)
        # ElectricShip's dead-reckoned track follows the vessel model's (the held velocities)
        dr = float(np.hypot(coupled[:, -2] - coupled[:, 0], coupled[:, -1] - coupled[:, 1]).max())
        e[h]["dead_reckoning_m"] = dr
        print(f"\nh = {h} s: " + ", ".join(f"{k} {v:.4g}" for k, v in e[h].items()))
    for h, x in e.items():
        psi_bound = T_END * x["dr_step"]
        assert x["psi_deg"] < math.degrees(psi_bound), (h, x)
        assert x["pos_m"] < x["travel_m"] * psi_bound + T_END * x["du_step"], (h, x)
        assert x["P_in_rel"] < 0.005 and x["side_rel"] < 0.005, (h, x)
        assert x["dead_reckoning_m"] < x["travel_m"] * psi_bound + T_END * x["du_step"], (h, x)
    for q in ("pos_m", "psi_deg"):
        ratio = e[0.1][q] / e[0.05][q]
        assert 1.6 < ratio < 2.5, (q, ratio, e)


def test_earth_frame_velocities_give_the_same_forces_and_the_global_force(new_sim, variables):
    """vessel.velocity_frame = 1 (NED): the same motion given as north/east velocities gives
    the body-frame run's forces; actuators.F_north, F_east are X, Y rotated by the heading."""
    v0 = float(variables["ship.v0"].start)
    psi, u, v, r = 2.3, 0.9 * v0, 0.4, 0.02
    n, e = u * math.cos(psi) - v * math.sin(psi), u * math.sin(psi) + v * math.cos(psi)
    out = {}
    for frame, (a, b) in ((0, (u, v)), (1, (n, e))):
        sim = new_sim(f"frame{frame}")
        sim.initialize(values={**ship_values(variables, True), "vessel.velocity_frame": frame,
                               "propulsion[1].azimuth_set": 0.3, "propulsion[2].azimuth_set": 0.3,
                               "vessel.u": a, "vessel.v": b, "vessel.r": r, "vessel.psi": psi})
        sim.advance_to(10.0, 0.5)
        out[frame] = {q: sim.get(q) for q in ("actuators.X", "actuators.Y", "actuators.N", "actuators.F_north",
                                             "actuators.F_east", "propulsion[1].v_A", "ship.u", "ship.v")}
    # to rounding: the rotation of the velocities changes their last bits, the forces (up to
    # 1e5 N) follow to 1e-9 of their scale
    scale = max(abs(out[0]["actuators.X"]), abs(out[0]["actuators.Y"]))
    for q, x in out[0].items():
        assert out[1][q] == pytest.approx(x, rel=1e-9, abs=1e-9 * (scale if q.startswith("actuators.F") else 1.0)), q
    o = out[0]
    assert (o["ship.u"], o["ship.v"]) == pytest.approx((u, v), rel=1e-12)
    assert o["actuators.F_north"] == pytest.approx(o["actuators.X"] * math.cos(psi) - o["actuators.Y"] * math.sin(psi))
    assert o["actuators.F_east"] == pytest.approx(o["actuators.X"] * math.sin(psi) + o["actuators.Y"] * math.cos(psi))
    assert abs(o["actuators.Y"]) > 1e3 and abs(o["actuators.N"]) > 1e4


@pytest.mark.parametrize("name, value, message", [
    ("vessel.u", float("nan"), "vessel.u = NaN: not a finite number"),
    ("vessel.v", float("inf"), "vessel.v = inf: not a finite number"),
    ("vessel.r", float("nan"), "vessel.r = NaN: not a finite number"),
    ("vessel.psi", float("-inf"), "vessel.psi = -inf: not a finite number"),
    ("vessel.u", 25.0, "vessel.u = 25: above the declared max = 20"),
    ("vessel.v", -20.5, "vessel.v = -20.5: below the declared min = -20"),
    ("vessel.r", 0.6, "vessel.r = 0.6: above the declared max = 0.5"),
])
def test_a_bad_velocity_input_is_refused(new_sim, variables, name, value, message):
    """fmi2Error, logged with the value; the held input is unchanged, the instance can be
    brought back from an FMU state saved before (FMI 2.0: after fmi2Error only that, a reset or
    freeing it) and the run goes on."""
    log = LogRecorder()
    sim = new_sim("bad", callbacks=log.callbacks)
    sim.initialize(values=ship_values(variables, True))
    sim.advance_to(2.0, 0.5)
    refused_and_recovered(sim, log, name, value, message)
    sim.advance_to(3.0, 0.5)
    assert sim.get("propulsion[1].thrust") > 0.0


def test_a_bad_velocity_frame_is_refused(new_sim):
    log = LogRecorder()
    sim = new_sim("frame", callbacks=log.callbacks)
    sim.slave.setupExperiment(startTime=0.0)
    sim.slave.enterInitializationMode()
    assert status_of(sim.slave.setInteger, [sim.vr("vessel.velocity_frame")], [2]) == ERROR
    assert any("vessel.velocity_frame = 2: above the declared max = 1" in r[3] for r in log.with_status(ERROR)), log.records


def test_with_the_mmg_hull_the_screw_loads_are_the_actuator_forces(new_sim):
    """KVLCC2 (vessel.preset = 1, MMG hull, its screw driven in tandem by both motors) at its
    approach state: the external plant given the closed ship's motion delivers the closed ship's
    forces, the screw's useful thrust in actuators.X (the pods push nothing). (The rudder's share
    at a turning, drifting state: the Rust test of plant/external.rs.)"""
    out = {}
    for external in (False, True):
        sim = new_sim(f"kvlcc2{external}")
        sim.slave.setupExperiment(startTime=0.0)
        sim.slave.enterInitializationMode()
        sim.set("vessel.preset", 1)
        u0 = 7.97
        # the same start state in both modes (init.steady = false: see ship_values)
        for name, value in {"hull.external": external, "vessel.u_start": u0, "init.steady": False,
                            "propulsion[1].alpha_set": 0.8,
                            "propulsion[2].alpha_set": 0.8, **({"vessel.u": u0} if external else {})}.items():
            sim.set(name, value)
        sim.slave.exitInitializationMode()
        out[external] = {q: sim.get(q) for q in ("actuators.X", "actuators.Y", "actuators.N", "propulsion[1].Fx",
                                                 "ship.u", "propulsion[1].M_prop_pu")}
    for q, x in out[False].items():
        assert out[True][q] == pytest.approx(x, rel=1e-12, abs=1e-9), q
    o = out[True]
    assert o["propulsion[1].Fx"] == 0.0 and o["actuators.X"] > 1e5, o


def test_the_declared_ranges_are_in_the_model_description(variables):
    assert [(float(variables[f"vessel.{q}"].min), float(variables[f"vessel.{q}"].max)) for q in ("u", "v", "r")] == \
        [(-20.0, 20.0), (-20.0, 20.0), (-0.5, 0.5)]
    assert variables["hull.external"].start == "false" and variables["vessel.velocity_frame"].start == "0"


# --------------------------------------------------------------------------------------------
# The same coupling in libcosim, through the OSP-IS ports of ElectricShip_OspModelDescription.xml

HULL_OSP = """<?xml version="1.0" encoding="UTF-8"?>
<OspModelDescription xmlns="https://open-simulation-platform.com/OspModelDescription/1.0.1" version="1.0">
  <VariableGroups>
    <Generic name="heading"><Variable ref="r" unit="rad/s"/><Variable ref="psi" unit="rad"/></Generic>
    <LinearMechanicalPort name="vessel">
      <Force name="force"><Variable ref="X" unit="N" axis="x"/><Variable ref="Y" unit="N" axis="y"/></Force>
      <LinearVelocity name="velocity"><Variable ref="u" unit="m/s" axis="x"/><Variable ref="v" unit="m/s" axis="y"/></LinearVelocity>
    </LinearMechanicalPort>
  </VariableGroups>
</OspModelDescription>
"""


def initial_values(values):
    def one(name, value):
        kind = "Boolean" if isinstance(value, bool) else "Real"
        text = str(value).lower() if isinstance(value, bool) else repr(float(value))
        return f'<InitialValue variable="{name}"><{kind} value="{text}"/></InitialValue>'
    return "".join(one(k, v) for k, v in values.items())


def test_libcosim_couples_the_vessel_port_to_a_vessel_model(fmu_path, hull_model, new_sim, variables,
                                                           closed_reference, md_schema_osp, tmp_path):
    """An OSP system structure joins ElectricShip's `vessel` LinearMechanicalPort (force out,
    velocity in) to the hull FMU's port of opposite causalities, its `vessel_heading` group to the
    hull's heading and actuators.N to the hull's N; libcosim (fixed step 0.1 s) runs the maneuver
    of the fmpy test. libcosim transfers every output before each step (the forces read at t_k
    were computed with the velocities held over the previous step): still a first-order coupling,
    within the same bounds of the closed ship."""
    import shutil
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver

    osp_md = fmu_path.parent / "ElectricShip_OspModelDescription.xml"
    assert osp_md.is_file(), "scripts/build-fmu writes it beside the FMU"
    shutil.copy(fmu_path, tmp_path / "ElectricShip.fmu")
    shutil.copy(osp_md, tmp_path / "ElectricShip_OspModelDescription.xml")
    shutil.copy(hull_model[3], tmp_path / "PaperHull.fmu")
    (tmp_path / "PaperHull_OspModelDescription.xml").write_text(HULL_OSP)
    md_schema_osp.validate(str(tmp_path / "PaperHull_OspModelDescription.xml"))
    probe = new_sim("probe")
    probe.initialize(values=ship_values(variables, True))
    hull_values = hull_parameters(probe)
    h = 0.1
    structure = f"""<?xml version="1.0" encoding="UTF-8"?>
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime><BaseStepSize>{h}</BaseStepSize><Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="ship" source="ElectricShip.fmu"><InitialValues>{initial_values(ship_values(variables, True))}</InitialValues></Simulator>
    <Simulator name="hull" source="PaperHull.fmu"><InitialValues>{initial_values(hull_values)}</InitialValues></Simulator>
  </Simulators>
  <Connections>
    <VariableConnection><Variable simulator="ship" name="actuators.N"/><Variable simulator="hull" name="N"/></VariableConnection>
    <VariableGroupConnection><VariableGroup simulator="ship" name="vessel"/><VariableGroup simulator="hull" name="vessel"/></VariableGroupConnection>
    <VariableGroupConnection><VariableGroup simulator="hull" name="heading"/><VariableGroup simulator="ship" name="vessel_heading"/></VariableGroupConnection>
  </Connections>
</OspSystemStructure>
"""
    (tmp_path / "OspSystemStructure.xml").write_text(structure)
    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_osp_config_file(osp_path=str(tmp_path / "OspSystemStructure.xml"))
    ship, hull = ex.slave_index_from_instance_name("ship"), ex.slave_index_from_instance_name("hull")
    ref = {i: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for i in (ship, hull)}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    manip = CosimManipulator.create_override()
    ex.add_manipulator(manip)
    n = round(T_END / h)
    ev = events(variables, h)
    track = [ref[hull][q] for q in TRACK]
    signals = [ref[ship][q] for q in SHIP_SIGNALS]
    rows = []
    for k in range(n):
        for name, value in ev.get(k, {}).items():
            setter = manip.slave_boolean_values if isinstance(value, bool) else manip.slave_real_values
            assert setter(ship, [ref[ship][name]], [value])
        assert ex.step()  # from t_k to t_k+1 (libcosim initializes in its first step)
        rows.append(list(obs.last_real_values(hull, track)) + list(obs.last_real_values(ship, signals)))
    coupled = np.array(rows)
    assert ex.status().current_time == round(T_END * 1e9)
    e = errors(coupled, closed_reference, h, first=1)
    print("\nlibcosim, h = 0.1 s: " + ", ".join(f"{k} {v:.4g}" for k, v in e.items()))
    psi_bound = T_END * e["dr_step"]
    assert e["psi_deg"] < math.degrees(psi_bound), e
    assert e["pos_m"] < e["travel_m"] * psi_bound + T_END * e["du_step"], e
    assert e["P_in_rel"] < 0.005 and e["side_rel"] < 0.005, e
    assert np.degrees(coupled[-1, 2]) > 45.0, "the hull turned under ElectricShip's forces"


@pytest.fixture(scope="module")
def md_schema_osp():
    import xmlschema
    return xmlschema.XMLSchema(str(Path(__file__).resolve().parents[2] / "tests/data/osp/OspModelDescription-1.0.1.xsd"))
