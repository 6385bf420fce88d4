//! The problem-file loader (planar arms and robots), the waypoint reader and
//! the command line's value parsers never panic: any input is a problem or a
//! typed error. Run longer with
//! `PROPTEST_CASES=100000 cargo test --release -p cyclik-cli --test it fuzz`.

use cyclik::ProblemSpec;
use proptest::prelude::*;

fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|v| format!("{v:?}")),
        (-10.0f64..10.0).prop_map(|v| format!("{v}")),
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e400".to_string()),
        Just("0".to_string()),
        Just("".to_string()),
        "[a-z0-9.,e+-]{0,8}",
    ]
}

fn toml_value() -> impl Strategy<Value = String> {
    prop_oneof![
        number(),
        prop::collection::vec(number(), 0..10).prop_map(|v| format!("[{}]", v.join(", "))),
        "\"[a-z]{0,8}\"".prop_map(|s| s),
        Just("true".to_string()),
        Just("{ a = 1 }".to_string()),
    ]
}

fn toml_doc() -> impl Strategy<Value = String> {
    let key = prop_oneof![
        Just("links"),
        Just("masses"),
        Just("circle"),
        Just("ellipse"),
        Just("waypoints"),
        Just("q0"),
        Just("cost"),
        Just("tol"),
        Just("period"),
        Just("max_steps"),
        Just("circle3"),
        Just("ellipse3"),
        Just("normal"),
        Just("allow_outside_limits"),
        Just("zzz"),
    ];
    prop::collection::vec((key, toml_value()), 0..8).prop_map(|kv| {
        kv.into_iter()
            .map(|(k, v)| format!("{k} = {v}\n"))
            .collect()
    })
}

/// A line of a waypoint file: 1 to 4 fields, numbers or not, or a header.
fn waypoint_line() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::collection::vec(number(), 1..5).prop_map(|v| v.join(",")),
        prop::collection::vec((-1.0f64..1.0).prop_map(|v| v.to_string()), 2..4)
            .prop_map(|v| v.join(",")),
        Just("x,y".to_string()),
        Just("x,y,z".to_string()),
        Just("# note".to_string()),
        "\\PC{0,20}",
    ]
}

/// A problem file for the Panda with random tasks in space and start postures.
fn robot_doc() -> impl Strategy<Value = String> {
    let near = prop::collection::vec((-1.0f64..1.0).prop_map(|v| format!("{v}")), 0..8)
        .prop_map(|v| format!("[{}]", v.join(", ")));
    let value = prop_oneof![toml_value(), near.clone(), near];
    let key = prop_oneof![
        Just("circle3"),
        Just("ellipse3"),
        Just("normal"),
        Just("waypoints"),
        Just("task_space"),
        Just("q0"),
        Just("seed"),
        Just("allow_outside_limits"),
        Just("period"),
        Just("cost"),
    ];
    let urdf = format!(
        "{}/../../data/robots/panda.urdf",
        env!("CARGO_MANIFEST_DIR")
    );
    prop::collection::vec((key, value), 0..6).prop_map(move |kv| {
        let mut doc = format!("robot = {urdf:?}\ntip = \"panda_hand_tcp\"\n");
        for (k, v) in kv {
            doc.push_str(&format!("{k} = {v}\n"));
        }
        doc
    })
}

proptest! {
    // each case reads the URDF and may search a start posture: fewer cases
    #![proptest_config(ProptestConfig::with_cases(128))]
    #[test]
    fn robot_problem_files_never_panic(doc in robot_doc()) {
        match ProblemSpec::from_toml(&doc) {
            Ok(spec) => {
                if let Err(e) = spec.build_any() {
                    prop_assert!(!e.to_string().contains('\n'), "errors are one line: {e}");
                }
            }
            Err(msg) => prop_assert!(!msg.contains('\n'), "errors are one line: {msg}"),
        }
    }
}

proptest! {
    #[test]
    fn arbitrary_text_never_panics_the_loader(text in "\\PC{0,200}") {
        if let Ok(spec) = ProblemSpec::from_toml(&text) {
            let _ = spec.build();
        }
    }

    #[test]
    fn problem_shaped_files_never_panic(doc in toml_doc()) {
        match ProblemSpec::from_toml(&doc) {
            Ok(spec) => { let _ = spec.build(); let _ = spec.build_any(); }
            Err(msg) => prop_assert!(!msg.contains('\n'), "errors are one line: {msg}"),
        }
    }

    #[test]
    fn waypoint_files_never_panic(lines in prop::collection::vec(waypoint_line(), 0..8)) {
        let file = std::env::temp_dir().join(format!("cyclik-fuzz-{}.csv", std::process::id()));
        std::fs::write(&file, lines.join("\n")).unwrap();
        let errors = [cyclik::paths::read_waypoints(&file).err(), cyclik::paths::read_waypoints3(&file).err()];
        for e in errors.into_iter().flatten() {
            prop_assert!(!e.to_string().contains('\n'), "errors are one line: {e}");
        }
    }

    #[test]
    fn arbitrary_flag_values_never_panic(
        flag in prop_oneof![
            Just("--links"), Just("--masses"), Just("--circle"), Just("--ellipse"), Just("--q0"),
            Just("--tol"), Just("--period"), Just("--cost"), Just("--mu0"), Just("--sigma"),
            Just("--method"), Just("--max-steps"), Just("--waypoints"), Just("--problem"),
            Just("--circle3"), Just("--ellipse3"), Just("--normal"), Just("--task-space"),
            Just("--allow-outside-limits"),
        ],
        value in prop_oneof![number(), prop::collection::vec(number(), 0..6).prop_map(|v| v.join(",")), "\\PC{0,30}"],
        cmd in prop_oneof![Just("solve"), Just("sweep"), Just("extremals"), Just("periodic"), Just("drift")],
    ) {
        let _ = cyclik_cli::check_args(["cyclik", cmd, flag, value.as_str()]);
    }
}

/// A batch line: a JSON object of problem keys and command options (some
/// given twice, some of the wrong type), or text that is no object at all.
fn batch_line() -> impl Strategy<Value = String> {
    const NAMES: [&str; 13] = [
        "command",
        "links",
        "circle",
        "q0",
        "tol",
        "samples",
        "mu0",
        "method",
        "trajectory",
        "rate",
        "out",
        "robot",
        "global",
    ];
    let key = prop_oneof![
        3 => prop::sample::select(&NAMES[..]).prop_map(str::to_string),
        1 => "[a-z_]{1,8}",
    ];
    let value = prop_oneof![
        Just("\"solve\"".to_string()),
        Just("\"sweep\"".to_string()),
        Just("\"batch\"".to_string()),
        Just("true".to_string()),
        Just("null".to_string()),
        (-1e3f64..1e3).prop_map(|v| v.to_string()),
        prop::collection::vec(-10.0f64..10.0, 0..5).prop_map(|v| format!("{v:?}")),
        Just("{}".to_string()),
    ];
    prop_oneof![
        4 => prop::collection::vec((key, value), 0..6).prop_map(|kv| {
            let body: Vec<String> = kv.iter().map(|(k, v)| format!("{k:?}:{v}")).collect();
            format!("{{{}}}", body.join(","))
        }),
        1 => "\\PC{0,60}",
    ]
}

/// A URDF whose `<robot>` holds elements nested `depth` deep, then
/// `trailing` after `</robot>`.
fn nested_urdf() -> impl Strategy<Value = (usize, String)> {
    (
        0usize..3000,
        "[a-z]{1,3}",
        prop_oneof![
            Just(String::new()),
            Just("<!-- after -->".to_string()),
            Just("<robot name=\"b\"/>".to_string()),
            Just("<x>".to_string()),
            "\\PC{0,10}",
        ],
    )
        .prop_map(|(depth, name, trailing)| {
            let text = format!(
                "<robot name=\"r\"><link name=\"base\"/>{}{}</robot>{trailing}",
                format!("<{name}>").repeat(depth),
                format!("</{name}>").repeat(depth)
            );
            (depth, text)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn batch_lines_never_panic(text in batch_line(), bom in any::<bool>()) {
        let text = if bom { format!("\u{feff}{text}") } else { text };
        if let Err(e) = cyclik_cli::check_batch_line(&text) {
            prop_assert!(!e.trim_end().contains('\n'), "errors are one line: {e}");
        }
    }

    #[test]
    fn nested_urdfs_never_overflow_the_loader((depth, text) in nested_urdf()) {
        let r = cyclik::Robot::from_str(&text, &cyclik::ChainOptions::default());
        if depth > 40 {
            prop_assert!(r.is_err(), "nested {depth} deep and accepted");
        }
        if let Err(e) = r {
            prop_assert!(!e.to_string().contains('\n'), "errors are one line: {e}");
        }
    }
}
