//! Joint limits respected (issue 26): what `--limits respect` costs beside
//! the free search of the same problem, in process.
//!
//! - `task1/free`: the paper's Task 1 from posture A, Newton from μ = 0;
//!   `task1/respect`: the same and the motion inside q2 ≤ −0.45 rad
//!   (`cyclik solve --lower=-3,-3,-3 --upper=3,-0.45,3`).
//! - `romeo/free`, `romeo/respect`: Romeo's left arm of the corpus (7
//!   joints, pose circle, kinetic cost), whose free optimum leaves
//!   LWristYaw's upper limit by 0.14 rad.
//! - `panda_periodic/free`, `panda_periodic/respect`: the Panda's kinetic
//!   fully periodic optimum on data/panda-circle.toml, and the least-cost
//!   periodic motion inside the limits over the starts along the loop.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use cyclik::bounds::{respect_limits, respect_periodic};
use cyclik::{
    Algorithms, CostKind, PeriodicOptions, ProblemSpec, SearchOptions, SpecProblem, StartInfo,
};
use std::hint::black_box;

fn root(rel: &str) -> std::path::PathBuf {
    [env!("CARGO_MANIFEST_DIR"), "..", "..", rel]
        .iter()
        .collect()
}

fn task1() -> (SpecProblem, StartInfo) {
    ProblemSpec::from_toml("lower = [-3.0, -3.0, -3.0]\nupper = [3.0, -0.45, 3.0]")
        .expect("the bounds parse")
        .build_any()
        .expect("Task 1 builds")
}

fn romeo() -> (SpecProblem, StartInfo) {
    let text = format!(
        "robot = {:?}\nbase = \"torso\"\ntip = \"l_gripper\"\ntask_space = \"pose\"\n\
         circle3 = [-0.027844214461641995, 0.042281623106804174, -0.3538252931256463, 0.05]\n\
         q0 = [1.414, -0.043, 0.191, -1.216, -2.126, 0.09, -0.195]\ncost = \"kinetic\"\n",
        root("data/robots/corpus/romeo.urdf").to_string_lossy()
    );
    ProblemSpec::from_toml(&text)
        .expect("the Romeo problem parses")
        .build_any()
        .expect("the Romeo problem builds")
}

fn panda() -> (SpecProblem, StartInfo) {
    ProblemSpec::from_file(&root("data/panda-circle.toml"))
        .expect("data/panda-circle.toml reads")
        .cost(CostKind::Kinetic)
        .build_any()
        .expect("the Panda problem builds")
}

/// The free fixed-start solve, and with respect.
fn fixed_start(c: &mut Criterion, name: &str, (p, info): &(SpecProblem, StartInfo)) {
    let free = || {
        p.solve_newton(&[0.0], SearchOptions::default())
            .expect("the free solve runs")
    };
    let mut g = c.benchmark_group(name);
    g.sample_size(20);
    g.bench_function("free", |b| b.iter(|| black_box(free().shot.cost)));
    g.bench_function("respect", |b| {
        b.iter(|| {
            let s = free();
            black_box(respect_limits(p, info, &s.shot.mu).expect("respect runs"))
        })
    });
    g.finish();
}

fn bench(c: &mut Criterion) {
    fixed_start(c, "task1", &task1());
    fixed_start(c, "romeo", &romeo());
    let (p, info) = panda();
    let free = || {
        let s = p
            .solve_periodic(&[0.0], PeriodicOptions::default())
            .expect("the periodic search runs");
        let from = p.with_start(&s.shot.q0).expect("its start builds");
        let mu = -from.start().null().mul_t(&s.shot.qd0)[0];
        (from, mu)
    };
    let mut g = c.benchmark_group("panda_periodic");
    g.sample_size(10);
    g.bench_function("free", |b| b.iter(|| black_box(free().1)));
    g.bench_function("respect", |b| {
        b.iter(|| {
            let (from, mu) = free();
            black_box(respect_periodic(&from, &info, &[mu]).expect("respect runs"))
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
