#!/usr/bin/env bash
# OpenFOAM v1912 reads what Froude writes: a binary, gzip-compressed polyMesh from froude blockMesh
# (OpenFOAM's checkMesh must pass it with the same cell count), and fields written by froude toFoam
# (OpenFOAM's setFields must run on them).
#   openfoam_reads_froude.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
cp -r "$root/tutorials/damBreak" "$work/case"
cd "$work/case"
sed -i 's/^writeFormat .*/writeFormat     binary;/; s/^writeCompression .*/writeCompression on;/' system/controlDict
"$froude" blockMesh -case . > log.froude.blockMesh
test -s constant/polyMesh/faces.gz
"$froude" fromFoam -case . > log.fromFoam
rm -rf 0
"$froude" toFoam -case . > log.toFoam
set +u; source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true; set -u
checkMesh > log.checkMesh 2>&1
grep -q "cells:            2268" log.checkMesh
grep -q "Mesh OK." log.checkMesh
setFields > log.setFields 2>&1
grep -q "^End" log.setFields
echo "OpenFOAM read Froude's binary compressed mesh and its toFoam fields"
