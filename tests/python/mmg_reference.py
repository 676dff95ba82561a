"""An independent reference of the MMG standard method for KVLCC2 (plain numpy, no FMU).

Written from Yasukawa, H., Yoshimura, Y. (2015), "Introduction of MMG standard method for ship
maneuvering predictions", J Mar Sci Technol 20:37-52: the motion equations at midship, the
hull forces in v', r', the propeller with the wake change in maneuvering, the rudder with the
propeller slipstream and flow straightening, and the hull-rudder interaction, with the KVLCC2
coefficients of that paper's tables and the propeller speed held at the self-propulsion rpm.
It shares no code with the FMU (src/model/hydro/mmg.rs): the test compares the FMU, whose screw is
driven by the electrical plant, against this direct integration of the same published model.

Integration: classical RK4 with a fixed step of 0.25 s; the rudder moves at 2.32 deg/s.
"""
from __future__ import annotations

import math

import numpy as np

RHO = 1025.0
L, B, D, VOL, XG = 320.0, 58.0, 20.8, 312_600.0, 11.2
DP, AR, HR = 9.86, 112.5, 15.80
U0 = 15.5 * 1852.0 / 3600.0
RATE = math.radians(2.32)
C = dict(
    mx=0.022, my=0.223, jz=0.011, R0=0.022, Xvv=-0.040, Xvr=0.002, Xrr=0.011, Xvvvv=0.771,
    Yv=-0.315, Yr=0.083, Yvvv=-1.607, Yvvr=0.379, Yvrr=-0.391, Yrrr=0.008,
    Nv=-0.137, Nr=-0.049, Nvvv=-0.030, Nvvr=-0.294, Nvrr=0.055, Nrrr=-0.013,
    k0=0.2931, k1=-0.2753, k2=-0.1385, tP=0.220, wP0=0.40, xP=-0.48, C1=2.0, C2p=1.6, C2m=1.1,
    falpha=2.747, tR=0.387, aH=0.312, xH=-0.464, xR=-0.5, eps=1.09, kappa=0.50, lR=-0.710,
    gp=0.640, gm=0.395,
)
MASS = RHO * VOL
IZG = MASS * (0.25 * L) ** 2
Q = 0.5 * RHO * L * D
MX, MY, JZ = C["mx"] * Q * L, C["my"] * Q * L, C["jz"] * Q * L ** 3


def self_propulsion_rps(u=U0):
    """n with R'_0 (1/2 rho L d u^2) = (1 - t_P) rho n^2 D^4 K_T(J), by bisection."""
    def surplus(n):
        j = (1 - C["wP0"]) * u / (n * DP)
        kt = C["k0"] + C["k1"] * j + C["k2"] * j * j
        return (1 - C["tP"]) * RHO * n * n * DP ** 4 * kt - C["R0"] * Q * u * u
    lo, hi = 0.5, 5.0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if surplus(mid) < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def forces(u, v, r, delta, n):
    uu = math.hypot(u, v)
    vp, rp = v / uu, r * L / uu
    beta = math.atan2(-v, u)
    xh = -C["R0"] + C["Xvv"] * vp ** 2 + C["Xvr"] * vp * rp + C["Xrr"] * rp ** 2 + C["Xvvvv"] * vp ** 4
    yh = (C["Yv"] * vp + C["Yr"] * rp + C["Yvvv"] * vp ** 3 + C["Yvvr"] * vp ** 2 * rp
          + C["Yvrr"] * vp * rp ** 2 + C["Yrrr"] * rp ** 3)
    nh = (C["Nv"] * vp + C["Nr"] * rp + C["Nvvv"] * vp ** 3 + C["Nvvr"] * vp ** 2 * rp
          + C["Nvrr"] * vp * rp ** 2 + C["Nrrr"] * rp ** 3)
    beta_p = beta - C["xP"] * rp
    c2 = C["C2p"] if beta_p > 0 else C["C2m"]
    one_w = (1 - C["wP0"]) * (1 + (1 - math.exp(-C["C1"] * abs(beta_p))) * (c2 - 1))
    j = one_w * u / (n * DP)
    kt = C["k0"] + C["k1"] * j + C["k2"] * j * j
    thrust = RHO * n * n * DP ** 4 * kt
    eta = DP / HR
    u_r = C["eps"] * one_w * u * math.sqrt(
        eta * (1 + C["kappa"] * (math.sqrt(1 + 8 * kt / (math.pi * j * j)) - 1)) ** 2 + (1 - eta))
    beta_r = beta - C["lR"] * rp
    v_r = uu * (C["gp"] if beta_r > 0 else C["gm"]) * beta_r
    alpha_r = delta - math.atan(v_r / u_r)
    fn = 0.5 * RHO * AR * (u_r ** 2 + v_r ** 2) * C["falpha"] * math.sin(alpha_r)
    x = Q * uu ** 2 * xh + (1 - C["tP"]) * thrust - (1 - C["tR"]) * fn * math.sin(delta)
    y = Q * uu ** 2 * yh - (1 + C["aH"]) * fn * math.cos(delta)
    nm = Q * L * uu ** 2 * nh - (C["xR"] + C["aH"] * C["xH"]) * L * fn * math.cos(delta)
    return x, y, nm


def rhs(s, delta, n):
    u, v, r, x, y, psi = s
    fx, fy, fn = forces(u, v, r, delta, n)
    du = (fx + (MASS + MY) * v * r + XG * MASS * r * r) / (MASS + MX)
    a = np.array([[MASS + MY, XG * MASS], [XG * MASS, IZG + XG * XG * MASS + JZ]])
    dv, dr = np.linalg.solve(a, [fy - (MASS + MX) * u * r, fn - XG * MASS * u * r])
    return np.array([du, dv, dr, u * math.cos(psi) - v * math.sin(psi), u * math.sin(psi) + v * math.cos(psi), r])


def run(command, t_end, dt=0.25):
    """Integrates from the straight approach; `command(t, state, delta)` gives the rudder
    set-point. Returns the list of (t, state, delta)."""
    n = self_propulsion_rps()
    s = np.array([U0, 0.0, 0.0, 0.0, 0.0, 0.0])
    delta, t, out = 0.0, 0.0, []
    while t < t_end:
        target = command(t, s, delta)
        delta += max(-RATE * dt, min(RATE * dt, target - delta))
        k1 = rhs(s, delta, n)
        k2 = rhs(s + 0.5 * dt * k1, delta, n)
        k3 = rhs(s + 0.5 * dt * k2, delta, n)
        k4 = rhs(s + dt * k3, delta, n)
        s = s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t += dt
        out.append((t, s.copy(), delta))
        if command(t, s, delta) is None:
            break
    return out


def turning(angle_deg=35.0, side="starboard"):
    sign = 1.0 if side == "starboard" else -1.0
    track = run(lambda t, s, d: None if sign * s[5] > 4 * math.pi + 0.1 else sign * math.radians(angle_deg), 6000.0)
    chg = np.array([sign * s[5] for _, s, _ in track])
    xs = np.array([s[3] for _, s, _ in track])
    ys = np.array([sign * s[4] for _, s, _ in track])
    at = lambda level, arr: float(np.interp(level, chg, arr))  # chg rises monotonically
    steady = [(math.hypot(s[0], s[1]), abs(s[2])) for _, s, _ in track if 3 * math.pi <= sign * s[5] <= 4 * math.pi]
    d_turn = sum(2 * u / r for u, r in steady) / len(steady)
    return {"advance_L": at(math.pi / 2, xs) / L, "transfer_L": at(math.pi / 2, ys) / L,
            "tactical_diameter_L": at(math.pi, ys) / L, "turning_diameter_L": d_turn / L}


def zigzag(angle_deg=10.0, first="starboard"):
    a = math.radians(angle_deg)
    state = {"cmd": (1.0 if first == "starboard" else -1.0) * a, "rev": 0, "peak": 0.0, "peaks": []}

    def command(t, s, delta):
        dev = s[5]
        if state["rev"] > 0:
            state["peak"] = max(state["peak"], -math.copysign(1.0, state["cmd"]) * dev)
        if (state["cmd"] > 0 and dev >= a) or (state["cmd"] < 0 and dev <= -a):
            if state["rev"] > 0:
                state["peaks"].append(state["peak"] - a)
            state.update(cmd=-state["cmd"], rev=state["rev"] + 1, peak=0.0)
        return None if len(state["peaks"]) >= 2 else state["cmd"]

    run(command, 6000.0)
    return {"overshoot1_deg": math.degrees(state["peaks"][0]), "overshoot2_deg": math.degrees(state["peaks"][1])}
