//! The one home of cyclik's small dense linear algebra.
//!
//! faer is the right tool for general matrices ([`solve_dense`]), not for 2×2
//! to 8×8 ones factored millions of times per sweep: the fixed-array loops
//! here are unrolled by the compiler and allocate nothing. Everything else in
//! the workspace calls these: one Cholesky, one determinant, one regularity
//! test ([`regular_gram`] with [`SINGULAR_RATIO`], and its forms on the
//! hot path), one angle wrap.

use crate::{MAX_DOF, MAX_TASK, Real};

mod dense;
pub use dense::{MIN_NORM_RCOND, solve_dense, solve_min_norm};

/// J is called singular when the regularity ratio of its m×m Gram matrix G
/// (G = JJᵀ, or JM⁻¹Jᵀ for the kinetic cost) is at most `SINGULAR_RATIO`.
///
/// The ratio is det Ĝ for the equilibrated Ĝ = SGS, where S is constant on
/// each group of rows that share a unit ([`RowUnits`]: a position in metres,
/// an orientation in radians): S = ḡ_u^-1/2 on group u, ḡ_u = tr(G_uu)/|u|
/// the mean of its diagonal. It is the product of Ĝ's LDLᵀ pivots D_k/ḡ_k
/// (D_k the pivots of G = LDLᵀ), computed as that product of ratios, never as
/// det G or a power of the trace, which overflow or underflow long before G
/// does (masses of 1e-150 give G ~ 1e150, det G ~ 1e900 for m = 6). For a
/// task in one unit it is det G/(tr G/m)^m = Π λᵢ/(mean λ)^m; with a group
/// per row ([`RowUnits::EACH`]) it is Hadamard's ratio det G/Π G_kk.
///
/// Invariant: a change of the unit of any group (millimetres or metres,
/// radians or degrees: a uniform scaling of its rows) and of the unit of mass
/// (a scaling of M) leaves Ĝ unchanged, and so does a rotation of the rows
/// of a group (the orientation of the base frame). Equilibrating every row
/// alone would also forget the rotation: a row that tends to zero while
/// staying independent of the others (the paper's arm stretching along a
/// base axis, where ∂x/∂q → 0) would look like a row in smaller units, and
/// the motion of tests/it/beyond.rs into that posture would spend its step
/// budget (at t = 0.499998) instead of being named.
///
/// The threshold: Ĝ has mean diagonal 1, so λ_max(Ĝ) ≤ m and det Ĝ <
/// e·λ_min(Ĝ), and a ratio above τ guarantees κ₂(Ĝ) < e·m/τ (for m = 2 in
/// one unit the ratio is 4κ/(1+κ)², so τ = 1e-10 is κ(G) = 4e10, κ(J) =
/// 2e5). At that κ the LDLᵀ solve, whose error is governed by κ(Ĝ) (van der
/// Sluis; Demmel 1989), still has about five digits (m·ε·κ ≈ 1e-5), and a
/// rank-deficient J, whose computed ratio is a few ε, is far below it. The
/// largest κ the integrator follows sets τ from above: a motion into the
/// stretched posture of the paper's arm (tests/it/beyond.rs, DOP853 at tol
/// 1e-10) takes 229, 2092 and 20849 steps to reach τ = 1e-6, 1e-8 and 1e-10
/// (the distance to the posture goes like √τ, the steps like 1/√τ) and is
/// stopped and named at t = 0.499991 of 0.5; at τ = 1e-12 its budget of 1e5
/// steps runs out first. (Reaching the same posture at 45° on the circle
/// about (4.60, 4.60), the motion spends its budget at t = 0.62492 even at
/// 1e-10, as it did before: the threshold names most such motions, not all.)
/// A larger τ would refuse postures that the integrator follows (the paper's
/// start postures A and C have ratios 0.53 and 0.30).
pub const SINGULAR_RATIO: f64 = 1e-10;

/// An n×n matrix (n ≤ [`MAX_DOF`]) in a fixed array, by rows.
pub type Square<T = f64> = [[T; MAX_DOF]; MAX_DOF];

/// Cholesky factorisation A = LLᵀ of the leading n×n block, in place (the
/// lower triangle receives L). On failure, the 0-based pivot that was not
/// positive and its value.
#[inline(always)]
pub fn cholesky_in_place<T: Real, const N: usize>(
    a: &mut [[T; N]; N],
    n: usize,
) -> Result<(), (usize, f64)> {
    for j in 0..n {
        let mut d = a[j][j];
        for k in 0..j {
            d -= a[j][k] * a[j][k];
        }
        if !(d.re() > 0.0) {
            return Err((j, d.re()));
        }
        let d = d.sqrt();
        a[j][j] = d;
        // one division per column: the rows below multiply by 1/d
        let r = T::from_f64(1.0) / d;
        for i in (j + 1)..n {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * a[j][k];
            }
            a[i][j] = s * r;
        }
    }
    Ok(())
}

/// Solves LLᵀ x = b in place, with L from [`cholesky_in_place`].
///
/// The reciprocals of L's diagonal are taken first, all independent of
/// each other and of b: the two sweeps then multiply, and no division sits
/// on their chain of dependent steps.
#[inline(always)]
pub fn cholesky_solve_in_place<T: Real, const N: usize>(l: &[[T; N]; N], n: usize, b: &mut [T]) {
    let one = T::from_f64(1.0);
    let mut inv = [one; N];
    for i in 0..n {
        inv[i] = one / l[i][i];
    }
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * b[k];
        }
        b[i] = s * inv[i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in (i + 1)..n {
            s -= l[k][i] * b[k];
        }
        b[i] = s * inv[i];
    }
}

/// LDLᵀ factorisation of the leading n×n block of a symmetric A, in place:
/// the strict lower triangle receives the unit lower triangular L, and the
/// reciprocals of D's diagonal are returned with D's product, det A. On
/// failure, the 0-based pivot that was not positive and its value. For SIMD
/// scalars ([`Real::LANES`] > 1) every lane's pivot must be positive, and
/// det A is lane by lane.
///
/// Beside [`cholesky_in_place`] it takes no square root: each column's chain
/// of dependent steps is one division, not a square root and a division (on
/// the 6×6 Gram matrix of a pose task that is most of the solve's latency).
#[inline(always)]
pub fn ldlt_in_place<T: Real, const N: usize>(
    a: &mut [[T; N]; N],
    n: usize,
) -> Result<([T; N], T), (usize, f64)> {
    let one = T::from_f64(1.0);
    let mut d = [one; N];
    let mut inv = [one; N];
    let mut det = one;
    for j in 0..n {
        // t_k = l_jk d_k
        let mut t = [T::zero(); N];
        let mut dj = a[j][j];
        for k in 0..j {
            t[k] = a[j][k] * d[k];
            dj -= a[j][k] * t[k];
        }
        if let Some(l) = (0..T::LANES).find(|&l| !(dj.lane(l) > 0.0)) {
            return Err((j, dj.lane(l)));
        }
        d[j] = dj;
        inv[j] = one / dj;
        det *= dj;
        for i in (j + 1)..n {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * t[k];
            }
            a[i][j] = s * inv[j];
        }
    }
    Ok((inv, det))
}

/// Solves LDLᵀ x = b in place, with L and 1/D from [`ldlt_in_place`].
#[inline(always)]
pub fn ldlt_solve_in_place<T: Real, const N: usize>(
    l: &[[T; N]; N],
    inv: &[T; N],
    n: usize,
    b: &mut [T],
) {
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * b[k];
        }
        b[i] = s;
    }
    for i in (0..n).rev() {
        let mut s = b[i] * inv[i];
        for k in (i + 1)..n {
            s -= l[k][i] * b[k];
        }
        b[i] = s;
    }
}

/// Determinant of the leading m×m block, m ≤ 3 by cofactors, larger m by an
/// unpivoted elimination (the callers pass symmetric positive semidefinite
/// Gram matrices, for which that is stable enough to tell regular from not).
#[inline(always)]
pub fn det_small<T: Real>(g: &[[T; MAX_TASK]; MAX_TASK], m: usize) -> T {
    match m {
        0 => T::from_f64(1.0),
        1 => g[0][0],
        2 => g[0][0] * g[1][1] - g[0][1] * g[1][0],
        3 => {
            g[0][0] * (g[1][1] * g[2][2] - g[1][2] * g[2][1])
                - g[0][1] * (g[1][0] * g[2][2] - g[1][2] * g[2][0])
                + g[0][2] * (g[1][0] * g[2][1] - g[1][1] * g[2][0])
        }
        _ => {
            let mut a = *g;
            let mut det = T::from_f64(1.0);
            for c in 0..m {
                let p = a[c][c];
                if p.re() == 0.0 {
                    return T::zero();
                }
                det *= p;
                for r in (c + 1)..m {
                    let f = a[r][c] / p;
                    for k in c..m {
                        let v = a[c][k];
                        a[r][k] -= f * v;
                    }
                }
            }
            det
        }
    }
}

/// Which rows of a task share a unit, for the regularity test of
/// [`SINGULAR_RATIO`]: the rows form contiguous groups, each one physical
/// quantity (a position in metres, an orientation in radians). A change of
/// units scales a group's rows together; the test is invariant to it, and to
/// a rotation of the rows within a group (the orientation of the base frame).
///
/// A task Jacobian's groups follow from its row count ([`RowUnits::of_task`]:
/// the tasks of cyclik's chains are a planar or spatial position, one unit,
/// or a pose, position rows then orientation rows); the Gram-level functions
/// ([`regular_gram`], [`crate::regular_solve_gram_in_place`]) take any.
///
/// Stored as a bit set: bit k (1 ≤ k < 8) set when row k begins a group.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct RowUnits(u8);

impl RowUnits {
    /// Every row in one unit: a planar or spatial position task (the default).
    pub const SHARED: Self = Self(0);
    /// Every row its own unit: the test is then invariant to any positive
    /// diagonal scaling of J's rows (Ĝ has a unit diagonal).
    pub const EACH: Self = Self(!1);

    /// The groups of an m-row task: a pose for m = 6 (rows 0..3 a position,
    /// 3..6 an orientation: [`RowUnits::split_at`] 3) and a tool-axis task
    /// for m = 5 (rows 3..5 the axis's angular rates), one unit otherwise.
    #[inline(always)]
    pub const fn of_task(m: usize) -> Self {
        if m == 5 || m == 6 {
            Self::split_at(3)
        } else {
            Self::SHARED
        }
    }

    /// Rows 0..k in one unit, rows k.. in another (a pose: k = 3).
    pub const fn split_at(k: usize) -> Self {
        if k == 0 || k >= 8 {
            Self::SHARED
        } else {
            Self(1 << k)
        }
    }

    /// Whether row k begins a new group (row 0 begins the first).
    #[inline(always)]
    pub const fn begins(self, k: usize) -> bool {
        k == 0 || (k < 8 && self.0 & (1 << k) != 0)
    }

    /// Whether rows 0 and 1 share their unit.
    #[inline(always)]
    pub const fn first_two_shared(self) -> bool {
        !self.begins(1)
    }
}

/// 1/|u| for groups of |u| ≤ 8 rows, without a division.
const RECIP: [f64; 9] = [
    1.0,
    1.0,
    0.5,
    1.0 / 3.0,
    0.25,
    0.2,
    1.0 / 6.0,
    1.0 / 7.0,
    0.125,
];

/// The mean of the diagonal entries `lo..hi` of `a`.
#[inline(always)]
fn diagonal_mean<T: Real, const N: usize>(a: &[[T; N]; N], lo: usize, hi: usize) -> T {
    let mut s = a[lo][lo];
    for k in (lo + 1)..hi {
        s += a[k][k];
    }
    if hi - lo == 1 {
        s
    } else {
        s * T::from_f64(RECIP[hi - lo])
    }
}

/// The scale of each row's unit in an m×m Gram matrix (G's diagonal, or
/// [`ldlt_in_place`]'s factors, which leave it in place): the mean
/// tr(G_uu)/|u| of the diagonal over the row's group u. One or two groups
/// (a task in one unit, a pose) without a loop over the groups.
#[inline(always)]
fn unit_scales<T: Real, const N: usize>(a: &[[T; N]; N], m: usize, units: RowUnits) -> [T; N] {
    let mut out = [T::zero(); N];
    // the groups' first rows after row 0, below m
    let splits = units.0 & ((1u16 << m.min(8)) - 1) as u8;
    if splits == 0 {
        let mean = diagonal_mean(a, 0, m);
        for o in out.iter_mut().take(m) {
            *o = mean;
        }
        return out;
    }
    if splits.is_power_of_two() {
        let k = splits.trailing_zeros() as usize;
        let (lo, hi) = (diagonal_mean(a, 0, k), diagonal_mean(a, k, m));
        for (i, o) in out.iter_mut().enumerate().take(m) {
            *o = if i < k { lo } else { hi };
        }
        return out;
    }
    let mut start = 0;
    for k in 1..m + 1 {
        if k == m || units.begins(k) {
            let mean = diagonal_mean(a, start, k);
            for o in &mut out[start..k] {
                *o = mean;
            }
            start = k;
        }
    }
    out
}

/// The bounds τ·ḡ₀ḡ₁ within which [`regular_solve_2x2`] takes its closed
/// form: ḡ₀ḡ₁ within 1e±150.
const CLOSED_FORM_MIN: f64 = SINGULAR_RATIO * 1e-150;
const CLOSED_FORM_MAX: f64 = SINGULAR_RATIO * 1e150;

/// 1/[`SINGULAR_RATIO`]: the LDLᵀ test compares Π ḡ_k/D_k against it, with
/// no division.
const INV_SINGULAR_RATIO: f64 = 1.0 / SINGULAR_RATIO;

/// The regularity ratio det Ĝ of an m×m Gram matrix whose rows are grouped
/// by `units` (0 when a pivot is not positive), and whether it exceeds
/// [`SINGULAR_RATIO`]: the one test of "singular" in cyclik.
///
/// For SIMD scalars ([`Real::LANES`] > 1) every lane must pass, and the ratio
/// returned is the smallest. Not the hot path's: [`regular_solve_gram_in_place`](crate::regular_solve_gram_in_place)
/// and [`regular_solve_2x2`] apply the same test to the factors they solve
/// with.
pub fn regular_gram<T: Real>(
    g: &[[T; MAX_TASK]; MAX_TASK],
    m: usize,
    units: RowUnits,
) -> (bool, f64) {
    let mut worst = f64::INFINITY;
    for l in 0..T::LANES {
        let mut a = [[0.0; MAX_TASK]; MAX_TASK];
        for r in 0..m {
            for c in 0..m {
                a[r][c] = g[r][c].lane(l);
            }
        }
        worst = worst.min(regular_ratio(&a, m, units));
    }
    (worst > SINGULAR_RATIO, worst)
}

/// det Ĝ = Π D_k/ḡ_k of one m×m Gram matrix from its LDLᵀ pivots D_k and
/// the scales ḡ_k of the rows' units: 0 when a pivot is not positive, a
/// diagonal entry is not a normal number, or the product is not a number.
fn regular_ratio(g: &[[f64; MAX_TASK]; MAX_TASK], m: usize, units: RowUnits) -> f64 {
    let mut a = *g;
    let Ok((inv, _)) = ldlt_in_place(&mut a, m) else {
        return 0.0;
    };
    if !normal_diagonal(&a, m, 0) {
        return 0.0;
    }
    let r = 1.0 / unit_pivot_product(&a, &inv, m, units);
    if r >= 0.0 { r } else { 0.0 }
}

/// Π ḡ_k/D_k = 1/det Ĝ from LDLᵀ factors (G's diagonal in place, `inv` the
/// reciprocals of the pivots). Within a group Π G_kk ≤ Π ḡ_k, so the product
/// is at least Π G_kk/D_k ≥ 1, and no factor is below 1/m: it overflows only
/// for a singular G, and never underflows.
#[inline(always)]
fn unit_pivot_product<T: Real, const N: usize>(
    a: &[[T; N]; N],
    inv: &[T; N],
    m: usize,
    units: RowUnits,
) -> T {
    let scale = unit_scales(a, m, units);
    let mut p = T::from_f64(1.0);
    for k in 0..m {
        p *= scale[k] * inv[k];
    }
    p
}

/// Whether G's diagonal entries are normal numbers in lane `l`: one that has
/// underflowed (below 2.2e-308) has lost its digits, and its pivot tells
/// nothing. (In one unit its ratio is tiny anyway.)
#[inline(always)]
fn normal_diagonal<T: Real, const N: usize>(a: &[[T; N]; N], m: usize, l: usize) -> bool {
    let mut ok = true;
    for k in 0..m {
        ok &= a[k][k].lane(l) >= f64::MIN_POSITIVE;
    }
    ok
}

/// Whether the LDLᵀ factors of an m×m Gram matrix pass the regularity test of
/// [`SINGULAR_RATIO`]: `a` holds G's diagonal (LDLᵀ leaves it in place) and
/// `inv` the reciprocals of the pivots ([`ldlt_in_place`]). A few additions,
/// m multiplications, and m + 1 comparisons per lane; every lane must pass.
#[inline(always)]
pub fn regular_ldlt<T: Real, const N: usize>(
    a: &[[T; N]; N],
    inv: &[T; N],
    m: usize,
    units: RowUnits,
) -> bool {
    let p = unit_pivot_product(a, inv, m, units);
    (0..T::LANES).all(|l| p.lane(l) < INV_SINGULAR_RATIO && normal_diagonal(a, m, l))
}

/// Solves the symmetric 2×2 system [[g00, g01], [g01, g11]] y = (u0, u1) by
/// its closed form, `None` when it fails the regularity test of
/// [`SINGULAR_RATIO`]: det G > τ·ḡ₀ḡ₁, lane by lane, with ḡ₀ = ḡ₁ =
/// (g00 + g11)/2 when the two rows share their unit (`shared`), ḡ_k = g_kk
/// otherwise.
///
/// The closed form divides by det G ~ G²; while ḡ₀ḡ₁ is within 1e±150 (G
/// within about 1e±75) nothing over- or underflows, in dual numbers either
/// (whose quotient rule multiplies the numerator by det G), and this is the
/// closed form's result to the bit. Beyond, a cold path solves by the LDLᵀ
/// factors, whose every intermediate stays at the scale of G (G's diagonal
/// must be normal numbers, above 2.2e-308: `None` otherwise).
#[inline(always)]
pub fn regular_solve_2x2<T: Real>(
    g00: T,
    g01: T,
    g11: T,
    (u0, u1): (T, T),
    shared: bool,
) -> Option<(T, T)> {
    let det = g00 * g11 - g01 * g01;
    let scale = if shared {
        let h = (g00 + g11) * T::from_f64(0.5);
        h * h
    } else {
        g00 * g11
    };
    let bound = T::from_f64(SINGULAR_RATIO) * scale;
    // in one unit a row that underflowed is tiny against the other, and the
    // test fails; in two, each diagonal entry must keep its digits
    let normal =
        |l: usize| shared || (g00.lane(l) >= f64::MIN_POSITIVE && g11.lane(l) >= f64::MIN_POSITIVE);
    let fast = |l: usize| {
        let b = bound.lane(l);
        det.lane(l) > b && (CLOSED_FORM_MIN..=CLOSED_FORM_MAX).contains(&b) && normal(l)
    };
    if (0..T::LANES).all(fast) {
        let y0 = (g11 * u0 - g01 * u1) / det;
        let y1 = (g00 * u1 - g01 * u0) / det;
        return Some((y0, y1));
    }
    regular_solve_2x2_scaled(g00, g01, g11, (u0, u1), shared)
}

/// [`regular_solve_2x2`] by G = LDLᵀ (D₀ = g00, D₁ = g11 − g01²/g00) with
/// the test as Π D_k/ḡ_k > τ, for a G whose products over- or underflow (or
/// a singular one): every intermediate is a ratio of entries or at G's scale.
#[cold]
#[inline(never)]
fn regular_solve_2x2_scaled<T: Real>(
    g00: T,
    g01: T,
    g11: T,
    (u0, u1): (T, T),
    shared: bool,
) -> Option<(T, T)> {
    if !(0..T::LANES).all(|l| g00.lane(l) >= f64::MIN_POSITIVE && g11.lane(l) >= f64::MIN_POSITIVE)
    {
        // a diagonal entry that underflowed has lost its digits
        return None;
    }
    let r = g01 / g00;
    let d1 = g11 - r * g01;
    let ratio = if shared {
        let h = (g00 + g11) * T::from_f64(0.5);
        (g00 / h) * (d1 / h)
    } else {
        d1 / g11
    };
    if !(0..T::LANES).all(|l| ratio.lane(l) > SINGULAR_RATIO) {
        return None;
    }
    let y1 = (u1 - r * u0) / d1;
    let y0 = u0 / g00 - r * y1;
    Some((y0, y1))
}

/// The angle a wrapped into [−π, π).
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}

/// The largest system [`solve_small`] takes: a joint-space block and a
/// task-space block ([`MAX_DOF`] + [`MAX_TASK`]).
pub const MAX_SMALL: usize = MAX_DOF + MAX_TASK;

/// Solves the leading k×k system A x = b in place (x in `b`) by Gaussian
/// elimination with partial pivoting, for the small indefinite systems (a
/// saddle point [[M, Jᵀ], [J, 0]]) that Cholesky cannot take; nothing
/// allocates. `None` when a pivot is below 1e-13 of the largest entry of A
/// (singular to working precision) or x is not finite.
pub fn solve_small(a: &mut [[f64; MAX_SMALL]; MAX_SMALL], k: usize, b: &mut [f64]) -> Option<()> {
    let scale = a[..k]
        .iter()
        .flat_map(|r| &r[..k])
        .fold(0.0f64, |s, v| s.max(v.abs()));
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    for c in 0..k {
        let p = (c..k).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if !(a[p][c].abs() > 1e-13 * scale) {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in (c + 1)..k {
            let f = a[r][c] / a[c][c];
            if f != 0.0 {
                for i in c..k {
                    a[r][i] -= f * a[c][i];
                }
                b[r] -= f * b[c];
            }
        }
    }
    for c in (0..k).rev() {
        let mut s = b[c];
        for i in (c + 1)..k {
            s -= a[c][i] * b[i];
        }
        b[c] = s / a[c][c];
    }
    b[..k].iter().all(|v| v.is_finite()).then_some(())
}
