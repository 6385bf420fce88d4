"""Joint limits from Python: the same respect as the command line, checked
against the direct-collocation reference (tests/fixtures/casadi_limits.json
of the command line's crate)."""
import json
import pathlib

import numpy as np
import pytest

import cyclik

FIXTURE = (
    pathlib.Path(__file__).resolve().parents[2]
    / "cyclik-cli"
    / "tests"
    / "fixtures"
    / "casadi_limits.json"
)


def test_respect_is_the_constrained_optimum_and_report_the_free_one():
    ref = json.loads(FIXTURE.read_text())
    bounded = ref["cases"]["bounded"]["richardson_cost"]
    free = ref["cases"]["unconstrained"]["richardson_cost"]
    p = cyclik.Problem(lower=[-3, -3, -3], upper=[3, -0.45, 3])
    s = p.solve()
    assert abs(s.cost - bounded) <= 1e-6 * bounded
    q = np.asarray(s.trajectory(np.linspace(0.0, 1.0, 2001))["q"])
    assert q[:, 1].max() <= -0.45 + 1e-9
    assert s.limits == "respect"
    assert abs(s.unconstrained_cost - free) <= 1e-6 * free
    assert s.max_limit_violation <= 1e-9
    (a,) = s.active_limits
    assert (a["joint"], a["side"]) == ("q2", "upper")
    assert a["enter"] < a["leave"]
    r = cyclik.Problem(lower=[-3, -3, -3], upper=[3, -0.45, 3], limits="report").solve()
    assert abs(r.cost - free) <= 1e-6 * free
    assert r.unconstrained_cost is None
    assert r.max_limit_violation > 0.1
    assert cyclik.Problem().solve().max_limit_violation is None


def test_periodic_and_extremals_respect_the_limits_as_the_command_line_does():
    bounds = dict(lower=[-3, -3, -3], upper=[3, -0.45, 3])
    free = cyclik.Problem().periodic()
    p = cyclik.Problem(**bounds).periodic()
    assert p.cost > free.cost
    assert abs(p.unconstrained_cost - free.cost) <= 1e-12 * free.cost
    assert p.kind == "minimum"
    assert p.qd_mismatch_norm < 1e-8
    q = np.asarray(p.trajectory(np.linspace(0.0, 1.0, 2001))["q"])
    assert q[:, 1].max() <= -0.45 + 1e-9
    assert p.active_limits[0]["joint"] == "q2"
    ref = json.loads(FIXTURE.read_text())["cases"]["bounded"]["richardson_cost"]
    ex = cyclik.Problem(**bounds).extremals()
    (best,) = [e for e in ex if e.is_global]
    assert abs(best.cost - ref) <= 1e-6 * ref
    assert best.unconstrained_cost < best.cost
    others = [e for e in ex if not e.is_global]
    assert others and all(e.max_limit_violation > 0.1 for e in others)


def test_bad_limits_raise_one_line():
    with pytest.raises(ValueError, match="lower/upper"):
        cyclik.Problem(lower=[-3, -3, -3]).solve()
    with pytest.raises(ValueError):
        cyclik.Problem(limits="sometimes")


def test_periodic_respects_the_limits_above_redundancy_one():
    # a 4-link arm (redundancy 2): the same motion inside as the command line
    p = cyclik.Problem(links=[2, 2, 2, 2], lower=[-3] * 4, upper=[3, -0.05, 3, 3])
    s = p.periodic()
    assert s.limits == "respect"
    assert s.cost > s.unconstrained_cost
    assert [(a["joint"], a["side"]) for a in s.active_limits] == [("q2", "upper")]
    q = np.asarray(s.trajectory(np.linspace(0.0, 1.0, 4001))["q"])
    assert q[:, 1].max() <= -0.05 + 1e-9
    assert np.allclose(q[-1], q[0], atol=1e-9)


def test_solve_tries_the_other_extremals_when_its_own_has_none_inside():
    # from mu0 = 4.9 the free extremal winds joint 2 past its bound; the
    # result is the one inside from the winding-0 extremal, as from mu0 = 0
    p = cyclik.Problem(lower=[-3, -3, -3], upper=[3, -0.45, 3])
    near = p.solve()
    s = p.solve(mu0=[4.9])
    assert abs(s.cost - near.cost) <= 1e-9 * near.cost
    # the price of the limits against the extremal the motion came from
    assert near.unconstrained_cost == pytest.approx(s.unconstrained_cost, rel=1e-9)
    assert s.max_limit_violation <= 1e-9
    with pytest.raises(RuntimeError, match="nor from any of the other 4 extremals"):
        cyclik.Problem(lower=[-3, -3, -1.36], upper=[3, 3, -1.26]).solve()
