"""The joint-limited reference: direct collocation with CasADi + IPOPT.

Writes crates/cyclik-cli/tests/fixtures/casadi_limits.json, the constrained
optimum of the paper's Task 1 (the 3-link planar arm, links 3, 2.5, 2, the
circle about (6, 0) of radius 1, period 1, start posture A projected onto
x(0)) with an upper bound on one joint that binds, for the fixed start
(q(0) = q(T) = q0, the velocity free at the seam), and without the bound.

Independent of cyclik's code: Hermite-Simpson collocation (separated form) on
N equal intervals, states (q, q') and control q'', the task f(q) = x(t) at
every node and midpoint, the bound at every node and midpoint, the cost
integral of 1/2 |q'|^2 by Simpson's rule. IPOPT runs with bound_relax_factor
= 0 (its default lets points sit 2e-8 past a bound) and tol 1e-12. The
collocation's error falls like h^4 on the smooth parts; the fixture records
the costs at N = 200 and N = 400 and their Richardson value, and the active
set: the first and last node within 1e-7 of the bound.

Run: pip install casadi numpy; python3 scripts/casadi_limits.py
"""
import json
import math
import os
import sys

import casadi as ca
import numpy as np
from atomic import write_json  # scripts/atomic.py

LINKS = [3.0, 2.5, 2.0]
CENTER = (6.0, 0.0)
RADIUS = 1.0
PERIOD = 1.0
START_A = [0.7854, -0.8488, -1.3143]
# the bound that binds: joint 2 (1-based) at most -0.45 rad; unconstrained it
# reaches -0.3255
BOUND_JOINT = 1
BOUND_UPPER = -0.45


def tip(q, lib=np):
    x, y, a = 0.0, 0.0, 0.0
    for l, qi in zip(LINKS, [q[i] for i in range(3)]):
        a = a + qi
        x = x + l * lib.cos(a)
        y = y + l * lib.sin(a)
    return x, y


def path(t):
    w = 2.0 * math.pi / PERIOD
    return CENTER[0] - RADIUS * math.cos(w * t), CENTER[1] - RADIUS * math.sin(w * t)


def jac(q):
    j = np.zeros((2, 3))
    a = np.cumsum(q)
    for k in range(3):
        j[0, k] = -sum(LINKS[i] * math.sin(a[i]) for i in range(k, 3))
        j[1, k] = sum(LINKS[i] * math.cos(a[i]) for i in range(k, 3))
    return j


def project(q, x):
    """The minimal-norm correction onto f(q) = x, repeated."""
    q = np.array(q, dtype=float)
    for _ in range(50):
        r = np.array(x) - np.array(tip(q))
        if np.linalg.norm(r) < 1e-15:
            break
        q = q + np.linalg.pinv(jac(q)) @ r
    return q


def solve(n_int, q0, upper):
    h = PERIOD / n_int
    opti = ca.Opti()
    q = opti.variable(3, n_int + 1)
    v = opti.variable(3, n_int + 1)
    a = opti.variable(3, n_int + 1)
    qm = opti.variable(3, n_int)
    vm = opti.variable(3, n_int)
    am = opti.variable(3, n_int)
    cost = 0
    for k in range(n_int):
        opti.subject_to(qm[:, k] == 0.5 * (q[:, k] + q[:, k + 1]) + h / 8 * (v[:, k] - v[:, k + 1]))
        opti.subject_to(vm[:, k] == 0.5 * (v[:, k] + v[:, k + 1]) + h / 8 * (a[:, k] - a[:, k + 1]))
        opti.subject_to(q[:, k + 1] - q[:, k] == h / 6 * (v[:, k] + 4 * vm[:, k] + v[:, k + 1]))
        opti.subject_to(v[:, k + 1] - v[:, k] == h / 6 * (a[:, k] + 4 * am[:, k] + a[:, k + 1]))
        cost += h / 6 * 0.5 * (
            ca.sumsqr(v[:, k]) + 4 * ca.sumsqr(vm[:, k]) + ca.sumsqr(v[:, k + 1])
        )
        xm = path((k + 0.5) * h)
        fx, fy = tip(qm[:, k], ca)
        opti.subject_to(fx == xm[0])
        opti.subject_to(fy == xm[1])
        if upper is not None:
            opti.subject_to(qm[BOUND_JOINT, k] <= upper)
    for k in range(n_int + 1):
        xk = path(k * h)
        fx, fy = tip(q[:, k], ca)
        if 0 < k < n_int:
            opti.subject_to(fx == xk[0])
            opti.subject_to(fy == xk[1])
        if upper is not None:
            opti.subject_to(q[BOUND_JOINT, k] <= upper)
    opti.subject_to(q[:, 0] == q0)
    opti.subject_to(q[:, n_int] == q0)
    opti.minimize(cost)
    # first guess: the pseudo-inverse motion, node by node
    g = np.array(q0)
    for k in range(n_int + 1):
        g = project(g, path(k * h))
        opti.set_initial(q[:, k], g)
        if k < n_int:
            opti.set_initial(qm[:, k], project(g, path((k + 0.5) * h)))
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
    vs = np.array(sol.value(v))
    active = None
    if upper is not None:
        on = [k for k in range(n_int + 1) if qs[BOUND_JOINT, k] >= upper - 1e-7]
        if on:
            active = {"first": on[0] * h, "last": on[-1] * h}
    return {
        "intervals": n_int,
        "cost": float(sol.value(cost)),
        "qd0": vs[:, 0].tolist(),
        "max_q": qs[BOUND_JOINT].max(),
        "active": active,
    }


def main():
    q0 = project(START_A, path(0.0))
    out = {
        "source": "scripts/casadi_limits.py (CasADi "
        + ca.__version__
        + ", IPOPT, Hermite-Simpson, bound_relax_factor 0)",
        "links": LINKS,
        "center": list(CENTER),
        "radius": RADIUS,
        "period": PERIOD,
        "q0": q0.tolist(),
        "bound": {"joint": BOUND_JOINT + 1, "side": "upper", "value": BOUND_UPPER},
        "cases": {},
    }
    for name, upper in [("unconstrained", None), ("bounded", BOUND_UPPER)]:
        runs = [solve(n, q0, upper) for n in (200, 400)]
        c2, c4 = runs[0]["cost"], runs[1]["cost"]
        out["cases"][name] = {
            "runs": runs,
            "richardson_cost": c4 + (c4 - c2) / 15.0,
        }
        print(name, c2, c4, runs[1]["active"], file=sys.stderr)
    here = os.path.dirname(os.path.abspath(__file__))
    dest = os.path.join(here, "..", "crates", "cyclik-cli", "tests", "fixtures", "casadi_limits.json")
    write_json(dest, out)


if __name__ == "__main__":
    main()
