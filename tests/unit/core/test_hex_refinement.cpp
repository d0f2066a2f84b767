// Splitting hexahedra (refineMesh's engine) and topoSet's actions on sets and zones.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/hex_refinement.hpp"
#include "froude/core/mesh/mesh_check.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/mesh/topo_set.hpp"
#include "mesh_expectations.hpp"
#include "test_helpers.hpp"

using namespace froude;
using froude::test::expect_valid;
using froude::test::total_volume;

namespace {

/// A box of nx x ny x nz cells, graded in x, with a cellZone "all" and one patch per side.
PolyMesh box(int nx, int ny, int nz, double grading = 1) {
    std::ostringstream s;
    s << "vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0) (0 0 1) (2 0 1) (2 1 1) (0 1 1));\n"
      << "blocks ( hex (0 1 2 3 4 5 6 7) all (" << nx << " " << ny << " " << nz << ") simpleGrading (" << grading << " 1 1) );\n"
      << "boundary ( xmin { type patch; faces ((0 4 7 3)); } xmax { type patch; faces ((1 2 6 5)); }\n"
      << "  rest { type wall; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );\n";
    return block_mesh(parse_dictionary(s.str(), "blockMeshDict"));
}

const std::vector<Vec3> kXY{{1, 0, 0}, {0, 1, 0}};
const std::vector<Vec3> kXYZ{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

}  // namespace

TEST(HexRefinement, OneCellIntoEightHexahedra) {
    const PolyMesh m = box(1, 1, 1);
    const std::vector<label> cells{0};
    const HexRefinement r = refine_hex_cells(m, cells, kXYZ);
    EXPECT_EQ(r.mesh.n_cells(), 8);
    EXPECT_EQ(r.mesh.n_points(), 27);
    EXPECT_EQ(r.mesh.n_internal_faces(), 12);
    EXPECT_EQ(r.mesh.n_faces(), 12 + 24);
    for (const scalar v : r.mesh.cell_volumes()) EXPECT_NEAR(v, 0.25, 1e-14);
    EXPECT_EQ(check_mesh(r.mesh).shapes.hexahedra, 8);
    expect_valid(r.mesh);
    // Patches keep their names and get the parts of their faces.
    EXPECT_EQ(r.mesh.patches()[static_cast<std::size_t>(r.mesh.find_patch("xmin"))].size, 4);
    EXPECT_EQ(r.mesh.patches()[static_cast<std::size_t>(r.mesh.find_patch("rest"))].size, 16);
    EXPECT_EQ(r.refined_cells.size(), 8U);
}

TEST(HexRefinement, NeighboursOfASplitCellBecomePolyhedraAndTheMeshStaysClosed) {
    const PolyMesh m = box(3, 3, 3, 2.0);
    const std::vector<label> centre{13};  // the middle cell
    const HexRefinement r = refine_hex_cells(m, centre, kXY);
    EXPECT_EQ(r.mesh.n_cells(), 27 + 3);
    EXPECT_NEAR(total_volume(r.mesh), 2.0, 1e-12);
    const MeshCheckReport rep = check_mesh(r.mesh);
    // Polyhedra: its 6 face neighbours (a split face) and the 8 cells sharing one of its split
    // edges (a point on an edge); hexahedra: its 4 parts and the 12 cells it does not touch so.
    EXPECT_EQ(rep.shapes.polyhedra, 6 + 8);
    EXPECT_EQ(rep.shapes.hexahedra, 4 + 26 - 14);
    expect_valid(r.mesh);
    // The cell map points back; the zone "all" holds every new cell.
    for (const label c : r.refined_cells) EXPECT_EQ(r.cell_map[static_cast<std::size_t>(c)], 13);
    ASSERT_EQ(r.mesh.cell_zones().size(), 1U);
    EXPECT_EQ(r.mesh.cell_zones()[0].items.size(), 30U);
}

TEST(HexRefinement, ASecondPassSplitsACellWithAPointLeftOnItsEdge) {
    // Pass 1 splits cell 0 of a 2 x 2 x 2 box in x and y: the midpoint of its x edge at
    // (y, z) = (0.5, 0.5) is left on the edge of cell 6, its diagonal neighbour. Pass 2 splits
    // cell 6 (a hexahedron with that point on an edge) in all three directions.
    const PolyMesh m = box(2, 2, 2);
    const std::vector<label> first{0};
    const HexRefinement r1 = refine_hex_cells(m, first, kXY);
    expect_valid(r1.mesh);
    const std::vector<label> diagonal{6 + 3};
    ASSERT_EQ(r1.cell_map[static_cast<std::size_t>(diagonal[0])], 6);
    const HexRefinement r2 = refine_hex_cells(r1.mesh, diagonal, kXYZ);
    EXPECT_EQ(r2.mesh.n_cells(), 8 + 3 + 7);
    // A cube split in eight has 19 new points; one of them was there already.
    EXPECT_EQ(r2.mesh.n_points(), r1.mesh.n_points() + 19 - 1);
    EXPECT_NEAR(total_volume(r2.mesh), 2.0, 1e-12);
    expect_valid(r2.mesh);
    // Cell 2 (beside cell 0 in y) has a side split in two by pass 1: it is not a hexahedron now.
    const std::vector<label> beside{2 + 3};
    const std::string err = test::error_of([&] { refine_hex_cells(r1.mesh, beside, kXY); });
    EXPECT_NE(err.find("7 faces, not a hexahedron's 6"), std::string::npos) << err;
}

TEST(HexRefinement, FaceZonesFollowTheirFacesAndCoupledPatchesAreRefused) {
    PolyMesh m = box(2, 1, 1);
    // The internal face between the two cells, in a face zone with flip.
    m.face_zones().push_back(Zone{"mid", {0}, {1}});
    const std::vector<label> cells{0};
    const HexRefinement r = refine_hex_cells(m, cells, kXYZ);
    ASSERT_EQ(r.mesh.face_zones().size(), 1U);
    EXPECT_EQ(r.mesh.face_zones()[0].items.size(), 4U);
    for (const char flip : r.mesh.face_zones()[0].flip_map) EXPECT_EQ(flip, 1);
    expect_valid(r.mesh);

    PolyMesh c = box(2, 1, 1);
    c.patches()[static_cast<std::size_t>(c.find_patch("xmin"))].type = "cyclic";
    const std::string err = test::error_of([&] { refine_hex_cells(c, cells, kXY); });
    EXPECT_NE(err.find("coupled patch xmin"), std::string::npos) << err;
}

namespace {

struct TopoSetCase {
    std::filesystem::path dir;
    PolyMesh mesh;
    explicit TopoSetCase(const std::string& name) : dir(std::filesystem::temp_directory_path() / ("froude_topo_set_" + name)), mesh(box(4, 2, 2)) {
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    ~TopoSetCase() { std::filesystem::remove_all(dir); }
    /// Runs `actions` in a fresh TopoSets (as one topoSet run), writes, and returns the log.
    std::string run(const std::string& actions) {
        const Dict d = parse_dictionary("actions (" + actions + ");", "topoSetDict");
        TopoSets sets(mesh, dir);
        std::ostringstream log;
        sets.run(d, log);
        sets.write();
        return log.str();
    }
    std::vector<label> cells(const std::string& set) const { return read_set_file(dir / "sets" / set); }
};

}  // namespace

TEST(HexRefinement, PatchLocalNormalsFollowACurvedWall) {
    // A quarter annulus (r 1 to 3, 6 radial x 10 circumferential x 2 cells) split in the normal
    // direction of its inner wall (refineMesh's patchLocal): each cell's normal is radial, and every
    // cell is halved radially, 120 -> 240 hexahedra and 429 points, as OpenFOAM v1912's refineMesh
    // gives on this mesh (its geometricCut places the new points off the edge midpoints; the counts
    // and the topology are the same, also for (tan2) 441 points and (tan1 tan2 normal) 960 cells, 1365 points).
    const PolyMesh m = block_mesh(parse_dictionary(R"(
vertices ( (1 0 0) (3 0 0) (0 3 0) (0 1 0) (1 0 0.2) (3 0 0.2) (0 3 0.2) (0 1 0.2) );
blocks ( hex (0 1 2 3 4 5 6 7) (6 10 2) simpleGrading (1 1 1) );
edges ( arc 1 2 (2.1213203 2.1213203 0) arc 0 3 (0.70710678 0.70710678 0) arc 5 6 (2.1213203 2.1213203 0.2) arc 4 7 (0.70710678 0.70710678 0.2) );
boundary ( inner { type wall; faces ((0 4 7 3)); } outer { type patch; faces ((1 2 6 5)); }
  sides { type patch; faces ((0 1 5 4) (3 7 6 2)); } frontBack { type patch; faces ((0 3 2 1) (4 5 6 7)); } );
)", "blockMeshDict"));
    const std::vector<Vec3> n = patch_normals_of_cells(m, m.find_patch("inner"));
    for (label c = 0; c < m.n_cells(); ++c) {
        const Vec3 x = m.cell_centres()[static_cast<std::size_t>(c)];
        const Vec3 radial = Vec3{x[0], x[1], 0} / mag(Vec3{x[0], x[1], 0});
        EXPECT_NEAR(std::abs(dot(n[static_cast<std::size_t>(c)], radial)), 1.0, 1e-9) << "cell " << c;
    }
    std::vector<label> all(static_cast<std::size_t>(m.n_cells()));
    for (label c = 0; c < m.n_cells(); ++c) all[static_cast<std::size_t>(c)] = c;
    const HexRefinement r = refine_hex_cells(m, all, [&](label c) { return std::vector<Vec3>{n[static_cast<std::size_t>(c)]}; });
    EXPECT_EQ(r.mesh.n_cells(), 240);
    EXPECT_EQ(r.mesh.n_points(), 429);
    expect_valid(r.mesh);
    EXPECT_NEAR(total_volume(r.mesh), total_volume(m), 1e-12);
    // The two halves of a cell lie at the same angle, at different radii.
    std::vector<std::vector<label>> children(static_cast<std::size_t>(m.n_cells()));
    for (label c = 0; c < r.mesh.n_cells(); ++c) children[static_cast<std::size_t>(r.cell_map[static_cast<std::size_t>(c)])].push_back(c);
    for (const auto& ch : children) {
        ASSERT_EQ(ch.size(), 2u);
        const Vec3 a = r.mesh.cell_centres()[static_cast<std::size_t>(ch[0])], b = r.mesh.cell_centres()[static_cast<std::size_t>(ch[1])];
        EXPECT_NEAR(std::atan2(a[1], a[0]), std::atan2(b[1], b[0]), 1e-9);
        EXPECT_GT(std::abs(std::hypot(a[0], a[1]) - std::hypot(b[0], b[1])), 0.1);
    }
}

TEST(TopoSet, CellSetActionsCombineSourcesAndEarlierSets) {
    TopoSetCase t("cells");
    // x < 1: 8 cells of 16; then add the sphere round (1.75 0.25 0.25); subtract z > 0.5; invert.
    t.run("{ name a; type cellSet; action new; source boxToCell; box (0 0 0) (1 1 1); }"
          "{ name a; type cellSet; action add; source sphereToCell; sourceInfo { centre (1.75 0.25 0.25); radius 0.1; } }");
    EXPECT_EQ(t.cells("a").size(), 9U);
    const std::string log = t.run("{ name a; type cellSet; action subtract; source boxToCell; box (0 0 0.5) (2 1 1); }"
                                  "{ name b; type cellSet; action new; source cellToCell; set a; }"
                                  "{ name b; type cellSet; action invert; }");
    EXPECT_EQ(t.cells("a").size(), 5U);
    EXPECT_EQ(t.cells("b").size(), 11U);
    EXPECT_NE(log.find("cellSet b now size 11"), std::string::npos) << log;
    // Every cell of the 4 x 2 x 2 box touches the boundary with 3 neighbours (corners) or 4.
    t.run("{ name c; type cellSet; action new; source nbrToCell; neighbours 3; }");
    EXPECT_EQ(t.cells("c").size(), 8U);
    t.run("{ name c; type cellSet; action subset; source boxToCell; box (0 0 0) (0.5 1 1); } { name b; type cellSet; action remove; }");
    EXPECT_EQ(t.cells("c").size(), 4U);
    EXPECT_FALSE(std::filesystem::exists(t.dir / "sets" / "b"));
}

TEST(TopoSet, FaceSetsAndCellZones) {
    TopoSetCase t("faces");
    t.run("{ name inlet; type faceSet; action new; source patchToFace; patch xmin; }"
          "{ name inner; type cellSet; action new; source faceToCell; set inlet; option owner; }"
          "{ name z; type cellZoneSet; action new; source setToCellZone; set inner; }"
          "{ name f; type faceSet; action new; source cellToFace; set inner; option both; }");
    EXPECT_EQ(read_set_file(t.dir / "sets" / "inlet").size(), 4U);
    EXPECT_EQ(t.cells("inner").size(), 4U);
    EXPECT_EQ(read_set_file(t.dir / "sets" / "f").size(), 4U);  // the faces between the 4 cells
    ASSERT_EQ(t.mesh.cell_zones().size(), 2U);
    EXPECT_EQ(t.mesh.cell_zones()[1].name, "z");
    EXPECT_EQ(t.mesh.cell_zones()[1].items.size(), 4U);
    EXPECT_TRUE(std::filesystem::exists(t.dir / "cellZones"));
}

TEST(TopoSet, BadActionsNameTheKeyAndWriteNothing) {
    TopoSetCase t("errors");
    t.run("{ name a; type cellSet; action new; source boxToCell; box (0 0 0) (1 1 1); }");
    std::string err = test::error_of([&] { t.run("{ name a; type cellSet; action add; source sphereToCel; centre (0 0 0); radius 1; }"); });
    EXPECT_NE(err.find("did you mean 'sphereToCell'"), std::string::npos) << err;
    err = test::error_of([&] { t.run("{ name q; type cellSet; action add; source boxToCell; box (0 0 0) (1 1 1); }"); });
    EXPECT_NE(err.find("needs an existing cellSet 'q'"), std::string::npos) << err;
    err = test::error_of([&] {
        t.run("{ name a; type cellSet; action new; source boxToCell; box (0 0 0) (2 1 1); }"
              "{ name a; type cellSet; action new; source boxToCell; box (0 0 0) (1 1 1); radius 3; }");
    });
    EXPECT_NE(err.find("unknown key 'radius'"), std::string::npos) << err;
    // The first action of the failed run was not written: the set is still the first run's.
    EXPECT_EQ(t.cells("a").size(), 8U);
    err = test::error_of([&] { t.run("{ name f; type faceSet; action new; source patchToFace; patch nothere; }"); });
    EXPECT_NE(err.find("no patch matches 'nothere'"), std::string::npos) << err;
}
