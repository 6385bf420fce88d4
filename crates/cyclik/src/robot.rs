//! Problems of any arm: a planar one from `links`, or a URDF's chain from
//! `robot` with a task in space ([`ProblemSpec::build_any`]).

use crate::space::Reference;
use crate::spec::{CostKind, StartSource, TaskSpaceKind};
use crate::start_info::StartInfo;
use crate::{AnyChain, AnyMetric, Error, Path, ProblemSpec};
use cyclik_kinematics::{
    Chain, KinematicsError, PROJECTION_TOL, Placement, SpatialChain, TaskSpace, ToolAxis, exp_so3,
    log_so3, seek, vec3,
};
use cyclik_periodic::{
    Cost, Kinetic, PeriodicOptions, Problem, REACH_SAMPLES, Task, human_vec, linspace,
    solve_periodic_global,
};
use cyclik_urdf::{ChainOptions, Robot};

/// A problem as problem files describe it: any arm, any task they name.
pub type SpecProblem = Problem<AnyChain, Path, AnyMetric>;

impl ProblemSpec {
    /// The chain options of the spec: `base`, `tip`, `task_space` and the
    /// tool frame `tcp` (x, y, z in metres, then a rotation vector in
    /// radians: six finite numbers).
    pub fn chain_options(&self) -> Result<ChainOptions, Error> {
        let tcp = match &self.tcp {
            None => Placement::identity(),
            Some(v) => {
                if v.len() != 6 || v.iter().any(|x| !x.is_finite()) {
                    return Err(Error::BadInput {
                        what: "tcp",
                        message: format!(
                            "is {}: give six finite numbers X,Y,Z,RX,RY,RZ (the tool frame's origin in the tip link's frame, metres, and its rotation vector, radians)",
                            human_vec(v)
                        ),
                    });
                }
                Placement {
                    rotation: exp_so3(&[v[3], v[4], v[5]]),
                    translation: [v[0], v[1], v[2]],
                }
            }
        };
        let kind = self.task_space.unwrap_or(TaskSpaceKind::Pose);
        if let Some(v) = &self.tool_axis
            && kind != TaskSpaceKind::Axis
        {
            return Err(Error::BadInput {
                what: "tool_axis",
                message: format!(
                    "is {} but the task space is {}: the tool axis is held by the axis task, give task_space axis (--task-space axis) or omit tool_axis",
                    human_vec(v),
                    match kind {
                        TaskSpaceKind::Pose => "pose",
                        _ => "position",
                    }
                ),
            });
        }
        let task = match kind {
            TaskSpaceKind::Pose => TaskSpace::Pose,
            TaskSpaceKind::Position => TaskSpace::Position,
            TaskSpaceKind::Axis => {
                let v = self
                    .tool_axis
                    .clone()
                    .unwrap_or_else(|| vec![0.0, 0.0, 1.0]);
                let axis = (v.len() == 3)
                    .then(|| ToolAxis::new([v[0], v[1], v[2]]))
                    .flatten()
                    .ok_or_else(|| Error::BadInput {
                        what: "tool_axis",
                        message: format!(
                            "is {}: give three finite numbers AX,AY,AZ, not all 0 (the axis in the tool frame; it is normalised)",
                            human_vec(&v)
                        ),
                    })?;
                TaskSpace::Axis(axis)
            }
        };
        Ok(ChainOptions {
            base: self.base.clone(),
            tip: self.tip.clone(),
            task,
            tcp,
        })
    }

    /// The URDF robot of the spec (`robot`, with `base`, `tip`,
    /// `task_space` and `tcp`).
    pub fn robot(&self) -> Result<Option<Robot>, Error> {
        let Some(file) = &self.robot else {
            return Ok(None);
        };
        let options = self.chain_options()?;
        Ok(Some(Robot::from_file(file, &options)?))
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
                    message: "circle3, ellipse3, normal, task_space and tcp need a robot (--robot FILE.urdf); a planar arm takes circle, ellipse or waypoints (x,y)".into(),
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
        if self.period == Some(crate::Period::Auto) {
            return Err(crate::spec::auto_period_unresolved());
        }
        self.refuse_planar_limits()?;
        if self.has_planar_task() {
            return Err(Error::BadInput {
                what: "task",
                message: "a robot follows a task in space: give circle3 or ellipse3 (and normal) or waypoints (x,y,z), not circle or ellipse".into(),
            });
        }
        // the paper's links, which problem files written before every key
        // was optional carry for robots too, say nothing
        if let Some(l) = self.links.as_deref()
            && l != crate::spec::PAPER_LINKS
        {
            return Err(Error::BadInput {
                what: "links",
                message: format!(
                    "are {} for a robot, whose links come from its URDF: omit links (key links, flag --links)",
                    human_vec(l)
                ),
            });
        }
        if self.masses.is_some() {
            return Err(Error::BadInput {
                what: "masses",
                message: "a robot's masses come from its URDF inertials: omit masses".into(),
            });
        }
        let n = robot.dof();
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
        // a tool axis is held where it points at the posture the spec starts from
        let chain = robot.chain().holding_axis_at(&reference);
        let path = self.space_path(&Reference {
            task: self.task_space.unwrap_or(TaskSpaceKind::Pose),
            point: chain.position(&reference),
            rotation: log_so3(&chain.rotation(&reference)),
        })?;
        self.check_reach(&robot, &path)?;
        let metric = match self.cost_kind() {
            CostKind::Velocity => AnyMetric::velocity(self.weights.as_deref())?,
            CostKind::Kinetic if self.weights.is_some() => {
                return Err(crate::spec::weights_with_kinetic());
            }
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
                let found = seek(&chain, &x0[..m], &seed, PROJECTION_TOL)
                    .map_err(|e| stalled(&chain, &x0[..m], &seed, self.seed.is_none(), e))?;
                (found.q[..n].to_vec(), StartSource::Seed, Some(seed.clone()))
            }
        };
        let limits = robot
            .limits()
            .iter()
            .map(|l| l.map(|l| (l.lower, l.upper)))
            .collect();
        let velocity_limits = robot
            .limits()
            .iter()
            .map(|l| l.map(|l| l.velocity).filter(|v| *v > 0.0 && v.is_finite()))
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
                limits_mode: self.limits_mode(),
                limit_margin: self.limit_margin_of()?,
                velocity_limits,
                accel_limits: self.accel_limits_of(n)?,
                outside_limits,
                warnings: robot.warnings().to_vec(),
                joint_names: robot.joint_names().to_vec(),
                base_frame: robot.base().to_string(),
            },
        ))
    }

    /// Which key names the robot's path.
    fn path_key(&self) -> &'static str {
        if self.circle3.is_some() {
            "circle3"
        } else if self.ellipse3.is_some() {
            "ellipse3"
        } else {
            "waypoints"
        }
    }

    /// Refuses a path with a point farther from the first moving joint than
    /// the chain can ever reach ([`Robot::reach_ball`]), sampled at
    /// [`REACH_SAMPLES`] times over the period.
    fn check_reach(&self, robot: &Robot, path: &Path) -> Result<(), Error> {
        let (centre, reach) = robot.reach_ball();
        let mut far = (0.0, [0.0; 3]);
        for t in linspace(0.0, path.period(), REACH_SAMPLES) {
            let (x, _, _) = path.eval(t);
            let p = [x[0], x[1], x[2]];
            let d = length(&vec3::sub(&p, &centre));
            if d > far.0 {
                far = (d, p);
            }
        }
        let (d, p) = far;
        if d <= reach {
            return Ok(());
        }
        Err(Error::BadInput {
            what: self.path_key(),
            message: format!(
                "its farthest point {} is {} m from joint '{}' at {}, beyond the {} m the arm can ever reach from there (to tip '{}'): move the path within {} m of {}",
                millimetres(&p),
                mm(d),
                robot.joint_names()[0],
                millimetres(&centre),
                mm(reach),
                robot.tip(),
                mm(reach),
                millimetres(&centre),
            ),
        })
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
            .tol(self.tolerance());
        if let Some(m) = self.max_steps {
            b = b.max_steps(m);
        }
        Ok(b.build()?)
    }
}

/// A seek that stalled, said as far from the path's start as the closest
/// posture reached (position in m, and orientation in rad for a pose task).
fn stalled(
    chain: &SpatialChain,
    x0: &[f64],
    seed: &[f64],
    neutral: bool,
    e: KinematicsError,
) -> Error {
    let KinematicsError::SeekStalled { q, .. } = e else {
        return e.into();
    };
    let r = Chain::residual(chain, x0, &q[..chain.dof()]);
    let position = length(&[r[0], r[1], r[2]]);
    let orientation = match chain.task_space() {
        TaskSpace::Pose => format!(
            " and {} rad from the held orientation",
            distance(length(&[r[3], r[4], r[5]]))
        ),
        TaskSpace::Axis(_) => format!(
            " and {} rad from the held tool axis",
            distance(r[3].hypot(r[4]))
        ),
        TaskSpace::Position => String::new(),
    };
    Error::BadInput {
        what: "seed",
        message: format!(
            "from the seed {}{} no posture puts the tip on the path's start {}: the closest reached is {} m from it{orientation}; give another seed (--seed), or move the path within reach",
            human_vec(seed),
            if neutral {
                " (the URDF's neutral posture)"
            } else {
                ""
            },
            human_vec(&x0[..3]),
            distance(position),
        ),
    }
}

fn length(v: &[f64; 3]) -> f64 {
    vec3::dot(v, v).sqrt()
}

/// A point in metres to the millimetre: (3.05, 0, 0.45).
fn millimetres(p: &[f64; 3]) -> String {
    let parts: Vec<String> = p.iter().map(|&v| mm(v)).collect();
    format!("({})", parts.join(", "))
}

/// A length in metres to the millimetre (3.05, 0), huge ones as 1e300.
fn mm(v: f64) -> String {
    if !(v.abs() < 1e6) {
        return cyclik_periodic::human(v);
    }
    let s = format!("{v:.3}");
    match s.trim_end_matches('0').trim_end_matches('.') {
        "-0" => "0".to_string(),
        t => t.to_string(),
    }
}

/// A distance to 3 decimals, one under 0.001 (but not 0) to 8 digits.
fn distance(v: f64) -> String {
    if v != 0.0 && v.abs() < 1e-3 {
        cyclik_periodic::human(v)
    } else {
        mm(v)
    }
}

#[cfg(test)]
mod tests {
    use crate::{Error, ProblemSpec, UrdfError, UrdfErrorKind};

    #[test]
    fn a_urdf_error_stays_typed_through_the_facade() {
        let panda = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/robots/panda.urdf");
        let spec = ProblemSpec {
            robot: Some(panda.into()),
            tip: Some("nowhere".into()),
            circle3: Some(vec![0.4, 0.0, 0.45, 0.05]),
            ..ProblemSpec::default()
        };
        match spec.build_any() {
            Err(Error::Urdf(UrdfError {
                kind: UrdfErrorKind::UnknownLink { .. },
                path,
            })) => assert!(path.ends_with("panda.urdf"), "{path}"),
            other => panic!("{other:?}"),
        }
        let missing = ProblemSpec {
            robot: Some("/nonexistent/arm.urdf".into()),
            ..spec
        };
        assert!(matches!(
            missing.build_any(),
            Err(Error::Urdf(UrdfError {
                kind: UrdfErrorKind::Io { .. },
                ..
            }))
        ));
    }
}
