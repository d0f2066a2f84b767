#!/usr/bin/env bash
# Validation: `froude flow -parallel` and `froude vof -parallel` reproduce the serial runs.
#  1. The cavity tutorial (PISO, PCG/DIC for p, symGaussSeidel for U) with tolerances tightened to
#     1e-13 runs serially and, after decomposePar, under mpirun on 2 ranks (simple 2 1 1),
#     3 ranks (hierarchical 3 1 1), 4 ranks (simple 2 2 1: a cell touching three other
#     processors), 3 ranks by scotch and 2 by METIS (ragged interfaces); reconstructPar's fields at t = 0.5 equal the serial ones to 1e-8 of max |U|,
#     max |p|. The two runs solve the same equations; only the preconditioner's blocks differ, so
#     the difference is the solvers' convergence, far below the tolerance.
#     The channel tutorial (SIMPLE, relaxation, upwind) on 2 ranks (METIS) and 3 (hierarchical):
#     the same after 100 iterations; and on triangular prisms with alternating diagonals
#     (non-orthogonal faces between processors) on 2 ranks (scotch) and 3 (METIS); and a mesh of
#     polyhedra (the dual of a cube) on 3 (scotch) and 2 (METIS); the damBreak tutorial (two-phase,
#     to 0.05 s, vanLeer for alpha) on 2 (scotch) and 3 (hierarchical); the capillaryRise tutorial
#     (contact angles, sub-cycling) to 0.002 s on 2 (simple) and 3 (scotch); the cavity with
#     limitedLinearV 1 on 3 (scotch) and 2 (METIS). On damBreak, probes and fieldMinMax written by
#     rank 0 equal the serial run's (values to 1e-8 of each column's largest, the same locations).
#  2. A parallel run stopped at t = 0.25 and restarted gives the uninterrupted run's fields at 0.5;
#     the serial run's t = 0.2 (phi too) decomposed and continued on 3 ranks gives its t = 0.5;
#     SIGUSR1 to mpirun and SIGTERM to the ranks stop every rank after the same step, written.
#  3. Bad input: rank count not matching numberOfSubdomains; a processor directory missing; a
#     scheme that does not cross processors yet (skewCorrected); an overset case run in parallel.
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpirun=(mpirun --oversubscribe)
rm -rf "$work"
mkdir -p "$work"
status=0
solver=flow fields="U p"  # what run_parallel runs and against_serial compares

serial=$work/serial
cp -r "$root/tutorials/cavity" "$serial"
sed -i -e 's/^\(\s*tolerance\s\+\).*;/\11e-13;/' -e 's/^\(\s*relTol\s\+\).*;/\10;/' -e 's/^\(\s*solver\s\+PCG;\)/\1\n        maxIter         2000;/' "$serial/system/fvSolution"
sed -i -e 's/^\(writePrecision\s\+\).*;/\117;/' "$serial/system/controlDict"
"$froude" blockMesh -case "$serial" > "$serial/log.blockMesh"
"$froude" flow -case "$serial" > "$serial/log.flow"

decompose_dict() {  # <n> <method> [<n1 n2 n3>]
    cat <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $1;
method $2;
DICT
    if [ -n "${3:-}" ]; then echo "${2}Coeffs { n ($3); delta 0.001; order xyz; }"; fi
}

run_parallel() {  # <serial case> <name> <n> <method> [<n1 n2 n3>]: decompose a copy, run, reconstruct
    local c=$work/$2
    rm -rf "$c"
    mkdir -p "$c"
    cp -r "$1/system" "$1/constant" "$1/0" "$c/"
    decompose_dict "$3" "$4" "${5:-}" > "$c/system/decomposeParDict"
    "$froude" decomposePar -case "$c" > "$c/log.decomposePar"
    "${mpirun[@]}" -np "$3" "$froude" "$solver" -case "$c" -parallel > "$c/log.$solver" 2>&1 || { echo "FAIL: $2: the parallel run failed"; tail -5 "$c/log.$solver"; return 1; }
    "$froude" reconstructPar -case "$c" -latestTime > "$c/log.reconstructPar"
}

against_serial() {  # <serial case> <time> <name:n:method:split>...: each parallel run equals the serial one
    local serial_case=$1 time=$2 spec name n method split
    shift 2
    for spec in "$@"; do
        IFS=: read -r name n method split <<< "$spec"
        if run_parallel "$serial_case" "$name" "$n" "$method" "$split"; then
            # shellcheck disable=SC2086
            python3 "$here/compare_fields.py" "$work/$name" "$serial_case" "$time" 1e-8 $fields || status=1
        else
            status=1
        fi
    done
}

against_serial "$serial" 0.5 "np2:2:simple:2 1 1" "np3:3:hierarchical:3 1 1" "np4:4:simple:2 2 1" "np3scotch:3:scotch:" "np2metis:2:metis:"
for name in np2 np3 np4 np3scotch np2metis; do
    # Same time steps, and the log is rank 0's alone (one End line).
    if [ "$(grep -c '^Time = ' "$work/$name/log.flow")" != "$(grep -c '^Time = ' "$serial/log.flow")" ] ||
       [ "$(grep -c '^End' "$work/$name/log.flow")" != 1 ]; then
        echo "FAIL: $name: the log does not have the serial run's time steps once"; status=1
    fi
done

# SIMPLE with relaxation (the channel tutorial, upwind convection and the dev2 stress term): 2
# ranks by METIS, 3 by hierarchical, 100 iterations, against the serial run.
channel=$work/channel-serial
cp -r "$root/tutorials/channel" "$channel"
sed -i -e 's/^\(\s*tolerance\s\+\).*;/\11e-13;/' -e 's/^\(\s*relTol\s\+\).*;/\10;/' -e 's/^\(\s*p\s\+\)1e-9;/\11e-30;/' \
    -e 's/^\(\s*solver\s\+PCG;\)/\1\n        maxIter         2000;/' "$channel/system/fvSolution"
sed -i -e 's/bounded Gauss linearUpwind grad(U);/bounded Gauss upwind;/' "$channel/system/fvSchemes"
sed -i -e 's/^\(endTime\s\+\).*;/\1100;/' -e 's/^\(writeInterval\s\+\).*;/\1100;/' -e 's/^\(writePrecision\s\+\).*;/\117;/' "$channel/system/controlDict"
"$froude" blockMesh -case "$channel" > "$channel/log.blockMesh"
"$froude" flow -case "$channel" > "$channel/log.flow"
against_serial "$channel" 100 "channel-np2metis:2:metis:" "channel-np3:3:hierarchical:1 3 1"
# An unstructured non-orthogonal mesh: the channel on 20 x 10 squares split into triangular prisms
# with alternating diagonals (tests/validation/poiseuille/prism_mesh.py), so that the
# non-orthogonal correction crosses processor faces; 2 ranks by scotch, 3 by METIS.
prisms=$work/prisms-serial
rm -rf "$prisms"
mkdir -p "$prisms"
cp -r "$channel/system" "$channel/constant" "$channel/0" "$prisms/"
rm -rf "$prisms/constant/polyMesh"
python3 "$here/../poiseuille/prism_mesh.py" "$prisms" 20 10 alternate > "$prisms/log.mesh"
"$froude" flow -case "$prisms" > "$prisms/log.flow"
against_serial "$prisms" 100 "prisms-np2scotch:2:scotch:" "prisms-np3metis:3:metis:"

# A mesh of polyhedra (tests/data/polyDual: the dual of a 6^3 cube, 156 of 343 cells polyhedra):
# 3 ranks by scotch, 2 by METIS, 20 steps.
polydual=$work/polydual-serial
rm -rf "$polydual"
cp -r "$root/tests/data/polyDual" "$polydual"
rm -f "$polydual/regenerate.sh" "$polydual/README.md"
"$froude" flow -case "$polydual" > "$polydual/log.flow"
against_serial "$polydual" 0.1 "polydual-np3scotch:3:scotch:" "polydual-np2metis:2:metis:"

# The two-phase solver: the damBreak tutorial's own schemes (MULES with compression, vanLeer for
# alpha, linearUpwind for U, p_rgh) to t = 0.05 s, before the front strikes the obstacle: from
# there the limiters' switches amplify the solvers' round-off differences (1e-8 at 0.1 s).
dambreak=$work/dambreak-serial
cp -r "$root/tutorials/damBreak" "$dambreak"
cp "$dambreak/0/alpha.water.orig" "$dambreak/0/alpha.water"
sed -i -e 's/^\(\s*tolerance\s\+\).*;/\11e-14;/' -e 's/^\(\s*relTol\s\+\).*;/\10;/' "$dambreak/system/fvSolution"
sed -i -e 's/^\(endTime\s\+\).*;/\10.05;/' -e 's/^\(writePrecision\s\+\).*;/\117;/' -e 's/^#sinclude.*//' "$dambreak/system/controlDict"
# Probes (on both sides of the processor boundaries) and fieldMinMax, gathered to rank 0.
cat >> "$dambreak/system/controlDict" <<'FUNCTIONS'
functions
{
    gauges { type probes; libs (sampling); fields (alpha.water p_rgh U); probeLocations ((0.1 0.05 0.0073) (0.3 0.2 0.0073) (0.5 0.02 0.0073) (0.146 0.292 0.0073)); }
    minmax { type fieldMinMax; libs (fieldFunctionObjects); fields (U p_rgh alpha.water); }
}
FUNCTIONS
"$froude" blockMesh -case "$dambreak" > "$dambreak/log.blockMesh"
"$froude" setFields -case "$dambreak" > "$dambreak/log.setFields"
"$froude" vof -case "$dambreak" > "$dambreak/log.vof"
solver=vof fields="U p_rgh alpha.water"
against_serial "$dambreak" 0.05 "dambreak-np2scotch:2:scotch:" "dambreak-np3:3:hierarchical:3 1 1"
for name in dambreak-np2scotch dambreak-np3; do
    python3 "$here/compare_postprocessing.py" "$dambreak/postProcessing" "$work/$name/postProcessing" 1e-8 || status=1
done
# The capillaryRise tutorial (contact-angle walls, sub-cycled alpha, surface tension) to 0.002 s:
# processor boundaries through the meniscus (2 ranks side by side, 3 by scotch).
capillary=$work/capillary-serial
cp -r "$root/tutorials/capillaryRise" "$capillary"
cp "$capillary/0/alpha.water.orig" "$capillary/0/alpha.water"
sed -i -e 's/^\(\s*tolerance\s\+\).*;/\11e-14;/' -e 's/^\(\s*relTol\s\+\).*;/\10;/' "$capillary/system/fvSolution"
sed -i -e 's/^\(endTime\s\+\).*;/\10.002;/' -e 's/^\(writeInterval\s\+\).*;/\10.002;/' -e 's/^\(writePrecision\s\+\).*;/\117;/' \
    "$capillary/system/controlDict"
"$froude" blockMesh -case "$capillary" > "$capillary/log.blockMesh"
"$froude" setFields -case "$capillary" > "$capillary/log.setFields"
"$froude" vof -case "$capillary" > "$capillary/log.vof"
against_serial "$capillary" 0.002 "capillary-np2:2:simple:2 1 1" "capillary-np3scotch:3:scotch:"
solver=flow fields="U p"

# The channel's own scheme, bounded Gauss linearUpwind grad(U) (the upwind cell and its gradient
# from across processor faces): 2 ranks by METIS.
channel_lu=$work/channel-lu-serial
rm -rf "$channel_lu"
cp -r "$channel" "$channel_lu"
rm -rf "$channel_lu"/[1-9]* "$channel_lu/froude"
cp "$root/tutorials/channel/system/fvSchemes" "$channel_lu/system/fvSchemes"
"$froude" flow -case "$channel_lu" > "$channel_lu/log.flow"
against_serial "$channel_lu" 100 "channel-lu-np2metis:2:metis:"

# The limited schemes across processors (limiter gradients and cells from the other side):
# limitedLinearV 1 for the cavity's convection, 3 ranks by scotch, 2 by METIS.
limited=$work/limited-serial
rm -rf "$limited"
cp -r "$serial" "$limited"
rm -rf "$limited"/0.[0-9]* "$limited"/[1-9]* "$limited/froude"
sed -i -e 's/div(phi,U)      Gauss linear;/div(phi,U)      Gauss limitedLinearV 1;/' "$limited/system/fvSchemes"
grep -q "limitedLinearV" "$limited/system/fvSchemes" || { echo "FAIL: could not set limitedLinearV"; status=1; }
"$froude" flow -case "$limited" > "$limited/log.flow"
against_serial "$limited" 0.5 "limited-np3scotch:3:scotch:" "limited-np2metis:2:metis:"

# skewCorrected is not available across processors yet (it needs the skew vectors of processor
# faces): a clear error at the fvSchemes entry.
c=$work/channel-lu-np2metis
sed -i -e 's/bounded Gauss linearUpwind grad(U);/bounded Gauss skewCorrected linear;/' "$c/system/fvSchemes"
if "${mpirun[@]}" -np 2 "$froude" flow -case "$c" -parallel > "$work/log.skewCorrected" 2>&1; then
    echo "FAIL: skewCorrected across processors did not stop"; status=1
elif ! grep -q "fvSchemes:[0-9]*:.*interpolation scheme 'skewCorrected' is not available across processor patches" "$work/log.skewCorrected"; then
    echo "FAIL: the skewCorrected error does not say why:"; cat "$work/log.skewCorrected"; status=1
fi

# Restart: stop at 0.25 (endTime), continue to 0.5 from the written time; the fields equal the
# uninterrupted run's (exactly: the restart state is full precision).
c=$work/restart
rm -rf "$c"
mkdir -p "$c"
cp -r "$serial/system" "$serial/constant" "$serial/0" "$c/"
decompose_dict 2 simple "2 1 1" > "$c/system/decomposeParDict"
"$froude" decomposePar -case "$c" > "$c/log.decomposePar"
sed -i -e 's/^\(endTime\s\+\).*;/\10.25;/' "$c/system/controlDict"
"${mpirun[@]}" -np 2 "$froude" flow -case "$c" -parallel > "$c/log.flow1" 2>&1
sed -i -e 's/^\(endTime\s\+\).*;/\10.5;/' -e 's/^\(startFrom\s\+\).*;/\1latestTime;/' "$c/system/controlDict"
"${mpirun[@]}" -np 2 "$froude" flow -case "$c" -parallel > "$c/log.flow2" 2>&1
"$froude" reconstructPar -case "$c" -latestTime > "$c/log.reconstructPar"
python3 "$here/compare_fields.py" "$c" "$work/np2" 0.5 0 U p || status=1

# A serial run continued in parallel: t = 0.2 of the serial run (U, p and phi, 17 digits)
# decomposed, run on 3 ranks (scotch) to 0.5: the serial run's fields (phi must be decomposed too:
# recomputed from U it would start another flux).
c=$work/serial-to-parallel
rm -rf "$c"
mkdir -p "$c"
cp -r "$serial/system" "$serial/constant" "$serial/0.2" "$c/"
sed -i -e 's/^\(startFrom\s\+\).*;/\1latestTime;/' "$c/system/controlDict"
decompose_dict 3 scotch > "$c/system/decomposeParDict"
"$froude" decomposePar -case "$c" -latestTime > "$c/log.decomposePar"
if grep -q "surfaceScalarField phi" "$c/log.decomposePar" &&
   "${mpirun[@]}" -np 3 "$froude" flow -case "$c" -parallel > "$c/log.flow" 2>&1; then
    "$froude" reconstructPar -case "$c" -latestTime > "$c/log.reconstructPar"
    python3 "$here/compare_fields.py" "$c" "$serial" 0.5 1e-8 U p || status=1
else
    echo "FAIL: serial-to-parallel: phi not decomposed or the run failed"; tail -5 "$c/log.decomposePar" "$c/log.flow"; status=1
fi

# Signals: SIGUSR1 to mpirun (OpenMPI forwards it; SIGTERM to mpirun kills the job) and SIGTERM
# to the ranks themselves (as a batch scheduler sends it): exit status 0, and every rank has
# written the same time.
signal_stop() {  # <name> <how>
    local c=$work/$1
    rm -rf "$c"
    mkdir -p "$c"
    cp -r "$serial/system" "$serial/constant" "$serial/0" "$c/"
    sed -i -e 's/^\(endTime\s\+\).*;/\11000;/' -e 's/^\(writeInterval\s\+\).*;/\11000000;/' "$c/system/controlDict"
    decompose_dict 2 simple "2 1 1" > "$c/system/decomposeParDict"
    "$froude" decomposePar -case "$c" > "$c/log.decomposePar"
    "${mpirun[@]}" -np 2 "$froude" flow -case "$c" -parallel > "$c/log.flow" 2>&1 &
    local pid=$!
    for _ in $(seq 1 300); do grep -q "^Time = 0.1$" "$c/log.flow" 2>/dev/null && break; sleep 0.1; done
    if [ "$2" = usr1 ]; then kill -USR1 "$pid"; else pkill -TERM -f "froude-flow -case $c -parallel"; fi
    local rc=0
    wait "$pid" || rc=$?
    local t0 t1
    t0=$(cd "$c/processor0" && ls -d [0-9]* | sort -g | tail -1)
    t1=$(cd "$c/processor1" && ls -d [0-9]* | sort -g | tail -1)
    if [ "$rc" != 0 ] || [ "$t0" = 0 ] || [ "$t0" != "$t1" ] || ! grep -q "Stop requested (signal): writing time $t0" "$c/log.flow"; then
        echo "FAIL: $1: exit status $rc, latest times $t0 and $t1"; tail -5 "$c/log.flow"; return 1
    fi
    echo "ok: $1: stopped at t = $t0 on both ranks, exit status 0"
}
signal_stop usr1-to-mpirun usr1 || status=1
signal_stop term-to-ranks term || status=1

# Bad input.
c=$work/np2
if "${mpirun[@]}" -np 3 "$froude" flow -case "$c" -parallel > "$work/log.ranks" 2>&1; then
    echo "FAIL: 3 ranks on a 2-processor decomposition did not stop"; status=1
elif ! grep -q "numberOfSubdomains is 2 but the run has 3 MPI rank" "$work/log.ranks"; then
    echo "FAIL: the rank-count error does not say why:"; cat "$work/log.ranks"; status=1
fi
mv "$c/processor1" "$c/moved"
if "${mpirun[@]}" -np 2 "$froude" flow -case "$c" -parallel > "$work/log.missing" 2>&1; then
    echo "FAIL: a missing processor directory did not stop the run"; status=1
elif ! grep -q "processor1: processor directory missing" "$work/log.missing"; then
    echo "FAIL: the missing-directory error does not name it:"; cat "$work/log.missing"; status=1
fi
mv "$c/moved" "$c/processor1"
# An overset case decomposed (its donors would be searched on each rank's cells only): a clear error.
o=$work/overset
python3 "$root/tests/validation/oversetTank/make_case.py" "$root/tutorials/hydrostaticTank" "$o" > /dev/null
printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (2 1 1); delta 0.001; }\n' > "$o/system/decomposeParDict"
(cd "$o" && "$froude" blockMesh > log.blockMesh && cp 0/alpha.water.orig 0/alpha.water && "$froude" setFields > log.setFields && "$froude" decomposePar > log.decomposePar)
if "${mpirun[@]}" -np 2 "$froude" vof -case "$o" -parallel > "$work/log.overset" 2>&1; then
    echo "FAIL: an overset case ran in parallel"; status=1
elif ! grep -q "dynamicMeshDict.*an overset mesh runs on one process only" "$work/log.overset"; then
    echo "FAIL: the overset-in-parallel error does not say why:"; cat "$work/log.overset"; status=1
fi
exit $status
