// Cell selections by region (setFields' topoSet sources) and the volume of cells inside half-spaces.
#include <gtest/gtest.h>

#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/cell_clipping.hpp"
#include "froude/core/mesh/cell_sources.hpp"

using namespace froude;

namespace {

/// The unit cube on n^3 cells, graded (cells of different sizes) unless n is 1.
PolyMesh cube(int n, double grading) {
    const std::string N = std::to_string(n), G = std::to_string(grading);
    return block_mesh(parse_dictionary(R"(
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks ( hex (0 1 2 3 4 5 6 7) ()" + N + " " + N + " " + N + ") simpleGrading (" + G + " " + G + " " + G + R"() );
boundary ( walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );
)", "blockMeshDict"));
}

scalar clipped_total(const PolyMesh& m, const std::vector<HalfSpace>& region) {
    scalar v = 0;
    for (label c = 0; c < m.n_cells(); ++c) v += clipped_volume(m, c, region);
    return v;
}

std::unique_ptr<CellSource> source(const std::string& type, const std::string& body) {
    static CellSourceRegistry r("cell source");
    if (r.names().empty()) register_cell_sources(r);
    static std::vector<Dict> keep;
    keep.push_back(parse_dictionary(body, "setFieldsDict"));
    return r.create(type, *keep.back().find(keep.back().keys().front()), keep.back());
}

}  // namespace

TEST(CellClipping, AxisPlaneCutsTheExactVolume) {
    const PolyMesh m = cube(5, 3.0);
    EXPECT_NEAR(clipped_total(m, {{Vec3{1, 0, 0}, 0.37}}), 0.37, 1e-14);
    EXPECT_NEAR(clipped_total(m, {{Vec3{0, 0, -1}, -0.8}}), 0.2, 1e-14);  // z >= 0.8
    EXPECT_NEAR(clipped_total(m, {{Vec3{1, 0, 0}, 2.0}}), 1.0, 1e-14);    // the whole cube
    EXPECT_NEAR(clipped_total(m, {{Vec3{1, 0, 0}, -1.0}}), 0.0, 1e-14);   // nothing
}

TEST(CellClipping, ObliquePlanesGiveTheSameVolumeOnAnyMesh) {
    // A corner cut x + y + z <= 1 of the unit cube is the tetrahedron of volume 1/6; and the sum
    // over a graded 5^3 mesh of an oblique two-plane region equals the single cell's.
    EXPECT_NEAR(clipped_total(cube(4, 2.0), {{Vec3{1, 1, 1}, 1.0}}), 1.0 / 6.0, 1e-14);
    const std::vector<HalfSpace> wedge{{Vec3{1, 2, 0.5}, 1.2}, {Vec3{-0.3, 1, -1}, 0.1}};
    EXPECT_NEAR(clipped_total(cube(5, 3.0), wedge), clipped_total(cube(1, 1.0), wedge), 1e-13);
}

TEST(CellSources, SelectByCentreAndBoxFractionsSumToTheBoxVolume) {
    const PolyMesh m = cube(5, 1.0);  // cell centres at 0.1, 0.3, ..., 0.9
    const auto box = source("boxToCell", "box (0 0 0) (0.4 1 0.35);");
    EXPECT_EQ(box->select(m).size(), 2u * 5u * 2u);  // x in {0.1, 0.3}, all y, z in {0.1, 0.3}
    const auto f = box->volume_fractions(m);
    scalar v = 0;
    for (std::size_t c = 0; c < f.size(); ++c) v += f[c] * m.cell_volumes()[c];
    EXPECT_NEAR(v, 0.4 * 0.35, 1e-14);
    EXPECT_EQ(source("sphereToCell", "centre (0.5 0.5 0.5); radius 0.25;")->select(m).size(), 7u);  // the centre cell and its six neighbours
    EXPECT_EQ(source("cylinderToCell", "p1 (0.5 0.5 0); p2 (0.5 0.5 1); radius 0.15;")->select(m).size(), 5u);
    EXPECT_TRUE(source("boxToCell", "boxes ((0 0 0) (0.2 0.2 0.2) (0.8 0.8 0.8) (1 1 1));")->half_spaces().empty());
    EXPECT_THROW(source("boxToCell", "box (1 0 0) (0 1 1);"), InputError);
    EXPECT_THROW(source("sphereToCell", "centre (0 0 0); radius 0;"), InputError);
}
