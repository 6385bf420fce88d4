//! Per-call cost on the Franka Panda (7 joints, fingers locked, tip
//! panda_hand_tcp). Every benchmark includes the forward pass that builds the
//! frames from q, like Pinocchio's algorithms do.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use cyclik_urdf::{ChainOptions, Robot};
use std::hint::black_box;

fn panda() -> Robot {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/robots/panda.urdf");
    Robot::from_file(path, &ChainOptions::tip("panda_hand_tcp")).expect("the Panda loads")
}

fn bench(c: &mut Criterion) {
    let robot = panda();
    let (chain, bodies) = (*robot.chain(), *robot.bodies());
    let q = [0.3, -0.4, 0.2, -1.9, 0.1, 1.6, 0.7];
    let qd = [0.5, -0.3, 0.8, 0.2, -0.6, 0.4, 1.1];
    let g = [0.0, 0.0, -9.81];
    c.bench_function("panda/frames", |b| {
        b.iter(|| chain.frames_in(black_box(&q)))
    });
    c.bench_function("panda/crba", |b| {
        b.iter(|| {
            let f = chain.frames_in(black_box(&q));
            bodies.mass_matrix_in(&f)
        })
    });
    c.bench_function("panda/rnea_bias", |b| {
        b.iter(|| {
            let f = chain.frames_in(black_box(&q));
            bodies.bias_in(&f, black_box(&qd))
        })
    });
    c.bench_function("panda/gravity", |b| {
        b.iter(|| {
            let f = chain.frames_in(black_box(&q));
            bodies.gravity_in(&f, g)
        })
    });
    c.bench_function("panda/tip_x_j_jdqd", |b| {
        b.iter(|| chain.tip_in(black_box(&q), black_box(&qd)))
    });
    c.bench_function("panda/all_m_bias_tip", |b| {
        b.iter(|| {
            let f = chain.frames_in(black_box(&q));
            let tip = chain.tip_of(&f, black_box(&qd));
            let (m, v) = bodies.mass_and_bias_in(&f, black_box(&qd));
            (tip, m, v)
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = bench
}
criterion_main!(benches);
