"""The joint-limited reference on a 7-joint arm: direct collocation with
CasADi + IPOPT on the Franka Panda (data/robots/panda.urdf).

Writes crates/cyclik-cli/tests/fixtures/casadi_panda_limits.json: the
velocity-cost optimum of the pose circle of data/panda-circle.toml (the tool
centre point on a 5 cm circle about (0.40, 0, 0.45) in the plane z = 0.45,
the tool orientation held, period 1) from a fixed start posture Q0 (on the
circle's start, where joint 2 is 0.026 rad above its lower limit), with every
joint kept `MARGIN` inside its URDF limits (joint 2's bound binds), and
without the bounds.

Independent of cyclik's code: the forward kinematics are built from the URDF
here (origin xyz/rpy and axis of each joint on the chain from panda_link0 to
panda_hand_tcp); Hermite-Simpson collocation (separated form) on N equal
intervals, states (q, q') and control q'', the position on the circle and
the orientation held (the skew part of R0^T R(q) zero) at every node and
midpoint, the bounds at every node and midpoint, the cost integral of
1/2 |q'|^2 by Simpson's rule. IPOPT runs with bound_relax_factor = 0 and tol
1e-12. The fixture records the costs at N = 100 and N = 200 and their
Richardson value, and the active set: the first and last node within 1e-7 of
a bound.

Run: pip install casadi numpy; python3 scripts/casadi_panda_limits.py
"""
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import casadi as ca
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
URDF = os.path.join(HERE, "..", "data", "robots", "panda.urdf")
BASE, TIP = "panda_link0", "panda_hand_tcp"
CENTER = np.array([0.40, 0.0, 0.45])
RADIUS = 0.05
PERIOD = 1.0
MARGIN = 0.015
# the start posture on the circle's start (cyclik's periodic start of the
# kinetic optimum inside the limits; checked on the path below)
Q0 = [
    -2.0045878465311118,
    -1.736772698962299,
    0.6216654001002075,
    -2.2098192493076403,
    1.0292009318171,
    0.7346361256450428,
    -0.4474416357265846,
]


def chain():
    """The joints from BASE to TIP: (type, xyz, rpy, axis, name, lower, upper)."""
    root = ET.parse(URDF).getroot()
    by_child = {}
    for j in root.findall("joint"):
        by_child[j.find("child").get("link")] = j
    out, link = [], TIP
    while link != BASE:
        j = by_child[link]
        o = j.find("origin")
        xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
        rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
        a = j.find("axis")
        axis = [float(v) for v in (a.get("xyz") if a is not None else "1 0 0").split()]
        lim = j.find("limit")
        lo = float(lim.get("lower")) if lim is not None else None
        hi = float(lim.get("upper")) if lim is not None else None
        out.append((j.get("type"), xyz, rpy, axis, j.get("name"), lo, hi))
        link = j.find("parent").get("link")
    return out[::-1]


def rot_rpy(r, p, y, lib):
    cr, sr, cp, sp, cy, sy = lib.cos(r), lib.sin(r), lib.cos(p), lib.sin(p), lib.cos(y), lib.sin(y)
    return [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]


def rot_axis(axis, q, lib):
    x, y, z = axis
    c, s = lib.cos(q), lib.sin(q)
    t = 1 - c
    return [
        [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
        [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
        [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
    ]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def matvec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def fk(q, lib=np):
    """(position, rotation) of TIP for the joint values q (7 of them)."""
    rot = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    pos = [0.0, 0.0, 0.0]
    k = 0
    for typ, xyz, rpy, axis, _, _, _ in CHAIN:
        d = matvec(rot, xyz)
        pos = [pos[i] + d[i] for i in range(3)]
        rot = matmul(rot, rot_rpy(*rpy, lib=math))
        if typ in ("revolute", "continuous"):
            rot = matmul(rot, rot_axis(axis, q[k], lib))
            k += 1
    return pos, rot


def path(t):
    w = 2.0 * math.pi / PERIOD
    u, v = np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])
    return CENTER - RADIUS * math.cos(w * t) * u - RADIUS * math.sin(w * t) * v


def residual(q, x, r0):
    """Position error and the skew part of r0^T R(q) (numpy)."""
    p, r = fk(q)
    p, r = np.array(p, dtype=float), np.array(r, dtype=float)
    e = r0.T @ r
    return np.concatenate([x - p, -0.5 * np.array([e[2, 1] - e[1, 2], e[0, 2] - e[2, 0], e[1, 0] - e[0, 1]])])


def project(q, x, r0):
    """The minimal-norm correction onto the task, repeated (numeric Jacobian)."""
    q = np.array(q, dtype=float)
    for _ in range(50):
        f = residual(q, x, r0)
        if np.linalg.norm(f) < 1e-14:
            break
        jac = np.zeros((6, 7))
        for i in range(7):
            dq = np.zeros(7)
            dq[i] = 1e-7
            jac[:, i] = -(residual(q + dq, x, r0) - residual(q - dq, x, r0)) / 2e-7
        q = q + np.linalg.pinv(jac) @ f
    return q


def task_constraints(opti, q, x, r0):
    p, r = fk([q[i] for i in range(7)], ca)
    for i in range(3):
        opti.subject_to(p[i] == x[i])
    e = [[sum(r0[k][i] * r[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    opti.subject_to(e[2][1] - e[1][2] == 0)
    opti.subject_to(e[0][2] - e[2][0] == 0)
    opti.subject_to(e[1][0] - e[0][1] == 0)


def solve(n_int, q0, r0, bounded):
    h = PERIOD / n_int
    opti = ca.Opti()
    q = opti.variable(7, n_int + 1)
    v = opti.variable(7, n_int + 1)
    a = opti.variable(7, n_int + 1)
    qm = opti.variable(7, n_int)
    vm = opti.variable(7, n_int)
    am = opti.variable(7, n_int)
    cost = 0
    lims = [(lo, hi) for typ, _, _, _, _, lo, hi in CHAIN if typ == "revolute"]
    for k in range(n_int):
        opti.subject_to(qm[:, k] == 0.5 * (q[:, k] + q[:, k + 1]) + h / 8 * (v[:, k] - v[:, k + 1]))
        opti.subject_to(vm[:, k] == 0.5 * (v[:, k] + v[:, k + 1]) + h / 8 * (a[:, k] - a[:, k + 1]))
        opti.subject_to(q[:, k + 1] - q[:, k] == h / 6 * (v[:, k] + 4 * vm[:, k] + v[:, k + 1]))
        opti.subject_to(v[:, k + 1] - v[:, k] == h / 6 * (a[:, k] + 4 * am[:, k] + a[:, k + 1]))
        cost += h / 6 * 0.5 * (ca.sumsqr(v[:, k]) + 4 * ca.sumsqr(vm[:, k]) + ca.sumsqr(v[:, k + 1]))
        task_constraints(opti, qm[:, k], path((k + 0.5) * h), r0)
    for k in range(1, n_int):
        task_constraints(opti, q[:, k], path(k * h), r0)
    if bounded:
        for j, (lo, hi) in enumerate(lims):
            opti.subject_to(opti.bounded(lo + MARGIN, q[j, :], hi - MARGIN))
            opti.subject_to(opti.bounded(lo + MARGIN, qm[j, :], hi - MARGIN))
    opti.subject_to(q[:, 0] == q0)
    opti.subject_to(q[:, n_int] == q0)
    opti.minimize(cost)
    g = np.array(q0)
    for k in range(n_int + 1):
        g = project(g, path(k * h), r0)
        opti.set_initial(q[:, k], g)
        if k < n_int:
            opti.set_initial(qm[:, k], project(g, path((k + 0.5) * h), r0))
    opti.solver(
        "ipopt",
        {"print_time": False},
        {
            "tol": 1e-12,
            "acceptable_tol": 1e-12,
            "bound_relax_factor": 0.0,
            "max_iter": 3000,
            "print_level": 0,
            "sb": "yes",
        },
    )
    sol = opti.solve()
    qs = np.array(sol.value(q))
    active = []
    if bounded:
        for j, (lo, hi) in enumerate(lims):
            for side, b in (("lower", lo + MARGIN), ("upper", hi - MARGIN)):
                on = [k for k in range(n_int + 1) if abs(qs[j, k] - b) <= 1e-7]
                if on:
                    active.append({"joint": j + 1, "side": side, "first": on[0] * h, "last": on[-1] * h})
    return {"intervals": n_int, "cost": float(sol.value(cost)), "active": active}


CHAIN = chain()


def main():
    p0, r0 = fk(Q0)
    r0 = np.array(r0, dtype=float)
    off = np.linalg.norm(np.array(p0) - path(0.0))
    if off > 1e-9:
        sys.exit(f"Q0 is {off} m off the circle's start")
    out = {
        "source": "scripts/casadi_panda_limits.py (CasADi " + ca.__version__ + ", IPOPT, Hermite-Simpson, bound_relax_factor 0)",
        "problem": "data/panda-circle.toml",
        "q0": Q0,
        "limit_margin": MARGIN,
        "cases": {},
    }
    for name, bounded in (("unconstrained", False), ("bounded", True)):
        runs = [solve(n, Q0, r0, bounded) for n in (100, 200)]
        c1, c2 = runs[0]["cost"], runs[1]["cost"]
        out["cases"][name] = {"runs": runs, "richardson_cost": c2 + (c2 - c1) / 15.0}
        print(name, c1, c2, runs[1]["active"], file=sys.stderr)
    dest = os.path.join(HERE, "..", "crates", "cyclik-cli", "tests", "fixtures", "casadi_panda_limits.json")
    tmp = dest + ".tmp"
    with open(tmp, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    os.replace(tmp, dest)


if __name__ == "__main__":
    main()
