//! Scalars the kinematics can be evaluated in: `f64`, and forward-mode dual
//! numbers ([`Dual`]) that carry one directional derivative alongside the value.
//!
//! A chain written once over [`Real`] gets exact directional derivatives of its
//! kinematics for free: evaluate it at q + ε·dq and read the ε part. The
//! variational equations of the Newton search are built that way.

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
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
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
        let (s, c) = self.re.sin_cos();
        (Self::new(s, c * self.eps), Self::new(c, -s * self.eps))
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
