#!/usr/bin/env bash
# Regenerates reference/ for one tutorial with OpenFOAM v1912 (scripts/install-deps --openfoam): interFoam
# (serial) on the unmodified case to its endTime; the eight `line` sets integrated to elevations above the
# still-water level (../waveTank/sets_to_height.py), gzipped, with the log's time and execution-time lines.
#   generate-reference.sh <tutorial>
set -euo pipefail
py=python3   # numpy: Debian's python3 (scripts/install-deps)
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
here=$(cd "$(dirname "$0")" && pwd)
tutorial=$1
. "$here/../openfoam-env.sh"   # OpenFOAM's environment, a scratch $work removed on exit
. "$here/params.sh"
"$here/make_case.sh" "$work/case" "$tutorial" openfoam
cd "$work/case"
blockMesh > log.blockMesh
setFields > log.setFields
interFoam > log.interFoam
mkdir -p "$here/reference"
"$py" "$here/../waveTank/sets_to_height.py" postProcessing/line system/controlDict height.dat "$level"
gzip -9 -c height.dat > "$here/reference/height.interFoam.$tutorial.dat.gz"
grep -E "^(Time =|ExecutionTime)" log.interFoam | gzip -9 > "$here/reference/log.interFoam.$tutorial.gz"
echo "reference written to $here/reference"
