//! Beyond the paper (docs/method.md): Newton, sensitivities, extremals, the fully
//! periodic optimum and its second-order check, drift, redundancy above 1 (other
//! tasks and posture terms: tasks_and_postures.rs).

use cyclik_dynamics::PointMasses;
use cyclik_kinematics::{Chain, NullBasis, PlanarChain};
use cyclik_periodic::*;

const A: [f64; 3] = [0.7854, -0.8488, -1.3143];
const C: [f64; 3] = [-0.47124, 1.7875, -1.8734];

fn arm() -> PlanarChain {
    PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap()
}

pub(crate) type P<K = VelocityNorm> = Problem<PlanarChain, Circle, K>;

fn problem<K: Metric>(q0: &[f64], cost: Cost<K>) -> P<K> {
    Problem::builder(arm(), Circle::paper())
        .cost(cost)
        .start(q0)
        .tol(1e-10)
        .build()
        .unwrap()
}

#[test]
fn newton_reaches_the_gradient_solutions_in_a_handful_of_shots() {
    // Both driven to H ≤ 1e-20 (‖e‖ ≈ 1.4e-10, the integrator's resolution);
    // the gradient iteration takes 12 to 25 iterations there, Newton 3 or 4 shots.
    for (q0, mu0) in [(A, 0.0), (A, 5.0), (C, 0.0)] {
        let p = problem(&q0, Cost::velocity());
        let opts = SearchOptions::new(1e-20);
        let g = solve_gradient(&p, &[mu0], opts).unwrap();
        let n = solve_newton(&p, &[mu0], opts).unwrap();
        assert!(g.converged && n.converged);
        assert_eq!(
            (g.method, n.method),
            (SearchMethod::Gradient, SearchMethod::Newton)
        );
        assert_eq!((g.stop, n.stop), (Stop::Converged, Stop::Converged));
        assert!(g.shot.h <= 1e-20 && n.shot.h <= 1e-20);
        assert!(
            (g.shot.mu[0] - n.shot.mu[0]).abs() < 1e-9,
            "{mu0}: {} vs {}",
            g.shot.mu[0],
            n.shot.mu[0]
        );
        assert!(n.shots <= 6, "newton took {} shots", n.shots);
        assert!(g.shots > n.shots);
    }
}

fn sensitivity_matches_a_central_difference<K: Metric>(p: &P<K>) {
    let mu = 0.3;
    let s = shoot_sensitive(p, p.start(), &[mu]).unwrap();
    let h = 1e-4;
    let sp = shoot(p, &[mu + h], ShotOptions::default()).unwrap();
    let sm = shoot(p, &[mu - h], ShotOptions::default()).unwrap();
    // central difference error: h²·q''' ~ 1e-8, plus integrator noise tol/h ~ 1e-6
    for i in 0..3 {
        let fd = (sp.q1[i] - sm.q1[i]) / (2.0 * h);
        let fdd = (sp.qd1[i] - sm.qd1[i]) / (2.0 * h);
        assert!(
            (fd - s.dq1[0][i]).abs() < 1e-5 * (1.0 + fd.abs()),
            "{} dq[{i}]: {fd} vs {}",
            p.cost().name(),
            s.dq1[0][i]
        );
        assert!(
            (fdd - s.dqd1[0][i]).abs() < 1e-5 * (1.0 + fdd.abs()),
            "{} dqd[{i}]: {fdd} vs {}",
            p.cost().name(),
            s.dqd1[0][i]
        );
    }
    // and the shot itself is the plain shot to the tolerance
    let plain = shoot(p, &[mu], ShotOptions::default()).unwrap();
    for i in 0..3 {
        assert!((plain.q1[i] - s.shot.q1[i]).abs() < 1e-8);
    }
}

#[test]
fn sensitivity_matches_a_central_difference_of_shots() {
    sensitivity_matches_a_central_difference(&problem(&A, Cost::velocity()));
    sensitivity_matches_a_central_difference(&problem(
        &A,
        Cost::kinetic(PointMasses::unit(&arm())),
    ));
}

#[test]
fn task_1_has_five_extremals_and_the_one_near_zero_is_global() {
    let p = problem(&A, Cost::velocity());
    let w = p.start().manipulability();
    let ex = extremals(
        &p,
        ExtremalOptions::default()
            .range(-w, w)
            .samples(401)
            .h_tol(default_h_tol(1e-10)),
    )
    .unwrap();
    let mus: Vec<f64> = ex.iter().map(|e| e.shot.mu[0]).collect();
    assert_eq!(ex.len(), 5, "{mus:?}");
    for (m, want) in mus.iter().zip([-10.5, -5.0, 0.0, 5.0, 10.5]) {
        assert!((m - want).abs() < 0.5, "{mus:?}");
    }
    assert!(ex[2].global && ex.iter().filter(|e| e.global).count() == 1);
    assert!((ex[2].shot.mu[0] - -0.03451039).abs() < 1e-6);
    assert!((ex[3].shot.mu[0] - 4.8827088).abs() < 1e-5);
    let windings: Vec<i64> = ex.iter().map(|e| e.shot.winding.unwrap()).collect();
    assert_eq!(windings, vec![-2, -1, 0, 1, 2]);
    assert!(ex.iter().all(|e| e.shot.h <= default_h_tol(1e-10)));
}

#[test]
fn each_refined_extremal_is_newtons_zero_to_the_h_tolerance() {
    // the refinement (Chandrupatla's method on plain shots) goes on to the
    // closing tolerance of a solve, H ≤ 50·tol² = 5e-19, or until its
    // bracket collapses (2e-14 relative in μ: H up to 2e-17 at |μ| ≈ 15),
    // i.e. ‖e‖ ≤ 6.4e-9; with the slope of Nᵀe at these zeros (1.6 to 2.6 per
    // rad/s) μ is then within 4e-9 of the zero that Newton reaches at
    // H ≤ 1e-20, and the cost, linear in μ there, within 2e-9 relative (the
    // paper's H ≤ 1e-14 left 6e-8 in μ and 8e-9 in the kinetic cost)
    closes_like_newton(&problem(&A, Cost::velocity()), 5);
    closes_like_newton(&problem(&A, Cost::kinetic(PointMasses::unit(&arm()))), 6);
}

fn closes_like_newton<K: Metric + Clone>(p: &P<K>, count: usize) {
    let ex = extremals(p, ExtremalOptions::default()).unwrap();
    assert_eq!(ex.len(), count);
    for e in &ex {
        let n = solve_newton(p, &e.shot.mu, SearchOptions::new(1e-20)).unwrap();
        assert!(n.converged, "{n:?}");
        let d = (n.shot.mu[0] - e.shot.mu[0]).abs();
        assert!(
            d < 1e-8,
            "extremal {} vs Newton {}",
            e.shot.mu[0],
            n.shot.mu[0]
        );
        let rel = (n.shot.cost - e.shot.cost).abs() / n.shot.cost;
        assert!(
            rel < 2e-9,
            "cost {} vs Newton {}: {rel:e}",
            e.shot.cost,
            n.shot.cost
        );
    }
}

#[test]
fn the_fully_periodic_optimum_has_no_velocity_jump_and_costs_less() {
    let p = problem(&A, Cost::velocity());
    let a = solve_gradient(&p, &[0.0], SearchOptions::new(default_h_tol(1e-10))).unwrap();
    let opts = PeriodicOptions::default()
        .g_tol(50.0 * 1e-20)
        .max_shots(200);
    let s = solve_periodic(&p, &[0.0], opts).unwrap();
    assert!(s.converged, "{s:?}");
    assert_eq!(s.stop, Stop::Converged);
    assert!(s.residual <= 50.0 * 1e-20);
    let mism = s.shot.qd_mismatch.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!(mism < 1e-8, "velocity mismatch {mism}");
    assert!(s.shot.h < 1e-18, "H = {}", s.shot.h);
    assert!(
        s.shot.cost < a.shot.cost,
        "{} vs {}",
        s.shot.cost,
        a.shot.cost
    );
    // its start posture is on the path, and it is the start the solution holds
    let x = p.chain().forward(&s.shot.q0);
    assert!((x[0] - 5.0).abs() < 1e-12 && x[1].abs() < 1e-12);
    assert_eq!(s.start.q0(), &s.shot.q0[..]);
    // the global search over the manifold finds no worse
    let g = solve_periodic_global(&p, opts.seeds(16)).unwrap();
    assert!(g.converged && g.shot.cost <= s.shot.cost + 1e-9);
    assert_eq!(
        g.stationary.map(|st| st.kind),
        Some(StationaryKind::Minimum)
    );
}

/// r* at q0 + NΔ projected: fixed-start Newton from the μ of `s`, in the
/// fresh basis there (q̇0 = J⁺ẋ − Nμ with J⁺ẋ ⟂ N: μ = −Nᵀq̇0).
fn r_star(p: &P, s: &PeriodicSolution, delta: f64) -> f64 {
    let shift = s.start.null().mul(&[delta]);
    let q: Vec<f64> = (0..3).map(|i| s.start.q0()[i] + shift[i]).collect();
    let pq = p.with_start(&q).unwrap();
    let mu0 = [-pq.start().null().mul_t(&s.shot.qd0)[0]];
    let n = solve_newton(&pq, &mu0, SearchOptions::new(50.0 * 1e-20)).unwrap();
    assert!(n.converged && n.shot.winding == Some(0), "{n:?}");
    n.shot.cost
}

#[test]
fn task_1s_fully_periodic_optimum_is_a_minimum_along_the_self_motion_set() {
    let p = problem(&A, Cost::velocity());
    let s = solve_periodic(&p, &[0.0], PeriodicOptions::default()).unwrap();
    let st = s.stationary.clone().expect("checked");
    assert_eq!((st.kind, s.descents), (StationaryKind::Minimum, 0));
    assert_eq!(st.step, difference_step(1e-10));
    assert_eq!(st.step, 0.02);
    assert_eq!(st.curvature.len(), 1);
    let c = st.curvature[0];
    assert!(c > 100.0 * resolution(1e-10, s.shot.cost, st.step), "{c}");
    // a direct second difference at five times the step: its truncation
    // error is Δ²/12·|r*⁗| ≤ 1e-3 for |r*⁗| ≤ 1.2 (about 0.3 here), its
    // noise 4ε/Δ² with ε = tol·r* ≈ 2.6e-10 is 1e-7
    let big = 0.1;
    let fd = (r_star(&p, &s, big) - 2.0 * r_star(&p, &s, 0.0) + r_star(&p, &s, -big)) / (big * big);
    assert!(
        (fd - c).abs() < big * big / 12.0 * 1.2 + 1e-7,
        "{fd} vs {c}"
    );
    assert!((c - 0.75874).abs() < 1e-4, "{c}");
    assert_eq!(
        classify_periodic(&p, &s, PeriodicOptions::default()).unwrap(),
        Some(st)
    );
}

/// On Task 1's self-motion loop of x(t0) r* (the winding-0 extremal,
/// continued) has two minima, the optimum from A and its mirror image, cost
/// 2.6261745, and two maxima between them, cost 5.6372639 (sampled every
/// 0.1 rad along the loop); this posture is 0.07 rad from one of the maxima.
const NEAR_MAX: [f64; 3] = [0.455, -1.769, 1.896];

#[test]
fn a_maximum_of_r_star_is_left_downhill_to_a_minimum_of_lower_cost() {
    let p = problem(&NEAR_MAX, Cost::velocity());
    let fixed = solve_newton(&p, &[0.0], SearchOptions::new(1e-20)).unwrap();
    assert_eq!(fixed.shot.winding, Some(0));
    let mu0 = fixed.shot.mu.clone();
    // without the descent Newton converges to the maximum
    let top = solve_periodic(&p, &mu0, PeriodicOptions::default().descents(0)).unwrap();
    assert!(top.converged);
    let st = top.stationary.clone().expect("checked");
    assert_eq!((st.kind, top.descents), (StationaryKind::Maximum, 0));
    assert!((st.curvature[0] + 2.942).abs() < 1e-2, "{:?}", st.curvature);
    assert!(
        (top.shot.cost - 5.6372639).abs() < 1e-6,
        "{}",
        top.shot.cost
    );
    // with it, down to a minimum: the mirror image of the optimum from A
    let s = solve_periodic(&p, &mu0, PeriodicOptions::default()).unwrap();
    assert!(s.converged && s.residual <= 50.0 * 1e-20, "{s:?}");
    let st = s.stationary.clone().expect("checked");
    assert_eq!((st.kind, s.descents), (StationaryKind::Minimum, 1));
    assert!(
        (st.curvature[0] - 0.75874).abs() < 1e-4,
        "{:?}",
        st.curvature
    );
    assert!((s.shot.cost - 2.6261745).abs() < 1e-6, "{}", s.shot.cost);
    let mirror = [-0.82973018, 0.93961711, 1.2134649];
    assert!(
        (0..3).all(|i| (s.shot.q0[i] - mirror[i]).abs() < 1e-6),
        "{:?}",
        s.shot.q0
    );
    let mism = s.shot.qd_mismatch.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!(mism < 1e-8, "velocity mismatch {mism}");
    // α: the first leg, the walk and the second leg, about the arc from the
    // maximum to that minimum (3.4 rad)
    assert!((s.alpha[0].abs() - 3.4).abs() < 0.2, "{:?}", s.alpha);
    assert!(s.iterations > top.iterations && s.shots > top.shots);
}

#[test]
fn resolved_rate_drifts_and_the_global_solution_does_not() {
    let p = problem(&A, Cost::velocity());
    let d = drift(&p, 5).unwrap();
    assert_eq!(d.len(), 5);
    assert!(d[0] > 1e-3, "first-cycle drift {}", d[0]);
    assert!(d.windows(2).all(|w| w[1] > w[0]), "{d:?}");
    let s = solve_newton(&p, &[0.0], SearchOptions::new(1e-20)).unwrap();
    let r = repeat_solution(&p, &s.shot.mu, 5, 1e-20).unwrap();
    assert!(r.iter().all(|v| *v < 1e-8), "{r:?}");
}

#[test]
fn the_local_motion_sampled_in_one_run_is_the_drift_and_stays_on_the_path() {
    let p = problem(&A, Cost::velocity());
    let d = drift(&p, 3).unwrap();
    let times = linspace(0.0, 3.0, 31);
    let qs = local_motion(&p, &times).unwrap();
    assert_eq!(qs.len(), times.len());
    assert_eq!(qs[0], p.start().q0().to_vec());
    // one run against three: both at tol 1e-10, drift ~1e-1, so 1e-7 is wide
    for k in 1..=3 {
        let q = &qs[10 * k];
        let e: f64 = (0..3)
            .map(|i| (q[i] - p.start().q0()[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            (e - d[k - 1]).abs() < 1e-7,
            "cycle {k}: {e} vs {}",
            d[k - 1]
        );
    }
    // resolved-rate control follows the task: the tip on the circle
    for (t, q) in times.iter().zip(&qs) {
        let (x, _, _) = p.task().eval(*t);
        let f = p.chain().forward(q);
        let r = ((f[0] - x[0]).powi(2) + (f[1] - x[1]).powi(2)).sqrt();
        assert!(r < 1e-7, "t = {t}: the tip is {r} off the path");
    }
    assert!(local_motion(&p, &[]).is_err());
    assert!(local_motion(&p, &[0.0, 2.0, 1.0]).is_err());
    assert!(local_motion(&p, &[0.0, f64::NAN]).is_err());
}

pub(crate) fn four_link() -> P {
    let arm = PlanarChain::new(&[3.0, 2.5, 2.0, 1.0]).unwrap();
    // a posture near x(0) = (5, 0), projected by the problem
    Problem::builder(arm, Circle::paper())
        .start(&[0.8267, -0.7205, -1.1012, -1.2279])
        .tol(1e-10)
        .build()
        .unwrap()
}

/// Damped Newton on Nᵀe(μ) = 0 from μ = 0, from `start` (with its own basis),
/// driven to H ≤ `h_tol`: what `solve_newton` does from the problem's start.
fn newton_from(p: &P, start: &Start, h_tol: f64) -> Shot {
    let k = p.redundancy();
    let mut mu = vec![0.0; k];
    let mut s = shoot_sensitive(p, start, &mu).unwrap();
    for _ in 0..20 {
        if s.shot.h <= h_tol {
            return shoot_from(p, start, &mu, ShotOptions::default()).unwrap();
        }
        let jac: Vec<Vec<f64>> = (0..k)
            .map(|r| (0..k).map(|c| start.null().mul_t(&s.dq1[c])[r]).collect())
            .collect();
        let minus_g: Vec<f64> = s.shot.nte.iter().map(|v| -v).collect();
        let step = cyclik_kinematics::linalg::solve_dense(&jac, &minus_g).unwrap();
        let mut lambda = 1.0;
        loop {
            let cand: Vec<f64> = mu.iter().zip(&step).map(|(m, d)| m + lambda * d).collect();
            let c = shoot_sensitive(p, start, &cand).unwrap();
            if c.shot.h < s.shot.h {
                (mu, s) = (cand, c);
                break;
            }
            lambda *= 0.5;
            assert!(lambda > 1e-9, "the line search failed at H = {}", s.shot.h);
        }
    }
    panic!("no convergence: H = {}", s.shot.h);
}

#[test]
fn a_four_link_arms_periodic_optimum_is_a_minimum_in_both_directions() {
    // redundancy 2: the 2×2 Hessian of r* from 9 fixed-start solves
    let p = four_link();
    let s = solve_periodic(&p, &[0.0, 0.0], PeriodicOptions::default()).unwrap();
    let st = s.stationary.expect("checked");
    assert_eq!((st.kind, s.descents), (StationaryKind::Minimum, 0));
    let c = &st.curvature;
    assert!(c.len() == 2 && c[0] <= c[1], "{c:?}");
    assert!(
        (c[0] - 0.2547).abs() < 1e-3 && (c[1] - 0.4204).abs() < 1e-3,
        "{c:?}"
    );
}

#[test]
fn a_four_link_arm_converges_and_the_basis_does_not_matter() {
    let p = four_link();
    assert_eq!(p.redundancy(), 2);
    let n = solve_newton(&p, &[0.0, 0.0], SearchOptions::new(1e-20)).unwrap();
    assert!(n.converged, "{n:?}");
    let g = solve_gradient(&p, &[0.0, 0.0], SearchOptions::new(default_h_tol(1e-10))).unwrap();
    assert!(g.converged, "{g:?}");
    for i in 0..4 {
        assert!((g.shot.qd0[i] - n.shot.qd0[i]).abs() < 1e-5);
    }
    // rotate N by 0.7 rad within the null space: μ changes, q̇(t0) does not
    let (c, s) = (0.7f64.cos(), 0.7f64.sin());
    let null = p.start().null();
    let (n0, n1) = (null.cols[0], null.cols[1]);
    let mut rotated: NullBasis = *null;
    for i in 0..4 {
        rotated.cols[0][i] = c * n0[i] + s * n1[i];
        rotated.cols[1][i] = -s * n0[i] + c * n1[i];
    }
    let start = Start::new(
        p.chain(),
        p.task(),
        p.start().q0(),
        Basis::ContinuedFrom(&rotated),
        f64::INFINITY,
    )
    .unwrap();
    // the continued basis of a rotated orthonormal basis of the same null
    // space is that basis
    assert_eq!(start.q0(), p.start().q0());
    for col in 0..2 {
        for i in 0..4 {
            assert!(
                (start.null().cols[col][i] - rotated.cols[col][i]).abs() < 1e-12,
                "column {col}: {:?} vs {:?}",
                start.null().col(col),
                rotated.col(col)
            );
        }
    }
    let m = newton_from(&p, &start, 1e-20);
    assert!(m.h <= 1e-20);
    assert!(
        (m.mu[0] - n.shot.mu[0]).abs() > 1e-3,
        "the basis did rotate"
    );
    for i in 0..4 {
        assert!(
            (m.qd0[i] - n.shot.qd0[i]).abs() < 1e-8,
            "{:?} vs {:?}",
            m.qd0,
            n.shot.qd0
        );
    }
    // the rotated coordinates of the first solution's μ give its motion
    let mu_r = [
        c * n.shot.mu[0] + s * n.shot.mu[1],
        -s * n.shot.mu[0] + c * n.shot.mu[1],
    ];
    let same = shoot_from(&p, &start, &mu_r, ShotOptions::default()).unwrap();
    for i in 0..4 {
        assert!((same.qd0[i] - n.shot.qd0[i]).abs() < 1e-12);
        assert!((same.q1[i] - n.shot.q1[i]).abs() < 1e-8);
    }
    assert_eq!(n.shot.winding, None, "winding is for 3-link arms");
}

#[test]
fn a_sweep_refuses_redundancy_above_one() {
    // (extremals takes it: extremals_multi.rs)
    let p = four_link();
    assert!(matches!(
        sweep(&p, &[0.0]),
        Err(PeriodicError::NotScalar { redundancy: 2, .. })
    ));
}

#[derive(Clone, Copy, Debug)]
/// The paper's arm, for a chain that cannot tell its workspace: `reaches`
/// keeps the default `None`, so the build lets every path through and only
/// the motion can find out.
struct Unbounded(PlanarChain);

impl Chain for Unbounded {
    fn dof(&self) -> usize {
        self.0.dof()
    }
    fn task_dim(&self) -> usize {
        self.0.task_dim()
    }
    fn reach(&self) -> f64 {
        self.0.reach()
    }
    fn kinematics_in<T: cyclik_kinematics::Real>(
        &self,
        q: &[T],
        qd: &[T],
    ) -> cyclik_kinematics::TaskKinematics<T> {
        self.0.kinematics_in(q, qd)
    }
    fn link_frames_in<T: cyclik_kinematics::Real>(
        &self,
        q: &[T],
        qd: &[T],
    ) -> cyclik_kinematics::LinkFrames<T> {
        self.0.link_frames_in(q, qd)
    }
}

#[test]
fn a_motion_into_a_singular_posture_stops_there_and_says_where() {
    // A circle that touches the outer edge of the workspace at t = 1/2: the tip
    // must pass radius 7.5 = Σl, where the only posture is the stretched one.
    let c = Circle::new([6.5, 0.0], 1.0, 1.0).unwrap();
    let q0 = [0.8139, -0.9894, -0.8842];
    // the planar chain knows its workspace (to a margin of 1e-6·reach) and
    // refuses the path at the build, near t = 1/2
    match Problem::builder(arm(), c).start(&q0).tol(1e-10).build() {
        Err(PeriodicError::Unreachable { t, x }) => {
            assert!((t - 0.5).abs() < 1e-3, "t = {t}");
            assert!(x[0].hypot(x[1]) > 7.5 * (1.0 - 1e-6), "{x:?}");
        }
        other => panic!("{other:?}"),
    }
    // a chain that cannot tell is stopped by the motion, which says where
    let p = Problem::builder(Unbounded(arm()), c)
        .start(&q0)
        .tol(1e-10)
        .build()
        .unwrap();
    for r in [
        shoot(&p, &[0.0], ShotOptions::default()).map(|_| ()),
        drift(&p, 1).map(|_| ()),
    ] {
        match r {
            Err(PeriodicError::SingularOnPath { t, q, w }) => {
                assert!((t - 0.5).abs() < 1e-4, "t = {t}");
                assert!(q.iter().all(|v| v.abs() < 1e-3), "not stretched: {q:?}");
                assert!(w < 1e-2 && w.is_finite());
            }
            other => panic!("{other:?}"),
        }
    }
    // a search from there reports it as its failure
    match solve_gradient(&p, &[0.0], SearchOptions::new(1e-14)) {
        Err(PeriodicError::SingularOnPath { .. }) => {}
        other => panic!("{other:?}"),
    }
}
