#!/usr/bin/env bash
# Solver benchmark, Froude `flow` against OpenFOAM v1912 `overPimpleDyMFoam` on OpenFOAM's own
# overset cylinder tutorial (incompressible/overPimpleDyMFoam/cylinder: 7950 cells, kEpsilon,
# inverseDistance, PBiCGStab/DILU for p), its first 0.5 s (100 steps), one thread each. The mesh is
# prepared by OpenFOAM as its Allrun.pre does (extrudeMesh, createPatch, blockMesh, mergeMeshes,
# topoSet, setFields); both codes then run the same case directory's copy. Note: OpenFOAM moves
# nothing here either but, the mesh being dynamic (displacementLaplacian), solves the motion and
# recomputes the overset stencil every step; Froude's grids are static and connect once. Prints wall
# time, peak RSS, p iterations per step and the ratio. Needs OpenFOAM (scripts/install-deps --openfoam).
#   tests/bench/oversetCylinder.sh [work dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
froude=$root/build/release/bin/froude
work=${1:-$(mktemp -d)}
set +u; source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || { echo "OpenFOAM is not installed: scripts/install-deps --openfoam" >&2; exit 1; }; set -u
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); one thread"
mkdir -p "$work"
rm -rf "$work/cylinder"
cp -r /usr/share/doc/openfoam-examples/examples/incompressible/overPimpleDyMFoam/cylinder "$work/cylinder"
find "$work/cylinder" -name '*.gz' -exec gunzip {} +
(cd "$work/cylinder/cylinderMesh" && extrudeMesh > log.extrudeMesh 2>&1 && createPatch -overwrite > log.createPatch 2>&1)
bg=$work/cylinder/cylinderAndBackground
(cd "$bg" && blockMesh > log.blockMesh 2>&1 && mergeMeshes . ../cylinderMesh -overwrite > log.mergeMeshes 2>&1 &&
    topoSet > log.topoSet 2>&1 && rm -rf 0 && cp -r 0.orig 0 && setFields > log.setFields 2>&1)
sed -i "s/^endTime .*/endTime         0.5;/" "$bg/system/controlDict"
rm -rf "$work/openfoam" "$work/froude"
cp -r "$bg" "$work/openfoam"
cp -r "$bg" "$work/froude"
measure() {  # measure <log> <dir> <command...>: prints "wall_s rss_MB"
    local log=$1 dir=$2
    shift 2
    (cd "$dir" && /usr/bin/time -f "%e %M" -o "$log.time" "$@" > "$log" 2>&1)
    awk '{printf "%s %.0f\n", $1, $2 / 1024}' "$log.time"
}
iterations() { grep "Solving for p," "$1" | sed 's/.*No Iterations //' | awk -v s="$(grep -c '^Time = ' "$1")" '{n += $1} END {printf "%.1f", n / s}'; }
read -r of_wall of_rss < <(measure "$work/openfoam/log.run" "$work/openfoam" overPimpleDyMFoam)
read -r fr_wall fr_rss < <(measure "$work/froude/log.run" "$work/froude" "$froude" flow -case .)
echo "OpenFOAM overPimpleDyMFoam: ${of_wall} s, ${of_rss} MB, $(grep -c '^Time = ' "$work/openfoam/log.run") steps, $(iterations "$work/openfoam/log.run") p iterations/step"
echo "Froude flow:                ${fr_wall} s, ${fr_rss} MB, $(grep -c '^Time = ' "$work/froude/log.run") steps, $(iterations "$work/froude/log.run") p iterations/step"
grep -m1 "^Overset:.*holes" "$work/froude/log.run"
awk -v a="$fr_wall" -v b="$of_wall" 'BEGIN {printf "time ratio Froude/OpenFOAM: %.2f\n", a / b}'
