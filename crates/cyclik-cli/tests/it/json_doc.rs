//! docs/json.md and the JSON the commands print name the same fields.

use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

fn run(args: &[&str]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_cyclik"))
        .args(args)
        .output()
        .expect("run cyclik");
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "{args:?}: not JSON ({e}): {}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        )
    })
}

/// The result lines of a batch.
fn batch(input: &str) -> Vec<Value> {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_cyclik"))
        .arg("batch")
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("run cyclik batch");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

fn drift_keys() -> Value {
    run(&["drift", "--json", "--cycles", "1"])
}

/// Section name → the fields its table lists.
fn documented() -> BTreeMap<String, BTreeSet<String>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/json.md");
    let text = std::fs::read_to_string(path).unwrap();
    let mut out: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let mut section = String::new();
    for line in text.lines() {
        if let Some(h) = line.strip_prefix("## ") {
            section = h.trim().to_string();
        } else if let Some(rest) = line.strip_prefix("| `") {
            let field = rest.split('`').next().unwrap().to_string();
            out.entry(section.clone()).or_default().insert(field);
        }
    }
    out
}

fn keys(v: &Value) -> BTreeSet<String> {
    v.as_object()
        .unwrap_or_else(|| panic!("not an object: {v}"))
        .keys()
        .cloned()
        .collect()
}

fn same(doc: &BTreeMap<String, BTreeSet<String>>, section: &str, v: &Value) {
    let want = doc
        .get(section)
        .unwrap_or_else(|| panic!("docs/json.md has no section '## {section}'"));
    let got = keys(v);
    assert_eq!(
        &got, want,
        "docs/json.md section '{section}' and the output differ: document every field the output has (and only those)"
    );
}

#[test]
fn every_field_is_documented_and_every_documented_field_is_there() {
    let doc = documented();
    let solve = run(&["solve", "--json"]);
    same(&doc, "solve", &solve);
    // a search that fails on the way carries a failure object
    let stuck = run(&["solve", "--json", "--max-iterations", "2", "--no-fallback"]);
    same(&doc, "solve", &stuck);
    same(&doc, "seam", &stuck["seam"]);
    let traj = run(&["solve", "--json", "--trajectory", "-", "--rate", "10"]);
    same(&doc, "solve", &traj);
    let fellback = run(&["solve", "--json", "--max-iterations", "3"]);
    same(&doc, "solve", &fellback);
    let sweep = run(&["sweep", "--json", "--samples", "3"]);
    same(&doc, "sweep", &sweep);
    same(&doc, "sweep sample", &sweep["samples"][0]);
    let batch = batch("{\"command\":\"drift\",\"cycles\":1}\n{\"command\":\"solve\",\"tol\":-1}\n");
    let mut with_line = keys(&drift_keys());
    with_line.insert("line".into());
    assert_eq!(
        keys(&batch[0]),
        with_line,
        "a batch result is the command's object plus line"
    );
    same(&doc, "batch error", &batch[1]);
    same(&doc, "solve", &stuck);
    let failed = run(&["solve", "--json", "--max-steps", "20"]);
    same(&doc, "search failed", &failed);
    same(&doc, "failure", &failed["failure"]);
    let ex = run(&["extremals", "--json", "--samples", "21"]);
    same(&doc, "extremals", &ex);
    same(&doc, "extremal", &ex["extremals"][0]);
    let per = run(&["periodic", "--json"]);
    same(&doc, "periodic", &per);
    let drift = run(&["drift", "--json", "--cycles", "2"]);
    same(&doc, "drift", &drift);
    // a step budget too small for one cycle
    let dfail = run(&["drift", "--json", "--max-steps", "5", "--cycles", "1"]);
    same(&doc, "drift failed", &dfail);
    same(&doc, "failure", &dfail["failure"]);
    let planar = run(&["inspect", "--q", "0.1,0.2,0.3", "--json"]);
    same(&doc, "inspect", &planar);
    let panda = format!(
        "{}/../../data/panda-circle.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let robot = run(&[
        "inspect",
        "--problem",
        &panda,
        "--q",
        "0,-0.785398,0,-2.356194,0,1.570796,0.785398",
        "--json",
    ]);
    same(&doc, "inspect", &robot);
    assert_eq!(
        doc.keys().cloned().collect::<BTreeSet<_>>(),
        [
            "solve",
            "inspect",
            "search failed",
            "failure",
            "extremals",
            "extremal",
            "periodic",
            "drift",
            "drift failed",
            "seam",
            "sweep",
            "sweep sample",
            "batch error",
            "batch"
        ]
        .into_iter()
        .map(String::from)
        .collect(),
        "docs/json.md has a section for an object no command prints, or lacks one"
    );
}
