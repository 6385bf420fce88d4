//! The motion a result describes: its problem from the result's own start,
//! and μ in that start's basis. A result samples it (`trajectory`) and
//! hands it to a controller (`to_joint_trajectory`).

use crate::errors::{bad_input, shot_error, value_error};
use ::cyclik::sampling::JointTrajectory;
use ::cyclik::{SpecProblem, StartInfo, Task};
use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArrayLike1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A motion: the problem (from the result's start) and μ; the problem is
/// the reason it cannot be run when the result's start cannot be (an
/// unconverged periodic search that stopped at a singular posture).
#[derive(Clone, Debug)]
pub(crate) struct Motion {
    problem: Result<SpecProblem, String>,
    mu: Vec<f64>,
    arcs: Vec<::cyclik::periodic::LimitArc>,
    joint_names: Vec<String>,
    base_frame: String,
    /// what the joint limits say of it ([`Motion::measured`])
    pub(crate) limits: LimitsData,
}

/// What the joint limits say of a motion: the mode, the true peak outside
/// them, the least period within the rate limits, the joints that touch
/// them and, when respect replaced a free motion, the free one's cost.
#[derive(Clone, Debug, Default)]
pub(crate) struct LimitsData {
    pub(crate) mode: Option<&'static str>,
    pub(crate) max_limit_violation: Option<f64>,
    pub(crate) min_period: Option<f64>,
    pub(crate) active: Vec<::cyclik::bounds::ActiveLimit>,
    pub(crate) unconstrained_cost: Option<f64>,
}

impl Motion {
    /// The motion of `problem` from its own start with μ.
    pub(crate) fn new(problem: &SpecProblem, mu: &[f64], info: &StartInfo) -> Self {
        Self {
            problem: Ok(problem.clone()),
            mu: mu.to_vec(),
            arcs: vec![],
            joint_names: info.joint_names.clone(),
            base_frame: info.base_frame.clone(),
            limits: LimitsData::default(),
        }
    }

    /// The motion with what the limits of `info` say of it, and the free
    /// motion's cost when respect replaced it.
    pub(crate) fn measured(
        mut self,
        info: &StartInfo,
        unconstrained_cost: Option<f64>,
    ) -> Result<Self, ::cyclik::Error> {
        let Ok(p) = &self.problem else {
            return Ok(self);
        };
        let (mu, arcs) = (&self.mu[..], &self.arcs[..]);
        let limited = info.limits.iter().any(Option::is_some);
        let mode = limited.then(|| info.limits_mode.name());
        let active = if limited && info.limits_mode != ::cyclik::LimitsMode::Ignore {
            ::cyclik::bounds::active_limits(p, mu, arcs, &info.narrowed_limits())?
        } else {
            vec![]
        };
        self.limits = LimitsData {
            mode,
            max_limit_violation: ::cyclik::bounds::max_limit_violation_with(
                p,
                mu,
                arcs,
                &info.limits,
            )?,
            min_period: ::cyclik::bounds::min_period_with(p, mu, arcs, info.rate_limits())?
                .map(|m| m.period),
            active,
            unconstrained_cost,
        };
        Ok(self)
    }

    /// The motion of `problem` from another start posture q0 with the
    /// velocity q̇0 there: μ = −Nᵀq̇0 in that start's basis (q̇0 = J⁺ẋ − Nμ,
    /// J⁺ẋ ⟂ N), as a fully periodic result's.
    pub(crate) fn from_start(
        problem: &SpecProblem,
        q0: &[f64],
        qd0: &[f64],
        info: &StartInfo,
    ) -> Self {
        match problem.with_start(q0) {
            Ok(from) => {
                let k = problem.redundancy();
                let mu: Vec<f64> = from.start().null().mul_t(qd0)[..k]
                    .iter()
                    .map(|v| -v)
                    .collect();
                Self::new(&from, &mu, info)
            }
            Err(e) => Self {
                problem: Err(format!(
                    "the motion cannot be run from this result's start posture: {}",
                    crate::errors::one_line(&e.to_string())
                )),
                mu: vec![],
                arcs: vec![],
                joint_names: info.joint_names.clone(),
                base_frame: info.base_frame.clone(),
                limits: LimitsData::default(),
            },
        }
    }

    /// The joints that touch their limits, as dicts: joint (name), side
    /// ("lower" or "upper"), t (the first time within 1e-6), enter and
    /// leave (the arc respect rests it on, else None).
    pub(crate) fn active_limits<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.limits
            .active
            .iter()
            .map(|a| {
                let d = PyDict::new(py);
                d.set_item("joint", &self.joint_names[a.joint])?;
                d.set_item("side", a.side.name())?;
                d.set_item("t", a.t)?;
                d.set_item("enter", a.arc.map(|x| x.0))?;
                d.set_item("leave", a.arc.map(|x| x.1))?;
                Ok(d)
            })
            .collect()
    }

    /// The motion with arcs on the joint limits (a result of respect).
    pub(crate) fn with_arcs(mut self, arcs: Vec<::cyclik::periodic::LimitArc>) -> Self {
        self.arcs = arcs;
        self
    }

    /// The problem from the result's start, or why there is none.
    fn problem(&self) -> PyResult<&SpecProblem> {
        self.problem
            .as_ref()
            .map_err(|why| pyo3::exceptions::PyValueError::new_err(why.clone()))
    }

    fn samples(
        &self,
        py: Python<'_>,
        times: &[f64],
    ) -> PyResult<Vec<::cyclik::sampling::MotionSample>> {
        let p = self.problem()?;
        let (mu, arcs) = (&self.mu, &self.arcs);
        py.detach(|| ::cyclik::sampling::sample_motion_with(p, mu, arcs, times))
            .map_err(|e| shot_error(py, e, "the trajectory failed".into(), mu, "the shot failed"))
    }

    /// `times` given (ascending, in [0, T]) or 101 over the period.
    fn times(&self, times: Option<PyArrayLike1<'_, f64, AllowTypeChange>>) -> PyResult<Vec<f64>> {
        let period = self.problem()?.task().period();
        let Some(times) = times else {
            return ::cyclik::sampling::sample_times(period, None).map_err(value_error);
        };
        let times = times.as_array().to_vec();
        let ok = !times.is_empty()
            && times
                .iter()
                .all(|t| t.is_finite() && (0.0..=period).contains(t))
            && times.windows(2).all(|w| w[0] <= w[1]);
        if !ok {
            let shown: Vec<f64> = times.iter().copied().take(8).collect();
            return Err(bad_input(
                "times",
                format!(
                    "are {shown:?}{}: give at least one time, each finite, ascending and within [0, {period}]",
                    if times.len() > 8 { " …" } else { "" }
                ),
            ));
        }
        Ok(times)
    }

    /// The motion at the times, as named arrays: `t` (N), `q`, `qd`, `qdd`
    /// (N×n), `x` (N×m) and `joint_names`, the columns of the command
    /// line's trajectory CSV.
    pub(crate) fn trajectory<'py>(
        &self,
        py: Python<'py>,
        times: Option<PyArrayLike1<'py, f64, AllowTypeChange>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let ts = self.times(times)?;
        let s = self.samples(py, &ts)?;
        let rows =
            |f: &dyn Fn(&::cyclik::sampling::MotionSample) -> &[f64]| -> PyResult<Bound<'py, PyArray2<f64>>> {
                let width = s.first().map_or(0, |r| f(r).len());
                let flat: Vec<f64> = s.iter().flat_map(|r| f(r).iter().copied()).collect();
                PyArray1::from_vec(py, flat).reshape([s.len(), width])
            };
        let d = PyDict::new(py);
        d.set_item("t", PyArray1::from_slice(py, &ts))?;
        d.set_item("q", rows(&|r| &r.q)?)?;
        d.set_item("qd", rows(&|r| &r.qd)?)?;
        d.set_item("qdd", rows(&|r| &r.qdd)?)?;
        d.set_item("x", rows(&|r| &r.x)?)?;
        d.set_item("joint_names", self.joint_names.clone())?;
        Ok(d)
    }

    /// The ROS 2 `trajectory_msgs/msg/JointTrajectory` of `cycles` cycles
    /// at `rate` points per unit time (default 100 a period), as a dict of
    /// the message's fields (the command line's `--trajectory FILE.yaml`).
    pub(crate) fn joint_trajectory<'py>(
        &self,
        py: Python<'py>,
        rate: Option<f64>,
        cycles: usize,
    ) -> PyResult<Bound<'py, PyAny>> {
        let period = self.problem()?.task().period();
        let ts = ::cyclik::sampling::sample_times(period, rate).map_err(value_error)?;
        let s = self.samples(py, &ts)?;
        let joints: Vec<::cyclik::sampling::JointSample<'_>> =
            s.iter().map(|r| r.joint()).collect();
        let msg = JointTrajectory::cycles(
            &self.base_frame,
            self.joint_names.clone(),
            period,
            cycles,
            &joints,
        )
        .map_err(value_error)?;
        pythonize::pythonize(py, &msg)
            .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))
    }
}
