//! The one description of a problem ([`ProblemSpec`]): its fields, their
//! defaults and the builder methods; planar.rs and robot.rs build from it.

use crate::{Error, Period, Waypoints};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Which cost the problem minimises.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum CostKind {
    /// ½‖q̇‖²: the joint-velocity norm
    Velocity,
    /// ½q̇ᵀM(q)q̇: point masses at the link ends, or a robot's URDF inertials
    Kinetic,
}

/// Where the start posture of a problem came from, or is to come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum StartSource {
    /// q0 as given (or, for the paper's arm and path, its posture A by default)
    Given,
    /// found on x(t0) from the seed by damped least squares
    Seed,
    /// the start of the least-cost fully periodic optimum on x(t0)'s
    /// self-motion loop (redundancy 1)
    Best,
}

impl StartSource {
    /// "given", "seed" or "best".
    pub fn name(self) -> &'static str {
        match self {
            StartSource::Given => "given",
            StartSource::Seed => "seed",
            StartSource::Best => "best",
        }
    }
}

/// `weights` weigh the velocity cost only.
pub(crate) fn weights_with_kinetic() -> Error {
    Error::BadInput {
        what: "weights",
        message: "weigh the velocity cost; the kinetic cost weighs the joints by the arm's masses: drop weights, or give cost velocity".into(),
    }
}

/// The paper's posture A: the default start of the paper's arm on its path.
pub const POSTURE_A: [f64; 3] = [0.7854, -0.8488, -1.3143];
pub(crate) const PAPER_LINKS: [f64; 3] = [3.0, 2.5, 2.0];

/// The default integrator tolerance (rtol = atol).
pub(crate) const DEFAULT_TOL: f64 = 1e-10;

/// The one description of a problem: a TOML problem file's keys, a batch
/// line's keys, the command line's problem flags (`--key`, `_` spelled
/// `-`; clap derives them from this struct) and the Python package's
/// keyword arguments are its fields (the flags with the feature `clap`).
/// Every field is optional; what is not
/// given takes its default when the problem is built (the paper's Task 1
/// from posture A). [`ProblemSpec::build_any`] checks it, once.
///
/// Adding an option is its field here (its doc line is its help on the
/// command line and its documentation here), its check where the problem
/// is built, and its keyword in the Python stub (`_cyclik.pyi`; a tidy
/// test compares the two).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
#[serde(deny_unknown_fields, default)]
pub struct ProblemSpec {
    /// link lengths of a planar arm [default: 3,2.5,2]
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "L1,L2,..."
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub links: Option<Vec<f64>>,
    /// point masses at the link ends of a planar arm (kinetic cost) [default: 1 each]
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "M1,M2,..."
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub masses: Option<Vec<f64>>,
    /// the task circle: x(t) = (CX − R cos 2πt/T, CY − R sin 2πt/T) [default: 6,0,1]
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "CX,CY,R"
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub circle: Option<Vec<f64>>,
    /// an ellipse instead: x(t) = (CX − A cos 2πt/T, CY − B sin 2πt/T)
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "CX,CY,A,B"
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ellipse: Option<Vec<f64>>,
    /// a closed periodic cubic spline through the waypoints of a CSV file instead: x,y columns for a planar arm, x,y,z (metres) or x,y,z,rx,ry,rz (an orientation to follow, rotation vectors in radians) for a robot; relative to a problem file's folder when a problem file names it (a problem file and Python may give the rows themselves)
    #[cfg_attr(feature = "clap", arg(long, value_name = "FILE.csv"))]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub waypoints: Option<Waypoints>,
    /// start posture in rad, projected onto the path [default: the paper's posture A for its arm on a path through A's tip, else found from the seed]
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "Q1,Q2,..."
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub q0: Option<Vec<f64>>,
    /// where the search for a start posture on x(t0) begins when q0 is not given, in rad [default: 0,...,0; a robot's neutral posture]
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "Q1,Q2,..."
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<Vec<f64>>,
    /// how the start posture is chosen: given (q0), seed (found from the seed), best (least-cost periodic start on x(t0)'s self-motion loop, redundancy 1) [default: given if q0, else seed]
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub start: Option<StartSource>,
    /// the cost [default: velocity]
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cost: Option<CostKind>,
    /// integrator tolerance, rtol = atol [default: 1e-10]
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tol: Option<f64>,
    /// period T in seconds, or auto: the least period at which the motion of a first solve at T = 1 meets the joints' velocity limits (the URDF's) and accel_limits, solved again there (solve and periodic) [default: 1]
    #[cfg_attr(
        feature = "clap",
        arg(long, allow_hyphen_values = true, value_name = "SECONDS|auto")
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub period: Option<Period>,
    /// most integrator steps per shot [default: 100000]
    #[cfg_attr(feature = "clap", arg(long))]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_steps: Option<usize>,
    /// a URDF file: the arm is its serial chain from base to tip (instead of links); relative to a problem file's folder when a problem file names it
    #[cfg_attr(feature = "clap", arg(long, value_name = "FILE.urdf"))]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub robot: Option<PathBuf>,
    /// the chain's base link [default: the URDF's root link]
    #[cfg_attr(feature = "clap", arg(long, value_name = "LINK"))]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub base: Option<String>,
    /// the chain's tip link [default: the only leaf reached through moving joints]
    #[cfg_attr(feature = "clap", arg(long, value_name = "LINK"))]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tip: Option<String>,
    /// pose (position and held orientation, m = 6), position (m = 3) or axis (position and the held direction of the tool axis, its roll free, m = 5) [default: pose]
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub task_space: Option<TaskSpaceKind>,
    /// a circle in space: p(t) = c − R cos(2πt/T) u − R sin(2πt/T) v in the plane of the normal n (metres), u = (z × n)/|z × n| (x when n is along z), v = n × u; with start_at_tool only R, the circle starting at the tool point
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "CX,CY,CZ,R"
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub circle3: Option<Vec<f64>>,
    /// the normal of the circle3's or ellipse3's plane [default: 0,0,1]
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "NX,NY,NZ"
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub normal: Option<Vec<f64>>,
    /// an ellipse in space instead: p(t) = c − A cos(2πt/T) u − B sin(2πt/T) v in the plane of the normal, u and v as for circle3 (metres); with start_at_tool only A,B
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "CX,CY,CZ,A,B"
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ellipse3: Option<Vec<f64>>,
    /// joint weights of the velocity cost, which becomes ½q̇ᵀWq̇ with W = diag(W1,...,Wn), each finite and positive [default: 1 each]
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "W1,W2,..."
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub weights: Option<Vec<f64>>,
    /// the tool frame in the tip link's frame: its origin (metres) and rotation vector (radians); the task point, the held orientation, the Jacobian and every output are the tool frame's [default: the tip link's frame]
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "X,Y,Z,RX,RY,RZ"
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tcp: Option<Vec<f64>>,
    /// the tool axis of the axis task, in the tool frame (normalised); it is held where it points at the start posture [default: 0,0,1]
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "AX,AY,AZ"
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tool_axis: Option<Vec<f64>>,
    /// place the path at the tool point of the start posture (q0, or else the seed): circle3 R and ellipse3 A,B start there (c = p + R u), waypoints are shifted so that the first is there
    #[cfg_attr(feature = "clap", arg(long))]
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub start_at_tool: bool,
    /// acceleration limits of the joints in rad/s² (m/s² for a prismatic joint), which with the URDF's velocity limits give min_period, the least period that meets them
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "A1,A2,..."
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub accel_limits: Option<Vec<f64>>,
    /// run from a start posture outside the URDF's joint limits (a warning) instead of refusing it
    #[cfg_attr(feature = "clap", arg(long))]
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub allow_outside_limits: bool,
    /// what the joint limits do to the result: respect (the least-cost closed motion inside them), report (the unconstrained one, with a warning when it leaves them) or ignore [default: respect where the arm has limits]
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limits: Option<LimitsMode>,
    /// lower joint limits of a planar arm in rad (with upper)
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "L1,L2,..."
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lower: Option<Vec<f64>>,
    /// upper joint limits of a planar arm in rad (with lower)
    #[cfg_attr(
        feature = "clap",
        arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "U1,U2,..."
        )
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub upper: Option<Vec<f64>>,
    /// how far inside its limits each joint must stay under limits respect, in rad [default: 0]
    #[cfg_attr(
        feature = "clap",
        arg(long, allow_hyphen_values = true, value_name = "RAD")
    )]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limit_margin: Option<f64>,
}

/// What the joint limits do to a result ([`ProblemSpec::limits`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum LimitsMode {
    /// the least-cost closed motion that stays inside the limits
    #[default]
    Respect,
    /// the unconstrained motion, with a one-line warning when it leaves them
    Report,
    /// the unconstrained motion, unchecked
    Ignore,
}

impl LimitsMode {
    /// "respect", "report" or "ignore".
    pub fn name(self) -> &'static str {
        match self {
            LimitsMode::Respect => "respect",
            LimitsMode::Report => "report",
            LimitsMode::Ignore => "ignore",
        }
    }
}

/// The task space of a spatial arm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum TaskSpaceKind {
    /// position and orientation (m = 6): the orientation is held
    Pose,
    /// position only (m = 3)
    Position,
    /// position and the direction of the tool axis (m = 5): the axis is
    /// held, the roll about it free
    Axis,
}

impl ProblemSpec {
    /// The link lengths of a planar arm: `links`, or the paper's.
    pub(crate) fn lengths(&self) -> &[f64] {
        self.links.as_deref().unwrap_or(&PAPER_LINKS)
    }

    /// The cost: `cost`, or the joint-velocity norm.
    pub(crate) fn cost_kind(&self) -> CostKind {
        self.cost.unwrap_or(CostKind::Velocity)
    }

    /// The integrator tolerance: `tol`, or [`DEFAULT_TOL`].
    pub(crate) fn tolerance(&self) -> f64 {
        self.tol.unwrap_or(DEFAULT_TOL)
    }

    /// The period: `period`, or 1.
    pub(crate) fn period_s(&self) -> f64 {
        self.period.map_or(1.0, Period::seconds)
    }

    /// The spec with the defaults of what it leaves out written in (the
    /// links of a planar arm, the cost, the tolerance and the period): the
    /// same problem, said in full.
    pub fn resolved(&self) -> ProblemSpec {
        ProblemSpec {
            links: match self.robot {
                None => Some(self.lengths().to_vec()),
                Some(_) => self.links.clone(),
            },
            cost: Some(self.cost_kind()),
            tol: Some(self.tolerance()),
            period: Some(self.period.unwrap_or(Period::Seconds(1.0))),
            ..self.clone()
        }
    }
}

/// The builder: start from [`ProblemSpec::default`] (the paper's Task 1 from
/// posture A) and change what differs, then [`ProblemSpec::build`].
///
/// ```
/// use cyclik::{CostKind, ProblemSpec};
/// let p = ProblemSpec::default()
///     .links(&[3.0, 2.5, 2.0])
///     .masses(&[1.0, 2.0, 1.0])
///     .cost(CostKind::Kinetic)
///     .q0(&[-0.47124, 1.7875, -1.8734])
///     .tol(1e-9)
///     .build()
///     .unwrap();
/// assert_eq!(p.cost().name(), "kinetic");
/// ```
impl ProblemSpec {
    /// Link lengths.
    pub fn links(mut self, l: &[f64]) -> Self {
        self.links = Some(l.to_vec());
        self
    }
    /// Point masses at the link ends.
    pub fn masses(mut self, m: &[f64]) -> Self {
        self.masses = Some(m.to_vec());
        self
    }
    /// The task circle (CX, CY, R).
    pub fn circle(mut self, cx: f64, cy: f64, r: f64) -> Self {
        (self.circle, self.ellipse, self.waypoints) = (Some(vec![cx, cy, r]), None, None);
        self
    }
    /// An ellipse task (CX, CY, A, B).
    pub fn ellipse(mut self, cx: f64, cy: f64, a: f64, b: f64) -> Self {
        (self.circle, self.ellipse, self.waypoints) = (None, Some(vec![cx, cy, a, b]), None);
        self
    }
    /// A waypoint-spline task from a CSV file.
    pub fn waypoints(mut self, file: impl Into<PathBuf>) -> Self {
        (self.circle, self.ellipse, self.waypoints) =
            (None, None, Some(Waypoints::File(file.into())));
        self
    }
    /// The start posture.
    pub fn q0(mut self, q: &[f64]) -> Self {
        self.q0 = Some(q.to_vec());
        self
    }
    /// The seed of the search for a start posture (when q0 is not given).
    pub fn seed(mut self, q: &[f64]) -> Self {
        self.seed = Some(q.to_vec());
        self
    }
    /// How the start posture is chosen.
    pub fn start(mut self, s: StartSource) -> Self {
        self.start = Some(s);
        self
    }
    /// The cost.
    pub fn cost(mut self, c: CostKind) -> Self {
        self.cost = Some(c);
        self
    }
    /// The integrator tolerance.
    pub fn tol(mut self, tol: f64) -> Self {
        self.tol = Some(tol);
        self
    }
    /// The period in seconds.
    pub fn period(mut self, t: f64) -> Self {
        self.period = Some(Period::Seconds(t));
        self
    }
    /// The step budget of one shot.
    pub fn max_steps(mut self, m: usize) -> Self {
        self.max_steps = Some(m);
        self
    }
    /// Whether a robot may start outside its joint limits.
    pub fn allow_outside_limits(mut self, allow: bool) -> Self {
        self.allow_outside_limits = allow;
        self
    }
}

/// A problem built with `period = "auto"` left unresolved: only `solve` and
/// `periodic` of the command line resolve it (a first solve at T = 1, then
/// its least period).
pub(crate) fn auto_period_unresolved() -> Error {
    Error::BadInput {
        what: "period",
        message: "is auto, which the command line's solve and periodic resolve (a first solve at T = 1, then again at its min_period); give the period in seconds here, e.g. a solution's min_period".into(),
    }
}
