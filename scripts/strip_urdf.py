#!/usr/bin/env python3
"""Strip a URDF down to kinematics and inertials (no <visual>, <collision>,
<gazebo>, <transmission>, meshes or materials), with a licence header.

    python3 scripts/strip_urdf.py SRC.urdf DST.urdf "header text"

Used once to make data/robots/*.urdf from the example-robot-data package
(pip install example-robot-data); see data/robots/LICENSES.md.
"""
import sys
import xml.etree.ElementTree as ET
from atomic import write_text  # scripts/atomic.py

KEEP_ROBOT = {"link", "joint"}
KEEP_LINK = {"inertial"}

def main():
    src, dst, header = sys.argv[1], sys.argv[2], sys.argv[3]
    root = ET.parse(src).getroot()
    for child in list(root):
        if child.tag not in KEEP_ROBOT:
            root.remove(child)
        elif child.tag == "link":
            for sub in list(child):
                if sub.tag not in KEEP_LINK:
                    child.remove(sub)
        elif child.tag == "joint":
            for sub in list(child):
                if sub.tag in ("safety_controller", "calibration"):
                    child.remove(sub)
    ET.indent(root, space="  ")
    body = ET.tostring(root, encoding="unicode")
    write_text(dst, '<?xml version="1.0"?>\n<!--\n' + header.strip() + "\n-->\n" + body + "\n")

if __name__ == "__main__":
    main()
