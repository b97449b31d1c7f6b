#!/usr/bin/env python3
"""run.mat read with h5py the way ami-iit/robot-log-visualizer reads a YarpRobotLoggerDevice log
(its signal provider: the root struct robot_logger_device, description_list and yarp_robot_name
under it, every group holding "data" a signal with its "timestamps" and "elements_names", data
squeezed to samples x elements), and compared with the same run's sensors.csv.

  run_mat_h5py_test.py <icub_forcesim_run> <scratch folder>
"""
import csv
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np


def text(dataset):  # a MATLAB char array: uint16 (n, 1)
    return "".join(chr(c[0]) for c in dataset)


def texts(file, cell):  # a MATLAB cell of char, as the visualizer decodes it: references in row 0
    return [text(file[ref]) for ref in cell[0]]


def signals(group, path=""):
    for name, item in group.items():
        if isinstance(item, h5py.Group):
            if "data" in item:
                yield path + name, item
            else:
                yield from signals(item, path + name + "/")


def main(program, scratch):
    shutil.rmtree(scratch, ignore_errors=True)
    subprocess.run([program, "run", "--duration", "1.5", "--set", "output.format=both", "--no-video", "--no-plots",
                    "-q", "-o", scratch], check=True, stdout=subprocess.DEVNULL)
    run = os.path.join(scratch, "left_arm_push")
    with open(os.path.join(run, "run.mat"), "rb") as raw:
        header = raw.read(128)
    assert header.startswith(b"MATLAB 7.3 MAT-file"), header[:40]
    assert header[126:128] == b"IM" and header[124:126] == b"\x00\x02", header[116:]

    with open(os.path.join(run, "sensors.csv")) as f:
        rows = list(csv.reader(f))
    columns = [c.split(" ")[0] for c in rows[0]]
    values = np.array([[float(x) for x in r] for r in rows[1:]])
    joints = [c[2:] for c in columns if c.startswith("q.")]

    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    with h5py.File(os.path.join(run, "run.mat"), "r") as file:
        root = file.get("robot_logger_device")
        check(root is not None and root.attrs["MATLAB_class"] == b"struct", "root struct robot_logger_device")
        check(texts(file, root["description_list"]) == joints, "description_list: the joints")
        check(text(root["yarp_robot_name"]) == "icub", "yarp_robot_name")
        count = 0
        first_times = []
        for path, g in signals(root):
            data = np.atleast_1d(np.squeeze(np.array(g["data"])))
            stamps = np.atleast_1d(np.squeeze(np.array(g["timestamps"])))
            names = texts(file, g["elements_names"])
            check(g["data"].attrs["MATLAB_class"] == b"double", path + ": MATLAB_class double")
            check(data.shape[0] == stamps.shape[0] or data.size == 0, path + ": a sample per timestamp")
            check(data.ndim == (2 if len(names) > 1 else 1) or data.size == 0, path + ": samples x elements")
            if stamps.size:
                first_times.append(stamps[0])
            count += 1
        check(count > 100, "signals found: %d" % count)
        check(min(first_times) == values[0, 0], "the initial time is the run's first row")
        positions = np.squeeze(np.array(root["joints_state/positions/data"]))
        elements = texts(file, root["joints_state/positions/elements_names"])
        check(elements == joints, "joints_state/positions names the joints")
        for k, joint in enumerate(elements):
            check(np.array_equal(positions[:, k], values[:, columns.index("q." + joint)]), "q of " + joint)
        ft = np.squeeze(np.array(root["FTs/r_arm_ft/data"]))
        for k, axis in enumerate(["force.x", "force.y", "force.z", "torque.x", "torque.y", "torque.z"]):
            check(np.array_equal(ft[:, k], values[:, columns.index("ft.r_arm_ft." + axis)]), "r_arm_ft " + axis)
        stamps = np.squeeze(np.array(root["FTs/r_arm_ft/timestamps"]))
        check(np.array_equal(stamps, values[:, 0]), "timestamps")
    shutil.rmtree(scratch, ignore_errors=True)
    for f in failures:
        print("FAILED:", f)
    print("%d signals read as robot-log-visualizer does; %d failures" % (count, len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
