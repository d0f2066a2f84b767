#!/usr/bin/env bash
# Validation (issue 8): the overset cylinder against the same domain as one conforming mesh of the same
# resolution (run.sh coarse and conforming-coarse, or full and conforming): Strouhal number and mean drag
# within 2 % of each other (and each against the literature, as run.sh checks at its tolerance: at 0.2 D
# both Strouhal numbers are about 5 % low, so only their agreement is required here).
#   compare_conforming.sh <froude command> <scratch dir> coarse|full
set -uo pipefail
froude=$1 work=$2 kind=$3
here=$(cd "$(dirname "$0")" && pwd)
conforming=$([ "$kind" = coarse ] && echo conforming-coarse || echo conforming)
"$here/run.sh" "$froude" "$work/overset" "$kind" | tee "$work.overset.log"
"$here/run.sh" "$froude" "$work/conforming" "$conforming" | tee "$work.conforming.log"
python3 - "$work.overset.log" "$work.conforming.log" <<'PY'
import re, sys
def read(path):
    text = open(path).read()
    return float(re.search(r"St = ([0-9.]+)", text).group(1)), float(re.search(r"mean Cd = ([0-9.]+)", text).group(1))
(st_o, cd_o), (st_c, cd_c) = read(sys.argv[1]), read(sys.argv[2])
d_st, d_cd = st_o / st_c - 1, cd_o / cd_c - 1
ok = abs(d_st) <= 0.02 and abs(d_cd) <= 0.02
print("%s: overset St %.4f Cd %.4f, conforming St %.4f Cd %.4f: %+.2f %% and %+.2f %% (tolerance 2 %%)"
      % ("PASS" if ok else "FAIL", st_o, cd_o, st_c, cd_c, 100 * d_st, 100 * d_cd))
sys.exit(0 if ok else 1)
PY
