#!/usr/bin/env bash
# Regenerates reference/ with OpenFOAM v1912 (scripts/install-deps --openfoam): interFoam on make_case.sh's
# tank with the shallowWaterAbsorption outlet (the configuration both codes run), gauges sampled with `sets`
# and integrated to a height.dat (sets_to_height.py), gzipped with the log.
#   generate-reference.sh <resolution: coarse|full> [scratch dir]
set -euo pipefail
py=python3   # numpy and matplotlib: Debian's python3 (scripts/install-deps)
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
here=$(cd "$(dirname "$0")" && pwd)
resolution=$1
work=${2:-/tmp/froude-waveTank-reference-$resolution}
"$here/make_case.sh" "$work" "$resolution" shallow openfoam
set +u
# shellcheck disable=SC1091
source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true
set -u
cd "$work"
blockMesh > log.blockMesh
setFields > log.setFields
interFoam > log.interFoam
mkdir -p "$here/reference"
"$py" "$here/sets_to_height.py" postProcessing/gauges system/controlDict height.dat 0
gzip -9 -c height.dat > "$here/reference/height.interFoam.$resolution.dat.gz"
grep -E "^(Time =|ExecutionTime)" log.interFoam | gzip -9 > "$here/reference/log.interFoam.$resolution.gz"
echo "reference written to $here/reference"
