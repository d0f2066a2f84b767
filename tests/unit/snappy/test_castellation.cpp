// snappyHexMesh's castellation on small block meshes with analytic surfaces, and the pieces it
// stands on: searchable surfaces and mesh subsetting with baffles.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "castellation.hpp"
#include "snapping.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/mesh_check.hpp"
#include "froude/core/mesh/mesh_subset.hpp"
#include "froude/core/mesh/searchable_surface.hpp"
#include "snappy_settings.hpp"
#include "test_helpers.hpp"

using namespace froude;

namespace {

PolyMesh unit_cube(int n) {
    const std::string N = std::to_string(n);
    return block_mesh(parse_dictionary(R"(
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks ( hex (0 1 2 3 4 5 6 7) ()" + N + " " + N + " " + N + R"() simpleGrading (1 1 1) );
boundary ( walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );
)", "blockMeshDict"));
}

std::unique_ptr<SearchableSurface> shape(const std::string& text) {
    static std::vector<Dict> keep;
    keep.push_back(parse_dictionary(text, "snappyHexMeshDict"));
    const Entry& e = keep.back().entry(0);
    return make_searchable_surface(e.key(), e.dict(), ".");
}

/// snappyHexMeshDict text for one analytic surface `body` and a location.
Dict snappy_dict(const std::string& geometry, const std::string& location) {
    return parse_dictionary("castellatedMesh true; snap false; addLayers false;\ngeometry { " + geometry +
                                " }\ncastellatedMeshControls { maxGlobalCells 1000000; locationInMesh " + location +
                                "; refinementSurfaces { ball { level (0 0); patchInfo { type wall; } } } }",
                            "snappyHexMeshDict");
}

}  // namespace

TEST(SearchableSurface, AnalyticShapesHitNearestAndSide) {
    const auto box = shape("b { type searchableBox; min (0 0 0); max (1 2 3); }");
    auto hits = box->all_hits({-1, 1, 1}, {2, 1, 1});
    ASSERT_EQ(hits.size(), 2U);
    EXPECT_NEAR(hits[0].point[0], 0, 1e-15);
    EXPECT_NEAR(hits[0].normal[0], -1, 1e-15);
    EXPECT_NEAR(hits[1].t, 2.0 / 3, 1e-15);
    EXPECT_EQ(box->side({0.5, 1, 1}), Side::inside);
    EXPECT_NEAR(box->nearest({0.5, 1.9, 1}).point[1], 2, 1e-15);  // from inside: the nearest face

    const auto ball = shape("s { type searchableSphere; centre (1 1 1); radius 0.5; }");
    hits = ball->all_hits({0, 1, 1}, {2, 1, 1});
    ASSERT_EQ(hits.size(), 2U);
    EXPECT_NEAR(hits[0].point[0], 0.5, 1e-14);
    EXPECT_NEAR(hits[1].normal[0], 1, 1e-14);
    EXPECT_NEAR(ball->nearest({3, 1, 1}).t, 1.5, 1e-14);
    EXPECT_EQ(ball->side({1.2, 1, 1}), Side::inside);

    const auto cyl = shape("c { type searchableCylinder; point1 (0 0 0); point2 (2 0 0); radius 0.5; }");
    hits = cyl->all_hits({1, -1, 0}, {1, 1, 0});
    ASSERT_EQ(hits.size(), 2U);
    EXPECT_NEAR(hits[0].point[1], -0.5, 1e-14);
    hits = cyl->all_hits({-1, 0.1, 0}, {3, 0.1, 0});  // along the axis: the two ends
    ASSERT_EQ(hits.size(), 2U);
    EXPECT_NEAR(hits[0].normal[0], -1, 1e-15);
    EXPECT_NEAR(cyl->nearest({1, 0, 2}).point[2], 0.5, 1e-14);
    EXPECT_EQ(cyl->side({2.1, 0, 0}), Side::outside);
    EXPECT_NE(test::error_of([] { shape("c { type searchableCylinder; point1 (0 0 0); point2 (0 0 0); radius 1; }"); }).find("coincide"), std::string::npos);
}

TEST(SearchableSurface, TriSurfaceMeshThroughTheAabbTree) {
    // The unit cube, its triangles facing inward (normals come out of the enclosed side anyway).
    const auto dir = std::filesystem::temp_directory_path();
    std::ofstream(dir / "froude-test-inward-cube.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                                          "g sides\nf 1 2 3 4\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\ng top\nf 5 8 7 6\n";
    const Dict d = parse_dictionary("froude-test-inward-cube.obj { type triSurfaceMesh; regions { top { name lid; } } }", "snappyHexMeshDict");
    const auto cube = make_searchable_surface(d.entry(0).key(), d.entry(0).dict(), dir);
    EXPECT_EQ(cube->name(), "froude-test-inward-cube");
    EXPECT_EQ(cube->regions(), (std::vector<std::string>{"sides", "lid"}));
    const auto hits = cube->all_hits({0.5, 0.5, -1}, {0.5, 0.5, 2});
    ASSERT_EQ(hits.size(), 2U);
    EXPECT_NEAR(hits[0].point[2], 0, 1e-14);
    EXPECT_NEAR(hits[0].normal[2], -1, 1e-14);
    EXPECT_EQ(hits[1].region, 1);
    EXPECT_NEAR(hits[1].t, 2.0 / 3, 1e-14);
    const SurfaceHit n = cube->nearest({0.5, 0.5, 0.9});
    EXPECT_NEAR(n.t, 0.1, 1e-14);
    EXPECT_EQ(cube->side({0.5, 0.5, 0.5}), Side::inside);
    EXPECT_EQ(cube->side({1.5, 0.5, 0.5}), Side::outside);
}

TEST(MeshSubset, ExposedFacesAndBafflesGoToTheirPatches) {
    const PolyMesh m = unit_cube(2);
    std::vector<Patch> patches = m.patches();
    patches.push_back(Patch{"cut", "wall", 0, 0, {}, {}});
    std::vector<char> keep(8, 1);
    keep[7] = 0;  // the cell at (1 1 1)
    std::vector<label> face_patch(static_cast<std::size_t>(m.n_faces()), -1);
    for (label f = 0; f < m.n_internal_faces(); ++f) {
        if (m.neighbour()[static_cast<std::size_t>(f)] == 7 || m.owner()[static_cast<std::size_t>(f)] == 7) face_patch[static_cast<std::size_t>(f)] = 1;
    }
    // One more: a baffle between cells 0 and 1.
    label baffle = -1;
    for (label f = 0; f < m.n_internal_faces(); ++f) {
        if (m.owner()[static_cast<std::size_t>(f)] == 0 && m.neighbour()[static_cast<std::size_t>(f)] == 1) baffle = f;
    }
    face_patch[static_cast<std::size_t>(baffle)] = 1;
    const MeshSubset s = subset_mesh(m, keep, face_patch, patches);
    EXPECT_EQ(s.mesh.n_cells(), 7);
    EXPECT_EQ(s.mesh.patches()[1].size, 3 + 2);                      // three exposed faces, two baffle sides
    EXPECT_EQ(s.mesh.patches()[0].size, 24 - 3);                     // the removed cell's outer faces went
    EXPECT_EQ(s.mesh.n_internal_faces(), 12 - 3 - 1);
    EXPECT_EQ(s.mesh.n_points(), 27 - 1);                            // the corner (1 1 1) is gone
    const MeshCheckReport r = check_mesh(s.mesh);
    EXPECT_LT(mag(r.boundary_openness), 1e-15);
    EXPECT_NEAR(r.total_volume, 7.0 / 8, 1e-14);
}

TEST(Castellation, SphereInABoxKeepsTheCellsOutsideAndMakesItsPatch) {
    const PolyMesh m = unit_cube(12);
    const Dict d = snappy_dict("ball { type searchableSphere; centre (0.5 0.5 0.5); radius 0.3; }", "(0.04 0.04 0.04)");
    const snappy::Settings s = snappy::read_settings(d, ".");
    std::ostringstream log;
    snappy::CastellationReport report;
    const PolyMesh c = snappy::castellate(m, s, log, report);
    // Kept: cells whose centres are outside the sphere, less any the problem-cell rule cut off.
    label outside = 0;
    for (const Vec3& x : m.cell_centres()) outside += mag(x - Vec3{0.5, 0.5, 0.5}) > 0.3 ? 1 : 0;
    EXPECT_EQ(c.n_cells(), outside - report.problem_cells) << log.str();
    for (const Vec3& x : c.cell_centres()) EXPECT_GT(mag(x - Vec3{0.5, 0.5, 0.5}), 0.3);
    const label ball = c.find_patch("ball");
    ASSERT_GE(ball, 0);
    EXPECT_EQ(c.patches()[static_cast<std::size_t>(ball)].type, "wall");
    EXPECT_GT(c.patches()[static_cast<std::size_t>(ball)].size, 0);
    const MeshCheckReport r = check_mesh(c);
    EXPECT_TRUE(r.ok()) << format_check_report(c, r);
    // The sphere's volume 0.113 is about what the castellated mesh lost.
    EXPECT_NEAR(1 - r.total_volume, 4.0 / 3 * M_PI * 0.027, 0.03);
}

TEST(Castellation, LocationInsideTheBodyOrOutsideTheMeshIsAnError) {
    const PolyMesh m = unit_cube(4);
    std::ostringstream log;
    snappy::CastellationReport report;
    const std::string geometry = "ball { type searchableSphere; centre (0.5 0.5 0.5); radius 0.3; }";
    // The settings point into their dictionary: it must outlive them.
    const Dict inside_dict = snappy_dict(geometry, "(0.5 0.5 0.5)"), outside_dict = snappy_dict(geometry, "(2 0.5 0.5)");
    const snappy::Settings inside = snappy::read_settings(inside_dict, ".");
    std::string err = test::error_of([&] { snappy::castellate(m, inside, log, report); });
    EXPECT_NE(err.find("is inside the surface ball"), std::string::npos) << err;
    const snappy::Settings outside = snappy::read_settings(outside_dict, ".");
    err = test::error_of([&] { snappy::castellate(m, outside, log, report); });
    EXPECT_NE(err.find("is not inside the mesh"), std::string::npos) << err;
    err = test::error_of([&] {
        snappy::read_settings(parse_dictionary("geometry { " + geometry + " } castellatedMeshControls { maxGlobalCells 1; locationInMesh (0 0 0);"
                                               " refinementSurfaces { ball { level (0 2); } } }", "snappyHexMeshDict"), ".");
    });
    EXPECT_NE(err.find("surface refinement above level 0 is not implemented"), std::string::npos) << err;
}

TEST(Snapping, SphereInABoxSnapsOntoTheSphereWithinTheQualityLimits) {
    // 24^3 cells, the sphere r = 0.3 (7 cells across its radius); meshQualityControls as the
    // DTCHull tutorial's; snapControls as OpenFOAM's defaults.
    const PolyMesh m = unit_cube(24);
    const Dict d = parse_dictionary(
        "castellatedMesh true; snap true; addLayers false;\n"
        "geometry { ball { type searchableSphere; centre (0.5 0.5 0.5); radius 0.3; } }\n"
        "castellatedMeshControls { maxGlobalCells 1000000; locationInMesh (0.04 0.04 0.04); refinementSurfaces { ball { level (0 0); } } }\n"
        "snapControls { nSmoothPatch 3; tolerance 2.0; nSolveIter 30; nRelaxIter 5; }\n"
        "meshQualityControls { maxNonOrtho 65; maxBoundarySkewness 20; maxInternalSkewness 4; maxConcave 80; minVol 1e-13; minTetQuality 1e-15;"
        " minArea -1; minTwist 0.02; minDeterminant 0.001; minFaceWeight 0.05; minVolRatio 0.01; nSmoothScale 4; errorReduction 0.75; }",
        "snappyHexMeshDict");
    const snappy::Settings s = snappy::read_settings(d, ".");
    std::ostringstream log;
    snappy::CastellationReport cr;
    PolyMesh c = snappy::castellate(m, s, log, cr);
    auto ball_area = [](const PolyMesh& mesh) {
        const Patch& p = mesh.patches()[static_cast<std::size_t>(mesh.find_patch("ball"))];
        double a = 0;
        for (label f = p.start; f < p.start + p.size; ++f) a += mesh.face_mag_areas()[static_cast<std::size_t>(f)];
        return a;
    };
    const double castellated_area = ball_area(c);
    snappy::SnapReport sr;
    snappy::snap(c, s, {c.find_patch("ball")}, log, sr);
    const MeshCheckReport r = check_mesh(c);
    EXPECT_TRUE(r.ok()) << format_check_report(c, r) << log.str();
    EXPECT_LT(sr.max_remaining, 1e-3) << log.str();  // every ball point within 1 mm of the sphere
    const double sphere = 4.0 / 3 * M_PI * 0.027;
    // The fluid volume within 0.5 % of box minus sphere (the issue's target); the sphere's own volume
    // within 1.5 %: flat faces 0.042 m across lose h^2/(8 r) x area = 0.72 % of it (0.70 % measured
    // before the faces of a cell within planarAngle were merged, as OpenFOAM merges them; the
    // merged faces, up to twice as wide, lose 1.12 %); the sphere's area within 1 % (the
    // castellated staircase's is half as much again).
    EXPECT_NE(log.str().find("Merged "), std::string::npos);
    EXPECT_NEAR(r.total_volume / (1 - sphere), 1, 5e-3);
    EXPECT_NEAR((1 - r.total_volume) / sphere, 1, 1.5e-2);
    const double area = 4 * M_PI * 0.09;
    EXPECT_NEAR(ball_area(c) / area, 1, 1e-2);
    EXPECT_GT(castellated_area / area, 1.3);
}
