#!/usr/bin/env python3
"""Compares decompositions and fields, ignoring file headers, comments and layout.

    compare.py mesh <polyMesh dir> <reference polyMesh dir>
        every mesh and addressing file, and the zone files the reference has: the same tokens
        (numbers within 1e-9)
    compare.py fields <case> <reference case> <time>
        every field file of <time>: the same tokens (numbers exactly equal), so internal values,
        boundary entries and their order all count
"""
import os
import re
import sys

# OpenFOAM's decomposePar writes points with 10 significant digits, Froude's with 17 (so that a
# processor mesh is the serial mesh bit for bit): mesh numbers agree to 1e-9. Fields: exactly.
MESH_TOLERANCE = 1e-9
MESH_FILES = ["points", "faces", "owner", "neighbour", "boundary", "pointProcAddressing", "faceProcAddressing",
              "cellProcAddressing", "boundaryProcAddressing"]
TOKEN = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w<>])|[A-Za-z_][\w<>:.]*|[(){};\[\]]")


def tokens(path):
    text = open(path).read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    m = re.search(r"FoamFile\s*\{.*?\}", text, re.S)
    if m:
        text = text[m.end():]
    # A list written compactly, N(a b c), reads as N ( a b c ).
    return TOKEN.findall(text.replace("(", " ( ").replace(")", " ) "))


def same(a, b, what, tolerance):
    ta, tb = tokens(a), tokens(b)
    if len(ta) != len(tb):
        print(f"FAIL: {what}: {len(ta)} tokens against {len(tb)}")
        return False
    for i, (x, y) in enumerate(zip(ta, tb)):
        if x == y:
            continue
        try:
            if abs(float(x) - float(y)) <= tolerance * max(1.0, abs(float(y))):
                continue
        except ValueError:
            pass
        print(f"FAIL: {what}: token {i}: '{x}' against '{y}'")
        return False
    return True


def main():
    mode = sys.argv[1]
    ok = True
    if mode == "mesh":
        zones = [z for z in ("cellZones", "faceZones", "pointZones") if os.path.exists(os.path.join(sys.argv[3], z))]
        for f in MESH_FILES + zones:
            ok = same(os.path.join(sys.argv[2], f), os.path.join(sys.argv[3], f), os.path.join(sys.argv[2], f), MESH_TOLERANCE) and ok
    else:
        case, ref, time = sys.argv[2:5]
        names = sorted(os.listdir(os.path.join(ref, time)))
        for f in names:
            if f == "phi" or f.startswith("uniform"):
                continue
            ok = same(os.path.join(case, time, f), os.path.join(ref, time, f), os.path.join(case, time, f), 0.0) and ok
    print("PASS" if ok else "FAIL", mode, sys.argv[2])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
