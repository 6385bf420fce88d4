//! The Euler–Lagrange equation with joints held at their limits: the motion
//! on a boundary arc of a joint-limited optimum.
//!
//! On an arc where joint j rests on its limit, q̈_j = 0 joins the task as a
//! constraint: Mq̈ + Jᵀλ + E_Sᵀη = ρg_q − V, Jq̈ = ẍ − J̇q̇, E_S q̈ = 0, with
//! S the held joints. The free joints F then obey the paper's eq. (11) of
//! the arm with the held joints locked,
//!
//! ```text
//! [M_FF  J_Fᵀ] [q̈_F]   [f_F]
//! [J_F    0  ] [ λ ] = [ b ],   η = f_S − M_SF q̈_F − J_Sᵀλ,
//! ```
//!
//! solved in one small saddle-point system ([`solve_small`]); η is the force
//! that holds each joint, whose sign tells a true arc from a wrong guess.
//! Without held joints the equation is [`EulerLagrange`]'s, called as it is.

use crate::{Cost, EulerLagrange, Metric, RhsFailure, Task};
use cyclik_kinematics::linalg::{MAX_SMALL, solve_small};
use cyclik_kinematics::{Chain, MAX_DOF, Vector, manipulability};
use cyclik_ode::{Flow, System};

/// The right-hand side of a motion with the joints of `held` (0-based,
/// ascending) locked; the state is y = (q, q̇, r) as for [`EulerLagrange`].
pub(crate) struct HeldLagrange<'a, C: Chain, T: Task + ?Sized, K: Metric> {
    el: EulerLagrange<'a, C, T, K>,
    chain: &'a C,
    task: &'a T,
    cost: &'a Cost<K>,
    held: &'a [usize],
}

impl<'a, C: Chain, T: Task + ?Sized, K: Metric> HeldLagrange<'a, C, T, K> {
    pub(crate) fn new(chain: &'a C, task: &'a T, cost: &'a Cost<K>, held: &'a [usize]) -> Self {
        Self {
            el: EulerLagrange::new(chain, task, cost),
            chain,
            task,
            cost,
            held,
        }
    }

    /// q̈, ṙ and the holding force ηₖ of each held joint (in `held`'s order);
    /// `None` at a posture where the locked arm is singular.
    pub(crate) fn accel(&self, t: f64, q: &[f64], qd: &[f64]) -> Option<(Vector, f64, Vector)> {
        if self.held.is_empty() {
            return self.el.accel(t, q, qd).map(|(a, r)| (a, r, [0.0; MAX_DOF]));
        }
        let (n, m) = (self.chain.dof(), self.chain.task_dim());
        let metric = self.cost.metric();
        let mut mm = [[0.0; MAX_DOF]; MAX_DOF];
        let mut v = [0.0; MAX_DOF];
        let k = if metric.identity() {
            for (i, row) in mm.iter_mut().enumerate().take(n) {
                row[i] = 1.0;
            }
            self.chain.motion_in(q, qd)
        } else {
            metric.evaluate_in(self.chain, q, qd, &mut mm, &mut v)
        };
        let (_, _, xdd) = self.task.eval(t);
        // f = ρg_q − V
        let mut f = [0.0; MAX_DOF];
        let mut g = 0.0;
        if let Some((rho, term)) = self.cost.posture() {
            let arm: &dyn cyclik_kinematics::ArmView = self.chain;
            let grad = term.gradient(arm, &q[..n]);
            for i in 0..n {
                f[i] = rho * grad[i];
            }
            g = rho * term.value(arm, &q[..n]);
        }
        for i in 0..n {
            f[i] -= v[i];
        }
        let mut free_at = [0usize; MAX_DOF];
        let mut nf = 0;
        for i in (0..n).filter(|i| !self.held.contains(i)) {
            free_at[nf] = i;
            nf += 1;
        }
        let free = &free_at[..nf];
        if nf < m {
            return None;
        }
        let mut a = [[0.0; MAX_SMALL]; MAX_SMALL];
        let mut rhs = [0.0; MAX_SMALL];
        for (r, &i) in free.iter().enumerate() {
            for (c, &j) in free.iter().enumerate() {
                a[r][c] = mm[i][j];
            }
            for row in 0..m {
                a[r][nf + row] = k.jac.a[row][i];
                a[nf + row][r] = k.jac.a[row][i];
            }
            rhs[r] = f[i];
        }
        for row in 0..m {
            rhs[nf + row] = xdd[row] - k.jdot_qdot[row];
        }
        solve_small(&mut a, nf + m, &mut rhs)?;
        let mut qdd = [0.0; MAX_DOF];
        for (r, &i) in free.iter().enumerate() {
            qdd[i] = rhs[r];
        }
        let mut eta = [0.0; MAX_DOF];
        for (h, &s) in self.held.iter().enumerate() {
            let mut e = f[s];
            for &i in free {
                e -= mm[s][i] * qdd[i];
            }
            for row in 0..m {
                e -= k.jac.a[row][s] * rhs[nf + row];
            }
            eta[h] = e;
        }
        let mut ke = 0.0;
        for r in 0..n {
            let mut row = 0.0;
            for c in 0..n {
                row += mm[r][c] * qd[c];
            }
            ke += qd[r] * row;
        }
        Some((qdd, 0.5 * ke + g, eta))
    }
}

impl<C: Chain, T: Task + ?Sized, K: Metric> System for HeldLagrange<'_, C, T, K> {
    type Stop = RhsFailure;
    /// the Euler–Lagrange system's state: q, q̇ and the cost's integrand
    const SIZES: &'static [usize] = <EulerLagrange<'_, C, T, K> as System>::SIZES;
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Flow<RhsFailure> {
        let n = self.chain.dof();
        let (q, qd) = (&y[..n], &y[n..2 * n]);
        match self.accel(t, q, qd) {
            Some((qdd, rdot, _)) => {
                dy[..n].copy_from_slice(qd);
                dy[n..2 * n].copy_from_slice(&qdd[..n]);
                dy[2 * n] = rdot;
                Flow::Continue
            }
            None => {
                let mut qq = [0.0; MAX_DOF];
                qq[..n].copy_from_slice(q);
                Flow::Stop(RhsFailure {
                    t,
                    q: qq,
                    w: manipulability(&self.chain.jacobian(q)),
                })
            }
        }
    }
}
