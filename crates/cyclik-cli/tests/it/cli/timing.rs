//! `min_period` and `--period auto`: the least period at which a closed
//! motion meets the joints' velocity limits (the URDF's) and
//! `--accel-limits`. The velocity cost's optimal path does not depend on
//! the period, only its timing, so at T_min the same path, retimed, meets
//! the binding limit exactly: its own min_period is T_min again, to the
//! integrator's tolerance (1e-9 relative is ten times tol 1e-10).

use super::{data, json, num, ok};
use crate::common::{cyclik, nums};
use serde_json::Value;

fn run(args: &[&str]) -> Value {
    let out = cyclik(args);
    ok(&out);
    json(&out)
}

#[test]
fn at_its_min_period_the_panda_meets_its_velocity_limit_on_the_same_path() {
    let file = data("panda-circle.toml");
    let at = |t: &str, extra: &[&str]| {
        let mut a = vec!["solve", "--problem", &file, "--period", t, "--json"];
        a.extend_from_slice(extra);
        run(&a)
    };
    let one = at("1", &["--trajectory", "-", "--rate", "100"]);
    let t = num(&one, "min_period");
    assert!(t > 0.1 && t < 1.0, "{t}");
    let ts = format!("{t:e}");
    let fast = at(
        &ts,
        &["--trajectory", "-", "--rate", &format!("{:e}", 100.0 / t)],
    );
    assert_eq!(fast["converged"], Value::Bool(true));
    let again = num(&fast, "min_period");
    assert!(
        (again / t - 1.0).abs() < 1e-9,
        "min_period at T_min: {again} vs {t}"
    );
    assert_eq!(num(&fast, "period"), t);
    // the same path retimed: q(sT_min) = q(s), q̇ scaled by 1/T_min, the
    // cost (∫½|q̇|² dt) by 1/T_min
    let (a, b) = (
        one["trajectory"].as_array().unwrap(),
        fast["trajectory"].as_array().unwrap(),
    );
    assert_eq!(a.len(), b.len());
    let n = 7;
    for (ra, rb) in a.iter().zip(b) {
        let (ra, rb) = (nums(ra), nums(rb));
        for i in 0..n {
            assert!(
                (ra[1 + i] - rb[1 + i]).abs() < 1e-8,
                "q{} at s = {}",
                i + 1,
                ra[0]
            );
            assert!(
                (ra[1 + n + i] - t * rb[1 + n + i]).abs() < 1e-8,
                "qd{} at s = {}",
                i + 1,
                ra[0]
            );
        }
    }
    let (c1, ct) = (num(&one, "cost"), num(&fast, "cost"));
    assert!(
        (c1 - t * ct).abs() < 1e-9 * c1,
        "cost {ct} at T_min vs {c1} at 1"
    );
    // --period auto is that second solve
    let auto = at("auto", &[]);
    assert_eq!(num(&auto, "period"), t);
    assert_eq!(num(&auto, "cost"), ct);
}

/// Acceleration limits that bind: T_min = T·(max|q̈ᵢ|/aᵢ)^½, and at T_min
/// the path meets them exactly, for `periodic` too; its peak is the true
/// one, not below a dense sampling's.
#[test]
fn acceleration_limits_bind_through_the_square_root() {
    let file = data("panda-circle.toml");
    let slow = "1,0.5,1,1,1,1,1";
    let p = |t: &str| {
        run(&[
            "periodic",
            "--problem",
            &file,
            "--accel-limits",
            slow,
            "--period",
            t,
            "--json",
            "--trajectory",
            "-",
            "--rate",
            "2000",
        ])
    };
    let one = p("1");
    let t = num(&one, "min_period");
    let plain = run(&["periodic", "--problem", &file, "--json"]);
    assert!(
        t > num(&plain, "min_period"),
        "the acceleration limits bind"
    );
    // the densest sample of |q̈ᵢ|/aᵢ stays at or under the peak (t²), barely
    let a = nums(&serde_json::json!([1.0, 0.5, 1.0, 1.0, 1.0, 1.0, 1.0]));
    let n = 7;
    let sampled = one["trajectory"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let r = nums(r);
            (0..n)
                .map(|i| r[1 + 2 * n + i].abs() / a[i])
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max);
    assert!(
        sampled <= t * t * (1.0 + 1e-9) && sampled > t * t * (1.0 - 1e-5),
        "{sampled} vs {}",
        t * t
    );
    let again = num(&p(&format!("{t:e}")), "min_period");
    assert!((again / t - 1.0).abs() < 1e-9, "{again} vs {t}");
}

#[test]
fn limits_to_meet_are_needed_and_checked() {
    use crate::common::refused;
    // a planar arm has no velocity limits: min_period is null, auto refused
    let v = run(&["solve", "--json"]);
    assert_eq!(v["min_period"], Value::Null);
    refused(
        &["solve", "--period", "auto"],
        &["period", "auto", "accel-limits"],
    );
    // with acceleration limits it has one
    let v = run(&["solve", "--accel-limits", "2,2,2", "--json"]);
    assert!(num(&v, "min_period") > 0.0);
    refused(
        &["solve", "--accel-limits", "2,2"],
        &["accel_limits", "(2, 2)", "3 finite positive"],
    );
    refused(
        &["solve", "--accel-limits", "2,0,2"],
        &["accel_limits", "positive"],
    );
    refused(
        &["sweep", "--period", "auto"],
        &["period", "auto", "solve and periodic"],
    );
    refused(&["solve", "--period", "soon"], &["soon", "auto"]);
}
