//! The Euler–Lagrange right-hand side against eq. (11) written out with the
//! kinematics crate's pseudo-inverses, for random arms and states.

use cyclik_dynamics::PointMasses;
use cyclik_kinematics::{
    Chain, Jacobian, MAX_DOF, MAX_TASK, PlanarChain, Vector, check_regular, pinv, weighted_pinv,
};
use cyclik_periodic::{Circle, Cost, EulerLagrange, Metric, Task};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

fn state() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>, f64)> {
    (3usize..=8).prop_flat_map(|n| {
        (
            prop::collection::vec(0.2f64..3.0, n),
            prop::collection::vec(-2.5f64..2.5, n),
            prop::collection::vec(-2.0f64..2.0, n),
            0.0f64..1.0,
        )
    })
}

/// q̈ and ṙ of `cost` against eq. (11) by the book, J_M⁺ b − (I − J_M⁺J) M⁻¹ V,
/// given J_M⁺ (`jp`, by columns), M⁻¹V and the kinetic part of ṙ.
#[allow(clippy::too_many_arguments)]
fn check_against_the_book<K: Metric>(
    arm: &PlanarChain,
    task: &Circle,
    cost: &Cost<K>,
    (q, qd, t): (&[f64], &[f64], f64),
    j: &Jacobian,
    b: [f64; 2],
    jp: [Vector; MAX_TASK],
    minv_v: Vector,
    ke: f64,
) -> Result<(), TestCaseError> {
    let n = arm.dof();
    let el = EulerLagrange::new(arm, task, cost);
    let (qdd, rdot) = el.accel(t, q, qd).unwrap();
    let jmv = j.mul(&minv_v);
    let scale = 1.0 + qdd[..n].iter().map(|v| v.abs()).fold(0.0, f64::max);
    for i in 0..n {
        let mut want = -minv_v[i];
        for r in 0..2 {
            want += jp[r][i] * (b[r] + jmv[r]);
        }
        prop_assert!(
            (qdd[i] - want).abs() < 1e-9 * scale,
            "{}: q̈[{i}] {} vs {want}",
            cost.name(),
            qdd[i]
        );
    }
    // the tip stays on the path: J q̈ = ẍ − J̇q̇
    let jq = j.mul(&qdd);
    prop_assert!((jq[0] - b[0]).abs() < 1e-9 * scale && (jq[1] - b[1]).abs() < 1e-9 * scale);
    prop_assert!((rdot - ke).abs() < 1e-12 * (1.0 + ke));
    // the compile-time-sized twin gives the same, to round-off
    if n == 3 {
        let fixed = arm.fixed::<3>().unwrap();
        let (q2, r2) = EulerLagrange::new(&fixed, task, cost)
            .accel(t, q, qd)
            .unwrap();
        for i in 0..3 {
            prop_assert!((q2[i] - qdd[i]).abs() < 1e-12 * scale);
        }
        prop_assert!((r2 - rdot).abs() < 1e-12 * (1.0 + ke));
    }
    Ok(())
}

proptest! {
    #[test]
    fn rhs_is_equation_11((l, q, qd, t) in state()) {
        let arm = PlanarChain::new(&l).unwrap();
        let n = arm.dof();
        let j = arm.jacobian(&q);
        prop_assume!(check_regular(&j).is_ok());
        let g = j.gram();
        prop_assume!((g[0][0] * g[1][1] - g[0][1] * g[1][0]) / (0.25 * (g[0][0] + g[1][1]).powi(2)) > 1e-4);
        let task = Circle::paper();
        let (_, _, xdd) = task.eval(t);
        let jdqd = arm.jdot_qdot(&q, &qd);
        let b = [xdd[0] - jdqd[0], xdd[1] - jdqd[1]];
        let masses = PointMasses::new(&arm, &(0..n).map(|i| 0.5 + 0.3 * i as f64).collect::<Vec<_>>()).unwrap();
        // M = I
        let ke = 0.5 * qd.iter().map(|v| v * v).sum::<f64>();
        check_against_the_book(&arm, &task, &Cost::velocity(), (&q, &qd, t), &j, b, pinv(&j).unwrap(), [0.0; MAX_DOF], ke)?;
        // M = M(q) of the point masses
        let m = masses.inertia(&arm, &q);
        let v = masses.coriolis(&arm, &q, &qd);
        let chol = cyclik_dynamics::Cholesky::factor(&m, n).unwrap();
        let mut mv = v;
        chol.solve_in_place(&mut mv[..n]);
        let ke = masses.kinetic_energy(&arm, &q, &qd);
        check_against_the_book(&arm, &task, &Cost::kinetic(masses), (&q, &qd, t), &j, b, weighted_pinv(&j, &m).unwrap(), mv, ke)?;
    }
}

/// The variational system's derivative parts with `k` directions in one
/// state, against each direction alone (k = 1): Variational takes two
/// directions per evaluation, so this checks those against one `Dual` each.
fn variational_matches_direction_by_direction<K: cyclik_periodic::Metric>(
    arm: &PlanarChain,
    cost: &Cost<K>,
    (q, qd, t): (&[f64], &[f64], f64),
    dirs: &[(Vec<f64>, Vec<f64>)],
) -> Result<(), TestCaseError> {
    use cyclik_ode::{Flow, System};
    use cyclik_periodic::Variational;
    let n = arm.dof();
    let task = Circle::paper();
    let state = |dirs: &[(Vec<f64>, Vec<f64>)]| {
        let mut y: Vec<f64> = q.iter().chain(qd).copied().collect();
        y.push(0.0);
        for (a, b) in dirs {
            y.extend(a);
            y.extend(b);
        }
        y
    };
    let y = state(dirs);
    let mut dy = vec![0.0; y.len()];
    let all =
        Variational::new(EulerLagrange::new(arm, &task, cost), dirs.len()).rhs(t, &y, &mut dy);
    prop_assert!(matches!(all, Flow::Continue));
    for (c, d) in dirs.iter().enumerate() {
        let y1 = state(std::slice::from_ref(d));
        let mut dy1 = vec![0.0; y1.len()];
        let one = Variational::new(EulerLagrange::new(arm, &task, cost), 1).rhs(t, &y1, &mut dy1);
        prop_assert!(matches!(one, Flow::Continue));
        let base = 2 * n + 1 + 2 * n * c;
        prop_assert_eq!(&dy[..2 * n + 1], &dy1[..2 * n + 1]);
        prop_assert_eq!(
            &dy[base..base + 2 * n],
            &dy1[2 * n + 1..],
            "direction {}",
            c
        );
    }
    Ok(())
}

proptest! {
    #[test]
    fn several_directions_at_once_are_each_direction_alone(
        (l, q, qd, t) in state(),
        seed in prop::collection::vec(-1.0f64..1.0, 6 * MAX_DOF),
    ) {
        let arm = PlanarChain::new(&l).unwrap();
        let n = arm.dof();
        let j = arm.jacobian(&q);
        prop_assume!(check_regular(&j).is_ok());
        let dirs: Vec<(Vec<f64>, Vec<f64>)> = (0..3)
            .map(|c| (seed[2 * c * MAX_DOF..][..n].to_vec(), seed[(2 * c + 1) * MAX_DOF..][..n].to_vec()))
            .collect();
        let masses = PointMasses::new(&arm, &vec![1.0; n]).unwrap();
        variational_matches_direction_by_direction(&arm, &Cost::velocity(), (&q, &qd, t), &dirs)?;
        variational_matches_direction_by_direction(&arm, &Cost::kinetic(masses), (&q, &qd, t), &dirs)?;
        // with a posture term (its gradient differenced along each direction)
        let posture = Cost::velocity()
            .with_posture(0.3, std::sync::Arc::new(cyclik_periodic::NegManipulability))
            .unwrap();
        variational_matches_direction_by_direction(&arm, &posture, (&q, &qd, t), &dirs)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The units of mass and length change nothing in the motion (issue 24):
    /// with masses ×10^k (|k| ≤ 150: JM⁻¹Jᵀ ~ 1e∓150) and lengths in
    /// millimetres (J ×1000, M ×1e6), a regular posture stays regular, in
    /// `f64` and in dual numbers (the Newton search's variational
    /// equations), and q̈ and its derivative are the same.
    #[test]
    fn the_rhs_is_the_same_in_any_unit_of_mass_and_length(
        (l, q, qd, t) in state(),
        base in prop::collection::vec(0.5f64..2.0, MAX_DOF),
        dir in prop::collection::vec(-1.0f64..1.0, 2 * MAX_DOF),
        k in -150i32..=150,
        mm in any::<bool>(),
    ) {
        use cyclik_kinematics::{Dual, Real};
        let n = l.len();
        let arm = PlanarChain::new(&l).unwrap();
        prop_assume!(check_regular(&arm.jacobian(&q)).is_ok());
        let unit = if mm { 1000.0 } else { 1.0 };
        let scaled_l: Vec<f64> = l.iter().map(|v| v * unit).collect();
        let arm_s = PlanarChain::new(&scaled_l).unwrap();
        let (task, task_s) = (Circle::paper(), Circle::new([6.0 * unit, 0.0], unit, 1.0).unwrap());
        let masses = PointMasses::new(&arm, &base[..n]).unwrap();
        let f = 10f64.powi(k);
        let scaled_m: Vec<f64> = base[..n].iter().map(|v| v * f).collect();
        let masses_s = PointMasses::new(&arm_s, &scaled_m).unwrap();
        let (cost, cost_s) = (Cost::kinetic(masses), Cost::kinetic(masses_s));
        let el = EulerLagrange::new(&arm, &task, &cost);
        let el_s = EulerLagrange::new(&arm_s, &task_s, &cost_s);
        let (qdd, rdot) = el.accel(t, &q, &qd).unwrap();
        let Some((qdd_s, rdot_s)) = el_s.accel(t, &q, &qd) else {
            return Err(TestCaseError::fail(format!("masses ×1e{k}, mm {mm}: called singular")));
        };
        let scale = 1.0 + qdd[..n].iter().map(|v| v.abs()).fold(0.0, f64::max);
        for i in 0..n {
            prop_assert!((qdd_s[i] - qdd[i]).abs() < 1e-9 * scale, "q̈[{i}] {} vs {}", qdd_s[i], qdd[i]);
        }
        let energy = f * unit * unit;
        prop_assert!((rdot_s / energy - rdot).abs() < 1e-12 * rdot.abs().max(1e-300), "ṙ");
        // along a direction (δq, δq̇): the derivative of q̈ too
        let qq: Vec<Dual> = (0..n).map(|i| Dual::new(q[i], dir[i])).collect();
        let qqd: Vec<Dual> = (0..n).map(|i| Dual::new(qd[i], dir[MAX_DOF + i])).collect();
        let (dd, _) = el.accel_in(t, &qq, &qqd).unwrap();
        let Some((dd_s, _)) = el_s.accel_in(t, &qq, &qqd) else {
            return Err(TestCaseError::fail(format!("dual: masses ×1e{k}, mm {mm}: called singular")));
        };
        let dscale = 1.0 + dd[..n].iter().map(|v| v.tangent().abs()).fold(0.0, f64::max);
        for i in 0..n {
            prop_assert!((dd_s[i].re() - qdd[i]).abs() < 1e-9 * scale);
            prop_assert!((dd_s[i].tangent() - dd[i].tangent()).abs() < 1e-8 * dscale, "∂q̈[{i}] {} vs {}", dd_s[i].tangent(), dd[i].tangent());
        }
        // and the velocity cost (M = I) in millimetres: JJᵀ ×1e6
        let v = Cost::velocity();
        let (a, b) = (EulerLagrange::new(&arm, &task, &v), EulerLagrange::new(&arm_s, &task_s, &v));
        let ((qa, _), Some((qb, _))) = (a.accel(t, &q, &qd).unwrap(), b.accel(t, &q, &qd)) else {
            return Err(TestCaseError::fail("velocity cost in mm: called singular"));
        };
        for i in 0..n {
            let s = 1.0 + qa[..n].iter().map(|v| v.abs()).fold(0.0, f64::max);
            prop_assert!((qb[i] - qa[i]).abs() < 1e-9 * s);
        }
    }
}
