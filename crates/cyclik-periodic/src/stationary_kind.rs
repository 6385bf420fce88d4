//! What kind of stationary point of r* along the self-motion set a fully
//! periodic solution is, with the curvatures that say so (`stationary.rs`
//! finds them).

/// What kind of stationary point of r* along the self-motion set a fully
/// periodic solution is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum StationaryKind {
    /// every curvature positive beyond what the step resolves, or too small
    /// to resolve along a direction where r* neither falls nor is
    /// lower at the probes [`FLAT_PROBES`](crate::FLAT_PROBES)
    /// ([`Stationary::constant`] counts those where it stays the same)
    Minimum,
    /// every curvature negative beyond what the step resolves
    Maximum,
    /// some curvature negative beyond what the step resolves, not all: r*
    /// falls along some directions (redundancy above 1)
    Saddle,
    /// no curvature negative, and some too small to resolve, with r* lower
    /// at a probe along one of them ([`FLAT_PROBES`](crate::FLAT_PROBES)):
    /// the descent walks that way
    Flat,
}

impl StationaryKind {
    /// "minimum", "maximum", "saddle" or "flat".
    pub fn name(self) -> &'static str {
        match self {
            StationaryKind::Minimum => "minimum",
            StationaryKind::Maximum => "maximum",
            StationaryKind::Saddle => "saddle",
            StationaryKind::Flat => "flat",
        }
    }
}

/// The second-order condition at a fully periodic solution.
#[derive(Clone, Debug, PartialEq)]
pub struct Stationary {
    /// what kind of stationary point of r* it is
    pub kind: StationaryKind,
    /// the eigenvalues of the Hessian of r* along the self-motion set,
    /// ascending, per rad² (coordinates β along the orthonormal null-space
    /// basis at the periodic start posture)
    pub curvature: Vec<f64>,
    /// the difference step δ in β (rad), [`difference_step`](crate::difference_step)
    pub step: f64,
    /// how many of the eigendirections too flat to resolve leave r*
    /// unchanged at the probes [`FLAT_PROBES`](crate::FLAT_PROBES) on both
    /// sides (a symmetry: a joint that moves neither the task nor the cost):
    /// the solution is one of a family of equal optima along them
    pub constant: usize,
}
