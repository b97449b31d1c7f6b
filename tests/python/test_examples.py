"""The shipped Python examples run and show what they claim (python/examples/)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ["FORCESIM_SOURCE_DIR"], "python", "examples"))

import hold_posture  # noqa: E402
import impedance_arm  # noqa: E402


def test_the_python_pd_holds_the_arm_and_the_push_is_estimated():
    worst, true_force, estimated = hold_posture.main()
    assert worst < np.radians(2.0)  # 1.28 deg when written
    assert np.linalg.norm(true_force) > 7.0
    # the left arm's sub-graph estimate is the hand's push (ideal sensors, differentiated encoders)
    assert np.linalg.norm(estimated) > 0.97 * np.linalg.norm(true_force)
    assert np.linalg.norm(estimated) < 1.03 * np.linalg.norm(true_force)


def test_the_python_impedance_law_gives_its_stiffness_with_an_ideal_torque_source():
    stiffness = impedance_arm.measure("ideal_joint_torque")
    np.testing.assert_allclose(stiffness, impedance_arm.K, rtol=0.03)  # 19.7-20.2 when written
    # through the motors their static friction and the torque loop show: the stiffness seen is off
    # K by 18 % to 120 % (16-44 N m/rad with iCubGenova01's measured friction)
    seen = impedance_arm.measure("motors")
    assert np.all(seen > 0.7 * impedance_arm.K) and np.all(seen < 2.5 * impedance_arm.K)
    assert np.min(np.abs(seen / impedance_arm.K - 1)) > 0.1
