"""A vessel model for ElectricShip's external-hull mode: the paper's hull in three degrees of
freedom, (P29)-(P34) of Yarovenko, Chernikov, Schumylo and Zaritska, "Mathematical model of
transient modes of electric ships' propulsion complexes with thrusters".

Written with pythonfmu (``pythonfmu build -f paper_hull_fmu.py``), ported to plain Python from
docs/model.md §13 and ``src/model/hydro/hull.rs`` (it shares no code with the crate), and integrated
with a fixed-step RK4 inside each communication step. Its parameters are the hull coefficients
the FMU uses (a test reads them from ElectricShip's ``effective.hull.*`` and ``ship.*``); its
inputs are ElectricShip's actuator forces ``actuators.X``, ``actuators.Y``, ``actuators.N``
(body frame, N and N·m about G), held over the step; its outputs the motion that goes back to
ElectricShip's ``vessel.u``, ``vessel.v``, ``vessel.r``, ``vessel.psi``, and the track.

Per unit as the paper writes it (speeds on v0, yaw rate on v0/L, positions on L, forces on
F_b, moment on F_b L/2, relative time T = t v0/L):

    dv̄x/dT = C_λ2 v̄y Ω̄ + N_X (X̄ + x̄_hull)
    dv̄y/dT = −v̄x Ω̄ / C_λ2 + (N_X / C_λ2)(Ȳ + ȳ_hull)
    dΩ̄/dT  = −(N_Ω/N_X) C_λ21 v̄x v̄y + N_Ω (N̄ + n̄_hull)
    dX̄1/dT = v̄x cos ψ − v̄y sin ψ,  dȲ1/dT = v̄x sin ψ + v̄y cos ψ,  dψ/dT = Ω̄

with x̄_hull = −R̄_X, ȳ_hull = −R̄_Y + C_24 Ω̄ v̄x, n̄_hull = M̄_pos − C_65 Ω̄ v̄ − C_66 Ω̄|Ω̄|, the
resistance forms (P32)-(P34) evaluated on |β| (astern: π − |β|) with the symmetries of
docs/model.md §13, and N_X, N_Ω, C_λ2, C_λ21 from the mass data.
"""

from __future__ import annotations

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real

COEFFS = ("C11", "C12", "C13", "C21", "C22", "C23", "C24", "C61", "C62", "C63", "C64", "C65", "C66")
MASSES = ("m", "lambda11", "lambda22", "J_z", "lambda66")


class PaperHull(Fmi2Slave):
    author = "ElectricShip test suite"
    description = "The paper's hull (P29)-(P34) in 3 DOF, forces in, motion out (RK4)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.L, self.v0, self.F_b = 65.1, 6.6878, 290.0e3
        for name in COEFFS:
            setattr(self, name, 0.0)
        for name in MASSES:
            setattr(self, name, 1.0)
        self.u0 = 0.0
        self.h_max = 0.01
        self.X = self.Y = self.N = 0.0
        self.u = self.v = self.r = self.psi = self.x = self.y = 0.0
        self.s = [0.0] * 6
        par = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        for name, desc in (("L", "length L (m)"), ("v0", "speed base v0 (m/s)"), ("F_b", "force base F_b (N)"),
                           ("u0", "surge speed at the start (m/s)"), ("h_max", "largest RK4 step (s)")):
            self.register_variable(Real(name, description=desc, **par))
        for name in COEFFS + MASSES:
            self.register_variable(Real(name, description=f"hull.{name}", **par))
        for name in ("X", "Y", "N"):
            self.register_variable(Real(name, causality=Fmi2Causality.input, description=f"actuators.{name}"))
        for name in ("u", "v", "r", "psi", "x", "y"):
            self.register_variable(Real(name, causality=Fmi2Causality.output, description=f"ship.{name}"))

    # ------------------------------------------------------------------ the equations

    def criteria(self):
        m, l11, l22, jz, l66 = (getattr(self, k) for k in MASSES)
        v02 = self.v0 ** 2
        n_x = self.L * self.F_b / ((m + l11) * v02)
        n_om = self.L ** 3 * self.F_b / (2.0 * (jz + l66) * v02)
        return n_x, n_om, (m + l22) / (m + l11), 2.0 * (l22 - l11) / (m + l11)

    def resistance(self, vx, vy, om):
        v2 = vx * vx + vy * vy
        v = math.sqrt(v2)
        beta = math.atan2(vy, vx)
        a = abs(beta)
        side = -1.0 if beta < 0.0 else 1.0
        bf, ahead = (a, 1.0) if a <= math.pi / 2 else (math.pi - a, -1.0)
        rx_form = self.C11 * math.cos(1.5 * bf) - self.C12 * math.sin(1.5 * bf) ** 4 + self.C13 * (2 * bf / math.pi) ** 3
        ry_form = (self.C21 * math.sin(2 * bf) * math.cos(bf) + self.C22 * math.sin(bf) ** 2
                   + self.C23 * math.sin(2 * bf) ** 4)
        s2 = math.sin(2 * bf)
        m_form = self.C61 * s2 + self.C62 * math.sin(bf) + self.C63 * s2 ** 3 + self.C64 * s2 ** 4
        rx, ry, m_pos = ahead * rx_form * v2, side * ry_form * v2, side * ahead * m_form * v2
        return -rx, -ry + self.C24 * om * vx, m_pos - self.C65 * om * v - self.C66 * om * abs(om)

    def rhs(self, s, f):
        vx, vy, om, _, _, psi = s
        n_x, n_om, c2, c21 = self.criteria()
        hx, hy, hn = self.resistance(vx, vy, om)
        fx, fy, fn = f[0] + hx, f[1] + hy, f[2] + hn
        c, sn = math.cos(psi), math.sin(psi)
        return [c2 * vy * om + n_x * fx, -vx * om / c2 + n_x / c2 * fy,
                -(n_om / n_x) * c21 * vx * vy + n_om * fn, vx * c - vy * sn, vx * sn + vy * c, om]

    # ------------------------------------------------------------------ the FMI side

    def publish(self):
        vx, vy, om, x1, y1, psi = self.s
        self.u, self.v, self.r = vx * self.v0, vy * self.v0, om * self.v0 / self.L
        self.psi, self.x, self.y = psi, x1 * self.L, y1 * self.L

    def exit_initialization_mode(self):
        self.s = [self.u0 / self.v0, 0.0, 0.0, 0.0, 0.0, 0.0]
        self.publish()

    def do_step(self, current_time, step_size):
        f = (self.X / self.F_b, self.Y / self.F_b, self.N / (self.F_b * self.L / 2.0))
        n = max(1, math.ceil(step_size / self.h_max - 1e-9))
        dT = step_size / n * self.v0 / self.L
        s = self.s
        for _ in range(n):
            k1 = self.rhs(s, f)
            k2 = self.rhs([a + 0.5 * dT * b for a, b in zip(s, k1)], f)
            k3 = self.rhs([a + 0.5 * dT * b for a, b in zip(s, k2)], f)
            k4 = self.rhs([a + dT * b for a, b in zip(s, k3)], f)
            s = [a + dT / 6.0 * (b1 + 2 * b2 + 2 * b3 + b4) for a, b1, b2, b3, b4 in zip(s, k1, k2, k3, k4)]
        self.s = s
        self.publish()
        return True
