//! Kinematics of serial chains, for the redundancy resolution of cyclik.
//!
//! A chain maps joint angles q ∈ Rⁿ to a task point x = f(q) ∈ Rᵐ with n > m.
//! Everything a redundancy-resolution method needs from the geometry lives here:
//! the forward map, the Jacobian J = ∂f/∂q, the product J̇q̇, the position and
//! Jacobian of every link end (for the dynamics), an orthonormal basis N of the
//! null space of J, the pseudo-inverses J⁺ and J_M⁺, the manipulability
//! w = √det(JJᵀ) and the projection of a posture onto a task point.
//!
//! The per-step hot path of an integrator calls [`Chain::forward`],
//! [`Chain::jacobian`], [`Chain::jdot_qdot`] and [`pinv_apply`] thousands of times
//! per shot, so all of them work on fixed-capacity arrays ([`Vector`],
//! [`Jacobian`]) with a runtime length: no allocation, no dynamic dispatch needed.
//! [faer] is used where sizes are general and speed does not matter: the SVD of
//! [`null_basis_svd`] (called once per shot, at t0) and cross-checks in tests.
//!
//! ```
//! use cyclik_kinematics::{Chain, PlanarChain, null_basis, manipulability};
//! let arm = PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap();
//! let q = [0.78539528, -0.84882415, -1.31432019];
//! let x = arm.forward(&q);
//! assert!((x[0] - 5.0).abs() < 1e-6 && x[1].abs() < 1e-6);
//! let j = arm.jacobian(&q);
//! let n = null_basis(&j).unwrap();
//! assert!((n.col(0)[0] - 0.317381).abs() < 1e-3);
//! assert!((manipulability(&j) - 15.2385).abs() < 1e-3);
//! ```
//!
//! Architecture invariant: kinematics knows nothing of time, tasks, costs or
//! masses. It answers questions about one posture (and one joint velocity).
#![deny(missing_docs)]

mod frames;
mod linalg;
mod planar;
mod real;
mod so3;
mod spatial;
pub mod vec3;

pub use frames::{Frames, JointKind};
pub use linalg::{Square, cholesky_in_place, cholesky_solve_in_place};
pub use planar::{Planar, PlanarChain};
pub use real::{Dual, Real, sin_cos};
pub use so3::{exp_so3, log_so3};
pub use spatial::{JointSpec, Placement, SpatialChain, SpatialError, TaskSpace, Tip, UNIT_TOL};

use thiserror::Error;

/// Largest number of joints the fixed-size path supports.
pub const MAX_DOF: usize = 8;
/// Largest task dimension the fixed-size path supports.
pub const MAX_TASK: usize = 6;

/// A joint-space vector with room for [`MAX_DOF`] entries; the chain's `dof()`
/// says how many are used, the rest stay zero.
pub type Vector = [f64; MAX_DOF];
/// A task-space vector with room for [`MAX_TASK`] entries.
pub type TaskVector = [f64; MAX_TASK];

/// J is called singular when `det(JJᵀ) ≤ SINGULAR_RATIO · (tr(JJᵀ)/m)^m`, i.e.
/// when the product of the squared singular values is that small against their
/// mean to the m-th power. Scale-free: the same arm in millimetres or metres is
/// singular at the same postures. 1e-10 corresponds to a condition number of
/// J of about 2e5 for m = 2: near a singular posture the joint accelerations of
/// the Euler–Lagrange motion grow like the condition number, and beyond that
/// the integrator only crawls (a motion into the stretched posture of the
/// paper's arm is stopped and named at t = 0.49998 of 0.5, instead of spending
/// its step budget). The paper's postures have ratios near 0.3.
pub const SINGULAR_RATIO: f64 = 1e-10;

/// Errors of the kinematics crate.
#[derive(Error, Debug, Clone, PartialEq)]
pub enum KinematicsError {
    /// A chain needs at least one link.
    #[error("the chain has no links")]
    EmptyChain,
    /// More links than the fixed-size path holds.
    #[error("the chain has {links} links, at most {max} are supported")]
    TooManyLinks {
        /// links given
        links: usize,
        /// the limit, [`MAX_DOF`]
        max: usize,
    },
    /// A link length is not a finite positive number.
    #[error("link length {index} is {value}, it must be finite and positive")]
    BadLength {
        /// 0-based link index
        index: usize,
        /// the offending value
        value: f64,
    },
    /// A vector has the wrong number of entries.
    #[error("{what} has {got} entries, expected {expected}")]
    WrongLength {
        /// which vector
        what: &'static str,
        /// entries needed
        expected: usize,
        /// entries given
        got: usize,
    },
    /// A value that must be finite is not.
    #[error("{what} is not finite")]
    NonFinite {
        /// which value
        what: &'static str,
    },
    /// The Jacobian is (numerically) singular.
    #[error(
        "the Jacobian is singular: det(JJᵀ) ratio {ratio:e} is below {limit:e} (manipulability {w:e})"
    )]
    Singular {
        /// det(JJᵀ) / (tr(JJᵀ)/m)^m
        ratio: f64,
        /// [`SINGULAR_RATIO`]
        limit: f64,
        /// manipulability √det(JJᵀ)
        w: f64,
    },
    /// The chain is not redundant for this task.
    #[error("the chain has {dof} joints for a {task}-dimensional task: it is not redundant")]
    NotRedundant {
        /// n
        dof: usize,
        /// m
        task: usize,
    },
    /// The projection onto a task point did not converge.
    #[error(
        "projection onto the task point stalled at residual {residual:e} after {iterations} iterations"
    )]
    ProjectionFailed {
        /// ‖x − f(q)‖ reached
        residual: f64,
        /// iterations made
        iterations: usize,
    },
    /// The SVD of faer failed to converge.
    #[error("the SVD did not converge")]
    Svd,
}

/// A Jacobian (or any m×n matrix with m ≤ [`MAX_TASK`], n ≤ [`MAX_DOF`]),
/// stored by rows in fixed arrays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jacobian<T = f64> {
    /// rows used (m)
    pub rows: usize,
    /// columns used (n)
    pub cols: usize,
    /// entries, `a[i][j]` is row i, column j
    pub a: [[T; MAX_DOF]; MAX_TASK],
}

impl<T: Real> Jacobian<T> {
    /// A zero m×n matrix.
    #[inline]
    pub fn zeros(rows: usize, cols: usize) -> Self {
        debug_assert!(rows <= MAX_TASK && cols <= MAX_DOF);
        Self {
            rows,
            cols,
            a: [[T::zero(); MAX_DOF]; MAX_TASK],
        }
    }

    /// J v (length m).
    #[inline]
    pub fn mul(&self, v: &[T]) -> [T; MAX_TASK] {
        let mut out = [T::zero(); MAX_TASK];
        for i in 0..self.rows {
            let mut s = T::zero();
            for j in 0..self.cols {
                s += self.a[i][j] * v[j];
            }
            out[i] = s;
        }
        out
    }

    /// Jᵀ u (length n).
    #[inline]
    pub fn mul_t(&self, u: &[T]) -> [T; MAX_DOF] {
        let mut out = [T::zero(); MAX_DOF];
        for i in 0..self.rows {
            for j in 0..self.cols {
                out[j] += self.a[i][j] * u[i];
            }
        }
        out
    }

    /// The Gram matrix JJᵀ (m×m).
    #[inline]
    pub fn gram(&self) -> [[T; MAX_TASK]; MAX_TASK] {
        let mut g = [[T::zero(); MAX_TASK]; MAX_TASK];
        for i in 0..self.rows {
            for k in 0..=i {
                let mut s = T::zero();
                for j in 0..self.cols {
                    s += self.a[i][j] * self.a[k][j];
                }
                g[i][k] = s;
                g[k][i] = s;
            }
        }
        g
    }
}

/// An orthonormal basis of the null space of J: n×k with k = n − m, stored by
/// columns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NullBasis {
    /// n
    pub dof: usize,
    /// k = n − m
    pub dim: usize,
    /// `cols[c]` is column c
    pub cols: [Vector; MAX_DOF],
}

impl NullBasis {
    /// Column c.
    pub fn col(&self, c: usize) -> &[f64] {
        &self.cols[c][..self.dof]
    }

    /// N μ (length n).
    pub fn mul(&self, mu: &[f64]) -> Vector {
        let mut out = [0.0; MAX_DOF];
        for c in 0..self.dim {
            for i in 0..self.dof {
                out[i] += self.cols[c][i] * mu[c];
            }
        }
        out
    }

    /// Nᵀ v (length k).
    pub fn mul_t(&self, v: &[f64]) -> Vector {
        let mut out = [0.0; MAX_DOF];
        for c in 0..self.dim {
            let mut s = 0.0;
            for i in 0..self.dof {
                s += self.cols[c][i] * v[i];
            }
            out[c] = s;
        }
        out
    }
}

/// A serial chain: forward kinematics and its derivatives.
///
/// Implementations must be allocation-free in every method: they run in the
/// integrator's inner loop.
pub trait Chain: Send + Sync {
    /// Number of joints n.
    fn dof(&self) -> usize;
    /// Task dimension m.
    fn task_dim(&self) -> usize;
    /// Dimension of the space the link ends live in (2 for a planar chain).
    fn space_dim(&self) -> usize;
    /// Number of link ends carrying a point mass (one per link).
    fn links(&self) -> usize {
        self.dof()
    }
    /// A length scale of the arm (its reach Σ lᵢ), for relative tolerances.
    fn reach(&self) -> f64;
    /// J at a posture of dual numbers: its ε part is the derivative of J along
    /// the posture's ε parts. Object-safe (posture costs reach the chain as
    /// `&dyn Chain`). The default is a central difference of [`Chain::jacobian`];
    /// [`PlanarChain`] gives it exactly.
    fn jacobian_dual(&self, q: &[Dual]) -> Jacobian<Dual> {
        let n = self.dof();
        let h = 1e-6;
        let mut re = [0.0; MAX_DOF];
        let (mut qp, mut qm) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
        for i in 0..n {
            re[i] = q[i].re;
            qp[i] = q[i].re + h * q[i].eps;
            qm[i] = q[i].re - h * q[i].eps;
        }
        let (j, jp, jm) = (
            self.jacobian(&re[..n]),
            self.jacobian(&qp[..n]),
            self.jacobian(&qm[..n]),
        );
        let mut out = Jacobian::zeros(j.rows, j.cols);
        for r in 0..j.rows {
            for c in 0..j.cols {
                out.a[r][c] = Dual::new(j.a[r][c], (jp.a[r][c] - jm.a[r][c]) / (2.0 * h));
            }
        }
        out
    }
    /// The chain as a [`PlanarChain`], when it is one: the integrators then run
    /// its compile-time-sized twin ([`PlanarChain::fixed`]).
    fn as_planar(&self) -> Option<PlanarChain> {
        None
    }
    /// x = f(q).
    fn forward(&self, q: &[f64]) -> TaskVector;
    /// J(q) = ∂f/∂q, m×n.
    fn jacobian(&self, q: &[f64]) -> Jacobian;
    /// J̇(q, q̇) q̇: the task acceleration at zero joint acceleration.
    fn jdot_qdot(&self, q: &[f64], qd: &[f64]) -> TaskVector;
    /// x, J and J̇q̇ together (cheaper than three calls: the trigonometry is shared).
    fn kinematics(&self, q: &[f64], qd: &[f64]) -> (TaskVector, Jacobian, TaskVector) {
        (self.forward(q), self.jacobian(q), self.jdot_qdot(q, qd))
    }
    /// Position of link end i (0-based), in `space_dim()` coordinates.
    fn link_end(&self, i: usize, q: &[f64]) -> TaskVector;
    /// Jacobian of link end i, `space_dim()`×n (zero columns beyond joint i).
    fn link_jacobian(&self, i: usize, q: &[f64]) -> Jacobian;
    /// J̇ᵢ q̇ for link end i.
    fn link_jdot_qdot(&self, i: usize, q: &[f64], qd: &[f64]) -> TaskVector;
    /// The matrix J̇ᵢ(q, q̇) for link end i.
    fn link_jacobian_dot(&self, i: usize, q: &[f64], qd: &[f64]) -> Jacobian;
    /// x, J and J̇q̇ in any [`Real`] scalar: with [`Dual`] arguments, their
    /// exact directional derivatives come along.
    fn kinematics_in<T: Real>(
        &self,
        q: &[T],
        qd: &[T],
    ) -> ([T; MAX_TASK], Jacobian<T>, [T; MAX_TASK])
    where
        Self: Sized;
    /// [`Chain::link_frames`] in any [`Real`] scalar.
    fn link_frames_in<T: Real>(&self, q: &[T], qd: &[T]) -> LinkFrames<T>
    where
        Self: Sized;
    /// The weighted sums G = Σ wᵢ JᵢᵀJᵢ and v = Σ wᵢ Jᵢᵀ(J̇ᵢq̇) over the link
    /// ends (with point masses as weights: the inertia matrix and the
    /// Coriolis vector). The default goes through [`Chain::link_frames_in`];
    /// a chain may override it with something cheaper.
    fn weighted_link_sums_in<T: Real>(
        &self,
        w: &[f64],
        q: &[T],
        qd: &[T],
    ) -> ([[T; MAX_DOF]; MAX_DOF], [T; MAX_DOF])
    where
        Self: Sized,
    {
        let f = self.link_frames_in(q, qd);
        let (n, d) = (self.dof(), self.space_dim());
        let mut g = [[T::zero(); MAX_DOF]; MAX_DOF];
        let mut v = [T::zero(); MAX_DOF];
        for i in 0..f.links {
            let (wi, jac, a) = (T::from_f64(w[i]), &f.jac[i], &f.jdot_qdot[i]);
            for r in 0..n {
                let mut vr = T::zero();
                for k in 0..d {
                    vr += jac.a[k][r] * a[k];
                }
                v[r] += wi * vr;
                for c in 0..=r {
                    let mut s = T::zero();
                    for k in 0..d {
                        s += jac.a[k][r] * jac.a[k][c];
                    }
                    g[r][c] += wi * s;
                }
            }
        }
        for r in 0..n {
            for c in 0..r {
                g[c][r] = g[r][c];
            }
        }
        (g, v)
    }
    /// [`Chain::kinematics_in`] and [`Chain::weighted_link_sums_in`] together
    /// (a chain may share the trigonometry between them).
    #[allow(clippy::type_complexity)]
    fn kinematics_and_link_sums_in<T: Real>(
        &self,
        w: &[f64],
        q: &[T],
        qd: &[T],
    ) -> (
        ([T; MAX_TASK], Jacobian<T>, [T; MAX_TASK]),
        ([[T; MAX_DOF]; MAX_DOF], [T; MAX_DOF]),
    )
    where
        Self: Sized,
    {
        (
            self.kinematics_in(q, qd),
            self.weighted_link_sums_in(w, q, qd),
        )
    }
    /// Jᵢ and J̇ᵢq̇ of every link end at once (the dynamics' hot path).
    fn link_frames(&self, q: &[f64], qd: &[f64]) -> LinkFrames {
        let mut f = LinkFrames {
            links: self.links(),
            jac: [Jacobian::zeros(self.space_dim(), self.dof()); MAX_DOF],
            jdot_qdot: [[0.0; MAX_TASK]; MAX_DOF],
        };
        for i in 0..f.links {
            f.jac[i] = self.link_jacobian(i, q);
            f.jdot_qdot[i] = self.link_jdot_qdot(i, q, qd);
        }
        f
    }
}

/// The Jacobian Jᵢ and the product J̇ᵢq̇ of every link end, from
/// [`Chain::link_frames`].
#[derive(Clone, Copy, Debug)]
pub struct LinkFrames<T = f64> {
    /// number of link ends
    pub links: usize,
    /// Jᵢ, `space_dim()`×n
    pub jac: [Jacobian<T>; MAX_DOF],
    /// J̇ᵢ q̇
    pub jdot_qdot: [[T; MAX_TASK]; MAX_DOF],
}

/// Checks that a slice has the length a chain expects.
pub fn check_len(what: &'static str, v: &[f64], expected: usize) -> Result<(), KinematicsError> {
    if v.len() != expected {
        return Err(KinematicsError::WrongLength {
            what,
            expected,
            got: v.len(),
        });
    }
    if v.iter().any(|x| !x.is_finite()) {
        return Err(KinematicsError::NonFinite { what });
    }
    Ok(())
}

/// Manipulability w = √det(JJᵀ) (Yoshikawa).
pub fn manipulability(j: &Jacobian) -> f64 {
    let g = j.gram();
    linalg::det_small(&g, j.rows).max(0.0).sqrt()
}

/// Fails with [`KinematicsError::Singular`] when J is numerically singular
/// (see [`SINGULAR_RATIO`]).
pub fn check_regular(j: &Jacobian) -> Result<(), KinematicsError> {
    let g = j.gram();
    let m = j.rows;
    let det = linalg::det_small(&g, m);
    let tr: f64 = (0..m).map(|i| g[i][i]).sum();
    let scale = (tr / m as f64).powi(m as i32);
    let ratio = if scale > 0.0 { det / scale } else { 0.0 };
    if !(ratio > SINGULAR_RATIO) {
        return Err(KinematicsError::Singular {
            ratio,
            limit: SINGULAR_RATIO,
            w: det.max(0.0).sqrt(),
        });
    }
    Ok(())
}

/// J⁺ u = Jᵀ(JJᵀ)⁻¹ u, without forming J⁺: one m×m Cholesky solve.
///
/// Singular J is an error, never a division by zero.
pub fn pinv_apply(j: &Jacobian, u: &[f64]) -> Result<Vector, KinematicsError> {
    match pinv_apply_in(j, u) {
        Some(v) => Ok(v),
        None => {
            check_regular(j)?;
            Err(KinematicsError::Singular {
                ratio: 0.0,
                limit: SINGULAR_RATIO,
                w: 0.0,
            })
        }
    }
}

/// [`pinv_apply`] in any [`Real`] scalar; `None` when JJᵀ is not positive
/// definite. The hot path's version: no error value to build.
#[inline(always)]
pub fn pinv_apply_in<T: Real>(j: &Jacobian<T>, u: &[T]) -> Option<[T; MAX_DOF]> {
    if j.rows == 2 {
        // the planar case: (JJᵀ)⁻¹ of a 2×2 Gram matrix in closed form
        let (a, b) = (&j.a[0], &j.a[1]);
        let (mut g00, mut g01, mut g11) = (T::zero(), T::zero(), T::zero());
        for k in 0..j.cols {
            g00 += a[k] * a[k];
            g01 += a[k] * b[k];
            g11 += b[k] * b[k];
        }
        let det = g00 * g11 - g01 * g01;
        // the same test as check_regular: singular when det(JJᵀ) is at most
        // SINGULAR_RATIO·(tr/2)², so that a motion running into a singular
        // posture stops there, named, instead of crawling towards it
        let half_tr = 0.5 * (g00.re() + g11.re());
        if !(det.re() > SINGULAR_RATIO * half_tr * half_tr) {
            return None;
        }
        let y0 = (g11 * u[0] - g01 * u[1]) / det;
        let y1 = (g00 * u[1] - g01 * u[0]) / det;
        let mut out = [T::zero(); MAX_DOF];
        for k in 0..j.cols {
            out[k] = a[k] * y0 + b[k] * y1;
        }
        return Some(out);
    }
    let mut g = j.gram();
    let mut re = [[0.0; MAX_TASK]; MAX_TASK];
    for r in 0..j.rows {
        for c in 0..j.rows {
            re[r][c] = g[r][c].re();
        }
    }
    let tr: f64 = (0..j.rows).map(|i| re[i][i]).sum::<f64>() / j.rows as f64;
    if !(linalg::det_small(&re, j.rows) > SINGULAR_RATIO * tr.powi(j.rows as i32)) {
        return None;
    }
    let mut y = [T::zero(); MAX_TASK];
    y[..j.rows].copy_from_slice(&u[..j.rows]);
    if !cholesky_in_place(&mut g, j.rows) {
        return None;
    }
    cholesky_solve_in_place(&g, j.rows, &mut y);
    Some(j.mul_t(&y))
}

/// The pseudo-inverse J⁺ = Jᵀ(JJᵀ)⁻¹ as an n×m matrix, stored by columns
/// (`out[c]` is column c, of length n).
pub fn pinv(j: &Jacobian) -> Result<[Vector; MAX_TASK], KinematicsError> {
    check_regular(j)?;
    let mut out = [[0.0; MAX_DOF]; MAX_TASK];
    for c in 0..j.rows {
        let mut e = [0.0; MAX_TASK];
        e[c] = 1.0;
        out[c] = pinv_apply(j, &e)?;
    }
    Ok(out)
}

/// The M-weighted pseudo-inverse J_M⁺ = M⁻¹Jᵀ(JM⁻¹Jᵀ)⁻¹, n×m, stored by columns.
///
/// `m` must be symmetric positive definite (n×n); it is taken by value and
/// factored here. Minimises q̇ᵀMq̇ among the solutions of Jq̇ = ẋ.
pub fn weighted_pinv(j: &Jacobian, m: &Square) -> Result<[Vector; MAX_TASK], KinematicsError> {
    check_regular(j)?;
    let n = j.cols;
    let mut l = *m;
    if !cholesky_in_place(&mut l, n) {
        return Err(KinematicsError::Singular {
            ratio: 0.0,
            limit: SINGULAR_RATIO,
            w: manipulability(j),
        });
    }
    // W = M⁻¹Jᵀ, column by column.
    let mut w = [[0.0; MAX_DOF]; MAX_TASK];
    for r in 0..j.rows {
        w[r][..n].copy_from_slice(&j.a[r][..n]);
        cholesky_solve_in_place(&l, n, &mut w[r]);
    }
    // A = J W (m×m, SPD).
    let mut a = [[0.0; MAX_TASK]; MAX_TASK];
    for r in 0..j.rows {
        for c in 0..j.rows {
            a[r][c] = (0..n).map(|k| j.a[r][k] * w[c][k]).sum();
        }
    }
    if !cholesky_in_place(&mut a, j.rows) {
        return Err(KinematicsError::Singular {
            ratio: 0.0,
            limit: SINGULAR_RATIO,
            w: manipulability(j),
        });
    }
    let mut out = [[0.0; MAX_DOF]; MAX_TASK];
    for c in 0..j.rows {
        let mut e = [0.0; MAX_TASK];
        e[c] = 1.0;
        cholesky_solve_in_place(&a, j.rows, &mut e);
        for r in 0..j.rows {
            for k in 0..n {
                out[c][k] += w[r][k] * e[r];
            }
        }
    }
    Ok(out)
}

/// An orthonormal basis of the null space of J.
///
/// For a 2×3 Jacobian with rows a, b this is the closed form N = (b × a)/‖b × a‖,
/// the sign convention of the paper (SPEC §4). For other sizes it is
/// [`null_basis_svd`]. Singular J is an error.
pub fn null_basis(j: &Jacobian) -> Result<NullBasis, KinematicsError> {
    if j.cols <= j.rows {
        return Err(KinematicsError::NotRedundant {
            dof: j.cols,
            task: j.rows,
        });
    }
    check_regular(j)?;
    if j.rows == 2 && j.cols == 3 {
        let (a, b) = (&j.a[0], &j.a[1]);
        let c = [
            b[1] * a[2] - b[2] * a[1],
            b[2] * a[0] - b[0] * a[2],
            b[0] * a[1] - b[1] * a[0],
        ];
        let norm = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        let mut cols = [[0.0; MAX_DOF]; MAX_DOF];
        for i in 0..3 {
            cols[0][i] = c[i] / norm;
        }
        return Ok(NullBasis {
            dof: 3,
            dim: 1,
            cols,
        });
    }
    null_basis_svd(j)
}

/// The null-space basis from faer's SVD: the right singular vectors of the
/// n − m smallest singular values (J has full row rank, checked by the caller
/// or here).
///
/// Sign rule, so that the basis is deterministic: each column is flipped so that
/// its entry of largest magnitude (the first such, on ties within 1e-12) is
/// positive. For n − m > 1 the basis is otherwise whatever the SVD returns: the
/// methods built on it report the basis-free q̇(t0) beside μ.
pub fn null_basis_svd(j: &Jacobian) -> Result<NullBasis, KinematicsError> {
    let (m, n) = (j.rows, j.cols);
    if n <= m {
        return Err(KinematicsError::NotRedundant { dof: n, task: m });
    }
    check_regular(j)?;
    let mat = faer::Mat::<f64>::from_fn(m, n, |r, c| j.a[r][c]);
    let svd = mat.svd().map_err(|_| KinematicsError::Svd)?;
    let v = svd.V();
    let mut cols = [[0.0; MAX_DOF]; MAX_DOF];
    for c in 0..(n - m) {
        let mut big = 0usize;
        for i in 0..n {
            if v[(i, m + c)].abs() > v[(big, m + c)].abs() + 1e-12 {
                big = i;
            }
        }
        let s = if v[(big, m + c)] < 0.0 { -1.0 } else { 1.0 };
        for i in 0..n {
            cols[c][i] = s * v[(i, m + c)];
        }
    }
    Ok(NullBasis {
        dof: n,
        dim: n - m,
        cols,
    })
}

/// Result of [`project_onto`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    /// the projected posture, f(q) = target to the tolerance
    pub q: Vector,
    /// ‖target − f(q)‖ of the posture given, before any correction
    pub first_residual: f64,
    /// ‖target − f(q)‖ at the end
    pub residual: f64,
    /// corrections made
    pub iterations: usize,
}

/// Residual at which [`project_onto`] stops (SPEC §4).
pub const PROJECTION_TOL: f64 = 1e-13;
/// Iteration limit of [`project_onto`]; Newton's method from a start within
/// 1e-3 of the path takes three or four.
pub const PROJECTION_MAX_ITER: usize = 50;

/// Projects q onto the self-motion set of `target` by the minimal-norm
/// correction q ← q + J⁺(target − f(q)), repeated until ‖target − f(q)‖ ≤ `tol`
/// (a Gauss–Newton iteration: quadratic near the set).
///
/// A residual that does not fall below `tol` within [`PROJECTION_MAX_ITER`]
/// corrections (after reaching round-off, a residual that stops falling) is
/// [`KinematicsError::ProjectionFailed`].
pub fn project_onto<C: Chain + ?Sized>(
    chain: &C,
    target: &[f64],
    q: &[f64],
    tol: f64,
) -> Result<Projection, KinematicsError> {
    let n = chain.dof();
    let m = chain.task_dim();
    check_len("start posture", q, n)?;
    check_len("task point", target, m)?;
    let mut qq = [0.0; MAX_DOF];
    qq[..n].copy_from_slice(q);
    let residual_of = |qq: &Vector| {
        let x = chain.forward(&qq[..n]);
        let mut r = [0.0; MAX_TASK];
        for i in 0..m {
            r[i] = target[i] - x[i];
        }
        let norm = r[..m].iter().map(|v| v * v).sum::<f64>().sqrt();
        (r, norm)
    };
    let (mut r, mut norm) = residual_of(&qq);
    let first = norm;
    let mut it = 0;
    while norm > tol {
        if it == PROJECTION_MAX_ITER {
            return Err(KinematicsError::ProjectionFailed {
                residual: norm,
                iterations: it,
            });
        }
        let j = chain.jacobian(&qq[..n]);
        let dq = pinv_apply(&j, &r)?;
        for i in 0..n {
            qq[i] += dq[i];
        }
        it += 1;
        (r, norm) = residual_of(&qq);
        if !norm.is_finite() {
            return Err(KinematicsError::ProjectionFailed {
                residual: norm,
                iterations: it,
            });
        }
    }
    Ok(Projection {
        q: qq,
        first_residual: first,
        residual: norm,
        iterations: it,
    })
}
