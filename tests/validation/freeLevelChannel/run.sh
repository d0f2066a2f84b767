#!/usr/bin/env bash
# Validation: uniform flow in an open channel with a free level (make_case.sh), Froude `vof`, the
# exact solution being the initial state:
#   - after 10 s (two flow-throughs) the water level, per column of cells, within 1 mm (1 %) of
#     0.1 m; the water's velocity within 2 % of 0.2 m/s (streamwise) and 1 % of it (vertical); the
#     water volume within 1e-3 of the initial one;
#   - on 2 ranks side by side (inlet on one, outlet on the other: the patch sums of the inflow and
#     outflow conditions cross processors), the fields at 1 s equal the serial run's to 1e-8. The
#     difference sits in the cells just above the surface and grows from the solvers' round-off
#     (1e-14 after the first step) through MULES' switches: 8e-9 of max |U| at 1 s, 1.1e-8 at 2 s.
#   run.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work"
mkdir -p "$work"
status=0
run_case() {  # run_case <dir> <endTime>
    "$here/make_case.sh" "$1" "$2"
    "$froude" blockMesh -case "$1" > "$1/log.blockMesh"
    "$froude" setFields -case "$1" > "$1/log.setFields"
}
run_case "$work/serial" 10
"$froude" vof -case "$work/serial" -strict > "$work/serial/log.vof"
python3 - "$work/serial" <<'PY' || status=1
import re, sys
d = sys.argv[1]
def internal(path, vec=False):
    s = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*\d+\s*\(", s)
    body = s[m.end():s.index("\n)", m.end())]
    if vec:
        return [tuple(map(float, t.split())) for t in re.findall(r"\(([^()]*)\)", body)]
    return [float(x) for x in body.split()]
alpha, U = internal(f"{d}/10/alpha.water"), internal(f"{d}/10/U", True)
nx, ny, dy = 50, 15, 0.02
levels = [sum(alpha[j * nx + i] for j in range(ny)) * dy for i in range(nx)]
water = [U[c] for c in range(len(alpha)) if alpha[c] > 0.99]
dlevel = max(abs(h - 0.1) for h in levels)
dux = max(abs(u[0] - 0.2) for u in water) / 0.2
duy = max(abs(u[1]) for u in water) / 0.2
vol = max(abs(float(m.group(1))) for m in (re.search(r"relative change since the start = (\S+)", l) for l in open(f"{d}/log.vof")) if m)
print(f"level: max |h - 0.1 m| = {dlevel:.3g} m (tolerance 1e-3); water velocity: max |Ux - 0.2|/0.2 = {dux:.3g} (0.02), "
      f"max |Uy|/0.2 = {duy:.3g} (0.01); volume change {vol:.3g} (1e-3)")
sys.exit(0 if dlevel < 1e-3 and dux < 0.02 and duy < 0.01 and vol < 1e-3 else "FAIL")
PY
# Serial and parallel to 1 s, tolerances tightened so that the two differ by round-off only.
tight() { sed -i -e "s/^writePrecision .*/writePrecision 17;/" "$1/system/controlDict"; sed -i -e 's/^\(\s*tolerance\s\+\).*;/\11e-14;/' -e 's/^\(\s*relTol\s\+\).*;/\10;/' "$1/system/fvSolution"; }
run_case "$work/serial2" 1
tight "$work/serial2"
"$froude" vof -case "$work/serial2" > "$work/serial2/log.vof"
run_case "$work/np2" 1
tight "$work/np2"
cat > "$work/np2/system/decomposeParDict" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method simple;
coeffs { n (2 1 1); }
DICT
"$froude" decomposePar -case "$work/np2" > "$work/np2/log.decomposePar"
mpirun --oversubscribe -np 2 "$froude" vof -case "$work/np2" -parallel > "$work/np2/log.vof" 2>&1 || { echo "FAIL: the parallel run failed"; tail -5 "$work/np2/log.vof"; exit 1; }
"$froude" reconstructPar -case "$work/np2" -latestTime > "$work/np2/log.reconstructPar"
python3 "$here/../parallel/compare_fields.py" "$work/np2" "$work/serial2" 1 1e-8 U p_rgh alpha.water || status=1
[ $status -eq 0 ] && echo PASS || echo FAIL
exit $status
