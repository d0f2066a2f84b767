#!/usr/bin/env bash
# Regenerates reference/ with OpenFOAM v1912 (scripts/install-deps --openfoam): interFoam on the
# unmodified capillaryRise tutorial to 0.5 s (about 30 minutes on one core); keeps the mean column
# height after every 5th step (heights.py) and the gzipped log.
#   generate-reference.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../openfoam-env.sh"
"$here/make_case.sh" "$work/case"
cd "$work/case"
blockMesh > log.blockMesh
setFields > log.setFields
interFoam > log.interFoam
mkdir -p "$here/reference"
python3 "$here/heights.py" log.interFoam "$here/reference/height.interFoam.dat" 5
echo "reference written to $here/reference"
