//! The facade's root is its door: at most 40 documented names (the problem
//! described, built, solved, and what comes back); everything else lives in
//! its modules (`cyclik::periodic`, `cyclik::bounds`, …). The former root
//! paths of those stay, hidden, for code written against them; the crates of
//! this repository use the module paths.

use super::{root, rust_files};
use std::collections::{BTreeMap, BTreeSet};

/// The most names the facade's root may document (its modules aside).
const MOST: usize = 40;

/// The names of the `use` items in `text` (after `use`, up to `;`): the last
/// segment of each path, or its `as` alias.
fn used_names(text: &str) -> Vec<String> {
    let mut out = vec![];
    let cleaned = text.replace(['{', '}', '\n'], ",");
    for part in cleaned.split(',') {
        let part = part.trim().trim_end_matches(';').trim();
        if part.is_empty() {
            continue;
        }
        let name = match part.split_once(" as ") {
            Some((_, alias)) => alias.trim(),
            None => part.rsplit("::").next().unwrap_or(part).trim(),
        };
        if !name.is_empty() && name != "*" && name != "self" {
            out.push(name.to_string());
        }
    }
    out
}

/// The items of a `use` group's body (after its `{`, up to its `}`), split at
/// its own commas: `a`, `b as c`, `m::{d, e}`.
fn items(body: &str) -> Vec<&str> {
    let (mut out, mut depth, mut from) = (vec![], 0usize, 0);
    for (i, ch) in body.char_indices() {
        match ch {
            '{' => depth += 1,
            '}' if depth == 0 => {
                out.push(body[from..i].trim());
                return out.into_iter().filter(|s| !s.is_empty()).collect();
            }
            '}' => depth -= 1,
            ',' if depth == 0 => {
                out.push(body[from..i].trim());
                from = i + 1;
            }
            _ => {}
        }
    }
    out.push(body[from..].trim());
    out.into_iter().filter(|s| !s.is_empty()).collect()
}

/// The facade's lib.rs: (the root's documented names, its modules, and
/// each name a module holds → that module).
fn facade() -> (BTreeSet<String>, BTreeSet<String>, BTreeMap<String, String>) {
    let text = std::fs::read_to_string(root().join("crates/cyclik/src/lib.rs")).unwrap();
    let (mut documented, mut modules, mut held) =
        (BTreeSet::new(), BTreeSet::new(), BTreeMap::new());
    let mut depth = 0usize;
    let mut module: Option<String> = None;
    let mut hidden = false;
    // a `pub use` being read, and the depth it began at
    let mut statement: Option<(String, usize)> = None;
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("").trim();
        if let Some((s, _)) = statement.as_mut() {
            s.push_str(code);
            s.push('\n');
        } else if let Some(rest) = code.strip_prefix("pub use ") {
            statement = Some((format!("{rest}\n"), depth));
        } else if depth == 0 {
            let words: Vec<&str> = code.split_whitespace().collect();
            let kinds = ["mod", "enum", "struct", "type", "trait", "static", "const"];
            // `pub const fn f`, `pub unsafe fn f`: the kind is `fn`
            let kind = words
                .iter()
                .position(|w| *w == "fn")
                .or_else(|| words.iter().position(|w| kinds.contains(w)))
                .filter(|&k| k + 1 < words.len());
            if words.first() == Some(&"pub")
                && !hidden
                && let Some(k) = kind
            {
                let name = words[k + 1]
                    .trim_end_matches([';', '{', '<', '(', ':'])
                    .to_string();
                match words[k] {
                    "mod" => {
                        modules.insert(name.clone());
                        if code.ends_with('{') {
                            module = Some(name);
                        }
                    }
                    "enum" | "struct" | "type" | "fn" | "trait" | "const" | "static" => {
                        documented.insert(name);
                    }
                    _ => {}
                }
            }
        }
        if let Some((s, began)) = &statement
            && s.trim_end().ends_with(';')
        {
            let names = used_names(s);
            match (&module, *began) {
                (Some(m), 1) => names.into_iter().for_each(|n| {
                    held.entry(n).or_insert_with(|| m.clone());
                }),
                // a glob at the root documents what no count can see
                (None, 0) if !hidden => {
                    assert!(
                        !s.contains('*'),
                        "crates/cyclik/src/lib.rs documents a glob at its root (`pub use {}`): \
                         name each item, or hide the glob with #[doc(hidden)]",
                        s.trim()
                    );
                    documented.extend(names)
                }
                // a hidden re-export of one module's item (`output::Output`)
                (None, 0) if !s.contains('*') => {
                    let path = s.trim_start_matches("crate::");
                    let module = path.split("::").next().unwrap_or("").to_string();
                    for n in names {
                        held.entry(n).or_insert_with(|| module.clone());
                    }
                }
                _ => {}
            }
            statement = None;
            hidden = false;
        } else if statement.is_none() {
            // a blank line, a comment or another attribute keeps a
            // #[doc(hidden)] for the item after it
            hidden = code == "#[doc(hidden)]"
                || (code.starts_with("#[doc(hidden)]") && code.contains(" use "))
                || (hidden && (code.is_empty() || code.starts_with("#[")));
        }
        depth += code.matches('{').count();
        depth -= code.matches('}').count().min(depth);
        if depth == 0 {
            module = None;
        }
    }
    (documented, modules, held)
}

#[test]
fn the_facade_root_documents_at_most_forty_names() {
    let (documented, modules, held) = facade();
    assert!(
        documented.contains("ProblemSpec")
            && modules.contains("periodic")
            && held.contains_key("solve_gradient"),
        "the reading of crates/cyclik/src/lib.rs found {documented:?}, modules {modules:?}"
    );
    assert!(
        documented.len() <= MOST,
        "the facade's root documents {} names, at most {MOST}: move some into its modules \
         (and keep the old path with a #[doc(hidden)] re-export): {documented:?}",
        documented.len()
    );
}

#[test]
fn the_repository_uses_the_module_paths_of_the_facade() {
    let (documented, _, held) = facade();
    let hidden: BTreeMap<&String, &String> = held
        .iter()
        .filter(|(n, _)| !documented.contains(*n))
        .collect();
    let mut files = vec![];
    for dir in [
        "crates/cyclik-cli",
        "crates/cyclik-python",
        "xtask",
        "crates/cyclik/examples",
        "crates/cyclik/benches",
    ] {
        rust_files(&root().join(dir), &mut files);
    }
    let mut found = vec![];
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        // `cyclik::{a, b}` and `cyclik::a`, not `cyclik::module::a`
        let mut at = 0;
        while let Some(k) = text[at..].find("cyclik::") {
            let start = at + k;
            at = start + "cyclik::".len();
            // not `my_cyclik::` nor `x::cyclik::`; `::cyclik::` is the facade
            let ident = |c: char| c.is_alphanumeric() || c == '_';
            let head = &text[..start];
            let rooted = head.strip_suffix("::");
            if head.chars().next_back().is_some_and(ident)
                || rooted.is_some_and(|h| h.chars().next_back().is_some_and(ident))
            {
                continue;
            }
            let rest = &text[at..];
            let names = if let Some(body) = rest.strip_prefix('{') {
                // the group's own items: `m::{…}` and `m::x` name a module path
                items(body)
                    .into_iter()
                    .filter(|i| !i.contains("::"))
                    .map(|i| i.split(" as ").next().unwrap_or(i).trim().to_string())
                    .collect()
            } else {
                // a module (`periodic`) is no hidden name; a hidden type followed
                // by `::` and its function is one
                let name: String = rest.chars().take_while(|c| ident(*c)).collect();
                vec![name]
            };
            for n in names {
                if let Some(m) = hidden.get(&n) {
                    let line = text[..start].lines().count();
                    found.push(format!(
                        "{}:{line}: cyclik::{n} is cyclik::{m}::{n}",
                        f.display()
                    ));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "use the facade's module paths: {found:#?}"
    );
}
