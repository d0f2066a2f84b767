#!/usr/bin/env python3
"""Compares the internal field of two OpenFOAM field files (ASCII, scalar or vector).

    compare_fields.py <reference> <result> <tolerance>

Prints the largest absolute difference over cells (and components) and exits 1 when it exceeds
the tolerance or when the files do not hold the same number of values.
"""
import re
import sys


def internal_field(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    if not m:
        m = re.search(r"internalField\s+uniform\s+(\(?[^;]*\)?)\s*;", text)
        raise SystemExit(f"{path}: uniform internalField {m.group(1) if m else '?'}: nothing to compare")
    kind, n, body = m.group(1), int(m.group(2)), m.group(3)
    if kind == "vector":
        values = [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", body + ")")]
    else:
        values = [(float(v),) for v in body.split()]
    if len(values) != n:
        raise SystemExit(f"{path}: {len(values)} values for a list of {n}")
    return values


def main():
    ref_path, res_path, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
    ref, res = internal_field(ref_path), internal_field(res_path)
    if len(ref) != len(res):
        print(f"FAIL: {len(res)} cells in {res_path}, {len(ref)} in {ref_path}")
        return 1
    worst, where = 0.0, 0
    for i, (a, b) in enumerate(zip(ref, res)):
        d = max(abs(x - y) for x, y in zip(a, b))
        if d > worst:
            worst, where = d, i
    status = "PASS" if worst <= tol else "FAIL"
    print(f"{status}: max |difference| = {worst:.3e} (cell {where}), tolerance {tol:g}: {res_path}")
    return 0 if worst <= tol else 1


if __name__ == "__main__":
    sys.exit(main())
