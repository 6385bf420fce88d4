//! Rigid-body dynamics of a spatial serial chain, from the body inertias.
//!
//! Each body (the body moved by joint i) has a mass, a centre of mass and a
//! rotational inertia about it, both in the body frame. Given the chain's
//! posture as a [`Frames`] (axes, origins and rotations in the base frame),
//! everything here works in the base frame ("world-frame" formulations):
//!
//! - M(q) by the composite-rigid-body algorithm: the composite of bodies
//!   j … n−1 is kept as mass, first moment h = Σ mᵢcᵢ and rotational inertia
//!   about the base origin, so that adding a body is an addition and
//!   M_ij = S_iᵀ (I_jᶜ S_j) for i ≤ j needs no frame transforms;
//! - C(q, q̇)q̇ by recursive Newton–Euler at q̈ = 0 without gravity: angular
//!   velocities and classical accelerations outwards, forces and moments
//!   (about the base origin) inwards;
//! - g(q) = ∂U/∂q for U = −Σ mᵢ g·cᵢ (Pinocchio's computeGeneralizedGravity),
//!   from the composite masses and first moments.
//!
//! All of it is generic over [`Real`] (dual numbers give exact directional
//! derivatives) and allocation-free. When joints follow coordinates
//! ([`RigidBodies::with_coupling`], URDF's `<mimic>`), the frames are still
//! one per joint and body, q̇ and every result are the coordinates': M is
//! GᵀM_jG, C q̇ and g are Gᵀ of the joints' ([`Coupling`]).

use cyclik_kinematics::vec3::{self, M3, V3};
use cyclik_kinematics::{Coupling, Frames, JointKind, MAX_DOF, Real, Vector};
use thiserror::Error;

/// Relative tolerance of the symmetry and semidefiniteness checks of an
/// inertia matrix, against its largest entry.
pub const INERTIA_TOL: f64 = 1e-12;

/// Errors of [`RigidBodies::new`]. Bodies are named 1-based.
#[derive(Error, Debug, Clone, PartialEq)]
pub enum RigidBodyError {
    /// A coupling ([`RigidBodies::with_coupling`]) of another number of joints.
    #[error("the coupling maps {coupling} joints, there are {bodies} bodies")]
    CouplingJoints {
        /// the coupling's joints
        coupling: usize,
        /// the bodies (one per joint)
        bodies: usize,
    },
    /// One body per joint, 1 to [`MAX_DOF`] of them.
    #[error("{bodies} bodies given, 1 to {max} are supported")]
    BodyCount {
        /// bodies given
        bodies: usize,
        /// [`MAX_DOF`]
        max: usize,
    },
    /// A mass is negative or not finite.
    #[error("body {body} has mass {value}, it must be finite and ≥ 0")]
    BadMass {
        /// 1-based body
        body: usize,
        /// the mass given
        value: f64,
    },
    /// A centre of mass or an inertia entry is not finite.
    #[error("body {body} has a non-finite {what}")]
    NonFinite {
        /// 1-based body
        body: usize,
        /// "centre of mass" or "inertia"
        what: &'static str,
    },
    /// The inertia matrix is not symmetric.
    #[error("body {body} has a non-symmetric inertia {inertia:?}")]
    NotSymmetric {
        /// 1-based body
        body: usize,
        /// the matrix given, by rows
        inertia: M3<f64>,
    },
    /// The inertia matrix has a negative eigenvalue.
    #[error(
        "body {body} has an inertia {inertia:?} that is not positive semidefinite (a principal minor is {minor:e})"
    )]
    NotPositiveSemidefinite {
        /// 1-based body
        body: usize,
        /// the matrix given, by rows
        inertia: M3<f64>,
        /// the most negative principal minor
        minor: f64,
    },
}

/// One body's inertial parameters, in its body frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodySpec {
    /// mass ≥ 0
    pub mass: f64,
    /// centre of mass, body frame
    pub com: V3<f64>,
    /// rotational inertia about the centre of mass, body frame axes
    pub inertia: M3<f64>,
}

impl BodySpec {
    /// A point mass at a point of the body frame.
    pub fn point(mass: f64, at: V3<f64>) -> Self {
        Self {
            mass,
            com: at,
            inertia: [[0.0; 3]; 3],
        }
    }
}

/// The inertial parameters of the n bodies of a serial chain. Every method
/// taking a [`Frames`] expects one with as many joints as there are bodies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBodies {
    n: usize,
    body: [BodySpec; MAX_DOF],
    rotational: [bool; MAX_DOF],
    coupling: Coupling,
}

/// Per-body quantities in the base frame at one posture.
struct World<T> {
    /// centres of mass
    c: [V3<T>; MAX_DOF],
    /// rotational inertias about the centres of mass
    ic: [M3<T>; MAX_DOF],
    /// motion subspaces S = (angular, linear at the base origin): (a, o × a)
    /// for a revolute joint, (0, a) for a prismatic one
    s_ang: [V3<T>; MAX_DOF],
    s_lin: [V3<T>; MAX_DOF],
}

impl RigidBodies {
    /// Checked bodies: masses finite and ≥ 0, finite centres of mass,
    /// symmetric positive semidefinite inertias (to [`INERTIA_TOL`]).
    pub fn new(bodies: &[BodySpec]) -> Result<Self, RigidBodyError> {
        if bodies.is_empty() || bodies.len() > MAX_DOF {
            return Err(RigidBodyError::BodyCount {
                bodies: bodies.len(),
                max: MAX_DOF,
            });
        }
        let mut out = RigidBodies {
            n: bodies.len(),
            body: [BodySpec::point(0.0, [0.0; 3]); MAX_DOF],
            rotational: [false; MAX_DOF],
            coupling: Coupling::identity(bodies.len()),
        };
        for (i, b) in bodies.iter().enumerate() {
            check_body(i + 1, b)?;
            // symmetrise exactly: the check allowed round-off
            let mut s = b.inertia;
            for r in 0..3 {
                for c in 0..r {
                    let v = 0.5 * (s[r][c] + s[c][r]);
                    s[r][c] = v;
                    s[c][r] = v;
                }
            }
            out.body[i] = BodySpec { inertia: s, ..*b };
            out.rotational[i] = s.iter().flatten().any(|&v| v != 0.0);
        }
        Ok(out)
    }

    /// Point masses at the body origins.
    pub fn point_masses(masses: &[f64]) -> Result<Self, RigidBodyError> {
        let specs: Vec<BodySpec> = masses
            .iter()
            .map(|&m| BodySpec::point(m, [0.0; 3]))
            .collect();
        Self::new(&specs)
    }

    /// Point masses at given points of the body frames (for the planar arm:
    /// (lᵢ, 0, 0), the link ends).
    pub fn point_masses_at(masses: &[f64], at: &[V3<f64>]) -> Result<Self, RigidBodyError> {
        if masses.len() != at.len() {
            return Err(RigidBodyError::BodyCount {
                bodies: masses.len().min(at.len()),
                max: MAX_DOF,
            });
        }
        let specs: Vec<BodySpec> = masses
            .iter()
            .zip(at)
            .map(|(&m, &p)| BodySpec::point(m, p))
            .collect();
        Self::new(&specs)
    }

    /// Number of bodies n (one per joint).
    pub fn len(&self) -> usize {
        self.n
    }

    /// The same bodies on a chain whose joints follow `coupling`'s
    /// coordinates (as many joints as bodies).
    pub fn with_coupling(mut self, coupling: Coupling) -> Result<Self, RigidBodyError> {
        if coupling.joints() != self.n {
            return Err(RigidBodyError::CouplingJoints {
                coupling: coupling.joints(),
                bodies: self.n,
            });
        }
        self.coupling = coupling;
        Ok(self)
    }

    /// How the joints follow the coordinates.
    pub fn coupling(&self) -> &Coupling {
        &self.coupling
    }

    /// The coordinates: the length of q̇ and the size of M.
    pub fn dof(&self) -> usize {
        self.coupling.dof()
    }

    /// Always false: there is at least one body.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The bodies.
    pub fn bodies(&self) -> &[BodySpec] {
        &self.body[..self.n]
    }

    /// Total mass.
    pub fn total_mass(&self) -> f64 {
        self.bodies().iter().map(|b| b.mass).sum()
    }

    #[inline(always)]
    fn world<T: Real>(&self, f: &Frames<T>) -> World<T> {
        debug_assert_eq!(f.joints, self.n, "one body per joint of the frames");
        let mut w = World {
            c: [vec3::zero(); MAX_DOF],
            ic: [[[T::zero(); 3]; 3]; MAX_DOF],
            s_ang: [vec3::zero(); MAX_DOF],
            s_lin: [vec3::zero(); MAX_DOF],
        };
        for i in 0..self.n {
            let a = &f.axis[i];
            match f.kind[i] {
                JointKind::Revolute => {
                    w.s_ang[i] = *a;
                    w.s_lin[i] = vec3::cross(&f.origin[i], a);
                }
                JointKind::Prismatic => w.s_lin[i] = *a,
            }
            let b = &self.body[i];
            w.c[i] = vec3::add(&f.origin[i], &vec3::mul_mv_c(&f.rot[i], &b.com));
            if self.rotational[i] {
                w.ic[i] = vec3::rotate_sym(&f.rot[i], &b.inertia);
            }
        }
        w
    }

    /// M(q) by the composite-rigid-body algorithm (n×n block of the array).
    #[inline(always)]
    pub fn mass_matrix_in<T: Real>(&self, f: &Frames<T>) -> [[T; MAX_DOF]; MAX_DOF] {
        let w = self.world(f);
        self.square(self.crba(&w))
    }

    /// M over the joints as over the coordinates.
    #[inline(always)]
    fn square<T: Real>(&self, m: [[T; MAX_DOF]; MAX_DOF]) -> [[T; MAX_DOF]; MAX_DOF] {
        if self.coupling.is_identity() {
            m
        } else {
            self.coupling.fold_square(&m)
        }
    }

    /// A generalised force on the joints as one on the coordinates.
    #[inline(always)]
    fn force<T: Real>(&self, v: [T; MAX_DOF]) -> [T; MAX_DOF] {
        if self.coupling.is_identity() {
            v
        } else {
            self.coupling.fold_vector(&v)
        }
    }

    #[inline(always)]
    fn crba<T: Real>(&self, w: &World<T>) -> [[T; MAX_DOF]; MAX_DOF] {
        let n = self.n;
        let mut out = [[T::zero(); MAX_DOF]; MAX_DOF];
        // composite of bodies j..n−1: mass, first moment, inertia about the base origin
        let mut mc = T::zero();
        let mut hc: V3<T> = vec3::zero();
        let mut ic: M3<T> = [[T::zero(); 3]; 3];
        for j in (0..n).rev() {
            let m = T::from_f64(self.body[j].mass);
            let c = &w.c[j];
            let h = vec3::scale(m, c);
            // Ic + m (|c|² I − c cᵀ) = Ic + |c|²·m I − h cᵀ
            let mc2 = vec3::dot(&h, c);
            for r in 0..3 {
                for k in 0..3 {
                    ic[r][k] += w.ic[j][r][k] - h[r] * c[k];
                }
                ic[r][r] += mc2;
            }
            mc += m;
            hc = vec3::add(&hc, &h);
            // (n_j, f_j) = I_jᶜ S_j: angular momentum about the origin, linear momentum
            let (ang, lin) = (&w.s_ang[j], &w.s_lin[j]);
            let nj = vec3::add(&vec3::mul_mv(&ic, ang), &vec3::cross(&hc, lin));
            let fj = vec3::sub(&vec3::scale(mc, lin), &vec3::cross(&hc, ang));
            for i in 0..=j {
                let v = vec3::dot(&w.s_ang[i], &nj) + vec3::dot(&w.s_lin[i], &fj);
                out[i][j] = v;
                out[j][i] = v;
            }
        }
        out
    }

    /// C(q, q̇)q̇ by recursive Newton–Euler at q̈ = 0, without gravity.
    #[inline(always)]
    pub fn bias_in<T: Real>(&self, f: &Frames<T>, qd: &[T]) -> [T; MAX_DOF] {
        let w = self.world(f);
        // the joint rates (nothing copied when every joint is a coordinate)
        let qdj;
        let qd = if self.coupling.is_identity() {
            qd
        } else {
            qdj = self.coupling.rates_in(qd);
            &qdj[..self.n]
        };
        self.force(self.rnea(f, &w, qd))
    }

    #[inline(always)]
    fn rnea<T: Real>(&self, f: &Frames<T>, w: &World<T>, qd: &[T]) -> [T; MAX_DOF] {
        let n = self.n;
        // outwards: angular velocity, angular acceleration, classical acceleration of the origin
        let (mut om, mut al, mut acc): (V3<T>, V3<T>, V3<T>) =
            (vec3::zero(), vec3::zero(), vec3::zero());
        let mut o_prev: V3<T> = vec3::zero();
        let mut force = [vec3::zero::<T>(); MAX_DOF];
        let mut moment = [vec3::zero::<T>(); MAX_DOF];
        for i in 0..n {
            let (a, o) = (&f.axis[i], &f.origin[i]);
            let d = vec3::sub(o, &o_prev);
            let wd = vec3::cross(&om, &d);
            let mut da = vec3::add(&vec3::cross(&al, &d), &vec3::cross(&om, &wd));
            let aq = vec3::scale(qd[i], a);
            match f.kind[i] {
                JointKind::Revolute => {
                    al = vec3::add(&al, &vec3::cross(&om, &aq));
                    om = vec3::add(&om, &aq);
                }
                JointKind::Prismatic => {
                    let cor = vec3::cross(&om, &aq);
                    da = vec3::add(&da, &vec3::add(&cor, &cor));
                }
            }
            acc = vec3::add(&acc, &da);
            o_prev = *o;
            // Newton–Euler at the centre of mass
            let m = T::from_f64(self.body[i].mass);
            let r = vec3::sub(&w.c[i], o);
            let wr = vec3::cross(&om, &r);
            let ac = vec3::add(
                &acc,
                &vec3::add(&vec3::cross(&al, &r), &vec3::cross(&om, &wr)),
            );
            let fi = vec3::scale(m, &ac);
            let mut ni = vec3::cross(&w.c[i], &fi);
            if self.rotational[i] {
                let iw = vec3::mul_mv(&w.ic[i], &om);
                let ia = vec3::mul_mv(&w.ic[i], &al);
                ni = vec3::add(&ni, &vec3::add(&ia, &vec3::cross(&om, &iw)));
            }
            force[i] = fi;
            moment[i] = ni;
        }
        // inwards: composite force and moment about the base origin
        let mut out = [T::zero(); MAX_DOF];
        let (mut fc, mut nc): (V3<T>, V3<T>) = (vec3::zero(), vec3::zero());
        for i in (0..n).rev() {
            fc = vec3::add(&fc, &force[i]);
            nc = vec3::add(&nc, &moment[i]);
            out[i] = match f.kind[i] {
                JointKind::Revolute => {
                    vec3::dot(&f.axis[i], &vec3::sub(&nc, &vec3::cross(&f.origin[i], &fc)))
                }
                JointKind::Prismatic => vec3::dot(&f.axis[i], &fc),
            };
        }
        out
    }

    /// M(q) and C(q, q̇)q̇ together, sharing the base-frame inertias.
    #[inline(always)]
    pub fn mass_and_bias_in<T: Real>(
        &self,
        f: &Frames<T>,
        qd: &[T],
    ) -> ([[T; MAX_DOF]; MAX_DOF], [T; MAX_DOF]) {
        let w = self.world(f);
        // the joint rates (nothing copied when every joint is a coordinate)
        let qdj;
        let qd = if self.coupling.is_identity() {
            qd
        } else {
            qdj = self.coupling.rates_in(qd);
            &qdj[..self.n]
        };
        (self.square(self.crba(&w)), self.force(self.rnea(f, &w, qd)))
    }

    /// The generalized gravity g(q) = ∂U/∂q, U = −Σ mᵢ g·cᵢ, for the
    /// gravitational acceleration `g` in the base frame ((0, 0, −9.81) for cyclik inspect, docs/SPATIAL.md).
    pub fn gravity_in<T: Real>(&self, f: &Frames<T>, g: [f64; 3]) -> [T; MAX_DOF] {
        debug_assert_eq!(f.joints, self.n, "one body per joint of the frames");
        let g = vec3::lift::<T>(&g);
        let mut out = [T::zero(); MAX_DOF];
        let (mut mc, mut hc) = (T::zero(), vec3::zero::<T>());
        for i in (0..self.n).rev() {
            let m = T::from_f64(self.body[i].mass);
            let c = vec3::add(&f.origin[i], &vec3::mul_mv_c(&f.rot[i], &self.body[i].com));
            mc += m;
            hc = vec3::add(&hc, &vec3::scale(m, &c));
            // the weight −mg acts on the composite; its moment about the joint axis
            out[i] = match f.kind[i] {
                JointKind::Revolute => {
                    let arm = vec3::sub(&hc, &vec3::scale(mc, &f.origin[i]));
                    -vec3::dot(&f.axis[i], &vec3::cross(&arm, &g))
                }
                JointKind::Prismatic => -mc * vec3::dot(&f.axis[i], &g),
            };
        }
        self.force(out)
    }

    /// [`RigidBodies::gravity_in`] in f64.
    pub fn gravity(&self, f: &Frames, g: [f64; 3]) -> Vector {
        self.gravity_in(f, g)
    }

    /// U = −Σ mᵢ g·cᵢ.
    pub fn potential_energy(&self, f: &Frames, g: [f64; 3]) -> f64 {
        let w = self.world(f);
        -(0..self.n)
            .map(|i| self.body[i].mass * vec3::dot(&w.c[i], &g))
            .sum::<f64>()
    }

    /// ½q̇ᵀMq̇ = Σ (½ mᵢ‖ċᵢ‖² + ½ ωᵢ·Iᵢωᵢ), from the body velocities.
    pub fn kinetic_energy_in<T: Real>(&self, f: &Frames<T>, qd: &[T]) -> T {
        let w = self.world(f);
        // the joint rates (nothing copied when every joint is a coordinate)
        let qdj;
        let qd = if self.coupling.is_identity() {
            qd
        } else {
            qdj = self.coupling.rates_in(qd);
            &qdj[..self.n]
        };
        let (mut om, mut v): (V3<T>, V3<T>) = (vec3::zero(), vec3::zero());
        let mut o_prev: V3<T> = vec3::zero();
        let half = T::from_f64(0.5);
        let mut e = T::zero();
        for i in 0..self.n {
            let (a, o) = (&f.axis[i], &f.origin[i]);
            v = vec3::add(&v, &vec3::cross(&om, &vec3::sub(o, &o_prev)));
            let aq = vec3::scale(qd[i], a);
            match f.kind[i] {
                JointKind::Revolute => om = vec3::add(&om, &aq),
                JointKind::Prismatic => v = vec3::add(&v, &aq),
            }
            o_prev = *o;
            let vc = vec3::add(&v, &vec3::cross(&om, &vec3::sub(&w.c[i], o)));
            let m = T::from_f64(self.body[i].mass);
            e += half * m * vec3::dot(&vc, &vc);
            if self.rotational[i] {
                e += half * vec3::dot(&om, &vec3::mul_mv(&w.ic[i], &om));
            }
        }
        e
    }

    /// [`RigidBodies::kinetic_energy_in`] in f64.
    pub fn kinetic_energy(&self, f: &Frames, qd: &[f64]) -> f64 {
        self.kinetic_energy_in(f, qd)
    }
}

/// The checks of [`RigidBodies::new`] for one body (1-based `body`).
pub fn check_body(body: usize, b: &BodySpec) -> Result<(), RigidBodyError> {
    if !(b.mass.is_finite() && b.mass >= 0.0) {
        return Err(RigidBodyError::BadMass {
            body,
            value: b.mass,
        });
    }
    if !b.com.iter().all(|v| v.is_finite()) {
        return Err(RigidBodyError::NonFinite {
            body,
            what: "centre of mass",
        });
    }
    check_inertia(&b.inertia).map_err(|e| match e {
        InertiaDefect::NonFinite => RigidBodyError::NonFinite {
            body,
            what: "inertia",
        },
        InertiaDefect::NotSymmetric => RigidBodyError::NotSymmetric {
            body,
            inertia: b.inertia,
        },
        InertiaDefect::Negative(minor) => RigidBodyError::NotPositiveSemidefinite {
            body,
            inertia: b.inertia,
            minor,
        },
    })
}

/// What is wrong with an inertia matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InertiaDefect {
    /// an entry is NaN or infinite
    NonFinite,
    /// |I_rc − I_cr| > [`INERTIA_TOL`] · max |I|
    NotSymmetric,
    /// a principal minor below −[`INERTIA_TOL`] · max|I|^k: a negative eigenvalue
    Negative(f64),
}

/// Symmetric positive semidefinite to [`INERTIA_TOL`] (all principal minors
/// non-negative, which is equivalent for symmetric matrices).
pub fn check_inertia(i: &M3<f64>) -> Result<(), InertiaDefect> {
    if !i.iter().flatten().all(|v| v.is_finite()) {
        return Err(InertiaDefect::NonFinite);
    }
    let s = i.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    for r in 0..3 {
        for c in 0..r {
            if (i[r][c] - i[c][r]).abs() > INERTIA_TOL * s {
                return Err(InertiaDefect::NotSymmetric);
            }
        }
    }
    let minor2 = |a: usize, b: usize| i[a][a] * i[b][b] - i[a][b] * i[b][a];
    let det = i[0][0] * minor2(1, 2) - i[0][1] * (i[1][0] * i[2][2] - i[1][2] * i[2][0])
        + i[0][2] * (i[1][0] * i[2][1] - i[1][1] * i[2][0]);
    let minors = [
        (i[0][0], s),
        (i[1][1], s),
        (i[2][2], s),
        (minor2(0, 1), s * s),
        (minor2(0, 2), s * s),
        (minor2(1, 2), s * s),
        (det, s * s * s),
    ];
    for (v, scale) in minors {
        if v < -INERTIA_TOL * scale {
            return Err(InertiaDefect::Negative(v));
        }
    }
    Ok(())
}
