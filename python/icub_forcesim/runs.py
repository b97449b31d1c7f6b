"""A run's output folder (what `icub_forcesim_run run` writes) read back as named numpy arrays."""
import csv
import os
import re

import numpy as np

_HEADER = re.compile(r"^(?P<name>[^\s\[{]+)\s*(\[(?P<unit>[^\]]*)\])?\s*(\{(?P<frame>[^}]*)\})?$")


class Stream(dict):
    """One CSV file: column name -> numpy array (float64 where every value is a number, else str),
    with `units` and `frames` (column name -> the header's [unit] and {frame}, "" where none)."""

    def __init__(self, path):
        super().__init__()
        self.path = path
        self.units, self.frames = {}, {}
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
        header, data = rows[0], rows[1:]
        for k, column in enumerate(header):
            m = _HEADER.match(column.strip())
            name = m.group("name") if m else column
            self.units[name] = (m.group("unit") or "") if m else ""
            self.frames[name] = (m.group("frame") or "") if m else ""
            values = [row[k] for row in data]
            try:
                self[name] = np.array([float(v) for v in values], dtype=np.float64)
            except ValueError:
                self[name] = np.array(values, dtype=str)


def read_run(folder):
    """Every CSV file of a run's folder: file stem -> Stream (e.g. run["sensors"]["q.l_elbow"])."""
    run = {}
    for name in sorted(os.listdir(folder)):
        if name.endswith(".csv"):
            run[name[:-4]] = Stream(os.path.join(folder, name))
    if not run:
        raise FileNotFoundError(f"{folder}: no CSV file of a run (expected sensors.csv, truth.csv, ...)")
    return run
