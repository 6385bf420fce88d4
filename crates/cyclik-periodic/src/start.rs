//! The start of a cycle: the posture q0 on x(t0), the null-space basis N and
//! the particular velocity J⁺ẋ(t0) there, from which every admissible initial
//! velocity q̇(t0) = J⁺ẋ(t0) − Nμ follows (eq. 19, 22).

use crate::{PeriodicError, Task};
use cyclik_kinematics::{
    Chain, MAX_DOF, NullBasis, PROJECTION_TOL, Vector, check_regular, manipulability, null_basis,
    pinv_apply, project_onto,
};

/// How the null-space basis at a start is chosen.
#[derive(Clone, Copy, Debug)]
pub enum Basis<'a> {
    /// the chain's own basis at q0 ([`null_basis`]: the paper's sign for
    /// 2×3 Jacobians)
    Fresh,
    /// continued from a nearby basis (projected onto the new null space and
    /// orthonormalised), so that it varies smoothly along the self-motion
    /// manifold
    ContinuedFrom(&'a NullBasis),
}

/// Everything fixed at t0 once the start posture is known.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Start {
    n: usize,
    q_given: Vector,
    q0: Vector,
    first_residual: f64,
    null: NullBasis,
    qd_particular: Vector,
    w: f64,
}

impl Start {
    /// Projects `guess` onto x(t0) (the minimal-norm correction, repeated),
    /// after checking that its first residual is at most `limit`; the
    /// projected posture must be regular. Then N and J⁺ẋ(t0) there.
    pub fn new<C: Chain, T: Task>(
        chain: &C,
        task: &T,
        guess: &[f64],
        basis: Basis<'_>,
        limit: f64,
    ) -> Result<Self, PeriodicError> {
        let (n, m) = (chain.dof(), chain.task_dim());
        cyclik_kinematics::check_len("start posture q0", guess, n)?;
        let (x0, xd0, _) = task.eval(0.0);
        let r = chain.residual(&x0[..m], guess);
        let first = r[..m].iter().map(|v| v * v).sum::<f64>().sqrt();
        if !(first <= limit) {
            let tip = chain.forward(guess);
            return Err(PeriodicError::OffPath {
                residual: first,
                limit,
                tip: tip[..m].to_vec(),
                start: x0[..m].to_vec(),
            });
        }
        let p = project_onto(chain, &x0[..m], guess, PROJECTION_TOL)?;
        let j = chain.jacobian(&p.q[..n]);
        let w = manipulability(&j);
        check_regular(&j).map_err(|_| PeriodicError::SingularStart {
            q: p.q[..n].to_vec(),
            w,
        })?;
        let null = match basis {
            Basis::Fresh => null_basis(&j)?,
            Basis::ContinuedFrom(reference) => {
                let mut null = *reference;
                for c in 0..reference.dim {
                    // (I − J⁺J) N_ref,c, then Gram–Schmidt against the earlier columns
                    let jn = j.mul(&reference.cols[c]);
                    let corr = pinv_apply(&j, &jn)?;
                    let mut v = [0.0; MAX_DOF];
                    for i in 0..n {
                        v[i] = reference.cols[c][i] - corr[i];
                    }
                    for d in 0..c {
                        let dot: f64 = (0..n).map(|i| v[i] * null.cols[d][i]).sum();
                        for i in 0..n {
                            v[i] -= dot * null.cols[d][i];
                        }
                    }
                    let norm = v[..n].iter().map(|x| x * x).sum::<f64>().sqrt();
                    for i in 0..n {
                        null.cols[c][i] = v[i] / norm;
                    }
                }
                null
            }
        };
        let qd_particular = pinv_apply(&j, &xd0[..m])?;
        let mut q_given = [0.0; MAX_DOF];
        q_given[..n].copy_from_slice(guess);
        Ok(Self {
            n,
            q_given,
            q0: p.q,
            first_residual: first,
            null,
            qd_particular,
            w,
        })
    }

    /// The posture as given.
    pub fn q_given(&self) -> &[f64] {
        &self.q_given[..self.n]
    }
    /// The projected start posture, f(q0) = x(t0) to 1e-13.
    pub fn q0(&self) -> &[f64] {
        &self.q0[..self.n]
    }
    /// ‖x(t0) ⊖ f(q_given)‖, before the projection.
    pub fn first_residual(&self) -> f64 {
        self.first_residual
    }
    /// The orthonormal null-space basis N of J(q0).
    pub fn null(&self) -> &NullBasis {
        &self.null
    }
    /// The particular (minimal-norm) initial velocity J⁺ẋ(t0).
    pub fn qd_particular(&self) -> &[f64] {
        &self.qd_particular[..self.n]
    }
    /// The manipulability w = √det(JJᵀ) at q0.
    pub fn manipulability(&self) -> f64 {
        self.w
    }
    /// The initial velocity for μ (eq. 19, 22): q̇(t0) = J⁺ẋ(t0) − Nμ.
    pub fn initial_velocity(&self, mu: &[f64]) -> Vector {
        let nm = self.null.mul(mu);
        let mut qd = [0.0; MAX_DOF];
        for i in 0..self.n {
            qd[i] = self.qd_particular[i] - nm[i];
        }
        qd
    }
}
