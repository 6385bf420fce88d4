#!/usr/bin/env bash
# The Panda's per-call and per-shot costs beside Pinocchio's, in one run.
#
#   scripts/bench_panda.sh [REPEATS]      # from the repository root; default 3
#
# 1. Builds scripts/pinocchio_panda.cpp (Pinocchio 4.1, C++) into
#    target/pinbench when its dependencies can be had: the `pin` wheel from
#    PyPI (pip), Debian's libeigen3-dev and liburdfdom-headers-dev (apt-get).
#    It installs what is missing; when that fails it says why and goes on
#    without Pinocchio.
# 2. Runs, REPEATS times in turn, Pinocchio's benchmark and
#    `cargo bench -p cyclik --bench panda` (criterion, plus the fastest of
#    50 batches, which it prints), each pinned to one core when taskset is
#    there, and keeps the minimum of each figure over the repeats: the
#    machine is shared, and the minimum moves least.
# 3. Prints the figures and the ratios to Pinocchio's all-in-one call
#    (CRBA + NLE + forward kinematics with velocity + frame Jacobian +
#    classical acceleration + Cholesky) and to the targets of issue 12.
#
# Instruction counts (deterministic, for comparing variants on a noisy
# machine): `valgrind --tool=callgrind target/release/deps/panda-* --bench
# --profile-time 2 panda/rhs_kinetic` (see docs/PERFORMANCE.md).
set -u
cd "$(dirname "$0")/.."
REPEATS=${1:-3}
mkdir -p target
OUT=target/bench-panda
mkdir -p "$OUT"
PIN=""

say() { echo "bench_panda: $*" >&2; }

pin_prefix() {
  python3 -c "import cmeel,os;print(os.path.realpath(os.path.join(os.path.dirname(cmeel.__file__),'..','cmeel.prefix')))" 2>/dev/null
}

build_pinocchio() {
  local P
  P=$(pin_prefix)
  if [ -z "$P" ] || [ ! -e "$P/include/pinocchio/algorithm/crba.hpp" ]; then
    say "Pinocchio's wheel is not installed: pip install pin example-robot-data"
    python3 -m pip install --quiet pin example-robot-data >&2 || {
      say "pip could not install pin: going on without Pinocchio"; return 1; }
    P=$(pin_prefix)
  fi
  if [ ! -e /usr/include/eigen3/Eigen/Core ] || [ ! -e /usr/include/urdf_model/model.h ]; then
    say "Eigen or the urdfdom headers are missing: apt-get install libeigen3-dev liburdfdom-headers-dev"
    { apt-get update -qq && apt-get install -y -qq libeigen3-dev liburdfdom-headers-dev; } >&2 || {
      say "apt-get could not install them: going on without Pinocchio"; return 1; }
  fi
  if [ ! -x target/pinbench ] || [ scripts/pinocchio_panda.cpp -nt target/pinbench ]; then
    say "building target/pinbench (a minute or two)"
    # no -march=native: the wheel is built without it, and mixing the two
    # crashes on Eigen's alignment
    g++ -O3 -DNDEBUG -std=c++17 -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS \
      -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
      -DBOOST_FUSION_INVOKE_MAX_ARITY=12 -DBOOST_FUSION_INVOKE_FUNCTION_OBJECT_MAX_ARITY=12 \
      -DBOOST_FUSION_INVOKE_PROCEDURE_MAX_ARITY=12 -I"$P/include" -I/usr/include/eigen3 \
      scripts/pinocchio_panda.cpp -o target/pinbench -L"$P/lib" -lpinocchio_default \
      -lpinocchio_parsers -lboost_filesystem -lboost_serialization -lurdfdom_model \
      -lconsole_bridge -Wl,-rpath,"$P/lib" >&2 || {
      say "g++ could not build the Pinocchio benchmark: going on without Pinocchio"; return 1; }
  fi
  PIN=target/pinbench
}

build_pinocchio || PIN=""

PIN1=""
if command -v taskset >/dev/null; then PIN1="taskset -c 0"; fi

say "building the criterion bench"
cargo bench -p cyclik --bench panda --no-run >&2 || { say "cargo could not build the bench"; exit 1; }

: > "$OUT/pinocchio.txt"
: > "$OUT/cyclik.txt"
for r in $(seq 1 "$REPEATS"); do
  say "run $r of $REPEATS"
  if [ -n "$PIN" ]; then
    # the committed Panda (fingers locked by the benchmark), as cyclik reads it
    $PIN1 "$PIN" data/robots/panda.urdf >> "$OUT/pinocchio.txt" || say "the Pinocchio benchmark failed"
  fi
  $PIN1 cargo bench -p cyclik --bench panda -- --noplot 2>&1 | grep -E 'fastest|^panda/|time:' >> "$OUT/cyclik.txt"
done

python3 - "$OUT" <<'PY'
import re, sys
out = sys.argv[1]
def minimum(pattern, text, scale=1.0):
    v = [float(m) * scale for m in re.findall(pattern, text, re.M)]
    return min(v) if v else None
pin = open(f"{out}/pinocchio.txt").read()
cyc = open(f"{out}/cyclik.txt").read()
p = {k: minimum(rf"^{re.escape(k)} ([0-9.e+-]+) us", pin, 1e3) for k in
     ["crba", "nle", "rnea", "fk+jac (computeJointJacobians)",
      "crba+nle+fwdkin2+frameJac+classicalAcc+cholesky"]}
c = {
    "rhs_kinetic": minimum(r"panda/rhs_kinetic: fastest ([0-9.]+) ns", cyc),
    "rhs_velocity": minimum(r"panda/rhs_velocity: fastest ([0-9.]+) ns", cyc),
    "shot_velocity": minimum(r"panda/shot_velocity: fastest ([0-9.]+) µs", cyc, 1e3),
    "shot_kinetic": minimum(r"panda/shot_kinetic: fastest ([0-9.]+) µs", cyc, 1e3),
}
ev = {k: re.findall(rf"panda/{k}: .* ([0-9]+) evaluations", cyc) for k in ["shot_velocity", "shot_kinetic"]}
allin = p["crba+nle+fwdkin2+frameJac+classicalAcc+cholesky"]
print("minimum over the runs, ns (shots in µs)")
for k, v in p.items():
    if v is not None:
        print(f"  pinocchio {k:50s} {v:10.1f} ns")
targets = {"rhs_kinetic": 1200.0, "rhs_velocity": 400.0, "shot_velocity": 1e6, "shot_kinetic": 1e6}
for k, v in c.items():
    if v is None:
        print(f"  cyclik {k}: no figure (see {out}/cyclik.txt)")
        continue
    unit, shown = ("µs", v / 1e3) if k.startswith("shot") else ("ns", v)
    extra = f", {ev[k][0]} evaluations" if k in ev and ev[k] else ""
    ratio = f", {v / allin:.2f}× Pinocchio's all-in-one" if allin and not k.startswith("shot") else ""
    met = "met" if v <= targets[k] else "NOT met"
    print(f"  cyclik panda/{k:14s} {shown:10.1f} {unit}{extra}{ratio}; target ≤ {targets[k] / (1e3 if unit == 'µs' else 1):g} {unit}: {met}")
print("  (cyclik: fastest of 50 batches; Pinocchio: mean of 200 000 calls. On a loaded machine")
print("   compare instruction counts instead: docs/PERFORMANCE.md)")
if allin is None:
    print("  (no Pinocchio figures: see the messages above)")
PY
