//! `cyclik batch`: one problem per JSON line in, one result per JSON line
//! out, in input order, in chunks run in parallel (docs/batch.md).

use crate::app::clap_line;
use crate::args::{BatchArgs, Cli, Cmd};
use crate::failure::Failure;
use crate::format::one_line;
use crate::json::{BatchErrorJson, line};
use clap::Parser;
use cyclik::Error;
use rayon::prelude::*;
use serde::Serialize;
use serde_json::Value;
use std::io::{BufRead, BufReader, Read, Write};
use std::path::PathBuf;

/// Lines read, run in parallel and written before the next are read.
const CHUNK: usize = 64;

/// The longest input line, in bytes (1 MiB); a longer one ends the batch
/// with an error object for it (exit 2), having read at most this much of it.
pub(crate) const MAX_LINE: usize = 1 << 20;

/// A JSON object's keys and values in their order, a key given twice refused
/// (serde_json's own map keeps the last silently).
struct Keys(Vec<(String, Value)>);

impl<'de> serde::Deserialize<'de> for Keys {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Keys;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a JSON object")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, mut m: A) -> Result<Keys, A::Error> {
                let mut keys: Vec<(String, Value)> = vec![];
                while let Some((k, v)) = m.next_entry::<String, Value>()? {
                    if keys.iter().any(|(seen, _)| *seen == k) {
                        return Err(serde::de::Error::custom(format!(
                            "the key \"{k}\" is given twice: give it once"
                        )));
                    }
                    keys.push((k, v));
                }
                Ok(Keys(keys))
            }
        }
        d.deserialize_map(V)
    }
}

impl Keys {
    /// A batch line's keys: one line saying why when it is not JSON, not an
    /// object, or gives a key twice.
    fn parse(text: &str) -> Result<Self, String> {
        serde_json::from_str(text).map_err(|e| {
            if e.is_syntax() || e.is_eof() {
                format!("not JSON: {e}")
            } else {
                e.to_string()
            }
        })
    }

    fn get(&self, key: &str) -> Option<&Value> {
        self.0.iter().find(|(k, _)| k == key).map(|(_, v)| v)
    }

    /// The trajectory file the line writes (`"trajectory"`, not `-`), as an
    /// absolute path, for the check that no two lines write the same file.
    fn trajectory(&self) -> Option<PathBuf> {
        let t = self.get("trajectory")?.as_str()?;
        (t != "-").then(|| std::path::absolute(t).unwrap_or_else(|_| PathBuf::from(t)))
    }
}

/// One line's result: its JSON text, and whether a search failed.
struct Outcome {
    text: String,
    search_failed: bool,
}

/// The command line of a batch line: `cyclik COMMAND --key=value ... --json`.
fn args_of(keys: &Keys) -> Result<Vec<String>, String> {
    let command = match keys.get("command") {
        Some(Value::String(c)) => c.clone(),
        Some(other) => return Err(format!("command is {other}, not a string")),
        None => {
            return Err(
                "no \"command\": give one of solve, sweep, extremals, periodic, drift".into(),
            );
        }
    };
    if !["solve", "sweep", "extremals", "periodic", "drift"].contains(&command.as_str()) {
        return Err(format!(
            "command '{command}' cannot run in a batch: give one of solve, sweep, extremals, periodic, drift"
        ));
    }
    let mut args = vec!["cyclik".to_string(), command];
    for (key, value) in &keys.0 {
        if key == "command" || key == "json" {
            continue;
        }
        if key == "out" {
            return Err(
                "\"out\" is not a key of a batch line: each line's result is its JSON line of the batch's output"
                    .into(),
            );
        }
        let flag = format!("--{}", key.replace('_', "-"));
        let scalar = |v: &Value| match v {
            Value::Number(n) => Ok(n.to_string()),
            Value::String(s) => Ok(s.clone()),
            other => Err(format!(
                "{key} is {other}: give a number, a string or a list of numbers"
            )),
        };
        match value {
            Value::Null | Value::Bool(false) => {}
            Value::Bool(true) => args.push(flag),
            Value::Array(items) => {
                let parts: Result<Vec<String>, String> = items.iter().map(scalar).collect();
                args.push(format!("{flag}={}", parts?.join(",")));
            }
            other => args.push(format!("{flag}={}", scalar(other)?)),
        }
    }
    args.push("--json".into());
    Ok(args)
}

/// Parses one batch line and checks the problem it describes, without
/// running it: the one-line reason it would be refused, if any (for the
/// fuzz tests; [`crate::check_args`] for a command line).
pub fn check_line(text: &str) -> Result<(), String> {
    let args = args_of(&Keys::parse(text)?)?;
    let cmd = Cli::try_parse_from(&args).map_err(|e| clap_line(&e))?.cmd;
    match cmd.problem() {
        Some(problem) => problem
            .spec()
            .and_then(|s| s.build_any())
            .map(|_| ())
            .map_err(|e| crate::app::input_line(&e)),
        None => Ok(()),
    }
}

fn json_with_line<J: Serialize>(n: usize, json: &J) -> String {
    let text = line(json);
    format!("{{\"line\":{n},{}", text.strip_prefix('{').unwrap_or("}"))
}

fn error(n: usize, error: String, kind: &'static str) -> Outcome {
    Outcome {
        text: line(&BatchErrorJson {
            line: n,
            error: one_line(&error),
            kind,
        }),
        search_failed: kind == "search_failed",
    }
}

/// Runs one line (1-based number `n`).
fn one(n: usize, keys: &Keys) -> Outcome {
    let args = match args_of(keys) {
        Ok(a) => a,
        Err(e) => return error(n, e, "bad_input"),
    };
    let cmd = match Cli::try_parse_from(&args) {
        Ok(c) => c.cmd,
        Err(e) => return error(n, clap_line(&e), "bad_input"),
    };
    let ran = match cmd {
        Cmd::Solve(a) => super::solve::compute(&a).map(|r| (json_with_line(n, &r.json), r.failed)),
        Cmd::Sweep(a) => super::sweep::compute(&a).map(|r| (json_with_line(n, &r.json), r.failed)),
        Cmd::Extremals(a) => {
            super::extremals::compute(&a).map(|r| (json_with_line(n, &r.json), r.failed))
        }
        Cmd::Periodic(a) => {
            super::periodic::compute(&a).map(|r| (json_with_line(n, &r.json), r.failed))
        }
        Cmd::Drift(a) => super::drift::compute(&a).map(|r| (json_with_line(n, &r.json), r.failed)),
        Cmd::Batch(_) | Cmd::Reproduce(_) | Cmd::Animate(_) | Cmd::Inspect(_) => {
            return error(n, "this command cannot run in a batch".into(), "bad_input");
        }
    };
    match ran {
        Ok((text, failed)) => Outcome {
            text,
            search_failed: failed.is_some(),
        },
        Err(Failure::Input(e)) => error(n, crate::app::input_line(&e), "bad_input"),
        Err(Failure::Search(why)) => error(n, why, "search_failed"),
        Err(Failure::Internal(why)) => error(n, why, "internal_error"),
        // a batch line writes no standard output of its own
        Err(Failure::Closed) => error(n, "standard output closed".into(), "bad_input"),
    }
}

/// One input line: its text, why it is not text, or that it is longer than
/// [`MAX_LINE`] (the batch stops there).
enum Line {
    Text(String),
    NotText(String),
    TooLong,
}

/// Reads up to [`CHUNK`] lines (line number, line), never holding more than
/// [`MAX_LINE`] bytes of one; a UTF-8 byte-order mark at the very start is
/// dropped.
fn read_chunk(r: &mut impl BufRead, next: &mut usize) -> std::io::Result<Vec<(usize, Line)>> {
    let mut out = vec![];
    let mut buf = vec![];
    while out.len() < CHUNK {
        buf.clear();
        let (read, too_long) = read_line_capped(r, &mut buf)?;
        if read == 0 {
            break;
        }
        let first = *next == 0;
        *next += 1;
        if too_long {
            out.push((*next, Line::TooLong));
            break;
        }
        let bytes = match (first, buf.strip_prefix("\u{feff}".as_bytes())) {
            (true, Some(rest)) => rest,
            _ => &buf[..],
        };
        let line = match std::str::from_utf8(bytes) {
            Ok(t) if t.trim().is_empty() => continue,
            Ok(t) => Line::Text(t.trim().to_string()),
            Err(_) => Line::NotText("not UTF-8 text".into()),
        };
        out.push((*next, line));
    }
    Ok(out)
}

/// Appends one line (its newline included) to `buf`, or the first
/// `MAX_LINE + 1` bytes of a longer one: (bytes read, whether it was longer).
fn read_line_capped(r: &mut impl BufRead, buf: &mut Vec<u8>) -> std::io::Result<(usize, bool)> {
    let mut read = 0;
    loop {
        let chunk = match r.fill_buf() {
            Ok(c) => c,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if chunk.is_empty() {
            return Ok((read, false));
        }
        let (take, done) = match chunk.iter().position(|&b| b == b'\n') {
            Some(i) => (i + 1, true),
            None => (chunk.len(), false),
        };
        let room = MAX_LINE + 1 - buf.len();
        let take_now = take.min(room);
        buf.extend_from_slice(&chunk[..take_now]);
        r.consume(take_now);
        read += take_now;
        if buf.len() > MAX_LINE {
            return Ok((read, true));
        }
        if done {
            return Ok((read, false));
        }
    }
}

pub(crate) fn run(a: BatchArgs) -> Result<(), Failure> {
    let input_name = a.input.clone().unwrap_or_else(|| PathBuf::from("-"));
    let in_err = |source| {
        Failure::Input(Error::Io {
            path: input_name.clone(),
            source,
        })
    };
    let mut reader: Box<dyn BufRead> = match &a.input {
        Some(p) if p.as_os_str() != "-" => {
            Box::new(BufReader::new(std::fs::File::open(p).map_err(in_err)?))
        }
        _ => Box::new(BufReader::new(Box::new(std::io::stdin()) as Box<dyn Read>)),
    };
    // opened first: a directory or an unwritable folder fails before the work
    let mut out = match &a.out {
        Some(p) => cyclik::output::Output::create(p)?,
        None => cyclik::output::Output::stdout(),
    };
    let (mut next, mut failed) = (a.first_line - 1, 0);
    // which line first wrote each trajectory file
    let mut writers: std::collections::HashMap<PathBuf, usize> = Default::default();
    let mut too_long = None;
    loop {
        let chunk = read_chunk(&mut reader, &mut next).map_err(in_err)?;
        if chunk.is_empty() {
            break;
        }
        let outcomes: Vec<Outcome> = chunk
            .iter()
            .map(|(n, l)| match l {
                Line::Text(t) => {
                    let keys = Keys::parse(t).map_err(|e| error(*n, e, "bad_input"))?;
                    match keys.trajectory() {
                        Some(path) => match writers.get(&path) {
                            Some(first) => Err(error(
                                *n,
                                format!(
                                    "trajectory {} is also written by line {first}: give each line its own file",
                                    path.display()
                                ),
                                "bad_input",
                            )),
                            None => {
                                writers.insert(path, *n);
                                Ok((*n, keys))
                            }
                        },
                        None => Ok((*n, keys)),
                    }
                }
                Line::NotText(e) => Err(error(*n, e.clone(), "bad_input")),
                Line::TooLong => {
                    too_long = Some(*n);
                    Err(error(
                        *n,
                        format!("the line is longer than {} MiB, the most a batch line may be: the batch stops here", MAX_LINE >> 20),
                        "bad_input",
                    ))
                }
            })
            .collect::<Vec<_>>()
            .into_par_iter()
            .map(|l| match l {
                Ok((n, keys)) => one(n, &keys),
                Err(o) => o,
            })
            .collect();
        for o in outcomes {
            failed += usize::from(o.search_failed);
            writeln!(out, "{}", o.text).map_err(|e| crate::format::write_error(&out, e))?;
        }
        out.flush()
            .map_err(|e| crate::format::write_error(&out, e))?;
        if too_long.is_some() {
            break;
        }
    }
    crate::format::commit(out)?;
    if let Some(n) = too_long {
        return Err(Failure::Input(Error::BadInput {
            what: "batch input",
            message: format!(
                "{} line {n} is longer than {} MiB: the batch stopped there (results up to it are written)",
                input_name.display(),
                MAX_LINE >> 20
            ),
        }));
    }
    if failed > 0 {
        return Err(Failure::Search(format!(
            "{failed} line(s) of the batch had a search that failed (see their results)"
        )));
    }
    Ok(())
}
