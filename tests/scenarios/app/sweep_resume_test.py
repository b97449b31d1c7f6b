#!/usr/bin/env python3
"""A sweep interrupted and resumed gives the sweep.csv of an uninterrupted one, run through GNU
parallel with its job log:
  1. an uninterrupted sweep (its commands through `parallel --joblog`), collected;
  2. the same sweep into another folder: the first point runs, the second gets SIGTERM part-way,
     the third never starts; collect lists the two and exits 4;
  3. `sweep` again prints only the two unfinished points (the completed one is left out); they run
     through parallel; collect exits 0 with the same table as 1 (the real-time factor aside, a
     timing); every point recorded its noise seed;
  4. `parallel --resume` with the same job log runs nothing twice.

  sweep_resume_test.py <icub_forcesim_run> <scratch folder>
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time


def write_sweep(folder):
    os.makedirs(folder)
    with open(os.path.join(folder, "tiny.yaml"), "w") as f:
        f.write("name: tiny\nscene: icub_mjcf/scene.xml\nduration: 1.0\nnoise: realistic\n"
                "controllers:\n  - {law: joint_pd, groups: all, gains: {kp: 60}}\n"
                "trajectory:\n  - {joint: l_elbow, type: sine, amplitude: 0.3, frequency: 2}\n")
    sweep = os.path.join(folder, "sweep.yaml")
    with open(sweep, "w") as f:
        f.write("name: kp\nscenario: tiny.yaml\nset: {duration: 1.5}\n"
                "grid:\n  - {field: \"controllers[0].gains.kp\", values: [30, 60, 90]}\n"
                "flags: [--no-video, --no-plots]\n")
    return sweep


def commands(program, sweep, out, *extra):
    r = subprocess.run([program, "sweep", sweep, "-o", out] + list(extra), check=True, capture_output=True, text=True)
    return [c for c in r.stdout.splitlines() if c], r.stderr


def through_parallel(lines, joblog, *extra):
    subprocess.run(["parallel", "--will-cite", "-j", "2", "--joblog", joblog] + list(extra), input="\n".join(lines) + "\n",
                   check=True, text=True, stdout=subprocess.DEVNULL)
    with open(joblog) as f:
        return [row for row in csv.reader(f, delimiter="\t")][1:]


def table(out):
    with open(os.path.join(out, "sweep.csv")) as f:
        rows = list(csv.reader(f))
    keep = [k for k, name in enumerate(rows[0]) if name != "run.real_time_factor"]
    return [[r[k] for k in keep] for r in rows], [rows[0][k] for k in keep]


def main(program, scratch):
    shutil.rmtree(scratch, ignore_errors=True)
    sweep = write_sweep(os.path.join(scratch, "in"))
    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    # 1. uninterrupted
    whole = os.path.join(scratch, "whole")
    lines, _ = commands(program, sweep, whole)
    check(len(lines) == 3, "three commands, got %d" % len(lines))
    jobs = through_parallel(lines, os.path.join(scratch, "whole.joblog"))
    check(len(jobs) == 3 and all(j[6] == "0" for j in jobs), "parallel's job log: three points, status 0")
    subprocess.run([program, "collect", sweep, "-o", whole], check=True, stdout=subprocess.DEVNULL)

    # 2. interrupted: the first point runs, the second is stopped part-way, the third never runs
    cut = os.path.join(scratch, "cut")
    lines, _ = commands(program, sweep, cut)
    subprocess.run(lines[0], shell=True, check=True, stdout=subprocess.DEVNULL)
    second = subprocess.Popen("exec " + lines[1], shell=True, stdout=subprocess.DEVNULL, start_new_session=True)
    # the signal once the point's run has set up (its folder made, the program's handlers long
    # installed), not after a fixed time: a loaded machine's slow start would meet it unhandled,
    # an idle machine would have finished the point
    deadline = time.time() + 60
    while time.time() < deadline and not any(d.startswith("kp_001") for _, ds, _ in os.walk(cut) for d in ds):
        time.sleep(0.01)
    os.killpg(second.pid, signal.SIGTERM)
    check(second.wait() == 130, "a point stopped by SIGTERM exits 130")
    r = subprocess.run([program, "collect", sweep, "-o", cut], capture_output=True, text=True)
    check(r.returncode == 4, "collect with points left exits 4, not %d" % r.returncode)
    check("not completed   kp_001" in r.stdout and "not run         kp_002" in r.stdout,
          "collect lists the stopped and the unrun point: " + r.stdout)

    # 3. resumed: only the two unfinished points, through parallel
    lines, note = commands(program, sweep, cut)
    check(len(lines) == 2 and "kp_001" in lines[0] and "kp_002" in lines[1], "the resume's commands: %s" % lines)
    check("1 point(s) already completed" in note, "the resume says what it left out: " + note)
    check(len(commands(program, sweep, cut, "--all")[0]) == 3, "--all prints every point")
    joblog = os.path.join(scratch, "cut.joblog")
    jobs = through_parallel(lines, joblog)
    check(len(jobs) == 2 and all(j[6] == "0" for j in jobs), "the resume's job log: two points, status 0")
    r = subprocess.run([program, "collect", sweep, "-o", cut], capture_output=True, text=True)
    check(r.returncode == 0, "the resumed sweep collects whole: %d %s" % (r.returncode, r.stdout))
    (a, header), (b, _) = table(whole), table(cut)
    check(a == b, "the resumed sweep.csv equals the uninterrupted one")
    seeds = [row[header.index("run.noise_seed")] for row in a[1:]] if "run.noise_seed" in header else []
    check(seeds == ["1", "1", "1"], "every point records its noise seed: %s" % seeds)

    # 4. parallel's own resume: the job log says both ran, so nothing runs again
    again = through_parallel(lines, joblog, "--resume")
    check(len(again) == 2, "parallel --resume ran nothing twice: %d jobs logged" % len(again))

    for f in failures:
        print("FAILED:", f)
    print("sweep interrupted and resumed through GNU parallel: %d failures" % len(failures))
    if not failures:
        shutil.rmtree(scratch, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
