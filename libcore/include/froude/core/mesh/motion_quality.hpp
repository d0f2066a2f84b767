#pragma once
// The quality criteria snappyHexMesh's meshQualityControls (meshQualityDict) apply while a mesh
// moves: faces in error by non-orthogonality, face-pyramid volume, face-decomposition tet quality,
// concavity, skewness (internal, boundary), interpolation weight, neighbour volume ratio, twist
// and cell determinant; negative thresholds switch a check off, as in OpenFOAM.
#include <array>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

struct MotionQualityLimits {
    double max_non_ortho = 65;           ///< degrees
    double min_vol = 1e-13;              ///< face pyramid volume
    double min_tet_quality = 1e-30;
    double max_concave = 80;             ///< degrees
    double max_internal_skewness = 4, max_boundary_skewness = 20;
    double min_face_weight = 0.05;
    double min_vol_ratio = 0.01;
    double min_twist = 0.05;
    double min_determinant = 0.001;
    double min_area = -1;
    double error_reduction = 0.75;       ///< a moving mesh's displacement scale in error regions
    int n_smooth_scale = 4;
};

/// meshQualityControls' keys (maxNonOrtho, minVol, ...), the `relaxed` sub-dictionary aside.
MotionQualityLimits read_motion_quality(const Dict& d);
/// The same limits with the `relaxed` sub-dictionary's keys over them (what layer addition uses
/// after nRelaxedIter iterations); the plain limits if there is none.
MotionQualityLimits read_relaxed_motion_quality(const Dict& d);

enum QualityCheck { kNonOrtho, kPyramid, kTetQuality, kConcave, kSkewness, kWeight, kVolRatio, kTwist, kDeterminant, kArea, kQualityChecks };

struct FacesInError {
    std::vector<label> faces;  ///< sorted
    std::array<label, kQualityChecks> count{};
};

/// The faces of `mesh` failing `limits` on its current geometry (a face failing several checks
/// is listed once, counted in each); only the faces flagged in `only` if that is given (one flag
/// per face: a moving mesh checks the faces of the cells that moved).
FacesInError faces_in_error(const PolyMesh& mesh, const MotionQualityLimits& limits, const std::vector<char>* only = nullptr);
/// "    non-orthogonality > 70  degrees : 0" lines, as snappyHexMesh prints them.
std::string format_faces_in_error(const FacesInError& e, const MotionQualityLimits& limits);

}  // namespace froude
