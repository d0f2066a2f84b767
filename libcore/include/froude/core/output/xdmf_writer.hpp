#pragma once
// Froude's native output: per written time one HDF5 file (<case>/froude/<time>.h5) with every
// field's cell and patch values, plus <case>/froude/mesh.h5 with the mesh as XDMF polyhedra, and
// an XDMF index <case>/<case>.xdmf (a temporal collection) that ParaView opens. Every file is
// written to a temporary name and renamed, so a crash never leaves a half-written time.
#include <filesystem>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"
#include "froude/core/output/field_data.hpp"

namespace froude {

namespace fs = std::filesystem;

/// Directory of Froude's HDF5 output inside a case.
fs::path output_dir(const fs::path& case_root);

/// Writes froude/mesh.h5 and (if no time has been written yet) an XDMF index showing the mesh.
/// Returns the XDMF path.
fs::path write_mesh_xdmf(const PolyMesh& mesh, const fs::path& case_root);

/// Writes froude/<time>.h5 atomically and rewrites the XDMF index over every time present.
fs::path write_time_h5(const PolyMesh& mesh, const fs::path& case_root, const TimeData& data);

/// Reads back a time file written by write_time_h5 (for restart and toFoam).
TimeData read_time_h5(const fs::path& file);

/// Time files present in froude/, in increasing time.
std::vector<std::pair<double, fs::path>> list_time_h5(const fs::path& case_root);

}  // namespace froude
