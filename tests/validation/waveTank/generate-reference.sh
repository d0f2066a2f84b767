#!/usr/bin/env bash
# Regenerates reference/ with OpenFOAM v1912 (scripts/install-deps --openfoam): interFoam on make_case.sh's
# tank with the shallowWaterAbsorption outlet (the configuration both codes run), gauges sampled with `sets`
# and integrated to a height.dat (sets_to_height.py), gzipped with the log.
#   generate-reference.sh <resolution: coarse|full>
set -euo pipefail
py=python3   # numpy and matplotlib: Debian's python3 (scripts/install-deps)
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
here=$(cd "$(dirname "$0")" && pwd)
resolution=$1
. "$here/../openfoam-env.sh"   # OpenFOAM's environment, a scratch $work removed on exit
"$here/make_case.sh" "$work/case" "$resolution" shallow openfoam
cd "$work/case"
blockMesh > log.blockMesh
setFields > log.setFields
interFoam > log.interFoam
mkdir -p "$here/reference"
"$py" "$here/sets_to_height.py" postProcessing/gauges system/controlDict height.dat 0
gzip -9 -c height.dat > "$here/reference/height.interFoam.$resolution.dat.gz"
grep -E "^(Time =|ExecutionTime)" log.interFoam | gzip -9 > "$here/reference/log.interFoam.$resolution.gz"
echo "reference written to $here/reference"
