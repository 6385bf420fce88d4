//! `cyclik batch`: one problem per JSON line in, one result per JSON line
//! out, in input order, in chunks run in parallel (docs/batch.md).

use crate::app::{Failure, clap_line};
use crate::args::{BatchArgs, Cli, Cmd};
use crate::format::one_line;
use crate::json::{BatchErrorJson, line};
use clap::Parser;
use cyclik::Error;
use rayon::prelude::*;
use serde::Serialize;
use serde_json::Value;
use std::io::{BufRead, BufReader, BufWriter, Read, Write};
use std::path::PathBuf;

/// Lines read, run in parallel and written before the next are read.
const CHUNK: usize = 64;

/// One line's result: its JSON text, and whether a search failed.
struct Outcome {
    text: String,
    search_failed: bool,
}

/// The command line of a batch line: `cyclik COMMAND --key=value ... --json`.
fn args_of(text: &str) -> Result<Vec<String>, String> {
    let v: Value = serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
    let Value::Object(map) = v else {
        return Err("not a JSON object".into());
    };
    let command = match map.get("command") {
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
    for (key, value) in &map {
        if key == "command" || key == "json" {
            continue;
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
fn one(n: usize, text: &str) -> Outcome {
    let args = match args_of(text) {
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
    }
}

/// Reads up to [`CHUNK`] lines: (line number, text or why it is not text).
fn read_chunk(
    r: &mut impl BufRead,
    next: &mut usize,
) -> std::io::Result<Vec<(usize, Result<String, String>)>> {
    let mut out = vec![];
    let mut buf = vec![];
    while out.len() < CHUNK {
        buf.clear();
        if r.read_until(b'\n', &mut buf)? == 0 {
            break;
        }
        *next += 1;
        let text = String::from_utf8(buf.clone()).map_err(|_| "not UTF-8 text".to_string());
        if matches!(&text, Ok(t) if t.trim().is_empty()) {
            continue;
        }
        out.push((*next, text.map(|t| t.trim().to_string())));
    }
    Ok(out)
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
    let out_name = a.out.clone().unwrap_or_else(|| PathBuf::from("-"));
    let out_err = |source| {
        Failure::Input(Error::Io {
            path: out_name.clone(),
            source,
        })
    };
    let tmp = a.out.as_ref().filter(|p| p.as_os_str() != "-").map(|p| {
        let dir = p
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .map_or(PathBuf::from("."), |d| d.to_path_buf());
        let name = p
            .file_name()
            .map_or("batch".into(), |n| n.to_string_lossy().into_owned());
        (
            dir.join(format!(".{name}.tmp-{}", std::process::id())),
            p.clone(),
        )
    });
    let mut writer: Box<dyn Write> = match &tmp {
        Some((t, _)) => Box::new(BufWriter::new(std::fs::File::create(t).map_err(out_err)?)),
        None => Box::new(BufWriter::new(std::io::stdout())),
    };
    let (mut next, mut failed) = (a.first_line - 1, 0);
    let result = (|| -> Result<(), Failure> {
        loop {
            let chunk = read_chunk(&mut reader, &mut next).map_err(in_err)?;
            if chunk.is_empty() {
                return Ok(());
            }
            let outcomes: Vec<Outcome> = chunk
                .par_iter()
                .map(|(n, text)| match text {
                    Ok(t) => one(*n, t),
                    Err(e) => error(*n, e.clone(), "bad_input"),
                })
                .collect();
            for o in outcomes {
                failed += usize::from(o.search_failed);
                writeln!(writer, "{}", o.text).map_err(out_err)?;
            }
            writer.flush().map_err(out_err)?;
        }
    })();
    drop(writer);
    if let Some((t, target)) = &tmp {
        if result.is_ok() {
            std::fs::rename(t, target).map_err(out_err)?;
        } else {
            let _ = std::fs::remove_file(t);
        }
    }
    result?;
    if failed > 0 {
        return Err(Failure::Search(format!(
            "{failed} line(s) of the batch had a search that failed (see their results)"
        )));
    }
    Ok(())
}
