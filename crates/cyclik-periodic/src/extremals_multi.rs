//! The periodic extremals of a vector μ (redundancy above 1): no bracket
//! holds a zero of Nᵀe in more than one dimension, so H = ½‖Nᵀe‖² is
//! sampled over the cube [lo, hi]ᵏ (a Halton set), and Newton runs from the
//! μ = 0 (where a solve starts), the cube's centre and the lowest samples,
//! spread apart; its distinct
//! zeros inside the cube are the extremals found. Unlike the brackets of a
//! scalar μ this can miss a zero that no seed leads to: the result says how
//! many seeds it took.

use crate::newton::solve_newton;
use crate::search::SearchOptions;
use crate::shot::{Shot, ShotOptions, shoot_by};
use crate::{Metric, PeriodicError, Problem, Task};
use cyclik_kinematics::Chain;
use rayon::prelude::*;

/// The most shots of one seed's Newton solve (each with its sensitivities).
const SEED_SHOTS: usize = 20;

/// The first primes: the bases of the Halton set, one per coordinate of μ.
const PRIMES: [usize; 8] = [2, 3, 5, 7, 11, 13, 17, 19];

/// The i-th point of the Halton set in [0, 1)ᵏ (the radical inverse of
/// i + 1 in the first k primes).
pub(crate) fn halton(i: usize, k: usize) -> Vec<f64> {
    PRIMES[..k]
        .iter()
        .map(|&b| {
            let (mut f, mut r, mut n) = (1.0, 0.0, i + 1);
            while n > 0 {
                f /= b as f64;
                r += f * (n % b) as f64;
                n /= b;
            }
            r
        })
        .collect()
}

/// The distinct zeros of Nᵀe in [lo, hi]ᵏ found by Newton from at most
/// `seeds` starts: μ = 0 when inside, the centre, then of `samples` Halton
/// points the lowest H first, each more than two sample spacings
/// ((hi − lo)/samples^(1/k), at most a quarter of hi − lo) from every start
/// taken before in some coordinate; a zero is kept when its H is at most
/// `h_tol` (refined to `target`) and it lies in the cube, duplicates (μ
/// within 1e-6·(1 + |μ|) in every coordinate) merged, sorted by μ
/// lexicographically. Every shot is held to a step budget of 20 motions
/// from the centre (at least 1000). Returns them with the starts run.
pub(crate) fn extremals_multi<C: Chain + Clone, T: Task + Clone, K: Metric + Clone>(
    problem: &Problem<C, T, K>,
    (lo, hi): (f64, f64),
    samples: usize,
    seeds: usize,
    (h_tol, target): (f64, f64),
) -> Result<(Vec<Shot>, Starts), PeriodicError> {
    let k = problem.redundancy();
    let method = problem.sampling_method();
    let centre = vec![0.5 * (lo + hi); k];
    // every shot within a step budget of 20 motions from the centre (at
    // least 1000), as the global periodic search's seeds: a sample or a
    // Newton start far out, where a motion can take a hundred times the
    // steps, fails fast instead of taking the search's time
    let budget = match shoot_by(
        problem,
        problem.start(),
        &centre,
        ShotOptions::default(),
        method,
    ) {
        Ok(free) => (20 * (free.stats.accepted + free.stats.rejected)).max(1000),
        Err(_) => problem.max_steps(),
    };
    let problem = &problem.with_step_budget(budget);
    let point = |i: usize| -> Vec<f64> {
        halton(i, k)
            .into_iter()
            .map(|u| lo + (hi - lo) * u)
            .collect()
    };
    let mut sampled: Vec<(f64, Vec<f64>)> = (0..samples)
        .into_par_iter()
        .filter_map(|i| {
            let mu = point(i);
            let s = shoot_by(
                problem,
                problem.start(),
                &mu,
                ShotOptions::default(),
                method,
            );
            s.ok().filter(|s| s.h.is_finite()).map(|s| (s.h, mu))
        })
        .collect();
    let shot_samples = sampled.len();
    sampled.sort_by(|a, b| a.0.total_cmp(&b.0));
    // two sample spacings, but at most a quarter of the range: at high
    // redundancy two spacings span most of the cube, and no start would be
    // apart from μ = 0
    let spacing = (2.0 * (hi - lo) / (samples as f64).powf(1.0 / k as f64)).min(0.25 * (hi - lo));
    let apart = |a: &[f64], b: &[f64]| a.iter().zip(b).any(|(x, y)| (x - y).abs() > spacing);
    let seeds = seeds.max(1);
    // μ = 0 first (the minimum-norm velocity, where a solve starts), when
    // inside, then the centre, then the samples
    let mut starts: Vec<Vec<f64>> = vec![];
    let from_zero = lo <= 0.0 && 0.0 <= hi;
    if from_zero {
        starts.push(vec![0.0; k]);
    }
    let from_centre = starts.len() < seeds && starts.iter().all(|s| apart(s, &centre));
    if from_centre {
        starts.push(centre);
    }
    let mut from_samples = 0;
    for (_, mu) in sampled {
        if starts.len() >= seeds {
            break;
        }
        if starts.iter().all(|s| apart(s, &mu)) {
            starts.push(mu);
            from_samples += 1;
        }
    }
    let opts = SearchOptions::new(target).max_shots(SEED_SHOTS);
    let solved: Vec<Shot> = starts
        .par_iter()
        .filter_map(|mu0| solve_newton(problem, mu0, opts).ok())
        .map(|s| s.shot)
        .filter(|s| s.h <= h_tol && s.mu.iter().all(|m| (lo..=hi).contains(m)))
        .collect();
    let mut found: Vec<Shot> = vec![];
    for s in solved {
        let same = |f: &Shot| {
            f.mu.iter()
                .zip(&s.mu)
                .all(|(a, b)| (a - b).abs() < 1e-6 * (1.0 + b.abs()))
        };
        match found.iter_mut().find(|f| same(f)) {
            // the better closed of two of the same
            Some(f) if s.h < f.h => *f = s,
            Some(_) => {}
            None => found.push(s),
        }
    }
    found.sort_by(|a, b| {
        a.mu.iter()
            .zip(&b.mu)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    Ok((
        found,
        Starts {
            zero: from_zero,
            centre: from_centre,
            samples: from_samples,
            shot_samples,
        },
    ))
}

/// The Newton starts [`extremals_multi`] ran.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Starts {
    /// from μ = 0 (inside the cube)
    pub zero: bool,
    /// from the cube's centre (apart from μ = 0)
    pub centre: bool,
    /// from the lowest samples of H
    pub samples: usize,
    /// the samples whose shot gave an H
    pub shot_samples: usize,
}

#[cfg(test)]
mod tests {
    use super::halton;

    #[test]
    fn the_halton_set_is_the_radical_inverse_in_each_prime() {
        let close = |a: Vec<f64>, b: &[f64]| {
            assert!(
                a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-15),
                "{a:?} vs {b:?}"
            );
        };
        close(halton(0, 2), &[0.5, 1.0 / 3.0]);
        close(halton(1, 2), &[0.25, 2.0 / 3.0]);
        close(halton(2, 3), &[0.75, 1.0 / 9.0, 3.0 / 5.0]);
        // every point inside the unit cube, none twice
        let pts: Vec<Vec<f64>> = (0..500).map(|i| halton(i, 3)).collect();
        assert!(pts.iter().flatten().all(|u| (0.0..1.0).contains(u)));
        for (i, a) in pts.iter().enumerate() {
            assert!(pts[..i].iter().all(|b| b != a));
        }
    }
}
