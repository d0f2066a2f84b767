#!/usr/bin/env bash
# Meshing benchmark (issue 10), Froude against OpenFOAM v1912 on the DTCHull tutorial's pre-steps
# (tests/validation/dtcHullMesh/case: blockMesh, then six topoSet + refineMesh -overwrite passes;
# 134,064 -> 968,112 cells), one core each, both in their own copy of the case. Prints wall time
# and the peak RSS of the largest step for each, and the ratio. Then surfaceFeatureExtract and
# snappyHexMesh -overwrite with the tutorial's dictionary unmodified (castellation, snapping and
# layers), timed the same way. Needs OpenFOAM and its examples
# (scripts/install-deps --openfoam).
#   tests/bench/dtcHullRefine.sh [work dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
froude=$root/build/release/bin/froude
work=${1:-$(mktemp -d)}
case_dir=$root/tests/validation/dtcHullMesh/case
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); one thread"
# pipeline <dir> <prefix...>: the seven steps, each under /usr/bin/time; prints "wall_s peak_rss_MB".
pipeline() {
    local dir=$1
    shift
    rm -rf "$dir" && mkdir -p "$dir/constant" && cp -r "$case_dir/system" "$dir/"
    local tutorial=/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/RAS/DTCHull
    cp "$tutorial/system/controlDict" "$tutorial/system/fvSchemes" "$tutorial/system/fvSolution" "$dir/system/"  # OpenFOAM needs them
    (
        cd "$dir"
        /usr/bin/time -f "%e %M" -o t.0 "$@" blockMesh > log.blockMesh 2>&1
        for i in 1 2 3 4 5 6; do
            /usr/bin/time -f "%e %M" -o t.$i.a "$@" topoSet -dict system/topoSetDict.$i > log.topoSet.$i 2>&1
            /usr/bin/time -f "%e %M" -o t.$i.b "$@" refineMesh -dict system/refineMeshDict -overwrite > log.refineMesh.$i 2>&1
        done
        cat t.* | awk '{w += $1; if ($2 > m) m = $2} END {printf "%.1f %.0f\n", w, m / 1024}'
    )
}
# snappy <dir> <prefix...>: surfaceFeatureExtract and snappyHexMesh in a refined case.
snappy() {
    local dir=$1
    shift
    (
        cd "$dir"
        mkdir -p constant/triSurface
        cp /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz constant/triSurface/
        zcat system/snappyHexMeshDict.gz > system/snappyHexMeshDict
        rm system/snappyHexMeshDict.gz
        /usr/bin/time -f "%e %M" -o s.1 "$@" surfaceFeatureExtract > log.surfaceFeatureExtract 2>&1
        /usr/bin/time -f "%e %M" -o s.2 "$@" snappyHexMesh -overwrite > log.snappyHexMesh 2>&1
        cat s.* | awk '{w += $1; if ($2 > m) m = $2} END {printf "%.1f %.0f\n", w, m / 1024}'
    )
}
read -r of_wall of_rss < <(pipeline "$work/openfoam" bash -c 'set +u; source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1; exec "$@"' openfoam)
read -r fr_wall fr_rss < <(pipeline "$work/froude" "$froude")
echo "cells: OpenFOAM $(grep -a -m1 -o 'nCells:[0-9]*' "$work/openfoam/constant/polyMesh/owner" || echo '?'), Froude $(grep -a -m1 -o 'nCells:[0-9]*' "$work/froude/constant/polyMesh/owner")"
echo "OpenFOAM v1912 blockMesh + 6 x (topoSet, refineMesh): ${of_wall} s, peak ${of_rss} MB"
echo "Froude         blockMesh + 6 x (topoSet, refineMesh): ${fr_wall} s, peak ${fr_rss} MB"
awk -v f="$fr_wall" -v o="$of_wall" -v fm="$fr_rss" -v om="$of_rss" 'BEGIN {printf "ratio Froude/OpenFOAM: time %.2f, peak memory %.2f\n", f / o, fm / om}'
read -r of_swall of_srss < <(snappy "$work/openfoam" bash -c 'set +u; source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1; exec "$@"' openfoam)
read -r fr_swall fr_srss < <(snappy "$work/froude" "$froude")
echo "OpenFOAM v1912 surfaceFeatureExtract + snappyHexMesh (castellate, snap, layers): ${of_swall} s, peak ${of_srss} MB"
echo "Froude         surfaceFeatureExtract + snappyHexMesh (castellate, snap, layers): ${fr_swall} s, peak ${fr_srss} MB"
awk -v f="$fr_swall" -v o="$of_swall" -v fm="$fr_srss" -v om="$of_srss" 'BEGIN {printf "ratio Froude/OpenFOAM (snappyHexMesh stage): time %.2f, peak memory %.2f\n", f / o, fm / om}'
