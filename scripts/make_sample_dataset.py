#!/usr/bin/env python3
"""Writes the shipped sample dataset: demonstration-like grasps on a support bracket.

Six grasps were placed by hand on an L-shaped support bracket (about 13 x 10 x 13 cm, object frame at the inner
corner of the L). Each was "taught" several times, as an operator with the handler tool would: 1.5 mm and 2 degrees
of noise per demonstration. Deterministic (seeded); the output is committed, this script is its provenance.
"""
import math
import random
import sys

# (name, position [m], ZYX yaw-pitch-roll [deg] of the TCP, grasp width [m], demonstrations)
GRASPS = [
    ("top edge of the upright, from above", (0.0, 0.05, 0.13), (0, 180, 0), 0.012, 4),
    ("top edge of the upright, mirrored", (0.0, 0.05, 0.13), (180, 180, 0), 0.012, 3),
    ("free edge of the base, from above", (0.12, 0.05, 0.012), (90, 180, 0), 0.012, 4),
    ("middle of the base, from the side", (0.07, -0.01, 0.006), (0, 90, 90), 0.012, 3),
    ("corner of the L, 45 degrees", (0.02, 0.02, 0.11), (45, 135, 0), 0.03, 3),
    ("upright, from the outside", (-0.01, 0.08, 0.07), (0, 90, 0), 0.012, 3),
]


def quaternion_zyx(yaw, pitch, roll):
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def write(path, seed, grasps):
    rng = random.Random(seed)
    lines = []
    index = 0
    for name, position, angles, width, demonstrations in grasps:
        for _ in range(demonstrations):
            p = [c + rng.gauss(0, 0.0015) for c in position]
            yaw, pitch, roll = (math.radians(a + rng.gauss(0, 2.0)) for a in angles)
            x, y, z, w = quaternion_zyx(yaw, pitch, roll)
            pre, release = round(width * 2, 4), round(width * 2, 4)
            lines += [
                f"candidate_{index}:",
                "  method: {type: 2}",
                f"  gripper: {{type: 1, parameters: [100, 0.05, {pre}, {width}, {release}, 3], DOFs: [{width}]}}",
                '  parent_frame_id: ""',
                f"  position: {{x: {p[0]:.6g}, y: {p[1]:.6g}, z: {p[2]:.6g}}}",
                f"  orientation: {{x: {x:.6g}, y: {y:.6g}, z: {z:.6g}, w: {w:.6g}}}",
                f"  demonstration: {{grasp: \"{name}\"}}",
            ]
            index += 1
    with open(path, "w") as out:
        out.write("# Sample dataset made by scripts/make_sample_dataset.py (demonstration-like, see its docstring).\n")
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    folder = sys.argv[1] if len(sys.argv) > 1 else "examples/postprocess/support_bracket"
    write(f"{folder}/file_0.yaml", 7, GRASPS)
    write(f"{folder}/file_1.yaml", 8, GRASPS[:4])
