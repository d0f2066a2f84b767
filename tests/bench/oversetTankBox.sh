#!/usr/bin/env bash
# Solver benchmark, Froude `vof` against OpenFOAM v1912 `overInterDyMFoam` on the overset tank with a
# fixed box piercing the free surface in its own grid (tests/validation/oversetTank: make_case.py box;
# 3136 cells, 2 s, adjustable steps at maxCo 0.5, MULESCorr, PBiCGStab/DILU), one thread each. OpenFOAM's
# side is prepared as openfoam.sh does (its blockMesh and setFields, a motion solver with no zones); both
# run their own copy. Prints wall time, peak RSS, the number of steps and the ratio, and the water volume
# change both end with (VALIDATION.md). Needs OpenFOAM (scripts/install-deps --openfoam).
#   tests/bench/oversetTankBox.sh [work dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
froude=$root/build/release/bin/froude
work=${1:-$(mktemp -d)}
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); one thread"
mkdir -p "$work"
measure() {  # measure <log> <dir> <command...>: prints "wall_s rss_MB"
    local log=$1 dir=$2
    shift 2
    (cd "$dir" && /usr/bin/time -f "%e %M" -o "$log.time" "$@" > "$log" 2>&1)
    awk '{printf "%s %.0f\n", $1, $2 / 1024}' "$log.time"
}
"$root/tests/validation/oversetTank/openfoam.sh" "$work/openfoam" box > "$work/openfoam.prepare.log"  # meshes, sets and runs once
rm -rf "$work/openfoam/1" "$work/openfoam/2"
read -r of_wall of_rss < <(measure "$work/openfoam/log.run" "$work/openfoam" bash -c 'set +u; source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1; overInterDyMFoam')
rm -rf "$work/froude"
python3 "$root/tests/validation/oversetTank/make_case.py" "$root/tutorials/hydrostaticTank" "$work/froude" box
(cd "$work/froude" && sed -i 's/^endTime .*/endTime 2;/; s/^writeInterval .*/writeInterval 1;/' system/controlDict &&
    "$froude" blockMesh > log.blockMesh && cp 0/alpha.water.orig 0/alpha.water && "$froude" setFields > log.setFields)
read -r fr_wall fr_rss < <(measure "$work/froude/log.run" "$work/froude" "$froude" vof -case .)
echo "OpenFOAM overInterDyMFoam: ${of_wall} s, ${of_rss} MB, $(grep -c '^Time = ' "$work/openfoam/log.run") steps, mean fraction $(grep 'Phase-1 volume fraction' "$work/openfoam/log.run" | sed -n '1p;$p' | awk '{print $5}' | xargs)"
echo "Froude vof:                ${fr_wall} s, ${fr_rss} MB, $(grep -c '^Time = ' "$work/froude/log.run") steps, mean fraction $(grep 'Phase-1 volume fraction' "$work/froude/log.run" | sed -n '1p;$p' | awk '{print $5}' | xargs)"
awk -v f="$fr_wall" -v o="$of_wall" 'BEGIN {printf "wall-time ratio Froude/OpenFOAM: %.2f\n", f / o}'
