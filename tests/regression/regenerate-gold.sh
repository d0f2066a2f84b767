#!/usr/bin/env bash
# Rewrites every tutorial's gold files from a fresh run (after a deliberate change of output).
#   tests/regression/regenerate-gold.sh [froude command, default build/release/bin/froude]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
froude=${1:-$root/build/release/bin/froude}
for t in "$root"/tutorials/*/; do
    REGENERATE_GOLD=1 "$here/run_tutorial.sh" "${t%/}" "/tmp/froude-gold/$(basename "$t")" "$froude"
done
