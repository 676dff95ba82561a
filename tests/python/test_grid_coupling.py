"""ElectricShip coupled to grid models it did not produce (docs/grid-coupling.md, "Coupling to an external
grid model"; docs/grid-coupling.md).

The grid models are written with pythonfmu in tests/python/grid_models/ and built into FMUs by a
session fixture: GensetBus (the example vessel's two diesel generator sets, re-implemented in
Python from docs/model.md §8 and src/model/electrical/genset.rs) and ShoreBus (an infinite bus with a
programmable voltage dip). An fmpy master loop (FMU2Slave, fixed communication step h) couples
ElectricShip with ``grid.external = true`` to one of them:

    at t_k:  f_k = grid model's f_pu                 ->  ElectricShip's grid.f_pu
             Y_k = (grid.G, grid.B) of ElectricShip  ->  grid model's (G, B)
             U_k = grid model's U_pu                 ->  ElectricShip's grid.U_pu
             doStep(t_k, h) on both.

The frequency is a state of the grid model (the sets' speed); the ship's load admittance depends
on the frequency (the thruster motors run direct on the bus) but not on the voltage (above
grid.U_min); the grid model's voltage depends on the admittance directly. So this order closes
the algebraic loop at every communication point without iteration; the only coupling error is
the zero-order hold of U, f (in the ship) and Y (in the grid model) over one step, first order
in h.
"""

from __future__ import annotations

import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import ALPHA, LogRecorder, Sim, make_callbacks, refused_and_recovered

GRID_MODELS = Path(__file__).resolve().parent / "grid_models"
U_RATED = 690.0
S_SET = 2250.0e3
P_HOTEL, Q_HOTEL = 300.0e3, 225.0e3

# signals compared between the coupled and the internal run
COMPARED = ["bus.U_pu", "bus.f", "ship.speed", "propulsion[1].M_pu", "bowThruster.M_pu"]
RECORDED = COMPARED + ["grid.P", "grid.Q", "grid.G", "grid.B", "propulsion[1].omega_pu",
                       "propulsion[1].alpha_pu", "propulsion[1].M_prop_pu",
                       "propulsion[1].I_pu", "genset[1].P", "genset[2].P"]


# --------------------------------------------------------------------------------------------
# The grid-model FMUs


@pytest.fixture(scope="session")
def grid_fmus(tmp_path_factory) -> dict:
    """pythonfmu build of each grid model: {model identifier: path of the .fmu}."""
    dest = tmp_path_factory.mktemp("grid_fmus")
    built = {}
    for script, identifier in (("genset_fmu.py", "GensetBus"), ("shore_fmu.py", "ShoreBus")):
        proc = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(GRID_MODELS / script),
                               "--dest", str(dest)], capture_output=True, text=True)
        assert proc.returncode == 0, proc.stderr[-4000:]
        built[identifier] = dest / f"{identifier}.fmu"
        assert built[identifier].is_file()
    return built


@pytest.fixture(scope="session")
def grid_models(grid_fmus, tmp_path_factory) -> dict:
    """{identifier: (model description, unzip directory, {name: variable})}."""
    out = {}
    for identifier, path in grid_fmus.items():
        md = read_model_description(str(path))
        unzip = extract(str(path), str(tmp_path_factory.mktemp(identifier)))
        out[identifier] = (md, unzip, {v.name: v for v in md.modelVariables})
    return out


def factory(models):
    """A generator fixture's body: make(identifier, name, callbacks, logging_on) -> Sim of a new
    instance of models[identifier] = (md, unzip directory, variables); all freed at the end."""
    made = []

    def make(identifier, name=None, callbacks=None, logging_on=False):
        md, unzip, variables = models[identifier]
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                          instanceName=name or identifier)
        # the suite's logger proxy (conftest): fmpy's default callbacks would replace it
        slave.instantiate(callbacks=callbacks or make_callbacks(), loggingOn=logging_on)
        sim = Sim(slave, variables)
        made.append(sim)
        return sim

    yield make
    for sim in reversed(made):
        sim.slave.fmi2FreeInstance(sim.slave.component)
        sim.slave.freeLibrary()


@pytest.fixture
def new_grid(grid_models):
    """Factory: new_grid(identifier, name) -> Sim of a grid-model instance (freed at the end)."""
    yield from factory(grid_models)


@pytest.fixture(scope="module")
def module_instances(grid_models, md, unzip_dir, variables):
    """Factory of instances of ElectricShip ("ElectricShip") and of the grid models that live
    as long as the module (for runs that several tests share)."""
    yield from factory({**grid_models, "ElectricShip": (md, unzip_dir, variables)})


# --------------------------------------------------------------------------------------------
# Runs


def ship(new_sim, external, name="ship", k_tr=0.15, callbacks=None, logging_on=False):
    """An initialized ElectricShip from the factory `new_sim` (conftest's signature)."""
    sim = new_sim(name, callbacks=callbacks, logging_on=logging_on)
    sim.initialize(values={"grid.external": external, "plant.K_TR": k_tr})
    return sim


def init_grid(grid, ship_sim, **params):
    """Initializes the grid model with the ship's initial load admittance (and `params`)."""
    values = dict(params)
    values["G"], values["B"] = ship_sim.get("grid.G"), ship_sim.get("grid.B")
    grid.initialize(values=values)


class Record:
    """Signals at the communication points t_k = k h, k = 0 … n (ship outputs after the inputs
    of t_k were set); in a coupled run also the grid model's U, f, E and P at t_k (p_grid), and
    the power at the end of each step before the next inputs are set: the ship's grid.P
    (p_end[k], at t_{k+1}, drawn at the held U_k) and the grid model's P (p_grid_end[k],
    delivered at the held Y_k)."""

    def __init__(self, names):
        self.names = names
        self.rows, self.p_end, self.energy, self.u, self.f, self.p_grid, self.p_grid_end = [], [], [], [], [], [], []

    def __getitem__(self, name):
        return np.array([r[self.names.index(name)] for r in self.rows])

    def ship_energy(self, h):
        """∫ grid.P dt of the ship, trapezoidal over each step at the voltage held in it."""
        p_start = self["grid.P"][:-1]
        return float(np.sum(0.5 * h * (p_start + np.array(self.p_end))))


def run_internal(sim, h, n, events):
    rec = Record(RECORDED)
    vrs = [sim.vr(x) for x in RECORDED]
    for k in range(n + 1):
        for name, value in events.get(k, {}).items():
            sim.set(name, value)
        rec.rows.append(sim.slave.getReal(vrs))
        if k < n:
            sim.slave.doStep(k * h, h)
    return rec


def run_coupled(sim, grid, h, n, events):
    """The master loop of the module docstring, n steps of h from t = 0."""
    rec = Record(RECORDED)
    vrs = [sim.vr(x) for x in RECORDED]
    ship_y = [sim.vr("grid.G"), sim.vr("grid.B")]
    ship_u, ship_f = [sim.vr("grid.U_pu")], [sim.vr("grid.f_pu")]
    grid_y = [grid.vr("G"), grid.vr("B")]
    grid_u, grid_f = [grid.vr("U_pu")], [grid.vr("f_pu")]
    grid_ep = [grid.vr("E"), grid.vr("P")]
    p_vr = sim.vr("grid.P")
    for k in range(n + 1):
        for name, value in events.get(k, {}).items():
            sim.set(name, value)
        f = grid.slave.getReal(grid_f)[0]              # a state of the grid model
        sim.slave.setReal(ship_f, [f])                   # (the thruster motors' Y depends on it)
        grid.slave.setReal(grid_y, sim.slave.getReal(ship_y))
        u = grid.slave.getReal(grid_u)[0]              # depends on Y: direct feedthrough
        sim.slave.setReal(ship_u, [u])
        rec.rows.append(sim.slave.getReal(vrs))
        e, p = grid.slave.getReal(grid_ep)
        rec.energy.append(e)
        rec.p_grid.append(p)
        rec.u.append(u)
        rec.f.append(f)
        if k == n:
            break
        sim.slave.doStep(k * h, h)
        grid.slave.doStep(k * h, h)
        rec.p_end.append(sim.slave.getReal([p_vr])[0])
        rec.p_grid_end.append(grid.slave.getReal([grid_ep[1]])[0])
    return rec


def paper_events(variables, h):
    """The paper's maneuver (docs/model.md §16a) on the grid of communication points: both
    alpha_set to 0.3 at t = 0, the bow thruster on at the first point at or after T = 15."""
    length, v0 = float(variables["ship.L"].start), float(variables["ship.v0"].start)
    k15 = math.ceil(15.0 * length / v0 / h - 1e-9)
    pd_max = float(variables["bowThruster.pd_max"].start)
    return k15, {0: {ALPHA[0]: 0.3, ALPHA[1]: 0.3},
                 k15: {"bowThruster.gamma_set": 1.0, "bowThruster.pitch_set": pd_max, "maneuver.start": True}}


H = 0.02
T_AFTER = 20.0  # s of the run after the thruster start (its soft start and pitch-up take ≈ 12 s)


@pytest.fixture(scope="module")
def maneuver_runs(module_instances, variables):
    """The paper's maneuver at K_TR = 0.15 up to 20 s past the thruster start, internal and
    coupled to GensetBus, at h and 2h: {h: (internal, coupled, index of the thruster start)}."""
    def new_ship(name, callbacks=None, logging_on=False):
        return module_instances("ElectricShip", name, callbacks, logging_on)

    runs = {}
    for h in (H, 2 * H):
        k15, events = paper_events(variables, h)
        n = k15 + round(T_AFTER / h)
        internal = run_internal(ship(new_ship, False, name=f"internal{h}"), h, n, events)
        sim = ship(new_ship, True, name=f"external{h}")
        grid = module_instances("GensetBus", f"gensets{h}")
        init_grid(grid, sim)
        runs[h] = (internal, run_coupled(sim, grid, h, n, events), k15)
    return runs


# --------------------------------------------------------------------------------------------
# (a) the coupled run matches the internal one


def test_coupled_genset_starts_where_the_internal_sets_start(new_sim, new_grid):
    """At t = 0 both are in the same exact steady state: the hotel load at 1 pu, 50 Hz."""
    sim = ship(new_sim, True)
    # the sets are out of the ship: no set online, nothing delivered by them
    assert not sim.get("genset[1].online") and not sim.get("genset[2].online")
    assert sim.get("genset[1].P") == 0.0 and sim.get("genset[2].P") == 0.0
    # the ship's load as an admittance (S): hotel load 300 kW + 225 kvar at 690 V
    assert sim.get("grid.G") == pytest.approx(P_HOTEL / U_RATED ** 2, rel=1e-12)
    assert sim.get("grid.B") == pytest.approx(Q_HOTEL / U_RATED ** 2, rel=1e-12)
    grid = new_grid("GensetBus")
    init_grid(grid, sim)
    # PI AVR, isochronous governor: U = U_set = 1, f = 1 exactly; each set carries half
    assert grid.get("U_pu") == pytest.approx(1.0, abs=1e-12)
    assert grid.get("f_pu") == 1.0
    assert grid.get("P") == pytest.approx(P_HOTEL, rel=1e-12)
    assert grid.get("Q") == pytest.approx(Q_HOTEL, rel=1e-12)
    # rack = generator torque on the engine base: 150 kW of a 1950 kW engine at rated speed
    assert grid.get("rack_pu") == pytest.approx(150.0e3 / 1950.0e3, rel=1e-12)
    # … and it stays there while nothing changes
    for k in range(50):
        grid.slave.doStep(k * 0.02, 0.02)
    assert grid.get("U_pu") == pytest.approx(1.0, abs=1e-12)
    assert grid.get("f_pu") == pytest.approx(1.0, abs=1e-12)
    assert grid.get("E") == pytest.approx(P_HOTEL * 1.0, rel=1e-12)


def test_coupled_run_matches_the_internal_one(maneuver_runs):
    """The paper's maneuver to past the thruster start, K_TR = 0.15 (a 486 kW thruster
    switched onto two 2250 kVA sets), h = 0.02 s.

    Tolerance, from the coupling: each side sees the other's signals held over a step, i.e.
    delayed by h/2 on average and by h at most. A signal delayed by at most h differs from the
    undelayed one by at most its largest change over one step, so the bound for every compared
    signal x is max_k |x(t_{k+1}) − x(t_k)| of the internal run. The error is first order in h:
    doubling h must double it (ratio 2 within ±20 %, the O(h²) remainder)."""
    internal, coupled, k15 = maneuver_runs[H]
    errors = {}
    for name in COMPARED:
        x_i, x_c = internal[name], coupled[name]
        bound = np.max(np.abs(np.diff(x_i)))
        err = np.max(np.abs(x_c - x_i))
        errors[name] = err
        print(f"{name}: max |coupled - internal| = {err:.3e}, one-step bound {bound:.3e}")
        assert err <= bound, name
    # the scenario really moves them: the thruster start dips the bus and the frequency
    u = internal["bus.U_pu"]
    assert u[k15:].min() < 0.995 and u[k15:].max() > 1.05
    assert internal["bus.f"][k15:].min() < 49.5
    # before the thruster start (propulsion at 0.3: slow changes) the runs agree far closer
    assert np.max(np.abs(coupled["bus.U_pu"][:k15] - u[:k15])) < 1e-3
    # first order in h
    internal2, coupled2, _ = maneuver_runs[2 * H]
    for name in ("bus.U_pu", "bus.f", "propulsion[1].M_pu", "bowThruster.M_pu"):
        err2 = np.max(np.abs(coupled2[name] - internal2[name]))
        print(f"{name}: at h = {2 * H} max |coupled - internal| = {err2:.3e} ({err2 / errors[name]:.3f} x)")
        assert 1.6 <= err2 / errors[name] <= 2.4, (name, err2 / errors[name])
    # the grid model's voltage and frequency are what the ship was given
    assert coupled["bus.U_pu"] == pytest.approx(np.array(coupled.u), abs=0.0)
    assert coupled["bus.f"] == pytest.approx(50.0 * np.array(coupled.f), rel=1e-15)


# --------------------------------------------------------------------------------------------
# (b) energy balance across the interface


def test_energy_balances_across_the_interface(maneuver_runs):
    """∫ grid.P dt of the ship vs the electrical energy the external sets delivered (their
    state E, integrated with their RK4).

    At each communication point both sides see the same admittance and the same voltage, so
    the grid model delivers exactly what the ship draws. Within a step the ship draws
    G(t) U_k² (voltage held) and the sets deliver G_k U(t)² (admittance held): at the end of
    the step the two powers differ by the hold, and the energies, by h/2 times that difference
    per step (trapezoidal rule, exact for a linear change within the step; the remainder is
    O(h²) overall). To first order the sum is a boundary term plus the voltage's variation,
        E_sets − E_ship ≈ (h/2) ∫ (G dU²/dt − U² dG/dt) dt · U_r²
                        = −(h/2) (G_end − G_0) U_r² + (h/2) ∫ (G dU²/dt − (U² − 1) dG/dt) dt U_r²,
    i.e. about half a step of the load added during the run, which docs/grid-coupling.md uses
    as the estimate of the coupling error in energy."""
    diffs = {}
    for h in (H, 2 * H):
        internal, coupled, _ = maneuver_runs[h]
        e_ship = coupled.ship_energy(h)
        e_sets = coupled.energy[-1]
        diff = e_sets - e_ship
        diffs[h] = diff
        # at every communication point the grid model delivers what the ship draws
        assert np.array(coupled.p_grid) == pytest.approx(coupled["grid.P"], rel=1e-9)
        # the difference is the holds' end-of-step power mismatch, h/2 per step
        hold = 0.5 * h * float(np.sum(np.array(coupled.p_grid_end) - np.array(coupled.p_end)))
        boundary = -(h / 2) * (coupled["grid.G"][-1] - coupled["grid.G"][0]) * U_RATED ** 2
        print(f"h = {h}: E_ship = {e_ship / 3.6e6:.4f} kWh, E_sets = {e_sets / 3.6e6:.4f} kWh, "
              f"difference {diff / 1e3:.3f} kJ ({diff / e_sets:.2e}); hold term {hold / 1e3:.3f} kJ, "
              f"boundary estimate {boundary / 1e3:.3f} kJ")
        assert diff == pytest.approx(hold, rel=0.05)
        assert abs(diff) / e_sets < 1e-4
        assert abs(diff) < 2.0 * abs(boundary)
        # the internal sets deliver what the ship draws at every point (no interface there)
        p_sets = internal["genset[1].P"] + internal["genset[2].P"]
        assert p_sets == pytest.approx(internal["grid.P"], rel=1e-9)
    # first order in h
    assert 1.6 <= diffs[2 * H] / diffs[H] <= 2.4
    # what the ship draws in the coupled run is the energy of the internal run, to the
    # coupling error
    internal, coupled, _ = maneuver_runs[H]
    p_i = internal["grid.P"]
    e_internal = float(np.sum(0.5 * H * (p_i[:-1] + p_i[1:])))
    print(f"internal run: {e_internal / 3.6e6:.4f} kWh")
    assert coupled.ship_energy(H) == pytest.approx(e_internal, rel=1e-4)


# --------------------------------------------------------------------------------------------
# (c) a voltage dip imposed by the grid model shows in the propulsion motors

HD = 0.01
K_DIP = 1500            # the dip starts at t = 15 s (drives ramped up, ship accelerating)
N_DIP = 2500            # runs end at 25 s


def dip_run(new_sim, new_grid, depth, duration, log=None):
    """Half speed ahead from rest on ShoreBus with a dip of `depth` at 15 s for `duration`;
    and the same ship on an undisturbed 1 pu bus. Returns (dipped, undisturbed)."""
    events = {0: {ALPHA[0]: 0.5, ALPHA[1]: 0.5}}
    sim = ship(new_sim, True, name="dipped", callbacks=log.callbacks if log else None, logging_on=log is not None)
    grid = new_grid("ShoreBus")
    init_grid(grid, sim, dip_depth=depth, dip_start=K_DIP * HD, dip_duration=duration)
    dipped = run_coupled(sim, grid, HD, N_DIP, events)
    ref = run_internal(ship(new_sim, True, name="undisturbed"), HD, N_DIP, events)
    return dipped, ref


def test_voltage_dip_shows_in_the_propulsion_motors(new_sim, new_grid):
    depth, duration = 0.2, 0.5  # to 0.8 pu for 0.5 s
    dipped, ref = dip_run(new_sim, new_grid, depth, duration)
    m, m_ref = dipped["propulsion[1].M_pu"], ref["propulsion[1].M_pu"]
    u = dipped["bus.U_pu"]
    k = K_DIP
    assert np.all(u[:k] == 1.0) and u[k] == pytest.approx(1.0 - depth, abs=1e-12)
    # At the first instant of the dip the motor's state is that of the undisturbed run, and
    # its torque is that of the same slip at 0.8 of the voltage: M ∝ U² (the motor circuit is
    # linear and the converter passes U_M = γ U, (P25)) -> 0.64 of the undisturbed torque.
    assert m_ref[k] > 0.1
    assert m[:k] == pytest.approx(m_ref[:k], rel=1e-12)
    assert m[k] == pytest.approx(0.64 * m_ref[k], rel=1e-9)
    # the ship's load, a constant admittance, draws 0.64 of its power
    assert dipped["grid.P"][k] == pytest.approx(0.64 * ref["grid.P"][k], rel=1e-9)
    # During the dip the torque deficit (0.36 of it) decelerates the motor until its slip has
    # grown enough to carry the propeller again: at small slip M ∝ U² β, so with the
    # propeller's torque M_P at the end the slip becomes β_0 (M_P/M_0) / 0.64, within the few
    # per cent by which the circuit departs from linear at small slip (the air-gap flux falls
    # a little with the load). The converter's frequency stays put (no limit acts), so the
    # motor speed falls by the slip's rise over (1 − s_r).
    k_end = k + round(duration / HD)
    w, w_ref = dipped["propulsion[1].omega_pu"], ref["propulsion[1].omega_pu"]
    alpha, m_p = dipped["propulsion[1].alpha_pu"], dipped["propulsion[1].M_prop_pu"]
    beta0 = alpha[k] - 0.99 * w[k]
    beta_end = alpha[k_end - 1] - 0.99 * w[k_end - 1]
    predicted = beta0 * (m_p[k_end - 1] / m[k - 1]) / 0.64
    print(f"torque {m_ref[k]:.4f} -> {m[k]:.4f} at the dip, {m[k_end - 1]:.4f} at its end; "
          f"slip {beta0:.5f} -> {beta_end:.5f} (predicted {predicted:.5f})")
    assert 0.64 * m_ref[k_end - 1] < m[k_end - 1] < m_ref[k_end - 1]
    assert m[k_end - 1] == pytest.approx(m_p[k_end - 1], rel=1e-3)   # settled on the propeller
    assert beta_end == pytest.approx(predicted, rel=0.05)
    assert alpha[k_end - 1] == pytest.approx(alpha[k], abs=1e-9)
    assert w[k] - w[k_end - 1] == pytest.approx((beta_end - beta0) / 0.99, rel=1e-6)
    # When the voltage returns the torque jumps by 1/0.64 at the (settled) state.
    assert u[k_end] == 1.0
    assert m[k_end] / m[k_end - 1] == pytest.approx(1.0 / 0.64, rel=1e-3)
    # After the dip the drive is back on the undisturbed run within 1 % in 3 s.
    k3 = k_end + 300
    assert m[k3] == pytest.approx(m_ref[k3], rel=0.01)
    assert w[k3] == pytest.approx(w_ref[k3], rel=0.01)


def test_deep_dip_is_a_loss_of_supply_ridden_through(new_sim, new_grid):
    """A dip to 0.5 pu (below grid.U_min = 0.65) for 0.3 s: the converters block (zero torque,
    nothing drawn but the hotel impedance), pms.blackout is reported and logged, and on the
    return the drives pick the motors up without a current surge (flying restart)."""
    depth, duration = 0.5, 0.3
    log = LogRecorder()
    dipped, ref = dip_run(new_sim, new_grid, depth, duration, log)
    k = K_DIP
    k_end = k + round(duration / HD)
    m, i = dipped["propulsion[1].M_pu"], dipped["propulsion[1].I_pu"]
    assert np.all(m[k:k_end] == 0.0) and np.all(i[k:k_end] == 0.0)
    # only the hotel impedance draws: 300 kW × 0.5²
    assert dipped["grid.P"][k:k_end] == pytest.approx(P_HOTEL * 0.25, rel=1e-12)
    assert dipped["grid.G"][k] == pytest.approx(P_HOTEL / U_RATED ** 2, rel=1e-12)
    assert m[k_end] > 0.0
    # no current surge on the return: at most the drive's current limit (1.2 pu, 5 % band)
    print(f"largest current after the return {i[k_end:].max():.4f} pu")
    assert i[k_end:].max() <= 1.2 * 1.05
    # back on the undisturbed run within 1 % in 5 s
    assert m[k_end + 500] == pytest.approx(ref["propulsion[1].M_pu"][k_end + 500], rel=0.01)
    # logged once each, with the time and the values
    events = [r[3] for r in log.records if "external supply" in r[3]]
    assert len(events) == 2, events
    print("\n".join(events))
    times = [float(re.search(r"t = (\S+) s", e).group(1)) for e in events]
    assert times == pytest.approx([k * HD, k_end * HD], abs=1e-9)
    assert "lost: grid.U_pu = 0.5 < grid.U_min = 0.65" in events[0]
    assert "restored: grid.U_pu = 1 >= grid.U_min = 0.65" in events[1]


def test_blackout_output_follows_the_supply(new_sim):
    sim = ship(new_sim, True)
    sim.set(ALPHA[0], 0.5)
    sim.set(ALPHA[1], 0.5)
    sim.advance_to(10.0, 0.1)
    assert not sim.get("pms.blackout") and not sim.get("grid.supply_lost")
    sim.set("grid.U_pu", 0.64)
    assert sim.get("pms.blackout") and sim.get("grid.supply_lost")
    sim.set("grid.U_pu", 0.65)
    assert not sim.get("pms.blackout") and not sim.get("grid.supply_lost")


# --------------------------------------------------------------------------------------------
# (d) supply values: grid faults are physics, only non-numbers are refused


@pytest.mark.parametrize("name, value, message", [
    ("grid.U_pu", float("nan"), "grid.U_pu = NaN: not a finite number"),
    ("grid.U_pu", float("inf"), "grid.U_pu = inf: not a finite number"),
    ("grid.U_pu", -0.1, "grid.U_pu = -0.1: below the declared min = 0"),
    ("grid.f_pu", float("nan"), "grid.f_pu = NaN: not a finite number"),
    ("grid.f_pu", float("-inf"), "grid.f_pu = -inf: not a finite number"),
    ("grid.f_pu", -0.5, "grid.f_pu = -0.5: below the declared min = 0"),
])
def test_bad_supply_value_is_refused(new_sim, name, value, message):
    """A value that is no voltage or frequency at all: fmi2Error, logged with the value; the
    held input is unchanged, the instance can be brought back from an FMU state saved before,
    and the process lives on."""
    log = LogRecorder()
    sim = ship(new_sim, True, callbacks=log.callbacks)
    sim.set(ALPHA[0], 0.5)
    sim.set(ALPHA[1], 0.5)
    sim.advance_to(5.0, 0.1)
    refused_and_recovered(sim, log, name, value, message)
    sim.advance_to(6.0, 0.1)
    assert sim.get("propulsion[1].M_pu") > 0.0


def test_the_declared_ranges_are_in_the_model_description(variables):
    """Only the physical bounds are declared: a magnitude and a frequency are >= 0."""
    u, f = variables["grid.U_pu"], variables["grid.f_pu"]
    assert (float(u.min), u.max) == (0.0, None)
    assert (float(f.min), f.max) == (0.0, None)
    assert float(variables["grid.U_min"].start) == 0.65


def test_zero_voltage_is_handled_as_loss_of_supply(new_sim):
    """U = 0 is accepted: the drives lose their torque, the ship draws nothing, the motors
    coast against their propellers, and the run goes on."""
    sim = ship(new_sim, True)
    sim.set(ALPHA[0], 0.5)
    sim.set(ALPHA[1], 0.5)
    sim.set("bowThruster.gamma_set", 1.0)
    sim.advance_to(15.0, 0.1)
    w0 = sim.get("propulsion[1].omega_pu")
    assert sim.get("propulsion[1].M_pu") > 0.1 and sim.get("bowThruster.M_pu") > 0.0
    sim.set("grid.U_pu", 0.0)
    for name in ("propulsion[1].M_pu", "propulsion[2].M_pu", "bowThruster.M_pu", "grid.P", "grid.Q",
                 "propulsion[1].I_pu"):
        assert sim.get(name) == 0.0, name
    assert sim.get("pms.blackout")
    sim.advance_to(17.0, 0.1)
    assert sim.get("propulsion[1].M_pu") == 0.0
    assert sim.get("propulsion[1].omega_pu") < w0
    # the thruster's starter dropped out (γ → 0 with τ = 0.1 s: e^-20 after 2 s)
    assert sim.get("bowThruster.gamma") < 1e-6
    assert sim.get("ship.speed") > 0.0
