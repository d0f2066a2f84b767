#!/usr/bin/env bash
# Regenerates reference/: OpenFOAM v1912 simpleFoam's force.dat, moment.dat and coefficient.dat
# on make_case.sh's case.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../openfoam-env.sh"
"$here/make_case.sh" "$work/case"
(cd "$work/case" && blockMesh > log.blockMesh 2>&1 && simpleFoam > log.simpleFoam 2>&1)
rm -rf "$here/reference"
mkdir -p "$here/reference"
cp "$work/case/postProcessing/forces1/0/force.dat" "$work/case/postProcessing/forces1/0/moment.dat" \
   "$work/case/postProcessing/forceCoeffs1/0/coefficient.dat" "$here/reference/"
echo "reference from $(grep -m1 '^Build' "$work/case/log.simpleFoam")"
