#!/usr/bin/env python3
"""Checks cyclik's ROS 2 trajectories (`--trajectory FILE.yaml` or `.json`)
against the real message definitions: builds a trajectory_msgs/msg/
JointTrajectory of ROS 2 Humble (the PyPI package rosbags carries the types)
from each file, serialises it to CDR and reads it back, and checks what
the README promises: exactly the message's fields, int32 seconds and
nanoseconds below 1e9, times strictly increasing from 0, and one position,
velocity and acceleration per joint name.

    python3 -m pip install rosbags pyyaml
    python3 scripts/check_ros2.py FILE.yaml [FILE.json ...] [--joints j1,j2,...]

Exit 0 when every file passes, else 1 with one line per fault.
"""

import dataclasses
import json
import sys

import numpy as np
import yaml
from rosbags.typesys import Stores, get_typestore

TS = get_typestore(Stores.ROS2_HUMBLE)
T = TS.types


def fields(cls):
    return [f.name for f in dataclasses.fields(cls) if f.name != "__msgtype__"]


def keys(d, cls, where):
    want = fields(cls)
    if not isinstance(d, dict) or sorted(d) != sorted(want):
        got = sorted(d) if isinstance(d, dict) else type(d).__name__
        raise ValueError(f"{where}: keys {got}, the message has {want}")


def time(d, cls, where):
    keys(d, cls, where)
    sec, nanosec = d["sec"], d["nanosec"]
    if not (isinstance(sec, int) and -(2**31) <= sec < 2**31):
        raise ValueError(f"{where}.sec {sec!r} is not an int32")
    if not (isinstance(nanosec, int) and 0 <= nanosec < 10**9):
        raise ValueError(f"{where}.nanosec {nanosec!r} is not in [0, 1e9)")
    return cls(sec=sec, nanosec=nanosec)


def floats(v, n, where):
    a = np.array(v, dtype=np.float64)
    if a.ndim != 1 or (n is not None and len(a) != n) or not np.isfinite(a).all():
        raise ValueError(f"{where}: {len(a)} values, want {n} finite ones")
    return a


def message(d):
    jt, pt = T["trajectory_msgs/msg/JointTrajectory"], T["trajectory_msgs/msg/JointTrajectoryPoint"]
    keys(d, jt, "the file")
    h = d["header"]
    keys(h, T["std_msgs/msg/Header"], "header")
    header = T["std_msgs/msg/Header"](
        stamp=time(h["stamp"], T["builtin_interfaces/msg/Time"], "header.stamp"),
        frame_id=str(h["frame_id"]),
    )
    names = d["joint_names"]
    if not names or not all(isinstance(s, str) and s for s in names):
        raise ValueError(f"joint_names {names!r}: want the joints' names")
    n = len(names)
    points = []
    for i, p in enumerate(d["points"]):
        at = f"points[{i}]"
        keys(p, pt, at)
        points.append(pt(
            positions=floats(p["positions"], n, at + ".positions"),
            velocities=floats(p["velocities"], n, at + ".velocities"),
            accelerations=floats(p["accelerations"], n, at + ".accelerations"),
            effort=floats(p["effort"], None, at + ".effort"),
            time_from_start=time(p["time_from_start"], T["builtin_interfaces/msg/Duration"], at + ".time_from_start"),
        ))
    if len(points) < 2:
        raise ValueError(f"{len(points)} points: a cycle has at least 2")
    ts = [p.time_from_start.sec + p.time_from_start.nanosec * 1e-9 for p in points]
    if ts[0] != 0 or any(b <= a for a, b in zip(ts, ts[1:])):
        raise ValueError("time_from_start does not rise strictly from 0")
    return jt(header=header, joint_names=list(names), points=points)


def check(path, joints):
    with open(path, encoding="utf-8") as f:
        d = json.load(f) if path.endswith(".json") else yaml.safe_load(f)
    msg = message(d)
    if joints is not None and msg.joint_names != joints:
        raise ValueError(f"joint_names {msg.joint_names}, want {joints}")
    name = "trajectory_msgs/msg/JointTrajectory"
    raw = TS.serialize_cdr(msg, name)
    back = TS.deserialize_cdr(raw, name)
    same = back.joint_names == msg.joint_names and all(
        (a.positions == b.positions).all() and (a.velocities == b.velocities).all()
        and (a.accelerations == b.accelerations).all()
        and a.time_from_start.sec == b.time_from_start.sec
        and a.time_from_start.nanosec == b.time_from_start.nanosec
        for a, b in zip(msg.points, back.points)
    )
    if not same or len(back.points) != len(msg.points):
        raise ValueError("the CDR round trip changed the message")
    return f"{path}: a ROS 2 Humble JointTrajectory of {len(msg.joint_names)} joints and {len(msg.points)} points ({len(raw)} bytes of CDR)"


def main(argv):
    joints = None
    files = []
    it = iter(argv)
    for a in it:
        if a == "--joints":
            joints = next(it).split(",")
        else:
            files.append(a)
    if not files:
        print(__doc__.strip().splitlines()[0])
        return 1
    bad = 0
    for f in files:
        try:
            print(check(f, joints))
        except (ValueError, KeyError, TypeError, OSError, yaml.YAMLError) as e:
            print(f"{f}: {e}")
            bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
