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
    r = cyclik.Problem(lower=[-3, -3, -3], upper=[3, -0.45, 3], limits="report").solve()
    assert abs(r.cost - free) <= 1e-6 * free


def test_bad_limits_raise_one_line():
    with pytest.raises(ValueError, match="lower/upper"):
        cyclik.Problem(lower=[-3, -3, -3]).solve()
    with pytest.raises(ValueError):
        cyclik.Problem(limits="sometimes")
