//! Files: waypoint CSV in (atomic writes out: `output.rs`).

use crate::Error;
use std::path::Path as FsPath;

/// Reads `x,y` waypoints (a planar arm's) from CSV: see
/// [`read_waypoints_of`].
pub fn read_waypoints(file: &FsPath) -> Result<Vec<[f64; 2]>, Error> {
    read_waypoints_of::<2>(file)
}

/// Reads `x,y,z` waypoints (a robot's, in metres) from CSV: see
/// [`read_waypoints_of`].
pub fn read_waypoints3(file: &FsPath) -> Result<Vec<[f64; 3]>, Error> {
    read_waypoints_of::<3>(file)
}

/// Reads a robot's waypoints from CSV: `x,y,z` (metres), or six columns
/// `x,y,z,rx,ry,rz` that add each waypoint's orientation as a rotation
/// vector (radians, base frame), returned apart. The first line that is
/// not a comment says which (as a header or by its count of fields).
pub fn read_waypoints_space(file: &FsPath) -> Result<Waypoints3, Error> {
    let text = read_capped(file, MAX_WAYPOINT_BYTES, "waypoint file")?;
    let first = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'));
    if first.is_some_and(|l| l.split(',').count() == 6) {
        let rows = read_waypoints_of::<6>(file)?;
        let points = rows.iter().map(|r| [r[0], r[1], r[2]]).collect();
        let rotations = rows.iter().map(|r| [r[3], r[4], r[5]]).collect();
        return Ok((points, Some(rotations)));
    }
    Ok((read_waypoints3(file)?, None))
}

/// A robot's waypoints: the positions, and the orientations (rotation
/// vectors) when the file gives them.
pub type Waypoints3 = (Vec<[f64; 3]>, Option<Vec<[f64; 3]>>);

/// Reads waypoints of D coordinates from CSV, one per line: `x,y` for
/// D = 2, `x,y,z` for D = 3, `x,y,z,rx,ry,rz` for D = 6. Empty lines and lines starting with `#` are
/// skipped, and so is the first other line when it names the columns
/// (`x,y`, `x,y,z` or `x,y,z,rx,ry,rz`). A file
/// whose lines have 2 or 3 numbers where D differs (planar waypoints for a
/// robot, waypoints in space for a planar arm) is refused as
/// [`Error::BadInput`] naming the file, the line and the way out; any other
/// malformed line as [`Error::ProblemFile`] with its line.
pub fn read_waypoints_of<const D: usize>(file: &FsPath) -> Result<Vec<[f64; D]>, Error> {
    let text = read_capped(file, MAX_WAYPOINT_BYTES, "waypoint file")?;
    let bad = |line: usize, message: String| Error::ProblemFile {
        path: file.to_path_buf(),
        message: format!("line {line}: {message}"),
    };
    let want = ["x", "y", "z", "rx", "ry", "rz"][..D.min(6)].join(",");
    let other_dim = |line: usize, got: usize| Error::BadInput {
        what: "waypoints",
        message: match got {
            2 => format!(
                "{} line {line} has 2 columns (x,y: waypoints in the plane), a robot needs x,y,z in metres: add the z column",
                file.display()
            ),
            _ => format!(
                "{} line {line} has 3 columns (x,y,z: waypoints in space, for a robot), a planar arm needs x,y: drop the z column, or give a robot (--robot FILE.urdf)",
                file.display()
            ),
        },
    };
    let mut points = vec![];
    let mut header_seen = false;
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let n = fields.len();
        let dims = (2..=3).contains(&n) && (2..=3).contains(&D) && n != D;
        if points.is_empty() && !header_seen {
            header_seen = true;
            let header = fields.join(",");
            if header == "x,y" || header == "x,y,z" || header == want {
                if dims {
                    return Err(other_dim(i + 1, n));
                }
                continue;
            }
        }
        if dims {
            return Err(other_dim(i + 1, n));
        }
        if n != D {
            return Err(bad(i + 1, format!("expected {want}, got {n} fields")));
        }
        let mut p = [0.0; D];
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

/// The most bytes a waypoint file may have (16 MiB: some 300 000 waypoints).
pub const MAX_WAYPOINT_BYTES: u64 = 16 << 20;

/// The most bytes a TOML problem file may have (1 MiB).
pub const MAX_PROBLEM_BYTES: u64 = 1 << 20;

/// Reads a text file of at most `cap` bytes (a UTF-8 byte-order mark
/// dropped), without reading more than `cap + 1` bytes of it: a larger file,
/// or an endless one (`/dev/zero`), is bad input naming the cap.
pub(crate) fn read_capped(path: &FsPath, cap: u64, what: &'static str) -> Result<String, Error> {
    use std::io::Read;
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    let f = std::fs::File::open(path).map_err(io)?;
    if f.metadata().is_ok_and(|m| m.is_dir()) {
        return Err(Error::BadInput {
            what,
            message: format!("{} is a directory: give a file", path.display()),
        });
    }
    let mut bytes = vec![];
    f.take(cap + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > cap {
        return Err(Error::BadInput {
            what,
            message: format!(
                "{} is larger than {} MiB, the most a {what} may hold: give a smaller file",
                path.display(),
                cap >> 20
            ),
        });
    }
    let text = String::from_utf8(bytes).map_err(|e| Error::BadInput {
        what,
        message: format!(
            "{} is not UTF-8 text (byte {} is not): give a text file",
            path.display(),
            e.utf8_error().valid_up_to()
        ),
    })?;
    Ok(match text.strip_prefix('\u{feff}') {
        Some(rest) => rest.to_string(),
        None => text,
    })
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
