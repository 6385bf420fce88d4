//! What `cyclik reproduce` writes, as a reader gets it: every file of the
//! report and no temporary file left behind, each one the committed copy
//! (fails when a committed generated file is stale against the code): every
//! CSV in data/figures (numerically, to 1e-12 relative), every SVG and the
//! table in docs/figures (to the byte), and the README's copy of the table.
//! One run of the command serves both checks: it is the heaviest test of the
//! suite, run once.

use cyclik_cli::reproduce::splice_table;
use std::collections::BTreeSet;
use std::path::PathBuf;

const FIX: &str =
    "is stale against the code: run `cargo xtask figures` and commit data/figures and docs/figures";

fn root() -> PathBuf {
    [env!("CARGO_MANIFEST_DIR"), "..", ".."].iter().collect()
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel))
        .unwrap_or_else(|e| panic!("{rel} is missing ({e}): {FIX}"))
}

/// Same rows, same non-numeric fields, numbers within 1e-12 relative.
fn same_csv(name: &str, committed: &str, fresh: &str) {
    let (a, b): (Vec<&str>, Vec<&str>) = (committed.lines().collect(), fresh.lines().collect());
    assert_eq!(a.len(), b.len(), "{name}: row count differs, {FIX}");
    for (k, (ra, rb)) in a.iter().zip(&b).enumerate() {
        let (fa, fb): (Vec<&str>, Vec<&str>) = (ra.split(',').collect(), rb.split(',').collect());
        assert_eq!(fa.len(), fb.len(), "{name} line {}: {FIX}", k + 1);
        for (x, y) in fa.iter().zip(&fb) {
            match (x.parse::<f64>(), y.parse::<f64>()) {
                (Ok(u), Ok(v)) => assert!(
                    (u - v).abs() <= 1e-12 * u.abs().max(v.abs()).max(1.0),
                    "{name} line {}: {u} against {v} now, {FIX}",
                    k + 1
                ),
                _ => assert_eq!(x, y, "{name} line {}: {FIX}", k + 1),
            }
        }
    }
}

fn listed(dir: &std::path::Path, ext: &str) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(ext))
        .collect()
}

#[test]
fn reproduce_writes_every_file_each_the_committed_one() {
    let dir = std::env::temp_dir().join(format!("cyclik-test-reproduce-{}", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cyclik"))
        .args(["reproduce", "--out", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // no temporary file left behind (`.NAME.cyclik-tmp-PID-XXXXXX`, see
    // cyclik::output), nor anything else: the folder holds the report only
    let leftovers: Vec<String> = listed(&dir, "")
        .into_iter()
        .filter(|n| !(n.ends_with(".csv") || n.ends_with(".svg") || n == "table.md"))
        .collect();
    assert!(leftovers.is_empty(), "reproduce left behind: {leftovers:?}");
    let fresh = |name: &str| {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(text.len() > 100, "{name} is all but empty");
        text
    };
    let csv = listed(&dir, ".csv");
    assert!(!csv.is_empty(), "reproduce wrote no CSV");
    assert_eq!(
        listed(&root().join("data/figures"), ".csv"),
        csv,
        "data/figures holds files reproduce does not write, or lacks some: {FIX}"
    );
    for name in &csv {
        same_csv(name, &read(&format!("data/figures/{name}")), &fresh(name));
    }
    let svg = listed(&dir, ".svg");
    assert_eq!(
        listed(&root().join("docs/figures"), ".svg"),
        svg,
        "docs/figures holds figures reproduce does not draw, or lacks some: {FIX}"
    );
    for name in &svg {
        assert!(
            read(&format!("docs/figures/{name}")) == fresh(name),
            "docs/figures/{name} {FIX}"
        );
    }
    let table = fresh("table.md");
    assert_eq!(
        read("docs/figures/table.md"),
        table,
        "docs/figures/table.md {FIX}"
    );
    let readme = read("README.md");
    assert_eq!(
        splice_table(&readme, &table).as_deref(),
        Some(readme.as_str()),
        "the README's table {FIX}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
