"""Type stubs of the extension module cyclik._cyclik (re-exported by cyclik)."""

from os import PathLike
from typing import Any, Dict, List, Literal, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

FloatArray = npt.NDArray[np.float64]
ArrayLike = Union[Sequence[float], npt.NDArray[Any]]
Mu = Union[float, ArrayLike]

def default_h_tol(tol: float) -> float:
    """The default H tolerance of the searches: 1e6·tol² (1e-14 at tol 1e-10)."""

class SearchFailed(RuntimeError):
    """A search (or a shot) that failed, with what it reached."""

    mu: FloatArray
    """the μ reached (or started from; empty for drift)"""
    h: float
    """H there; NaN when no shot succeeded"""
    stop: str
    """why it stopped"""
    solution: Optional[Union["Solution", "PeriodicSolution"]]
    """the partial result, when the search got that far"""
    failure: Optional[Dict[str, Any]]
    """the failed shot: kind ("singular", "step_budget", "integration",
    "other"), t, q, manipulability, max_steps, message"""

class _Shot:
    """What one shot measured. A stub-only base: at run time Solution,
    PeriodicSolution and Extremal each have these attributes themselves."""

    @property
    def mu(self) -> FloatArray:
        """μ, the null-space parameter (length n − m)."""
    @property
    def q0(self) -> FloatArray:
        """q(t0), the projected start posture."""
    @property
    def qd0(self) -> FloatArray:
        """q̇(t0) = J⁺ẋ(t0) − Nμ."""
    @property
    def q1(self) -> FloatArray:
        """q(t1)."""
    @property
    def qd1(self) -> FloatArray:
        """q̇(t1)."""
    @property
    def e(self) -> FloatArray:
        """e = q(t1) − q(t0)."""
    @property
    def nte(self) -> FloatArray:
        """Nᵀe, the reduced gradient of H."""
    @property
    def h(self) -> float:
        """H = ½‖e‖²."""
    @property
    def cost(self) -> float:
        """The cost r over the period."""
    @property
    def qd_mismatch(self) -> FloatArray:
        """q̇(t1) − q̇(t0)."""
    @property
    def qd_mismatch_norm(self) -> float:
        """‖q̇(t1) − q̇(t0)‖."""
    @property
    def winding(self) -> Optional[int]:
        """Turns of (θ2, θ3) about (0, 0); None unless a 3-link arm."""
    @property
    def max_limit_violation(self) -> Optional[float]:
        """The most any joint leaves its limits along the motion, the true
        maximum over the period (0 inside); None without limits."""
    @property
    def min_period(self) -> Optional[float]:
        """The least period at which this joint path meets the joints'
        velocity limits (the URDF's) and accel_limits; None without them."""
    @property
    def limits(self) -> Optional[Literal["respect", "report", "ignore"]]:
        """What the joint limits did; None for an arm without limits."""
    @property
    def active_limits(self) -> List[Dict[str, Any]]:
        """The joints that touch their limits: joint (name), side ("lower" or
        "upper"), t (the first time within 1e-6 of it), enter and leave (the
        arc respect rests it on, else None)."""
    @property
    def unconstrained_cost(self) -> Optional[float]:
        """The free motion's cost when respect replaced it by the least-cost
        motion inside the limits; None when the limits changed nothing."""
    def trajectory(self, times: Optional[ArrayLike] = None) -> Dict[str, Any]:
        """This result's motion, from its own start, at the times (ascending,
        in [0, period]; default 101 over the period): t, q, qd, qdd (rows of
        n), x (rows of m) as numpy arrays, and joint_names."""
    def to_joint_trajectory(self, rate: Optional[float] = None, cycles: int = 1) -> Dict[str, Any]:
        """The motion as a ROS 2 trajectory_msgs/msg/JointTrajectory, a dict of
        its fields (header, joint_names, points), at `rate` points per unit
        time (default 100 a period), `cycles` cycles end to end."""
    @property
    def evaluations(self) -> int:
        """Right-hand-side evaluations of the shot."""

class Solution(_Shot):
    """How a search on μ ended (Problem.solve)."""

    @property
    def converged(self) -> bool:
        """H ≤ the H tolerance reached."""
    @property
    def iterations(self) -> int:
        """Accepted iterations."""
    @property
    def shots(self) -> int:
        """Shots made, rejected steps included."""
    @property
    def method(self) -> str:
        """"gradient" or "newton"."""
    @property
    def stop(self) -> str:
        """Why the search stopped ("converged" when it did)."""
    @property
    def history(self) -> FloatArray:
        """H after each accepted iteration, H(μ0) first."""
    @property
    def failure(self) -> Optional[str]:
        """The last shot that failed on the way, in one line."""

class PeriodicSolution(_Shot):
    """The fully periodic optimum (Problem.periodic)."""

    @property
    def converged(self) -> bool:
        """½‖G‖² ≤ the tolerance reached."""
    @property
    def alpha(self) -> FloatArray:
        """Coordinates of q0 along the self-motion manifold."""
    @property
    def residual(self) -> float:
        """½‖G‖², G = (Nᵀ(q(t1) − q0), Nᵀ(q̇(t1) − q̇0))."""
    @property
    def iterations(self) -> int:
        """Accepted Newton iterations."""
    @property
    def shots(self) -> int:
        """Shots made."""
    @property
    def kind(self) -> Optional[str]:
        """What r* (the least fixed-start cost) has at the start posture along
        the self-motion set: "minimum", "maximum", "saddle" or "flat"; None
        when the search did not converge."""
    @property
    def curvature(self) -> FloatArray:
        """The eigenvalues of r*'s Hessian along the self-motion set, ascending."""
    @property
    def constant_directions(self) -> int:
        """How many directions along the self-motion set leave r* unchanged
        where the check probed it: the result is one of a family of equal
        optima (0 when kind is None or "flat")."""
    @property
    def descents(self) -> int:
        """Walks downhill from a maximum or saddle before the minimum."""
    @property
    def method(self) -> str:
        """"periodic" or "periodic-global"."""
    @property
    def global_search(self) -> bool:
        """Whether the whole manifold was searched."""
    @property
    def stop(self) -> str:
        """Why the search stopped ("converged" when it did)."""

class Extremal(_Shot):
    """One periodic extremal (Problem.extremals), a root of Nᵀe(μ)."""

    @property
    def is_global(self) -> bool:
        """The least cost of all found."""

class Problem:
    """A cyclic-task problem with the keys of a problem file, checked once.

    The defaults are the paper's Task 1 (circle (6, 0, 1), period 1) from
    posture A with the joint-velocity cost. Bad input raises ValueError.
    """

    def __init__(
        self,
        *,
        links: Optional[ArrayLike] = None,
        masses: Optional[ArrayLike] = None,
        circle: Optional[ArrayLike] = None,
        ellipse: Optional[ArrayLike] = None,
        waypoints: Optional[Union[str, "PathLike[str]", ArrayLike]] = None,
        q0: Optional[ArrayLike] = None,
        seed: Optional[ArrayLike] = None,
        start: Optional[Literal["given", "seed", "best"]] = None,
        cost: Optional[Literal["velocity", "kinetic"]] = None,
        tol: Optional[float] = None,
        period: Optional[Union[float, Literal["auto"]]] = None,
        max_steps: Optional[int] = None,
        robot: Optional[Union[str, "PathLike[str]"]] = None,
        base: Optional[str] = None,
        tip: Optional[str] = None,
        task_space: Optional[Literal["pose", "position", "axis"]] = None,
        circle3: Optional[ArrayLike] = None,
        normal: Optional[ArrayLike] = None,
        ellipse3: Optional[ArrayLike] = None,
        weights: Optional[ArrayLike] = None,
        tcp: Optional[ArrayLike] = None,
        tool_axis: Optional[ArrayLike] = None,
        start_at_tool: bool = False,
        accel_limits: Optional[ArrayLike] = None,
        allow_outside_limits: bool = False,
        limits: Optional[Literal["respect", "report", "ignore"]] = None,
        lower: Optional[ArrayLike] = None,
        upper: Optional[ArrayLike] = None,
        limit_margin: Optional[float] = None,
    ) -> None:
        """The keys of a problem file (cyclik::ProblemSpec), each optional;
        the defaults are the paper's Task 1 from posture A."""
    @staticmethod
    def from_urdf(
        robot: Union[str, "PathLike[str]"],
        circle3: Optional[ArrayLike] = None,
        *,
        links: Optional[ArrayLike] = None,
        masses: Optional[ArrayLike] = None,
        circle: Optional[ArrayLike] = None,
        ellipse: Optional[ArrayLike] = None,
        waypoints: Optional[Union[str, "PathLike[str]", ArrayLike]] = None,
        q0: Optional[ArrayLike] = None,
        seed: Optional[ArrayLike] = None,
        start: Optional[Literal["given", "seed", "best"]] = None,
        cost: Optional[Literal["velocity", "kinetic"]] = None,
        tol: Optional[float] = None,
        period: Optional[Union[float, Literal["auto"]]] = None,
        max_steps: Optional[int] = None,
        base: Optional[str] = None,
        tip: Optional[str] = None,
        task_space: Optional[Literal["pose", "position", "axis"]] = None,
        normal: Optional[ArrayLike] = None,
        ellipse3: Optional[ArrayLike] = None,
        weights: Optional[ArrayLike] = None,
        tcp: Optional[ArrayLike] = None,
        tool_axis: Optional[ArrayLike] = None,
        start_at_tool: bool = False,
        accel_limits: Optional[ArrayLike] = None,
        allow_outside_limits: bool = False,
        limits: Optional[Literal["respect", "report", "ignore"]] = None,
        lower: Optional[ArrayLike] = None,
        upper: Optional[ArrayLike] = None,
        limit_margin: Optional[float] = None,
    ) -> "Problem":
        """A problem for a URDF arm following a circle, an ellipse or waypoints in space (x,y,z, or x,y,z,rx,ry,rz with the orientation to follow) as a pose, position or tool-axis task."""
    @staticmethod
    def from_file(path: Union[str, "PathLike[str]"]) -> "Problem":
        """Reads a TOML problem file; unknown keys are refused."""
    def to_toml(self) -> str:
        """The problem as a TOML problem file."""
    def solve(
        self,
        mu0: Optional[Mu] = None,
        method: Optional[str] = None,
        sigma: float = 0.5,
        h_tol: Optional[float] = None,
        max_iterations: int = 200,
        max_shots: int = 2000,
    ) -> Solution:
        """The periodic extremal from μ0 (zeros by default). By default the
        paper's gradient search closed by Newton (the motion returns to its
        start to ‖q(T) − q(0)‖ ≤ 10·tol); method="gradient" runs the paper's
        search alone, "newton" Newton's; raises SearchFailed when it does not
        converge."""
    def sweep(
        self,
        mu_min: Optional[float] = None,
        mu_max: Optional[float] = None,
        samples: int = 2001,
    ) -> Dict[str, Any]:
        """H(μ) and r(μ) over [mu_min, mu_max] (default ±manipulability):
        {"mu", "h", "cost": arrays (NaN for a failed shot), "status": list of
        "ok" or the failure}."""
    def extremals(
        self,
        samples: int = 401,
        mu_min: Optional[float] = None,
        mu_max: Optional[float] = None,
        h_tol: Optional[float] = None,
        seeds: int = 16,
    ) -> List[Extremal]:
        """Every periodic extremal in the μ range, sorted by μ (empty when
        there is none). The default range: ±manipulability at q0 for a planar
        arm; for a robot with velocity limits the μ keeping every joint within
        its limit at t0, widened by 5 %. For redundancy above 1 the range is a
        cube, sampled at `samples` Halton points, and the extremals are the
        zeros Newton reaches from at most `seeds` starts (μ = 0, the centre and the
        lowest samples of H): a zero no start leads to is missed."""
    def periodic(
        self,
        mu0: Optional[Mu] = None,
        global_search: bool = False,
        g_tol: Optional[float] = None,
        max_shots: int = 200,
    ) -> PeriodicSolution:
        """The fully periodic optimum; raises SearchFailed when it does not
        converge."""
    def drift(self, cycles: int = 10) -> FloatArray:
        """‖q(kT) − q0‖ after each cycle of resolved-rate control."""
    def trajectory(self, mu: Mu, times: ArrayLike) -> FloatArray:
        """The state (q, q̇, r) at the times (ascending, in [0, period]) of the
        motion from this problem's start with μ: shape (len(times), 2n + 1).
        A result's own motion (a periodic one starts elsewhere) is
        result.trajectory(times)."""
    def inspect(self, q: ArrayLike, qd: Optional[ArrayLike] = None) -> Dict[str, Any]:
        """base and tip (the chain's links; None for a planar arm), joints,
        limits (per joint (lower, upper) or None), position, rotation (3×3;
        None for a planar arm), jacobian
        (m×n), jdot_qd, manipulability, mass_matrix (n×n), coriolis, gravity
        (along −z for a robot, −y for a planar arm), kinetic_energy."""
    @property
    def start_posture(self) -> FloatArray:
        """q0 projected onto the path start."""
    @property
    def q0_given(self) -> FloatArray:
        """q0 as given."""
    @property
    def start_residual(self) -> float:
        """‖x(t0) − f(q0 as given)‖."""
    @property
    def null_basis(self) -> FloatArray:
        """The orthonormal null-space basis N at q0, shape (n, n − m)."""
    @property
    def manipulability(self) -> float:
        """w = √det(JJᵀ) at q0."""
    @property
    def redundancy(self) -> int:
        """n − m, the length of μ."""
    @property
    def dof(self) -> int:
        """The number of joints n."""
    @property
    def links(self) -> Optional[FloatArray]:
        """The link lengths of a planar arm; None for a robot."""
    @property
    def cost(self) -> str:
        """"velocity" or "kinetic"."""
    @property
    def tol(self) -> float:
        """The integrator tolerance."""
    @property
    def period(self) -> float:
        """The period T."""
