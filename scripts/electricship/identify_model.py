"""The FMU side of scripts/identify: one instance that replays a recorded maneuver's commands
with a given set of hull coefficients, the hull coefficients of a vessel (its preset or its
estimate from the particulars), and the synthetic trials made from a known hull.

A run: fmi2Reset, the parameters (vessel.preset first, so that every value set after it wins,
docs/mmg.md section 4), vessel.u_start from the record's first speed (the steady start,
init.steady: the speed is solved, the record's speed is the first guess), the commands' first
values, initialization, then one fmi2DoStep from sample to sample with each sample's commands
held over its step. The simulated track starts at x = y = 0, heading 0; it is moved onto the
record's first position and heading before it is compared.
"""
from __future__ import annotations

import math

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import numpy as np

from electricship.fmu_instance import ShipFmu
from electricship import trial_csv

# The MMG hull's coefficients (hull.model = 1, docs/variables.md) and the paper hull's, in the
# order the reports list them.
MMG_HULL = ["mmg." + n for n in ("m_x", "m_y", "J_z", "R0", "X_vv", "X_vr", "X_rr", "X_vvvv", "Y_v", "Y_r", "Y_vvv",
                                 "Y_vvr", "Y_vrr", "Y_rrr", "N_v", "N_r", "N_vvv", "N_vvr", "N_vrr", "N_rrr")]
PAPER_HULL = ["hull." + n for n in ("C11", "C12", "C13", "C21", "C22", "C23", "C24", "C61", "C62", "C63", "C64",
                                    "C65", "C66", "m", "lambda11", "lambda22", "J_z", "lambda66")]
VESSELS = {"example": 0, "kvlcc2": 1, "dp": 2}
OUTPUTS = ["ship.u", "ship.v", "ship.speed", "ship.psi", "ship.r", "ship.x", "ship.y"]


class SimulationError(RuntimeError):
    """The FMU refused the parameters or a step (its log says why)."""


class Runner:
    """One FMU instance that runs records with `base` parameters plus per-run values."""

    def __init__(self, fmu: str, base: dict, name: str = "identify"):
        self.fmu = ShipFmu(fmu, name)
        self.base = dict(base)
        missing = [n for n in self.base if n not in self.fmu.vars]
        if missing:
            raise KeyError(f"the FMU declares no variable {missing[0]!r}")
        self.vr = [self.fmu.vr(n) for n in OUTPUTS]

    def _start(self, values: dict, extra: dict) -> None:
        """Reset, then the parameters in precedence order and initialization."""
        s = self.fmu
        s.reset()
        ordered = {k: v for k, v in self.base.items() if k == "vessel.preset"}
        ordered.update({k: v for k, v in self.base.items() if k != "vessel.preset"})
        ordered.update(values)
        ordered.update(extra)
        try:
            s.initialize(ordered)
        except Exception as exc:  # fmpy raises its own exception class on fmi2Error
            raise SimulationError(f"initialization refused: {exc}") from exc

    def service_speed(self) -> float:
        """ship.v0 of the base parameters: the steady start's first guess of a record that
        measures no speed (the speed itself is solved from the telegraph)."""
        if not hasattr(self, "_v0"):
            self._v0 = self.read(["ship.v0"])["ship.v0"]
        return self._v0

    def read(self, names: list[str], values: dict | None = None) -> dict:
        """The values of `names` after initialization with `values` (e.g. effective.* parameters)."""
        self._start(values or {}, {})
        return {n: float(self.fmu.get(n)) for n in names}

    def simulate(self, rec: "trial_csv.Record", values: dict) -> dict:
        """The record replayed with the coefficients `values`: the outputs at the record's sample
        times, in the record's frame (SI), started at its first measured position and heading."""
        return to_record_frame(rec, self.simulate_raw(rec, values))

    def simulate_raw(self, rec: "trial_csv.Record", values: dict) -> dict:
        """As simulate, in the FMU's frame (the track from the origin at heading 0)."""
        u0 = rec.measured.get("ship.u", rec.measured.get("ship.speed"))
        extra = {"vessel.u_start": float(u0[0]) if u0 is not None and u0[0] > 0 else self.service_speed()}
        extra.update({n: float(v[0]) for n, v in rec.commands.items()})
        self._start(values, extra)
        s = self.fmu
        out = np.empty((len(rec.time), len(OUTPUTS)))
        out[0] = s.get_reals(self.vr)
        t = rec.time
        for k in range(1, len(t)):
            for n, v in rec.commands.items():
                s.set(n, float(v[k - 1]))
            try:
                s.slave.doStep(t[k - 1] - t[0], t[k] - t[k - 1])
            except Exception as exc:
                raise SimulationError(f"{rec.name}: step at t = {t[k - 1]:g} s refused: {exc}") from exc
            out[k] = s.get_reals(self.vr)
        return dict(zip(OUTPUTS, out.T))

    def close(self) -> None:
        self.fmu.close()


def start_pose(rec: "trial_csv.Record") -> np.ndarray:
    """The record's first measured heading (rad) and position (m); 0 where not measured."""
    return np.array([float(rec.measured[n][0]) if n in rec.measured else 0.0 for n in ("ship.psi", "ship.x", "ship.y")])


def to_record_frame(rec: "trial_csv.Record", sim: dict, pose=None) -> dict:
    """The simulated track (starting at the origin, heading 0) moved onto the start pose
    (heading rad, x, y m; default the record's first measured sample); body-frame velocities
    as they are."""
    psi0, x0, y0 = start_pose(rec) if pose is None else pose
    xs, ys = sim["ship.x"] - sim["ship.x"][0], sim["ship.y"] - sim["ship.y"][0]
    c, s = math.cos(psi0), math.sin(psi0)
    out = dict(sim)
    out["ship.psi"] = sim["ship.psi"] - sim["ship.psi"][0] + psi0
    out["ship.x"] = x0 + c * xs - s * ys
    out["ship.y"] = y0 + s * xs + c * ys
    return out


def hull_names(hull_model: int) -> list[str]:
    return MMG_HULL if hull_model == 1 else PAPER_HULL


def coefficients(runner: Runner, names: list[str], source: str) -> dict:
    """The coefficients `names` as the vessel has them: source "preset" (the base parameters as
    they are) or "estimate" (hull.estimate = true: the values in use, effective.*)."""
    if source == "preset":
        return runner.read(names)
    eff = ["effective." + n for n in names]
    missing = [n for n in eff if n not in runner.fmu.vars]
    if missing:
        raise KeyError(f"the FMU has no estimate of {missing[0][len('effective.'):]!r} ({missing[0]} is not declared)")
    got = runner.read(eff, {"hull.estimate": True})
    return {n: got["effective." + n] for n in names}


# ------------------------------------------------------------------------------------ synthetic trials

# What the synthetic trials measure, and the noise added to each channel (standard deviations, SI)
NOISE = {"ship.u": 0.02, "ship.v": 0.02, "ship.psi": math.radians(0.1), "ship.r": math.radians(0.01),
         "ship.x": 1.0, "ship.y": 1.0}


def synthetic(runner: Runner, kind: str, angle_deg: float, side: str, *, u0: float, alpha: float, dt: float,
              approach_s: float, duration_s: float, steer: str = "rudder.angle_set",
              values: dict | None = None) -> "trial_csv.Record":
    """One maneuver made by the FMU with the runner's parameters, noise-free: a straight approach
    at the steady point of the telegraph `alpha`, then at `approach_s` the steering command put
    over to `angle_deg` to `side` (kind "turning") or the zig-zag angle/angle ("zigzag": the
    command reversed at the first communication point where the heading change passed the
    angle). The commands are exactly those sampled, so a replay with the same parameters gives
    the same track. `values`: coefficients set over the runner's base parameters."""
    sgn = 1.0 if side == "starboard" else -1.0
    a = math.radians(angle_deg)
    n = int(round((approach_s + duration_s) / dt)) + 1
    t = np.arange(n) * dt
    steers = [steer] if steer == "rudder.angle_set" else ["propulsion[1].azimuth_set", "propulsion[2].azimuth_set"]
    drive = {"propulsion[1].alpha_set": alpha, "propulsion[2].alpha_set": alpha}
    runner._start(values or {}, {"vessel.u_start": u0, **drive, **{s: 0.0 for s in steers}})
    s = runner.fmu
    out = np.empty((n, len(OUTPUTS)))
    cmd = np.zeros(n)
    out[0] = s.get_reals(runner.vr)
    psi_i = runner.vr[OUTPUTS.index("ship.psi")]
    current = 0.0
    for k in range(1, n):
        tk = t[k - 1]
        if tk >= approach_s - 1e-9:
            if kind == "turning" or current == 0.0:
                current = sgn * a
            else:
                dpsi = sgn * s.get_reals([psi_i])[0]
                if current * sgn > 0 and dpsi >= a:
                    current = -sgn * a
                elif current * sgn < 0 and dpsi <= -a:
                    current = sgn * a
        cmd[k - 1] = current
        for name in steers:
            s.set(name, current)
        s.slave.doStep(tk, dt)
        out[k] = s.get_reals(runner.vr)
    cmd[-1] = current
    rec = trial_csv.Record(f"{kind}_{angle_deg:g}_{side}", t)
    rec.commands = {name: cmd.copy() for name in steers}
    rec.commands.update({k: np.full(n, v) for k, v in drive.items()})
    sim = dict(zip(OUTPUTS, out.T))
    rec.measured = {k: sim[k] for k in NOISE}
    return rec


def add_noise(rec: "trial_csv.Record", rng: np.random.Generator, scale: float = 1.0) -> None:
    """White Gaussian measurement noise of NOISE's standard deviations times `scale`."""
    for k, sd in NOISE.items():
        if k in rec.measured:
            rec.measured[k] = rec.measured[k] + rng.normal(0.0, sd * scale, len(rec.time))
