#!/usr/bin/env bash
# Solver benchmark, Froude `flow` (SIMPLE) against OpenFOAM v1912 `simpleFoam` on the same case:
# OpenFOAM's pitzDaily tutorial as shipped (12 225 cells, kEpsilon, GAMG for p, convergence by
# residualControl), and with kOmegaSST (RASModel changed). Both codes read one mesh (OpenFOAM's
# blockMesh) and run to the same residualControl. Prints wall time, peak RSS, iterations, the
# wall-time ratio and the check of the result (tests/validation/pitzDaily/compare.py, 2 %). Runs
# each code `repeats` times alternately (the VM's timings vary by 10-15 %) and reports the median.
# Needs a release build and OpenFOAM (install-deps --openfoam).
#   tests/bench/pitzDaily.sh [repeats]      (default 3)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
repeats=${1:-3}
set +u; source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true; set -u
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); one thread"
measure() {  # measure <log> <command...>: prints "wall_s rss_MB"
    local log=$1
    shift
    /usr/bin/time -f "%e %M" -o "$log.time" "$@" > "$log" 2>&1
    awk '{printf "%s %.0f\n", $1, $2 / 1024}' "$log.time"
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
for model in kEpsilon kOmegaSST; do
    work=/tmp/froude-bench-pitzDaily-$model
    rm -rf "$work"
    mkdir -p "$work/case"
    cp -r "$root/tutorials/pitzDaily/"{0,constant,system} "$work/case/"
    sed -i -E "s/^( *RASModel +)kEpsilon;/\1$model;/" "$work/case/constant/turbulenceProperties"
    sed -i '/#includeFunc/d' "$work/case/system/controlDict"  # streamlines: OpenFOAM only, not timed
    (cd "$work/case" && blockMesh > log.blockMesh 2>&1)
    of_times=() fr_times=()
    for i in $(seq "$repeats"); do
        rm -rf "$work/of" "$work/fr"
        cp -r "$work/case" "$work/of"
        cp -r "$work/case" "$work/fr"
        read -r t m < <(cd "$work/of" && measure log.simpleFoam simpleFoam)
        of_times+=("$t") of_m=$m
        read -r t m < <(measure "$work/fr/log.flow" "$root/build/release/bin/froude" flow -case "$work/fr")
        fr_times+=("$t") fr_m=$m
    done
    of_t=$(median "${of_times[@]}") fr_t=$(median "${fr_times[@]}")
    of_n=$(sed -n 's/^SIMPLE solution converged in \([0-9]*\) iterations/\1/p' "$work/of/log.simpleFoam")
    fr_n=$(sed -n 's/^SIMPLE solution converged in \([0-9]*\) iterations/\1/p' "$work/fr/log.flow")
    "$py" "$root/tests/validation/pitzDaily/extract.py" "$work/of" "$work/of.dat.gz" > /dev/null
    echo "pitzDaily $model: simpleFoam ${of_t} s (runs: ${of_times[*]}), ${of_m} MB, ${of_n} iterations;" \
        "Froude ${fr_t} s (runs: ${fr_times[*]}), ${fr_m} MB, ${fr_n} iterations;" \
        "ratio Froude/OpenFOAM $(awk -v a="$fr_t" -v b="$of_t" 'BEGIN {printf "%.2f", a / b}')"
    "$py" "$root/tests/validation/pitzDaily/compare.py" "$work/fr" "$work/of.dat.gz" 0.02 | sed 's/^/    /'
    grep -h "AMG hierarchies" "$work/fr/log.flow" | sed 's/^/    /'
done
