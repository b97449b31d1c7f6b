#!/usr/bin/env python3
"""Derives a project URDF from an upstream robot description (icub-models, ergocub-software).

The rules, the same for every robot (see models/README.md, "A new robot"):
  - keep every link, joint, inertial, geometry element and <sensor type="force_torque">;
  - drop the <gazebo> blocks (Gazebo plugins and a second copy of each sensor) and the other
    <sensor> tags (accelerometers, gyroscopes, IMUs of the boards: the simulator places its
    IMU through the generator options, the estimator reads one IMU frame);
  - keep mesh references as they are: the meshes are not redistributed, and the generator
    stands a box of the link's inertia in for each (mesh_geometry: inertia_box);
  - repair what a simulator cannot take, in the URDF itself so that the estimator's model and
    the simulated one stay one (each repair listed in the header):
      * an inertia that is not positive definite or breaks the triangle inequality: its principal
        moments raised to at least m (1 cm)^2 / 6 (a uniform 1 cm cube) and the largest lowered
        to 0.99 of the sum of the other two, on the same principal axes;
      * a link on a movable joint with no mass on it or on its fixed-joint children: 1 g and
        the inertia of a uniform 1 cm cube at its origin;
  - put a header naming the source, its commit and licence, and these rules.

Usage: derive_urdf.py UPSTREAM.urdf OUT.urdf --source "repo path@commit" --licence "..."
"""
import argparse
import xml.etree.ElementTree as ET

import numpy as np

CUBE_EDGE = 0.01  # [m]
LEAF_MASS = 0.001  # [kg]
INERTIA_KEYS = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")


def inertia_matrix(inertia):
    v = {k: float(inertia.get(k, "0")) for k in INERTIA_KEYS}
    return np.array([[v["ixx"], v["ixy"], v["ixz"]], [v["ixy"], v["iyy"], v["iyz"]], [v["ixz"], v["iyz"], v["izz"]]])


def set_inertia(inertia, matrix):
    for key, (r, c) in zip(INERTIA_KEYS, ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))):
        inertia.set(key, repr(float(matrix[r, c])))


def repaired_moments(moments, mass):
    """Principal moments a simulator accepts: each >= a 1 cm cube's, the largest < the others' sum."""
    floor = mass * CUBE_EDGE**2 / 6
    m = np.maximum(moments, floor)
    k = int(np.argmax(m))
    others = m.sum() - m[k]
    if m[k] >= others:
        m[k] = 0.99 * others
    return m


def repair_inertia(link, repairs):
    inertial = link.find("inertial")
    mass_el = inertial.find("mass") if inertial is not None else None
    inertia = inertial.find("inertia") if inertial is not None else None
    mass = float(mass_el.get("value")) if mass_el is not None else 0.0
    if mass <= 0 or inertia is None:
        return
    moments, axes = np.linalg.eigh(inertia_matrix(inertia))
    a, b, c = sorted(moments)
    if a > 0 and a + b > c:
        return
    fixed = repaired_moments(moments, mass)
    set_inertia(inertia, axes @ np.diag(fixed) @ axes.T)
    repairs.append(
        f"link '{link.get('name')}': principal inertia {np.round(moments, 12).tolist()} -> "
        f"{np.round(fixed, 12).tolist()} kg m^2 (not positive definite or breaking the triangle inequality)"
    )


def rigid_mass(robot, link_name):
    """Mass of a link and of the links hanging from it on fixed joints."""
    links = {l.get("name"): l for l in robot.findall("link")}
    total, stack = 0.0, [link_name]
    while stack:
        name = stack.pop()
        mass = links[name].find("inertial/mass")
        total += float(mass.get("value")) if mass is not None else 0.0
        stack += [j.find("child").get("link") for j in robot.findall("joint")
                  if j.find("parent").get("link") == name and j.get("type") == "fixed"]
    return total


def repair_massless_moving_links(robot, repairs):
    links = {l.get("name"): l for l in robot.findall("link")}
    for joint in robot.findall("joint"):
        if joint.get("type") not in ("revolute", "continuous", "prismatic"):
            continue
        child = joint.find("child").get("link")
        if rigid_mass(robot, child) > 0:
            continue
        link = links[child]
        for old in link.findall("inertial"):
            link.remove(old)
        inertial = ET.SubElement(link, "inertial")
        ET.SubElement(inertial, "origin", xyz="0 0 0", rpy="0 0 0")
        ET.SubElement(inertial, "mass", value=repr(LEAF_MASS))
        moment = repr(LEAF_MASS * CUBE_EDGE**2 / 6)
        ET.SubElement(inertial, "inertia", ixx=moment, ixy="0", ixz="0", iyy=moment, iyz="0", izz=moment)
        repairs.append(f"link '{child}': massless on movable joint '{joint.get('name')}' -> 1 g, a 1 cm cube")


def derive(upstream, source, licence):
    tree = ET.parse(upstream)
    robot = tree.getroot()
    dropped = {"gazebo": 0, "sensor": 0}
    for element in list(robot):
        if element.tag == "gazebo" or (element.tag == "sensor" and element.get("type") != "force_torque"):
            robot.remove(element)
            dropped[element.tag] += 1
    repairs = []
    for link in robot.findall("link"):
        repair_inertia(link, repairs)
    repair_massless_moving_links(robot, repairs)
    ET.indent(tree, space="  ")
    header = (
        f"\n  Derived by icub-forcesim (models/tools/derive_urdf.py) from {source}.\n"
        f"  Licence: {licence}.\n"
        f"  Changes: {dropped['gazebo']} <gazebo> blocks and {dropped['sensor']} non-F/T <sensor> tags removed;\n"
        + ("".join(f"  repaired {r}\n" for r in repairs) if repairs else "  no mass property needed a repair;\n")
        + "  nothing else. Meshes are referenced, not included.\n"
    )
    return header, ET.tostring(robot, encoding="unicode"), repairs


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("upstream")
    parser.add_argument("out")
    parser.add_argument("--source", required=True, help="repository, path and commit of the upstream file")
    parser.add_argument("--licence", required=True, help="the upstream licence, named")
    args = parser.parse_args()
    header, body, repairs = derive(args.upstream, args.source, args.licence)
    with open(args.out, "w", encoding="utf-8") as out:
        out.write('<?xml version="1.0"?>\n<!--' + header + "-->\n" + body + "\n")
    for r in repairs:
        print(f"repaired {args.out}: {r}")


if __name__ == "__main__":
    main()
