"""The Python package against the numbers of the Rust tests (the paper's
section IV, crates/cyclik-periodic/tests/it/paper.rs and beyond.rs)."""

import math
from pathlib import Path

import numpy as np
import pytest

import cyclik

ROOT = Path(__file__).resolve().parents[3]
FOUR_LINK_Q0 = [0.8267, -0.7205, -1.1012, -1.2279]


@pytest.fixture(scope="module")
def task1():
    return cyclik.Problem()


@pytest.fixture(scope="module")
def solution_a(task1):
    return task1.solve(method="gradient")


def test_solution_a(solution_a):
    s = solution_a
    assert s.converged is True
    assert s.method == "gradient" and s.stop == "converged"
    assert abs(s.mu[0] - -0.03451039) < 1e-6
    assert abs(s.cost - 2.6339636) < 1e-6
    assert abs(np.linalg.norm(s.qd_mismatch) - 0.109503) < 1e-5
    assert abs(s.qd_mismatch_norm - 0.109503) < 1e-5
    assert s.iterations == 8
    assert s.shots >= 9
    assert s.winding == 0
    assert s.h <= cyclik.default_h_tol(1e-10)
    assert s.history.shape == (s.iterations + 1,)
    for name in ["mu", "q0", "qd0", "q1", "qd1", "e", "nte", "qd_mismatch"]:
        assert isinstance(getattr(s, name), np.ndarray), name
    assert s.mu.shape == (1,) and s.q0.shape == (3,) and s.e.shape == (3,)
    assert isinstance(s.h, float) and isinstance(s.cost, float)
    assert isinstance(s.iterations, int) and isinstance(s.shots, int)
    assert np.allclose(s.q0, [0.78539528, -0.84882415, -1.31432019], atol=1e-7)
    assert np.allclose(s.e, s.q1 - s.q0, atol=1e-15)
    assert "converged=True" in repr(s)


def test_solution_b(task1):
    b = task1.solve(mu0=5)
    assert abs(b.mu[0] - 4.8827088) < 1e-5
    assert abs(b.cost - 42.452215) < 1e-5
    assert b.winding == 1
    # μ0 as a list or an array is the same
    assert task1.solve(mu0=[5.0]).mu[0] == b.mu[0]
    assert task1.solve(mu0=np.array([5.0])).mu[0] == b.mu[0]


def test_kinetic_optimum():
    k = cyclik.Problem(cost="kinetic").solve()
    assert abs(k.mu[0] - 0.0096894) < 1e-6
    assert abs(k.cost - 35.30476) < 1e-5
    n = cyclik.Problem(cost="kinetic").solve(method="newton")
    assert n.method == "newton" and abs(n.mu[0] - 0.0096894) < 1e-6 and n.shots <= 6


def test_a_four_link_arm_by_newton():
    p = cyclik.Problem(links=[3, 2.5, 2, 1], q0=FOUR_LINK_Q0)
    assert p.redundancy == 2 and p.dof == 4
    assert p.null_basis.shape == (4, 2)
    n = p.solve(mu0=[0, 0], method="newton", h_tol=1e-20)
    assert n.converged and n.method == "newton"
    assert n.mu.shape == (2,)
    assert n.h < 1e-18
    assert n.winding is None
    g = p.solve(mu0=[0, 0])
    assert g.converged
    assert np.allclose(g.qd0, n.qd0, atol=1e-5)


def test_negative_link_length_is_a_value_error():
    with pytest.raises(ValueError, match="link length 2 is -2.5") as info:
        cyclik.Problem(links=[3, -2.5, 2])
    # the command line's one line
    assert str(info.value) == "link length 2 is -2.5, it must be finite and positive"


@pytest.mark.parametrize(
    "kwargs, words",
    [
        (dict(q0=[0.7854, -0.8488]), "start posture q0"),
        (dict(cost="potential"), "cost"),
        (dict(tol=-1.0), "tol"),
        (dict(period=0.0), "period"),
        (dict(circle=[6, 0]), "circle"),
        (dict(circle=[6, 0, 1], ellipse=[6, 0, 1, 0.5]), "one of circle"),
        (dict(masses=[1, 1]), "mass"),
        (dict(circle=[60, 0, 1]), "workspace"),
    ],
)
def test_bad_problems_are_value_errors(kwargs, words):
    with pytest.raises(ValueError, match=words) as info:
        cyclik.Problem(**kwargs)
    assert "\n" not in str(info.value)


def test_bad_arguments_are_value_errors(task1):
    with pytest.raises(ValueError, match="mu0"):
        task1.solve(mu0=[0, 0])
    with pytest.raises(ValueError, match="method"):
        task1.solve(method="bisection")
    with pytest.raises(ValueError, match="sigma"):
        task1.solve(sigma=1.5)
    with pytest.raises(ValueError, match="mu range"):
        task1.sweep(mu_min=1, mu_max=-1, samples=3)
    with pytest.raises(ValueError, match="samples"):
        task1.sweep(samples=1)
    with pytest.raises(ValueError, match="samples"):
        task1.extremals(samples=2)
    with pytest.raises(ValueError, match="cycles"):
        task1.drift(cycles=0)
    with pytest.raises(ValueError, match="times"):
        task1.trajectory(0.0, [0.5, 0.1])
    with pytest.raises(ValueError, match="q has 2 entries, expected 3"):
        task1.inspect([0.1, 0.2])
    four = cyclik.Problem(links=[3, 2.5, 2, 1], q0=FOUR_LINK_Q0)
    with pytest.raises(ValueError, match="redundancy"):
        four.sweep(samples=3)
    # (extremals takes a vector mu: test_a_vector_mu_has_extremals_by_newton_from_seeds)
    with pytest.raises(ValueError, match="samples"):
        four.extremals(samples=2)


def test_a_failing_search_raises_search_failed():
    p = cyclik.Problem(max_steps=20)
    with pytest.raises(cyclik.SearchFailed) as info:
        p.solve()
    e = info.value
    assert isinstance(e, RuntimeError)
    assert "step budget of 20 exceeded" in str(e)
    assert isinstance(e.mu, np.ndarray) and list(e.mu) == [0.0]
    assert math.isnan(e.h)
    assert e.stop == "the first shot failed"
    assert e.solution is None
    assert e.failure["kind"] == "step_budget"
    assert e.failure["max_steps"] == 20
    assert 0.0 < e.failure["t"] < 1.0


def test_a_search_out_of_iterations_carries_its_partial_solution(task1):
    with pytest.raises(cyclik.SearchFailed) as info:
        task1.solve(mu0=5, max_iterations=2, method="gradient")
    e = info.value
    assert "did not converge" in str(e)
    assert "iterations" in e.stop
    assert e.h > 0 and e.mu.shape == (1,)
    s = e.solution
    assert isinstance(s, cyclik.Solution)
    assert s.converged is False and s.iterations == 2
    assert s.mu[0] == e.mu[0] and s.h == e.h


def test_sweep_shapes_and_nan_for_failed_samples(task1):
    sw = task1.sweep(samples=21)
    assert set(sw) == {"mu", "h", "cost", "status"}
    for k in ["mu", "h", "cost"]:
        assert isinstance(sw[k], np.ndarray) and sw[k].shape == (21,)
    assert len(sw["status"]) == 21 and all(s == "ok" for s in sw["status"])
    w = task1.manipulability
    assert sw["mu"][0] == -w and sw["mu"][-1] == w
    assert np.all(np.isfinite(sw["h"])) and np.all(sw["cost"] > 0)
    # a step budget that some shots exceed: those samples are NaN with a status
    tight = cyclik.Problem(max_steps=60).sweep(mu_min=0, mu_max=12, samples=7)
    failed = [s != "ok" for s in tight["status"]]
    assert any(failed), tight["status"]
    assert all("step budget" in s for s, f in zip(tight["status"], failed) if f)
    assert np.array_equal(np.isnan(tight["h"]), np.array(failed))
    assert np.array_equal(np.isnan(tight["cost"]), np.array(failed))


def test_task_1_has_five_extremals_and_the_one_near_zero_is_global(task1):
    ex = task1.extremals(samples=401)
    mus = [e.mu[0] for e in ex]
    assert len(ex) == 5, mus
    for m, want in zip(mus, [-10.5, -5.0, 0.0, 5.0, 10.5]):
        assert abs(m - want) < 0.5, mus
    assert ex[2].is_global and sum(e.is_global for e in ex) == 1
    assert abs(ex[2].mu[0] - -0.03451039) < 1e-6
    assert abs(ex[3].mu[0] - 4.8827088) < 1e-5
    assert [e.winding for e in ex] == [-2, -1, 0, 1, 2]
    assert all(e.h <= cyclik.default_h_tol(1e-10) for e in ex)


def test_the_fully_periodic_optimum_has_no_velocity_jump(task1, solution_a):
    s = task1.periodic(g_tol=50.0 * 1e-20)
    assert s.converged and s.method == "periodic" and s.stop == "converged"
    assert s.qd_mismatch_norm < 1e-8
    assert s.h < 1e-18
    assert s.cost < solution_a.cost
    assert s.alpha.shape == (1,)


def test_drift_grows(task1):
    d = task1.drift(cycles=5)
    assert isinstance(d, np.ndarray) and d.shape == (5,)
    assert d[0] > 1e-3 and np.all(np.diff(d) > 0)


def test_trajectory_follows_the_path(task1, solution_a):
    times = np.linspace(0.0, 1.0, 51)
    y = task1.trajectory(solution_a.mu, times)
    assert isinstance(y, np.ndarray) and y.shape == (51, 7)
    assert np.allclose(y[0, :3], solution_a.q0) and np.allclose(y[0, 3:6], solution_a.qd0)
    assert y[0, 6] == 0.0 and abs(y[-1, 6] - solution_a.cost) < 1e-8
    assert np.allclose(y[-1, :3], solution_a.q1, atol=1e-9)
    # every row puts the tip on the circle (6, 0, 1), starting at (5, 0)
    tips = np.array([task1.inspect(row[:3])["position"] for row in y])
    assert np.allclose(tips[0], [5.0, 0.0], atol=1e-12)
    assert np.allclose(np.linalg.norm(tips - [6.0, 0.0], axis=1), 1.0, atol=1e-8)
    assert task1.trajectory(0.0, []).shape == (0, 7)
    # a float μ is the one-element μ
    assert np.array_equal(task1.trajectory(float(solution_a.mu[0]), times), y)


def test_inspect_jacobian_against_finite_differences(task1):
    q = np.array([0.7, -0.9, -1.2])
    qd = np.array([0.3, -0.2, 0.5])
    d = task1.inspect(q, qd)
    assert d["position"].shape == (2,) and d["jacobian"].shape == (2, 3)
    assert d["mass_matrix"].shape == (3, 3)
    for k in ["jdot_qd"]:
        assert d[k].shape == (2,)
    for k in ["coriolis", "gravity"]:
        assert d[k].shape == (3,)
    h = 1e-6
    for c in range(3):
        dq = np.zeros(3)
        dq[c] = h
        fd = (task1.inspect(q + dq)["position"] - task1.inspect(q - dq)["position"]) / (2 * h)
        assert np.allclose(fd, d["jacobian"][:, c], atol=1e-8), c
    # J̇q̇ is the derivative of J along q̇
    jp = task1.inspect(q + h * qd)["jacobian"]
    jm = task1.inspect(q - h * qd)["jacobian"]
    assert np.allclose((jp - jm) / (2 * h) @ qd, d["jdot_qd"], atol=1e-7)
    # the point-mass dynamics: M symmetric positive definite, T = ½q̇ᵀMq̇
    m = d["mass_matrix"]
    assert np.allclose(m, m.T) and np.all(np.linalg.eigvalsh(m) > 0)
    assert abs(d["kinetic_energy"] - 0.5 * qd @ m @ qd) < 1e-12
    # gravity G = ∂U/∂q with U = 9.81 Σ mᵢ yᵢ: the tip's y for the last link
    assert d["gravity"][2] == pytest.approx(9.81 * 2.0 * math.cos(q.sum()), rel=1e-12)
    assert d["manipulability"] > 0
    # qd defaults to zeros
    z = task1.inspect(q)
    assert np.all(z["jdot_qd"] == 0) and z["kinetic_energy"] == 0


def test_properties(task1):
    assert task1.redundancy == 1 and task1.dof == 3
    assert task1.start_posture.shape == (3,)
    assert np.allclose(task1.start_posture, [0.78539528, -0.84882415, -1.31432019], atol=1e-7)
    n = task1.null_basis
    assert n.shape == (3, 1)
    assert np.allclose(n[:, 0], [0.317, -0.644, 0.696], atol=1e-3)
    j = task1.inspect(task1.start_posture)["jacobian"]
    assert np.allclose(j @ n, 0, atol=1e-12)
    assert abs(task1.manipulability - 15.24) < 5e-3
    assert task1.cost == "velocity" and task1.tol == 1e-10 and task1.period == 1.0


def test_problem_files():
    p = cyclik.Problem.from_file(ROOT / "data" / "paper-task1-kinetic.toml")
    assert p.cost == "kinetic"
    assert abs(p.solve().mu[0] - 0.0096894) < 1e-6
    c = cyclik.Problem.from_file(str(ROOT / "data" / "paper-task1-posture-c.toml"))
    assert abs(c.solve().mu[0] - -0.0043524) < 1e-6
    with pytest.raises(ValueError, match="no-such-file.toml"):
        cyclik.Problem.from_file("no-such-file.toml")


def test_problem_file_errors_name_line_and_column(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text('links = [3, 2.5, 2]\nradius = 1\n')
    with pytest.raises(ValueError, match="line 2, column 1") as info:
        cyclik.Problem.from_file(f)
    assert "\n" not in str(info.value)
    # the TOML of a problem reads back as the same problem
    g = tmp_path / "good.toml"
    g.write_text(cyclik.Problem(cost="kinetic").to_toml())
    assert cyclik.Problem.from_file(g).cost == "kinetic"


def test_the_gil_is_released_during_a_sweep(task1):
    import threading
    import time

    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    try:
        time.sleep(0.01)
        t0 = time.perf_counter()
        task1.sweep(samples=2001)
        t1 = time.perf_counter()
    finally:
        stop.set()
        t.join()
    # the other thread kept running while Rust computed (it could not, were
    # the GIL held for the whole sweep)
    during = [x for x in ticks if t0 < x < t1]
    assert len(during) >= min(5, int((t1 - t0) / 0.004)), (len(during), t1 - t0)


def test_the_type_stubs_name_what_the_module_has():
    import ast

    stub = Path(cyclik.__file__).with_name("_cyclik.pyi")
    assert stub.exists() and stub.with_name("py.typed").exists()
    tree = ast.parse(stub.read_text())
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    objects = {
        "Problem": cyclik.Problem(),
        "Solution": cyclik.Problem().solve(),
        "Extremal": cyclik.Problem().extremals(samples=101)[0],
        "PeriodicSolution": cyclik.Problem().periodic(),
    }
    shot = {f.name for f in classes["_Shot"].body if isinstance(f, ast.FunctionDef)}
    for name, obj in objects.items():
        members = {f.name for f in classes[name].body if isinstance(f, ast.FunctionDef)}
        if name != "Problem":
            members |= shot
        for m in members - {"__init__"}:
            assert hasattr(obj, m), f"{name}.{m} is in the stubs, not in the module"
        public = {m for m in dir(obj) if not m.startswith("_")}
        assert public <= members, f"{name}: {public - members} missing from the stubs"
    for f in [n for n in tree.body if isinstance(n, ast.FunctionDef)]:
        assert callable(getattr(cyclik, f.name))


# --- a URDF arm: the Franka Panda of data/robots, as data/panda-circle.toml ---

PANDA = str(Path(__file__).resolve().parents[3] / "data" / "robots" / "panda.urdf")
READY = [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398]


def panda(**kw):
    return cyclik.Problem.from_urdf(
        PANDA, [0.40, 0.0, 0.45, 0.05], tip="panda_hand_tcp", seed=READY, **kw
    )


def test_the_panda_closes_its_cycle_with_newton():
    p = panda()
    assert p.redundancy == 1
    s = p.solve(method="newton", h_tol=1e-20)
    assert s.converged and s.h < 1e-20
    assert s.winding is None
    # the same extremal as the gradient search, and a periodic optimum
    g = p.solve()
    assert abs(g.mu[0] - s.mu[0]) < 1e-6
    assert p.periodic().converged


def test_the_panda_position_task_has_redundancy_four():
    p = panda(task_space="position")
    assert p.redundancy == 4
    assert p.solve(method="newton").converged


def test_panda_inspect_has_the_spatial_fields():
    d = panda().inspect(READY)
    assert d["jacobian"].shape == (6, 7)
    assert d["rotation"].shape == (3, 3)
    assert d["mass_matrix"].shape == (7, 7)
    m = d["mass_matrix"]
    assert abs(m - m.T).max() < 1e-12
    assert len(d["joints"]) == 7
    assert (d["base"], d["tip"]) == ("panda_link0", "panda_hand_tcp")
    lo, hi = d["limits"][3]
    assert abs(lo + 3.0718) < 1e-9 and abs(hi + 0.0698) < 1e-9


PR2 = str(Path(__file__).resolve().parents[3] / "data" / "robots" / "corpus" / "pr2.urdf")


def test_a_mimic_joint_follows_the_joint_it_mimics():
    # the PR2's arm to its left finger tip: 8 joints, the finger-tip joint
    # mimics the finger, so 7 coordinates (crates/cyclik-cli/tests/it/mimic.rs
    # checks the same solve against Pinocchio's mimic model)
    p = cyclik.Problem.from_urdf(
        PR2, [0.6977078407490775, -0.09449974546249201, 0.2894224283078225, 0.05],
        base="r_shoulder_pan_link", tip="r_gripper_l_finger_tip_link",
        q0=[0.3, 0.2, -1.2, 0.3, -0.8, 0.2, 0.2], limits="report",
    )
    assert p.redundancy == 1
    d = p.inspect([0.3, 0.2, -1.2, 0.3, -0.8, 0.2, 0.2])
    assert "r_gripper_l_finger_tip_joint" not in d["joints"] and len(d["joints"]) == 7
    assert d["mass_matrix"].shape == (7, 7)
    s = p.solve(method="newton")
    assert s.converged
    assert abs(s.cost - 2.32080939679) < 1e-8 * 2.33
    assert np.linalg.norm(s.q1 - s.q0) <= 1e-9


def test_a_periodic_search_that_fails_points_to_the_global_one():
    # the xarm7 of the corpus, kinetic cost: the search from its start
    # wanders along the self-motion set; the message names the way out
    xarm = str(Path(PR2).parent / "xarm7.urdf")
    p = cyclik.Problem.from_urdf(
        xarm, [-0.5734281199383026, -0.06971302504179798, 0.14637419755993547, 0.05],
        tip="link_eef", q0=[-2.579, 1.047, -0.46, 1.789, -1.124, 1.386, 1.294],
        cost="kinetic", limits="report",
    )
    with pytest.raises(cyclik.SearchFailed, match="global_search=True searches the whole"):
        p.periodic()
    assert p.periodic(global_search=True).converged


def test_a_urdf_error_is_a_value_error():
    with pytest.raises(ValueError, match="nowhere"):
        cyclik.Problem.from_urdf(PANDA, [0.4, 0.0, 0.45, 0.05], tip="nowhere")


def test_the_panda_on_an_ellipse_and_on_waypoints_in_space():
    e = cyclik.Problem.from_urdf(
        PANDA, ellipse3=[0.40, 0.0, 0.45, 0.08, 0.03], normal=[1, 0, 1],
        tip="panda_hand_tcp", seed=READY,
    )
    assert e.solve(method="newton").converged
    # equal semi-axes: the circle, to the bit
    c = panda().solve(method="newton")
    a = cyclik.Problem.from_urdf(
        PANDA, ellipse3=[0.40, 0.0, 0.45, 0.05, 0.05], tip="panda_hand_tcp", seed=READY
    ).solve(method="newton")
    assert (a.mu == c.mu).all() and a.cost == c.cost
    w = cyclik.Problem.from_file(str(Path(PANDA).parents[1] / "panda-waypoints.toml"))
    assert w.solve(method="newton").converged


def test_a_start_outside_the_joint_limits_raises_unless_allowed():
    q0 = panda().solve(method="newton").q0.copy()
    q0[6] = 3.0  # past panda_joint7's 2.8973; the tool centre point stays put
    with pytest.raises(ValueError, match="panda_joint7"):
        panda(q0=q0)
    with pytest.warns(UserWarning, match="panda_joint7"):
        p = panda(q0=q0, allow_outside_limits=True)
    assert p.solve(method="newton").converged


def test_the_default_solve_closes_the_motion(task1):
    # the paper's search alone stops at |q(T) - q(0)| ~ 1e-7: allclose says open
    g = task1.solve(method="gradient")
    s = task1.solve()
    assert s.method == "newton" and s.converged
    assert s.iterations == g.iterations + 1 and s.history.shape == (s.iterations + 1,)
    q = task1.trajectory(s.mu, np.array([0.0, 1.0]))[:, :3]
    assert np.allclose(q[-1], q[0], rtol=0, atol=1e-9)
    qg = task1.trajectory(g.mu, np.array([0.0, 1.0]))[:, :3]
    assert not np.allclose(qg[-1], qg[0], rtol=0, atol=1e-8)
    assert abs(s.mu[0] - g.mu[0]) < 1e-6


def test_extremals_of_a_robot_search_its_velocity_limited_range():
    # the kinetic extremal of the Panda's circle lies at mu = 0.314, far
    # outside +-manipulability (0.08)
    p = panda(cost="kinetic")
    found = [float(e.mu[0]) for e in p.extremals(samples=101)]
    assert any(abs(m - 0.3141404) < 1e-5 for m in found), found


def test_the_periodic_optimum_is_a_minimum_along_the_self_motion_set(task1):
    s = task1.periodic()
    assert s.converged and s.kind == "minimum" and s.descents == 0
    assert s.curvature.shape == (1,) and s.curvature[0] > 0
    assert s.constant_directions == 0


def test_a_vector_mu_has_extremals_by_newton_from_seeds():
    # redundancy 2: the zeros Newton reaches from mu = 0, the centre and the
    # lowest samples of H; the one solve finds among them
    four = cyclik.Problem(links=[3, 2.5, 2, 1])
    solved = four.solve(method="newton")
    ex = four.extremals(samples=51, seeds=4)
    assert ex and all(e.mu.shape == (2,) for e in ex)
    assert any(np.allclose(e.mu, solved.mu, atol=1e-6) for e in ex), [e.mu for e in ex]
    assert sum(e.is_global for e in ex) == 1
    with pytest.raises(ValueError, match="seeds: 0 is too few"):
        four.extremals(seeds=0)


# --- the one description of a problem: the keys of a problem file ---


def test_a_problem_takes_the_keys_of_a_problem_file():
    # no q0: found from the seed, as `cyclik solve --links 3,2.5,2,1` does
    four = cyclik.Problem(links=[3, 2.5, 2, 1])
    assert four.dof == 4 and four.solve().converged
    # numpy arrays and paths are taken as lists and strings
    a = cyclik.Problem(links=np.array([3.0, 2.5, 2.0]), start="given",
                       q0=np.array([0.7854, -0.8488, -1.3143]))
    assert (a.start_posture == cyclik.Problem().start_posture).all()
    p = cyclik.Problem(robot=Path(PANDA), circle3=[0.40, 0.0, 0.45, 0.05],
                       tip="panda_hand_tcp", seed=READY)
    q = panda()
    assert (p.start_posture == q.start_posture).all()
    # a robot says so, and has no planar links
    assert p.links is None and "robot='panda'" in repr(p) and "panda_hand_tcp" in repr(p)
    assert list(cyclik.Problem().links) == [3.0, 2.5, 2.0]


def test_a_wrong_key_is_named():
    with pytest.raises(ValueError, match="unknown field `link`"):
        cyclik.Problem(link=[3, 2, 1])
    with pytest.raises(ValueError, match="^cost: unknown variant `potential`"):
        cyclik.Problem(cost="potential")
    with pytest.raises(ValueError, match="^start: "):
        cyclik.Problem(start="anywhere")


def test_to_toml_round_trips_every_key(tmp_path):
    f = tmp_path / "p.toml"
    p = cyclik.Problem(links=[3, 2.5, 2, 1], masses=[1, 2, 3, 4], cost="kinetic",
                       tol=1e-9, period=2.0, max_steps=5000, seed=[0.1, 0.2, 0.3, 0.4])
    f.write_text(p.to_toml())
    back = cyclik.Problem.from_file(f)
    assert back.to_toml() == p.to_toml()
    assert (back.start_posture == p.start_posture).all() and back.period == 2.0


# --- a result's own motion, and the message a controller takes ---


def test_a_periodic_result_samples_its_own_motion():
    # the paper's arm: its fully periodic optimum starts away from posture A
    p = cyclik.Problem()
    ps = p.periodic()
    tr = ps.trajectory()
    assert tr["q"].shape == (101, 3) and tr["x"].shape == (101, 2)
    assert tr["joint_names"] == ["q1", "q2", "q3"] and tr["t"][-1] == 1.0
    # from the periodic start, not the problem's: the motion closes in q and q̇
    assert np.abs(tr["q"][0] - ps.q0).max() < 1e-12
    assert np.abs(tr["q"][0] - p.start_posture).max() > 1e-2
    assert np.abs(tr["q"][-1] - tr["q"][0]).max() < 1e-8
    assert np.abs(tr["qd"][-1] - tr["qd"][0]).max() < 1e-7
    # on the circle (6, 0, 1) at every sample
    t = tr["t"]
    circle = np.stack([6 - np.cos(2 * np.pi * t), -np.sin(2 * np.pi * t)], axis=1)
    assert np.abs(tr["x"] - circle).max() < 1e-7
    # a solve's motion is the problem's trajectory from its start, sample for sample
    s = p.solve()
    times = np.linspace(0, 1, 11)
    rows = p.trajectory(s.mu, times)
    mine = s.trajectory(times)
    assert (mine["q"] == rows[:, :3]).all() and (mine["qd"] == rows[:, 3:6]).all()
    assert panda().periodic().trajectory([0.0, 0.5])["joint_names"][6] == "panda_joint7"


def test_to_joint_trajectory_is_the_ros2_message():
    ps = panda().periodic()
    m = ps.to_joint_trajectory(rate=20, cycles=2)
    assert sorted(m) == ["header", "joint_names", "points"]
    assert m["header"]["frame_id"] == "panda_link0"
    assert len(m["points"]) == 2 * 20 + 1
    p = m["points"][20]
    assert sorted(p) == ["accelerations", "effort", "positions", "time_from_start", "velocities"]
    assert p["time_from_start"] == {"sec": 1, "nanosec": 0} and p["effort"] == []
    with pytest.raises(ValueError, match="rate"):
        ps.to_joint_trajectory(rate=-1)


def test_weights_and_a_tool_frame_are_keys_too():
    plain, four = cyclik.Problem().solve(method="newton"), cyclik.Problem(weights=[4, 4, 4]).solve(method="newton")
    assert abs(four.cost - 4 * plain.cost) < 1e-7 * four.cost
    assert abs(four.mu[0] - plain.mu[0]) < 1e-7
    with pytest.raises(ValueError, match="weights"):
        cyclik.Problem(weights=[1, 2])
    tool = panda(tcp=[0, 0, 0.05, 0, 0, 0])
    assert np.abs(tool.inspect(READY)["position"] - panda().inspect(READY)["position"]).max() > 0.04


def test_errors_speak_python_not_the_command_line():
    with pytest.raises(ValueError) as e:
        cyclik.Problem.from_urdf(PANDA, [0.4, 0.0, 0.45, 0.05])
    msg = str(e.value)
    assert "choose one with tip=" in msg and "--" not in msg, msg
    with pytest.raises(ValueError) as e:
        cyclik.Problem.from_urdf(
            PANDA, [0.4, 0.0, 0.45, 0.05], tip="panda_hand_tcp", q0=[3, 0, 0, -1.5, 0, 1.5, 0]
        )
    msg = str(e.value)
    assert "--" not in msg, msg
