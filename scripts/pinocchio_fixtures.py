#!/usr/bin/env python3
"""Reference values from Pinocchio for the committed robots (data/robots).

Needs Pinocchio and NumPy; this script installs nothing:

    pip install pin example-robot-data      # pin 4.1.0 was used
    python3 scripts/pinocchio_fixtures.py    # from the repository root

For each robot it loads the URDF with Pinocchio, locks every joint that is not
on the base-to-tip chain at q = 0 (buildReducedModel: the Panda's fingers), and
writes, at 20 seeded random states (5 for the snake's chains) (q uniform within the joint limits, q̇
uniform in [-2, 2] rad/s), to crates/cyclik-urdf/tests/fixtures/pinocchio.json:

- position, rotation: oMf of the tip frame (rotation tip -> base, by rows);
- jacobian: getFrameJacobian, LOCAL_WORLD_ALIGNED (6 x n: linear, angular);
- jdot_qd: getFrameClassicalAcceleration at q̈ = 0, LOCAL_WORLD_ALIGNED
  (linear, angular);
- mass_matrix: crba, symmetrised from its upper triangle;
- coriolis: rnea(q, q̇, 0) with gravity set to zero, i.e. C(q, q̇) q̇;
- gravity: computeGeneralizedGravity for gravity (0, 0, -9.81).

It then writes the mimic-joint fixtures (MIMIC, below).

The tip frames: panda_hand_tcp (the Panda's tool centre point, 0.1034 m past
the hand flange), tool0 (the UR5's tool flange) and link_5 ... link_8 of
data/robots/snake16.urdf (chains of 5 ... 8 joints: a rail, a lift and
revolute joints).
"""
import json
import os

import numpy as np
import pinocchio as pin
from atomic import write_json  # scripts/atomic.py

# (URDF, tip frame, states): the Panda and the UR5, and the chains of
# n = 5 ... 8 joints (MAX_DOF) of cyclik's own 16-joint arm
# (scripts/snake_urdf.py: a rail, a lift, revolute joints)
ROBOTS = [
    ("data/robots/panda.urdf", "panda_hand_tcp", 20),
    ("data/robots/ur5.urdf", "tool0", 20),
] + [("data/robots/snake16.urdf", f"link_{n}", 5) for n in range(5, 9)]
SEED = 20261214
OUT = "crates/cyclik-urdf/tests/fixtures/pinocchio.json"


def chain_joints(model, tip_frame):
    """Joint ids on the path from the universe to the tip frame's joint."""
    j = model.frames[model.getFrameId(tip_frame)].parentJoint
    ids = []
    while j != 0:
        ids.append(j)
        j = model.parents[j]
    return set(ids)


def rows(a):
    return [list(map(float, r)) for r in np.asarray(a)]


def state(model, data, flat, flat_data, fid, q, v, coords, base=np.zeros(3)):
    """The fixture entry at Pinocchio's configuration q and velocity v:
    `coords` is the state's q as cyclik takes it (a continuous joint's angle,
    not its cosine and sine), `base` the base link's position (subtracted
    from the tip's; its rotation is the world's)."""
    zero = np.zeros(model.nv)
    pin.forwardKinematics(model, data, q, v, zero)
    pin.updateFramePlacements(model, data)
    pin.computeJointJacobians(model, data, q)
    jac = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
    acc = pin.getFrameClassicalAcceleration(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
    placement = data.oMf[fid]
    m = pin.crba(model, data, q)
    m = np.triu(m) + np.triu(m, 1).T
    return {
        "q": coords,
        "qd": list(map(float, v)),
        "position": list(map(float, placement.translation - base)),
        "rotation": rows(placement.rotation),
        "jacobian": rows(jac),
        "jdot_qd": list(map(float, acc.linear)) + list(map(float, acc.angular)),
        "mass_matrix": rows(m),
        "coriolis": list(map(float, pin.rnea(flat, flat_data, q, v, zero))),
        "gravity": list(map(float, pin.computeGeneralizedGravity(model, data, q))),
    }


def main():
    rng = np.random.default_rng(SEED)
    out = {
        "generator": "scripts/pinocchio_fixtures.py, pinocchio " + pin.__version__,
        "gravity": [0.0, 0.0, -9.81],
        "robots": [],
    }
    for path, tip, count in ROBOTS:
        full = pin.buildModelFromUrdf(path)
        keep = chain_joints(full, tip)
        lock = [j for j in range(1, full.njoints) if j not in keep]
        model = pin.buildReducedModel(full, lock, pin.neutral(full)) if lock else full
        data = model.createData()
        flat = model.copy()
        flat.gravity.linear[:] = 0.0
        flat_data = flat.createData()
        fid = model.getFrameId(tip)
        lower, upper = model.lowerPositionLimit, model.upperPositionLimit
        states = []
        for _ in range(count):
            q = lower + (upper - lower) * rng.random(model.nq)
            v = rng.uniform(-2.0, 2.0, model.nv)
            states.append(state(model, data, flat, flat_data, fid, q, v, list(map(float, q))))
        out["robots"].append(
            {
                "urdf": path,
                "tip": tip,
                "joints": [model.names[j] for j in range(1, model.njoints)],
                "locked": [full.names[j] for j in lock],
                "states": states,
            }
        )
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    write_json(OUT, out)
    print("wrote", OUT)


# Mimic joints (crates/cyclik-urdf/tests/fixtures/pinocchio_mimic.json): the
# PR2's right arm from r_shoulder_pan_link to its left finger tip, whose
# r_gripper_l_finger_tip_joint mimics r_gripper_l_finger_joint (as in the
# file, and with multiplier -0.7 and offset 0.1: `replace`, applied to that
# joint's element by the test too), built with mimic=True (Pinocchio's
# JointModelMimic); and the Panda to panda_rightfinger, whose
# panda_finger_joint2 mimics panda_finger_joint1, off the chain and locked at
# 0: held at 0 (Pinocchio refuses to lock a mimicked joint, so the reference
# locks both fingers without mimic). Values in the base link's frame.
MIMIC = [
    ("data/robots/corpus/pr2.urdf", "r_shoulder_pan_link", "r_gripper_l_finger_tip_link", None),
    (
        "data/robots/corpus/pr2.urdf",
        "r_shoulder_pan_link",
        "r_gripper_l_finger_tip_link",
        ("r_gripper_l_finger_tip_joint", 'multiplier="1" offset="0"', 'multiplier="-0.7" offset="0.1"'),
    ),
    ("data/robots/panda.urdf", None, "panda_rightfinger", None),
]
MIMIC_OUT = "crates/cyclik-urdf/tests/fixtures/pinocchio_mimic.json"


def replaced(text, replace):
    """The URDF text with `old` replaced by `new` inside joint `name`'s element."""
    if replace is None:
        return text
    name, old, new = replace
    start = text.index(f'<joint name="{name}"')
    end = text.index("</joint>", start)
    block = text[start:end]
    assert block.count(old) == 1, block
    return text[:start] + block.replace(old, new) + text[end:]


def mimic_main():
    import math

    rng = np.random.default_rng(SEED + 1)
    out = {
        "generator": "scripts/pinocchio_fixtures.py, pinocchio " + pin.__version__,
        "gravity": [0.0, 0.0, -9.81],
        "robots": [],
    }
    for path, base, tip, replace in MIMIC:
        text = replaced(open(path).read(), replace)
        mimic = "panda" not in path
        full = pin.buildModelFromXML(text, mimic=mimic)
        keep = chain_joints(full, tip)
        if base is not None:
            keep -= chain_joints(full, base)
        if not mimic:
            keep.discard(full.getJointId("panda_finger_joint2"))
        lock = [j for j in range(1, full.njoints) if j not in keep]
        model = pin.buildReducedModel(full, lock, pin.neutral(full))
        data = model.createData()
        flat = model.copy()
        flat.gravity.linear[:] = 0.0
        flat_data = flat.createData()
        fid = model.getFrameId(tip)
        # the coordinates: joints with a velocity of their own
        coords = [i for i in range(1, model.njoints) if model.joints[i].nv > 0]
        q0 = pin.neutral(model)
        pin.forwardKinematics(model, data, q0)
        pin.updateFramePlacements(model, data)
        if base is None:
            b = pin.SE3.Identity()
        else:
            b = data.oMf[model.getFrameId(base)]
        # the base frame must be the world's up to a shift (gravity is shared)
        assert np.abs(b.rotation - np.eye(3)).max() < 1e-15, b
        states = []
        for _ in range(20):
            theta, q = [], np.zeros(model.nq)
            for i in coords:
                jm = model.joints[i]
                if jm.nq == 2:  # continuous: (cos, sin)
                    t = rng.uniform(-math.pi, math.pi)
                    q[jm.idx_q], q[jm.idx_q + 1] = math.cos(t), math.sin(t)
                else:
                    lo = model.lowerPositionLimit[jm.idx_q]
                    hi = model.upperPositionLimit[jm.idx_q]
                    t = lo + (hi - lo) * rng.random()
                    q[jm.idx_q] = t
                theta.append(float(t))
            v = rng.uniform(-2.0, 2.0, model.nv)
            states.append(state(model, data, flat, flat_data, fid, q, v, theta, b.translation))
        out["robots"].append(
            {
                "urdf": path,
                "base": base,
                "tip": tip,
                "replace": list(replace) if replace else None,
                "joints": [model.names[i] for i in coords],
                "states": states,
            }
        )
    write_json(MIMIC_OUT, out)
    print("wrote", MIMIC_OUT)


if __name__ == "__main__":
    main()
    mimic_main()
