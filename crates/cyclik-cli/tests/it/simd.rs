//! The lane kernels give the same bits under AVX2 as compiled: the same
//! output with and without `CYCLIK_SIMD=baseline`. (On a CPU without AVX2
//! both runs are as compiled and the test proves nothing: under `CI=true`
//! such a CPU fails it. The detection itself is tested in cyclik-periodic's
//! tests/lanes.rs.)

use std::process::Command;

fn run(args: &[&str], baseline: bool) -> Vec<u8> {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_cyclik"));
    cmd.args(args).env_remove("CYCLIK_SIMD");
    if baseline {
        cmd.env("CYCLIK_SIMD", "baseline");
    }
    let out = cmd.output().expect("run cyclik");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

fn same(args: &[&str]) {
    let (wide, narrow) = (run(args, false), run(args, true));
    assert!(!wide.is_empty(), "{args:?} wrote nothing");
    assert!(
        wide == narrow,
        "{args:?}: the output under AVX2 differs from the output as compiled"
    );
}

#[test]
fn sweeps_and_extremals_are_the_same_bits_under_avx2() {
    #[cfg(target_arch = "x86_64")]
    let wide =
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma");
    #[cfg(not(target_arch = "x86_64"))]
    let wide = false;
    assert!(
        wide || std::env::var("CI").as_deref() != Ok("true"),
        "CI=true on a CPU without AVX2 and FMA: both runs would be as compiled; run CI where the lane kernels' AVX2 path can be compared"
    );
    same(&["sweep", "--samples", "101", "--json"]);
    same(&["sweep", "--samples", "41", "--cost", "kinetic", "--json"]);
    same(&["extremals", "--samples", "101", "--json"]);
}
