//! Joint bounds, the arcs of a motion that rest on them
//! ([`crate::solve_within`]) and the excursions of a motion beyond them.

use crate::PeriodicError;

/// Which limit of a joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// the lower limit
    Lower,
    /// the upper limit
    Upper,
}

impl Side {
    /// "lower" or "upper".
    pub fn name(self) -> &'static str {
        match self {
            Side::Lower => "lower",
            Side::Upper => "upper",
        }
    }
    /// +1 for the upper limit, −1 for the lower: s·(q − bound) > 0 outside.
    pub(crate) fn sign(self) -> f64 {
        match self {
            Side::Lower => -1.0,
            Side::Upper => 1.0,
        }
    }
}

/// The bounds [lower, upper] of each joint (±∞ where a joint has none),
/// checked once.
#[derive(Clone, Debug, PartialEq)]
pub struct JointBounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl JointBounds {
    /// Bounds of equal length with lower < upper (either may be infinite,
    /// none NaN).
    pub fn new(lower: &[f64], upper: &[f64]) -> Result<Self, PeriodicError> {
        if lower.len() != upper.len() {
            return Err(PeriodicError::Mismatch {
                what: "the upper bounds",
                expected: lower.len(),
                got: upper.len(),
            });
        }
        for (&l, &u) in lower.iter().zip(upper) {
            if l.is_nan() || u.is_nan() || !(l < u) {
                return Err(PeriodicError::BadValue {
                    what: "a joint's upper bound minus its lower bound",
                    value: u - l,
                    want: "positive",
                });
            }
        }
        Ok(Self {
            lower: lower.to_vec(),
            upper: upper.to_vec(),
        })
    }
    /// Bounds for a chain of `n` joints: one pair per joint, else
    /// [`PeriodicError::Mismatch`].
    pub(crate) fn check_len(&self, n: usize) -> Result<(), PeriodicError> {
        if self.lower.len() != n {
            return Err(PeriodicError::Mismatch {
                what: "the joint bounds",
                expected: n,
                got: self.lower.len(),
            });
        }
        Ok(())
    }
    /// The lower bounds.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }
    /// The upper bounds.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }
    /// One bound.
    pub fn of(&self, joint: usize, side: Side) -> f64 {
        match side {
            Side::Lower => self.lower[joint],
            Side::Upper => self.upper[joint],
        }
    }
    /// How far `q` lies beyond the bound (negative inside).
    pub(crate) fn excess(&self, joint: usize, side: Side, q: f64) -> f64 {
        side.sign() * (q - self.of(joint, side))
    }
}

/// An arc of the motion on which a joint rests on one of its bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LimitArc {
    /// the joint, 0-based along the chain
    pub joint: usize,
    /// which bound
    pub side: Side,
    /// the time the joint reaches it
    pub enter: f64,
    /// the time it leaves
    pub leave: f64,
}

/// The excursions of the motion beyond the bounds: for each joint and side
/// the maximal runs of samples outside, as (joint, side, first time, last
/// time, peak value).
pub(crate) fn excursions(
    bounds: &JointBounds,
    times: &[f64],
    states: &[Vec<f64>],
    n: usize,
    slack: f64,
) -> Vec<(usize, Side, f64, f64, f64)> {
    let mut out = vec![];
    for j in 0..n.min(bounds.lower().len()) {
        for side in [Side::Lower, Side::Upper] {
            let mut run: Option<(f64, f64, f64)> = None;
            for (&t, y) in times.iter().zip(states) {
                let v = y[j];
                if bounds.excess(j, side, v) > slack {
                    run = Some(match run {
                        None => (t, t, v),
                        Some((a, _, pk)) => {
                            let worse = side.sign() * (v - pk) > 0.0;
                            (a, t, if worse { v } else { pk })
                        }
                    });
                } else if let Some((a, b, pk)) = run.take() {
                    out.push((j, side, a, b, pk));
                }
            }
            if let Some((a, b, pk)) = run {
                out.push((j, side, a, b, pk));
            }
        }
    }
    out
}
