"""icub_forcesim.Estimator on the arrays of a run's sensors.csv equals offline mode on that file,
bit for bit; bad arrays raise ValueError naming what is wrong."""
import os
import subprocess

import numpy as np
import pytest

import icub_forcesim as ifs

SOURCE = os.environ["FORCESIM_SOURCE_DIR"]
PROGRAM = os.path.join(os.environ["FORCESIM_BINARY_DIR"], "scenarios", "icub_forcesim_run")
AXES = ["force.x", "force.y", "force.z", "torque.x", "torque.y", "torque.z"]


@pytest.fixture(scope="module")
def run_and_offline(tmp_path_factory):
    """The default scenario (its push moved into 0.8 s) and offline mode on its sensors.csv."""
    out = tmp_path_factory.mktemp("run")
    subprocess.run([PROGRAM, "run", "--set", "duration=0.8", "--set", "pushes[0].start=0.4", "--no-video",
                    "--no-plots", "-q", "-o", str(out)], check=True, cwd=SOURCE, stdout=subprocess.DEVNULL)
    folder = os.path.join(out, "left_arm_push")
    subprocess.run([PROGRAM, "offline", os.path.join(folder, "sensors.csv"), "--no-plots", "-o", str(out / "off")],
                   check=True, cwd=SOURCE, stdout=subprocess.DEVNULL)
    return folder, ifs.read_run(folder), ifs.read_run(os.path.join(out, "off", "offline"))


def arrays(estimator, sensors, skin):
    return dict(
        time=sensors["time"],
        joint_positions=np.stack([sensors["q." + j] for j in estimator.joint_names], axis=1),
        ft=np.stack([np.stack([sensors[f"ft.{s}.{a}"] for a in AXES], axis=1) for s in estimator.ft_sensor_names],
                    axis=1),
        imu_angular_velocity=np.stack([sensors[f"imu.angular_velocity.{a}"] for a in "xyz"], axis=1),
        imu_linear_acceleration=np.stack([sensors[f"imu.linear_acceleration.{a}"] for a in "xyz"], axis=1),
        imu_angular_acceleration=np.stack([sensors[f"imu.angular_acceleration.{a}"] for a in "xyz"], axis=1),
        skin=[(t, link, [x, y, z]) for t, link, x, y, z in
              zip(skin["time"], skin["link"], skin["centroid.x"], skin["centroid.y"], skin["centroid.z"])])


def test_the_estimator_on_arrays_equals_offline_mode_bit_for_bit(run_and_offline):
    folder, run, offline = run_and_offline
    estimator = ifs.Estimator(sensors_yaml=os.path.join(folder, "sensors.yaml"))
    out = estimator.run(**arrays(estimator, run["sensors"], run["skin"]))
    reference = offline["estimates"]
    assert len(run["skin"]["time"]) > 100  # the push reached the skin
    np.testing.assert_array_equal(out["time"], reference["time"])
    for j, name in enumerate(estimator.joint_names):
        np.testing.assert_array_equal(out["joint_torques"][:, j], reference["tau_hat." + name])
        np.testing.assert_array_equal(out["dq"][:, j], reference["dq_hat." + name])
    assert out["external_wrench"].shape == (len(reference["time"]), len(estimator.subgraph_names), 6)


def test_bad_arrays_raise_value_errors_naming_them(run_and_offline):
    folder, run, _ = run_and_offline
    estimator = ifs.Estimator(sensors_yaml=os.path.join(folder, "sensors.yaml"))
    good = arrays(estimator, run["sensors"], run["skin"])
    with pytest.raises(ValueError, match=r"joint_positions: expected an array of shape \(800, 32\), got \(800, 5\)"):
        estimator.run(**dict(good, joint_positions=good["joint_positions"][:, :5]))
    # a sensor's NaN is a fault of the robot, not bad input: flagged, its two sub-graphs NaN at
    # that row alone, every other sub-graph and row as without it
    nan = good["ft"].copy()
    nan[100, 0, 2] = np.nan
    faulty, clean = estimator.run(**dict(good, ft=nan)), estimator.run(**good)
    wrench = faulty["external_wrench"]
    assert np.isnan(wrench[100]).any() and not np.isnan(wrench[100]).all()
    unaffected = ~np.isnan(wrench[100])
    np.testing.assert_array_equal(wrench[100][unaffected], clean["external_wrench"][100][unaffected])
    np.testing.assert_array_equal(wrench[101:], clean["external_wrench"][101:])
    with pytest.raises(ValueError, match="row 3: time: expected increasing times"):
        estimator.run(**dict(good, time=np.concatenate([good["time"][:3], good["time"][:1], good["time"][4:]])))
    with pytest.raises(ValueError, match="unknown link 'l_hnd'"):
        estimator.run(**dict(good, skin=[(good["time"][5], "l_hnd", [0, 0, 0])]))
    with pytest.raises(ifs.InputError):
        ifs.Estimator(robot=os.path.join(SOURCE, "scenarios", "default.yaml"))  # not a robot configuration
