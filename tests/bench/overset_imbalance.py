#!/usr/bin/env python3
"""The overset fringe imbalance of a written time, from OpenFOAM ASCII files as either code writes
them (phi, cellTypes, zoneID in <case>/<time>, owner and neighbour in constant/polyMesh): per grid,
the net flux its calculated cells (cellTypes 0) send into its receptors (cellTypes 1) across the faces
between them, and that net as a fraction of those faces' summed |phi|. For a background, whose
receptors ring the holes, the net is flux lost or created in the overlap; Froude's log prints the
same figure every step ("overset interface flux imbalance"), OpenFOAM's does not.

    overset_imbalance.py <case> <time>
"""
import os
import re
import sys

import numpy as np


def body(path):
    text = open(path).read()
    text = re.sub(r"//.*", "", text[text.index("}", text.index("FoamFile")) + 1:])
    return text


def label_list(path):
    text = body(path)
    m = re.search(r"(\d+)\s*\(", text)
    return np.array(text[m.end():text.index(")", m.end())].split(), dtype=int)


def internal_field(path):
    text = body(path)
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\((.*?)\)\s*;", text, re.S)
    if m:
        return np.array(m.group(2).split(), dtype=float)
    m = re.search(r"internalField\s+uniform\s+(\S+);", text)
    return float(m.group(1))


def main():
    case, time = sys.argv[1], sys.argv[2]
    mesh = os.path.join(case, "constant", "polyMesh")
    owner, nei = label_list(os.path.join(mesh, "owner")), label_list(os.path.join(mesh, "neighbour"))
    phi = internal_field(os.path.join(case, time, "phi"))
    types = internal_field(os.path.join(case, time, "cellTypes"))
    zone = internal_field(os.path.join(case, time, "zoneID"))
    n_int = len(nei)
    o, n, f = owner[:n_int], nei, phi[:n_int]
    to, tn = types[o], types[n]
    for z in sorted(set(np.atleast_1d(zone).astype(int))):
        out = (to == 0) & (tn == 1) & (zone[o] == z)   # calculated owner -> receptor neighbour
        inn = (tn == 0) & (to == 1) & (zone[n] == z)   # receptor owner -> calculated neighbour
        net = f[out].sum() - f[inn].sum()
        mag = np.abs(f[out]).sum() + np.abs(f[inn]).sum()
        print(f"zone {z}: net flux into its receptors {net:.4e} m^3/s, {net / mag if mag else 0:.3e} of their faces' |phi| ({out.sum() + inn.sum()} faces)")


if __name__ == "__main__":
    main()
