#!/usr/bin/env bash
# Regenerates reference/ with OpenFOAM v1912 (scripts/install-deps --openfoam): pimpleFoam on
# make_case.sh's case (about 5 s), keeping U, p, k and epsilon at t = 0.005 (fields.py write).
#   generate-reference.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../openfoam-env.sh"
"$here/make_case.sh" "$work/case"
cd "$work/case"
blockMesh > log.blockMesh
pimpleFoam > log.pimpleFoam
mkdir -p "$here/reference"
python3 "$here/fields.py" write . "$here/reference/pimpleFoam_0.005.dat.gz"
echo "reference written to $here/reference"
