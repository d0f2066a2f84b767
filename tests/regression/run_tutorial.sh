#!/usr/bin/env bash
# Runs a tutorial's Allrun in a scratch copy and compares what it produced with the gold files in
# tests/regression/gold/<tutorial>/ (regenerate them with regenerate-gold.sh).
#   run_tutorial.sh <tutorial dir> <scratch dir> <froude command>
set -euo pipefail
src=$1 work=$2 froude=$3
name=$(basename "$src")
gold=$(cd "$(dirname "$0")" && pwd)/gold/$name
rm -rf "$work"
mkdir -p "$work/tutorials" "$work/scripts"
cp -r "$src" "$work/tutorials/"
cp "$(dirname "$0")/../../scripts/tutorial-functions" "$work/scripts/"
case_dir="$work/tutorials/$name"
FROUDE=$froude "$case_dir/Allrun"
# The XDMF index and the HDF5 files it points to must exist.
test -s "$case_dir/$name.xdmf"
test -s "$case_dir/froude/mesh.h5"
test -s "$case_dir/froude/0.h5"
# Mesh statistics and quality as checkMesh printed them, without paths.
sed -n '/^Mesh stats/,/^Mesh OK\|^Failed/p' "$case_dir/log.checkMesh" > "$work/checkMesh.txt"
if [ "${REGENERATE_GOLD:-0}" = 1 ]; then
    mkdir -p "$gold"
    cp "$work/checkMesh.txt" "$gold/checkMesh.txt"
    echo "regenerated $gold/checkMesh.txt"
    exit 0
fi
diff -u "$gold/checkMesh.txt" "$work/checkMesh.txt"
echo "$name: output matches $gold"
