//! The JSON the commands print with `--json`: one typed struct per object,
//! every field documented in docs/json.md (a test checks that the document
//! and the output name the same fields). Non-finite numbers are written as
//! `null` (serde_json's rule), never as NaN.

use crate::format::one_line;
use cyclik::ode::OdeError;
use cyclik::periodic::{Metric, PeriodicError};
use cyclik::{Chain, Problem, Solution, Task};
use serde::Serialize;

/// What a failed shot reached (the `failure` object).
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct FailureJson {
    /// "singular", "step_budget", "integration" or "other"
    pub kind: &'static str,
    /// the time reached
    pub t: Option<f64>,
    /// the posture there (singular)
    pub q: Option<Vec<f64>>,
    /// the manipulability there (singular)
    pub manipulability: Option<f64>,
    /// the step budget (step_budget)
    pub max_steps: Option<usize>,
    /// the error in one line
    pub message: String,
}

impl FailureJson {
    /// The failure object of an error.
    pub fn of(e: &PeriodicError) -> Self {
        let mut f = Self {
            kind: "other",
            t: None,
            q: None,
            manipulability: None,
            max_steps: None,
            message: one_line(&e.to_string()),
        };
        match e {
            PeriodicError::SingularOnPath { t, q, w } => {
                (f.kind, f.t, f.q, f.manipulability) =
                    ("singular", Some(*t), Some(q.clone()), Some(*w));
            }
            PeriodicError::Integration {
                source: OdeError::StepBudget { t, max_steps },
            } => {
                (f.kind, f.t, f.max_steps) = ("step_budget", Some(*t), Some(*max_steps));
            }
            PeriodicError::Integration { source } => {
                f.kind = "integration";
                f.t = match source {
                    OdeError::StepSizeUnderflow { t, .. } | OdeError::NonFinite { t } => Some(*t),
                    _ => None,
                };
            }
            _ => {}
        }
        f
    }
}

/// A search that failed before it had a solution (`solve`, `periodic`,
/// `drift` when a shot fails outright).
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct SearchFailedJson {
    /// always false
    pub converged: bool,
    /// the μ the search started from (solve), else empty
    pub mu: Vec<f64>,
    /// accepted iterations (0)
    pub iterations: usize,
    /// shots made
    pub shots: usize,
    /// the error in one line
    pub error: String,
    /// what the failed shot reached
    pub failure: FailureJson,
}

/// `solve --json`.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct SolveJson {
    /// H ≤ the H tolerance reached
    pub converged: bool,
    /// "gradient" or "newton"
    pub method: &'static str,
    /// "velocity" or "kinetic"
    pub cost_kind: String,
    /// the null-space parameter μ
    pub mu: Vec<f64>,
    /// the projected start posture
    pub q0: Vec<f64>,
    /// the start posture as given
    pub q0_given: Vec<f64>,
    /// ‖x(t0) − f(q0_given)‖ before the projection
    pub start_residual: f64,
    /// q̇(t0) = J⁺ẋ(t0) − Nμ
    pub qd0: Vec<f64>,
    /// H = ½‖e‖²
    pub h: f64,
    /// e = q(t1) − q(t0)
    pub e: Vec<f64>,
    /// the cost r over the period
    pub cost: f64,
    /// accepted iterations
    pub iterations: usize,
    /// shots made
    pub shots: usize,
    /// q̇(t1) − q̇(t0)
    pub qd_mismatch: Vec<f64>,
    /// ‖q̇(t1) − q̇(t0)‖
    pub qd_mismatch_norm: f64,
    /// turns of (θ2, θ3) about (0, 0), 3-link arms only
    pub winding: Option<i64>,
    /// right-hand-side evaluations of the final shot
    pub evaluations: usize,
    /// why the search stopped, when it did not converge
    pub stop: Option<String>,
    /// the last shot that failed on the way
    pub failure: Option<FailureJson>,
    /// "given", "seed" or "best": where q0 came from
    pub start_source: &'static str,
    /// the chain's joint names, in the order of q (a URDF's; q1…qn for a
    /// planar arm)
    pub joint_names: Vec<String>,
    /// "newton" when the gradient search stopped short and Newton finished it
    pub fallback: Option<&'static str>,
    /// "newton" when the gradient search converged and Newton, from its μ,
    /// closed the motion further (the default `solve`); null otherwise
    pub closed_by: Option<&'static str>,
    /// the paper's gradient search's own accepted iterations (the paper's
    /// count; `iterations` counts Newton's too); null with `--method newton`
    pub gradient_iterations: Option<usize>,
    /// the most any joint leaves its [lower, upper] limits along the motion
    /// (0 inside; null for an arm without limits)
    pub max_limit_violation: Option<f64>,
    /// the least period at which this joint path meets the joints' velocity
    /// limits (the URDF's) and `--accel-limits` (null: no such limits)
    pub min_period: Option<f64>,
    /// what the joint limits did: "respect", "report" or "ignore"; null for
    /// an arm without limits
    pub limits: Option<&'static str>,
    /// each joint that touches its limit (narrowed by the margin), with the
    /// first time within 1e-6 of it
    pub active_limits: Vec<ActiveLimitJson>,
    /// the cost of the unconstrained extremal where respect changed the
    /// motion; null where the limits changed nothing
    pub unconstrained_cost: Option<f64>,
    /// under respect, where the free extremal solve found has no motion
    /// inside the limits and another extremal of the default range does:
    /// which (null otherwise)
    pub respect_other_extremal: Option<OtherExtremalJson>,
    /// the period T this motion was solved at (with `--period auto`, the
    /// min_period of a first solve at T = 1)
    pub period: f64,
    /// what jumps from the end of the cycle back to its start
    pub seam: Option<SeamJson>,
    /// the names of the trajectory's columns (`--trajectory -`)
    pub trajectory_columns: Option<Vec<String>>,
    /// one period sampled uniformly, one row a time (`--trajectory -`)
    pub trajectory: Option<Vec<Vec<f64>>>,
    /// warnings of this run: a start posture outside the joint limits that
    /// `allow_outside_limits` let through (the line stderr shows); empty
    /// otherwise
    pub warnings: Vec<String>,
}

/// The extremal respect continued inside the limits when the one solve
/// found has no motion inside.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct OtherExtremalJson {
    /// μ of the free extremal solve found (no motion inside from it)
    pub first_mu: Vec<f64>,
    /// μ of the free extremal the result was found from
    pub extremal_mu: Vec<f64>,
    /// that extremal's free cost
    pub free_cost: f64,
    /// the other extremals of the default range tried
    pub tried: usize,
}

impl SolveJson {
    /// The object of a solution of a problem.
    pub fn of<C: Chain, T: Task, K: Metric>(p: &Problem<C, T, K>, s: &Solution) -> Self {
        let shot = &s.shot;
        Self {
            converged: s.converged,
            method: s.method.name(),
            cost_kind: p.cost().name().to_string(),
            mu: shot.mu.clone(),
            q0: shot.q0.clone(),
            q0_given: p.start().q_given().to_vec(),
            start_residual: p.start().first_residual(),
            qd0: shot.qd0.clone(),
            h: shot.h,
            e: shot.e.clone(),
            cost: shot.cost,
            iterations: s.iterations,
            shots: s.shots,
            qd_mismatch: shot.qd_mismatch.clone(),
            qd_mismatch_norm: norm(&shot.qd_mismatch),
            winding: shot.winding,
            evaluations: shot.stats.evaluations,
            stop: (!s.converged).then(|| s.stop.to_string()),
            failure: s.last_failure.as_ref().map(FailureJson::of),
            start_source: "given",
            joint_names: vec![],
            fallback: None,
            closed_by: None,
            gradient_iterations: None,
            max_limit_violation: None,
            min_period: None,
            limits: None,
            active_limits: vec![],
            unconstrained_cost: None,
            respect_other_extremal: None,
            period: p.task().period(),
            seam: None,
            trajectory_columns: None,
            trajectory: None,
            warnings: vec![],
        }
    }
}

/// A joint on its limit (`active_limits`).
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct ActiveLimitJson {
    /// the joint's name
    pub joint: String,
    /// "lower" or "upper"
    pub side: &'static str,
    /// the first time the joint is within 1e-6 of the limit
    pub t: f64,
    /// the time it rests on the limit from (an arc of respect), or null
    pub enter: Option<f64>,
    /// the time it leaves the limit (an arc of respect), or null
    pub leave: Option<f64>,
}

/// One extremal in `extremals --json`.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct ExtremalJson {
    /// μ
    pub mu: Vec<f64>,
    /// the cost r
    pub cost: f64,
    /// turns of (θ2, θ3) about (0, 0), 3-link arms only
    pub winding: Option<i64>,
    /// H = ½‖e‖²
    pub h: f64,
    /// the least cost of all found
    pub global: bool,
    /// q̇(t0)
    pub qd0: Vec<f64>,
    /// q̇(t1) − q̇(t0)
    pub qd_mismatch: Vec<f64>,
    /// the most any joint leaves its limits along the motion (null: no limits)
    pub max_limit_violation: Option<f64>,
    /// the least period at which this joint path meets the joints' velocity
    /// limits (the URDF's) and `--accel-limits` (null: no such limits)
    pub min_period: Option<f64>,
    /// what the joint limits did: "respect", "report" or "ignore"; null for
    /// an arm without limits
    pub limits: Option<&'static str>,
    /// each joint that touches its limit, with the first time within 1e-6
    pub active_limits: Vec<ActiveLimitJson>,
    /// the free extremal's cost when respect replaced it by the least-cost
    /// closed motion inside the limits from it (null: unchanged)
    pub unconstrained_cost: Option<f64>,
    /// under respect: "unchanged" (the free extremal stays inside),
    /// "inside" (replaced by the motion inside) or "not_found" (no motion
    /// inside was found from it: the free extremal, with its violation);
    /// null in the other modes
    pub respect: Option<&'static str>,
}

/// `extremals --json`.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct ExtremalsJson {
    /// the extremals found, sorted by μ (lexicographically for a vector μ)
    pub extremals: Vec<ExtremalJson>,
    /// the μ range searched
    pub mu_range: [f64; 2],
    /// where the range came from: "given", "manipulability" ([−w, w]) or
    /// "velocity_limits" (every joint within its velocity limit at t0)
    pub mu_range_source: &'static str,
    /// samples of Nᵀe over the range (for a vector μ, Halton points of the
    /// cube `mu_range` in every coordinate)
    pub samples: usize,
    /// how the extremals were looked for: "brackets" (a scalar μ: every sign
    /// change of Nᵀe between samples refined) or "newton_from_seeds" (a
    /// vector μ: Newton from μ = 0, the cube's centre and the lowest samples of H,
    /// spread apart; a zero no start leads to is missed)
    pub search: &'static str,
    /// the Newton starts of "newton_from_seeds" (null for "brackets")
    pub seeds: Option<usize>,
    /// the chain's joint names, in the order of q (a URDF's; q1…qn for a
    /// planar arm)
    pub joint_names: Vec<String>,

    /// warnings of this run: a start posture outside the joint limits that
    /// `allow_outside_limits` let through (the line stderr shows); empty
    /// otherwise
    pub warnings: Vec<String>,
}

/// `periodic --json`.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct PeriodicJson {
    /// ½‖G‖² ≤ the tolerance reached
    pub converged: bool,
    /// the periodic start posture
    pub q0: Vec<f64>,
    /// its coordinates along the self-motion manifold from the given posture
    pub alpha: Vec<f64>,
    /// μ
    pub mu: Vec<f64>,
    /// q̇(t0)
    pub qd0: Vec<f64>,
    /// the cost r
    pub cost: f64,
    /// H = ½‖q(t1) − q(t0)‖²
    pub h: f64,
    /// ½‖G‖², G = (Nᵀ(q(t1) − q0), Nᵀ(q̇(t1) − q̇0))
    pub residual: f64,
    /// q̇(t1) − q̇(t0)
    pub qd_mismatch: Vec<f64>,
    /// ‖q̇(t1) − q̇(t0)‖
    pub qd_mismatch_norm: f64,
    /// turns of (θ2, θ3) about (0, 0), 3-link arms only
    pub winding: Option<i64>,
    /// accepted Newton iterations
    pub iterations: usize,
    /// shots made
    pub shots: usize,
    /// whether the whole manifold was searched (--global)
    pub global_search: bool,
    /// why the search stopped, when it did not converge
    pub stop: Option<String>,
    /// "minimum", "maximum", "saddle" or "flat": the stationary point of r*
    /// along the self-motion set (null: not converged, or not checked)
    pub kind: Option<&'static str>,
    /// the Hessian of r* along the self-motion set, its eigenvalues
    /// ascending (empty when `kind` is null)
    pub curvature: Vec<f64>,
    /// how many of those directions leave r* unchanged where the check
    /// probed it (a symmetry: the result is one of a family of equal
    /// optima); 0 when `kind` is null or "flat"
    pub constant_directions: usize,
    /// descents from a maximum or a saddle that converged again, lower
    pub descents: usize,
    /// the most any joint leaves its limits along the motion (null: no limits)
    pub max_limit_violation: Option<f64>,
    /// what the joint limits did: "respect", "report" or "ignore"; null for
    /// an arm without limits
    pub limits: Option<&'static str>,
    /// each joint that touches its limit, with the first time within 1e-6
    pub active_limits: Vec<ActiveLimitJson>,
    /// the free fully periodic optimum's cost when respect kept the motion
    /// inside the limits (null: the free one is the result)
    pub unconstrained_cost: Option<f64>,
    /// how respect found the start inside the limits (null: it did not move it)
    pub respect_search: Option<RespectSearchJson>,
    /// the least period at which this joint path meets the joints' velocity
    /// limits (the URDF's) and `--accel-limits` (null: no such limits)
    pub min_period: Option<f64>,
    /// the period T this motion was solved at (with `--period auto`, the
    /// min_period of a first search at T = 1)
    pub period: f64,
    /// "given", "seed" or "best": where the posture the search started from came from
    pub start_source: &'static str,
    /// the chain's joint names, in the order of q (a URDF's; q1…qn for a
    /// planar arm)
    pub joint_names: Vec<String>,
    /// what jumps from the end of the cycle back to its start
    pub seam: Option<SeamJson>,
    /// the names of the trajectory's columns (`--trajectory -`)
    pub trajectory_columns: Option<Vec<String>>,
    /// one period sampled uniformly, one row a time (`--trajectory -`)
    pub trajectory: Option<Vec<Vec<f64>>>,
    /// warnings of this run: a start posture outside the joint limits that
    /// `allow_outside_limits` let through (the line stderr shows); empty
    /// otherwise
    pub warnings: Vec<String>,
}

/// The seam of a cycle: values at its end minus values at its start.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct SeamJson {
    /// q(t1) − q(t0)
    pub q: Vec<f64>,
    /// q̇(t1) − q̇(t0)
    pub qd: Vec<f64>,
    /// q̈(t1) − q̈(t0)
    pub qdd: Vec<f64>,
}

/// One sample of `sweep --json`.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct SweepSampleJson {
    /// μ
    pub mu: f64,
    /// H = ½‖e‖², null when the shot failed
    pub h: Option<f64>,
    /// the cost r, null when the shot failed
    pub cost: Option<f64>,
    /// "ok", or why the shot failed
    pub status: String,
}

/// `sweep --json` (and a sweep in a batch).
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct SweepJson {
    /// the samples, in the order of μ
    pub samples: Vec<SweepSampleJson>,
    /// shots that failed
    pub failed: usize,
    /// warnings of this run: a start posture outside the joint limits that
    /// `allow_outside_limits` let through (the line stderr shows); empty
    /// otherwise
    pub warnings: Vec<String>,
}

/// A batch line that could not run.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct BatchErrorJson {
    /// the 1-based line number of the input
    pub line: usize,
    /// the error, in one line
    pub error: String,
    /// "bad_input" (the line, or the problem it describes) or "search_failed"
    pub kind: &'static str,
}

/// `drift --json`.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct DriftJson {
    /// ‖q(kT) − q0‖ after each cycle k
    pub drift: Vec<f64>,
    /// cycles run
    pub cycles: usize,
    /// the projected start posture
    pub q0: Vec<f64>,
    /// "given", "seed" or "best": where q0 came from
    pub start_source: &'static str,
    /// the chain's joint names, in the order of q (a URDF's; q1…qn for a
    /// planar arm)
    pub joint_names: Vec<String>,
    /// warnings of this run: a start posture outside the joint limits that
    /// `allow_outside_limits` let through (the line stderr shows); empty
    /// otherwise
    pub warnings: Vec<String>,
}

/// `drift --json` when a shot fails.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct DriftFailedJson {
    /// the drift up to the failure (empty)
    pub drift: Vec<f64>,
    /// the error in one line
    pub error: String,
    /// what the failed shot reached
    pub failure: FailureJson,
}

/// ‖v‖.
pub fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// One JSON line of a value.
pub fn line<T: Serialize>(v: &T) -> String {
    // the structs above hold nothing serde_json cannot write
    serde_json::to_string(v).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

/// How `periodic` under respect found its start inside the limits.
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct RespectSearchJson {
    /// the starts walked along the self-motion loop
    pub starts: usize,
    /// of them, the ones inside the limits with a closed motion inside
    pub inside: usize,
    /// constrained searches run (the walk's and the refinement's)
    pub evaluations: usize,
    /// the least lies at the edge of the loop's part inside the limits: the
    /// start rests on a limit and the velocity jumps at the cycle boundary
    pub at_edge: bool,
    /// the cost of the free fixed-start extremal from the same start
    pub fixed_start_free_cost: f64,
    /// the routes the limits leave on the self-motion loop: runs of
    /// consecutive starts with a closed motion inside, ordered by `from`
    pub routes: Vec<RouteJson>,
    /// the route taken (an index into `routes`): the one with the least
    /// cost; null above redundancy 1, where the search stays near the free
    /// optimum's start and walks no routes (`routes` is empty)
    pub route: Option<usize>,
}

/// One route of `periodic` under respect.
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct RouteJson {
    /// where it begins and ends along the loop: arc length in joint space
    /// (rad) from the free periodic optimum's start, in the walk's
    /// direction; `from` is negative for a route through that start
    pub from: f64,
    /// where it ends (≥ `from`)
    pub to: f64,
    /// the starts walked on it (0.05 rad apart)
    pub starts: usize,
    /// the least cost among them, before the refinement between starts
    pub least_cost: f64,
}
