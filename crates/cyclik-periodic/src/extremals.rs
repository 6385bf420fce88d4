//! Every periodic extremal in a μ range (beyond the paper): for a scalar μ,
//! sample Nᵀe, bracket its sign changes, refine each inside its bracket by
//! Chandrupatla's method on plain shots; for a vector μ, Newton from seeds
//! (`extremals_multi.rs`).

use crate::bracket::Bracket;
use crate::extremals_multi::extremals_multi;
use crate::shot::{Shot, ShotOptions, shoot, shoot_by};
use crate::{Metric, PeriodicError, Problem, Task, default_h_tol};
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
    /// the most Newton starts for a vector μ (redundancy above 1; at least 1)
    pub seeds: usize,
}

impl Default for ExtremalOptions {
    /// [−w, w], 401 samples, the default H tolerance, 16 Newton starts.
    fn default() -> Self {
        Self {
            lo: None,
            hi: None,
            samples: 401,
            h_tol: None,
            seeds: 16,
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
    /// With at most this many Newton starts for a vector μ.
    pub fn seeds(mut self, seeds: usize) -> Self {
        self.seeds = seeds;
        self
    }
}

/// How [`search_extremals`] looked for the extremals.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ExtremalMethod {
    /// a scalar μ: every sign change of Nᵀe between neighbouring samples
    /// bracketed and refined (this many brackets)
    Brackets {
        /// sign changes bracketed
        brackets: usize,
    },
    /// a vector μ (redundancy above 1): Newton from μ = 0, the cube's centre
    /// and the lowest samples of H spread apart; a zero no start leads to is
    /// missed
    NewtonFromSeeds {
        /// Newton solves run
        seeds: usize,
        /// one of them from μ = 0 (inside the cube)
        from_zero: bool,
        /// one from the cube's centre (apart from μ = 0)
        from_centre: bool,
        /// the samples whose shot gave an H (the others failed)
        samples_shot: usize,
    },
}

/// The extremals [`search_extremals`] found, and how it looked for them.
#[derive(Clone, Debug, PartialEq)]
pub struct ExtremalSearch {
    /// sorted by μ (lexicographically for a vector μ), the least cost
    /// labelled global
    pub extremals: Vec<Extremal>,
    /// brackets of a scalar μ or Newton's starts for a vector one
    pub method: ExtremalMethod,
}

/// Every periodic extremal for μ in [lo, hi] ([`search_extremals`] without
/// how it looked).
pub fn extremals<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    opts: ExtremalOptions,
) -> Result<Vec<Extremal>, PeriodicError> {
    search_extremals(problem, opts).map(|s| s.extremals)
}

/// Every periodic extremal for μ in [lo, hi] (in every coordinate of μ).
///
/// Redundancy 1: H sampled at `samples` points (in lanes), each sign change
/// of Nᵀe bracketed and refined inside its bracket by Chandrupatla's method
/// (inverse quadratic interpolation, the first step through a neighbouring
/// sample; plain shots, no sensitivities), the refinements with H above
/// `h_tol` (maxima of H, not zeros) dropped, duplicates merged, sorted by μ.
/// Redundancy above 1: H sampled at `samples` Halton points of the cube,
/// Newton from μ = 0, its centre and the lowest samples spread apart (at most
/// `opts.seeds` starts), the zeros inside the cube kept (`extremals_multi.rs`).
/// The least cost is labelled global.
pub fn search_extremals<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    opts: ExtremalOptions,
) -> Result<ExtremalSearch, PeriodicError> {
    let w = problem.start().manipulability();
    let (lo, hi) = (opts.lo.unwrap_or(-w), opts.hi.unwrap_or(w));
    let samples = opts.samples;
    if !(lo.is_finite() && hi.is_finite() && lo < hi && (hi - lo).is_finite()) {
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
    // refined as far as a solve closes its motion (never looser than h_tol)
    let target = crate::closing_h_tol(problem.tol()).min(h_tol);
    let (found, method) = if problem.redundancy() > 1 {
        let (found, st) = extremals_multi(problem, (lo, hi), samples, opts.seeds, (h_tol, target))?;
        let seeds = usize::from(st.zero) + usize::from(st.centre) + st.samples;
        let method = ExtremalMethod::NewtonFromSeeds {
            seeds,
            from_zero: st.zero,
            from_centre: st.centre,
            samples_shot: st.shot_samples,
        };
        (found, method)
    } else {
        let brackets = brackets(problem, lo, hi, samples, target);
        let method = ExtremalMethod::Brackets {
            brackets: brackets.len(),
        };
        let mut found: Vec<Shot> = brackets
            .par_iter()
            .filter_map(|b| {
                // a sample already at the zero is the extremal
                for (zero, g) in &b.ends {
                    match zero {
                        Some(s) => return Some(s.clone()),
                        None if *g == 0.0 => return None,
                        None => {}
                    }
                }
                refine_in_bracket(
                    problem,
                    Bracket::new(b.a, b.b, b.outer, 1e-14),
                    h_tol,
                    target,
                )
            })
            .collect();
        found.sort_by(|x, y| x.mu[0].total_cmp(&y.mu[0]));
        found.dedup_by(|x, y| (x.mu[0] - y.mu[0]).abs() < 1e-6 * (1.0 + y.mu[0].abs()));
        (found, method)
    };
    let best = found.iter().map(|s| s.cost).fold(f64::INFINITY, f64::min);
    let extremals = found
        .into_iter()
        .map(|s| {
            let shot = shoot(problem, &s.mu, ShotOptions { winding: true })?;
            Ok(Extremal {
                global: s.cost == best,
                shot,
            })
        })
        .collect::<Result<_, PeriodicError>>()?;
    Ok(ExtremalSearch { extremals, method })
}

/// Samples computed at a time: memory does not grow with `samples` (a
/// multiple of the lane width, so that the lanes group the samples as one
/// call over all of them would).
const SAMPLE_CHUNK: usize = crate::lanes::LANES * 1024;

/// A sampled μ: its Nᵀe (`None` for a failed shot), and its shot when it is
/// already a zero (H at most the refinement's target).
struct Sample {
    mu: f64,
    g: Option<f64>,
    zero: Option<Shot>,
}

/// A sign change of Nᵀe between neighbouring samples a and b, with a
/// neighbouring sample beyond them for the first interpolation, and each
/// end's shot when it is already a zero.
struct Found {
    a: (f64, f64),
    b: (f64, f64),
    outer: Option<(f64, f64)>,
    ends: [(Option<Shot>, f64); 2],
}

/// The brackets of the sign changes of Nᵀe over `samples` equally spaced μ
/// in [lo, hi] ([`crate::linspace`]'s values), sampled in lanes
/// [`SAMPLE_CHUNK`] at a time and kept only as long as a bracket may need
/// them.
fn brackets<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    lo: f64,
    hi: f64,
    samples: usize,
    zero_tol: f64,
) -> Vec<Found> {
    let mu_at = |k: usize| crate::linspace_at(lo, hi, samples, k);
    let mut found = vec![];
    // samples base.. of the window; pairs from `next` on not yet examined
    let (mut window, mut base, mut next): (Vec<Sample>, usize, usize) = (vec![], 0, 0);
    let mut start = 0;
    while start < samples {
        let end = (start + SAMPLE_CHUNK).min(samples);
        let mus: Vec<f64> = (start..end).map(mu_at).collect();
        let shots = crate::sweep::sample_shots(problem, &mus);
        window.extend(mus.iter().zip(shots).map(|(&mu, s)| Sample {
            mu,
            g: s.as_ref().ok().map(|s| s.nte[0]),
            zero: s.ok().filter(|s| s.h <= zero_tol),
        }));
        start = end;
        let known = base + window.len();
        let at = |i: usize| {
            let s = window.get(i.checked_sub(base)?)?;
            Some((s.mu, s.g?))
        };
        // a pair needs the sample after it, unless it is the last pair
        while next + 1 < known && (next + 2 < known || known == samples) {
            let i = next;
            next += 1;
            let (Some(a), Some(b)) = (at(i), at(i + 1)) else {
                continue;
            };
            if a.1 == 0.0 || a.1.signum() != b.1.signum() {
                let outer = i.checked_sub(1).and_then(at).or_else(|| at(i + 2));
                let zero = |k: usize| window[k - base].zero.clone();
                found.push(Found {
                    a,
                    b,
                    outer,
                    ends: [(zero(i), a.1), (zero(i + 1), b.1)],
                });
            }
        }
        // the next pair may look one sample back
        let keep = next.saturating_sub(1).max(base);
        window.drain(..keep - base);
        base = keep;
    }
    found
}

/// The zero of Nᵀe in the bracket by Chandrupatla's method on plain shots
/// with the sampling method (at most 60), refined until H ≤ `target` (the
/// closing tolerance of [`crate::solve_closed`], so that an extremal is as
/// closed as a solve's) or until the bracket collapses; the best shot is kept
/// when its H ≤ `h_tol`. `None` when a shot fails or the bracket collapses
/// with H above `h_tol` (a maximum of H or a jump).
fn refine_in_bracket<C: Chain, T: Task, K: Metric>(
    problem: &Problem<C, T, K>,
    mut bracket: Bracket,
    h_tol: f64,
    target: f64,
) -> Option<Shot> {
    let method = problem.sampling_method();
    let mut best: Option<Shot> = None;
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
        if s.h <= target {
            return Some(s);
        }
        let g = s.nte[0];
        if s.h <= h_tol && best.as_ref().is_none_or(|b| s.h < b.h) {
            best = Some(s);
        }
        if !bracket.feed(g) {
            break;
        }
    }
    best
}
