"""The joint-limited reference on a 7-joint arm: direct transcription with
CasADi + IPOPT on the Franka Panda (data/robots/panda.urdf).

Writes crates/cyclik-cli/tests/fixtures/casadi_panda_limits.json: the
velocity-cost optimum of the pose circle of data/panda-circle.toml (the tool
centre point on a 5 cm circle about (0.40, 0, 0.45) in the plane z = 0.45,
the tool orientation held, period 1) from a fixed start posture Q0 on the
circle's start, with every joint inside its URDF limits, and without them.
Unconstrained, joint 2 goes below its lower limit (Q0 holds it 0.006 rad
above), so the bound binds.

Independent of cyclik's code: the forward kinematics are built here from the
URDF (origin xyz/rpy and axis of each joint on the chain from panda_link0 to
panda_hand_tcp) and checked against Pinocchio's at random postures. The
motion is its postures q_k at N + 1 equal nodes, q_0 = q_N = Q0; the task
(the position on the circle, the orientation held: the skew part of
R0^T R(q) zero) and the bounds hold at every node; the cost is
sum |q_k+1 - q_k|^2 / (2h), the action of the symmetric (midpoint)
variational discretisation, whose error is a series in h^2. IPOPT runs with
bound_relax_factor = 0 (its default lets points sit 2e-8 past a bound and
lowers the cost by about 1e-7). The fixture records the cost on N = 200,
400, 800 and 1600 intervals, Richardson's extrapolation in h^2 of each pair
(`richardson_h2`; the last is `cost`), the difference of the last two
(`uncertainty`: with a limit arc the error after the h^2 term falls no
faster, as the arc's ends fall between nodes), and the active set on the
finest grid: the first and last node where a bound's multiplier is
positive (a limit arc's entry and exit lie within an interval of these).

Run: pip install casadi numpy pin; python3 scripts/casadi_panda_limits.py
"""
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import casadi as ca
import numpy as np
from atomic import write_json  # scripts/atomic.py

HERE = os.path.dirname(os.path.abspath(__file__))
URDF = os.path.join(HERE, "..", "data", "robots", "panda.urdf")
BASE, TIP = "panda_link0", "panda_hand_tcp"
CENTER = np.array([0.40, 0.0, 0.45])
RADIUS = 0.05
PERIOD = 1.0
INTERVALS = (200, 400, 800, 1600)
# a start posture on the circle's start, joint 2 0.006 rad above its lower
# limit (checked on the path below)
Q0 = [
    -2.035062817858178,
    -1.756772698962299,
    0.6056492824676742,
    -2.205475597673802,
    1.0376799413449287,
    0.707097607726861,
    -0.466279135600924,
]


def chain():
    """The joints from BASE to TIP: (type, xyz, rpy, axis, name, lower, upper)."""
    root = ET.parse(URDF).getroot()
    by_child = {j.find("child").get("link"): j for j in root.findall("joint")}
    out, link = [], TIP
    while link != BASE:
        j = by_child[link]
        o = j.find("origin")
        xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
        rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
        a = j.find("axis")
        axis = [float(v) for v in (a.get("xyz") if a is not None else "1 0 0").split()]
        lim = j.find("limit")
        lo = float(lim.get("lower")) if lim is not None and lim.get("lower") else None
        hi = float(lim.get("upper")) if lim is not None and lim.get("upper") else None
        out.append((j.get("type"), xyz, rpy, axis, j.get("name"), lo, hi))
        link = j.find("parent").get("link")
    return out[::-1]


CHAIN = chain()
MOVING = [c for c in CHAIN if c[0] in ("revolute", "continuous")]
N_JOINTS = len(MOVING)


def rot_rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = (math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y))
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def rot_axis(axis, q):
    x, y, z = axis
    c, s = ca.cos(q), ca.sin(q)
    t = 1 - c
    return ca.vertcat(
        ca.horzcat(t * x * x + c, t * x * y - s * z, t * x * z + s * y),
        ca.horzcat(t * x * y + s * z, t * y * y + c, t * y * z - s * x),
        ca.horzcat(t * x * z - s * y, t * y * z + s * x, t * z * z + c),
    )


def fk_function():
    """A CasADi function q -> (position, rotation) of TIP."""
    q = ca.SX.sym("q", N_JOINTS)
    rot = ca.SX.eye(3)
    pos = ca.SX.zeros(3)
    k = 0
    for typ, xyz, rpy, axis, _, _, _ in CHAIN:
        pos = pos + rot @ ca.DM(xyz)
        rot = rot @ ca.DM(rot_rpy(*rpy))
        if typ in ("revolute", "continuous"):
            rot = rot @ rot_axis(axis, q[k])
            k += 1
    return ca.Function("fk", [q], [pos, rot])


FK = fk_function()


def path(t):
    w = 2.0 * math.pi / PERIOD
    return CENTER + RADIUS * np.array([-math.cos(w * t), -math.sin(w * t), 0.0])


def residual_function(r0):
    """q, x -> the task's residual: position error and the skew part of r0^T R(q)."""
    q = ca.SX.sym("q", N_JOINTS)
    x = ca.SX.sym("x", 3)
    p, r = FK(q)
    e = ca.DM(r0).T @ r
    res = ca.vertcat(p - x, e[2, 1] - e[1, 2], e[0, 2] - e[2, 0], e[1, 0] - e[0, 1])
    return ca.Function("res", [q, x], [res, ca.jacobian(res, q)])


def check_against_pinocchio():
    """Our forward kinematics against Pinocchio's at random postures (to 1e-12)."""
    import pinocchio as pin

    model = pin.buildModelFromUrdf(URDF)
    data = model.createData()
    frame = model.getFrameId(TIP)
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(20):
        q = rng.uniform(-2.0, 2.0, N_JOINTS)
        qp = pin.neutral(model)
        qp[:N_JOINTS] = q
        pin.framesForwardKinematics(model, data, qp)
        m = data.oMf[frame]
        p, r = FK(q)
        worst = max(worst, np.abs(np.array(p).ravel() - m.translation).max(), np.abs(np.array(r) - m.rotation).max())
    if worst > 1e-12:
        sys.exit(f"the forward kinematics differ from Pinocchio's by {worst}")
    return worst


def project(res, q, x):
    """The minimal-norm correction onto the task, repeated."""
    q = np.array(q, dtype=float)
    for _ in range(50):
        f, j = res(q, x)
        f, j = np.array(f).ravel(), np.array(j)
        if np.linalg.norm(f) < 1e-14:
            break
        q = q - np.linalg.pinv(j) @ f
    return q


def solve(n_int, q0, res, bounded):
    """The discrete optimum on n_int equal intervals: (cost, iterations, nodes, multipliers)."""
    h = PERIOD / n_int
    opti = ca.Opti()
    q = opti.variable(N_JOINTS, n_int + 1)
    cost = 0.5 / h * ca.sumsqr(q[:, 1:] - q[:, :-1])
    inner = np.array([path(k * h) for k in range(1, n_int)]).T
    opti.subject_to(ca.vec(res.map(n_int - 1)(q[:, 1:n_int], inner)[0]) == 0)
    bounds = []
    if bounded:
        for j, (_, _, _, _, _, lo, hi) in enumerate(MOVING):
            for side, c in (("lower", q[j, :] >= lo), ("upper", q[j, :] <= hi)):
                opti.subject_to(c)
                bounds.append((j, side, c))
    opti.subject_to(q[:, 0] == q0)
    opti.subject_to(q[:, n_int] == q0)
    opti.minimize(cost)
    guess = [np.array(q0)]
    for k in range(1, n_int + 1):
        guess.append(project(res, guess[-1], path(k * h)))
    opti.set_initial(q, np.array(guess).T)
    opti.solver(
        "ipopt",
        {"print_time": False},
        {"tol": 1e-10, "acceptable_tol": 1e-9, "bound_relax_factor": 0.0, "max_iter": 500, "print_level": 0, "sb": "yes"},
    )
    sol = opti.solve()
    qs = np.array(sol.value(q))
    duals = [(j, side, np.array(sol.value(opti.dual(c))).ravel()) for j, side, c in bounds]
    worst = max(float(np.abs(np.array(res(qs[:, k], path(k * h))[0])).max()) for k in range(n_int + 1))
    return float(sol.value(cost)), int(opti.stats()["iter_count"]), qs, duals, worst


def active_set(qs, duals, n_int):
    """Each joint bound that binds: side, first and last node of its arc (times).

    A node is on an arc where the bound's multiplier exceeds 1e-3 of the
    largest: on the arc they are about 2e-2 (the interior point keeps the
    node 4e-10 off the bound), beside it below 1e-6.
    """
    h = PERIOD / n_int
    out = []
    big = max((np.abs(lam).max() for _, _, lam in duals), default=0.0)
    for j, side, lam in duals:
        on = np.nonzero(np.abs(lam) > 1e-3 * big)[0]
        if len(on) == 0:
            continue
        out.append({"joint": j + 1, "name": MOVING[j][4], "side": side, "first": float(on[0] * h), "last": float(on[-1] * h)})
    return out


def case(q0, res, bounded):
    """The costs on every grid, Richardson in h^2 of each pair, the finest grid's active set."""
    runs, costs = [], []
    for n_int in INTERVALS:
        cost, iterations, qs, duals, worst = solve(n_int, q0, res, bounded)
        active = active_set(qs, duals, n_int)
        runs.append({"intervals": n_int, "cost": cost, "iterations": iterations, "max_task_residual": worst, "active": active})
        costs.append(cost)
        print("bounded" if bounded else "unconstrained", runs[-1], file=sys.stderr, flush=True)
    once = [costs[i + 1] + (costs[i + 1] - costs[i]) / 3.0 for i in range(len(costs) - 1)]
    return {"runs": runs, "richardson_h2": once, "cost": once[-1], "uncertainty": abs(once[-1] - once[-2])}


def main():
    fk_err = check_against_pinocchio()
    p0, r0 = FK(Q0)
    r0 = np.array(r0)
    off = float(np.linalg.norm(np.array(p0).ravel() - path(0.0)))
    if off > 1e-9:
        sys.exit(f"Q0 is {off} m off the circle's start")
    res = residual_function(r0)
    out = {
        "source": "scripts/casadi_panda_limits.py (CasADi " + ca.__version__ + ", IPOPT, direct transcription with the midpoint action, bound_relax_factor 0)",
        "problem": "data/panda-circle.toml",
        "cost": "velocity",
        "q0": Q0,
        "fk_against_pinocchio": fk_err,
        "cases": {},
    }
    for name, bounded in (("unconstrained", False), ("bounded", True)):
        out["cases"][name] = case(Q0, res, bounded)
    dest = os.path.join(HERE, "..", "crates", "cyclik-cli", "tests", "fixtures", "casadi_panda_limits.json")
    write_json(dest, out)


if __name__ == "__main__":
    main()
