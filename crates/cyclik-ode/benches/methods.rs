//! Evaluations and time per solve of DOP853, Vern7 and Vern9 (DOPRI5 beside
//! them on the arm) on two problems:
//!
//! - one Arenstorf orbit at rtol = atol = 1e-8, 1e-10, 1e-12 (return error
//!   printed);
//! - the paper's 3-link velocity-norm shot: the closed-form 7-dim right-hand
//!   side of `shared/bench/sweep.c` (arm l = (3, 2.5, 2), circle C = (6, 0),
//!   R = 1, ω = 2π), from q0 on the path with q̇0 = J⁺ẋ(0) − μN, μ = −0.0345,
//!   over t ∈ [0, 1] at 1e-8, 1e-10, 1e-12; error of q(1) against DOP853 at
//!   1e-13 printed. The arm runs as `OfLength::<7, _>`, on the driver compiled
//!   for its length as cyclik's shots do; the orbit on the run-time-sized one.
//!
//! `cargo bench -p cyclik-ode --bench methods -- --warm-up-time 1 --measurement-time 3`

use criterion::{Criterion, criterion_group, criterion_main};
use cyclik_ode::{Integrator, Method, NoObserver, OfLength, Options, Stats, System};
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

const L: [f64; 3] = [3.0, 2.5, 2.0];
const CIRCLE_R: f64 = 1.0;
const OMEGA: f64 = 2.0 * std::f64::consts::PI;
const Q0: [f64; 3] = [0.78539528, -0.84882415, -1.31432019];
const MU_SHOT: f64 = -0.0345;

/// The Jacobian rows (a, b) of the planar 3-link arm's tip at q: a = ∂x/∂q,
/// b = ∂y/∂q.
fn jacobian(q: &[f64]) -> ([f64; 3], [f64; 3]) {
    let (a1, a2, a3) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
    let (s, c) = (
        [a1.sin(), a2.sin(), a3.sin()],
        [a1.cos(), a2.cos(), a3.cos()],
    );
    let a = [
        -(L[0] * s[0] + L[1] * s[1] + L[2] * s[2]),
        -(L[1] * s[1] + L[2] * s[2]),
        -(L[2] * s[2]),
    ];
    let b = [
        L[0] * c[0] + L[1] * c[1] + L[2] * c[2],
        L[1] * c[1] + L[2] * c[2],
        L[2] * c[2],
    ];
    (a, b)
}

/// The velocity-norm shot's right-hand side, as `sweep.c` writes it:
/// y = (q, q̇, cost), q̈ = J⁺(ẍ_path − J̇q̇), cost' = |q̇|²/2.
fn arm(t: f64, y: &[f64], f: &mut [f64]) {
    let a1 = y[0];
    let a2 = a1 + y[1];
    let a3 = a2 + y[2];
    let (s1, c1, s2, c2, s3, c3) = (a1.sin(), a1.cos(), a2.sin(), a2.cos(), a3.sin(), a3.cos());
    let w1 = y[3];
    let w2 = w1 + y[4];
    let w3 = w2 + y[5];
    let j0x = -(L[0] * s1 + L[1] * s2 + L[2] * s3);
    let j0y = L[0] * c1 + L[1] * c2 + L[2] * c3;
    let j1x = -(L[1] * s2 + L[2] * s3);
    let j1y = L[1] * c2 + L[2] * c3;
    let j2x = -(L[2] * s3);
    let j2y = L[2] * c3;
    let jx = -(L[0] * w1 * w1 * c1 + L[1] * w2 * w2 * c2 + L[2] * w3 * w3 * c3);
    let jy = -(L[0] * w1 * w1 * s1 + L[1] * w2 * w2 * s2 + L[2] * w3 * w3 * s3);
    let (st, ct) = (OMEGA * t).sin_cos();
    let bx = CIRCLE_R * OMEGA * OMEGA * ct - jx;
    let by = CIRCLE_R * OMEGA * OMEGA * st - jy;
    let a = j0x * j0x + j1x * j1x + j2x * j2x;
    let b = j0x * j0y + j1x * j1y + j2x * j2y;
    let d = j0y * j0y + j1y * j1y + j2y * j2y;
    let det = a * d - b * b;
    let lx = (d * bx - b * by) / det;
    let ly = (-b * bx + a * by) / det;
    f[0] = y[3];
    f[1] = y[4];
    f[2] = y[5];
    f[3] = j0x * lx + j0y * ly;
    f[4] = j1x * lx + j1y * ly;
    f[5] = j2x * lx + j2y * ly;
    f[6] = 0.5 * (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]);
}

/// The shot's start: q0, q̇0 = J⁺ẋ(0) − μN with ẋ(0) = (0, −Rω) and N the unit
/// null vector (b × a)/‖b × a‖, cost 0.
fn arm_start() -> [f64; 7] {
    let (a, b) = jacobian(&Q0);
    let n = [
        b[1] * a[2] - b[2] * a[1],
        b[2] * a[0] - b[0] * a[2],
        b[0] * a[1] - b[1] * a[0],
    ];
    let nn = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    // J⁺ẋ = Jᵀ (J Jᵀ)⁻¹ ẋ
    let dot = |u: &[f64; 3], v: &[f64; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let (aa, ab, bb) = (dot(&a, &a), dot(&a, &b), dot(&b, &b));
    let det = aa * bb - ab * ab;
    let xd = [0.0, -CIRCLE_R * OMEGA];
    let lx = (bb * xd[0] - ab * xd[1]) / det;
    let ly = (-ab * xd[0] + aa * xd[1]) / det;
    let mut y = [0.0; 7];
    for i in 0..3 {
        y[i] = Q0[i];
        y[3 + i] = a[i] * lx + b[i] * ly - MU_SHOT * n[i] / nn;
    }
    y
}

fn solve<S: System<Stop = std::convert::Infallible>>(
    m: Method,
    mut f: S,
    y0: &[f64],
    t1: f64,
    tol: f64,
) -> (Vec<f64>, Stats) {
    let mut y = y0.to_vec();
    let stats = Integrator::new(m, y.len())
        .integrate(&mut f, 0.0, &mut y, t1, &Options::tol(tol), &mut NoObserver)
        .unwrap();
    (y, stats)
}

/// The fastest of 50 batches of 20 calls, per call, in ns: on a shared
/// machine the minimum is what the code costs, the mean what the neighbours do.
fn min_ns(mut f: impl FnMut()) -> f64 {
    (0..50)
        .map(|_| {
            let t = std::time::Instant::now();
            for _ in 0..20 {
                f();
            }
            t.elapsed().as_nanos() as f64 / 20.0
        })
        .fold(f64::INFINITY, f64::min)
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt()
}

const METHODS: [(&str, Method); 3] = [
    ("dop853", Method::Dop853),
    ("vern7", Method::Vern7),
    ("vern9", Method::Vern9),
];

fn bench(c: &mut Criterion) {
    let mut dy = [0.0; 7];
    let ya = arm_start();
    let rhs_arm = min_ns(|| {
        for _ in 0..100 {
            arm(0.3, black_box(&ya), black_box(&mut dy));
        }
    }) / 100.0;
    let rhs_aren = min_ns(|| {
        for _ in 0..100 {
            arenstorf(0.3, black_box(&Y0), black_box(&mut dy[..4]));
        }
    }) / 100.0;
    eprintln!("one evaluation: Arenstorf {rhs_aren:.1} ns, arm {rhs_arm:.1} ns (min)");
    for tol in [1e-8, 1e-10, 1e-12] {
        for (name, m) in METHODS {
            let (y, stats) = solve(m, arenstorf, &Y0, T, tol);
            eprintln!(
                "arenstorf/{name}/{tol:e}: {} evaluations ({} accepted, {} rejected), returns {:.2e} off",
                stats.evaluations,
                stats.accepted,
                stats.rejected,
                dist(&y, &Y0)
            );
            let opts = Options::tol(tol);
            let mut int = Integrator::new(m, 4);
            let ns = min_ns(|| {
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
            });
            eprintln!("arenstorf/{name}/{tol:e}: min {:.1} µs per solve", ns / 1e3);
            c.bench_function(&format!("arenstorf/{name}/{tol:e}"), |b| {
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
    let y0 = arm_start();
    let (yref, _) = solve(Method::Dop853, OfLength::<7, _>(arm), &y0, 1.0, 1e-13);
    let arm_methods = [("dopri5", Method::Dopri5)].into_iter().chain(METHODS);
    for tol in [1e-8, 1e-10, 1e-12] {
        for (name, m) in arm_methods.clone() {
            let (y, stats) = solve(m, OfLength::<7, _>(arm), &y0, 1.0, tol);
            eprintln!(
                "arm3/{name}/{tol:e}: {} evaluations ({} accepted, {} rejected), |q(1) − ref| {:.2e}",
                stats.evaluations,
                stats.accepted,
                stats.rejected,
                dist(&y[..3], &yref[..3])
            );
            let opts = Options::tol(tol);
            let mut int = Integrator::new(m, 7);
            let ns = min_ns(|| {
                let mut y = y0;
                int.integrate(
                    &mut OfLength::<7, _>(arm),
                    0.0,
                    black_box(&mut y),
                    1.0,
                    &opts,
                    &mut NoObserver,
                )
                .unwrap();
            });
            eprintln!("arm3/{name}/{tol:e}: min {:.1} µs per shot", ns / 1e3);
            c.bench_function(&format!("arm3/{name}/{tol:e}"), |b| {
                b.iter(|| {
                    let mut y = y0;
                    int.integrate(
                        &mut OfLength::<7, _>(arm),
                        0.0,
                        black_box(&mut y),
                        1.0,
                        &opts,
                        &mut NoObserver,
                    )
                    .unwrap();
                    y
                })
            });
        }
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
