//! The `Chain` trait: what cyclik needs to know about an arm's geometry.

use crate::{Dual, Frames, Jacobian, MAX_DOF, MAX_TASK, POINT_ROWS, Real, Square, TaskVector};

/// The task point of a chain at (q, q̇): x = f(q), J = ∂f/∂q and J̇q̇, in one
/// scalar type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskKinematics<T = f64> {
    /// x = f(q) (length m; for pose tasks the orientation part is the
    /// rotation vector of R(q))
    pub x: [T; MAX_TASK],
    /// J = ∂f/∂q, m×n (for pose tasks the angular rows map q̇ to ω)
    pub jac: Jacobian<T>,
    /// J̇(q, q̇)q̇: the task acceleration at zero joint acceleration
    pub jdot_qdot: [T; MAX_TASK],
}

/// The points of a chain that carry mass in the point-mass model (one per
/// link: its far end), with their Jacobians and J̇ᵢq̇ in the chain's space
/// (`dim` = 2 for a planar chain, 3 for a spatial one).
#[derive(Clone, Copy, Debug)]
pub struct LinkFrames<T = f64> {
    /// number of points
    pub links: usize,
    /// coordinates used in `pos`, the rows of `jac` and `jdot_qdot`
    pub dim: usize,
    /// position pᵢ of each point
    pub pos: [[T; 3]; MAX_DOF],
    /// Jᵢ = ∂pᵢ/∂q, `dim`×n; in a serial chain point i moves with joints
    /// 1 … i only, so columns beyond i are zero (the dynamics rely on it)
    pub jac: [Jacobian<T, POINT_ROWS>; MAX_DOF],
    /// J̇ᵢ q̇
    pub jdot_qdot: [[T; MAX_TASK]; MAX_DOF],
}

impl<T: Real> LinkFrames<T> {
    /// G = Σ wᵢ JᵢᵀJᵢ and v = Σ wᵢ Jᵢᵀ(J̇ᵢq̇) over the points of a chain of
    /// `n` joints (with masses as weights: the point-mass inertia M and the
    /// velocity term V), the lower triangle then mirrored. Columns beyond i
    /// of Jᵢ are zero (serial chain) and are skipped.
    #[inline(always)]
    pub fn weighted_sums(&self, w: &[f64], n: usize) -> (Square<T>, [T; MAX_DOF]) {
        let mut g = [[T::zero(); MAX_DOF]; MAX_DOF];
        let mut v = [T::zero(); MAX_DOF];
        self.add_weighted_sums(w, n, &mut g, &mut v);
        (g, v)
    }

    /// [`LinkFrames::weighted_sums`] added into `g` (its lower triangle,
    /// then mirrored: `g` must be symmetric on entry) and `v`.
    #[inline(always)]
    pub fn add_weighted_sums(&self, w: &[f64], n: usize, g: &mut Square<T>, v: &mut [T; MAX_DOF]) {
        let d = self.dim;
        for i in 0..self.links {
            let (wi, jac, a) = (T::from_f64(w[i]), &self.jac[i], &self.jdot_qdot[i]);
            for r in 0..n.min(i + 1) {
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
    }
}

/// A serial chain: the forward kinematics of its task point and of its link
/// points, in any [`Real`] scalar.
///
/// Implement the five required methods (`dof`, `task_dim`, `reach`,
/// `kinematics_in`, `link_frames_in`) and every method of cyclik works on
/// the arm: with [`Dual`] scalars the same code yields exact directional
/// derivatives (the Newton search's variational equations). Implementations
/// must not allocate: they run in the integrator's inner loop. Masses and
/// inertias are not the chain's business: they live in `cyclik-dynamics`.
pub trait Chain: Send + Sync {
    /// The number of joints when the type fixes it at compile time (a
    /// compile-time-sized twin, see [`Chain::with_twin`]), else 0 (the
    /// default). When not 0 it equals [`Chain::dof`].
    const FIXED_DOF: usize = 0;
    /// Number of joints n (at most [`MAX_DOF`]).
    fn dof(&self) -> usize;
    /// Task dimension m (at most [`MAX_TASK`]).
    fn task_dim(&self) -> usize;
    /// A length scale of the arm (its reach), for relative tolerances.
    fn reach(&self) -> f64;
    /// x, J and J̇q̇ of the task point in one pass.
    fn kinematics_in<T: Real>(&self, q: &[T], qd: &[T]) -> TaskKinematics<T>;
    /// The link points, their Jacobians and J̇ᵢq̇ (for the dynamics).
    fn link_frames_in<T: Real>(&self, q: &[T], qd: &[T]) -> LinkFrames<T>;

    /// The task residual target ⊖ f(q) that the start projection drives to
    /// zero: `target − x` by default; a pose chain measures the orientation
    /// part as log(R_target R(q)ᵀ).
    fn residual(&self, target: &[f64], q: &[f64]) -> TaskVector {
        let zero = [0.0; MAX_DOF];
        let k = self.kinematics_in(q, &zero[..self.dof()]);
        let mut r = [0.0; MAX_TASK];
        for i in 0..self.task_dim() {
            r[i] = target[i] - k.x[i];
        }
        r
    }
    /// [`Chain::kinematics_in`] and [`Chain::link_frames_in`] together (a
    /// chain may share its trigonometry between them; the kinetic-energy
    /// cost needs both at every step).
    fn kinematics_and_frames_in<T: Real>(
        &self,
        q: &[T],
        qd: &[T],
    ) -> (TaskKinematics<T>, LinkFrames<T>) {
        (self.kinematics_in(q, qd), self.link_frames_in(q, qd))
    }
    /// The task kinematics, and the weighted sums of
    /// [`LinkFrames::weighted_sums`] over the link points added into `g` and
    /// `v` (the caller's buffers, zero for the sums alone), `w` one weight
    /// per link: the point-mass M and V at every step of the kinetic cost.
    /// The default sums [`Chain::kinematics_and_frames_in`]; a chain may fuse
    /// the two and store no Jacobian per point.
    #[inline(always)]
    fn kinematics_and_point_sums_in<T: Real>(
        &self,
        w: &[f64],
        q: &[T],
        qd: &[T],
        g: &mut Square<T>,
        v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T> {
        let (k, f) = self.kinematics_and_frames_in(q, qd);
        f.add_weighted_sums(w, self.dof(), g, v);
        k
    }
    /// The joint axes and body frames of the chain (what rigid-body dynamics
    /// needs), when the chain has them; `None` by default.
    fn body_frames_in<T: Real>(&self, q: &[T]) -> Option<Frames<T>> {
        let _ = q;
        None
    }
    /// [`Chain::kinematics_in`] from body frames already computed at q (a
    /// chain may reuse them; the default ignores them).
    fn kinematics_with_frames_in<T: Real>(
        &self,
        frames: &Frames<T>,
        q: &[T],
        qd: &[T],
    ) -> TaskKinematics<T> {
        let _ = frames;
        self.kinematics_in(q, qd)
    }
    /// [`Chain::kinematics_in`] for a caller that needs J and J̇q̇ but not
    /// all of x (the right-hand side): a chain may leave out the part of x
    /// that costs (a pose chain's rotation vector, left zero). The default
    /// is [`Chain::kinematics_in`].
    #[inline(always)]
    fn motion_in<T: Real>(&self, q: &[T], qd: &[T]) -> TaskKinematics<T> {
        self.kinematics_in(q, qd)
    }
    /// [`Chain::motion_in`] from body frames already computed at q; the
    /// default is [`Chain::kinematics_with_frames_in`].
    #[inline(always)]
    fn motion_with_frames_in<T: Real>(
        &self,
        frames: &Frames<T>,
        q: &[T],
        qd: &[T],
    ) -> TaskKinematics<T> {
        self.kinematics_with_frames_in(frames, q, qd)
    }
    /// The pair of joints whose angles wind about (0, 0) in the paper's
    /// Figures 2 and 4 (joints 2 and 3 of a 3-link planar arm), when the
    /// question makes sense for this chain; `None` by default.
    fn winding_joints(&self) -> Option<(usize, usize)> {
        None
    }
    /// Whether the task point x can be reached at all, when the chain knows
    /// (`None`: it cannot tell). A planar chain answers from its annulus.
    fn reaches(&self, x: &[f64]) -> Option<bool> {
        let _ = x;
        None
    }
    /// Calls the visitor with the fastest equivalent of this chain (a chain
    /// with a compile-time-sized twin hands that over; the default is the
    /// chain itself). The integrators use it once per shot.
    fn with_twin<V: ChainVisitor>(&self, v: V) -> V::Out
    where
        Self: Sized,
    {
        v.visit(self)
    }

    /// x = f(q).
    fn forward(&self, q: &[f64]) -> TaskVector {
        let zero = [0.0; MAX_DOF];
        self.kinematics_in(q, &zero[..self.dof()]).x
    }
    /// J(q) = ∂f/∂q, m×n.
    fn jacobian(&self, q: &[f64]) -> Jacobian {
        let zero = [0.0; MAX_DOF];
        self.kinematics_in(q, &zero[..self.dof()]).jac
    }
    /// J̇(q, q̇) q̇.
    fn jdot_qdot(&self, q: &[f64], qd: &[f64]) -> TaskVector {
        self.kinematics_in(q, qd).jdot_qdot
    }
}

/// Something to do with a chain whose concrete type the caller does not
/// name ([`Chain::with_twin`]).
pub trait ChainVisitor {
    /// The result.
    type Out;
    /// Does it with `chain`.
    fn visit<C: Chain>(self, chain: &C) -> Self::Out;
}

/// The object-safe view of a chain that posture costs see: the Jacobian, in
/// `f64` and in dual numbers (for exact gradients of functions of J).
pub trait ArmView: Send + Sync {
    /// n.
    fn dof(&self) -> usize;
    /// m.
    fn task_dim(&self) -> usize;
    /// J(q).
    fn jacobian(&self, q: &[f64]) -> Jacobian;
    /// J at a posture of dual numbers: the ε part is the derivative of J
    /// along the posture's ε parts.
    fn jacobian_dual(&self, q: &[Dual]) -> Jacobian<Dual>;
}

impl<C: Chain> ArmView for C {
    fn dof(&self) -> usize {
        Chain::dof(self)
    }
    fn task_dim(&self) -> usize {
        Chain::task_dim(self)
    }
    fn jacobian(&self, q: &[f64]) -> Jacobian {
        Chain::jacobian(self, q)
    }
    fn jacobian_dual(&self, q: &[Dual]) -> Jacobian<Dual> {
        let zero = [Dual::default(); MAX_DOF];
        self.kinematics_in(q, &zero[..Chain::dof(self)]).jac
    }
}
