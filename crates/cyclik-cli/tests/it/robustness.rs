//! Output and input that can be trusted: special files written in place,
//! write errors reported, a closed pipe a quiet stop, memory bounded, no
//! races between batch lines, interrupted runs leaving nothing behind, and
//! finite inputs that would give wrong answers refused. Device nodes, FIFOs
//! and links are made by the tests in their own temporary folder, never the
//! system's.

use crate::common::{cyclik, ok, refused, root};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// A fresh folder of this test's own.
fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cyclik-robust-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs a program that must succeed (mknod, mkfifo, ln).
fn sh(program: &str, args: &[&str]) -> bool {
    Command::new(program)
        .args(args)
        .status()
        .is_ok_and(|s| s.success())
}

/// A prerequisite this machine lacks: under CI a failure, elsewhere a
/// skip said on stderr.
fn missing(what: &str) {
    assert!(
        std::env::var_os("CI").is_none(),
        "{what}: a prerequisite of this test is missing under CI"
    );
    eprintln!("skipped: {what}");
}

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_cyclik")
}

/// Entries of a folder whose name contains `needle`.
fn leftovers(d: &Path, needle: &str) -> Vec<String> {
    std::fs::read_dir(d)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(needle))
        .collect()
}

#[test]
fn a_device_node_is_written_in_place_not_replaced() {
    use std::os::unix::fs::FileTypeExt;
    let d = dir("dev");
    let null = d.join("mynull");
    if !sh(
        "mknod",
        &["-m", "666", null.to_str().unwrap(), "c", "1", "3"],
    ) {
        return missing("mknod (needs root)");
    }
    ok(&["sweep", "--samples", "5", "--out", null.to_str().unwrap()]);
    let t = std::fs::symlink_metadata(&null).unwrap().file_type();
    assert!(t.is_char_device(), "{null:?} is no longer a device: {t:?}");
    assert!(leftovers(&d, "cyclik-tmp").is_empty());
}

#[test]
fn a_fifo_is_written_in_place() {
    use std::io::Read;
    use std::os::unix::fs::FileTypeExt;
    let d = dir("fifo");
    let fifo = d.join("pipe");
    if !sh("mkfifo", &[fifo.to_str().unwrap()]) {
        return missing("mkfifo");
    }
    let f = fifo.clone();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        std::fs::File::open(&f)
            .unwrap()
            .read_to_string(&mut s)
            .unwrap();
        s
    });
    ok(&["sweep", "--samples", "5", "--out", fifo.to_str().unwrap()]);
    let text = reader.join().unwrap();
    assert!(text.starts_with("mu,h,cost\n"), "{text}");
    assert_eq!(text.lines().count(), 6);
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo()
    );
}

#[test]
fn dev_stdout_shares_the_redirection_and_dev_shm_is_a_folder() {
    // `(echo first; cyclik … --out /dev/stdout; echo last) > file`: the
    // lines in order, none overwritten (an open of its own would start at 0)
    let d = dir("redirect");
    let f = d.join("all.txt");
    let status = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "(echo first; '{}' sweep --samples 3 --out /dev/stdout; echo last) > '{}'",
            bin(),
            f.display()
        ))
        .status()
        .unwrap();
    assert!(status.success());
    let text = std::fs::read_to_string(&f).unwrap();
    assert!(
        text.starts_with("first\nmu,h,cost\n") && text.ends_with("last\n"),
        "{text}"
    );
    assert_eq!(text.lines().count(), 6, "{text}");
    // a regular file under /dev (a tmpfs) is a file like any other
    if Path::new("/dev/shm").is_dir() {
        let shm = format!("/dev/shm/cyclik-robust-{}.csv", std::process::id());
        ok(&["sweep", "--samples", "3", "--out", &shm]);
        let text = std::fs::read_to_string(&shm).unwrap();
        let _ = std::fs::remove_file(&shm);
        assert!(text.starts_with("mu,h,cost\n"), "{text}");
    }
}

#[test]
fn dev_stdout_is_standard_output() {
    let out = ok(&["sweep", "--samples", "5", "--out", "/dev/stdout"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.starts_with("mu,h,cost\n"), "{text}");
    assert_eq!(text.lines().count(), 6);
}

#[test]
fn a_link_is_followed_and_a_file_keeps_its_mode() {
    use std::os::unix::fs::PermissionsExt;
    let d = dir("link");
    let target = d.join("real.csv");
    std::fs::write(&target, "old\n").unwrap();
    std::fs::set_permissions(&target, std::fs::Permissions::from_mode(0o640)).unwrap();
    let link = d.join("link.csv");
    std::os::unix::fs::symlink("real.csv", &link).unwrap();
    ok(&["sweep", "--samples", "5", "--out", link.to_str().unwrap()]);
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    let text = std::fs::read_to_string(&target).unwrap();
    assert!(text.starts_with("mu,h,cost\n"), "{text}");
    let mode = std::fs::metadata(&target).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o640);
    // a new file: 0666 less the umask, never the temporary file's 0600
    let fresh = d.join("fresh.csv");
    ok(&["sweep", "--samples", "5", "--out", fresh.to_str().unwrap()]);
    let mode = std::fs::metadata(&fresh).unwrap().permissions().mode() & 0o777;
    let umask = Command::new("sh").args(["-c", "umask"]).output().unwrap();
    let umask = u32::from_str_radix(String::from_utf8_lossy(&umask.stdout).trim(), 8).unwrap();
    assert_eq!(mode, 0o666 & !umask, "mode {mode:o} with umask {umask:o}");
    assert!(leftovers(&d, "cyclik-tmp").is_empty());
}

#[test]
fn standard_output_leaves_no_file_in_the_temporary_folder() {
    let d = dir("tmpdir");
    let out = Command::new(bin())
        .args(["sweep", "--samples", "5"])
        .env("TMPDIR", &d)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("mu,h,cost\n"));
    assert!(
        std::fs::read_dir(&d).unwrap().next().is_none(),
        "a file under {d:?}"
    );
}

/// Runs with standard output on a device node that is always full (1, 7).
fn into_full(full: &Path, args: &[&str]) -> std::process::Output {
    let f = std::fs::OpenOptions::new().write(true).open(full).unwrap();
    Command::new(bin())
        .args(args)
        .stdout(f)
        .stderr(Stdio::piped())
        .output()
        .unwrap()
}

#[test]
fn a_failed_write_is_exit_2_naming_the_output() {
    let d = dir("full");
    let full = d.join("full");
    if !sh(
        "mknod",
        &["-m", "666", full.to_str().unwrap(), "c", "1", "7"],
    ) {
        return missing("mknod (needs root)");
    }
    let cases: &[&[&str]] = &[
        &["solve", "--json"],
        &["solve"],
        &["solve", "--json", "--trajectory", "-"],
        &["extremals", "--samples", "21"],
        &["periodic", "--json"],
        &["drift", "--json", "--cycles", "2"],
        &["sweep", "--samples", "5", "--json"],
        &["sweep", "--samples", "5"],
        &["inspect", "--q", "0,0,0"],
    ];
    for args in cases {
        let out = into_full(&full, args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains("standard output"), "{args:?}: {err}");
        assert!(err.contains("No space left"), "{args:?}: {err}");
    }
    // a file output on the full device: the same, naming the file
    let out = Command::new(bin())
        .args(["sweep", "--samples", "5", "--out", full.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("full") && err.contains("No space left"),
        "{err}"
    );
}

#[test]
fn a_closed_pipe_stops_quietly() {
    use std::io::{BufRead, BufReader};
    let mut child = Command::new(bin())
        .args(["sweep", "--samples", "3000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    let mut r = BufReader::new(child.stdout.take().unwrap());
    r.read_line(&mut first).unwrap();
    assert_eq!(first, "mu,h,cost\n");
    drop(r);
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
}

/// Runs `cyclik ARGS` under `ulimit -v` (1 GiB of address space).
fn limited(args: &str) -> std::process::Child {
    Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v 1048576 && exec '{}' {args}", bin()))
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

#[test]
fn no_input_of_the_documented_ranges_aborts_under_a_memory_limit() {
    let d = dir("memory");
    // refused at once, before anything is allocated
    let traj = d.join("t.csv");
    for args in [
        "solve --trajectory - --rate 1e7 --json".to_string(),
        format!("batch --in {}", d.join("big.jsonl").display()),
        "batch --in /dev/zero".to_string(),
    ] {
        if args.contains("big.jsonl") {
            // one batch line of 100 MB
            let mut line = String::from("{\"command\":\"solve\",\"tol\":\"");
            line.push_str(&"1".repeat(100 << 20));
            line.push_str("\"}\n");
            std::fs::write(d.join("big.jsonl"), line).unwrap();
        }
        let out = limited(&args).wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args}: {err}");
    }
    // a batch line asking a sweep too large for one result: an error object
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v 1048576 && echo '{{\"command\":\"sweep\",\"samples\":100000000}}' | exec '{}' batch",
            bin()
        ))
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("\"kind\":\"bad_input\"") && text.contains("100000"),
        "{text}"
    );
    // streamed: still running within the limit after two seconds, its peak
    // resident memory that of a few chunks (about 20 MB; holding the samples
    // or rows took 80 MB at once for the trajectory's times, 800 MB within
    // two seconds for the extremals' shots, and aborted the sweep's JSON)
    for args in [
        "sweep --json --samples 100000000".to_string(),
        "extremals --samples 100000000".to_string(),
        format!("solve --trajectory {} --rate 1e7", traj.display()),
    ] {
        let mut child = limited(&args);
        std::thread::sleep(std::time::Duration::from_secs(2));
        let status = child.try_wait().unwrap();
        // `sh -c 'ulimit …; exec cyclik …'`: the child's pid is cyclik's
        let peak_kb = std::fs::read_to_string(format!("/proc/{}/status", child.id()))
            .ok()
            .and_then(|t| {
                let l = t.lines().find(|l| l.starts_with("VmHWM:"))?.to_string();
                l.split_whitespace().nth(1)?.parse::<u64>().ok()
            });
        let _ = child.kill();
        let out = child.wait_with_output().unwrap();
        assert!(
            status.is_none(),
            "{args} ended under the limit: {status:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let peak_kb = peak_kb.expect("/proc/PID/status with VmHWM (Linux)");
        assert!(
            peak_kb < 64 << 10,
            "{args}: peak resident memory {peak_kb} kB"
        );
    }
}

#[test]
fn batch_lines_writing_the_same_file_do_not_race() {
    let d = dir("race");
    let path = d.join("same.csv");
    let lines: String = (0..16)
        .map(|_| {
            format!(
                "{{\"command\":\"solve\",\"method\":\"newton\",\"trajectory\":\"{}\"}}\n",
                path.display()
            )
        })
        .collect();
    let input = d.join("in.jsonl");
    std::fs::write(&input, lines).unwrap();
    let run = |threads: &str| {
        let out = Command::new(bin())
            .args(["batch", "--in", input.to_str().unwrap()])
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .unwrap();
        String::from_utf8(out.stdout).unwrap()
    };
    let one = run("1");
    assert_eq!(one, run("2"));
    let refusals = one.lines().filter(|l| l.contains("also written by line 1"));
    assert_eq!(refusals.count(), 15, "{one}");
    assert!(std::fs::read_to_string(&path).unwrap().starts_with("t,q1"));
}

#[test]
fn batch_out_a_directory_is_refused_before_the_work() {
    let d = dir("batchdir");
    let input = root("data/batch-starts.jsonl");
    refused(
        &["batch", "--in", &input, "--out", d.to_str().unwrap()],
        &["is a directory"],
    );
    assert!(std::fs::read_dir(&d).unwrap().next().is_none());
}

/// Starts a long sweep into `out`, sends `signal` after it has started.
fn interrupted(out: &Path, signal: &str) -> std::process::ExitStatus {
    let mut child = Command::new(bin())
        .args([
            "sweep",
            "--samples",
            "200000",
            "--out",
            out.to_str().unwrap(),
        ])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    assert!(sh("kill", &[signal, &child.id().to_string()]));
    child.wait().unwrap()
}

#[test]
fn interrupted_runs_leave_no_temporary_file() {
    let d = dir("signals");
    let out = d.join("s.csv");
    std::fs::write(&out, "previous\n").unwrap();
    for (signal, code) in [("-INT", 130), ("-TERM", 143)] {
        let status = interrupted(&out, signal);
        assert_eq!(status.code(), Some(code), "{signal}");
        assert!(leftovers(&d, "cyclik-tmp").is_empty(), "{signal}");
        assert_eq!(std::fs::read_to_string(&out).unwrap(), "previous\n");
    }
    // SIGKILL cannot be caught: the next run of the same output removes
    // what it left
    interrupted(&out, "-KILL");
    let left = leftovers(&d, "cyclik-tmp");
    assert_eq!(left.len(), 1, "{left:?}");
    assert!(left[0].starts_with(".s.csv.cyclik-tmp-"), "{left:?}");
    ok(&["sweep", "--samples", "5", "--out", out.to_str().unwrap()]);
    assert!(leftovers(&d, "cyclik-tmp").is_empty());
}

#[test]
fn finite_inputs_that_would_give_wrong_answers() {
    refused(
        &["inspect", "--q", "0,0,0", "--qd", "1e308,1e308,1e308"],
        &["overflow", "qd"],
    );
    refused(
        &["sweep", "--mu-min", "-1e308", "--mu-max", "1e308"],
        &["mu range", "-1e308", "width"],
    );
    refused(
        &["extremals", "--mu-min", "-1e308", "--mu-max", "1e308"],
        &["width"],
    );
    refused(&["solve", "--tol", "1e300"], &["1e300"]);
    let d = dir("waypoints");
    let w = d.join("w.csv");
    std::fs::write(&w, "x,y\n6,0\n1e308,1\n5,1\n5.5,-0.5\n").unwrap();
    let out = cyclik(&["solve", "--waypoints", w.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(!err.contains("NaN"), "{err}");
    let out = Command::new(bin())
        .args(["sweep", "--samples", "3"])
        .env("CYCLIK_SIMD", "avx9")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("CYCLIK_SIMD") && err.contains("avx9") && err.contains("baseline"));
}

#[test]
fn input_that_would_be_ignored_is_refused() {
    refused(&["solve", "--rate", "50"], &["--rate", "--trajectory"]);
    refused(&["periodic", "--rate", "50"], &["--rate", "--trajectory"]);
    let d = dir("ignored");
    let png = d.join("motion.png");
    refused(
        &["animate", "--out", png.to_str().unwrap()],
        &["SVG", ".svg"],
    );
    assert!(!png.exists());
    let panda = root("data/robots/panda.urdf");
    refused(&["solve", "--problem", &panda], &["URDF", "--robot"]);
    refused(
        &[
            "solve",
            "--robot",
            &panda,
            "--tip",
            "panda_hand_tcp",
            "--links",
            "1,1,1",
        ],
        &["--links"],
    );
    // a batch line: a key given twice; a byte-order mark on the first line
    let input = d.join("in.jsonl");
    std::fs::write(
        &input,
        "\u{feff}{\"command\":\"solve\",\"method\":\"newton\"}\n{\"command\":\"solve\",\"command\":\"drift\"}\n",
    )
    .unwrap();
    let out = cyclik(&["batch", "--in", input.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2, "{text}");
    assert!(lines[0].contains("\"converged\":true"), "{}", lines[0]);
    assert!(
        lines[1].contains("bad_input") && lines[1].contains("twice"),
        "{}",
        lines[1]
    );
}

#[test]
fn hostile_urdfs_are_refused_in_one_line() {
    let d = dir("urdf");
    let deep = d.join("deep.urdf");
    let mut text = String::from("<robot name=\"r\">");
    text.push_str(&"<a>".repeat(30_000));
    text.push_str(&"</a>".repeat(30_000));
    text.push_str("</robot>");
    std::fs::write(&deep, text).unwrap();
    refused(&["solve", "--robot", deep.to_str().unwrap()], &["deep"]);
    let panda = std::fs::read_to_string(root("data/robots/panda.urdf")).unwrap();
    let two = d.join("two.urdf");
    std::fs::write(&two, format!("{panda}\n<robot name=\"b\"/>\n")).unwrap();
    refused(
        &["solve", "--robot", two.to_str().unwrap()],
        &["second root"],
    );
    refused(&["solve", "--robot", "/dev/zero"], &["64 MiB"]);
}

#[test]
fn sweep_json_streamed_is_the_batch_object() {
    let out = ok(&["sweep", "--samples", "9", "--json"]);
    let streamed: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let d = dir("sweepjson");
    let input = d.join("in.jsonl");
    std::fs::write(&input, "{\"command\":\"sweep\",\"samples\":9}\n").unwrap();
    let out = cyclik(&["batch", "--in", input.to_str().unwrap()]);
    let mut held: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    held.as_object_mut().unwrap().remove("line");
    assert_eq!(streamed, held);
}
