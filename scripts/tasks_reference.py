"""Reusable parts of scripts/pinocchio_tasks.py (see its docstring for the
conventions): the reduced robot with the tool frame cyclik_tool, the tool-frame
kinematics (p, R, J, J̇q̇ LOCAL_WORLD_ALIGNED; the axis basis e1, e2), the paths
of docs/SPATIAL.md (3-D circle, closed periodic cubic spline, waypoint
orientation with the analytic d/dt J_r), and the optimisation of
docs/method.md: the Euler–Lagrange integration of a task (shooting on μ) and
the scan and Brent refinement of the closure residual's roots.
"""
import math
import time

import numpy as np
import pinocchio as pin
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

RTOL = 1e-13
SCAN_RTOL = 1e-10
MU_RANGE = (-6.0, 6.0)
SAMPLES = 241

def hat(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


# ---------------------------------------------------------------- robot ----


def chain_joints(model, tip_frame):
    """Joint ids on the path from the universe to the tip frame's joint."""
    j = model.frames[model.getFrameId(tip_frame)].parentJoint
    ids = []
    while j != 0:
        ids.append(j)
        j = model.parents[j]
    return set(ids)


class Robot:
    """The reduced model with the tool frame 'cyclik_tool' added."""

    def __init__(self, urdf, tip, tcp=None):
        full = pin.buildModelFromUrdf(urdf)
        keep = chain_joints(full, tip)
        lock = [j for j in range(1, full.njoints) if j not in keep]
        model = pin.buildReducedModel(full, lock, pin.neutral(full)) if lock else full
        tip_id = model.getFrameId(tip)
        tipf = model.frames[tip_id]
        tcp = [0.0] * 6 if tcp is None else list(tcp)
        off = pin.SE3(pin.exp3(np.array(tcp[3:])), np.array(tcp[:3]))
        frame = pin.Frame(
            "cyclik_tool", tipf.parentJoint, tip_id, tipf.placement * off, pin.FrameType.OP_FRAME
        )
        self.fid = model.addFrame(frame)
        self.model = model
        self.data = model.createData()
        self.n = model.nv
        self.zero = np.zeros(self.n)
        self.joints = [model.names[j] for j in range(1, model.njoints)]
        self.locked = [full.names[j] for j in lock]
        self.lower = np.array(model.lowerPositionLimit)
        self.upper = np.array(model.upperPositionLimit)
        self.tcp = tcp

    def motion(self, q, v=None):
        """p, R, J (6×n), J̇q̇ (6) of the tool frame, LOCAL_WORLD_ALIGNED."""
        m, d = self.model, self.data
        v = self.zero if v is None else v
        pin.forwardKinematics(m, d, q, v, self.zero)
        pin.computeJointJacobians(m, d)
        pl = pin.updateFramePlacement(m, d, self.fid)
        jac = pin.getFrameJacobian(m, d, self.fid, pin.LOCAL_WORLD_ALIGNED)
        acc = pin.getFrameClassicalAcceleration(m, d, self.fid, pin.LOCAL_WORLD_ALIGNED)
        jdq = np.concatenate([acc.linear, acc.angular])
        return pl.translation.copy(), pl.rotation.copy(), jac, jdq


def axis_basis(a0):
    """e1, e2 of docs/SPATIAL.md for the held axis a0."""
    c = np.cross(a0, [1.0, 0.0, 0.0])
    if np.linalg.norm(c) < 1e-6:
        c = np.cross(a0, [0.0, 1.0, 0.0])
    e1 = c / np.linalg.norm(c)
    return e1, np.cross(a0, e1)


# ---------------------------------------------------------------- paths ----


class Circle3:
    """p(t) = c − R cos(2πt/T) u − R sin(2πt/T) v (docs/SPATIAL.md)."""

    def __init__(self, center, radius, normal, period):
        nn = np.array(normal, float)
        nn = nn / np.linalg.norm(nn)
        u = np.cross([0.0, 0.0, 1.0], nn)
        u = np.array([1.0, 0.0, 0.0]) if np.linalg.norm(u) < 1e-6 else u / np.linalg.norm(u)
        self.c, self.r, self.u, self.v, self.T = np.array(center, float), radius, u, np.cross(nn, u), period
        self.normal = nn

    def pieces(self):
        return [(0.0, 0.5 * self.T, None), (0.5 * self.T, self.T, None)]

    def eval(self, t, piece=None):
        w = 2.0 * math.pi / self.T
        c, s = math.cos(w * t), math.sin(w * t)
        p = self.c - self.r * c * self.u - self.r * s * self.v
        dp = w * self.r * (s * self.u - c * self.v)
        ddp = w * w * self.r * (c * self.u + s * self.v)
        return p, dp, ddp


class PeriodicSpline:
    """Closed periodic C² cubic spline through y_0..y_{N−1} at t_k = kT/N."""

    def __init__(self, ys, period):
        ys = np.array(ys, float)
        nk = ys.shape[0]
        self.y, self.N, self.T, self.h = ys, nk, period, period / nk
        a = np.zeros((nk, nk))
        for k in range(nk):
            a[k, k] = 4.0
            a[k, (k - 1) % nk] += 1.0
            a[k, (k + 1) % nk] += 1.0
        rhs = 6.0 / self.h**2 * (np.roll(ys, -1, axis=0) - 2.0 * ys + np.roll(ys, 1, axis=0))
        self.M = np.linalg.solve(a, rhs)  # second derivatives at the knots

    def pieces(self):
        return [(k * self.h, (k + 1) * self.h if k + 1 < self.N else self.T, k) for k in range(self.N)]

    def interval(self, t):
        tt = t % self.T
        return min(int(math.floor(tt / self.h)), self.N - 1), tt

    def eval(self, t, k=None):
        """y, y', y'' at t, on interval k (by default the one holding t mod T)."""
        if k is None:
            k, t = self.interval(t)
        h = self.h
        k1 = (k + 1) % self.N
        y0, y1, m0, m1 = self.y[k], self.y[k1], self.M[k], self.M[k1]
        tau = t - k * h
        a, b = (h - tau) / h, tau / h
        y = a * y0 + b * y1 + ((a**3 - a) * m0 + (b**3 - b) * m1) * h * h / 6.0
        dy = (y1 - y0) / h + (-(3.0 * a * a - 1.0) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0
        ddy = a * m0 + b * m1
        return y, dy, ddy


def _series(x, denom_offset, deriv, terms=30):
    """Σ_k (−1)^k x^k/(2k+offset)! or its x-derivative."""
    total, xk = 0.0, 1.0
    for k in range(terms):
        if deriv:
            if k >= 1:
                total += (-1) ** k * k * xk / math.factorial(2 * k + denom_offset)
                xk *= x
        else:
            total += (-1) ** k * xk / math.factorial(2 * k + denom_offset)
            xk *= x
    return total


def jr_and_dot(s, ds):
    """The right Jacobian J_r(s) of exp and its time derivative along ṡ."""
    x = float(s @ s)
    a = _series(x, 2, False)  # (1 − cos θ)/θ²
    b = _series(x, 3, False)  # (θ − sin θ)/θ³
    da = _series(x, 2, True)  # d a / d(θ²)
    db = _series(x, 3, True)
    S, dS = hat(s), hat(ds)
    xdot = 2.0 * float(s @ ds)
    jr = np.eye(3) - a * S + b * S @ S
    djr = -da * xdot * S - a * dS + db * xdot * S @ S + b * (dS @ S + S @ dS)
    return jr, djr


class WaypointPath:
    """Positions and orientations through waypoints (docs/SPATIAL.md)."""

    def __init__(self, points, rotvecs, period):
        self.R0 = pin.exp3(np.array(rotvecs[0], float))
        self.s_knots = [pin.log3(self.R0.T @ pin.exp3(np.array(r, float))) for r in rotvecs]
        assert all(np.linalg.norm(s) < math.pi for s in self.s_knots)
        self.pos = PeriodicSpline(points, period)
        self.rot = PeriodicSpline(self.s_knots, period)
        self.T = period

    def pieces(self):
        return self.pos.pieces()

    def eval(self, t, k=None):
        return self.pos.eval(t, k)

    def orientation(self, t, k=None):
        """R(t), ω(t), α(t), base frame."""
        s, ds, dds = self.rot.eval(t, k)
        rot = self.R0 @ pin.exp3(s)
        jr, djr = jr_and_dot(s, ds)
        wb = jr @ ds
        return rot, rot @ wb, rot @ (djr @ ds + jr @ dds)


# ---------------------------------------------------------------- tasks ----


class Task:
    """Pose (held or waypoint orientation) or axis task on a path."""

    def __init__(self, robot, path, kind, q0, weights=None):
        self.robot, self.path, self.kind = robot, path, kind
        self.q0 = np.array(q0, float)
        self.n = robot.n
        self.w = np.ones(self.n) if weights is None else np.array(weights, float)
        self.winv = 1.0 / self.w
        p, rot, _, _ = robot.motion(self.q0)
        self.R_held = rot
        if kind == "axis":
            self.m = 5
            self.a0 = rot @ np.array([0.0, 0.0, 1.0])
            self.e1, self.e2 = axis_basis(self.a0)
            self.E = np.vstack([self.e1, self.e2])
        else:
            self.m = 6
        self.waypoint_orientation = isinstance(path, WaypointPath)

    def jac(self, q, v=None):
        p, rot, j6, a6 = self.robot.motion(q, v)
        if self.kind == "axis":
            j = np.vstack([j6[:3], self.E @ j6[3:]])
            a = np.concatenate([a6[:3], self.E @ a6[3:]])
            return p, rot, j, a
        return p, rot, j6, a6

    def desired(self, t, k=None):
        """ẋ_d, ẍ_d."""
        _, dp, ddp = self.path.eval(t, k)
        if self.kind == "axis":
            return np.concatenate([dp, [0.0, 0.0]]), np.concatenate([ddp, [0.0, 0.0]])
        if self.waypoint_orientation:
            _, om, al = self.path.orientation(t, k)
            return np.concatenate([dp, om]), np.concatenate([ddp, al])
        return np.concatenate([dp, np.zeros(3)]), np.concatenate([ddp, np.zeros(3)])

    def start(self):
        _, _, j, _ = self.jac(self.q0)
        _, _, vt = np.linalg.svd(j)
        nvec = vt[-1].copy()
        if nvec[np.argmax(np.abs(nvec))] < 0:
            nvec = -nvec
        xd0, _ = self.desired(0.0, self.path.pieces()[0][2])
        wj = self.winv[:, None] * j.T
        qd_part = wj @ np.linalg.solve(j @ wj, xd0)
        self.N, self.qd_part, self.xd0, self.J0 = nvec, qd_part, xd0, j
        return nvec, qd_part

    def rhs(self, t, y, k):
        n = self.n
        q, v = y[:n], y[n : 2 * n]
        _, _, j, jdq = self.jac(q, v)
        _, xdd = self.desired(t, k)
        wj = self.winv[:, None] * j.T
        qdd = wj @ np.linalg.solve(j @ wj, xdd - jdq)
        return np.concatenate([v, qdd, [0.5 * float(v @ (self.w * v))]])

    def shoot(self, mu, rtol=RTOL, dense=False):
        n = self.n
        qd0 = self.qd_part + self.N * mu
        y = np.concatenate([self.q0, qd0, [0.0]])
        half, sols = None, []
        for t0, t1, k in self.path.pieces():
            sol = solve_ivp(self.rhs, (t0, t1), y, method="DOP853", rtol=rtol, atol=rtol, args=(k,), dense_output=dense)
            if sol.status != 0 or not np.all(np.isfinite(sol.y[:, -1])):
                return None
            y = sol.y[:, -1].copy()
            sols.append((t0, t1, k, sol))
            if abs(t1 - 0.5 * self.path.T) < 1e-15:
                half = y.copy()
        return {
            "qd0": qd0,
            "q_half": half[:n],
            "q_end": y[:n],
            "qd_end": y[n : 2 * n],
            "cost": y[2 * n],
            "residual": float(self.N @ (y[:n] - self.q0)),
            "sols": sols,
        }

    def tracking_error(self, q, t, k=None):
        """Position error and orientation / axis error at (q, t)."""
        p, rot, _, _ = self.jac(q)
        pd, _, _ = self.path.eval(t, k)
        ep = float(np.linalg.norm(p - pd))
        if self.kind == "axis":
            eo = float(np.linalg.norm(rot @ np.array([0.0, 0.0, 1.0]) - self.a0))
        elif self.waypoint_orientation:
            rd, _, _ = self.path.orientation(t, k)
            eo = float(np.linalg.norm(pin.log3(rd.T @ rot)))
        else:
            eo = float(np.linalg.norm(pin.log3(self.R_held.T @ rot)))
        return ep, eo


def project(robot, q, p_target, r_target, tol=1e-14, damping=1e-8, max_iter=200):
    """Damped least squares onto (p_target, r_target): e = [p_t − p; log(R_t Rᵀ)]."""
    q = np.array(q, float)
    for it in range(max_iter):
        p, rot, j, _ = robot.motion(q)
        e = np.concatenate([p_target - p, pin.log3(r_target @ rot.T)])
        if np.linalg.norm(e) <= tol:
            return q, float(np.linalg.norm(e)), it
        q = q + j.T @ np.linalg.solve(j @ j.T + damping**2 * np.eye(6), e)
    raise RuntimeError(f"projection failed: residual {np.linalg.norm(e)}")


# --------------------------------------------------------------- solving ----


def find_roots(task, label):
    t0 = time.time()
    mus = np.linspace(MU_RANGE[0], MU_RANGE[1], SAMPLES)
    g = []
    for mu in mus:
        r = task.shoot(mu, rtol=SCAN_RTOL)
        g.append(np.nan if r is None else r["residual"])
    g = np.array(g)
    print(f"  {label}: scan {time.time() - t0:.0f} s, failed shots {int(np.sum(~np.isfinite(g)))}", flush=True)
    roots = []

    def f(mu):
        r = task.shoot(mu)
        if r is None:
            raise RuntimeError("shot failed during refinement")
        return r["residual"]

    for i in range(SAMPLES - 1):
        if not (np.isfinite(g[i]) and np.isfinite(g[i + 1])):
            continue
        if g[i] == 0.0 or g[i] * g[i + 1] < 0:
            lo, hi = mus[i], mus[i + 1]
            flo, fhi = f(lo), f(hi)
            if flo * fhi > 0:  # the scan's sign change was not confirmed at RTOL
                print(f"  {label}: unconfirmed sign change in [{lo}, {hi}]")
                continue
            mu = brentq(f, lo, hi, xtol=1e-15, rtol=1e-15, maxiter=200)
            roots.append(mu)
    print(f"  {label}: {len(roots)} roots {roots} ({time.time() - t0:.0f} s)", flush=True)
    return roots, mus, g
