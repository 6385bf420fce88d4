"""The tasks of real cells from Python: a tool frame, the tool-axis task,
start_at_tool, waypoints with an orientation to follow, given as a file or
as an array, against the Pinocchio reference the Rust tests use
(crates/cyclik-cli/tests/fixtures/pinocchio_tasks.json)."""

import json
from pathlib import Path

import numpy as np
import pytest

import cyclik

ROOT = Path(__file__).resolve().parents[3]
UR5 = str(ROOT / "data" / "robots" / "ur5.urdf")
PANDA = str(ROOT / "data" / "robots" / "panda.urdf")
FIXTURE = json.loads(
    (ROOT / "crates/cyclik-cli/tests/fixtures/pinocchio_tasks.json").read_text()
)
TILT = ROOT / "data" / "panda-tilt-waypoints.csv"


def problem(name):
    return next(p for p in FIXTURE["problems"] if p["name"] == name)


def torch(**kw):
    p = problem("ur5_axis")
    return cyclik.Problem.from_urdf(
        UR5,
        tip="tool0",
        tcp=p["tcp"],
        task_space="axis",
        circle3=[p["path"]["radius"]],
        start_at_tool=True,
        q0=p["q0"],
        tol=1e-12,
        **kw,
    )


def test_the_torch_on_its_axis_task_agrees_with_pinocchio():
    root = problem("ur5_axis")["roots"][0]
    s = torch().solve(method="newton")
    assert s.converged
    assert np.allclose(s.qd0, root["qd0"], rtol=0, atol=1e-8)
    assert abs(s.cost - root["cost"]) <= 1e-8 * root["cost"]
    tr = s.trajectory(np.linspace(0.0, 1.0, 11))
    # the axis rows' value (the axis's deviation) stays 0: the axis is held
    assert tr["x"].shape == (11, 5)
    assert np.abs(tr["x"][:, 3:]).max() < 1e-10
    assert np.allclose(tr["q"][5], root["q_half"], rtol=0, atol=1e-8)


def test_waypoints_as_an_array_are_the_file(tmp_path):
    rows = np.loadtxt(TILT, delimiter=",", comments="#", skiprows=3)
    assert rows.shape == (8, 6)
    q0 = problem("panda_tilt_waypoints")["q0"]
    kw = dict(tip="panda_hand_tcp", q0=q0, tol=1e-12)
    a = cyclik.Problem.from_urdf(PANDA, waypoints=rows, **kw).solve(method="newton")
    b = cyclik.Problem.from_urdf(PANDA, waypoints=str(TILT), **kw).solve(method="newton")
    assert a.converged and (a.mu == b.mu).all() and a.cost == b.cost
    root = problem("panda_tilt_waypoints")["roots"][0]
    assert abs(a.cost - root["cost"]) <= 1e-8 * root["cost"]
    # a list of lists too; its problem file carries the rows and reads back
    p = cyclik.Problem.from_urdf(PANDA, waypoints=rows.tolist(), **kw)
    f = tmp_path / "tilt.toml"
    f.write_text(p.to_toml())
    c = cyclik.Problem.from_file(str(f)).solve(method="newton")
    assert (c.mu == a.mu).all() and c.cost == a.cost


def test_bad_cell_keys_raise_one_line():
    with pytest.raises(ValueError, match="tool_axis"):
        torch(tool_axis=[0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="row 2 has 4 numbers"):
        cyclik.Problem.from_urdf(
            PANDA, tip="panda_hand_tcp", waypoints=[[0.3, 0, 0.5], [0.3, 0.1, 0.5, 1.0]]
        )
    with pytest.raises(ValueError, match="task_space"):
        cyclik.Problem.from_urdf(
            UR5, [0.5, 0.2, 0.1, 0.05], tip="tool0", tool_axis=[1.0, 0.0, 0.0]
        )


def test_period_auto_and_acceleration_limits_are_checked():
    # auto is the command line's solve and periodic; here it says so
    with pytest.raises(ValueError, match="auto"):
        cyclik.Problem(period="auto")
    with pytest.raises(ValueError, match="accel_limits"):
        cyclik.Problem(accel_limits=[1.0, 1.0])
    assert cyclik.Problem(accel_limits=[1.0, 2.0, 3.0], period=0.5).solve().converged
