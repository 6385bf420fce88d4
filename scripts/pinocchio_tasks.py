#!/usr/bin/env python3
"""Reference values from Pinocchio for the task kinds of docs/SPATIAL.md: a tool frame
(tcp), the axis task, an orientation that follows waypoints, weights.

Needs Pinocchio, NumPy and SciPy; this script installs nothing:

    pip install pin scipy                   # pin 4.1.0, scipy 1.17.1 were used
    python3 scripts/pinocchio_tasks.py      # from the repository root (about 1 min)

It writes

- data/panda-tilt-waypoints.csv: the eight waypoints x,y,z,rx,ry,rz of problem B
  (base frame, metres, rotation vectors), repr floats;
- crates/cyclik-cli/tests/fixtures/pinocchio_tasks.json: the fixture.

The robot, the tool-frame kinematics, the paths (circle, spline, waypoint
orientation), the Euler–Lagrange integration and the root finding are in
scripts/tasks_reference.py; this script defines the problems, checks them and
writes the two files.

Robots are loaded as in scripts/pinocchio_fixtures.py (joints off the
base-to-tip chain locked at 0 with buildReducedModel). The tool frame
tcp = [x, y, z, rx, ry, rz] is an OP_FRAME added on the tip frame's parent
joint at tip_placement * SE3(exp3([rx, ry, rz]), [x, y, z]). Its Jacobian is
getFrameJacobian, LOCAL_WORLD_ALIGNED (rows 0-2 linear velocity of the tool
point, 3-5 angular velocity, base frame), J̇q̇ is
getFrameClassicalAcceleration at q̈ = 0 (linear, then angular).

Tasks (m rows):
- pose (m = 6): position p(t); orientation held at R(q0) (ω = α = 0), or the
  waypoint orientation R(t) = R₀ exp([s(t)]×) (docs/SPATIAL.md);
- axis (m = 5): position; rows 3, 4 = e1ᵀω, e2ᵀω with a0 = R_tool(q0) ẑ held,
  e1 = (a0 × x̂)/‖a0 × x̂‖ (ŷ when that norm < 1e-6), e2 = a0 × e1, desired 0.

Paths: the 3-D circle of docs/SPATIAL.md; the closed periodic C² cubic spline through
N points at the uniform knots t_k = kT/N (each coordinate its own spline,
P_N = P_0), used for the positions and for s(t) through s_k = log(R₀ᵀR_k).
Orientation path: ω_b = J_r(s)ṡ (J_r = pin.Jexp3, the right Jacobian of exp),
ω = R(t)ω_b, α = R(t)(d/dt(J_r(s)) ṡ + J_r(s) s̈) (ω_b × ω_b = 0). d/dt J_r is
ANALYTIC: J_r = I − a(θ²)[s]× + b(θ²)[s]×², a, b and their θ²-derivatives
summed from their power series in θ² (alternating, every term below 0.5 in
magnitude for θ ≤ π: no cancellation near θ = 0), (θ²)˙ = 2sᵀṡ. The script
checks J_r against pin.Jexp3, ω against a Richardson central difference of
log(R(t+h)R(t−h)ᵀ), α against a Richardson central difference of ω, ṗ and p̈
likewise (asserts ≤ 1e-9; they agree to about 4e-12), and both splines
against scipy's CubicSpline(bc_type="periodic").

Optimisation (velocity cost ½q̇ᵀWq̇, W = diag(w)): the Euler–Lagrange equation
q̈ = W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹(ẍ_d − J̇q̇), q(0) = q0,
q̇(0) = J_W⁺ẋ_d(0) + N μ with J_W⁺ = W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹ and N the unit null vector
of J(q0) (SVD; sign: its largest-magnitude entry positive). NOTE: docs/method.md and
the Rust code write q̇(0) = J⁺ẋ(0) − Nμ with the unweighted J⁺; each root
therefore also carries mu_spec = −Nᵀq̇(0) (J⁺ẋ ⊥ N), the μ of that convention,
and the basis-free qd0. The closure residual is Nᵀ(q(T) − q0). Integration:
scipy solve_ivp DOP853, rtol = atol = 1e-13 (the scan: 1e-10), piecewise on
[0, T/2], [T/2, T] for circles and on every knot interval for splines (the
spline's jerk jumps at knots); the cost is an extra state. μ is scanned on
[−6, 6] with 241 samples (at rtol 1e-10), each sign change confirmed at
1e-13 and refined by Brent's method (xtol 1e-15) to |residual| < 1e-12; every
root is reported, with its tracking errors, the least singular value of J and
the joint-limit violation along the motion (dense output, 64 samples a piece).

Problems:
- ur5_axis: UR5, tip tool0, tcp = [0, 0, 0.15, 0, 0.5, 0], axis task, W = I,
  circle of radius 0.05 about the normal ẑ starting at the tool point of q0;
- panda_tilt_waypoints: Panda, tip panda_hand_tcp, pose task with the
  waypoint orientation of data/panda-tilt-waypoints.csv (read back from the
  CSV), W = I, q0 the ready posture with joint 5 at 0.5 rad (away from the
  half-turn orientation of the ready posture; projected onto the first
  waypoint);
- panda_weighted: data/panda-circle.toml with a fixed q0 (the file's seed
  projected onto the circle's start, orientation held at R(seed), damped least
  squares to 1e-14) and W = diag(1, 2, 1, 0.5, 1, 3, 1);
- ur5_axis_kinematics: position, 5×6 axis Jacobian and 5 entries of J̇q̇ of the
  UR5 tool frame at 10 seeded random states (e1, e2 from a0 = R_tool(q)ẑ at that
  q).
"""
import csv
import json
import math
from atomic import write_json, write_text  # scripts/atomic.py
import os
import sys
import time
import tomllib

import numpy as np
import pinocchio as pin
from scipy.interpolate import CubicSpline

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tasks_reference import (  # noqa: E402
    MU_RANGE,
    RTOL,
    SAMPLES,
    SCAN_RTOL,
    Circle3,
    Robot,
    Task,
    WaypointPath,
    axis_basis,
    find_roots,
    jr_and_dot,
    project,
)

OUT = "crates/cyclik-cli/tests/fixtures/pinocchio_tasks.json"
WAYPOINTS_CSV = "data/panda-tilt-waypoints.csv"
SEED = 20270117
PATH_TIMES = [0.0, 0.05, 0.3, 0.61, 0.9]

UR5 = "data/robots/ur5.urdf"
PANDA = "data/robots/panda.urdf"
UR5_TCP = [0.0, 0.0, 0.15, 0.0, 0.5, 0.0]
UR5_Q0 = [0.2, -1.3, 1.7, -1.9, -1.4, 0.3]
# Problem B's start: the ready posture (the seed of data/panda-circle.toml,
# [0, −0.785398, 0, −2.356194, 0, 1.570796, 0.785398]) with joint 5 at 0.5 rad.
# At the ready posture itself the hand's orientation is a half turn, R ≈ diag(1, −1, −1):
# the first waypoint's rotation vector would have norm π to the last bit (the
# branch cut of log); here every waypoint's rotation vector has norm in
# [2.39, 2.90].
PANDA_Q0_B = [0.0, -0.785398, 0.0, -2.356194, 0.5, 1.570796, 0.785398]
WEIGHTS_C = [1.0, 2.0, 1.0, 0.5, 1.0, 3.0, 1.0]


def vec(a):
    return [float(x) for x in np.asarray(a).ravel()]


def rows(a):
    return [vec(r) for r in np.asarray(a)]


# --------------------------------------------------------------- solving ----


def sigma_min_and_limits(task, res, samples_per_piece=64):
    """Along the dense output: least singular value of J, joint-limit violation,
    the largest tracking errors."""
    robot = task.robot
    smin, viol, ep_max, eo_max = np.inf, 0.0, 0.0, 0.0
    lo, hi = robot.lower, robot.upper
    for t0, t1, k, sol in res["sols"]:
        for t in np.linspace(t0, t1, samples_per_piece + 1):
            q = sol.sol(t)[: task.n]
            _, _, j, _ = task.jac(q)
            smin = min(smin, float(np.linalg.svd(j, compute_uv=False)[-1]))
            viol = max(viol, float(np.max(np.maximum(lo - q, 0.0))), float(np.max(np.maximum(q - hi, 0.0))))
            ep, eo = task.tracking_error(q, t, k)
            ep_max, eo_max = max(ep_max, ep), max(eo_max, eo)
    return smin, viol, ep_max, eo_max


def solve_problem(task, label):
    task.start()
    roots, mus, g = find_roots(task, label)
    out = []
    for mu in roots:
        res = task.shoot(mu, dense=True)
        loose = task.shoot(mu, rtol=1e-11)
        ep, eo = task.tracking_error(res["q_end"], task.path.T, task.path.pieces()[-1][2])
        smin, viol, ep_max, eo_max = sigma_min_and_limits(task, res)
        assert abs(res["residual"]) < 1e-12, res["residual"]
        assert ep < 1e-9 and eo < 1e-9, (ep, eo)
        if np.all(task.w == 1.0):
            assert res["cost"] > 0.0
        out.append(
            {
                "mu": float(mu),
                "mu_spec": float(-task.N @ res["qd0"]),
                "qd0": vec(res["qd0"]),
                "cost": float(res["cost"]),
                "q_half": vec(res["q_half"]),
                "q_end": vec(res["q_end"]),
                "qd_end": vec(res["qd_end"]),
                "closure_residual": res["residual"],
                "closure_error_norm": float(np.linalg.norm(res["q_end"] - task.q0)),
                "position_error_end": ep,
                "orientation_error_end": eo,
                "max_position_error": ep_max,
                "max_orientation_error": eo_max,
                "sigma_min_along": smin,
                "max_limit_violation": viol,
                "integrator_check_rtol_1e-11": {
                    "cost_diff": float(abs(loose["cost"] - res["cost"])),
                    "q_end_diff": float(np.max(np.abs(loose["q_end"] - res["q_end"]))),
                },
            }
        )
    out.sort(key=lambda r: r["mu"])
    costs = [r["cost"] for r in out]
    for r in out:
        r["global"] = bool(r["cost"] == min(costs))
    return out, {"mu_min": MU_RANGE[0], "mu_max": MU_RANGE[1], "samples": SAMPLES, "rtol": SCAN_RTOL, "residual": [None if not np.isfinite(x) else float(x) for x in g]}


def common(task, name, urdf, tip):
    robot = task.robot
    p, rot, j, _ = task.jac(task.q0)
    return {
        "name": name,
        "urdf": urdf,
        "tip": tip,
        "joints": robot.joints,
        "locked": robot.locked,
        "tcp": vec(robot.tcp),
        "task_space": task.kind,
        "weights": vec(task.w),
        "period": float(task.path.T),
        "q0": vec(task.q0),
        "tool_position_q0": vec(p),
        "tool_rotation_q0": rows(rot),
        "jacobian_q0": rows(j),
        "singular_values_q0": vec(np.linalg.svd(j, compute_uv=False)),
        "null_vector": vec(task.N),
        "xd0": vec(task.xd0),
        "qd_particular": vec(task.qd_part),
    }


# -------------------------------------------------------------- problems ----


def problem_a():
    robot = Robot(UR5, "tool0", UR5_TCP)
    q0 = np.array(UR5_Q0)
    p0, _, _, _ = robot.motion(q0)
    center = p0 + 0.05 * np.array([1.0, 0.0, 0.0])
    path = Circle3(center, 0.05, [0.0, 0.0, 1.0], 1.0)
    assert np.linalg.norm(path.eval(0.0)[0] - p0) < 1e-15
    task = Task(robot, path, "axis", q0)
    assert task.a0[2] < -0.8, task.a0  # the torch points roughly downward
    roots, scan = solve_problem(task, "ur5_axis")
    d = common(task, "ur5_axis", UR5, "tool0")
    d.update(
        {
            "tool_axis": [0.0, 0.0, 1.0],
            "a0": vec(task.a0),
            "e1": vec(task.e1),
            "e2": vec(task.e2),
            "path": {"kind": "circle3", "center": vec(center), "radius": 0.05, "normal": [0.0, 0.0, 1.0], "u": vec(path.u), "v": vec(path.v)},
            "roots": roots,
            "scan": scan,
        }
    )
    for r in roots:
        assert r["sigma_min_along"] >= 0.05, r["sigma_min_along"]
    return d


def write_waypoints(robot, q0):
    p0, r0, _, _ = robot.motion(q0)
    lines = []
    for k in range(8):
        th = 2.0 * math.pi * k / 8
        if k == 0:
            p, rv = p0, pin.log3(r0)
        else:
            p = p0 + np.array([0.05 * (math.cos(th) - 1.0), 0.05 * math.sin(th), 0.02 * math.sin(2.0 * th)])
            rk = r0 @ pin.exp3(np.array([0.25 * math.sin(th), 0.15 * (1.0 - math.cos(th)), 0.0]))
            rv = pin.log3(rk)
        lines.append(",".join(repr(float(x)) for x in list(p) + list(rv)))
    write_text(
        WAYPOINTS_CSV,
        "# A 5 cm loop of the Panda's tool centre point with 2 cm of height, tilting the tool by up to 0.3 rad\n"
        "# (scripts/pinocchio_tasks.py): 8 waypoints, base frame, metres and rotation vectors, passed at equal times.\n"
        "x,y,z,rx,ry,rz\n" + "\n".join(lines) + "\n",
    )


def read_waypoints():
    pts, rvs = [], []
    with open(WAYPOINTS_CSV) as f:
        body = [ln for ln in f if not ln.startswith("#")]
    reader = csv.reader(body)
    assert next(reader) == ["x", "y", "z", "rx", "ry", "rz"]
    for row in reader:
        vals = [float(x) for x in row]
        pts.append(vals[:3])
        rvs.append(vals[3:])
    return pts, rvs


def check_orientation_path(path):
    """J_r against pin.Jexp3; ω, α against Richardson central differences."""
    worst = [0.0, 0.0, 0.0, 0.0]
    for t in PATH_TIMES + [0.2, 0.47, 0.77]:
        s, ds, _ = path.rot.eval(t)
        jr, _ = jr_and_dot(s, ds)
        worst[0] = max(worst[0], float(np.max(np.abs(jr - pin.Jexp3(s)))))
        if t == 0.0:
            continue  # differences would straddle the knot at 0 (the jerk jumps there)

        def om_fd(h):
            ra, _, _ = path.orientation(t + h)
            rb, _, _ = path.orientation(t - h)
            return pin.log3(ra @ rb.T) / (2 * h)

        def al_fd(h):
            return (path.orientation(t + h)[1] - path.orientation(t - h)[1]) / (2 * h)

        def dp_fd(h):
            return (path.eval(t + h)[0] - path.eval(t - h)[0]) / (2 * h), (path.eval(t + h)[1] - path.eval(t - h)[1]) / (2 * h)

        h = 1e-3
        _, om, al = path.orientation(t)
        om_r = (4 * om_fd(h / 2) - om_fd(h)) / 3
        al_r = (4 * al_fd(h / 2) - al_fd(h)) / 3
        worst[1] = max(worst[1], float(np.max(np.abs(om_r - om))))
        worst[2] = max(worst[2], float(np.max(np.abs(al_r - al))))
        (v1, a1), (v2, a2) = dp_fd(h), dp_fd(h / 2)
        _, dp, ddp = path.eval(t)
        worst[3] = max(worst[3], float(np.max(np.abs((4 * v2 - v1) / 3 - dp))), float(np.max(np.abs((4 * a2 - a1) / 3 - ddp))))
    print(f"  orientation path checks: |J_r − Jexp3| {worst[0]:.1e}, ω vs FD {worst[1]:.1e}, α vs FD {worst[2]:.1e}, ṗ/p̈ vs FD {worst[3]:.1e}")
    assert worst[0] < 1e-14 and worst[1] < 1e-9 and worst[2] < 1e-9 and worst[3] < 1e-9, worst
    # the spline against scipy's periodic cubic spline
    ts = np.linspace(0.0, path.T, 8 + 1)
    for spl in (path.pos, path.rot):
        ys = np.vstack([spl.y, spl.y[:1]])
        ref = CubicSpline(ts, ys, bc_type="periodic")
        for t in np.linspace(0.0, path.T, 37)[:-1]:
            y, dy, ddy = spl.eval(t)
            assert max(np.max(np.abs(y - ref(t))), np.max(np.abs(dy - ref(t, 1))), np.max(np.abs(ddy - ref(t, 2)))) < 1e-12
    return worst


def problem_b():
    robot = Robot(PANDA, "panda_hand_tcp")
    write_waypoints(robot, np.array(PANDA_Q0_B))
    pts, rvs = read_waypoints()
    assert all(np.linalg.norm(r) < math.pi - 0.2 for r in rvs)
    path = WaypointPath(pts, rvs, 1.0)
    q0, res, it = project(robot, PANDA_Q0_B, np.array(pts[0]), path.R0)
    print(f"  panda start posture projected onto waypoint 0: {it} steps, moved {np.max(np.abs(q0 - PANDA_Q0_B)):.1e}")
    worst = check_orientation_path(path)
    task = Task(robot, path, "pose", q0)
    roots, scan = solve_problem(task, "panda_tilt_waypoints")
    d = common(task, "panda_tilt_waypoints", PANDA, "panda_hand_tcp")
    samples = []
    for t in PATH_TIMES:
        p, dp, ddp = path.eval(t)
        rot, om, al = path.orientation(t)
        samples.append({"t": t, "position": vec(p), "velocity": vec(dp), "acceleration": vec(ddp), "rotation": rows(rot), "omega": vec(om), "alpha": vec(al)})
    d.update(
        {
            "seed": PANDA_Q0_B,
            "path": {
                "kind": "waypoints",
                "file": WAYPOINTS_CSV,
                "waypoints": [p + r for p, r in zip(pts, rvs)],
                "R0": rows(path.R0),
                "s_knots": [vec(s) for s in path.s_knots],
                "samples": samples,
                "djr_dt": "analytic (power series of the coefficients)",
                "checks": {"jr_vs_Jexp3": worst[0], "omega_vs_fd": worst[1], "alpha_vs_fd": worst[2], "position_derivatives_vs_fd": worst[3]},
            },
            "roots": roots,
            "scan": scan,
        }
    )
    return d


def problem_c():
    with open("data/panda-circle.toml", "rb") as f:
        spec = tomllib.load(f)
    robot = Robot(PANDA, spec["tip"])
    cx, cy, cz, rad = spec["circle3"]
    path = Circle3([cx, cy, cz], rad, spec["normal"], spec["period"])
    seed = np.array(spec["seed"])
    _, r_seed, _, _ = robot.motion(seed)
    q0, res, it = project(robot, seed, path.eval(0.0)[0], r_seed, damping=1e-6)
    print(f"  panda circle start from the seed: {it} steps, residual {res:.1e}, moved {np.max(np.abs(q0 - seed)):.3f}")
    task = Task(robot, path, spec["task_space"], q0, WEIGHTS_C)
    roots, scan = solve_problem(task, "panda_weighted")
    d = common(task, "panda_weighted", PANDA, spec["tip"])
    d.update(
        {
            "problem_file": "data/panda-circle.toml",
            "seed": vec(seed),
            "held_rotation": rows(r_seed),
            "projection_residual": res,
            "path": {"kind": "circle3", "center": [cx, cy, cz], "radius": rad, "normal": vec(spec["normal"]), "u": vec(path.u), "v": vec(path.v)},
            "roots": roots,
            "scan": scan,
        }
    )
    return d


def ur5_kinematics():
    robot = Robot(UR5, "tool0", UR5_TCP)
    rng = np.random.default_rng(SEED)
    states = []
    for _ in range(10):
        q = robot.lower + (robot.upper - robot.lower) * rng.random(robot.n)
        v = rng.uniform(-2.0, 2.0, robot.n)
        p, rot, j6, a6 = robot.motion(q, v)
        a0 = rot @ np.array([0.0, 0.0, 1.0])
        e1, e2 = axis_basis(a0)
        e = np.vstack([e1, e2])
        j = np.vstack([j6[:3], e @ j6[3:]])
        jdq = np.concatenate([a6[:3], e @ a6[3:]])
        assert np.all(np.isfinite(j)) and np.all(np.isfinite(jdq)) and np.all(np.isfinite(p))
        states.append({"q": vec(q), "qd": vec(v), "position": vec(p), "rotation": rows(rot), "a0": vec(a0), "e1": vec(e1), "e2": vec(e2), "jacobian": rows(j), "jdot_qd": vec(jdq)})
    return {"urdf": UR5, "tip": "tool0", "tcp": UR5_TCP, "tool_axis": [0.0, 0.0, 1.0], "joints": robot.joints, "states": states}


def main():
    t0 = time.time()
    out = {
        "generator": "scripts/pinocchio_tasks.py, pinocchio " + pin.__version__,
        "conventions": {
            "frames": "tool frame cyclik_tool = tip frame placement * SE3(exp3(tcp[3:]), tcp[:3]); LOCAL_WORLD_ALIGNED; J rows linear then angular (axis: e1.w, e2.w)",
            "jdot_qd": "getFrameClassicalAcceleration at qdd = 0 (linear, angular; axis: e1.alpha, e2.alpha)",
            "qd0": "qd0 = W^-1 J^T (J W^-1 J^T)^-1 xd(0) + N mu; N unit null vector of J(q0), largest-magnitude entry positive",
            "mu_spec": "-N . qd0: the mu of docs/method.md, qd0 = pinv(J) xd(0) - N mu (unweighted pseudo-inverse, same N)",
            "closure_residual": "N . (q(T) - q0)",
            "cost": "integral over [0, T] of 0.5 qd^T W qd",
            "integrator": {"method": "DOP853 (scipy solve_ivp)", "rtol": RTOL, "atol": RTOL, "pieces": "[0, T/2], [T/2, T] for circles; every knot interval for waypoints"},
        },
        "problems": [],
    }
    print("ur5_axis_kinematics", flush=True)
    out["ur5_axis_kinematics"] = ur5_kinematics()
    for fn in (problem_a, problem_b, problem_c):
        print(fn.__name__, flush=True)
        out["problems"].append(fn())
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    write_json(OUT, out)
    print(f"wrote {WAYPOINTS_CSV} and {OUT} ({time.time() - t0:.0f} s)")


if __name__ == "__main__":
    sys.exit(main())
