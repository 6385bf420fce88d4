//! The description of a problem in and out: TOML problem files, and one
//! description laid over another (a command line's flags over its problem
//! file).

use crate::files::line_col;
use crate::{Error, ProblemSpec};
use std::path::Path as FsPath;

/// The keys that name the task's path: one given over a description
/// replaces all of the description's.
const PATH_KEYS: [&str; 5] = ["circle", "ellipse", "waypoints", "circle3", "ellipse3"];

impl ProblemSpec {
    /// Reads a TOML problem file; unknown keys are refused, errors name the line
    /// and column.
    pub fn from_file(path: &FsPath) -> Result<Self, Error> {
        let text =
            crate::files::read_capped(path, crate::files::MAX_PROBLEM_BYTES, "problem file")?;
        let looks_xml = text.trim_start().starts_with('<')
            || path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("urdf") || e.eq_ignore_ascii_case("xml"));
        if looks_xml {
            return Err(Error::BadInput {
                what: "problem file",
                message: format!(
                    "{} is XML (a URDF?), not a TOML problem file: give a robot as --robot {} (key robot in a problem file)",
                    path.display(),
                    path.display()
                ),
            });
        }
        let mut spec = Self::from_toml(&text).map_err(|message| Error::ProblemFile {
            path: path.to_path_buf(),
            message,
        })?;
        if let Some(crate::Waypoints::File(w)) = &spec.waypoints
            && w.is_relative()
            && let Some(dir) = path.parent()
        {
            spec.waypoints = Some(crate::Waypoints::File(dir.join(w)));
        }
        if let Some(r) = &spec.robot
            && r.is_relative()
            && let Some(dir) = path.parent()
        {
            spec.robot = Some(dir.join(r));
        }
        Ok(spec)
    }

    /// Parses TOML text; the error is one line with the line and column.
    pub fn from_toml(text: &str) -> Result<Self, String> {
        toml::from_str::<Self>(text).map_err(|e| {
            let msg = e.message().replace('\n', " ");
            match e.span() {
                Some(span) => {
                    let (line, col) = line_col(text, span.start);
                    format!("line {line}, column {col}: {msg}")
                }
                None => msg,
            }
        })
    }

    /// The TOML text of this spec, its defaults written in
    /// ([`ProblemSpec::resolved`]); [`ProblemSpec::from_toml`] reads it
    /// back as the same problem. A path that is not UTF-8 cannot be
    /// written in TOML: that is bad input, naming the key.
    pub fn to_toml(&self) -> Result<String, Error> {
        toml::to_string(&self.resolved()).map_err(|e| not_toml(&e))
    }

    /// This description with `top` laid over it, as a command line's flags
    /// lie over its problem file: what `top` gives replaces what this
    /// gives, except that a path given by `top` (circle, ellipse,
    /// waypoints, circle3 or ellipse3) replaces this one's path whichever
    /// key names it, a seed given without q0 drops this q0 (the start is to
    /// be found from the seed), and so do links given without q0 when this
    /// q0 has another number of joints.
    ///
    /// ```
    /// use cyclik::ProblemSpec;
    /// let file = ProblemSpec::from_toml("circle = [6, 0, 1]\nq0 = [0.8, -0.8, -1.3]").unwrap();
    /// let flags = ProblemSpec { ellipse: Some(vec![6.0, 0.0, 1.0, 0.5]), ..Default::default() };
    /// let both = file.overlay(&flags).unwrap();
    /// assert_eq!((both.circle, both.ellipse.map(|e| e.len())), (None, Some(4)));
    /// assert_eq!(both.q0.map(|q| q.len()), Some(3));
    /// ```
    pub fn overlay(&self, top: &ProblemSpec) -> Result<ProblemSpec, Error> {
        let mut base = table_of(self)?;
        let over = table_of(top)?;
        let gives = |key: &str| over.contains_key(key);
        if PATH_KEYS.iter().any(|k| gives(k)) {
            for k in PATH_KEYS {
                base.remove(k);
            }
        }
        let other_joints = match (&top.links, &self.q0) {
            (Some(l), Some(q)) => l.len() != q.len(),
            _ => false,
        };
        if !gives("q0") && (gives("seed") || other_joints) {
            base.remove("q0");
        }
        base.extend(over);
        toml::Value::Table(base)
            .try_into()
            .map_err(|e: toml::de::Error| Error::BadInput {
                what: "problem",
                message: e.message().replace('\n', " "),
            })
    }
}

/// A description as a TOML table of the keys it gives.
fn table_of(spec: &ProblemSpec) -> Result<toml::Table, Error> {
    match toml::Value::try_from(spec) {
        Ok(toml::Value::Table(t)) => Ok(t),
        Ok(_) => Ok(toml::Table::new()),
        Err(e) => Err(not_toml(&e)),
    }
}

fn not_toml(e: &toml::ser::Error) -> Error {
    Error::BadInput {
        what: "problem",
        message: format!(
            "cannot be said in TOML ({}): give file paths in UTF-8 and counts below 2^63",
            e.to_string().replace('\n', " ")
        ),
    }
}
