//! A spatial serial chain: revolute and prismatic joints in 3-D, as read from
//! a URDF (docs/SPATIAL.md).
//!
//! Joint j (0-based) sits at a fixed placement from the frame of body j − 1
//! (the base for j = 0); its motion is a rotation about, or a translation
//! along, a unit axis given in its own frame; the frame after that motion is
//! the frame of body j. A fixed tip placement from the last body gives the
//! tip frame, whose origin is the task point. This is URDF's convention:
//! child = parent · origin · motion(q).

use crate::coupling::Coupling;
use crate::frames::{Frames, JointKind};
use crate::so3::log_so3;
use crate::tip::{Gather, Tip, TipRates, Visit};
pub use crate::tool_axis::ToolAxis;
use crate::vec3::{self, M3, V3};
use crate::{Jacobian, MAX_DOF, MAX_TASK, Real, TaskVector};

pub use crate::error::SpatialError;
pub use crate::placement::{Placement, UNIT_TOL};

/// One moving joint of a [`SpatialChain`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointSpec {
    /// revolute or prismatic
    pub kind: JointKind,
    /// the joint frame at q = 0 in the previous body's frame (or the base's)
    pub placement: Placement,
    /// the unit axis in the joint frame
    pub axis: V3<f64>,
}

/// What the task controls: the tip's full pose (m = 6: position, then
/// orientation), only its position (m = 3), or its position and the
/// direction of a tool axis (m = 5, the roll about the axis free).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum TaskSpace {
    /// position and orientation, m = 6
    #[default]
    Pose,
    /// position only, m = 3
    Position,
    /// position and a tool axis's direction, m = 5 ([`ToolAxis`])
    Axis(ToolAxis),
}

impl TaskSpace {
    /// m.
    pub fn dim(self) -> usize {
        match self {
            TaskSpace::Pose => 6,
            TaskSpace::Position => 3,
            TaskSpace::Axis(_) => 5,
        }
    }

    /// The rows the forward pass gathers: a tool-axis task takes its two
    /// orientation rows from the three of the angular velocity.
    #[inline(always)]
    fn gathered(self, m: usize) -> usize {
        match self {
            TaskSpace::Axis(_) => 6,
            _ => m,
        }
    }
}

/// R · Rot(e_k, θ) for (I, L, k) cyclic: column I becomes c·R_I + s·R_L,
/// column L becomes c·R_L − s·R_I.
#[inline(always)]
fn mix_columns<T: Real, const I: usize, const L: usize>(r0: &M3<T>, c: T, s: T) -> M3<T> {
    let mut r = *r0;
    for row in 0..3 {
        let (ci, cl) = (r0[row][I], r0[row][L]);
        r[row][I] = c * ci + s * cl;
        r[row][L] = c * cl - s * ci;
    }
    r
}

/// Axes along a coordinate direction get a cheaper rotation (most URDFs
/// have only those).
#[derive(Clone, Copy, Debug, PartialEq)]
enum AxisCode {
    /// ±e_k: (k, sign)
    Aligned(usize, f64),
    General,
}

/// Placement rotations that only permute and negate axes (URDF's rpy of
/// multiples of π/2, the Panda's and most arms') get a product without
/// multiplications: column c of R·P is ±(column `col[c]` of R).
#[derive(Clone, Copy, Debug, PartialEq)]
enum RotCode {
    /// P[col[c]][c] = ±1 (`neg[c]` when −1), every other entry within
    /// [`SNAP_TOL`] of 0
    Signed {
        col: [usize; 3],
        neg: [bool; 3],
    },
    General,
}

/// Entries of a placement rotation within this of 0 or ±1 count as exact
/// (sin_cos(π/2) gives cos = 6e-17, not 0).
const SNAP_TOL: f64 = 1e-15;

impl RotCode {
    fn of(p: &M3<f64>) -> Self {
        let mut col = [0; 3];
        let mut neg = [false; 3];
        for c in 0..3 {
            let big: Vec<usize> = (0..3).filter(|&k| p[k][c].abs() > SNAP_TOL).collect();
            match big[..] {
                [k] if (p[k][c].abs() - 1.0).abs() <= SNAP_TOL => {
                    col[c] = k;
                    neg[c] = p[k][c] < 0.0;
                }
                _ => return RotCode::General,
            }
        }
        RotCode::Signed { col, neg }
    }
}

/// R · P for a placement rotation P of code `code`.
#[inline(always)]
fn mul_placement<T: Real>(r: &M3<T>, p: &M3<f64>, code: RotCode) -> M3<T> {
    match code {
        RotCode::Signed { col, neg } => {
            let mut out = *r;
            for c in 0..3 {
                // the source column by a match, not an index: every index
                // stays a constant and R stays in registers
                let v = match col[c] {
                    0 => [r[0][0], r[1][0], r[2][0]],
                    1 => [r[0][1], r[1][1], r[2][1]],
                    _ => [r[0][2], r[1][2], r[2][2]],
                };
                for row in 0..3 {
                    out[row][c] = if neg[c] { -v[row] } else { v[row] };
                }
            }
            out
        }
        RotCode::General => vec3::mul_mm_c(r, p),
    }
}

/// R · t, skipping the zero entries of t (most URDF offsets lie along one axis).
#[inline(always)]
fn mul_offset<T: Real>(r: &M3<T>, t: &V3<f64>) -> V3<T> {
    let mut out = vec3::zero::<T>();
    for k in 0..3 {
        if t[k] != 0.0 {
            let tk = T::from_f64(t[k]);
            for row in 0..3 {
                out[row] += r[row][k] * tk;
            }
        }
    }
    out
}

/// A spatial serial chain of n ≤ [`MAX_DOF`] revolute and prismatic joints,
/// for a task of dimension m. Its coordinates q are its joints, or fewer
/// when some joints follow others ([`Spatial::with_coupling`], URDF's
/// `<mimic>`): then `dof` counts the coordinates, the frames
/// ([`Spatial::frames_in`]) are the joints', and J has a column per
/// coordinate.
///
/// `N` and `M` are 0 for a chain sized at run time ([`SpatialChain`], what
/// [`SpatialChain::new`] builds); a twin with `N = n` and `M = m`
/// ([`Spatial::fixed`]) is the same chain with both known at compile time,
/// so that every loop over the joints and the task rows unrolls. The
/// integrators take the twin through [`crate::Chain::with_twin`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spatial<const N: usize = 0, const M: usize = 0> {
    n: usize,
    kind: [JointKind; MAX_DOF],
    place: [Placement; MAX_DOF],
    axis: [V3<f64>; MAX_DOF],
    code: [AxisCode; MAX_DOF],
    rot_code: [RotCode; MAX_DOF],
    tip: Placement,
    task: TaskSpace,
    reach: f64,
    coupling: Coupling,
}

/// A spatial chain sized at run time.
pub type SpatialChain = Spatial<0, 0>;

impl SpatialChain {
    /// A checked chain: 1 to [`MAX_DOF`] joints with unit axes and finite,
    /// orthonormal placements.
    pub fn new(
        joints: &[JointSpec],
        tip: Placement,
        task: TaskSpace,
    ) -> Result<Self, SpatialError> {
        if joints.is_empty() {
            return Err(SpatialError::NoJoints);
        }
        if joints.len() > MAX_DOF {
            return Err(SpatialError::TooManyJoints {
                joints: joints.len(),
                max: MAX_DOF,
            });
        }
        let check = |p: &Placement, what: String| {
            if !p.finite() {
                return Err(SpatialError::NonFinite { what });
            }
            let defect = p.orthonormality_defect();
            if !(defect <= UNIT_TOL) {
                return Err(SpatialError::NotRotation { what, defect });
            }
            Ok(())
        };
        let mut chain = SpatialChain {
            n: joints.len(),
            kind: [JointKind::Revolute; MAX_DOF],
            place: [Placement::identity(); MAX_DOF],
            axis: [[0.0; 3]; MAX_DOF],
            code: [AxisCode::General; MAX_DOF],
            rot_code: [RotCode::General; MAX_DOF],
            tip,
            task,
            reach: 0.0,
            coupling: Coupling::identity(joints.len()),
        };
        let norm = |v: &V3<f64>| vec3::dot(v, v).sqrt();
        for (j, s) in joints.iter().enumerate() {
            check(&s.placement, format!("joint {}", j + 1))?;
            if !s.axis.iter().all(|v| v.is_finite()) {
                return Err(SpatialError::NonFinite {
                    what: format!("joint {}", j + 1),
                });
            }
            if !((norm(&s.axis) - 1.0).abs() <= UNIT_TOL) {
                return Err(SpatialError::BadAxis {
                    joint: j + 1,
                    axis: s.axis,
                });
            }
            chain.kind[j] = s.kind;
            chain.place[j] = s.placement;
            chain.axis[j] = s.axis;
            chain.rot_code[j] = RotCode::of(&s.placement.rotation);
            chain.code[j] = match s.axis {
                [x, 0.0, 0.0] if x.abs() == 1.0 => AxisCode::Aligned(0, x),
                [0.0, y, 0.0] if y.abs() == 1.0 => AxisCode::Aligned(1, y),
                [0.0, 0.0, z] if z.abs() == 1.0 => AxisCode::Aligned(2, z),
                _ => AxisCode::General,
            };
            chain.reach += norm(&s.placement.translation);
        }
        check(&tip, "the tip".to_string())?;
        chain.reach += norm(&tip.translation);
        Ok(chain)
    }

    /// The same chain with its joints following `coupling`'s coordinates
    /// (a coupling of as many joints as the chain has).
    pub fn with_coupling(mut self, coupling: Coupling) -> Result<Self, SpatialError> {
        if coupling.joints() != self.n {
            return Err(SpatialError::CouplingJoints {
                coupling: coupling.joints(),
                joints: self.n,
            });
        }
        self.coupling = coupling;
        Ok(self)
    }

    /// The same chain with another task space.
    pub fn with_task(mut self, task: TaskSpace) -> Self {
        self.task = task;
        self
    }

    /// For a tool-axis task, the same chain with the axis held where it
    /// points at posture `q` (a₀ = R(q)·â); other tasks, and a posture
    /// that is not finite, leave the chain as it is.
    pub fn holding_axis_at(self, q: &[f64]) -> Self {
        match self.task {
            TaskSpace::Axis(t) => {
                let a0 = vec3::mul_mv(&self.rotation(q), &t.axis());
                match t.held_at(a0) {
                    Some(held) => self.with_task(TaskSpace::Axis(held)),
                    None => self,
                }
            }
            _ => self,
        }
    }
}

impl<const N: usize, const M: usize> Spatial<N, M> {
    /// The twin with n = `N2` and m = `M2` known at compile time, when they
    /// are this chain's and every joint is its own coordinate.
    pub fn fixed<const N2: usize, const M2: usize>(&self) -> Option<Spatial<N2, M2>> {
        let plain = self.coupling.is_identity();
        (plain && N2 == self.dof() && M2 == self.task_dim()).then_some(Spatial {
            n: self.n,
            kind: self.kind,
            place: self.place,
            axis: self.axis,
            code: self.code,
            rot_code: self.rot_code,
            tip: self.tip,
            task: self.task,
            reach: self.reach,
            coupling: self.coupling,
        })
    }

    /// n, the coordinates (the joints unless some follow others).
    #[inline(always)]
    pub fn dof(&self) -> usize {
        if N == 0 { self.coupling.dof() } else { N }
    }

    /// The joints (the bodies of the dynamics).
    #[inline(always)]
    pub fn joints(&self) -> usize {
        if N == 0 { self.n } else { N }
    }

    /// How the joints follow the coordinates.
    pub fn coupling(&self) -> &Coupling {
        &self.coupling
    }

    /// Whether some joint is not its own coordinate (never for a twin).
    #[inline(always)]
    fn coupled(&self) -> bool {
        N == 0 && !self.coupling.is_identity()
    }

    /// m: 6 for a pose task, 3 for a position task, 5 for a tool-axis task.
    #[inline(always)]
    pub fn task_dim(&self) -> usize {
        if M == 0 { self.task.dim() } else { M }
    }

    /// The task space.
    pub fn task_space(&self) -> TaskSpace {
        self.task
    }

    /// A length scale: the sum of the lengths of the joint and tip offsets.
    pub fn reach(&self) -> f64 {
        self.reach
    }

    /// The joint kinds.
    pub fn kinds(&self) -> &[JointKind] {
        &self.kind[..self.joints()]
    }

    /// The joint placements (q = 0).
    pub fn placements(&self) -> &[Placement] {
        &self.place[..self.joints()]
    }

    /// The joint axes, each in its joint frame.
    pub fn axes(&self) -> &[V3<f64>] {
        &self.axis[..self.joints()]
    }

    /// The tip placement in the last body's frame.
    pub fn tip_placement(&self) -> &Placement {
        &self.tip
    }

    /// Axes and body frames in the base frame (no allocation), one per
    /// joint, at coordinates q.
    #[inline(always)]
    pub fn frames_in<T: Real>(&self, q: &[T]) -> Frames<T> {
        let mut f = Frames::empty(self.joints());
        let joints;
        let q = if self.coupled() {
            joints = self.coupling.positions_in(q);
            &joints[..self.n]
        } else {
            q
        };
        self.walk(q, &mut f);
        f
    }

    /// The forward pass: hands joint j's kind, axis, origin and body
    /// rotation in the base frame to `visit`, from the base outwards;
    /// returns the last body's (R, o).
    #[inline(always)]
    fn walk<T: Real>(&self, q: &[T], visit: &mut impl Visit<T>) -> (M3<T>, V3<T>) {
        let mut r_prev: M3<T> = vec3::identity();
        let mut p_prev: V3<T> = vec3::zero();
        // every joint's sine and cosine in one lane-wise pass (those of
        // prismatic joints and of the padding are not used)
        let mut qa = [T::zero(); MAX_DOF];
        qa[..self.joints()].copy_from_slice(&q[..self.joints()]);
        let (sn, cs) = T::sin_cos_each(&qa);
        for j in 0..self.joints() {
            let pl = &self.place[j];
            let r0 = mul_placement(&r_prev, &pl.rotation, self.rot_code[j]);
            let p0 = vec3::add(&p_prev, &mul_offset(&r_prev, &pl.translation));
            let a = match self.code[j] {
                AxisCode::Aligned(k, s) => {
                    let s = T::from_f64(s);
                    match k {
                        0 => [s * r0[0][0], s * r0[1][0], s * r0[2][0]],
                        1 => [s * r0[0][1], s * r0[1][1], s * r0[2][1]],
                        _ => [s * r0[0][2], s * r0[1][2], s * r0[2][2]],
                    }
                }
                AxisCode::General => vec3::mul_mv_c(&r0, &self.axis[j]),
            };
            let (r, p) = match self.kind[j] {
                JointKind::Revolute => (self.rotate(j, &r0, &a, sn[j], cs[j]), p0),
                JointKind::Prismatic => (r0, vec3::add(&p0, &vec3::scale(q[j], &a))),
            };
            visit.joint(j, self.kind[j], &a, &p, &r);
            r_prev = r;
            p_prev = p;
        }
        (r_prev, p_prev)
    }

    /// R0 · Rot(u, q), with a = R0 u the axis in the base frame, from
    /// (s, c) = (sin q, cos q).
    #[inline(always)]
    fn rotate<T: Real>(&self, j: usize, r0: &M3<T>, a: &V3<T>, s: T, c: T) -> M3<T> {
        match self.code[j] {
            AxisCode::Aligned(k, sign) => {
                // about ±e_k: columns (i, l) with (i, l, k) cyclic mix; the
                // indices are constants in each arm, so R stays in registers
                let s = T::from_f64(sign) * s;
                match k {
                    0 => mix_columns::<T, 1, 2>(r0, c, s),
                    1 => mix_columns::<T, 2, 0>(r0, c, s),
                    _ => mix_columns::<T, 0, 1>(r0, c, s),
                }
            }
            AxisCode::General => {
                // R0 (c I + s [u]× + (1 − c) u uᵀ) = c R0 + s [a]× R0 + (1 − c) a uᵀ
                let u = &self.axis[j];
                let omc = T::from_f64(1.0) - c;
                let mut r = [[T::zero(); 3]; 3];
                for col in 0..3 {
                    let rc = [r0[0][col], r0[1][col], r0[2][col]];
                    let x = vec3::cross(a, &rc);
                    let w = omc * T::from_f64(u[col]);
                    for row in 0..3 {
                        r[row][col] = c * rc[row] + s * x[row] + w * a[row];
                    }
                }
                r
            }
        }
    }

    /// x, R, J and J̇q̇ of the tip (see [`Tip`]); Position tasks fill only
    /// the first 3 rows of J and J̇q̇. One forward pass that keeps no frames.
    #[inline(always)]
    pub fn tip_in<T: Real>(&self, q: &[T], qd: &[T]) -> Tip<T> {
        let (qj, qdj);
        let (q, qd) = if self.coupled() {
            qj = self.coupling.positions_in(q);
            qdj = self.coupling.rates_in(qd);
            (&qj[..self.n], &qdj[..self.n])
        } else {
            (q, qd)
        };
        let mut g = Gather::new(self.joints(), self.task.gathered(self.task_dim()), qd);
        let last = self.walk(q, &mut g);
        let joints = (&g.kind[..], &g.axis[..], &g.origin[..]);
        self.task_rows(g.rates.finish((&last.0, &last.1), &self.tip, joints))
    }

    /// The gathered rates as the task's rows, J's columns the coordinates'.
    #[inline(always)]
    fn task_rows<T: Real>(&self, mut tip: Tip<T>) -> Tip<T> {
        if self.coupled() {
            tip.jacobian = self.coupling.fold_columns(&tip.jacobian);
        }
        match &self.task {
            TaskSpace::Axis(t) => t.rows(tip),
            _ => tip,
        }
    }

    /// [`SpatialChain::tip_in`] from frames already computed (shared with the
    /// dynamics): the same accumulator, the same bits.
    #[inline(always)]
    pub fn tip_of<T: Real>(&self, f: &Frames<T>, qd: &[T]) -> Tip<T> {
        let n = self.joints();
        let qdj;
        let qd = if self.coupled() {
            qdj = self.coupling.rates_in(qd);
            &qdj[..n]
        } else {
            qd
        };
        let mut t = TipRates::new(n, self.task.gathered(self.task_dim()));
        for j in 0..n {
            t.push(f.kind[j], &f.axis[j], &f.origin[j], qd[j]);
        }
        let joints = (&f.kind[..], &f.axis[..], &f.origin[..]);
        self.task_rows(t.finish((&f.rot[n - 1], &f.origin[n - 1]), &self.tip, joints))
    }

    /// Frames in f64.
    pub fn frames(&self, q: &[f64]) -> Frames {
        self.frames_in(q)
    }

    /// Tip kinematics in f64.
    pub fn tip(&self, q: &[f64], qd: &[f64]) -> Tip<f64> {
        self.tip_in(q, qd)
    }

    /// The tip position.
    pub fn position(&self, q: &[f64]) -> V3<f64> {
        let zero = [0.0; MAX_DOF];
        self.tip(q, &zero[..self.dof()]).position
    }

    /// The tip rotation (tip → base).
    pub fn rotation(&self, q: &[f64]) -> M3<f64> {
        let zero = [0.0; MAX_DOF];
        self.tip(q, &zero[..self.dof()]).rotation
    }

    /// The tip Jacobian (m×n).
    pub fn jacobian(&self, q: &[f64]) -> Jacobian {
        let zero = [0.0; MAX_DOF];
        self.tip(q, &zero[..self.dof()]).jacobian
    }

    /// J̇q̇ of the tip (length m).
    pub fn jdot_qdot(&self, q: &[f64], qd: &[f64]) -> TaskVector {
        self.tip(q, qd).jdot_qd
    }

    /// The orientation error log(R_target R(q)ᵀ), base frame: the rotation
    /// vector that turns the tip's orientation into the target's.
    pub fn orientation_error(&self, target: &M3<f64>, q: &[f64]) -> V3<f64> {
        let r = self.rotation(q);
        log_so3(&vec3::mul_mm(target, &vec3::transpose(&r)))
    }

    /// The task error of a target pose: (p_target − p(q), log(R_target R(q)ᵀ))
    /// for a pose task, the first 3 entries for a position task; for a
    /// tool-axis task the position's, then minus the axis's deviation from
    /// its held direction ([`ToolAxis::deviation`]; `r_target` unused).
    pub fn task_error(&self, p_target: &V3<f64>, r_target: &M3<f64>, q: &[f64]) -> TaskVector {
        let Tip {
            position: p,
            rotation: r,
            ..
        } = self.tip(q, &[0.0; MAX_DOF][..self.dof()]);
        let mut e = [0.0; MAX_TASK];
        for k in 0..3 {
            e[k] = p_target[k] - p[k];
        }
        match &self.task {
            TaskSpace::Pose => {
                let w = log_so3(&vec3::mul_mm(r_target, &vec3::transpose(&r)));
                e[3..6].copy_from_slice(&w);
            }
            TaskSpace::Axis(t) => {
                let d = t.deviation(&r);
                e[3] = -d[0];
                e[4] = -d[1];
            }
            TaskSpace::Position => {}
        }
        e
    }
}
