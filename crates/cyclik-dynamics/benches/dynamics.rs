//! ns per call of M(q) and V(q, q̇), for n = 3 and n = 7.

use criterion::{Criterion, criterion_group, criterion_main};
use cyclik_dynamics::{Cholesky, PointMasses};
use cyclik_kinematics::PlanarChain;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    for n in [3usize, 7] {
        let lengths: Vec<f64> = (0..n).map(|i| 1.0 + 0.3 * i as f64).collect();
        let arm = PlanarChain::new(&lengths).unwrap();
        let pm = PointMasses::unit(&arm);
        let q: Vec<f64> = (0..n).map(|i| 0.3 + 0.2 * i as f64).collect();
        let qd: Vec<f64> = (0..n).map(|i| 0.5 - 0.1 * i as f64).collect();
        c.bench_function(&format!("n{n}/inertia"), |b| {
            b.iter(|| pm.inertia(&arm, black_box(&q)))
        });
        c.bench_function(&format!("n{n}/coriolis"), |b| {
            b.iter(|| pm.coriolis(&arm, black_box(&q), black_box(&qd)))
        });
        c.bench_function(&format!("n{n}/inertia_and_coriolis"), |b| {
            b.iter(|| pm.inertia_and_coriolis(&arm, black_box(&q), black_box(&qd)))
        });
        let m = pm.inertia(&arm, &q);
        c.bench_function(&format!("n{n}/cholesky_solve"), |b| {
            b.iter(|| {
                let ch = Cholesky::factor(black_box(&m), n).unwrap();
                let mut v = [1.0; 8];
                ch.solve_in_place(&mut v);
                v
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
