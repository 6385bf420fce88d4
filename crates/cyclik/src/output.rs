//! Output files that are safe to write: regular files replaced atomically,
//! everything else written in place, and no file under a name anybody could
//! guess.
//!
//! [`Output::create`] looks at what the path is before it writes:
//!
//! - `-` is standard output, written directly.
//! - A regular file (or a path that does not exist yet) is written to a
//!   temporary file created exclusively beside it (`tempfile`, a random name
//!   `.NAME.cyclik-tmp-PID-XXXXXX`), flushed to disk and renamed over it by
//!   [`Output::commit`]: an interrupted run leaves the old file whole. An
//!   existing file keeps its permissions; a new one gets 0666 less the umask,
//!   as any program's.
//! - A symbolic link is followed: the file it points to is replaced, the link
//!   stays.
//! - A device, a FIFO or a socket (`/dev/null`, a named pipe), and a path
//!   that names a file descriptor (`/dev/stdout`, `/dev/fd/N`,
//!   `/proc/self/fd/N`, even when it leads to a regular file) is opened and
//!   written in place: renaming over it would replace the device with a
//!   regular file, or miss the file the descriptor holds.
//! - A directory is refused before anything is computed.
//!
//! Temporary files not yet renamed are listed while they live, so that a
//! signal handler can remove them ([`remove_temporaries`]); those a killed
//! process (SIGKILL) left are removed by the next [`Output::create`] of the
//! same target, when their process is gone.

use crate::Error;
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path as FsPath, PathBuf};
use std::sync::Mutex;

/// The temporary files of this process not yet renamed or removed.
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// The name standard output goes by in messages.
pub const STDOUT_NAME: &str = "standard output";

/// Where the bytes go.
enum Sink {
    Stdout(BufWriter<std::io::Stdout>),
    Direct(BufWriter<File>),
    Atomic {
        file: BufWriter<tempfile::NamedTempFile>,
        target: PathBuf,
        _listed: Listed,
    },
}

/// A temporary file's place in [`LIVE`], given up when dropped (renamed, or
/// removed by `NamedTempFile`'s own drop).
struct Listed(PathBuf);

impl Drop for Listed {
    fn drop(&mut self) {
        if let Ok(mut l) = LIVE.lock() {
            l.retain(|q| q != &self.0);
        }
    }
}

/// An output being written: [`Write`] it, then [`Output::commit`] it. Dropped
/// without a commit, a temporary file is removed and the target left as it was.
pub struct Output {
    sink: Sink,
    shown: PathBuf,
}

impl std::fmt::Debug for Output {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Output").field("path", &self.shown).finish()
    }
}

impl Output {
    /// Standard output.
    pub fn stdout() -> Self {
        Self {
            sink: Sink::Stdout(BufWriter::new(std::io::stdout())),
            shown: PathBuf::from(STDOUT_NAME),
        }
    }

    /// Opens `path` for writing (`-`: standard output), as the module says.
    /// Fails on a directory, on a folder that does not exist or cannot be
    /// written, and on a device that cannot be opened.
    pub fn create(path: &FsPath) -> Result<Self, Error> {
        // `/dev/stdout` is this process's own standard output (sharing its
        // offset with the shell's redirection, as `-` does)
        if path.as_os_str() == "-" || path.as_os_str() == "/dev/stdout" {
            return Ok(Self::stdout());
        }
        let io = |source| Error::Io {
            path: path.to_path_buf(),
            source,
        };
        let target = resolve_links(path).map_err(io)?;
        let meta = std::fs::metadata(&target).ok();
        if meta.as_ref().is_some_and(|m| m.is_dir()) {
            return Err(Error::BadInput {
                what: "output path",
                message: format!("{} is a directory: give a file's path", path.display()),
            });
        }
        let special = meta.as_ref().is_some_and(|m| !m.is_file())
            || [path, &target].iter().any(|p| names_descriptor(p));
        if special {
            // a device, a FIFO, /dev/stdout: in place (append for a regular
            // file behind /dev/stdout, as the shell's redirection left it)
            let regular = meta.as_ref().is_some_and(|m| m.is_file());
            let f = OpenOptions::new()
                .write(true)
                .append(regular)
                .open(path)
                .map_err(io)?;
            return Ok(Self {
                sink: Sink::Direct(BufWriter::new(f)),
                shown: path.to_path_buf(),
            });
        }
        let name = target.file_name().ok_or_else(|| Error::BadInput {
            what: "output path",
            message: format!("{} names no file", path.display()),
        })?;
        let dir = match target.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let prefix = format!(".{}.cyclik-tmp-", name.to_string_lossy());
        remove_stale(&dir, &prefix);
        let mine = format!("{prefix}{}-", std::process::id());
        let mut builder = tempfile::Builder::new();
        builder.prefix(&mine);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            builder.permissions(std::fs::Permissions::from_mode(0o666));
        }
        let tmp = builder.tempfile_in(&dir).map_err(io)?;
        if let Some(m) = &meta {
            // an existing file keeps its mode
            tmp.as_file().set_permissions(m.permissions()).map_err(io)?;
        }
        let listed = list(tmp.path().to_path_buf());
        Ok(Self {
            sink: Sink::Atomic {
                file: BufWriter::new(tmp),
                target,
                _listed: listed,
            },
            shown: path.to_path_buf(),
        })
    }

    /// The path as the user gave it (or "standard output").
    pub fn path(&self) -> &FsPath {
        &self.shown
    }

    /// Whether this is standard output.
    pub fn is_stdout(&self) -> bool {
        matches!(self.sink, Sink::Stdout(_))
    }

    /// An I/O error of this output, naming it.
    pub fn error(&self, source: std::io::Error) -> Error {
        Error::Io {
            path: self.shown.clone(),
            source,
        }
    }

    /// Flushes everything; a temporary file is synced and renamed over its
    /// target. A write error of any kind (a full disk) is returned here if
    /// not before.
    pub fn commit(self) -> Result<(), Error> {
        let shown = self.shown;
        let io = |source| Error::Io {
            path: shown.clone(),
            source,
        };
        match self.sink {
            Sink::Stdout(mut w) => w.flush().map_err(io),
            Sink::Direct(w) => {
                let f = w.into_inner().map_err(|e| io(e.into_error()))?;
                // devices cannot always sync (EINVAL): flushed is enough
                drop(f);
                Ok(())
            }
            Sink::Atomic { file, target, .. } => {
                let tmp = file.into_inner().map_err(|e| io(e.into_error()))?;
                tmp.as_file().sync_all().map_err(io)?;
                tmp.persist(&target).map(|_| ()).map_err(|e| io(e.error))
            }
        }
    }
}

impl Write for Output {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.sink {
            Sink::Stdout(w) => w.write(buf),
            Sink::Direct(w) => w.write(buf),
            Sink::Atomic { file, .. } => file.write(buf),
        }
    }
    fn write_all(&mut self, buf: &[u8]) -> std::io::Result<()> {
        match &mut self.sink {
            Sink::Stdout(w) => w.write_all(buf),
            Sink::Direct(w) => w.write_all(buf),
            Sink::Atomic { file, .. } => file.write_all(buf),
        }
    }
    fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.sink {
            Sink::Stdout(w) => w.flush(),
            Sink::Direct(w) => w.flush(),
            Sink::Atomic { file, .. } => file.flush(),
        }
    }
}

/// Writes a whole output at once ([`Output::create`], then commit).
pub fn write_atomic(path: &FsPath, bytes: &[u8]) -> Result<(), Error> {
    let mut out = Output::create(path)?;
    out.write_all(bytes).map_err(|e| out.error(e))?;
    out.commit()
}

/// Removes this process's temporary files not yet renamed: for a signal
/// handler (the command line's SIGINT and SIGTERM). Safe to call at any time;
/// an output committed after it fails instead of writing.
pub fn remove_temporaries() {
    let live = match LIVE.lock() {
        Ok(l) => l,
        Err(poisoned) => poisoned.into_inner(),
    };
    for p in live.iter() {
        let _ = std::fs::remove_file(p);
    }
}

fn list(p: PathBuf) -> Listed {
    if let Ok(mut l) = LIVE.lock() {
        l.push(p.clone());
    }
    Listed(p)
}

/// Whether a path names a file descriptor of a process (`/dev/stdout`,
/// `/dev/stderr`, `/dev/fd/N`, `/proc/<pid>/fd/N`).
fn names_descriptor(p: &FsPath) -> bool {
    let s = p.to_string_lossy();
    ["/dev/stdout", "/dev/stderr", "/dev/stdin"].contains(&s.as_ref())
        || s.starts_with("/dev/fd/")
        || (s.starts_with("/proc/") && s.contains("/fd/"))
}

/// The file a chain of symbolic links ends at (the path itself when it is
/// not a link; a dangling link's target, which is then created).
fn resolve_links(path: &FsPath) -> std::io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let to = std::fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) if to.is_relative() => dir.join(to),
                    _ => to,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}

/// Removes `dir/PREFIX<pid>-*` files whose process no longer runs: what a
/// killed run of this target left. Only where `/proc` tells (Linux).
fn remove_stale(dir: &FsPath, prefix: &str) {
    if !FsPath::new("/proc/self").exists() {
        return;
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let me = std::process::id();
    for e in entries.flatten() {
        let name = e.file_name();
        let Some(rest) = name.to_str().and_then(|n| n.strip_prefix(prefix)) else {
            continue;
        };
        if !e.file_type().is_ok_and(|t| t.is_file()) {
            continue;
        }
        let Some(pid) = rest.split('-').next().and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        if pid != me && !FsPath::new(&format!("/proc/{pid}")).exists() {
            let _ = std::fs::remove_file(e.path());
        }
    }
}
