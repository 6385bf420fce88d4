//! cyclik: globally optimal motion of a redundant arm through a cyclic task.
//!
//! This is the facade: it re-exports the types a user needs from the
//! kinematics, dynamics, ode and periodic crates, reads problem files
//! ([`ProblemSpec`], TOML with the keys of the command line), and holds what the
//! `cyclik` binary shares with `cargo xtask figures` (the [`reproduce`] module).
//!
//! ```
//! use cyclik::{ProblemSpec, SearchOptions, default_h_tol, solve_gradient};
//! let spec = ProblemSpec::default(); // the paper's Task 1 from posture A
//! let problem = spec.build().unwrap();
//! let sol = solve_gradient(&problem, &[0.0], SearchOptions::new(default_h_tol(spec.tol))).unwrap();
//! assert!((sol.shot.cost - 2.6339636).abs() < 1e-6);
//! ```
//!
//! Architecture invariant: the facade adds files, formats and the command line;
//! it holds no numerics of its own beyond assembling the crates below it.
#![deny(missing_docs)]

pub mod cli;
pub mod reproduce;

pub use cyclik_dynamics::{Cholesky, DynamicsError, PointMasses};
pub use cyclik_kinematics::{
    Chain, KinematicsError, PlanarChain, manipulability, null_basis, pinv_apply, project_onto,
};
pub use cyclik_ode::{Integrator, Method, OdeError, Options, Stats};
pub use cyclik_periodic::{
    Circle, Cost, Ellipse, Extremal, Metric, Path, PeriodicError, PeriodicSolution, Problem,
    SearchOptions, Shot, ShotOptions, Solution, Spline, SweepSample, Task, default_h_tol, drift,
    extremals, linspace, path_integral, repeat_solution, shoot, shoot_sensitive, solve_gradient,
    solve_newton, solve_periodic, solve_periodic_global, sweep, trajectory,
};

use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::{Path as FsPath, PathBuf};
use thiserror::Error;

/// Errors of the facade: files, formats, and everything below.
#[derive(Error, Debug)]
pub enum Error {
    /// A problem that does not make sense.
    #[error(transparent)]
    Periodic(#[from] PeriodicError),
    /// From the kinematics.
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// From the dynamics.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// the file
        path: PathBuf,
        /// what the system said
        source: std::io::Error,
    },
    /// A problem file is not valid TOML for a problem.
    #[error("{path}: {message}")]
    ProblemFile {
        /// the file
        path: PathBuf,
        /// the parser's message, with line and column, on one line
        message: String,
    },
    /// An input value out of range, or inputs that do not fit together.
    #[error("{what}: {message}")]
    BadInput {
        /// which input
        what: &'static str,
        /// what is wrong
        message: String,
    },
}

/// Which cost the problem minimises.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum CostKind {
    /// ½‖q̇‖²: the joint-velocity norm
    Velocity,
    /// ½q̇ᵀM(q)q̇ with point masses at the link ends
    Kinetic,
}

/// A problem as the command line and problem files give it (SPEC §5). Every
/// key is optional in a file; missing keys take the paper's Task 1 values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProblemSpec {
    /// link lengths
    pub links: Vec<f64>,
    /// point masses at the link ends (default: one per link, unit)
    pub masses: Option<Vec<f64>>,
    /// circle centre x, centre y, radius (the default task: the paper's (6, 0, 1))
    pub circle: Option<Vec<f64>>,
    /// ellipse centre x, centre y, semi-axes a, b (instead of the circle)
    pub ellipse: Option<Vec<f64>>,
    /// CSV file of closed-path waypoints `x,y` (instead of the circle), relative
    /// to the problem file's folder when read from one
    pub waypoints: Option<PathBuf>,
    /// start posture (projected onto the path before use)
    pub q0: Vec<f64>,
    /// the cost
    pub cost: CostKind,
    /// integrator tolerance (rtol = atol)
    pub tol: f64,
    /// period T
    pub period: f64,
    /// most integrator steps per shot (default 100000)
    pub max_steps: Option<usize>,
}

impl Default for ProblemSpec {
    fn default() -> Self {
        Self {
            links: vec![3.0, 2.5, 2.0],
            masses: None,
            circle: None,
            ellipse: None,
            waypoints: None,
            q0: vec![0.7854, -0.8488, -1.3143],
            cost: CostKind::Velocity,
            tol: 1e-10,
            period: 1.0,
            max_steps: None,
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
/// assert_eq!(p.cost.name(), "kinetic");
/// ```
impl ProblemSpec {
    /// Link lengths.
    pub fn links(mut self, l: &[f64]) -> Self {
        self.links = l.to_vec();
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
        (self.circle, self.ellipse, self.waypoints) = (None, None, Some(file.into()));
        self
    }
    /// The start posture.
    pub fn q0(mut self, q: &[f64]) -> Self {
        self.q0 = q.to_vec();
        self
    }
    /// The cost.
    pub fn cost(mut self, c: CostKind) -> Self {
        self.cost = c;
        self
    }
    /// The integrator tolerance.
    pub fn tol(mut self, tol: f64) -> Self {
        self.tol = tol;
        self
    }
    /// The period.
    pub fn period(mut self, t: f64) -> Self {
        self.period = t;
        self
    }
    /// The step budget of one shot.
    pub fn max_steps(mut self, m: usize) -> Self {
        self.max_steps = Some(m);
        self
    }
}

impl ProblemSpec {
    /// Reads a TOML problem file; unknown keys are refused, errors name the line
    /// and column.
    pub fn from_file(path: &FsPath) -> Result<Self, Error> {
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let mut spec = Self::from_toml(&text).map_err(|message| Error::ProblemFile {
            path: path.to_path_buf(),
            message,
        })?;
        if let Some(w) = &spec.waypoints
            && w.is_relative()
            && let Some(dir) = path.parent()
        {
            spec.waypoints = Some(dir.join(w));
        }
        Ok(spec)
    }

    /// Parses TOML text; the error is one line with the line and column.
    pub fn from_toml(text: &str) -> Result<Self, String> {
        toml::from_str::<Self>(text).map_err(|e| {
            let msg = e.message().replace('\n', " ");
            match e.span() {
                Some(span) => {
                    let (line, col) = line_col(text, span.start);
                    format!("line {line}, column {col}: {msg}")
                }
                None => msg,
            }
        })
    }

    /// The TOML text of this spec.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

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
                self.period,
            )?));
        }
        if let Some(file) = &self.waypoints {
            let points = read_waypoints(file)?;
            return Ok(Path::Spline(Spline::new(&points, self.period)?));
        }
        let c = self.circle.clone().unwrap_or_else(|| vec![6.0, 0.0, 1.0]);
        count("circle", &c, 3, "CX,CY,R")?;
        Ok(Path::Circle(Circle::new([c[0], c[1]], c[2], self.period)?))
    }

    /// Checks the spec and builds the problem (the start posture projected).
    pub fn build(&self) -> Result<Problem, Error> {
        let chain = PlanarChain::new(&self.links)?;
        let path = self.path()?;
        check_workspace(&chain, &path)?;
        let cost = match self.cost {
            CostKind::Velocity => {
                if let Some(m) = &self.masses {
                    // validated even when unused, so a typo is not silent
                    PointMasses::new(&chain, m)?;
                }
                Cost::velocity()
            }
            CostKind::Kinetic => Cost::kinetic(match &self.masses {
                Some(m) => PointMasses::new(&chain, m)?,
                None => PointMasses::unit(&chain),
            }),
        };
        let mut p = Problem::new(chain, path, cost, &self.q0, self.tol)?;
        if let Some(m) = self.max_steps {
            if m == 0 {
                return Err(Error::BadInput {
                    what: "max_steps",
                    message: "must be at least 1".into(),
                });
            }
            p.max_steps = m;
        }
        Ok(p)
    }
}

/// Reads `x,y` waypoints from CSV (a header line `x,y` is allowed).
pub fn read_waypoints(file: &FsPath) -> Result<Vec<[f64; 2]>, Error> {
    let text = std::fs::read_to_string(file).map_err(|source| Error::Io {
        path: file.to_path_buf(),
        source,
    })?;
    let bad = |line: usize, message: String| Error::ProblemFile {
        path: file.to_path_buf(),
        message: format!("line {line}: {message}"),
    };
    let mut points = vec![];
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') || (i == 0 && line.replace(' ', "") == "x,y") {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != 2 {
            return Err(bad(
                i + 1,
                format!("expected x,y, got {} fields", fields.len()),
            ));
        }
        let mut p = [0.0; 2];
        for (k, f) in fields.iter().enumerate() {
            p[k] = f
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(i + 1, format!("'{f}' is not a finite number")))?;
        }
        points.push(p);
    }
    Ok(points)
}

/// Every point of the path must lie inside the annulus the tip reaches, with
/// a margin of 1e-9·reach, or the motion is singular there (exact for a
/// circle, sampled at 20000 points of the period otherwise).
fn check_workspace(chain: &PlanarChain, path: &Path) -> Result<(), Error> {
    let (inner, outer) = chain.workspace();
    let margin = 1e-9 * chain.reach();
    let (near, far) = match path {
        // exact for a circle
        Path::Circle(c) => {
            let d = c.center[0].hypot(c.center[1]);
            ((d - c.radius).abs(), d + c.radius)
        }
        _ => {
            let (mut near, mut far) = (f64::INFINITY, 0.0f64);
            for t in linspace(0.0, path.period(), 20_000) {
                let (x, _, _) = path.eval(t);
                let r = x[0].hypot(x[1]);
                near = near.min(r);
                far = far.max(r);
            }
            (near, far)
        }
    };
    if far > outer - margin || (inner > 0.0 && near < inner + margin) {
        return Err(Error::BadInput {
            what: "task",
            message: format!(
                "the path spans radii {near:.6} to {far:.6} about the base, outside the reachable annulus [{inner:.6}, {outer:.6}]"
            ),
        });
    }
    Ok(())
}

fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before
        .rfind('\n')
        .map_or(before.len(), |i| before.len() - i - 1)
        + 1;
    (line, col)
}

/// Writes a file atomically: a temporary file in the same folder, flushed, then
/// renamed over the target, so a killed run leaves the old file whole.
pub fn write_atomic(path: &FsPath, bytes: &[u8]) -> Result<(), Error> {
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path.file_name().ok_or_else(|| Error::BadInput {
        what: "output path",
        message: format!("{} names no file", path.display()),
    })?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(io)
}

/// The CSV of a sweep: `mu,h,cost`, one row a sample. When a shot failed, the
/// header gains a `status` column naming the failure, and that row's h and
/// cost are empty (SPEC §5 header otherwise).
pub fn sweep_csv(samples: &[SweepSample]) -> String {
    let failed = samples.iter().any(|s| s.result.is_err());
    // writing into a Vec cannot fail: the results of write_record are moot
    let mut w = csv::Writer::from_writer(vec![]);
    let header: &[&str] = if failed {
        &["mu", "h", "cost", "status"]
    } else {
        &["mu", "h", "cost"]
    };
    let _ = w.write_record(header);
    for s in samples {
        let mut row = vec![fmt_num(s.mu)];
        match &s.result {
            Ok((h, c)) => {
                row.push(fmt_num(*h));
                row.push(fmt_num(*c));
                if failed {
                    row.push("ok".into());
                }
            }
            Err(e) => {
                row.push(String::new());
                row.push(String::new());
                row.push(e.to_string());
            }
        }
        let _ = w.write_record(&row);
    }
    String::from_utf8(w.into_inner().unwrap_or_default()).unwrap_or_default()
}

/// A number for CSV: shortest round-trip form; never NaN or inf (empty instead).
pub fn fmt_num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}
