//! Verner's "most efficient" pairs 7(6) and 9(8) with their interpolants
//! (coefficients in `verner7_tableau.rs` and `verner9_tableau.rs`).
//!
//! Neither pair is FSAL: the last stage of a step (c = 1) belongs to the
//! embedded formula only, and f(t + h, y_new) is a stage of its own. It is
//! evaluated once a step is accepted, and only when needed: as stage 0 of the
//! next step, or as the first stage of the interpolant; after the last step of
//! a solve without dense output it is skipped. A rejected step thus costs
//! s − 1 evaluations (9, 15) and an accepted one s (10, 16).
//!
//! The error estimate is the RMS norm of h Σ (b − b̂)_j k_j in the mixed scale,
//! and the step factor `safety · err^(−1/(q+1))` with q the embedded order (6, 8),
//! bounded to [1/3, 6] by default as in Hairer's DOP853: for such high orders
//! the estimate follows h^(q+1) closely, so a larger growth bound buys little
//! but rejections (a factor 6 in h is 6^7 ≈ 3·10⁵ in the 7(6) estimate), and a
//! stronger cut than 1/3 after a rejection wastes the steps it shortens.
//! Measured, the bounds seldom bind: scipy's [0.2, 10] changes the evaluation
//! count by under 1 % on the Arenstorf orbit and not at all on the 3-link shot
//! (tol 1e-8 to 1e-12). Safety 0.9 ([`crate::Options::safety`]), as for the
//! other pairs.

use crate::adaptive::Pair;
use crate::observer::DenseRef;
use crate::stage::{AsCompiled, Runner};
use crate::system::eval;
use crate::work::Work;
use crate::{OdeError, Stats, System};
use crate::{verner7_tableau as v7, verner9_tableau as v9};

/// One Verner pair with its interpolant of degree `P`.
pub(crate) struct Verner<const P: usize> {
    /// stages of a step; stage `STAGES` is f at the new point
    c: &'static [f64],
    a: &'static [&'static [(usize, f64)]],
    b: &'static [(usize, f64)],
    e: &'static [(usize, f64)],
    /// order of the embedded formula
    q: f64,
    /// nodes and rows of the interpolant's extra stages (after the new point)
    c_extra: &'static [f64],
    a_extra: &'static [&'static [(usize, f64)]],
    /// interpolant weights: (stage, coefficients of θ..θ^P)
    r: &'static [(usize, [f64; P])],
}

/// Verner 7(6), 10 + 6 stages.
pub(crate) const VERN7: Verner<7> = Verner {
    c: &v7::C,
    a: &v7::A,
    b: v7::B,
    e: v7::E,
    q: 6.0,
    c_extra: &v7::C_EXTRA,
    a_extra: &v7::A_EXTRA,
    r: &v7::R,
};

/// Verner 9(8), 16 + 10 stages.
pub(crate) const VERN9: Verner<9> = Verner {
    c: &v9::C,
    a: &v9::A,
    b: v9::B,
    e: v9::E,
    q: 8.0,
    c_extra: &v9::C_EXTRA,
    a_extra: &v9::A_EXTRA,
    r: &v9::R,
};

/// out = y + h Σ_j a_j k_j over the sparse `row` (not empty). The components
/// go in blocks of [`BLOCK`], each block's sum kept in registers over the
/// row's terms (the block's components are adjacent: SIMD), then one store;
/// each component's terms are summed in the row's order, block or not.
#[inline(always)]
fn combine<const DIM: usize, X: Runner>(
    out: &mut [f64],
    y: &[f64],
    h: f64,
    row: &[(usize, f64)],
    k: &[f64],
    n: usize,
) {
    if DIM > 0 {
        return X::stage_sum::<DIM>(out, y, h, crate::stage::Row::Sparse(row), k);
    }
    let out = &mut out[..n];
    let y = &y[..n];
    let blocks = n / BLOCK;
    for b in 0..blocks {
        let i = b * BLOCK;
        let (&(j0, a0), rest) = row.split_first().expect("a stage has a nonzero row");
        let k0 = &k[j0 * n + i..j0 * n + i + BLOCK];
        let mut acc = [0.0; BLOCK];
        for l in 0..BLOCK {
            acc[l] = a0 * k0[l];
        }
        for &(j, a) in rest {
            let kj = &k[j * n + i..j * n + i + BLOCK];
            for l in 0..BLOCK {
                acc[l] += a * kj[l];
            }
        }
        for l in 0..BLOCK {
            out[i + l] = y[i + l] + h * acc[l];
        }
    }
    for i in blocks * BLOCK..n {
        let (&(j0, a0), rest) = row.split_first().expect("a stage has a nonzero row");
        let mut acc = a0 * k[j0 * n + i];
        for &(j, a) in rest {
            acc += a * k[j * n + i];
        }
        out[i] = y[i] + h * acc;
    }
}

/// Components per block of [`combine`]: two SSE2 registers, one AVX2
/// register; it divides the lane states' lengths (dimension × 4 or 8).
const BLOCK: usize = 4;

impl<const P: usize> Verner<P> {
    /// Stages of a step.
    fn s(&self) -> usize {
        self.c.len()
    }
    /// All stages: the step's, the new point's, the interpolant's.
    pub(crate) const fn total_stages(&self) -> usize {
        self.c.len() + 1 + self.c_extra.len()
    }
    /// Rows of dense-output coefficients (one per power of θ).
    pub(crate) const fn rows(&self) -> usize {
        P
    }
}

impl<const P: usize> Pair for Verner<P> {
    fn err_order(&self) -> f64 {
        self.q
    }

    fn factor_bounds(&self) -> (f64, f64) {
        (1.0 / 3.0, 6.0)
    }

    fn stages<const DIM: usize, S: System + ?Sized, X: Runner>(
        &self,
        w: &mut Work,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
    ) -> Result<usize, OdeError<S::Stop>> {
        let n = w.n::<DIM>();
        let s = self.s();
        for st in 1..s {
            let (done, rest) = w.k.split_at_mut(st * n);
            combine::<DIM, X>(&mut w.y_tmp, y, h, self.a[st], done, n);
            eval(sys, t + self.c[st] * h, &w.y_tmp, &mut rest[..n])?;
        }
        combine::<DIM, X>(&mut w.y_new, y, h, self.b, &w.k, n);
        Ok(s - 1)
    }

    fn errors<const DIM: usize, const K: usize>(&self, w: &Work, h: f64) -> [f64; K] {
        crate::adaptive::rms_errors::<DIM, K>(w, h, crate::stage::Row::Sparse(self.e))
    }

    fn new_point_finite<const DIM: usize>(&self, _w: &Work) -> bool {
        true // not evaluated yet: see `accept`
    }

    fn accept<const DIM: usize, S: System + ?Sized>(
        &self,
        w: &mut Work,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
        dense: bool,
        last: bool,
        stats: &mut Stats,
    ) -> Result<bool, OdeError<S::Stop>> {
        if !dense && last {
            return Ok(true);
        }
        let n = w.n::<DIM>();
        let s = self.s();
        {
            let f_new = &mut w.k[s * n..(s + 1) * n];
            eval(sys, t + h, &w.y_new, f_new)?;
            stats.evaluations += 1;
            if f_new.iter().any(|v| !v.is_finite()) {
                return Ok(false);
            }
        }
        if dense {
            for (x, (&c, row)) in self.c_extra.iter().zip(self.a_extra).enumerate() {
                let st = s + 1 + x;
                let (done, rest) = w.k.split_at_mut(st * n);
                combine::<DIM, AsCompiled>(&mut w.y_tmp, y, h, row, done, n);
                eval(sys, t + c * h, &w.y_tmp, &mut rest[..n])?;
            }
            stats.evaluations += self.c_extra.len();
            // q_p = h Σ_s r_sp k_s: y(t + θh) = y + θ (q_0 + θ (q_1 + …))
            for p in 0..P {
                for i in 0..n {
                    let mut acc = 0.0;
                    for (st, r) in self.r {
                        acc += r[p] * w.k[st * n + i];
                    }
                    w.dense[p * n + i] = h * acc;
                }
            }
        }
        Ok(true)
    }

    fn dense<'a>(&self, w: &'a Work, _h: f64) -> DenseRef<'a> {
        DenseRef::Poly {
            q: &w.dense,
            rows: P,
        }
    }

    fn advance<const DIM: usize>(&self, w: &mut Work, last: bool) {
        if !last {
            let (n, s) = (w.n::<DIM>(), self.s());
            w.k.copy_within(s * n..(s + 1) * n, 0);
        }
    }
}

#[cfg(test)]
mod tests {
    //! The tableaux as transcribed: row sums, order conditions, interpolant.
    use super::*;

    /// A full (all-stage) view of a pair: c, A by rows (dense), b, b̂.
    fn full<const P: usize>(v: &Verner<P>) -> (Vec<f64>, Vec<Vec<f64>>, Vec<f64>, Vec<f64>) {
        let s = v.s();
        let total = v.total_stages();
        let mut c = v.c.to_vec();
        c.push(1.0);
        c.extend_from_slice(v.c_extra);
        let mut a = vec![vec![0.0; total]; total];
        let mut b = vec![0.0; total];
        for &(j, x) in v.b {
            b[j] = x;
            a[s][j] = x; // the new point: c = 1, a = b
        }
        let rows =
            v.a.iter()
                .enumerate()
                .chain(v.a_extra.iter().enumerate().map(|(x, r)| (s + 1 + x, r)));
        for (i, row) in rows {
            for &(j, x) in *row {
                assert!(j < i, "row {i} is not strictly lower: column {j}");
                a[i][j] = x;
            }
        }
        let mut bh = b.clone();
        for &(j, x) in v.e {
            bh[j] -= x;
        }
        (c, a, b, bh)
    }

    /// |lhs − rhs| against a rounding bound from the size of the terms.
    fn close(lhs: f64, rhs: f64, terms: f64, what: &str) {
        assert!(
            (lhs - rhs).abs() <= 1e-14 * terms.max(1.0),
            "{what}: {lhs} vs {rhs} (terms {terms:e})"
        );
    }

    /// Σ b c^q = 1/(q+1) for q < order, Σ b a c = 1/6, Σ b c a c = 1/8,
    /// Σ b a c² = 1/12, Σ b a a c = 1/24.
    fn order_conditions(c: &[f64], a: &[Vec<f64>], b: &[f64], order: i32, what: &str) {
        let n = c.len();
        for q in 0..order {
            let (v, t): (f64, f64) = (0..n)
                .map(|i| (b[i] * c[i].powi(q), (b[i] * c[i].powi(q)).abs()))
                .fold((0.0, 0.0), |x, y| (x.0 + y.0, x.1 + y.1));
            close(v, 1.0 / (q + 1) as f64, t, &format!("{what}: Σ b c^{q}"));
        }
        let ac = |i: usize, p: i32| (0..n).map(|j| a[i][j] * c[j].powi(p)).sum::<f64>();
        let aac = |i: usize| (0..n).map(|j| a[i][j] * ac(j, 1)).sum::<f64>();
        let sum = |f: &dyn Fn(usize) -> f64| {
            (0..n)
                .map(|i| (f(i), f(i).abs()))
                .fold((0.0, 0.0), |x, y| (x.0 + y.0, x.1 + y.1))
        };
        let (v, t) = sum(&|i| b[i] * ac(i, 1));
        close(v, 1.0 / 6.0, t * 100.0, &format!("{what}: Σ b a c"));
        let (v, t) = sum(&|i| b[i] * c[i] * ac(i, 1));
        close(v, 1.0 / 8.0, t * 100.0, &format!("{what}: Σ b c a c"));
        let (v, t) = sum(&|i| b[i] * ac(i, 2));
        close(v, 1.0 / 12.0, t * 100.0, &format!("{what}: Σ b a c²"));
        let (v, t) = sum(&|i| b[i] * aac(i));
        close(v, 1.0 / 24.0, t * 1e4, &format!("{what}: Σ b a a c"));
    }

    fn check<const P: usize>(v: &Verner<P>, p: i32, name: &str) {
        let (c, a, b, bh) = full(v);
        // each row of A sums to c
        for i in 0..c.len() {
            let (sum, t) = a[i]
                .iter()
                .fold((0.0, 0.0), |x, &y| (x.0 + y, x.1 + y.abs()));
            close(sum, c[i], t, &format!("{name}: row {i} of A"));
        }
        order_conditions(&c, &a, &b, p, &format!("{name} b"));
        order_conditions(&c, &a, &bh, p - 1, &format!("{name} b̂"));
        // b − b̂ sums to zero, and b does not reach order p + 1 (a true pair)
        let e: f64 = v.e.iter().map(|&(_, x)| x).sum();
        assert!(e.abs() < 1e-15, "{name}: Σ (b − b̂) = {e}");
        let beyond: f64 = (0..c.len()).map(|i| b[i] * c[i].powi(p)).sum();
        assert!((beyond - 1.0 / (p + 1) as f64).abs() > 1e-9, "{name}");
        // the interpolant: b(1) = b, and b(θ) integrates c^q exactly to order P
        let mut w1 = vec![0.0; c.len()];
        for (s, r) in v.r {
            w1[*s] = r.iter().sum();
        }
        for i in 0..c.len() {
            close(w1[i], b[i], 1e3, &format!("{name}: b_{i}(1)"));
        }
        for theta in [0.1f64, 0.37, 0.5, 0.81] {
            // b_s(θ) and Σ_p |r_sp θ^(p+1)|, the size of its terms
            let bt = |s: usize| {
                v.r.iter()
                    .find(|(st, _)| *st == s)
                    .map_or((0.0, 0.0), |(_, r)| {
                        (0..P)
                            .map(|p| r[p] * theta.powi(p as i32 + 1))
                            .fold((0.0, 0.0), |x, y| (x.0 + y, x.1 + y.abs()))
                    })
            };
            for q in 0..P as i32 {
                let (val, t) = (0..c.len())
                    .map(|s| (bt(s).0 * c[s].powi(q), bt(s).1 * c[s].powi(q).abs()))
                    .fold((0.0, 0.0), |x, y| (x.0 + y.0, x.1 + y.1));
                let want = theta.powi(q + 1) / (q + 1) as f64;
                close(val, want, t, &format!("{name}: Σ b(θ={theta}) c^{q}"));
            }
        }
    }

    #[test]
    fn vern7_tableau_is_consistent_to_order_7() {
        assert_eq!((VERN7.s(), VERN7.total_stages()), (10, 16));
        check(&VERN7, 7, "Vern7");
    }

    #[test]
    fn vern9_tableau_is_consistent_to_order_9() {
        assert_eq!((VERN9.s(), VERN9.total_stages()), (16, 26));
        check(&VERN9, 9, "Vern9");
    }
}
