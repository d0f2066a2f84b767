// Merging a cell's coplanar patch faces and removing straight-edge points (snappyHexMesh's
// simplification after snapping and before layers).
#include <gtest/gtest.h>

#include <cmath>

#include "froude/core/mesh/mesh_assembly.hpp"
#include "froude/core/mesh/patch_face_merge.hpp"
#include "mesh_expectations.hpp"

using namespace froude;
using froude::test::expect_valid;
using froude::test::total_volume;

namespace {

/// The unit cube as one cell whose bottom (z = 0, patch "bottom") is two faces split at x = 0.5
/// (or, bent, two faces meeting at x = 0.5 with the right one tilted up by `tilt` at x = 1);
/// the other sides are patch "sides", the front and back carrying the split point.
PolyMesh split_cube(double tilt = 0) {
    std::vector<Vec3> p{{0, 0, 0}, {1, 0, tilt}, {1, 1, tilt}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {0.5, 0, 0}, {0.5, 1, 0}};
    std::vector<Patch> patches{{"bottom", "wall", 0, 0, {}, {}}, {"sides", "wall", 0, 0, {}, {}}};
    // An empty mesh with the two patches to assemble against (only its patches and zones are used).
    const PolyMesh shape(p, {0}, {}, {}, {}, patches);
    MeshAssembly a;
    a.add_face(std::vector<label>{0, 3, 9, 8}, 0, -1, 0, -1);  // bottom left, out of the cell (-z)
    a.add_face(std::vector<label>{8, 9, 2, 1}, 0, -1, 0, -1);  // bottom right
    a.add_face(std::vector<label>{4, 5, 6, 7}, 0, -1, 1, -1);  // top
    a.add_face(std::vector<label>{0, 8, 1, 5, 4}, 0, -1, 1, -1);  // front (y = 0)
    a.add_face(std::vector<label>{3, 7, 6, 2, 9}, 0, -1, 1, -1);  // back (y = 1)
    a.add_face(std::vector<label>{0, 4, 7, 3}, 0, -1, 1, -1);  // x = 0
    a.add_face(std::vector<label>{1, 2, 6, 5}, 0, -1, 1, -1);  // x = 1
    return a.assemble(shape, p, std::vector<label>{0}).mesh;
}

}  // namespace

TEST(PatchFaceMerge, TwoCoplanarFacesOfACellBecomeOneAndTheSplitPointsGo) {
    const PolyMesh m = split_cube();
    test::expect_closed_cells(m);
    PatchFaceMergeReport r;
    const std::vector<char> bottom_only{1, 0};
    const PolyMesh merged = merge_patch_faces(m, bottom_only, std::cos(45 * M_PI / 180), std::cos(45 * M_PI / 180), MotionQualityLimits{}, r);
    EXPECT_EQ(r.merged_sets, 1);
    EXPECT_EQ(r.faces_removed, 1);
    EXPECT_EQ(merged.n_faces(), 6);
    EXPECT_EQ(merged.patches()[0].size, 1);
    EXPECT_EQ(merged.face(merged.patches()[0].start).size(), 6U);  // the split points still on its edges
    test::expect_closed_cells(merged);
    // The split points are now on two edges each, in a straight line: they go.
    PatchFaceMergeReport q;
    const PolyMesh simple = remove_straight_edge_points(merged, std::cos(45 * M_PI / 180), MotionQualityLimits{}, q);
    EXPECT_EQ(q.points_removed, 2);
    EXPECT_EQ(simple.n_points(), 8);
    for (label f = 0; f < simple.n_faces(); ++f) EXPECT_EQ(simple.face(f).size(), 4U) << "face " << f;
    expect_valid(simple);
    EXPECT_NEAR(total_volume(simple), 1.0, 1e-12);
}

TEST(PatchFaceMerge, FacesAtAnAngleAboveTheLimitStaySeparate) {
    // The right half tilted by 50 degrees (rises 0.6 over 0.5): beyond a 45-degree limit, within 60.
    const PolyMesh m = split_cube(0.5 * std::tan(50 * M_PI / 180));
    PatchFaceMergeReport r;
    const std::vector<char> bottom_only{1, 0};
    EXPECT_EQ(merge_patch_faces(m, bottom_only, std::cos(45 * M_PI / 180), 0, MotionQualityLimits{}, r).n_faces(), 7);
    EXPECT_EQ(r.merged_sets, 0);
    PatchFaceMergeReport r60;
    EXPECT_EQ(merge_patch_faces(m, bottom_only, std::cos(60 * M_PI / 180), 0, MotionQualityLimits{}, r60).n_faces(), 6);
    EXPECT_EQ(r60.merged_sets, 1);
    // On a patch not flagged nothing merges.
    PatchFaceMergeReport none;
    EXPECT_EQ(merge_patch_faces(m, std::vector<char>{0, 1}, std::cos(60 * M_PI / 180), 0, MotionQualityLimits{}, none).n_faces(), 7);
}
