//! Dormand–Prince 8(5,3) (Solving ODE I, §II.5, the code dop853.f of Hairer
//! and Wanner): Hairer's combined 5th/3rd-order error estimate and the
//! 7th-order continuous extension (three extra stages); FSAL.

use crate::adaptive::{Pair, fsal_stages};
use crate::dop853_tableau::{A, C, D, E3, E5};
use crate::observer::DenseRef;
use crate::stage::Runner;
use crate::system::eval;
use crate::work::Work;
use crate::{OdeError, Stats, System};

/// The DOP853 pair.
pub(crate) struct Dop853;

/// Stages per step (stage 12 is the FSAL evaluation at the new point).
const STAGES: usize = 12;

impl Pair for Dop853 {
    fn err_order(&self) -> f64 {
        7.0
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
        fsal_stages::<DIM, _, X>(w, sys, t, y, h, STAGES, |s| (C[s], &A[s][..s]))
    }

    /// Hairer's combined estimate: err5² / √(err5² + 0.01 err3²), RMS-scaled.
    fn errors<const DIM: usize, const K: usize>(&self, w: &Work, h: f64) -> [f64; K] {
        let n = w.n::<DIM>();
        let (mut e5, mut e3) = ([0.0; K], [0.0; K]);
        for i in (0..n / K).map(|c| c * K) {
            let (mut a, mut b) = ([0.0; K], [0.0; K]);
            for s in 0..13 {
                let k = &w.k[s * n + i..s * n + i + K];
                for l in 0..K {
                    a[l] += E5[s] * k[l];
                    b[l] += E3[s] * k[l];
                }
            }
            for l in 0..K {
                let sc = w.scale[i + l];
                e5[l] += (a[l] / sc) * (a[l] / sc);
                e3[l] += (b[l] / sc) * (b[l] / sc);
            }
        }
        std::array::from_fn(|l| {
            if e5[l] == 0.0 && e3[l] == 0.0 {
                0.0
            } else {
                h.abs() * e5[l] / ((e5[l] + 0.01 * e3[l]) * (n / K) as f64).sqrt()
            }
        })
    }

    fn new_point_finite<const DIM: usize>(&self, w: &Work) -> bool {
        let n = w.n::<DIM>();
        w.k[STAGES * n..(STAGES + 1) * n]
            .iter()
            .all(|v| v.is_finite())
    }

    /// The continuous extension of the step from (t, y) of size h (the new
    /// state is in y_new, its derivative in stage 12): three extra stages.
    fn accept<const DIM: usize, S: System + ?Sized>(
        &self,
        w: &mut Work,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
        dense: bool,
        _last: bool,
        stats: &mut Stats,
    ) -> Result<bool, OdeError<S::Stop>> {
        if !dense {
            return Ok(true);
        }
        let n = w.n::<DIM>();
        for s in 13..16 {
            w.y_tmp.copy_from_slice(y);
            for j in 0..s {
                let a = A[s][j];
                if a != 0.0 {
                    for i in 0..n {
                        w.y_tmp[i] += h * a * w.k[j * n + i];
                    }
                }
            }
            let (_, tail) = w.k.split_at_mut(s * n);
            eval(sys, t + C[s] * h, &w.y_tmp, &mut tail[..n])?;
        }
        stats.evaluations += 3;
        for i in 0..n {
            let dy = w.y_new[i] - y[i];
            let f_old = w.k[i];
            let f_new = w.k[12 * n + i];
            w.dense[i] = dy;
            w.dense[n + i] = h * f_old - dy;
            w.dense[2 * n + i] = 2.0 * dy - h * (f_new + f_old);
            for r in 0..4 {
                let mut acc = 0.0;
                for s in 0..16 {
                    acc += D[r][s] * w.k[s * n + i];
                }
                w.dense[(3 + r) * n + i] = h * acc;
            }
        }
        Ok(true)
    }

    fn dense<'a>(&self, w: &'a Work, _h: f64) -> DenseRef<'a> {
        DenseRef::Dop853 { f: &w.dense }
    }

    fn advance<const DIM: usize>(&self, w: &mut Work, _last: bool) {
        // FSAL: the last stage is the first of the next step
        let n = w.n::<DIM>();
        w.k.copy_within(STAGES * n..(STAGES + 1) * n, 0);
    }
}
