#!/usr/bin/env python3
"""Lists the longest functions of the project's C++ sources (universal-ctags' start and end lines).

  scripts/function_lengths.py                 the 20 longest functions outside tests/
  scripts/function_lengths.py --max 80 --check
      exits 1 naming every function outside tests/ longer than 80 lines, except those with a
      comment line 'Kept whole:' (and the reason) among the three lines above their first line.
"""
import argparse
import os
import subprocess
import sys

KEPT_WHOLE = "Kept whole:"


def sources(root):
    for folder in ("benchmarks", "controllers", "estimator", "models", "python", "scenarios", "sim"):
        for dirpath, _, files in os.walk(os.path.join(root, folder)):
            for f in sorted(files):
                if f.endswith((".cc", ".h")):
                    yield os.path.relpath(os.path.join(dirpath, f), root)


def functions(root, files):
    out = subprocess.run(["ctags", "--language-force=c++", "--c++-kinds=fp", "--fields=+ne", "-f", "-"] + list(files),
                         cwd=root, check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        parts = line.split("\t")
        fields = dict(p.split(":", 1) for p in parts[3:] if ":" in p)
        if "line" in fields and "end" in fields:
            start, end = int(fields["line"]), int(fields["end"])
            yield parts[1], start, end - start + 1, parts[0]


def kept_whole(root, path, start):
    with open(os.path.join(root, path), encoding="utf-8") as f:
        lines = f.readlines()
    return any(KEPT_WHOLE in l for l in lines[max(0, start - 4):start - 1])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    parser.add_argument("--max", type=int, default=80)
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    found = sorted(functions(args.root, sources(args.root)), key=lambda f: -f[2])
    if not args.check:
        for path, start, length, name in found[:20]:
            print(f"{length:5d}  {path}:{start}  {name}")
        return 0
    long_ones = [f for f in found if f[2] > args.max and not kept_whole(args.root, f[0], f[1])]
    for path, start, length, name in long_ones:
        print(f"{path}:{start}: {name} is {length} lines (at most {args.max}; split it, or give the reason it is "
              f"kept whole in a '{KEPT_WHOLE}' comment above it)")
    print(f"{len(found)} functions, {len(long_ones)} longer than {args.max} lines")
    return 1 if long_ones else 0


if __name__ == "__main__":
    sys.exit(main())
