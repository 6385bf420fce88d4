//! Properties of the spatial kinematics and the rigid-body dynamics, over
//! random URDF-like chains (random axes, placements and inertias, revolute
//! and prismatic joints mixed, 1 to 8 joints) and over the Panda.
//!
//! Finite-difference tolerances follow from the step h = 1e-5: a central
//! difference of f along a direction of speed w errs by at most
//! h²/6·max|f'''| (truncation) plus about 2ε·max|f|/h (round-off). For tip
//! positions |f| ≤ L (the reach plus prismatic extensions) and each
//! derivative along a posture direction brings at most a factor w (the sum
//! of the joint rates, plus one), so the bound is h²/6·L·w³ + 2εL/h per unit
//! of the derivative checked; every tolerance is 100 times that bound. The
//! identities that need no finite difference (Ṁ − 2C skew, C q̇ = bias, the
//! kinetic energy) are checked to 1e-12 relative: round-off only.

use cyclik_dynamics::{BodySpec, Cholesky, RigidBodies};
use cyclik_kinematics::vec3::{self, M3};
use cyclik_kinematics::{
    Dual, JointKind, JointSpec, MAX_DOF, Placement, SpatialChain, TaskSpace, ToolAxis, exp_so3,
    log_so3,
};
use cyclik_urdf::{ChainOptions, Robot};
use proptest::prelude::*;

const H: f64 = 1e-5;
const EPS: f64 = f64::EPSILON;

/// 100 × the error bound of a central difference (see the module doc):
/// magnitude `l`, rate factor `w`, derivative order checked `k` (the
/// truncation term involves the (k+2)-th derivative).
fn fd_tol(l: f64, w: f64, k: i32) -> f64 {
    100.0 * (H * H / 6.0 * l * w.powi(k + 2) + 2.0 * EPS * l * w.powi(k - 1) / H)
}

fn arb_unit() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        (0usize..3, prop::bool::ANY).prop_map(|(k, neg)| {
            let mut a = [0.0; 3];
            a[k] = if neg { -1.0 } else { 1.0 };
            a
        }),
        (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
            .prop_filter("not tiny", |(x, y, z)| x * x + y * y + z * z > 0.01)
            .prop_map(|(x, y, z)| {
                let n = (x * x + y * y + z * z).sqrt();
                [x / n, y / n, z / n]
            }),
    ]
}

fn arb_placement() -> impl Strategy<Value = Placement> {
    (
        prop::array::uniform3(-0.5..0.5f64),
        prop::array::uniform3(-3.2..3.2f64),
    )
        .prop_map(|(xyz, rpy)| Placement::from_xyz_rpy(xyz, rpy))
}

fn arb_body() -> impl Strategy<Value = BodySpec> {
    (
        0.1..5.0f64,
        prop::array::uniform3(-0.3..0.3f64),
        prop::array::uniform3(0.0..0.4f64),
        prop::array::uniform3(-3.2..3.2f64),
    )
        .prop_map(|(mass, com, d, w)| {
            // principal moments a point mass to a disc: d₀ + d₁ ≥ d₂ holds by construction
            let p = [d[0] + d[1], d[1] + d[2], d[2] + d[0]];
            let r = exp_so3(&w);
            let diag = [[p[0], 0.0, 0.0], [0.0, p[1], 0.0], [0.0, 0.0, p[2]]];
            let inertia = vec3::mul_mm(&vec3::mul_mm(&r, &diag), &vec3::transpose(&r));
            BodySpec { mass, com, inertia }
        })
}

/// A random chain with its bodies and a state (q, q̇).
fn arb_system() -> impl Strategy<Value = (SpatialChain, RigidBodies, Vec<f64>, Vec<f64>)> {
    (1usize..=MAX_DOF).prop_flat_map(|n| {
        (
            prop::collection::vec((prop::bool::weighted(0.25), arb_placement(), arb_unit()), n),
            arb_placement(),
            prop::collection::vec(arb_body(), n),
            prop::collection::vec(-1.5..1.5f64, n),
            prop::collection::vec(-1.0..1.0f64, n),
        )
            .prop_map(|(joints, tip, bodies, q, qd)| {
                let specs: Vec<JointSpec> = joints
                    .into_iter()
                    .map(|(prismatic, placement, axis)| JointSpec {
                        kind: if prismatic {
                            JointKind::Prismatic
                        } else {
                            JointKind::Revolute
                        },
                        placement,
                        axis,
                    })
                    .collect();
                let chain = SpatialChain::new(&specs, tip, TaskSpace::Pose).unwrap();
                (chain, RigidBodies::new(&bodies).unwrap(), q, qd)
            })
    })
}

/// Length and rate scales of a state: L = reach + prismatic extensions, w = 1 + Σ|q̇|.
fn scales(chain: &SpatialChain, q: &[f64], qd: &[f64]) -> (f64, f64) {
    let ext: f64 = chain
        .kinds()
        .iter()
        .zip(q)
        .filter(|(k, _)| **k == JointKind::Prismatic)
        .map(|(_, v)| v.abs())
        .sum();
    let w = 1.0 + qd.iter().map(|v| v.abs()).sum::<f64>();
    (chain.reach() + ext + 1.0, w)
}

fn shifted(q: &[f64], dir: &[f64], s: f64) -> Vec<f64> {
    q.iter().zip(dir).map(|(a, d)| a + s * d).collect()
}

fn check_jacobian(chain: &SpatialChain, q: &[f64]) -> Result<(), TestCaseError> {
    let n = chain.dof();
    let (l, _) = scales(chain, q, &vec![0.0; n]);
    let j = chain.jacobian(q);
    let tol = fd_tol(l, 2.0, 1);
    for c in 0..n {
        let mut e = vec![0.0; n];
        e[c] = 1.0;
        let (qp, qm) = (shifted(q, &e, H), shifted(q, &e, -H));
        let (pp, pm) = (chain.position(&qp), chain.position(&qm));
        let w = log_so3(&vec3::mul_mm(
            &chain.rotation(&qp),
            &vec3::transpose(&chain.rotation(&qm)),
        ));
        for k in 0..3 {
            let dp = (pp[k] - pm[k]) / (2.0 * H);
            let dw = w[k] / (2.0 * H);
            prop_assert!(
                (j.a[k][c] - dp).abs() <= tol,
                "J[{k}][{c}] {} vs {dp}",
                j.a[k][c]
            );
            prop_assert!(
                (j.a[3 + k][c] - dw).abs() <= tol,
                "J[{}][{c}] {} vs {dw}",
                3 + k,
                j.a[3 + k][c]
            );
        }
    }
    Ok(())
}

fn check_jdot(chain: &SpatialChain, q: &[f64], qd: &[f64]) -> Result<(), TestCaseError> {
    let (l, w) = scales(chain, q, qd);
    let a = chain.jdot_qdot(q, qd);
    let jp = chain.jacobian(&shifted(q, qd, H)).mul(qd);
    let jm = chain.jacobian(&shifted(q, qd, -H)).mul(qd);
    let tol = fd_tol(l, w, 2);
    for k in 0..6 {
        let fd = (jp[k] - jm[k]) / (2.0 * H);
        prop_assert!(
            (a[k] - fd).abs() <= tol,
            "J̇q̇[{k}] {} vs {fd} (tol {tol:e})",
            a[k]
        );
    }
    Ok(())
}

fn check_dynamics(
    chain: &SpatialChain,
    bodies: &RigidBodies,
    q: &[f64],
    qd: &[f64],
) -> Result<(), TestCaseError> {
    let n = chain.dof();
    let f = chain.frames(q);
    let (m, bias) = bodies.mass_and_bias_in(&f, qd);
    // M symmetric positive definite
    for r in 0..n {
        for c in 0..n {
            prop_assert_eq!(m[r][c], m[c][r]);
        }
    }
    prop_assert!(
        Cholesky::factor(&m, n).is_ok(),
        "M not positive definite: {m:?}"
    );
    // Ṁ (dual along q̇) and C = ½ ∂(bias)/∂q̇ (dual along each e_j)
    let qdual: Vec<Dual> = (0..n).map(|i| Dual::new(q[i], qd[i])).collect();
    let qdd0: Vec<Dual> = qd.iter().map(|&v| Dual::new(v, 0.0)).collect();
    let md = bodies.mass_matrix_in(&chain.frames_in(&qdual));
    let fq: Vec<Dual> = q.iter().map(|&v| Dual::new(v, 0.0)).collect();
    let fr = chain.frames_in(&fq);
    let mut c = [[0.0; MAX_DOF]; MAX_DOF];
    for col in 0..n {
        let mut v = qdd0.clone();
        v[col].eps = 1.0;
        let b = bodies.bias_in(&fr, &v);
        for r in 0..n {
            c[r][col] = 0.5 * b[r].eps;
        }
    }
    // round-off scale: Ṁ and C are of the size of M times the rates
    let (_, w) = scales(chain, q, qd);
    let mut scale: f64 = 0.0;
    for r in 0..n {
        for s in 0..n {
            scale = scale
                .max(md[r][s].eps.abs())
                .max(2.0 * c[r][s].abs())
                .max(m[r][s].abs() * w);
        }
    }
    for r in 0..n {
        for s in 0..n {
            let skew = (md[r][s].eps - 2.0 * c[r][s]) + (md[s][r].eps - 2.0 * c[s][r]);
            prop_assert!(
                skew.abs() <= 1e-12 * scale,
                "Ṁ − 2C not skew at {r},{s}: {skew:e}"
            );
        }
        // C q̇ = bias (the bias is quadratic in q̇)
        let cq: f64 = (0..n).map(|s| c[r][s] * qd[s]).sum();
        prop_assert!((cq - bias[r]).abs() <= 1e-12 * (1.0 + bias[r].abs() + scale));
    }
    // ½ q̇ᵀMq̇ against the bodies' energies from the frames' time derivatives
    let e_m: f64 = 0.5
        * (0..n)
            .map(|r| (0..n).map(|s| qd[r] * m[r][s] * qd[s]).sum::<f64>())
            .sum::<f64>();
    let fd = chain.frames_in(&qdual);
    let mut e_sum = 0.0;
    for (i, b) in bodies.bodies().iter().enumerate() {
        let rot: M3<f64> = fd.rot[i].map(|row| row.map(|x| x.re));
        let rdot: M3<f64> = fd.rot[i].map(|row| row.map(|x| x.eps));
        let cdot = vec3::add(&fd.origin[i].map(|x| x.eps), &vec3::mul_mv(&rdot, &b.com));
        // [ω]× = Ṙ Rᵀ
        let wx = vec3::mul_mm(&rdot, &vec3::transpose(&rot));
        let om = [wx[2][1], wx[0][2], wx[1][0]];
        let iw = vec3::mul_mm(&vec3::mul_mm(&rot, &b.inertia), &vec3::transpose(&rot));
        e_sum +=
            0.5 * b.mass * vec3::dot(&cdot, &cdot) + 0.5 * vec3::dot(&om, &vec3::mul_mv(&iw, &om));
    }
    prop_assert!(
        (e_m - e_sum).abs() <= 1e-12 * (1.0 + e_m),
        "kinetic energy {e_m} vs {e_sum}"
    );
    prop_assert!((bodies.kinetic_energy(&f, qd) - e_m).abs() <= 1e-12 * (1.0 + e_m));
    // gravity = ∂U/∂q by central differences
    let g = [0.0, 0.0, -9.81];
    let grav = bodies.gravity(&f, g);
    let (l, _) = scales(chain, q, qd);
    let u_scale = bodies.total_mass() * 9.81 * l;
    let tol = fd_tol(u_scale, 2.0, 1);
    for col in 0..n {
        let mut e = vec![0.0; n];
        e[col] = 1.0;
        let up = bodies.potential_energy(&chain.frames(&shifted(q, &e, H)), g);
        let um = bodies.potential_energy(&chain.frames(&shifted(q, &e, -H)), g);
        let fdg = (up - um) / (2.0 * H);
        prop_assert!(
            (grav[col] - fdg).abs() <= tol,
            "g[{col}] {} vs {fdg}",
            grav[col]
        );
    }
    Ok(())
}

fn panda() -> Robot {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/robots/panda.urdf");
    Robot::from_file(path, &ChainOptions::tip("panda_hand_tcp")).unwrap()
}

fn arb_panda_state() -> impl Strategy<Value = (Vec<f64>, Vec<f64>)> {
    let robot = panda();
    let ranges: Vec<_> = robot
        .limits()
        .iter()
        .map(|l| {
            let l = l.unwrap();
            l.lower..l.upper
        })
        .collect();
    (ranges, prop::collection::vec(-2.0..2.0f64, 7))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn random_chains_jacobian_matches_finite_differences((chain, _b, q, _qd) in arb_system()) {
        check_jacobian(&chain, &q)?;
    }

    #[test]
    fn random_chains_jdot_qdot_matches_finite_differences((chain, _b, q, qd) in arb_system()) {
        check_jdot(&chain, &q, &qd)?;
    }

    #[test]
    fn random_chains_dynamics_identities((chain, bodies, q, qd) in arb_system()) {
        check_dynamics(&chain, &bodies, &q, &qd)?;
    }

    #[test]
    fn panda_kinematics_and_dynamics((q, qd) in arb_panda_state()) {
        let robot = panda();
        check_jacobian(robot.chain(), &q)?;
        check_jdot(robot.chain(), &q, &qd)?;
        check_dynamics(robot.chain(), robot.bodies(), &q, &qd)?;
    }

    #[test]
    fn dual_numbers_carry_the_jacobian((chain, _b, q, dq) in arb_system()) {
        // tip_in at q + ε dq: ṗ = J_v dq and Ṙ = [J_ω dq]× R, exactly
        let n = chain.dof();
        let qe: Vec<Dual> = (0..n).map(|i| Dual::new(q[i], dq[i])).collect();
        let zero = vec![Dual::new(0.0, 0.0); n];
        let t = chain.tip_in(&qe, &zero);
        let (p, r) = (t.position, t.rotation);
        let jdq = chain.jacobian(&q).mul(&dq);
        let rot: M3<f64> = r.map(|row| row.map(|x| x.re));
        let w = [jdq[3], jdq[4], jdq[5]];
        for k in 0..3 {
            prop_assert!((p[k].eps - jdq[k]).abs() <= 1e-12 * (1.0 + jdq[k].abs()));
            let col = [rot[0][k], rot[1][k], rot[2][k]];
            let expect = vec3::cross(&w, &col);
            for row in 0..3 {
                prop_assert!((r[row][k].eps - expect[row]).abs() <= 1e-12 * (1.0 + expect[row].abs()));
            }
        }
    }

    #[test]
    fn position_task_is_the_top_of_the_pose_task((chain, _b, q, qd) in arb_system()) {
        let pos = chain.with_task(TaskSpace::Position);
        let (j6, j3) = (chain.jacobian(&q), pos.jacobian(&q));
        let (a6, a3) = (chain.jdot_qdot(&q, &qd), pos.jdot_qdot(&q, &qd));
        prop_assert_eq!(j3.rows, 3);
        for k in 0..3 {
            prop_assert_eq!(j3.a[k], j6.a[k]);
            prop_assert_eq!(a3[k], a6[k]);
        }
    }

    #[test]
    fn tool_axis_rows_are_the_rates_of_the_axis(
        (chain, _b, q, qd) in arb_system(),
        axis in arb_unit(),
        turn in -3.2..3.2f64,
    ) {
        // the axis held where it points at q, its basis e1, e2 turned anyhow
        let held = chain.with_task(TaskSpace::Axis(ToolAxis::new(axis).unwrap())).holding_axis_at(&q);
        let TaskSpace::Axis(t) = held.task_space() else { unreachable!() };
        let t = t.turn_basis(turn);
        let c = held.with_task(TaskSpace::Axis(t));
        let (e1, e2) = t.basis();
        let a0 = t.held();
        prop_assert!((vec3::dot(&e1, &a0)).abs() < 1e-15 && (vec3::dot(&e2, &a0)).abs() < 1e-15);
        let (l, w) = scales(&chain, &q, &qd);
        let (j, j6) = (c.jacobian(&q), chain.jacobian(&q));
        prop_assert_eq!(j.rows, 5);
        // position rows as the pose task's; the axis rows against the
        // central differences of the axis a(q + s q̇): ȧ = ω × a0, so
        // e1·ω = ȧ·e2... with a0 × e1 = e2: ȧ·e1 = ω·e2 and ȧ·e2 = −ω·e1
        let jq = j.mul(&qd);
        let axis_at = |s: f64| vec3::mul_mv(&chain.rotation(&shifted(&q, &qd, s)), &t.axis());
        let (ap, am) = (axis_at(H), axis_at(-H));
        let ad: Vec<f64> = (0..3).map(|k| (ap[k] - am[k]) / (2.0 * H)).collect();
        let ad = [ad[0], ad[1], ad[2]];
        let tol = fd_tol(l, w, 1);
        for k in 0..3 {
            prop_assert_eq!(j.a[k], j6.a[k]);
        }
        prop_assert!((jq[3] + vec3::dot(&ad, &e2)).abs() <= tol, "{} vs {}", jq[3], -vec3::dot(&ad, &e2));
        prop_assert!((jq[4] - vec3::dot(&ad, &e1)).abs() <= tol, "{} vs {}", jq[4], vec3::dot(&ad, &e1));
        // the task's value on the axis rows moves at those rates
        let dev = |s: f64| t.deviation(&chain.rotation(&shifted(&q, &qd, s)));
        prop_assert_eq!(t.deviation(&chain.rotation(&q)), [0.0, 0.0], "at the held posture");
        let (dp, dm) = (dev(H), dev(-H));
        for r in 0..2 {
            let fd = (dp[r] - dm[r]) / (2.0 * H);
            prop_assert!((jq[3 + r] - fd).abs() <= tol, "row {}: {} vs {fd}", 3 + r, jq[3 + r]);
        }
        // J̇q̇ against d/dt (J q̇) at q̈ = 0
        let a = c.jdot_qdot(&q, &qd);
        let jp = c.jacobian(&shifted(&q, &qd, H)).mul(&qd);
        let jm = c.jacobian(&shifted(&q, &qd, -H)).mul(&qd);
        let tol2 = fd_tol(l, w, 2);
        for k in 0..5 {
            let fd = (jp[k] - jm[k]) / (2.0 * H);
            prop_assert!((a[k] - fd).abs() <= tol2, "J̇q̇[{k}] {} vs {fd}", a[k]);
        }
        prop_assert_eq!(a[5], 0.0);
    }

    #[test]
    fn the_compile_time_twin_is_the_same_chain((chain, _b, q, qd) in arb_system()) {
        // what with_twin hands the integrators for 7 joints and a pose task:
        // the same arithmetic in the same order, so the same bits
        use cyclik_kinematics::{Chain, Spatial};
        let twin = chain.fixed::<7, 6>();
        prop_assert_eq!(twin.is_some(), chain.dof() == 7);
        prop_assert!(chain.fixed::<7, 3>().is_none(), "a pose chain has no position twin");
        if let Some(t) = twin {
            prop_assert_eq!(Chain::dof(&t), 7);
            prop_assert_eq!(Chain::task_dim(&t), 6);
            let (a, b) = (chain.kinematics_in(&q, &qd), t.kinematics_in(&q, &qd));
            prop_assert_eq!(a.x, b.x);
            prop_assert_eq!(a.jac, b.jac);
            prop_assert_eq!(a.jdot_qdot, b.jdot_qdot);
            let (fa, fb) = (chain.frames(&q), t.frames(&q));
            prop_assert_eq!(fa.rot, fb.rot);
            prop_assert_eq!(fa.origin, fb.origin);
            let (la, lb) = (chain.link_frames_in(&q, &qd), t.link_frames_in(&q, &qd));
            prop_assert_eq!(la.jac, lb.jac);
            prop_assert_eq!(la.jdot_qdot, lb.jdot_qdot);
            let _: Spatial<7, 6> = t;
        }
    }

    #[test]
    fn the_pass_without_frames_is_the_frames_route((chain, _b, q, qd) in arb_system()) {
        // tip_in gathers J and J̇q̇ on one pass that keeps no frames; the
        // dynamics share frames and take tip_of: the same bits
        use cyclik_kinematics::Chain;
        let f = chain.frames(&q);
        let (a, b) = (chain.tip_in(&q, &qd), chain.tip_of(&f, &qd));
        prop_assert_eq!(a, b);
        let (ka, kb) = (chain.motion_in(&q, &qd), chain.motion_with_frames_in(&f, &q, &qd));
        prop_assert_eq!(ka.jac, kb.jac);
        prop_assert_eq!(ka.jdot_qdot, kb.jdot_qdot);
        prop_assert_eq!(ka.x, kb.x);
    }
}
