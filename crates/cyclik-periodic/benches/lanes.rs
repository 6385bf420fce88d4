//! A batch of LANES neighbouring shots in lock-step against the same shots
//! one by one (Task 1 at tol 1e-10, both with Vern9), for the velocity and
//! the kinetic-energy cost; evaluations printed beside.

use criterion::{Criterion, criterion_group, criterion_main};
use cyclik_dynamics::PointMasses;
use cyclik_kinematics::PlanarChain;
use cyclik_ode::Method;
use cyclik_periodic::{
    Circle, Cost, LANES, Metric, Problem, ShotOptions, linspace, shoot, shoot_lanes,
};
use std::hint::black_box;

fn problem<K: Metric>(cost: Cost<K>) -> Problem<PlanarChain, Circle, K> {
    let arm = PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap();
    Problem::builder(arm, Circle::paper())
        .cost(cost)
        .start(&[0.7854, -0.8488, -1.3143])
        .tol(1e-10)
        .method(Method::Vern9)
        .build()
        .unwrap()
}

fn pair<K: Metric>(c: &mut Criterion, name: &str, p: &Problem<PlanarChain, Circle, K>) {
    let mus = linspace(-0.5, 0.5, LANES);
    let refs: Vec<&[f64]> = mus.iter().map(std::slice::from_ref).collect();
    let lanes = shoot_lanes(p, &refs);
    let single: usize = mus
        .iter()
        .map(|m| {
            shoot(p, &[*m], ShotOptions::default())
                .unwrap()
                .stats
                .evaluations
        })
        .sum();
    eprintln!(
        "{name}: {LANES} lanes {} lane evaluations, single shots {single} evaluations",
        lanes[0].as_ref().unwrap().stats.evaluations
    );
    c.bench_function(&format!("lanes/{name}/batch_of_{LANES}"), |b| {
        b.iter(|| shoot_lanes(p, black_box(&refs)))
    });
    c.bench_function(&format!("lanes/{name}/{LANES}_single_shots"), |b| {
        b.iter(|| {
            mus.iter()
                .map(|m| {
                    shoot(p, &[black_box(*m)], ShotOptions::default())
                        .unwrap()
                        .h
                })
                .sum::<f64>()
        })
    });
}

fn bench(c: &mut Criterion) {
    let p = problem(Cost::velocity());
    pair(c, "velocity", &p);
    let arm = *p.chain();
    pair(
        c,
        "kinetic",
        &problem(Cost::kinetic(PointMasses::unit(&arm))),
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
