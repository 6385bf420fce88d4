//! One shot, the paper's solve of A, and a 2001-sample Fig. 2 sweep (Task 1,
//! tol 1e-10); kinetic-energy shot beside the velocity one.

use criterion::{Criterion, criterion_group, criterion_main};
use cyclik_dynamics::PointMasses;
use cyclik_kinematics::PlanarChain;
use cyclik_ode::System;
use cyclik_periodic::{
    Circle, Cost, EulerLagrange, Metric, Problem, SearchOptions, ShotOptions, default_h_tol,
    linspace, shoot, solve_gradient, solve_newton, sweep,
};
use std::hint::black_box;

fn problem<K: Metric>(cost: Cost<K>) -> Problem<PlanarChain, Circle, K> {
    let arm = PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap();
    Problem::builder(arm, Circle::paper())
        .cost(cost)
        .start(&[0.7854, -0.8488, -1.3143])
        .tol(1e-10)
        .build()
        .unwrap()
}

fn bench(c: &mut Criterion) {
    let p = problem(Cost::velocity());
    let arm = *p.chain();
    let pk = problem(Cost::kinetic(PointMasses::unit(&arm)));
    let s = shoot(&p, &[-0.0345], ShotOptions::default()).unwrap();
    eprintln!("velocity shot: {:?}", s.stats);
    let s = shoot(&pk, &[0.0097], ShotOptions::default()).unwrap();
    eprintln!("kinetic shot: {:?}", s.stats);
    let y = [0.78, -0.85, -1.31, -1.1, -0.28, 0.3, 0.0];
    let mut dy = [0.0; 7];
    // the compile-time-sized twin, as the shots use it
    let fixed = p.chain().fixed::<3>().unwrap();
    let mut el = EulerLagrange::new(&fixed, p.task(), p.cost());
    c.bench_function("rhs/velocity", |b| {
        b.iter(|| {
            let _ = black_box(el.rhs(black_box(0.3), black_box(&y), &mut dy));
            dy
        })
    });
    let mut elk = EulerLagrange::new(&fixed, pk.task(), pk.cost());
    c.bench_function("rhs/kinetic", |b| {
        b.iter(|| {
            let _ = black_box(elk.rhs(black_box(0.3), black_box(&y), &mut dy));
            dy
        })
    });
    let masses = PointMasses::unit(&arm);
    c.bench_function("rhs/inertia_and_coriolis_fixed3", |b| {
        b.iter(|| masses.inertia_and_coriolis(&fixed, black_box(&y[..3]), black_box(&y[3..6])))
    });
    c.bench_function("sin_cos/std_x4", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for k in 0..4 {
                let (s, c) = black_box(0.3 + k as f64).sin_cos();
                acc += s + c;
            }
            acc
        })
    });
    c.bench_function("shoot/velocity", |b| {
        b.iter(|| shoot(&p, black_box(&[-0.0345]), ShotOptions::default()).unwrap())
    });
    c.bench_function("shoot/kinetic", |b| {
        b.iter(|| shoot(&pk, black_box(&[0.0097]), ShotOptions::default()).unwrap())
    });
    c.bench_function("solve/gradient_A", |b| {
        b.iter(|| {
            solve_gradient(
                &p,
                black_box(&[0.0]),
                SearchOptions::new(default_h_tol(1e-10)),
            )
            .unwrap()
        })
    });
    c.bench_function("solve/newton_A", |b| {
        b.iter(|| {
            solve_newton(
                &p,
                black_box(&[0.0]),
                SearchOptions::new(default_h_tol(1e-10)),
            )
            .unwrap()
        })
    });
    let w = p.start().manipulability();
    let mus = linspace(-w, w, 2001);
    let mut g = c.benchmark_group("sweep");
    g.sample_size(10);
    g.bench_function("fig2_2001", |b| {
        b.iter(|| sweep(&p, black_box(&mus)).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
