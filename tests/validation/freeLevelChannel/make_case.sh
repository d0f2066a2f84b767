#!/usr/bin/env bash
# Uniform open-channel flow with a free level, the exact solution of which is the initial state:
# a 2-D channel 1 m long and 0.3 m high, water 0.1 m deep flowing at 0.2 m/s over a slip bottom.
# The inflow is a flow rate (variableHeightFlowRateInletVelocity, Q = U h d through the wetted part
# of the inlet), the outflow keeps the water's mean velocity (outletPhaseMeanVelocity, Umean =
# 0.2 m/s), the phase fraction on both is variableHeightFlowRate, the top is open air
# (prghTotalPressure p0 = 0, pressureInletOutletVelocity, inletOutlet). The level must stay, the
# water move uniformly. Schemes and solvers are the damBreak tutorial's.
#   make_case.sh <case dir> <endTime> [nx ny]
set -euo pipefail
dir=$1 end=$2 nx=${3:-50} ny=${4:-15}
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../../.." && pwd)/tutorials/damBreak
rm -rf "$dir"
mkdir -p "$dir/0" "$dir/constant" "$dir/system"
cp "$src/constant/transportProperties" "$src/constant/g" "$src/constant/turbulenceProperties" "$dir/constant/"
cp "$src/system/fvSchemes" "$src/system/fvSolution" "$dir/system/"
python3 - "$dir" "$end" "$nx" "$ny" <<'PY'
import sys
d, end, nx, ny = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
L, H, h, depth, U = 1.0, 0.3, 0.1, 0.02, 0.2
header = lambda cls, obj, loc: f"FoamFile\n{{\n    version 2.0;\n    format ascii;\n    class {cls};\n    location \"{loc}\";\n    object {obj};\n}}\n"
open(f"{d}/system/blockMeshDict", "w").write(header("dictionary", "blockMeshDict", "system") + f"""
vertices ((0 0 0) ({L} 0 0) ({L} {H} 0) (0 {H} 0) (0 0 {depth}) ({L} 0 {depth}) ({L} {H} {depth}) (0 {H} {depth}));
blocks (hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1));
boundary
(
    inlet {{ type patch; faces ((0 4 7 3)); }}
    outlet {{ type patch; faces ((1 2 6 5)); }}
    bottom {{ type wall; faces ((0 1 5 4)); }}
    atmosphere {{ type patch; faces ((3 7 6 2)); }}
    frontAndBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);
""")
open(f"{d}/system/controlDict", "w").write(header("dictionary", "controlDict", "system") + f"""
application interFoam;
startFrom startTime;
startTime 0;
stopAt endTime;
endTime {end};
deltaT 0.001;
writeControl adjustable;
writeInterval {end};
purgeWrite 0;
writeFormat ascii;
writePrecision 10;
writeCompression off;
timeFormat general;
timePrecision 6;
runTimeModifiable yes;
adjustTimeStep yes;
maxCo 0.5;
maxAlphaCo 0.5;
maxDeltaT 1;
""")
open(f"{d}/system/setFieldsDict", "w").write(header("dictionary", "setFieldsDict", "system") + f"""
defaultFieldValues (volScalarFieldValue alpha.water 0 volVectorFieldValue U (0 0 0));
regions
(
    boxToCell
    {{
        box (-1 -1 -1) (2 {h} 1);
        volumeFractions yes;
        fieldValues (volScalarFieldValue alpha.water 1 volVectorFieldValue U ({U} 0 0));
    }}
);
""")
Q = U * h * depth
bcs = {
    "U": ("volVectorField", "[0 1 -1 0 0 0 0]", "uniform (0 0 0)", {
        "inlet": f"type variableHeightFlowRateInletVelocity; flowRate {Q:.10g}; alpha alpha.water; value uniform (0 0 0);",
        "outlet": f"type outletPhaseMeanVelocity; Umean {U}; alpha alpha.water; value uniform (0 0 0);",
        "bottom": "type slip;",
        "atmosphere": "type pressureInletOutletVelocity; value uniform (0 0 0);"}),
    "p_rgh": ("volScalarField", "[1 -1 -2 0 0 0 0]", "uniform 0", {
        "inlet": "type fixedFluxPressure; value uniform 0;",
        "outlet": "type zeroGradient;",
        "bottom": "type fixedFluxPressure; value uniform 0;",
        "atmosphere": "type prghTotalPressure; p0 uniform 0; value uniform 0;"}),
    "alpha.water": ("volScalarField", "[0 0 0 0 0 0 0]", "uniform 0", {
        "inlet": "type variableHeightFlowRate; lowerBound 0; upperBound 1; value uniform 0;",
        "outlet": "type variableHeightFlowRate; lowerBound 0; upperBound 1; value uniform 0;",
        "bottom": "type zeroGradient;",
        "atmosphere": "type inletOutlet; inletValue uniform 0; value uniform 0;"}),
}
for name, (cls, dims, value, b) in bcs.items():
    body = "".join(f"    {p} {{ {t} }}\n" for p, t in b.items())
    open(f"{d}/0/{name}", "w").write(header(cls, name, "0") + f"\ndimensions {dims};\ninternalField {value};\nboundaryField\n{{\n{body}    frontAndBack {{ type empty; }}\n}}\n")
PY
