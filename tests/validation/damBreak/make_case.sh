#!/usr/bin/env bash
# The OpenFOAM damBreak laminar tutorial (tutorials/damBreak, unmodified case files) with probes
# of alpha.water added to controlDict's functions: a line of points 3 mm above the floor (the
# obstacle's span left out) and one 3 mm from the left wall, every 5 mm, recorded every step.
# The surge front and the water height on the left wall are read from them (front_height.py).
# writePrecision 10 (the log's digits; the solution does not depend on it) so that the phase
# fraction's excursions beyond [0, 1] show in the log.
#   make_case.sh <case dir> [endTime]
set -euo pipefail
dir=$1 end=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir"
cp -r "$here/../../../tutorials/damBreak" "$dir"
rm -f "$dir"/log.* && rm -rf "$dir"/0.[0-9]* "$dir"/[1-9]* "$dir/constant/polyMesh" "$dir/froude" "$dir/postProcessing"
cp "$dir/0/alpha.water.orig" "$dir/0/alpha.water"
python3 - "$dir/system/controlDict" "$end" <<'PY'
import sys
path, end = sys.argv[1], sys.argv[2]
floor = [x / 1000 for x in range(2, 584, 5) if not 288 <= x <= 320]
wall = [y / 1000 for y in range(3, 584, 5)]
pts = "".join(f"            ({x:.3f} 0.003 0.0073)\n" for x in floor) + "".join(f"            (0.003 {y:.3f} 0.0073)\n" for y in wall)
text = open(path).read()
import re
if end:
    text = re.sub(r"\nendTime\s+[^;]+;", f"\nendTime         {end};", text)
text = text.replace('#sinclude   "sampling"', "")
text = re.sub(r"\nwritePrecision\s+[^;]+;", "\nwritePrecision  10;", text)
text = text.rstrip()
assert text.endswith("// ************************************************************************* //")
text = text[: -len("// ************************************************************************* //")]
text += f"""functions
{{
    gauges
    {{
        type            probes;
        libs            (sampling);
        writeControl    timeStep;
        writeInterval   1;
        fields          (alpha.water);
        probeLocations
        (
{pts}        );
    }}
}}

// ************************************************************************* //
"""
open(path, "w").write(text)
PY
