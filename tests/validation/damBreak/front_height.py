#!/usr/bin/env python3
"""Surge front and water height on the left wall of the damBreak case, from make_case.sh's probes.

    front_height.py <probes file> [<output .dat>]

The probes file is postProcessing/gauges/<t0>/alpha.water (OpenFOAM's probes format, which Froude
writes too). Per time, as lengths that move continuously (a probe reads its cell's value, so the
position of a threshold would jump a cell width at a time):
    front  = integral of alpha along the floor (y = 3 mm), the wetted length of the surge,
    height = integral of alpha up the left wall (x = 3 mm), the water column's height there,
each a sum over the probes times their 5 mm spacing. At t = 0 they are the column's width
(0.146 m) and height (0.292 m). Prints or writes `t front height`.
"""
import sys


def read_probes(path):
    points, rows = [], []
    for line in open(path):
        if line.startswith("# Probe"):
            inside = line[line.index("(") + 1 : line.index(")")]
            points.append(tuple(float(v) for v in inside.split()))
        elif line.strip() and not line.startswith("#"):
            values = [float(v) for v in line.split()]
            rows.append((values[0], values[1:]))
    return points, rows


def front_height(points, rows):
    spacing = 0.005
    floor = [i for i, p in enumerate(points) if abs(p[1] - 0.003) < 1e-9 and p[0] > 0.0035]
    wall = [i for i, p in enumerate(points) if abs(p[0] - 0.003) < 1e-9]
    out = []
    for t, a in rows:
        front = spacing * sum(min(max(a[i], 0.0), 1.0) for i in floor)
        height = spacing * sum(min(max(a[i], 0.0), 1.0) for i in wall)
        out.append((t, front, height))
    return out


def main():
    points, rows = read_probes(sys.argv[1])
    lines = [f"{t:.8g} {f:.6g} {h:.6g}" for t, f, h in front_height(points, rows)]
    text = "# t front(m) height(m)\n" + "\n".join(lines) + "\n"
    if len(sys.argv) > 2:
        open(sys.argv[2], "w").write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
