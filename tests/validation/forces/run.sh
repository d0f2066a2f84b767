#!/usr/bin/env bash
# Validation: forces and forceCoeffs against OpenFOAM v1912 on the developing channel flow
# (reference/ from generate-reference.sh).
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
"$here/make_case.sh" "$work/case"
"$froude" blockMesh -case "$work/case" > "$work/case/log.blockMesh"
"$froude" flow -case "$work/case" -strict > "$work/case/log.flow"
python3 "$here/compare.py" "$work/case/postProcessing" "$here/reference" 1e-6
