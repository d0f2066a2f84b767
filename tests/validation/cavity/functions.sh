#!/usr/bin/env bash
# Validation: the probes and fieldMinMax function objects on the cavity against OpenFOAM v1912's
# (functions.dict appended to the tutorial's controlDict): every probe value at every time equal to
# 1e-5 (the written digits), and fieldMinMax's log lines identical.
#   functions.sh <froude command> <scratch dir>
set -euo pipefail
froude=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
rm -rf "$work"
mkdir -p "$work"
cp -r "$root/tutorials/cavity" "$work/"
cd "$work/cavity"
cat "$here/functions.dict" >> system/controlDict
"$froude" blockMesh -case . > log.blockMesh
"$froude" flow -case . -strict > log.flow
python3 - "$here/reference/probes" postProcessing/probes/0 <<'PY'
import re, sys
def rows(path):
    out = []
    for line in open(path):
        if line.startswith("#"):
            continue
        out.append([float(x) for x in re.findall(r"[-+0-9.eE]+", line)])
    return out
worst = 0.0
for field in ("p", "U"):
    ref, res = rows(f"{sys.argv[1]}/{field}"), rows(f"{sys.argv[2]}/{field}")
    if len(ref) != len(res):
        sys.exit(f"FAIL: {field}: {len(res)} rows, OpenFOAM {len(ref)}")
    for a, b in zip(ref, res):
        worst = max(worst, max(abs(x - y) for x, y in zip(a, b)))
print(f"{'PASS' if worst <= 1e-5 else 'FAIL'}: probes p, U: max |difference| = {worst:.2e} (tolerance 1e-5)")
sys.exit(0 if worst <= 1e-5 else 1)
PY
grep -E "^    (min|max)\(" log.flow > fieldMinMax.log
diff -u "$here/reference/fieldMinMax.log" fieldMinMax.log
echo "PASS: fieldMinMax log lines identical ($(wc -l < fieldMinMax.log) lines)"
