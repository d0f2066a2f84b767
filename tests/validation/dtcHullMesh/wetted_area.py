"""Wetted area of a hull: the area of a polyMesh patch below a waterline z = zwl, against the area of
the STL surface below it (each face or triangle clipped by the plane); with ymax, both are clipped
at y = ymax too (a half-hull mesh against the whole hull's surface).
    wetted_area.py <polyMesh dir> <patch> <surface.stl[.gz]> <zwl> [ymax] [--max-percent P]
With --max-percent, the exit status is 1 when the difference exceeds P %."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "etc", "plot"))
import hull_mesh as hm  # noqa: E402

args = sys.argv[1:]
limit = None
if "--max-percent" in args:
    i = args.index("--max-percent")
    limit = float(args[i + 1])
    del args[i:i + 2]
mesh_dir, patch, stl, zwl = args[0], args[1], args[2], float(args[3])
ymax = float(args[4]) if len(args) > 4 else None
P = hm.read_points(f"{mesh_dir}/points")
F = hm.read_faces(f"{mesh_dir}/faces")
start, size = hm.read_patch(f"{mesh_dir}/boundary", patch)
mesh_area = hm.patch_area(P, F[start:start + size], zwl, ymax)
surface_area = hm.surface_area(hm.stl_triangles(stl), zwl, ymax)
difference = 100 * (mesh_area / surface_area - 1)
print(f"wetted area below z = {zwl}: patch {patch} {mesh_area:.6f} m^2, surface {surface_area:.6f} m^2, difference {difference:+.3f} %")
if limit is not None:
    if abs(difference) > limit:
        sys.exit(f"FAIL: the wetted area differs by more than {limit} %")
    print(f"PASS: within {limit} %")
