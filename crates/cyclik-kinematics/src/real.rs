//! Scalars the kinematics can be evaluated in: `f64`, and forward-mode dual
//! numbers ([`Dual`]) that carry one directional derivative alongside the value
//! ([`Duals`](crate::Duals) carries several).
//!
//! A chain written once over [`Real`] gets exact directional derivatives of its
//! kinematics for free: evaluate it at q + ε·dq and read the ε part. The
//! variational equations of the Newton search are built that way.

use crate::trig::sin_cos;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real scalar: `f64` or [`Dual`].
pub trait Real:
    Copy
    + std::fmt::Debug
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + Send
    + Sync
    + 'static
{
    /// The constant `v`.
    fn from_f64(v: f64) -> Self;
    /// The value (the real part).
    fn re(self) -> f64;
    /// (sin, cos).
    fn sin_cos(self) -> (Self, Self);
    /// (sin, cos) of every entry, each bit for bit [`Real::sin_cos`]. `f64`
    /// and the dual numbers reduce and evaluate all entries in one lane-wise
    /// pass ([`sin_cos_lanes`](crate::sin_cos_lanes)), which the compiler
    /// vectorises: a chain's joint angles at once.
    #[inline(always)]
    fn sin_cos_each<const N: usize>(x: &[Self; N]) -> ([Self; N], [Self; N]) {
        let (mut s, mut c) = ([Self::zero(); N], [Self::zero(); N]);
        for i in 0..N {
            (s[i], c[i]) = x[i].sin_cos();
        }
        (s, c)
    }
    /// Square root.
    fn sqrt(self) -> Self;
    /// The derivative part (0 for `f64`).
    fn tangent(self) -> f64;
    /// A scalar with value `re` and derivative `eps` (`eps` is dropped by `f64`).
    fn with_tangent(re: f64, eps: f64) -> Self;
    /// The zero.
    #[inline]
    fn zero() -> Self {
        Self::from_f64(0.0)
    }
    /// How many independent values one scalar carries: 1, or K for the SIMD
    /// lanes of [`Lanes`](crate::Lanes), whose tests of regularity must hold
    /// lane by lane.
    const LANES: usize = 1;
    /// The value of lane `l` (< [`Real::LANES`]); the value itself for a
    /// one-lane scalar.
    #[inline]
    fn lane(self, _l: usize) -> f64 {
        self.re()
    }
    /// How many directional derivatives one scalar carries: 0 for `f64` and
    /// lanes, 1 for [`Dual`], D for [`Duals<D>`](crate::Duals).
    const TANGENTS: usize = 0;
    /// Derivative part `d` (0 when `d` ≥ [`Real::TANGENTS`]).
    #[inline]
    fn tangent_at(self, d: usize) -> f64 {
        if d == 0 { self.tangent() } else { 0.0 }
    }
    /// A scalar with value `re` and derivative parts `eps` (those past
    /// [`Real::TANGENTS`] are dropped, missing ones are 0).
    #[inline]
    fn with_tangents(re: f64, eps: &[f64]) -> Self {
        Self::with_tangent(re, eps.first().copied().unwrap_or(0.0))
    }
}

impl Real for f64 {
    #[inline]
    fn from_f64(v: f64) -> Self {
        v
    }
    #[inline]
    fn re(self) -> f64 {
        self
    }
    #[inline(always)]
    fn sin_cos_each<const N: usize>(x: &[Self; N]) -> ([Self; N], [Self; N]) {
        crate::sin_cos_lanes(*x)
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        sin_cos(self)
    }
    #[inline]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline]
    fn tangent(self) -> f64 {
        0.0
    }
    #[inline]
    fn with_tangent(re: f64, _eps: f64) -> Self {
        re
    }
}

/// A dual number a + bε with ε² = 0: `re` is the value, `eps` the derivative
/// along the direction it was seeded with.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Dual {
    /// value
    pub re: f64,
    /// directional derivative
    pub eps: f64,
}

impl Dual {
    /// a + bε.
    #[inline]
    pub const fn new(re: f64, eps: f64) -> Self {
        Self { re, eps }
    }
}

impl Add for Dual {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.eps + o.eps)
    }
}
impl Sub for Dual {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.eps - o.eps)
    }
}
impl Mul for Dual {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self::new(self.re * o.re, self.re * o.eps + self.eps * o.re)
    }
}
impl Div for Dual {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.re;
        Self::new(
            self.re * inv,
            (self.eps * o.re - self.re * o.eps) * inv * inv,
        )
    }
}
impl Neg for Dual {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.re, -self.eps)
    }
}
impl AddAssign for Dual {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl SubAssign for Dual {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}
impl MulAssign for Dual {
    #[inline]
    fn mul_assign(&mut self, o: Self) {
        *self = *self * o;
    }
}

impl Real for Dual {
    const TANGENTS: usize = 1;
    #[inline]
    fn from_f64(v: f64) -> Self {
        Self::new(v, 0.0)
    }
    #[inline]
    fn re(self) -> f64 {
        self.re
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = sin_cos(self.re);
        (Self::new(s, c * self.eps), Self::new(c, -s * self.eps))
    }
    #[inline(always)]
    fn sin_cos_each<const N: usize>(x: &[Self; N]) -> ([Self; N], [Self; N]) {
        let (s, c) = crate::sin_cos_lanes(x.map(|v| v.re));
        let (mut ds, mut dc) = ([Self::zero(); N], [Self::zero(); N]);
        for i in 0..N {
            ds[i] = Self::new(s[i], c[i] * x[i].eps);
            dc[i] = Self::new(c[i], -s[i] * x[i].eps);
        }
        (ds, dc)
    }
    #[inline]
    fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        Self::new(r, 0.5 * self.eps / r)
    }
    #[inline]
    fn tangent(self) -> f64 {
        self.eps
    }
    #[inline]
    fn with_tangent(re: f64, eps: f64) -> Self {
        Self::new(re, eps)
    }
}
