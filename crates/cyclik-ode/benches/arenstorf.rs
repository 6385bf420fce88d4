//! One Arenstorf orbit at rtol = atol = 1e-10, DOP853 and DOPRI5.

use criterion::{Criterion, criterion_group, criterion_main};
use cyclik_ode::{Integrator, Method, NoObserver, Options};
use std::hint::black_box;

const MU: f64 = 0.012277471;
const T: f64 = 17.0652165601579625588917206249;
const Y0: [f64; 4] = [0.994, 0.0, 0.0, -2.00158510637908252240537862224];

fn arenstorf(_t: f64, y: &[f64], dy: &mut [f64]) {
    let mp = 1.0 - MU;
    let d1 = ((y[0] + MU).powi(2) + y[1].powi(2)).powf(1.5);
    let d2 = ((y[0] - mp).powi(2) + y[1].powi(2)).powf(1.5);
    dy[0] = y[2];
    dy[1] = y[3];
    dy[2] = y[0] + 2.0 * y[3] - mp * (y[0] + MU) / d1 - MU * (y[0] - mp) / d2;
    dy[3] = y[1] - 2.0 * y[2] - mp * y[1] / d1 - MU * y[1] / d2;
}

fn bench(c: &mut Criterion) {
    let opts = Options::tol(1e-10);
    for (name, m) in [("dop853", Method::Dop853), ("dopri5", Method::Dopri5)] {
        let mut int = Integrator::new(m, 4);
        let mut y = Y0;
        let stats = int
            .integrate(&mut arenstorf, 0.0, &mut y, T, &opts, &mut NoObserver)
            .unwrap();
        let err = (0..4).map(|i| (y[i] - Y0[i]).powi(2)).sum::<f64>().sqrt();
        eprintln!("arenstorf/{name}: {stats:?}, returns {err:e} off");
        c.bench_function(&format!("arenstorf/{name}"), |b| {
            b.iter(|| {
                let mut y = Y0;
                int.integrate(
                    &mut arenstorf,
                    0.0,
                    black_box(&mut y),
                    T,
                    &opts,
                    &mut NoObserver,
                )
                .unwrap();
                y
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
