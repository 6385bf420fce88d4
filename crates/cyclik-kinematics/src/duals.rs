//! [`Duals`]: a value with D directional derivatives, for the variational
//! equations of several directions in one evaluation.
//!
//! A [`Dual`](crate::Dual) carries one direction, so k directions cost k
//! evaluations that each recompute the value (and its sines and cosines).
//! `Duals<D>` computes the value once and the D derivative parts beside it,
//! each by the formula [`Dual`](crate::Dual) uses: every part is bit for bit
//! the ε part of a `Dual` seeded with that direction alone, and the value is
//! the `Dual`'s value.

use crate::Real;
use crate::trig::sin_cos;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// a + Σ_d b_d ε_d with ε_d ε_e = 0: `re` is the value, `eps[d]` the
/// derivative along direction d.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Duals<const D: usize> {
    /// value
    pub re: f64,
    /// directional derivatives
    pub eps: [f64; D],
}

impl<const D: usize> Duals<D> {
    /// a + Σ b_d ε_d.
    #[inline(always)]
    pub const fn new(re: f64, eps: [f64; D]) -> Self {
        Self { re, eps }
    }
    #[inline(always)]
    fn map(re: f64, f: impl Fn(usize) -> f64) -> Self {
        Self::new(re, std::array::from_fn(f))
    }
}

impl<const D: usize> Default for Duals<D> {
    fn default() -> Self {
        Self::new(0.0, [0.0; D])
    }
}

impl<const D: usize> Add for Duals<D> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self::map(self.re + o.re, |d| self.eps[d] + o.eps[d])
    }
}
impl<const D: usize> Sub for Duals<D> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self::map(self.re - o.re, |d| self.eps[d] - o.eps[d])
    }
}
impl<const D: usize> Mul for Duals<D> {
    type Output = Self;
    // the product rule: a sum in a product is the point
    #[allow(clippy::suspicious_arithmetic_impl)]
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self::map(self.re * o.re, |d| self.re * o.eps[d] + self.eps[d] * o.re)
    }
}
impl<const D: usize> Div for Duals<D> {
    type Output = Self;
    // the quotient rule
    #[allow(clippy::suspicious_arithmetic_impl)]
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.re;
        Self::map(self.re * inv, |d| {
            (self.eps[d] * o.re - self.re * o.eps[d]) * inv * inv
        })
    }
}
impl<const D: usize> Neg for Duals<D> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::map(-self.re, |d| -self.eps[d])
    }
}
impl<const D: usize> AddAssign for Duals<D> {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl<const D: usize> SubAssign for Duals<D> {
    #[inline(always)]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}
impl<const D: usize> MulAssign for Duals<D> {
    #[inline(always)]
    fn mul_assign(&mut self, o: Self) {
        *self = *self * o;
    }
}

impl<const D: usize> Real for Duals<D> {
    const TANGENTS: usize = D;
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        Self::new(v, [0.0; D])
    }
    #[inline(always)]
    fn re(self) -> f64 {
        self.re
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = sin_cos(self.re);
        (
            Self::map(s, |d| c * self.eps[d]),
            Self::map(c, |d| -s * self.eps[d]),
        )
    }
    #[inline(always)]
    fn sin_cos_each<const N: usize>(x: &[Self; N]) -> ([Self; N], [Self; N]) {
        let (s, c) = crate::sin_cos_lanes(x.map(|v| v.re));
        let (mut ds, mut dc) = ([Self::zero(); N], [Self::zero(); N]);
        for i in 0..N {
            ds[i] = Self::map(s[i], |d| c[i] * x[i].eps[d]);
            dc[i] = Self::map(c[i], |d| -s[i] * x[i].eps[d]);
        }
        (ds, dc)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        Self::map(r, |d| 0.5 * self.eps[d] / r)
    }
    /// The first derivative part (0 without any).
    #[inline(always)]
    fn tangent(self) -> f64 {
        self.tangent_at(0)
    }
    /// Value `re`, first derivative part `eps`, the others 0.
    #[inline(always)]
    fn with_tangent(re: f64, eps: f64) -> Self {
        Self::map(re, |d| if d == 0 { eps } else { 0.0 })
    }
    #[inline(always)]
    fn tangent_at(self, d: usize) -> f64 {
        self.eps.get(d).copied().unwrap_or(0.0)
    }
    #[inline(always)]
    fn with_tangents(re: f64, eps: &[f64]) -> Self {
        Self::map(re, |d| eps.get(d).copied().unwrap_or(0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Dual;

    /// A formula using every operation.
    fn f<T: Real>(x: T, y: T) -> T {
        let (s, c) = (x * y).sin_cos();
        let mut r = (s - c) / (x * x + T::from_f64(1.5)).sqrt();
        r += -y;
        r -= x * T::from_f64(0.25);
        r *= c + T::from_f64(2.0);
        r
    }

    #[test]
    fn each_part_is_the_dual_of_that_direction_bit_for_bit() {
        let (x, y) = (0.7, -1.3);
        let dirs = [(1.0, 0.0), (0.3, -2.0), (0.0, 1.0)];
        let m = f(
            Duals::new(x, dirs.map(|d| d.0)),
            Duals::new(y, dirs.map(|d| d.1)),
        );
        for (d, &(dx, dy)) in dirs.iter().enumerate() {
            let one = f(Dual::new(x, dx), Dual::new(y, dy));
            assert_eq!(m.re.to_bits(), one.re.to_bits());
            assert_eq!(
                m.tangent_at(d).to_bits(),
                one.eps.to_bits(),
                "direction {d}"
            );
        }
        assert_eq!(m.tangent_at(3), 0.0);
        assert_eq!(<Duals<3> as Real>::TANGENTS, 3);
        let w = Duals::<2>::with_tangents(1.0, &[2.0, 3.0]);
        assert_eq!((w.re, w.eps), (1.0, [2.0, 3.0]));
        assert_eq!(Duals::<2>::with_tangent(1.0, 2.0).eps, [2.0, 0.0]);
    }
}
