#!/usr/bin/env python3
"""The KCS hull's surface mesh after snappyHexMesh (hull.png, from the side and from below) and its
wetted area below the design waterline z = 0 against the model surface's (the port half)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "plot"))
import hull_mesh as hm  # noqa: E402

mesh = "constant/polyMesh"
P = hm.read_points(f"{mesh}/points")
F = hm.read_faces(f"{mesh}/faces")
start, size = hm.read_patch(f"{mesh}/boundary", "hull")
hull = F[start:start + size]
wetted = hm.patch_area(P, hull, 0.0, 0.0)
surface = hm.surface_area(hm.stl_triangles("constant/triSurface/KCS.stl"), 0.0, 0.0)
print(f"hull faces: {size}")
print(f"wetted area of the port half below z = 0: mesh {wetted:.4f} m^2, surface {surface:.4f} m^2 ({100 * (wetted / surface - 1):+.2f} %)")
hm.plot_patch(P, hull, "hull.png", title=f"KCS model, snapped hull patch ({size} faces)", zwl=0.0)
print("Wrote hull.png")
