#!/usr/bin/env bash
# Validation: the fully developed turbulent channel at Re_tau = 395 (tutorials/channel395: kOmegaSST with
# the sublayer resolved, periodic in x through cyclic patches, driven at the bulk velocity by
# meanVelocityForce, 3000 SIMPLE iterations):
#   - u+ within 5 % of the log law for y+ in [30, 0.3 Re_tau], u_tau within 5 % of Dean's correlation
#     (compare.py; issue 5);
#   - U, k, omega, nut and the driving gradient within 1e-6 of OpenFOAM v1912 simpleFoam's on the same
#     case (compare_openfoam.py, reference/ from generate-reference.sh).
#   run.sh <froude command> <scratch dir> [profile.csv]
set -euo pipefail
froude=$1 work=$2 csv=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
cp -r "$here/../../../tutorials/channel395/"{0,constant,system} "$work/"
cd "$work"
"$froude" blockMesh -strict > log.blockMesh
"$froude" flow -strict > log.flow
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
status=0
"$py" "$here/compare.py" . $csv || status=1
"$py" "$here/compare_openfoam.py" . "$here/reference" 1e-6 || status=1
exit $status
