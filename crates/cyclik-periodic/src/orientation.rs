//! An orientation that follows a path: the closed periodic cubic spline on
//! SO(3) through the orientations of waypoints.
//!
//! R(t) = R₀·exp([s(t)]×), where R₀ is the first waypoint's orientation and
//! s(t) the closed C² periodic cubic spline (on the position spline's
//! knots, equal times T/N) through sₖ = log(R₀ᵀRₖ). Each ‖sₖ‖ must stay
//! below π, where the logarithm is unique. The angular velocity and
//! acceleration are exact: ω = R J_r(s) ṡ and α = R (J_r(s) s̈ + J̇_r ṡ),
//! J_r the right Jacobian of exp ([`exp_so3_rates`]).

use crate::spline::Spline3;
use crate::{PeriodicError, Task};
use cyclik_kinematics::vec3::{self, M3};
use cyclik_kinematics::{exp_so3, exp_so3_rates, log_so3};

/// The closed periodic spline of orientations (see the module's essay).
#[derive(Clone, Debug, PartialEq)]
pub struct OrientationSpline {
    r0: M3<f64>,
    s: Spline3,
}

/// The largest ‖log(R₀ᵀRₖ)‖ a waypoint's orientation may have, a little
/// below π, where the logarithm stops being unique.
pub const MAX_TURN: f64 = std::f64::consts::PI - 1e-6;

impl OrientationSpline {
    /// The spline through the orientations with rotation vectors
    /// `rotations` (base frame), passed at equal times `period / N` from
    /// the first. Each must turn less than [`MAX_TURN`] from the first.
    pub fn new(rotations: &[[f64; 3]], period: f64) -> Result<Self, PeriodicError> {
        for w in rotations {
            for c in w {
                crate::finite("waypoint rotation vector", *c)?;
            }
        }
        // the count and the period are checked as the position spline's
        let Some(first) = rotations.first() else {
            return Err(PeriodicError::BadCount {
                what: "number of waypoints",
                value: 0,
                want: "between 3 and 2000",
            });
        };
        let r0 = exp_so3(first);
        let r0t = vec3::transpose(&r0);
        let mut s = Vec::with_capacity(rotations.len());
        for (k, w) in rotations.iter().enumerate() {
            let sk = log_so3(&vec3::mul_mm(&r0t, &exp_so3(w)));
            let turn = vec3::dot(&sk, &sk).sqrt();
            if !(turn < MAX_TURN) {
                return Err(PeriodicError::TurnTooLarge {
                    index: k + 1,
                    turn,
                    max: MAX_TURN,
                });
            }
            s.push(sk);
        }
        Spline3::with_repeats(&s, period).map(|s| Self { r0, s })
    }

    /// The period.
    pub fn period(&self) -> f64 {
        self.s.period()
    }

    /// The number of waypoints (knots).
    pub fn knots(&self) -> usize {
        self.s.points().len()
    }

    /// R(t), its angular velocity ω(t) and angular acceleration α(t), both
    /// in the base frame.
    #[inline]
    pub fn eval(&self, t: f64) -> (M3<f64>, [f64; 3], [f64; 3]) {
        let (x, v, a) = self.s.eval(t);
        let (s, sd, sdd) = ([x[0], x[1], x[2]], [v[0], v[1], v[2]], [a[0], a[1], a[2]]);
        let r = vec3::mul_mm(&self.r0, &exp_so3(&s));
        let (wb, wdb) = exp_so3_rates(&s, &sd, &sdd);
        (r, vec3::mul_mv(&r, &wb), vec3::mul_mv(&r, &wdb))
    }
}
