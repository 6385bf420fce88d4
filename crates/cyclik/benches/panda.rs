//! The Franka Panda's problem of `data/panda-circle.toml` (7 joints, pose
//! task m = 6, tol 1e-10): one right-hand-side evaluation as a step takes it
//! (kinetic energy of the URDF's rigid bodies, and the joint-velocity norm),
//! one shot with each cost, and the global periodic search
//! (`panda/periodic_global_*`). `scripts/bench_panda.sh` runs these beside
//! Pinocchio's benchmark of what one kinetic right-hand side needs.
//!
//! Besides criterion's figures the bench prints, for each, the fastest of 50
//! batches (`fastest ... ns`): on a shared machine the minimum moves far less
//! than the mean. It also prints the evaluations per shot.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use cyclik::periodic::{ShotOptions, shoot};
use cyclik::{AnyChain, CostKind, ProblemSpec, SpecProblem};
use cyclik_ode::System;
use cyclik_periodic::EulerLagrange;
use std::hint::black_box;
use std::time::Instant;

fn problem(cost: CostKind) -> SpecProblem {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/panda-circle.toml");
    let spec = ProblemSpec::from_file(std::path::Path::new(file))
        .expect("data/panda-circle.toml reads")
        .cost(cost);
    spec.build_any().expect("the Panda problem builds").0
}

/// The fastest of 50 batches of `calls` calls, per call, in ns.
/// `CYCLIK_BENCH_BATCHES=B` takes B batches instead (1 under callgrind, where
/// the instruction count of two runs with different B, divided by the calls
/// between them, is the count per call).
fn fastest(calls: usize, mut f: impl FnMut()) -> f64 {
    let batches = std::env::var("CYCLIK_BENCH_BATCHES")
        .ok()
        .and_then(|b| b.parse().ok())
        .unwrap_or(50);
    let mut best = f64::INFINITY;
    for _ in 0..batches {
        let t = Instant::now();
        for _ in 0..calls {
            f();
        }
        best = best.min(t.elapsed().as_secs_f64() * 1e9 / calls as f64);
    }
    best
}

/// False when `CYCLIK_BENCH_ONLY` names another figure (for callgrind runs).
fn wanted(name: &str) -> bool {
    std::env::var("CYCLIK_BENCH_ONLY")
        .ok()
        .is_none_or(|only| only == name)
}

fn bench(c: &mut Criterion) {
    let pv = problem(CostKind::Velocity);
    let pk = problem(CostKind::Kinetic);
    let AnyChain::Spatial(chain) = *pv.chain() else {
        panic!("the Panda is a spatial chain")
    };
    let n = chain.dof();
    let mu = [0.0];
    // a state on the path: q0 and the initial velocity of μ = 0
    let mut y = [0.0; 15];
    y[..n].copy_from_slice(pv.start().q0());
    y[n..2 * n].copy_from_slice(&pv.start().initial_velocity(&mu)[..n]);
    let mut dy = [0.0; 15];

    // the chain the shots integrate on: AnyChain hands the spatial chain's
    // compile-time twin over once per shot (`Chain::with_twin`)
    let chain = chain
        .fixed::<7, 6>()
        .expect("the Panda has 7 joints and a pose task");
    let mut elk = EulerLagrange::new(&chain, pk.task(), pk.cost());
    let mut elv = EulerLagrange::new(&chain, pv.task(), pv.cost());
    for (name, el) in [("rhs_kinetic", &mut elk), ("rhs_velocity", &mut elv)] {
        if !wanted(name) {
            continue;
        }
        let ns = fastest(20_000, || {
            let _ = black_box(el.rhs(black_box(0.3), black_box(&y), &mut dy));
        });
        eprintln!("panda/{name}: fastest {ns:.1} ns per evaluation");
        c.bench_function(&format!("panda/{name}"), |b| {
            b.iter(|| {
                let _ = black_box(el.rhs(black_box(0.3), black_box(&y), &mut dy));
                dy
            })
        });
    }

    for (name, p) in [("shot_velocity", &pv), ("shot_kinetic", &pk)] {
        if !wanted(name) {
            continue;
        }
        let s = shoot(p, &mu, ShotOptions::default()).expect("the Panda shot integrates");
        let ns = fastest(2, || {
            black_box(shoot(p, black_box(&mu), ShotOptions::default()).unwrap());
        });
        eprintln!(
            "panda/{name}: fastest {:.1} µs per shot, {} evaluations ({} accepted, {} rejected steps), {:.1} ns per evaluation",
            ns / 1e3,
            s.stats.evaluations,
            s.stats.accepted,
            s.stats.rejected,
            ns / s.stats.evaluations as f64
        );
        c.bench_function(&format!("panda/{name}"), |b| {
            b.iter(|| shoot(p, black_box(&mu), ShotOptions::default()).unwrap())
        });
    }
}

/// `periodic --global` on the Panda's circle, free of the limits (issue 24's
/// bars: 0.1 s velocity, 0.3 s kinetic, whole process).
fn global(c: &mut Criterion) {
    use cyclik::Algorithms;
    use cyclik::periodic::PeriodicOptions;
    for (name, cost) in [
        ("periodic_global_velocity", CostKind::Velocity),
        ("periodic_global_kinetic", CostKind::Kinetic),
    ] {
        if !wanted(name) {
            continue;
        }
        let p = problem(cost);
        c.bench_function(&format!("panda/{name}"), |b| {
            b.iter(|| {
                let s = p.solve_periodic_global(PeriodicOptions::default()).unwrap();
                assert!(s.converged);
                s
            })
        });
    }
}

criterion_group! {
    name = searches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(3));
    targets = global
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2));
    targets = bench
}
criterion_main!(benches, searches);
