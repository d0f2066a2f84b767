#!/usr/bin/env bash
# Validation: froude decomposePar and reconstructPar on the cavity tutorial.
#  1. The processor meshes and addressing files equal OpenFOAM v1912 decomposePar's (committed in
#     reference/, generate-reference.sh) for simple (2 2 1, 4 subdomains) and hierarchical
#     (3 1 1, 3 subdomains), and for a two-block mesh with cell zones (hierarchical 2 1 1).
#  2. decomposePar then reconstructPar gives back the fields of t = 0 and of a run's t = 0.5
#     exactly (every value and boundary entry).
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
status=0
for method in simple hierarchical; do
    case_dir=$work/$method
    cp -r "$root/tutorials/cavity" "$case_dir"
    cp "$here/decomposeParDict.$method" "$case_dir/system/decomposeParDict"
    "$froude" blockMesh -case "$case_dir" > "$case_dir/log.blockMesh"
    "$froude" flow -case "$case_dir" > "$case_dir/log.flow"
    "$froude" decomposePar -case "$case_dir" > "$case_dir/log.decomposePar"
    for p in "$here/reference/$method"/processor*; do
        python3 "$here/compare.py" mesh "$case_dir/$(basename "$p")/constant/polyMesh" "$p/constant/polyMesh" || status=1
    done
    # The round trip: decompose t = 0 and t = 0.5, reconstruct into a copy without the times.
    "$froude" decomposePar -case "$case_dir" -force -time 0,0.5 > "$case_dir/log.decomposePar2"
    back=$work/$method-back
    mkdir -p "$back"
    cp -r "$case_dir/constant" "$case_dir/system" "$case_dir"/processor* "$back/"
    "$froude" reconstructPar -case "$back" > "$back/log.reconstructPar"
    for t in 0 0.5; do python3 "$here/compare.py" fields "$back" "$case_dir" "$t" || status=1; done
done
# Cell zones: the two-block mesh of tests/data (hierarchical 2 1 1).
case_dir=$work/twoBlocks
cp -r "$here/../../data/blockMesh/twoBlocks" "$case_dir"
cp "$root/tutorials/cavity/system/controlDict" "$case_dir/system/"
cp "$here/decomposeParDict.twoBlocks" "$case_dir/system/decomposeParDict"
mkdir -p "$case_dir/0"
"$froude" decomposePar -case "$case_dir" > "$case_dir/log.decomposePar"
for p in "$here/reference/twoBlocks"/processor*; do
    python3 "$here/compare.py" mesh "$case_dir/$(basename "$p")/constant/polyMesh" "$p/constant/polyMesh" || status=1
done
# Bad input: processor directories already there; numberOfSubdomains not matching them.
case_dir=$work/hierarchical
if "$froude" decomposePar -case "$case_dir" > "$work/log.exists" 2>&1; then
    echo "FAIL: decomposePar over existing processor directories did not stop"; status=1
elif ! grep -q "processor directories exist already" "$work/log.exists"; then
    echo "FAIL: decomposePar's error does not say why:"; cat "$work/log.exists"; status=1
fi
sed -i "s/^numberOfSubdomains .*/numberOfSubdomains 5;/" "$case_dir/system/decomposeParDict"
if "$froude" reconstructPar -case "$case_dir" > "$work/log.count" 2>&1; then
    echo "FAIL: reconstructPar with numberOfSubdomains 5 over 3 processor directories did not stop"; status=1
elif ! grep -q "numberOfSubdomains is 5 but the case has 3 processor directories" "$work/log.count"; then
    echo "FAIL: reconstructPar's error does not say why:"; cat "$work/log.count"; status=1
fi
[ $status = 0 ] && echo "PASS bad input"
exit $status
