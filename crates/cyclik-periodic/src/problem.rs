//! A cyclic-task problem: arm, path, cost, start posture and tolerance, checked
//! and prepared once (projection of the start posture, N and J⁺ẋ at t0).

use crate::PeriodicError;
use crate::cost::Cost;
use crate::task::{Circle, Ellipse, Spline, Task};
use cyclik_kinematics::{
    Chain, KinematicsError, MAX_DOF, NullBasis, PROJECTION_TOL, PlanarChain, TaskVector, Vector,
    check_regular, manipulability, null_basis, pinv_apply, project_onto,
};

/// A start posture is accepted when its first residual ‖x(t0) − f(q)‖ is at
/// most this fraction of the arm's reach Σlᵢ (SPEC §4).
pub const OFF_PATH_LIMIT: f64 = 1e-3;

/// The task paths cyclik knows, behind one enum so that the integrator's inner
/// loop dispatches statically.
#[derive(Clone, Debug, PartialEq)]
pub enum Path {
    /// a circle (SPEC §5)
    Circle(Circle),
    /// an ellipse
    Ellipse(Ellipse),
    /// a closed periodic cubic spline through waypoints
    Spline(Spline),
}

impl Task for Path {
    fn dim(&self) -> usize {
        match self {
            Path::Circle(c) => c.dim(),
            Path::Ellipse(e) => e.dim(),
            Path::Spline(s) => s.dim(),
        }
    }
    fn period(&self) -> f64 {
        match self {
            Path::Circle(c) => c.period(),
            Path::Ellipse(e) => e.period(),
            Path::Spline(s) => s.period(),
        }
    }
    #[inline]
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        match self {
            Path::Circle(c) => c.eval(t),
            Path::Ellipse(e) => e.eval(t),
            Path::Spline(s) => s.eval(t),
        }
    }
}

/// Everything fixed at t0 once the start posture is known.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Start {
    /// the start posture as given
    pub q_given: Vector,
    /// the projected start posture, f(q0) = x(t0) to 1e-13
    pub q0: Vector,
    /// ‖x(t0) − f(q_given)‖
    pub first_residual: f64,
    /// orthonormal null-space basis N of J(q0)
    pub null: NullBasis,
    /// the particular (minimal-norm) initial velocity J⁺ẋ(t0)
    pub qd_particular: Vector,
    /// manipulability w at q0
    pub w: f64,
}

/// A cyclic-task problem.
#[derive(Clone, Debug)]
pub struct Problem<C: Chain = PlanarChain> {
    /// the arm
    pub chain: C,
    /// the path
    pub path: Path,
    /// the cost
    pub cost: Cost,
    /// integrator tolerance (rtol = atol)
    pub tol: f64,
    /// most integrator steps per shot (accepted and rejected): a shot never
    /// runs away ([`DEFAULT_MAX_STEPS`])
    pub max_steps: usize,
    /// the prepared start
    pub start: Start,
}

/// Default step budget of one shot: Task 1 needs 40 to 400 steps at tol 1e-10.
pub const DEFAULT_MAX_STEPS: usize = 100_000;

impl<C: Chain> Problem<C> {
    /// Checks the parts against each other and prepares the start: the given
    /// posture is projected onto the path (SPEC §4), rejected when it is more
    /// than [`OFF_PATH_LIMIT`]·Σlᵢ off, and must not be singular.
    pub fn new(
        chain: C,
        path: Path,
        cost: Cost,
        q0: &[f64],
        tol: f64,
    ) -> Result<Self, PeriodicError> {
        let n = chain.dof();
        let m = chain.task_dim();
        if path.dim() != m {
            return Err(PeriodicError::Mismatch {
                what: "task dimension",
                expected: m,
                got: path.dim(),
            });
        }
        if n <= m {
            return Err(KinematicsError::NotRedundant { dof: n, task: m }.into());
        }
        if q0.len() != n {
            return Err(PeriodicError::Mismatch {
                what: "start posture q0",
                expected: n,
                got: q0.len(),
            });
        }
        cyclik_kinematics::check_len("start posture", q0, n)?;
        if !(1e-15..=1e-2).contains(&tol) {
            return Err(PeriodicError::BadValue {
                what: "tolerance",
                value: tol,
                want: "between 1e-15 and 1e-2",
            });
        }
        if let Some((rho, _)) = &cost.posture {
            crate::task::finite("rho", *rho)?;
        }
        let start = prepare_start(&chain, &path, q0)?;
        Ok(Self {
            chain,
            path,
            cost,
            tol,
            max_steps: DEFAULT_MAX_STEPS,
            start,
        })
    }

    /// n − m, the degree of redundancy (the length of μ).
    pub fn redundancy(&self) -> usize {
        self.chain.dof() - self.chain.task_dim()
    }

    /// The same problem from another start posture.
    pub fn with_start(&self, q0: &[f64]) -> Result<Self, PeriodicError>
    where
        C: Clone,
    {
        let mut p = Self::new(
            self.chain.clone(),
            self.path.clone(),
            self.cost.clone(),
            q0,
            self.tol,
        )?;
        p.max_steps = self.max_steps;
        Ok(p)
    }

    /// The integrator options of one shot: DOP853 at rtol = atol = tol, the
    /// step budget [`Problem::max_steps`].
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

    /// The initial velocity for μ (eq. 19, 22): q̇(t0) = J⁺ẋ(t0) − Nμ.
    pub fn initial_velocity(&self, mu: &[f64]) -> Vector {
        let nm = self.start.null.mul(mu);
        let mut qd = [0.0; MAX_DOF];
        for i in 0..self.chain.dof() {
            qd[i] = self.start.qd_particular[i] - nm[i];
        }
        qd
    }
}

pub(crate) fn prepare_start<C: Chain>(
    chain: &C,
    path: &Path,
    q0: &[f64],
) -> Result<Start, PeriodicError> {
    let n = chain.dof();
    let (x0, xd0, _) = path.eval(0.0);
    let m = chain.task_dim();
    // First residual before projecting, to accept or reject the posture.
    let f = chain.forward(q0);
    let first = (0..m).map(|i| (x0[i] - f[i]).powi(2)).sum::<f64>().sqrt();
    let limit = OFF_PATH_LIMIT * chain.reach();
    if !(first <= limit) {
        return Err(PeriodicError::OffPath {
            residual: first,
            limit,
        });
    }
    let p = project_onto(chain, &x0[..m], q0, PROJECTION_TOL)?;
    let j = chain.jacobian(&p.q[..n]);
    check_regular(&j).map_err(|_| PeriodicError::SingularStart {
        w: manipulability(&j),
        q: p.q[..n].to_vec(),
    })?;
    let null = null_basis(&j)?;
    let qd_particular = pinv_apply(&j, &xd0[..m])?;
    let mut q_given = [0.0; MAX_DOF];
    q_given[..n].copy_from_slice(q0);
    Ok(Start {
        q_given,
        q0: p.q,
        first_residual: first,
        null,
        qd_particular,
        w: manipulability(&j),
    })
}
