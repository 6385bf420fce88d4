#!/usr/bin/env python3
"""The corpus of issue 24: arms of example-robot-data, stripped, with
Pinocchio fixtures and a table of what cyclik solves on each.

Needs Pinocchio, NumPy and the robots; this script installs nothing:

    pip install pin example-robot-data      # pin 4.1.0, example-robot-data 6.0.0
    cargo build --release -p cyclik-cli      # for the table's outcomes and times
    python3 scripts/corpus.py                # from the repository root

It

1. scans every URDF of example-robot-data for serial chains of moving joints
   (revolute, continuous, prismatic) that end at a leaf, counted from the
   nearest link where moving branches meet (docs/corpus.md lists them all);
2. takes the chains of CHAINS (an arm to a tool link; n <= 8, cyclik's
   MAX_DOF), prunes each file to the base link and the subtree of the chain
   (the other limbs hang off the base, which does not move, so neither
   cyclik nor Pinocchio gives them any effect on the chain), strips it with
   scripts/strip_urdf.py into data/robots/corpus/<name>.urdf with its
   licence header, and writes data/robots/corpus/LICENSES.md;
3. writes data/robots/corpus/fixtures.json: per chain the file, base, tip,
   n, task space, joints, a start posture q0 (the package's SRDF posture if
   it has one for these joints, else the middle of the limits, nudged at
   random while the task Jacobian's smallest singular value is small), the
   5 cm circle that starts at the tip at q0 (centre p_tip(q0) + 0.05 x̂,
   normal ẑ) and 5 random states with Pinocchio's values, in the form of
   crates/cyclik-urdf/tests/fixtures/pinocchio.json (see
   scripts/pinocchio_fixtures.py for what each field is);
4. if target/release/cyclik exists, runs solve (Newton, both costs),
   extremals (both costs) and periodic on each chain, timing each run, and
   writes docs/corpus.md.
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zlib

import numpy as np
import pinocchio as pin

from importlib.metadata import distribution
from atomic import write_text  # scripts/atomic.py

# the package has no Python module: its files sit under cmeel.prefix/
ERD = str(distribution("example-robot-data").locate_file("cmeel.prefix/share/example-robot-data"))
ROBOTS = os.path.join(ERD, "robots")
OUT = "data/robots/corpus"
DOC = "docs/corpus.md"
BIN = "target/release/cyclik"
STATES = 5
SEED = 20261217
RADIUS = 0.05
TIMEOUT = 60  # s, per release run
MOVING = {"revolute", "continuous", "prismatic"}

# name, file in example-robot-data's robots/, base, tip, task space, SRDF with
# the start posture (file, group_state name) or None
CHAINS = [
    ("panda", "panda_description/urdf/panda.urdf", "panda_link0", "panda_hand_tcp", "pose",
     ("panda_description/srdf/panda.srdf", "default")),
    ("xarm7", "xarm_description/urdf/xarm7.urdf", "world", "link_eef", "pose", None),
    ("tiago", "tiago_description/robots/tiago_no_hand.urdf", "torso_lift_link",
     "wrist_ft_tool_link", "pose", None),
    ("talos", "talos_data/robots/talos_reduced.urdf", "torso_2_link", "gripper_left_base_link",
     "pose", ("talos_data/srdf/talos.srdf", "half_sitting")),
    ("baxter", "baxter_description/urdf/baxter.urdf", "torso", "left_gripper", "pose",
     ("baxter_description/srdf/baxter_manipulation.srdf", "neutral")),
    ("pr2", "pr2_description/urdf/pr2.urdf", "torso_lift_link", "r_gripper_tool_frame", "pose",
     None),
    ("romeo", "romeo_description/urdf/romeo_small.urdf", "torso", "l_gripper", "pose",
     ("romeo_description/srdf/romeo.srdf", "half_sitting")),
    ("g1", "g1_description/urdf/g1_29dof_rev_1_0.urdf", "torso_link", "left_rubber_hand", "pose",
     None),
    ("human", "human_description/robots/human.urdf", "middle_thorax", "left_hand", "pose", None),
    ("ur5", "ur_description/urdf/ur5_robot.urdf", "world", "tool0", "position", None),
    ("so101", "so_arm_description/urdf/so101.urdf", "base_link", "gripper_frame_link", "position",
     None),
]

# Why the other chains of the scan are not in the corpus (by file, or by
# folder for every file of it).
NOT_TAKEN = {
    "alex_description": "licence CC-BY-NC-ND-4.0 (no derivatives): not redistributed stripped",
    "icub_description": "licence CC-BY-SA-4.0 (share-alike): not taken without a decision",
    "alexander_description": "lower body only: legs to feet, no tool link",
    "centauro_description": "arms of 6 (arm1_8, arm2_8) to a tool: a position task like the UR5; not taken (time); legs to wheels",
    "kinova_description": "6 joints to j2s6s200_end_effector: a position task like the UR5; not taken (time)",
    "anymal_b_simple_description/robots/anymal-kinova.urdf": "the Kinova arm of kinova.urdf on a quadruped",
    "b1_description/urdf/b1-z1.urdf": "the Z1 arm on a quadruped; see z1",
    "z1_description": "6 arm joints and the gripper jaw (gripperMover); the arm alone is a position task like the UR5; not taken (time)",
    "hextilt_description": "5 joints on a flying base: a position task like so101; not taken (time)",
    "simple_humanoid_description": "arm of 7 like romeo's; not taken (time)",
    "tiago_description/robots/tiago.urdf": "the arm of tiago_no_hand.urdf with a hand: the same chain",
    "tiago_description/robots/tiago_dual.urdf": "two arms of tiago_no_hand.urdf: the same chain",
    "tiago_pro_description": "chains end in gripper fingers (8-9 joints, mimic joints on the way); no tool frame",
    "talos_data": "variants of talos_reduced.urdf (the same arm); the full model's gripper chain has mimic joints",
    "panda_description/urdf/panda_collision.urdf": "the same arm as panda.urdf",
    "romeo_description": "variants of romeo_small.urdf (the same arm); romeo.urdf's finger chains have 10 joints and mimic joints",
    "g1_description/urdf/g1_29dof_with_hand_rev_1_0.urdf": "g1 with hands: finger chains of 9-10 joints (> 8)",
    "ur_description": "ur3/ur10 and variants: the same 6-joint chain as ur5_robot.urdf (other lengths); ur3.urdf has no root",
    "human_description": "legs to feet; the head chain (8) is no tool",
    "allegro_hand_description/urdf/allegro_left_hand.urdf": "mirror of the right hand",
    "allegro_hand_description/urdf/allegro_right_hand.urdf": "fingers of 4 (position, redundancy 1), but a finger reaches 0.136 m from its first joint: the 5 cm circle (10 cm across) starting at the tip left it in every posture tried (bad input, out of reach)",
    "so_arm_description/urdf/so100.urdf": "so101's predecessor; its only chain ends at the jaw",
    "pr2_description": "finger chains (8-9 joints) have mimic joints",
    "baxter_description": "finger chains (8) have a mimic joint; the camera/sensor frames are no tool",
}
DEFAULT_REASON = "no chain of >= 4 moving joints to a tool link (legs of 3, a leg to a foot, a base, a pendulum)"


def licence_of(rel):
    readme = os.path.join(ROBOTS, rel.split("/")[0], "README.md")
    try:
        for line in open(readme):
            m = re.match(r"\s*licen[cs]e:\s*(.+)", line, re.I)
            if m:
                return m.group(1).strip()
    except OSError:
        pass
    return "not stated"


# ---------------------------------------------------------------- the scan
def tree(root):
    parent, children = {}, {}
    for j in root.findall("joint"):
        p, c = j.find("parent").get("link"), j.find("child").get("link")
        parent[c] = (p, j.get("type"), j.get("name"), j.find("mimic") is not None)
        children.setdefault(p, []).append(c)
    return parent, children


def scan():
    """Per URDF: the chains of >= 4 moving joints from a branch point to a leaf."""
    found = []
    for dirpath, _, files in sorted(os.walk(ROBOTS)):
        for f in sorted(files):
            if not f.endswith(".urdf"):
                continue
            path = os.path.join(dirpath, f)
            rel = os.path.relpath(path, ROBOTS)
            try:
                root = ET.parse(path).getroot()
            except ET.ParseError as e:
                found.append((rel, None, f"parse error: {e}"))
                continue
            parent, children = tree(root)
            memo = {}

            def moving_below(link):
                if link not in memo:
                    memo[link] = sum(
                        (parent[c][1] in MOVING) + moving_below(c) for c in children.get(link, [])
                    )
                return memo[link]

            chains = []
            for link in root.findall("link"):
                leaf = link.get("name")
                if children.get(leaf):
                    continue
                n = mimic = 0
                at = leaf
                while at in parent:
                    p, kind, _, mim = parent[at]
                    if kind in MOVING:
                        n += 1
                        mimic += mim
                    at = p
                    branches = sum(
                        1 for c in children.get(at, []) if parent[c][1] in MOVING or moving_below(c)
                    )
                    if branches >= 2 and n >= 4:
                        break
                if n >= 4:
                    chains.append((at, leaf, n, mimic))
            found.append((rel, chains, None))
    return found


# ------------------------------------------------------- prune and strip
def prune(src, base, tip, dst):
    """The base link and the subtree of the chain's first link below it."""
    tree_ = ET.parse(src)
    root = tree_.getroot()
    parent, children = tree(root)
    at = tip
    while parent[at][0] != base:
        at = parent[at][0]
    keep = {base}
    todo = [at]
    while todo:
        link = todo.pop()
        keep.add(link)
        todo.extend(children.get(link, []))
    for child in list(root):
        if child.tag == "link" and child.get("name") not in keep:
            root.remove(child)
        elif child.tag == "joint" and not (
            child.find("child").get("link") in keep and child.find("parent").get("link") in keep
        ):
            root.remove(child)
    tree_.write(dst)


def strip(name, rel, base, tip):
    dst = os.path.join(OUT, name + ".urdf")
    src = os.path.join(ROBOTS, rel)
    header = (
        f"{name}: the chain {base} -> {tip} of example-robot-data 6.0.0's\n"
        f"robots/{rel} (pip install example-robot-data),\n"
        f"licence of the robot's description: {licence_of(rel)}; example-robot-data: BSD-3-Clause.\n"
        "Modified: pruned to the base link and the chain's subtree and stripped to\n"
        "kinematics and inertials (no visuals, collisions, meshes, materials, gazebo,\n"
        "transmissions) by scripts/corpus.py and scripts/strip_urdf.py; numbers unchanged.\n"
        "See data/robots/corpus/LICENSES.md."
    )
    with tempfile.TemporaryDirectory() as tmp:
        pruned = os.path.join(tmp, "pruned.urdf")
        prune(src, base, tip, pruned)
        subprocess.run(
            [sys.executable, "scripts/strip_urdf.py", pruned, dst, header], check=True
        )
    return dst


RESTRICTIVE = re.compile(r"NoDerivs|NonCommercial|by-nc|by-nd", re.I)


def restrictive_notice(rel):
    """A licence line in the file itself that forbids derivatives or commerce."""
    for line in open(os.path.join(ROBOTS, rel), errors="replace"):
        if RESTRICTIVE.search(line):
            return line.strip()
    return None


# ------------------------------------------------------------ Pinocchio
def chain_joints(model, frame):
    j = model.frames[model.getFrameId(frame)].parentJoint
    ids = []
    while j != 0:
        ids.append(j)
        j = model.parents[j]
    return set(ids)


def rows(a):
    return [list(map(float, r)) for r in np.asarray(a)]


class Chain:
    def __init__(self, path, tip, task):
        full = pin.buildModelFromUrdf(path)
        keep = chain_joints(full, tip)
        lock = [j for j in range(1, full.njoints) if j not in keep]
        self.model = pin.buildReducedModel(full, lock, pin.neutral(full)) if lock else full
        self.locked = [full.names[j] for j in lock]
        self.data = self.model.createData()
        self.flat = self.model.copy()
        self.flat.gravity.linear[:] = 0.0
        self.flat_data = self.flat.createData()
        self.fid = self.model.getFrameId(tip)
        self.m = 6 if task == "pose" else 3
        j = self.model.joints
        self.n = self.model.nv
        self.names = [self.model.names[i] for i in range(1, self.model.njoints)]
        # continuous joints: nq = 2 (cos, sin), no limits
        self.continuous = [j[i].nq == 2 for i in range(1, self.model.njoints)]
        lo, hi = [], []
        for i in range(1, self.model.njoints):
            if j[i].nq == 2:
                lo.append(-math.pi)
                hi.append(math.pi)
            else:
                lo.append(float(self.model.lowerPositionLimit[j[i].idx_q]))
                hi.append(float(self.model.upperPositionLimit[j[i].idx_q]))
        self.lower, self.upper = np.array(lo), np.array(hi)

    def q_pin(self, theta):
        q = np.zeros(self.model.nq)
        for k, i in enumerate(range(1, self.model.njoints)):
            iq = self.model.joints[i].idx_q
            if self.continuous[k]:
                q[iq], q[iq + 1] = math.cos(theta[k]), math.sin(theta[k])
            else:
                q[iq] = theta[k]
        return q

    def state(self, theta, v):
        model, data = self.model, self.data
        q = self.q_pin(theta)
        zero = np.zeros(model.nv)
        pin.forwardKinematics(model, data, q, v, zero)
        pin.updateFramePlacements(model, data)
        pin.computeJointJacobians(model, data, q)
        jac = pin.getFrameJacobian(model, data, self.fid, pin.LOCAL_WORLD_ALIGNED)
        acc = pin.getFrameClassicalAcceleration(model, data, self.fid, pin.LOCAL_WORLD_ALIGNED)
        placement = data.oMf[self.fid]
        m = pin.crba(model, data, q)
        m = np.triu(m) + np.triu(m, 1).T
        cq = pin.rnea(self.flat, self.flat_data, q, v, zero)
        g = pin.computeGeneralizedGravity(model, data, q)
        return {
            "q": list(map(float, theta)),
            "qd": list(map(float, v)),
            "position": list(map(float, placement.translation)),
            "rotation": rows(placement.rotation),
            "jacobian": rows(jac),
            "jdot_qd": list(map(float, acc.linear)) + list(map(float, acc.angular)),
            "mass_matrix": rows(m),
            "coriolis": list(map(float, cq)),
            "gravity": list(map(float, g)),
        }

    def sigma_min(self, theta):
        s = self.state(theta, np.zeros(self.n))
        jac = np.array(s["jacobian"])[: self.m]
        return float(np.linalg.svd(jac, compute_uv=False)[-1]), s


def srdf_posture(chain, srdf):
    if srdf is None:
        return None
    path, state = srdf
    root = ET.parse(os.path.join(ROBOTS, path)).getroot()
    values = {}
    for gs in root.findall("group_state"):
        if gs.get("name") == state:
            for j in gs.findall("joint"):
                values[j.get("name")] = float(j.get("value").split()[0])
    if not all(name in values for name in chain.names):
        return None
    return np.array([values[name] for name in chain.names])


def manipulability(chain, theta):
    jac = np.array(chain.state(theta, np.zeros(chain.n))["jacobian"])[: chain.m]
    return float(math.sqrt(max(np.linalg.det(jac @ jac.T), 0.0)))


def start_posture(chain, srdf, rng):
    """(q0, where it came from, its manipulability sqrt(det(J Jᵀ)) of the task rows).

    The most manipulable of the SRDF posture (if any), the middle of the
    limits and 400 seeded random postures in the middle 60 % of the limits
    (rounded to 1e-3 rad) whose circle stays within 0.9 of the farthest tip
    seen from the first joint: a posture far from singularities, so that the
    circle's motion does not meet one, with the circle in reach.
    """
    mid = 0.5 * (chain.lower + chain.upper)
    half = 0.3 * (chain.upper - chain.lower)
    candidates = []
    q = srdf_posture(chain, srdf)
    if q is not None and np.all(q >= chain.lower) and np.all(q <= chain.upper):
        candidates.append((q, f"SRDF {srdf[1]}"))
    candidates.append((mid, "middle of the limits"))
    for _ in range(400):
        candidates.append((np.round(mid + half * rng.uniform(-1, 1, chain.n), 3), "most manipulable of 400 random"))
    # within reach: every point of the circle nearer the first joint than 0.9
    # of the farthest tip seen (the arm's reach is no less than that)
    def circle_extent(q):
        tip = np.array(chain.state(q, np.zeros(chain.n))["position"])
        origin = chain.data.oMi[1].translation.copy()
        t = np.linspace(0.0, 2.0 * math.pi, 37)
        pts = tip + RADIUS * np.outer(1.0 - np.cos(t), [1.0, 0.0, 0.0]) - RADIUS * np.outer(np.sin(t), [0.0, 1.0, 0.0])
        return float(np.max(np.linalg.norm(pts - origin, axis=1))), float(np.linalg.norm(tip - origin))

    reach = max(circle_extent(q)[1] for q, _ in candidates)
    fits = [c for c in candidates if circle_extent(c[0])[0] <= 0.9 * reach]
    best = max(fits or candidates, key=lambda c: manipulability(chain, c[0]))
    return best[0], best[1], manipulability(chain, best[0])


# -------------------------------------------------------- cyclik runs
def fmt(v):
    return ",".join(repr(float(x)) for x in v)


def problem_args(c):
    return [
        "--robot", c["urdf"], "--base", c["base"], "--tip", c["tip"],
        "--task-space", c["task_space"], "--circle3", fmt(c["circle3"]), "--q0", fmt(c["q0"]),
        # as the test runs them: the free numerics, the limits' violation reported
        "--limits", "report",
    ]


def run(args):
    t = time.perf_counter()
    try:
        p = subprocess.run([BIN] + args + ["--json"], capture_output=True, text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return None, time.perf_counter() - t, f"no answer within {TIMEOUT} s (stopped)"
    dt = time.perf_counter() - t
    if p.returncode != 0:
        return None, dt, (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
    return json.loads(p.stdout), dt, None


def outcomes(c):
    """What the release binary does on the chain: per run (ok, seconds, note)."""
    res = {}
    mus = {}
    for cost in ("velocity", "kinetic"):
        v, dt, err = run(["solve"] + problem_args(c) + ["--method", "newton", "--cost", cost])
        if err is None:
            closure = math.sqrt(sum(x * x for x in v["e"]))
            ok = v["converged"] and closure <= 1e-9
            mus[cost] = v["mu"]
            note = f"μ = {', '.join('%.6g' % x for x in v['mu'])}, ‖e‖ = {closure:.1e}"
            if v["converged"] and closure > 1e-9:
                w, _, err2 = run(["solve"] + problem_args(c) + ["--method", "newton", "--cost", cost, "--tol", "1e-12"])
                tight = "fails" if err2 else "%.1e" % math.sqrt(sum(x * x for x in w["e"]))
                note = (f"converged at H = {v['h']:.1e} with ‖e‖ = {closure:.1e} > 1e-9; "
                        f"with --tol 1e-12 ‖e‖ = {tight}")
            if not v["converged"]:
                note = "did not converge: " + str(v.get("failure") or v.get("stop"))
            res["solve " + cost] = (ok, dt, note)
        else:
            res["solve " + cost] = (False, dt, err)
    for cost in ("velocity", "kinetic"):
        v, dt, err = run(["extremals"] + problem_args(c) + ["--cost", cost])
        if err is None:
            found = [e["mu"] for e in v["extremals"]]
            # every coordinate of μ (a vector above redundancy 1) to 1e-6
            hit = cost in mus and any(
                len(m) == len(mus[cost]) and all(abs(a - b) <= 1e-6 for a, b in zip(m, mus[cost]))
                for m in found
            )
            res["extremals " + cost] = (hit, dt, f"{len(found)} extremal(s)" + ("" if hit else ", not Newton's μ"))
        else:
            res["extremals " + cost] = (False, dt, err)
    v, dt, err = run(["periodic"] + problem_args(c))
    if err is None:
        kind = v.get("kind")
        ok = v["converged"] and (kind is None or kind == "minimum")
        res["periodic"] = (ok, dt, f"cost {v['cost']:.6g}" + (f", {kind}" if kind else ""))
    else:
        res["periodic"] = (False, dt, err)
    return res


# --------------------------------------------------------------- main
LICENCE_TEXT = {
    "Apache-2.0": "Apache License 2.0, https://www.apache.org/licenses/LICENSE-2.0 (the files here are modified versions: elements removed, as each file's header says).",
    "BSD": "BSD, as the upstream package declares it: redistribution and use in source and binary forms, with or without modification, are permitted provided that the copyright notice, the list of conditions and the disclaimer are retained; the copyright holders' names may not be used to endorse derived products without permission. THE DESCRIPTION IS PROVIDED \"AS IS\", WITHOUT WARRANTY OF ANY KIND.",
    "BSD-2-Clause": "BSD 2-Clause, https://opensource.org/license/bsd-2-clause: redistributions must retain the copyright notice, the list of conditions and the disclaimer; provided \"AS IS\", without warranty.",
    "BSD-3-Clause": "BSD 3-Clause, https://opensource.org/license/bsd-3-clause (text below).",
}

BSD3 = """Redistribution and use in source and binary forms, with or without
modification, are permitted provided that the following conditions are met:

1. Redistributions of source code must retain the above copyright notice, this
   list of conditions and the following disclaimer.
2. Redistributions in binary form must reproduce the above copyright notice,
   this list of conditions and the following disclaimer in the documentation
   and/or other materials provided with the distribution.
3. Neither the name of the copyright holder nor the names of its contributors
   may be used to endorse or promote products derived from this software
   without specific prior written permission.

THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS" AND
ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE IMPLIED
WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE ARE
DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE LIABLE
FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL
DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR
SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER
CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT LIABILITY,
OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN ANY WAY OUT OF THE USE
OF THIS SOFTWARE, EVEN IF ADVISED OF THE POSSIBILITY OF SUCH DAMAGE."""


def write_licences(chains, refused):
    lines = [
        "# The corpus: origin and licences",
        "",
        "Every file here was made by `scripts/corpus.py` from the PyPI package",
        "`example-robot-data` 6.0.0 (`pip install example-robot-data`, files under",
        "`cmeel.prefix/share/example-robot-data/robots/`): pruned to the chain's base",
        "link and the subtree below it, and stripped to kinematics and inertials by",
        "`scripts/strip_urdf.py` (no `<visual>`, `<collision>`, meshes, materials,",
        "`<gazebo>` or `<transmission>`). Numbers are unchanged. Each file's header",
        "comment names its source and licence.",
        "",
        "example-robot-data (https://github.com/Gepetto/example-robot-data) is",
        "distributed under the BSD 3-Clause licence; each robot's description keeps",
        "the licence of its upstream package, as the package's README states it",
        "(`license:` line of `robots/<robot>/README.md`):",
        "",
        "| file | source in example-robot-data | licence |",
        "|---|---|---|",
    ]
    used = set()
    for c in chains:
        lic = licence_of(c["source"])
        used.add(lic)
        lines.append(f"| `{c['name']}.urdf` | `{c['source']}` | {lic} |")
    if refused:
        lines += [
            "",
            "Left out although the package's README gives a free licence, because the",
            "file itself carries a notice that forbids derivatives (a stripped file is",
            "one) or commercial use:",
            "",
        ]
        for name, rel, _, _, notice in refused:
            lines.append(f"- `{rel}` (README: {licence_of(rel)}): “{notice}”")
    lines += ["", "Licence terms:", ""]
    for lic in sorted(used):
        lines.append(f"- {lic}: {LICENCE_TEXT.get(lic, 'see the upstream package')}")
    for folder in sorted({c["source"].split("/")[0] for c in chains}):
        path = os.path.join(ROBOTS, folder, "LICENSE")
        if os.path.exists(path):
            text = open(path).read().strip()
            if len(text) < 4000:
                lines += ["", f"`{folder}/LICENSE`, as the package ships it:", "", "```", text, "```"]
            else:
                lines += ["", f"`{folder}/LICENSE` ships with the package ({len(text)} characters; the licence named above)."]
    lines += [
        "",
        "The BSD 3-Clause licence (example-robot-data, and the robots marked",
        "BSD-3-Clause), copyright the example-robot-data authors and, for each",
        "robot, its upstream authors:",
        "",
        "```",
        BSD3,
        "```",
        "",
    ]
    write_text(os.path.join(OUT, "LICENSES.md"), "\n".join(lines))


def tree_state():
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True).stdout.strip()
    return f"commit {head}" + (" with uncommitted changes (other work under way)" if dirty else "")


def write_doc(chains, results, found, refused):
    lines = [
        "# The corpus: arms of example-robot-data",
        "",
        "Issue 24. The chains below are taken from example-robot-data 6.0.0 (PyPI),",
        "stripped to kinematics and inertials in `data/robots/corpus/` (licences:",
        "`data/robots/corpus/LICENSES.md`), with Pinocchio 4.1 values at 5 random",
        "states each in `data/robots/corpus/fixtures.json`. Regenerate all of it,",
        "this page included (times and outcomes from `target/release/cyclik`):",
        "",
        "    pip install pin example-robot-data",
        "    cargo build --release -p cyclik-cli",
        "    python3 scripts/corpus.py",
        "",
        "On each chain the task is a 5 cm circle (period 1 s, normal ẑ of the base",
        "frame) starting at the tip at the start posture q0, followed as a pose",
        "(m = 6) or a position (m = 3). q0 is the most manipulable (sqrt det JJᵀ of",
        "the task rows) of the package's SRDF posture (if any), the middle of the",
        "limits and 400 seeded random postures in the middle 60 % of the limits,",
        "among those whose circle stays within 0.9 of the farthest tip seen.",
        "`crates/cyclik-cli/tests/it/corpus.rs` checks on each: `inspect` against",
        "Pinocchio to 1e-12 (relative to max(1, |reference|)), `solve --method newton`",
        "for both costs closing the cycle to ‖e‖ ≤ 1e-9 with its cost within 1e-8",
        "(relative) and q̇(t0) within 1e-7 of a shooting reference of Pinocchio and",
        "SciPy (DOP853 at 1e-13, `scripts/pinocchio_shoot.py`,",
        "`crates/cyclik-cli/tests/fixtures/pinocchio_shoot.json`), `extremals` (default range)",
        "containing Newton's μ (to 1e-6) for both costs, and `periodic` converging",
        "to a minimum.",
        "Above redundancy 1 (a vector μ) `extremals` is Newton from μ = 0, the",
        "centre of the cube of μ and the lowest of its samples of H (16 starts),",
        "and finds Newton's μ in every coordinate. What fails is listed below.",
        "Three checks that pass here in a second or two take over half a minute in",
        "a debug build and are not run by the test (its `SLOW`): g1's and so101's",
        "kinetic extremals and so101's periodic.",
        "",
        "Each cell: whether the check passes, and the wall-clock time of one run of",
        "the release binary (this machine: 2 cores, shared); `solve` is `solve",
        "--method newton`, `extremals` runs with its defaults (range and 401",
        "samples, 16 Newton starts for a vector μ; the debug test takes 101 samples",
        "and 4 starts to save time), `periodic` passes when it converges to a",
        "minimum (its JSON `kind`; the UR5's is one of a family of equal optima",
        "along its free wrist_3, `constant_directions` 1).",
        "",
        "| robot | file | chain (base → tip) | n | m | solve velocity | solve kinetic | extremals velocity | extremals kinetic | periodic |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    mark = lambda ok: "yes" if ok else "**no**"
    notes = []
    for c in chains:
        r = results.get(c["name"])
        if r is None:
            cells = ["not run"] * 5
        else:
            keys = ["solve velocity", "solve kinetic", "extremals velocity", "extremals kinetic", "periodic"]
            cells = [f"{mark(r[k][0])}, {r[k][1]:.2f} s" for k in keys]
            for key, (ok, dt, note) in r.items():
                if not ok:
                    notes.append(f"- {c['name']}, {key}: {note}")
        lines.append(
            f"| {c['name']} | `{c['name']}.urdf` | {c['base']} → {c['tip']} | {c['n']} | "
            f"{6 if c['task_space'] == 'pose' else 3} | " + " | ".join(cells) + " |"
        )
    sources = sorted({c["q0_source"] for c in chains})
    if len(sources) == 1:
        lines += ["", f"Start postures: on every chain the {sources[0]} postures (none of the SRDF postures was more manipulable)."]
    else:
        lines += ["", "Start postures: " + "; ".join(f"{c['name']}: {c['q0_source']}" for c in chains) + "."]
    lines += ["", f"Measured with the release binary built from the work tree at {tree_state()}."]
    lines += ["", "## What fails", ""]
    lines += [
        "`solve --method newton` closes to H ≤ 50·tol² (‖e‖ ≤ 10·tol), as the",
        "default `solve` does (close.rs); a solve cell passes when ‖e‖ ≤ 1e-9.",
        "",
    ]
    lines += notes or ["Nothing."]
    lines += [
        "",
        "## Not in the corpus",
        "",
        "Every URDF of the package, with the chains of ≥ 4 moving joints the scan",
        "finds from a branch point to a leaf (`base → leaf: n`, and how many of",
        "them are mimic joints); a chain of the corpus is in bold.",
        "",
        "| file | chains (n ≥ 4) | why not (more) in the corpus |",
        "|---|---|---|",
    ]
    taken = {(c["source"], c["tip"]) for c in chains}
    for rel, ch, err in found:
        if err:
            lines.append(f"| `{rel}` | – | {err} |")
            continue
        cells = []
        for base, leaf, n, mim in ch:
            s = f"{base} → {leaf}: {n}" + (f" ({mim} mimic)" if mim else "")
            cells.append(f"**{s}**" if (rel, leaf) in taken else s)
        shown = ", ".join(cells[:6]) + (f", … ({len(cells)} chains)" if len(cells) > 6 else "")
        here = any((rel, c["tip"]) in taken for c in chains)
        reason = NOT_TAKEN.get(rel)
        for name, rrel, base, tip, notice in refused:
            if rrel == rel:
                reason = (f"{base} → {tip} ({name}) left out: the file carries the notice “{notice}”, "
                          f"though the package's README says {licence_of(rel)}; a stripped file is a derivative")
        if reason is None and ch and not here:
            reason = NOT_TAKEN.get(rel.split("/")[0])
        if reason is None:
            reason = "in the corpus (other chains: a mirror arm, fingers, sensor frames)" if here else DEFAULT_REASON
        lines.append(f"| `{rel}` | {shown or '–'} | {reason} |")
    lines += [
        "",
        "Chains of more than 8 moving joints exceed cyclik's MAX_DOF (8). A mimic",
        "joint on a chain follows the joint it mimics (one coordinate less; held when",
        "that joint is off the chain): the chains with them end in gripper fingers,",
        "no tool. A chain from a corpus robot's other arm is its mirror and is left out.",
        "",
    ]
    write_text(DOC, "\n".join(lines))


def main():
    os.makedirs(OUT, exist_ok=True)
    found = scan()
    chains = []
    refused = []
    for name, rel, base, tip, task, srdf in CHAINS:
        notice = restrictive_notice(rel)
        if notice:
            # the package's README may say otherwise; the file's own notice wins
            refused.append((name, rel, base, tip, notice))
            stale = os.path.join(OUT, name + ".urdf")
            if os.path.exists(stale):
                os.remove(stale)
            continue
        path = strip(name, rel, base, tip)
        size = os.path.getsize(path)
        assert size < 100_000, f"{path}: {size} bytes"
        # each chain its own stream: adding or leaving out one changes no other
        rng = np.random.default_rng([SEED, zlib.crc32(name.encode())])
        chain = Chain(path, tip, task)
        assert 4 <= chain.n <= 8, (name, chain.n)
        q0, source, smin = start_posture(chain, srdf, rng)
        tip0 = chain.state(q0, np.zeros(chain.n))["position"]
        centre = [tip0[0] + RADIUS, tip0[1], tip0[2]]
        states = []
        for _ in range(STATES):
            q = chain.lower + (chain.upper - chain.lower) * rng.random(chain.n)
            v = rng.uniform(-2.0, 2.0, chain.n)
            states.append(chain.state(q, v))
        chains.append(
            {
                "name": name,
                "source": rel,
                "urdf": path,
                "base": base,
                "tip": tip,
                "n": chain.n,
                "task_space": task,
                "joints": chain.names,
                "locked": chain.locked,
                "q0": list(map(float, q0)),
                "q0_source": source,
                "manipulability_q0": smin,
                "circle3": centre + [RADIUS],
                "normal": [0.0, 0.0, 1.0],
                "states": states,
            }
        )
        print(f"{name}: n = {chain.n}, {size} bytes, q0 {source}, manipulability {smin:.3g}")
    fixtures = {
        "generator": "scripts/corpus.py, pinocchio " + pin.__version__,
        "gravity": [0.0, 0.0, -9.81],
        "chains": chains,
    }
    # one state a line: small enough to read and to diff
    text = json.dumps({**fixtures, "chains": []}, indent=1)[:-len("[]\n}")]
    parts = []
    for c in chains:
        head = json.dumps({k: v for k, v in c.items() if k != "states"}, ensure_ascii=False)
        body = ",\n".join("   " + json.dumps(st) for st in c["states"])
        parts.append("  " + head[:-1] + ', "states": [\n' + body + "\n  ]}")
    write_text(os.path.join(OUT, "fixtures.json"), text + "[\n" + ",\n".join(parts) + "\n ]\n}\n")
    write_licences(chains, refused)
    results = {}
    if os.path.exists(BIN):
        for c in chains:
            results[c["name"]] = outcomes(c)
            print(c["name"], {k: (v[0], round(v[1], 2), v[2]) for k, v in results[c["name"]].items()})
    write_doc(chains, results, found, refused)
    print("wrote", OUT, DOC)


if __name__ == "__main__":
    main()
