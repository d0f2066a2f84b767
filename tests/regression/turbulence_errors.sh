#!/usr/bin/env bash
# Bad turbulence input gets a clear error naming the file and key: an unknown RAS model (the error
# lists the models), a model field file missing (the error names it and shows an example entry),
# a negative model coefficient, a wall function on a patch that is not a wall; each run exits
# non-zero before the first step. On OpenFOAM's pitzDaily tutorial.
#   turbulence_errors.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
base=$work/base
cp -r "$root/tutorials/pitzDaily" "$base"
"$froude" blockMesh -case "$base" > "$base/log.blockMesh"
# expect_error <name> <grep pattern> <edit command...>: copies the case, applies the edit, runs flow.
expect_error() {
    local name=$1 pattern=$2
    shift 2
    local c=$work/$name
    cp -r "$base" "$c"
    (cd "$c" && "$@")
    local status=0
    "$froude" flow -case "$c" > "$c/log.flow" 2>&1 || status=$?
    [ "$status" != 0 ] || { echo "FAIL ($name): exit status 0"; tail -5 "$c/log.flow"; exit 1; }
    grep -q "^Time = " "$c/log.flow" && { echo "FAIL ($name): the run started"; exit 1; }
    grep -E -q "$pattern" "$c/log.flow" || { echo "FAIL ($name): no error matching '$pattern'"; cat "$c/log.flow"; exit 1; }
    echo "ok ($name): $(grep -m1 -E "$pattern" "$c/log.flow")"
}
expect_error unknown-model "unknown RAS turbulence model 'kOmegaSSTx'" sed -i 's/RASModel        kEpsilon;/RASModel        kOmegaSSTx;/' constant/turbulenceProperties
grep -A3 "kOmegaSSTx" "$work/unknown-model/log.flow" | grep -q "kEpsilon" || { echo "FAIL: the models are not listed"; exit 1; }
expect_error missing-field "0/epsilon.*needs the field epsilon" rm 0/epsilon
grep -q "epsilonWallFunction" "$work/missing-field/log.flow" || { echo "FAIL: no example entry"; exit 1; }
expect_error negative-coefficient "turbulenceProperties.*kEpsilon coefficient C2 must not be negative" \
    sed -i 's/    printCoeffs     on;/    printCoeffs     on;\n    kEpsilonCoeffs { C2 -1.92; }/' constant/turbulenceProperties
expect_error wall-function-not-wall "0/nut.*a wall function on patch 'outlet'" sed -i '/^    outlet/,/^    }/s/type            calculated;/type            nutkWallFunction;/' 0/nut
echo "PASS"
