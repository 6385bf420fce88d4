//! A planar arm's problem from its description: the path (circle,
//! ellipse or waypoints), the start posture (given, from the seed, or the
//! best) and the cost ([`ProblemSpec::build_with_start`]).

use crate::spec::{CostKind, PAPER_LINKS, POSTURE_A, StartSource, weights_with_kinetic};
use crate::start_info::StartInfo;
use crate::{AnyMetric, Error, Path, PlanarProblem, ProblemSpec};
use cyclik_dynamics::PointMasses;
use cyclik_kinematics::{Chain, PROJECTION_TOL, PlanarChain, seek};
use cyclik_periodic::{Circle, Cost, Ellipse, Kinetic, Problem, Spline};
use cyclik_periodic::{PeriodicOptions, solve_periodic_global};

/// The joint names of a planar arm of n joints: `q1`…`qn`.
pub(crate) fn planar_names(n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("q{i}")).collect()
}

impl ProblemSpec {
    /// The task path of the spec: the circle (default), an ellipse or a
    /// waypoint spline; at most one may be given.
    pub fn path(&self) -> Result<Path, Error> {
        let given = [
            self.circle.is_some(),
            self.ellipse.is_some(),
            self.waypoints.is_some(),
        ];
        if given.iter().filter(|g| **g).count() > 1 {
            return Err(Error::BadInput {
                what: "task",
                message: "give one of circle, ellipse and waypoints".into(),
            });
        }
        let count = |what: &'static str, v: &[f64], want: usize, form: &str| {
            if v.len() != want {
                return Err(Error::BadInput {
                    what,
                    message: format!("needs {form} ({want} numbers), got {}", v.len()),
                });
            }
            Ok(())
        };
        if let Some(e) = &self.ellipse {
            count("ellipse", e, 4, "CX,CY,A,B")?;
            return Ok(Path::Ellipse(Ellipse::new(
                [e[0], e[1]],
                e[2],
                e[3],
                self.period_s(),
            )?));
        }
        if let Some(w) = &self.waypoints {
            let points = w.planar()?;
            return Ok(Path::Spline(Spline::new(&points, self.period_s())?));
        }
        let c = self.circle.clone().unwrap_or_else(|| vec![6.0, 0.0, 1.0]);
        count("circle", &c, 3, "CX,CY,R")?;
        Ok(Path::Circle(Circle::new(
            [c[0], c[1]],
            c[2],
            self.period_s(),
        )?))
    }

    /// Checks the spec and builds the problem (the start posture projected).
    pub fn build(&self) -> Result<PlanarProblem, Error> {
        Ok(self.build_with_start()?.0)
    }

    /// Whether the spec is the paper's arm and its posture A lies on the
    /// path's start (then q0 defaults to posture A, as it always has).
    fn posture_a_fits(&self) -> bool {
        if self.lengths() != PAPER_LINKS {
            return false;
        }
        let (Ok(chain), Ok(path)) = (PlanarChain::new(self.lengths()), self.path()) else {
            return false;
        };
        let (x0, _, _) = cyclik_periodic::Task::eval(&path, 0.0);
        let r = chain.residual(&x0[..2], &POSTURE_A);
        r[0].hypot(r[1]) <= cyclik_periodic::OFF_PATH_LIMIT * chain.reach()
    }

    /// [`ProblemSpec::build`], and where the start posture came from: q0
    /// given (posture A by default for the paper's arm on a path through posture A's tip), found from the seed
    /// (the zero posture by default) by [`seek`], or, with `start = best`,
    /// the start of the least-cost fully periodic optimum on the self-motion
    /// manifold of x(t0) (redundancy 1 only).
    pub fn build_with_start(&self) -> Result<(PlanarProblem, StartInfo), Error> {
        if self.period == Some(crate::Period::Auto) {
            return Err(crate::spec::auto_period_unresolved());
        }
        let n = self.lengths().len();
        let q0 = match (&self.q0, self.start) {
            (Some(q), None | Some(StartSource::Given) | Some(StartSource::Best)) => Some(q.clone()),
            (None, None | Some(StartSource::Best))
                if self.seed.is_none() && self.posture_a_fits() =>
            {
                Some(POSTURE_A.to_vec())
            }
            (None, Some(StartSource::Given)) => {
                return Err(Error::BadInput {
                    what: "start",
                    message: "is 'given' but no q0 is given: give q0, or omit start".into(),
                });
            }
            _ => None,
        };
        let (problem, source, seed) = match q0 {
            Some(q) => (self.build_from(&q)?, StartSource::Given, None),
            None => {
                let seed = self.seed.clone().unwrap_or_else(|| vec![0.0; n]);
                let chain = PlanarChain::new(self.lengths())?;
                let path = self.path()?;
                cyclik_periodic::check_reach(&chain, &path)?;
                let (x0, _, _) = cyclik_periodic::Task::eval(&path, 0.0);
                let m = chain.task_dim();
                let found = seek(&chain, &x0[..m], &seed, PROJECTION_TOL)?;
                (
                    self.build_from(&found.q[..n])?,
                    StartSource::Seed,
                    Some(seed),
                )
            }
        };
        if self.start != Some(StartSource::Best) {
            return Ok((
                problem,
                StartInfo {
                    source,
                    seed,
                    limits: self.planar_limits_of(n)?,
                    limits_mode: self.limits_mode(),
                    limit_margin: self.limit_margin_of()?,
                    velocity_limits: vec![],
                    accel_limits: self.accel_limits_of(n)?,
                    outside_limits: None,
                    warnings: vec![],
                    joint_names: planar_names(n),
                    base_frame: "base".into(),
                },
            ));
        }
        let k = problem.redundancy();
        if k != 1 {
            return Err(Error::BadInput {
                what: "start",
                message: format!(
                    "'best' needs redundancy 1 (one self-motion loop to search); this arm has redundancy {k}: give q0 or a seed instead"
                ),
            });
        }
        let best = solve_periodic_global(&problem, PeriodicOptions::default())?;
        let problem = problem.with_start(best.start.q0())?;
        Ok((
            problem,
            StartInfo {
                source: StartSource::Best,
                seed,
                limits: self.planar_limits_of(n)?,
                limits_mode: self.limits_mode(),
                limit_margin: self.limit_margin_of()?,
                velocity_limits: vec![],
                accel_limits: self.accel_limits_of(n)?,
                outside_limits: None,
                warnings: vec![],
                joint_names: planar_names(n),
                base_frame: "base".into(),
            },
        ))
    }

    fn build_from(&self, q0: &[f64]) -> Result<PlanarProblem, Error> {
        let chain = PlanarChain::new(self.lengths())?;
        let path = self.path()?;
        let metric = match self.cost_kind() {
            CostKind::Velocity => {
                if let Some(m) = &self.masses {
                    // validated even when unused, so a typo is not silent
                    PointMasses::new(&chain, m)?;
                }
                AnyMetric::velocity(self.weights.as_deref())?
            }
            CostKind::Kinetic if self.weights.is_some() => return Err(weights_with_kinetic()),
            CostKind::Kinetic => AnyMetric::Kinetic(Kinetic(match &self.masses {
                Some(m) => PointMasses::new(&chain, m)?,
                None => PointMasses::unit(&chain),
            })),
        };
        let mut b = Problem::builder(chain, path)
            .cost(Cost::new(metric))
            .start(q0)
            .tol(self.tolerance());
        if let Some(m) = self.max_steps {
            b = b.max_steps(m);
        }
        Ok(b.build()?)
    }
}
