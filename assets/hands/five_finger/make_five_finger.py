#!/usr/bin/env python3
"""Writes five_finger.urdf, gengrasp's own five-finger hand (dimensions: README.md).

Run from anywhere: python3 make_five_finger.py  (writes next to this script).
Pure Python, no dependencies; the numbers below are the design.
"""
import math
import os

# --- Design (metres, kilograms, radians) ---------------------------------------------------
PALM_SIZE = (0.045, 0.126, 0.140)  # thickness (x), width (y), length wrist->knuckles (z)
PALM_MASS = 0.60

# Phalanges joint to joint (the distal one to the centre of its round tip), and radii.
PHALANGES = [  # link name, joint before it (anatomical), length, radius, mass
    ("proximal", "mcp", 0.060, 0.0125, 0.080),
    ("middle", "pip", 0.038, 0.0120, 0.045),
    ("distal", "dip", 0.030, 0.0115, 0.030),
]
KNUCKLE_MASS = 0.020  # abduction stage; no geometry of its own (the proximal capsule covers it)

# Finger bases on the palm: (name, xyz, rpy). Fingers fan out slightly (roll about palm x).
FINGERS = [
    ("index", (0.0, 0.0435, 0.147), (-0.05, 0.0, 0.0)),
    ("middle", (0.0, 0.0145, 0.150), (0.0, 0.0, 0.0)),
    ("ring", (0.0, -0.0145, 0.147), (0.03, 0.0, 0.0)),
    ("little", (0.0, -0.0435, 0.140), (0.08, 0.0, 0.0)),
]
# The thumb: same module, mounted on the palm's front edge near the wrist, pointing up, out
# of the palm and to the thumb side; its flexion curls it across the palm towards the fingers.
THUMB_XYZ = (0.0225, 0.055, 0.040)
THUMB_Z = (0.30, 0.70, 0.65)  # thumb direction at zero (palm frame)
THUMB_CURL = (1.0, -1.0, 0.0)  # rough flexion direction, made orthogonal to THUMB_Z

FINGER_LIMITS = {  # joint: (lower, upper, effort N m, velocity rad/s)
    "abduction": (-0.26, 0.26, 1.0, 3.0),  # spread, about the palm normal
    "mcp": (-0.17, 1.57, 2.0, 3.0),  # proximal flexion
    "pip": (0.0, 1.57, 1.0, 3.0),  # middle flexion (actuated)
    "dip": (0.0, 1.57, 1.0, 3.0),  # distal flexion, coupled 1:1 to pip (mimic)
}
THUMB_LIMITS = dict(FINGER_LIMITS, abduction=(-0.35, 0.70, 1.5, 3.0))


# --- Small vector helpers --------------------------------------------------------------------
def normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def rpy_from_columns(x, y, z):
    """URDF rpy (R = Rz(yaw) Ry(pitch) Rx(roll)) of the rotation with columns x, y, z."""
    r = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
    pitch = math.asin(max(-1.0, min(1.0, -r[2][0])))
    roll = math.atan2(r[2][1], r[2][2])
    yaw = math.atan2(r[1][0], r[0][0])
    return (roll, pitch, yaw)


def fmt(v):
    return " ".join("%.6g" % c for c in v)


# --- Inertias --------------------------------------------------------------------------------
def box_inertia(m, s):
    x, y, z = s
    return (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)


def capsule_inertia(m, r, length):
    """Solid cylinder of the capsule's overall length about its centre (close enough)."""
    h = length + 2 * r
    i = m * (3 * r * r + h * h) / 12
    return (i, i, m * r * r / 2)


def sphere_inertia(m, r):
    i = 0.4 * m * r * r
    return (i, i, i)


# --- URDF text -------------------------------------------------------------------------------
def inertial(m, com, diag):
    return (
        "    <inertial>\n"
        '      <origin xyz="%s" rpy="0 0 0"/>\n'
        '      <mass value="%.6g"/>\n'
        '      <inertia ixx="%.6g" ixy="0" ixz="0" iyy="%.6g" iyz="0" izz="%.6g"/>\n'
        "    </inertial>\n" % (fmt(com), m, diag[0], diag[1], diag[2])
    )


def geometry_block(kind, xyz, geometry, material=None):
    mat = '      <material name="%s"/>\n' % material if material else ""
    return (
        "    <%s>\n"
        '      <origin xyz="%s" rpy="0 0 0"/>\n'
        "      <geometry>%s</geometry>\n%s"
        "    </%s>\n" % (kind, fmt(xyz), geometry, mat if kind == "visual" else "", kind)
    )


def capsule(length, radius, base_sphere, material):
    """Cylinder from z = 0 to z = length, a sphere at the far end (and one at the base)."""
    out = ""
    parts = [((0, 0, length / 2), '<cylinder radius="%.6g" length="%.6g"/>' % (radius, length)),
             ((0, 0, length), '<sphere radius="%.6g"/>' % radius)]
    if base_sphere:
        parts.append(((0, 0, 0), '<sphere radius="%.6g"/>' % radius))
    for kind in ("visual", "collision"):
        for xyz, g in parts:
            out += geometry_block(kind, xyz, g, material)
    return out


def joint(name, parent, child, xyz, rpy, limits, mimic=None):
    lower, upper, effort, velocity = limits
    mimic_xml = '    <mimic joint="%s" multiplier="1" offset="0"/>\n' % mimic if mimic else ""
    return (
        '  <joint name="%s" type="revolute">\n'
        '    <parent link="%s"/>\n    <child link="%s"/>\n'
        '    <origin xyz="%s" rpy="%s"/>\n'
        '    <axis xyz="%s"/>\n'
        '    <limit lower="%.6g" upper="%.6g" effort="%.6g" velocity="%.6g"/>\n%s'
        "  </joint>\n" % (name, parent, child, fmt(xyz), fmt(rpy),
                          "1 0 0" if name.endswith("abduction") else "0 1 0",
                          lower, upper, effort, velocity, mimic_xml)
    )


def finger(name, xyz, rpy, limits):
    out = '  <link name="%s_base">\n%s  </link>\n' % (
        name, inertial(KNUCKLE_MASS, (0, 0, 0), sphere_inertia(KNUCKLE_MASS, 0.012)))
    out += joint(name + "_abduction", "palm", name + "_base", xyz, rpy, limits["abduction"])
    parent, offset = name + "_base", 0.0
    for i, (pname, jname, length, radius, mass) in enumerate(PHALANGES):
        link = "%s_%s" % (name, pname)
        material = "fingertip" if pname == "distal" else "phalanx"
        out += '  <link name="%s">\n%s%s  </link>\n' % (
            link, inertial(mass, (0, 0, length / 2), capsule_inertia(mass, radius, length)),
            capsule(length, radius, i == 0, material))
        mimic = name + "_pip" if jname == "dip" else None
        out += joint("%s_%s" % (name, jname), parent, link, (0, 0, offset), (0, 0, 0),
                     limits[jname], mimic)
        parent, offset = link, length
    return out


def main():
    z_t = normalize(THUMB_Z)
    curl = THUMB_CURL
    x_t = normalize(tuple(c - dot(curl, z_t) * z for c, z in zip(curl, z_t)))
    y_t = cross(z_t, x_t)
    thumb_rpy = rpy_from_columns(x_t, y_t, z_t)

    px, py, pz = PALM_SIZE
    text = '<?xml version="1.0"?>\n'
    text += "<!-- gengrasp five_finger hand: generated by make_five_finger.py; see README.md -->\n"
    text += '<robot name="five_finger">\n'
    text += '  <material name="palm"><color rgba="0.25 0.27 0.30 1"/></material>\n'
    text += '  <material name="phalanx"><color rgba="0.78 0.80 0.82 1"/></material>\n'
    text += '  <material name="fingertip"><color rgba="0.55 0.58 0.62 1"/></material>\n'
    text += '  <link name="palm">\n%s%s%s  </link>\n' % (
        inertial(PALM_MASS, (0, 0, pz / 2), box_inertia(PALM_MASS, PALM_SIZE)),
        geometry_block("visual", (0, 0, pz / 2), '<box size="%s"/>' % fmt(PALM_SIZE), "palm"),
        geometry_block("collision", (0, 0, pz / 2), '<box size="%s"/>' % fmt(PALM_SIZE)))
    text += finger("thumb", THUMB_XYZ, thumb_rpy, THUMB_LIMITS)
    for name, xyz, rpy in FINGERS:
        text += finger(name, xyz, rpy, FINGER_LIMITS)
    text += "</robot>\n"
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "five_finger.urdf")
    with open(path, "w") as f:
        f.write(text)
    print("wrote", path)


if __name__ == "__main__":
    main()
