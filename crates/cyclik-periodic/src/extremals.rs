//! Every periodic extremal of a scalar μ (beyond the paper): sample Nᵀe,
//! bracket its sign changes, refine each inside its bracket by Chandrupatla's
//! method on plain shots.

use crate::bracket::Bracket;
use crate::shot::{Shot, ShotOptions, shoot, shoot_by};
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
/// `samples` points (in lanes), each sign change of Nᵀe bracketed and refined
/// inside its bracket by Chandrupatla's method (inverse quadratic
/// interpolation, the first step through a neighbouring sample; plain shots,
/// no sensitivities), the refinements with H above `h_tol`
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
    // the sampling in lanes; the refinement with the same method
    let shots = crate::sweep::sample_shots(problem, &mus);
    let g: Vec<Option<f64>> = shots
        .iter()
        .map(|s| s.as_ref().ok().map(|s| s.nte[0]))
        .collect();
    // sample i with its value; none past either end or for a failed shot
    let at = |i: usize| Some((*mus.get(i)?, (*g.get(i)?)?));
    let mut brackets = vec![];
    for i in 0..samples - 1 {
        let (Some(a), Some(b)) = (at(i), at(i + 1)) else {
            continue;
        };
        if a.1 == 0.0 || a.1.signum() != b.1.signum() {
            // a neighbouring sample beyond a or b, for the first interpolation
            let outer = i.checked_sub(1).and_then(at).or_else(|| at(i + 2));
            brackets.push((i, a, b, outer));
        }
    }
    let found: Vec<Shot> = brackets
        .par_iter()
        .filter_map(|&(i, a, b, outer)| {
            // a sample already at the zero is the extremal
            for (k, end) in [(i, a), (i + 1, b)] {
                match &shots[k] {
                    Ok(s) if s.h <= h_tol => return Some(s.clone()),
                    _ if end.1 == 0.0 => return None,
                    _ => {}
                }
            }
            refine_in_bracket(problem, Bracket::new(a, b, outer, 1e-14), h_tol)
        })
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

/// The zero of Nᵀe in the bracket (Chandrupatla's method on plain shots with
/// the sampling method, at most 60), or `None` when a shot fails or the
/// bracket collapses with H above `h_tol` (a maximum of H or a jump).
fn refine_in_bracket<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mut bracket: Bracket,
    h_tol: f64,
) -> Option<Shot> {
    let method = problem.sampling_method();
    for _ in 0..60 {
        let mu = bracket.next();
        let s = shoot_by(
            problem,
            problem.start(),
            &[mu],
            ShotOptions::default(),
            method,
        )
        .ok()?;
        if s.h <= h_tol {
            return Some(s);
        }
        if !bracket.feed(s.nte[0]) {
            return None;
        }
    }
    None
}
