//! Joints that follow others: URDF's `<mimic>`, q_joint = scale · q_i + offset.
//!
//! A chain's coordinates q (its degrees of freedom, what every algorithm
//! integrates) need not be its joints: a joint may follow a coordinate, as a
//! gripper's finger tip follows its finger, or be held at a value, as a joint
//! that mimics one off the chain. With G the constant joints × coordinates
//! matrix (G[j][i] = scale_j when joint j follows coordinate i), the joint
//! values are G q + offset, the joint rates G q̇, and what the chain computes
//! over its joints comes back to the coordinates by the chain rule: J G for a
//! Jacobian, GᵀMG for an inertia matrix, Gᵀτ for a generalised force. J̇q̇
//! needs nothing (G is constant). This is Pinocchio's mimic joint.
//!
//! ```
//! use cyclik_kinematics::{Coupling, Follow};
//! // three joints, two coordinates: joint 3 turns at twice joint 2's rate
//! let c = Coupling::new(2, &[Follow::coordinate(0), Follow::coordinate(1),
//!                            Follow::mimic(1, 2.0, 0.1)]).unwrap();
//! let q = c.positions_in(&[0.5, -0.25]);
//! assert_eq!(&q[..3], &[0.5, -0.25, -0.4]);
//! ```

use crate::{Jacobian, MAX_DOF, Real, Square};
use thiserror::Error;

/// How one joint of a chain moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Follow {
    /// the coordinate it follows (0-based), or none: held at `offset`
    pub coordinate: Option<usize>,
    /// its value per unit of the coordinate
    pub scale: f64,
    /// its value when the coordinate is 0
    pub offset: f64,
}

impl Follow {
    /// The joint is coordinate `i` itself.
    pub fn coordinate(i: usize) -> Self {
        Self::mimic(i, 1.0, 0.0)
    }
    /// The joint is `scale · q_i + offset`.
    pub fn mimic(i: usize, scale: f64, offset: f64) -> Self {
        Self {
            coordinate: Some(i),
            scale,
            offset,
        }
    }
    /// The joint is held at `value`.
    pub fn held(value: f64) -> Self {
        Self {
            coordinate: None,
            scale: 0.0,
            offset: value,
        }
    }
}

/// Why a [`Coupling`] was refused. Joints and coordinates are 1-based.
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum CouplingError {
    /// No joints, or more than [`MAX_DOF`].
    #[error("{joints} joints: a coupling needs 1 to {max}")]
    JointCount {
        /// joints given
        joints: usize,
        /// the most supported
        max: usize,
    },
    /// A joint follows a coordinate the chain does not have.
    #[error("joint {joint} follows coordinate {coordinate}, but there are {dof}")]
    NoSuchCoordinate {
        /// 1-based joint
        joint: usize,
        /// 1-based coordinate
        coordinate: usize,
        /// the chain's coordinates
        dof: usize,
    },
    /// A scale or offset that is not finite, or a zero scale.
    #[error(
        "joint {joint} follows with scale {scale} and offset {offset}: both must be finite and the scale nonzero (a joint that does not move is held)"
    )]
    BadFollow {
        /// 1-based joint
        joint: usize,
        /// the scale
        scale: f64,
        /// the offset
        offset: f64,
    },
    /// A coordinate no joint follows: it would move nothing.
    #[error("no joint follows coordinate {coordinate}")]
    Unused {
        /// 1-based coordinate
        coordinate: usize,
    },
}

/// Marks a held joint in [`Coupling`]'s sources.
const HELD: u8 = u8::MAX;

/// The map from a chain's coordinates to its joints (see the module's
/// essay); the identity for a chain without mimic joints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coupling {
    joints: usize,
    dof: usize,
    identity: bool,
    source: [u8; MAX_DOF],
    scale: [f64; MAX_DOF],
    offset: [f64; MAX_DOF],
}

impl Coupling {
    /// n joints, each its own coordinate.
    pub fn identity(n: usize) -> Self {
        debug_assert!(n <= MAX_DOF);
        Self {
            joints: n,
            dof: n,
            identity: true,
            source: std::array::from_fn(|j| j as u8),
            scale: [1.0; MAX_DOF],
            offset: [0.0; MAX_DOF],
        }
    }

    /// A checked coupling of `follow.len()` joints to `dof` coordinates:
    /// every coordinate followed by some joint, scales finite and nonzero.
    pub fn new(dof: usize, follow: &[Follow]) -> Result<Self, CouplingError> {
        if follow.is_empty() || follow.len() > MAX_DOF {
            return Err(CouplingError::JointCount {
                joints: follow.len(),
                max: MAX_DOF,
            });
        }
        let mut c = Self::identity(follow.len());
        c.dof = dof;
        let mut used = [false; MAX_DOF];
        for (j, f) in follow.iter().enumerate() {
            let finite = f.scale.is_finite() && f.offset.is_finite();
            match f.coordinate {
                Some(i) if i >= dof => {
                    return Err(CouplingError::NoSuchCoordinate {
                        joint: j + 1,
                        coordinate: i + 1,
                        dof,
                    });
                }
                Some(i) if finite && f.scale != 0.0 => {
                    used[i] = true;
                    c.source[j] = i as u8;
                    c.scale[j] = f.scale;
                }
                None if f.offset.is_finite() => {
                    c.source[j] = HELD;
                    c.scale[j] = 0.0;
                }
                _ => {
                    return Err(CouplingError::BadFollow {
                        joint: j + 1,
                        scale: f.scale,
                        offset: f.offset,
                    });
                }
            }
            c.offset[j] = f.offset;
        }
        if let Some(i) = (0..dof).find(|&i| !used[i]) {
            return Err(CouplingError::Unused { coordinate: i + 1 });
        }
        c.identity = dof == c.joints
            && (0..c.joints)
                .all(|j| c.source[j] as usize == j && c.scale[j] == 1.0 && c.offset[j] == 0.0);
        Ok(c)
    }

    /// The number of joints.
    pub fn joints(&self) -> usize {
        self.joints
    }

    /// The number of coordinates (the chain's degrees of freedom).
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Whether every joint is its own coordinate.
    #[inline(always)]
    pub fn is_identity(&self) -> bool {
        self.identity
    }

    /// How joint j (0-based) moves.
    pub fn follow(&self, j: usize) -> Follow {
        match self.source[j] {
            HELD => Follow::held(self.offset[j]),
            i => Follow::mimic(i as usize, self.scale[j], self.offset[j]),
        }
    }

    /// The joint values G q + offset of coordinates `q`. (A call, not
    /// inlined: a chain without mimic joints never makes it, and inlined it
    /// would grow every right-hand side that might.)
    #[inline(never)]
    pub fn positions_in<T: Real>(&self, q: &[T]) -> [T; MAX_DOF] {
        let mut out = [T::zero(); MAX_DOF];
        for j in 0..self.joints {
            out[j] = match self.source[j] {
                HELD => T::from_f64(self.offset[j]),
                i => q[i as usize] * T::from_f64(self.scale[j]) + T::from_f64(self.offset[j]),
            };
        }
        out
    }

    /// The joint rates G q̇ of coordinate rates `qd`.
    #[inline(never)]
    pub fn rates_in<T: Real>(&self, qd: &[T]) -> [T; MAX_DOF] {
        let mut out = [T::zero(); MAX_DOF];
        for j in 0..self.joints {
            if self.source[j] != HELD {
                out[j] = qd[self.source[j] as usize] * T::from_f64(self.scale[j]);
            }
        }
        out
    }

    /// J G: a Jacobian over the joints as one over the coordinates.
    #[inline(never)]
    pub fn fold_columns<T: Real, const R: usize>(&self, jac: &Jacobian<T, R>) -> Jacobian<T, R> {
        let mut out = Jacobian::<T, R>::zeros(jac.rows, self.dof);
        for j in 0..self.joints {
            if self.source[j] == HELD {
                continue;
            }
            let (i, s) = (self.source[j] as usize, T::from_f64(self.scale[j]));
            for r in 0..jac.rows {
                out.a[r][i] += jac.a[r][j] * s;
            }
        }
        out
    }

    /// Gᵀ v: a generalised force on the joints as one on the coordinates.
    #[inline(never)]
    pub fn fold_vector<T: Real>(&self, v: &[T; MAX_DOF]) -> [T; MAX_DOF] {
        let mut out = [T::zero(); MAX_DOF];
        for j in 0..self.joints {
            if self.source[j] != HELD {
                out[self.source[j] as usize] += v[j] * T::from_f64(self.scale[j]);
            }
        }
        out
    }

    /// GᵀMG: an inertia matrix over the joints as one over the coordinates
    /// (symmetric when M is).
    #[inline(never)]
    pub fn fold_square<T: Real>(&self, m: &Square<T>) -> Square<T> {
        let mut out = [[T::zero(); MAX_DOF]; MAX_DOF];
        for a in 0..self.joints {
            if self.source[a] == HELD {
                continue;
            }
            let (ia, sa) = (self.source[a] as usize, T::from_f64(self.scale[a]));
            for b in 0..self.joints {
                if self.source[b] == HELD {
                    continue;
                }
                let (ib, sb) = (self.source[b] as usize, T::from_f64(self.scale[b]));
                out[ia][ib] += sa * m[a][b] * sb;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn three() -> Coupling {
        Coupling::new(
            2,
            &[
                Follow::coordinate(0),
                Follow::mimic(0, -1.5, 0.2),
                Follow::coordinate(1),
            ],
        )
        .unwrap()
    }

    #[test]
    fn the_folds_are_the_chain_rule_of_g() {
        let c = three();
        // G = [[1, 0], [-1.5, 0], [0, 1]]
        let g = [[1.0, 0.0], [-1.5, 0.0], [0.0, 1.0]];
        let qd = [0.3, -0.7];
        let r = c.rates_in(&qd);
        for j in 0..3 {
            assert_eq!(r[j], g[j][0] * qd[0] + g[j][1] * qd[1]);
        }
        let q = c.positions_in(&qd);
        assert_eq!(q[1], -1.5 * 0.3 + 0.2);
        let mut m = [[0.0; MAX_DOF]; MAX_DOF];
        for a in 0..3 {
            for b in 0..3 {
                m[a][b] = 1.0 / (1.0 + a as f64 + b as f64);
            }
        }
        let f = c.fold_square(&m);
        for i in 0..2 {
            for k in 0..2 {
                let mut want = 0.0;
                for a in 0..3 {
                    for b in 0..3 {
                        want += g[a][i] * m[a][b] * g[b][k];
                    }
                }
                assert!((f[i][k] - want).abs() < 1e-15, "{i} {k}");
            }
        }
        let mut j = Jacobian::<f64>::zeros(2, 3);
        j.a[0][..3].copy_from_slice(&[1.0, 2.0, 3.0]);
        j.a[1][..3].copy_from_slice(&[-1.0, 0.5, 4.0]);
        let jg = c.fold_columns(&j);
        assert_eq!((jg.rows, jg.cols), (2, 2));
        assert_eq!(&jg.a[0][..2], &[1.0 - 3.0, 3.0]);
        assert_eq!(&jg.a[1][..2], &[-1.0 - 0.75, 4.0]);
        let v = c.fold_vector(&[1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(&v[..2], &[1.0 - 3.0, 3.0]);
    }

    #[test]
    fn a_held_joint_takes_its_value_and_no_column() {
        let c = Coupling::new(1, &[Follow::held(0.4), Follow::coordinate(0)]).unwrap();
        assert_eq!(&c.positions_in(&[2.0])[..2], &[0.4, 2.0]);
        assert_eq!(&c.rates_in(&[2.0])[..2], &[0.0, 2.0]);
        assert_eq!(c.follow(0), Follow::held(0.4));
        assert!(!c.is_identity());
    }

    #[test]
    fn the_identity_is_recognised_and_bad_couplings_refused() {
        let id = Coupling::new(2, &[Follow::coordinate(0), Follow::coordinate(1)]).unwrap();
        assert!(id.is_identity() && id == Coupling::identity(2));
        assert!(!three().is_identity());
        assert_eq!(
            Coupling::new(1, &[Follow::coordinate(1)]),
            Err(CouplingError::NoSuchCoordinate {
                joint: 1,
                coordinate: 2,
                dof: 1
            })
        );
        assert_eq!(
            Coupling::new(2, &[Follow::coordinate(0), Follow::held(0.0)]),
            Err(CouplingError::Unused { coordinate: 2 })
        );
        assert!(matches!(
            Coupling::new(1, &[Follow::mimic(0, 0.0, 0.0)]),
            Err(CouplingError::BadFollow { joint: 1, .. })
        ));
        assert!(matches!(
            Coupling::new(1, &[Follow::mimic(0, f64::NAN, 0.0)]),
            Err(CouplingError::BadFollow { .. })
        ));
        assert!(matches!(
            Coupling::new(0, &[]),
            Err(CouplingError::JointCount { joints: 0, .. })
        ));
    }
}
