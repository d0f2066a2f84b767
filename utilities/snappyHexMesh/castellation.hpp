#pragma once
// snappyHexMesh's castellation, at the mesh's own resolution (surface refinement levels 0): the
// faces whose cell-to-cell segment crosses a meshed surface block the mesh; the cells reached from
// locationInMesh without crossing one are kept; then the cells snapping would squash (all their
// points on the new boundary, or seven of eight around a point shared by four or more such cells)
// are cut off too, as OpenFOAM does, and the exposed faces become the surfaces' patches. Faces
// crossed with both sides kept stay as baffles (two boundary faces).
#include <ostream>

#include "froude/core/mesh/poly_mesh.hpp"
#include "snappy_settings.hpp"

namespace froude::snappy {

struct CastellationReport {
    label intersected_faces = 0, reached_cells = 0, problem_cells = 0, baffles = 0;
};

/// The castellated mesh of `mesh` (its patches, then one per meshed surface region).
PolyMesh castellate(const PolyMesh& mesh, const Settings& settings, std::ostream& log, CastellationReport& report);

}  // namespace froude::snappy
