//! Chain extraction (docs/SPATIAL.md) and the errors of bad input.

use cyclik_kinematics::{JointKind, TaskSpace};
use cyclik_urdf::{ChainOptions, LinkRole, MAX_DEPTH, Robot, UrdfErrorKind};
use proptest::prelude::*;

use crate::common::{PANDA, UR5, nested, panda, toy};

#[test]
fn the_toy_chain_folds_fixed_joints_and_locks_the_side_joint() {
    let r = Robot::from_str(&toy("", "continuous"), &ChainOptions::tip("l4")).unwrap();
    assert_eq!(r.joint_names(), ["j1", "j2", "j3"]);
    assert_eq!(r.locked_joints(), ["finger"]);
    assert_eq!(
        r.chain().kinds(),
        [
            JointKind::Revolute,
            JointKind::Prismatic,
            JointKind::Revolute
        ]
    );
    assert_eq!(r.base(), "base");
    // the axis (0 0 2) is normalised; continuous joints have no limits
    assert_eq!(r.chain().axes()[0], [0.0, 0.0, 1.0]);
    assert!(r.limits()[2].is_none());
    // 0 clamped 5 % of the range inside [0.5, 1]
    assert_eq!(r.neutral(), [0.525, 0.0, 0.0]);
    assert_eq!(r.limit_violation(&[0.0, 0.3, 7.0]), 0.5);
    // the fixed joint's origin is part of j2's placement
    let p = r.chain().placements()[1].translation;
    assert!((p[0] - 0.4).abs() < 1e-15 && p[1].abs() < 1e-15);
    // body 1 carries l1, l2 and the side link: 3.25 kg; body 2 (l3) is massless
    let masses: Vec<f64> = r.bodies().bodies().iter().map(|b| b.mass).collect();
    assert_eq!(masses, [3.25, 0.0, 0.5]);
    // the tip is l4's origin: at q = 0, base → (0 0 .3) → (.4 0 0) → Ry(.5)(0 .2 0)
    let x = r.chain().position(&[0.0, 0.0, 0.0]);
    assert!((x[0] - 0.4).abs() < 1e-15 && (x[1] - 0.2).abs() < 1e-15 && (x[2] - 0.3).abs() < 1e-15);
    // the tip stays within 0.4 + 0.2 (offsets after j1) + 0.2 (j2's travel) of j1's origin
    // (an upper bound: the offsets do not line up)
    let (centre, reach) = r.reach_ball();
    assert_eq!(centre, [0.0, 0.0, 0.3]);
    assert!((reach - 0.8).abs() < 1e-15, "{reach}");
    for q in [
        [0.5, -0.2, 0.0],
        [0.7, 0.2, 1.0],
        [1.0, 0.2, -2.0],
        [0.6, -0.1, 3.0],
    ] {
        let x = r.chain().position(&q);
        let d = (0..3)
            .map(|k| (x[k] - centre[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(d <= reach, "{q:?}: {d}");
    }
}

#[test]
fn the_default_tip_is_the_only_leaf_behind_moving_joints() {
    // with the side link hanging off a fixed joint and the arm's end a leaf,
    // only l4 is reached through moving joints once 'finger' is fixed to the base
    let text = toy("", "continuous").replace(
        r#"<joint name="finger" type="revolute"><parent link="l1"/>"#,
        r#"<joint name="finger" type="fixed"><parent link="base"/>"#,
    );
    let r = Robot::from_str(&text, &ChainOptions::default()).unwrap();
    assert_eq!(r.tip(), "l4");
    // with the finger moving, two leaves qualify
    let e = Robot::from_str(&toy("", "continuous"), &ChainOptions::default()).unwrap_err();
    assert_eq!(
        e.kind,
        UrdfErrorKind::AmbiguousTip {
            leaves: vec!["l4".into(), "side".into()]
        }
    );
}

#[test]
fn the_panda_tip_never_leaves_its_reach_ball() {
    let r = panda(&ChainOptions::tip("panda_hand_tcp")).unwrap();
    let (centre, reach) = r.reach_ball();
    assert_eq!(centre, [0.0, 0.0, 0.333]);
    assert!((1.0..1.1).contains(&reach), "{reach}");
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut unit = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut farthest: f64 = 0.0;
    for _ in 0..2000 {
        let q: Vec<f64> = r
            .limits()
            .iter()
            .map(|l| {
                let l = l.unwrap();
                l.lower + (l.upper - l.lower) * unit()
            })
            .collect();
        let x = r.chain().position(&q);
        let d = (0..3)
            .map(|k| (x[k] - centre[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(d <= reach, "{q:?}: {d} > {reach}");
        farthest = farthest.max(d);
    }
    // and the bound is not loose by much
    assert!(farthest > 0.8 * reach, "{farthest} of {reach}");
}

#[test]
fn panda_default_tip_is_ambiguous_and_lists_the_leaves() {
    let e = panda(&ChainOptions::default()).unwrap_err();
    let msg = e.to_string();
    assert!(msg.starts_with("panda.urdf: the tip is ambiguous"), "{msg}");
    assert!(msg.contains("'panda_hand_tcp', 'panda_leftfinger', 'panda_rightfinger'"));
    assert!(msg.contains("--tip"));
}

#[test]
fn unknown_links_are_named_with_the_links_there_are() {
    let e = panda(&ChainOptions::tip("foo")).unwrap_err();
    match &e.kind {
        UrdfErrorKind::UnknownLink { role, link, links } => {
            assert_eq!(*role, LinkRole::Tip);
            assert_eq!(link, "foo");
            assert_eq!(links.len(), 13);
        }
        k => panic!("{k:?}"),
    }
    assert!(
        e.to_string()
            .starts_with("panda.urdf: tip link 'foo' is not in the robot; links: 'panda_link0'")
    );
    let opts = ChainOptions {
        base: Some("nope".into()),
        ..ChainOptions::tip("panda_hand")
    };
    assert!(
        panda(&opts)
            .unwrap_err()
            .to_string()
            .contains("base link 'nope'")
    );
}

#[test]
fn a_base_above_the_root_or_beside_the_tip_is_refused() {
    let opts = ChainOptions {
        base: Some("panda_leftfinger".into()),
        ..ChainOptions::tip("panda_hand")
    };
    let e = panda(&opts).unwrap_err();
    assert!(
        matches!(e.kind, UrdfErrorKind::TipNotBelowBase { .. }),
        "{e}"
    );
    assert!(e.to_string().contains("'panda_link8'"));
}

#[test]
fn a_base_inside_the_arm_shortens_the_chain() {
    let opts = ChainOptions {
        base: Some("shoulder_link".into()),
        ..ChainOptions::tip("tool0")
    };
    let r = Robot::from_str(UR5, &opts).unwrap();
    assert_eq!(r.dof(), 5);
    assert_eq!(r.joint_names()[0], "shoulder_lift_joint");
    let r = Robot::from_str(UR5, &ChainOptions::tip("tool0"))
        .unwrap()
        .with_task(TaskSpace::Position);
    assert_eq!(r.chain().task_dim(), 3);
}

#[test]
fn floating_and_planar_joints_on_the_chain_are_refused() {
    for t in ["floating", "planar"] {
        let e = Robot::from_str(&toy("", t), &ChainOptions::tip("l4")).unwrap_err();
        assert!(
            matches!(&e.kind, UrdfErrorKind::UnsupportedJoint { joint, .. } if joint == "j3"),
            "{e}"
        );
        assert!(e.to_string().contains(t));
    }
    // off the chain they are locked like any other joint
    let r = Robot::from_str(&toy("", "floating"), &ChainOptions::tip("l3")).unwrap();
    assert_eq!(r.dof(), 2);
}

#[test]
fn bad_inertials_are_named() {
    let neg = toy("", "continuous").replace(r#"<mass value="0.5"/>"#, r#"<mass value="-0.5"/>"#);
    let e = Robot::from_str(&neg, &ChainOptions::tip("l4")).unwrap_err();
    assert_eq!(
        e.kind,
        UrdfErrorKind::BadMass {
            link: "l4".into(),
            value: -0.5
        }
    );
    assert!(e.to_string().contains("link 'l4' has mass -0.5"));
    let indefinite = toy("", "continuous").replace(r#"ixy="0.01""#, r#"ixy="0.2""#);
    let e = Robot::from_str(&indefinite, &ChainOptions::tip("l4")).unwrap_err();
    assert!(
        matches!(&e.kind, UrdfErrorKind::BadInertia { link, .. } if link == "l2"),
        "{e}"
    );
    let nan =
        toy("", "continuous").replace(r#"<origin xyz="0 0.2 0"/>"#, r#"<origin xyz="0 NaN 0"/>"#);
    assert!(Robot::from_str(&nan, &ChainOptions::tip("l4")).is_err());
}

/// A link with an indefinite inertia (the antennas of TIAGo's stock URDF),
/// fixed by joint 'mount' to `parent`.
fn antenna(parent: &str) -> String {
    format!(
        r#"<link name="antenna"><inertial><mass value="0.000001"/>
    <inertia ixx="0.00000002371" ixy="0.00000006119" ixz="0.00000001179" iyy="0.00000002833" iyz="0.00000000774" izz="0.00000003849"/></inertial></link>
  <joint name="mount" type="fixed"><parent link="{parent}"/><child link="antenna"/><origin xyz="0 0 0.1"/></joint>"#
    )
}

#[test]
fn a_bad_inertial_on_a_dropped_link_is_a_warning_on_the_chain_an_error() {
    let opts = ChainOptions::tip("l4");
    // fixed to the base: dropped, loads with one warning naming the link and its inertia
    let r = Robot::from_str_named(&toy(&antenna("base"), "continuous"), "toy.urdf", &opts).unwrap();
    let clean = Robot::from_str(&toy("", "continuous"), &opts).unwrap();
    assert_eq!(r.bodies(), clean.bodies());
    assert!(clean.warnings().is_empty());
    let [w] = r.warnings() else {
        panic!("{:?}", r.warnings())
    };
    assert!(!w.contains('\n'), "{w}");
    for needle in [
        "toy.urdf: link 'antenna' has inertia ixx 0.00000002371 ixy 0.00000006119",
        "not positive semidefinite",
        "ignored: link 'antenna' is fixed to base link 'base'",
        "fix its <inertial>",
    ] {
        assert!(w.contains(needle), "{needle:?} not in {w}");
    }
    // merged into a chain body (fixed to l1), or the tip itself: refused
    let bad = |e: cyclik_urdf::UrdfError| {
        assert!(
            matches!(&e.kind, UrdfErrorKind::BadInertia { link, minor, .. } if link == "antenna" && *minor < 0.0),
            "{e}"
        )
    };
    bad(Robot::from_str(&toy(&antenna("l1"), "continuous"), &opts).unwrap_err());
    bad(Robot::from_str(
        &toy(&antenna("l4"), "continuous"),
        &ChainOptions::tip("antenna"),
    )
    .unwrap_err());
    // above a base given inside the arm: dropped too
    let mut inside = ChainOptions::tip("l4");
    inside.base = Some("l2".into());
    let r = Robot::from_str(&toy(&antenna("l1"), "continuous"), &inside).unwrap();
    assert_eq!(r.joint_names(), ["j2", "j3"]);
    let [w] = r.warnings() else {
        panic!("{:?}", r.warnings())
    };
    assert!(
        w.contains("link 'antenna' is not below base link 'l2'"),
        "{w}"
    );
    // a negative mass fixed to the base is a warning as well
    let neg = toy(&antenna("base"), "continuous")
        .replace(r#"<mass value="0.000001"/>"#, r#"<mass value="-1"/>"#);
    let r = Robot::from_str(&neg, &opts).unwrap();
    assert!(
        r.warnings()[0].contains("link 'antenna' has mass -1"),
        "{:?}",
        r.warnings()
    );
}

#[test]
fn structural_errors() {
    let dup = toy(r#"<link name="l3"/>"#, "continuous");
    let e = Robot::from_str(&dup, &ChainOptions::tip("l4")).unwrap_err();
    assert_eq!(e.kind, UrdfErrorKind::DuplicateLink { link: "l3".into() });
    let orphan = toy(r#"<link name="loose"/>"#, "continuous");
    let e = Robot::from_str(&orphan, &ChainOptions::tip("l4")).unwrap_err();
    assert!(
        matches!(&e.kind, UrdfErrorKind::Roots { roots } if roots.len() == 2),
        "{e}"
    );
    let missing = toy(
        r#"<joint name="bad" type="fixed"><parent link="l4"/><child link="ghost"/></joint>"#,
        "continuous",
    );
    let e = Robot::from_str(&missing, &ChainOptions::tip("l4")).unwrap_err();
    assert!(e.to_string().contains("child link 'ghost'"), "{e}");
    let nolimit = toy("", "continuous").replace(
        r#"<limit lower="-0.2" upper="0.2" velocity="1" effort="1"/>"#,
        "",
    );
    let e = Robot::from_str(&nolimit, &ChainOptions::tip("l4")).unwrap_err();
    assert!(matches!(e.kind, UrdfErrorKind::MissingLimits { .. }), "{e}");
    let fixed_only = ChainOptions {
        base: Some("l1".into()),
        ..ChainOptions::tip("l2")
    };
    let e = Robot::from_str(&toy("", "continuous"), &fixed_only).unwrap_err();
    assert!(
        matches!(e.kind, UrdfErrorKind::NoMovingJoints { .. }),
        "{e}"
    );
}

#[test]
fn xml_errors_carry_line_and_column() {
    let text = "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n";
    let e = Robot::from_str(text, &ChainOptions::default()).unwrap_err();
    match &e.kind {
        UrdfErrorKind::Parse { line, column, .. } => {
            assert_eq!(*line, Some(3), "{e}");
            assert!(column.is_some());
        }
        k => panic!("{k:?}"),
    }
    assert!(
        e.to_string()
            .starts_with("<string>: not valid URDF at line 3"),
        "{e}"
    );
    let e = Robot::from_file("/nonexistent/arm.urdf", &ChainOptions::default()).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("/nonexistent/arm.urdf: cannot read the file"),
        "{e}"
    );
}

/// Mangles the Panda's text: cut a span, duplicate one, or overwrite one
/// with a nasty token.
fn mangle(text: &str, op: u8, at: usize, len: usize, token: usize) -> String {
    const TOKENS: [&str; 12] = [
        "",
        "nan",
        "-1",
        "1e400",
        "<",
        ">",
        "\"",
        "<link name=\"x\"/>",
        "type=\"floating\"",
        "&amp;",
        "1e308",
        "-1e300",
    ];
    let b = text.as_bytes();
    let at = at % b.len();
    let end = (at + len).min(b.len());
    let mut out = Vec::with_capacity(b.len() + 64);
    out.extend_from_slice(&b[..at]);
    match op % 3 {
        0 => {}
        1 => {
            out.extend_from_slice(&b[at..end]);
            out.extend_from_slice(&b[at..end]);
        }
        _ => out.extend_from_slice(TOKENS[token % TOKENS.len()].as_bytes()),
    }
    out.extend_from_slice(&b[end..]);
    String::from_utf8_lossy(&out).into_owned()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn mangled_urdf_never_panics(
        edits in prop::collection::vec((0u8..3, 0usize..100_000, 0usize..40, 0usize..10), 1..4),
        tip in prop::sample::select(vec![None, Some("panda_hand_tcp"), Some("panda_link3")]),
    ) {
        let mut text = PANDA.to_string();
        for (op, at, len, token) in edits {
            text = mangle(&text, op, at, len, token);
        }
        let opts = ChainOptions { tip: tip.map(String::from), ..ChainOptions::default() };
        if let Ok(r) = Robot::from_str(&text, &opts) {
            // whatever was accepted must evaluate to finite numbers
            let q = r.neutral().to_vec();
            let f = r.chain().frames(&q);
            let (m, _) = r.bodies().mass_and_bias_in(&f, &q);
            prop_assert!(m.iter().flatten().all(|v| v.is_finite()));
        }
    }
}

/// What may follow the root element, and whether it is a second root.
const TRAILERS: [(&str, bool); 7] = [
    ("", false),
    ("\n", false),
    ("<!-- c -->", false),
    ("<?pi x?>", false),
    ("<x/>", true),
    ("<robot name=\"b\"/>", true),
    ("<!-- c --><a><b/></a>", true),
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn nesting_depth_and_trailing_content_are_checked(
        depth in 0usize..3 * MAX_DEPTH,
        in_link in any::<bool>(),
        trailer in 0usize..TRAILERS.len(),
    ) {
        let (tail, second_root) = TRAILERS[trailer];
        // the nesting goes under <robot> (depth 1) or under <link name="l3"> (depth 2)
        let text = if in_link {
            toy("", "continuous").replace(
                r#"<link name="l3"/>"#,
                &format!(r#"<link name="l3">{}</link>"#, nested(depth)),
            )
        } else {
            toy(&nested(depth), "continuous")
        } + tail;
        let total = depth + 1 + usize::from(in_link);
        let r = Robot::from_str(&text, &ChainOptions::tip("l4"));
        match r {
            Err(e) if total > MAX_DEPTH => {
                prop_assert!(matches!(e.kind, UrdfErrorKind::TooDeep { .. }), "{}", e)
            }
            Err(e) if second_root => {
                prop_assert!(matches!(e.kind, UrdfErrorKind::SecondRoot { .. }), "{}", e)
            }
            Err(e) => prop_assert!(false, "refused: {}", e),
            Ok(_) => prop_assert!(total <= MAX_DEPTH && !second_root),
        }
    }
}

#[test]
fn a_tool_frame_is_a_fixed_joint_below_the_tip() {
    // the torch of issue 27, tilted: as a URDF link on a fixed joint below
    // panda_hand, and as ChainOptions::tcp on panda_hand
    let (xyz, rpy) = ([0.01, -0.02, 0.15], [0.1, 0.7, -0.3]);
    let mount = format!(
        r#"<link name="torch"/><joint name="torch_mount" type="fixed"><parent link="panda_hand"/><child link="torch"/><origin xyz="{} {} {}" rpy="{} {} {}"/></joint></robot>"#,
        xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]
    );
    let text = PANDA.replace("</robot>", &mount);
    assert_ne!(text, PANDA);
    let link = Robot::from_str(&text, &ChainOptions::tip("torch")).unwrap();
    let tcp = ChainOptions {
        tcp: cyclik_kinematics::Placement::from_xyz_rpy(xyz, rpy),
        ..ChainOptions::tip("panda_hand")
    };
    let tool = Robot::from_str(PANDA, &tcp).unwrap();
    let bare = Robot::from_str(PANDA, &ChainOptions::tip("panda_hand")).unwrap();
    let q = [0.3, -0.5, 0.2, -2.0, 0.4, 1.6, 0.9];
    let qd = [0.5, -0.3, 0.8, 0.2, -0.7, 0.4, 1.1];
    let (a, b, c) = (
        link.chain().tip(&q, &qd),
        tool.chain().tip(&q, &qd),
        bare.chain().tip(&q, &qd),
    );
    let gap = |u: &[f64], v: &[f64]| {
        u.iter()
            .zip(v)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    assert!(gap(&a.position, &b.position) < 1e-15 && gap(&a.position, &c.position) > 0.1);
    assert!(gap(a.rotation.as_flattened(), b.rotation.as_flattened()) < 1e-15);
    assert!(gap(a.jacobian.a.as_flattened(), b.jacobian.a.as_flattened()) < 1e-14);
    assert!(gap(&a.jdot_qd, &b.jdot_qd) < 1e-14);
    // and the tool's point moves with the tip link as a rigid offset
    let offset = cyclik_kinematics::vec3::mul_mv(&c.rotation, &xyz);
    assert!(
        gap(
            &cyclik_kinematics::vec3::add(&c.position, &offset),
            &b.position
        ) < 1e-15
    );
}
