"""OpenFOAM `sets` samples of alpha.water on vertical lines (make_case.sh's openfoam gauges) -> a height.dat in
the layout of Froude's interfaceHeight (per line hB = the integral of alpha along it, hF = its lower end + hB:
the surface elevation for lines through the still-water level), which `froude waveGauges` reads.
    sets_to_height.py <postProcessing/gauges> <controlDict> <height.dat>"""
import os
import re
import sys

import numpy as np

src, control, out = sys.argv[1:]
xs = re.search(r"// gauge x: (.*)", open(control).read()).group(1).split()
times = sorted(os.listdir(src), key=float)
with open(out, "w") as f:
    f.write("# Interface height from OpenFOAM sets of alpha.water: hB = integral of alpha along the line, hF = z0 + hB\n")
    for i, x in enumerate(xs):
        f.write(f"# Location {i} : ({x} 0.05 0)\n")
    f.write("# Time" + "".join(f"\thB{i}\thF{i}" for i in range(len(xs))) + "\n")
    for t in times:
        row = [t]
        for i in range(len(xs)):
            d = np.loadtxt(os.path.join(src, t, f"g{i}_alpha.water.xy"))
            z, a = d[:, 0], np.clip(d[:, 1], 0, 1)
            h = float(np.sum(0.5 * (a[1:] + a[:-1]) * np.diff(z)))
            row += [f"{h:.8g}", f"{z[0] + h:.8g}"]
        f.write("\t".join(row) + "\n")
