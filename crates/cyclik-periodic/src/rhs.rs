//! The Euler–Lagrange right-hand side (the paper's eq. 11; eq. 28 for M = I).

use crate::{Cost, Metric, PostureCost, Task};
use cyclik_kinematics::linalg::ldlt_in_place;
use cyclik_kinematics::{
    Chain, MAX_DOF, MAX_TASK, Real, RowUnits, Vector, manipulability, pinv_apply_sized,
    regular_solve_gram_in_place,
};
use cyclik_ode::{Flow, System};

/// Where and why the right-hand side could not be evaluated: the posture is
/// singular (J, or JM⁻¹Jᵀ, fails the regularity test of `cyclik_kinematics::linalg`).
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
/// f + J⁺(b − Jf) with one m×m solve. For M = M(q), with f = ρg_q − V,
/// M = LDLᵀ, F = L⁻¹f, Y = L⁻¹Jᵀ: q̈ = L⁻ᵀD⁻¹(F − Y(YᵀD⁻¹Y)⁻¹(YᵀD⁻¹F − b)), the same as
/// u − W(JW)⁻¹(Ju − b) with u = M⁻¹f, W = M⁻¹Jᵀ. No matrix is inverted
/// and nothing allocates. A singular posture stops the integration with an
/// [`RhsFailure`].
pub struct EulerLagrange<'a, C: Chain, T: Task + ?Sized, K: Metric> {
    chain: &'a C,
    task: &'a T,
    metric: &'a K,
    posture: Option<(f64, &'a dyn PostureCost)>,
}

impl<'a, C: Chain, T: Task + ?Sized, K: Metric> EulerLagrange<'a, C, T, K> {
    /// The right-hand side for a chain, a task and a cost.
    pub fn new(chain: &'a C, task: &'a T, cost: &'a Cost<K>) -> Self {
        Self {
            chain,
            task,
            metric: cost.metric(),
            posture: cost.posture(),
        }
    }

    /// The chain.
    pub fn chain(&self) -> &C {
        self.chain
    }

    /// q̈ and ṙ at (t, q, q̇); None at a singular posture.
    #[inline(always)]
    pub fn accel(&self, t: f64, q: &[f64], qd: &[f64]) -> Option<(Vector, f64)> {
        self.accel_in(t, q, qd)
    }

    /// [`EulerLagrange::accel`] in any [`Real`] scalar. With [`Dual`]
    /// arguments seeded along (δq, δq̇) it returns the exact directional
    /// derivative of q̈ and ṙ as the ε parts: the variational equations of the
    /// Newton search, with no finite difference of the dynamics (the posture
    /// term's gradient, when there is one, is differentiated by a central
    /// difference along the direction).
    ///
    /// [`Dual`]: cyclik_kinematics::Dual
    #[inline(always)]
    pub fn accel_in<R: Real>(&self, t: f64, q: &[R], qd: &[R]) -> Option<([R; MAX_DOF], R)> {
        let n = self.chain.dof();
        let m = self.chain.task_dim();
        if self.metric.identity() {
            // M = I: q̈ = f + J⁺(b − Jf), no matrix of the metric
            let k = self.chain.motion_in(q, qd);
            let (mut b, f, g) = self.task_and_posture(t, q, &k);
            let j = &k.jac;
            let mut qdd = f;
            // without a posture term f = 0: b − J·0 and 0 + J⁺b are b and J⁺b
            // to the bit, so the product is skipped
            if self.posture.is_some() {
                let jf = j.mul(&f);
                for i in 0..m {
                    b[i] -= jf[i];
                }
            }
            let corr = pinv_apply_sized(j, &b, m, n)?;
            for i in 0..n {
                qdd[i] += corr[i];
            }
            let mut ke = R::zero();
            for v in &qd[..n] {
                ke += *v * *v;
            }
            return Some((qdd, R::from_f64(0.5) * ke + g));
        }
        // one pass over the chain for J, J̇q̇, M and V, the last two written
        // here in place (no n×n copy per step)
        let mut mm = [[R::zero(); MAX_DOF]; MAX_DOF];
        let mut v = [R::zero(); MAX_DOF];
        let k = self.metric.evaluate_in(self.chain, q, qd, &mut mm, &mut v);
        let (b, mut f, g) = self.task_and_posture(t, q, &k);
        // ½q̇ᵀMq̇ first, then M is factored in place (no copy of it)
        let mut ke = R::zero();
        for r in 0..n {
            let mut row = R::zero();
            for c in 0..n {
                row += mm[r][c] * qd[c];
            }
            ke += qd[r] * row;
        }
        for i in 0..n {
            f[i] -= v[i];
        }
        kinetic_accel(&mut mm, &f, &k.jac, &b, n, m).map(|qdd| (qdd, R::from_f64(0.5) * ke + g))
    }

    /// b = ẍ(t) − J̇q̇, and the posture term's ρ∇g (q) and ρg(q) (zero
    /// without one).
    #[inline(always)]
    fn task_and_posture<R: Real>(
        &self,
        t: f64,
        q: &[R],
        k: &cyclik_kinematics::TaskKinematics<R>,
    ) -> ([R; MAX_TASK], [R; MAX_DOF], R) {
        let n = self.chain.dof();
        let m = self.chain.task_dim();
        let (_, _, xdd) = self.task.eval(t);
        let mut b = [R::zero(); MAX_TASK];
        for i in 0..m {
            b[i] = R::from_f64(xdd[i]) - k.jdot_qdot[i];
        }
        let (f, g) = match self.posture {
            Some((rho, g)) => {
                let chain: &dyn cyclik_kinematics::ArmView = self.chain;
                let grad = lift_vector(q, n, |p| g.gradient(chain, p));
                let val = lift_vector(q, n, |p| {
                    let mut v = [0.0; MAX_DOF];
                    v[0] = g.value(chain, p);
                    v
                });
                let rho_t = R::from_f64(rho);
                let mut f = [R::zero(); MAX_DOF];
                for i in 0..n {
                    f[i] = rho_t * grad[i];
                }
                (f, rho_t * val[0])
            }
            None => ([R::zero(); MAX_DOF], R::zero()),
        };
        (b, f, g)
    }

    /// The reason to stop at a posture where the right-hand side has no value.
    pub(crate) fn failure_at(&self, t: f64, q: &[f64]) -> RhsFailure {
        let n = self.chain.dof();
        let mut qq = [0.0; MAX_DOF];
        qq[..n].copy_from_slice(&q[..n]);
        RhsFailure {
            t,
            q: qq,
            w: manipulability(&self.chain.jacobian(&q[..n])),
        }
    }
}

impl<C: Chain, T: Task + ?Sized, K: Metric> System for EulerLagrange<'_, C, T, K> {
    type Stop = RhsFailure;
    /// q, q̇ and the cost's integrand
    const SIZES: &'static [usize] = if C::FIXED_DOF == 0 {
        &[]
    } else {
        &[2 * C::FIXED_DOF + 1]
    };
    #[inline(always)]
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) -> Flow<RhsFailure> {
        let n = self.chain.dof();
        let (q, qd) = (&y[..n], &y[n..2 * n]);
        match self.accel(t, q, qd) {
            Some((qdd, rdot)) => {
                // element loops: a memcpy call costs more than 3 moves
                #[allow(clippy::manual_memcpy)]
                for i in 0..n {
                    dy[i] = qd[i];
                    dy[n + i] = qdd[i];
                }
                dy[2 * n] = rdot;
                Flow::Continue
            }
            None => Flow::Stop(self.failure_at(t, q)),
        }
    }
}

/// f(q) in the scalar of q: the value at the real parts, and for dual numbers
/// the derivative along each of their ε parts by a central difference (step
/// 1e-6 along the unit direction). Used for the posture term only.
fn lift_vector<T: Real>(q: &[T], n: usize, f: impl Fn(&[f64]) -> Vector) -> [T; MAX_DOF] {
    let mut re = [0.0; MAX_DOF];
    for i in 0..n {
        re[i] = q[i].re();
    }
    let v = f(&re[..n]);
    // derivative parts, direction by direction
    let mut eps = [[0.0; MAX_DOF]; MAX_DOF];
    for t in 0..T::TANGENTS.min(MAX_DOF) {
        let mut d = [0.0; MAX_DOF];
        for i in 0..n {
            d[i] = q[i].tangent_at(t);
        }
        let norm = d[..n].iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm == 0.0 {
            continue;
        }
        let h = 1e-6 / norm;
        let (mut qp, mut qm) = (re, re);
        for i in 0..n {
            qp[i] += h * d[i];
            qm[i] -= h * d[i];
        }
        let (fp, fm) = (f(&qp[..n]), f(&qm[..n]));
        for i in 0..MAX_DOF {
            eps[i][t] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    let mut out = [T::zero(); MAX_DOF];
    for i in 0..MAX_DOF {
        out[i] = T::with_tangents(v[i], &eps[i][..T::TANGENTS.min(MAX_DOF)]);
    }
    out
}

/// q̈ = M⁻¹f − M⁻¹Jᵀ(JM⁻¹Jᵀ)⁻¹(JM⁻¹f − b) with one factorisation M = LDLᵀ
/// ([`ldlt_in_place`]: L unit lower triangular, no square roots): F = L⁻¹f
/// and Y = L⁻¹Jᵀ by one forward sweep, the m×m system (YᵀD⁻¹Y)λ =
/// YᵀD⁻¹F − b ([`regular_solve_gram_in_place`]; closed form for m = 2), and
/// q̈ = L⁻ᵀD⁻¹(F − Yλ) by one backward sweep. n and m come from the chain
/// (compile-time constants for a fixed-size twin, so the loops unroll), not
/// from `j`.
#[inline(always)]
fn kinetic_accel<R: Real>(
    l: &mut [[R; MAX_DOF]; MAX_DOF],
    f: &[R; MAX_DOF],
    j: &cyclik_kinematics::Jacobian<R>,
    b: &[R; MAX_TASK],
    n: usize,
    m: usize,
) -> Option<[R; MAX_DOF]> {
    debug_assert_eq!((j.rows, j.cols), (m, n));
    let (inv, _) = ldlt_in_place(l, n).ok()?;
    let mut ff = *f;
    // Y = Jᵀ's rows, copied element by element (only the m×n that are used)
    let mut y = [[R::zero(); MAX_DOF]; MAX_TASK];
    for (yr, jr) in y.iter_mut().zip(&j.a).take(m) {
        // element loops: a memcpy call costs more than n moves
        #[allow(clippy::manual_memcpy)]
        for i in 0..n {
            yr[i] = jr[i];
        }
    }
    for i in 0..n {
        let mut a = ff[i];
        for k in 0..i {
            a -= l[i][k] * ff[k];
        }
        ff[i] = a;
        for row in y.iter_mut().take(m) {
            let mut p = row[i];
            for k in 0..i {
                p -= l[i][k] * row[k];
            }
            row[i] = p;
        }
    }
    // G = YᵀD⁻¹Y (m×m), r = YᵀD⁻¹F − b
    let mut yd = [[R::zero(); MAX_DOF]; MAX_TASK];
    for r in 0..m {
        for i in 0..n {
            yd[r][i] = y[r][i] * inv[i];
        }
    }
    let mut gm = [[R::zero(); MAX_TASK]; MAX_TASK];
    let mut lam = [R::zero(); MAX_TASK];
    for r in 0..m {
        for c in 0..=r {
            let mut s = R::zero();
            for i in 0..n {
                s += yd[r][i] * y[c][i];
            }
            gm[r][c] = s;
            gm[c][r] = s;
        }
        let mut s = R::zero();
        for i in 0..n {
            s += yd[r][i] * ff[i];
        }
        lam[r] = s - b[r];
    }
    // the same regularity test as J's, on JM⁻¹Jᵀ = YᵀD⁻¹Y, and the solve
    regular_solve_gram_in_place(&mut gm, m, RowUnits::of_task(m), &mut lam)?;
    let mut z = [R::zero(); MAX_DOF];
    for i in 0..n {
        let mut t = ff[i];
        for r in 0..m {
            t -= y[r][i] * lam[r];
        }
        z[i] = t * inv[i];
    }
    for i in (0..n).rev() {
        let mut t = z[i];
        for k in (i + 1)..n {
            t -= l[k][i] * z[k];
        }
        z[i] = t;
    }
    Some(z)
}
