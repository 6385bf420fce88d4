//! A cost written outside the crates: a metric of one's own (a weighted
//! joint-velocity norm, the first joint three times as expensive) and a
//! posture term of one's own (keep the elbow near a preferred angle).
//!
//!     cargo run --release -p cyclik --example own_cost

use cyclik::kinematics::{ArmView, MAX_DOF, PlanarChain, Real, Square, TaskKinematics, Vector};
use cyclik::periodic::{
    Circle, Cost, Metric, PeriodicError, PostureCost, ShotOptions, shoot, solve_newton,
};
use cyclik::{Chain, Problem, SearchOptions};
use std::sync::Arc;

/// M = diag(w): a constant metric, V = 0.
#[derive(Debug, Clone)]
struct Weighted {
    w: Vec<f64>,
}

impl Metric for Weighted {
    fn name(&self) -> &str {
        "weighted velocity"
    }
    fn check<C: Chain>(&self, chain: &C) -> Result<(), PeriodicError> {
        if self.w.len() != chain.dof() {
            return Err(PeriodicError::Mismatch {
                what: "weights",
                expected: chain.dof(),
                got: self.w.len(),
            });
        }
        Ok(())
    }
    fn evaluate_in<C: Chain, T: Real>(
        &self,
        chain: &C,
        q: &[T],
        qd: &[T],
        m: &mut Square<T>,
        _v: &mut [T; MAX_DOF],
    ) -> TaskKinematics<T> {
        // M = diag(w), constant: V = 0, and `v` arrives zero
        for (i, w) in self.w.iter().enumerate() {
            m[i][i] = T::from_f64(*w);
        }
        chain.kinematics_in(q, qd)
    }
}

/// g(q) = (q2 − θ)²: keeps the elbow near θ when ρ > 0.
#[derive(Debug)]
struct Elbow {
    theta: f64,
}

impl PostureCost for Elbow {
    fn value(&self, _arm: &dyn ArmView, q: &[f64]) -> f64 {
        (q[1] - self.theta).powi(2)
    }
    fn gradient(&self, arm: &dyn ArmView, q: &[f64]) -> Vector {
        let mut g = [0.0; MAX_DOF];
        if arm.dof() > 1 {
            g[1] = 2.0 * (q[1] - self.theta);
        }
        g
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let arm = PlanarChain::new(&[3.0, 2.5, 2.0])?;
    let a = [0.7854, -0.8488, -1.3143];
    let weighted = Cost::new(Weighted {
        w: vec![3.0, 1.0, 1.0],
    });
    let p = Problem::builder(arm, Circle::paper())
        .cost(weighted)
        .start(&a)
        .build()?;
    let s = solve_newton(&p, &[0.0], SearchOptions::new(1e-20))?;
    assert!(s.converged, "weighted metric: {}", s.stop);
    // the weighted optimum moves the first joint less than the plain one
    let plain = Problem::builder(arm, Circle::paper()).start(&a).build()?;
    let sp = solve_newton(&plain, &[0.0], SearchOptions::new(1e-20))?;
    println!(
        "weighted metric: mu = {:.8} (plain {:.8}), qd1(t0) = {:.6} (plain {:.6}), cost {:.6}",
        s.shot.mu[0], sp.shot.mu[0], s.shot.qd0[0], sp.shot.qd0[0], s.shot.cost
    );
    assert!(s.shot.qd0[0].abs() < sp.shot.qd0[0].abs());

    // a posture term on top of the plain velocity norm
    let elbow = Cost::velocity().with_posture(0.5, Arc::new(Elbow { theta: -0.8 }))?;
    let pe = Problem::builder(arm, Circle::paper())
        .cost(elbow)
        .start(&a)
        .build()?;
    let se = solve_newton(&pe, &[0.0], SearchOptions::new(1e-20))?;
    assert!(se.converged, "posture term: {}", se.stop);
    let check = shoot(&pe, &se.shot.mu, ShotOptions::default())?;
    println!(
        "elbow term: mu = {:.8}, H = {:.2e}, cost {:.6}",
        se.shot.mu[0], check.h, check.cost
    );
    assert!(check.h < 1e-18);
    Ok(())
}
