#!/usr/bin/env bash
# Regenerates reference/ with OpenFOAM v1912 (scripts/install-deps --openfoam): simpleFoam on the
# unmodified pitzDaily tutorial with kEpsilon and with kOmegaSST (about 10 s each), keeping the
# converged U, k and reattachment length (extract.py) and the gzipped logs.
#   generate-reference.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../openfoam-env.sh"
mkdir -p "$here/reference"
for model in kEpsilon kOmegaSST; do
    rm -rf "$work/case"
    mkdir -p "$work/case"
    cp -r "$here/../../../tutorials/pitzDaily/"{0,constant,system} "$work/case/"
    (
        cd "$work/case"
        sed -i -E "s/^( *RASModel +)kEpsilon;/\1$model;/" constant/turbulenceProperties
        blockMesh > log.blockMesh
        simpleFoam > log.simpleFoam
        python3 "$here/extract.py" . "$here/reference/simpleFoam_$model.dat.gz"
        gzip -c log.simpleFoam > "$here/reference/log.simpleFoam_$model.gz"
    )
done
echo "reference written to $here/reference"
