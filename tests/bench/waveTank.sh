#!/usr/bin/env bash
# Solver benchmark, Froude `vof` against OpenFOAM v1912 `interFoam` on the same wave cases, one thread each:
#   stokesI   OpenFOAM's waves/stokesI tutorial as shipped (tests/validation/openfoamWaves/stokesI: 500 x 75 cells,
#             StokesI with active absorption, shallowWaterAbsorption outlet), 0..20 s;
#   waveTank  tests/validation/waveTank/make_case.sh's full shallow tank (tutorials/waveTank2D's mesh, 480 x 98
#             cells, the OpenFOAM-compatible outlet), 10 periods (14.221 s).
# The function objects are removed from both codes' controlDicts (interFoam's sets would time its file output);
# both read the mesh and fields OpenFOAM's blockMesh and setFields wrote. Prints wall time, peak RSS, time steps,
# p_rgh iterations per step and the ratios. Needs a release build and OpenFOAM (scripts/install-deps --openfoam).
#   tests/bench/waveTank.sh [stokesI] [waveTank]      (default: both)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(stokesI waveTank)
set +u; source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true; set -u
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); one thread"
measure() {  # measure <log> <command...>: prints "wall_s rss_MB"
    local log=$1
    shift
    /usr/bin/time -f "%e %M" -o "$log.time" "$@" > "$log" 2>&1
    awk '{printf "%s %.0f\n", $1, $2 / 1024}' "$log.time"
}
iterations() { grep "Solving for p_rgh" "$1" | sed 's/.*No Iterations //' | awk -v s="$(grep -c '^Time = ' "$1")" '{n += $1} END {printf "%.1f", n / s}'; }
no_functions() {  # removes the controlDict's functions dictionary
    python3 - "$1/system/controlDict" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
i = s.find("\nfunctions")
if i >= 0:
    depth, j = 0, s.index("{", i)
    for k in range(j, len(s)):
        depth += {"{": 1, "}": -1}.get(s[k], 0)
        if depth == 0:
            s = s[:i] + "\n" + s[k + 1:]
            break
open(p, "w").write(s)
PY
}
for c in "${cases[@]}"; do
    work=/tmp/froude-bench-waves-$c
    rm -rf "$work"
    mkdir -p "$work"
    case $c in
        stokesI) "$root/tests/validation/openfoamWaves/make_case.sh" "$work/case" stokesI openfoam ;;
        waveTank) "$root/tests/validation/waveTank/make_case.sh" "$work/case" full shallow openfoam
                  sed -i 's/^endTime .*/endTime         14.221;/' "$work/case/system/controlDict" ;;
        *) echo "unknown case $c (stokesI, waveTank)" >&2; exit 1 ;;
    esac
    no_functions "$work/case"
    (cd "$work/case" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1)
    cp -r "$work/case" "$work/froude"
    read -r of_t of_m < <(cd "$work/case" && measure log.interFoam interFoam)
    read -r fr_t fr_m < <(measure "$work/froude/log.vof" "$root/build/release/bin/froude" vof -case "$work/froude")
    cells=$(grep -m1 "nCells:" "$work/case/log.blockMesh" | awk '{print $NF}' || true)
    python3 - "$c" "$cells" "$of_t" "$of_m" "$fr_t" "$fr_m" "$(grep -c '^Time = ' "$work/case/log.interFoam")" \
        "$(grep -c '^Time = ' "$work/froude/log.vof")" "$(iterations "$work/case/log.interFoam")" "$(iterations "$work/froude/log.vof")" <<'PY'
import sys
c, cells, of_t, of_m, fr_t, fr_m, of_n, fr_n, of_it, fr_it = sys.argv[1:]
of_t, of_m, fr_t, fr_m = float(of_t), float(of_m), float(fr_t), float(fr_m)
print(f"{c} ({cells} cells): interFoam {of_t:.1f} s {of_m:.0f} MB, {of_n} steps, p_rgh iterations/step {of_it}; "
      f"vof {fr_t:.1f} s {fr_m:.0f} MB, {fr_n} steps, p_rgh iterations/step {fr_it}; "
      f"ratio Froude/OpenFOAM time {fr_t / of_t:.2f}, RSS {fr_m / of_m:.2f}")
PY
done
