#!/usr/bin/env bash
# Validation: transient PIMPLE with kEpsilon (OpenFOAM's pimpleFoam RAS pitzDaily, make_case.sh:
# 50 steps of 1e-4 s, solvers to 1e-12) against pimpleFoam v1912 on the same mesh and steps:
# U, p, k and epsilon at t = 0.005 within 1e-5 of their maxima in every cell.
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
"$here/make_case.sh" "$work"
cd "$work"
"$froude" blockMesh > log.blockMesh
"$froude" flow > log.flow
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
"$py" "$here/fields.py" compare . "$here/reference/pimpleFoam_0.005.dat.gz" 1e-5
