#!/usr/bin/env bash
# Regenerates reference/: OpenFOAM v1912's surfaceFeatureExtract on the KCS hull (tutorials/kcsMesh/constant/triSurface)
# and on the DTCHull tutorial's DTC-scaled.stl.gz with its own dictionary; the .eMesh files and the
# counts of its log. Needs the openfoam and openfoam-examples packages.
#   openfoam.sh <scratch dir>
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
work=$1
tutorial=/usr/share/doc/openfoam-examples/examples/multiphase/interFoam/RAS/DTCHull
rm -rf "$work"
for c in kcs dtc; do
    mkdir -p "$work/$c/constant/triSurface"
    cp -r "$here/$c/system" "$work/$c/"
    cp "$tutorial/system/controlDict" "$tutorial/system/fvSchemes" "$tutorial/system/fvSolution" "$work/$c/system/"
done
cp "$root/tutorials/kcsMesh/constant/triSurface/kcs_fullscale_barehull_shipbuilder.stl" "$work/kcs/constant/triSurface/KCS.stl"
cp /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz "$work/dtc/constant/triSurface/"
set +u
source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true
set -u
echo "surface,triangles,vertices,points,edges,external,internal,open,multiple" > "$here/reference/openfoam-v1912-counts.csv"
for c in kcs dtc; do
    (cd "$work/$c" && surfaceFeatureExtract > log.surfaceFeatureExtract 2>&1)
    cp "$work/$c"/constant/triSurface/*.eMesh "$here/reference/"
    python3 "$here/counts.py" "$c" "$work/$c/log.surfaceFeatureExtract" >> "$here/reference/openfoam-v1912-counts.csv"
done
