#!/usr/bin/env bash
# The channel tutorial, 20 SIMPLE iterations (a developing flow: pressure and viscous forces on
# both walls change every iteration), with the forces and forceCoeffs objects of `functions`.
#   make_case.sh <case dir>
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$1"
cp -r "$root/tutorials/channel" "$1"
sed -i "s/^endTime .*/endTime         20;/; s/^writeInterval .*/writeInterval   20;/" "$1/system/controlDict"
sed -i "/^functions/,\$d" "$1/system/controlDict"
cat "$here/functions" >> "$1/system/controlDict"
