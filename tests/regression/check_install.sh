#!/usr/bin/env bash
# `cmake --install` puts every tool, the libraries and the shipped etc files under a prefix, and
# the installed froude command runs a tutorial from there.
#   check_install.sh <build dir> <scratch dir>
set -euo pipefail
build=$1 work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" > /dev/null
for tool in froude froude-blockMesh froude-checkMesh froude-fromFoam froude-toFoam; do
    test -x "$work/prefix/bin/$tool"
done
test -s "$work/prefix/share/froude/etc/caseDicts/setConstraintTypes"
"$work/prefix/bin/froude" --help | grep -q blockMesh
mkdir -p "$work/run/tutorials" "$work/run/scripts"
cp -r "$root/tutorials/cavity" "$work/run/tutorials/"
cp "$root/scripts/tutorial-functions" "$work/run/scripts/"
FROUDE="$work/prefix/bin/froude" "$work/run/tutorials/cavity/Allrun"
test -s "$work/run/tutorials/cavity/cavity.xdmf"
echo "install tree OK: $work/prefix"
