"""The Python module against the command line and the simulator's truth: a scenario stepped from
Python gives the command-line run's sensors, truth and estimates bit for bit; with ideal sensors
and exact derivatives the estimates equal the truth; a Python controller holds a joint while the
scenario's laws keep the others; a Python push is seen and estimated; bad input raises with its
message; sessions do not leak. Run by ctest (tests/CMakeLists.txt) with PYTHONPATH=build/python.
"""
import os
import re
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import icub_forcesim as ifs

SOURCE = os.environ["FORCESIM_SOURCE_DIR"]
PROGRAM = os.path.join(os.environ["FORCESIM_BINARY_DIR"], "scenarios", "icub_forcesim_run")
DEFAULT = os.path.join(SOURCE, "scenarios", "default.yaml")


def run_program(tmp_path, scenario, *sets):
    args = [PROGRAM, "run", scenario, "--no-video", "--no-plots", "-q", "-o", str(tmp_path)]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, cwd=SOURCE, stdout=subprocess.DEVNULL)


@pytest.fixture(scope="module")
def default_run_folder(tmp_path_factory):
    """The default scenario shortened to 0.6 s (its push starts at 2 s: one moved to 0.3 s), run by the program."""
    out = tmp_path_factory.mktemp("cli")
    run_program(out, DEFAULT, "duration=0.6", "pushes[0].start=0.3")
    return os.path.join(out, "left_arm_push")


@pytest.fixture(scope="module")
def default_run(default_run_folder):
    return ifs.read_run(default_run_folder)


def test_a_recording_session_writes_the_command_lines_files(default_run_folder, tmp_path):
    session = ifs.Session(ifs.load_scenario(DEFAULT, {"duration": 0.6, "pushes[0].start": 0.3}),
                          record=str(tmp_path), plots=False)
    assert session.recording == str(tmp_path / "left_arm_push")
    session.step(250)
    session.step(1000)  # to the end
    table = session.finish()
    assert "simulated       0.600 s in 600 ticks" in table
    files = sorted(f for f in os.listdir(default_run_folder) if f.endswith(".csv") or f == "sensors.yaml")
    assert len(files) >= 10
    for name in files:
        with open(os.path.join(default_run_folder, name), "rb") as a, open(tmp_path / "left_arm_push" / name, "rb") as b:
            if name == "metrics.csv":  # but for its real-time factor, a timing
                timing = re.compile(rb"run\.real_time_factor,[^\n]*\n")
                assert timing.sub(b"", a.read()) == timing.sub(b"", b.read())
            else:
                assert a.read() == b.read(), name
    with pytest.raises(ValueError, match="records nothing"):
        session.finish()


def test_python_steps_give_the_command_lines_streams_bit_for_bit(default_run):
    session = ifs.Session(ifs.load_scenario(DEFAULT, {"duration": 0.6, "pushes[0].start": 0.3}))
    sensors, truth, estimates = default_run["sensors"], default_run["truth"], default_run["estimates"]
    joints, fts = session.joint_names, session.ft_sensor_names
    row = 0
    estimate_row = 0
    while not session.finished:
        session.step()
        s, t = session.sensors(), session.truth()
        assert s["time"] == sensors["time"][row]
        for j, name in enumerate(joints):
            assert s["joint_positions"][j] == sensors["q." + name][row], name
            assert t["joint_torques"][j] == truth["tau." + name][row], name
        for i, name in enumerate(fts):
            for k, axis in enumerate(["force.x", "force.y", "force.z", "torque.x", "torque.y", "torque.z"]):
                assert s["ft"][i, k] == sensors[f"ft.{name}.{axis}"][row]
        if session.estimated_this_tick:
            e = session.estimates()
            assert estimates["time"][estimate_row] == s["time"]
            for j, name in enumerate(joints):
                np.testing.assert_array_equal(e["joint_torques"][j], estimates["tau_hat." + name][estimate_row])
            estimate_row += 1
        row += 1
    assert row == len(sensors["time"]) == 600
    assert estimate_row == len(estimates["time"]) > 500


def test_with_ideal_sensors_and_exact_derivatives_the_estimates_are_the_truth():
    # the default scenario (ideal sensors, a push on the hand from 0.1 s) with the oracle's dq, ddq
    session = ifs.Session(ifs.load_scenario(DEFAULT, {"duration": 0.4, "pushes[0].start": 0.1,
                                                       "estimator.derivatives": "exact"}))
    worst, pushed = 0.0, 0
    while not session.finished:
        session.step()
        e, t = session.estimates(), session.truth()
        worst = max(worst, np.max(np.abs(e["joint_torques"] - t["joint_torques"])))
        pushed += len(t["external"]) > 0
    assert pushed > 250
    assert worst < 1e-8  # the C++ exactness tests' bound


def test_a_python_pd_holds_a_joint_while_the_laws_keep_the_others():
    # Two sessions in lockstep: the scenario as it is, and with the elbow held by a PD in Python
    # (the default law's gains) while the scenario's law keeps moving the shoulder.
    scenario = ifs.load_scenario(DEFAULT, {"duration": 2.0, "pushes": []})
    plain, held = ifs.Session(scenario), ifs.Session(scenario)
    elbow = held.joint_names.index("l_elbow")
    shoulder = held.joint_names.index("l_shoulder_pitch")
    plain.step()
    held.step()
    hold = held.sensors()["joint_positions"][elbow]
    previous, worst_hold, elbow_motion, shoulder_difference = hold, 0.0, 0.0, 0.0
    while not held.finished:
        q = held.sensors()["joint_positions"]
        dq = (q[elbow] - previous) / held.timestep
        previous = q[elbow]
        held.set_joint_torques({"l_elbow": 60.0 * (hold - q[elbow]) - 2.0 * dq})
        held.step()
        plain.step()
        qh, qp = held.truth()["q"], plain.truth()["q"]
        worst_hold = max(worst_hold, abs(qh[elbow] - hold))
        elbow_motion = max(elbow_motion, abs(qp[elbow] - hold))
        shoulder_difference = max(shoulder_difference, abs(qh[shoulder] - qp[shoulder]))
    # The law moves the elbow by about 0.3 rad; held, it stays within 0.02 rad of where it was.
    assert elbow_motion > 0.2
    assert worst_hold < 0.02
    # The shoulder follows its law as in the plain run, up to what the held elbow changes in its load.
    assert shoulder_difference < 0.03
    assert held.controls()["joint_torque_command"][elbow] != plain.controls()["joint_torque_command"][elbow]


def test_a_python_push_is_seen_in_the_truth_and_estimated():
    session = ifs.Session(ifs.load_scenario(DEFAULT, {"duration": 1.0, "pushes": []}))
    session.step(300)
    session.push("r_hand", force=[0.0, 0.0, -10.0], duration=0.5)
    session.step(400)
    t, e = session.truth(), session.estimates()
    hand = session.link_names.index("r_hand")
    assert list(t["external"]["link"]) == [hand]
    np.testing.assert_allclose(t["external"]["force"][0], [0, 0, -10], atol=1e-9)
    g = [k for k, link in enumerate(e["external_link"]) if session.estimator_link_names[link] == "r_hand"]
    assert len(g) == 1 and e["contact"][g[0]]
    assert abs(np.linalg.norm(e["external_wrench"][g[0], :3]) - 10.0) < 0.2  # differentiated encoders


def test_bad_input_raises_a_python_exception_with_its_message(tmp_path):
    with pytest.raises(ifs.InputError, match=r"default.yaml: pushes\[0\].link: unknown link 'l_hnd'"):
        ifs.load_scenario(DEFAULT, {"pushes[0].link": "l_hnd"})
    with pytest.raises(ifs.InputError, match=r"<text>: duration: expected a positive number, got -1"):
        ifs.scenario_from_text("name: x\nscene: icub_mjcf/scene.xml\nduration: -1\n")
    session = ifs.Session(ifs.load_scenario(DEFAULT, {"duration": 0.1}))
    with pytest.raises(ValueError, match="unknown joint 'l_elbw'"):
        session.set_joint_torques({"l_elbw": 1.0})
    with pytest.raises(ValueError, match="joint 'l_elbow': expected a finite torque"):
        session.set_joint_torques({"l_elbow": float("nan")})
    with pytest.raises(TypeError):
        session.push("l_hand", force=[1.0, 2.0])  # not three numbers
    with pytest.raises(ifs.SimulationError, match="unknown robot link 'nope'"):
        session.push("nope", force=[1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="expected n >= 0"):
        session.step(-1)
    session.step(1000)  # past the end: it stops at the scenario's duration
    assert session.finished and session.tick == 100


MEMORY_PROBE = """
import ctypes, resource, sys
import icub_forcesim as ifs
libc = ctypes.CDLL("libc.so.6")
def resident():  # after returning freed heap to the system: what the process still holds
    libc.malloc_trim(0)
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() / 2**20
scenario = ifs.load_scenario(sys.argv[1], {"duration": 0.01})
for _ in range(100):
    ifs.Session(scenario).step(10)
before = resident()
for _ in range(900):
    ifs.Session(scenario).step(10)
print(before, resident() - before)
"""


def test_creating_and_dropping_a_thousand_sessions_leaves_memory_flat():
    # in a process of its own, so that what other tests freed does not count
    out = subprocess.run([sys.executable, "-c", MEMORY_PROBE, DEFAULT], check=True, capture_output=True, text=True)
    before, grown = map(float, out.stdout.split())
    print(f"resident memory after 100 sessions {before:.1f} MB, grown by {grown:.2f} MB over 900 more")
    assert grown < 1.0  # a leak of 1 kB per session would show; one session holds about 3 MB


def test_two_sessions_step_in_two_threads():
    # measured, not asserted on time: the GIL is released while C++ steps
    scenario = ifs.load_scenario(DEFAULT, {"duration": 0.5})
    sessions = [ifs.Session(scenario), ifs.Session(scenario)]
    start = time.perf_counter()
    for s in sessions:
        s.step(500)
    serial = time.perf_counter() - start
    for s in sessions:
        s.reset()
    threads = [threading.Thread(target=s.step, args=(500,)) for s in sessions]
    start = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    parallel = time.perf_counter() - start
    print(f"two sessions of 500 ticks: {serial:.3f} s one after the other, {parallel:.3f} s in two threads")
    assert all(s.finished for s in sessions)
    np.testing.assert_array_equal(sessions[0].truth()["q"], sessions[1].truth()["q"])


def test_python_joint_accelerations_drive_a_decoupled_joint():
    # the left arm under the position law (joint accelerations through the decoupling, eq. 5.25);
    # Python takes the elbow's acceleration and holds it, as the law's own gains would
    text = open(DEFAULT).read()
    scenario = ifs.scenario_from_text(text, os.path.join(SOURCE, "scenarios"), {
        "duration": 1.5, "pushes": [],
        "controllers": [{"law": "joint_pd", "groups": ["torso", "head", "right_arm", "left_leg", "right_leg"],
                         "gains": {"kp": 400, "kd": 8}},
                        {"law": "position", "groups": "left_arm"}]})
    session = ifs.Session(scenario)
    elbow = session.joint_names.index("l_elbow")
    session.step()
    hold = session.sensors()["joint_positions"][elbow]
    previous, worst = hold, 0.0
    while not session.finished:
        q = session.sensors()["joint_positions"][elbow]
        dq = (q - previous) / session.timestep
        previous = q
        session.set_joint_accelerations({"l_elbow": 100.0 * (hold - q) - 20.0 * dq})  # [1/s^2], [1/s]
        session.step()
        worst = max(worst, abs(session.truth()["q"][elbow] - hold))
    assert worst < 0.02  # the law alone would move the elbow by its 0.3 rad sine
    assert session.controls()["joint_acceleration_command"][elbow] != 0
    with pytest.raises(ValueError, match="'l_elbow' is driven by a law of joint accelerations"):
        session.set_joint_torques({"l_elbow": 1.0})
    with pytest.raises(ValueError, match="'r_elbow' is driven by a law of joint torques"):
        session.set_joint_accelerations({"r_elbow": 1.0})


def test_every_binding_has_a_docstring():
    import inspect
    missing = []
    for name in ifs.__all__:
        item = getattr(ifs, name)
        if not (item.__doc__ or "").strip():
            missing.append(name)
        if inspect.isclass(item) and not issubclass(item, Exception):
            missing += [f"{name}.{member}" for member, value in inspect.getmembers(item)
                        if not member.startswith("_") and not (getattr(value, "__doc__", None) or "").strip()]
    assert missing == []
