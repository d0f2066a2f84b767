#!/usr/bin/env bash
# Regenerates reference/ with OpenFOAM v1912 (scripts/install-deps --openfoam): interFoam on
# make_case.sh's damBreak case to t = 0.4 s; keeps the probes (gzipped), the log and the front and
# height curves front_height.py reads from them.
#   generate-reference.sh [scratch dir]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=${1:-/tmp/froude-damBreak-reference}
"$here/make_case.sh" "$work" 0.4
set +u
# shellcheck disable=SC1091
source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true
set -u
cd "$work"
blockMesh > log.blockMesh
setFields > log.setFields
interFoam > log.interFoam
mkdir -p "$here/reference"
gzip -9 -c postProcessing/gauges/0/alpha.water > "$here/reference/probes.alpha.water.interFoam.gz"
gzip -9 -c log.interFoam > "$here/reference/log.interFoam.gz"
python3 "$here/front_height.py" postProcessing/gauges/0/alpha.water "$here/reference/front_height.interFoam.dat"
echo "reference written to $here/reference"
