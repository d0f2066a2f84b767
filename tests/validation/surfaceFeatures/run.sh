#!/usr/bin/env bash
# Validation (issue 10): surfaceFeatureExtract against OpenFOAM v1912 (reference/ from openfoam.sh):
# the KCS hull (tutorials/kcsMesh/constant/triSurface: 2 open and 1 non-manifold edge) or the DTCHull tutorial's
# DTC-scaled.stl.gz with its dictionary unmodified (from the openfoam-examples package). Counts
# equal, and the same edges.
#   run.sh <froude command> <scratch dir> kcs|dtc
set -euo pipefail
froude=$1 work=$2 which=$3
here=$(cd "$(dirname "$0")" && pwd)
py=python3   # numpy: Debian's python3 (scripts/install-deps)
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
root=$(cd "$here/../../.." && pwd)
rm -rf "$work" && mkdir -p "$work/constant/triSurface" && cp -r "$here/$which/system" "$work/"
case $which in
    kcs) cp "$root/tutorials/kcsMesh/constant/triSurface/kcs_fullscale_barehull_shipbuilder.stl" "$work/constant/triSurface/KCS.stl"; name=KCS ;;
    dtc) cp /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz "$work/constant/triSurface/"; name=DTC-scaled ;;
esac
"$froude" surfaceFeatureExtract -case "$work" > "$work/log.surfaceFeatureExtract"
"$py" "$here/compare.py" "$which" "$work/log.surfaceFeatureExtract" "$work/constant/triSurface/$name.eMesh" \
    "$here/reference/$name.eMesh" "$here/reference/openfoam-v1912-counts.csv"
