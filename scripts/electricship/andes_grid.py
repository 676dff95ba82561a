"""ANDES as ElectricShip's external grid: the ship's plant as a power-system model, coupled to
the FMU (`grid.external = true`) by a master loop at a fixed communication step h.

The ANDES system (docs/andes.md §1), in the example vessel's ratings (docs/parameters.md, genset.*):
  bus 1, bus 2   generator terminals, 690 V, each joined to the main switchboard by a cable
                 (r = 0.001, x = 0.01 pu on the machine base);
  bus 3 (MSB)    main switchboard: the hotel load (PQ, 300 kW + 225 kvar, constant impedance) and
                 the ship's load (PQ, constant impedance, its admittance set from the FMU's
                 grid.G, grid.B at every communication point);
  GENROU ×2      2250 kVA, H = 1.8 s, X_d = 2.0, X'_d = 0.25, T'_d0 = 4.0 s (as genset.*);
  TGOV1 ×2       governor, droop R = 0.05, valve limit 1.1 × the engine's 1950 kW;
  SEXS ×2        exciter: K = 50, T_E = 0.1 s, lead-lag T_A/T_B = 0.1/1 s, E_fd 0 … 5 pu.
The system base is one machine's rating, 2.25 MVA, 690 V, 50 Hz.

Exchange at each communication point t_k (docs/grid-coupling.md §5, the ordered one):
  1. f_k = the online machines' mean speed (ANDES states) -> grid.f_pu;
  2. the ship's admittance Y_k (grid.G, grid.B; = (grid.P - j grid.Q)/U^2) -> the ship PQ's
     R_eq, X_eq, and ANDES's algebraic equations are solved again at t_k (states held);
  3. U_k = the switchboard voltage -> grid.U_pu, and what the online machines can give the
     ship (their engines' rating less the hotel load) -> grid.P_available (the ship's PMS
     limits its propulsion to it, docs/andes.md §3);
  4. both advance by h (ANDES: implicit trapezoid, one fixed step).
"""
from __future__ import annotations

import contextlib
import io
import math
import tempfile
from dataclasses import dataclass, field

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import numpy as np

S_GEN = 2.25e6  # genset.S_rated (VA): also the ANDES system base
U_RATED = 690.0  # genset.U_rated (V, line to line)
F_RATED = 50.0  # genset.f_rated (Hz)
P_ENGINE = 1.95e6  # genset.P_rated (W): the engine's rating
P_HOTEL, Q_HOTEL = 300.0e3, 225.0e3  # plant.P_hotel, plant.Q_hotel at 1 pu (W, var)
MSB = 3  # ANDES bus idx of the main switchboard
Z_BASE = U_RATED ** 2 / S_GEN  # ohm: per unit of ANDES's admittance = 1/Z_BASE siemens


def _andes():
    import andes

    # no log file: ANDES's default writes one into a new <tmp>/andes-* folder per call (up to
    # 7 MB for the maneuver), left behind; a log_path of its own, else it makes that folder anyway
    andes.config_logger(stream_level=40, file=False, log_path=tempfile.gettempdir())
    return andes


def _add_machine(ss, k: int) -> None:
    """Generator set k (1-based): terminal bus, cable, static generator, GENROU, TGOV1, SEXS."""
    ss.add("Bus", dict(idx=k, name=f"G{k}", Vn=U_RATED / 1e3, v0=1.0, a0=0.0))
    ss.add("Line", dict(idx=f"L{k}", bus1=k, bus2=MSB, r=0.001, x=0.01, Sn=S_GEN / 1e6,
                        Vn1=U_RATED / 1e3, Vn2=U_RATED / 1e3, fn=F_RATED))
    static = dict(idx=f"S{k}", bus=k, Sn=S_GEN / 1e6, Vn=U_RATED / 1e3, v0=1.0, p0=P_HOTEL / 2 / S_GEN,
                  pmax=2.0, pmin=0.0, qmax=2.0, qmin=-2.0)
    ss.add("Slack" if k == 1 else "PV", static)
    ss.add("GENROU", dict(idx=f"GEN{k}", bus=k, gen=f"S{k}", Sn=S_GEN / 1e6, Vn=U_RATED / 1e3, fn=F_RATED,
                          M=2 * 1.8, D=0.0, ra=0.0, xl=0.1, xd=2.0, xq=1.0, xd1=0.25, xq1=0.5,
                          xd2=0.18, xq2=0.18, Td10=4.0, Tq10=0.5, Td20=0.03, Tq20=0.05))
    ss.add("TGOV1", dict(idx=f"TG{k}", syn=f"GEN{k}", R=0.05, VMAX=1.1 * P_ENGINE / S_GEN, VMIN=0.0,
                         T1=0.05, T2=0.0, T3=0.5, Dt=0.0, wref0=1.0))
    ss.add("SEXS", dict(idx=f"EX{k}", syn=f"GEN{k}", TATB=0.1, TB=1.0, K=50.0, TE=0.1, EMIN=0.0, EMAX=5.0))


@dataclass
class AndesPlant:
    """The ship's plant in ANDES, advanced by fixed steps of h (s) from a master loop.

    `trip_at`: time (s) at which generator 2's breaker opens (an ANDES Toggle), or None."""

    h: float
    trip_at: float | None = None
    t: float = 0.0
    ss: object = field(default=None, repr=False)

    def __post_init__(self):
        andes = _andes()
        ss = andes.System()
        ss.config.mva, ss.config.freq = S_GEN / 1e6, F_RATED
        for key, val in dict(p2p=0.0, p2i=0.0, p2z=1.0, q2q=0.0, q2i=0.0, q2z=1.0).items():
            setattr(ss.PQ.config, key, val)  # both loads: constant impedance in the dynamics
        ss.add("Bus", dict(idx=MSB, name="MSB", Vn=U_RATED / 1e3, v0=1.0, a0=0.0))
        for k in (1, 2):
            _add_machine(ss, k)
        ss.add("PQ", dict(idx="HOTEL", bus=MSB, Vn=U_RATED / 1e3, p0=P_HOTEL / S_GEN, q0=Q_HOTEL / S_GEN))
        ss.add("PQ", dict(idx="SHIP", bus=MSB, Vn=U_RATED / 1e3, p0=0.0, q0=0.0))
        if self.trip_at is not None:
            ss.add("Toggle", dict(idx="TRIP2", model="GENROU", dev="GEN2", t=float(self.trip_at)))
        with contextlib.redirect_stdout(io.StringIO()):
            ss.setup()
            if not ss.PFlow.run():
                raise RuntimeError("ANDES power flow of the ship's plant did not converge")
            cfg = ss.TDS.config
            cfg.tstep, cfg.tf, cfg.fixt, cfg.shrinkt, cfg.criteria, cfg.no_tqdm = self.h, 0.0, 1, 0, 0, 1
            ss.TDS.init()
        ss.files.no_output = True
        self.ss = ss
        self._ship = ss.PQ.idx.v.index("SHIP")
        self._hotel = ss.PQ.idx.v.index("HOTEL")
        self._msb = ss.Bus.idx.v.index(MSB)

    # ---- signals -------------------------------------------------------------------------
    def online(self) -> np.ndarray:
        """1 for a machine on the bus, 0 for a tripped one."""
        return np.asarray(self.ss.GENROU.u.v, float)

    def frequency_pu(self) -> float:
        """The online machines' mean shaft speed, per unit of 50 Hz (the bus frequency)."""
        u = self.online()
        return float(np.sum(u * self.ss.GENROU.omega.v) / max(np.sum(u), 1.0))

    def voltage_pu(self) -> float:
        """Main switchboard voltage, per unit of 690 V."""
        return float(self.ss.Bus.v.v[self._msb])

    def available_power_w(self) -> float:
        """What the machines on the bus can give the ship's load (W), as their PMS knows it:
        the engines' rating less the power of the grid's other load (the hotel load)."""
        v2 = self.voltage_pu() ** 2
        hotel = self.ss.PQ.Req.v[self._hotel] * v2 * S_GEN
        return float(max(np.sum(self.online()) * P_ENGINE - hotel, 0.0))

    def ship_power(self) -> tuple[float, float]:
        """(P W, Q var) delivered to the ship's load at the present voltage."""
        v2 = self.voltage_pu() ** 2
        pq = self.ss.PQ
        return float(pq.Req.v[self._ship] * v2 * S_GEN), float(pq.Xeq.v[self._ship] * v2 * S_GEN)

    def machine_power_w(self) -> float:
        """Electrical active power of all machines (W)."""
        return float(np.sum(self.online() * self.ss.GENROU.Pe.v) * S_GEN)

    # ---- exchange ------------------------------------------------------------------------
    def set_ship_admittance(self, g_s: float, b_s: float) -> None:
        """The ship's load Y = G - jB (S, per phase of the star; + B inductive) on the MSB, and
        the algebraic equations solved again at the present time with the states held."""
        pq = self.ss.PQ
        pq.Req.v[self._ship] = g_s * Z_BASE
        pq.Xeq.v[self._ship] = b_s * Z_BASE
        self._solve_algebraic()

    def _solve_algebraic(self, tol: float = 1e-10, max_iter: int = 20) -> None:
        ss, dae = self.ss, self.ss.dae
        models = ss.exist.pflow_tds
        for _ in range(max_iter):
            ss.TDS.fg_update(models)
            if np.max(np.abs(dae.g)) < tol:
                return
            ss.j_update(models=models)
            gy = np.zeros((dae.m, dae.m))
            for i, j, v in zip(dae.gy.I, dae.gy.J, dae.gy.V):
                gy[i, j] += v
            dae.y[:] = dae.y - np.linalg.solve(gy, dae.g)
            ss.vars_to_models()
        raise RuntimeError(f"ANDES: the algebraic equations did not converge at t = {self.t} s")

    def step(self) -> None:
        """One fixed step of h."""
        self.ss.TDS.config.tf = self.t + self.h
        with contextlib.redirect_stdout(io.StringIO()):
            self.ss.TDS.run()
        if self.ss.TDS.busted or not math.isclose(float(self.ss.dae.t), self.t + self.h, abs_tol=1e-9):
            raise RuntimeError(f"ANDES: the step from t = {self.t} s failed: {self.ss.TDS.err_msg}")
        self.t += self.h
