#!/usr/bin/env bash
# Regenerates the OpenFOAM v1912 reference of the turbulent channel validation: simpleFoam on
# tutorials/channel395 as it stands (only `application` changed), its U, k, omega, nut and driving
# gradient after the tutorial's 3000 iterations, and its log. Needs OpenFOAM
# (scripts/install-deps --openfoam).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$here/../../../tutorials/channel395/"{0,constant,system} "$work/"
cd "$work"
sed -i 's/^application .*/application     simpleFoam;/' system/controlDict
set +u; source /usr/share/openfoam/etc/bashrc >/dev/null 2>&1; set -u
blockMesh > log.blockMesh
simpleFoam > log.simpleFoam 2>&1
mkdir -p "$here/reference"
for f in U k omega nut; do gzip -9nc 3000/$f > "$here/reference/$f.gz"; done
cp 3000/uniform/momentumSourceProperties "$here/reference/"
grep "Pressure gradient source" log.simpleFoam | awk "NR % 20 == 0" > "$here/reference/gradient_history.txt"  # every 10th iteration
echo "reference written to $here/reference"
