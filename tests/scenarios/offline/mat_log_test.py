#!/usr/bin/env python3
"""Offline mode on MAT v7.3 logs against offline mode on the same run's sensors.csv, bit for bit:
  1. the run's own run.mat (its layout, its sensors.yaml and skin inside);
  2. a robometry / YarpRobotLoggerDevice file written here with h5py from the run's sensors.csv, as
     the lab's logger lays its files out (data [elements x 1 x samples], a timestamps vector per
     channel, element names as cells of char, the robot's own F/T channel names, no units), read
     through a mapping file;
  3. a mapping that names a missing channel: an error naming the file and the channel.

  mat_log_test.py <icub_forcesim_run> <scratch folder>
"""
import csv
import filecmp
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

FT_NAMES = {"l_arm_ft": "l_arm_ft_sensor", "r_arm_ft": "r_arm_ft_sensor", "l_leg_ft": "l_leg_ft_sensor",
            "r_leg_ft": "r_leg_ft_sensor"}


def run(program, *args, check=True):
    return subprocess.run([program] + list(args), check=check, capture_output=True, text=True)


def write_char(group, name, text):
    d = group.create_dataset(name, data=np.array([[ord(c)] for c in text], dtype=np.uint16))
    d.attrs["MATLAB_class"] = np.bytes_("char")
    d.attrs["MATLAB_int_decode"] = np.int32(2)


def write_cell(file, group, name, texts):
    refs = []
    for t in texts:
        key = "#refs#/r%d" % len(file["#refs#"])
        write_char(file, key, t)
        refs.append(file[key].ref)
    d = group.create_dataset(name, data=np.array([refs], dtype=h5py.ref_dtype))  # h5py (1, n): MATLAB {n x 1}
    d.attrs["MATLAB_class"] = np.bytes_("cell")


def write_channel(file, root, path, names, time, values):
    g = root.create_group(path)
    g.attrs["MATLAB_class"] = np.bytes_("struct")
    d = g.create_dataset("data", data=values.reshape(len(time), 1, len(names)))  # MATLAB [n x 1 x T]
    d.attrs["MATLAB_class"] = np.bytes_("double")
    dims = g.create_dataset("dimensions", data=np.array([[len(names)], [1], [len(time)]], dtype=np.uint64))
    dims.attrs["MATLAB_class"] = np.bytes_("uint64")
    write_cell(file, g, "elements_names", names)
    write_char(g, "name", path.replace("/", "::"))
    t = g.create_dataset("timestamps", data=time.reshape(-1, 1))
    t.attrs["MATLAB_class"] = np.bytes_("double")


def write_robometry_log(sensors_csv, path):
    with open(sensors_csv) as f:
        rows = list(csv.reader(f))
    columns = [c.split(" ")[0] for c in rows[0]]
    values = np.array([[float(x) for x in r] for r in rows[1:]])
    col = {c: i for i, c in enumerate(columns)}
    time = values[:, 0]
    joints = [c[2:] for c in columns if c.startswith("q.")]
    with h5py.File(path, "w", userblock_size=512) as file:
        file.create_group("#refs#")
        root = file.create_group("robot_logger_device")
        root.attrs["MATLAB_class"] = np.bytes_("struct")
        write_cell(file, root, "description_list", joints)
        write_char(root, "yarp_robot_name", "iCubGenova09")
        write_channel(file, root, "joints_state/positions", joints, time,
                      values[:, [col["q." + j] for j in joints]])
        for ours, theirs in FT_NAMES.items():
            axes = [col["ft.%s.%s.%s" % (ours, q, a)] for q in ("force", "torque") for a in "xyz"]
            write_channel(file, root, "FTs/" + theirs, ["f_x", "f_y", "f_z", "mu_x", "mu_y", "mu_z"], time,
                          values[:, axes])
        write_channel(file, root, "gyros/head_imu_0", ["omega_x", "omega_y", "omega_z"], time,
                      values[:, [col["imu.angular_velocity." + a] for a in "xyz"]])
        write_channel(file, root, "accelerometers/head_imu_0", ["a_x", "a_y", "a_z"], time,
                      values[:, [col["imu.linear_acceleration." + a] for a in "xyz"]])
    with open(path, "r+b") as raw:
        raw.write(b"MATLAB 7.3 MAT-file, written by mat_log_test.py".ljust(116) + bytes(8) + b"\x00\x02IM")


def same_estimates(a, b, failures, what):
    for f in ("estimates.csv", "estimates_joint_wrenches.csv", "estimates_contact_forces.csv"):
        pa, pb = os.path.join(a, "offline", f), os.path.join(b, "offline", f)
        if not (os.path.exists(pa) and os.path.exists(pb) and filecmp.cmp(pa, pb, shallow=False)):
            failures.append("%s: %s differs" % (what, f))


def main(program, scratch):
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    out = lambda name: os.path.join(scratch, name)
    run(program, "run", "--duration", "2.5", "--set", "output.format=both", "--no-video", "--no-plots", "-q", "-o",
        out("run"))
    log = os.path.join(out("run"), "left_arm_push")
    failures = []

    # 1. run.mat against its sensors.csv (each with the run's sensors.yaml and skin.csv)
    run(program, "offline", os.path.join(log, "sensors.csv"), "--no-plots", "-o", out("from_csv"))
    run(program, "offline", os.path.join(log, "run.mat"), "--no-plots", "-o", out("from_run_mat"))
    for f in ("sensors.csv", "skin.csv", "sensors.yaml"):
        if not filecmp.cmp(os.path.join(log, f), os.path.join(out("from_run_mat"), "offline", f), shallow=False):
            failures.append("run.mat: the converted %s differs from the run's" % f)
    same_estimates(out("from_csv"), out("from_run_mat"), failures, "run.mat")

    # 2. the lab's layout through a mapping (no description: offline mode's defaults on both sides)
    write_robometry_log(os.path.join(log, "sensors.csv"), out("robot_logger_device_2026.mat"))
    mapping = out("mapping.yaml")
    with open(mapping, "w") as f:
        f.write("time: as_logged\njoints: joints_state/positions\nft:\n")
        for ours, theirs in FT_NAMES.items():
            f.write("  - {channel: FTs/%s, sensor: %s}\n" % (theirs, ours))
        f.write("gyro: gyros/head_imu_0\naccelerometer: accelerometers/head_imu_0\n")
    run(program, "offline", os.path.join(log, "sensors.csv"), "--no-sensors-yaml", "--no-plots", "-o", out("csv_bare"))
    run(program, "offline", out("robot_logger_device_2026.mat"), "--mat-mapping", mapping, "--skin",
        os.path.join(log, "skin.csv"), "--no-sensors-yaml", "--no-plots", "-o", out("from_robometry"))
    same_estimates(out("csv_bare"), out("from_robometry"), failures, "robometry layout")
    with open(os.path.join(out("from_csv"), "offline", "estimates.csv")) as f:
        rows = sum(1 for _ in f) - 1
    if rows != 2500:
        failures.append("estimates.csv has %d rows, expected 2500" % rows)

    # 3. a channel the file does not have
    with open(mapping) as f:
        text = f.read().replace("gyros/head_imu_0", "gyros/no_such_imu")
    bad = out("bad_mapping.yaml")
    with open(bad, "w") as f:
        f.write(text)
    r = run(program, "offline", out("robot_logger_device_2026.mat"), "--mat-mapping", bad, "-o", out("bad"),
            check=False)
    expected = "robot_logger_device_2026.mat: /robot_logger_device/gyros/no_such_imu: missing"
    if r.returncode == 0 or expected not in r.stderr:
        failures.append("a missing channel: status %d, message %r" % (r.returncode, r.stderr.strip()))

    for f in failures:
        print("FAILED:", f)
    print("offline mode on MAT logs: %d failures" % len(failures))
    if not failures:
        shutil.rmtree(scratch, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
