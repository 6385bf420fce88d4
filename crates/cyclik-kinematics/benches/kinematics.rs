//! ns per call of the per-step kinematics, for n = 3 and n = 7.

use criterion::{Criterion, criterion_group, criterion_main};
use cyclik_kinematics::{Chain, PlanarChain, null_basis, pinv, pinv_apply};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    for n in [3usize, 7] {
        let lengths: Vec<f64> = (0..n).map(|i| 1.0 + 0.3 * i as f64).collect();
        let arm = PlanarChain::new(&lengths).unwrap();
        let q: Vec<f64> = (0..n).map(|i| 0.3 + 0.2 * i as f64).collect();
        let qd: Vec<f64> = (0..n).map(|i| 0.5 - 0.1 * i as f64).collect();
        let j = arm.jacobian(&q);
        c.bench_function(&format!("n{n}/jacobian"), |b| {
            b.iter(|| arm.jacobian(black_box(&q)))
        });
        c.bench_function(&format!("n{n}/jdot_qdot"), |b| {
            b.iter(|| arm.jdot_qdot(black_box(&q), black_box(&qd)))
        });
        c.bench_function(&format!("n{n}/kinematics"), |b| {
            b.iter(|| arm.kinematics_in(black_box(&q[..]), black_box(&qd[..])))
        });
        c.bench_function(&format!("n{n}/link_frames"), |b| {
            b.iter(|| arm.link_frames_in(black_box(&q[..]), black_box(&qd[..])))
        });
        c.bench_function(&format!("n{n}/pinv"), |b| b.iter(|| pinv(black_box(&j))));
        c.bench_function(&format!("n{n}/pinv_apply"), |b| {
            b.iter(|| pinv_apply(black_box(&j), black_box(&[1.0, 0.5])))
        });
        c.bench_function(&format!("n{n}/null_basis"), |b| {
            b.iter(|| null_basis(black_box(&j)))
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
