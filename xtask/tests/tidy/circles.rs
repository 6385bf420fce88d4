//! No import circle between the files of a crate: a file names another
//! (by `crate::…` or `super::…`, in a `use` or inline) only where that other
//! does not, directly or through others, name it back. `lib.rs` and
//! `main.rs` declare and re-export and are left out, as is a module's
//! naming of its own parent (which declares it); unit tests
//! (`#[cfg(test)]` onwards) are left out.

use super::{root, rust_files};
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The circles that are known and not yet broken, by crate: each test run
/// fails on a circle not listed here (break it: move what both files need
/// into a file of its own), and on a listed one that is gone (then delete
/// its line).
const KNOWN: &[(&str, &[&str])] = &[];

/// A crate's files: module path (`a::b`) → its text, comments and unit
/// tests removed.
fn modules(src: &Path) -> BTreeMap<String, String> {
    let mut files = vec![];
    rust_files(src, &mut files);
    let mut out = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(src).unwrap().with_extension("");
        let mut name = rel
            .to_string_lossy()
            .replace(std::path::MAIN_SEPARATOR, "::");
        if let Some(parent) = name.strip_suffix("::mod") {
            name = parent.to_string();
        }
        let text = std::fs::read_to_string(&f).unwrap();
        // a unit-test module (not a test-only method) ends the file's code
        let text = text.split("#[cfg(test)]\nmod ").next().unwrap_or("");
        let code: String = text
            .lines()
            .map(|l| l.split("//").next().unwrap_or(""))
            .collect::<Vec<_>>()
            .join("\n");
        out.insert(name, code);
    }
    out
}

/// The names a file defines at its top level with `pub` (any visibility
/// qualifier): functions, types, traits, constants, statics.
fn defined(code: &str) -> Vec<String> {
    let mut out = vec![];
    for line in code.lines() {
        let Some(rest) = line.strip_prefix("pub") else {
            continue;
        };
        let rest = match rest.strip_prefix('(') {
            Some(r) => r.split_once(')').map_or("", |(_, r)| r),
            None => rest,
        };
        let mut words = rest.split_whitespace();
        let mut w = words.next().unwrap_or("");
        if w == "const" || w == "unsafe" || w == "async" {
            let next = words.clone().next().unwrap_or("");
            if ["fn", "unsafe"].contains(&next) {
                w = words.next().unwrap_or("");
            }
        }
        if w == "unsafe" {
            w = words.next().unwrap_or("");
        }
        if ["fn", "struct", "enum", "trait", "type", "const", "static"].contains(&w) {
            let name: String = words
                .next()
                .unwrap_or("")
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if !name.is_empty() {
                out.push(name);
            }
        }
    }
    out
}

/// The paths of `code` that start at `crate::` or `super::`, each as its
/// segments (a `use` group `{a, b::c}` gives one path per leaf), with how
/// many `super`s it starts with (`None` for `crate`).
fn paths(code: &str) -> Vec<(Option<usize>, Vec<String>)> {
    let b = code.as_bytes();
    let mut out = vec![];
    let mut i = 0;
    let ident_at = |i: usize| i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_');
    while i < b.len() {
        let boundary = i == 0 || !ident_at(i - 1);
        let (start, supers) = if boundary && b[i..].starts_with(b"crate::") {
            (i + 7, None)
        } else if boundary && b[i..].starts_with(b"super::") {
            let mut j = i;
            let mut n = 0;
            while b[j..].starts_with(b"super::") {
                j += 7;
                n += 1;
            }
            (j, Some(n))
        } else {
            i += 1;
            continue;
        };
        let mut j = start;
        let mut leaves = vec![];
        tree(code, &mut j, vec![], &mut leaves);
        out.extend(leaves.into_iter().map(|l| (supers, l)));
        i = j.max(i + 1);
    }
    out
}

/// One use-tree at `*j`: `seg(::seg)*` ending in a leaf or `::{tree, …}`.
fn tree(code: &str, j: &mut usize, mut prefix: Vec<String>, out: &mut Vec<Vec<String>>) {
    let b = code.as_bytes();
    let skip_ws = |j: &mut usize| {
        while *j < b.len() && b[*j].is_ascii_whitespace() {
            *j += 1;
        }
    };
    loop {
        skip_ws(j);
        if *j < b.len() && b[*j] == b'{' {
            *j += 1;
            loop {
                skip_ws(j);
                if *j >= b.len() || b[*j] == b'}' {
                    *j += 1;
                    return;
                }
                tree(code, j, prefix.clone(), out);
                skip_ws(j);
                if *j < b.len() && b[*j] == b',' {
                    *j += 1;
                }
            }
        }
        let s = *j;
        while *j < b.len() && (b[*j].is_ascii_alphanumeric() || b[*j] == b'_') {
            *j += 1;
        }
        if s == *j {
            if !prefix.is_empty() {
                out.push(prefix);
            }
            return;
        }
        prefix.push(code[s..*j].to_string());
        if b[*j..].starts_with(b"::") {
            *j += 2;
        } else {
            out.push(prefix);
            return;
        }
    }
}

/// The files each file names, within one crate.
fn edges(mods: &BTreeMap<String, String>) -> BTreeMap<String, BTreeSet<String>> {
    let roots = ["lib", "main"];
    let mut defs: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (m, code) in mods {
        for d in defined(code) {
            defs.entry(d).or_default().insert(m.clone());
        }
    }
    let mut out: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for (m, code) in mods {
        if roots.contains(&m.as_str()) {
            continue;
        }
        let here: Vec<&str> = m.split("::").collect();
        let mut to = BTreeSet::new();
        for (supers, segs) in paths(code) {
            let base: Vec<&str> = match supers {
                None => vec![],
                Some(n) => here[..here.len().saturating_sub(n)].to_vec(),
            };
            let mut cur: Vec<String> = base.iter().map(|s| s.to_string()).collect();
            let mut target = None;
            for seg in &segs {
                let mut cand = cur.clone();
                cand.push(seg.clone());
                if mods.contains_key(&cand.join("::")) {
                    cur = cand;
                    target = Some(cur.join("::"));
                    continue;
                }
                if cur.is_empty() {
                    // a name the crate's root re-exports: where it is defined
                    for d in defs.get(seg).into_iter().flatten() {
                        to.insert(d.clone());
                    }
                }
                break;
            }
            to.extend(target);
        }
        to.remove(m);
        for r in roots {
            to.remove(r);
        }
        // a module's own ancestors (`reproduce` for `reproduce::plots`)
        // declare it, as the crate's root does: naming them is no circle
        to.retain(|t| !m.starts_with(&format!("{t}::")));
        out.insert(m.clone(), to);
    }
    out
}

/// The circles: the strongly connected components of more than one file
/// (Tarjan), each sorted.
fn circles(edges: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    struct S<'a> {
        e: &'a BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on: BTreeSet<&'a str>,
        out: Vec<Vec<String>>,
    }
    fn visit<'a>(s: &mut S<'a>, v: &'a str) {
        let i = s.index.len();
        s.index.insert(v, i);
        s.low.insert(v, i);
        s.stack.push(v);
        s.on.insert(v);
        for w in s.e.get(v).into_iter().flatten() {
            let w = w.as_str();
            if !s.e.contains_key(w) {
                continue;
            }
            if !s.index.contains_key(w) {
                visit(s, w);
                let l = s.low[v].min(s.low[w]);
                s.low.insert(v, l);
            } else if s.on.contains(w) {
                let l = s.low[v].min(s.index[w]);
                s.low.insert(v, l);
            }
        }
        if s.low[v] == s.index[v] {
            let mut comp = vec![];
            while let Some(w) = s.stack.pop() {
                s.on.remove(w);
                comp.push(w.to_string());
                if w == v {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                s.out.push(comp);
            }
        }
    }
    let mut s = S {
        e: edges,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: vec![],
        on: BTreeSet::new(),
        out: vec![],
    };
    for v in edges.keys() {
        if !s.index.contains_key(v.as_str()) {
            visit(&mut s, v);
        }
    }
    s.out.sort();
    s.out
}

#[test]
fn no_import_circle_between_files() {
    let mut found: BTreeSet<(String, Vec<String>)> = BTreeSet::new();
    let mut why = vec![];
    let (mut crates, mut named) = (0, 0);
    for dir in std::fs::read_dir(root().join("crates"))
        .unwrap()
        .filter_map(|e| e.ok())
    {
        let src = dir.path().join("src");
        if !src.is_dir() {
            continue;
        }
        let name = dir.file_name().to_string_lossy().into_owned();
        let e = edges(&modules(&src));
        crates += 1;
        named += e.values().map(BTreeSet::len).sum::<usize>();
        for c in circles(&e) {
            let set: BTreeSet<&String> = c.iter().collect();
            let how: Vec<String> = c
                .iter()
                .map(|a| {
                    let to: Vec<&String> = e[a].iter().filter(|b| set.contains(b)).collect();
                    format!("{a} -> {to:?}")
                })
                .collect();
            why.push(format!("{name}: {}", how.join("; ")));
            found.insert((name.clone(), c));
        }
    }
    // not vacuous: the crates were found and their files name each other
    assert!(
        crates >= 8 && named >= 200,
        "{crates} crates, {named} edges: the scan found too little"
    );
    let known: BTreeSet<(String, Vec<String>)> = KNOWN
        .iter()
        .map(|(c, files)| (c.to_string(), files.iter().map(|f| f.to_string()).collect()))
        .collect();
    let new: Vec<_> = found.difference(&known).collect();
    let gone: Vec<_> = known.difference(&found).collect();
    assert!(
        new.is_empty(),
        "import circles between files: {new:?}\n{}\nbreak each: move what the files of a circle both need into a file of its own that names neither",
        why.join("\n")
    );
    assert!(
        gone.is_empty(),
        "these known circles are broken now: delete them from KNOWN in xtask/tests/tidy/circles.rs: {gone:?}"
    );
}

#[test]
fn the_circle_finder_finds_a_circle() {
    let mods: BTreeMap<String, String> = [
        ("a", "use crate::b::B;\npub struct A;"),
        ("b", "pub struct B(crate::A);"),
        ("c", "use super::a;\nuse crate::{b::B, A};"),
        ("lib", "mod a; mod b; mod c; pub use a::A;"),
    ]
    .into_iter()
    .map(|(a, b)| (a.to_string(), b.to_string()))
    .collect();
    let e = edges(&mods);
    assert_eq!(circles(&e), vec![vec!["a".to_string(), "b".to_string()]]);
    assert!(e["c"].contains("a") && e["c"].contains("b"), "{e:?}");
}
