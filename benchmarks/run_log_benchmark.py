#!/usr/bin/env python3
"""What recording a run costs, by format, against the simulation it records: the default scenario
(6 s: motors, the joint PD, the estimator every tick) run by the program with each recording, the
runs interleaved, medians of the repetitions. Processor time is every thread's and the kernel's
(getrusage of the child); the simulation's is the run without recording minus the start-up.

  benchmarks/run_log_benchmark.py [--program build/scenarios/icub_forcesim_run] [--repetitions 5]
"""
import argparse
import os
import resource
import shutil
import statistics
import subprocess
import tempfile
import time

COMMON = ["--no-video", "--no-plots", "-q"]
CONFIGS = [
    ("start-up", ["--duration", "0.001", "--no-csv"]),
    ("no recording", ["--no-csv"]),
    ("csv", []),
    ("mat", ["--set", "output.format=mat"]),
    ("mat, deflate 1", ["--set", "output.format=mat", "--set", "output.mat_deflate=1"]),
    ("both", ["--set", "output.format=both"]),
]


def run_once(program, extra, out):
    shutil.rmtree(out, ignore_errors=True)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([program, "run"] + COMMON + extra + ["-o", out], check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    run = os.path.join(out, "left_arm_push")
    csv = sum(os.path.getsize(os.path.join(run, f)) for f in os.listdir(run)
              if f.endswith(".csv") and f != "metrics.csv") if os.path.isdir(run) else 0
    mat = os.path.getsize(os.path.join(run, "run.mat")) if os.path.exists(os.path.join(run, "run.mat")) else 0
    return wall, cpu, csv, mat


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--program", default="build/scenarios/icub_forcesim_run")
    parser.add_argument("--repetitions", type=int, default=5)
    args = parser.parse_args()
    results = {name: [] for name, _ in CONFIGS}
    with tempfile.TemporaryDirectory() as scratch:
        for _ in range(args.repetitions):
            for name, extra in CONFIGS:
                results[name].append(run_once(args.program, extra, os.path.join(scratch, "out")))
    median = {name: [statistics.median(r[i] for r in runs) for i in range(4)] for name, runs in results.items()}
    simulation = median["no recording"][1] - median["start-up"][1]
    csv_size = median["csv"][2]
    print("default scenario, %d interleaved repetitions, medians; the simulation (and estimation): %.3f s of "
          "processor time" % (args.repetitions, simulation))
    print("%-16s %8s %9s %12s %12s %10s" % ("recording", "wall [s]", "cpu [s]", "cost [cpu s]", "cost / sim",
                                            "size [MB]"))
    for name, _ in CONFIGS[1:]:
        wall, cpu, csv, mat = median[name]
        cost = cpu - median["no recording"][1]
        size = csv + mat
        print("%-16s %8.3f %9.3f %12.3f %12.2f %10.1f%s" % (name, wall, cpu, cost, cost / simulation, size / 1e6,
              "" if not size or name == "csv" else "  (%.2f of the CSV files)" % (size / csv_size)))


if __name__ == "__main__":
    main()
