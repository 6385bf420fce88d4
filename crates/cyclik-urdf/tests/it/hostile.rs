//! Hostile input refused before it can harm (issue 25): nesting beyond
//! `MAX_DEPTH`, files over `MAX_FILE_BYTES`, a second root element, mimic
//! joints naming nothing or on the chain, values that overflow, and a
//! byte-order mark that is fine.

use cyclik_urdf::{ChainOptions, MAX_DEPTH, MAX_FILE_BYTES, Robot, UrdfErrorKind};

use crate::common::{PANDA, UR5, nested, panda, toy};

/// A file in the temporary directory, removed on drop.
struct TempFile(std::path::PathBuf);

impl TempFile {
    fn new(tag: &str) -> Self {
        let name = format!("cyclik-urdf-{}-{tag}.urdf", std::process::id());
        Self(std::env::temp_dir().join(name))
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

#[test]
fn deep_nesting_is_refused_without_overflowing_the_stack() {
    let text = format!("<robot name=\"r\">{}</robot>", nested(30_000));
    let e = Robot::from_str(&text, &ChainOptions::default()).unwrap_err();
    assert_eq!(
        e.kind,
        UrdfErrorKind::TooDeep {
            max: MAX_DEPTH,
            line: 1,
            column: 17 + 3 * (MAX_DEPTH as u32 - 1),
        }
    );
    let msg = e.to_string();
    assert!(
        msg.starts_with("<string>: elements nest more than 32 deep at line 1, column"),
        "{msg}"
    );
    // MAX_DEPTH levels, the robot included, pass; one more does not
    let opts = ChainOptions::tip("l4");
    assert!(Robot::from_str(&toy(&nested(MAX_DEPTH - 1), "continuous"), &opts).is_ok());
    let e = Robot::from_str(&toy(&nested(MAX_DEPTH), "continuous"), &opts).unwrap_err();
    assert!(matches!(e.kind, UrdfErrorKind::TooDeep { .. }), "{e}");
    // the real arms are far from the limit
    assert!(Robot::from_str(PANDA, &ChainOptions::tip("panda_hand_tcp")).is_ok());
    assert!(Robot::from_str(UR5, &ChainOptions::tip("tool0")).is_ok());
}

#[test]
fn files_over_the_size_cap_are_refused_unread() {
    // a sparse file one byte over the cap
    let big = TempFile::new("big");
    std::fs::File::create(&big.0)
        .unwrap()
        .set_len(MAX_FILE_BYTES as u64 + 1)
        .unwrap();
    let e = Robot::from_file(&big.0, &ChainOptions::default()).unwrap_err();
    assert_eq!(
        e.kind,
        UrdfErrorKind::TooLarge {
            size: Some(MAX_FILE_BYTES as u64 + 1),
            limit: MAX_FILE_BYTES as u64
        }
    );
    assert!(e.to_string().contains("(64 MiB)"), "{e}");
    assert!(!e.to_string().contains('\n'));
    // a stream without a size is read up to one byte past the cap
    if std::path::Path::new("/dev/zero").exists() {
        let e = Robot::from_file("/dev/zero", &ChainOptions::default()).unwrap_err();
        assert_eq!(
            e.kind,
            UrdfErrorKind::TooLarge {
                size: None,
                limit: MAX_FILE_BYTES as u64
            }
        );
        assert!(
            e.to_string()
                .starts_with("/dev/zero: the file has more than 67108864 bytes (64 MiB)"),
            "{e}"
        );
    }
    // a small file reads; bytes that are not UTF-8 are named
    let small = TempFile::new("small");
    std::fs::write(&small.0, toy("", "continuous")).unwrap();
    assert!(Robot::from_file(&small.0, &ChainOptions::tip("l4")).is_ok());
    let mut bytes = toy("", "continuous").into_bytes();
    bytes.insert(20, 0xff);
    std::fs::write(&small.0, bytes).unwrap();
    let e = Robot::from_file(&small.0, &ChainOptions::tip("l4")).unwrap_err();
    assert_eq!(
        e.kind,
        UrdfErrorKind::NotUtf8 {
            offset: 20,
            line: 2
        }
    );
    assert!(e.to_string().contains("byte 20 (line 2)"), "{e}");
}

#[test]
fn a_second_root_element_is_refused() {
    let opts = ChainOptions::tip("l4");
    let text = toy("", "continuous") + "\n<robot name=\"b\"/>";
    let e = Robot::from_str(&text, &opts).unwrap_err();
    let line = text.lines().count() as u32;
    assert_eq!(
        e.kind,
        UrdfErrorKind::SecondRoot {
            root: "robot".into(),
            element: "robot".into(),
            line,
            column: 1
        }
    );
    assert!(
        e.to_string()
            .contains("a second root element <robot> at line"),
        "{e}"
    );
    let e = Robot::from_str(&(toy("", "continuous") + "<x/>"), &opts).unwrap_err();
    assert!(
        matches!(&e.kind, UrdfErrorKind::SecondRoot { element, .. } if element == "x"),
        "{e}"
    );
    // comments and processing instructions after the root pass
    let text = toy("", "continuous") + "\n<!-- end -->\n<?pi x?>\n";
    assert!(Robot::from_str(&text, &opts).is_ok());
}

#[test]
fn mimic_joints_must_name_a_joint() {
    // off the chain, a mimic joint is locked like the rest
    let opts = ChainOptions::tip("panda_hand_tcp");
    let r = panda(&opts).unwrap();
    assert_eq!(
        r.locked_joints(),
        ["panda_finger_joint1", "panda_finger_joint2"]
    );
    let ghost = PANDA.replace(
        r#"<mimic joint="panda_finger_joint1" />"#,
        r#"<mimic joint="panda_finger_joint9" />"#,
    );
    let e = Robot::from_str_named(&ghost, "panda.urdf", &opts).unwrap_err();
    assert_eq!(
        e.kind,
        UrdfErrorKind::UnknownMimic {
            joint: "panda_finger_joint2".into(),
            mimicked: "panda_finger_joint9".into()
        }
    );
    assert!(
        e.to_string().contains(
            "joint 'panda_finger_joint2' mimics joint 'panda_finger_joint9', which is not a <joint>"
        ),
        "{e}"
    );
    // on the chain it follows what it mimics: the left finger, locked at 0
    // off the chain, so the right finger is held at 0 (tests/it/mimic.rs)
    let r = panda(&ChainOptions::tip("panda_rightfinger")).unwrap();
    assert_eq!((r.dof(), r.chain().joints()), (7, 8));
    assert_eq!(r.locked_joints(), ["panda_finger_joint1"]);
}

#[test]
fn huge_values_that_overflow_name_the_link_or_joint() {
    let opts = ChainOptions::tip("l4");
    // l2's centre, 1e300 from l1's, overflows the parallel-axis term of body 1
    let far = toy("", "continuous").replace(
        r#"<origin xyz="0 0.1 0" rpy="0.3 0 0"/>"#,
        r#"<origin xyz="0 1e300 0" rpy="0.3 0 0"/>"#,
    );
    let e = Robot::from_str(&far, &opts).unwrap_err();
    assert_eq!(
        e.kind,
        UrdfErrorKind::BodyOverflow {
            link: "l2".into(),
            joint: "j1".into(),
            what: "inertia"
        }
    );
    assert!(
        e.to_string().contains(
            "the inertia of link 'l2' is not finite once moved into the body of joint 'j1'"
        ),
        "{e}"
    );
    // two finite masses whose sum is not
    let heavy = toy("", "continuous")
        .replace(r#"<mass value="2"/>"#, r#"<mass value="1e308"/>"#)
        .replace(r#"<mass value="1"/>"#, r#"<mass value="1e308"/>"#);
    let e = Robot::from_str(&heavy, &opts).unwrap_err();
    assert!(
        matches!(&e.kind, UrdfErrorKind::BodyOverflow { link, what: "mass", .. } if link == "l2"),
        "{e}"
    );
    // fixed joints whose origins add up past the f64 limit
    let beyond = toy(
        r#"<link name="t1"/><link name="t2"/>
  <joint name="f1" type="fixed"><parent link="l4"/><child link="t1"/><origin xyz="1e308 0 0"/></joint>
  <joint name="f2" type="fixed"><parent link="t1"/><child link="t2"/><origin xyz="1e308 0 0"/></joint>"#,
        "continuous",
    );
    let e = Robot::from_str(&beyond, &ChainOptions::tip("t2")).unwrap_err();
    assert!(
        matches!(&e.kind, UrdfErrorKind::NonFinite { element, .. } if element.contains("joint 'f2'")),
        "{e}"
    );
    // finite placements whose lengths add up past it
    let long = toy("", "continuous")
        .replace(r#"<origin xyz="0 0 0.3"/>"#, r#"<origin xyz="1e308 0 0"/>"#)
        .replace(r#"<origin xyz="0 0.2 0"/>"#, r#"<origin xyz="1e308 0 0"/>"#);
    let e = Robot::from_str(&long, &opts).unwrap_err();
    assert_eq!(e.kind, UrdfErrorKind::Overflow { what: "reach" }, "{e}");
}

#[test]
fn a_utf8_byte_order_mark_is_skipped() {
    let text = format!("\u{feff}{}", toy("", "continuous"));
    let r = Robot::from_str(&text, &ChainOptions::tip("l4")).unwrap();
    assert_eq!(r.name(), "toy");
    let file = TempFile::new("bom");
    std::fs::write(&file.0, text.as_bytes()).unwrap();
    assert!(Robot::from_file(&file.0, &ChainOptions::tip("l4")).is_ok());
}
