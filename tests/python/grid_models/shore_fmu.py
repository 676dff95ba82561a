"""An external grid model for ElectricShip: a shore connection as an infinite bus with a
programmable voltage dip, a frequency excursion and a loss of supply. Written with pythonfmu,
independently of the ElectricShip crate.

The bus is stiff: its voltage is imposed whatever the ship draws,
    U(t) = 0                for loss_start <= t < loss_start + loss_duration,
    U(t) = U0 − dip_depth   for dip_start <= t < dip_start + dip_duration,   U0 otherwise,
and its frequency is
    f(t) = f_exc            for f_exc_start <= t < f_exc_start + f_exc_duration,  f0 otherwise
(all per unit of the ship's ratings). The ship's load comes in as
its admittance Y = G − jB (S; ElectricShip's ``grid.G``, ``grid.B``), so the power delivered is
P = G (U U_rated)², Q = B (U U_rated)², and the energy ``E`` (J) is integrated exactly: U is
piecewise constant in time and Y is held over each communication step.

The outputs at a communication point t are those of the voltage at t (a dip starting at t
shows at t), so a master that gives U(t_k) to the ship for the step [t_k, t_k + h) imposes the
dip from the first communication point at or after ``dip_start``.
"""

from __future__ import annotations

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class ShoreBus(Fmi2Slave):
    author = "ElectricShip test suite"
    description = "Infinite bus (shore connection) with a programmable voltage dip"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.U0 = 1.0
        self.f0 = 1.0
        self.U_rated = 690.0
        self.dip_depth = 0.0
        self.dip_start = 1.0e9
        self.dip_duration = 0.0
        self.f_exc = 1.0
        self.f_exc_start = 1.0e9
        self.f_exc_duration = 0.0
        self.loss_start = 1.0e9
        self.loss_duration = 0.0
        self.G = 0.0
        self.B = 0.0
        self.time = 0.0
        self.energy = 0.0

        par, inp, out = Fmi2Causality.parameter, Fmi2Causality.input, Fmi2Causality.output
        fixed = Fmi2Variability.fixed
        for name, desc in [
            ("U0", "voltage outside the dip (pu)"),
            ("f0", "frequency (pu)"),
            ("U_rated", "rated line-to-line voltage (V): the base of U_pu"),
            ("dip_depth", "depth of the dip (pu): U = U0 - dip_depth during the dip"),
            ("dip_start", "start of the dip (s)"),
            ("dip_duration", "duration of the dip (s)"),
            ("f_exc", "frequency during the excursion (pu)"),
            ("f_exc_start", "start of the frequency excursion (s)"),
            ("f_exc_duration", "duration of the frequency excursion (s)"),
            ("loss_start", "start of the loss of supply, U = 0 (s)"),
            ("loss_duration", "duration of the loss of supply (s)"),
        ]:
            self.register_variable(Real(name, causality=par, variability=fixed, description=desc))
        self.register_variable(Real("G", causality=inp, description="load conductance (S)"))
        self.register_variable(Real("B", causality=inp, description="load susceptance (S, + inductive)"))
        for name, getter, desc in [
            ("U_pu", lambda: self.voltage(self.time), "bus voltage (pu)"),
            ("f_pu", lambda: self.frequency(self.time), "bus frequency (pu)"),
            ("P", lambda: self.G * (self.voltage(self.time) * self.U_rated) ** 2, "active power delivered (W)"),
            ("Q", lambda: self.B * (self.voltage(self.time) * self.U_rated) ** 2, "reactive power delivered (var)"),
            ("E", lambda: self.energy, "electrical energy delivered since the start (J)"),
        ]:
            self.register_variable(Real(name, causality=out, getter=getter, description=desc))

    @staticmethod
    def within(t, start, duration):
        # times within 1e-9 s of an edge count as at the edge (masters sum their steps)
        eps = 1e-9 * max(1.0, abs(t))
        return start - eps <= t < start + duration - eps

    def voltage(self, t):
        if self.within(t, self.loss_start, self.loss_duration):
            return 0.0
        if self.within(t, self.dip_start, self.dip_duration):
            return self.U0 - self.dip_depth
        return self.U0

    def frequency(self, t):
        return self.f_exc if self.within(t, self.f_exc_start, self.f_exc_duration) else self.f0

    def setup_experiment(self, start_time, stop_time, tolerance):
        self.time = start_time

    def do_step(self, current_time, step_size):
        t0, t1 = current_time, current_time + step_size
        # the voltage changes only at the dip's edges: integrate U² piece by piece
        ends = (self.dip_start, self.dip_start + self.dip_duration, self.loss_start, self.loss_start + self.loss_duration)
        edges = sorted({t0, t1, *(e for e in ends if t0 < e < t1)})
        u2_dt = sum(self.voltage(0.5 * (a + b)) ** 2 * (b - a) for a, b in zip(edges[:-1], edges[1:]))
        self.energy += self.G * self.U_rated ** 2 * u2_dt
        self.time = t1
        return True
