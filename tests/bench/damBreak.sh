#!/usr/bin/env bash
# Solver benchmark, Froude `vof` against OpenFOAM v1912 `interFoam` on the same case: the OpenFOAM
# damBreak laminar tutorial as shipped (2268 cells) and refined 4x in each direction (blockMesh
# counts x4: 36288 cells), 0..1 s, the tutorial's schemes, solvers and time-step control, with
# the validation's probes (tests/validation/damBreak/make_case.sh) but no field output beyond the
# tutorial's. Both codes read one mesh (OpenFOAM's blockMesh and setFields). Prints wall time,
# peak RSS, time steps, p_rgh iterations per step, the ratios, and the accuracy check: the front
# and height curves of the two runs (front_height.py) over [0, 0.4] s, max difference against the
# 3 %-of-width (17.5 mm) tolerance. Needs a release build and OpenFOAM (install-deps --openfoam).
# With PRGH_SOLVER=GAMG both codes solve p_rgh with GAMG (smoother DIC; Froude: BoomerAMG-CG)
# instead of the tutorial's PCG/DIC.
#   [PRGH_SOLVER=GAMG] tests/bench/damBreak.sh [refinement ...]     (default: 1 4)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
val=$root/tests/validation/damBreak
levels=("$@")
[ ${#levels[@]} -gt 0 ] || levels=(1 4)
set +u; source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true; set -u
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); one thread"
measure() {  # measure <log> <command...>: prints "wall_s rss_MB"
    local log=$1
    shift
    /usr/bin/time -f "%e %M" -o "$log.time" "$@" > "$log" 2>&1
    awk '{printf "%s %.0f\n", $1, $2 / 1024}' "$log.time"
}
iterations() { grep "Solving for p_rgh" "$1" | sed 's/.*No Iterations //' | awk -v s="$(grep -c '^Time = ' "$1")" '{n += $1} END {printf "%.1f", n / s}'; }
for r in "${levels[@]}"; do
    work=/tmp/froude-bench-damBreak-$r
    rm -rf "$work"
    mkdir -p "$work"
    "$val/make_case.sh" "$work/case" 1
    # blockMesh counts times r (the tutorial's (23 8 1) (19 8 1) (23 42 1) (4 42 1) (19 42 1)).
    python3 - "$work/case/system/blockMeshDict" "$r" <<'PY'
import re, sys
path, r = sys.argv[1], int(sys.argv[2])
s = open(path).read()
s = re.sub(r"\((\d+) (\d+) 1\)", lambda m: f"({int(m.group(1)) * r} {int(m.group(2)) * r} 1)", s)
open(path, "w").write(s)
PY
    if [ "${PRGH_SOLVER:-PCG}" = GAMG ]; then
        python3 - "$work/case/system/fvSolution" <<'PY'
import sys
path = sys.argv[1]
s = open(path).read()
old = "    p_rgh\n    {\n        solver          PCG;\n        preconditioner  DIC;"
assert old in s, "the tutorial's p_rgh solver entry changed"
open(path, "w").write(s.replace(old, "    p_rgh\n    {\n        solver          GAMG;\n        smoother        DIC;"))
PY
    fi
    (cd "$work/case" && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1)
    cp -r "$work/case" "$work/froude"
    read -r of_t of_m < <(cd "$work/case" && measure log.interFoam interFoam)
    read -r fr_t fr_m < <(measure "$work/froude/log.vof" "$root/build/release/bin/froude" vof -case "$work/froude")
    python3 "$val/front_height.py" "$work/case/postProcessing/gauges/0/alpha.water" "$work/of.dat"
    python3 "$val/front_height.py" "$work/froude/postProcessing/gauges/0/alpha.water" "$work/fr.dat"
    cells=$(grep -m1 "nCells:" "$work/case/log.blockMesh" | awk '{print $NF}' || true)
    python3 - "$r" "$cells" "$of_t" "$of_m" "$fr_t" "$fr_m" "$(grep -c '^Time = ' "$work/case/log.interFoam")" \
        "$(grep -c '^Time = ' "$work/froude/log.vof")" "$(iterations "$work/case/log.interFoam")" "$(iterations "$work/froude/log.vof")" <<'PY'
import sys
r, cells, of_t, of_m, fr_t, fr_m, of_n, fr_n, of_it, fr_it = sys.argv[1:]
of_t, of_m, fr_t, fr_m = float(of_t), float(of_m), float(fr_t), float(fr_m)
print(f"refinement {r} ({cells} cells), 0..1 s, p_rgh {__import__('os').environ.get('PRGH_SOLVER', 'PCG')}: interFoam {of_t:.2f} s {of_m:.0f} MB, {of_n} steps, p_rgh iterations/step {of_it}; "
      f"vof {fr_t:.2f} s {fr_m:.0f} MB, {fr_n} steps, p_rgh iterations/step {fr_it}; "
      f"ratio Froude/OpenFOAM time {fr_t / of_t:.2f}, RSS {fr_m / of_m:.2f}")
PY
    python3 "$val/compare.py" "$work/of.dat" "$work/fr.dat" 0.01752 | sed 's/^/  accuracy: /'
done
