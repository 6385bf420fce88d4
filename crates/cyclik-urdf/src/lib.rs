//! Real arms for cyclik: a URDF robot as a spatial serial chain with rigid-body
//! inertias (docs/SPATIAL.md).
//!
//! A URDF describes a tree of links joined by joints. cyclik plans for a
//! serial chain, so this crate cuts the chain out of the tree: the joints on
//! the path from a base link (default: the root) to a tip link (default: the
//! only leaf reached through moving joints), in that order. Revolute,
//! continuous and prismatic joints on the path move; fixed joints fold into
//! the placement of the next moving joint (or into the tip placement).
//! Everything off the path — a gripper's fingers, a camera bracket, the links
//! beyond the tip — is locked at q = 0 and its inertia merged into the chain
//! body it hangs from; links fixed to the base carry no dynamics and are
//! dropped (a bad `<inertial>` there is a [`Robot::warnings`] line, not an
//! error: only what enters the chain's bodies is checked). Floating, planar
//! and spherical joints on the path are refused.
//!
//! The result, a [`Robot`], holds the [`SpatialChain`] (kinematics: tip frame,
//! Jacobian, J̇q̇) and the [`RigidBodies`] (mass matrix, bias, gravity) built
//! from the same frames, plus what a planner reports: joint names, limits,
//! the neutral posture. The tip point is the origin of the tip link's frame.
//!
//! Every failure is one [`UrdfError`]: the input's path and a typed
//! [`UrdfErrorKind`] whose message names the value and the way out.
//! Hostile input is refused before it is parsed: a file over
//! [`MAX_FILE_BYTES`] (64 MiB) is not read further, and elements nested
//! deeper than [`MAX_DEPTH`] (32; a URDF needs about 5) or a second root
//! element are refused by a first, iterative pass over the XML. A leading
//! UTF-8 byte order mark is skipped.
//!
//! ```
//! use cyclik_urdf::{ChainOptions, Robot};
//! let text = r#"<robot name="two">
//!   <link name="base"/>
//!   <link name="arm"><inertial><mass value="1"/>
//!     <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
//!   <link name="hand"/>
//!   <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
//!     <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="2" effort="1"/></joint>
//!   <joint name="wrist" type="fixed"><parent link="arm"/><child link="hand"/>
//!     <origin xyz="0.5 0 0"/></joint>
//! </robot>"#;
//! let robot = Robot::from_str(text, &ChainOptions::default()).unwrap();
//! assert_eq!(robot.tip(), "hand");
//! assert_eq!(robot.joint_names(), ["shoulder"]);
//! let f = robot.chain().frames(&[0.0]);
//! let m = robot.bodies().mass_matrix_in(&f);
//! assert!((m[0][0] - 0.1).abs() < 1e-15);
//! ```
#![deny(missing_docs)]

mod error;
mod extract;
mod inspect;
mod mimic;
mod scan;

pub use error::{LinkRole, UrdfError, UrdfErrorKind};
pub use inspect::{GRAVITY, Inspection};

use cyclik_dynamics::RigidBodies;
use cyclik_kinematics::{Placement, SpatialChain, TaskSpace};
use std::path::Path;

/// The deepest element nesting accepted: a URDF needs about 5 (robot > link >
/// visual > geometry > mesh); the parser under urdf-rs recurses once per level.
pub const MAX_DEPTH: usize = 32;

/// The largest URDF file read, in bytes (64 MiB): [`Robot::from_file`] reads
/// at most one byte more and holds at most this much of the file in memory.
pub const MAX_FILE_BYTES: usize = 64 << 20;

/// How to cut the chain out of the URDF tree.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ChainOptions {
    /// the base link (`--base`); default the root link
    pub base: Option<String>,
    /// the tip link (`--tip`); default the only leaf reached through moving joints
    pub tip: Option<String>,
    /// pose (m = 6, default) or position (m = 3)
    pub task: TaskSpace,
    /// the tool frame in the tip link's frame (`--tcp`); the task point, the
    /// held orientation and the Jacobian are the tool frame's. Default: the
    /// identity, the tip link's frame itself
    pub tcp: Placement,
}

impl ChainOptions {
    /// Options with a given tip link.
    pub fn tip(tip: &str) -> Self {
        Self {
            tip: Some(tip.to_string()),
            ..Self::default()
        }
    }
}

/// Position and velocity limits of a revolute or prismatic joint (radians or
/// metres, and per second).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimits {
    /// lower position limit
    pub lower: f64,
    /// upper position limit
    pub upper: f64,
    /// velocity limit
    pub velocity: f64,
}

/// A robot read from a URDF: the chain from base to tip and its bodies.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    name: String,
    chain: SpatialChain,
    bodies: RigidBodies,
    joint_names: Vec<String>,
    limits: Vec<Option<JointLimits>>,
    base: String,
    tip: String,
    neutral: Vec<f64>,
    locked: Vec<String>,
    warnings: Vec<String>,
}

impl Robot {
    /// Reads a URDF file (at most [`MAX_FILE_BYTES`] of UTF-8 text).
    pub fn from_file(path: impl AsRef<Path>, options: &ChainOptions) -> Result<Self, UrdfError> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let text = read_capped(path).map_err(|k| k.at(&shown))?;
        Self::from_str_named(&text, &shown, options)
    }

    /// Reads URDF text (errors name it `<string>`).
    #[allow(clippy::should_implement_trait)]
    pub fn from_str(text: &str, options: &ChainOptions) -> Result<Self, UrdfError> {
        Self::from_str_named(text, "<string>", options)
    }

    /// Reads URDF text; errors name it `name`.
    pub fn from_str_named(
        text: &str,
        name: &str,
        options: &ChainOptions,
    ) -> Result<Self, UrdfError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        scan::scan(text).map_err(|k| k.at(name))?;
        let urdf = urdf_rs::read_from_string(text).map_err(|e| {
            let message = e.to_string();
            let (line, column) = error::line_column(&message);
            UrdfErrorKind::Parse {
                message,
                line,
                column,
            }
            .at(name)
        })?;
        let mut robot = extract::extract(&urdf, options).map_err(|k| k.at(name))?;
        for w in &mut robot.warnings {
            *w = format!("{name}: {w}");
        }
        Ok(robot)
    }

    /// The robot's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The kinematic chain from base to tip.
    pub fn chain(&self) -> &SpatialChain {
        &self.chain
    }

    /// The chain's bodies (body i moves with joint i).
    pub fn bodies(&self) -> &RigidBodies {
        &self.bodies
    }

    /// n.
    pub fn dof(&self) -> usize {
        self.chain.dof()
    }

    /// The moving joints, base to tip.
    pub fn joint_names(&self) -> &[String] {
        &self.joint_names
    }

    /// Their limits (`None` for continuous joints).
    pub fn limits(&self) -> &[Option<JointLimits>] {
        &self.limits
    }

    /// The base link.
    pub fn base(&self) -> &str {
        &self.base
    }

    /// The tip link (its frame's origin is the task point).
    pub fn tip(&self) -> &str {
        &self.tip
    }

    /// q = 0 clamped into the limits, 5 % of each joint's range inside them
    /// (the default seed of the search for a start posture).
    pub fn neutral(&self) -> &[f64] {
        &self.neutral
    }

    /// Movable joints off the chain, locked at 0 (e.g. gripper fingers).
    pub fn locked_joints(&self) -> &[String] {
        &self.locked
    }

    /// What was wrong but harmless, one line each, naming the input: a bad
    /// `<inertial>` on a link that enters no chain body (fixed to the base,
    /// or not below it) is ignored with a warning rather than refused.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// A ball the tip point never leaves, whatever q within the limits:
    /// (centre, radius) in the base frame. The centre is the origin of the
    /// first moving joint (fixed for every q); the radius, the reach from
    /// there, is the sum of the lengths of the later joints' offsets and of
    /// the tip offset, plus each prismatic joint's longest travel
    /// (max(|lower|, |upper|)). An upper bound, not the reach itself: joint
    /// limits and offsets that cannot line up make the true reach shorter.
    pub fn reach_ball(&self) -> ([f64; 3], f64) {
        let placements = self.chain.placements();
        let length = |v: &[f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let offsets: f64 = placements[1..]
            .iter()
            .map(|p| length(&p.translation))
            .sum::<f64>()
            + length(&self.chain.tip_placement().translation);
        // a joint that follows coordinate i moves a·q_i + b: at most
        // |a|·max(|lower|, |upper|) + |b| (|b| when held)
        let coupling = self.chain.coupling();
        let travel: f64 = (0..self.chain.joints())
            .filter(|&j| self.chain.kinds()[j] == cyclik_kinematics::JointKind::Prismatic)
            .map(|j| {
                let f = coupling.follow(j);
                let reach = f.coordinate.map_or(0.0, |i| {
                    self.limits[i].map_or(f64::INFINITY, |l| l.lower.abs().max(l.upper.abs()))
                });
                f.scale.abs() * reach + f.offset.abs()
            })
            .sum();
        (placements[0].translation, offsets + travel)
    }

    /// The same robot with another task space.
    pub fn with_task(mut self, task: TaskSpace) -> Self {
        self.chain = self.chain.with_task(task);
        self
    }

    /// The most any joint of q leaves its limits (0 inside; continuous
    /// joints have none).
    pub fn limit_violation(&self, q: &[f64]) -> f64 {
        self.limits
            .iter()
            .zip(q)
            .map(|(l, &v)| l.map_or(0.0, |l| (l.lower - v).max(v - l.upper).max(0.0)))
            .fold(0.0, f64::max)
    }
}

/// The file's text, refused beyond [`MAX_FILE_BYTES`] without reading (or
/// allocating) more than one byte past it, and refused if not UTF-8.
fn read_capped(path: &Path) -> Result<String, UrdfErrorKind> {
    use std::io::{ErrorKind, Read};
    let io = |e: std::io::Error| UrdfErrorKind::Io {
        message: e.to_string(),
    };
    let limit = MAX_FILE_BYTES as u64;
    let file = std::fs::File::open(path).map_err(io)?;
    if let Ok(meta) = file.metadata()
        && meta.is_file()
        && meta.len() > limit
    {
        return Err(UrdfErrorKind::TooLarge {
            size: Some(meta.len()),
            limit,
        });
    }
    let mut reader = file.take(limit + 1);
    let mut bytes = Vec::new();
    let mut chunk = vec![0u8; 64 << 10];
    loop {
        let n = match reader.read(&mut chunk) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == ErrorKind::Interrupted => continue,
            Err(e) => return Err(io(e)),
        };
        if bytes.len() + n > MAX_FILE_BYTES {
            return Err(UrdfErrorKind::TooLarge { size: None, limit });
        }
        if bytes.capacity() < bytes.len() + n {
            // grow by doubling, but never past the limit
            let want = (bytes.capacity() * 2)
                .max(bytes.len() + n)
                .min(MAX_FILE_BYTES);
            bytes.reserve_exact(want - bytes.len());
        }
        bytes.extend_from_slice(&chunk[..n]);
    }
    String::from_utf8(bytes).map_err(|e| {
        let offset = e.utf8_error().valid_up_to();
        let line = e.as_bytes()[..offset]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
            + 1;
        UrdfErrorKind::NotUtf8 { offset, line }
    })
}
