"""An external grid model for ElectricShip: n identical diesel generator sets on one bus.

Written with pythonfmu (``pythonfmu build -f genset_fmu.py``), independently of the
ElectricShip crate, from its specification (docs/model.md §8) and the equations of
``src/model/electrical/genset.rs``, with the same default parameters (the example vessel "Arcticaborg":
2 × 1950 kW Wärtsilä 6L26 at 1000 rpm, 2 × 2250 kVA 690 V 50 Hz generators). The two share no
code: this file is plain Python (``math`` only), integrated with a fixed-step RK4.

Per set (identical sets share the load equally, so they are integrated as one aggregate):

* shaft (P22)  dω/dt = (M_D − M_G) · M_D0 / (J ω_0),  M_D = ξ on [0, ξ_max] (P23);
  a stalled engine does not turn backwards;
* isodromic governor: T_sp dξ/dt = (ω_set − ω) − K_fb (ξ − ξ_ref) − y_is, |dξ/dt| ≤ rack rate,
  held at 0 while ξ sits on a limit and pushes outward; T_is dy_is/dt = K_is T_is dξ/dt − y_is;
* one-axis generator: T'_d0 dE'_q/dt = E_fd − E'_q − (X_d − X'_d) I_d;
* AVR (PI): v = K_A (U_set − U) + x_avr, u_r = v limited to [E_fd_min, E_fd_max],
  dx_avr/dt = (K_A (U_set − U) + u_r − v)/T_I (back-calculation anti-windup, tracking time
  T_I); exciter T_A dE_fd/dt = u_r − E_fd
  (AVR_PI = false: proportional, u_r = K_A (U_set − U));
* network in closed form: I = Y E'_q / (1 + j X'_d Y) on the q axis, I_q = Re I,
  I_d = −Im I, U_q = E'_q − X'_d I_d, U_d = X'_d I_q, U = |U_d + jU_q| (P24),
  P = E'_q I_q (per unit of S), M_G = P S / (P_D max(ω, 0.05));
* bus frequency f = ω (per unit: the machine is modelled at rated frequency).

**Coupling signal: the load admittance, not P and Q.** The inputs are ElectricShip's
``grid.G`` and ``grid.B`` (S): the ship's whole load as an admittance Y = G − jB at the
line-to-line voltage. Why (one communication step h of delay either way):

* ElectricShip's loads *are* admittances (converters, soft-started motors, hotel load: each
  is a current proportional to the voltage at the state of the moment), and ElectricShip's own
  bus is solved with the admittance in closed form. With Y held over a step the generator
  here sees the same load law as inside ElectricShip: when its voltage sags under the load,
  the power drawn sags as U² within the step, as it does in the real plant and in the internal
  model. Only the slow change of Y itself (motor speeds, converter ramps, soft starters) is
  delayed, by the zero-order hold.
* With P and Q held instead, the set would see a constant-power load during the step: the
  voltage–power feedback that stabilises a bus (a constant-power load has a negative
  incremental resistance) would be cut and replaced by a delayed one, the error would be
  proportional to dU/dt rather than to dY/dt, and the bus would have to be solved by
  iteration. A master that has only P and Q can rebuild the admittance exactly,
  Y = (P − jQ) / U², with U the voltage at which the ship drew them (the one it was given).
* Y does not depend on the bus voltage (ElectricShip's only exception: below ``grid.U_min``
  the drives drop off), and this model's frequency is a state (the sets' speed), so a master
  can close the algebraic loop at each communication point without iteration: give f from
  here to ElectricShip (its thruster motors' admittance depends on it), give ElectricShip's Y
  to this model, give U from here (it depends on Y: direct feedthrough) to ElectricShip, then
  step both (docs/grid-coupling.md §5).

Outputs (totals for all sets): ``U_pu``, ``f_pu``, ``P`` (W), ``Q`` (var, + inductive, delivered),
``E`` (J, the electrical energy delivered since the start, integrated with the states),
``omega_pu``, ``rack_pu``, ``E_fd_pu``, ``I_pu`` (per set). At ``exit_initialization_mode`` the
sets start in the exact steady state of the load given then (like ElectricShip's own sets).
"""

from __future__ import annotations

import math

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real
from pythonfmu.enums import Fmi2Status

OMEGA_FLOOR = 0.05


class GensetBus(Fmi2Slave):
    author = "ElectricShip test suite"
    description = "n identical diesel generator sets (governor, one-axis generator, PI AVR) on one bus"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        # ---- parameters (defaults: src/model/electrical/genset.rs, Params::default) ----
        self.n_sets = 2
        self.P_rated = 1950.0e3  # engine rated power P_D (W)
        self.n_rated_rpm = 1000.0
        self.S_rated = 2250.0e3  # generator kVA (VA)
        self.U_rated = 690.0  # V, line to line
        self.f_rated = 50.0  # Hz
        w0 = self.n_rated_rpm * math.pi / 30.0
        self.J = 2.0 * 1.8 * self.S_rated / (w0 * w0)  # H = 1.8 s on the kVA base (kg m^2)
        self.T_sp = 0.05
        self.K_fb = 0.0
        self.xi_ref = 0.0
        self.K_is = 0.10
        self.T_is = 2.0
        self.xi_max = 1.1
        self.rack_rate = 5.0  # 1/s
        self.X_d = 2.0
        self.X_dp = 0.25
        self.T_d0p = 4.0
        self.T_A = 0.1
        self.K_A = 25.0
        self.AVR_PI = True
        self.T_I = 1.0
        self.E_fd_min = 0.0
        self.E_fd_max = 5.0
        self.omega_set = 1.0
        self.U_set = 1.0
        self.h_int = 0.002  # RK4 step (s); communication steps are cut into equal pieces <= h_int
        # ---- inputs: the load admittance Y = G - jB (S) ----
        self.G = 0.0
        self.B = 0.0
        # ---- state: omega, xi, y_is, eq_p, e_fd, x_avr, energy (J) ----
        self.x = [1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0]

        par, inp, out = Fmi2Causality.parameter, Fmi2Causality.input, Fmi2Causality.output
        fixed = Fmi2Variability.fixed
        self.register_variable(Integer("n_sets", causality=par, variability=fixed, description="sets on the bus"))
        for name, desc in [
            ("P_rated", "engine rated power P_D (W)"),
            ("n_rated_rpm", "rated engine speed (rpm)"),
            ("S_rated", "generator rated apparent power (VA)"),
            ("U_rated", "rated line-to-line voltage (V): the base of U_pu"),
            ("f_rated", "rated frequency (Hz)"),
            ("J", "inertia of one set on the engine shaft (kg m2)"),
            ("T_sp", "governor servo time constant (s)"),
            ("K_fb", "governor rigid feedback (droop) gain"),
            ("xi_ref", "rack at which the droop line passes through omega_set"),
            ("K_is", "isodromic feedback gain"),
            ("T_is", "isodromic time constant (s)"),
            ("xi_max", "rack limit (per unit of rated engine torque)"),
            ("rack_rate", "rack rate limit (1/s)"),
            ("X_d", "synchronous reactance (pu)"),
            ("X_dp", "transient reactance (pu)"),
            ("T_d0p", "open-circuit transient time constant (s)"),
            ("T_A", "exciter time constant (s)"),
            ("K_A", "AVR gain"),
            ("T_I", "AVR integral time (s)"),
            ("E_fd_min", "field voltage ceiling, low (pu)"),
            ("E_fd_max", "field voltage ceiling, high (pu)"),
            ("omega_set", "governor speed set-point (pu)"),
            ("U_set", "AVR voltage set-point (pu)"),
            ("h_int", "largest RK4 step inside a communication step (s)"),
        ]:
            self.register_variable(Real(name, causality=par, variability=fixed, description=desc))
        self.register_variable(Boolean("AVR_PI", causality=par, variability=fixed, description="PI (true) or P AVR"))
        self.register_variable(Real("G", causality=inp, description="load conductance (S): P = G U^2 (ElectricShip grid.G)"))
        self.register_variable(Real("B", causality=inp, description="load susceptance (S, + inductive): Q = B U^2 (ElectricShip grid.B)"))
        outputs = [
            ("U_pu", lambda: self._bus()[0], "bus voltage, per unit of U_rated"),
            ("f_pu", lambda: self.x[0], "bus frequency, per unit of f_rated"),
            ("P", lambda: self._bus()[1], "active power delivered by all sets (W)"),
            ("Q", lambda: self._bus()[2], "reactive power delivered by all sets (var, + to an inductive load)"),
            ("I_pu", lambda: self._bus()[3], "stator current of one set, per unit of rated"),
            ("E", lambda: self.x[6], "electrical energy delivered since the start (J)"),
            ("omega_pu", lambda: self.x[0], "shaft speed (pu)"),
            ("rack_pu", lambda: self.x[1], "fuel rack (pu of rated torque)"),
            ("E_fd_pu", lambda: self.x[4], "field voltage (pu)"),
        ]
        for name, getter, desc in outputs:
            self.register_variable(Real(name, causality=out, getter=getter, description=desc))

    # ------------------------------------------------------------------ model

    def _y_set(self):
        """Per-set load admittance, per unit on S_rated and U_rated (Y = g - j b)."""
        k = self.U_rated ** 2 / (self.n_sets * self.S_rated)
        return self.G * k, self.B * k

    def _network(self, eq_p, g, b):
        """Closed-form bus of one set: (U, U_d, U_q, I_d, I_q) per unit."""
        # den = 1 + j X'_d (g - j b) = (1 + X'_d b) + j X'_d g
        dr, di = 1.0 + self.X_dp * b, self.X_dp * g
        d2 = dr * dr + di * di
        if d2 < 1e-18:
            dr, di, d2 = 1e-9, 0.0, 1e-18
        # I = (g - j b) eq_p / (dr + j di)
        nr, ni = g * eq_p, -b * eq_p
        ir = (nr * dr + ni * di) / d2
        ii = (ni * dr - nr * di) / d2
        i_q, i_d = ir, -ii
        u_q = eq_p - self.X_dp * i_d
        u_d = self.X_dp * i_q
        return math.hypot(u_d, u_q), u_d, u_q, i_d, i_q

    def _bus(self):
        """(U_pu, P total (W), Q total (var), I per set (pu)) at the present state and inputs."""
        g, b = self._y_set()
        u, u_d, u_q, i_d, i_q = self._network(self.x[3], g, b)
        p = u_d * i_d + u_q * i_q
        q = u_q * i_d - u_d * i_q
        n_s = self.n_sets * self.S_rated
        return u, p * n_s, q * n_s, math.hypot(i_d, i_q)

    def _rhs(self, x, g, b):
        omega, xi, y_is, eq_p, e_fd, x_avr, _ = x
        u, u_d, u_q, i_d, i_q = self._network(eq_p, g, b)
        p_g = u_d * i_d + u_q * i_q
        w0 = self.n_rated_rpm * math.pi / 30.0
        m_d0 = self.P_rated / w0
        m_g = p_g * self.S_rated / (self.P_rated * max(omega, OMEGA_FLOOR))
        m_d = min(max(xi, 0.0), self.xi_max)
        d_omega = (m_d - m_g) * m_d0 / (self.J * w0)
        if omega <= 0.0 and d_omega < 0.0:
            d_omega = 0.0
        servo = ((self.omega_set - omega) - self.K_fb * (xi - self.xi_ref) - y_is) / self.T_sp
        d_xi = min(max(servo, -self.rack_rate), self.rack_rate)
        if xi >= self.xi_max:
            d_xi = min(d_xi, 0.0)
        if xi <= 0.0:
            d_xi = max(d_xi, 0.0)
        d_y = self.K_is * d_xi - y_is / self.T_is
        d_eq = (e_fd - eq_p - (self.X_d - self.X_dp) * i_d) / self.T_d0p
        err = self.U_set - u
        if self.AVR_PI:
            v = self.K_A * err + x_avr
            u_r = min(max(v, self.E_fd_min), self.E_fd_max)
            d_int = (self.K_A * err + (u_r - v)) / self.T_I
        else:
            u_r, d_int = min(max(self.K_A * err, self.E_fd_min), self.E_fd_max), 0.0
        d_efd = (u_r - e_fd) / self.T_A
        return [d_omega, d_xi, d_y, d_eq, d_efd, d_int, p_g * self.n_sets * self.S_rated]

    def _steady_state(self):
        """The exact equilibrium for the present load (PI AVR: U = U_set; isochronous or droop)."""
        g, b = self._y_set()
        dr, di = 1.0 + self.X_dp * b, self.X_dp * g
        den = math.hypot(dr, di)
        d2 = den * den
        # current per unit E'_q: (g - j b)/(dr + j di)
        c_q = (g * dr - b * di) / d2
        c_d = -((-b) * dr - g * di) / d2
        if self.AVR_PI:
            eq_p = self.U_set * den
        else:
            eq_p = self.K_A * self.U_set / (1.0 + (self.X_d - self.X_dp) * c_d + self.K_A / den)
        e_fd = eq_p + (self.X_d - self.X_dp) * c_d * eq_p
        c = eq_p * eq_p * c_q * self.S_rated / self.P_rated
        if self.K_fb == 0.0:
            omega = self.omega_set
        else:
            a = self.omega_set + self.K_fb * self.xi_ref
            omega = 0.5 * (a + math.sqrt(a * a - 4.0 * self.K_fb * c))
        return [omega, c / omega, 0.0, eq_p, e_fd, e_fd if self.AVR_PI else 0.0, 0.0]

    # ------------------------------------------------------------------ FMI

    def exit_initialization_mode(self):
        if not (math.isfinite(self.G) and math.isfinite(self.B)):
            self.log(f"load admittance G = {self.G}, B = {self.B} S is not finite", Fmi2Status.error)
            return
        self.x = self._steady_state()

    def do_step(self, current_time, step_size):
        if not (math.isfinite(self.G) and math.isfinite(self.B)):
            self.log(f"t = {current_time} s: load admittance G = {self.G}, B = {self.B} S is not finite",
                     Fmi2Status.error)
            return False
        g, b = self._y_set()
        n = max(1, math.ceil(step_size / self.h_int - 1e-9))
        h = step_size / n
        x = self.x
        for _ in range(n):
            k1 = self._rhs(x, g, b)
            k2 = self._rhs([xi + 0.5 * h * ki for xi, ki in zip(x, k1)], g, b)
            k3 = self._rhs([xi + 0.5 * h * ki for xi, ki in zip(x, k2)], g, b)
            k4 = self._rhs([xi + h * ki for xi, ki in zip(x, k3)], g, b)
            x = [xi + h / 6.0 * (a + 2.0 * bb + 2.0 * c + d) for xi, a, bb, c, d in zip(x, k1, k2, k3, k4)]
        self.x = x
        return True
