//! Beyond the paper, other tasks and costs (docs/method.md): an ellipse, a
//! closed waypoint spline, refused waypoints, the Fig. 2 sweep against a
//! tighter reference, and posture terms of the cost.

use cyclik_dynamics::PointMasses;
use cyclik_kinematics::{Chain, PlanarChain};
use cyclik_periodic::*;

const A: [f64; 3] = [0.7854, -0.8488, -1.3143];

fn arm() -> PlanarChain {
    PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap()
}

type P<K = VelocityNorm> = Problem<PlanarChain, Circle, K>;

fn problem<K: Metric>(q0: &[f64], cost: Cost<K>) -> P<K> {
    Problem::builder(arm(), Circle::paper())
        .cost(cost)
        .start(q0)
        .tol(1e-10)
        .build()
        .unwrap()
}

fn follows_the_path<T: Task, K: Metric>(p: &Problem<PlanarChain, T, K>, mu: &[f64]) {
    let times = linspace(0.0, p.task().period(), 301);
    let traj = trajectory(p, mu, &times).unwrap();
    assert_eq!(traj.len(), times.len());
    for (t, y) in times.iter().zip(&traj) {
        let x = p.chain().forward(&y[..p.chain().dof()]);
        let (want, _, _) = p.task().eval(*t);
        let d = ((x[0] - want[0]).powi(2) + (x[1] - want[1]).powi(2)).sqrt();
        assert!(d < 1e-8, "t {t}: off the path by {d}");
    }
}

#[test]
fn an_ellipse_is_followed_and_solved() {
    let path = Ellipse::new([6.0, 0.0], 1.0, 0.6, 1.0).unwrap();
    let p = Problem::builder(arm(), path)
        .start(&A)
        .tol(1e-10)
        .build()
        .unwrap();
    let s = solve_gradient(&p, &[0.0], SearchOptions::new(default_h_tol(1e-10))).unwrap();
    assert!(s.converged);
    follows_the_path(&p, &s.shot.mu);
}

#[test]
fn a_waypoint_spline_is_c2_periodic_followed_and_solved() {
    let pts = [[5.0, 0.0], [6.0, -1.0], [7.0, 0.0], [6.5, 1.0], [6.0, 0.8]];
    let sp = Spline::new(&pts, 1.0).unwrap();
    // passes the waypoints, and x, ẋ, ẍ are continuous at every knot and across t = 1
    for k in 0..=5 {
        let t = k as f64 / 5.0;
        let (a, va, aa) = sp.eval(t - 1e-9);
        let (b, vb, ab) = sp.eval(t + 1e-9);
        let want = pts[k % 5];
        assert!((b[0] - want[0]).abs() < 1e-8 && (b[1] - want[1]).abs() < 1e-8);
        for d in 0..2 {
            assert!(
                (a[d] - b[d]).abs() < 1e-7
                    && (va[d] - vb[d]).abs() < 1e-6
                    && (aa[d] - ab[d]).abs() < 1e-5,
                "knot {k}"
            );
        }
    }
    // ẋ is the derivative of x
    let h = 1e-6;
    let (xp, _, _) = sp.eval(0.37 + h);
    let (xm, v, _) = sp.eval(0.37 - h);
    let (_, v0, _) = sp.eval(0.37);
    let _ = v;
    assert!(((xp[0] - xm[0]) / (2.0 * h) - v0[0]).abs() < 1e-6);
    let p = Problem::builder(arm(), sp)
        .start(&A)
        .tol(1e-10)
        .build()
        .unwrap();
    let s = solve_newton(&p, &[0.0], SearchOptions::new(default_h_tol(1e-10))).unwrap();
    assert!(s.converged, "{s:?}");
    follows_the_path(&p, &s.shot.mu);
}

#[test]
fn bad_waypoints_are_refused() {
    assert!(matches!(
        Spline::new(&[[0.0, 0.0], [1.0, 0.0]], 1.0),
        Err(PeriodicError::BadCount { value: 2, .. })
    ));
    // waypoint 2 repeats waypoint 1
    assert_eq!(
        Spline::new(&[[0.0, 0.0], [0.0, 0.0], [1.0, 0.0]], 1.0),
        Err(PeriodicError::RepeatedWaypoint { index: 2 })
    );
    // across the period: waypoint 1 repeats the last one
    assert_eq!(
        Spline::new(&[[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]], 1.0),
        Err(PeriodicError::RepeatedWaypoint { index: 1 })
    );
    assert!(matches!(
        Spline::new(&[[0.0, f64::NAN], [1.0, 0.0], [1.0, 1.0]], 1.0),
        Err(PeriodicError::BadValue { .. })
    ));
    assert!(matches!(
        Ellipse::new([6.0, 0.0], -1.0, 1.0, 1.0),
        Err(PeriodicError::BadValue { .. })
    ));
}

#[test]
fn the_fig2_sweep_at_tol_1e_10_is_within_1e_6_of_a_tol_1e_13_reference() {
    // Issue 8's accuracy bar, on every 10th of the 2001 Fig. 2 samples.
    let p = problem(&A, Cost::velocity());
    let reference = Problem::builder(arm(), Circle::paper())
        .start(&A)
        .tol(1e-13)
        .build()
        .unwrap();
    assert_eq!(reference.start(), p.start());
    let w = p.start().manipulability();
    let mus: Vec<f64> = linspace(-w, w, 2001).into_iter().step_by(10).collect();
    let fast = sweep(&p, &mus).unwrap();
    let slow = sweep(&reference, &mus).unwrap();
    for (a, b) in fast.iter().zip(&slow) {
        let ((h, r), (h_ref, r_ref)) = (a.result.clone().unwrap(), b.result.clone().unwrap());
        assert!(
            (r - r_ref).abs() <= 1e-6 * r_ref,
            "mu {}: r {r} vs {r_ref}",
            a.mu
        );
        assert!(
            (h - h_ref).abs() <= 1e-6 * h_ref.max(1e-3),
            "mu {}: H {h} vs {h_ref}",
            a.mu
        );
    }
}

#[test]
fn posture_terms_shape_the_motion_and_enter_the_cost() {
    use std::sync::Arc;
    let limits = LimitPenalty::new(&[0.8, -0.8, -1.3], &[1.5, 1.5, 1.5]).unwrap();
    for g in [
        Arc::new(limits) as Arc<dyn PostureCost>,
        Arc::new(NegManipulability),
    ] {
        let rho = 0.05;
        let cost = Cost::velocity().with_posture(rho, g.clone()).unwrap();
        assert_eq!(cost.posture().map(|(r, _)| r), Some(rho));
        let p = problem(&A, cost);
        let s = solve_newton(&p, &[0.0], SearchOptions::new(default_h_tol(1e-10))).unwrap();
        assert!(s.converged, "{g:?}: {s:?}");
        // still on the path
        follows_the_path(&p, &s.shot.mu);
        // the running cost is ∫ ½‖q̇‖² + ρ g(q) dt
        let chain = arm();
        let quad = path_integral(&p, &s.shot.mu, |_t, q, qd| {
            0.5 * qd.iter().map(|v| v * v).sum::<f64>() + rho * g.value(&chain, q)
        })
        .unwrap();
        assert!(
            (quad - s.shot.cost).abs() < 1e-7 * (1.0 + quad.abs()),
            "{quad} vs {}",
            s.shot.cost
        );
        // and the term changes the optimum
        let plain = solve_newton(
            &problem(&A, Cost::velocity()),
            &[0.0],
            SearchOptions::new(default_h_tol(1e-10)),
        )
        .unwrap();
        assert!((plain.shot.mu[0] - s.shot.mu[0]).abs() > 1e-4);
    }
    // Newton works for the kinetic energy too
    let pk = problem(&A, Cost::kinetic(PointMasses::unit(&arm())));
    let k = solve_newton(&pk, &[0.0], SearchOptions::new(default_h_tol(1e-10))).unwrap();
    assert!(k.converged && (k.shot.mu[0] - 0.0096894).abs() < 1e-6 && k.shots <= 6);
}

#[test]
fn posture_gradients_match_central_differences() {
    let chain = arm();
    let limits = LimitPenalty::new(&[0.1, 0.2, 0.3], &[1.0, 2.0, 3.0]).unwrap();
    let q = [0.7, -0.9, -1.2];
    for g in [&limits as &dyn PostureCost, &NegManipulability] {
        let grad = g.gradient(&chain, &q);
        for k in 0..3 {
            let (mut qp, mut qm) = (q, q);
            qp[k] += 1e-6;
            qm[k] -= 1e-6;
            let fd = (g.value(&chain, &qp) - g.value(&chain, &qm)) / 2e-6;
            assert!(
                (fd - grad[k]).abs() < 1e-7 * (1.0 + fd.abs()),
                "{g:?} [{k}]: {fd} vs {}",
                grad[k]
            );
        }
    }
}

/// `JointLimits`, the penalty's former name, still compiles (deprecated):
/// the same type as `LimitPenalty`.
#[test]
#[allow(deprecated)]
fn the_former_name_joint_limits_is_the_limit_penalty() {
    let old: JointLimits = LimitPenalty::new(&[0.0, 0.0], &[1.0, 2.0]).unwrap();
    let arm = PlanarChain::new(&[1.0, 1.0]).unwrap();
    assert_eq!(old.value(&arm, &[1.0, 1.0]), 1.25);
}
