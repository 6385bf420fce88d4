//! Joint limits respected (solve_within) on the paper's arm and Task 1,
//! with joint 2 held at most at −0.45 rad (the free extremal reaches
//! −0.3255): the conditions of the constrained optimum hold on the result.

use cyclik_kinematics::PlanarChain;
use cyclik_periodic::{
    Circle, JointBounds, PeriodicOptions, PeriodicWithinOptions, Problem, SearchOptions, Side,
    WithinOptions, least_holding_force, linspace, shot_within, solve_newton, solve_periodic,
    solve_periodic_within, solve_within, trajectory_within,
};

const A: [f64; 3] = [0.7854, -0.8488, -1.3143];
const TOL: f64 = 1e-10;

fn problem() -> Problem<PlanarChain, Circle> {
    let arm = PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap();
    Problem::builder(arm, Circle::paper())
        .start(&A)
        .tol(TOL)
        .build()
        .unwrap()
}

fn bounds(upper2: f64) -> JointBounds {
    let inf = f64::INFINITY;
    JointBounds::new(&[-inf; 3], &[inf, upper2, inf]).unwrap()
}

/// Closure (e to 1e3·tol), tangency at the entry (q̇₂ = 0), the joint on
/// its bound over the arc and inside it elsewhere (20 001 samples, to
/// 1e-9 rad), the holding force of the right sign over the whole arc, and
/// a cost above the free extremal's.
#[test]
fn a_binding_bound_gives_one_arc_that_closes_and_stays_inside() {
    let p = problem();
    let free = solve_newton(&p, &[0.0], SearchOptions::default()).unwrap();
    let b = bounds(-0.45);
    let w = solve_within(&p, &b, &free.shot.mu, &WithinOptions::default())
        .unwrap()
        .expect("a motion inside");
    assert_eq!(w.arcs.len(), 1, "{w:?}");
    let arc = w.arcs[0];
    assert_eq!((arc.joint, arc.side), (1, Side::Upper));
    assert!(
        arc.enter > 0.45 && arc.leave < 0.56 && arc.leave > arc.enter,
        "{arc:?}"
    );
    assert!(w.e.iter().all(|v| v.abs() < 1e3 * TOL), "{:?}", w.e);
    assert!(w.residual < 1e3 * TOL, "{}", w.residual);
    let t = linspace(0.0, 1.0, 20_001);
    let s = trajectory_within(&p, &w.mu, &w.arcs, &t).unwrap();
    for (ti, y) in t.iter().zip(&s) {
        assert!(y[1] <= -0.45 + 1e-9, "q2 = {} at t = {ti}", y[1]);
        if *ti > arc.enter + 1e-3 && *ti < arc.leave - 1e-3 {
            assert!(
                (y[1] + 0.45).abs() < 1e-9,
                "off the bound on the arc at {ti}"
            );
        }
    }
    let entry = trajectory_within(&p, &w.mu, &w.arcs, &[arc.enter]).unwrap();
    assert!(entry[0][3 + 1].abs() < 1e-7, "q̇2 at entry {}", entry[0][4]);
    let force = least_holding_force(&p, &w.mu, &w.arcs, 20).unwrap();
    assert!(force[0] > 0.0, "{force:?}");
    assert!(w.cost > free.shot.cost, "{} vs {}", w.cost, free.shot.cost);
}

/// A bound the free extremal never reaches changes nothing: no arc, the
/// same μ, and the free cost to the integrator's tolerance.
#[test]
fn a_bound_out_of_reach_changes_nothing() {
    let p = problem();
    let free = solve_newton(&p, &[0.0], SearchOptions::default()).unwrap();
    let w = solve_within(&p, &bounds(0.5), &free.shot.mu, &WithinOptions::default())
        .unwrap()
        .unwrap();
    assert!(w.arcs.is_empty());
    assert_eq!(w.mu, free.shot.mu);
    assert!((w.cost - free.shot.cost).abs() < 1e3 * TOL);
}

/// Bounds that do not fit are refused, each naming the input.
#[test]
fn bad_bounds_are_refused() {
    assert!(JointBounds::new(&[0.0], &[0.0]).is_err());
    assert!(JointBounds::new(&[0.0], &[f64::NAN]).is_err());
    assert!(JointBounds::new(&[0.0, 1.0], &[1.0]).is_err());
    let p = problem();
    let b = JointBounds::new(&[-1.0; 2], &[1.0; 2]).unwrap();
    assert!(solve_within(&p, &b, &[0.0], &WithinOptions::default()).is_err());
}

/// The fully periodic optimum inside q2 ≤ −0.45 (the free one reaches
/// −0.33): one arc on the bound, closed to 1e3·tol, inside at 20 001
/// samples, its velocity continuous across the cycle boundary (to 1e-8
/// rad/s: the refinement's root of g is at 10·tol), costlier than the free periodic
/// optimum, cheaper than the constrained motion from posture A, and no
/// start beside it on the self-motion loop (±0.01 and ±0.05 rad) does better.
#[test]
fn the_periodic_optimum_inside_the_bounds_is_the_least_over_the_starts() {
    let p = problem();
    let b = bounds(-0.45);
    let free = solve_periodic(&p, &[0.0], PeriodicOptions::default()).unwrap();
    let r = solve_periodic_within(
        &p,
        &b,
        free.start,
        &free.shot.mu,
        &PeriodicWithinOptions::default(),
    )
    .unwrap()
    .expect("a periodic motion inside");
    assert!(!r.at_edge, "{r:?}");
    let w = &r.within;
    assert_eq!(w.arcs.len(), 1, "{w:?}");
    assert_eq!((w.arcs[0].joint, w.arcs[0].side), (1, Side::Upper));
    assert!(w.e.iter().all(|v| v.abs() < 1e3 * TOL), "{:?}", w.e);
    // the same motion from the start with its own basis: μ = −Nᵀq̇0
    let q = p.with_start(r.start.q0()).unwrap();
    let qd0 = r.start.initial_velocity(&w.mu);
    let mu = -q.start().null().mul_t(&qd0[..3])[0];
    let shot = shot_within(&q, &[mu], &w.arcs).unwrap();
    assert!(
        (shot.cost - w.cost).abs() < 1e3 * TOL,
        "{} vs {}",
        shot.cost,
        w.cost
    );
    let jump = shot.qd_mismatch.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!(jump < 1e-8, "velocity jump {jump}");
    let t = linspace(0.0, 1.0, 20_001);
    for y in trajectory_within(&q, &[mu], &w.arcs, &t).unwrap() {
        assert!(y[1] <= -0.45 + 1e-9, "q2 = {}", y[1]);
    }
    assert!(w.cost > free.shot.cost, "{} vs {}", w.cost, free.shot.cost);
    let at_a = solve_newton(&p, &[0.0], SearchOptions::default()).unwrap();
    let from_a = solve_within(&p, &b, &at_a.shot.mu, &WithinOptions::default())
        .unwrap()
        .unwrap();
    assert!(w.cost < from_a.cost, "{} vs {}", w.cost, from_a.cost);
    let n0 = q.start().null().cols[0];
    for d in [-0.05, -0.01, 0.01, 0.05] {
        let guess: Vec<f64> = (0..3).map(|i| r.start.q0()[i] + d * n0[i]).collect();
        let beside = p.with_start(&guess).unwrap();
        let e = solve_newton(&beside, &[mu], SearchOptions::default()).unwrap();
        let c = solve_within(&beside, &b, &e.shot.mu, &WithinOptions::default())
            .unwrap()
            .unwrap();
        assert!(
            c.cost > w.cost - 1e3 * TOL,
            "at {d}: {} vs {}",
            c.cost,
            w.cost
        );
    }
}
