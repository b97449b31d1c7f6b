#!/usr/bin/env python3
"""The Python module's cost against the C++ session it drives, measured in one run.

    PYTHONPATH=build/python python3 benchmarks/python_benchmark.py [--repetitions 7]

Prints, as medians of interleaved repetitions on scenarios/default.yaml (motors, estimator every
1 ms): the C++ session's ticks per second (stepped and timed in C++), Python's session.step(1000)
in ticks per second and their ratio; the cost of one step(1) call beyond a tick; and the cost of
reading each frame (sensors(), truth(), estimates(), controls()).
"""
import argparse
import os
import statistics
import time

import icub_forcesim as ifs

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def python_ticks_per_second(scenario, ticks):
    session = ifs.Session(scenario)
    start = time.perf_counter()
    while session.tick < ticks:
        session.step(1000)
    return session.tick / (time.perf_counter() - start)


def per_call_seconds(function, calls):
    start = time.perf_counter()
    for _ in range(calls):
        function()
    return (time.perf_counter() - start) / calls


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repetitions", type=int, default=7)
    args = parser.parse_args()
    scenario = ifs.load_scenario(os.path.join(ROOT, "scenarios", "default.yaml"), {"duration": 6.0})
    ticks = 6000
    cpp, python, overhead = [], [], []
    frames = {"sensors": [], "truth": [], "estimates": [], "controls": []}
    for _ in range(args.repetitions):
        cpp.append(ifs._core._cpp_ticks_per_second(scenario, ticks))
        python.append(python_ticks_per_second(scenario, ticks))
        # the same 2000 ticks as 2000 calls of step(1) and as one step(2000)
        single, batch = ifs.Session(scenario), ifs.Session(scenario)
        calls = per_call_seconds(lambda: single.step(1), 2000)
        start = time.perf_counter()
        batch.step(2000)
        overhead.append(calls - (time.perf_counter() - start) / 2000)
        session = single
        for name in frames:
            frames[name].append(per_call_seconds(getattr(session, name), 2000))
    cpp_rate, python_rate = statistics.median(cpp), statistics.median(python)
    print(f"C++ session           {cpp_rate:10.0f} ticks/s")
    print(f"Python step(1000)     {python_rate:10.0f} ticks/s   ratio {python_rate / cpp_rate:.3f}")
    print(f"step(1) beyond a tick {1e6 * statistics.median(overhead):10.2f} us per call")
    for name, values in frames.items():
        print(f"{name + '()':21s} {1e6 * statistics.median(values):10.2f} us per call")


if __name__ == "__main__":
    main()
