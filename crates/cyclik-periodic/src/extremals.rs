//! Every periodic extremal of a scalar μ (beyond the paper): sample Nᵀe,
//! bracket its sign changes, refine each by a safeguarded Newton iteration.

use crate::shot::{Shot, ShotOptions, shoot, shoot_sensitive};
use crate::{Metric, PeriodicError, Problem, Task, default_h_tol, linspace};
use cyclik_kinematics::Chain;
use rayon::prelude::*;

/// One periodic extremal found by [`extremals`].
#[derive(Clone, Debug, PartialEq)]
pub struct Extremal {
    /// the converged shot (with its winding)
    pub shot: Shot,
    /// least cost of all found
    pub global: bool,
}

/// Options of [`extremals`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct ExtremalOptions {
    /// lower end of the μ range (`None`: −w, the manipulability at q0)
    pub lo: Option<f64>,
    /// upper end (`None`: +w)
    pub hi: Option<f64>,
    /// samples of Nᵀe over the range (at least 3)
    pub samples: usize,
    /// H tolerance of a refined zero (`None`: [`default_h_tol`])
    pub h_tol: Option<f64>,
}

impl Default for ExtremalOptions {
    /// [−w, w], 401 samples, the default H tolerance.
    fn default() -> Self {
        Self {
            lo: None,
            hi: None,
            samples: 401,
            h_tol: None,
        }
    }
}

impl ExtremalOptions {
    /// Over [lo, hi].
    pub fn range(mut self, lo: f64, hi: f64) -> Self {
        (self.lo, self.hi) = (Some(lo), Some(hi));
        self
    }
    /// With this many samples.
    pub fn samples(mut self, samples: usize) -> Self {
        self.samples = samples;
        self
    }
    /// With this H tolerance.
    pub fn h_tol(mut self, h_tol: f64) -> Self {
        self.h_tol = Some(h_tol);
        self
    }
}

/// Every periodic extremal for μ in [lo, hi] (redundancy 1): H sampled at
/// `samples` points, each sign change of Nᵀe bracketed and refined by a
/// bracket-safeguarded Newton iteration, the refinements with H above `h_tol`
/// (maxima of H, not zeros) dropped, duplicates merged, sorted by μ, and the
/// least cost labelled global.
pub fn extremals<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    opts: ExtremalOptions,
) -> Result<Vec<Extremal>, PeriodicError> {
    problem.require_scalar("extremals")?;
    let w = problem.start().manipulability();
    let (lo, hi) = (opts.lo.unwrap_or(-w), opts.hi.unwrap_or(w));
    let samples = opts.samples;
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(PeriodicError::BadValue {
            what: "extremal range width mu-max − mu-min",
            value: hi - lo,
            want: "finite and positive",
        });
    }
    if samples < 3 {
        return Err(PeriodicError::BadCount {
            what: "samples",
            value: samples,
            want: "at least 3",
        });
    }
    let h_tol = opts.h_tol.unwrap_or(default_h_tol(problem.tol()));
    let mus = linspace(lo, hi, samples);
    // the sampling in lanes, with the sampling method; the refinement below
    // with the problem's
    let g: Vec<Option<f64>> = crate::sweep::sample_shots(problem, &mus)
        .into_iter()
        .map(|s| s.ok().map(|s| s.nte[0]))
        .collect();
    let mut brackets = vec![];
    for i in 0..samples - 1 {
        if let (Some(a), Some(b)) = (g[i], g[i + 1])
            && (a == 0.0 || a.signum() != b.signum())
        {
            brackets.push((mus[i], a, mus[i + 1], b));
        }
    }
    let found: Vec<Shot> = brackets
        .par_iter()
        .filter_map(|&(a, fa, b, fb)| refine_in_bracket(problem, a, fa, b, fb, h_tol))
        .collect();
    let mut found = found;
    found.sort_by(|x, y| x.mu[0].total_cmp(&y.mu[0]));
    found.dedup_by(|x, y| (x.mu[0] - y.mu[0]).abs() < 1e-6 * (1.0 + y.mu[0].abs()));
    let best = found.iter().map(|s| s.cost).fold(f64::INFINITY, f64::min);
    found
        .into_iter()
        .map(|s| {
            let shot = shoot(problem, &s.mu, ShotOptions { winding: true })?;
            Ok(Extremal {
                global: s.cost == best,
                shot,
            })
        })
        .collect()
}

fn refine_in_bracket<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    fb: f64,
    h_tol: f64,
) -> Option<Shot> {
    let mut mu = if fa.abs() < fb.abs() { a } else { b };
    for _ in 0..60 {
        let s = shoot_sensitive(problem, problem.start(), &[mu]).ok()?;
        if s.shot.h <= h_tol {
            return Some(s.shot);
        }
        let f = s.shot.nte[0];
        // keep the sign change inside [a, b]
        if f.signum() == fa.signum() {
            a = mu;
            fa = f;
        } else {
            b = mu;
        }
        let slope = problem.start().null().mul_t(&s.dq1[0])[0];
        let newton = mu - f / slope;
        mu = if newton.is_finite() && newton > a.min(b) && newton < a.max(b) {
            newton
        } else {
            0.5 * (a + b)
        };
        if (b - a).abs() < 1e-14 * (1.0 + mu.abs()) {
            break;
        }
    }
    None
}
