#!/usr/bin/env python3
"""Derives a project URDF from an upstream robot description (icub-models, ergocub-software).

The rules, the same for every robot (the generator, not this script, repairs what the
simulation needs; see models/README.md, "A new robot"):
  - keep every link, joint, inertial, geometry element and <sensor type="force_torque">;
  - drop the <gazebo> blocks (Gazebo plugins and a second copy of each sensor) and the other
    <sensor> tags (accelerometers, gyroscopes, IMUs of the boards: the simulator places its
    IMU through the generator options, the estimator reads one IMU frame);
  - keep mesh references as they are: the meshes are not redistributed, and the generator
    stands a box of the link's inertia in for each (mesh_geometry: inertia_box);
  - put a header naming the source, its commit and licence, and these rules.

Usage: derive_urdf.py UPSTREAM.urdf OUT.urdf --source "repo path@commit" --licence "..."
"""
import argparse
import xml.etree.ElementTree as ET


def derive(upstream, source, licence):
    tree = ET.parse(upstream)
    robot = tree.getroot()
    dropped = {"gazebo": 0, "sensor": 0}
    for element in list(robot):
        if element.tag == "gazebo" or (element.tag == "sensor" and element.get("type") != "force_torque"):
            robot.remove(element)
            dropped[element.tag] += 1
    ET.indent(tree, space="  ")
    header = (
        f"\n  Derived by icub-forcesim (models/tools/derive_urdf.py) from {source}.\n"
        f"  Licence: {licence}.\n"
        f"  Changes: {dropped['gazebo']} <gazebo> blocks and {dropped['sensor']} non-F/T <sensor> tags removed;\n"
        "  nothing else. Meshes are referenced, not included.\n"
    )
    return header, ET.tostring(robot, encoding="unicode")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("upstream")
    parser.add_argument("out")
    parser.add_argument("--source", required=True, help="repository, path and commit of the upstream file")
    parser.add_argument("--licence", required=True, help="the upstream licence, named")
    args = parser.parse_args()
    header, body = derive(args.upstream, args.source, args.licence)
    with open(args.out, "w", encoding="utf-8") as out:
        out.write('<?xml version="1.0"?>\n<!--' + header + "-->\n" + body + "\n")


if __name__ == "__main__":
    main()
