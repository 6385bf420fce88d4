//! The tip's Jacobian and J̇q̇, gathered joint by joint on the forward pass
//! over a spatial chain.
//!
//! [`TipRates::push`] takes each joint's axis and origin in the base frame as
//! the pass reaches it and carries the classical accelerations at q̈ = 0
//! outwards; [`TipRates::finish`] places the tip and writes the columns. The
//! same accumulator serves frames already computed (the dynamics share them)
//! and the pass that keeps no frames at all (the velocity-norm right-hand
//! side needs only J and J̇q̇): one formula, the same bits either way.

use crate::placement::Placement;
use crate::vec3::{self, M3, V3};
use crate::{Frames, Jacobian, JointKind, MAX_DOF, MAX_TASK, Real};

/// Tip kinematics: position, rotation (tip → base), the Jacobian (m×n, rows
/// 0–2 linear velocity of the tip point, 3–5 angular velocity, base frame)
/// and J̇q̇ (classical acceleration of the tip point, then the angular
/// acceleration, at q̈ = 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tip<T> {
    /// the tip point, base frame
    pub position: V3<T>,
    /// the tip's rotation, tip → base
    pub rotation: M3<T>,
    /// J, m rows of n
    pub jacobian: Jacobian<T>,
    /// J̇q̇ (m entries)
    pub jdot_qd: [T; MAX_TASK],
}

/// What the forward pass over a spatial chain hands on, joint by joint (a
/// trait rather than a closure, so that its body inlines into the unrolled
/// pass).
pub(crate) trait Visit<T> {
    /// Joint j's kind, axis, origin and body rotation, in the base frame.
    fn joint(&mut self, j: usize, kind: JointKind, a: &V3<T>, o: &V3<T>, r: &M3<T>);
}

/// The frames themselves, kept.
impl<T: Real> Visit<T> for Frames<T> {
    #[inline(always)]
    fn joint(&mut self, j: usize, kind: JointKind, a: &V3<T>, o: &V3<T>, r: &M3<T>) {
        self.kind[j] = kind;
        self.axis[j] = *a;
        self.origin[j] = *o;
        self.rot[j] = *r;
    }
}

/// The tip's rates at joint velocity q̇ on a pass that keeps no frames:
/// the kinds, axes and origins the columns need, not the rotations.
pub(crate) struct Gather<'a, T> {
    pub(crate) rates: TipRates<T>,
    qd: &'a [T],
    pub(crate) kind: [JointKind; MAX_DOF],
    pub(crate) axis: [V3<T>; MAX_DOF],
    pub(crate) origin: [V3<T>; MAX_DOF],
}

impl<'a, T: Real> Gather<'a, T> {
    /// Nothing gathered yet, for n joints, a task of dimension m and q̇.
    #[inline(always)]
    pub(crate) fn new(n: usize, m: usize, qd: &'a [T]) -> Self {
        Self {
            rates: TipRates::new(n, m),
            qd,
            kind: [JointKind::Revolute; MAX_DOF],
            axis: [vec3::zero(); MAX_DOF],
            origin: [vec3::zero(); MAX_DOF],
        }
    }
}

impl<T: Real> Visit<T> for Gather<'_, T> {
    #[inline(always)]
    fn joint(&mut self, j: usize, kind: JointKind, a: &V3<T>, o: &V3<T>, _: &M3<T>) {
        self.rates.push(kind, a, o, self.qd[j]);
        self.kind[j] = kind;
        self.axis[j] = *a;
        self.origin[j] = *o;
    }
}

/// ω, ω̇ and the classical acceleration at q̈ = 0 of the last joint origin
/// pushed (see the module's essay).
pub(crate) struct TipRates<T> {
    n: usize,
    m: usize,
    w: V3<T>,
    alpha: V3<T>,
    acc: V3<T>,
    o_prev: V3<T>,
}

impl<T: Real> TipRates<T> {
    /// Nothing pushed yet, for n joints and a task of dimension m.
    #[inline(always)]
    pub(crate) fn new(n: usize, m: usize) -> Self {
        Self {
            n,
            m,
            w: vec3::zero(),
            alpha: vec3::zero(),
            acc: vec3::zero(),
            o_prev: vec3::zero(),
        }
    }

    /// The next joint out from the base, with unit axis `a` and origin `o`
    /// in the base frame, moving at q̇_j.
    #[inline(always)]
    pub(crate) fn push(&mut self, kind: JointKind, a: &V3<T>, o: &V3<T>, qd: T) {
        let (w, alpha) = (self.w, self.alpha);
        let d = vec3::sub(o, &self.o_prev);
        let wd = vec3::cross(&w, &d);
        let mut da = vec3::add(&vec3::cross(&alpha, &d), &vec3::cross(&w, &wd));
        let aq = vec3::scale(qd, a);
        match kind {
            JointKind::Revolute => {
                self.acc = vec3::add(&self.acc, &da);
                self.alpha = vec3::add(&alpha, &vec3::cross(&w, &aq));
                self.w = vec3::add(&w, &aq);
            }
            JointKind::Prismatic => {
                let cor = vec3::cross(&w, &aq);
                da = vec3::add(&da, &vec3::add(&cor, &cor));
                self.acc = vec3::add(&self.acc, &da);
            }
        }
        self.o_prev = *o;
    }

    /// x, R, J and J̇q̇ of the tip at placement `tip` from the last body
    /// (rotation `rn`, origin `on`), once every joint is pushed; the
    /// joints' kinds, axes and origins in the base frame give the columns.
    #[inline(always)]
    pub(crate) fn finish(
        &self,
        (rn, on): (&M3<T>, &V3<T>),
        tip: &Placement,
        (kind, axis, origin): (&[JointKind], &[V3<T>], &[V3<T>]),
    ) -> Tip<T> {
        let (n, m) = (self.n, self.m);
        let d_tip = vec3::mul_mv_c(rn, &tip.translation);
        let pt = vec3::add(on, &d_tip);
        let rt = vec3::mul_mm_c(rn, &tip.rotation);
        let mut jac = Jacobian::zeros(m, n);
        for j in 0..n {
            let a = &axis[j];
            let col = match kind[j] {
                JointKind::Revolute => {
                    if m == 6 {
                        for k in 0..3 {
                            jac.a[3 + k][j] = a[k];
                        }
                    }
                    vec3::cross(a, &vec3::sub(&pt, &origin[j]))
                }
                JointKind::Prismatic => *a,
            };
            for k in 0..3 {
                jac.a[k][j] = col[k];
            }
        }
        let (w, alpha) = (&self.w, &self.alpha);
        let wd = vec3::cross(w, &d_tip);
        let at = vec3::add(
            &self.acc,
            &vec3::add(&vec3::cross(alpha, &d_tip), &vec3::cross(w, &wd)),
        );
        let mut jdqd = [T::zero(); MAX_TASK];
        jdqd[..3].copy_from_slice(&at);
        if m == 6 {
            jdqd[3..6].copy_from_slice(alpha);
        }
        Tip {
            position: pt,
            rotation: rt,
            jacobian: jac,
            jdot_qd: jdqd,
        }
    }
}
