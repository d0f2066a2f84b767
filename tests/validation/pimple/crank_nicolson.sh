#!/usr/bin/env bash
# Validation (on demand): make_case.sh's PIMPLE case with CrankNicolson 0.9 in time, Froude `flow`
# against OpenFOAM v1912 pimpleFoam (reference/CrankNicolson from generate-reference.sh), U and p at
# t = 0.4 equal to 1e-8, with `CrankNicolsonVariant OpenFOAM-v1912;` in ddtSchemes (the two ways
# v1912's scheme departs from the formula: libcore ddt_scheme.hpp). The default variant
# (`consistent`, the scheme as written) is run too and its difference printed, not checked.
#   crank_nicolson.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
ref=$here/reference/CrankNicolson
"$here/make_case.sh" "$work/cn" CrankNicolson "$froude" blockMesh -case .
cp -r "$work/cn" "$work/cn-consistent"
python3 - "$work/cn/system/fvSchemes" <<'PY'
import sys
path = sys.argv[1]
s = open(path).read()
old = "default CrankNicolson 0.9;"
assert old in s, "make_case.sh's ddtSchemes changed"
open(path, "w").write(s.replace(old, old + "\n    CrankNicolsonVariant OpenFOAM-v1912;", 1))
PY
"$froude" flow -case "$work/cn" -strict > "$work/cn/log.flow"
"$froude" flow -case "$work/cn-consistent" -strict > "$work/cn-consistent/log.flow"
echo "CrankNicolson 0.9, the default variant (consistent), not checked:"
python3 "$here/../compare_fields.py" "$ref/0.4/U" "$work/cn-consistent/0.4/U" 1 | sed 's/^PASS: /measured: /; s/, tolerance 1:/:/'
echo "CrankNicolson 0.9, CrankNicolsonVariant OpenFOAM-v1912:"
python3 "$here/../compare_fields.py" "$ref/0.4/U" "$work/cn/0.4/U" 1e-8
python3 "$here/../compare_fields.py" "$ref/0.4/p" "$work/cn/0.4/p" 1e-8
