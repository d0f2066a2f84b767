#!/usr/bin/env bash
# Restart and stop signals of the two-phase solver, on the damBreak tutorial (adjustable time
# steps and write times):
#   1. stopped at t = 0.1 (a write time, written with the tutorial's 6 digits) and continued
#      (startFrom latestTime) to 0.2, it writes the same 0.2/{U,p_rgh,p,alpha.water,phi}, to the
#      last bit, as an uninterrupted run;
#   2. SIGTERM mid-run: exit status 0, the current time written; continued from there to 0.3 it
#      again ends bit for bit where the uninterrupted run does;
#   3. the same as 1 on the capillaryRise tutorial (contact-angle walls, sub-cycled alpha), stopped
#      at 0.0003 s and continued to 0.0006 s;
#   4. the same as 1 on damBreak with ddt(alpha) CrankNicolson 0.9 (the off-centred flux takes the
#      old flux, from its first step after the restart), stopped at 0.05 and continued to 0.1;
#   5. the same on waveTank2D (wave-making conditions, a sponge layer), stopped at 0.05 s, continued to 0.1 s;
#   6. the same as 4 with ddt(rho,U) and ddt(U) backward.
# The time compared is written with 17 digits (writePrecision does not change the solution).
#   restart_vof.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
make_case() {  # make_case <dir> <endTime> [tutorial [writeInterval]]
    cp -r "$root/tutorials/${3:-damBreak}" "$1"
    cp "$1/0/alpha.water.orig" "$1/0/alpha.water"
    sed -i -e "s/^endTime .*/endTime         $2;/" -e "s/^writePrecision .*/writePrecision  17;/" "$1/system/controlDict"
    [ -z "${4:-}" ] || sed -i -e "s/^writeInterval .*/writeInterval   $4;/" "$1/system/controlDict"
    "$froude" blockMesh -case "$1" > "$1/log.blockMesh"
    "$froude" setFields -case "$1" > "$1/log.setFields"
}
first_part_digits() { sed -i -e "s/^writePrecision .*/writePrecision  6;/" "$1/system/controlDict"; }
continue_to() {
    sed -i -e "s/^endTime .*/endTime         $2;/" -e "s/^startFrom .*/startFrom       latestTime;/" \
        -e "s/^writePrecision .*/writePrecision  17;/" "$1/system/controlDict"
}
same() {  # same <dir a> <dir b> <time>
    for f in U p_rgh p alpha.water phi; do
        if ! cmp -s "$1/$3/$f" "$2/$3/$f"; then
            echo "FAIL: $1/$3/$f and $2/$3/$f differ"
            python3 "$root/tests/validation/compare_fields.py" "$1/$3/$f" "$2/$3/$f" 0 || true
            exit 1
        fi
    done
    echo "PASS: $3/{U,p_rgh,p,alpha.water,phi} identical in $(basename "$1") and $(basename "$2")"
}
make_case "$work/whole" 0.3
"$froude" vof -case "$work/whole" > "$work/whole/log.vof"
make_case "$work/split" 0.1
first_part_digits "$work/split"
"$froude" vof -case "$work/split" > "$work/split/log.vof.1"
continue_to "$work/split" 0.2
"$froude" vof -case "$work/split" > "$work/split/log.vof.2"
grep -q "Continuing exactly from froude/0.1.h5" "$work/split/log.vof.2"
same "$work/whole" "$work/split" 0.2

sig=$work/signal
make_case "$sig" 0.3
"$froude" vof -case "$sig" > "$sig/log.vof" 2>&1 &
pid=$!
for _ in $(seq 1 200); do
    grep -q "^Time = 0.0[2-9]" "$sig/log.vof" 2>/dev/null && break
    sleep 0.02
done
kill -TERM "$pid"
status=0
wait "$pid" || status=$?
[ "$status" = 0 ] || { echo "FAIL: exit status $status after SIGTERM"; exit 1; }
grep -q "Stop requested" "$sig/log.vof" || { echo "FAIL: no stop message (did the run end first?)"; tail -5 "$sig/log.vof"; exit 1; }
stopped=$(grep "Stop requested" "$sig/log.vof" | sed 's/.*writing time //')
[ -f "$sig/$stopped/alpha.water" ] || { echo "FAIL: time $stopped not written"; exit 1; }
echo "PASS: SIGTERM -> exit 0, time $stopped written"
continue_to "$sig" 0.3
"$froude" vof -case "$sig" > "$sig/log.vof.2"
same "$work/whole" "$sig" 0.3

make_case "$work/capillary-whole" 0.0006 capillaryRise 0.0003
"$froude" vof -case "$work/capillary-whole" > "$work/capillary-whole/log.vof"
make_case "$work/capillary-split" 0.0003 capillaryRise 0.0003
first_part_digits "$work/capillary-split"
"$froude" vof -case "$work/capillary-split" > "$work/capillary-split/log.vof.1"
continue_to "$work/capillary-split" 0.0006
"$froude" vof -case "$work/capillary-split" > "$work/capillary-split/log.vof.2"
grep -q "Continuing exactly from froude/0.0003.h5" "$work/capillary-split/log.vof.2"
same "$work/capillary-whole" "$work/capillary-split" 0.0006

crank_nicolson() { sed -i 's/^\(\s*default\s\+Euler;\)$/\1\n    ddt(alpha)      CrankNicolson 0.9;/' "$1/system/fvSchemes"; grep -q "CrankNicolson 0.9" "$1/system/fvSchemes"; }
make_case "$work/cn-whole" 0.1 damBreak 0.05
crank_nicolson "$work/cn-whole"
"$froude" vof -case "$work/cn-whole" > "$work/cn-whole/log.vof"
make_case "$work/cn-split" 0.05 damBreak 0.05
crank_nicolson "$work/cn-split"
first_part_digits "$work/cn-split"
"$froude" vof -case "$work/cn-split" > "$work/cn-split/log.vof.1"
continue_to "$work/cn-split" 0.1
"$froude" vof -case "$work/cn-split" > "$work/cn-split/log.vof.2"
same "$work/cn-whole" "$work/cn-split" 0.1

# 5. waveTank2D (waveVelocity / waveAlpha: the depth they measured is kept in the restart file), stopped at
#    0.05 s and continued to 0.1 s.
# The tutorial's p_rghFinal is GAMG, whose AMG hierarchy is kept across steps (amgRebuildTolerance) and built
# afresh after a restart: such a restart agrees to the solver tolerance, not bit for bit. PCG here.
pcg() { sed -i -e 's/solver          GAMG;/solver          PCG;/' -e 's/smoother        DIC;/preconditioner  DIC;/' "$1/system/fvSolution"; ! grep -q GAMG "$1/system/fvSolution"; }
make_case "$work/waves-whole" 0.1 waveTank2D 0.05
pcg "$work/waves-whole"
"$froude" vof -case "$work/waves-whole" > "$work/waves-whole/log.vof"
make_case "$work/waves-split" 0.05 waveTank2D 0.05
pcg "$work/waves-split"
first_part_digits "$work/waves-split"
"$froude" vof -case "$work/waves-split" > "$work/waves-split/log.vof.1"
continue_to "$work/waves-split" 0.1
"$froude" vof -case "$work/waves-split" > "$work/waves-split/log.vof.2"
grep -q "Continuing exactly from froude/0.05.h5" "$work/waves-split/log.vof.2"
same "$work/waves-whole" "$work/waves-split" 0.1

# 6. damBreak with the momentum in backward (two old levels of U, rho and phi: the restart file keeps the
#    older), stopped at 0.05 and continued to 0.1.
backward() { sed -i 's/^\(\s*default\s\+Euler;\)$/\1\n    ddt(rho,U)      backward;\n    ddt(U)          backward;/' "$1/system/fvSchemes"; grep -q "ddt(rho,U)      backward" "$1/system/fvSchemes"; }
make_case "$work/bdf-whole" 0.1 damBreak 0.05
backward "$work/bdf-whole"
"$froude" vof -case "$work/bdf-whole" > "$work/bdf-whole/log.vof"
make_case "$work/bdf-split" 0.05 damBreak 0.05
backward "$work/bdf-split"
first_part_digits "$work/bdf-split"
"$froude" vof -case "$work/bdf-split" > "$work/bdf-split/log.vof.1"
continue_to "$work/bdf-split" 0.1
"$froude" vof -case "$work/bdf-split" > "$work/bdf-split/log.vof.2"
grep -q "Continuing exactly from froude/0.05.h5" "$work/bdf-split/log.vof.2"
same "$work/bdf-whole" "$work/bdf-split" 0.1
