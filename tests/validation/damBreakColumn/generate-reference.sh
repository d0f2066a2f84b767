#!/usr/bin/env bash
# Regenerates reference/ with OpenFOAM v1912 (scripts/install-deps --openfoam): interFoam on
# make_case.sh's Martin & Moyce column (n^2 = 2) with 20 cells per a; keeps the front curve Z(T)
# and the probes (gzipped).
#   generate-reference.sh [scratch dir]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=${1:-/tmp/froude-column-reference}
"$here/make_case.sh" "$work" mm2 20
set +u
# shellcheck disable=SC1091
source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true
set -u
cd "$work"
blockMesh > log.blockMesh
setFields > log.setFields
interFoam > log.interFoam
mkdir -p "$here/reference"
gzip -9 -c postProcessing/floor/0/alpha.water > "$here/reference/probes.mm2-20.interFoam.gz"
python3 "$here/compare.py" postProcessing/floor/0/alpha.water 0.05715 "$here/martin_moyce1952_n2_2.csv" 1e9 "" \
    "$here/reference/front.mm2-20.interFoam.dat" > /dev/null || true  # (its deviation from the experiment is reported, not checked, here)
echo "reference written to $here/reference"
