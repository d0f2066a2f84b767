#!/usr/bin/env bash
# One of OpenFOAM's wave tutorials (stokesI, stokesII, stokesV: unmodified) in <dir>, 0.orig copied to 0; for
# `froude` an interfaceHeight function object `gauges` is added with a location at each of the tutorial's `sets`
# lines, on the still-water level (params.sh: hF is the surface elevation).
#   make_case.sh <dir> <tutorial> froude|openfoam [endTime]
set -euo pipefail
dir=$1 tutorial=$2 code=$3 end=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
. "$here/params.sh"
rm -rf "$dir"
cp -r "$here/$tutorial" "$dir"
cp -r "$dir/0.orig" "$dir/0"
python3 - "$dir/system/controlDict" "$code" "$level" "$end" <<'PY'
import re, sys
path, code, level, end = sys.argv[1:]
text = open(path).read()
if end:
    text = re.sub(r"\nendTime\s+[^;]+;", f"\nendTime         {end};", text)
if code == "froude":
    starts = re.findall(r"start\s*\(\s*([^)]*)\)", text)
    locations = " ".join(f"({s.split()[0]} {s.split()[1]} {level})" for s in starts)
    i = text.index("functions\n{") + len("functions\n{")
    text = text[:i] + f"""
    gauges
    {{
        type            interfaceHeight;
        libs            (fieldFunctionObjects);
        alpha           alpha.water;
        locations       ({locations});
    }}
""" + text[i:]
elif code != "openfoam":
    sys.exit("code: froude or openfoam")
open(path, "w").write(text)
PY
