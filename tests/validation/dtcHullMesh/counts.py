"""Counts and quality from checkMesh logs <prefix>.0 ... <prefix>.6 (OpenFOAM's or Froude's: the
same lines), as CSV on stdout."""
import re
import sys

KEYS = [("points", r"^\s+points:\s+(\d+)"), ("faces", r"^\s+faces:\s+(\d+)"), ("internal_faces", r"^\s+internal faces:\s+(\d+)"),
        ("cells", r"^\s+cells:\s+(\d+)"), ("hexahedra", r"^\s+hexahedra:\s+(\d+)"), ("polyhedra", r"^\s+polyhedra:\s+(\d+)"),
        ("max_non_orthogonality", r"non-orthogonality Max:\s+([-0-9.e+]+)"), ("max_skewness", r"Max skewness = ([-0-9.e+]+)")]

print("pass," + ",".join(k for k, _ in KEYS))
for i in range(7):
    text = open(f"{sys.argv[1]}.{i}").read()
    row = []
    for key, pattern in KEYS:
        m = re.search(pattern, text, re.M)
        if not m:
            sys.exit(f"{sys.argv[1]}.{i}: no '{key}' line")
        row.append(m.group(1))
    print(f"{i}," + ",".join(row))
