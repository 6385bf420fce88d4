//! The closed periodic cubic spline through waypoints, in the plane or in
//! space (one implementation, generic over the dimension).

use crate::task::{finite, positive};
use crate::{PeriodicError, Task};
use cyclik_kinematics::{MAX_TASK, TaskVector};

/// Most waypoints a [`Spline`] takes (its set-up solves a cyclic
/// tridiagonal system per coordinate, O(N)).
pub const MAX_WAYPOINTS: usize = 2000;

/// The closed C² periodic cubic spline through waypoints P₀ … P_{N−1} in
/// R^D, passed at equal time intervals T/N from P₀ (uniform parameter), so
/// that x, ẋ and ẍ are continuous, also across the period. Each coordinate
/// is its own 1-D spline on the same knots. `Spline` is the planar one
/// (D = 2), [`Spline3`] the one in space.
#[derive(Clone, Debug, PartialEq)]
pub struct Spline<const D: usize = 2> {
    points: Vec<[f64; D]>,
    /// second derivatives with respect to the segment parameter at the knots
    second: Vec<[f64; D]>,
    period: f64,
}

/// The closed periodic cubic spline through waypoints in space (x, y, z).
pub type Spline3 = Spline<3>;

impl<const D: usize> Spline<D> {
    /// The spline through `points` (at least 3, at most [`MAX_WAYPOINTS`],
    /// finite, consecutive points distinct). D is at most `MAX_TASK`.
    pub fn new(points: &[[f64; D]], period: f64) -> Result<Self, PeriodicError> {
        Self::checked(points, period, true)
    }

    /// [`Spline::new`] with consecutive points allowed to repeat (an
    /// orientation may stay while the position moves).
    pub(crate) fn with_repeats(points: &[[f64; D]], period: f64) -> Result<Self, PeriodicError> {
        Self::checked(points, period, false)
    }

    fn checked(points: &[[f64; D]], period: f64, distinct: bool) -> Result<Self, PeriodicError> {
        const {
            assert!(
                D >= 1 && D <= MAX_TASK,
                "a spline has 1 to MAX_TASK coordinates"
            )
        };
        positive("period", period)?;
        let n = points.len();
        if !(3..=MAX_WAYPOINTS).contains(&n) {
            return Err(PeriodicError::BadCount {
                what: "number of waypoints",
                value: n,
                want: "between 3 and 2000",
            });
        }
        for p in points {
            for c in p {
                finite("waypoint", *c)?;
                // the curvature 6 (P₊ − 2P + P₋) and the task's ẍ must stay finite
                if c.abs() > 1e150 {
                    return Err(PeriodicError::BadValue {
                        what: "waypoint coordinate",
                        value: *c,
                        want: "at most 1e150 in size (the spline's curvature must stay finite)",
                    });
                }
            }
        }
        for i in (0..n).filter(|_| distinct) {
            // finite coordinates: the distance is 0 exactly when they are equal
            if points[i] == points[(i + 1) % n] {
                // 1-based: waypoint (i + 1) % n repeats waypoint i
                return Err(PeriodicError::RepeatedWaypoint {
                    index: (i + 1) % n + 1,
                });
            }
        }
        Ok(Self::through(points, period))
    }

    /// The spline through checked points.
    fn through(points: &[[f64; D]], period: f64) -> Self {
        let n = points.len();
        // Cyclic tridiagonal system M_{i−1} + 4 M_i + M_{i+1} = 6 (P_{i+1} − 2 P_i + P_{i−1}),
        // strictly diagonally dominant: always solvable.
        let mut second = vec![[0.0; D]; n];
        for d in 0..D {
            let rhs: Vec<f64> = (0..n)
                .map(|i| {
                    6.0 * (points[(i + 1) % n][d] - 2.0 * points[i][d] + points[(i + n - 1) % n][d])
                })
                .collect();
            let m = solve_cyclic_tridiagonal(1.0, 4.0, 1.0, &rhs);
            for i in 0..n {
                second[i][d] = m[i];
            }
        }
        Self {
            points: points.to_vec(),
            second,
            period,
        }
    }

    /// The waypoints.
    pub fn points(&self) -> &[[f64; D]] {
        &self.points
    }
}

impl<const D: usize> Task for Spline<D> {
    fn dim(&self) -> usize {
        D
    }
    fn period(&self) -> f64 {
        self.period
    }
    /// One piece per waypoint: the third derivative jumps at the knots.
    fn pieces(&self) -> usize {
        self.points.len()
    }
    fn eval(&self, t: f64) -> (TaskVector, TaskVector, TaskVector) {
        let n = self.points.len();
        let u = (t / self.period).rem_euclid(1.0) * n as f64;
        let i = (u.floor() as usize).min(n - 1);
        let s = u - i as f64;
        let j = (i + 1) % n;
        let rate = n as f64 / self.period;
        let (p0, p1, m0, m1) = (
            self.points[i],
            self.points[j],
            self.second[i],
            self.second[j],
        );
        let r = 1.0 - s;
        let mut x = [0.0; MAX_TASK];
        let mut v = [0.0; MAX_TASK];
        let mut a = [0.0; MAX_TASK];
        for d in 0..D {
            x[d] =
                r * p0[d] + s * p1[d] + ((r * r * r - r) * m0[d] + (s * s * s - s) * m1[d]) / 6.0;
            v[d] = (p1[d] - p0[d]
                + ((1.0 - 3.0 * r * r) * m0[d] + (3.0 * s * s - 1.0) * m1[d]) / 6.0)
                * rate;
            a[d] = (r * m0[d] + s * m1[d]) * rate * rate;
        }
        (x, v, a)
    }
}

/// Solves the cyclic tridiagonal system with constant bands (sub `a`,
/// diagonal `b`, super `c`, corners `a` at (0, n−1) and `c` at (n−1, 0)) by
/// the Sherman–Morrison correction of the Thomas algorithm, O(n). The bands
/// must be diagonally dominant (|b| > |a| + |c|), as the spline's are.
pub fn solve_cyclic_tridiagonal(a: f64, b: f64, c: f64, d: &[f64]) -> Vec<f64> {
    let n = d.len();
    // A = T + u vᵀ with u = (γ, 0, …, 0, c), v = (1, 0, …, 0, a/γ)
    let gamma = -b;
    let mut diag = vec![b; n];
    diag[0] = b - gamma;
    diag[n - 1] = b - a * c / gamma;
    let thomas = |rhs: &[f64]| {
        let mut cp = vec![0.0; n];
        let mut dp = vec![0.0; n];
        cp[0] = c / diag[0];
        dp[0] = rhs[0] / diag[0];
        for i in 1..n {
            let m = diag[i] - a * cp[i - 1];
            cp[i] = c / m;
            dp[i] = (rhs[i] - a * dp[i - 1]) / m;
        }
        let mut x = vec![0.0; n];
        x[n - 1] = dp[n - 1];
        for i in (0..n - 1).rev() {
            x[i] = dp[i] - cp[i] * x[i + 1];
        }
        x
    };
    let y = thomas(d);
    let mut u = vec![0.0; n];
    u[0] = gamma;
    u[n - 1] = c;
    let z = thomas(&u);
    let vy = y[0] + a / gamma * y[n - 1];
    let vz = z[0] + a / gamma * z[n - 1];
    let f = vy / (1.0 + vz);
    y.iter().zip(&z).map(|(yi, zi)| yi - f * zi).collect()
}
