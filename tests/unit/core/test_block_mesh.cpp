#include <gtest/gtest.h>

#include <cmath>

#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_edges.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"

using namespace froude;

namespace {

const std::filesystem::path data_dir = std::filesystem::path(FROUDE_TEST_DATA) / "blockMesh";

/// Largest point distance between our mesh and OpenFOAM's, after checking that the topology
/// (faces, owner, neighbour, patches, zones) is identical.
double compare_with_openfoam(const std::string& name) {
    const Dict dict = read_dictionary(data_dir / name / "system" / "blockMeshDict");
    const PolyMesh ours = block_mesh(dict);
    const PolyMesh ref = read_poly_mesh(data_dir / name / "constant" / "polyMesh");
    EXPECT_EQ(ours.n_points(), ref.n_points());
    EXPECT_EQ(ours.n_cells(), ref.n_cells());
    EXPECT_EQ(ours.n_internal_faces(), ref.n_internal_faces());
    EXPECT_TRUE(std::ranges::equal(ours.face_offsets(), ref.face_offsets())) << name << ": face sizes differ";
    EXPECT_TRUE(std::ranges::equal(ours.face_point_labels(), ref.face_point_labels())) << name << ": faces differ";
    EXPECT_TRUE(std::ranges::equal(ours.owner(), ref.owner())) << name << ": owner differs";
    EXPECT_TRUE(std::ranges::equal(ours.neighbour(), ref.neighbour())) << name << ": neighbour differs";
    EXPECT_EQ(ours.patches().size(), ref.patches().size());
    for (std::size_t p = 0; p < std::min(ours.patches().size(), ref.patches().size()); ++p) {
        const Patch& a = ours.patches()[p];
        const Patch& b = ref.patches()[p];
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.type, b.type);
        EXPECT_EQ(a.start, b.start) << a.name;
        EXPECT_EQ(a.size, b.size) << a.name;
        EXPECT_EQ(a.in_groups, b.in_groups) << a.name;
    }
    EXPECT_EQ(ours.cell_zones().size(), ref.cell_zones().size());
    for (std::size_t z = 0; z < std::min(ours.cell_zones().size(), ref.cell_zones().size()); ++z) {
        EXPECT_EQ(ours.cell_zones()[z].name, ref.cell_zones()[z].name);
        EXPECT_EQ(ours.cell_zones()[z].items, ref.cell_zones()[z].items);
    }
    double worst = 0;
    if (ours.n_points() == ref.n_points()) {
        for (label i = 0; i < ours.n_points(); ++i) worst = std::max(worst, mag(ours.points()[i] - ref.points()[i]));
    }
    return worst;
}

}  // namespace

// The OpenFOAM tutorials, unmodified: identical to v1912's blockMesh (points to round-off).
TEST(BlockMesh, CavityMatchesOpenFoam) { EXPECT_LT(compare_with_openfoam("cavity"), 1e-15); }
TEST(BlockMesh, DamBreakMatchesOpenFoam) { EXPECT_LT(compare_with_openfoam("damBreak"), 1e-14); }
TEST(BlockMesh, MultiSectionGradingMatchesOpenFoam) { EXPECT_LT(compare_with_openfoam("graded"), 1e-12); }
TEST(BlockMesh, TwoBlocksOldPatchesMatchOpenFoam) { EXPECT_LT(compare_with_openfoam("twoBlocks"), 1e-12); }
TEST(BlockMesh, CurvedEdgesMatchOpenFoam) { EXPECT_LT(compare_with_openfoam("arcs"), 1e-12); }
TEST(BlockMesh, SplineEdgesMatchOpenFoam) { EXPECT_LT(compare_with_openfoam("splines"), 1e-12); }
// Cyclic halves whose block faces list their points in different orders: the faces pair up as OpenFOAM orders them.
TEST(BlockMesh, CyclicMatchesOpenFoam) { EXPECT_LT(compare_with_openfoam("cyclic"), 1e-15); }

TEST(BlockMesh, GradingDivisions) {
    // Single section, expansion 4 over 3 cells: cell sizes 1 : 2 : 4.
    const auto d = divide_edge({{1, 1, 4}}, 3);
    ASSERT_EQ(d.size(), 4u);
    EXPECT_NEAR(d[1], 1.0 / 7.0, 1e-15);
    EXPECT_NEAR(d[2], 3.0 / 7.0, 1e-15);
    EXPECT_DOUBLE_EQ(d[3], 1.0);
}

TEST(BlockMesh, ArcEdgeLiesOnCircle) {
    const auto arc = make_arc_edge({1, 0, 0}, {std::sqrt(0.5), std::sqrt(0.5), 0}, {0, 1, 0});
    for (double l : {0.1, 0.3, 0.5, 0.9}) EXPECT_NEAR(mag(arc->position(l)), 1.0, 1e-12);
    EXPECT_NEAR(arc->position(0.5).x(), std::sqrt(0.5), 1e-12);
}

TEST(BlockMesh, InternalPatchFaceIsAnError) {
    const Dict d = parse_dictionary(R"D(
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1) (2 0 0) (2 1 0) (2 0 1) (2 1 1));
blocks ( hex (0 1 2 3 4 5 6 7) (1 1 1) simpleGrading (1 1 1) hex (1 8 9 2 5 10 11 6) (1 1 1) simpleGrading (1 1 1) );
boundary ( bad { type wall; faces ((1 2 6 5)); } );
)D", "blockMeshDict");
    try {
        block_mesh(d);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("face (1 2 6 5) of patch 'bad' is shared by blocks 0 and 1"), std::string::npos)
            << e.what();
    }
}

TEST(BlockMesh, BadVertexLabelNamesTheBlock) {
    const Dict d = parse_dictionary("vertices ((0 0 0));\nblocks ( hex (0 1 2 3 4 5 6 9) (1 1 1) simpleGrading (1 1 1) );",
                                    "blockMeshDict");
    try {
        block_mesh(d);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("blockMeshDict:2:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("a vertex label between 0 and 0"), std::string::npos) << e.what();
    }
}

// ---- checkMesh figures against OpenFOAM's checkMesh on the same meshes ----

#include <fstream>
#include <regex>

#include "froude/core/mesh/mesh_check.hpp"

namespace {

double figure(const std::string& log, const std::string& pattern) {
    std::smatch m;
    if (!std::regex_search(log, m, std::regex(pattern))) ADD_FAILURE() << "no '" << pattern << "' in the log";
    return m.size() > 1 ? std::stod(m[1].str()) : 0;
}

void expect_checkmesh_figures(const std::string& name) {
    std::ifstream in(data_dir / name / "checkMesh.log");
    const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const PolyMesh mesh = read_poly_mesh(data_dir / name / "constant" / "polyMesh");
    const MeshCheckReport r = check_mesh(mesh);
    auto near = [](double ours, double theirs, double rel) { EXPECT_NEAR(ours, theirs, rel * std::max(1.0, std::abs(theirs))); };
    near(r.aspect_ratio.value, figure(log, R"(Max aspect ratio = ([-\d.e+]+))"), 1e-9);
    near(r.non_orthogonality.value, figure(log, R"(non-orthogonality Max: ([-\d.e+]+))"), 1e-9);
    near(r.average_non_orthogonality, figure(log, R"(average: ([-\d.e+]+))"), 1e-9);
    near(r.skewness.value, figure(log, R"(Max skewness = ([-\d.e+]+))"), 1e-9);
    near(r.min_volume.value, figure(log, R"(Min volume = ([-\d.e+]+))"), 1e-12);
    near(r.max_volume, figure(log, R"(Max volume = ([-\d.e+]+))"), 1e-12);
    near(r.total_volume, figure(log, R"(Total volume = ([-\d.e+]+))"), 1e-12);
    near(r.min_face_area.value, figure(log, R"(Minimum face area = ([-\d.e+]+))"), 1e-12);
    EXPECT_EQ(r.ok(), log.find("Mesh OK.") != std::string::npos);
    std::smatch m;
    const bool misaligned = std::regex_search(log, m, std::regex(R"(not aligned with or perpendicular to non-empty directions: (\d+))"));
    EXPECT_EQ(r.n_misaligned_edges, misaligned ? std::stoi(m[1].str()) : 0);
}

}  // namespace

TEST(CheckMesh, SkewedGradedBlockMatchesOpenFoamFigures) { expect_checkmesh_figures("graded"); }
TEST(CheckMesh, CurvedBlockMatchesOpenFoamFigures) { expect_checkmesh_figures("arcs"); }
TEST(CheckMesh, DamBreakMatchesOpenFoamFigures) { expect_checkmesh_figures("damBreak"); }
TEST(CheckMesh, TwoBlocksMatchOpenFoamFigures) { expect_checkmesh_figures("twoBlocks"); }
TEST(CheckMesh, CavityMatchesOpenFoamFigures) { expect_checkmesh_figures("cavity"); }
TEST(CheckMesh, CyclicChannelMatchesOpenFoamFigures) { expect_checkmesh_figures("cyclic"); }
TEST(CheckMesh, Misaligned2dMeshFailsAsInOpenFoam) { expect_checkmesh_figures("arcs2d"); }
