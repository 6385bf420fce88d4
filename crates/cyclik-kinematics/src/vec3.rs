//! 3-vectors and 3×3 matrices on plain arrays, in any [`Real`] scalar.
//!
//! Matrices are stored by rows: `r[i][j]` is row i, column j. The spatial
//! chain and the rigid-body dynamics are written with these few functions;
//! each is small enough to inline into the recursions.

use crate::Real;

/// A 3-vector.
pub type V3<T> = [T; 3];
/// A 3×3 matrix, by rows.
pub type M3<T> = [[T; 3]; 3];

/// The zero vector.
#[inline(always)]
pub fn zero<T: Real>() -> V3<T> {
    [T::zero(); 3]
}

/// The identity matrix.
#[inline(always)]
pub fn identity<T: Real>() -> M3<T> {
    let (o, l) = (T::zero(), T::from_f64(1.0));
    [[l, o, o], [o, l, o], [o, o, l]]
}

/// A constant vector in the scalar `T`.
#[inline(always)]
pub fn lift<T: Real>(v: &V3<f64>) -> V3<T> {
    [T::from_f64(v[0]), T::from_f64(v[1]), T::from_f64(v[2])]
}

/// a + b.
#[inline(always)]
pub fn add<T: Real>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// a − b.
#[inline(always)]
pub fn sub<T: Real>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// s a.
#[inline(always)]
pub fn scale<T: Real>(s: T, a: &V3<T>) -> V3<T> {
    [s * a[0], s * a[1], s * a[2]]
}

/// a · b.
#[inline(always)]
pub fn dot<T: Real>(a: &V3<T>, b: &V3<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// a × b.
#[inline(always)]
pub fn cross<T: Real>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// R v.
#[inline(always)]
pub fn mul_mv<T: Real>(r: &M3<T>, v: &V3<T>) -> V3<T> {
    [dot(&r[0], v), dot(&r[1], v), dot(&r[2], v)]
}

/// R v with a constant v.
#[inline(always)]
pub fn mul_mv_c<T: Real>(r: &M3<T>, v: &V3<f64>) -> V3<T> {
    let f = |row: &V3<T>| {
        row[0] * T::from_f64(v[0]) + row[1] * T::from_f64(v[1]) + row[2] * T::from_f64(v[2])
    };
    [f(&r[0]), f(&r[1]), f(&r[2])]
}

/// Rᵀ v.
#[inline(always)]
pub fn mul_mtv<T: Real>(r: &M3<T>, v: &V3<T>) -> V3<T> {
    let mut out = zero();
    for k in 0..3 {
        for i in 0..3 {
            out[i] += r[k][i] * v[k];
        }
    }
    out
}

/// A B.
#[inline(always)]
pub fn mul_mm<T: Real>(a: &M3<T>, b: &M3<T>) -> M3<T> {
    let mut out = [[T::zero(); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    out
}

/// A B with a constant B.
#[inline(always)]
pub fn mul_mm_c<T: Real>(a: &M3<T>, b: &M3<f64>) -> M3<T> {
    let mut out = [[T::zero(); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = a[i][0] * T::from_f64(b[0][j])
                + a[i][1] * T::from_f64(b[1][j])
                + a[i][2] * T::from_f64(b[2][j]);
        }
    }
    out
}

/// Aᵀ.
#[inline(always)]
pub fn transpose<T: Real>(a: &M3<T>) -> M3<T> {
    [
        [a[0][0], a[1][0], a[2][0]],
        [a[0][1], a[1][1], a[2][1]],
        [a[0][2], a[1][2], a[2][2]],
    ]
}

/// R S Rᵀ for a symmetric constant S (the 6 distinct entries are computed,
/// the result is exactly symmetric).
#[inline(always)]
pub fn rotate_sym<T: Real>(r: &M3<T>, s: &M3<f64>) -> M3<T> {
    // A = R S
    let a = mul_mm_c(r, s);
    let mut out = [[T::zero(); 3]; 3];
    for i in 0..3 {
        for j in 0..=i {
            let v = dot(&a[i], &r[j]);
            out[i][j] = v;
            out[j][i] = v;
        }
    }
    out
}
