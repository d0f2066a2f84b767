// snappyHexMesh's layer addition: a half sphere on a symmetry plane gets its layers everywhere,
// the layer thickness keys resolve as OpenFOAM's, and bad layer input is an error at its key.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "castellation.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/mesh_check.hpp"
#include "layers.hpp"
#include "snapping.hpp"
#include "snappy_settings.hpp"
#include "test_helpers.hpp"

using namespace froude;

namespace {

const std::string kQuality =
    "meshQualityControls { maxNonOrtho 65; maxBoundarySkewness 20; maxInternalSkewness 4; maxConcave 80; minVol 1e-13; minTetQuality 1e-30;"
    " minArea -1; minTwist 0.02; minDeterminant 0.001; minFaceWeight 0.05; minVolRatio 0.01; nSmoothScale 4; errorReduction 0.75;"
    " relaxed { maxNonOrtho 75; } }\n";
const std::string kControls =
    " nGrow 0; featureAngle 60; nRelaxIter 5; nSmoothSurfaceNormals 1; nSmoothNormals 3; nSmoothThickness 10; maxFaceThicknessRatio 0.5;"
    " maxThicknessToMedialRatio 0.3; minMedialAxisAngle 90; nBufferCellsNoExtrude 0; nLayerIter 50;";

/// snappyHexMeshDict for the half ball (centre on the plane y = 0) with `layers` and `controls` in addLayersControls.
Dict half_ball_dict(const std::string& layers, const std::string& controls = kControls) {
    return parse_dictionary("castellatedMesh true; snap true; addLayers true;\n"
                            "geometry { ball { type searchableSphere; centre (0.5 0 0.5); radius 0.25; } }\n"
                            "castellatedMeshControls { maxGlobalCells 1000000; locationInMesh (0.05 0.3 0.05); refinementSurfaces { ball { level (0 0); } } }\n"
                            "snapControls { nSmoothPatch 3; tolerance 2.0; nSolveIter 30; nRelaxIter 5; }\n"
                            "addLayersControls { relativeSizes true; " + layers + controls + " }\n" + kQuality,
                            "snappyHexMeshDict");
}

}  // namespace

TEST(Layers, AHalfSphereOnASymmetryPlaneGetsThreeLayersOnEveryFace) {
    // 24 x 12 x 24 cells of 1/24; final layer half a cell, ratio 1.2: the stack is
    // 0.5 / 24 / 1.44 x (1 + 1.2 + 1.44) = 0.05266 thick.
    const PolyMesh m = block_mesh(parse_dictionary(
        "vertices ((0 0 0) (1 0 0) (1 0.5 0) (0 0.5 0) (0 0 1) (1 0 1) (1 0.5 1) (0 0.5 1));\n"
        "blocks ( hex (0 1 2 3 4 5 6 7) (24 12 24) simpleGrading (1 1 1) );\n"
        "boundary ( sym { type symmetryPlane; faces ((0 1 5 4)); } walls { type patch; faces ((0 4 7 3) (1 2 6 5) (3 7 6 2) (0 3 2 1) (4 5 6 7)); } );",
        "blockMeshDict"));
    const Dict d = half_ball_dict("layers { ball { nSurfaceLayers 3; } } expansionRatio 1.2; finalLayerThickness 0.5; minThickness 0.1;");
    const snappy::Settings s = snappy::read_settings(d, ".");
    std::ostringstream log;
    snappy::CastellationReport cr;
    PolyMesh mesh = snappy::castellate(m, s, log, cr);
    snappy::SnapReport sr;
    snappy::snap(mesh, s, {mesh.find_patch("ball")}, log, sr);
    const label sym_faces = mesh.patches()[static_cast<std::size_t>(mesh.find_patch("sym"))].size;
    snappy::LayerReport lr;
    snappy::add_layers(mesh, s, 1.0 / 24, log, lr);
    ASSERT_EQ(lr.patches.size(), 1U) << log.str();
    const snappy::PatchLayers& ball = lr.patches[0];
    EXPECT_EQ(ball.layer_cells, 3 * ball.faces) << log.str();
    EXPECT_NEAR(ball.requested_thickness, 0.5 / 24 / 1.44 * 3.64, 1e-12);
    EXPECT_NEAR(ball.thickness / ball.requested_thickness, 1, 1e-9) << "the full thickness everywhere";
    EXPECT_EQ(lr.faces_in_error, 0);
    // The stacks' sides at the rim are on the symmetry plane: three per rim edge.
    EXPECT_GT(mesh.patches()[static_cast<std::size_t>(mesh.find_patch("sym"))].size, sym_faces);
    const MeshCheckReport r = check_mesh(mesh);
    EXPECT_TRUE(r.ok()) << format_check_report(mesh, r);
    // The fluid volume within 0.5 % of the box less the half sphere (the target).
    const double fluid = 0.5 - 2.0 / 3 * M_PI * std::pow(0.25, 3);
    EXPECT_NEAR(r.total_volume / fluid, 1, 5e-3);
}

TEST(Layers, ThicknessFromAnyTwoOfFirstFinalOverallAndExpansion) {
    auto spec = [](const std::string& keys) {
        const Dict d = half_ball_dict("layers { ball { nSurfaceLayers 3; " + keys + " } } minThickness 0.1;");
        const snappy::Settings s = snappy::read_settings(d, ".");
        return snappy::layer_spec(s.layer_controls, "ball");
    };
    // first 1, ratio 2: 1 + 2 + 4.
    for (const char* keys : {"firstLayerThickness 1; expansionRatio 2;", "firstLayerThickness 1; finalLayerThickness 4;",
                                    "firstLayerThickness 1; thickness 7;", "finalLayerThickness 4; expansionRatio 2;",
                                    "finalLayerThickness 4; thickness 7;", "thickness 7; expansionRatio 2;"}) {
        const snappy::LayerSpec l = spec(keys);
        EXPECT_EQ(l.n_layers, 3) << keys;
        EXPECT_NEAR(l.first_thickness, 1, 1e-9) << keys;
        EXPECT_NEAR(l.expansion_ratio, 2, 1e-9) << keys;
        EXPECT_NEAR(l.total_thickness, 7, 1e-9) << keys;
    }
    EXPECT_EQ(snappy::layer_spec(snappy::LayerControls{}, "ball").n_layers, 0) << "no layers dictionary: no layers";
    // The medial-axis angle under its pre-v1712 name too.
    std::string controls = kControls;
    controls.replace(controls.find("minMedialAxisAngle 90;"), 22, "minMedianAxisAngle 45;");
    const Dict old_name = half_ball_dict("layers { ball { nSurfaceLayers 3; finalLayerThickness 0.5; expansionRatio 1.2; } } minThickness 0.1;", controls);
    EXPECT_DOUBLE_EQ(snappy::read_settings(old_name, ".").layer_controls.min_medial_axis_angle, 45);
}

TEST(Layers, BadLayerInputIsAnErrorAtItsKey) {
    std::string err = test::error_of([] {
        const Dict d = half_ball_dict("layers { ball { nSurfaceLayers 3; } } expansionRatio 1.2; minThickness 0.1;");
        snappy::read_settings(d, ".");
    });
    EXPECT_NE(err.find("needs two of firstLayerThickness, finalLayerThickness, thickness and expansionRatio"), std::string::npos) << err;
    err = test::error_of([] {
        const Dict d = half_ball_dict("layers { ball { nSurfaceLayers 3; } } finalLayerThickness -0.3; expansionRatio 1.2; minThickness 0.1;");
        snappy::read_settings(d, ".");
    });
    EXPECT_NE(err.find("finalLayerThickness"), std::string::npos) << err;
    EXPECT_NE(err.find("positive"), std::string::npos) << err;
}
