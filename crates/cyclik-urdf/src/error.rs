//! The one error type of the crate: which input, and what is wrong with it.

use cyclik_dynamics::RigidBodyError;
use cyclik_kinematics::{CouplingError, SpatialError};
use std::fmt;
use thiserror::Error;

/// An error about one URDF input: `path` names it (the file as given, or
/// `<string>`), `kind` says what is wrong, with the values involved.
#[derive(Error, Debug, Clone, PartialEq)]
#[error("{path}: {kind}")]
pub struct UrdfError {
    /// the input: a file path as given, or `<string>`
    pub path: String,
    /// what is wrong
    pub kind: UrdfErrorKind,
}

/// Which end of the chain a link name was given for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkRole {
    /// `--base`
    Base,
    /// `--tip`
    Tip,
}

impl fmt::Display for LinkRole {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            LinkRole::Base => "base",
            LinkRole::Tip => "tip",
        })
    }
}

/// A list of names, quoted and comma-separated, for messages.
fn list(names: &[String]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("'{n}'")).collect();
    quoted.join(", ")
}

/// What is wrong with a URDF input.
#[derive(Error, Debug, Clone, PartialEq)]
pub enum UrdfErrorKind {
    /// The file could not be read.
    #[error("cannot read the file: {message}")]
    Io {
        /// the operating system's message
        message: String,
    },
    /// The file is larger than [`MAX_FILE_BYTES`](crate::MAX_FILE_BYTES).
    #[error("{}", match size {
        Some(s) => format!("the file has {s} bytes, over the limit of {limit} bytes ({} MiB) on a URDF: check the path (a URDF is text of a few MiB at most)", limit >> 20),
        None => format!("the file has more than {limit} bytes ({} MiB), the limit on a URDF: check the path (a URDF is text of a few MiB at most)", limit >> 20),
    })]
    TooLarge {
        /// the file's size, when the file system tells it
        size: Option<u64>,
        /// the limit, [`MAX_FILE_BYTES`](crate::MAX_FILE_BYTES)
        limit: u64,
    },
    /// The file is not UTF-8 text.
    #[error(
        "the file is not UTF-8 text: byte {offset} (line {line}) is not valid UTF-8; save the file as UTF-8"
    )]
    NotUtf8 {
        /// 0-based offset of the first invalid byte
        offset: usize,
        /// 1-based line of that byte
        line: usize,
    },
    /// Elements nested deeper than [`MAX_DEPTH`](crate::MAX_DEPTH).
    #[error(
        "elements nest more than {max} deep at line {line}, column {column} (a URDF needs about 5): remove the extra nesting"
    )]
    TooDeep {
        /// the limit, [`MAX_DEPTH`](crate::MAX_DEPTH)
        max: usize,
        /// 1-based line of the first element too deep
        line: u32,
        /// 1-based column of its `<`
        column: u32,
    },
    /// An element after the root element has closed.
    #[error(
        "a second root element <{element}> at line {line}, column {column} follows the root <{root}>: an XML document has one root; remove what follows </{root}>"
    )]
    SecondRoot {
        /// the first root's name
        root: String,
        /// the second element's name
        element: String,
        /// 1-based line of the second element
        line: u32,
        /// 1-based column of its `<`
        column: u32,
    },
    /// The text is not well-formed URDF.
    #[error("{}{message}", match (line, column) {
        (Some(l), Some(c)) => format!("not valid URDF at line {l}, column {c}: "),
        _ => "not valid URDF: ".to_string(),
    })]
    Parse {
        /// the parser's message
        message: String,
        /// 1-based line, when the XML parser gives it
        line: Option<u32>,
        /// column, when the XML parser gives it
        column: Option<u32>,
    },
    /// The robot has no links.
    #[error("the robot has no <link> elements")]
    NoLinks,
    /// Two links have the same name.
    #[error("link name '{link}' is used twice: rename one")]
    DuplicateLink {
        /// the name
        link: String,
    },
    /// Two joints have the same name.
    #[error("joint name '{joint}' is used twice: rename one")]
    DuplicateJoint {
        /// the name
        joint: String,
    },
    /// A joint names a link that does not exist.
    #[error("joint '{joint}' has {role} link '{link}', which is not a <link> of the robot")]
    UnknownJointLink {
        /// the joint
        joint: String,
        /// "parent" or "child"
        role: &'static str,
        /// the missing link
        link: String,
    },
    /// A link is the child of two joints.
    #[error("link '{link}' is the child of two joints, '{first}' and '{second}': a URDF is a tree")]
    SecondParent {
        /// the link
        link: String,
        /// the first joint
        first: String,
        /// the second joint
        second: String,
    },
    /// Not exactly one root link.
    #[error("the robot has {} root links ({}): a URDF is a tree with one root", .roots.len(), list(.roots))]
    Roots {
        /// the links without a parent joint
        roots: Vec<String>,
    },
    /// The joints form a cycle.
    #[error("the joints form a cycle through link '{link}': a URDF is a tree")]
    Cycle {
        /// a link on the cycle
        link: String,
    },
    /// A base or tip link that does not exist.
    #[error("{role} link '{link}' is not in the robot; links: {}", list(.links))]
    UnknownLink {
        /// base or tip
        role: LinkRole,
        /// the name given
        link: String,
        /// every link of the robot
        links: Vec<String>,
    },
    /// The tip does not hang below the base.
    #[error("tip link '{tip}' is not below base link '{base}': choose a base among its ancestors ({})", list(.ancestors))]
    TipNotBelowBase {
        /// the tip
        tip: String,
        /// the base
        base: String,
        /// the tip's ancestors, nearest first
        ancestors: Vec<String>,
    },
    /// No leaf below the base is reached through a moving joint.
    #[error(
        "no leaf link below base link '{base}' is reached through a moving joint: the arm has no joints to move"
    )]
    NoLeaf {
        /// the base
        base: String,
    },
    /// Several leaves could be the tip.
    #[error("the tip is ambiguous: leaves {} are reached through moving joints; choose one with --tip", list(.leaves))]
    AmbiguousTip {
        /// the candidate leaves
        leaves: Vec<String>,
    },
    /// A joint type that cannot be part of the chain.
    #[error(
        "joint '{joint}' on the chain from base to tip is {joint_type}: only revolute, continuous, prismatic and fixed joints can be on it (choose another base or tip)"
    )]
    UnsupportedJoint {
        /// the joint
        joint: String,
        /// "floating", "planar" or "spherical"
        joint_type: &'static str,
    },
    /// No moving joint between base and tip.
    #[error("there is no moving joint between base link '{base}' and tip link '{tip}'")]
    NoMovingJoints {
        /// the base
        base: String,
        /// the tip
        tip: String,
    },
    /// More moving joints than the chain supports.
    #[error("the chain has {} moving joints ({}), at most {max} are supported: choose a nearer tip or a farther base", .joints.len(), list(.joints))]
    TooManyJoints {
        /// the moving joints on the chain
        joints: Vec<String>,
        /// the limit
        max: usize,
    },
    /// A `<mimic>` naming a joint that does not exist.
    #[error(
        "joint '{joint}' mimics joint '{mimicked}', which is not a <joint> of the robot: fix the name in its <mimic> or remove the <mimic>"
    )]
    UnknownMimic {
        /// the joint with the `<mimic>`
        joint: String,
        /// the joint its `<mimic>` names
        mimicked: String,
    },
    /// A mimic joint on the chain whose limits, mapped onto the joint it
    /// follows, leave that joint no range.
    #[error(
        "joint '{joint}' on the chain from base to tip mimics joint '{mimicked}', but within both joints' <limit>s they cannot move together ('{mimicked}' would need {lower} ≤ q ≤ {upper}): fix a <limit> or the <mimic>"
    )]
    MimicOnChain {
        /// the mimic joint on the chain
        joint: String,
        /// the joint it mimics
        mimicked: String,
        /// the range the mimicked joint is left with, empty
        lower: f64,
        /// its upper end
        upper: f64,
    },
    /// A `<mimic>` whose multiplier is zero or not finite, or whose offset
    /// is not finite.
    #[error(
        "joint '{joint}' mimics joint '{mimicked}' with multiplier {multiplier} and offset {offset}: both must be finite and the multiplier nonzero (a joint that does not move is type=\"fixed\")"
    )]
    BadMimic {
        /// the joint with the `<mimic>`
        joint: String,
        /// the joint it names
        mimicked: String,
        /// its multiplier (1 when absent)
        multiplier: f64,
        /// its offset (0 when absent)
        offset: f64,
    },
    /// Joints that mimic each other in a circle.
    #[error("the <mimic>s of joints {} form a cycle: each follows the next, none moves by itself; remove one <mimic>", list(.joints))]
    MimicCycle {
        /// the joints of the cycle, in order
        joints: Vec<String>,
    },
    /// A moving joint with a zero or non-finite axis.
    #[error("joint '{joint}' has axis {axis:?}: it must be a finite non-zero vector")]
    BadAxis {
        /// the joint
        joint: String,
        /// the axis given
        axis: [f64; 3],
    },
    /// A revolute or prismatic joint without `<limit>`.
    #[error(
        "joint '{joint}' is {joint_type} but has no <limit lower upper velocity>: add one, or make it continuous"
    )]
    MissingLimits {
        /// the joint
        joint: String,
        /// "revolute" or "prismatic"
        joint_type: &'static str,
    },
    /// Limits with lower > upper, NaN, or a negative velocity.
    #[error(
        "joint '{joint}' has limits lower {lower}, upper {upper}, velocity {velocity}: they must satisfy lower ≤ upper and velocity ≥ 0"
    )]
    BadLimits {
        /// the joint
        joint: String,
        /// lower limit
        lower: f64,
        /// upper limit
        upper: f64,
        /// velocity limit
        velocity: f64,
    },
    /// A number that must be finite is not.
    #[error("{element} is not finite: {values:?}")]
    NonFinite {
        /// which element, e.g. "the `<origin>` of joint 'j1'"
        element: String,
        /// the values given
        values: Vec<f64>,
    },
    /// A negative mass.
    #[error(
        "link '{link}' has mass {value}: a mass must be finite and ≥ 0 (leave out <inertial> for a massless link)"
    )]
    BadMass {
        /// the link
        link: String,
        /// the mass given
        value: f64,
    },
    /// An inertia that is not positive semidefinite.
    #[error("link '{link}' has inertia ixx {} ixy {} ixz {} iyy {} iyz {} izz {}: it is not positive semidefinite (a principal minor is {minor:e})", .inertia[0], .inertia[1], .inertia[2], .inertia[3], .inertia[4], .inertia[5])]
    BadInertia {
        /// the link
        link: String,
        /// ixx, ixy, ixz, iyy, iyz, izz as given
        inertia: [f64; 6],
        /// the most negative principal minor
        minor: f64,
    },
    /// A link's inertial overflows once moved into the frame of the chain
    /// body it belongs to (and merged with the links there).
    #[error(
        "the {what} of link '{link}' is not finite once moved into the body of joint '{joint}': a length, mass or inertia is too large; use SI units and realistic values"
    )]
    BodyOverflow {
        /// the link
        link: String,
        /// the moving joint whose body the link belongs to
        joint: String,
        /// "mass", "centre of mass" or "inertia"
        what: &'static str,
    },
    /// The chain's kinematics or dynamics overflow at the neutral posture.
    #[error(
        "the {what} is not finite at the neutral posture: a length, mass or inertia is too large; use SI units and realistic values"
    )]
    Overflow {
        /// "reach", "tip position", "mass matrix" or "gravity torque"
        what: &'static str,
    },
    /// The kinematic chain was rejected.
    #[error("{0}")]
    Chain(SpatialError),
    /// The bodies were rejected.
    #[error("{0}")]
    Bodies(RigidBodyError),
    /// The mimic joints' map from coordinates to joints was rejected (a
    /// multiplier composed along a chain of mimics overflowed, say).
    #[error("the mimic joints on the chain: {0}")]
    Coupling(CouplingError),
}

impl UrdfErrorKind {
    /// This error about the input `path`.
    pub fn at(self, path: &str) -> UrdfError {
        UrdfError {
            path: path.to_string(),
            kind: self,
        }
    }
}

/// Reads "Line: N, Column: M" out of a parser message (RustyXML's format).
pub(crate) fn line_column(message: &str) -> (Option<u32>, Option<u32>) {
    let grab = |key: &str| {
        let at = message.find(key)? + key.len();
        let digits: String = message[at..]
            .trim_start()
            .chars()
            .take_while(|c| c.is_ascii_digit())
            .collect();
        digits.parse().ok()
    };
    (grab("Line:"), grab("Column:"))
}

/// The 1-based line and column of byte offset `at` of `text`.
pub(crate) fn position(text: &str, at: usize) -> (u32, u32) {
    let mut at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (
        u32::try_from(line).unwrap_or(u32::MAX),
        u32::try_from(column).unwrap_or(u32::MAX),
    )
}
