#!/usr/bin/env python3
"""Draws assets/testsets/tuning.json: a second tuning split beside validation.json
(48 cases, 16 kinds), none of them a training, validation or test object.

Each case takes a kind's reference sizes, scales them by s in [0.8, 1.25] with
+-10% per dimension, scales the mass by s^3, and puts the object in a pose the
kind allows (standing, lying, upside down, turned).  Deterministic: run it again
and the file is the same.  Usage: python3 make_tuning.py > tuning.json
"""
import json
import math
import random

# Reference sizes per kind (metres, kilograms), between those of the other sets.
KINDS = {
    "bottle": ({"radius": 0.036, "height": 0.23, "neck_radius": 0.015, "neck_height": 0.05,
                "shoulder_height": 0.05}, 0.45, ["standing", "lying"]),
    "can": ({"radius": 0.045, "height": 0.11}, 0.4, ["standing", "lying"]),
    "cylinder": ({"radius": 0.05, "height": 0.14}, 0.4, ["standing", "lying"]),
    "tube": ({"radius": 0.03, "height": 0.25}, 0.15, ["standing", "lying"]),
    "spray_can": ({"radius": 0.033, "height": 0.19, "cap_radius": 0.028, "cap_height": 0.045,
                   "nozzle": 0.012}, 0.33, ["standing", "lying"]),
    "box": ({"size_x": 0.08, "size_y": 0.13, "size_z": 0.17}, 0.35, ["standing", "lying"]),
    "mug": ({"radius": 0.046, "height": 0.11, "wall": 0.006, "bottom": 0.008, "handle_radius": 0.034,
             "handle_thickness": 0.008}, 0.3, ["upright", "upside_down"]),
    "cup": ({"radius": 0.05, "bottom_radius": 0.037, "height": 0.11, "wall": 0.004, "bottom": 0.006},
            0.12, ["upright", "upside_down"]),
    "bowl": ({"radius": 0.085, "height": 0.07, "wall": 0.006, "foot_radius": 0.04}, 0.25,
             ["upright", "upside_down"]),
    "saucepan": ({"radius": 0.085, "height": 0.095, "wall": 0.004, "bottom": 0.006, "handle_length": 0.16,
                  "handle_width": 0.024, "handle_thickness": 0.012, "handle_height": 0.08}, 0.65, ["upright"]),
    "kettle": ({"radius": 0.07, "top_radius": 0.052, "height": 0.16, "shoulder_height": 0.055,
                "handle_radius": 0.04, "handle_thickness": 0.009, "spout_radius": 0.01, "spout_length": 0.06},
               0.7, ["upright"]),
    "wedge": ({"length": 0.19, "width": 0.06, "height": 0.07, "low_height": 0.04}, 0.35, ["upright"]),
    "tin": ({"size_x": 0.13, "size_y": 0.085, "height": 0.08, "corner_radius": 0.02, "lip": 0.0035,
             "lip_height": 0.0055}, 0.5, ["upright"]),
    "half_pipe": ({"radius": 0.055, "length": 0.26, "wall": 0.004}, 0.2, ["upright"]),
    "funnel": ({"radius": 0.075, "height": 0.09, "stem_radius": 0.014, "stem_height": 0.06, "wall": 0.003},
               0.12, ["upright"]),
    "ball": ({"radius": 0.05}, 0.15, ["upright"]),
}
# Dimensions that stay put when the object is scaled (walls, lips: a real range already).
FIXED = {"wall", "bottom", "lip", "lip_height", "handle_thickness", "nozzle"}
CASES_PER_KIND = 3


def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]


def rotate(q, v):
    p = qmul(qmul(q, [0.0] + list(v)), [q[0], -q[1], -q[2], -q[3]])
    return p[1:]


def axis_angle(axis, angle):
    s = math.sin(angle / 2)
    return [math.cos(angle / 2)] + [s * a for a in axis]


def height_of(kind, p):
    return p.get("height", p.get("size_z", 2 * p.get("radius", 0.05)))


def pose_for(kind, p, pose, yaw):
    """Pose before settling: the object's base frame (z up, base at z = 0)."""
    q_yaw = axis_angle([0, 0, 1], yaw)
    h = height_of(kind, p)
    if pose == "lying":
        q = qmul(q_yaw, axis_angle([1, 0, 0], math.pi / 2))
        new_half = p["size_y"] / 2 if kind == "box" else p["radius"]
        centre = rotate(q, [0, 0, h / 2])
        return [round(-centre[0], 4), round(-centre[1], 4), round(new_half + 0.002, 4)], q
    if pose == "upside_down":
        q = qmul(q_yaw, axis_angle([1, 0, 0], math.pi))
        return [0.0, 0.0, round(h + 0.002, 4)], q
    return [0.0, 0.0, 0.0], q_yaw


def main():
    rng = random.Random(300)
    cases = []
    for kind, (ref, mass, poses) in KINDS.items():
        for k in range(CASES_PER_KIND):
            s = rng.uniform(0.8, 1.25)
            params = {n: round(v if n in FIXED else v * s * rng.uniform(0.9, 1.1), 4) for n, v in ref.items()}
            if kind == "kettle":  # the handle arches over the top
                params["handle_radius"] = round(min(params["handle_radius"],
                                                    params["top_radius"] - params["handle_thickness"] - 0.006), 4)
            pose = poses[k % len(poses)] if len(poses) > 1 else poses[0]
            yaw = rng.uniform(-math.pi, math.pi)
            p, q = pose_for(kind, params, pose, yaw)
            name = f"tune_{kind}{k + 1}"
            cases.append({"name": f"{name}_{pose}",
                          "object": {"procedural": kind, "params": params,
                                     "mass": round(mass * s ** 3, 3), "name": name},
                          "pose": {"p": p, "q": [round(x, 7) for x in q]},
                          "thick": False, "note": pose})
    out = {"format": "gengrasp-testset", "version": 1, "name": "tuning",
           "description": "A second tuning split (parameters are chosen on it and on validation, "
                          "never on a test set), drawn by make_tuning.py; none is a training, validation "
                          "or test object; the study's fixed viewpoint.",
           "camera": {"look_from": [0.65, -0.2, 0.5], "look_at": [0, 0, 0.08]},
           "seed": 300, "cases": cases}
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
