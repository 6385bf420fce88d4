//! A cyclic-task problem: arm, task, cost, start posture and tolerance,
//! checked once by [`ProblemBuilder::build`].

use crate::start::{Basis, Start};
use crate::{Cost, Metric, PeriodicError, Task, VelocityNorm, linspace};
use cyclik_kinematics::{Chain, KinematicsError};
use cyclik_ode::Method;

/// A start posture is accepted when its first residual ‖x(t0) ⊖ f(q)‖ is at
/// most this fraction of the arm's reach (the paper prints postures to four
/// decimals, so they sit up to 1e-4 off the path).
pub const OFF_PATH_LIMIT: f64 = 1e-3;

/// Default step budget of one shot: Task 1 needs 40 to 400 steps at tol 1e-10.
pub const DEFAULT_MAX_STEPS: usize = 100_000;

/// Samples of the path checked against the chain's workspace.
pub const REACH_SAMPLES: usize = 2_048;

/// A cyclic-task problem. Built by [`Problem::builder`]; every field is
/// checked there, once, and none changes afterwards.
#[derive(Clone, Debug)]
pub struct Problem<C: Chain, T: Task, K: Metric = VelocityNorm> {
    chain: C,
    task: T,
    cost: Cost<K>,
    tol: f64,
    max_steps: usize,
    method: Method,
    /// whether `method` was chosen by the caller (not the default)
    method_set: bool,
    start: Start,
}

/// The builder of a [`Problem`]: the chain and the task first, then what
/// differs from the defaults (velocity-norm cost, tolerance 1e-10, DOP853,
/// [`DEFAULT_MAX_STEPS`]), then the start posture, then [`ProblemBuilder::build`].
#[derive(Clone, Debug)]
#[must_use]
pub struct ProblemBuilder<C: Chain, T: Task, K: Metric = VelocityNorm> {
    chain: C,
    task: T,
    cost: Cost<K>,
    tol: f64,
    max_steps: usize,
    method: Method,
    method_set: bool,
    q0: Option<Vec<f64>>,
}

impl<C: Chain, T: Task> Problem<C, T, VelocityNorm> {
    /// Starts building a problem for this arm and this task.
    pub fn builder(chain: C, task: T) -> ProblemBuilder<C, T, VelocityNorm> {
        ProblemBuilder {
            chain,
            task,
            cost: Cost::velocity(),
            tol: 1e-10,
            max_steps: DEFAULT_MAX_STEPS,
            method: Method::Dop853,
            method_set: false,
            q0: None,
        }
    }
}

impl<C: Chain, T: Task, K: Metric> ProblemBuilder<C, T, K> {
    /// The cost.
    pub fn cost<K2: Metric>(self, cost: Cost<K2>) -> ProblemBuilder<C, T, K2> {
        ProblemBuilder {
            chain: self.chain,
            task: self.task,
            cost,
            tol: self.tol,
            max_steps: self.max_steps,
            method: self.method,
            method_set: self.method_set,
            q0: self.q0,
        }
    }
    /// The integrator tolerance (rtol = atol), in [1e-15, 1e-2].
    pub fn tol(mut self, tol: f64) -> Self {
        self.tol = tol;
        self
    }
    /// The most integrator steps per shot (accepted and rejected), ≥ 1.
    pub fn max_steps(mut self, max_steps: usize) -> Self {
        self.max_steps = max_steps;
        self
    }
    /// The integration method (an adaptive one).
    pub fn method(mut self, method: Method) -> Self {
        self.method = method;
        self.method_set = true;
        self
    }
    /// The start posture (projected onto x(t0) by the build).
    pub fn start(mut self, q0: &[f64]) -> Self {
        self.q0 = Some(q0.to_vec());
        self
    }

    /// Checks everything against everything, once: the task dimension
    /// against the chain's, the redundancy, the cost against the chain, the
    /// tolerance, the step budget, the path against the workspace (sampled at
    /// [`REACH_SAMPLES`] times, when the chain can tell), and the start
    /// posture (at most [`OFF_PATH_LIMIT`]·reach off the path, regular once
    /// projected).
    pub fn build(self) -> Result<Problem<C, T, K>, PeriodicError> {
        let (n, m) = (self.chain.dof(), self.chain.task_dim());
        if self.task.dim() != m {
            return Err(PeriodicError::Mismatch {
                what: "task dimension",
                expected: m,
                got: self.task.dim(),
            });
        }
        if n <= m {
            return Err(KinematicsError::NotRedundant { dof: n, task: m }.into());
        }
        if !(1e-15..=1e-2).contains(&self.tol) {
            return Err(PeriodicError::BadValue {
                what: "tolerance",
                value: self.tol,
                want: "between 1e-15 and 1e-2",
            });
        }
        if self.max_steps == 0 {
            return Err(PeriodicError::BadCount {
                what: "max_steps",
                value: 0,
                want: "at least 1",
            });
        }
        if matches!(self.method, Method::Rk4 { .. }) {
            return Err(PeriodicError::FixedStepMethod);
        }
        crate::task::positive("period", self.task.period())?;
        self.cost.metric().check(&self.chain)?;
        if let Some((_, g)) = self.cost.posture() {
            g.check(n)?;
        }
        check_reach(&self.chain, &self.task)?;
        let q0 = self.q0.ok_or(PeriodicError::MissingStart { dof: n })?;
        let limit = OFF_PATH_LIMIT * self.chain.reach();
        let start = Start::new(&self.chain, &self.task, &q0, Basis::Fresh, limit)?;
        Ok(Problem {
            chain: self.chain,
            task: self.task,
            cost: self.cost,
            tol: self.tol,
            max_steps: self.max_steps,
            method: self.method,
            method_set: self.method_set,
            start,
        })
    }
}

/// Every point of the path sampled at [`REACH_SAMPLES`] times must be
/// reachable, when the chain knows ([`Chain::reaches`]): else
/// [`PeriodicError::Unreachable`] at the first time out of reach. The
/// builder checks it; a search for a start posture on the path checks it
/// first, so that a path out of reach is said as such.
pub fn check_reach<C: Chain, T: Task>(chain: &C, task: &T) -> Result<(), PeriodicError> {
    let m = chain.task_dim();
    for t in linspace(0.0, task.period(), REACH_SAMPLES) {
        let (x, _, _) = task.eval(t);
        if chain.reaches(&x[..m]) == Some(false) {
            return Err(PeriodicError::Unreachable {
                t,
                x: x[..m].to_vec(),
            });
        }
    }
    Ok(())
}

impl<C: Chain, T: Task, K: Metric> Problem<C, T, K> {
    /// The arm.
    pub fn chain(&self) -> &C {
        &self.chain
    }
    /// The task.
    pub fn task(&self) -> &T {
        &self.task
    }
    /// The cost.
    pub fn cost(&self) -> &Cost<K> {
        &self.cost
    }
    /// The integrator tolerance (rtol = atol).
    pub fn tol(&self) -> f64 {
        self.tol
    }
    /// The step budget of one shot.
    pub fn max_steps(&self) -> usize {
        self.max_steps
    }
    /// The integration method of single shots and searches.
    pub fn method(&self) -> Method {
        self.method
    }
    /// The integration method of many independent shots (sweeps, the
    /// sampling of extremals): the problem's method when it was set
    /// ([`ProblemBuilder::method`]), else the one measured best at this
    /// tolerance on the shot (docs/PERFORMANCE.md, "Integrators by
    /// tolerance": Vern9 from 1e-12 to 1e-8, with 17–20 % fewer evaluations
    /// than DOP853 and smaller errors), DOP853 outside what was measured.
    pub fn sampling_method(&self) -> Method {
        if self.method_set || !(1e-12..=1e-8).contains(&self.tol) {
            self.method
        } else {
            Method::Vern9
        }
    }
    /// The prepared start.
    pub fn start(&self) -> &Start {
        &self.start
    }
    /// n − m, the degree of redundancy (the length of μ).
    pub fn redundancy(&self) -> usize {
        self.chain.dof() - self.chain.task_dim()
    }

    /// The same problem from another start posture (checked like the first).
    pub fn with_start(&self, q0: &[f64]) -> Result<Self, PeriodicError>
    where
        C: Clone,
        T: Clone,
        K: Clone,
    {
        let limit = OFF_PATH_LIMIT * self.chain.reach();
        Ok(self.with_prepared_start(Start::new(
            &self.chain,
            &self.task,
            q0,
            Basis::Fresh,
            limit,
        )?))
    }

    /// The same problem on another type of the same arm (a facade's enum of
    /// chains wrapping this one, say), without checking everything again:
    /// the wrapped chain must agree with this one in its dimensions, its reach
    /// and its forward kinematics at the start posture (exactly), or
    /// [`PeriodicError::ChainChanged`] says which differs.
    pub fn map_chain<C2: Chain>(
        self,
        wrap: impl FnOnce(C) -> C2,
    ) -> Result<Problem<C2, T, K>, PeriodicError> {
        let q0 = self.start.q0().to_vec();
        let (dof, dim, reach, x) = (
            self.chain.dof(),
            self.chain.task_dim(),
            self.chain.reach(),
            self.chain.forward(&q0),
        );
        let chain = wrap(self.chain);
        let what = if chain.dof() != dof {
            Some("degrees of freedom")
        } else if chain.task_dim() != dim {
            Some("task dimension")
        } else if chain.reach() != reach {
            Some("reach")
        } else if chain.forward(&q0) != x {
            Some("forward kinematics")
        } else {
            None
        };
        if let Some(what) = what {
            return Err(PeriodicError::ChainChanged { what });
        }
        Ok(Problem {
            chain,
            task: self.task,
            cost: self.cost,
            tol: self.tol,
            max_steps: self.max_steps,
            method: self.method,
            method_set: self.method_set,
            start: self.start,
        })
    }

    /// The same problem from a start prepared elsewhere (the fully periodic
    /// search moves its start along the self-motion manifold).
    pub(crate) fn with_prepared_start(&self, start: Start) -> Self
    where
        C: Clone,
        T: Clone,
        K: Clone,
    {
        Self {
            start,
            ..self.clone()
        }
    }

    /// The same problem with at most `max_steps` steps a shot (a trial of a
    /// search that should fail fast where the motion runs away).
    pub(crate) fn with_step_budget(&self, max_steps: usize) -> Self
    where
        C: Clone,
        T: Clone,
        K: Clone,
    {
        Self {
            max_steps: max_steps.clamp(1, self.max_steps),
            ..self.clone()
        }
    }

    /// The integrator options of one shot: rtol = atol = tol, the step budget.
    pub fn ode_options(&self) -> cyclik_ode::Options {
        let mut o = cyclik_ode::Options::tol(self.tol);
        o.max_steps = self.max_steps;
        o
    }

    /// Checks μ: n − m finite values.
    pub fn check_mu(&self, mu: &[f64]) -> Result<(), PeriodicError> {
        let k = self.redundancy();
        if mu.len() != k {
            return Err(PeriodicError::Mismatch {
                what: "mu",
                expected: k,
                got: mu.len(),
            });
        }
        if let Some(&v) = mu.iter().find(|v| !v.is_finite()) {
            return Err(PeriodicError::BadValue {
                what: "mu",
                value: v,
                want: "finite",
            });
        }
        Ok(())
    }

    /// Fails with [`PeriodicError::NotScalar`] unless the redundancy is 1.
    pub fn require_scalar(&self, what: &'static str) -> Result<(), PeriodicError> {
        match self.redundancy() {
            1 => Ok(()),
            redundancy => Err(PeriodicError::NotScalar { what, redundancy }),
        }
    }
}
