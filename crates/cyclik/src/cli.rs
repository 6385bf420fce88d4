//! The `cyclik` command line (SPEC §5), as a library module so that tests can
//! drive its parsers. Exit status: 0 on success, 1 when a search did not
//! converge or a shot failed on the way (the output still says what was
//! reached), 2 on bad input (one line on stderr).

use crate::Chain;
use crate::{
    CostKind, Error, PeriodicError, Problem, ProblemSpec, SearchOptions, Solution, default_h_tol,
    linspace, solve_gradient, solve_newton, sweep, sweep_csv, write_atomic,
};
use clap::{Args, Parser, Subcommand};
use serde_json::{Value, json};
use std::path::PathBuf;
use std::process::ExitCode;

mod animate;
use animate::{AnimateArgs, run_animate};

#[derive(Parser)]
#[command(
    name = "cyclik",
    version,
    about = "Globally optimal cyclic motion of a redundant arm"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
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
    /// Write the paper's figures and table.
    Reproduce(ReproduceArgs),
    /// Write an animated SVG of the solution (optionally beside the local method).
    Animate(AnimateArgs),
}

#[derive(Args)]
struct ExtremalsArgs {
    #[command(flatten)]
    problem: ProblemArgs,
    /// samples of H over [−w, w]
    #[arg(long, default_value_t = 401)]
    samples: usize,
    /// lower end of the μ range (default −w)
    #[arg(long, allow_negative_numbers = true)]
    mu_min: Option<f64>,
    /// upper end of the μ range (default +w)
    #[arg(long, allow_negative_numbers = true)]
    mu_max: Option<f64>,
    /// an extremal is a zero with H at most this (default 1e6·tol²)
    #[arg(long, allow_negative_numbers = true)]
    h_tol: Option<f64>,
    /// print one JSON object
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct PeriodicArgs {
    #[command(flatten)]
    problem: ProblemArgs,
    /// initial μ (n − m values)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "V,..."
    )]
    mu0: Option<Vec<f64>>,
    /// search the whole self-motion manifold of x(t0) and return the least cost
    #[arg(long)]
    global: bool,
    /// stop when ½‖G‖² is at most this (default 50·tol²)
    #[arg(long, allow_negative_numbers = true)]
    g_tol: Option<f64>,
    /// most shots of the search
    #[arg(long, default_value_t = 400)]
    max_shots: usize,
    /// print one JSON object
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct DriftArgs {
    #[command(flatten)]
    problem: ProblemArgs,
    /// cycles to run
    #[arg(long, default_value_t = 10)]
    cycles: usize,
    /// print one JSON object
    #[arg(long)]
    json: bool,
}

/// The problem options shared by every command (SPEC §5).
#[derive(Args, Clone, Debug)]
struct ProblemArgs {
    /// TOML file with the same keys as these options (flags override it)
    #[arg(long, value_name = "FILE.toml")]
    problem: Option<PathBuf>,
    /// link lengths
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "L1,L2,..."
    )]
    links: Option<Vec<f64>>,
    /// point masses at the link ends (kinetic cost)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "M1,M2,..."
    )]
    masses: Option<Vec<f64>>,
    /// the task circle: x(t) = (CX − R cos 2πt/T, CY − R sin 2πt/T)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "CX,CY,R"
    )]
    circle: Option<Vec<f64>>,
    /// an ellipse instead: x(t) = (CX − A cos 2πt/T, CY − B sin 2πt/T)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "CX,CY,A,B"
    )]
    ellipse: Option<Vec<f64>>,
    /// a closed periodic cubic spline through the x,y waypoints of a CSV file instead
    #[arg(long, value_name = "FILE.csv")]
    waypoints: Option<PathBuf>,
    /// start posture (projected onto the path)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "Q1,Q2,..."
    )]
    q0: Option<Vec<f64>>,
    /// the cost
    #[arg(long, value_enum)]
    cost: Option<CostKind>,
    /// integrator tolerance
    #[arg(long, allow_negative_numbers = true)]
    tol: Option<f64>,
    /// period T
    #[arg(long, allow_negative_numbers = true)]
    period: Option<f64>,
    /// most integrator steps per shot (default 100000)
    #[arg(long)]
    max_steps: Option<usize>,
}

impl ProblemArgs {
    fn spec(&self) -> Result<ProblemSpec, Error> {
        let mut s = match &self.problem {
            Some(p) => ProblemSpec::from_file(p)?,
            None => ProblemSpec::default(),
        };
        if let Some(v) = &self.links {
            s.links = v.clone();
            if self.q0.is_none() && v.len() != s.q0.len() {
                return Err(Error::BadInput {
                    what: "q0",
                    message: format!(
                        "{} links need a start posture of {} angles (--q0)",
                        v.len(),
                        v.len()
                    ),
                });
            }
        }
        if let Some(v) = &self.masses {
            s.masses = Some(v.clone());
        }
        // a task given by flag replaces the file's task
        if self.circle.is_some() || self.ellipse.is_some() || self.waypoints.is_some() {
            s.circle = self.circle.clone();
            s.ellipse = self.ellipse.clone();
            s.waypoints = self.waypoints.clone();
        }
        if let Some(v) = &self.q0 {
            s.q0 = v.clone();
        }
        if let Some(v) = self.cost {
            s.cost = v;
        }
        if let Some(v) = self.tol {
            s.tol = v;
        }
        if let Some(v) = self.period {
            s.period = v;
        }
        if let Some(v) = self.max_steps {
            s.max_steps = Some(v);
        }
        Ok(s)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum SearchMethod {
    Gradient,
    Newton,
}

#[derive(Args)]
struct SolveArgs {
    #[command(flatten)]
    problem: ProblemArgs,
    /// initial μ (n − m values)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        value_name = "V,..."
    )]
    mu0: Option<Vec<f64>>,
    /// the paper's step σ in (0, 1)
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    sigma: f64,
    /// search method
    #[arg(long, value_enum, default_value_t = SearchMethod::Gradient)]
    method: SearchMethod,
    /// stop when H = ½‖e‖² is at most this (default 1e6·tol²)
    #[arg(long, allow_negative_numbers = true)]
    h_tol: Option<f64>,
    /// most iterations of the search
    #[arg(long, default_value_t = 200)]
    max_iterations: usize,
    /// most shots of the search
    #[arg(long, default_value_t = 2000)]
    max_shots: usize,
    /// print one JSON object
    #[arg(long)]
    json: bool,
}

#[derive(Args)]
struct SweepArgs {
    #[command(flatten)]
    problem: ProblemArgs,
    /// lower end of the μ range (default −w, the manipulability at the start)
    #[arg(long, allow_negative_numbers = true)]
    mu_min: Option<f64>,
    /// upper end of the μ range (default +w)
    #[arg(long, allow_negative_numbers = true)]
    mu_max: Option<f64>,
    /// number of samples
    #[arg(long, default_value_t = 2001)]
    samples: usize,
    /// write the CSV here (atomically) instead of to standard output
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
}

#[derive(Args)]
struct ReproduceArgs {
    /// output folder
    #[arg(long, default_value = "cyclik-reproduce")]
    out: PathBuf,
}

/// What went wrong, and with which exit status.
enum Failure {
    /// bad input: exit 2
    Input(Error),
    /// a search or shot that failed: exit 1, the output already printed
    Search,
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        Failure::Input(e)
    }
}

impl From<PeriodicError> for Failure {
    fn from(e: PeriodicError) -> Self {
        Failure::Input(e.into())
    }
}

/// Parses the arguments (the first is the program name) and checks the
/// problem they describe, without running anything: what the fuzz tests call.
pub fn check_args<I, T>(args: I) -> Result<(), String>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = Cli::try_parse_from(args).map_err(|e| e.to_string())?;
    let problem = match &cli.cmd {
        Cmd::Solve(a) => &a.problem,
        Cmd::Sweep(a) => &a.problem,
        Cmd::Extremals(a) => &a.problem,
        Cmd::Periodic(a) => &a.problem,
        Cmd::Drift(a) => &a.problem,
        Cmd::Animate(a) => &a.problem,
        Cmd::Reproduce(_) => return Ok(()),
    };
    problem
        .spec()
        .and_then(|s| s.build())
        .map(|_| ())
        .map_err(|e| e.to_string())
}

/// Runs the command line; returns the exit status.
pub fn run<I, T>(args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            let text = e.to_string();
            let line = text
                .lines()
                .next()
                .unwrap_or("bad arguments")
                .trim_start_matches("error: ");
            eprintln!("cyclik: error: {line}");
            return ExitCode::from(2);
        }
    };
    let result = match cli.cmd {
        Cmd::Solve(a) => run_solve(a),
        Cmd::Sweep(a) => run_sweep(a),
        Cmd::Extremals(a) => run_extremals(a),
        Cmd::Periodic(a) => run_periodic(a),
        Cmd::Drift(a) => run_drift(a),
        Cmd::Reproduce(a) => run_reproduce(a),
        Cmd::Animate(a) => run_animate(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Search) => ExitCode::from(1),
        Err(Failure::Input(e)) => {
            eprintln!("cyclik: error: {}", one_line(&e.to_string()));
            ExitCode::from(2)
        }
    }
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// A failure met while shooting, as opposed to a bad problem.
fn is_search_failure(e: &PeriodicError) -> bool {
    matches!(
        e,
        PeriodicError::SingularOnPath { .. } | PeriodicError::Integration { .. }
    )
}

fn finite(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

fn finite_vec(v: &[f64]) -> Value {
    Value::Array(v.iter().map(|x| finite(*x)).collect())
}

/// What a failed shot reached, for the JSON of a failed search.
fn failure_json(e: &PeriodicError) -> Value {
    match e {
        PeriodicError::SingularOnPath { t, q, w } => json!({
            "kind": "singular", "t": finite(*t), "q": finite_vec(q), "manipulability": finite(*w),
            "message": one_line(&e.to_string()),
        }),
        PeriodicError::Integration {
            source: crate::OdeError::StepBudget { t, max_steps },
        } => json!({
            "kind": "step_budget", "t": finite(*t), "max_steps": max_steps,
            "message": one_line(&e.to_string()),
        }),
        PeriodicError::Integration { source } => json!({
            "kind": "integration", "t": finite(ode_time(source)), "message": one_line(&e.to_string()),
        }),
        other => json!({"kind": "other", "message": one_line(&other.to_string())}),
    }
}

fn ode_time(e: &crate::OdeError) -> f64 {
    use crate::OdeError as O;
    match e {
        O::StepSizeUnderflow { t, .. } | O::StepBudget { t, .. } | O::NonFinite { t } => *t,
        _ => f64::NAN,
    }
}

fn solution_json(p: &Problem, s: &Solution) -> Value {
    let shot = &s.shot;
    json!({
        "converged": s.converged,
        "method": s.method,
        "cost_kind": p.cost.name(),
        "mu": finite_vec(&shot.mu),
        "q0": finite_vec(&shot.q0),
        "q0_given": finite_vec(&p.start.q_given[..p.start.q0.len().min(shot.q0.len())]),
        "start_residual": finite(p.start.first_residual),
        "qd0": finite_vec(&shot.qd0),
        "h": finite(shot.h),
        "e": finite_vec(&shot.e),
        "cost": finite(shot.cost),
        "iterations": s.iterations,
        "shots": s.shots,
        "qd_mismatch": finite_vec(&shot.qd_mismatch),
        "qd_mismatch_norm": finite(shot.qd_mismatch.iter().map(|v| v * v).sum::<f64>().sqrt()),
        "winding": shot.winding,
        "evaluations": shot.stats.evaluations,
        "stop": s.stop,
        "failure": s.last_failure.as_ref().map(failure_json),
    })
}

fn run_solve(a: SolveArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let p = spec.build()?;
    let k = p.redundancy();
    let mu0 = a.mu0.clone().unwrap_or_else(|| vec![0.0; k]);
    if mu0.len() != k {
        return Err(Error::BadInput {
            what: "mu0",
            message: format!("has {} values, the arm's redundancy is {k}", mu0.len()),
        }
        .into());
    }
    let mut opts = SearchOptions::new(a.h_tol.unwrap_or_else(|| default_h_tol(spec.tol)));
    opts.sigma = a.sigma;
    opts.max_iterations = a.max_iterations;
    opts.max_shots = a.max_shots;
    let result = match a.method {
        SearchMethod::Gradient => solve_gradient(&p, &mu0, opts),
        SearchMethod::Newton => solve_newton(&p, &mu0, opts),
    };
    let sol = match result {
        Ok(s) => s,
        Err(e) if is_search_failure(&e) => {
            if a.json {
                println!(
                    "{}",
                    json!({"converged": false, "mu": finite_vec(&mu0), "iterations": 0, "shots": 1,
                           "error": one_line(&e.to_string()), "failure": failure_json(&e)})
                );
            } else {
                println!(
                    "search failed at mu0 = {mu0:?}: {}",
                    one_line(&e.to_string())
                );
            }
            return Err(Failure::Search);
        }
        Err(e) => return Err(e.into()),
    };
    if a.json {
        println!("{}", solution_json(&p, &sol));
    } else {
        print_solution(&p, &sol);
    }
    if sol.converged {
        Ok(())
    } else {
        Err(Failure::Search)
    }
}

fn print_solution(p: &Problem, s: &Solution) {
    let shot = &s.shot;
    let v = |x: &[f64]| {
        x.iter()
            .map(|v| format!("{v:.8}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!("cyclik solve: {} cost, {} search", p.cost.name(), s.method);
    println!("  converged         {}", s.converged);
    if let Some(why) = &s.stop {
        println!("  stopped because   {why}");
    }
    println!(
        "  start posture q0  ({})  [projected, was {:.1e} off the path]",
        v(&shot.q0),
        p.start.first_residual
    );
    println!("  manipulability w  {:.6}", p.start.w);
    println!("  mu                ({})", v(&shot.mu));
    println!("  qd(t0)            ({})", v(&shot.qd0));
    println!("  H = |e|^2/2       {:.3e}", shot.h);
    println!("  cost r            {:.8}", shot.cost);
    println!("  iterations        {}  ({} shots)", s.iterations, s.shots);
    let mism = shot.qd_mismatch.iter().map(|v| v * v).sum::<f64>().sqrt();
    println!(
        "  |qd(t1) - qd(t0)| {mism:.6}  (the paper claims 0: the velocity jumps at the cycle boundary)"
    );
    match shot.winding {
        Some(w) => println!("  winding (θ2, θ3)  {w}"),
        None => println!("  winding (θ2, θ3)  n/a (not a 3-link arm)"),
    }
}

fn run_sweep(a: SweepArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let p = spec.build()?;
    let w = p.start.w;
    let (lo, hi) = (a.mu_min.unwrap_or(-w), a.mu_max.unwrap_or(w));
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(Error::BadInput {
            what: "mu range",
            message: format!("[{lo}, {hi}] must be finite with mu-min < mu-max"),
        }
        .into());
    }
    if a.samples < 2 {
        return Err(Error::BadInput {
            what: "samples",
            message: format!("{} is too few, at least 2", a.samples),
        }
        .into());
    }
    let samples = sweep(&p, &linspace(lo, hi, a.samples))?;
    let text = sweep_csv(&samples);
    match &a.out {
        Some(path) => write_atomic(path, text.as_bytes())?,
        None => print!("{text}"),
    }
    Ok(())
}

fn run_reproduce(a: ReproduceArgs) -> Result<(), Failure> {
    use std::io::IsTerminal;
    let started = std::time::Instant::now();
    // indicatif on a terminal, quiet otherwise (CI logs, pipes)
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new_spinner();
        b.enable_steady_tick(std::time::Duration::from_millis(100));
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let report = crate::reproduce::compute(crate::reproduce::SWEEP_SAMPLES, &mut |stage| {
        bar.set_message(stage.to_string())
    })?;
    bar.set_message("writing files");
    let mut files = report.csv_files();
    files.extend(report.svg_files()?);
    files.push(("table.md", report.table_md()));
    crate::reproduce::write_files(&a.out, &files)?;
    bar.finish_and_clear();
    println!("{}", report.table_md());
    println!(
        "wrote {} files into {} in {:.2} s",
        files.len(),
        a.out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

fn mu_range(p: &Problem, lo: Option<f64>, hi: Option<f64>) -> Result<(f64, f64), Failure> {
    let w = p.start.w;
    let (lo, hi) = (lo.unwrap_or(-w), hi.unwrap_or(w));
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(Error::BadInput {
            what: "mu range",
            message: format!("[{lo}, {hi}] must be finite with mu-min < mu-max"),
        }
        .into());
    }
    Ok((lo, hi))
}

fn run_extremals(a: ExtremalsArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let p = spec.build()?;
    let (lo, hi) = mu_range(&p, a.mu_min, a.mu_max)?;
    if a.samples < 3 {
        return Err(Error::BadInput {
            what: "samples",
            message: format!("{} is too few, at least 3", a.samples),
        }
        .into());
    }
    let h_tol = a.h_tol.unwrap_or_else(|| default_h_tol(spec.tol));
    let found = crate::extremals(&p, lo, hi, a.samples, h_tol)?;
    // none found is a search that failed: exit 1, the output still printed
    if a.json {
        let list: Vec<Value> = found
            .iter()
            .map(|e| {
                json!({
                    "mu": finite_vec(&e.shot.mu),
                    "cost": finite(e.shot.cost),
                    "winding": e.shot.winding,
                    "h": finite(e.shot.h),
                    "global": e.global,
                    "qd0": finite_vec(&e.shot.qd0),
                    "qd_mismatch": finite_vec(&e.shot.qd_mismatch),
                })
            })
            .collect();
        println!(
            "{}",
            json!({ "extremals": list, "mu_range": [lo, hi], "samples": a.samples })
        );
    } else {
        println!(
            "cyclik extremals: {} periodic extremals for mu in [{lo:.4}, {hi:.4}]",
            found.len()
        );
        println!(
            "  {:>12}  {:>14}  {:>8}  {:>10}  global",
            "mu", "cost", "winding", "H"
        );
        for e in &found {
            let w = e.shot.winding.map_or("-".to_string(), |w| w.to_string());
            println!(
                "  {:>12.6}  {:>14.6}  {:>8}  {:>10.2e}  {}",
                e.shot.mu[0],
                e.shot.cost,
                w,
                e.shot.h,
                if e.global { "yes" } else { "" }
            );
        }
    }
    if found.is_empty() {
        Err(Failure::Search)
    } else {
        Ok(())
    }
}

fn run_periodic(a: PeriodicArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let p = spec.build()?;
    let k = p.redundancy();
    let mu0 = a.mu0.clone().unwrap_or_else(|| vec![0.0; k]);
    if mu0.len() != k {
        return Err(Error::BadInput {
            what: "mu0",
            message: format!("has {} values, the arm's redundancy is {k}", mu0.len()),
        }
        .into());
    }
    let g_tol = a.g_tol.unwrap_or(50.0 * spec.tol * spec.tol);
    if !(g_tol > 0.0 && g_tol.is_finite()) {
        return Err(Error::BadInput {
            what: "g-tol",
            message: format!("{g_tol} must be finite and positive"),
        }
        .into());
    }
    let result = if a.global {
        crate::solve_periodic_global(&p, 16, g_tol, a.max_shots)
    } else {
        crate::solve_periodic(&p, &mu0, g_tol, a.max_shots)
    };
    let s = match result {
        Ok(s) => s,
        Err(e)
            if is_search_failure(&e)
                || matches!(e, PeriodicError::Unsupported { .. }) && a.global =>
        {
            if a.json {
                println!(
                    "{}",
                    json!({"converged": false, "error": one_line(&e.to_string()), "failure": failure_json(&e)})
                );
            } else {
                println!("periodic search failed: {}", one_line(&e.to_string()));
            }
            return Err(Failure::Search);
        }
        Err(e) => return Err(e.into()),
    };
    let mism = s.shot.qd_mismatch.iter().map(|v| v * v).sum::<f64>().sqrt();
    if a.json {
        println!(
            "{}",
            json!({
                "converged": s.converged,
                "q0": finite_vec(&s.shot.q0),
                "alpha": finite_vec(&s.alpha),
                "mu": finite_vec(&s.shot.mu),
                "qd0": finite_vec(&s.shot.qd0),
                "cost": finite(s.shot.cost),
                "h": finite(s.shot.h),
                "residual": finite(s.residual),
                "qd_mismatch": finite_vec(&s.shot.qd_mismatch),
                "qd_mismatch_norm": finite(mism),
                "winding": s.shot.winding,
                "iterations": s.iterations,
                "shots": s.shots,
                "global_search": a.global,
                "stop": s.stop,
            })
        );
    } else {
        let v = |x: &[f64]| {
            x.iter()
                .map(|v| format!("{v:.8}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        println!(
            "cyclik periodic: fully periodic optimum ({} cost{})",
            p.cost.name(),
            if a.global { ", whole manifold" } else { "" }
        );
        println!("  converged          {}", s.converged);
        println!("  start posture q0   ({})", v(&s.shot.q0));
        println!("  mu                 ({})", v(&s.shot.mu));
        println!("  qd(t0)             ({})", v(&s.shot.qd0));
        println!("  cost r             {:.8}", s.shot.cost);
        println!("  |q(t1) - q(t0)|    {:.2e}", (2.0 * s.shot.h).sqrt());
        println!("  |qd(t1) - qd(t0)|  {mism:.2e}  (no velocity jump at the cycle boundary)");
        println!("  iterations         {}  ({} shots)", s.iterations, s.shots);
    }
    if s.converged {
        Ok(())
    } else {
        Err(Failure::Search)
    }
}

fn run_drift(a: DriftArgs) -> Result<(), Failure> {
    let spec = a.problem.spec()?;
    let p = spec.build()?;
    let d = match crate::drift(&p, a.cycles) {
        Ok(d) => d,
        Err(e) if is_search_failure(&e) => {
            if a.json {
                println!(
                    "{}",
                    json!({"drift": [], "error": one_line(&e.to_string()), "failure": failure_json(&e)})
                );
            } else {
                println!("drift failed: {}", one_line(&e.to_string()));
            }
            return Err(Failure::Search);
        }
        Err(e) => return Err(e.into()),
    };
    if a.json {
        println!(
            "{}",
            json!({ "drift": finite_vec(&d), "cycles": a.cycles, "q0": finite_vec(&p.start.q0[..p.chain.dof()]) })
        );
    } else {
        println!("cyclik drift: resolved-rate control qd = J+ xd, |q(kT) - q0| after each cycle");
        for (k, v) in d.iter().enumerate() {
            println!("  cycle {:>4}  {v:.6e}", k + 1);
        }
    }
    Ok(())
}
