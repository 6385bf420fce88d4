//! The routes of the self-motion loop under joint bounds: the runs of
//! consecutive starts on the loop from which a closed motion inside the
//! bounds exists. Limits can carve the loop into several; the least cost
//! of each is a constrained local optimum of its own, and the fully
//! periodic optimum inside the bounds is the least of them.

/// One route: a run of consecutive starts walked on the self-motion loop,
/// each with a closed motion inside the bounds.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct Route {
    /// where it begins along the loop: the arc length in joint space (rad)
    /// from the free periodic optimum's start, in the walk's direction,
    /// negative for a route through that start
    pub from: f64,
    /// where it ends, as `from` (≥ `from`)
    pub to: f64,
    /// the starts walked on it
    pub starts: usize,
    /// the least cost among them (before the refinement between starts)
    pub least_cost: f64,
}

/// The routes of a walk whose start i (at arc length i·step) has cost
/// `costs[i]`, infinite where there is no motion inside, `closed` when its
/// last start is followed by its first; and the route of each start.
/// Routes are ordered by `from`.
pub(crate) fn routes_of(
    costs: &[f64],
    step: f64,
    closed: bool,
) -> (Vec<Route>, Vec<Option<usize>>) {
    let len = costs.len();
    let mut of = vec![None; len];
    // an open walk: as a closed one with a gap after its last start
    if !closed {
        let mut padded = costs.to_vec();
        padded.push(f64::INFINITY);
        let (routes, of) = routes_of(&padded, step, true);
        return (routes, of[..len].to_vec());
    }
    let Some(gap) = (0..len).find(|&i| !costs[i].is_finite()) else {
        if len == 0 {
            return (vec![], of);
        }
        let least = costs.iter().copied().fold(f64::INFINITY, f64::min);
        let route = Route {
            from: 0.0,
            to: (len - 1) as f64 * step,
            starts: len,
            least_cost: least,
        };
        return (vec![route], vec![Some(0); len]);
    };
    // the runs, from the first start after a gap once round the loop
    let mut runs: Vec<Vec<usize>> = vec![];
    let mut open = false;
    for k in 1..=len {
        let i = (gap + k) % len;
        if !costs[i].is_finite() {
            open = false;
        } else if open {
            runs.last_mut().expect("open").push(i);
        } else {
            runs.push(vec![i]);
            open = true;
        }
    }
    // through the walk's start: its first starts lie before it, at
    // negative lengths
    let out: Vec<Route> = runs
        .iter()
        .map(|run| {
            let (first, last) = (run[0], run[run.len() - 1]);
            let from = if first > last {
                first as f64 - len as f64
            } else {
                first as f64
            };
            Route {
                from: from * step,
                to: last as f64 * step,
                starts: run.len(),
                least_cost: run.iter().map(|&i| costs[i]).fold(f64::INFINITY, f64::min),
            }
        })
        .collect();
    let mut order: Vec<usize> = (0..out.len()).collect();
    order.sort_by(|&a, &b| out[a].from.total_cmp(&out[b].from));
    for (rank, &o) in order.iter().enumerate() {
        for &i in &runs[o] {
            of[i] = Some(rank);
        }
    }
    let sorted = order.iter().map(|&o| out[o].clone()).collect();
    (sorted, of)
}

#[cfg(test)]
mod tests {
    use super::*;

    const X: f64 = f64::INFINITY;

    #[test]
    fn runs_of_a_closed_walk() {
        // a route through the walk's start (starts 5, 0, 1) and one between
        let (routes, of) = routes_of(&[1.0, 2.0, X, 4.0, X, 0.5], 0.1, true);
        assert_eq!(routes.len(), 2);
        let through = &routes[0];
        assert!((through.from + 0.1).abs() < 1e-12 && (through.to - 0.1).abs() < 1e-12);
        assert_eq!((through.starts, through.least_cost), (3, 0.5));
        let between = &routes[1];
        assert!((between.from - 0.3).abs() < 1e-12 && between.to == between.from);
        assert_eq!((between.starts, between.least_cost), (1, 4.0));
        assert_eq!(of, vec![Some(0), Some(0), None, Some(1), None, Some(0)]);
        // the whole loop one route; none at all
        let (all, of) = routes_of(&[3.0, 1.0, 2.0], 0.5, true);
        assert_eq!(all.len(), 1);
        assert_eq!((all[0].from, all[0].to, all[0].least_cost), (0.0, 1.0, 1.0));
        assert_eq!(of, vec![Some(0); 3]);
        let (none, of) = routes_of(&[X, X], 0.5, true);
        assert!(none.is_empty() && of == vec![None, None]);
        // a walk that did not close: its ends are separate routes
        let (open, of) = routes_of(&[1.0, X, 2.0, 3.0], 0.1, false);
        assert_eq!(open.len(), 2);
        assert_eq!((open[0].from, open[0].starts), (0.0, 1));
        assert!((open[1].from - 0.2).abs() < 1e-12 && (open[1].to - 0.3).abs() < 1e-12);
        assert_eq!(of, vec![Some(0), None, Some(1), Some(1)]);
    }
}
