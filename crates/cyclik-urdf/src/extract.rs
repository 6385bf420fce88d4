//! From a parsed URDF tree to the serial chain between base and tip (docs/SPATIAL.md).

use crate::error::{LinkRole, UrdfErrorKind as K};
use crate::{ChainOptions, JointLimits, Robot};
use cyclik_dynamics::{BodySpec, InertiaDefect, RigidBodies, check_inertia};
use cyclik_kinematics::vec3::{self, M3, V3};
use cyclik_kinematics::{JointKind, JointSpec, MAX_DOF, Placement, SpatialChain};
use std::collections::HashMap;
use urdf_rs::JointType;

/// The link tree: indices into `robot.links` and `robot.joints`.
struct Tree<'a> {
    urdf: &'a urdf_rs::Robot,
    index: HashMap<&'a str, usize>,
    /// joint whose child each link is
    parent: Vec<Option<usize>>,
    /// (joint, child link) pairs of each link
    children: Vec<Vec<(usize, usize)>>,
}

fn joint_type_name(t: &JointType) -> &'static str {
    match t {
        JointType::Revolute => "revolute",
        JointType::Continuous => "continuous",
        JointType::Prismatic => "prismatic",
        JointType::Fixed => "fixed",
        JointType::Floating => "floating",
        JointType::Planar => "planar",
        JointType::Spherical => "spherical",
    }
}

fn moves(t: &JointType) -> bool {
    matches!(
        t,
        JointType::Revolute | JointType::Continuous | JointType::Prismatic
    )
}

fn finite(element: impl FnOnce() -> String, values: &[f64]) -> Result<(), K> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(K::NonFinite {
            element: element(),
            values: values.to_vec(),
        })
    }
}

fn pose(p: &urdf_rs::Pose, element: impl FnOnce() -> String) -> Result<Placement, K> {
    let (xyz, rpy) = (p.xyz.0, p.rpy.0);
    finite(element, &[xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]])?;
    Ok(Placement::from_xyz_rpy(xyz, rpy))
}

impl<'a> Tree<'a> {
    fn new(urdf: &'a urdf_rs::Robot) -> Result<Self, K> {
        if urdf.links.is_empty() {
            return Err(K::NoLinks);
        }
        let mut index = HashMap::new();
        for (i, l) in urdf.links.iter().enumerate() {
            if index.insert(l.name.as_str(), i).is_some() {
                return Err(K::DuplicateLink {
                    link: l.name.clone(),
                });
            }
        }
        let mut names = HashMap::new();
        let mut parent: Vec<Option<usize>> = vec![None; urdf.links.len()];
        let mut children = vec![Vec::new(); urdf.links.len()];
        for (j, joint) in urdf.joints.iter().enumerate() {
            if names.insert(joint.name.as_str(), j).is_some() {
                return Err(K::DuplicateJoint {
                    joint: joint.name.clone(),
                });
            }
            let find = |role: &'static str, link: &str| {
                index.get(link).copied().ok_or_else(|| K::UnknownJointLink {
                    joint: joint.name.clone(),
                    role,
                    link: link.to_string(),
                })
            };
            let p = find("parent", &joint.parent.link)?;
            let c = find("child", &joint.child.link)?;
            if let Some(first) = parent[c] {
                return Err(K::SecondParent {
                    link: joint.child.link.clone(),
                    first: urdf.joints[first].name.clone(),
                    second: joint.name.clone(),
                });
            }
            parent[c] = Some(j);
            children[p].push((j, c));
        }
        for joint in &urdf.joints {
            if let Some(m) = &joint.mimic
                && !names.contains_key(m.joint.as_str())
            {
                return Err(K::UnknownMimic {
                    joint: joint.name.clone(),
                    mimicked: m.joint.clone(),
                });
            }
        }
        let roots: Vec<String> = (0..urdf.links.len())
            .filter(|&i| parent[i].is_none())
            .map(|i| urdf.links[i].name.clone())
            .collect();
        if roots.len() != 1 {
            return Err(K::Roots { roots });
        }
        Ok(Self {
            urdf,
            index,
            parent,
            children,
        })
    }

    fn name(&self, link: usize) -> &str {
        &self.urdf.links[link].name
    }

    fn parent_link(&self, link: usize) -> Option<(usize, usize)> {
        self.parent[link].map(|j| (j, self.index[self.urdf.joints[j].parent.link.as_str()]))
    }

    fn lookup(&self, role: LinkRole, name: &str) -> Result<usize, K> {
        self.index.get(name).copied().ok_or_else(|| K::UnknownLink {
            role,
            link: name.to_string(),
            links: self.urdf.links.iter().map(|l| l.name.clone()).collect(),
        })
    }

    /// The links below `base` in depth-first order, each with whether its
    /// path from the base passes a moving joint; a cycle is an error.
    fn below(&self, base: usize) -> Result<Vec<(usize, bool)>, K> {
        let mut seen = vec![false; self.urdf.links.len()];
        let mut out = Vec::new();
        let mut stack = vec![(base, false)];
        while let Some((l, moved)) = stack.pop() {
            if seen[l] {
                return Err(K::Cycle {
                    link: self.name(l).to_string(),
                });
            }
            seen[l] = true;
            out.push((l, moved));
            for &(j, c) in self.children[l].iter().rev() {
                stack.push((c, moved || moves(&self.urdf.joints[j].joint_type)));
            }
        }
        Ok(out)
    }

    /// The default tip: the only leaf below the base reached through a moving joint.
    fn default_tip(&self, base: usize) -> Result<usize, K> {
        let leaves: Vec<usize> = self
            .below(base)?
            .into_iter()
            .filter(|&(l, moved)| moved && self.children[l].is_empty())
            .map(|(l, _)| l)
            .collect();
        match leaves.len() {
            0 => Err(K::NoLeaf {
                base: self.name(base).to_string(),
            }),
            1 => Ok(leaves[0]),
            _ => Err(K::AmbiguousTip {
                leaves: leaves.iter().map(|&l| self.name(l).to_string()).collect(),
            }),
        }
    }

    /// The joints from base to tip, in that order.
    fn path(&self, base: usize, tip: usize) -> Result<Vec<usize>, K> {
        let mut joints = Vec::new();
        let mut ancestors = Vec::new();
        let mut at = tip;
        while at != base {
            match self.parent_link(at) {
                Some((j, p)) if joints.len() <= self.urdf.links.len() => {
                    joints.push(j);
                    ancestors.push(self.name(p).to_string());
                    at = p;
                }
                Some(_) => {
                    return Err(K::Cycle {
                        link: self.name(tip).to_string(),
                    });
                }
                None => {
                    return Err(K::TipNotBelowBase {
                        tip: self.name(tip).to_string(),
                        base: self.name(base).to_string(),
                        ancestors,
                    });
                }
            }
        }
        joints.reverse();
        Ok(joints)
    }
}

/// A link's inertial as (mass, centre of mass, inertia about it) in the link frame.
fn inertial(link: &urdf_rs::Link) -> Result<(f64, V3<f64>, M3<f64>), K> {
    let i = &link.inertial;
    let m = i.mass.value;
    if !(m.is_finite() && m >= 0.0) {
        return Err(K::BadMass {
            link: link.name.clone(),
            value: m,
        });
    }
    let t = &i.inertia;
    let six = [t.ixx, t.ixy, t.ixz, t.iyy, t.iyz, t.izz];
    finite(|| format!("the <inertia> of link '{}'", link.name), &six)?;
    let local = [
        [t.ixx, t.ixy, t.ixz],
        [t.ixy, t.iyy, t.iyz],
        [t.ixz, t.iyz, t.izz],
    ];
    match check_inertia(&local) {
        Ok(()) => {}
        Err(InertiaDefect::Negative(minor)) => {
            return Err(K::BadInertia {
                link: link.name.clone(),
                inertia: six,
                minor,
            });
        }
        Err(_) => {
            return Err(K::NonFinite {
                element: format!("the <inertia> of link '{}'", link.name),
                values: six.to_vec(),
            });
        }
    }
    let frame = pose(&i.origin, || {
        format!("the <inertial><origin> of link '{}'", link.name)
    })?;
    let r = frame.rotation;
    let rot = vec3::mul_mm(&vec3::mul_mm(&r, &local), &vec3::transpose(&r));
    Ok((m, frame.translation, rot))
}

/// Moves an inertial from a link frame into a body frame by `to_body`.
fn place(to_body: &Placement, (m, c, i): (f64, V3<f64>, M3<f64>)) -> BodySpec {
    let r = to_body.rotation;
    BodySpec {
        mass: m,
        com: to_body.apply(&c),
        inertia: vec3::mul_mm(&vec3::mul_mm(&r, &i), &vec3::transpose(&r)),
    }
}

/// The sum of two rigid bodies in the same frame (parallel-axis theorem,
/// written with the offset between their centres, as Pinocchio does).
fn merge(a: &BodySpec, b: &BodySpec) -> BodySpec {
    let m = a.mass + b.mass;
    if m == 0.0 {
        let mut i = a.inertia;
        for r in 0..3 {
            for c in 0..3 {
                i[r][c] += b.inertia[r][c];
            }
        }
        return BodySpec {
            mass: 0.0,
            com: a.com,
            inertia: i,
        };
    }
    let (wa, wb) = (a.mass / m, b.mass / m);
    let com = [
        wa * a.com[0] + wb * b.com[0],
        wa * a.com[1] + wb * b.com[1],
        wa * a.com[2] + wb * b.com[2],
    ];
    let d = vec3::sub(&a.com, &b.com);
    let mu = a.mass * wb; // m_a m_b / m
    let d2 = vec3::dot(&d, &d);
    let mut i = [[0.0; 3]; 3];
    for r in 0..3 {
        for c in 0..3 {
            let delta = if r == c { d2 } else { 0.0 };
            i[r][c] = a.inertia[r][c] + b.inertia[r][c] + mu * (delta - d[r] * d[c]);
        }
    }
    BodySpec {
        mass: m,
        com,
        inertia: i,
    }
}

/// Builds the [`Robot`] from a parsed URDF.
pub(crate) fn extract(urdf: &urdf_rs::Robot, options: &ChainOptions) -> Result<Robot, K> {
    let tree = Tree::new(urdf)?;
    // only the inertials that enter the chain's bodies must be valid; a bad
    // one on a dropped link is a warning
    let inertials: Vec<Result<_, K>> = urdf.links.iter().map(inertial).collect();
    let root = (0..urdf.links.len())
        .find(|&i| tree.parent[i].is_none())
        .unwrap_or(0);
    let base = match &options.base {
        Some(name) => tree.lookup(LinkRole::Base, name)?,
        None => root,
    };
    let tip = match &options.tip {
        Some(name) => tree.lookup(LinkRole::Tip, name)?,
        None => tree.default_tip(base)?,
    };
    let path = tree.path(base, tip)?;
    let moving: Vec<usize> = path
        .iter()
        .copied()
        .filter(|&j| moves(&urdf.joints[j].joint_type))
        .collect();
    if moving.is_empty() {
        return Err(K::NoMovingJoints {
            base: tree.name(base).to_string(),
            tip: tree.name(tip).to_string(),
        });
    }
    if moving.len() > MAX_DOF {
        return Err(K::TooManyJoints {
            joints: moving
                .iter()
                .map(|&j| urdf.joints[j].name.clone())
                .collect(),
            max: MAX_DOF,
        });
    }
    // the chain: fixed joints fold into the next placement (or the tip's)
    let mut specs = Vec::new();
    let mut limits = Vec::new();
    let mut body_of_joint = HashMap::new();
    let mut acc = Placement::identity();
    for &j in &path {
        let joint = &urdf.joints[j];
        let origin = pose(&joint.origin, || {
            format!("the <origin> of joint '{}'", joint.name)
        })?;
        let kind = match joint.joint_type {
            JointType::Revolute | JointType::Continuous => JointKind::Revolute,
            JointType::Prismatic => JointKind::Prismatic,
            JointType::Fixed => {
                acc = acc.then(&origin);
                composed_finite(&acc, joint)?;
                continue;
            }
            ref other => {
                return Err(K::UnsupportedJoint {
                    joint: joint.name.clone(),
                    joint_type: joint_type_name(other),
                });
            }
        };
        let a = joint.axis.xyz.0;
        let norm = vec3::dot(&a, &a).sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(K::BadAxis {
                joint: joint.name.clone(),
                axis: a,
            });
        }
        let axis = if (norm - 1.0).abs() <= 1e-15 {
            a
        } else {
            [a[0] / norm, a[1] / norm, a[2] / norm]
        };
        limits.push(joint_limits(joint)?);
        body_of_joint.insert(j, specs.len());
        let placement = acc.then(&origin);
        composed_finite(&placement, joint)?;
        specs.push(JointSpec {
            kind,
            placement,
            axis,
        });
        acc = Placement::identity();
    }
    // the coordinates: the chain's joints that mimic none; a mimic joint
    // follows one of them, or is held when what it mimics is off the chain
    let (coupling, coordinates, limits) = crate::mimic::couple(urdf, &moving, &limits)?;
    if coordinates.is_empty() {
        return Err(K::NoMovingJoints {
            base: tree.name(base).to_string(),
            tip: tree.name(tip).to_string(),
        });
    }
    // the tool frame, when one is given, is one more fixed placement
    let tool = acc.then(&options.tcp);
    let chain = SpatialChain::new(&specs, tool, options.task)
        .and_then(|c| c.with_coupling(coupling))
        .map_err(K::Chain)?;
    // bodies: every link below the base goes to the chain body it is fixed to
    // (joints off the path locked at 0); links fixed to the base are dropped
    let mut bodies = vec![BodySpec::point(0.0, [0.0; 3]); specs.len()];
    let mut state: Vec<Option<(usize, Placement)>> = vec![None; urdf.links.len()];
    let mut locked = Vec::new();
    let below = tree.below(base)?;
    for &(l, _) in &below {
        if l != base {
            let (j, p) = tree
                .parent_link(l)
                .expect("a link below the base has a parent");
            let joint = &urdf.joints[j];
            state[l] = match body_of_joint.get(&j) {
                Some(&b) => Some((b, Placement::identity())),
                None => {
                    if moves(&joint.joint_type) {
                        locked.push(joint.name.clone());
                    }
                    let origin = pose(&joint.origin, || {
                        format!("the <origin> of joint '{}'", joint.name)
                    })?;
                    state[p].map(|(b, t)| (b, t.then(&origin)))
                }
            };
        }
        if let Some((b, t)) = &state[l] {
            // a huge but finite value can overflow here; name the link
            let overflow = |what| K::BodyOverflow {
                link: tree.name(l).to_string(),
                joint: urdf.joints[moving[*b]].name.clone(),
                what,
            };
            let part = place(t, inertials[l].clone()?);
            body_finite(&part).map_err(overflow)?;
            bodies[*b] = merge(&bodies[*b], &part);
            body_finite(&bodies[*b]).map_err(overflow)?;
        }
    }
    let bodies = RigidBodies::new(&bodies)
        .and_then(|b| b.with_coupling(coupling))
        .map_err(K::Bodies)?;
    let mut is_below = vec![false; urdf.links.len()];
    for &(l, _) in &below {
        is_below[l] = true;
    }
    let base_name = tree.name(base);
    let warnings = (0..urdf.links.len())
        .filter(|&l| state[l].is_none())
        .filter_map(|l| {
            let bad = inertials[l].as_ref().err()?;
            let link = tree.name(l);
            let why = if l == base {
                format!("link '{link}' is the base link")
            } else if is_below[l] {
                format!("link '{link}' is fixed to base link '{base_name}'")
            } else {
                format!("link '{link}' is not below base link '{base_name}'")
            };
            Some(format!(
                "{bad}; ignored: {why} and enters no chain body (fix its <inertial> to use it on a chain)"
            ))
        })
        .collect();
    let neutral: Vec<f64> = limits
        .iter()
        .map(|l: &Option<JointLimits>| {
            // 5 % of the range inside each limit: a seed on a limit lets the
            // seek's first steps leave it (TIAGo's arm_1_joint on [0, 2.75])
            l.map_or(0.0, |l| {
                let pad = 0.05 * (l.upper - l.lower).max(0.0);
                0.0f64.clamp(l.lower + pad, (l.upper - pad).max(l.lower + pad))
            })
        })
        .collect();
    neutral_finite(&chain, &bodies, &neutral)?;
    Ok(Robot {
        name: urdf.name.clone(),
        chain,
        bodies,
        joint_names: coordinates
            .iter()
            .map(|&j| urdf.joints[j].name.clone())
            .collect(),
        limits,
        base: tree.name(base).to_string(),
        tip: tree.name(tip).to_string(),
        neutral,
        locked,
        warnings,
    })
}

/// A placement composed of finite origins can still overflow.
fn composed_finite(p: &Placement, joint: &urdf_rs::Joint) -> Result<(), K> {
    finite(
        || {
            format!(
                "the <origin> of joint '{}' composed with the fixed joints before it",
                joint.name
            )
        },
        &p.translation,
    )
}

/// Which part of a body is not finite.
fn body_finite(b: &BodySpec) -> Result<(), &'static str> {
    if !b.mass.is_finite() {
        Err("mass")
    } else if !b.com.iter().all(|v| v.is_finite()) {
        Err("centre of mass")
    } else if !b.inertia.iter().flatten().all(|v| v.is_finite()) {
        Err("inertia")
    } else {
        Ok(())
    }
}

/// Finite inputs near the f64 limit can still overflow in the kinematics and
/// dynamics: the reach and the neutral posture are checked (values a little
/// smaller may still overflow at other postures).
fn neutral_finite(chain: &SpatialChain, bodies: &RigidBodies, q: &[f64]) -> Result<(), K> {
    let n = q.len();
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    let f = chain.frames(q);
    let check = |ok: bool, what| {
        if ok {
            Ok(())
        } else {
            Err(K::Overflow { what })
        }
    };
    check(chain.reach().is_finite(), "reach")?;
    check(finite(&chain.position(q)), "tip position")?;
    let m = bodies.mass_matrix_in(&f);
    check(m[..n].iter().all(|r| finite(&r[..n])), "mass matrix")?;
    check(
        finite(&bodies.gravity(&f, crate::GRAVITY)[..n]),
        "gravity torque",
    )
}

fn joint_limits(joint: &urdf_rs::Joint) -> Result<Option<JointLimits>, K> {
    let l = &joint.limit;
    let joint_type = match joint.joint_type {
        JointType::Continuous => return Ok(None),
        JointType::Prismatic => "prismatic",
        _ => "revolute",
    };
    if l.lower == 0.0 && l.upper == 0.0 && l.velocity == 0.0 && l.effort == 0.0 {
        return Err(K::MissingLimits {
            joint: joint.name.clone(),
            joint_type,
        });
    }
    if !(l.lower <= l.upper && l.velocity >= 0.0) {
        return Err(K::BadLimits {
            joint: joint.name.clone(),
            lower: l.lower,
            upper: l.upper,
            velocity: l.velocity,
        });
    }
    Ok(Some(JointLimits {
        lower: l.lower,
        upper: l.upper,
        velocity: l.velocity,
    }))
}
