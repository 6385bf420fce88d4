//! The arms a problem file can name, as one type.

use cyclik_kinematics::{
    Chain, ChainVisitor, Frames, LinkFrames, MAX_DOF, PlanarChain, Real, SpatialChain, Square,
    TaskKinematics, TaskVector,
};

/// The arms a problem file or the command line can name: a planar chain
/// (`links`) or a chain read from a URDF (`robot`). A library user passes any
/// [`Chain`] of their own to `Problem::builder` instead. The integrators
/// reach the inner chain through [`Chain::with_twin`] once per shot: no
/// dispatch per step.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
// unboxed on purpose: built once per problem, read on every step
#[allow(clippy::large_enum_variant)]
pub enum AnyChain {
    /// the paper's planar chain
    Planar(PlanarChain),
    /// a serial chain of a URDF
    Spatial(SpatialChain),
}

macro_rules! each {
    ($self:ident, $c:ident => $e:expr) => {
        match $self {
            AnyChain::Planar($c) => $e,
            AnyChain::Spatial($c) => $e,
        }
    };
}

impl Chain for AnyChain {
    fn dof(&self) -> usize {
        each!(self, c => c.dof())
    }
    fn task_dim(&self) -> usize {
        each!(self, c => Chain::task_dim(c))
    }
    fn reach(&self) -> f64 {
        each!(self, c => Chain::reach(c))
    }
    fn kinematics_in<T: Real>(&self, q: &[T], qd: &[T]) -> TaskKinematics<T> {
        each!(self, c => c.kinematics_in(q, qd))
    }
    fn link_frames_in<T: Real>(&self, q: &[T], qd: &[T]) -> LinkFrames<T> {
        each!(self, c => c.link_frames_in(q, qd))
    }
    fn kinematics_and_frames_in<T: Real>(
        &self,
        q: &[T],
        qd: &[T],
    ) -> (TaskKinematics<T>, LinkFrames<T>) {
        each!(self, c => c.kinematics_and_frames_in(q, qd))
    }
    fn kinematics_and_point_sums_in<T: Real>(
        &self,
        w: &[f64],
        q: &[T],
        qd: &[T],
        g: &mut Square<T>,
        v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T> {
        each!(self, c => c.kinematics_and_point_sums_in(w, q, qd, g, v))
    }
    fn body_frames_in<T: Real>(&self, q: &[T]) -> Option<Frames<T>> {
        each!(self, c => c.body_frames_in(q))
    }
    fn kinematics_with_frames_in<T: Real>(
        &self,
        f: &Frames<T>,
        q: &[T],
        qd: &[T],
    ) -> TaskKinematics<T> {
        each!(self, c => c.kinematics_with_frames_in(f, q, qd))
    }
    fn motion_in<T: Real>(&self, q: &[T], qd: &[T]) -> TaskKinematics<T> {
        each!(self, c => c.motion_in(q, qd))
    }
    fn motion_with_frames_in<T: Real>(
        &self,
        f: &Frames<T>,
        q: &[T],
        qd: &[T],
    ) -> TaskKinematics<T> {
        each!(self, c => c.motion_with_frames_in(f, q, qd))
    }
    fn winding_joints(&self) -> Option<(usize, usize)> {
        each!(self, c => c.winding_joints())
    }
    fn residual(&self, target: &[f64], q: &[f64]) -> TaskVector {
        each!(self, c => c.residual(target, q))
    }
    fn reaches(&self, x: &[f64]) -> Option<bool> {
        each!(self, c => c.reaches(x))
    }
    fn with_twin<V: ChainVisitor>(&self, v: V) -> V::Out {
        each!(self, c => c.with_twin(v))
    }
}
