//! Files: waypoint CSV in, atomic writes out.

use crate::Error;
use std::io::Write;
use std::path::{Path as FsPath, PathBuf};

/// Reads `x,y` waypoints from CSV (a header line `x,y` is allowed).
pub fn read_waypoints(file: &FsPath) -> Result<Vec<[f64; 2]>, Error> {
    let text = std::fs::read_to_string(file).map_err(|source| Error::Io {
        path: file.to_path_buf(),
        source,
    })?;
    let bad = |line: usize, message: String| Error::ProblemFile {
        path: file.to_path_buf(),
        message: format!("line {line}: {message}"),
    };
    let mut points = vec![];
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') || (i == 0 && line.replace(' ', "") == "x,y") {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != 2 {
            return Err(bad(
                i + 1,
                format!("expected x,y, got {} fields", fields.len()),
            ));
        }
        let mut p = [0.0; 2];
        for (k, f) in fields.iter().enumerate() {
            p[k] = f
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(i + 1, format!("'{f}' is not a finite number")))?;
        }
        points.push(p);
    }
    Ok(points)
}

pub(crate) fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before
        .rfind('\n')
        .map_or(before.len(), |i| before.len() - i - 1)
        + 1;
    (line, col)
}

/// Writes a file atomically: a temporary file in the same folder, flushed, then
/// renamed over the target, so a killed run leaves the old file whole.
pub fn write_atomic(path: &FsPath, bytes: &[u8]) -> Result<(), Error> {
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path.file_name().ok_or_else(|| Error::BadInput {
        what: "output path",
        message: format!("{} names no file", path.display()),
    })?;
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(io)
}
