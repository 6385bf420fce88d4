//! The Euler–Lagrange right-hand side (SPEC eq. 11; eq. 28 for M = I).

use crate::cost::{Metric, PostureCost};
use crate::task::Task;
use cyclik_dynamics::Cholesky;
use cyclik_kinematics::{
    Chain, MAX_DOF, MAX_TASK, Vector, cholesky_in_place, cholesky_solve_in_place, manipulability,
    pinv_apply,
};
use cyclik_ode::System;

/// Where and why the right-hand side could not be evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RhsFailure {
    /// time
    pub t: f64,
    /// posture
    pub q: Vector,
    /// manipulability there
    pub w: f64,
}

/// The state is y = (q, q̇, r): n angles, n rates and the running cost.
///
/// q̈ = J_M⁺(ẍ − J̇q̇) + (I − J_M⁺J) M⁻¹(ρg_q − V), ṙ = ½q̇ᵀMq̇ + ρg.
///
/// For M = I (V = 0) this is q̈ = J⁺(ẍ − J̇q̇) + (I − J⁺J)ρg_q, computed as
/// f + J⁺(b − Jf) with one 2×2 solve. For M = M(q), with f = ρg_q − V,
/// u = M⁻¹f and W = M⁻¹Jᵀ: q̈ = u − W(JW)⁻¹(Ju − b). No matrix is inverted
/// and nothing allocates.
pub struct EulerLagrange<'a, C: Chain, T: Task + ?Sized> {
    /// the arm
    pub chain: &'a C,
    /// the path
    pub task: &'a T,
    /// M = I or M(q)
    pub metric: Metric,
    /// ρ and g
    pub posture: Option<(f64, &'a dyn PostureCost)>,
    /// set when the right-hand side met a singular posture (the state
    /// derivative is then NaN, so the integrator stops there)
    pub failure: Option<RhsFailure>,
}

impl<'a, C: Chain, T: Task + ?Sized> EulerLagrange<'a, C, T> {
    /// The right-hand side for a chain, a task and a cost.
    pub fn new(chain: &'a C, task: &'a T, cost: &'a crate::Cost) -> Self {
        Self {
            chain,
            task,
            metric: cost.metric,
            posture: cost.posture.as_ref().map(|(r, g)| (*r, g.as_ref())),
            failure: None,
        }
    }

    /// q̈ and ṙ at (t, q, q̇); None at a singular posture.
    #[inline]
    pub fn accel(&self, t: f64, q: &[f64], qd: &[f64]) -> Option<(Vector, f64)> {
        let n = self.chain.dof();
        let m = self.chain.task_dim();
        let (_x, j, jdqd) = self.chain.kinematics(q, qd);
        let (_, _, xdd) = self.task.eval(t);
        let mut b = [0.0; MAX_TASK];
        for i in 0..m {
            b[i] = xdd[i] - jdqd[i];
        }
        let (mut f, g) = match self.posture {
            Some((rho, g)) => {
                let grad = g.gradient(self.chain_dyn(), q);
                let mut f = [0.0; MAX_DOF];
                for i in 0..n {
                    f[i] = rho * grad[i];
                }
                (f, rho * g.value(self.chain_dyn(), q))
            }
            None => ([0.0; MAX_DOF], 0.0),
        };
        match self.metric {
            Metric::Velocity => {
                let mut qdd = f;
                let jf = j.mul(&f);
                for i in 0..m {
                    b[i] -= jf[i];
                }
                let corr = pinv_apply(&j, &b).ok()?;
                for i in 0..n {
                    qdd[i] += corr[i];
                }
                let ke = 0.5 * qd[..n].iter().map(|v| v * v).sum::<f64>();
                Some((qdd, ke + g))
            }
            Metric::Kinetic(masses) => {
                let (mm, v) = masses.inertia_and_coriolis(self.chain, q, qd);
                let chol = Cholesky::factor(&mm, n).ok()?;
                for i in 0..n {
                    f[i] -= v[i];
                }
                let mut u = f;
                chol.solve_in_place(&mut u[..n]);
                let mut w = [[0.0; MAX_DOF]; MAX_TASK];
                for r in 0..m {
                    w[r][..n].copy_from_slice(&j.a[r][..n]);
                    chol.solve_in_place(&mut w[r][..n]);
                }
                let mut a = [[0.0; MAX_TASK]; MAX_TASK];
                let mut lam = [0.0; MAX_TASK];
                let ju = j.mul(&u);
                for r in 0..m {
                    for c in 0..m {
                        a[r][c] = (0..n).map(|k| j.a[r][k] * w[c][k]).sum();
                    }
                    lam[r] = ju[r] - b[r];
                }
                if !cholesky_in_place(&mut a, m) {
                    return None;
                }
                cholesky_solve_in_place(&a, m, &mut lam);
                let mut qdd = u;
                for r in 0..m {
                    for k in 0..n {
                        qdd[k] -= w[r][k] * lam[r];
                    }
                }
                let mut ke = 0.0;
                for r in 0..n {
                    let row: f64 = (0..n).map(|c| mm[r][c] * qd[c]).sum();
                    ke += qd[r] * row;
                }
                Some((qdd, 0.5 * ke + g))
            }
        }
    }

    fn chain_dyn(&self) -> &dyn Chain {
        // the posture term is the only user of dynamic dispatch, off the
        // default path
        self.chain
    }
}

impl<C: Chain, T: Task + ?Sized> System for EulerLagrange<'_, C, T> {
    #[inline]
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        let n = self.chain.dof();
        let (q, qd) = (&y[..n], &y[n..2 * n]);
        match self.accel(t, q, qd) {
            Some((qdd, rdot)) => {
                dy[..n].copy_from_slice(qd);
                dy[n..2 * n].copy_from_slice(&qdd[..n]);
                dy[2 * n] = rdot;
            }
            None => {
                // the latest failure is the one where the integrator stops
                let mut qq = [0.0; MAX_DOF];
                qq[..n].copy_from_slice(q);
                self.failure = Some(RhsFailure {
                    t,
                    q: qq,
                    w: manipulability(&self.chain.jacobian(q)),
                });
                dy.fill(f64::NAN);
            }
        }
    }
}
