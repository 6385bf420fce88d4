//! `max_limit_violation` is the true maximum over the period, between
//! samples too, and every output says it: a Panda whose first joint is held
//! within ±0.05 rad while its circle swings that joint further.

use super::{data, json, num, ok};
use crate::common::{cyclik, nums, tmp};

/// data/robots/panda.urdf with panda_joint1 limited to ±`limit` rad.
fn narrow_panda(limit: f64) -> String {
    let text = std::fs::read_to_string(data("robots/panda.urdf")).unwrap();
    let narrowed = text.replacen(
        r#"lower="-2.8973" upper="2.8973" velocity="2.175""#,
        &format!(r#"lower="-{limit}" upper="{limit}" velocity="2.175""#),
        1,
    );
    assert_ne!(narrowed, text);
    let file = tmp("limits", "panda-narrow.urdf");
    std::fs::write(&file, narrowed).unwrap();
    file.to_str().unwrap().to_string()
}

/// The reported violation is at least the largest of 20 000 samples of the
/// period and above it by no more than the parabola between two samples
/// can rise (h²/8·max|q̈₁| with h = 5e-5 s: under 1e-8 rad); the text says
/// it too, for solve, periodic and extremals.
#[test]
fn the_violation_is_the_true_peak_and_every_output_says_it() {
    let urdf = narrow_panda(0.02);
    let base = [
        "--robot",
        &urdf,
        "--tip",
        "panda_hand_tcp",
        "--circle3",
        "0.40,0,0.45,0.05",
        "--seed",
        "0,-0.785398,0,-2.356194,0,1.570796,0.785398",
        // the free motion, with its violation measured
        "--limits",
        "report",
    ];
    let mut args = vec!["solve", "--json", "--trajectory", "-", "--rate", "20000"];
    args.extend_from_slice(&base);
    let out = cyclik(&args);
    ok(&out);
    let v = json(&out);
    let reported = num(&v, "max_limit_violation");
    let sampled = v["trajectory"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| nums(r)[1].abs() - 0.02)
        .fold(f64::MIN, f64::max);
    assert!(
        sampled > 0.01,
        "the circle swings joint 1 past 0.05 rad: {sampled}"
    );
    assert!(
        reported >= sampled && reported - sampled < 1e-8,
        "{reported} vs sampled {sampled}"
    );
    for cmd in ["solve", "periodic", "extremals"] {
        let mut args = vec![cmd];
        args.extend_from_slice(&base);
        let out = cyclik(&args);
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            text.contains("limit violation") || text.contains("outside limits (rad)"),
            "{cmd}: {text}"
        );
    }
}
