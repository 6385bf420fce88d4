#!/usr/bin/env python3
"""A fixed-start shooting reference from Pinocchio for any redundancy r = n - m
(issue 24): the solved cost of every chain of the corpus (data/robots/corpus,
scripts/corpus.py) and of chains of cyclik's own 16-joint arm
(data/robots/snake16.urdf, scripts/snake_urdf.py) of redundancy 1 and 2.

Needs Pinocchio, NumPy and SciPy; this script installs nothing:

    pip install pin scipy                   # pin 4.1.0, scipy 1.17.1 were used
    python3 scripts/pinocchio_shoot.py      # from the repository root (about 10 min)
    python3 scripts/pinocchio_shoot.py --mimic   # the mimic chain alone (MIMIC)

It writes crates/cyclik-cli/tests/fixtures/pinocchio_shoot.json.

Each problem: a chain base -> tip of a URDF (joints off it locked at 0, as in
scripts/pinocchio_fixtures.py; the base is the file's root link), a pose
task (m = 6: the tip's position on a 5 cm circle of period 1 s, normal z of
the base frame, centre p_tip(q0) + 0.05 x, that starts at the tip at q0, its
orientation held at R(q0)) or a position task (m = 3, the circle alone), the
start posture q0 (the corpus's, data/robots/corpus/fixtures.json; for the
snake a fixed pattern), and both costs:

- velocity: the integrand 1/2 qdᵀqd; q̈ = Jᵀ(JJᵀ)⁻¹(ẍ - J̇q̇);
- kinetic: the integrand 1/2 qdᵀM qd (M from crba); the Euler-Lagrange
  equation M q̈ + c = Jᵀλ with c = rnea(q, qd, 0) at zero gravity (the
  Coriolis and centrifugal torques) and λ such that J q̈ = ẍ - J̇q̇.

J and J̇q̇ are getFrameJacobian and getFrameClassicalAcceleration
(LOCAL_WORLD_ALIGNED) of the tip frame. The start velocity is
qd(0) = J⁺ẋ(0) + N μ with N an orthonormal basis of the null space of J(q0)
(SVD), μ in R^r; the closure residual is Nᵀ(q(T) - q0), whose root is
searched by scipy's root (hybr) from μ = 0, the minimum-norm start (when
that lands on a root whose q(T) is elsewhere on the self-motion set, by
least squares on the whole q(T) - q0, Levenberg-Marquardt from μ = 0), with
solve_ivp DOP853 at rtol = atol = 1e-13, on [0, T/2] and [T/2, T]. What the
fixture keeps, per cost, the list of the roots found (the one from μ = 0
first, then those from EXTRA_STARTS, distinct by qd(0); a start whose
shots stall past MAX_EVALS right-hand sides is dropped), each free of the basis: qd(0), q(T/2),
the cost, and the closure error ‖q(T) - q0‖ (≤ 1e-10); a second
integration at rtol 1e-11 bounds the integrator's share of the error
(cost_diff, q_half_diff).
"""
import json
import math
import time

import numpy as np
import pinocchio as pin
from scipy.integrate import solve_ivp
from scipy.optimize import least_squares, root

from atomic import write_json  # scripts/atomic.py
from tasks_reference import Circle3, chain_joints

OUT = "crates/cyclik-cli/tests/fixtures/pinocchio_shoot.json"
SNAKE = "data/robots/snake16.urdf"
CORPUS = "data/robots/corpus/fixtures.json"
RTOL = 1e-13
RADIUS = 0.05
# a shot of more right-hand sides than this has met a near-singular posture
# (a far start of the snake's extra starts): that start is dropped
MAX_EVALS = 200_000


# The snake's 8 joints, kinetic cost: from mu = 0 cyclik's Newton reaches
# another extremal (cost 0.38063) than this script's root finder (0.34448):
# a start near it, in this script's basis (found once from cyclik's q̇(t0);
# the root and its cost are this script's own).
EXTRA_STARTS = {8: {"kinetic": [[1.8, 8.3]]}}


class Stalled(Exception):
    pass


class Arm:
    def __init__(self, urdf, tip, base=None):
        # a chain from another base than the root is the mimic problem's
        # (MIMIC): its mimic joints are Pinocchio's JointModelMimic, with no
        # coordinate of their own
        full = pin.buildModelFromUrdf(urdf, mimic=base is not None)
        keep = chain_joints(full, tip)
        if base is not None:
            keep -= chain_joints(full, base)
        lock = [j for j in range(1, full.njoints) if j not in keep]
        self.model = pin.buildReducedModel(full, lock, pin.neutral(full)) if lock else full
        self.data = self.model.createData()
        self.flat = self.model.copy()
        self.flat.gravity.linear[:] = 0.0
        self.flat_data = self.flat.createData()
        self.fid = self.model.getFrameId(tip)
        self.n = self.model.nv
        # the coordinates: joints with a velocity of their own (not mimics)
        coords = [j for j in range(1, self.model.njoints) if self.model.joints[j].nv > 0]
        self.joints = [self.model.names[j] for j in coords]
        # continuous joints: nq = 2 (cos, sin)
        self.idx = [(self.model.joints[j].idx_q, self.model.joints[j].nq) for j in coords]
        # the base link's position (its rotation is the world's: asserted)
        self.base = np.zeros(3)
        if base is not None:
            d = self.model.createData()
            pin.forwardKinematics(self.model, d, pin.neutral(self.model))
            b = pin.updateFramePlacement(self.model, d, self.model.getFrameId(base))
            assert np.abs(b.rotation - np.eye(3)).max() < 1e-15, b
            self.base = b.translation.copy()

    def q_pin(self, theta):
        q = np.zeros(self.model.nq)
        for t, (iq, nq) in zip(theta, self.idx):
            if nq == 2:
                q[iq], q[iq + 1] = math.cos(t), math.sin(t)
            else:
                q[iq] = t
        return q

    def motion(self, theta, v):
        q = self.q_pin(theta)
        m, d = self.model, self.data
        zero = np.zeros(self.n)
        pin.forwardKinematics(m, d, q, v, zero)
        pin.computeJointJacobians(m, d)
        pl = pin.updateFramePlacement(m, d, self.fid)
        jac = pin.getFrameJacobian(m, d, self.fid, pin.LOCAL_WORLD_ALIGNED)
        acc = pin.getFrameClassicalAcceleration(m, d, self.fid, pin.LOCAL_WORLD_ALIGNED)
        return pl.translation.copy(), pl.rotation.copy(), jac, np.concatenate([acc.linear, acc.angular])

    def mass_and_bias(self, theta, v):
        q = self.q_pin(theta)
        mm = pin.crba(self.model, self.data, q)
        mm = np.triu(mm) + np.triu(mm, 1).T
        c = pin.rnea(self.flat, self.flat_data, q, v, np.zeros(self.n))
        return mm, c


class Problem:
    def __init__(self, arm, q0, cost, m):
        self.arm, self.q0, self.cost, self.m = arm, np.array(q0, float), cost, m
        p0, _, j0, _ = arm.motion(self.q0, np.zeros(arm.n))
        j0 = j0[:m]
        self.path = Circle3(p0 + RADIUS * np.array([1.0, 0.0, 0.0]), RADIUS, [0.0, 0.0, 1.0], 1.0)
        assert np.linalg.norm(self.path.eval(0.0)[0] - p0) < 1e-15
        _, s, vt = np.linalg.svd(j0)
        assert s[-1] > 1e-3, f"q0 near a singular posture: sigma_min {s[-1]}"
        self.N = vt[m:].T  # n x r, orthonormal
        _, dp, _ = self.path.eval(0.0)
        self.xd0 = np.concatenate([dp, np.zeros(3)])[:m]
        self.qd_part = np.linalg.pinv(j0) @ self.xd0
        self.sigma_min = float(s[-1])

    def rhs(self, t, y):
        self.evals += 1
        if self.evals > MAX_EVALS:
            raise Stalled()
        n = self.arm.n
        q, v = y[:n], y[n : 2 * n]
        _, _, j, jdq = self.arm.motion(q, v)
        j, jdq = j[: self.m], jdq[: self.m]
        _, _, ddp = self.path.eval(t)
        b = np.concatenate([ddp, np.zeros(3)])[: self.m] - jdq
        if self.cost == "velocity":
            qdd = j.T @ np.linalg.solve(j @ j.T, b)
            dc = 0.5 * float(v @ v)
        else:
            mm, c = self.arm.mass_and_bias(q, v)
            minv_jt = np.linalg.solve(mm, j.T)
            minv_c = np.linalg.solve(mm, c)
            lam = np.linalg.solve(j @ minv_jt, b + j @ minv_c)
            qdd = minv_jt @ lam - minv_c
            dc = 0.5 * float(v @ mm @ v)
        return np.concatenate([v, qdd, [dc]])

    def shoot(self, mu, rtol=RTOL):
        self.evals = 0
        n = self.arm.n
        qd0 = self.qd_part + self.N @ mu
        y = np.concatenate([self.q0, qd0, [0.0]])
        half = None
        for t0, t1, _ in self.path.pieces():
            sol = solve_ivp(self.rhs, (t0, t1), y, method="DOP853", rtol=rtol, atol=rtol)
            assert sol.status == 0 and np.all(np.isfinite(sol.y[:, -1])), sol.message
            y = sol.y[:, -1].copy()
            if half is None:
                half = y[:n].copy()
        return qd0, half, y[:n], float(y[2 * n])

    def residual(self, mu, rtol=RTOL):
        _, _, q_end, _ = self.shoot(mu, rtol)
        return self.N.T @ (q_end - self.q0)


def refine(p, mu0):
    """A root from mu0: hybr on the projected residual; when that lands on
    a root whose q(T) is elsewhere on the self-motion set, least squares on
    the whole q(T) - q0 (Levenberg-Marquardt) from mu0. None if neither
    closes."""
    try:
        sol = root(p.residual, mu0, method="hybr", options={"xtol": 1e-14, "maxfev": 30})
        mu = sol.x
        if np.linalg.norm(p.shoot(mu)[2] - p.q0) > 1e-10:
            mu = least_squares(lambda x: p.shoot(x)[2] - p.q0, mu0, method="lm",
                               xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=40).x
        qd0, half, q_end, c = p.shoot(mu)
    except Stalled:
        return None
    closure = float(np.linalg.norm(q_end - p.q0))
    if closure > 1e-10:
        return None
    _, loose_half, _, loose_c = p.shoot(mu, rtol=1e-11)
    return {
        "cost": c,
        "qd0": list(map(float, qd0)),
        "q_half": list(map(float, half)),
        "closure_error_norm": closure,
        "mu_norm": float(np.linalg.norm(mu)),
        "integrator_check_rtol_1e-11": {
            "cost_diff": abs(loose_c - c),
            "q_half_diff": float(np.max(np.abs(loose_half - half))),
        },
    }


def solve(arm, q0, cost, m, starts):
    """The roots reached from mu = 0 and from the extra `starts` (in this
    script's basis N), distinct by q̇(t0); the first is mu = 0's."""
    t = time.time()
    p = Problem(arm, q0, cost, m)
    r = arm.n - m
    roots = []
    for mu0 in [np.zeros(r)] + [np.array(s, float) for s in starts]:
        found = refine(p, mu0)
        if found is not None and all(
            np.max(np.abs(np.array(found["qd0"]) - np.array(f["qd0"]))) > 1e-6 for f in roots
        ):
            roots.append(found)
    assert roots, (cost, "no root closes")
    print(f"  {cost}: costs {', '.join('%.12g' % f['cost'] for f in roots)}, {time.time() - t:.0f} s", flush=True)
    return roots


def snake_q0(n):
    """A posture of the snake's first n joints: the rail and the lift in the
    middle of their travel, the revolute joints bent by a fixed pattern."""
    q = [0.1, 0.25] + [0.5 * math.sin(1.3 * k + 0.4) for k in range(3, n + 1)]
    return q


def problem(name, urdf, tip, task_space, q0, starts=None, base=None):
    m = 6 if task_space == "pose" else 3
    print(f"{name}: {urdf} to {tip}", flush=True)
    arm = Arm(urdf, tip, base)
    p0, _, _, _ = arm.motion(np.array(q0, float), np.zeros(arm.n))
    # the circle in the base link's frame
    p0 = p0 - arm.base
    entry = {
        "name": name,
        "urdf": urdf,
        "base": base,
        "tip": tip,
        "task_space": task_space,
        "n": arm.n,
        "joints": arm.joints,
        "q0": list(map(float, q0)),
        "circle3": list(map(float, p0 + RADIUS * np.array([1.0, 0.0, 0.0]))) + [RADIUS],
        "normal": [0.0, 0.0, 1.0],
        "period": 1.0,
    }
    for cost in ("velocity", "kinetic"):
        entry[cost] = solve(arm, q0, cost, m, (starts or {}).get(cost, []))
    return entry


# A chain with a mimic joint on it (issue 24): the PR2's arm from
# r_shoulder_pan_link to its left finger tip, whose finger-tip joint mimics
# the finger; 8 joints, 7 coordinates. `--mimic` computes it alone and puts
# it into the fixture beside the others.
MIMIC = ("pr2_mimic", "data/robots/corpus/pr2.urdf", "r_gripper_l_finger_tip_link", "pose",
         [0.3, 0.2, -1.2, 0.3, -0.8, 0.2, 0.2], None, "r_shoulder_pan_link")


def main():
    import sys

    if "--mimic" in sys.argv:
        out = json.load(open(OUT))
        out["problems"] = [p for p in out["problems"] if p["name"] != MIMIC[0]] + [problem(*MIMIC)]
        write_json(OUT, out)
        print("wrote", OUT)
        return
    out = {"generator": "scripts/pinocchio_shoot.py, pinocchio " + pin.__version__, "problems": []}
    for c in json.load(open(CORPUS))["chains"]:
        out["problems"].append(problem(c["name"], c["urdf"], c["tip"], c["task_space"], c["q0"]))
    for n in (7, 8):
        out["problems"].append(
            problem(f"snake{n}", SNAKE, f"link_{n}", "pose", snake_q0(n), EXTRA_STARTS.get(n))
        )
    out["problems"].append(problem(*MIMIC))
    write_json(OUT, out)
    print("wrote", OUT)


if __name__ == "__main__":
    main()
