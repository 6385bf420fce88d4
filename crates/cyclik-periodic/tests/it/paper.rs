//! Every row of the paper's section IV table that needs a shot, with its tolerance.
//! The integrator runs at tol 1e-10 (the default) unless said otherwise.

use cyclik_dynamics::{DynamicsError, PointMasses};
use cyclik_kinematics::{Chain, KinematicsError, PROJECTION_TOL, PlanarChain, project_onto};
use cyclik_periodic::*;

const A: [f64; 3] = [0.7854, -0.8488, -1.3143];
const C: [f64; 3] = [-0.47124, 1.7875, -1.8734];

fn arm() -> PlanarChain {
    PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap()
}

type P<K> = Problem<PlanarChain, Circle, K>;

fn problem<K: Metric>(q0: &[f64], cost: Cost<K>) -> P<K> {
    Problem::builder(arm(), Circle::paper())
        .cost(cost)
        .start(q0)
        .tol(1e-10)
        .build()
        .unwrap()
}

fn solve<K: Metric>(p: &P<K>, mu0: f64) -> Solution {
    let s = solve_gradient(p, &[mu0], SearchOptions::new(default_h_tol(p.tol()))).unwrap();
    assert!(s.converged, "{s:?}");
    assert_eq!(s.stop, Stop::Converged);
    assert_eq!(s.method, SearchMethod::Gradient);
    s
}

fn kinetic_energy_of<K: Metric>(p: &P<K>, mu: &[f64]) -> f64 {
    let chain = arm();
    let masses = PointMasses::unit(&chain);
    path_integral(p, mu, |_t, q, qd| masses.kinetic_energy(&chain, q, qd)).unwrap()
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

#[test]
fn solution_a() {
    let p = problem(&A, Cost::velocity());
    let s = solve(&p, 0.0);
    assert!(
        (s.shot.mu[0] - -0.03451039).abs() < 1e-6,
        "mu {}",
        s.shot.mu[0]
    );
    assert!((s.shot.cost - 2.6339636).abs() < 1e-6, "r {}", s.shot.cost);
    // The paper claims q̇(t1) = q̇(t0); it is 0.1095 off.
    assert!(
        (norm(&s.shot.qd_mismatch) - 0.109503).abs() < 1e-5,
        "{:?}",
        s.shot.qd_mismatch
    );
    // The reference search takes 8 iterations from μ0 = 0 with σ = 0.5; so does this one.
    assert_eq!(s.iterations, 8, "{:?}", s.history);
    assert_eq!(s.shot.winding, Some(0));
    // ... and the kinetic energy along it, unit masses.
    assert!((kinetic_energy_of(&p, &s.shot.mu) - 37.0929).abs() < 1e-4);
}

#[test]
fn solution_b() {
    let p = problem(&A, Cost::velocity());
    let s = solve(&p, 5.0);
    assert!(
        (s.shot.mu[0] - 4.8827088).abs() < 1e-5,
        "mu {}",
        s.shot.mu[0]
    );
    assert!((s.shot.cost - 42.452215).abs() < 1e-5, "r {}", s.shot.cost);
    assert_eq!(
        s.shot.winding,
        Some(1),
        "B winds once around the stretched posture"
    );
}

#[test]
fn solution_c() {
    let p = problem(&C, Cost::velocity());
    let s = solve(&p, 0.0);
    assert!(
        (s.shot.mu[0] - -0.0043524).abs() < 1e-6,
        "mu {}",
        s.shot.mu[0]
    );
}

#[test]
fn kinetic_energy_optimum_from_a() {
    let p = problem(&A, Cost::kinetic(PointMasses::unit(&arm())));
    let s = solve(&p, 0.0);
    assert!(
        (s.shot.mu[0] - 0.0096894).abs() < 1e-6,
        "mu {}",
        s.shot.mu[0]
    );
    assert!((s.shot.cost - 35.30476).abs() < 1e-5, "r {}", s.shot.cost);
    // below the kinetic energy of the velocity optimum, as an optimum must be
    let va = solve(&problem(&A, Cost::velocity()), 0.0);
    assert!(s.shot.cost < kinetic_energy_of(&p, &va.shot.mu));
}

/// r from the shot against ∫ `integrand` over the dense output: both are
/// accurate to about the tolerance relative to r.
fn running_cost_matches<K: Metric>(p: &P<K>, integrand: impl FnMut(f64, &[f64], &[f64]) -> f64) {
    let shot = shoot(p, &[0.3], ShotOptions::default()).unwrap();
    let quad = path_integral(p, &[0.3], integrand).unwrap();
    assert!(
        (quad - shot.cost).abs() < 1e-8 * shot.cost,
        "{}: {quad} vs {}",
        p.cost().name(),
        shot.cost
    );
}

#[test]
fn running_cost_equals_a_quadrature_over_the_dense_output() {
    let chain = arm();
    let p = problem(&A, Cost::velocity());
    running_cost_matches(&p, |_t, _q, qd| 0.5 * qd.iter().map(|v| v * v).sum::<f64>());
    let p = problem(&A, Cost::kinetic(PointMasses::unit(&arm())));
    let m = p.cost().metric().0;
    running_cost_matches(&p, |_t, q, qd| m.kinetic_energy(&chain, q, qd));
}

fn tip_stays_on_the_circle<K: Metric>(p: &P<K>) {
    let times = linspace(0.0, 1.0, 201);
    let circle = Circle::paper();
    for mu in [-0.0345, 4.88] {
        let traj = trajectory(p, &[mu], &times).unwrap();
        assert_eq!(traj.len(), times.len());
        for (t, y) in times.iter().zip(&traj) {
            let x = p.chain().forward(&y[..3]);
            let (want, _, _) = circle.eval(*t);
            let d = ((x[0] - want[0]).powi(2) + (x[1] - want[1]).powi(2)).sqrt();
            assert!(d < 1e-8, "{} t {t}: off by {d}", p.cost().name());
        }
    }
}

#[test]
fn the_tip_stays_on_the_circle() {
    tip_stays_on_the_circle(&problem(&A, Cost::velocity()));
    tip_stays_on_the_circle(&problem(&A, Cost::kinetic(PointMasses::unit(&arm()))));
}

#[test]
fn off_path_start_is_rejected_and_near_path_start_projected() {
    let far = [0.8, -0.8488, -1.3143];
    match Problem::builder(arm(), Circle::paper())
        .start(&far)
        .tol(1e-10)
        .build()
    {
        Err(PeriodicError::OffPath {
            residual,
            limit,
            tip,
            start,
        }) => {
            assert!(residual > limit && (limit - 7.5e-3).abs() < 1e-12);
            // it says where the posture puts the tip and where the path starts
            let f = arm().forward(&far);
            assert_eq!(tip, f[..2].to_vec());
            assert_eq!(start, vec![5.0, 0.0]);
            let d = ((tip[0] - start[0]).powi(2) + (tip[1] - start[1]).powi(2)).sqrt();
            assert!((d - residual).abs() < 1e-15, "{d} vs {residual}");
        }
        other => panic!("{other:?}"),
    }
    let p = problem(&A, Cost::velocity());
    let st = p.start();
    assert!(st.first_residual() > 0.0 && st.first_residual() < 1e-3);
    assert_eq!(st.q_given(), &A[..]);
    // the projected posture is on the path
    let x = p.chain().forward(st.q0());
    assert!(((x[0] - 5.0).powi(2) + x[1].powi(2)).sqrt() <= PROJECTION_TOL);
}

#[test]
fn wrong_lengths_are_mismatches() {
    let r = Problem::builder(arm(), Circle::paper())
        .start(&[0.1, 0.2])
        .tol(1e-10)
        .build();
    assert!(
        matches!(
            r,
            Err(PeriodicError::Kinematics(KinematicsError::WrongLength {
                expected: 3,
                got: 2,
                ..
            }))
        ),
        "{r:?}"
    );
    let p = problem(&A, Cost::velocity());
    assert!(matches!(
        shoot(&p, &[0.0, 1.0], ShotOptions::default()),
        Err(PeriodicError::Mismatch {
            expected: 1,
            got: 2,
            ..
        })
    ));
}

#[test]
fn a_missing_start_posture_is_refused() {
    let r = Problem::builder(arm(), Circle::paper()).tol(1e-10).build();
    assert!(
        matches!(r, Err(PeriodicError::MissingStart { dof: 3 })),
        "{r:?}"
    );
}

#[test]
fn masses_for_another_arm_are_refused_by_the_build() {
    let three = arm();
    let four = PlanarChain::new(&[3.0, 2.5, 2.0, 1.0]).unwrap();
    // three masses for four links: refused by the mass model itself ...
    assert_eq!(
        PointMasses::new(&four, &[1.0, 1.0, 1.0]),
        Err(DynamicsError::WrongCount {
            expected: 4,
            got: 3
        })
    );
    // ... and a three-mass model given to a four-link arm by the build
    let three_masses = PointMasses::new(&three, &[1.0, 1.0, 1.0]).unwrap();
    let r = Problem::builder(four, Circle::paper())
        .cost(Cost::kinetic(three_masses))
        .start(&[0.8267, -0.7205, -1.1012, -1.2279])
        .tol(1e-10)
        .build();
    assert!(
        matches!(
            r,
            Err(PeriodicError::Dynamics(DynamicsError::WrongCount {
                expected: 4,
                got: 3
            }))
        ),
        "{r:?}"
    );
}

#[test]
fn a_path_out_of_reach_is_refused_with_where() {
    // wholly out of reach: the arm reaches 7.5, the circle starts at (9, 0)
    let far = Circle::new([10.0, 0.0], 1.0, 1.0).unwrap();
    match Problem::builder(arm(), far).start(&A).tol(1e-10).build() {
        Err(PeriodicError::Unreachable { t, x }) => {
            assert_eq!(t, 0.0);
            assert_eq!(x, vec![9.0, 0.0]);
        }
        other => panic!("{other:?}"),
    }
    // leaving the workspace on the way: centre (7, 0), radius 1 starts at
    // (6, 0), within reach, and crosses radius ρ where 50 − 14 cos(2πt) = ρ²;
    // the arm reaches 7.5 and the planar chain keeps a margin of 1e-6·7.5
    // from the rim, so the first sample refused is the first past
    // ρ = 7.5·(1 − 1e-6)
    let leaves = Circle::new([7.0, 0.0], 1.0, 1.0).unwrap();
    let rim = 7.5 * (1.0 - 1e-6);
    let q6 = project_onto(&arm(), &[6.0, 0.0], &A, PROJECTION_TOL)
        .unwrap()
        .q;
    match Problem::builder(arm(), leaves)
        .start(&q6[..3])
        .tol(1e-10)
        .build()
    {
        Err(PeriodicError::Unreachable { t, x }) => {
            let t_cross = ((50.0 - rim * rim) / 14.0f64).acos() / std::f64::consts::TAU;
            let spacing = 1.0 / (REACH_SAMPLES - 1) as f64;
            assert!(
                t >= t_cross - 1e-12 && t - t_cross <= spacing,
                "t = {t} vs {t_cross}"
            );
            assert!(x[0].hypot(x[1]) > rim, "{x:?}");
            // the sample before it was within reach
            let (before, _, _) = leaves.eval(t - spacing);
            assert!(before[0].hypot(before[1]) <= rim);
            let (want, _, _) = leaves.eval(t);
            assert_eq!(x, want[..2].to_vec());
        }
        other => panic!("{other:?}"),
    }
    // the same posture on a reachable circle through (6, 0) is accepted
    let inside = Circle::new([6.5, 0.0], 0.5, 1.0).unwrap();
    assert!(
        Problem::builder(arm(), inside)
            .start(&q6[..3])
            .tol(1e-10)
            .build()
            .is_ok()
    );
}

#[test]
fn a_fixed_step_method_is_refused() {
    let r = Problem::builder(arm(), Circle::paper())
        .method(cyclik_ode::Method::Rk4 { steps: 1000 })
        .start(&A)
        .tol(1e-10)
        .build();
    assert!(matches!(r, Err(PeriodicError::FixedStepMethod)), "{r:?}");
    // the adaptive ones are accepted
    for method in [cyclik_ode::Method::Dop853, cyclik_ode::Method::Dopri5] {
        let p = Problem::builder(arm(), Circle::paper())
            .method(method)
            .start(&A)
            .tol(1e-10)
            .build()
            .unwrap();
        assert_eq!(p.method(), method);
    }
}

#[test]
fn joint_limits_of_the_wrong_length_are_refused_by_the_build() {
    use std::sync::Arc;
    let two = LimitPenalty::new(&[0.0, 0.0], &[1.0, 1.0]).unwrap();
    let cost = Cost::velocity().with_posture(0.05, Arc::new(two)).unwrap();
    let r = Problem::builder(arm(), Circle::paper())
        .cost(cost)
        .start(&A)
        .tol(1e-10)
        .build();
    assert!(
        matches!(
            r,
            Err(PeriodicError::Mismatch {
                expected: 3,
                got: 2,
                ..
            })
        ),
        "{r:?}"
    );
    // and the limits themselves check their parts
    assert!(matches!(
        LimitPenalty::new(&[0.0, 0.0, 0.0], &[1.0, 1.0]),
        Err(PeriodicError::Mismatch {
            expected: 3,
            got: 2,
            ..
        })
    ));
    assert!(matches!(
        LimitPenalty::new(&[0.0, 0.0], &[1.0, -1.0]),
        Err(PeriodicError::BadValue { value, .. }) if value == -1.0
    ));
    assert!(matches!(
        LimitPenalty::new(&[f64::NAN, 0.0], &[1.0, 1.0]),
        Err(PeriodicError::BadValue { value, .. }) if value.is_nan()
    ));
    // a non-finite weight ρ is refused by the cost
    assert!(matches!(
        Cost::velocity().with_posture(f64::INFINITY, Arc::new(NegManipulability)),
        Err(PeriodicError::BadValue { what: "rho", .. })
    ));
}

#[test]
fn sweep_matches_single_shots_and_keeps_going_past_failures() {
    let p = problem(&A, Cost::velocity());
    let mus = linspace(-1.0, 1.0, 5);
    let samples = sweep(&p, &mus).unwrap();
    assert_eq!(samples.len(), 5);
    // the sweep shoots in lanes with the sampling method (tests/lanes.rs):
    // the same as single shots of that method to the integrator's tolerance
    let one = Problem::builder(arm(), Circle::paper())
        .start(&A)
        .method(p.sampling_method())
        .build()
        .unwrap();
    for s in &samples {
        let single = shoot(&one, &[s.mu], ShotOptions::default()).unwrap();
        let (h, r) = *s.result.as_ref().unwrap();
        assert!((r - single.cost).abs() <= 100.0 * p.tol() * single.cost);
        // ‖Δe‖ ≤ 100·tol·(1 + ‖e‖) and H = ½‖e‖²
        let e = (2.0 * single.h).sqrt();
        let de = 100.0 * p.tol() * (1.0 + e);
        assert!((h - single.h).abs() <= e * de + de * de);
    }
}

/// Task 1 from A with the kinetic cost, masses of 10^k each and lengths in
/// metres or millimetres (links and circle ×1000): Newton from μ0 = 0 at tol
/// 1e-12 to H ≤ 50 tol² (`closing_h_tol`). (At the default tol 1e-10 the μ of other units differ
/// by up to 5e-10 relative: the absolute tolerance of the running cost
/// weighs its error differently when r is 1e-148 or 35, so the steps differ;
/// at 1e-12 by 2e-12.)
fn kinetic_in_units(k: i32, mm: bool) -> Result<Solution, PeriodicError> {
    let unit = if mm { 1000.0 } else { 1.0 };
    let arm = PlanarChain::new(&[3.0 * unit, 2.5 * unit, 2.0 * unit]).unwrap();
    let circle = Circle::new([6.0 * unit, 0.0], unit, 1.0).unwrap();
    let masses = PointMasses::new(&arm, &[10f64.powi(k); 3]).unwrap();
    let p = Problem::builder(arm, circle)
        .cost(Cost::kinetic(masses))
        .start(&A)
        .tol(1e-12)
        .build()?;
    solve_newton(&p, &[0.0], SearchOptions::new(closing_h_tol(1e-12)))
}

fn kinetic_in_si() -> &'static Solution {
    static S: std::sync::OnceLock<Solution> = std::sync::OnceLock::new();
    S.get_or_init(|| kinetic_in_units(0, false).unwrap())
}

/// The same optimum: μ (rad/s) to 1e-9 relative, the cost scaled with the
/// units (kg·m²/s²: 10^k, and 10^6 in millimetres).
fn same_optimum(k: i32, mm: bool) {
    let si = kinetic_in_si();
    assert!(si.converged);
    let s = match kinetic_in_units(k, mm) {
        Ok(s) => s,
        Err(e) => panic!("masses 1e{k}, mm {mm}: {e}"),
    };
    assert!(s.converged, "masses 1e{k}, mm {mm}: {s:?}");
    let (mu, want) = (s.shot.mu[0], si.shot.mu[0]);
    assert!(
        (mu - want).abs() <= 1e-9 * want.abs(),
        "masses 1e{k}, mm {mm}: mu {mu} vs {want}"
    );
    let unit = 10f64.powi(k) * if mm { 1e6 } else { 1.0 };
    assert!(
        (s.shot.cost / unit - si.shot.cost).abs() <= 1e-8 * si.shot.cost,
        "masses 1e{k}, mm {mm}: cost {} vs {}",
        s.shot.cost / unit,
        si.shot.cost
    );
}

#[test]
fn the_kinetic_optimum_is_the_same_for_the_extreme_units_of_mass() {
    // 1e∓150 kg: G = JM⁻¹Jᵀ ~ 1e±150, its determinant and trace² ~ 1e±300
    for k in [-150, 150] {
        for mm in [false, true] {
            same_optimum(k, mm);
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(6))]

    #[test]
    fn the_kinetic_optimum_is_the_same_in_any_unit_of_mass_and_length(
        k in -150i32..=150,
        mm in proptest::prelude::any::<bool>(),
    ) {
        same_optimum(k, mm);
    }
}
