//! The result classes: `Solution`, `PeriodicSolution`, `Extremal`. Scalars are
//! Python floats, ints and bools; vectors are fresh numpy arrays on each access.

use crate::errors::one_line;
use crate::motion::Motion;
use ::cyclik::{
    Extremal as RsExtremal, PeriodicSolution as RsPeriodic, Shot, Solution as RsSolution,
};
use numpy::PyArray1;
use pyo3::prelude::*;

/// What one shot measured (shared by the result classes).
#[derive(Clone, Debug)]
pub(crate) struct ShotData {
    mu: Vec<f64>,
    q0: Vec<f64>,
    qd0: Vec<f64>,
    q1: Vec<f64>,
    qd1: Vec<f64>,
    e: Vec<f64>,
    nte: Vec<f64>,
    h: f64,
    cost: f64,
    qd_mismatch: Vec<f64>,
    winding: Option<i64>,
    evaluations: usize,
}

impl From<&Shot> for ShotData {
    fn from(s: &Shot) -> Self {
        Self {
            mu: s.mu.clone(),
            q0: s.q0.clone(),
            qd0: s.qd0.clone(),
            q1: s.q1.clone(),
            qd1: s.qd1.clone(),
            e: s.e.clone(),
            nte: s.nte.clone(),
            h: s.h,
            cost: s.cost,
            qd_mismatch: s.qd_mismatch.clone(),
            winding: s.winding,
            evaluations: s.stats.evaluations,
        }
    }
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn fmt_vec(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:.10}")).collect();
    format!("[{}]", items.join(", "))
}

/// The getters of the shot's quantities, and the class's own items.
macro_rules! shot_class {
    ($ty:ident { $($extra:tt)* }) => {
        #[pymethods]
        impl $ty {
            /// μ, the null-space parameter (numpy array of length n − m).
            #[getter]
            fn mu<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                PyArray1::from_slice(py, &self.shot.mu)
            }
            /// q(t0), the projected start posture (numpy array of length n).
            #[getter]
            fn q0<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                PyArray1::from_slice(py, &self.shot.q0)
            }
            /// q̇(t0) = J⁺ẋ(t0) − Nμ (numpy array).
            #[getter]
            fn qd0<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                PyArray1::from_slice(py, &self.shot.qd0)
            }
            /// q(t1) (numpy array).
            #[getter]
            fn q1<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                PyArray1::from_slice(py, &self.shot.q1)
            }
            /// q̇(t1) (numpy array).
            #[getter]
            fn qd1<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                PyArray1::from_slice(py, &self.shot.qd1)
            }
            /// e = q(t1) − q(t0) (numpy array).
            #[getter]
            fn e<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                PyArray1::from_slice(py, &self.shot.e)
            }
            /// Nᵀe, the reduced gradient of H (numpy array).
            #[getter]
            fn nte<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                PyArray1::from_slice(py, &self.shot.nte)
            }
            /// H = ½‖e‖² (float).
            #[getter]
            fn h(&self) -> f64 {
                self.shot.h
            }
            /// The cost r over the period (float).
            #[getter]
            fn cost(&self) -> f64 {
                self.shot.cost
            }
            /// q̇(t1) − q̇(t0) (numpy array).
            #[getter]
            fn qd_mismatch<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
                PyArray1::from_slice(py, &self.shot.qd_mismatch)
            }
            /// ‖q̇(t1) − q̇(t0)‖ (float).
            #[getter]
            fn qd_mismatch_norm(&self) -> f64 {
                norm(&self.shot.qd_mismatch)
            }
            /// Turns of (θ2, θ3) about (0, 0) (int; None unless a 3-link arm).
            #[getter]
            fn winding(&self) -> Option<i64> {
                self.shot.winding
            }
            /// The most any joint leaves its limits along the motion, the
            /// true maximum over the period (float, 0 inside; None without
            /// limits).
            #[getter]
            fn max_limit_violation(&self) -> Option<f64> {
                self.motion.limits.max_limit_violation
            }
            /// The least period at which this joint path meets the joints'
            /// velocity limits (the URDF's) and accel_limits (float; None
            /// without such limits).
            #[getter]
            fn min_period(&self) -> Option<f64> {
                self.motion.limits.min_period
            }
            /// What the joint limits did: "respect", "report" or "ignore"
            /// (None for an arm without limits).
            #[getter]
            fn limits(&self) -> Option<&'static str> {
                self.motion.limits.mode
            }
            /// The joints that touch their limits: a list of dicts with
            /// joint, side, t (the first time within 1e-6 of it), enter and
            /// leave (the arc respect rests it on, else None).
            #[getter]
            fn active_limits<'py>(
                &self,
                py: Python<'py>,
            ) -> PyResult<Vec<Bound<'py, pyo3::types::PyDict>>> {
                self.motion.active_limits(py)
            }
            /// The free motion's cost when respect replaced it by the
            /// least-cost motion inside the limits (float; None when the
            /// limits changed nothing).
            #[getter]
            fn unconstrained_cost(&self) -> Option<f64> {
                self.motion.limits.unconstrained_cost
            }
            /// Right-hand-side evaluations of the shot (int).
            #[getter]
            fn evaluations(&self) -> usize {
                self.shot.evaluations
            }
            /// The motion sampled at `times` (ascending, within [0, period];
            /// default 101 over the period), from this result's own start:
            /// a dict of numpy arrays `t`, `q`, `qd`, `qdd` (rows of n),
            /// `x` (rows of m) and the list `joint_names`.
            #[pyo3(signature = (times = None))]
            fn trajectory<'py>(
                &self,
                py: Python<'py>,
                times: Option<numpy::PyArrayLike1<'py, f64, numpy::AllowTypeChange>>,
            ) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
                self.motion.trajectory(py, times)
            }
            /// The motion as a ROS 2 trajectory_msgs/msg/JointTrajectory
            /// (a dict of its fields): `rate` points per unit time (default
            /// 100 a period), `cycles` cycles end to end.
            #[pyo3(signature = (rate = None, cycles = 1))]
            fn to_joint_trajectory<'py>(
                &self,
                py: Python<'py>,
                rate: Option<f64>,
                cycles: usize,
            ) -> PyResult<Bound<'py, PyAny>> {
                self.motion.joint_trajectory(py, rate, cycles)
            }
            $($extra)*
        }
    };
}

/// How a search on μ ended (`Problem.solve`).
#[pyclass(frozen, module = "cyclik")]
pub struct Solution {
    shot: ShotData,
    motion: Motion,
    converged: bool,
    iterations: usize,
    shots: usize,
    method: &'static str,
    stop: String,
    history: Vec<f64>,
    failure: Option<String>,
}

impl Solution {
    pub(crate) fn new(s: &RsSolution, motion: Motion) -> Self {
        Self {
            shot: ShotData::from(&s.shot),
            motion,
            converged: s.converged,
            iterations: s.iterations,
            shots: s.shots,
            method: s.method.name(),
            stop: s.stop.to_string(),
            history: s.history.clone(),
            failure: s.last_failure.as_ref().map(|e| one_line(&e.to_string())),
        }
    }
}

shot_class!(Solution {
    /// H ≤ the H tolerance reached (bool).
    #[getter]
    fn converged(&self) -> bool {
        self.converged
    }
    /// Accepted iterations (int).
    #[getter]
    fn iterations(&self) -> usize {
        self.iterations
    }
    /// Shots made, rejected steps included (int).
    #[getter]
    fn shots(&self) -> usize {
        self.shots
    }
    /// "gradient" or "newton".
    #[getter]
    fn method(&self) -> &'static str {
        self.method
    }
    /// Why the search stopped ("converged" when it did).
    #[getter]
    fn stop(&self) -> &str {
        &self.stop
    }
    /// H after each accepted iteration, H(μ0) first (numpy array).
    #[getter]
    fn history<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.history)
    }
    /// The last shot that failed on the way, in one line (str or None).
    #[getter]
    fn failure(&self) -> Option<&str> {
        self.failure.as_deref()
    }
    fn __repr__(&self) -> String {
        format!(
            "Solution(converged={}, method='{}', mu={}, h={:e}, cost={}, iterations={}, shots={}, stop='{}')",
            if self.converged { "True" } else { "False" },
            self.method,
            fmt_vec(&self.shot.mu),
            self.shot.h,
            self.shot.cost,
            self.iterations,
            self.shots,
            self.stop
        )
    }
});

/// The fully periodic optimum (`Problem.periodic`): the start posture is
/// free on the self-motion manifold, q(t1) = q(t0) and q̇(t1) = q̇(t0).
#[pyclass(frozen, module = "cyclik")]
pub struct PeriodicSolution {
    shot: ShotData,
    motion: Motion,
    converged: bool,
    alpha: Vec<f64>,
    residual: f64,
    iterations: usize,
    shots: usize,
    stop: String,
    global_search: bool,
    kind: Option<&'static str>,
    curvature: Vec<f64>,
    constant_directions: usize,
    descents: usize,
}

impl PeriodicSolution {
    /// The result class of a periodic solution.
    pub(crate) fn new(s: &RsPeriodic, global_search: bool, motion: Motion) -> Self {
        Self {
            motion,
            shot: ShotData::from(&s.shot),
            converged: s.converged,
            alpha: s.alpha.clone(),
            residual: s.residual,
            iterations: s.iterations,
            shots: s.shots,
            stop: s.stop.to_string(),
            global_search,
            kind: s.stationary.as_ref().map(|st| st.kind.name()),
            curvature: s
                .stationary
                .as_ref()
                .map_or_else(Vec::new, |st| st.curvature.clone()),
            constant_directions: s.stationary.as_ref().map_or(0, |st| st.constant),
            descents: s.descents,
        }
    }

    /// The result as respect returns it when it moved the start inside the
    /// limits: the least constrained cost over the starts along the loop
    /// (kind "minimum", no curvature).
    pub(crate) fn respected(mut self) -> Self {
        self.kind = Some("minimum");
        self.curvature = vec![];
        self.constant_directions = 0;
        self
    }
}

shot_class!(PeriodicSolution {
    /// ½‖G‖² ≤ the tolerance reached (bool).
    #[getter]
    fn converged(&self) -> bool {
        self.converged
    }
    /// Coordinates of q0 along the self-motion manifold from the given posture (numpy array).
    #[getter]
    fn alpha<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.alpha)
    }
    /// ½‖G‖², G = (Nᵀ(q(t1) − q0), Nᵀ(q̇(t1) − q̇0)) (float).
    #[getter]
    fn residual(&self) -> f64 {
        self.residual
    }
    /// Accepted Newton iterations (int).
    #[getter]
    fn iterations(&self) -> usize {
        self.iterations
    }
    /// Shots made (int).
    #[getter]
    fn shots(&self) -> usize {
        self.shots
    }
    /// What the least fixed-start cost r* has at the start posture along the
    /// self-motion set: "minimum", "maximum", "saddle" or "flat" (None when
    /// the search did not converge).
    #[getter]
    fn kind(&self) -> Option<&'static str> {
        self.kind
    }
    /// The eigenvalues of r*'s Hessian along the self-motion set, ascending
    /// (numpy array; empty when the search did not converge).
    #[getter]
    fn curvature<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.curvature)
    }
    /// How many directions along the self-motion set leave r* unchanged
    /// where the check probed it: the result is one of a family of equal
    /// optima (int; 0 when `kind` is None or "flat").
    #[getter]
    fn constant_directions(&self) -> usize {
        self.constant_directions
    }
    /// Walks downhill from a maximum or saddle before the minimum (int).
    #[getter]
    fn descents(&self) -> usize {
        self.descents
    }
    /// "periodic", or "periodic-global" for the search over the whole manifold.
    #[getter]
    fn method(&self) -> &'static str {
        if self.global_search {
            "periodic-global"
        } else {
            "periodic"
        }
    }
    /// Whether the whole manifold was searched (bool).
    #[getter]
    fn global_search(&self) -> bool {
        self.global_search
    }
    /// Why the search stopped ("converged" when it did).
    #[getter]
    fn stop(&self) -> &str {
        &self.stop
    }
    fn __repr__(&self) -> String {
        format!(
            "PeriodicSolution(converged={}, q0={}, mu={}, cost={}, residual={:e}, iterations={}, stop='{}')",
            if self.converged { "True" } else { "False" },
            fmt_vec(&self.shot.q0),
            fmt_vec(&self.shot.mu),
            self.shot.cost,
            self.residual,
            self.iterations,
            self.stop
        )
    }
});

/// One periodic extremal (`Problem.extremals`): a root of Nᵀe(μ).
#[pyclass(frozen, module = "cyclik")]
pub struct Extremal {
    shot: ShotData,
    motion: Motion,
    global: bool,
}

impl Extremal {
    pub(crate) fn new(e: &RsExtremal, motion: Motion) -> Self {
        Self {
            shot: ShotData::from(&e.shot),
            motion,
            global: e.global,
        }
    }
}

shot_class!(Extremal {
    /// The least cost of all found (bool; `global` is a Python keyword).
    #[getter]
    fn is_global(&self) -> bool {
        self.global
    }
    fn __repr__(&self) -> String {
        let w = self.shot.winding.map_or("None".to_string(), |w| w.to_string());
        format!(
            "Extremal(mu={}, cost={}, h={:e}, winding={w}, is_global={})",
            fmt_vec(&self.shot.mu),
            self.shot.cost,
            self.shot.h,
            if self.global { "True" } else { "False" }
        )
    }
});
