//! An arm written outside the crates: a planar revolute–prismatic–revolute
//! arm (a telescopic first link), against the `Chain` trait. Written once
//! over the scalar `Real`, it gets Newton's exact variational equations and
//! the kinetic-energy cost for free.
//!
//!     cargo run --release -p cyclik --example own_arm

use cyclik::dynamics::PointMasses;
use cyclik::kinematics::{Jacobian, LinkFrames, MAX_DOF, MAX_TASK, Real, TaskKinematics};
use cyclik::periodic::{
    Circle, Cost, ExtremalOptions, extremals, linspace, solve_newton, trajectory,
};
use cyclik::{Chain, Problem, SearchOptions};

/// q = (θ1, d, θ2): link 1 points along θ1 with length l1 + d (its fixed
/// sleeve, of length `sleeve`, carries a mass too), link 2 of length l2 at
/// θ1 + θ2. Mass points: the sleeve's end, the slider's end, the tip.
#[derive(Clone, Copy, Debug)]
struct Telescope {
    sleeve: f64,
    l1: f64,
    l2: f64,
}

impl Chain for Telescope {
    fn dof(&self) -> usize {
        3
    }
    fn task_dim(&self) -> usize {
        2
    }
    fn reach(&self) -> f64 {
        self.l1 + self.l2
    }
    fn kinematics_in<T: Real>(&self, q: &[T], qd: &[T]) -> TaskKinematics<T> {
        let f = self.link_frames_in(q, qd);
        let mut x = [T::zero(); MAX_TASK];
        (x[0], x[1]) = (f.pos[2][0], f.pos[2][1]);
        TaskKinematics {
            x,
            jac: f.jac[2].resized(),
            jdot_qdot: f.jdot_qdot[2],
        }
    }
    fn link_frames_in<T: Real>(&self, q: &[T], qd: &[T]) -> LinkFrames<T> {
        let (s1, c1) = q[0].sin_cos();
        let (sp, cp) = (q[0] + q[2]).sin_cos();
        let r = T::from_f64(self.l1) + q[1];
        let (l0, l2) = (T::from_f64(self.sleeve), T::from_f64(self.l2));
        let (w1, dd, wp) = (qd[0], qd[1], qd[0] + qd[2]);
        let two = T::from_f64(2.0);
        let mut f = LinkFrames {
            links: 3,
            dim: 2,
            pos: [[T::zero(); 3]; MAX_DOF],
            jac: [Jacobian::zeros(2, 3); MAX_DOF],
            jdot_qdot: [[T::zero(); MAX_TASK]; MAX_DOF],
        };
        // the sleeve's end: l0 u, u = (c1, s1)
        f.pos[0][0] = l0 * c1;
        f.pos[0][1] = l0 * s1;
        f.jac[0].a[0][0] = -(l0 * s1);
        f.jac[0].a[1][0] = l0 * c1;
        f.jdot_qdot[0][0] = -(l0 * w1 * w1 * c1);
        f.jdot_qdot[0][1] = -(l0 * w1 * w1 * s1);
        // the slider's end: r u; its acceleration at q̈ = 0 is 2ḋθ̇1 u⊥ − rθ̇1² u
        f.pos[1][0] = r * c1;
        f.pos[1][1] = r * s1;
        let j = &mut f.jac[1].a;
        (j[0][0], j[0][1]) = (-(r * s1), c1);
        (j[1][0], j[1][1]) = (r * c1, s1);
        let a2 = [
            -(two * dd * w1 * s1) - r * w1 * w1 * c1,
            two * dd * w1 * c1 - r * w1 * w1 * s1,
        ];
        (f.jdot_qdot[1][0], f.jdot_qdot[1][1]) = (a2[0], a2[1]);
        // the tip: r u + l2 v, v = (cos(θ1 + θ2), sin(θ1 + θ2))
        f.pos[2][0] = r * c1 + l2 * cp;
        f.pos[2][1] = r * s1 + l2 * sp;
        let j = &mut f.jac[2].a;
        (j[0][0], j[0][1], j[0][2]) = (-(r * s1) - l2 * sp, c1, -(l2 * sp));
        (j[1][0], j[1][1], j[1][2]) = (r * c1 + l2 * cp, s1, l2 * cp);
        f.jdot_qdot[2][0] = a2[0] - l2 * wp * wp * cp;
        f.jdot_qdot[2][1] = a2[1] - l2 * wp * wp * sp;
        f
    }
}

/// Checks the hand-written derivatives: each Jᵢ against central differences
/// of pᵢ, each J̇ᵢq̇ against central differences of Jᵢq̇ along q̇.
fn check_derivatives(arm: &Telescope, q: &[f64], qd: &[f64]) {
    let h = 1e-6;
    let at = |s: f64| -> Vec<f64> { q.iter().zip(qd).map(|(a, b)| a + s * b).collect() };
    let f = arm.link_frames_in(q, qd);
    let (fp, fm) = (
        arm.link_frames_in(&at(h), qd),
        arm.link_frames_in(&at(-h), qd),
    );
    for i in 0..3 {
        for k in 0..2 {
            let jq: f64 = (0..3).map(|c| f.jac[i].a[k][c] * qd[c]).sum();
            let dp = (fp.pos[i][k] - fm.pos[i][k]) / (2.0 * h);
            assert!(
                (jq - dp).abs() < 1e-7,
                "J of point {} row {k}: {jq} vs {dp}",
                i + 1
            );
            let (jp, jm): (f64, f64) = (
                (0..3).map(|c| fp.jac[i].a[k][c] * qd[c]).sum(),
                (0..3).map(|c| fm.jac[i].a[k][c] * qd[c]).sum(),
            );
            let djq = (jp - jm) / (2.0 * h);
            let a = f.jdot_qdot[i][k];
            assert!(
                (a - djq).abs() < 1e-6,
                "J̇q̇ of point {} row {k}: {a} vs {djq}",
                i + 1
            );
        }
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let arm = Telescope {
        sleeve: 1.0,
        l1: 3.0,
        l2: 2.0,
    };
    let q0 = [0.3, 0.5, -0.9];
    check_derivatives(&arm, &q0, &[0.7, -0.4, 1.1]);
    // a circle of radius 0.5 that starts where q0 puts the tip
    let tip = arm.forward(&q0);
    let circle = Circle::new([tip[0] + 0.5, tip[1]], 0.5, 1.0)?;
    let p = Problem::builder(arm, circle)
        .start(&q0)
        .tol(1e-10)
        .build()?;
    let sol = solve_newton(&p, &[0.0], SearchOptions::new(1e-20))?;
    println!(
        "telescope, velocity cost: converged {} in {} Newton iterations: mu = {:.8}, H = {:.2e}, r = {:.6}",
        sol.converged, sol.iterations, sol.shot.mu[0], sol.shot.h, sol.shot.cost
    );
    assert!(sol.converged, "velocity: {}", sol.stop);
    // With the kinetic energy, Newton from mu = 0 meets no descent for H (the
    // return error is mostly off the null space there); every periodic
    // extremal in a range is what `extremals` is for.
    let pk = Problem::builder(arm, circle)
        .cost(Cost::kinetic(PointMasses::unit(&arm)))
        .start(&q0)
        .build()?;
    let found = extremals(
        &pk,
        ExtremalOptions::default().range(-12.0, 12.0).samples(241),
    )?;
    for e in &found {
        println!(
            "telescope, kinetic cost: extremal mu = {:.8}, H = {:.2e}, r = {:.6}{}",
            e.shot.mu[0],
            e.shot.h,
            e.shot.cost,
            if e.global { " (least cost)" } else { "" }
        );
    }
    assert!(!found.is_empty(), "no kinetic extremal in [-12, 12]");
    // the velocity-norm motion follows the circle
    let times = linspace(0.0, 1.0, 101);
    let mut worst: f64 = 0.0;
    for (t, y) in times.iter().zip(trajectory(&p, &sol.shot.mu, &times)?) {
        let x = arm.forward(&y[..3]);
        let (want, _, _) = cyclik::Task::eval(&circle, *t);
        worst = worst.max((x[0] - want[0]).hypot(x[1] - want[1]));
    }
    println!("  largest distance of the tip from the circle: {worst:.2e}");
    assert!(worst < 1e-7);
    Ok(())
}
