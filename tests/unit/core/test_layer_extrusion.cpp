// Inserting prism layers under boundary faces (snappyHexMesh's layer insertion).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>

#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/layer_extrusion.hpp"
#include "mesh_expectations.hpp"

using namespace froude;
using froude::test::expect_closed_cells;
using froude::test::expect_valid;
using froude::test::total_volume;

namespace {

/// A 2 x 1 x 1 box of 4 x 2 x 2 cells: wall "bottom" (z = 0), "top", symmetry planes round the sides.
PolyMesh box() {
    std::ostringstream s;
    s << "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0) (0 0 1) (2 0 1) (2 1 1) (0 1 1));\n"
      << "blocks ( hex (0 1 2 3 4 5 6 7) (4 2 2) simpleGrading (1 1 1) );\n"
      << "boundary ( bottom { type wall; faces ((0 3 2 1)); } top { type patch; faces ((4 5 6 7)); }\n"
      << "  sides { type symmetryPlane; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); } );\n";
    return block_mesh(parse_dictionary(s.str(), "blockMeshDict"));
}

/// The bottom patch's points lifted by `t` (those with `layers` > 0), as the shrinking leaves them,
/// with their wall positions and `layers` layers each (ratio `r`).
std::pair<PolyMesh, LayerExtrusion> lifted(const std::function<int(const Vec3&)>& layers, scalar t, scalar r) {
    PolyMesh m = box();
    const Patch& bottom = m.patches()[static_cast<std::size_t>(m.find_patch("bottom"))];
    LayerExtrusion x;
    x.point_layers.assign(static_cast<std::size_t>(m.n_points()), 0);
    x.wall.assign(m.points().begin(), m.points().end());
    x.expansion.assign(static_cast<std::size_t>(m.n_points()), r);
    std::vector<Vec3> moved(m.points().begin(), m.points().end());
    for (label f = bottom.start; f < bottom.start + bottom.size; ++f) {
        x.faces.push_back(f);
        for (const label p : m.face(f)) {
            const std::size_t q = static_cast<std::size_t>(p);
            x.point_layers[q] = layers(x.wall[q]);
            if (x.point_layers[q] > 0) moved[q] = x.wall[q] + Vec3{0, 0, t};
        }
    }
    m.move_points(moved);
    return {std::move(m), std::move(x)};
}

}  // namespace

TEST(LayerExtrusion, ThreeLayersUnderAWallWithTheirSidesOnTheSymmetryPlanes) {
    auto [m, x] = lifted([](const Vec3&) { return 3; }, 0.2, 1.5);
    const LayeredMesh r = add_layers(m, x);
    EXPECT_EQ(r.mesh.n_cells(), 16 + 8 * 3);
    EXPECT_EQ(r.mesh.n_points(), 45 + 15 * 3);
    expect_valid(r.mesh);
    EXPECT_NEAR(total_volume(r.mesh), 2.0, 1e-12);
    const auto& patches = r.mesh.patches();
    EXPECT_EQ(patches[static_cast<std::size_t>(r.mesh.find_patch("bottom"))].size, 8);
    // 12 rim edges of the bottom, each with a side face per layer, on the symmetry planes.
    EXPECT_EQ(patches[static_cast<std::size_t>(r.mesh.find_patch("sides"))].size, 24 + 12 * 3);
    // The wall is where it was and the layers grow by 1.5 from it: 0.2 / (1 + 1.5 + 2.25) first.
    const scalar t1 = 0.2 / 4.75;
    std::vector<scalar> heights;
    for (std::size_t c = 0; c < r.layer.size(); ++c) {
        if (r.layer_face[c] < 0) continue;
        EXPECT_EQ(r.cell_map[c], m.owner()[static_cast<std::size_t>(r.layer_face[c])]) << "a layer cell maps to the cell it was added under";
        const scalar h = r.mesh.cell_volumes()[c] / 0.25;  // each bottom face is 0.5 x 0.5
        EXPECT_NEAR(h, t1 * std::pow(1.5, r.layer[c] - 1), 1e-12) << "layer " << r.layer[c];
    }
    const Patch& bottom = patches[static_cast<std::size_t>(r.mesh.find_patch("bottom"))];
    for (label f = bottom.start; f < bottom.start + bottom.size; ++f) {
        EXPECT_NEAR(r.mesh.face_centres()[static_cast<std::size_t>(f)][2], 0.0, 1e-15);
        EXPECT_EQ(r.face_map[static_cast<std::size_t>(f)] >= 0, true) << "the wall face comes from the extruded face";
    }
}

TEST(LayerExtrusion, LayersEndInWedgesWherePointsHaveNone) {
    // No layers along x = 0 (those points stay on the wall): the first row of stacks collapses there.
    auto [m, x] = lifted([](const Vec3& p) { return p[0] < 1e-12 ? 0 : 2; }, 0.2, 1.0);
    const LayeredMesh r = add_layers(m, x);
    EXPECT_EQ(r.mesh.n_cells(), 16 + 8 * 2);
    expect_closed_cells(r.mesh);
    EXPECT_NEAR(total_volume(r.mesh), 2.0, 1e-12);
    for (std::size_t c = 0; c < r.layer.size(); ++c) {
        if (r.layer_face[c] < 0) continue;
        EXPECT_GT(r.mesh.cell_volumes()[c], 0) << "cell " << c;
    }
    // The cells of the first row are wedges: five faces (two triangles); the others have six.
    const auto co = r.mesh.cell_face_offsets();
    int wedges = 0;
    for (std::size_t c = 0; c < r.layer.size(); ++c) {
        if (r.layer_face[c] >= 0 && co[c + 1] - co[c] == 5) ++wedges;
    }
    EXPECT_EQ(wedges, 2 * 2);  // two faces along x = 0, two layers each
}

TEST(LayerExtrusion, FacesWithoutLayeredPointsStayAsTheyAre) {
    auto [m, x] = lifted([](const Vec3&) { return 0; }, 0.0, 1.0);
    const LayeredMesh r = add_layers(m, x);
    EXPECT_EQ(r.mesh.n_cells(), 16);
    EXPECT_EQ(r.mesh.n_faces(), m.n_faces());
    expect_valid(r.mesh);
}

TEST(LayerExtrusion, CellsBesideTheLayersWrapRoundTheirEnd) {
    // Layers under the right half only (x > 1), with a point at their end (x = 1, y = 0.5) lifted
    // too: the two faces beside it are not extruded, keep to the wall and their cells wrap round.
    auto [m, x] = lifted([](const Vec3& p) { return p[0] > 1 - 1e-12 && std::abs(p[1] - 0.5) < 1e-12 ? 2 : 0; }, 0.2, 1.0);
    std::vector<label> right;
    for (const label f : x.faces) {
        if (m.face_centres()[static_cast<std::size_t>(f)][0] > 1) right.push_back(f);
    }
    x.faces = right;
    x.wrap_patches.assign(m.patches().size(), 0);
    x.wrap_patches[static_cast<std::size_t>(m.find_patch("bottom"))] = 1;
    const LayeredMesh r = add_layers(m, x);
    EXPECT_EQ(r.mesh.n_cells(), 16 + 4 * 2);
    EXPECT_EQ(r.wrapped.size(), 2U);
    expect_closed_cells(r.mesh);
    EXPECT_NEAR(total_volume(r.mesh), 2.0, 1e-12);
    for (const scalar v : r.mesh.cell_volumes()) EXPECT_GT(v, 0);
    // The wall is still the plane z = 0, all of it in the bottom patch.
    const Patch& bottom = r.mesh.patches()[static_cast<std::size_t>(r.mesh.find_patch("bottom"))];
    scalar area = 0;
    for (label f = bottom.start; f < bottom.start + bottom.size; ++f) {
        area += r.mesh.face_mag_areas()[static_cast<std::size_t>(f)];
        for (const label p : r.mesh.face(f)) EXPECT_NEAR(r.mesh.points()[static_cast<std::size_t>(p)][2], 0.0, 1e-15);
    }
    EXPECT_NEAR(area, 2.0, 1e-12);
}
