#!/usr/bin/env bash
# OpenFOAM's capillaryRise laminar tutorial (tutorials/capillaryRise, unmodified case files), to
# endTime if given.
#   make_case.sh <case dir> [endTime]
set -euo pipefail
dir=$1 end=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir"
cp -r "$here/../../../tutorials/capillaryRise" "$dir"
rm -f "$dir"/log.* "$dir"/*.png && rm -rf "$dir"/0.[0-9]* "$dir"/[1-9]* "$dir/constant/polyMesh" "$dir/froude"
cp "$dir/0/alpha.water.orig" "$dir/0/alpha.water"
if [ -n "$end" ]; then
    sed -i -E "s/^endTime[[:space:]]+[^;]+;/endTime         $end;/" "$dir/system/controlDict"
fi
