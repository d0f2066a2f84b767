#!/usr/bin/env bash
# Regenerates reference/ with OpenFOAM v1912 (scripts/install-deps --openfoam): simpleFoam on the
# unmodified pitzDaily tutorial (about 12 s), keeping the converged U, k and reattachment length
# (extract.py) and the gzipped log.
#   generate-reference.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../openfoam-env.sh"
mkdir -p "$work/case"
cp -r "$here/../../../tutorials/pitzDaily/"{0,constant,system} "$work/case/"
cd "$work/case"
blockMesh > log.blockMesh
simpleFoam > log.simpleFoam
mkdir -p "$here/reference"
python3 "$here/extract.py" . "$here/reference/simpleFoam.dat.gz"
gzip -c log.simpleFoam > "$here/reference/log.simpleFoam.gz"
echo "reference written to $here/reference"
