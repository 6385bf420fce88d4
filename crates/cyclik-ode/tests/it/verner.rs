//! Verner's 7(6) and 9(8) pairs: accuracy on problems with known solutions,
//! convergence order, orbits, dense output, agreement with the
//! `differential-equations` crate, and failures.

use cyclik_ode::{Integrator, Method, NoObserver, Observer, Options, Sampler, Stats, StepView};

const VERNER: [Method; 2] = [Method::Vern7, Method::Vern9];

fn solve(
    method: Method,
    f: &mut dyn FnMut(f64, &[f64], &mut [f64]),
    y0: &[f64],
    t1: f64,
    opts: &Options,
) -> (Vec<f64>, Stats) {
    let mut y = y0.to_vec();
    let mut int = Integrator::new(method, y.len());
    let stats = int
        .integrate(f, 0.0, &mut y, t1, opts, &mut NoObserver)
        .unwrap();
    (y, stats)
}

fn oscillator(_t: f64, y: &[f64], dy: &mut [f64]) {
    dy[0] = y[1];
    dy[1] = -y[0];
}

/// Options for equal steps of `h`: a tolerance no step can fail, the first
/// step and the largest step both `h`.
fn fixed_step(h: f64) -> Options {
    // a hair over h, so that rounding in t adds no sliver of a last step
    let h = h * (1.0 + 1e-12);
    let mut o = Options::tol(1e3);
    o.first_step = Some(h);
    o.max_step = h;
    o
}

#[test]
fn exponential_decay_is_exact_to_the_tolerance() {
    let exact = (-2.0f64).exp();
    for m in VERNER {
        for tol in [1e-8, 1e-10, 1e-12] {
            let (y, s) = solve(
                m,
                &mut |_t, y, dy| dy[0] = -y[0],
                &[1.0],
                2.0,
                &Options::tol(tol),
            );
            let e = (y[0] - exact).abs();
            eprintln!("{m:?} y'=-y tol {tol:e}: error {e:.2e}, {s:?}");
            assert!(e < 10.0 * tol, "{m:?} tol {tol}: error {e}");
        }
    }
}

#[test]
fn harmonic_oscillator_is_exact_to_the_tolerance() {
    let t1 = 10.0;
    for m in VERNER {
        for tol in [1e-8, 1e-10, 1e-12] {
            let (y, s) = solve(m, &mut oscillator, &[1.0, 0.0], t1, &Options::tol(tol));
            let e = (y[0] - t1.cos()).hypot(y[1] + t1.sin());
            eprintln!("{m:?} oscillator tol {tol:e}: error {e:.2e}, {s:?}");
            // over 1.6 periods the global error stays within 10·tol
            assert!(e < 10.0 * tol, "{m:?} tol {tol}: error {e}");
        }
    }
}

/// Kepler's problem, μ = 1, a = 1 (period 2π), eccentricity `e`, from perihelion.
fn kepler(_t: f64, y: &[f64], dy: &mut [f64]) {
    let r3 = (y[0] * y[0] + y[1] * y[1]).powf(1.5);
    dy[0] = y[2];
    dy[1] = y[3];
    dy[2] = -y[0] / r3;
    dy[3] = -y[1] / r3;
}

fn kepler_start(e: f64) -> [f64; 4] {
    [1.0 - e, 0.0, 0.0, ((1.0 + e) / (1.0 - e)).sqrt()]
}

fn kepler_energy(y: &[f64]) -> f64 {
    0.5 * (y[2] * y[2] + y[3] * y[3]) - 1.0 / y[0].hypot(y[1])
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt()
}

const ARENSTORF_MU: f64 = 0.012277471;
const ARENSTORF_T: f64 = 17.0652165601579625588917206249;
const ARENSTORF_Y0: [f64; 4] = [0.994, 0.0, 0.0, -2.00158510637908252240537862224];

fn arenstorf(_t: f64, y: &[f64], dy: &mut [f64]) {
    let mu = ARENSTORF_MU;
    let mp = 1.0 - mu;
    let d1 = ((y[0] + mu).powi(2) + y[1].powi(2)).powf(1.5);
    let d2 = ((y[0] - mp).powi(2) + y[1].powi(2)).powf(1.5);
    dy[0] = y[2];
    dy[1] = y[3];
    dy[2] = y[0] + 2.0 * y[3] - mp * (y[0] + mu) / d1 - mu * (y[0] - mp) / d2;
    dy[3] = y[1] - 2.0 * y[2] - mp * y[1] / d1 - mu * y[1] / d2;
}

/// Arenstorf's equations with their variational equations Φ' = J(y) Φ:
/// state (y, Φ row-major), 20 components.
fn arenstorf_variational(t: f64, z: &[f64], dz: &mut [f64]) {
    arenstorf(t, &z[..4], &mut dz[..4]);
    let (x, y) = (z[0], z[1]);
    // the Hessian part of the two attractions, −m (I/r³ − 3 d dᵀ/r⁵)
    let mut g = [[0.0; 2]; 2];
    for (m, px) in [
        (1.0 - ARENSTORF_MU, -ARENSTORF_MU),
        (ARENSTORF_MU, 1.0 - ARENSTORF_MU),
    ] {
        let d = [x - px, y];
        let r2 = d[0] * d[0] + d[1] * d[1];
        let (r3, r5) = (r2.powf(1.5), r2.powf(2.5));
        for a in 0..2 {
            for b in 0..2 {
                let id = if a == b { 1.0 } else { 0.0 };
                g[a][b] -= m * (id / r3 - 3.0 * d[a] * d[b] / r5);
            }
        }
    }
    let jac = [
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [1.0 + g[0][0], g[0][1], 0.0, 2.0],
        [g[1][0], 1.0 + g[1][1], -2.0, 0.0],
    ];
    for r in 0..4 {
        for c in 0..4 {
            dz[4 + 4 * r + c] = (0..4).map(|k| jac[r][k] * z[4 + 4 * k + c]).sum();
        }
    }
}

fn inverse4(m: [[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut a = m;
    let mut inv = [[0.0; 4]; 4];
    for i in 0..4 {
        inv[i][i] = 1.0;
    }
    for col in 0..4 {
        let p = (col..4)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap();
        a.swap(col, p);
        inv.swap(col, p);
        let d = a[col][col];
        for c in 0..4 {
            a[col][c] /= d;
            inv[col][c] /= d;
        }
        for r in 0..4 {
            if r != col {
                let f = a[r][col];
                for c in 0..4 {
                    a[r][c] -= f * a[col][c];
                    inv[r][c] -= f * inv[col][c];
                }
            }
        }
    }
    inv
}

fn matmul(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

/// Records every accepted step: (t_old, y_old, t, y).
#[derive(Default)]
struct StepLog(Vec<(f64, [f64; 4], f64, [f64; 4])>);

impl Observer for StepLog {
    fn step(&mut self, s: &StepView<'_>) {
        let v = |y: &[f64]| [y[0], y[1], y[2], y[3]];
        self.0.push((s.t_old, v(s.y_old), s.t, v(s.y)));
    }
}

/// A first-order bound on the return error of one Arenstorf orbit, from the
/// steps an integrator took.
///
/// The global error at T is, to first order in the local errors,
/// Σ_i Φ(T, t_(i+1)) ℓ_i, where ℓ_i = y_(i+1) − φ(t_(i+1); t_i, y_i) is the
/// local error of step i (φ the exact flow) and Φ(T, t) = Φ(T, 0) Φ(t, 0)⁻¹ the
/// flow's linearisation, so it is at most Σ_i ‖Φ(T, t_(i+1))‖_F ‖ℓ_i‖₂. Here
/// φ is DOP853 at 1e-14 over the one step and Φ the variational equations
/// (DOP853 at 1e-13) sampled at the step ends. Returns the bound and the
/// first-order prediction ‖Σ_i Φ(T, t_(i+1)) ℓ_i‖₂ itself.
fn arenstorf_bound(log: &StepLog) -> (f64, f64) {
    let times: Vec<f64> = log.0.iter().map(|s| s.2).collect();
    let mut z = [0.0; 20];
    z[..4].copy_from_slice(&ARENSTORF_Y0);
    for i in 0..4 {
        z[4 + 5 * i] = 1.0;
    }
    let mut sampler = Sampler::new(times);
    Integrator::new(Method::Dop853, 20)
        .integrate(
            &mut arenstorf_variational,
            0.0,
            &mut z,
            ARENSTORF_T,
            &Options::tol(1e-13),
            &mut sampler,
        )
        .unwrap();
    let phi = |z: &[f64]| {
        let mut m = [[0.0; 4]; 4];
        for r in 0..4 {
            for c in 0..4 {
                m[r][c] = z[4 + 4 * r + c];
            }
        }
        m
    };
    let phi_t = phi(&z);
    let mut exact = Integrator::new(Method::Dop853, 4);
    let (mut bound, mut predicted) = (0.0, [0.0; 4]);
    for (v, (t_old, y_old, t, y)) in sampler.values.iter().zip(&log.0) {
        let mut local = *y_old;
        exact
            .integrate(
                &mut arenstorf,
                *t_old,
                &mut local,
                *t,
                &Options::tol(1e-14),
                &mut NoObserver,
            )
            .unwrap();
        let prop = matmul(&phi_t, &inverse4(phi(v)));
        let norm = prop.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
        bound += norm * dist(y, &local);
        for r in 0..4 {
            predicted[r] += (0..4).map(|c| prop[r][c] * (y[c] - local[c])).sum::<f64>();
        }
    }
    (bound, dist(&predicted, &[0.0; 4]))
}

/// The bound of [`arenstorf_bound`], stated: ‖y(T) − y0‖ ≤ Σ_i ‖Φ(T, t_(i+1))‖_F ‖ℓ_i‖
/// (first order in the local errors). Measured (return error, prediction,
/// bound): at 1e-10 DOP853 8.87e-7, 8.88e-7, 1.4e-4; Vern7 2.81e-7, 2.81e-7,
/// 1.2e-5; Vern9 1.76e-7, 1.76e-7, 4.2e-5. At 1e-12 DOP853 1.01e-9, 1.18e-9,
/// 1.7e-6; Vern7 3.61e-9, 3.43e-9, 1.7e-7; Vern9 1.23e-9, 5.0e-10, 5.8e-7.
/// The bound is loose by the cancellation among the propagated errors; the
/// prediction is the error.
#[test]
fn arenstorf_orbit_closes_within_the_propagated_local_errors() {
    for tol in [1e-10, 1e-12] {
        for m in [Method::Dop853, Method::Vern7, Method::Vern9] {
            let mut y = ARENSTORF_Y0;
            let mut log = StepLog::default();
            let stats = Integrator::new(m, 4)
                .integrate(
                    &mut arenstorf,
                    0.0,
                    &mut y,
                    ARENSTORF_T,
                    &Options::tol(tol),
                    &mut log,
                )
                .unwrap();
            let e = dist(&y, &ARENSTORF_Y0);
            let (bound, predicted) = arenstorf_bound(&log);
            eprintln!(
                "{m:?} tol {tol:e}: returns {e:.2e} off, predicted {predicted:.2e} bound {bound:.2e}, {stats:?}"
            );
            assert!(e <= bound, "{m:?} tol {tol}: {e} off, bound {bound}");
            // the first-order prediction is the error itself: to 10% at 1e-10;
            // at 1e-12 the local errors are within ~100× of the reference
            // flow's own (DOP853 at 1e-14), so to a factor 3
            let slack = if tol > 1e-11 { 1.1 } else { 3.0 };
            assert!(
                e < slack * predicted && predicted < slack * e,
                "{m:?} tol {tol}: {e} off, predicted {predicted}"
            );
            // in tolerance units: the orbit amplifies local errors ~10⁴-fold
            assert!(e < 1e4 * tol, "{m:?} tol {tol}: {e} off");
        }
    }
}

#[test]
fn convergence_order_on_halving_a_fixed_step() {
    // the harmonic oscillator over [0, 10]: the error ratio per halving tends
    // to 2^p (measured: Vern7 328, 219, 157, 136; Vern9 2027, 1118, 710, 546)
    for (m, p, ns) in [(Method::Vern7, 7, [32, 64]), (Method::Vern9, 9, [32, 64])] {
        let err = |n: usize| {
            let (y, s) = solve(
                m,
                &mut oscillator,
                &[1.0, 0.0],
                10.0,
                &fixed_step(10.0 / n as f64),
            );
            assert_eq!((s.accepted, s.rejected), (n, 0), "{m:?}: {s:?}");
            (y[0] - 10f64.cos()).hypot(y[1] + 10f64.sin())
        };
        let order = (err(ns[0]) / err(ns[1])).log2();
        assert!(
            (order - p as f64).abs() < 0.4,
            "{m:?}: observed order {order}"
        );
    }
    // a nonlinear one, the pendulum θ'' = −sin θ from θ = 2 over [0, 10],
    // against DOP853 at 1e-15 (measured log2 ratios: Vern7 7.5, 9.1, 8.6,
    // 7.9; Vern9 6.7, 10.7, 9.8 before round-off)
    let mut pendulum = |_t: f64, y: &[f64], dy: &mut [f64]| {
        dy[0] = y[1];
        dy[1] = -y[0].sin();
    };
    let y0 = [2.0, 0.0];
    let (yref, _) = solve(
        Method::Dop853,
        &mut pendulum,
        &y0,
        10.0,
        &Options::tol(1e-15),
    );
    for (m, p, ns) in [
        (Method::Vern7, 7, [32, 64, 128]),
        (Method::Vern9, 9, [16, 32, 64]),
    ] {
        let mut err = |n: usize| {
            let (y, _) = solve(m, &mut pendulum, &y0, 10.0, &fixed_step(10.0 / n as f64));
            dist(&y, &yref)
        };
        let e: Vec<f64> = ns.iter().map(|&n| err(n)).collect();
        for w in e.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!(
                order > p as f64 - 0.5,
                "{m:?}: observed order {order} ({e:?})"
            );
        }
    }
}

#[test]
fn kepler_orbit_keeps_energy_and_closes() {
    // e = 0.6: the perihelion speed is 2, the aphelion 0.5; one period is 2π
    let t = 2.0 * std::f64::consts::PI;
    let y0 = kepler_start(0.6);
    let e0 = kepler_energy(&y0);
    for m in VERNER {
        for tol in [1e-8, 1e-10, 1e-12] {
            let (y, s) = solve(m, &mut kepler, &y0, t, &Options::tol(tol));
            let de = (kepler_energy(&y) - e0).abs();
            let dx = dist(&y, &y0);
            eprintln!("{m:?} Kepler tol {tol:e}: energy {de:.2e}, return {dx:.2e}, {s:?}");
            assert!(de < 10.0 * tol, "{m:?} tol {tol}: energy drifts {de}");
            // the phase error grows through the period: a few hundred tol
            assert!(dx < 1e3 * tol, "{m:?} tol {tol}: returns {dx} off");
        }
    }
}

#[test]
fn agrees_with_the_differential_equations_crate() {
    use differential_equations::prelude::*;
    struct Kepler;
    impl ODE<f64, [f64; 4]> for Kepler {
        fn diff(&self, t: f64, y: &[f64; 4], dydt: &mut [f64; 4]) {
            kepler(t, y, dydt);
        }
    }
    let t1 = 5.0;
    let y0 = kepler_start(0.3);
    // their Verner 9(8) at 1e-14 as the reference
    let theirs = IVP::ode(&Kepler, 0.0, t1, y0)
        .method(ExplicitRungeKutta::rkv989e().rtol(1e-14).atol(1e-14))
        .solve()
        .unwrap();
    let theirs = *theirs.y.last().unwrap();
    for m in VERNER {
        for tol in [1e-8, 1e-10] {
            let (y, _) = solve(m, &mut kepler, &y0, t1, &Options::tol(tol));
            let d = dist(&y, &theirs);
            eprintln!("{m:?} vs differential-equations rkv989e, tol {tol:e}: {d:.2e}");
            assert!(d < 10.0 * tol, "{m:?} tol {tol}: {d} from theirs");
        }
    }
}

#[test]
fn dense_output_matches_the_exact_solution() {
    let times: Vec<f64> = (0..=200).map(|k| 0.05 * k as f64).collect();
    for m in VERNER {
        for tol in [1e-8, 1e-11] {
            let mut sampler = Sampler::new(times.clone());
            let mut y = vec![1.0, 0.0];
            let s = Integrator::new(m, 2)
                .integrate(
                    &mut oscillator,
                    0.0,
                    &mut y,
                    10.0,
                    &Options::tol(tol),
                    &mut sampler,
                )
                .unwrap();
            assert_eq!(sampler.values.len(), times.len());
            // 17 to 80 steps for 201 samples: most samples are interior
            assert!(s.accepted < times.len() / 2, "{s:?}");
            let worst = times
                .iter()
                .zip(&sampler.values)
                .map(|(t, v)| (v[0] - t.cos()).abs().max((v[1] + t.sin()).abs()))
                .fold(0.0, f64::max);
            eprintln!("{m:?} dense tol {tol:e}: worst {worst:.2e}, {s:?}");
            // the interpolant is of the method's order: its error stays
            // within the global error scale, 10·tol
            assert!(
                worst < 10.0 * tol,
                "{m:?} tol {tol}: worst dense error {worst}"
            );
        }
    }
}

#[test]
fn dense_output_order_follows_the_method() {
    // one step of length h, interpolated at θ = 0.3: the local error of a
    // p-th order interpolant falls about 2^(p+1)-fold per halving of h
    struct At(f64);
    impl Observer for At {
        fn wants_dense(&self) -> bool {
            true
        }
        fn step(&mut self, s: &StepView<'_>) {
            let mut v = [0.0; 2];
            let t = s.t_old + 0.3 * (s.t - s.t_old);
            assert!(s.has_dense() && s.interpolate(t, &mut v));
            self.0 = (v[0] - t.cos()).hypot(v[1] + t.sin());
        }
    }
    for (m, p, h) in [(Method::Vern7, 7, 0.8), (Method::Vern9, 9, 1.6)] {
        let errs: Vec<f64> = [h, h / 2.0]
            .iter()
            .map(|&h| {
                let mut o = At(0.0);
                let mut y = vec![1.0, 0.0];
                Integrator::new(m, 2)
                    .integrate(&mut oscillator, 0.0, &mut y, h, &fixed_step(h), &mut o)
                    .unwrap();
                o.0
            })
            .collect();
        let order = (errs[0] / errs[1]).log2();
        eprintln!("{m:?} dense local order {order:.2} ({errs:?})");
        assert!(order > (p + 1) as f64 - 0.7, "{m:?}: {order} ({errs:?})");
    }
}
