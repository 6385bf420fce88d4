//! A task written outside the crates: a Lissajous figure-eight, solved by
//! Newton on μ for the paper's 3-link arm.
//!
//!     cargo run --release -p cyclik --example figure_eight

use cyclik::kinematics::{MAX_TASK, PlanarChain, TaskVector};
use cyclik::periodic::{linspace, solve_newton, trajectory};
use cyclik::{Chain, Problem, SearchOptions, Task};
use std::f64::consts::TAU;

/// x(t) = (cx + a sin ωt, cy + b sin 2ωt), ω = 2π/T: a figure-eight through
/// (cx, cy), traced once per period.
struct FigureEight {
    center: [f64; 2],
    a: f64,
    b: f64,
    period: f64,
}

impl Task for FigureEight {
    fn dim(&self) -> usize {
        2
    }
    fn period(&self) -> f64 {
        self.period
    }
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        let w = TAU / self.period;
        let (s1, c1) = (w * t).sin_cos();
        let (s2, c2) = (2.0 * w * t).sin_cos();
        let (mut x, mut v, mut acc) = ([0.0; MAX_TASK], [0.0; MAX_TASK], [0.0; MAX_TASK]);
        x[0] = self.center[0] + self.a * s1;
        x[1] = self.center[1] + self.b * s2;
        v[0] = self.a * w * c1;
        v[1] = 2.0 * self.b * w * c2;
        acc[0] = -self.a * w * w * s1;
        acc[1] = -4.0 * self.b * w * w * s2;
        (x, v, acc)
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let arm = PlanarChain::new(&[3.0, 2.5, 2.0])?;
    let task = FigureEight {
        center: [5.0, 0.0],
        a: 1.0,
        b: 0.5,
        period: 1.0,
    };
    // posture A of the paper puts the tip at (5, 0), where the figure starts
    let p = Problem::builder(arm, task)
        .start(&[0.7854, -0.8488, -1.3143])
        .tol(1e-10)
        .build()?;
    let sol = solve_newton(&p, &[0.0], SearchOptions::new(1e-20))?;
    println!(
        "figure-eight: converged {} after {} Newton iterations ({} shots): mu = {:.8}, H = {:.2e}, cost r = {:.8}",
        sol.converged, sol.iterations, sol.shots, sol.shot.mu[0], sol.shot.h, sol.shot.cost
    );
    assert!(sol.converged, "Newton did not converge: {}", sol.stop);
    // the motion is closed and the tip stays on the figure-eight
    let times = linspace(0.0, 1.0, 201);
    let states = trajectory(&p, &sol.shot.mu, &times)?;
    let mut worst: f64 = 0.0;
    for (t, y) in times.iter().zip(&states) {
        let x = p.chain().forward(&y[..3]);
        let (want, _, _) = p.task().eval(*t);
        worst = worst.max((x[0] - want[0]).hypot(x[1] - want[1]));
    }
    println!("  largest distance of the tip from the path: {worst:.2e}");
    assert!(worst < 1e-7, "the tip left the path by {worst:e}");
    assert!(sol.shot.h < 1e-20);
    Ok(())
}
