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
mkdir -p "$work/etc"
cp -r "$(dirname "$0")/../../etc/plot" "$work/etc/"  # the plotting modules tutorials import (etc/plot/shedding.py)
case_dir="$work/tutorials/$name"
# A long tutorial runs here to the endTime in gold/<tutorial>/endTime (its first steps), the case
# files otherwise as shipped.
if [ -f "$gold/endTime" ]; then
    sed -i -E "s/^endTime[[:space:]]+[^;]+;/endTime         $(cat "$gold/endTime");/" "$case_dir/system/controlDict"
fi
FROUDE=$froude "$case_dir/Allrun"
gold_files=()
# A tutorial with a mesh: the XDMF index and the HDF5 files it points to must exist (a first time
# when a solver ran), and the mesh statistics and quality as checkMesh printed them (without paths)
# are compared.
if [ -f "$case_dir/log.checkMesh" ]; then
    test -s "$case_dir/$name.xdmf"
    test -s "$case_dir/froude/mesh.h5"
    if [ -f "$case_dir/log.flow" ] || [ -f "$case_dir/log.vof" ]; then test -s "$case_dir/froude/0.h5"; fi
    sed -n '/^Mesh stats/,/^Mesh OK\|^Failed/p' "$case_dir/log.checkMesh" > "$work/checkMesh.txt"
    gold_files+=(checkMesh.txt)
fi
# A maneuvering tutorial: the indices froude maneuver printed (without paths).
if [ -f "$case_dir/log.maneuver" ]; then
    grep -v ' samples to t = ' "$case_dir/log.maneuver" > "$work/maneuver.txt"
    gold_files+=(maneuver.txt)
fi
# For a tutorial that runs a solver: the solver's log lines of its last time step (residuals,
# iterations, local continuity error; timings, as the overset connectivity's, and the
# round-off-sized global errors and phase fraction minima removed).
for solver in flow vof; do
    if [ -f "$case_dir/log.$solver" ]; then
        last=$(grep '^Time = ' "$case_dir/log.$solver" | tail -1)
        awk -v last="$last" '$0 == last {keep = 1} keep && /^ExecutionTime/ {exit} keep' "$case_dir/log.$solver" |
            sed -e 's/, global = .*//' -e 's/Min(\([^)]*\)) = [-0-9.e+]*/Min(\1) = (round-off)/' -e 's/; hole cut .*//' > "$work/$solver.txt"
        gold_files+=("$solver.txt")
    fi
done
if [ "${REGENERATE_GOLD:-0}" = 1 ]; then
    mkdir -p "$gold"
    for f in "${gold_files[@]}"; do
        cp "$work/$f" "$gold/$f"
        echo "regenerated $gold/$f"
    done
    exit 0
fi
if [ ${#gold_files[@]} -eq 0 ]; then
    echo "$name: the tutorial produced nothing to compare (no log.checkMesh, log.maneuver or solver log)" >&2
    exit 1
fi
for f in "${gold_files[@]}"; do
    diff -u "$gold/$f" "$work/$f"
done
echo "$name: output matches $gold"
