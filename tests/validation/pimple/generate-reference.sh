#!/usr/bin/env bash
# Regenerates the OpenFOAM reference of the PIMPLE comparison: pimpleFoam v1912 on make_case.sh's
# case. Writes reference/0.4/{U,p} and log.pimpleFoam.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ -f /usr/share/openfoam/etc/bashrc ] || { echo "OpenFOAM is not installed: scripts/install-deps --openfoam" >&2; exit 1; }
set +u; . /usr/share/openfoam/etc/bashrc > /dev/null 2>&1 || true; set -u
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$here/make_case.sh" "$work/case" blockMesh
(cd "$work/case" && pimpleFoam > log.pimpleFoam 2>&1)
rm -rf "$here/reference"
mkdir -p "$here/reference/0.4"
cp "$work/case/0.4/U" "$work/case/0.4/p" "$here/reference/0.4/"
cp "$work/case/log.pimpleFoam" "$here/reference/"
echo "reference written ($(grep -m1 '^Build' "$work/case/log.pimpleFoam"))"
