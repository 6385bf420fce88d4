//! The planar n-link chain of the paper (eq. 25), joint angles relative.

use crate::{
    Chain, ChainVisitor, Jacobian, KinematicsError, LinkFrames, MAX_DOF, MAX_TASK, Real,
    TaskKinematics,
};

/// A planar serial chain of revolute joints with relative angles: link k points
/// along φ_k = q_1 + … + q_k, and the task point is the tip,
/// x = Σ l_k cos φ_k, y = Σ l_k sin φ_k (the paper's eq. 25, with the scan's
/// `l1 s1` in the x row corrected to `l1 c1`).
///
/// `N` = 0 (the [`PlanarChain`] alias) keeps the number of links at run time;
/// `Planar<3>` … `Planar<8>` fix it at compile time, so that every loop of the
/// hot path unrolls. The integrators reach the twin of a 3- or 4-link chain
/// through [`Chain::with_twin`], once per shot; the results are the same.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Planar<const N: usize> {
    n: usize,
    lengths: [f64; MAX_DOF],
    reach: f64,
}

/// A planar chain with the number of links known at run time.
pub type PlanarChain = Planar<0>;

/// Cosines and sines of the absolute link angles, computed once per call.
struct Trig<T> {
    c: [T; MAX_DOF],
    s: [T; MAX_DOF],
}

impl<const N: usize> Planar<N> {
    /// The twin of this chain with its number of links fixed at compile time;
    /// `None` unless it has exactly `M` links.
    pub fn fixed<const M: usize>(&self) -> Option<Planar<M>> {
        (M == self.nl() && M > 0).then_some(Planar {
            n: self.nl(),
            lengths: self.lengths,
            reach: self.reach,
        })
    }

    /// Number of links: the constant N, or the stored count for N = 0.
    #[inline(always)]
    fn nl(&self) -> usize {
        if N == 0 { self.n } else { N }
    }

    /// A chain with the given link lengths (1 to [`MAX_DOF`] finite positive numbers).
    pub fn new(lengths: &[f64]) -> Result<Self, KinematicsError> {
        if N != 0 && lengths.len() != N {
            return Err(KinematicsError::WrongLength {
                what: "link lengths",
                expected: N,
                got: lengths.len(),
            });
        }
        if lengths.is_empty() {
            return Err(KinematicsError::EmptyChain);
        }
        if lengths.len() > MAX_DOF {
            return Err(KinematicsError::TooManyLinks {
                links: lengths.len(),
                max: MAX_DOF,
            });
        }
        let mut l = [0.0; MAX_DOF];
        for (i, &v) in lengths.iter().enumerate() {
            if !(v.is_finite() && v > 0.0) {
                return Err(KinematicsError::BadLength {
                    link: i + 1,
                    value: v,
                });
            }
            l[i] = v;
        }
        Ok(Self {
            n: lengths.len(),
            lengths: l,
            reach: lengths.iter().sum(),
        })
    }

    /// The link lengths.
    pub fn lengths(&self) -> &[f64] {
        &self.lengths[..self.nl()]
    }

    /// The annulus the tip can reach: (inner, outer) radius about the base.
    pub fn workspace(&self) -> (f64, f64) {
        let l = self.lengths();
        let longest = l.iter().cloned().fold(0.0, f64::max);
        ((2.0 * longest - self.reach).max(0.0), self.reach)
    }

    /// Position of link end i (0-based) in the plane.
    pub fn link_end(&self, i: usize, q: &[f64]) -> [f64; 2] {
        let t = self.trig(q);
        let mut p = [0.0; 2];
        for k in 0..=i {
            p[0] += self.lengths[k] * t.c[k];
            p[1] += self.lengths[k] * t.s[k];
        }
        p
    }

    #[inline(always)]
    fn trig<T: Real>(&self, q: &[T]) -> Trig<T> {
        let mut c = [T::zero(); MAX_DOF];
        let mut s = [T::zero(); MAX_DOF];
        let mut phi = T::zero();
        for k in 0..self.nl() {
            phi += q[k];
            let (sk, ck) = phi.sin_cos();
            c[k] = ck;
            s[k] = sk;
        }
        Trig { c, s }
    }

    /// Columns j ≤ i of the Jacobian of link end i, from the trigonometry.
    #[inline(always)]
    fn link_jac_from<T: Real>(&self, t: &Trig<T>, i: usize) -> Jacobian<T> {
        let mut jac = Jacobian::zeros(2, self.nl());
        let (mut ax, mut ay) = (T::zero(), T::zero());
        for j in (0..=i).rev() {
            let l = T::from_f64(self.lengths[j]);
            ax -= l * t.s[j];
            ay += l * t.c[j];
            jac.a[0][j] = ax;
            jac.a[1][j] = ay;
        }
        jac
    }
}

/// Absolute angular rates φ̇_k = q̇_1 + … + q̇_k.
#[inline]
fn rates<T: Real>(n: usize, qd: &[T]) -> [T; MAX_DOF] {
    let mut w = [T::zero(); MAX_DOF];
    let mut acc = T::zero();
    for k in 0..n {
        acc += qd[k];
        w[k] = acc;
    }
    w
}

impl<const N: usize> Chain for Planar<N> {
    const FIXED_DOF: usize = N;
    #[inline(always)]
    fn dof(&self) -> usize {
        self.nl()
    }
    fn task_dim(&self) -> usize {
        2
    }
    fn reach(&self) -> f64 {
        self.reach
    }

    #[inline(always)]
    fn kinematics_in<T: Real>(&self, q: &[T], qd: &[T]) -> TaskKinematics<T> {
        let t = self.trig(q);
        let w = rates(self.nl(), qd);
        let mut x = [T::zero(); MAX_TASK];
        let mut a = [T::zero(); MAX_TASK];
        for k in 0..self.nl() {
            let l = T::from_f64(self.lengths[k]);
            x[0] += l * t.c[k];
            x[1] += l * t.s[k];
            let lw2 = l * w[k] * w[k];
            a[0] -= lw2 * t.c[k];
            a[1] -= lw2 * t.s[k];
        }
        TaskKinematics {
            x,
            jac: self.link_jac_from(&t, self.nl() - 1),
            jdot_qdot: a,
        }
    }

    #[inline(always)]
    fn link_frames_in<T: Real>(&self, q: &[T], qd: &[T]) -> LinkFrames<T> {
        let t = self.trig(q);
        let w = rates(self.nl(), qd);
        let mut f = LinkFrames {
            links: self.nl(),
            dim: 2,
            pos: [[T::zero(); 3]; MAX_DOF],
            jac: [Jacobian::zeros(2, self.nl()); MAX_DOF],
            jdot_qdot: [[T::zero(); MAX_TASK]; MAX_DOF],
        };
        // Column j of Jᵢ is column j of Jᵢ₋₁ plus the contribution of link i.
        let (mut ax, mut ay) = (T::zero(), T::zero());
        let (mut px, mut py) = (T::zero(), T::zero());
        for i in 0..self.nl() {
            let (li, ci, si) = (T::from_f64(self.lengths[i]), t.c[i], t.s[i]);
            let mut jac = if i > 0 {
                f.jac[i - 1]
            } else {
                Jacobian::zeros(2, self.nl())
            };
            let (dx, dy) = (li * si, li * ci);
            for j in 0..=i {
                jac.a[0][j] -= dx;
                jac.a[1][j] += dy;
            }
            f.jac[i] = jac;
            px += li * ci;
            py += li * si;
            f.pos[i][0] = px;
            f.pos[i][1] = py;
            let lw2 = li * w[i] * w[i];
            ax -= lw2 * ci;
            ay -= lw2 * si;
            f.jdot_qdot[i][0] = ax;
            f.jdot_qdot[i][1] = ay;
        }
        f
    }

    /// The tip is the last link end: its x, J and J̇q̇ come from the frames.
    #[inline(always)]
    fn kinematics_and_frames_in<T: Real>(
        &self,
        q: &[T],
        qd: &[T],
    ) -> (TaskKinematics<T>, LinkFrames<T>) {
        let f = self.link_frames_in(q, qd);
        let last = self.nl() - 1;
        let mut x = [T::zero(); MAX_TASK];
        (x[0], x[1]) = (f.pos[last][0], f.pos[last][1]);
        let k = TaskKinematics {
            x,
            jac: f.jac[last].resized(),
            jdot_qdot: f.jdot_qdot[last],
        };
        (k, f)
    }

    /// Column j of Jᵢ is R₉₀(pᵢ − p_{j−1}) (p₋₁ the base), so
    /// G_jk = Σ_{i ≥ max(j,k)} wᵢ (pᵢ − p_{j−1})·(pᵢ − p_{k−1}) and
    /// v_j = Σ_{i ≥ j} wᵢ R₉₀(pᵢ − p_{j−1})·aᵢ with aᵢ = J̇ᵢq̇: sums on the
    /// link-end positions, no Jacobian per point stored; the tip's x, J and
    /// J̇q̇ come from the same positions.
    #[inline(always)]
    fn kinematics_and_point_sums_in<T: Real>(
        &self,
        w: &[f64],
        q: &[T],
        qd: &[T],
        g: &mut crate::Square<T>,
        v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T> {
        let n = self.nl();
        let t = self.trig(q);
        let rates = rates(n, qd);
        // p[i + 1] is link end i, p[0] the base; a[i] = J̇ᵢq̇
        let mut px = [T::zero(); MAX_DOF + 1];
        let mut py = [T::zero(); MAX_DOF + 1];
        let mut ax = [T::zero(); MAX_DOF];
        let mut ay = [T::zero(); MAX_DOF];
        let (mut sx, mut sy) = (T::zero(), T::zero());
        for i in 0..n {
            let l = T::from_f64(self.lengths[i]);
            px[i + 1] = px[i] + l * t.c[i];
            py[i + 1] = py[i] + l * t.s[i];
            let lw2 = l * rates[i] * rates[i];
            sx -= lw2 * t.c[i];
            sy -= lw2 * t.s[i];
            ax[i] = sx;
            ay[i] = sy;
        }
        let mut jac = Jacobian::zeros(2, n);
        for c in 0..n {
            jac.a[0][c] = py[c] - py[n];
            jac.a[1][c] = px[n] - px[c];
        }
        let mut x = [T::zero(); MAX_TASK];
        let mut a = [T::zero(); MAX_TASK];
        (x[0], x[1]) = (px[n], py[n]);
        (a[0], a[1]) = (ax[n - 1], ay[n - 1]);
        for i in 0..n {
            let wi = T::from_f64(w[i]);
            // d_j = pᵢ − p_{j−1} for j ≤ i
            let mut dx = [T::zero(); MAX_DOF];
            let mut dy = [T::zero(); MAX_DOF];
            for j in 0..=i {
                dx[j] = px[i + 1] - px[j];
                dy[j] = py[i + 1] - py[j];
                v[j] += wi * (dx[j] * ay[i] - dy[j] * ax[i]);
                for k in 0..=j {
                    g[j][k] += wi * (dx[j] * dx[k] + dy[j] * dy[k]);
                }
            }
        }
        for j in 0..n {
            for k in 0..j {
                g[k][j] = g[j][k];
            }
        }
        TaskKinematics {
            x,
            jac,
            jdot_qdot: a,
        }
    }

    fn body_frames_in<T: Real>(&self, q: &[T]) -> Option<crate::Frames<T>> {
        Some(self.frames_in(q))
    }

    /// (θ2, θ3) for the paper's 3-link arm.
    fn winding_joints(&self) -> Option<(usize, usize)> {
        (self.nl() == 3).then_some((1, 2))
    }

    /// Inside the annulus [max(0, 2·longest − reach), reach] about the base,
    /// by a margin of 1e-6·reach (closer to its rims the arm is all but
    /// stretched or folded: singular).
    fn reaches(&self, x: &[f64]) -> Option<bool> {
        let (inner, outer) = self.workspace();
        let margin = 1e-6 * self.reach;
        let r = x[0].hypot(x[1]);
        Some(r <= outer - margin && (inner == 0.0 || r >= inner + margin))
    }

    /// A run-time-sized chain of 3 or 4 links (the paper's arm, and
    /// redundancy 2) hands over its compile-time twin (every loop of the
    /// right-hand side unrolls; a shot takes about half the time); others,
    /// and the fixed twins themselves, go as they are. Each twin is compiled
    /// into every algorithm: 5 to 8 links cost the release build a minute
    /// (docs/PERFORMANCE.md).
    fn with_twin<V: ChainVisitor>(&self, v: V) -> V::Out {
        if N == 0 {
            macro_rules! fixed {
                ($($n:literal),*) => {
                    match self.n {
                        $($n => if let Some(f) = self.fixed::<$n>() { return v.visit(&f) },)*
                        _ => {}
                    }
                };
            }
            fixed!(3, 4);
        }
        v.visit(self)
    }
}

impl<const N: usize> Planar<N> {
    /// The chain embedded in 3-D as a [`crate::Frames`]: every axis is +z,
    /// joint j's origin is the end of link j − 1 (the base for the first),
    /// body i's frame sits at joint i with rotation Rz(q₁ + … + qᵢ). The
    /// point mass of link i is at (lᵢ, 0, 0) in body i's frame.
    pub fn frames_in<T: Real>(&self, q: &[T]) -> crate::Frames<T> {
        let n = self.nl();
        let t = self.trig(q);
        let mut f = crate::Frames::empty(n);
        let (o, l) = (T::zero(), T::from_f64(1.0));
        let (mut x, mut y) = (T::zero(), T::zero());
        for i in 0..n {
            f.axis[i] = [o, o, l];
            f.origin[i] = [x, y, o];
            f.rot[i] = [[t.c[i], -t.s[i], o], [t.s[i], t.c[i], o], [o, o, l]];
            let li = T::from_f64(self.lengths[i]);
            x += li * t.c[i];
            y += li * t.s[i];
        }
        f
    }
}
