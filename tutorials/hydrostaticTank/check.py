#!/usr/bin/env python3
"""Largest velocity in the water (alpha >= 0.5) and in the air of a written time of the case.

    check.py <time> [<max water m/s> <max air m/s>]

With the limits given, exits 1 when either is exceeded (the validation test's use).
"""
import re
import sys


def values(path):
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    if not m:
        m = re.search(r"internalField\s+uniform\s+(\([^)]*\)|\S+);", text)
        raise SystemExit(f"{path}: uniform internalField {m.group(1)}")
    body = m.group(3)
    if m.group(1) == "vector":
        return [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", body)]
    return [float(v) for v in body.split()]


def main():
    t = sys.argv[1]
    U, alpha = values(f"{t}/U"), values(f"{t}/alpha.water")
    speed = [sum(c * c for c in u) ** 0.5 for u in U]
    water = max((s for s, a in zip(speed, alpha) if a >= 0.5), default=0.0)
    air = max((s for s, a in zip(speed, alpha) if a < 0.5), default=0.0)
    print(f"t = {t} s: max |U| in the water {water:.3g} m/s, in the air {air:.3g} m/s")
    if len(sys.argv) > 3 and (water > float(sys.argv[2]) or air > float(sys.argv[3])):
        sys.exit(f"FAIL: limits {sys.argv[2]} (water) and {sys.argv[3]} (air) m/s")


if __name__ == "__main__":
    main()
