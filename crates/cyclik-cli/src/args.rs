//! The command line's arguments (clap): the problem options every command
//! shares, and each command's own.

use clap::{Args, Parser, Subcommand};
use cyclik::{CostKind, Error, ProblemSpec, StartSource};
use std::path::PathBuf;

/// A positive whole number, or a one-line reason.
fn positive_count(s: &str) -> Result<usize, String> {
    match s.parse::<i64>() {
        Ok(v) if v >= 1 => Ok(v as usize),
        Ok(v) => Err(format!(
            "{v} is not positive: give a whole number of at least 1"
        )),
        Err(_) => Err(format!("'{s}' is not a whole number")),
    }
}

#[derive(Parser)]
#[command(
    name = "cyclik",
    version,
    about = "Globally optimal cyclic motion of a redundant arm"
)]
pub(crate) struct Cli {
    #[command(subcommand)]
    pub(crate) cmd: Cmd,
}

#[derive(Subcommand)]
pub(crate) enum Cmd {
    /// Find the periodic extremal from μ0 (the paper's search, or Newton).
    Solve(SolveArgs),
    /// Sample H(μ) and r(μ) over a range (redundancy 1) and write CSV.
    Sweep(SweepArgs),
    /// Find every periodic extremal in [−w, w] (redundancy 1) and label the global one.
    Extremals(ExtremalsArgs),
    /// Find the fully periodic optimum: start posture free on its self-motion set.
    Periodic(PeriodicArgs),
    /// Run the local pseudo-inverse method q̇ = J⁺ẋ for K cycles and report the drift.
    Drift(DriftArgs),
    /// Run one problem per JSON line (stdin, or --in) and write one result per line.
    Batch(BatchArgs),
    /// Write the paper's figures and table.
    Reproduce(ReproduceArgs),
    /// Write an animated SVG of the solution (optionally beside the local method); a robot in three orthographic views.
    Animate(AnimateArgs),
    /// Print the arm's kinematics and dynamics at one state (J, J̇q̇, M, Cq̇, gravity).
    Inspect(InspectArgs),
}

#[derive(Args)]
pub(crate) struct ExtremalsArgs {
    #[command(flatten)]
    pub(crate) problem: ProblemArgs,
    /// samples of H over [−w, w]
    #[arg(long, default_value_t = 401)]
    pub(crate) samples: usize,
    /// lower end of the μ range [default: −w]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) mu_min: Option<f64>,
    /// upper end of the μ range [default: +w]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) mu_max: Option<f64>,
    /// an extremal is a zero with H at most this [default: 1e6·tol²]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) h_tol: Option<f64>,
    /// print one JSON object
    #[arg(long)]
    pub(crate) json: bool,
}

#[derive(Args)]
pub(crate) struct PeriodicArgs {
    #[command(flatten)]
    pub(crate) problem: ProblemArgs,
    /// initial μ in rad/s (n − m values) [default: 0,...]
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "V,..."
    )]
    pub(crate) mu0: Option<Vec<f64>>,
    /// search the whole self-motion manifold of x(t0) and return the least cost
    #[arg(long)]
    pub(crate) global: bool,
    /// stop when ½‖G‖² is at most this [default: 50·tol²]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) g_tol: Option<f64>,
    /// most shots of the search
    #[arg(long, default_value_t = 400)]
    pub(crate) max_shots: usize,
    /// write one period sampled uniformly as CSV here (t, q, qd, qdd, x), or `-` for rows in the JSON
    #[arg(long, value_name = "FILE.csv")]
    pub(crate) trajectory: Option<PathBuf>,
    /// samples per unit time of --trajectory, in Hz [default: 100 samples a period]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) rate: Option<f64>,
    /// print one JSON object
    #[arg(long)]
    pub(crate) json: bool,
}

#[derive(Args)]
pub(crate) struct DriftArgs {
    #[command(flatten)]
    pub(crate) problem: ProblemArgs,
    /// cycles to run (a positive whole number)
    #[arg(long, default_value_t = 10, allow_hyphen_values = true, value_parser = positive_count)]
    pub(crate) cycles: usize,
    /// print one JSON object
    #[arg(long)]
    pub(crate) json: bool,
}

/// The problem options shared by every command (README, "The command line").
#[derive(Args, Clone, Debug)]
pub(crate) struct ProblemArgs {
    /// TOML file with the same keys as these options (flags override it)
    #[arg(long, value_name = "FILE.toml")]
    pub(crate) problem: Option<PathBuf>,
    /// link lengths [default: 3,2.5,2]
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "L1,L2,..."
    )]
    pub(crate) links: Option<Vec<f64>>,
    /// point masses at the link ends (kinetic cost) [default: 1 each]
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "M1,M2,..."
    )]
    pub(crate) masses: Option<Vec<f64>>,
    /// the task circle: x(t) = (CX − R cos 2πt/T, CY − R sin 2πt/T) [default: 6,0,1]
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "CX,CY,R"
    )]
    pub(crate) circle: Option<Vec<f64>>,
    /// an ellipse instead: x(t) = (CX − A cos 2πt/T, CY − B sin 2πt/T)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "CX,CY,A,B"
    )]
    pub(crate) ellipse: Option<Vec<f64>>,
    /// a closed periodic cubic spline through the waypoints of a CSV file instead: x,y columns for a planar arm, x,y,z (metres) for --robot
    #[arg(long, value_name = "FILE.csv")]
    pub(crate) waypoints: Option<PathBuf>,
    /// start posture in rad, projected onto the path [default: the paper's posture A for its arm on a path through A's tip, else found from --seed]
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "Q1,Q2,..."
    )]
    pub(crate) q0: Option<Vec<f64>>,
    /// where the search for a start posture on x(t0) begins when --q0 is not given, in rad [default: 0,...,0]
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "Q1,Q2,..."
    )]
    pub(crate) seed: Option<Vec<f64>>,
    /// how the start posture is chosen: given (--q0), seed (found from --seed), best (least-cost periodic start on x(t0)'s self-motion loop, redundancy 1) [default: given if --q0, else seed]
    #[arg(long, value_enum)]
    pub(crate) start: Option<StartArg>,
    /// the cost [default: velocity]
    #[arg(long, value_enum)]
    pub(crate) cost: Option<CostArg>,
    /// integrator tolerance [default: 1e-10]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) tol: Option<f64>,
    /// period T [default: 1]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) period: Option<f64>,
    /// most integrator steps per shot [default: 100000]
    #[arg(long)]
    pub(crate) max_steps: Option<usize>,
    /// a URDF file: the arm is its serial chain from --base to --tip (instead of --links)
    #[arg(long, value_name = "FILE.urdf")]
    pub(crate) robot: Option<PathBuf>,
    /// the chain's base link [default: the URDF's root link]
    #[arg(long, value_name = "LINK")]
    pub(crate) base: Option<String>,
    /// the chain's tip link [default: the only leaf reached through moving joints]
    #[arg(long, value_name = "LINK")]
    pub(crate) tip: Option<String>,
    /// pose (position and held orientation, m = 6) or position (m = 3) [default: pose]
    #[arg(long, value_enum)]
    pub(crate) task_space: Option<TaskSpaceArg>,
    /// a circle in space: p(t) = c − R cos(2πt/T) u − R sin(2πt/T) v in the plane of --normal (metres)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "CX,CY,CZ,R"
    )]
    pub(crate) circle3: Option<Vec<f64>>,
    /// the normal of the --circle3 or --ellipse3 plane [default: 0,0,1]
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "NX,NY,NZ"
    )]
    pub(crate) normal: Option<Vec<f64>>,
    /// an ellipse in space instead: p(t) = c − A cos(2πt/T) u − B sin(2πt/T) v in the plane of --normal (metres)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "CX,CY,CZ,A,B"
    )]
    pub(crate) ellipse3: Option<Vec<f64>>,
    /// run from a start posture outside the URDF's joint limits (a warning on stderr) instead of refusing it
    #[arg(long)]
    pub(crate) allow_outside_limits: bool,
}

/// The task space of a spatial arm, as the command line names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum TaskSpaceArg {
    /// position and orientation (m = 6): the orientation is held
    Pose,
    /// position only (m = 3)
    Position,
}

impl ProblemArgs {
    pub(crate) fn spec(&self) -> Result<ProblemSpec, Error> {
        let mut s = match &self.problem {
            Some(p) => ProblemSpec::from_file(p)?,
            None => ProblemSpec::default(),
        };
        if self.links.is_some() && (self.robot.is_some() || s.robot.is_some()) {
            return Err(Error::BadInput {
                what: "links",
                message: "--links is given with a robot (--robot), whose links come from its URDF: drop --links".into(),
            });
        }
        if let Some(v) = &self.links {
            s.links = v.clone();
            // a file's posture does not fit another number of links: find one
            if self.q0.is_none() && s.q0.as_ref().is_some_and(|q| q.len() != v.len()) {
                s.q0 = None;
            }
        }
        if let Some(v) = &self.masses {
            s.masses = Some(v.clone());
        }
        // a task given by flag replaces the file's task
        if self.circle.is_some()
            || self.ellipse.is_some()
            || self.waypoints.is_some()
            || self.circle3.is_some()
            || self.ellipse3.is_some()
        {
            s.circle = self.circle.clone();
            s.ellipse = self.ellipse.clone();
            s.waypoints = self.waypoints.clone();
            s.circle3 = self.circle3.clone();
            s.ellipse3 = self.ellipse3.clone();
        }
        if let Some(v) = &self.q0 {
            s.q0 = Some(v.clone());
        }
        if let Some(v) = &self.seed {
            s.seed = Some(v.clone());
            if self.q0.is_none() {
                s.q0 = None;
            }
        }
        if let Some(v) = self.start {
            s.start = Some(match v {
                StartArg::Given => StartSource::Given,
                StartArg::Seed => StartSource::Seed,
                StartArg::Best => StartSource::Best,
            });
        }
        if let Some(v) = self.cost {
            s.cost = match v {
                CostArg::Velocity => CostKind::Velocity,
                CostArg::Kinetic => CostKind::Kinetic,
            };
        }
        if let Some(v) = self.tol {
            s.tol = v;
        }
        if let Some(v) = self.period {
            s.period = v;
        }
        if let Some(v) = &self.robot {
            s.robot = Some(v.clone());
        }
        if self.base.is_some() {
            s.base = self.base.clone();
        }
        if self.tip.is_some() {
            s.tip = self.tip.clone();
        }
        if let Some(v) = self.task_space {
            s.task_space = Some(match v {
                TaskSpaceArg::Pose => cyclik::TaskSpaceKind::Pose,
                TaskSpaceArg::Position => cyclik::TaskSpaceKind::Position,
            });
        }
        if self.allow_outside_limits {
            s.allow_outside_limits = true;
        }
        if self.normal.is_some() {
            s.normal = self.normal.clone();
        }
        if let Some(v) = self.max_steps {
            s.max_steps = Some(v);
        }
        Ok(s)
    }
}

/// The cost, as the command line names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum CostArg {
    /// ½‖q̇‖²: the joint-velocity norm
    Velocity,
    /// ½q̇ᵀM(q)q̇ with point masses at the link ends
    Kinetic,
}

/// How the start posture is chosen, as the command line names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum StartArg {
    /// --q0 as given
    Given,
    /// found on x(t0) from --seed
    Seed,
    /// the start of the least-cost fully periodic optimum (redundancy 1)
    Best,
}

/// The search method, as the command line names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum MethodArg {
    Gradient,
    Newton,
}

#[derive(Args)]
pub(crate) struct SolveArgs {
    #[command(flatten)]
    pub(crate) problem: ProblemArgs,
    /// initial μ in rad/s (n − m values) [default: 0,...]
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "V,..."
    )]
    pub(crate) mu0: Option<Vec<f64>>,
    /// the paper's step σ in (0, 1)
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    pub(crate) sigma: f64,
    /// search method [default: the paper's gradient search, closed by Newton to ‖q(T) − q(0)‖ ≤ 10·tol]
    #[arg(long, value_enum)]
    pub(crate) method: Option<MethodArg>,
    /// stop when H = ½‖e‖² is at most this [default: 1e6·tol² for the gradient search, closed (and Newton's) to 50·tol²]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) h_tol: Option<f64>,
    /// most iterations of the search
    #[arg(long, default_value_t = 200)]
    pub(crate) max_iterations: usize,
    /// most shots of the search
    #[arg(long, default_value_t = 2000)]
    pub(crate) max_shots: usize,
    /// keep the gradient search's result when it stops short, without finishing by Newton
    #[arg(long)]
    pub(crate) no_fallback: bool,
    /// write one period sampled uniformly as CSV here (t, q, qd, qdd, x), or `-` for rows in the JSON
    #[arg(long, value_name = "FILE.csv")]
    pub(crate) trajectory: Option<PathBuf>,
    /// samples per unit time of --trajectory, in Hz [default: 100 samples a period]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) rate: Option<f64>,
    /// print one JSON object
    #[arg(long)]
    pub(crate) json: bool,
}

#[derive(Args)]
pub(crate) struct SweepArgs {
    #[command(flatten)]
    pub(crate) problem: ProblemArgs,
    /// lower end of the μ range [default: −w, the manipulability at the start]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) mu_min: Option<f64>,
    /// upper end of the μ range [default: +w]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) mu_max: Option<f64>,
    /// number of samples
    #[arg(long, default_value_t = 2001)]
    pub(crate) samples: usize,
    /// write the CSV here (atomically; `-` is standard output) [default: standard output]
    #[arg(long, value_name = "FILE.csv")]
    pub(crate) out: Option<PathBuf>,
    /// print one JSON object instead of CSV
    #[arg(long)]
    pub(crate) json: bool,
}

#[derive(Args)]
pub(crate) struct BatchArgs {
    /// read the problems (JSON lines) from this file [default: standard input]
    #[arg(long = "in", value_name = "FILE.jsonl")]
    pub(crate) input: Option<PathBuf>,
    /// write the results (JSON lines) here, atomically [default: standard output]
    #[arg(long, value_name = "FILE.jsonl")]
    pub(crate) out: Option<PathBuf>,
    /// the number of the first input line, for a part of a split study
    #[arg(long, default_value_t = 1, value_parser = positive_count)]
    pub(crate) first_line: usize,
}

#[derive(Args)]
pub(crate) struct ReproduceArgs {
    /// output folder
    #[arg(long, default_value = "cyclik-reproduce")]
    pub(crate) out: PathBuf,
}

/// What `animate --compare` plays beside the solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum CompareWith {
    /// resolved-rate control q̇ = J⁺ẋ
    Local,
}

/// `cyclik animate`.
#[derive(Args)]
pub(crate) struct AnimateArgs {
    #[command(flatten)]
    pub(crate) problem: ProblemArgs,
    /// initial μ of the gradient search (n − m values)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "V,..."
    )]
    pub(crate) mu0: Option<Vec<f64>>,
    /// the SVG file to write (atomically)
    #[arg(long, value_name = "FILE.svg", default_value = "cyclik-motion.svg")]
    pub(crate) out: PathBuf,
    /// cycles to play [default: 1, or 10 with --compare]
    #[arg(long, allow_hyphen_values = true, value_parser = positive_count)]
    pub(crate) cycles: Option<usize>,
    /// play another method beside the solution (for a robot: overlaid in each view)
    #[arg(long, value_enum)]
    pub(crate) compare: Option<CompareWith>,
}

/// `cyclik inspect`: the kinematics and dynamics at one state.
#[derive(Args)]
pub(crate) struct InspectArgs {
    #[command(flatten)]
    pub(crate) problem: ProblemArgs,
    /// the joint positions, rad (m for prismatic joints)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "Q1,Q2,..."
    )]
    pub(crate) q: Vec<f64>,
    /// the joint velocities, rad/s [default: 0,...,0]
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "V1,V2,..."
    )]
    pub(crate) qd: Option<Vec<f64>>,
    /// print one JSON object (the human output is the same object, indented)
    #[arg(long)]
    pub(crate) json: bool,
}
