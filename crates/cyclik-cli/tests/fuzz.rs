//! The problem-file loader and the command line's value parsers never panic:
//! any input is a problem or a typed error. Run longer with
//! `PROPTEST_CASES=100000 cargo test --release -p cyclik --test fuzz`.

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
        Just("zzz"),
    ];
    prop::collection::vec((key, toml_value()), 0..8).prop_map(|kv| {
        kv.into_iter()
            .map(|(k, v)| format!("{k} = {v}\n"))
            .collect()
    })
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
            Ok(spec) => { let _ = spec.build(); }
            Err(msg) => prop_assert!(!msg.contains('\n'), "errors are one line: {msg}"),
        }
    }

    #[test]
    fn arbitrary_flag_values_never_panic(
        flag in prop_oneof![
            Just("--links"), Just("--masses"), Just("--circle"), Just("--ellipse"), Just("--q0"),
            Just("--tol"), Just("--period"), Just("--cost"), Just("--mu0"), Just("--sigma"),
            Just("--method"), Just("--max-steps"), Just("--waypoints"), Just("--problem"),
        ],
        value in prop_oneof![number(), prop::collection::vec(number(), 0..6).prop_map(|v| v.join(",")), "\\PC{0,30}"],
        cmd in prop_oneof![Just("solve"), Just("sweep"), Just("extremals"), Just("periodic"), Just("drift")],
    ) {
        let _ = cyclik_cli::check_args(["cyclik", cmd, flag, value.as_str()]);
    }
}
