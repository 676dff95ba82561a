"""Output-error least squares through the FMU (scripts/identify): the weighted residuals of
recorded maneuvers against their replay, Levenberg-Marquardt with forward-difference
sensitivities (one FMU run per free coefficient per iteration, spread over worker processes
that each hold one FMU instance), and the statistics at the optimum.

Residual of channel c at sample k of record m: (simulated - measured) / sigma_c. Cost: half the
sum of their squares. Confidence intervals: covariance s^2 (J^T J)^-1 from the Jacobian J at
the optimum and the residual variance s^2 = SSR / (N - p), 95 % as 1.96 standard deviations
(N - p is in the thousands). They assume white residuals: with model error, or noise correlated
in time, the residuals are correlated and the intervals are too narrow (docs/mmg.md section 8).
"""
from __future__ import annotations

import math
import multiprocessing as mp

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import numpy as np

from electricship import identify_model as im

# Default standard deviations of the channels (SI): a DGPS position, gyro heading and rate, a
# speed log; the synthetic trials' noise (identify_model.NOISE) is the same.
SIGMA = {"ship.u": 0.02, "ship.v": 0.02, "ship.speed": 0.02, "ship.psi": math.radians(0.1),
         "ship.r": math.radians(0.01), "ship.x": 1.0, "ship.y": 1.0}

_W: dict = {}  # the worker process's runner and records


def _init(fmu: str, base: dict, records: list, names: list, fixed: dict) -> None:
    _W.update(runner=im.Runner(fmu, base, f"identify{mp.current_process().pid}"), records=records, names=names,
              fixed=fixed)


def _values(theta) -> dict:
    v = dict(_W["fixed"])
    v.update(dict(zip(_W["names"], (float(x) for x in theta))))
    return v


def _simulate(theta):
    """Every record replayed at theta, in the FMU's frame (None if the FMU refused)."""
    try:
        return [_W["runner"].simulate_raw(rec, _values(theta)) for rec in _W["records"]]
    except im.SimulationError:
        return None


class Problem:
    """The records, the free coefficients and the fixed ones; runs the FMU in `jobs` worker
    processes (1: in this process). Besides the coefficients theta, the start pose of every
    record (heading, x, y of its first sample, where measured) is estimated with them: the
    first sample is as noisy as any other, and a track rotated by its heading's error would
    bias the coefficients. The poses cost no FMU run (the track is moved after the run)."""

    def __init__(self, fmu: str, base: dict, records: list, names: list, fixed: dict, channels: dict, jobs: int = 2):
        self.records, self.names, self.channels = records, names, channels
        args = (fmu, base, records, names, fixed)
        self.jobs = max(1, jobs)
        self.pool = mp.get_context("fork").Pool(self.jobs, _init, args) if self.jobs > 1 else None
        if self.pool is None:
            _init(*args)
        self.runs = 0
        # the pose entries estimated per record: (record index, 0 psi / 1 x / 2 y)
        self.pose_index = []
        for i, rec in enumerate(records):
            m = channels[rec.name]
            if "ship.psi" in m or ("ship.x" in m and "ship.y" in m):
                self.pose_index.append((i, 0))
            self.pose_index += [(i, k) for k, c in ((1, "ship.x"), (2, "ship.y")) if c in m]
        self.pose0 = np.array([im.start_pose(records[i])[k] for i, k in self.pose_index])
        self.pose_scale = np.array([[SIGMA["ship.psi"], 1.0, 1.0][k] for _, k in self.pose_index])

    def simulate(self, thetas: list) -> list:
        self.runs += len(thetas) * len(self.records)
        if self.pool is None:
            return [_simulate(t) for t in thetas]
        return self.pool.map(_simulate, thetas, chunksize=1)

    def poses(self, pose: np.ndarray) -> list:
        out = [im.start_pose(r) for r in self.records]
        for (i, k), v in zip(self.pose_index, pose):
            out[i][k] = v
        return out

    def tracks(self, sims: list, pose: np.ndarray) -> list:
        return [im.to_record_frame(r, s, p) for r, s, p in zip(self.records, sims, self.poses(pose))]

    def residual(self, sims: list, pose: np.ndarray) -> np.ndarray:
        parts = []
        for rec, tr in zip(self.records, self.tracks(sims, pose)):
            for c, sd in self.channels[rec.name].items():
                parts.append((tr[c] - rec.measured[c]) / sd)
        return np.concatenate(parts)

    def close(self) -> None:
        if self.pool is not None:
            self.pool.close()
            self.pool.join()


def jacobian(prob: Problem, theta: np.ndarray, pose: np.ndarray, sims: list, r0: np.ndarray, h: np.ndarray) -> np.ndarray:
    """Forward differences: one run per free coefficient (in parallel); the poses' columns from
    the moved track (no run)."""
    runs = prob.simulate([theta + np.eye(len(theta))[j] * h[j] for j in range(len(theta))])
    cols = []
    for j, sj in enumerate(runs):
        if sj is None:
            raise im.SimulationError(f"the FMU refused the run with {prob.names[j]} = {theta[j] + h[j]:g}")
        cols.append((prob.residual(sj, pose) - r0) / h[j])
    hp = 1e-3 * prob.pose_scale
    for j in range(len(pose)):
        cols.append((prob.residual(sims, pose + np.eye(len(pose))[j] * hp[j]) - r0) / hp[j])
    return np.column_stack(cols)


def levenberg_marquardt(prob: Problem, theta0: np.ndarray, *, rel_step: float = 1e-3, max_iter: int = 30,
                        tol: float = 1e-6, log=None) -> dict:
    """Minimizes half the sum of squared residuals over the coefficients (from theta0, scaled by
    |theta0| with a floor of 0.01) and the start poses (from the first samples)."""
    p = len(theta0)
    scale = np.concatenate([np.maximum(np.abs(theta0), 0.01), prob.pose_scale])
    h = rel_step * scale[:p]
    theta, pose = np.array(theta0, float), prob.pose0.copy()
    sims = prob.simulate([theta])[0]
    if sims is None:
        raise im.SimulationError("the FMU refused the start values")
    r = prob.residual(sims, pose)
    cost = 0.5 * float(r @ r)
    history = [cost]
    lam, it = 1e-3, 0
    for it in range(1, max_iter + 1):
        jq = jacobian(prob, theta, pose, sims, r, h) * scale  # d r / d q, q = z / scale
        dead = [prob.names[j] for j in range(p) if not np.any(jq[:, j])]
        if dead:
            raise im.SimulationError(f"--free {dead[0]}: changing it changes no simulated sample (is it a "
                                     "coefficient of the hull in use, hull.model?)")
        a, g = jq.T @ jq, jq.T @ r
        accepted = False
        for _ in range(12):
            dz = np.linalg.solve(a + lam * np.diag(np.diag(a)), -g) * scale
            cand_t, cand_p = theta + dz[:p], pose + dz[p:]
            cs = prob.simulate([cand_t])[0]
            if cs is not None:
                rc = prob.residual(cs, cand_p)
                if 0.5 * float(rc @ rc) < cost:
                    accepted = True
                    break
            lam *= 4.0
        if not accepted:
            break
        new = 0.5 * float(rc @ rc)
        drop = (cost - new) / cost
        step = float(np.max(np.abs(dz / scale)))
        theta, pose, sims, r, cost = cand_t, cand_p, cs, rc, new
        history.append(cost)
        lam = max(lam / 3.0, 1e-9)
        if log:
            log(f"  iteration {it}: cost {cost:.6g} (-{100 * drop:.3g} %), step {step:.3g} (scaled), lambda {lam:.3g}")
        if drop < tol or step < 1e-6:
            break
    jq = jacobian(prob, theta, pose, sims, r, h) * scale
    return {"theta": theta, "pose": pose, "sims": sims, "r": r, "cost": cost, "history": history, "iterations": it,
            "jq": jq, "scale": scale, "p": p}


def statistics(fit: dict) -> dict:
    """The coefficients' standard deviations, 95 % half-widths and correlation matrix at the
    optimum (the poses estimated with them, marginalised out)."""
    r, jq, scale, p = fit["r"], fit["jq"], fit["scale"], fit["p"]
    n, k = len(r), jq.shape[1]
    s2 = float(r @ r) / max(n - k, 1)
    cov = (s2 * np.linalg.pinv(jq.T @ jq) * np.outer(scale, scale))[:p, :p]
    sd = np.sqrt(np.maximum(np.diag(cov), 0.0))
    corr = cov / np.outer(np.where(sd > 0, sd, 1.0), np.where(sd > 0, sd, 1.0))
    return {"n": n, "p": p, "s2": s2, "sd": sd, "ci95": 1.96 * sd, "corr": corr}


def rms_per_channel(prob: Problem, sims: list, pose: np.ndarray) -> dict:
    """RMS of (simulated - measured) per record and channel, in SI units."""
    out = {}
    for rec, tr in zip(prob.records, prob.tracks(sims, pose)):
        out[rec.name] = {c: float(np.sqrt(np.mean((tr[c] - rec.measured[c]) ** 2))) for c in prob.channels[rec.name]}
    return out
