#!/usr/bin/env python3
"""Compares the function objects' output of a parallel run with the serial run's: every file below
postProcessing/ of the serial run must exist in the parallel one with the same rows, the same
times and words (field names), and numbers within `tol` of the file's largest magnitude (probes:
over all probes; fieldMinMax: per field, over its minima and maxima). fieldMinMax's locations are
not compared: where several cells share the extreme (zero velocity on the walls) the serial run
names the first in the whole mesh, the parallel one the first on the lowest rank holding it.

    compare_postprocessing.py <serial postProcessing> <parallel postProcessing> <tol>
"""
import os
import re
import sys


def numbers(line):
    """The tokens of a data line: words (field names such as mag(U)) and numbers, vectors split
    into their components."""
    return re.findall(r"[A-Za-z_][\w.()]*|[-+0-9.eE]+", line)


def main():
    serial, parallel, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
    status, files = 0, 0
    for root, _, names in os.walk(serial):
        for name in names:
            a_path = os.path.join(root, name)
            b_path = os.path.join(parallel, os.path.relpath(a_path, serial))
            if not os.path.exists(b_path):
                print(f"FAIL: {b_path} missing")
                status = 1
                continue
            files += 1
            a = [numbers(l) for l in open(a_path) if not l.startswith("#")]
            b = [numbers(l) for l in open(b_path) if not l.startswith("#")]
            if len(a) != len(b) or any(len(x) != len(y) for x, y in zip(a, b)):
                print(f"FAIL: {b_path}: {len(b)} rows against the serial {len(a)} (or rows of another length)")
                status = 1
                continue
            minmax = name == "fieldMinMax.dat"
            # fieldMinMax rows: time, field, min, (x y z), max, (x y z); probes: time, one value or
            # vector per probe.
            compared = (lambda k: k in (2, 6)) if minmax else (lambda k: k > 0)
            key = (lambda row: row[1]) if minmax else (lambda row: "")
            scale = {}
            for row in a:
                for k, t in enumerate(row):
                    if compared(k):
                        scale[key(row)] = max(scale.get(key(row), 0.0), abs(float(t)))
            worst = 0.0
            for x, y in zip(a, b):
                if x[0] != y[0] or (minmax and x[1] != y[1]):
                    print(f"FAIL: {b_path}: row '{' '.join(y[:2])}' where the serial run has '{' '.join(x[:2])}'")
                    status = 1
                    continue
                for k, (s_, p_) in enumerate(zip(x, y)):
                    if compared(k):
                        worst = max(worst, abs(float(s_) - float(p_)) / (scale[key(x)] or 1.0))
            ok = worst <= tol
            status = status or (0 if ok else 1)
            print(f"{'ok' if ok else 'FAIL'}: {os.path.relpath(b_path, parallel)}: largest difference {worst:.3g} of the largest magnitude (tolerance {tol:g})")
    if files == 0:
        print("FAIL: no function object output in the serial run")
        status = 1
    sys.exit(status)


if __name__ == "__main__":
    main()
