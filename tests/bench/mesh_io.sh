#!/usr/bin/env bash
# Mesh I/O benchmark, Froude against OpenFOAM v1912 on the same 1M-cell binary mesh:
#   - builds a 100^3 hex block with OpenFOAM's blockMesh (binary), so both codes read one mesh;
#   - Froude: bench_mesh_io (read, geometry, HDF5 write) and `froude checkMesh` wall time;
#   - OpenFOAM: checkMesh wall time on the same case.
# Needs a release build and OpenFOAM (scripts/install-deps --openfoam).
#   tests/bench/mesh_io.sh [cells per direction, default 100]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
n=${1:-100}
work=/tmp/froude-bench-mesh-$n
rm -rf "$work"
mkdir -p "$work/system"
examples=/usr/share/doc/openfoam-examples/examples/incompressible/icoFoam/cavity/cavity
cp "$examples/system/fvSchemes" "$examples/system/fvSolution" "$work/system/"
sed -e 's/^writeFormat.*/writeFormat     binary;/' "$examples/system/controlDict" > "$work/system/controlDict"
cat > "$work/system/blockMeshDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks ( hex (0 1 2 3 4 5 6 7) ($n $n $n) simpleGrading (1 1 1) );
boundary ( walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );
DICT
set +u; source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true; set -u
(cd "$work" && blockMesh > log.blockMesh 2>&1)
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "mesh: $n^3 = $((n * n * n)) hex cells, binary polyMesh from OpenFOAM blockMesh"
"$root/build/release/bin/bench_mesh_io" "$work" --benchmark_format=console
t0=$(date +%s%N); (cd "$work" && checkMesh > log.of.checkMesh 2>&1); t1=$(date +%s%N)
"$root/build/release/bin/froude" checkMesh -case "$work" > "$work/log.froude.checkMesh"; t2=$(date +%s%N)
python3 -c "of, fr = ($t1 - $t0) / 1e9, ($t2 - $t1) / 1e9; print(f'checkMesh wall time: OpenFOAM {of:.2f} s, Froude {fr:.2f} s, ratio Froude/OpenFOAM {fr / of:.2f}')"
grep -h "Max skewness\|non-orthogonality Max\|Total volume" "$work/log.of.checkMesh" "$work/log.froude.checkMesh"
