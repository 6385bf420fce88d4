"""cyclik: globally optimal motion of a redundant arm through a cyclic task.

The Python face of the cyclik Rust crates. A :class:`Problem` takes the keys
of a problem file (the defaults are the paper's Task 1 from posture A, the
joint-velocity cost); its methods are the command line's commands::

    >>> import cyclik
    >>> sol = cyclik.Problem().solve()
    >>> round(float(sol.mu[0]), 6), sol.iterations
    (-0.03451, 8)

Vectors go in as any array-like and come out as numpy arrays. Bad input raises
``ValueError`` with the one line the command line prints; a search that fails
raises :class:`SearchFailed` (a ``RuntimeError``) carrying what it reached.
Long computations release the GIL.
"""

from ._cyclik import (
    Extremal,
    PeriodicSolution,
    Problem,
    SearchFailed,
    Solution,
    __version__,
    default_h_tol,
)

__all__ = [
    "Extremal",
    "PeriodicSolution",
    "Problem",
    "SearchFailed",
    "Solution",
    "__version__",
    "default_h_tol",
]
