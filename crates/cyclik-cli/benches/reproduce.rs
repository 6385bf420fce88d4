//! The main job: `cyclik reproduce`'s computations (target: at most 2 s).

use criterion::{Criterion, criterion_group, criterion_main};
use cyclik_cli::reproduce::{SWEEP_SAMPLES, compute};

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("reproduce");
    g.sample_size(10);
    g.bench_function("compute", |b| {
        b.iter(|| compute(SWEEP_SAMPLES, &mut |_| {}).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
