//! The step control shared by the embedded pairs (Hairer, Nørsett and Wanner,
//! *Solving ODE I*, §II.4): an error estimate of the lower-order member in the
//! mixed scale `atol + rtol·max(|y|, |y_new|)` and the RMS norm, the step factor
//! `safety · err^(−1/(q+1))` with q the lower order, bounded below and above
//! (and not above 1 right after a rejection), Hairer's initial-step heuristic,
//! a step budget, and a step-size floor of 10 ulp of t.
//!
//! A method supplies its stages, its error norm, what it does when a step is
//! accepted (FSAL copy, the derivative at the new point, dense output) through
//! [`Pair`]; the driver [`integrate`] does the rest.

use crate::observer::DenseRef;
use crate::stage::{AsCompiled, Row, Runner};
use crate::system::eval;
use crate::work::Work;
use crate::{Observer, OdeError, Options, Stats, StepView, System};

/// One embedded Runge–Kutta pair, as the driver sees it.
///
/// On entry to [`Pair::stages`], stage 0 (`w.k[..dim]`) holds f(t, y).
pub(crate) trait Pair {
    /// Order q of the error estimate: the step factor goes as err^(−1/(q+1)),
    /// and Hairer's initial step uses the exponent 1/(q+1) too.
    fn err_order(&self) -> f64;
    /// Default (smallest, largest) step-size factor.
    fn factor_bounds(&self) -> (f64, f64);
    /// Computes the stages of a step of size `h` from (t, y) and the candidate
    /// state into `w.y_new`; returns the number of evaluations.
    /// Its stage sums run through `X`.
    fn stages<const DIM: usize, S: System + ?Sized, X: Runner>(
        &self,
        w: &mut Work,
        sys: &mut S,
        t: f64,
        y: &[f64],
        h: f64,
    ) -> Result<usize, OdeError<S::Stop>>;
    /// The scaled error norm of the step just computed (`w.scale` is set),
    /// for each of K interleaved lanes: lane l's components are `i·K + l`
    /// (see [`crate::LaneIntegrator`]), and its norm is the method's own over
    /// them, as if that lane were solved alone. K = 1 is the whole state.
    fn errors<const DIM: usize, const K: usize>(&self, w: &Work, h: f64) -> [f64; K];
    /// Whether what [`Pair::stages`] computed at the new point besides
    /// `y_new` (the FSAL stage) is finite.
    fn new_point_finite<const DIM: usize>(&self, w: &Work) -> bool;
    /// The step passed the error test: evaluate what the next step needs
    /// at the new point (not after the `last` step, unless for dense output),
    /// and the continuous extension if `dense`. Returns false if the derivative
    /// at the new point is not finite: the driver then refuses the step.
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
    ) -> Result<bool, OdeError<S::Stop>>;
    /// The continuous extension [`Pair::accept`] built.
    fn dense<'a>(&self, w: &'a Work, h: f64) -> DenseRef<'a>;
    /// Makes f(t_new, y_new) stage 0 for the next step (not after the last).
    fn advance<const DIM: usize>(&self, w: &mut Work, last: bool);
}

/// The stages of an FSAL pair: stage s = 1 … `last` at y + h Σ_j a_sj k_j
/// (component by component, no copy), the last one being the new point,
/// written into `w.y_new`, with its derivative in stage `last`. `row(s)`
/// gives c_s and the first s entries of row s of A. Returns `last`.
#[inline(always)]
pub(crate) fn fsal_stages<'r, const DIM: usize, S: System + ?Sized, X: Runner>(
    w: &mut Work,
    sys: &mut S,
    t: f64,
    y: &[f64],
    h: f64,
    last: usize,
    row: impl Fn(usize) -> (f64, &'r [f64]),
) -> Result<usize, OdeError<S::Stop>> {
    let n = w.n::<DIM>();
    for s in 1..=last {
        let (cs, arow) = row(s);
        let (done, rest) = w.k.split_at_mut(s * n);
        let target: &mut [f64] = if s == last {
            &mut w.y_new[..n]
        } else {
            &mut w.y_tmp[..n]
        };
        // a compile-time dimension sums in registers; else stage by stage
        // over contiguous rows, so the inner loops run over the n
        // components; the sums are in the order j = 0, 1, …, and a zero
        // coefficient (past the first) adds nothing
        if DIM > 0 {
            X::stage_sum::<DIM>(target, y, h, Row::Dense(arow), done);
        } else {
            let out = &mut target[..n];
            let stage = |j: usize| &done[j * n..(j + 1) * n];
            for (o, &kv) in out.iter_mut().zip(stage(0)) {
                *o = arow[0] * kv;
            }
            for (j, &a) in arow.iter().enumerate().skip(1) {
                if a != 0.0 {
                    for (o, &kv) in out.iter_mut().zip(stage(j)) {
                        *o += a * kv;
                    }
                }
            }
            for (o, &yv) in out.iter_mut().zip(&y[..n]) {
                *o = yv + h * *o;
            }
        }
        eval(sys, t + cs * h, target, &mut rest[..n])?;
    }
    Ok(last)
}

/// The RMS error norm of K interleaved lanes (one for a single solve):
/// h Σ_j e_j k_j over the terms of `row`, in the mixed scale `w.scale`, each
/// lane over its own components `i·K + l` (see [`crate::LaneIntegrator`]).
/// The norm of Dopri5 and of the Verner pairs.
#[inline(always)]
pub(crate) fn rms_errors<const DIM: usize, const K: usize>(
    w: &Work,
    h: f64,
    row: Row<'_>,
) -> [f64; K] {
    let n = w.n::<DIM>();
    let mut sum = [0.0; K];
    for i in (0..n / K).map(|c| c * K) {
        let mut e = [0.0; K];
        let mut add = |j: usize, c: f64| {
            let k = &w.k[j * n + i..j * n + i + K];
            for l in 0..K {
                e[l] += c * k[l];
            }
        };
        match row {
            Row::Sparse(terms) => terms.iter().for_each(|&(j, c)| add(j, c)),
            Row::Dense(a) => a.iter().enumerate().for_each(|(j, &c)| add(j, c)),
        }
        for l in 0..K {
            let r = h * e[l] / w.scale[i + l];
            sum[l] += r * r;
        }
    }
    sum.map(|s| (s / (n / K) as f64).sqrt())
}

/// Hairer's initial step (Solving ODE I, §II.4); stage 0 holds f(t0, y0),
/// stage 1 is scratch. The state is K interleaved lanes (component i of the
/// system at `i·K..`, see [`crate::LaneIntegrator`]; K = 1 for one solve),
/// and the norms run over all of them.
pub(crate) fn initial_step<const DIM: usize, const K: usize, S: System + ?Sized>(
    w: &mut Work,
    sys: &mut S,
    t0: f64,
    y: &[f64],
    t1: f64,
    opts: &Options,
    order: f64,
    stats: &mut Stats,
) -> Result<f64, OdeError<S::Stop>> {
    let n = w.n::<DIM>();
    let span = t1 - t0;
    let (f0, rest) = w.k.split_at_mut(n);
    let f1 = &mut rest[..n];
    let rms = |v: &mut dyn Iterator<Item = f64>| (v.map(|x| x * x).sum::<f64>() / n as f64).sqrt();
    for i in 0..n {
        w.scale[i] = opts.atol.get(i / K) + y[i].abs() * opts.rtol;
    }
    let sc = &w.scale;
    let d0 = rms(&mut (0..n).map(|i| y[i] / sc[i]));
    let d1 = rms(&mut (0..n).map(|i| f0[i] / sc[i]));
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    }
    .min(span);
    for i in 0..n {
        w.y_tmp[i] = y[i] + h0 * f0[i];
    }
    eval(sys, t0 + h0, &w.y_tmp, f1)?;
    stats.evaluations += 1;
    let d2 = rms(&mut (0..n).map(|i| (f1[i] - f0[i]) / sc[i])) / h0;
    let h1 = if d1 <= 1e-15 && d2 <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(1.0 / (order + 1.0))
    };
    let h = (100.0 * h0).min(h1).min(span).min(opts.max_step);
    Ok(if h.is_finite() && h > 0.0 {
        h
    } else {
        span.min(opts.max_step)
    })
}

/// The step-size factors of [`integrate`] and the lane driver: after an
/// accepted step `safety · err^(−1/(q+1))` up to the largest factor (not above
/// 1 right after a rejection) and the largest step; after a rejection the same
/// down to the smallest factor (the smallest outright when the step was not
/// finite).
pub(crate) struct StepControl {
    exponent: f64,
    min_factor: f64,
    max_factor: f64,
    safety: f64,
    max_step: f64,
}

impl StepControl {
    pub(crate) fn new<P: Pair>(pair: &P, opts: &Options) -> Self {
        let (min_factor, max_factor) = pair.factor_bounds();
        Self {
            exponent: -1.0 / (pair.err_order() + 1.0),
            min_factor: opts.min_factor.unwrap_or(min_factor),
            max_factor: opts.max_factor.unwrap_or(max_factor),
            safety: opts.safety,
            max_step: opts.max_step,
        }
    }

    /// The next step after an accepted step `h` of error `err`.
    pub(crate) fn after_accept(&self, h: f64, err: f64, rejected: bool) -> f64 {
        let mut factor = if err == 0.0 {
            self.max_factor
        } else {
            self.max_factor.min(self.safety * err.powf(self.exponent))
        };
        if rejected {
            factor = factor.min(1.0);
        }
        (h * factor).min(self.max_step)
    }

    /// The retry after a rejected step `h` of error `err`.
    pub(crate) fn after_reject(&self, h: f64, err: f64, not_finite: bool) -> f64 {
        let factor = if not_finite {
            self.min_factor
        } else {
            self.min_factor.max(self.safety * err.powf(self.exponent))
        };
        h * factor
    }
}

/// Integrates from (t0, y) to t1 with `pair` under `opts` (already validated).
pub(crate) fn integrate<const DIM: usize, P: Pair, S: System + ?Sized, O: Observer + ?Sized>(
    pair: &P,
    w: &mut Work,
    sys: &mut S,
    t0: f64,
    y: &mut [f64],
    t1: f64,
    opts: &Options,
    obs: &mut O,
) -> Result<Stats, OdeError<S::Stop>> {
    #[cfg(test)]
    crate::sizes::CHOSEN.with(|c| c.set(Some(DIM)));
    let n = w.n::<DIM>();
    let err_order = pair.err_order();
    let control = StepControl::new(pair, opts);
    let want_dense = obs.wants_dense();
    let mut stats = Stats::default();

    eval(sys, t0, y, &mut w.k[..n])?;
    stats.evaluations += 1;
    if w.k[..n].iter().any(|v| !v.is_finite()) {
        return Err(OdeError::NonFinite { t: t0 });
    }
    let mut h = match opts.first_step {
        Some(h) => h.min(t1 - t0),
        None => initial_step::<DIM, 1, S>(w, sys, t0, y, t1, opts, err_order, &mut stats)?,
    };
    let mut t = t0;
    let mut attempts = 0usize;
    let mut last_nan = false;
    while t < t1 {
        let min_step = 10.0 * (t.next_up() - t);
        let mut rejected = false;
        loop {
            attempts += 1;
            if attempts > opts.max_steps {
                return Err(OdeError::StepBudget {
                    t,
                    max_steps: opts.max_steps,
                });
            }
            if h < min_step {
                return Err(if last_nan {
                    OdeError::NonFinite { t }
                } else {
                    OdeError::StepSizeUnderflow { t, h }
                });
            }
            let mut t_new = t + h;
            if t_new > t1 {
                t_new = t1;
            }
            let hh = t_new - t;
            stats.evaluations += pair.stages::<DIM, S, AsCompiled>(w, sys, t, y, hh)?;
            for i in 0..n {
                w.scale[i] = opts.atol.get(i) + y[i].abs().max(w.y_new[i].abs()) * opts.rtol;
            }
            let [err] = pair.errors::<DIM, 1>(w, hh);
            last_nan = err.is_nan()
                || w.y_new.iter().any(|v| !v.is_finite())
                || !pair.new_point_finite::<DIM>(w);
            let last = t_new >= t1;
            if !last_nan
                && err < 1.0
                && pair.accept::<DIM, S>(w, sys, t, y, hh, want_dense, last, &mut stats)?
            {
                stats.accepted += 1;
                obs.step(&StepView {
                    t_old: t,
                    t: t_new,
                    y_old: y,
                    y: &w.y_new,
                    dense: want_dense.then(|| pair.dense(w, hh)),
                });
                y.copy_from_slice(&w.y_new);
                pair.advance::<DIM>(w, last);
                t = t_new;
                h = control.after_accept(hh, err, rejected);
                break;
            } else {
                // a step that passed the error test but whose derivative at the
                // new point is not finite is refused like a NaN step
                last_nan |= err < 1.0;
                h = control.after_reject(hh, err, last_nan);
                rejected = true;
                stats.rejected += 1;
            }
        }
    }
    Ok(stats)
}
