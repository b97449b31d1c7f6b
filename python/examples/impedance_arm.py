#!/usr/bin/env python3
"""A joint impedance law in Python on the left arm: tau = K (q0 - q) - D dq + tau_g, with tau_g from
the scenario's gravity compensator (thesis eq. 6.5), while a push on the hand deflects the arm.
Over the push's settled second it compares K with the stiffness the estimator sees:
(tau_hat - tau_g) / (q0 - q), tau_hat the virtual joint torques (thesis Figs. 5.7, 5.8), once with
an ideal torque source at the joints and once through the robot's motors, whose static friction
(0.4-0.9 N m per motor after its gears, measured on iCubGenova01) holds part of the push or lets it
slip.

    PYTHONPATH=build/python python3 python/examples/impedance_arm.py
"""
import os

import numpy as np

import icub_forcesim as ifs

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
ARM = ["l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw", "l_elbow"]
K, D = 20.0, 2.0  # [N m/rad], [N m s/rad]


def measure(actuation):
    scenario = ifs.load_scenario(os.path.join(ROOT, "scenarios", "default.yaml"), {
        "duration": 4.0, "trajectory": [], "actuation": actuation,
        "pushes[0].start": 1.0, "pushes[0].duration": 3.0, "pushes[0].force": [0.0, 8.0, -8.0],
        "gravity_compensation": {"period": 0.01, "kinematics": "fixed_base"}})
    session = ifs.Session(scenario)
    joints = [session.joint_names.index(name) for name in ARM]
    session.step()
    q0 = session.sensors()["joint_positions"][joints].copy()
    previous = q0.copy()
    deflection, external = [], []
    while not session.finished:
        q = session.sensors()["joint_positions"][joints]
        dq = (q - previous) / session.timestep
        previous = q
        tau_g = session.controls()["gravity_torques"][joints]
        session.set_joint_torques(dict(zip(ARM, K * (q0 - q) - D * dq + tau_g)))
        session.step()
        if session.time > 3.0:  # the push's settled last second
            tau_hat = session.estimates()["joint_torques"][joints]
            deflection.append(q0 - q)
            external.append(tau_hat - tau_g)
    deflection, external = np.array(deflection), np.array(external)
    stiffness = np.mean(external, axis=0) / np.mean(deflection, axis=0)
    print(f"actuation: {actuation}")
    for k, name in enumerate(ARM):
        print(f"{name:17s} deflection {np.degrees(np.mean(deflection[:, k])):6.2f} deg, "
              f"stiffness seen {stiffness[k]:6.1f} N m/rad (K = {K})")
    return stiffness


if __name__ == "__main__":
    measure("ideal_joint_torque")
    measure("motors")
