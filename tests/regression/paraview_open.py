"""Opens a Froude XDMF file in ParaView's XDMF3 reader (run with pvpython) and checks what ParaView
sees: the cell count of the XDMF index, the field arrays of the first time (of a temporal collection: the first time step), and the total cell
volume computed by ParaView from the polyhedra against the volume checkMesh reported (relative
tolerance 1e-5: checkMesh prints six significant digits). Exits non-zero on any mismatch."""
import pathlib
import re
import sys
import xml.etree.ElementTree as ET

from paraview import servermanager
from paraview.simple import CellSize, IntegrateVariables, Xdmf3ReaderS

xdmf = pathlib.Path(sys.argv[1])
tree = ET.parse(xdmf)
n_cells = int(tree.find(".//Topology").get("NumberOfElements"))
# The fields of the first time (later times may hold more: a solver writes derived fields, such as
# the two-phase solver's p, that the initial time lacks).
first = next((g for g in tree.iter("Grid") if g.get("GridType") == "Uniform"), tree.getroot())
fields = sorted({a.get("Name") for a in first.iter("Attribute")})
log = (xdmf.parent / "log.checkMesh").read_text()
volume = float(re.search(r"Total volume = (\d+(?:\.\d+)?(?:e[-+]?\d+)?)", log).group(1))

reader = Xdmf3ReaderS(FileName=[str(xdmf.resolve())])
# A temporal collection must be asked for one of its times (ParaView returns an empty grid otherwise).
t0 = reader.TimestepValues[0] if reader.TimestepValues else 0.0
reader.UpdatePipeline(t0)
data = servermanager.Fetch(reader)
block = data.GetBlock(0) if data.IsA("vtkMultiBlockDataSet") else data
failures = []
if block.GetNumberOfCells() != n_cells:
    failures.append(f"ParaView reads {block.GetNumberOfCells()} cells, the XDMF has {n_cells}")
arrays = sorted(block.GetCellData().GetArrayName(i) for i in range(block.GetCellData().GetNumberOfArrays()))
if arrays != fields:
    failures.append(f"ParaView reads cell arrays {arrays}, the XDMF has {fields}")
sizes = IntegrateVariables(Input=CellSize(Input=reader, ComputeVolume=1))
sizes.UpdatePipeline(t0)
integrated = servermanager.Fetch(sizes)
paraview_volume = integrated.GetCellData().GetArray("Volume").GetValue(0)
if abs(paraview_volume - volume) > 1e-5 * abs(volume):  # checkMesh prints 6 digits
    failures.append(f"ParaView's total cell volume {paraview_volume!r} differs from checkMesh's {volume!r}")
print(f"{xdmf.name}: {block.GetNumberOfCells()} cells, arrays {arrays}, volume {paraview_volume!r} (checkMesh {volume!r})")
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
