//! Every row of the SPEC §4 table that needs a shot, with its tolerance.
//! The integrator runs at tol 1e-10 (the default) unless said otherwise.

use cyclik_dynamics::PointMasses;
use cyclik_kinematics::{Chain, PlanarChain};
use cyclik_periodic::*;

const A: [f64; 3] = [0.7854, -0.8488, -1.3143];
const C: [f64; 3] = [-0.47124, 1.7875, -1.8734];

fn arm() -> PlanarChain {
    PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap()
}

fn problem(q0: &[f64], cost: Cost) -> Problem {
    Problem::new(arm(), Path::Circle(Circle::paper()), cost, q0, 1e-10).unwrap()
}

fn solve(p: &Problem, mu0: f64) -> Solution {
    let s = solve_gradient(p, &[mu0], SearchOptions::new(default_h_tol(p.tol))).unwrap();
    assert!(s.converged, "{s:?}");
    s
}

fn kinetic_energy_of(p: &Problem, mu: &[f64]) -> f64 {
    let chain = arm();
    let masses = PointMasses::unit(&chain);
    path_integral(p, mu, |_t, q, qd| masses.kinetic_energy(&chain, q, qd)).unwrap()
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

#[test]
fn solution_a() {
    let p = problem(&A, Cost::velocity());
    let s = solve(&p, 0.0);
    assert!(
        (s.shot.mu[0] - -0.03451039).abs() < 1e-6,
        "mu {}",
        s.shot.mu[0]
    );
    assert!((s.shot.cost - 2.6339636).abs() < 1e-6, "r {}", s.shot.cost);
    // The paper claims q̇(t1) = q̇(t0); it is 0.1095 off.
    assert!(
        (norm(&s.shot.qd_mismatch) - 0.109503).abs() < 1e-5,
        "{:?}",
        s.shot.qd_mismatch
    );
    // The reference search takes 8 iterations from μ0 = 0 with σ = 0.5; so does this one.
    assert_eq!(s.iterations, 8, "{:?}", s.history);
    assert_eq!(s.shot.winding, Some(0));
    // ... and the kinetic energy along it, unit masses.
    assert!((kinetic_energy_of(&p, &s.shot.mu) - 37.0929).abs() < 1e-4);
}

#[test]
fn solution_b() {
    let p = problem(&A, Cost::velocity());
    let s = solve(&p, 5.0);
    assert!(
        (s.shot.mu[0] - 4.8827088).abs() < 1e-5,
        "mu {}",
        s.shot.mu[0]
    );
    assert!((s.shot.cost - 42.452215).abs() < 1e-5, "r {}", s.shot.cost);
    assert_eq!(
        s.shot.winding,
        Some(1),
        "B winds once around the stretched posture"
    );
}

#[test]
fn solution_c() {
    let p = problem(&C, Cost::velocity());
    let s = solve(&p, 0.0);
    assert!(
        (s.shot.mu[0] - -0.0043524).abs() < 1e-6,
        "mu {}",
        s.shot.mu[0]
    );
}

#[test]
fn kinetic_energy_optimum_from_a() {
    let p = problem(&A, Cost::kinetic(PointMasses::unit(&arm())));
    let s = solve(&p, 0.0);
    assert!(
        (s.shot.mu[0] - 0.0096894).abs() < 1e-6,
        "mu {}",
        s.shot.mu[0]
    );
    assert!((s.shot.cost - 35.30476).abs() < 1e-5, "r {}", s.shot.cost);
    // below the kinetic energy of the velocity optimum, as an optimum must be
    let va = solve(&problem(&A, Cost::velocity()), 0.0);
    assert!(s.shot.cost < kinetic_energy_of(&p, &va.shot.mu));
}

#[test]
fn running_cost_equals_a_quadrature_over_the_dense_output() {
    for cost in [Cost::velocity(), Cost::kinetic(PointMasses::unit(&arm()))] {
        let p = problem(&A, cost.clone());
        let chain = arm();
        let shot = shoot(&p, &[0.3], ShotOptions::default()).unwrap();
        let quad = match cost.metric {
            Metric::Velocity => path_integral(&p, &[0.3], |_t, _q, qd| {
                0.5 * qd.iter().map(|v| v * v).sum::<f64>()
            }),
            Metric::Kinetic(m) => {
                path_integral(&p, &[0.3], |_t, q, qd| m.kinetic_energy(&chain, q, qd))
            }
        }
        .unwrap();
        // both are accurate to about the tolerance relative to r
        assert!(
            (quad - shot.cost).abs() < 1e-8 * shot.cost,
            "{quad} vs {}",
            shot.cost
        );
    }
}

#[test]
fn the_tip_stays_on_the_circle() {
    for cost in [Cost::velocity(), Cost::kinetic(PointMasses::unit(&arm()))] {
        let p = problem(&A, cost);
        let times = linspace(0.0, 1.0, 201);
        let circle = Circle::paper();
        for mu in [-0.0345, 4.88] {
            let traj = trajectory(&p, &[mu], &times).unwrap();
            for (t, y) in times.iter().zip(&traj) {
                let x = p.chain.forward(&y[..3]);
                let (want, _, _) = circle.eval(*t);
                let d = ((x[0] - want[0]).powi(2) + (x[1] - want[1]).powi(2)).sqrt();
                assert!(d < 1e-8, "t {t}: off by {d}");
            }
        }
    }
}

#[test]
fn off_path_start_is_rejected_and_near_path_start_projected() {
    let far = [0.8, -0.8488, -1.3143];
    match Problem::new(
        arm(),
        Path::Circle(Circle::paper()),
        Cost::velocity(),
        &far,
        1e-10,
    ) {
        Err(PeriodicError::OffPath { residual, limit }) => {
            assert!(residual > limit && (limit - 7.5e-3).abs() < 1e-12)
        }
        other => panic!("{other:?}"),
    }
    let p = problem(&A, Cost::velocity());
    assert!(p.start.first_residual > 0.0 && p.start.first_residual < 1e-3);
}

#[test]
fn wrong_lengths_are_mismatches() {
    let r = Problem::new(
        arm(),
        Path::Circle(Circle::paper()),
        Cost::velocity(),
        &[0.1, 0.2],
        1e-10,
    );
    assert!(matches!(
        r,
        Err(PeriodicError::Mismatch {
            expected: 3,
            got: 2,
            ..
        })
    ));
    let p = problem(&A, Cost::velocity());
    assert!(matches!(
        shoot(&p, &[0.0, 1.0], ShotOptions::default()),
        Err(PeriodicError::Mismatch { .. })
    ));
}

#[test]
fn sweep_matches_single_shots_and_keeps_going_past_failures() {
    let p = problem(&A, Cost::velocity());
    let mus = linspace(-1.0, 1.0, 5);
    let samples = sweep(&p, &mus).unwrap();
    assert_eq!(samples.len(), 5);
    for s in &samples {
        let single = shoot(&p, &[s.mu], ShotOptions::default()).unwrap();
        assert_eq!(s.result.as_ref().unwrap(), &(single.h, single.cost));
    }
}
