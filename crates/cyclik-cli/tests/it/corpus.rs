//! The corpus of issue 24 (docs/corpus.md): arms of example-robot-data,
//! stripped in data/robots/corpus/, with Pinocchio's numbers in
//! data/robots/corpus/fixtures.json (scripts/corpus.py). On each chain:
//! `inspect` against Pinocchio to 1e-12, `solve --method newton` on a 5 cm
//! circle for both costs closing the cycle to ‖e‖ ≤ 1e-9, `extremals`
//! (default range) containing Newton's μ, and `periodic` converging (to a
//! minimum, once its JSON says so). Newton's motion is also checked against
//! a shooting reference of Pinocchio and SciPy
//! (crates/cyclik-cli/tests/fixtures/pinocchio_shoot.json,
//! scripts/pinocchio_shoot.py, DOP853 at 1e-13): its cost to 1e-8 relative
//! and q̇(t0) to 1e-7, the solve's integrator tolerance 1e-10 with a
//! hundredfold margin (the cost moves with μ to first order, and μ is found
//! to about tol).
//!
//! Every check passes on every chain; `SLOW` checks are not run (debug
//! time). Above redundancy 1 `extremals` is Newton from seeds over a cube
//! of μ, and must find Newton's μ in every coordinate.

use crate::common::{nums, root};
use serde_json::Value;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Checks that pass in the release table (docs/corpus.md, about a second
/// each) but take over a minute in a debug build: not run here.
const SLOW: &[(&str, &str)] = &[
    ("g1", "extremals kinetic"),
    ("so101", "extremals kinetic"),
    ("so101", "periodic"),
];

fn slow(chain: &str, check: &str) -> bool {
    SLOW.contains(&(chain, check))
}

/// How long one debug run may take before it counts as a failure.
const DEADLINE: Duration = Duration::from_secs(60);

fn fixtures() -> Value {
    let text = std::fs::read_to_string(root("data/robots/corpus/fixtures.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn chain(name: &str) -> Value {
    fixtures()["chains"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == name)
        .unwrap_or_else(|| panic!("{name} not in fixtures.json"))
        .clone()
}

pub(crate) fn join(v: &Value) -> String {
    nums(v)
        .iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(",")
}

/// Runs cyclik with a deadline: Ok(JSON) on exit 0, Err(last stderr line).
fn run(args: &[String]) -> Result<Value, String> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cyclik"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run cyclik");
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if start.elapsed() > DEADLINE {
            child.kill().ok();
            child.wait().ok();
            return Err(format!("no answer within {DEADLINE:?}"));
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = child.wait_with_output().unwrap();
    if out.status.success() {
        Ok(serde_json::from_slice(&out.stdout).unwrap())
    } else {
        let err = String::from_utf8_lossy(&out.stderr);
        Err(err.trim_end().lines().last().unwrap_or("").to_string())
    }
}

fn problem(c: &Value) -> Vec<String> {
    [
        "--robot",
        &root(c["urdf"].as_str().unwrap()),
        "--base",
        c["base"].as_str().unwrap(),
        "--tip",
        c["tip"].as_str().unwrap(),
        "--task-space",
        c["task_space"].as_str().unwrap(),
        "--circle3",
        &join(&c["circle3"]),
        "--q0",
        &join(&c["q0"]),
        "--json",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn with(cmd: &str, c: &Value, more: &[&str]) -> Vec<String> {
    let mut a = vec![cmd.to_string()];
    a.extend(problem(c));
    // the free numerics: the motion as it is, its violation reported
    a.extend(["--limits".to_string(), "report".to_string()]);
    a.extend(more.iter().map(|s| s.to_string()));
    a
}

/// Pinocchio's numbers at each state, to 1e-12 times max(1, |reference|).
fn inspect_agrees(c: &Value) {
    let urdf = root(c["urdf"].as_str().unwrap());
    let (base, tip) = (c["base"].as_str().unwrap(), c["tip"].as_str().unwrap());
    for (i, s) in c["states"].as_array().unwrap().iter().enumerate() {
        let (q, qd) = (join(&s["q"]), join(&s["qd"]));
        let v = crate::common::json(&[
            "inspect", "--robot", &urdf, "--base", base, "--tip", tip, "--q", &q, "--qd", &qd,
            "--json",
        ]);
        let close = |key: &str, a: &[f64], b: &[f64]| {
            assert_eq!(a.len(), b.len(), "{}, state {i}, {key}", c["name"]);
            for (x, y) in a.iter().zip(b) {
                assert!(
                    (x - y).abs() <= 1e-12 * y.abs().max(1.0),
                    "{}, state {i}, {key}: {x} vs {y}",
                    c["name"]
                );
            }
        };
        for key in ["rotation", "jacobian", "mass_matrix"] {
            let (a, b) = (v[key].as_array().unwrap(), s[key].as_array().unwrap());
            assert_eq!(a.len(), b.len(), "{}, {key} rows", c["name"]);
            for (ra, rb) in a.iter().zip(b) {
                close(key, &nums(ra), &nums(rb));
            }
        }
        for key in ["position", "jdot_qd", "coriolis", "gravity"] {
            close(key, &nums(&v[key]), &nums(&s[key]));
        }
    }
}

/// One check's outcome: every check of every chain passes.
fn verdict(name: &str, check: &str, outcome: Result<(), String>) {
    if let Err(e) = outcome {
        panic!("{name}, {check}: {e}");
    }
}

fn shoot_fixtures() -> Value {
    let text = std::fs::read_to_string(root(
        "crates/cyclik-cli/tests/fixtures/pinocchio_shoot.json",
    ))
    .unwrap();
    serde_json::from_str(&text).unwrap()
}

/// The shooting reference of the chain `name` (pinocchio_shoot.json).
pub(crate) fn reference(name: &str) -> Value {
    shoot_fixtures()["problems"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == name)
        .unwrap_or_else(|| {
            panic!("{name} not in pinocchio_shoot.json: rerun scripts/pinocchio_shoot.py")
        })
        .clone()
}

/// A solve's cost and q̇(t0) against the reference's roots of one cost (a
/// list: the root from μ = 0 first, then any other found): the solve must
/// be one of them.
pub(crate) fn agrees_with_reference(v: &Value, roots: &Value) -> Result<(), String> {
    let (cost, qd0) = (v["cost"].as_f64().unwrap(), nums(&v["qd0"]));
    let mut seen = Vec::new();
    for r in roots.as_array().unwrap() {
        let (want, want_qd0) = (r["cost"].as_f64().unwrap(), nums(&r["qd0"]));
        let off = qd0
            .iter()
            .zip(&want_qd0)
            .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
        if qd0.len() == want_qd0.len() && (cost - want).abs() <= 1e-8 * want.abs() && off <= 1e-7 {
            return Ok(());
        }
        seen.push(format!("cost {want} (q̇(t0) off by {off:e})"));
    }
    Err(format!(
        "cost {cost} is none of Pinocchio's roots: {} (1e-8 relative, q̇(t0) to 1e-7)",
        seen.join(", ")
    ))
}

pub(crate) fn closure(v: &Value) -> f64 {
    nums(&v["e"]).iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn check(name: &str) {
    let c = chain(name);
    inspect_agrees(&c);
    for cost in ["velocity", "kinetic"] {
        let solved = run(&with("solve", &c, &["--method", "newton", "--cost", cost]));
        // Newton's μ, to look for among the extremals, once it has converged
        let mu = match &solved {
            Ok(v) if v["converged"] == Value::Bool(true) => Some(nums(&v["mu"])),
            _ => None,
        };
        let reference = &reference(name)[cost];
        let closed = solved.and_then(|v| {
            let e = closure(&v);
            if v["converged"] != Value::Bool(true) {
                Err(format!("not converged: {}", v["failure"]))
            } else if e > 1e-9 {
                Err(format!("closure ‖e‖ = {e:e} > 1e-9"))
            } else {
                agrees_with_reference(&v, reference)
            }
        });
        verdict(name, &format!("solve {cost}"), closed);
        let check = format!("extremals {cost}");
        if slow(name, &check) {
            continue;
        }
        if mu.is_none() {
            panic!("{name}, {check}: no μ from solve {cost} to look for");
        }
        // the default range, a quarter of the default 401 samples and of the
        // 16 Newton starts of a vector μ (debug time)
        let found = run(&with(
            "extremals",
            &c,
            &["--cost", cost, "--samples", "101", "--seeds", "4"],
        ))
        .and_then(|v| {
            let mus: Vec<Vec<f64>> = v["extremals"]
                .as_array()
                .unwrap()
                .iter()
                .map(|e| nums(&e["mu"]))
                .collect();
            // every coordinate of μ (a vector above redundancy 1) to 1e-6
            let near = |x: &[f64], m: &[f64]| {
                x.len() == m.len() && x.iter().zip(m).all(|(a, b)| (a - b).abs() <= 1e-6)
            };
            match &mu {
                Some(m) if mus.iter().any(|x| near(x, m)) => Ok(()),
                Some(m) => Err(format!("Newton's μ {m:?} not among {mus:?}")),
                None => Err("no μ from solve".to_string()),
            }
        });
        verdict(name, &check, found);
    }
    if slow(name, "periodic") {
        return;
    }
    let periodic = run(&with("periodic", &c, &[])).and_then(|v| {
        if v["converged"] != Value::Bool(true) {
            return Err(format!("not converged: {}", v["stop"]));
        }
        match v.get("kind") {
            None => Ok(()),
            Some(k) if k == "minimum" => Ok(()),
            Some(k) => Err(format!("kind {k}, not a minimum")),
        }
    });
    verdict(name, "periodic", periodic);
}

macro_rules! corpus {
    ($($name:ident),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                check(stringify!($name));
            }
        )*
    };
}

corpus!(panda, xarm7, baxter, pr2, romeo, g1, human, ur5, so101);

#[test]
fn every_chain_of_the_fixtures_is_tested() {
    let names: Vec<String> = fixtures()["chains"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap().to_string())
        .collect();
    let tested = [
        "panda", "xarm7", "baxter", "pr2", "romeo", "g1", "human", "ur5", "so101",
    ];
    assert_eq!(names, tested);
    for c in fixtures()["chains"].as_array().unwrap() {
        let n = c["n"].as_u64().unwrap();
        assert!((4..=8).contains(&n), "{}: n = {n}", c["name"]);
        let len = std::fs::metadata(root(c["urdf"].as_str().unwrap()))
            .unwrap()
            .len();
        assert!(len < 100_000, "{}: {len} bytes", c["name"]);
    }
}

/// The UR5's wrist_3 moves neither the tool0 point nor, with the velocity
/// norm, the cost: along it the periodic search's Newton matrix is singular
/// and r* is the same everywhere. The least-norm Newton step leaves wrist_3
/// where it was given; the check finds r* unchanged along that direction
/// and says so; a start 1 rad farther along wrist_3 is as good.
#[test]
fn the_ur5s_free_wrist_gives_a_family_of_equal_optima_and_the_nearest_is_returned() {
    let c = chain("ur5");
    let q0 = nums(&c["q0"]);
    let periodic = |q0: &[f64], cost: &str| {
        let mut a = with("periodic", &c, &["--cost", cost]);
        let at = a.iter().position(|s| s == "--q0").unwrap() + 1;
        a[at] = q0
            .iter()
            .map(|x| format!("{x:?}"))
            .collect::<Vec<_>>()
            .join(",");
        run(&a).unwrap_or_else(|e| panic!("periodic {cost}: {e}"))
    };
    let v = periodic(&q0, "velocity");
    assert_eq!(v["converged"], true, "{v}");
    assert_eq!(v["kind"], "minimum", "{v}");
    assert_eq!(v["constant_directions"].as_u64(), Some(1), "{v}");
    let e = (2.0 * v["h"].as_f64().unwrap()).sqrt();
    assert!(e <= 1e-9, "‖q(t1) − q(t0)‖ = {e}");
    assert!(v["qd_mismatch_norm"].as_f64().unwrap() <= 1e-8, "{v}");
    let got = nums(&v["q0"]);
    assert!((got[5] - q0[5]).abs() <= 1e-12, "wrist_3 moved: {got:?}");
    // a start elsewhere along wrist_3: the same optimum, wrist_3 kept there
    let mut turned = q0.clone();
    turned[5] += 1.0;
    let w = periodic(&turned, "velocity");
    let (a, b) = (v["cost"].as_f64().unwrap(), w["cost"].as_f64().unwrap());
    assert!((a - b).abs() <= 1e-9 * a, "r* {a} vs {b}");
    assert!((nums(&w["q0"])[5] - turned[5]).abs() <= 1e-12, "{w}");
    for i in 0..5 {
        assert!((nums(&w["q0"])[i] - got[i]).abs() <= 1e-6, "joint {i}: {w}");
    }
    // the wrist link's inertia makes the kinetic energy see it: an isolated minimum
    let k = periodic(&q0, "kinetic");
    assert_eq!(
        (&k["kind"], k["constant_directions"].as_u64()),
        (&Value::from("minimum"), Some(0)),
        "{k}"
    );
}

/// With the kinetic energy, the xarm7's search from its start does not
/// converge (its Newton steps wander along the self-motion set): the one
/// line says why and points to --global, which then finds a minimum.
#[test]
fn a_periodic_search_that_fails_at_redundancy_1_points_to_global() {
    let c = chain("xarm7");
    let local = with("periodic", &c, &["--cost", "kinetic"]);
    let local: Vec<&str> = local.iter().map(String::as_str).collect();
    let out = crate::common::cyclik(&local);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    let line = err.lines().last().unwrap();
    assert!(
        line.contains("the periodic search did not converge")
            && line.contains("--global searches the whole self-motion set"),
        "{err}"
    );
    let global = run(&with("periodic", &c, &["--cost", "kinetic", "--global"])).unwrap();
    assert_eq!(global["converged"], Value::Bool(true));
    assert_eq!(global["kind"], "minimum");
}
