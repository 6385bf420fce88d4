//! [`Lanes`]: K independent `f64` values in one [`Real`] scalar, for
//! evaluating the same formulas at K postures in one instruction stream.
//!
//! Every operation is element-wise over a fixed-size array, written as plain
//! loops over `0..K` that the compiler turns into SIMD instructions (two lanes
//! per SSE2 instruction on the baseline x86-64 target, four with AVX2, eight
//! with AVX-512 when the build enables them). Nothing branches on a lane's
//! value except where a lane leaves the fast path, and then every lane takes
//! the exact scalar route: [`sin_cos_lanes`] gives bit for bit what
//! [`sin_cos`](crate::sin_cos) gives lane by lane. Tests of regularity
//! (the pseudo-inverse's, the Gram determinant's) hold lane by lane through
//! [`Real::LANES`] and [`Real::lane`]; [`Real::re`] is lane 0, for the few
//! places (posture terms, orientations for display) that need one value and are
//! not used with lanes.

use crate::Real;
use crate::trig::sin_cos_lanes;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// K values evaluated side by side: lane l of every result depends only on
/// lane l of the arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lanes<const K: usize>(pub [f64; K]);

impl<const K: usize> Lanes<K> {
    /// Every lane `v`.
    #[inline(always)]
    pub const fn splat(v: f64) -> Self {
        Self([v; K])
    }
}

impl<const K: usize> Default for Lanes<K> {
    fn default() -> Self {
        Self::splat(0.0)
    }
}

macro_rules! lane_op {
    ($tr:ident, $f:ident, $atr:ident, $af:ident, $op:tt) => {
        impl<const K: usize> $tr for Lanes<K> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                let mut r = self.0;
                for l in 0..K {
                    r[l] = self.0[l] $op o.0[l];
                }
                Self(r)
            }
        }
        impl<const K: usize> $atr for Lanes<K> {
            #[inline(always)]
            fn $af(&mut self, o: Self) {
                *self = *self $op o;
            }
        }
    };
}
lane_op!(Add, add, AddAssign, add_assign, +);
lane_op!(Sub, sub, SubAssign, sub_assign, -);
lane_op!(Mul, mul, MulAssign, mul_assign, *);

impl<const K: usize> Div for Lanes<K> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        let mut r = self.0;
        for l in 0..K {
            r[l] = self.0[l] / o.0[l];
        }
        Self(r)
    }
}

impl<const K: usize> Neg for Lanes<K> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        let mut r = self.0;
        for v in &mut r {
            *v = -*v;
        }
        Self(r)
    }
}

impl<const K: usize> Real for Lanes<K> {
    const LANES: usize = K;
    #[inline(always)]
    fn from_f64(v: f64) -> Self {
        Self::splat(v)
    }
    #[inline(always)]
    fn re(self) -> f64 {
        self.0[0]
    }
    #[inline(always)]
    fn lane(self, l: usize) -> f64 {
        self.0[l]
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = sin_cos_lanes(self.0);
        (Self(s), Self(c))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let mut r = self.0;
        for v in &mut r {
            *v = v.sqrt();
        }
        Self(r)
    }
    #[inline(always)]
    fn tangent(self) -> f64 {
        0.0
    }
    #[inline(always)]
    fn with_tangent(re: f64, _eps: f64) -> Self {
        Self::splat(re)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lane_sin_cos_is_the_scalar_bit_for_bit() {
        let mut x = -40.0;
        while x < 40.0 {
            let xs = [x, x + 0.25, -x * 1.7, x * 1e-3];
            let (s, c) = sin_cos_lanes(xs);
            for l in 0..4 {
                let (s1, c1) = crate::sin_cos(xs[l]);
                assert_eq!(
                    (s[l].to_bits(), c[l].to_bits()),
                    (s1.to_bits(), c1.to_bits())
                );
            }
            x += 0.0137;
        }
        // one wide lane sends all through the scalar route, still exact
        let xs = [1e6, 0.5, f64::NAN, -2.0];
        let (s, c) = sin_cos_lanes(xs);
        for l in [0, 1, 3] {
            assert_eq!((s[l], c[l]), crate::sin_cos(xs[l]));
        }
        assert!(s[2].is_nan() && c[2].is_nan());
    }

    #[test]
    fn lanes_are_independent() {
        let a = Lanes([1.0, 2.0, 3.0, 4.0]);
        let b = Lanes([0.5, -1.0, 2.0, 8.0]);
        let r = (a * b + a / b - b).sqrt();
        for l in 0..4 {
            let want = (a.0[l] * b.0[l] + a.0[l] / b.0[l] - b.0[l]).sqrt();
            assert_eq!(r.lane(l).to_bits(), want.to_bits());
        }
        assert_eq!(<Lanes<4> as Real>::LANES, 4);
        assert_eq!(<f64 as Real>::LANES, 1);
    }
}
