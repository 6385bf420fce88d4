//! The documents name only files that exist.

use super::root;
use std::path::Path;

/// The top-level folders of the repository a path in a document starts
/// from.
const TOP: [&str; 7] = [
    "crates/", "docs/", "data/", "scripts/", "xtask/", ".ci/", "benches/",
];

/// The words of `text` that name a file of the repository: a backticked or
/// bare word that starts at one of [`TOP`], or a bare `name.rs`.
fn named_paths(text: &str) -> Vec<String> {
    let mut out = vec![];
    for word in text.split(|c: char| {
        c.is_whitespace()
            || matches!(
                c,
                '`' | '(' | ')' | '[' | ']' | ',' | ';' | '"' | '\'' | '<' | '>' | '|' | '*'
            )
    }) {
        // a sentence's full stop or colon is not part of the path
        let w = word.trim_end_matches(['.', ':']);
        // a line or range suffix (`file.rs:120`), a glob or a placeholder
        let w = w.split(':').next().unwrap_or("");
        if w.contains(['*', '{', '$', '…'])
            || w.ends_with('/') && !TOP.iter().any(|t| w.starts_with(t))
        {
            continue;
        }
        if TOP.iter().any(|t| w.starts_with(t)) || (w.ends_with(".rs") && !w.contains('/')) {
            out.push(w.to_string());
        }
    }
    out
}

/// Every file name under `dir` (recursively, `target` and dot folders
/// left out).
fn names(dir: &Path, out: &mut Vec<String>) {
    for e in std::fs::read_dir(dir).unwrap().filter_map(|e| e.ok()) {
        let p = e.path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_dir() {
            if name != "target" && !name.starts_with('.') {
                names(&p, out);
            }
        } else {
            out.push(name);
        }
    }
}

#[test]
fn documents_name_only_files_that_exist() {
    let root = root();
    let mut docs: Vec<std::path::PathBuf> = std::fs::read_dir(root.join("docs"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.push(root.join("README.md"));
    let mut files = vec![];
    names(&root, &mut files);
    let mut stale = vec![];
    let mut checked = 0;
    for doc in docs {
        let text = std::fs::read_to_string(&doc).unwrap();
        for p in named_paths(&text) {
            checked += 1;
            let exists = if p.contains('/') {
                root.join(&p).exists()
            } else {
                files.contains(&p)
            };
            if !exists {
                stale.push(format!(
                    "{}: {p}",
                    doc.strip_prefix(&root).unwrap_or(&doc).display()
                ));
            }
        }
    }
    stale.sort();
    stale.dedup();
    assert!(
        checked >= 100,
        "only {checked} paths found in the documents: the scan is broken"
    );
    assert!(
        stale.is_empty(),
        "documents name files that do not exist (renamed or removed): {stale:#?}; name the file as it is now, or drop the mention"
    );
}

/// The section of docs/ARCHITECTURE.md headed by `### \`crates/NAME\``.
fn section<'a>(arch: &'a str, crate_dir: &str) -> &'a str {
    let head = format!("### `crates/{crate_dir}`");
    let Some(at) = arch.find(&head) else {
        return "";
    };
    let body = &arch[at + head.len()..];
    &body[..body.find("\n### ").unwrap_or(body.len())]
}

#[test]
fn every_source_file_has_its_concept_in_the_architecture() {
    let root = root();
    let arch = std::fs::read_to_string(root.join("docs/ARCHITECTURE.md")).unwrap();
    let mut missing = vec![];
    for dir in std::fs::read_dir(root.join("crates"))
        .unwrap()
        .filter_map(|e| e.ok())
    {
        let src = dir.path().join("src");
        if !src.is_dir() {
            continue;
        }
        let name = dir.file_name().to_string_lossy().into_owned();
        let sec = section(&arch, &name);
        let mut files = vec![];
        super::rust_files(&src, &mut files);
        for f in files {
            let file = f.file_name().unwrap().to_string_lossy().into_owned();
            if ["lib.rs", "main.rs", "mod.rs"].contains(&file.as_str()) {
                continue;
            }
            let rel = f.strip_prefix(&src).unwrap().to_string_lossy().into_owned();
            if !sec.contains(&format!("`{file}`")) && !sec.contains(&rel) {
                missing.push(format!("crates/{name}/src/{rel}"));
            }
        }
    }
    missing.sort();
    assert!(
        missing.is_empty(),
        "docs/ARCHITECTURE.md's code map does not name {missing:?} in its crate's section: say in a line what each file is for (one concept per file)"
    );
}
