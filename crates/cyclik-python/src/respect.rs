//! The joint limits of Python's results: respect applied to the extremals
//! and to the fully periodic optimum as the command line applies it.

use crate::errors::value_error;
use crate::motion::Motion;
use crate::results::{Extremal, PeriodicSolution};
use ::cyclik::periodic::human;
use ::cyclik::{Algorithms, SpecProblem, StartInfo};
use pyo3::prelude::*;

/// The extremals as returned: under respect, each that leaves the limits
/// replaced by the least-cost closed motion inside them from it.
pub(crate) fn respected_extremals(
    py: Python<'_>,
    p: &SpecProblem,
    info: &StartInfo,
    found: &[::cyclik::Extremal],
) -> PyResult<Vec<Extremal>> {
    py.detach(|| {
        // under respect, an extremal that leaves the limits becomes the
        // least-cost closed motion inside them from it (as solve does);
        // one no motion inside was found from stays free, its violation
        // shown, and is not the global one
        let mut out = Vec::with_capacity(found.len());
        for e in found {
            let mut e = e.clone();
            let (motion, free_cost, inside) =
                match ::cyclik::bounds::respect_limits(p, info, &e.shot.mu)? {
                    Some(::cyclik::bounds::Respected::Inside(w)) => {
                        let free_cost = e.shot.cost;
                        e.shot = p.shot_within(&w.mu, &w.arcs)?;
                        (
                            Motion::new(p, &w.mu, info).with_arcs(w.arcs),
                            Some(free_cost),
                            true,
                        )
                    }
                    Some(::cyclik::bounds::Respected::Reached(_)) => {
                        (Motion::new(p, &e.shot.mu, info), None, false)
                    }
                    None => (Motion::new(p, &e.shot.mu, info), None, true),
                };
            out.push((e, motion.measured(info, free_cost)?, inside));
        }
        let least = out
            .iter()
            .filter(|o| o.2)
            .map(|o| o.0.shot.cost)
            .fold(f64::INFINITY, f64::min);
        Ok::<_, ::cyclik::Error>(
            out.into_iter()
                .map(|(mut e, m, inside)| {
                    e.global = inside && e.shot.cost == least;
                    Extremal::new(&e, m)
                })
                .collect(),
        )
    })
    .map_err(value_error)
}

/// The converged fully periodic optimum `s` as returned: under respect, the
/// least-cost periodic motion inside the limits when it leaves them.
pub(crate) fn respected_periodic(
    py: Python<'_>,
    p: &SpecProblem,
    info: &StartInfo,
    s: &::cyclik::PeriodicSolution,
    global_search: bool,
    motion: Motion,
) -> PyResult<PeriodicSolution> {
    // under respect, the least-cost periodic motion inside the limits
    // when the free one leaves them
    let inside = py
        .detach(|| {
            let from = p.with_start(&s.shot.q0)?;
            let mu: Vec<f64> = from.start().null().mul_t(&s.shot.qd0)[..p.redundancy()]
                .iter()
                .map(|v| -v)
                .collect();
            ::cyclik::bounds::respect_periodic(&from, info, &mu)
        })
        .map_err(value_error)?;
    match inside {
        None => {
            let motion = py
                .detach(|| motion.measured(info, None))
                .map_err(value_error)?;
            Ok(PeriodicSolution::new(s, global_search, motion))
        }
        Some(::cyclik::bounds::PeriodicRespected::Inside(b)) => {
            let (q, m, w) = *b;
            let arcs = w.within.arcs.clone();
            let mut c = s.clone();
            c.shot = q
                .shot_within(&m, &arcs)
                .map_err(|e| value_error(::cyclik::Error::from(e)))?;
            c.alpha = vec![];
            let motion = py
                .detach(|| {
                    Motion::new(&q, &m, info)
                        .with_arcs(arcs)
                        .measured(info, Some(s.shot.cost))
                })
                .map_err(value_error)?;
            Ok(PeriodicSolution::new(&c, global_search, motion).respected())
        }
        Some(::cyclik::bounds::PeriodicRespected::Reached(r)) => {
            Err(pyo3::exceptions::PyRuntimeError::new_err(format!(
                "no fully periodic motion inside the joint limits was found: of {} starts tried on the self-motion set, {} lie inside the limits and none gave a closed motion inside (the free optimum costs {}); limits='report' returns the free motion with its violation",
                r.points,
                r.inside,
                human(s.shot.cost)
            )))
        }
    }
}
