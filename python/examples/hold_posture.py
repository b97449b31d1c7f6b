#!/usr/bin/env python3
"""A joint PD in Python holding the left arm's posture under gravity while the scenario's own laws
drive every other joint, and a push on the hand that the estimator sees.

    PYTHONPATH=build/python python3 python/examples/hold_posture.py

It prints, per second, the largest deviation of the held joints from their start and the
estimated against the true external force on the hand.
"""
import os

import numpy as np

import icub_forcesim as ifs

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
ARM = ["l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw", "l_elbow"]
KP, KD = 60.0, 2.0  # [N m/rad], [N m s/rad]: the default joint PD's gains


def main():
    # the default scenario without its references for the arm, pushed on the hand from t = 1 s
    scenario = ifs.load_scenario(os.path.join(ROOT, "scenarios", "default.yaml"),
                                 {"duration": 3.0, "trajectory": [], "pushes[0].start": 1.0})
    session = ifs.Session(scenario)
    joints = [session.joint_names.index(name) for name in ARM]
    session.step()
    hold = session.sensors()["joint_positions"][joints].copy()
    previous = hold.copy()
    worst = 0.0
    while not session.finished:
        q = session.sensors()["joint_positions"][joints]
        dq = (q - previous) / session.timestep  # from the encoders, as a board would
        previous = q
        tau = KP * (hold - q) - KD * dq
        session.set_joint_torques(dict(zip(ARM, tau)))
        session.step()
        worst = max(worst, np.max(np.abs(session.truth()["q"][joints] - hold)))
        if session.tick % 1000 == 0:
            true_force, estimated = report(session, worst)
    return worst, true_force, estimated


def report(session, worst):
    t, e = session.truth(), session.estimates()
    true_force = t["external"]["force"][0] if len(t["external"]) else np.zeros(3)
    estimated = e["external_wrench"][session.subgraph_of_link("l_hand"), :3]  # the left arm's sub-graph
    print(f"t = {session.time:.1f} s: held joints within {np.degrees(worst):.2f} deg; "
          f"|f| on the hand true {np.linalg.norm(true_force):.2f} N, estimated {np.linalg.norm(estimated):.2f} N")
    return true_force, estimated


if __name__ == "__main__":
    main()
