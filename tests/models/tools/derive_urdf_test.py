#!/usr/bin/env python3
"""models/tools/derive_urdf.py on a synthetic upstream URDF that a simulator cannot take: an
inertia that is not positive definite, one that breaks the triangle inequality, a massless link
on a hinge, a Gazebo block and an IMU tag beside an F/T sensor. Each repair is checked against
the rule's numbers computed here, a sound inertia is left alone, and the MJCF generator refuses the
upstream file and accepts the derived one.

usage: derive_urdf_test.py <derive_urdf.py> <forcesim_urdf_to_mjcf> <scratch dir>
"""
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np

INERTIA = "<inertia ixx='{}' iyy='{}' izz='{}' ixy='0' ixz='0' iyz='0'/>"
UPSTREAM = f"""<robot name='bad'>
  <link name='base'><inertial><mass value='2'/>{INERTIA.format(0.02, 0.02, 0.02)}</inertial></link>
  <link name='imu_frame'/>
  <joint name='imu_joint' type='fixed'><parent link='base'/><child link='imu_frame'/></joint>
  <link name='flat'><inertial><mass value='1'/>{INERTIA.format(0.01, -0.001, 0.01)}</inertial></link>
  <joint name='j1' type='revolute'><parent link='base'/><child link='flat'/><axis xyz='0 1 0'/>
    <limit lower='-1' upper='1' effort='10' velocity='1'/></joint>
  <link name='needle'><inertial><mass value='0.5'/>{INERTIA.format(0.001, 0.001, 0.01)}</inertial></link>
  <joint name='j2' type='revolute'><parent link='flat'/><child link='needle'/><axis xyz='1 0 0'/>
    <origin xyz='0 0 -0.2'/><limit lower='-1' upper='1' effort='10' velocity='1'/></joint>
  <link name='tip'/>
  <joint name='j3' type='continuous'><parent link='needle'/><child link='tip'/><axis xyz='0 0 1'/>
    <origin xyz='0 0 -0.1'/></joint>
  <link name='lower'><inertial><mass value='1'/>{INERTIA.format(0.01, 0.01, 0.01)}</inertial></link>
  <joint name='ft_joint' type='fixed'><parent link='base'/><child link='lower'/><origin xyz='0.1 0 0'/></joint>
  <sensor name='ft' type='force_torque'><parent joint='ft_joint'/><force_torque><frame>child</frame>
    <measure_direction>child_to_parent</measure_direction></force_torque></sensor>
  <sensor name='imu_acc' type='accelerometer'><parent link='imu_frame'/></sensor>
  <gazebo reference='ft_joint'><sensor name='ft' type='force_torque'/></gazebo>
</robot>
"""


def principal(link):
    i = link.find("inertial/inertia")
    v = {k: float(i.get(k)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
    m = np.array([[v["ixx"], v["ixy"], v["ixz"]], [v["ixy"], v["iyy"], v["iyz"]], [v["ixz"], v["iyz"], v["izz"]]])
    return np.sort(np.linalg.eigvalsh(m))


def generate(generator, scratch, urdf):
    options = os.path.join(scratch, "generate.yaml")
    with open(options, "w") as f:
        f.write(f"urdf: {os.path.basename(urdf)}\nmodel_name: bad\ntimestep: 0.001\n"
                "imu: {frame: imu_frame, name: imu}\njoint_damping: 0\n"
                "outputs:\n  - {file: bad.xml, base: fixed, base_position: [0, 0, 1]}\n")
    return subprocess.run([generator, options], capture_output=True, text=True)


def main():
    derive, generator, scratch = sys.argv[1:4]
    os.makedirs(scratch, exist_ok=True)
    upstream, derived = os.path.join(scratch, "upstream.urdf"), os.path.join(scratch, "derived.urdf")
    with open(upstream, "w") as f:
        f.write(UPSTREAM)
    refused = generate(generator, scratch, upstream)
    assert refused.returncode != 0, "the generator took an inertia that is not positive definite"
    assert "flat" in refused.stderr, refused.stderr
    run = subprocess.run([sys.executable, derive, upstream, derived, "--source", "synthetic", "--licence", "none"],
                         capture_output=True, text=True, check=True)
    reported = run.stdout.strip().splitlines()
    assert len(reported) == 3, reported  # flat, needle, tip
    text = open(derived).read()
    robot = ET.fromstring(text[text.index("<robot"):])
    links = {l.get("name"): l for l in robot.findall("link")}
    floor = 1 * 0.01**2 / 6
    flat = principal(links["flat"])
    assert abs(flat[0] - floor) < 1e-15 and abs(flat[1] - 0.01) < 1e-12 and abs(flat[2] - 0.01) < 1e-12, flat
    needle = principal(links["needle"])  # 0.001 + 0.001 < 0.01: the largest lowered to 0.99 x 0.002
    assert abs(needle[2] - 0.99 * 0.002) < 1e-12 and needle[0] + needle[1] > needle[2], needle
    assert float(links["tip"].find("inertial/mass").get("value")) == 0.001
    assert abs(principal(links["tip"])[0] - 0.001 * 0.01**2 / 6) < 1e-18
    assert principal(links["base"]).tolist() == [0.02, 0.02, 0.02], "a sound inertia was touched"
    assert robot.find("gazebo") is None and [s.get("type") for s in robot.findall("sensor")] == ["force_torque"]
    for r in reported:
        assert r.split(": ", 1)[1] in text, f"header misses {r}"
    accepted = generate(generator, scratch, derived)
    assert accepted.returncode == 0, accepted.stderr
    print("derive_urdf: 3 repairs, the generator refuses the upstream file and takes the derived one")


if __name__ == "__main__":
    main()
