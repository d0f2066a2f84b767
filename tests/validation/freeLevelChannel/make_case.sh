#!/usr/bin/env bash
# Uniform open-channel flow with a free level, the exact solution of which is the initial state:
# a 2-D channel 1 m long and 0.3 m high, water 0.1 m deep flowing at 0.2 m/s over a slip bottom.
# The inflow is a flow rate (variableHeightFlowRateInletVelocity, Q = U h d through the wetted part
# of the inlet), the outflow keeps the water's mean velocity (outletPhaseMeanVelocity, Umean =
# 0.2 m/s), the phase fraction on both is variableHeightFlowRate, the top is open air
# (prghTotalPressure p0 = 0, pressureInletOutletVelocity, inletOutlet). The level must stay, the
# water move uniformly. Schemes and solvers are the damBreak tutorial's.
# With `kOmegaSST` as fifth argument the bottom is a no-slip wall and the flow turbulent: SST with
# wall functions (nutkWallFunction, kqRWallFunction, omegaWallFunction; y+ about 50 at the first
# cell), inlet turbulence intensity 5 % with a mixing length of 1 cm.
#   make_case.sh <case dir> <endTime> [nx ny [kOmegaSST]]
set -euo pipefail
dir=$1 end=$2 nx=${3:-50} ny=${4:-15} model=${5:-laminar}
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../../.." && pwd)/tutorials/damBreak
rm -rf "$dir"
mkdir -p "$dir/0" "$dir/constant" "$dir/system"
cp "$src/constant/transportProperties" "$src/constant/g" "$src/constant/turbulenceProperties" "$dir/constant/"
cp "$src/system/fvSchemes" "$src/system/fvSolution" "$dir/system/"
python3 - "$dir" "$end" "$nx" "$ny" "$model" <<'PY'
import sys
d, end, nx, ny, model = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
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
if model == "kOmegaSST":
    bcs["U"][3]["bottom"] = "type noSlip;"
    k_in, L = 1.5 * (0.05 * U) ** 2, 0.01
    omega_in = k_in ** 0.5 / (0.09 ** 0.25 * L)
    bcs["k"] = ("volScalarField", "[0 2 -2 0 0 0 0]", f"uniform {k_in:.6g}", {
        "inlet": f"type fixedValue; value uniform {k_in:.6g};",
        "outlet": "type zeroGradient;",
        "bottom": f"type kqRWallFunction; value uniform {k_in:.6g};",
        "atmosphere": f"type inletOutlet; inletValue uniform {k_in:.6g}; value uniform {k_in:.6g};"})
    bcs["omega"] = ("volScalarField", "[0 0 -1 0 0 0 0]", f"uniform {omega_in:.6g}", {
        "inlet": f"type fixedValue; value uniform {omega_in:.6g};",
        "outlet": "type zeroGradient;",
        "bottom": f"type omegaWallFunction; value uniform {omega_in:.6g};",
        "atmosphere": f"type inletOutlet; inletValue uniform {omega_in:.6g}; value uniform {omega_in:.6g};"})
    bcs["nut"] = ("volScalarField", "[0 2 -1 0 0 0 0]", "uniform 0", {
        "inlet": "type calculated; value uniform 0;",
        "outlet": "type calculated; value uniform 0;",
        "bottom": "type nutkWallFunction; value uniform 0;",
        "atmosphere": "type calculated; value uniform 0;"})
    open(f"{d}/constant/turbulenceProperties", "w").write(header("dictionary", "turbulenceProperties", "constant") +
        "\nsimulationType RAS;\nRAS\n{\n    RASModel kOmegaSST;\n    turbulence on;\n    printCoeffs on;\n}\n")
    fvs = open(f"{d}/system/fvSchemes").read()
    fvs = fvs.replace("divSchemes\n{", "divSchemes\n{\n    div(phi,k)      Gauss upwind;\n    div(phi,omega)  Gauss upwind;", 1)
    fvs += "\nwallDist\n{\n    method meshWave;\n}\n"
    open(f"{d}/system/fvSchemes", "w").write(fvs)
    fvsol = open(f"{d}/system/fvSolution").read()
    fvsol = fvsol.replace("solvers\n{", "solvers\n{\n    \"(k|omega).*\"\n    {\n        solver          smoothSolver;\n        smoother        symGaussSeidel;\n        tolerance       1e-8;\n        relTol          0;\n    }", 1)
    open(f"{d}/system/fvSolution", "w").write(fvsol)
for name, (cls, dims, value, b) in bcs.items():
    body = "".join(f"    {p} {{ {t} }}\n" for p, t in b.items())
    open(f"{d}/0/{name}", "w").write(header(cls, name, "0") + f"\ndimensions {dims};\ninternalField {value};\nboundaryField\n{{\n{body}    frontAndBack {{ type empty; }}\n}}\n")
PY
