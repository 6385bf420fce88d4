//! Problems of any arm: a planar one from `links`, or a URDF's chain from
//! `robot` with a task in space ([`ProblemSpec::build_any`]).

use crate::spec::{CostKind, StartInfo, StartSource, TaskSpaceKind};
use crate::{AnyChain, AnyMetric, Error, Path, ProblemSpec};
use cyclik_kinematics::{Chain, PROJECTION_TOL, TaskSpace, log_so3, seek};
use cyclik_periodic::{
    Circle3, Cost, HoldOrientation, Kinetic, PeriodicOptions, Problem, Task, VelocityNorm,
    solve_periodic_global,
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
    /// follows `circle3` (orientation held at R of the given posture, or of
    /// the seed, for a pose task) from q0, from the seed (default: the URDF's
    /// neutral posture) by damped least squares, or from the best start.
    pub fn build_any(&self) -> Result<(SpecProblem, StartInfo), Error> {
        let Some(robot) = self.robot()? else {
            if self.circle3.is_some() || self.normal.is_some() || self.task_space.is_some() {
                return Err(Error::BadInput {
                    what: "task",
                    message: "circle3, normal and task_space need a robot (--robot FILE.urdf); a planar arm takes circle, ellipse or waypoints".into(),
                });
            }
            let (p, info) = self.build_with_start()?;
            let chain = AnyChain::Planar(*p.chain());
            let problem = self.finish(
                chain,
                p.task().clone(),
                p.cost().metric().clone(),
                p.start().q_given(),
            )?;
            return Ok((problem, info));
        };
        self.build_robot(robot)
    }

    /// Builds the problem of `robot` (read by the caller, e.g. from text
    /// with [`Robot::from_str`] and [`ProblemSpec::chain_options`]) as
    /// [`ProblemSpec::build_any`] builds that of the spec's `robot` file.
    pub fn build_robot(&self, robot: Robot) -> Result<(SpecProblem, StartInfo), Error> {
        if self.circle.is_some() || self.ellipse.is_some() || self.waypoints.is_some() {
            return Err(Error::BadInput {
                what: "task",
                message: "a robot follows a task in space: give circle3 (and normal), not circle, ellipse or waypoints".into(),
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
        let c = self.circle3.clone().ok_or_else(|| Error::BadInput {
            what: "task",
            message: "a robot needs a task in space: give circle3 CX,CY,CZ,R".into(),
        })?;
        if c.len() != 4 {
            return Err(Error::BadInput {
                what: "circle3",
                message: format!("needs CX,CY,CZ,R (4 numbers), got {}", c.len()),
            });
        }
        let normal = self.normal.clone().unwrap_or_else(|| vec![0.0, 0.0, 1.0]);
        if normal.len() != 3 {
            return Err(Error::BadInput {
                what: "normal",
                message: format!("needs NX,NY,NZ (3 numbers), got {}", normal.len()),
            });
        }
        let circle = Circle3::new(
            [c[0], c[1], c[2]],
            c[3],
            [normal[0], normal[1], normal[2]],
            self.period,
        )?;
        let path = match chain.task_space() {
            TaskSpace::Pose => Path::Pose(HoldOrientation::new(
                circle,
                log_so3(&chain.rotation(&reference)),
            )?),
            _ => Path::Circle3(circle),
        };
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
        Ok((
            problem,
            StartInfo {
                source,
                seed: seed_used,
                limits,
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
