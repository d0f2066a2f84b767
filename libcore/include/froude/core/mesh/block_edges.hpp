#pragma once
// Curved block edges of blockMeshDict (`arc`, `polyLine`, `spline`, `line`; OpenFOAM's BSpline,
// bezier and projected edges are not implemented), each
// a curve p(lambda), lambda in [0,1], from its start vertex to its end vertex; and the division of
// an edge by OpenFOAM's grading descriptors (multi-section, geometric expansion per section).
#include <memory>
#include <vector>

#include "froude/core/types.hpp"

namespace froude {

class BlockEdge {
public:
    virtual ~BlockEdge() = default;
    virtual Vec3 position(scalar lambda) const = 0;
};

std::unique_ptr<BlockEdge> make_arc_edge(const Vec3& start, const Vec3& mid, const Vec3& end);
std::unique_ptr<BlockEdge> make_polyline_edge(std::vector<Vec3> points);  ///< start..end included
std::unique_ptr<BlockEdge> make_spline_edge(std::vector<Vec3> points);    ///< Catmull-Rom through points

/// One section of a grading: fraction of the edge length, fraction of the cells, expansion ratio
/// (last cell size / first cell size within the section).
struct GradingSection {
    scalar length_fraction = 1;
    scalar cell_fraction = 1;
    scalar expansion = 1;
};

/// Parameter values 0 = l_0 < ... < l_n = 1 of the n cells along a graded edge.
std::vector<scalar> divide_edge(const std::vector<GradingSection>& grading, label n);

}  // namespace froude
