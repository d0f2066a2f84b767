#pragma once
// Expectations on a mesh made by a mesh-changing operation (refinement, layers), shared by the tests.
#include <gtest/gtest.h>

#include <vector>

#include "froude/core/mesh/mesh_check.hpp"
#include "froude/core/mesh/poly_mesh.hpp"

namespace froude::test {

inline scalar total_volume(const PolyMesh& m) {
    scalar v = 0;
    for (const scalar x : m.cell_volumes()) v += x;
    return v;
}

/// Every cell closed: its outward face area vectors sum to zero.
inline void expect_closed_cells(const PolyMesh& m) {
    std::vector<Vec3> sum(static_cast<std::size_t>(m.n_cells()));
    for (label f = 0; f < m.n_faces(); ++f) {
        const Vec3 S = m.face_areas()[static_cast<std::size_t>(f)];
        sum[static_cast<std::size_t>(m.owner()[static_cast<std::size_t>(f)])] += S;
        if (f < m.n_internal_faces()) sum[static_cast<std::size_t>(m.neighbour()[static_cast<std::size_t>(f)])] -= S;
    }
    for (label c = 0; c < m.n_cells(); ++c) ASSERT_LT(mag(sum[static_cast<std::size_t>(c)]), 1e-12) << "cell " << c << " is open";
}

/// Closed cells, and the mesh passes checkMesh with its faces upper-triangular and every point used.
inline void expect_valid(const PolyMesh& m) {
    expect_closed_cells(m);
    const MeshCheckReport r = check_mesh(m);
    EXPECT_TRUE(r.ok()) << format_check_report(m, r);
    EXPECT_EQ(r.n_not_upper_triangular, 0);
    EXPECT_EQ(r.n_unused_points, 0);
}

}  // namespace froude::test
