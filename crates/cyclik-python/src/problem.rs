//! `cyclik.Problem`: a checked problem, with the commands as methods.

use crate::args::{Floats, Search, check_samples, cost_name, mu0_of, search_of, vec_of};
use crate::errors::{Reached, bad_input, one_line, search_failed, shot_error, value_error};
use crate::motion::Motion;
use crate::results::{Extremal, PeriodicSolution, Solution};
use ::cyclik::Algorithms;
use ::cyclik::periodic::{ExtremalOptions, human, human_vec, linspace};
use ::cyclik::{
    Chain, CostKind, PeriodicOptions, ProblemSpec, Robot, SearchOptions,
    SpecProblem as PlanarProblem, Task,
};
use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArrayLike1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// A cyclic-task problem: the keys of a problem file, checked once.
///
/// `Problem(**keys)` takes the keys of a problem file as keyword arguments
/// (`cyclik::ProblemSpec`, the one description the command line's flags
/// and problem files also give): a planar arm's `links`, `masses`,
/// `circle`, `ellipse` or `waypoints`; a robot's `robot`, `base`, `tip`,
/// `task_space`, `circle3`, `ellipse3`, `normal`, `tcp`, `tool_axis`,
/// `start_at_tool`; `q0`, `seed`,
/// `start`, `cost`, `weights`, `tol`, `period`, `max_steps`,
/// `allow_outside_limits`. Every key
/// is optional; the defaults are the paper's Task 1 (circle (6, 0, 1),
/// period 1) from posture A with the joint-velocity cost. Bad input raises
/// ValueError with the command line's one line.
#[pyclass(frozen, module = "cyclik")]
pub struct Problem {
    spec: ProblemSpec,
    robot: Option<Robot>,
    inner: PlanarProblem,
    info: ::cyclik::StartInfo,
}

impl Problem {
    fn of_spec(spec: ProblemSpec) -> PyResult<Self> {
        let robot = spec.robot().map_err(value_error)?;
        let built = match &robot {
            Some(r) => spec.build_robot(r.clone()),
            None => spec.build_any(),
        };
        let (inner, info) = built.map_err(value_error)?;
        if let Some(o) = &info.outside_limits {
            // allowed: a UserWarning, as the command line's warning line
            Python::attach(|py| -> PyResult<()> {
                let category = py.get_type::<pyo3::exceptions::PyUserWarning>();
                let message = std::ffi::CString::new(format!(
                    "{}; running anyway (allow_outside_limits)",
                    o.summary()
                ))
                .unwrap_or_default();
                PyErr::warn(py, category.as_any(), &message, 2)
            })?;
        }
        Ok(Self {
            spec,
            robot,
            inner,
            info,
        })
    }
}

fn matrix<'py>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    at: impl Fn(usize, usize) -> f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = (0..rows)
        .flat_map(|r| (0..cols).map(move |c| (r, c)))
        .map(|(r, c)| at(r, c))
        .collect();
    PyArray1::from_vec(py, flat).reshape([rows, cols])
}

#[pymethods]
impl Problem {
    /// A problem with the keys of a problem file as keyword arguments;
    /// the defaults are the paper's Task 1 (circle (6, 0, 1), period 1)
    /// from posture A with the joint-velocity cost.
    #[new]
    #[pyo3(signature = (**keys), text_signature = "(**keys)")]
    fn new(keys: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        Self::of_spec(spec_of(keys)?)
    }

    /// A problem for a URDF arm: `Problem(robot=robot, circle3=circle3,
    /// **keys)`. The serial chain runs from `base` (default: the root link)
    /// to `tip` (default: the only leaf reached through moving joints), with
    /// the tool frame `tcp` on it, and follows one path in space: the circle
    /// `circle3` (cx, cy, cz, r) or the ellipse `ellipse3` (cx, cy, cz, a, b)
    /// in the plane of `normal` (with `start_at_tool`: r, or a, b, starting
    /// at the tool point of the start posture), or the spline through
    /// `waypoints` (a CSV file or an array of rows: x,y,z, or x,y,z,rx,ry,rz
    /// with an orientation to follow); as a pose (`task_space="pose"`, the
    /// default: the orientation of the start posture held), a position, or
    /// a tool-axis task (`"axis"`: the axis `tool_axis` held, its roll
    /// free). Without `q0` the start posture is found on the path's start
    /// from `seed` (default: the URDF's neutral posture). A start posture
    /// outside the joint limits raises ValueError, unless
    /// `allow_outside_limits` (then a UserWarning). The kinetic cost uses
    /// the URDF's inertials.
    #[staticmethod]
    #[pyo3(signature = (robot, circle3 = None, **keys))]
    fn from_urdf(
        robot: PathBuf,
        circle3: Option<Vec<f64>>,
        keys: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let mut spec = spec_of(keys)?;
        spec.robot = Some(robot);
        if circle3.is_some() {
            spec.circle3 = circle3;
        }
        Self::of_spec(spec)
    }

    /// Reads a TOML problem file (the command line's `--problem`); unknown
    /// keys are refused, errors name the line and column.
    #[staticmethod]
    fn from_file(path: PathBuf) -> PyResult<Self> {
        Self::of_spec(ProblemSpec::from_file(&path).map_err(value_error)?)
    }

    /// The problem as a TOML problem file.
    fn to_toml(&self) -> PyResult<String> {
        self.spec.to_toml().map_err(value_error)
    }

    /// The periodic extremal from μ0 (zeros by default). By default the
    /// paper's gradient search closed by Newton, so that the motion returns
    /// to its start to ‖q(T) − q(0)‖ ≤ 10·tol (`method="gradient"`: the
    /// paper's search alone; `"newton"`: Newton alone); raises SearchFailed
    /// when it does not converge.
    #[pyo3(signature = (mu0 = None, method = None, sigma = 0.5, h_tol = None,
        max_iterations = 200, max_shots = 2000))]
    fn solve(
        &self,
        py: Python<'_>,
        mu0: Option<Floats<'_>>,
        method: Option<&str>,
        sigma: f64,
        h_tol: Option<f64>,
        max_iterations: usize,
        max_shots: usize,
    ) -> PyResult<Solution> {
        let mu0 = mu0_of(&self.inner, mu0)?;
        let which = search_of(method)?;
        let mut opts = SearchOptions::default()
            .sigma(sigma)
            .max_iterations(max_iterations)
            .max_shots(max_shots);
        opts.h_tol = h_tol;
        let p = &self.inner;
        let result = py.detach(|| match which {
            Search::Closed => p.solve_closed(&mu0, opts).map(|c| c.solution),
            Search::Gradient => p.solve_gradient(&mu0, opts),
            // Newton alone closes the cycle as far as the default does
            Search::Newton => p.solve_newton_closed(&mu0, opts),
        });
        let sol = result.map_err(|e| {
            shot_error(
                py,
                e,
                format!("the first shot from mu0 = {mu0:?} failed"),
                &mu0,
                "the first shot failed",
            )
        })?;
        let mut sol = sol;
        let mut motion = Motion::new(&self.inner, &sol.shot.mu, &self.info);
        if sol.converged {
            // the joint limits: respect replaces a free motion that leaves them
            let info = &self.info;
            let free_cost = sol.shot.cost;
            let respected = py
                .detach(|| ::cyclik::bounds::respect_solve(p, info, &sol.shot.mu))
                .map_err(crate::errors::value_error)?;
            let mut unconstrained = None;
            match respected {
                ::cyclik::bounds::SolveRespected::Unchanged => {}
                ::cyclik::bounds::SolveRespected::Inside {
                    mu, arcs, other, ..
                } => {
                    sol.shot = p
                        .shot_within(&mu, &arcs)
                        .map_err(|e| crate::errors::value_error(::cyclik::Error::from(e)))?;
                    motion = Motion::new(p, &mu, info).with_arcs(arcs);
                    // the price of the limits: against the free extremal
                    // the motion came from
                    unconstrained = Some(other.map_or(free_cost, |o| o.free_cost));
                }
                ::cyclik::bounds::SolveRespected::NotFound {
                    first: r, tried, ..
                } => {
                    let others = if tried > 0 {
                        format!(
                            ", nor from any of the other {tried} extremals of the default mu range"
                        )
                    } else {
                        String::new()
                    };
                    return Err(pyo3::exceptions::PyRuntimeError::new_err(format!(
                        "no closed motion inside the joint limits was found: joint {} ({}) stays {} rad beyond its {} limit{others}; limits='report' returns the free motion with its violation",
                        r.joint + 1,
                        info.joint_names[r.joint],
                        human(r.excess.max(0.0)),
                        r.side.name()
                    )));
                }
            }
            let motion = py
                .detach(|| motion.measured(info, unconstrained))
                .map_err(value_error)?;
            return Ok(Solution::new(&sol, motion));
        }
        let partial = Py::new(py, Solution::new(&sol, motion))?.into_any();
        Err(search_failed(
            py,
            Reached {
                message: format!(
                    "the {} search did not converge: {} (H = {}, mu = {})",
                    sol.method.name(),
                    sol.stop,
                    human(sol.shot.h),
                    human_vec(&sol.shot.mu)
                ),
                mu: &sol.shot.mu,
                h: sol.shot.h,
                stop: sol.stop.to_string(),
                solution: Some(partial),
                failure: sol.last_failure.as_ref(),
            },
        ))
    }

    /// H(μ) and r(μ) at `samples` equally spaced μ in [mu_min, mu_max]
    /// (default ±manipulability at q0), redundancy 1. Returns a dict: `mu`,
    /// `h`, `cost` (numpy arrays, NaN where the shot failed) and `status`
    /// (list of str: "ok" or the failure in one line).
    #[pyo3(signature = (mu_min = None, mu_max = None, samples = 2001))]
    fn sweep<'py>(
        &self,
        py: Python<'py>,
        mu_min: Option<f64>,
        mu_max: Option<f64>,
        samples: usize,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.inner.require_scalar("a sweep").map_err(value_error)?;
        let r = ::cyclik::bounds::manipulability_range(&self.inner, mu_min, mu_max)
            .map_err(value_error)?;
        let (lo, hi) = (r.lo, r.hi);
        check_samples(samples, 2)?;
        let p = &self.inner;
        let out = py
            .detach(|| p.sweep(&linspace(lo, hi, samples)))
            .map_err(value_error)?;
        let mut mu = Vec::with_capacity(out.len());
        let mut h = Vec::with_capacity(out.len());
        let mut cost = Vec::with_capacity(out.len());
        let mut status = Vec::with_capacity(out.len());
        for s in &out {
            mu.push(s.mu);
            match &s.result {
                Ok((hh, c)) => {
                    h.push(*hh);
                    cost.push(*c);
                    status.push("ok".to_string());
                }
                Err(e) => {
                    h.push(f64::NAN);
                    cost.push(f64::NAN);
                    status.push(one_line(&e.to_string()));
                }
            }
        }
        let d = PyDict::new(py);
        d.set_item("mu", PyArray1::from_vec(py, mu))?;
        d.set_item("h", PyArray1::from_vec(py, h))?;
        d.set_item("cost", PyArray1::from_vec(py, cost))?;
        d.set_item("status", status)?;
        Ok(d)
    }

    /// Every periodic extremal (root of Nᵀe) for μ in [mu_min, mu_max]
    /// (default ±manipulability at q0 for a planar arm; for a robot with
    /// velocity limits the μ keeping every joint within its limit at t0,
    /// widened by 5 %), sorted by μ; an empty list when there is none. A
    /// vector μ: the zeros Newton reaches from at most `seeds` starts in
    /// that cube (a zero no start leads to is missed; see the stub).
    #[pyo3(signature = (samples = 401, mu_min = None, mu_max = None, h_tol = None, seeds = 16))]
    fn extremals(
        &self,
        py: Python<'_>,
        samples: usize,
        mu_min: Option<f64>,
        mu_max: Option<f64>,
        h_tol: Option<f64>,
        seeds: usize,
    ) -> PyResult<Vec<Extremal>> {
        let r = ::cyclik::bounds::mu_range(&self.inner, &self.info, mu_min, mu_max)
            .map_err(value_error)?;
        let (lo, hi) = (r.lo, r.hi);
        check_samples(samples, 3)?;
        crate::args::check_at_least("seeds", seeds, 1)?;
        let mut opts = ExtremalOptions::default()
            .range(lo, hi)
            .samples(samples)
            .seeds(seeds);
        opts.h_tol = h_tol;
        let p = &self.inner;
        let found = py.detach(|| p.extremals(opts)).map_err(value_error)?;
        crate::respect::respected_extremals(py, p, &self.info, &found)
    }

    /// The fully periodic optimum (no velocity jump), from μ0 at the given
    /// posture, or over the whole self-motion manifold (`global_search`,
    /// redundancy 1); raises SearchFailed when it does not converge.
    #[pyo3(signature = (mu0 = None, global_search = false, g_tol = None, max_shots = 200))]
    fn periodic(
        &self,
        py: Python<'_>,
        mu0: Option<Floats<'_>>,
        global_search: bool,
        g_tol: Option<f64>,
        max_shots: usize,
    ) -> PyResult<PeriodicSolution> {
        let mu0 = mu0_of(&self.inner, mu0)?;
        if global_search {
            self.inner
                .require_scalar("the global periodic search (global_search=True)")
                .map_err(value_error)?;
        }
        let mut opts = PeriodicOptions::default().max_shots(max_shots);
        opts.g_tol = g_tol;
        let p = &self.inner;
        let result = py.detach(|| {
            if global_search {
                p.solve_periodic_global(opts)
            } else {
                p.solve_periodic(&mu0, opts)
            }
        });
        let s = result.map_err(|e| {
            shot_error(
                py,
                e,
                "the periodic search failed".to_string(),
                &mu0,
                "the periodic search failed",
            )
        })?;
        let motion = Motion::from_start(p, &s.shot.q0, &s.shot.qd0, &self.info);
        if s.converged {
            return crate::respect::respected_periodic(
                py,
                p,
                &self.info,
                &s,
                global_search,
                motion,
            );
        }
        let partial = Py::new(py, PeriodicSolution::new(&s, global_search, motion))?.into_any();
        Err(search_failed(
            py,
            Reached {
                message: s
                    .failure_line((!global_search).then_some("global_search=True"))
                    .unwrap_or_default(),
                mu: &s.shot.mu,
                h: s.shot.h,
                stop: s.stop.to_string(),
                solution: Some(partial),
                failure: None,
            },
        ))
    }

    /// ‖q(kT) − q0‖ after each of `cycles` cycles of resolved-rate control
    /// q̇ = J⁺ẋ (numpy array of length `cycles`).
    #[pyo3(signature = (cycles = 10))]
    fn drift<'py>(&self, py: Python<'py>, cycles: usize) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let p = &self.inner;
        let d = py.detach(|| p.drift(cycles)).map_err(|e| {
            shot_error(
                py,
                e,
                "resolved-rate control failed".to_string(),
                &[],
                "resolved-rate control failed",
            )
        })?;
        Ok(PyArray1::from_vec(py, d))
    }

    /// The state (q, q̇, r) at `times` (ascending, within [0, period]) of the
    /// motion from μ: a numpy array of shape (len(times), 2n + 1).
    fn trajectory<'py>(
        &self,
        py: Python<'py>,
        mu: Floats<'py>,
        times: PyArrayLike1<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let mu = mu.to_vec();
        let times = vec_of(&times);
        let period = self.inner.task().period();
        let ok = times
            .iter()
            .all(|t| t.is_finite() && (0.0..=period).contains(t))
            && times.windows(2).all(|w| w[0] <= w[1]);
        if !ok {
            return Err(bad_input(
                "times",
                format!("must be finite, ascending and within [0, {period}]"),
            ));
        }
        self.inner.check_mu(&mu).map_err(value_error)?;
        let p = &self.inner;
        let rows = py.detach(|| p.trajectory(&mu, &times)).map_err(|e| {
            shot_error(
                py,
                e,
                "the trajectory failed".to_string(),
                &mu,
                "the shot failed",
            )
        })?;
        let width = 2 * p.chain().dof() + 1;
        matrix(py, rows.len(), width, |r, c| rows[r][c])
    }

    /// The kinematics and dynamics at posture `q` (and velocity `qd`,
    /// zeros by default), as the command line's `inspect`: a dict of
    /// `base` and `tip` (the chain's links, None for a planar arm), `joints`
    /// (names), `limits` (per joint a (lower, upper) tuple or None), `position` (the tip, x = f(q)), `rotation` (3×3,
    /// None for a planar arm), `jacobian` (m×n), `jdot_qd` (J̇q̇),
    /// `manipulability`, `mass_matrix` M(q) (n×n), `coriolis` C(q, q̇)q̇,
    /// `gravity` g(q) (along −z for a robot, −y for a planar arm), and
    /// `kinetic_energy` ½q̇ᵀMq̇. A robot's dynamics are its URDF inertials, a
    /// planar arm's its point masses (as given, else unit).
    #[pyo3(signature = (q, qd = None))]
    fn inspect<'py>(
        &self,
        py: Python<'py>,
        q: PyArrayLike1<'py, f64, AllowTypeChange>,
        qd: Option<PyArrayLike1<'py, f64, AllowTypeChange>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let q = vec_of(&q);
        let qd = qd.map(|v| vec_of(&v));
        let i = self
            .spec
            .inspect_with(self.robot.as_ref(), &q, qd.as_deref())
            .map_err(value_error)?;
        let rows = |v: &Vec<Vec<f64>>| -> PyResult<Bound<'py, PyArray2<f64>>> {
            let cols = v.first().map_or(0, Vec::len);
            matrix(py, v.len(), cols, |r, c| v[r][c])
        };
        let d = PyDict::new(py);
        d.set_item("base", i.base.clone())?;
        d.set_item("tip", i.tip.clone())?;
        d.set_item("joints", i.joints.clone())?;
        let limits: Vec<Option<(f64, f64)>> =
            i.limits.iter().map(|l| l.map(|[a, b]| (a, b))).collect();
        d.set_item("limits", limits)?;
        d.set_item("position", PyArray1::from_slice(py, &i.position))?;
        match &i.rotation {
            Some(r) => d.set_item("rotation", matrix(py, 3, 3, |a, b| r[a][b])?)?,
            None => d.set_item("rotation", py.None())?,
        }
        d.set_item("jacobian", rows(&i.jacobian)?)?;
        d.set_item("jdot_qd", PyArray1::from_slice(py, &i.jdot_qd))?;
        d.set_item("manipulability", i.manipulability)?;
        d.set_item("mass_matrix", rows(&i.mass_matrix)?)?;
        d.set_item("coriolis", PyArray1::from_slice(py, &i.coriolis))?;
        d.set_item("gravity", PyArray1::from_slice(py, &i.gravity))?;
        d.set_item("kinetic_energy", i.kinetic_energy)?;
        Ok(d)
    }

    /// The start posture q0, projected onto the path start (numpy array).
    #[getter]
    fn start_posture<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.start().q0())
    }

    /// The start posture as given (numpy array).
    #[getter]
    fn q0_given<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.start().q_given())
    }

    /// ‖x(t0) − f(q0 as given)‖, before the projection (float).
    #[getter]
    fn start_residual(&self) -> f64 {
        self.inner.start().first_residual()
    }

    /// The orthonormal null-space basis N of J(q0): a numpy array of shape
    /// (n, n − m), one basis vector a column.
    #[getter]
    fn null_basis<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let null = self.inner.start().null();
        matrix(py, null.dof, null.dim, |r, c| null.cols[c][r])
    }

    /// The manipulability w = √det(JJᵀ) at q0 (float).
    #[getter]
    fn manipulability(&self) -> f64 {
        self.inner.start().manipulability()
    }

    /// The redundancy n − m, the length of μ (int).
    #[getter]
    fn redundancy(&self) -> usize {
        self.inner.redundancy()
    }

    /// The number of joints n (int).
    #[getter]
    fn dof(&self) -> usize {
        self.inner.chain().dof()
    }

    /// The link lengths of a planar arm (numpy array); None for a robot.
    #[getter]
    fn links<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        let resolved = self.spec.resolved();
        let links = resolved.links.filter(|_| self.robot.is_none())?;
        Some(PyArray1::from_slice(py, &links))
    }

    /// "velocity" or "kinetic".
    #[getter]
    fn cost(&self) -> &'static str {
        cost_name(self.spec.resolved().cost.unwrap_or(CostKind::Velocity))
    }

    /// The integrator tolerance (float).
    #[getter]
    fn tol(&self) -> f64 {
        self.inner.tol()
    }

    /// The period T (float).
    #[getter]
    fn period(&self) -> f64 {
        self.inner.task().period()
    }

    fn __repr__(&self) -> String {
        let arm = match (&self.robot, &self.spec.resolved().links) {
            (Some(r), _) => format!("robot='{}', tip='{}'", r.name(), r.tip()),
            (None, links) => format!("links={:?}", links.as_deref().unwrap_or_default()),
        };
        format!(
            "Problem({arm}, cost='{}', q0={:?}, tol={:e}, period={})",
            self.cost(),
            self.inner.start().q0(),
            self.inner.tol(),
            self.inner.task().period()
        )
    }
}

/// The problem keys of Python keyword arguments: numpy arrays as lists, paths
/// as strings, then the one description of a problem (unknown keys refused;
/// pythonize reads it, serde_path_to_error names the key that is wrong).
fn spec_of(keys: Option<&Bound<'_, PyDict>>) -> PyResult<ProblemSpec> {
    let Some(keys) = keys else {
        return Ok(ProblemSpec::default());
    };
    let py = keys.py();
    let os = py.import("os")?;
    let plain = PyDict::new(py);
    for (k, v) in keys.iter() {
        let v = if v.hasattr("tolist")? {
            v.call_method0("tolist")?
        } else if v.hasattr("__fspath__")? {
            os.call_method1("fspath", (v,))?
        } else {
            v
        };
        plain.set_item(k, v)?;
    }
    // the key in the message: "cost: unknown variant `potential`, …"
    let mut keys = pythonize::Depythonizer::from_object(plain.as_any());
    serde_path_to_error::deserialize::<_, ProblemSpec>(&mut keys).map_err(|e| {
        let key = e.path().to_string();
        let key = if key == "." { "problem" } else { &key };
        pyo3::exceptions::PyValueError::new_err(one_line(&format!("{key}: {}", e.inner())))
    })
}
