//! cyclik's own 16-joint arm (data/robots/snake16.urdf, scripts/snake_urdf.py:
//! a rail, a lift and 14 revolute joints, full inertia tensors). Its chains of
//! 7 and 8 joints (redundancy 1 and 2 with a pose task) solve both costs to
//! the shooting reference of Pinocchio and SciPy
//! (crates/cyclik-cli/tests/fixtures/pinocchio_shoot.json); the kinematics
//! and dynamics of its chains of 5 to 8 joints are checked against Pinocchio
//! in cyclik-urdf's tests. A chain of more joints than the fixed-size path
//! holds (MAX_DOF = 8) is refused in one line that names the count, the
//! joints and the way out.

use crate::common::{json, nums, refused, root};
use crate::corpus::{agrees_with_reference, closure, join, reference};

fn solve(name: &str, cost: &str) {
    let r = reference(name);
    let v = json(&[
        "solve",
        "--robot",
        &root(r["urdf"].as_str().unwrap()),
        "--tip",
        r["tip"].as_str().unwrap(),
        "--task-space",
        "pose",
        "--circle3",
        &join(&r["circle3"]),
        "--q0",
        &join(&r["q0"]),
        "--method",
        "newton",
        "--cost",
        cost,
        "--limits",
        "report",
        "--json",
    ]);
    assert_eq!(v["converged"], true, "{name} {cost}: {v}");
    assert_eq!(nums(&v["qd0"]).len(), r["n"].as_u64().unwrap() as usize);
    assert!(closure(&v) <= 1e-9, "{name} {cost}: ‖e‖ = {}", closure(&v));
    agrees_with_reference(&v, &r[cost]).unwrap_or_else(|e| panic!("{name} {cost}: {e}"));
}

#[test]
fn the_snakes_seven_joints_solve_both_costs_as_pinocchio_does() {
    solve("snake7", "velocity");
    solve("snake7", "kinetic");
}

#[test]
fn the_snakes_eight_joints_redundancy_two_solve_both_costs_as_pinocchio_does() {
    solve("snake8", "velocity");
    solve("snake8", "kinetic");
}

#[test]
fn a_chain_of_more_than_eight_joints_is_refused_in_one_true_line() {
    let urdf = root("data/robots/snake16.urdf");
    for n in [9, 12, 16] {
        let tip = format!("link_{n}");
        refused(
            &["inspect", "--robot", &urdf, "--tip", &tip],
            &[
                &format!("the chain has {n} moving joints"),
                "'joint_1', 'joint_2'",
                &format!("'joint_{n}'"),
                "at most 8 are supported",
                "choose a nearer tip or a farther base",
            ],
        );
    }
}
