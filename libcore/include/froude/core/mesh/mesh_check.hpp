#pragma once
// Mesh statistics and quality, with OpenFOAM's checkMesh definitions and thresholds: boundary and
// cell openness (closedness), aspect ratio, face areas, cell volumes, non-orthogonality (angle
// between the owner-neighbour vector and the face normal), face pyramids, skewness (distance of
// the face centre from the owner-neighbour line, normalised), edge alignment of 1-D/2-D meshes,
// upper-triangular face order.
#include <array>
#include <string>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

struct CellShapeCounts {
    label hexahedra = 0, prisms = 0, wedges = 0, pyramids = 0, tet_wedges = 0, tetrahedra = 0, polyhedra = 0;
};

/// A check's worst value and where it occurs.
struct Worst {
    double value = 0;
    label where = -1;  ///< cell or face
};

struct MeshCheckReport {
    CellShapeCounts shapes;
    Vec3 bb_min, bb_max;
    std::array<bool, 3> solution_dirs{true, true, true};  ///< directions not removed by empty patches
    int n_solution_dirs = 3;
    Vec3 boundary_openness;
    Worst cell_openness, aspect_ratio, non_orthogonality, skewness;
    double average_non_orthogonality = 0;  ///< degrees
    label n_severe_non_orthogonal = 0;     ///< faces over 70 degrees
    label n_wrong_non_orthogonal = 0;      ///< faces over 90 degrees
    Worst min_face_area, min_volume;
    double max_face_area = 0, max_volume = 0, total_volume = 0;
    label n_negative_volumes = 0, n_wrong_pyramids = 0, n_skew_faces = 0, n_open_cells = 0, n_high_aspect = 0;
    label n_not_upper_triangular = 0, n_unused_points = 0;
    label n_misaligned_edges = 0;  ///< 1-D/2-D meshes: edges mixing solved and empty directions
    std::vector<std::string> failures;  ///< one line per failed check, naming the worst cells
    bool ok() const { return failures.empty(); }
};

/// Thresholds of OpenFOAM's checkMesh.
struct MeshCheckLimits {
    double closedness = 1e-6;
    double aspect_ratio = 1000;
    double non_orthogonality = 70;  ///< degrees: severe (a warning)
    double skewness = 4;
};

MeshCheckReport check_mesh(const PolyMesh& mesh, const MeshCheckLimits& limits = {});
/// OpenFOAM's skewness of one face: the distance of the face centre from the owner-neighbour line
/// (for a boundary face, from the owner's normal projection), over the face's size along it.
double face_skewness(const PolyMesh& mesh, label face);
/// The report as checkMesh prints it.
std::string format_check_report(const PolyMesh& mesh, const MeshCheckReport& report);

}  // namespace froude
