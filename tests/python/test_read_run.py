"""read_run on a run's two formats: the streams of its run.mat (output.format: both) equal those
of its CSV files column for column, with the same names, units and frames; a folder with run.mat
alone reads it; a folder with neither is a clear error. Run by ctest with PYTHONPATH=build/python.
"""
import os
import subprocess

import numpy as np
import pytest

import icub_forcesim as ifs

SOURCE = os.environ["FORCESIM_SOURCE_DIR"]
PROGRAM = os.path.join(os.environ["FORCESIM_BINARY_DIR"], "scenarios", "icub_forcesim_run")


def run_program(out, *sets):
    args = [PROGRAM, "run", os.path.join(SOURCE, "scenarios", "default.yaml"), "--no-video", "--no-plots", "-q",
            "-o", str(out)]
    for s in ("duration=0.6", "pushes[0].start=0.3") + sets:
        args += ["--set", s]
    subprocess.run(args, check=True, cwd=SOURCE, stdout=subprocess.DEVNULL)
    return os.path.join(out, "left_arm_push")


def test_run_mat_reads_as_the_csv_files(tmp_path):
    folder = run_program(tmp_path, "output.format=both")
    from_csv, from_mat = ifs.read_run(folder), ifs.read_run(folder, format="mat")
    assert sorted(from_mat) == sorted(from_csv)
    columns = 0
    for stem, stream in from_mat.items():
        assert sorted(stream) == sorted(from_csv[stem]), stem
        for name, values in from_csv[stem].items():
            other = stream[name]
            if values.dtype.kind == "f":
                assert np.array_equal(values, other, equal_nan=True), (stem, name)
            else:
                assert list(values) == list(other), (stem, name)
            assert stream.units[name] == from_csv[stem].units[name], (stem, name)
            assert stream.frames[name] == from_csv[stem].frames[name], (stem, name)
            columns += 1
    assert columns > 1500
    assert from_mat["sensors"].units["ft.l_arm_ft.torque.z"] == "N m"
    assert from_mat["sensors"].frames["ft.l_arm_ft.torque.z"] == "l_arm_ft sensor frame"
    assert len(from_mat["truth"]["q.l_elbow"]) == 600


def test_a_folder_with_run_mat_alone_reads_it(tmp_path):
    folder = run_program(tmp_path, "output.format=mat")
    run = ifs.read_run(folder)
    assert run["estimates"]["tau_hat.l_elbow"].shape == (600,)
    assert np.diff(run["sensors"]["time"]) == pytest.approx(np.full(599, 0.001))
    assert "run.completed" in list(run["metrics"]["metric"])


def test_a_folder_without_a_run_is_named(tmp_path):
    with pytest.raises(FileNotFoundError, match="no CSV file of a run .* and no run.mat"):
        ifs.read_run(str(tmp_path))
    with pytest.raises(FileNotFoundError, match="no run.mat"):
        ifs.read_run(str(tmp_path), format="mat")
