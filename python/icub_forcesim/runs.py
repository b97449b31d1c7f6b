"""A run's output folder (what `icub_forcesim_run run` writes) read back as named numpy arrays,
from its CSV files or from its run.mat (output.format: mat; scenarios/OUTPUTS.md)."""
import csv
import os
import re

import numpy as np

_HEADER = re.compile(r"^(?P<name>[^\s\[{]+)\s*(\[(?P<unit>[^\]]*)\])?\s*(\{(?P<frame>[^}]*)\})?$")


class Stream(dict):
    """One stream (a CSV file, or its channels in run.mat): column name -> numpy array (float64
    where every value is a number, else str), with `units` and `frames` (column name -> the
    header's [unit] and {frame}, "" where none)."""

    def __init__(self, path):
        super().__init__()
        self.path = path
        self.units, self.frames = {}, {}
        if not path.endswith(".csv"):
            return
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
        header, data = rows[0], rows[1:]
        for k, column in enumerate(header):
            values = [row[k] for row in data]
            try:
                self.add(column, np.array([float(v) for v in values], dtype=np.float64))
            except ValueError:
                self.add(column, np.array(values, dtype=str))

    def add(self, header, values):
        """A column by its CSV header ("name [unit] {frame}") and its values."""
        m = _HEADER.match(header.strip())
        name = m.group("name") if m else header
        self.units[name] = (m.group("unit") or "") if m else ""
        self.frames[name] = (m.group("frame") or "") if m else ""
        self[name] = values


def _texts(file, cell):
    return [bytes(file[ref][()].astype(np.uint8).ravel()).decode("utf-8") for ref in np.ravel(cell[()])]


def _read_run_mat(path):
    import h5py  # python3-h5py: only for run.mat

    run = {}
    with h5py.File(path, "r") as file:
        root = file["robot_logger_device"]

        def visit(group, stem):
            for name, item in group.items():
                if not isinstance(item, h5py.Group) or name == "description":
                    continue
                if "data" not in item:  # a struct: a stream of its own if it has its timestamps
                    visit(item, name if "timestamps" in item and stem is None else stem)
                    continue
                table = stem or "sensors"
                stream = run.setdefault(table, Stream(path + ":" + item.name))
                if "time" not in stream:
                    stream.add(item["timestamps"].attrs["csv_columns"][0], np.ravel(item["timestamps"][()]))
                shape = item["data"].shape
                data = item["data"][()].reshape(shape[0], shape[-1])
                labels = _texts(file, item["labels"]) if "labels" in item else None
                for k, header in enumerate(item["data"].attrs["csv_columns"]):
                    column = data[:, k]
                    if labels is not None:
                        column = np.array([labels[int(i) - 1] for i in column], dtype=str)
                    stream.add(header if isinstance(header, str) else header.decode(), column)

        visit(root, None)
    return run


def read_run(folder, format=None):
    """A run's streams: file stem -> Stream (e.g. run["sensors"]["q.l_elbow"]), from its CSV files
    (format "csv"), its run.mat ("mat"), or (None) the CSV files if it has sensors.csv, else
    run.mat. metrics.csv, which is always CSV, is read in every case."""
    csv_files = sorted(n for n in os.listdir(folder) if n.endswith(".csv"))
    mat = os.path.join(folder, "run.mat")
    if format not in (None, "csv", "mat"):
        raise ValueError(f"format: expected None, 'csv' or 'mat', not {format!r}")
    use_mat = format == "mat" or (format is None and "sensors.csv" not in csv_files and os.path.exists(mat))
    if use_mat and not os.path.exists(mat):
        raise FileNotFoundError(f"{folder}: no run.mat (a run with output.format: mat or both writes it)")
    run = _read_run_mat(mat) if use_mat else {}
    for name in csv_files:
        if not use_mat or name == "metrics.csv":
            run[name[:-4]] = Stream(os.path.join(folder, name))
    if not run:
        raise FileNotFoundError(f"{folder}: no CSV file of a run (expected sensors.csv, truth.csv, ...) and no run.mat")
    return run
