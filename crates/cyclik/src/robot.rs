//! Problems of any arm: a planar one from `links`, or a URDF's chain from
//! `robot` with a task in space ([`ProblemSpec::build_any`]).

use crate::spec::{CostKind, StartInfo, StartSource, TaskSpaceKind};
use crate::{AnyChain, AnyMetric, Error, Path, ProblemSpec};
use cyclik_kinematics::{Chain, PROJECTION_TOL, TaskSpace, log_so3, seek};
use cyclik_periodic::{
    Cost, Kinetic, PeriodicOptions, Problem, Task, VelocityNorm, solve_periodic_global,
};
use cyclik_urdf::{ChainOptions, Robot};

/// A problem as problem files describe it: any arm, any task they name.
pub type SpecProblem = Problem<AnyChain, Path, AnyMetric>;

impl ProblemSpec {
    /// The chain options of the spec: `base`, `tip` and `task_space`.
    pub fn chain_options(&self) -> ChainOptions {
        ChainOptions {
            base: self.base.clone(),
            tip: self.tip.clone(),
            task: match self.task_space.unwrap_or(TaskSpaceKind::Pose) {
                TaskSpaceKind::Pose => TaskSpace::Pose,
                TaskSpaceKind::Position => TaskSpace::Position,
            },
        }
    }

    /// The URDF robot of the spec (`robot`, with `base`, `tip`, `task_space`).
    pub fn robot(&self) -> Result<Option<Robot>, Error> {
        let Some(file) = &self.robot else {
            return Ok(None);
        };
        Ok(Some(
            Robot::from_file(file, &self.chain_options()).map_err(|e| Error::BadInput {
                what: "robot",
                message: e.to_string(),
            })?,
        ))
    }

    /// Checks the spec and builds the problem of any arm, with where its
    /// start posture came from and the joints' limits. A planar spec builds
    /// as [`ProblemSpec::build_with_start`] does; a spec with a `robot`
    /// follows `circle3`, `ellipse3` or the x,y,z `waypoints` (orientation
    /// held at R of the given posture, or of the seed, for a pose task) from
    /// q0, from the seed (default: the URDF's neutral posture) by damped
    /// least squares, or from the best start. The start posture it runs from
    /// (projected) must lie inside the URDF's joint limits
    /// ([`crate::Error::OutsideLimits`]) unless `allow_outside_limits`, when
    /// [`StartInfo::outside_limits`] says where it is not.
    pub fn build_any(&self) -> Result<(SpecProblem, StartInfo), Error> {
        let Some(robot) = self.robot()? else {
            if self.has_space_task() {
                return Err(Error::BadInput {
                    what: "task",
                    message: "circle3, ellipse3, normal and task_space need a robot (--robot FILE.urdf); a planar arm takes circle, ellipse or waypoints (x,y)".into(),
                });
            }
            let (p, info) = self.build_with_start()?;
            return Ok((p.map_chain(AnyChain::Planar)?, info));
        };
        self.build_robot(robot)
    }

    /// Builds the problem of `robot` (read by the caller, e.g. from text
    /// with [`Robot::from_str`] and [`ProblemSpec::chain_options`]) as
    /// [`ProblemSpec::build_any`] builds that of the spec's `robot` file.
    pub fn build_robot(&self, robot: Robot) -> Result<(SpecProblem, StartInfo), Error> {
        if self.has_planar_task() {
            return Err(Error::BadInput {
                what: "task",
                message: "a robot follows a task in space: give circle3 or ellipse3 (and normal) or waypoints (x,y,z), not circle or ellipse".into(),
            });
        }
        if self.links != crate::spec::PAPER_LINKS {
            return Err(Error::BadInput {
                what: "links",
                message: "a robot's links come from its URDF: omit links (--links)".into(),
            });
        }
        if self.masses.is_some() {
            return Err(Error::BadInput {
                what: "masses",
                message: "a robot's masses come from its URDF inertials: omit masses".into(),
            });
        }
        let n = robot.dof();
        let chain = *robot.chain();
        let given = self.q0.clone();
        if let Some(q) = &given {
            cyclik_kinematics::check_len("start posture q0", q, n)?;
        }
        let seed = self
            .seed
            .clone()
            .unwrap_or_else(|| robot.neutral().to_vec());
        cyclik_kinematics::check_len("seed", &seed, n)?;
        let reference = given.clone().unwrap_or_else(|| seed.clone());
        let hold = match chain.task_space() {
            TaskSpace::Pose => Some(log_so3(&chain.rotation(&reference))),
            _ => None,
        };
        let path = self.space_path(hold)?;
        let metric = match self.cost {
            CostKind::Velocity => AnyMetric::Velocity(VelocityNorm),
            CostKind::Kinetic => AnyMetric::Rigid(Kinetic(*robot.bodies())),
        };
        let (q0, source, seed_used) = match (&given, self.start) {
            (Some(q), _) => (q.clone(), StartSource::Given, None),
            (None, Some(StartSource::Given)) => {
                return Err(Error::BadInput {
                    what: "start",
                    message: "is 'given' but no q0 is given: give q0, or omit start".into(),
                });
            }
            (None, _) => {
                let (x0, _, _) = path.eval(0.0);
                let m = Chain::task_dim(&chain);
                let found = seek(&chain, &x0[..m], &seed, PROJECTION_TOL)?;
                (found.q[..n].to_vec(), StartSource::Seed, Some(seed.clone()))
            }
        };
        let limits = robot
            .limits()
            .iter()
            .map(|l| l.map(|l| (l.lower, l.upper)))
            .collect();
        let mut problem = self.finish(AnyChain::Spatial(chain), path, metric, &q0)?;
        let mut source = source;
        if self.start == Some(StartSource::Best) {
            problem.require_scalar("start = best")?;
            let best = solve_periodic_global(&problem, PeriodicOptions::default())?;
            problem = problem.with_start(best.start.q0())?;
            source = StartSource::Best;
        }
        let outside_limits = self.check_limits(&robot, problem.start().q0(), source)?;
        Ok((
            problem,
            StartInfo {
                source,
                seed: seed_used,
                limits,
                outside_limits,
                warnings: robot.warnings().to_vec(),
            },
        ))
    }

    fn finish(
        &self,
        chain: AnyChain,
        path: Path,
        metric: AnyMetric,
        q0: &[f64],
    ) -> Result<SpecProblem, Error> {
        let mut b = Problem::builder(chain, path)
            .cost(Cost::new(metric))
            .start(q0)
            .tol(self.tol);
        if let Some(m) = self.max_steps {
            b = b.max_steps(m);
        }
        Ok(b.build()?)
    }
}
