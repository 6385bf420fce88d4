//! Shots in SIMD lanes against single shots and against a tight reference.

use cyclik_kinematics::PlanarChain;
use cyclik_ode::Method;
use cyclik_periodic::*;

const A: [f64; 3] = [0.7854, -0.8488, -1.3143];

fn arm() -> PlanarChain {
    PlanarChain::new(&[3.0, 2.5, 2.0]).unwrap()
}

fn builder(tol: f64) -> ProblemBuilder<PlanarChain, Circle> {
    Problem::builder(arm(), Circle::paper()).start(&A).tol(tol)
}

fn fig2_mus(every: usize) -> Vec<f64> {
    let p = builder(1e-10).build().unwrap();
    let w = p.start().manipulability();
    linspace(-w, w, 2001).into_iter().step_by(every).collect()
}

#[test]
fn sampling_uses_vern9_where_it_measured_better_unless_the_method_was_set() {
    assert_eq!(
        builder(1e-10).build().unwrap().sampling_method(),
        Method::Vern9
    );
    assert_eq!(
        builder(1e-8).build().unwrap().sampling_method(),
        Method::Vern9
    );
    assert_eq!(
        builder(1e-13).build().unwrap().sampling_method(),
        Method::Dop853
    );
    assert_eq!(
        builder(1e-6).build().unwrap().sampling_method(),
        Method::Dop853
    );
    let set = builder(1e-10).method(Method::Dop853).build().unwrap();
    assert_eq!(set.sampling_method(), Method::Dop853);
    // single shots and searches keep the problem's method
    assert_eq!(builder(1e-10).build().unwrap().method(), Method::Dop853);
}

#[test]
fn lanes_agree_with_single_shots_of_the_same_method_to_the_tolerance() {
    // Both integrate the same equation at tol 1e-10, lanes with the worst
    // lane's step size (never a larger step than a lane alone would take), so
    // each differs from the exact end state by the global error, measured
    // below 4e-12 on this shot (docs/PERFORMANCE.md); 100·tol bounds the
    // difference with margin. H = ½‖e‖²: |ΔH| ≤ ‖e‖·‖Δe‖ + ½‖Δe‖².
    let tol = 1e-10;
    let p = builder(tol).build().unwrap();
    let mus = fig2_mus(25);
    let refs: Vec<&[f64]> = mus.iter().map(std::slice::from_ref).collect();
    let lanes = shoot_lanes(&p, &refs);
    assert_eq!(lanes.len(), mus.len());
    let single_p = builder(tol).method(p.sampling_method()).build().unwrap();
    let mut differ = 0;
    for (mu, lane) in mus.iter().zip(&lanes) {
        let lane = lane.as_ref().unwrap();
        let one = shoot(&single_p, &[*mu], ShotOptions::default()).unwrap();
        assert_eq!(lane.mu, one.mu);
        let de = (0..3)
            .map(|i| (lane.e[i] - one.e[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        let e = (2.0 * one.h).sqrt();
        let bound = 100.0 * tol;
        assert!(de <= bound * (1.0 + e), "mu {mu}: Δe {de:e}");
        assert!(
            (lane.h - one.h).abs() <= e * de + de * de,
            "mu {mu}: H {} vs {}",
            lane.h,
            one.h
        );
        assert!(
            (lane.cost - one.cost).abs() <= bound * one.cost,
            "mu {mu}: r {} vs {}",
            lane.cost,
            one.cost
        );
        differ += usize::from(lane.e != one.e);
    }
    // they do take other steps: not a copy of the single shots
    assert!(differ > 0);
}

#[test]
fn the_lane_sweep_at_tol_1e_10_is_within_the_issue_accuracy_of_tol_1e_13() {
    // Issue 14's bar: every r within 1e-6 relative and H within
    // 1e-6·max(H, 1e-3) of a tol-1e-13 run (DOP853, single shots), on every
    // 5th of the 2001 Fig. 2 samples.
    let p = builder(1e-10).build().unwrap();
    let reference = builder(1e-13).build().unwrap();
    assert_eq!(reference.sampling_method(), Method::Dop853);
    let mus = fig2_mus(5);
    let fast = sweep(&p, &mus).unwrap();
    for (s, &mu) in fast.iter().zip(&mus) {
        let (h, r) = s.result.clone().unwrap();
        let slow = shoot(&reference, &[mu], ShotOptions::default()).unwrap();
        assert!(
            (r - slow.cost).abs() <= 1e-6 * slow.cost,
            "mu {mu}: r {r} vs {}",
            slow.cost
        );
        assert!(
            (h - slow.h).abs() <= 1e-6 * slow.h.max(1e-3),
            "mu {mu}: H {h} vs {}",
            slow.h
        );
    }
}

#[test]
fn a_failed_lane_is_the_single_shots_failure_and_the_others_go_on() {
    // A step budget that the wild shots (large |μ|) exceed and the tame ones
    // do not: lanes that share a batch with a wild one fail in lock-step and
    // are shot again alone; every sample must then be the single shot's
    // (exactly when it failed, to 100·tol like any lane otherwise).
    let p = builder(1e-10).max_steps(60).build().unwrap();
    let single_p = builder(1e-10)
        .max_steps(60)
        .method(Method::Vern9)
        .build()
        .unwrap();
    let mus = linspace(-15.0, 15.0, 13);
    let samples = sweep(&p, &mus).unwrap();
    let (mut ok, mut failed) = (0, 0);
    for s in &samples {
        match (&s.result, shoot(&single_p, &[s.mu], ShotOptions::default())) {
            (Ok((h, r)), Ok(one)) => {
                ok += 1;
                assert!((r - one.cost).abs() <= 1e-8 * one.cost, "mu {}", s.mu);
                let e = (2.0 * one.h).sqrt();
                let de = 1e-8 * (1.0 + e);
                assert!((h - one.h).abs() <= e * de + de * de, "mu {}", s.mu);
            }
            (Err(e), Err(one)) => {
                failed += 1;
                assert_eq!(e, &one, "mu {}", s.mu);
            }
            (a, b) => panic!("mu {}: lanes {a:?}, single {b:?}", s.mu),
        }
    }
    assert!(ok > 0 && failed > 0, "ok {ok}, failed {failed}");
}

#[test]
fn bad_mu_in_a_batch_is_its_own_error() {
    let p = builder(1e-10).build().unwrap();
    let mus: [&[f64]; 3] = [&[0.0], &[f64::NAN], &[0.5]];
    let out = shoot_lanes(&p, &mus);
    assert!(out[0].is_ok() && out[2].is_ok());
    assert!(matches!(
        out[1],
        Err(PeriodicError::BadValue { what: "mu", .. })
    ));
    let two: [&[f64]; 1] = [&[0.0, 1.0]];
    assert!(matches!(
        shoot_lanes(&p, &two)[0],
        Err(PeriodicError::Mismatch { .. })
    ));
}

#[test]
fn lane_kernels_run_under_avx2_where_the_cpu_has_it() {
    // CYCLIK_SIMD=baseline (set by the command-line test that compares the
    // two) runs them as compiled; this test process does not set it
    if std::env::var_os("CYCLIK_SIMD").is_some() {
        return;
    }
    #[cfg(target_arch = "x86_64")]
    let wide =
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma");
    #[cfg(not(target_arch = "x86_64"))]
    let wide = false;
    let want = if wide {
        InstructionSet::Avx2Fma
    } else {
        InstructionSet::Baseline
    };
    assert_eq!(lane_instruction_set(), want);
}
