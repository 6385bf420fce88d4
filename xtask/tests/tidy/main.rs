//! Tidy tests (rust-analyzer's habit): they fail on structure, not on
//! numbers, and each says how to fix what it found.

mod circles;
mod facade;
mod paths;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// Every workspace crate: name → (directory, the workspace crates and the
/// external crates in its [dependencies]).
fn crates() -> BTreeMap<String, (PathBuf, BTreeSet<String>)> {
    let mut out = BTreeMap::new();
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(root().join("crates"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("Cargo.toml").exists())
        .collect();
    dirs.push(root().join("xtask"));
    for dir in dirs {
        let text = std::fs::read_to_string(dir.join("Cargo.toml")).unwrap();
        let name = text
            .lines()
            .find_map(|l| l.strip_prefix("name = "))
            .unwrap()
            .trim_matches('"')
            .to_string();
        let mut deps = BTreeSet::new();
        let mut in_deps = false;
        for line in text.lines() {
            let line = line.trim();
            if line.starts_with('[') {
                in_deps = line == "[dependencies]";
                continue;
            }
            // an optional dependency is not compiled unless a crate above
            // asks for it (the facade's `clap`, for the command line)
            if in_deps
                && !line.is_empty()
                && !line.starts_with('#')
                && !line.contains("optional = true")
            {
                let dep = line.split(['.', '=', ' ']).next().unwrap().to_string();
                deps.insert(dep);
            }
        }
        out.insert(name, (dir, deps));
    }
    out
}

fn internal(deps: &BTreeSet<String>) -> BTreeSet<String> {
    deps.iter()
        .filter(|d| d.starts_with("cyclik") || *d == "xtask")
        .cloned()
        .collect()
}

#[test]
fn dependencies_flow_one_way() {
    let all = crates();
    // what each crate may depend on, among the workspace's crates
    let allowed: BTreeMap<&str, &[&str]> = BTreeMap::from([
        ("cyclik-kinematics", &[][..]),
        ("cyclik-ode", &[][..]),
        ("cyclik-figures", &[][..]),
        ("cyclik-dynamics", &["cyclik-kinematics"][..]),
        ("cyclik-urdf", &["cyclik-kinematics", "cyclik-dynamics"][..]),
        (
            "cyclik-periodic",
            &["cyclik-kinematics", "cyclik-dynamics", "cyclik-ode"][..],
        ),
        (
            "cyclik",
            &[
                "cyclik-kinematics",
                "cyclik-dynamics",
                "cyclik-ode",
                "cyclik-periodic",
                "cyclik-urdf",
            ][..],
        ),
        // one door: the command line and Python see the library through
        // the facade alone (the command line also draws with the figures)
        ("cyclik-cli", &["cyclik", "cyclik-figures"][..]),
        ("cyclik-python", &["cyclik"][..]),
    ]);
    for (name, (_, deps)) in &all {
        let got = internal(deps);
        if let Some(ok) = allowed.get(name.as_str()) {
            let bad: Vec<&String> = got.iter().filter(|d| !ok.contains(&d.as_str())).collect();
            assert!(
                bad.is_empty(),
                "{name} depends on {bad:?}: data flow one way (kinematics → dynamics → periodic → facade → command line and Python, which see the library through the facade alone; ode and figures depend on no cyclik crate). Move the code that needs it up a layer, or re-export what the command line needs from crates/cyclik."
            );
        }
        if name != "xtask" {
            assert!(
                !got.contains("cyclik-cli") || name == "cyclik-python",
                "{name} depends on the command line crate: nothing may; put what it needs in the facade"
            );
        }
    }
}

#[test]
fn the_facade_compiles_no_command_line_and_no_plotting() {
    let all = crates();
    // the facade and everything it reaches
    let mut todo = vec!["cyclik".to_string()];
    let mut seen = BTreeSet::new();
    while let Some(c) = todo.pop() {
        if !seen.insert(c.clone()) {
            continue;
        }
        let (_, deps) = &all[&c];
        for d in deps {
            for banned in ["clap", "plotters", "indicatif", "serde_json", "csv"] {
                assert!(
                    d != banned,
                    "{c} (reached from the facade) depends on {banned}: keep it in cyclik-cli"
                );
            }
        }
        todo.extend(internal(deps).into_iter().filter(|d| all.contains_key(d)));
    }
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().filter_map(|e| e.ok()) {
        let p = e.path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_dir() && name != "target" && !name.starts_with('.') {
            rust_files(&p, out);
        } else if name.ends_with(".rs") {
            out.push(p);
        }
    }
}

#[test]
fn no_source_file_is_over_600_lines() {
    let mut files = vec![];
    rust_files(&root().join("crates"), &mut files);
    rust_files(&root().join("xtask"), &mut files);
    let mut long = vec![];
    for f in files {
        let name = f.to_string_lossy().into_owned();
        if name.contains("tableau") || name.contains("generated") {
            continue;
        }
        let lines = std::fs::read_to_string(&f).unwrap().lines().count();
        if lines > 600 {
            long.push(format!("{name} ({lines} lines)"));
        }
    }
    assert!(
        long.is_empty(),
        "one concept per file, at most 600 lines: split {long:?} by concept"
    );
}

#[test]
fn every_library_opens_with_an_essay_and_a_doctest() {
    for (name, (dir, _)) in crates() {
        let lib = dir.join("src/lib.rs");
        let Ok(text) = std::fs::read_to_string(&lib) else {
            continue;
        };
        assert!(
            text.starts_with("//!"),
            "{name}: src/lib.rs must open with a //! essay saying what the crate is for"
        );
        let head: String = text.lines().take_while(|l| l.starts_with("//!")).collect();
        assert!(
            head.contains("```"),
            "{name}: the essay of src/lib.rs needs a doctest showing the crate in use"
        );
    }
}

#[test]
fn docs_cite_nothing_outside_the_repository() {
    let mut files = vec![];
    rust_files(&root().join("crates"), &mut files);
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.push(root().join("docs/figures/table.md"));
    docs.push(root().join("README.md"));
    files.extend(docs);
    // the reference scripts and the fixtures they write
    for dir in [
        "scripts",
        "crates/cyclik-urdf/tests/fixtures",
        "crates/cyclik-cli/tests/fixtures",
    ] {
        if let Ok(entries) = std::fs::read_dir(root().join(dir)) {
            files.extend(
                entries
                    .filter_map(|e| e.ok().map(|e| e.path()))
                    .filter(|p| p.extension().is_some_and(|x| x == "py" || x == "json")),
            );
        }
    }
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        for bad in ["SPEC §", "SPEC \\u00a7", "SPEC eq", "../shared", "SPEC.md"] {
            assert!(
                !text.contains(bad),
                "{} cites `{bad}`, a file outside the repository: cite the paper or docs/method.md",
                f.display()
            );
        }
    }
}

/// The algorithms the facade's `Algorithms` compiles once: its methods'
/// names, which are the free functions' names, read from the trait.
fn compiled_once() -> Vec<String> {
    let text = std::fs::read_to_string(root().join("crates/cyclik/src/algorithms.rs")).unwrap();
    let body = &text[text.find("pub trait Algorithms").expect("the trait")..];
    let body = &body[..body.find("\n}").expect("its end")];
    let names: Vec<String> = body
        .lines()
        .filter_map(|l| l.trim().strip_prefix("fn "))
        .filter_map(|l| l.split('(').next())
        .map(str::to_string)
        .collect();
    assert!(names.len() >= 10, "the methods of Algorithms: {names:?}");
    names
}

#[test]
fn the_command_line_and_python_call_the_algorithms_compiled_in_the_facade() {
    // a call of the generic free function compiles the integrator's twins
    // again in the calling crate (about five minutes of release code
    // generation); the methods of cyclik::Algorithms are compiled once
    let mut files = vec![];
    rust_files(&root().join("crates/cyclik-cli/src"), &mut files);
    rust_files(&root().join("crates/cyclik-python/src"), &mut files);
    let names = compiled_once();
    let mut found = vec![];
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        for (i, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for name in &names {
                let call = format!("{name}(");
                let mut from = 0;
                while let Some(at) = code[from..].find(&call) {
                    let at = from + at;
                    let before = code[..at].chars().next_back();
                    let word_start = !before.is_some_and(|c| c.is_alphanumeric() || c == '_');
                    let method = before == Some('.') || code[..at].ends_with("fn ");
                    if word_start && !method {
                        found.push(format!("{}:{}: {}", f.display(), i + 1, line.trim()));
                    }
                    from = at + call.len();
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "call the facade's compiled methods (`use cyclik::Algorithms;` and `p.solve_closed(…)`), not the generic free functions: {found:#?}"
    );
}

/// Each package of `cargo tree` over the selection `packages` (and
/// `edges`), with the set of feature lists it is built with.
fn features_of(packages: &[&str], edges: &str) -> BTreeMap<String, BTreeSet<String>> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = std::process::Command::new(cargo);
    cmd.current_dir(root()).args([
        "tree", "--locked", "--prefix", "none", "-f", "{p}|{f}", "-e", edges,
    ]);
    for p in packages {
        cmd.args(["-p", p]);
    }
    let out = cmd.output().expect("cargo tree runs");
    assert!(
        out.status.success(),
        "cargo tree {packages:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut all: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let line = line.trim_end_matches(" (*)");
        if let Some((p, f)) = line.split_once('|') {
            all.entry(p.to_string()).or_default().insert(f.to_string());
        }
    }
    all
}

#[test]
fn the_wheel_shares_the_command_line_build() {
    // the README's `cargo run --release -p cyclik-cli` (.ci/run's release
    // build) and maturin's `-p cyclik-python`: a package they share built
    // with other features is built twice, and everything above it too
    let cli = features_of(&["cyclik-cli"], "normal,build");
    let wheel = features_of(&["cyclik-python"], "normal,build");
    let mut differ = vec![];
    for (p, f) in &wheel {
        if let Some(g) = cli.get(p)
            && g != f
        {
            differ.push(format!(
                "{p}: {f:?} in the wheel, {g:?} in the command line"
            ));
        }
    }
    assert!(
        differ.is_empty(),
        "ask for the union of these features in crates/workspace-hack/Cargo.toml: {differ:#?}"
    );
}

/// The `pub` fields of the struct `name` in a Rust file, in order.
fn pub_fields(text: &str, name: &str) -> Vec<String> {
    let start = text
        .find(&format!("pub struct {name} {{"))
        .unwrap_or_else(|| panic!("no struct {name}"));
    let body = &text[start..];
    let body = &body[..body.find("\n}").unwrap()];
    body.lines()
        .filter_map(|l| l.trim().strip_prefix("pub "))
        .filter_map(|l| l.split_once(':').map(|(f, _)| f.to_string()))
        .collect()
}

/// The keyword parameters of `def name(` in the Python stub, after `*`.
fn stub_keywords(text: &str, name: &str) -> Vec<String> {
    let start = text
        .find(&format!("def {name}("))
        .unwrap_or_else(|| panic!("no def {name} in the stub"));
    let body = &text[start..];
    let body = &body[..body.find(") ->").unwrap()];
    let after_star = body.split_once("*,").map_or("", |(_, b)| b);
    after_star
        .lines()
        .filter_map(|l| l.trim().split_once(':').map(|(k, _)| k.to_string()))
        .collect()
}

#[test]
fn python_takes_every_key_of_the_problem_description() {
    let spec = std::fs::read_to_string(root().join("crates/cyclik/src/spec.rs")).unwrap();
    let stub =
        std::fs::read_to_string(root().join("crates/cyclik-python/python/cyclik/_cyclik.pyi"))
            .unwrap();
    let fields = pub_fields(&spec, "ProblemSpec");
    assert!(fields.len() >= 20, "{fields:?}");
    let init = stub_keywords(&stub, "__init__");
    assert_eq!(
        init, fields,
        "Problem.__init__ in crates/cyclik-python/python/cyclik/_cyclik.pyi lists the keyword arguments Python takes, which are ProblemSpec's fields (crates/cyclik/src/spec.rs): give them in the same order"
    );
    let mut urdf = stub_keywords(&stub, "from_urdf");
    urdf.extend(["robot".to_string(), "circle3".to_string()]);
    urdf.sort();
    let mut want = fields.clone();
    want.sort();
    assert_eq!(
        urdf, want,
        "Problem.from_urdf in the stub takes robot, circle3 and, after `*`, every other field of ProblemSpec"
    );
}
