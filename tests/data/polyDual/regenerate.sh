#!/usr/bin/env bash
# Regenerates constant/polyMesh with OpenFOAM v1912 (scripts/install-deps --openfoam): the
# lid-driven cube of system/blockMeshDict (6^3 hexahedra) turned into its dual by polyDualMesh:
# 343 cells, 156 of them polyhedra (6- and 8-faced cells along the walls and edges).
set -euo pipefail
cd "$(dirname "$0")"
set +u; source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true; set -u
rm -rf constant/polyMesh
blockMesh > /dev/null
polyDualMesh 80 -overwrite > /dev/null
rm -f constant/polyMesh/cellZones constant/polyMesh/faceZones constant/polyMesh/pointZones
