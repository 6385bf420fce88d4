//! Joint limits respected: the least-cost closed motion of a fixed start
//! whose every joint stays inside its bounds (beyond the paper).
//!
//! A joint limit q_j ≤ u_j is a first-order state constraint: the cost's
//! integrand is strictly convex in q̇, so at the optimum q̇ is continuous
//! where the motion meets the limit, and on a boundary arc the joint rests
//! there (q̈_j = 0) while the others follow the Euler–Lagrange equation of
//! the arm with it locked ([`crate::held`]). A motion is then the start's μ
//! and its arcs ([`LimitArc`]: joint, side, entry and exit times), and the
//! conditions of the optimum are equations in them: the closure Nᵀe = 0 of
//! the free search, and at each entry q_j = u_j with q̇_j = 0 (tangency).
//! The exit times have no equation of their own; the closure fixes them.
//!
//! The search follows the bounds from where the unconstrained optimum
//! reaches (an arc of length zero at its peak) to the limits, in steps that
//! Newton's method (the Jacobian by forward differences) can follow, and
//! adds an arc for any joint the narrowed motion pushes out.
//! [`solve_within`] returns the result with its arcs; [`trajectory_within`]
//! samples it, [`accel_within`] gives q̈ on it.

use crate::bounds::excursions;
pub use crate::bounds::{JointBounds, LimitArc, Side};
use crate::broyden::{Carried, broyden};
use crate::held::HeldLagrange;
use crate::integrate::ode_error;
use crate::{Metric, PeriodicError, Problem, SearchOptions, Task, linspace};
use cyclik_kinematics::{Chain, ChainVisitor, Vector};
use cyclik_ode::{Integrator, NoObserver, Observer, Sampler};

/// Options of [`solve_within`].
#[derive(Clone, Debug)]
#[non_exhaustive]
pub struct WithinOptions {
    /// samples of the period on which excursions are found
    pub samples: usize,
    /// how many times arcs may be added for joints pushed out
    pub max_rounds: usize,
    /// the fewest fraction of the way to the bounds one continuation step
    /// may take before the search gives up
    pub min_step: f64,
    /// the fraction of the way a round tries when the whole way at once
    /// fails (each step that converges doubles the next, each that fails
    /// halves it)
    pub first_step: f64,
    /// the Newton iterations of each step (`max_iterations`: a step may
    /// take (1 + k)·max_iterations shots for k unknowns, as many as Newton
    /// with a Jacobian taken afresh every iteration)
    pub search: SearchOptions,
    /// the shots of the whole search (a Jacobian taken by differences costs
    /// k of them, a Broyden-updated one none), beyond which it gives up
    /// with what it reached
    pub max_shots: usize,
}

impl Default for WithinOptions {
    fn default() -> Self {
        Self {
            samples: 2001,
            max_rounds: 6,
            min_step: 1.0 / 512.0,
            first_step: 1.0 / 32.0,
            search: SearchOptions::default().max_iterations(12),
            max_shots: 2000,
        }
    }
}

/// A closed motion inside the bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct WithinSolution {
    /// the start's null-space parameter
    pub mu: Vec<f64>,
    /// the arcs on the bounds, by entry time
    pub arcs: Vec<LimitArc>,
    /// the cost r over the period
    pub cost: f64,
    /// ‖G‖∞ of the conditions (closure and tangency) at the result
    pub residual: f64,
    /// e = q(T) − q0
    pub e: Vec<f64>,
    /// the continuation steps taken
    pub steps: usize,
    /// the shots integrated
    pub shots: usize,
}

/// The furthest the search came when no motion inside was found.
#[derive(Clone, Debug, PartialEq)]
pub struct WithinReached {
    /// the fraction of the way from the unconstrained peaks to the bounds
    pub fraction: f64,
    /// the joint (0-based) that could not be brought inside
    pub joint: usize,
    /// its side
    pub side: Side,
    /// how far outside it still was
    pub excess: f64,
    /// the shots the search integrated before it gave up
    pub shots: usize,
}

/// The step budget of one trial motion of the search, in free motions'
/// steps: a trial that runs into a posture the locked arm cannot follow
/// fails within it, not the problem's whole budget (at least 1000 steps).
const STEPS_PER_FREE: usize = 20;

/// The state (q, q̇, r) of the motion from μ with `arcs`, integrated to T,
/// observed by `obs`, and the integrator's steps (accepted and rejected);
/// `at_enter[k]` receives the state at arc k's entry.
fn integrate_arcs<C: Chain, T: Task, K: Metric, O: Observer + ?Sized>(
    p: &Problem<C, T, K>,
    mu: &[f64],
    arcs: &[LimitArc],
    obs: &mut O,
    at_enter: &mut [Vec<f64>],
    budget: usize,
) -> Result<(Vec<f64>, usize), PeriodicError> {
    let n = p.chain().dof();
    let period = p.task().period();
    let qd0 = p.start().initial_velocity(mu);
    let mut y = vec![0.0; 2 * n + 1];
    y[..n].copy_from_slice(p.start().q0());
    y[n..2 * n].copy_from_slice(&qd0[..n]);
    let clamp = |t: f64| t.clamp(0.0, period);
    let mut cuts: Vec<f64> = vec![0.0, period];
    for a in arcs {
        cuts.push(clamp(a.enter));
        cuts.push(clamp(a.leave));
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let mut opts = p.ode_options();
    // a trial motion that runs into a posture the locked arm cannot follow
    // fails within this many steps, not the problem's whole budget
    opts.max_steps = opts.max_steps.min(budget);
    // the segments between the arcs' ends, on the fastest twin of the chain
    struct Run<'a, T: Task, K: Metric, O: Observer + ?Sized> {
        task: &'a T,
        cost: &'a crate::Cost<K>,
        method: cyclik_ode::Method,
        opts: cyclik_ode::Options,
        cuts: &'a [f64],
        arcs: &'a [LimitArc],
        y: &'a mut Vec<f64>,
        at_enter: &'a mut [Vec<f64>],
        obs: &'a mut O,
        period: f64,
    }
    impl<T: Task, K: Metric, O: Observer + ?Sized> ChainVisitor for Run<'_, T, K, O> {
        type Out = Result<usize, cyclik_ode::OdeError<crate::RhsFailure>>;
        fn visit<C2: Chain>(self, chain: &C2) -> Self::Out {
            let mut int = Integrator::new(self.method, self.y.len());
            let mut steps = 0;
            let clamp = |t: f64| t.clamp(0.0, self.period);
            for w in self.cuts.windows(2) {
                let (a, b) = (w[0], w[1]);
                for (k, arc) in self.arcs.iter().enumerate() {
                    if clamp(arc.enter) == a {
                        self.at_enter[k].clone_from(self.y);
                    }
                }
                // the joints resting on a bound over the whole segment
                let held = held_at(self.arcs, 0.5 * (a + b));
                let mut sys = HeldLagrange::new(chain, self.task, self.cost, &held);
                let y = &mut *self.y;
                let obs = &mut *self.obs;
                let mut o = self.opts.clone();
                o.max_steps = o.max_steps.saturating_sub(steps);
                let st =
                    crate::task::over_pieces(self.task, self.method, (a, b), &o, |t0, t1, o| {
                        int.integrate(&mut sys, t0, y, t1, o, obs)
                    })?;
                steps += st.accepted + st.rejected;
            }
            Ok(steps)
        }
    }
    let steps = p
        .chain()
        .with_twin(Run {
            task: p.task(),
            cost: p.cost(),
            method: p.method(),
            opts,
            cuts: &cuts,
            arcs,
            y: &mut y,
            at_enter,
            obs,
            period,
        })
        .map_err(|e| ode_error(e, n))?;
    for (k, arc) in arcs.iter().enumerate() {
        if clamp(arc.enter) == period {
            at_enter[k].clone_from(&y);
        }
    }
    Ok((y, steps))
}

/// The motion from μ with `arcs` sampled at `times` (ascending), its final
/// state and the integrator's steps.
fn sample_within<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    mu: &[f64],
    arcs: &[LimitArc],
    times: &[f64],
) -> Result<(Vec<Vec<f64>>, Vec<f64>, usize), PeriodicError> {
    p.check_mu(mu)?;
    let mut sampler = Sampler::new(times.to_vec());
    let mut at = vec![vec![]; arcs.len()];
    let (y, steps) = integrate_arcs(p, mu, arcs, &mut sampler, &mut at, p.max_steps())?;
    let mut out = sampler.values;
    out.resize(times.len(), y.clone());
    Ok((out, y, steps))
}

/// The states (q, q̇, r) at the ascending `times` of the motion from μ with
/// `arcs`.
pub fn trajectory_within<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    mu: &[f64],
    arcs: &[LimitArc],
    times: &[f64],
) -> Result<Vec<Vec<f64>>, PeriodicError> {
    sample_within(p, mu, arcs, times).map(|(states, _, _)| states)
}

/// The shot of the motion from μ with `arcs`: its start, end, e, Nᵀe, H,
/// cost, velocity mismatch and winding, as [`crate::shoot`] reports a free
/// motion's.
pub fn shot_within<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    mu: &[f64],
    arcs: &[LimitArc],
) -> Result<crate::Shot, PeriodicError> {
    p.check_mu(mu)?;
    let n = p.chain().dof();
    let mut at = vec![vec![]; arcs.len()];
    let (y, winding) = match p.chain().winding_joints() {
        Some((a, b)) => {
            let mut w = crate::WindingCounter::new(a, b);
            let (y, _) = integrate_arcs(p, mu, arcs, &mut w, &mut at, p.max_steps())?;
            (y, Some(w.turns()))
        }
        None => (
            integrate_arcs(p, mu, arcs, &mut NoObserver, &mut at, p.max_steps())?.0,
            None,
        ),
    };
    let qd0 = p.start().initial_velocity(mu);
    Ok(crate::shot::measure(
        p.start(),
        mu,
        &qd0[..n],
        &y,
        Default::default(),
        winding,
    ))
}

/// q̈ at (t, q, q̇) of a motion with `arcs`: the joints resting on a bound at
/// t held; `None` at a singular posture.
pub fn accel_within<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    arcs: &[LimitArc],
    t: f64,
    q: &[f64],
    qd: &[f64],
) -> Option<Vector> {
    let held = held_at(arcs, t);
    HeldLagrange::new(p.chain(), p.task(), p.cost(), &held)
        .accel(t, q, qd)
        .map(|(a, _, _)| a)
}

fn held_at(arcs: &[LimitArc], t: f64) -> Vec<usize> {
    let mut held: Vec<usize> = arcs
        .iter()
        .filter(|a| a.enter <= t && t < a.leave)
        .map(|a| a.joint)
        .collect();
    held.sort_unstable();
    held.dedup();
    held
}

/// The holding force of each arc at `samples` times inside it, signed so
/// that a true arc's is at least 0 (the smallest, per arc).
pub fn least_holding_force<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    mu: &[f64],
    arcs: &[LimitArc],
    samples: usize,
) -> Result<Vec<f64>, PeriodicError> {
    let mut out = vec![f64::INFINITY; arcs.len()];
    for (k, arc) in arcs.iter().enumerate() {
        let times: Vec<f64> = (1..=samples)
            .map(|i| arc.enter + (arc.leave - arc.enter) * i as f64 / (samples + 1) as f64)
            .collect();
        let states = trajectory_within(p, mu, arcs, &times)?;
        let n = p.chain().dof();
        for (&t, y) in times.iter().zip(&states) {
            let held = held_at(arcs, t);
            let h = held.iter().position(|&j| j == arc.joint).unwrap_or(0);
            if let Some((_, _, eta)) = HeldLagrange::new(p.chain(), p.task(), p.cost(), &held)
                .accel(t, &y[..n], &y[n..2 * n])
            {
                // the constraint force −η on the joint points outward at
                // a stationary point of the cost (the action's sign)
                out[k] = out[k].min(-arc.side.sign() * eta[h]);
            }
        }
    }
    Ok(out)
}

/// One arc to be found: its joint and side, and the bound it moves from
/// (where the motion reached when the arc was added) to its target.
#[derive(Clone, Copy, Debug)]
struct Target {
    joint: usize,
    side: Side,
    from: f64,
    to: f64,
}

impl Target {
    fn at(&self, s: f64) -> f64 {
        self.from + s * (self.to - self.from)
    }
}

/// The conditions G(z) at z = (μ, enter₁, leave₁, …): Nᵀe, then per arc
/// q_j(enter) − b and T·q̇_j(enter).
fn conditions<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    targets: &[Target],
    s: f64,
    z: &[f64],
    budget: usize,
) -> Result<Vec<f64>, PeriodicError> {
    let n = p.chain().dof();
    let r = p.redundancy();
    let period = p.task().period();
    let arcs = arcs_of(targets, &z[r..]);
    let mut at = vec![vec![0.0; 2 * n + 1]; arcs.len()];
    let (y, _) = integrate_arcs(p, &z[..r], &arcs, &mut NoObserver, &mut at, budget)?;
    let q0 = p.start().q0();
    let e: Vec<f64> = (0..n).map(|i| y[i] - q0[i]).collect();
    let null = p.start().null();
    let mut g: Vec<f64> = (0..r)
        .map(|c| (0..n).map(|i| null.cols[c][i] * e[i]).sum())
        .collect();
    for (t, st) in targets.iter().zip(&at) {
        g.push(st[t.joint] - t.at(s));
        g.push(period * st[n + t.joint]);
    }
    Ok(g)
}

fn arcs_of(targets: &[Target], times: &[f64]) -> Vec<LimitArc> {
    targets
        .iter()
        .zip(times.chunks(2))
        .map(|(t, w)| LimitArc {
            joint: t.joint,
            side: t.side,
            enter: w[0],
            leave: w[1],
        })
        .collect()
}

/// Solves G(z) = 0 from `z0` by Newton with the Jacobian carried in `jac`
/// (forward differences, then Broyden's updates: [`broyden`]); the result
/// when ‖G‖∞ ≤ `accept` (polished towards `polish` while steps descend) and
/// every arc leaves after it enters, with its ‖G‖∞.
#[allow(clippy::too_many_arguments)]
fn newton_at<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    targets: &[Target],
    s: f64,
    z0: &[f64],
    accept: (f64, f64),
    max_evals: usize,
    jac: &mut Carried,
    shots: &mut usize,
    budget: usize,
) -> Option<(Vec<f64>, f64)> {
    let r = p.redundancy();
    let period = p.task().period();
    // forward differences: at h = 1e-6 the integrator's own error (tol, not
    // smooth in z) bounds the accuracy as it bounds a central difference's
    let h: Vec<f64> = z0
        .iter()
        .enumerate()
        .map(|(c, z)| {
            if c < r {
                1e-6 * (1.0 + z.abs())
            } else {
                1e-6 * period
            }
        })
        .collect();
    let run = broyden(z0, accept, &h, max_evals, jac, |z| {
        conditions(p, targets, s, z, budget)
    });
    *shots += run.evaluations;
    let (z, worst) = run.root?;
    z[r..].chunks(2).all(|w| w[1] >= w[0]).then_some((z, worst))
}

/// The least-cost motion from the problem's start that closes (q(T) = q0)
/// and keeps every joint inside `bounds`, continued from the unconstrained
/// extremal at `mu` (see the module's essay). `Ok(Err(reached))` when the
/// continuation cannot bring a joint inside.
pub fn solve_within<C: Chain, T: Task, K: Metric>(
    p: &Problem<C, T, K>,
    bounds: &JointBounds,
    mu: &[f64],
    opts: &WithinOptions,
) -> Result<Result<WithinSolution, WithinReached>, PeriodicError> {
    p.check_mu(mu)?;
    let n = p.chain().dof();
    bounds.check_len(n)?;
    let r = p.redundancy();
    let period = p.task().period();
    let times = linspace(0.0, period, opts.samples.max(3));
    let tol = p.tol();
    // the accuracy the result is held to, and the looser one on the way
    let (final_accept, step_accept) = ((1e3 * tol).max(1e-11), (1e5 * tol).max(1e-8));
    // the free motion, sampled: its excursions and its steps (the budget)
    let (mut states, mut end, free_steps) = sample_within(p, mu, &[], &times)?;
    let budget = (STEPS_PER_FREE * free_steps).max(1000).min(p.max_steps());
    let mut targets: Vec<Target> = vec![];
    let mut z: Vec<f64> = mu.to_vec();
    let (mut steps, mut shots) = (0, 1);
    // ‖G‖∞ where the last continuation ended
    let mut residual = 0.0;
    for round in 0..=opts.max_rounds {
        let arcs = arcs_of(&targets, &z[r..]);
        if round > 0 {
            (states, end, _) = sample_within(p, &z[..r], &arcs, &times)?;
            shots += 1;
        }
        // a joint is pushed out on a free part of the motion
        let found: Vec<_> = excursions(bounds, &times, &states, n, 1e-9)
            .into_iter()
            .filter(|&(j, side, a, b, _)| {
                !arcs.iter().any(|arc| {
                    arc.joint == j && arc.side == side && arc.enter <= b && a <= arc.leave
                })
            })
            .collect();
        if found.is_empty() {
            let q0 = p.start().q0();
            let e: Vec<f64> = (0..n).map(|i| end[i] - q0[i]).collect();
            if targets.is_empty() {
                // no arcs: G is the free closure Nᵀe
                let nte = p.start().null().mul_t(&e);
                residual = nte[..r].iter().fold(0.0f64, |a, v| a.max(v.abs()));
            }
            let mut arcs = arcs;
            arcs.sort_by(|a, b| a.enter.total_cmp(&b.enter));
            return Ok(Ok(WithinSolution {
                mu: z[..r].to_vec(),
                arcs,
                cost: end[2 * n],
                residual,
                e,
                steps,
                shots,
            }));
        }
        // the arcs found before stay at their bounds
        for t in &mut targets {
            t.from = t.to;
        }
        let first = targets.len();
        for &(joint, side, a, b, peak) in &found {
            targets.push(Target {
                joint,
                side,
                from: peak,
                to: bounds.of(joint, side),
            });
            z.push(a);
            z.push(b);
        }
        // the continuation from the peaks (s = 0) to the bounds (s = 1);
        // a new arc's first guess is where the motion crosses its next bound
        let (mut s, mut ds) = (0.0f64, 1.0f64);
        let base = z.clone();
        let mut guessed = false;
        let mut jac: Carried = None;
        // the step before, for the secant predictor
        let mut before: Option<(f64, Vec<f64>)> = None;
        while s < 1.0 {
            let next = (s + ds).min(1.0);
            let mut z0 = z.clone();
            if let Some((s0, z_before)) = &before {
                let w = (next - s) / (s - s0);
                for (a, b) in z0.iter_mut().zip(z_before) {
                    *a += w * (*a - b);
                }
            }
            if !guessed {
                // the new arcs' times: the crossings of the bound at `next`
                for (k, t) in targets.iter().enumerate().skip(first) {
                    let b = t.at(next);
                    let inside = |y: &Vec<f64>| bounds_excess(t, y[t.joint], b) <= 0.0;
                    let (lo, hi) = (base[r + 2 * k], base[r + 2 * k + 1]);
                    let span: Vec<usize> = (0..times.len())
                        .filter(|&i| times[i] >= lo && times[i] <= hi && !inside(&states[i]))
                        .collect();
                    if let (Some(&i0), Some(&i1)) = (span.first(), span.last()) {
                        z0[r + 2 * k] = times[i0];
                        z0[r + 2 * k + 1] = times[i1];
                    }
                }
            }
            // the last step is polished as far as Newton descends, to a
            // hundredth of what it must reach (the steps on the way are not)
            let accept = if next >= 1.0 {
                (final_accept, 0.01 * final_accept)
            } else {
                (step_accept, step_accept)
            };
            // as many evaluations as the iterations of a Newton with a
            // fresh Jacobian each time would take, within the shots left
            let max_evals = (opts.search.max_iterations * (1 + z0.len()))
                .min(opts.max_shots.saturating_sub(shots));
            let found = if max_evals == 0 {
                None
            } else {
                newton_at(
                    p, &targets, next, &z0, accept, max_evals, &mut jac, &mut shots, budget,
                )
            };
            match found {
                Some((found, worst)) => {
                    residual = worst;
                    if guessed {
                        before = Some((s, std::mem::replace(&mut z, found)));
                    } else {
                        z = found;
                    }
                    s = next;
                    steps += 1;
                    guessed = true;
                    ds *= 2.0;
                }
                None => {
                    // the whole way at once failed: a short step next (a
                    // new arc starts at length zero, where Newton's matrix
                    // is singular, and halving from far rarely helps)
                    ds = if !guessed && ds >= 1.0 {
                        opts.first_step.clamp(opts.min_step, 0.5)
                    } else {
                        ds * 0.5
                    };
                    if ds < opts.min_step || shots >= opts.max_shots {
                        // the bound the continuation held last, still
                        // this far beyond the limit
                        let t = targets[first];
                        return Ok(Err(WithinReached {
                            fraction: s,
                            joint: t.joint,
                            side: t.side,
                            excess: bounds.excess(t.joint, t.side, t.at(s)),
                            shots,
                        }));
                    }
                }
            }
        }
    }
    // arcs were added max_rounds times and a joint is still pushed out
    let t = targets[targets.len() - 1];
    Ok(Err(WithinReached {
        fraction: 1.0,
        joint: t.joint,
        side: t.side,
        excess: 0.0,
        shots,
    }))
}

fn bounds_excess(t: &Target, q: f64, b: f64) -> f64 {
    t.side.sign() * (q - b)
}
