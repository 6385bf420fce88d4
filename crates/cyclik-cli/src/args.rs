//! The command line's arguments (clap): the problem options every command
//! shares, and each command's own.

use clap::{Args, Parser, Subcommand};
use cyclik::{Error, ProblemSpec};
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
    /// Find every periodic extremal in a μ range (a vector μ: the zeros Newton reaches from seeds) and label the global one.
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
    /// samples of H over the μ range (for a vector μ, Halton points of the
    /// cube [mu-min, mu-max]^k)
    #[arg(long, default_value_t = 401)]
    pub(crate) samples: usize,
    /// for a vector μ (redundancy above 1): the most Newton starts, the
    /// μ = 0, the cube's centre and the lowest samples of H spread apart
    #[arg(long, default_value_t = 16)]
    pub(crate) seeds: usize,
    /// lower end of the μ range, in every coordinate [default: −w, or for a robot with velocity limits the μ within them]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) mu_min: Option<f64>,
    /// upper end of the μ range [default: +w, or from the velocity limits]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) mu_max: Option<f64>,
    /// an extremal is a zero with H at most this [default: 1e6·tol²]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) h_tol: Option<f64>,
    /// print one JSON object
    #[arg(long)]
    pub(crate) json: bool,
}

#[derive(Args, Clone)]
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
    /// write one period sampled uniformly here: CSV (t, q, qd, qdd, x), a ROS 2 JointTrajectory for .yaml or .json, or `-` for rows in the JSON
    #[arg(long, value_name = "FILE.csv|FILE.yaml|FILE.json|-")]
    pub(crate) trajectory: Option<PathBuf>,
    /// samples per unit time of --trajectory, in Hz [default: 100 samples a period]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) rate: Option<f64>,
    /// cycles of a ROS 2 trajectory (--trajectory FILE.yaml), repeated end to end [default: 1]
    #[arg(long, allow_hyphen_values = true, value_parser = positive_count)]
    pub(crate) trajectory_cycles: Option<usize>,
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

/// The problem options shared by every command: a problem file and the
/// flags of [`ProblemSpec`], the one description of a problem (its fields,
/// `--key` for `key`), laid over the file.
#[derive(Args, Clone, Debug)]
pub(crate) struct ProblemArgs {
    /// TOML file with the same keys as these options (flags override it)
    #[arg(long, value_name = "FILE.toml")]
    pub(crate) problem: Option<PathBuf>,
    #[command(flatten)]
    pub(crate) flags: ProblemSpec,
}

impl ProblemArgs {
    /// The problem file's description with the flags laid over it
    /// ([`ProblemSpec::overlay`]).
    pub(crate) fn spec(&self) -> Result<ProblemSpec, Error> {
        match &self.problem {
            Some(p) => ProblemSpec::from_file(p)?.overlay(&self.flags),
            None => Ok(self.flags.clone()),
        }
    }

    /// Whether the problem's period is `auto`.
    pub(crate) fn auto_period(&self) -> Result<bool, Error> {
        Ok(self.spec()?.period == Some(cyclik::sampling::Period::Auto))
    }

    /// The same problem at period `t` seconds (the flag over the file's).
    pub(crate) fn at_period(&self, t: f64) -> Self {
        let mut a = self.clone();
        a.flags.period = Some(cyclik::sampling::Period::Seconds(t));
        a
    }
}

/// The search method, as the command line names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum MethodArg {
    Gradient,
    Newton,
}

#[derive(Args, Clone)]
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
    /// write one period sampled uniformly here: CSV (t, q, qd, qdd, x), a ROS 2 JointTrajectory for .yaml or .json, or `-` for rows in the JSON
    #[arg(long, value_name = "FILE.csv|FILE.yaml|FILE.json|-")]
    pub(crate) trajectory: Option<PathBuf>,
    /// samples per unit time of --trajectory, in Hz [default: 100 samples a period]
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) rate: Option<f64>,
    /// cycles of a ROS 2 trajectory (--trajectory FILE.yaml), repeated end to end [default: 1]
    #[arg(long, allow_hyphen_values = true, value_parser = positive_count)]
    pub(crate) trajectory_cycles: Option<usize>,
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

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;
    use cyclik::{CostKind, StartSource, TaskSpaceKind};

    /// A description that gives every key: a struct literal without
    /// `..Default::default()`, so a new field fails to compile here until it
    /// is given, and so is tested.
    fn every_key() -> ProblemSpec {
        ProblemSpec {
            links: Some(vec![1.5, -2.0]),
            masses: Some(vec![1.0, 3.0]),
            circle: Some(vec![1.0, 2.0, 0.5]),
            ellipse: Some(vec![1.0, 2.0, 0.5, 0.25]),
            waypoints: Some("w.csv".into()),
            q0: Some(vec![0.1, -0.2]),
            seed: Some(vec![-0.3, 0.4]),
            start: Some(StartSource::Best),
            cost: Some(CostKind::Kinetic),
            tol: Some(1e-9),
            period: Some(cyclik::sampling::Period::Auto),
            max_steps: Some(1234),
            robot: Some("arm.urdf".into()),
            base: Some("b".into()),
            tip: Some("t".into()),
            task_space: Some(TaskSpaceKind::Position),
            circle3: Some(vec![0.1, 0.2, 0.3, 0.05]),
            normal: Some(vec![0.0, 1.0, 0.0]),
            ellipse3: Some(vec![0.1, 0.2, 0.3, 0.05, 0.02]),
            weights: Some(vec![1.0, 2.5]),
            tcp: Some(vec![0.0, 0.0, 0.15, 0.0, 0.3, 0.0]),
            tool_axis: Some(vec![0.0, 1.0, 0.0]),
            start_at_tool: true,
            accel_limits: Some(vec![2.0, 3.5]),
            allow_outside_limits: true,
            limits: Some(cyclik::LimitsMode::Report),
            lower: Some(vec![-1.0, -2.5]),
            upper: Some(vec![1.0, 0.5]),
            limit_margin: Some(0.05),
        }
    }

    #[derive(Parser)]
    struct Flags {
        #[command(flatten)]
        problem: ProblemArgs,
    }

    #[test]
    fn every_key_of_the_description_is_a_flag_and_a_toml_key() {
        let spec = every_key();
        // a batch line's keys (serde) as flags, as `batch` turns them
        let serde_json::Value::Object(keys) = serde_json::to_value(&spec).unwrap() else {
            panic!("a description serialises to an object");
        };
        assert_eq!(keys.len(), 29, "every key given is written: {keys:?}");
        let mut args = vec!["cyclik".to_string()];
        for (k, v) in &keys {
            let flag = format!("--{}", k.replace('_', "-"));
            let plain = |v: &serde_json::Value| match v {
                serde_json::Value::String(s) => s.clone(),
                other => other.to_string(),
            };
            match v {
                serde_json::Value::Bool(true) => args.push(flag),
                serde_json::Value::Array(items) => {
                    let parts: Vec<String> = items.iter().map(plain).collect();
                    args.push(format!("{flag}={}", parts.join(",")));
                }
                other => args.push(format!("{flag}={}", plain(other))),
            }
        }
        let parsed = Flags::try_parse_from(&args).unwrap();
        assert_eq!(parsed.problem.flags, spec, "{args:?}");
        assert_eq!(parsed.problem.spec().unwrap(), spec);
        // and a problem file's
        let text = spec.to_toml().unwrap();
        assert_eq!(ProblemSpec::from_toml(&text).unwrap(), spec, "{text}");
    }

    #[test]
    fn the_flags_lie_over_the_problem_file() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("p.toml");
        std::fs::write(
            &file,
            "circle = [6, 0, 1]\nq0 = [0.8, -0.8, -1.3]\ncost = \"kinetic\"\n",
        )
        .unwrap();
        let spec = |flags: &[&str]| {
            let mut args = vec!["cyclik", "--problem", file.to_str().unwrap()];
            args.extend(flags);
            Flags::try_parse_from(args).unwrap().problem.spec().unwrap()
        };
        let s = spec(&[]);
        assert_eq!(
            (s.cost, s.q0.map(|q| q.len())),
            (Some(CostKind::Kinetic), Some(3))
        );
        // a flag replaces the file's value; what it does not give stays
        let s = spec(&["--cost", "velocity", "--tol", "1e-8"]);
        assert_eq!((s.cost, s.tol), (Some(CostKind::Velocity), Some(1e-8)));
        assert_eq!(s.circle, Some(vec![6.0, 0.0, 1.0]));
        // a path by flag replaces the file's, whichever key names it
        let s = spec(&["--ellipse", "6,0,1,0.5"]);
        assert_eq!((s.circle, s.ellipse.is_some()), (None, true));
        // a seed without q0 drops the file's q0; so do links of another length
        assert_eq!(spec(&["--seed", "0,0,0"]).q0, None);
        assert_eq!(spec(&["--links", "3,2.5,2,1"]).q0, None);
        assert!(spec(&["--links", "3,2.5,1"]).q0.is_some());
        assert!(spec(&["--seed", "0,0,0", "--q0", "1,2,3"]).q0.is_some());
    }
}
