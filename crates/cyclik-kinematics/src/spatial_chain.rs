//! [`SpatialChain`] as a [`Chain`]: the tip's pose (or position) as the task
//! point, the far end of every link as the link points.

use crate::spatial::Spatial;
use crate::vec3::{self, V3};
use crate::{
    Chain, ChainVisitor, Frames, Jacobian, JointKind, LinkFrames, MAX_DOF, MAX_TASK, Real,
    TaskKinematics, TaskSpace, TaskVector, Tip, exp_so3, log_so3,
};

impl<const N: usize, const M: usize> Chain for Spatial<N, M> {
    const FIXED_DOF: usize = N;
    #[inline(always)]
    fn dof(&self) -> usize {
        Spatial::dof(self)
    }
    #[inline(always)]
    fn task_dim(&self) -> usize {
        Spatial::task_dim(self)
    }
    fn reach(&self) -> f64 {
        Spatial::reach(self)
    }

    /// A run-time-sized chain of 7 joints with a pose task (the Panda, the
    /// iiwa, most redundant arms) hands over its compile-time twin
    /// `Spatial<7, 6>`: every loop of the right-hand side over the joints
    /// and the task rows unrolls. Others, and the twin itself, go as they are.
    fn with_twin<V: ChainVisitor>(&self, v: V) -> V::Out {
        if N == 0
            && M == 0
            && let Some(f) = self.fixed::<7, 6>()
        {
            return v.visit(&f);
        }
        v.visit(self)
    }

    #[inline(always)]
    fn kinematics_in<T: Real>(&self, q: &[T], qd: &[T]) -> TaskKinematics<T> {
        self.task_kinematics(self.tip_in(q, qd))
    }

    /// x = (p, log R) for a pose task, p for a position task, (p, the axis's
    /// deviation along e1, e2) for a tool-axis task. The rotation
    /// vector carries the value only (no derivative part): J's angular rows,
    /// not x, carry the orientation's rates.
    #[inline(always)]
    fn kinematics_with_frames_in<T: Real>(
        &self,
        f: &Frames<T>,
        _q: &[T],
        qd: &[T],
    ) -> TaskKinematics<T> {
        self.task_kinematics(self.tip_of(f, qd))
    }

    /// J and J̇q̇ with x = (p, 0): the rotation vector (an atan2 and a sine)
    /// is left out. One forward pass that keeps no frames.
    #[inline(always)]
    fn motion_in<T: Real>(&self, q: &[T], qd: &[T]) -> TaskKinematics<T> {
        motion_of(self.tip_in(q, qd))
    }

    #[inline(always)]
    fn motion_with_frames_in<T: Real>(
        &self,
        f: &Frames<T>,
        _q: &[T],
        qd: &[T],
    ) -> TaskKinematics<T> {
        motion_of(self.tip_of(f, qd))
    }

    fn body_frames_in<T: Real>(&self, q: &[T]) -> Option<Frames<T>> {
        Some(self.frames_in(q))
    }

    /// (p_target − p(q), log(R_target R(q)ᵀ)), R_target = exp of the target's
    /// rotation vector; the first 3 entries for a position task; for a
    /// tool-axis task the target's axis rows minus the axis's deviation.
    fn residual(&self, target: &[f64], q: &[f64]) -> TaskVector {
        let p = [target[0], target[1], target[2]];
        let r = if self.task_space() == TaskSpace::Pose {
            exp_so3(&[target[3], target[4], target[5]])
        } else {
            vec3::identity()
        };
        let mut e = self.task_error(&p, &r, q);
        if let TaskSpace::Axis(_) = self.task_space() {
            // the target's own value on the axis rows (0 on the task)
            e[3] += target[3];
            e[4] += target[4];
        }
        e
    }

    /// The far end of link i: the origin of joint i + 1's frame, the tip for
    /// the last link. Columns: z_j × (p − o_j) (revolute) or z_j
    /// (prismatic) for j ≤ i; J̇ᵢq̇ = Σ_j q̇_j d/dt(column j) with
    /// ż_j = ω_{j−1} × z_j and the velocity of o_j (fixed in body j − 1).
    ///
    /// With joints following coordinates ([`Spatial::with_coupling`]) there
    /// is a link per joint, and each Jacobian has a column per coordinate.
    fn link_frames_in<T: Real>(&self, q: &[T], qd: &[T]) -> LinkFrames<T> {
        let n = self.joints();
        let coupled = !self.coupling().is_identity();
        let qdj;
        let qd = if coupled {
            qdj = self.coupling().rates_in(qd);
            &qdj[..n]
        } else {
            qd
        };
        let f = self.frames_in(q);
        let tip = self.tip_of(&f, qd).position;
        let point = |i: usize| if i + 1 < n { f.origin[i + 1] } else { tip };
        // ω of each body, and the velocity of each joint origin
        let mut omega = [vec3::zero::<T>(); MAX_DOF];
        let mut w = vec3::zero::<T>();
        for j in 0..n {
            if f.kind[j] == JointKind::Revolute {
                w = vec3::add(&w, &vec3::scale(qd[j], &f.axis[j]));
            }
            omega[j] = w;
        }
        let column = |j: usize, p: &V3<T>| -> V3<T> {
            match f.kind[j] {
                JointKind::Revolute => vec3::cross(&f.axis[j], &vec3::sub(p, &f.origin[j])),
                JointKind::Prismatic => f.axis[j],
            }
        };
        let velocity = |p: &V3<T>, upto: usize| -> V3<T> {
            let mut v = vec3::zero::<T>();
            for j in 0..upto {
                v = vec3::add(&v, &vec3::scale(qd[j], &column(j, p)));
            }
            v
        };
        let mut out = LinkFrames {
            links: n,
            dim: 3,
            pos: [[T::zero(); 3]; MAX_DOF],
            jac: [Jacobian::zeros(3, n); MAX_DOF],
            jdot_qdot: [[T::zero(); MAX_TASK]; MAX_DOF],
        };
        for i in 0..n {
            let p = point(i);
            let vp = velocity(&p, i + 1);
            let mut a = vec3::zero::<T>();
            for j in 0..=i {
                let c = column(j, &p);
                for k in 0..3 {
                    out.jac[i].a[k][j] = c[k];
                }
                let w_parent = if j > 0 { omega[j - 1] } else { vec3::zero() };
                let zdot = vec3::cross(&w_parent, &f.axis[j]);
                let dcol = match f.kind[j] {
                    JointKind::Revolute => {
                        let vo = velocity(&f.origin[j], j);
                        vec3::add(
                            &vec3::cross(&zdot, &vec3::sub(&p, &f.origin[j])),
                            &vec3::cross(&f.axis[j], &vec3::sub(&vp, &vo)),
                        )
                    }
                    JointKind::Prismatic => zdot,
                };
                a = vec3::add(&a, &vec3::scale(qd[j], &dcol));
            }
            out.pos[i] = p;
            out.jdot_qdot[i][..3].copy_from_slice(&a);
            if coupled {
                out.jac[i] = self.coupling().fold_columns(&out.jac[i]);
            }
        }
        out
    }
}

/// J and J̇q̇ with x = (p, 0), from the tip.
#[inline(always)]
fn motion_of<T: Real>(tip: Tip<T>) -> TaskKinematics<T> {
    let (p, jac, jdot_qdot) = (tip.position, tip.jacobian, tip.jdot_qd);
    let mut x = [T::zero(); MAX_TASK];
    x[..3].copy_from_slice(&p);
    TaskKinematics { x, jac, jdot_qdot }
}

impl<const N: usize, const M: usize> Spatial<N, M> {
    /// x = (p, log R) for a pose task, p for a position task, (p, the axis's
    /// deviation) for a tool-axis task, from the tip.
    #[inline(always)]
    fn task_kinematics<T: Real>(&self, tip: Tip<T>) -> TaskKinematics<T> {
        let (p, r, jac, jdot_qdot) = (tip.position, tip.rotation, tip.jacobian, tip.jdot_qd);
        let mut x = [T::zero(); MAX_TASK];
        x[..3].copy_from_slice(&p);
        let value = || {
            let mut re = [[0.0; 3]; 3];
            for (a, b) in re.iter_mut().zip(&r) {
                for k in 0..3 {
                    a[k] = b[k].re();
                }
            }
            re
        };
        match self.task_space() {
            TaskSpace::Pose => {
                let w = log_so3(&value());
                for k in 0..3 {
                    x[3 + k] = T::from_f64(w[k]);
                }
            }
            TaskSpace::Axis(t) => {
                let d = t.deviation(&value());
                x[3] = T::from_f64(d[0]);
                x[4] = T::from_f64(d[1]);
            }
            TaskSpace::Position => {}
        }
        TaskKinematics { x, jac, jdot_qdot }
    }
}
