"""The OSP dp-ship demo (examples/osp/dp-ship/, MIT, Open Simulation Platform demo-cases) run in
libcosim (libcosimpy): the ideal-thruster system as the demo ships it, and the same system with
ElectricShip in the loop between the thrust allocation (ThMPC) and the vessel (OSOM).

The systems are built connection by connection (libcosimpy's connect_real_variables) so that the
two variants share one definition; examples/osp/dp-ship/OspSystemStructure.xml is the demo's own
ideal system (with <Algorithm>fixedStep</Algorithm> added, which libcosim 0.0.6 needs) and
OspSystemStructure_ElectricShip.xml the ElectricShip one, for users of cosim/OSP tools.
"""
from __future__ import annotations

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import math
import os
from dataclasses import dataclass, field

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
DEMO = os.path.join(REPO, "examples", "osp", "dp-ship")
NS = 1_000_000_000
STEP = 0.04  # the demo's BaseStepSize (s)
RHO = 1025.0
# OSOM's thruster disc areas (its parameters Thrusters.R.Area_main / Area_tunnel, m^2)
AREA = (12.0, 12.0, 3.14)

# the demo's connections (its OspSystemStructure.xml, by variable): (from, var) -> (to, var)
CONTROL = [
    ("obs", "y_hat[1]", "dp", "x"), ("obs", "y_hat[2]", "dp", "y"), ("obs", "y_hat[3]", "dp", "psi"),
    ("obs", "v_hat[1]", "dp", "dx"), ("obs", "v_hat[2]", "dp", "dy"), ("obs", "v_hat[3]", "dp", "dpsi"),
    ("ref", "x_ref", "dp", "x_ref"), ("ref", "y_ref", "dp", "y_ref"), ("ref", "psi_ref", "dp", "psi_ref"),
    ("ref", "dx_ref", "dp", "dx_ref"), ("ref", "dy_ref", "dp", "dy_ref"), ("ref", "dpsi_ref", "dp", "dpsi_ref"),
    ("osom", "q[1]", "obs", "y[1]"), ("osom", "q[2]", "obs", "y[2]"), ("osom", "q[3]", "obs", "y[3]"),
    ("dp", "Controlx", "ta", "refx"), ("dp", "Controly", "ta", "refy"), ("dp", "ControlMz", "ta", "refMz"),
]
IDEAL = [
    ("ta", "F1c", "osom", "Thrust_d[1]"), ("ta", "F2c", "osom", "Thrust_d[2]"), ("ta", "F3c", "osom", "Thrust_d[3]"),
    ("ta", "alpha1", "osom", "input[1]"), ("ta", "alpha2", "osom", "input[2]"),
    ("ta", "Fxg", "obs", "tau[1]"), ("ta", "Fyg", "obs", "tau[2]"), ("ta", "Mzg", "obs", "tau[3]"),
]
# ElectricShip in the loop (hull.external, plant.thrust_control): ThMPC's
# thrust commands and azimuths to ElectricShip; its delivered thrusts and actual azimuths to OSOM;
# the delivered forces in the earth frame to the observer; the observer's filtered motion back to
# ElectricShip. Azimuths: OSOM/ThMPC's + alpha vectors the thrust to starboard (measured: OSOM
# with Thrust_d[1] = 1e5 N at input[1] = +0.5 rad for 60 s turns -0.60 rad, at 0 rad +0.22 rad),
# ElectricShip's + azimuth to port (Y = -T sin az): factor -1 both ways (ssc:LinearTransformation).
ELECTRIC = [
    ("ta", "F1c", "ship", "propulsion[1].thrust_set"), ("ta", "F2c", "ship", "propulsion[2].thrust_set"),
    ("ta", "F3c", "ship", "bowThruster.thrust_set"),
    ("ta", "alpha1", "ship", "propulsion[1].azimuth_set", -1.0), ("ta", "alpha2", "ship", "propulsion[2].azimuth_set", -1.0),
    ("ship", "propulsion[1].thrust", "osom", "Thrust_d[1]"), ("ship", "propulsion[2].thrust", "osom", "Thrust_d[2]"),
    ("ship", "bowThruster.side_force", "osom", "Thrust_d[3]"),
    ("ship", "propulsion[1].azimuth", "osom", "input[1]", -1.0), ("ship", "propulsion[2].azimuth", "osom", "input[2]", -1.0),
    ("ship", "actuators.F_north", "obs", "tau[1]"), ("ship", "actuators.F_east", "obs", "tau[2]"),
    ("ship", "actuators.N", "obs", "tau[3]"),
    ("obs", "v_hat[1]", "ship", "vessel.u"), ("obs", "v_hat[2]", "ship", "vessel.v"),
    ("obs", "v_hat[3]", "ship", "vessel.r"), ("obs", "y_hat[3]", "ship", "vessel.psi"),
]
ES_FMU = os.path.join(REPO, "target", "fmu", "ElectricShip.fmu")
ELECTRIC_SSD = os.path.join(DEMO, "SystemStructure_ElectricShip.ssd")
# ElectricShip's parameters in the loop: the DP vessel, no hull of its own, the observer's
# velocities are earth-frame rates (the demo's README: v_hat = d/dt y_hat), thrust set-points
# (with thrust control a non-zero bowThruster.thrust_set starts the bow thruster's motor)
ES_PARAMS = {"vessel.preset": 2, "hull.external": True, "vessel.velocity_frame": 1, "plant.thrust_control": True}
ES_RECORD = ["propulsion[1].thrust", "propulsion[2].thrust", "bowThruster.side_force", "propulsion[1].azimuth",
             "propulsion[2].azimuth", "propulsion[1].thrust_available", "propulsion[2].thrust_available",
             "bowThruster.thrust_available", "actuators.F_north", "actuators.F_east", "actuators.N",
             "genset[1].P", "genset[2].P", "bus.f", "bus.U_pu", "pms.available_power", "pms.spare_power",
             "propulsion[1].P_in", "propulsion[2].P_in", "bowThruster.P_in", "bowThruster.gamma",
             # energies since the start of the run, integrated inside the FMU (docs/model.md 16b.2)
             "genset[1].E", "genset[2].E", "propulsion[1].E_in", "propulsion[2].E_in", "bowThruster.E_in",
             "sternThruster.E_in", "hotel.E"]
ES_BOOL = ["genset[1].online", "genset[2].online", "pms.limiting", "bowThruster.start_blocked", "pms.blackout"]
FMUS = {"dp": "DPController.fmu", "obs": "NLPobserver.fmu", "ref": "ReferenceGenerator.fmu",
        "ta": "ThMPC.fmu", "osom": "OSOM.fmu"}
RECORD = {
    "osom": ["q[1]", "q[2]", "q[3]"],
    "ref": ["x_ref", "y_ref", "psi_ref"],
    "ta": ["F1c", "F2c", "F3c", "alpha1", "alpha2", "Fxg", "Fyg", "Mzg"],
    "obs": ["v_hat[1]", "v_hat[2]", "v_hat[3]", "y_hat[1]", "y_hat[2]", "y_hat[3]"],
}


@dataclass
class Scenario:
    """Station keeping at the origin, then a move north: at `t_move` the reference generator's
    north way-point becomes `x_wp` (m), to be reached at `t_reach` (s)."""
    t_end: float = 600.0
    t_move: float = 200.0
    x_wp: float = 5.0
    t_reach: float = 300.0
    events: list = field(default_factory=list)  # extra (time, slave, variable, value) overrides


def ideal_thrust_power(f: np.ndarray, area: float) -> np.ndarray:
    """Ideal (actuator-disc, momentum-theory) power of a thruster at rest delivering thrust f
    (N) through a disc of `area` (m^2): P = |T|^1.5 / sqrt(2 rho A) (bollard pull, no losses)."""
    return np.abs(f) ** 1.5 / math.sqrt(2.0 * RHO * area)


def write_ssd(path: str, fmus: dict[str, str], links) -> None:
    """Writes an SSP 1.0 SystemStructure.ssd of components `fmus` (name -> source relative to the
    file) and `links` (from, var, to, var[, factor]): a factor becomes an
    ssc:LinearTransformation on the connection, which libcosim's SSP import applies."""
    conn: dict[str, dict[str, str]] = {k: {} for k in fmus}
    for a, va, b, vb, *_ in links:
        conn[a][va] = "output"
        conn[b][vb] = "input"
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<!-- generated by scripts/electricship/dp_cosim.py (write_ssd); the OSP dp-ship demo, see README.md -->',
           '<ssd:SystemStructureDescription name="dp-ship" version="1.0"',
           '    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"',
           '    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon">',
           '  <ssd:System name="dp-ship">', '    <ssd:Elements>']
    for name, src in fmus.items():
        out.append(f'      <ssd:Component name="{name}" source="{src}">')
        out.append('        <ssd:Connectors>')
        for var, kind in conn[name].items():
            out.append(f'          <ssd:Connector name="{var}" kind="{kind}"><ssc:Real/></ssd:Connector>')
        out += ['        </ssd:Connectors>', '      </ssd:Component>']
    out += ['    </ssd:Elements>', '    <ssd:Connections>']
    for a, va, b, vb, *f in links:
        head = f'      <ssd:Connection startElement="{a}" startConnector="{va}" endElement="{b}" endConnector="{vb}"'
        if f and f[0] != 1.0:
            out += [head + '>', f'        <ssc:LinearTransformation factor="{f[0]!r}" offset="0.0"/>',
                    '      </ssd:Connection>']
        else:
            out.append(head + '/>')
    out += ['    </ssd:Connections>', '  </ssd:System>', '</ssd:SystemStructureDescription>', '']
    with open(path, "w") as fh:
        fh.write("\n".join(out))


class System:
    """One libcosim execution of an SSP system structure (write_ssd)."""

    def __init__(self, ssd: str, step: float = STEP):
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        from libcosimpy.CosimManipulator import CosimManipulator
        from libcosimpy.CosimObserver import CosimObserver

        log_output_level(CosimLogLevel.ERROR)
        self.ex = CosimExecution.from_ssp_file(ssp_path=ssd, step_size=round(step * NS))
        self.step = step
        self.idx = {i.name.decode(): i.index for i in self.ex.slave_infos()}
        self.vr = {n: {v.name.decode(): v.reference for v in self.ex.slave_variables(i)} for n, i in self.idx.items()}
        self.obs = CosimObserver.create_last_value()
        self.ex.add_observer(self.obs)
        self.man = CosimManipulator.create_override()
        self.ex.add_manipulator(self.man)

    def init_real(self, slave: str, var: str, value: float) -> None:
        self.ex.real_initial_value(self.idx[slave], self.vr[slave][var], float(value))

    def init_int(self, slave: str, var: str, value: int) -> None:
        self.ex.integer_initial_value(self.idx[slave], self.vr[slave][var], int(value))

    def init_bool(self, slave: str, var: str, value: bool) -> None:
        self.ex.boolean_initial_value(self.idx[slave], self.vr[slave][var], bool(value))

    def set_real(self, slave: str, var: str, value: float) -> None:
        self.man.slave_real_values(self.idx[slave], [self.vr[slave][var]], [float(value)])

    def set_bool(self, slave: str, var: str, value: bool) -> None:
        self.man.slave_boolean_values(self.idx[slave], [self.vr[slave][var]], [bool(value)])

    def set_int(self, slave: str, var: str, value: int) -> None:
        self.man.slave_integer_values(self.idx[slave], [self.vr[slave][var]], [int(value)])

    def release_real(self, slave: str, var: str) -> None:
        """Ends an override of a real variable: a connected input follows its connection again."""
        from libcosimpy.CosimEnums import CosimVariableType
        self.man.reset_variables(self.idx[slave], CosimVariableType.REAL, [self.vr[slave][var]])

    def apply(self, slave: str, var: str, value) -> None:
        """An event's override: bool, int or float by the value's type; None ends the override."""
        if value is None:
            self.release_real(slave, var)
        elif isinstance(value, bool):
            self.set_bool(slave, var, value)
        elif isinstance(value, int):
            self.set_int(slave, var, value)
        else:
            self.set_real(slave, var, value)

    def reals(self, slave: str, names: list[str]) -> list[float]:
        return list(self.obs.last_real_values(self.idx[slave], [self.vr[slave][n] for n in names]))

    def bools(self, slave: str, names: list[str]) -> list[bool]:
        return list(self.obs.last_boolean_values(self.idx[slave], [self.vr[slave][n] for n in names]))

    def run(self, sc: Scenario, record: dict[str, list[str]], sample: float = 0.2,
            record_bool: dict[str, list[str]] | None = None) -> dict[str, np.ndarray]:
        """Runs the scenario, sampling `record` (and `record_bool`, as 0/1) every `sample` s."""
        events = sorted([(sc.t_move, "ref", "x_wp", sc.x_wp), (sc.t_move, "ref", "x_tp", sc.t_reach)]
                        + list(sc.events), key=lambda e: e[0])
        record_bool = record_bool or {}
        cols = [f"{s}.{n}" for s, names in list(record.items()) + list(record_bool.items()) for n in names]
        rows: list[list[float]] = []
        t = 0.0
        for k in range(1, round(sc.t_end / sample) + 1):
            while events and events[0][0] <= t + 1e-9:
                _, s, var, val = events.pop(0)
                self.apply(s, var, val)
            if not self.ex.simulate_until(target_time=round(k * sample * NS)):
                raise RuntimeError(f"libcosim stopped at t = {t:.2f} s")
            t = k * sample
            row = [t]
            for s, names in record.items():
                row += self.reals(s, names)
            for s, names in record_bool.items():
                row += [float(b) for b in self.bools(s, names)]
            rows.append(row)
        a = np.array(rows)
        return {"t": a[:, 0], **{c: a[:, i + 1] for i, c in enumerate(cols)}}


IDEAL_SSD = os.path.join(DEMO, "SystemStructure.ssd")


def write_systems() -> None:
    """(Re)writes the two system structures of examples/osp/dp-ship/ from the link lists."""
    write_ssd(IDEAL_SSD, FMUS, CONTROL + IDEAL)
    es = {**FMUS, "ship": os.path.relpath(ES_FMU, DEMO)}
    write_ssd(ELECTRIC_SSD, es, CONTROL + ELECTRIC)


def ideal_system() -> System:
    return System(IDEAL_SSD)


def electric_system(params: dict | None = None, fmu: str | None = None) -> System:
    """The demo with ElectricShip in the loop, ES_PARAMS updated by `params`; `fmu`: another
    ElectricShip.fmu than target/fmu's (a system structure with absolute paths is written
    beside it)."""
    ssd = ELECTRIC_SSD
    if fmu is not None and os.path.abspath(fmu) != ES_FMU:
        ssd = os.path.join(os.path.dirname(os.path.abspath(fmu)), "dp-ship_ElectricShip.ssd")
        write_ssd(ssd, {**{k: os.path.join(DEMO, v) for k, v in FMUS.items()}, "ship": os.path.abspath(fmu)},
                  CONTROL + ELECTRIC)
    if not os.path.isfile(fmu or ES_FMU):
        raise FileNotFoundError(f"{fmu or ES_FMU}: build it first (scripts/build-fmu)")
    s = System(ssd)
    # the preset first (its rule keeps the other values whatever the order, preset.rs)
    for name, v in {**ES_PARAMS, **(params or {})}.items():
        if isinstance(v, bool):
            s.init_bool("ship", name, v)
        elif isinstance(v, int):
            s.init_int("ship", name, v)
        else:
            s.init_real("ship", name, v)
    return s


def tracking(r: dict[str, np.ndarray], t_from: float = 0.0) -> dict[str, float]:
    """Position error of the vessel (OSOM's q) against the reference generator's reference."""
    m = r["t"] >= t_from
    e = np.hypot(r["osom.q[1]"][m] - r["ref.x_ref"][m], r["osom.q[2]"][m] - r["ref.y_ref"][m])
    return {"rms_m": float(np.sqrt(np.mean(e ** 2))), "max_m": float(np.max(e)),
            "north_end_m": float(r["osom.q[1]"][-1]), "east_end_m": float(r["osom.q[2]"][-1])}


def ideal_energy(r: dict[str, np.ndarray], forces: list[str]) -> float:
    """Energy (J) of the ideal-thruster power (momentum theory, see ideal_thrust_power) of the
    recorded thrusts `forces`, by the trapezoid over the recorded samples: an estimate of the
    thrusts OSOM receives (for the ideal run ThMPC's commands), not an FMU figure; ElectricShip's
    electrical energies are its own outputs genset[k].E, ….E_in (integrated inside the FMU)."""
    p = sum(ideal_thrust_power(r[f], a) for f, a in zip(forces, AREA))
    return float(np.trapezoid(p, r["t"]))
