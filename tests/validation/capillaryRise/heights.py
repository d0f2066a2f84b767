#!/usr/bin/env python3
"""The mean height of the water column after every step of a solver log (Froude's or interFoam's:
the same log lines), as `t h` rows in metres; every `stride`-th step is kept.

    heights.py <log> <out .dat> [stride]
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tutorials", "capillaryRise"))
from plot import log_heights  # noqa: E402  (the tutorial's own reading of the log)


def main():
    rows = log_heights(sys.argv[1])
    stride = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    kept = rows[::stride]
    if kept[-1] != rows[-1]:
        kept.append(rows[-1])
    with open(sys.argv[2], "w") as out:
        out.write("# t (s)  mean water height (m)\n")
        for t, h in kept:
            out.write(f"{t:.8g} {h:.8g}\n")


if __name__ == "__main__":
    main()
