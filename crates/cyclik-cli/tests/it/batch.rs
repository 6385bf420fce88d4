//! `cyclik batch`: one result per line, in order, equal to the single
//! commands' results; bad lines do not stop it.

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn batch(args: &[&str], input: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cyclik"))
        .arg("batch")
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run cyclik batch");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    child.wait_with_output().unwrap()
}

fn single(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_cyclik"))
        .args(args)
        .output()
        .unwrap();
    String::from_utf8(out.stdout)
        .unwrap()
        .trim_end()
        .to_string()
}

/// (a batch line, the command line that prints the same object; None: a bad line)
const CASES: [(&str, Option<&[&str]>); 10] = [
    (r#"{"command":"solve"}"#, Some(&["solve", "--json"])),
    (
        r#"{"command":"solve","mu0":[5],"sigma":0.5}"#,
        Some(&["solve", "--mu0", "5", "--json"]),
    ),
    (
        r#"{"command":"drift","cycles":2}"#,
        Some(&["drift", "--cycles", "2", "--json"]),
    ),
    (r#"{"command": "solve", "links": [3, 2.5"#, None),
    (
        r#"{"command":"extremals","samples":21}"#,
        Some(&["extremals", "--samples", "21", "--json"]),
    ),
    (
        r#"{"command":"sweep","samples":3,"mu_min":-1,"mu_max":1}"#,
        Some(&[
            "sweep",
            "--samples",
            "3",
            "--mu-min",
            "-1",
            "--mu-max",
            "1",
            "--json",
        ]),
    ),
    (
        r#"{"command":"solve","links":[3,2.5,2,1],"method":"newton"}"#,
        Some(&[
            "solve",
            "--links",
            "3,2.5,2,1",
            "--method",
            "newton",
            "--json",
        ]),
    ),
    (r#"{"command":"solve","tol":-1}"#, None),
    (
        r#"{"command":"periodic","mu0":[0]}"#,
        Some(&["periodic", "--json"]),
    ),
    (
        r#"{"command":"solve","q0":[-0.47124,1.7875,-1.8734],"cost":"kinetic"}"#,
        Some(&[
            "solve",
            "--q0",
            "-0.47124,1.7875,-1.8734",
            "--cost",
            "kinetic",
            "--json",
        ]),
    ),
];

#[test]
fn ten_lines_two_bad_in_order_and_equal_to_the_single_commands() {
    let input: String = CASES.iter().map(|(l, _)| format!("{l}\n")).collect();
    let out = batch(&[], &input);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 10, "{text}");
    for (k, ((_, args), got)) in CASES.iter().zip(&lines).enumerate() {
        let v: serde_json::Value = serde_json::from_str(got).unwrap();
        assert_eq!(v["line"].as_u64(), Some(k as u64 + 1), "{got}");
        match args {
            Some(args) => {
                let want = single(args);
                let prefix = format!("{{\"line\":{},", k + 1);
                let rest = got.strip_prefix(&prefix).unwrap_or_else(|| panic!("{got}"));
                assert_eq!(format!("{{{rest}"), want, "line {}", k + 1);
            }
            None => {
                assert_eq!(v["kind"], "bad_input", "{got}");
                assert!(!v["error"].as_str().unwrap().is_empty());
            }
        }
    }
    // the bad value is named as the command line names it
    assert!(lines[7].contains("tolerance"), "{}", lines[7]);
}

#[test]
fn exit_codes_and_files() {
    // a search that fails: its line says what it reached, exit 1
    let out = batch(
        &[],
        "{\"command\":\"solve\",\"max_steps\":20}\n{\"command\":\"drift\",\"cycles\":1}\n",
    );
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().count(), 2);
    assert!(text.lines().next().unwrap().contains("step_budget"));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    // an input that cannot be read: exit 2
    let out = batch(&["--in", "/nonexistent/in.jsonl"], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/in.jsonl"));
    // from a file into a file, nothing left beside it
    let dir = std::env::temp_dir().join(format!("cyclik-batch-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (inp, outp) = (dir.join("in.jsonl"), dir.join("out.jsonl"));
    std::fs::write(
        &inp,
        "{\"command\":\"drift\",\"cycles\":1}\n\n{\"command\":\"reproduce\"}\n",
    )
    .unwrap();
    let out = batch(
        &[
            "--in",
            inp.to_str().unwrap(),
            "--out",
            outp.to_str().unwrap(),
        ],
        "",
    );
    assert_eq!(out.status.code(), Some(0));
    let text = std::fs::read_to_string(&outp).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    // the blank line 2 yields nothing; reproduce cannot run in a batch
    assert!(lines[0].starts_with("{\"line\":1,\"drift\":"), "{text}");
    assert!(
        lines[1].starts_with("{\"line\":3,") && lines[1].contains("bad_input"),
        "{text}"
    );
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
    std::fs::remove_dir_all(&dir).unwrap();
}
