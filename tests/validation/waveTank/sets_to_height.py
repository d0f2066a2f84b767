"""OpenFOAM `sets` samples of alpha.water on vertical lines -> a height.dat in the layout of Froude's
interfaceHeight, which `froude waveGauges` and compare.py read: per line hB = the integral of alpha along it
and hF = its lower end + hB - level (the surface elevation above `level`, the still-water level).
The lines (name and start point, in order) are read from the controlDict's `sets`; each time directory holds
<name>_alpha.water.xy (or <name>_...alpha.water....xy when several scalar fields are sampled: the column of
alpha.water is taken by its place in the file name).
    sets_to_height.py <postProcessing/<sets name>> <controlDict> <height.dat> [level]"""
import os
import re
import sys

import numpy as np

src, control, out = sys.argv[1:4]
level = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
text = re.sub(r"//.*", "", open(control).read())
lines = [(m.group(1), [float(v) for v in m.group(2).split()])
         for m in re.finditer(r"(\w+)\s*\{[^{}]*?type\s+uniform;[^{}]*?start\s*\(([^)]*)\)", text)]
if not lines:
    sys.exit(f"{control}: no uniform sets")
times = sorted((t for t in os.listdir(src) if re.fullmatch(r"[0-9.eE+-]+", t)), key=float)


def alpha_column(directory, name):
    for f in os.listdir(directory):
        if f.startswith(name + "_") and f.endswith(".xy") and "alpha.water" in f:
            fields = f[len(name) + 1:-3].split("_")
            return os.path.join(directory, f), 1 + fields.index("alpha.water")
    sys.exit(f"{directory}: no alpha.water samples of set {name}")


with open(out, "w") as f:
    f.write("# Interface height from OpenFOAM sets of alpha.water: hB = integral of alpha along the line, "
            f"hF = z0 + hB - {level}\n")
    for i, (name, start) in enumerate(lines):
        f.write(f"# Location {i} : ({start[0]} {start[1]} {level})  set {name}\n")
    f.write("# Time" + "".join(f"\thB{i}\thF{i}" for i in range(len(lines))) + "\n")
    for t in times:
        row = [t]
        for name, start in lines:
            path, col = alpha_column(os.path.join(src, t), name)
            d = np.loadtxt(path, ndmin=2)
            z, a = d[:, 0], np.clip(d[:, col], 0, 1)
            h = float(np.sum(0.5 * (a[1:] + a[:-1]) * np.diff(z)))
            row += [f"{h:.8g}", f"{start[2] + h - level:.8g}"]
        f.write("\t".join(row) + "\n")
