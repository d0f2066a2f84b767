#!/usr/bin/env bash
# Parallel benchmark: Froude `flow -parallel` and OpenFOAM v1912 `icoFoam -parallel` on 1 and 2
# MPI ranks, same cases, same decomposition (simple, 2 1 1: Froude's processor meshes are
# OpenFOAM's), in one script:
#   cavity N x N  the OpenFOAM cavity tutorial refined (default 400 x 400), Co about 0.25 (at 0.5
#                 icoFoam on 2 ranks diverged at step 11, serially it did not)
#   box N^3       the cavity as a 3-D lid-driven cube (default 100^3 = 1 M cells)
# PISO with 2 correctors, p by PCG/DIC (tolerance 1e-6, relTol 0.05; pFinal relTol 0), U by
# smoothSolver/symGaussSeidel, a fixed number of steps, no field output. Prints wall time per run,
# the parallel efficiency T1 / (2 T2) of each code and the ratio Froude/OpenFOAM. Needs a release
# build, openmpi-bin and OpenFOAM (scripts/install-deps --openfoam).
#   tests/bench/parallel.sh            (CAVITY_N=400 BOX_N=100 CAVITY_STEPS=20 BOX_STEPS=5)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
froude=$root/build/release/bin/froude
cavity_n=${CAVITY_N:-400} box_n=${BOX_N:-100}
cavity_steps=${CAVITY_STEPS:-20} box_steps=${BOX_STEPS:-5}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
set +u; source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true; set -u
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); one thread per rank"

wall() {  # wall <log> <command...>: prints the wall time in seconds
    local log=$1
    shift
    /usr/bin/time -f "%e" -o "$log.time" "$@" > "$log" 2>&1 || { echo "FAILED: $* (see $log)" >&2; exit 1; }
    cat "$log.time"
}

make_case() {  # make_case <dir> <kind> <n> <steps>
    local dir=$1 kind=$2 n=$3 steps=$4
    rm -rf "$dir"
    cp -r "$root/tutorials/cavity" "$dir"
    rm -f "$dir/Allrun" "$dir/Allclean" "$dir/plot.py" "$dir/README.md"
    local dt end
    dt=$(python3 -c "print(0.025 / $n)")
    end=$(python3 -c "print(0.025 / $n * $steps)")
    sed -i -e "s/^deltaT .*/deltaT          $dt;/" -e "s/^endTime .*/endTime         $end;/" \
        -e "s/^writeInterval .*/writeInterval   1000000;/" "$dir/system/controlDict"
    if [ "$kind" = box ]; then
        # A cube: z from 0 to 1 (x 0.1 m) with n cells, the front and back walls at rest.
        sed -i -e "s/(20 20 1)/($n $n $n)/" -e "s/^\(\s*(.*\) 0.1)/\1 1)/" "$dir/system/blockMeshDict"
        sed -i -e "/frontAndBack/,/}/s/type *empty;/type wall;/" "$dir/system/blockMeshDict"
        python3 - "$dir" <<'PY'
import re, sys
d = sys.argv[1]
for f, bc in (("U", "type noSlip;"), ("p", "type zeroGradient;")):
    s = open(f"{d}/0/{f}").read()
    s = re.sub(r"(frontAndBack\s*\{)[^}]*\}", r"\1 " + bc + " }", s)
    open(f"{d}/0/{f}", "w").write(s)
PY
    else
        sed -i -e "s/(20 20 1)/($n $n 1)/" "$dir/system/blockMeshDict"
    fi
    cat > "$dir/system/decomposeParDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method simple;
simpleCoeffs { n (2 1 1); delta 0.001; }
DICT
    (cd "$dir" && blockMesh > log.blockMesh 2>&1)
}

bench() {  # bench <kind> <n> <steps>
    local kind=$1 n=$2 steps=$3 label
    label=$([ "$kind" = box ] && echo "box ${n}^3" || echo "cavity ${n}x${n}")
    local of=/tmp/froude-bench-parallel-$kind-openfoam fr=/tmp/froude-bench-parallel-$kind-froude
    make_case "$of" "$kind" "$n" "$steps"
    of1=$(cd "$of" && wall log.icoFoam.1 icoFoam)
    (cd "$of" && decomposePar > log.decomposePar 2>&1)
    of2=$(cd "$of" && wall log.icoFoam.2 mpirun -np 2 icoFoam -parallel)
    make_case "$fr" "$kind" "$n" "$steps"
    fr1=$(wall "$fr/log.flow.1" "$froude" flow -case "$fr")
    "$froude" decomposePar -case "$fr" > "$fr/log.decomposePar"
    fr2=$(wall "$fr/log.flow.2" mpirun -np 2 "$froude" flow -case "$fr" -parallel)
    python3 - "$label" "$steps" "$of1" "$of2" "$fr1" "$fr2" <<'PY'
import sys
label, steps = sys.argv[1], sys.argv[2]
of1, of2, fr1, fr2 = map(float, sys.argv[3:])
print(f"{label}, {steps} steps: icoFoam 1 rank {of1:.2f} s, 2 ranks {of2:.2f} s, efficiency {of1 / (2 * of2):.0%}; "
      f"flow 1 rank {fr1:.2f} s, 2 ranks {fr2:.2f} s, efficiency {fr1 / (2 * fr2):.0%}; "
      f"Froude/OpenFOAM time: 1 rank {fr1 / of1:.2f}, 2 ranks {fr2 / of2:.2f}")
PY
}

bench cavity "$cavity_n" "$cavity_steps"
bench box "$box_n" "$box_steps"
