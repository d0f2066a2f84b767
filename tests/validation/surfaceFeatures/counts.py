"""One CSV row from a surfaceFeatureExtract log (OpenFOAM's or Froude's). External and internal are
OpenFOAM's initial classification (its surfaceFeatures) and Froude's one; open and multiple from the
final set."""
import re
import sys

name, log = sys.argv[1], open(sys.argv[2]).read()


def first(pattern, text=log):
    m = re.search(pattern, text, re.M)
    if not m:
        sys.exit(f"{sys.argv[2]}: no match for {pattern}")
    return m.group(1)


initial = log.split("Final Feature set")[0]  # OpenFOAM prints an initial and a final set; Froude one
row = [first(r"^Triangles\s*:\s*(\d+)"), first(r"^Vertices\s*:\s*(\d+)"), first(r"^\s+points : (\d+)", log.split("eature set")[-1]),
       first(r"^\s+edges\s+: (\d+)"), first(r"external edges\s*: (\d+)", initial), first(r"internal edges\s*: (\d+)", initial),
       first(r"open edges\s*: (\d+)"), first(r"multiply connected\s*: (\d+)")]
print(name + "," + ",".join(row))
