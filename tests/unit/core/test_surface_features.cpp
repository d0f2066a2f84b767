// Surfaces from OBJ and gzipped files with regions, and their feature edges (surfaceFeatureExtract).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "froude/core/io/file_io.hpp"
#include "froude/core/mesh/surface_features.hpp"
#include "froude/core/mesh/tri_surface.hpp"
#include "test_helpers.hpp"

using namespace froude;

namespace {

/// The unit cube as an OBJ file: the four sides and the bottom in group "hull", the top in "lid".
const char* kCubeObj = R"(# unit cube
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
g hull
f 1 4 3 2
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
g lid
f 5/1 6/2 7/3 8/4
)";

/// An L-shaped prism: the profile (x, z) (0 0) (2 0) (2 1) (1 1) (1 2) (0 2) swept over 0 <= y <= 1.
/// Its edge at x = z = 1 is concave.
std::string l_prism_obj() {
    const double prof[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    std::string s;
    for (const double y : {0.0, 1.0}) {
        for (const auto& p : prof) s += "v " + std::to_string(p[0]) + " " + std::to_string(y) + " " + std::to_string(p[1]) + "\n";
    }
    // The y = 0 cap faces -y (outward), the y = 1 cap +y; then the six sides.
    s += "f 1 2 3 4 5 6\nf 7 12 11 10 9 8\n";  // fans from (0 0): inside the L
    for (int i = 0; i < 6; ++i) {
        const int a = i + 1, b = (i + 1) % 6 + 1;
        s += "f " + std::to_string(a) + " " + std::to_string(a + 6) + " " + std::to_string(b + 6) + " " + std::to_string(b) + "\n";
    }
    return s;
}

std::filesystem::path write(const std::string& name, const std::string& text, bool gzip = false) {
    const auto path = std::filesystem::temp_directory_path() / ("froude-test-" + name);
    return write_file_atomic(path, text, gzip);
}

}  // namespace

TEST(TriSurface, ObjWithGroupsAndGzippedFilesReadAsRegions) {
    const TriSurface s = read_tri_surface(write("cube.obj", kCubeObj));
    EXPECT_EQ(s.points.size(), 8U);
    EXPECT_EQ(s.triangles.size(), 12U);
    ASSERT_EQ(s.region_names, (std::vector<std::string>{"hull", "lid"}));
    EXPECT_EQ(std::count(s.regions.begin(), s.regions.end(), 1), 2);
    // The same file gzipped, named without its .gz as OpenFOAM's dictionaries name it.
    write("cube-gz.obj", kCubeObj, true);
    const TriSurface g = read_tri_surface(std::filesystem::temp_directory_path() / "froude-test-cube-gz.obj");
    EXPECT_EQ(g.triangles.size(), 12U);
    // ASCII STL solids are regions too.
    const TriSurface t = read_stl(write("two-solids.stl",
                                        "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid a\n"
                                        "solid b\nfacet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid b\n"));
    EXPECT_EQ(t.region_names, (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(t.points.size(), 4U);
    const std::string err = test::error_of([] { read_tri_surface(write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n")); });
    EXPECT_NE(err.find("froude-test-bad.obj:3"), std::string::npos) << err;
    EXPECT_NE(err.find("vertex index 7 out of range"), std::string::npos) << err;
    EXPECT_NE(test::error_of([] { read_tri_surface("x.ply"); }).find("unknown surface format '.ply'"), std::string::npos);
}

TEST(SurfaceFeatures, CubeEdgesAreExternalWhicheverWayItsTrianglesFace) {
    TriSurface s = read_tri_surface(write("cube-features.obj", kCubeObj));
    FeatureSettings settings;  // includedAngle 150: a 90-degree edge is a feature, a face diagonal not
    FeatureEdges f = extract_feature_edges(s, settings);
    EXPECT_EQ(f.edges.size(), 12U);
    EXPECT_EQ(f.count(FeatureKind::external), 12);
    EXPECT_EQ(f.points.size(), 8U);
    EXPECT_EQ(f.convex_points, 8);
    EXPECT_EQ(f.region_edges, 4);  // the lid's rim
    // Turned inside out: still convex (the enclosed side decides), the same edges.
    for (auto& t : s.triangles) std::swap(t[1], t[2]);
    f = extract_feature_edges(s, settings);
    EXPECT_EQ(f.count(FeatureKind::external), 12);
    // includedAngle 0 selects nothing but the regions' boundary, which is then not flat here.
    settings.included_angle = 0;
    f = extract_feature_edges(s, settings);
    EXPECT_EQ(f.edges.size(), 4U);
    // Without the lid: its rim is open; openEdges no drops it.
    s.triangles.resize(10);
    s.regions.resize(10);
    settings.included_angle = 150;
    f = extract_feature_edges(s, settings);
    EXPECT_EQ(f.count(FeatureKind::open), 4);
    EXPECT_EQ(f.count(FeatureKind::external), 8);
    settings.open_edges = false;
    EXPECT_EQ(extract_feature_edges(s, settings).count(FeatureKind::open), 0);
}

TEST(SurfaceFeatures, ConcaveEdgeIsInternalAndItsEndsAreMixedPoints) {
    const TriSurface s = read_tri_surface(write("l-prism.obj", l_prism_obj()));
    FeatureSettings settings;
    FeatureEdges f = extract_feature_edges(s, settings);
    EXPECT_EQ(f.edges.size(), 18U);
    EXPECT_EQ(f.count(FeatureKind::internal), 1);
    EXPECT_EQ(f.count(FeatureKind::external), 17);
    EXPECT_EQ(f.convex_points, 10);
    EXPECT_EQ(f.mixed_points, 2);
    // Subsets and trims: only the edges with midpoints at x < 0.4 (the rim of the face x = 0, 6 m
    // long); then connected sets shorter than 7 m dropped.
    settings.inside_box = std::pair<Vec3, Vec3>{{-1, -1, -1}, {0.4, 2, 3}};
    f = extract_feature_edges(s, settings);
    EXPECT_EQ(f.edges.size(), 4U);
    settings.min_len = 5;
    EXPECT_EQ(extract_feature_edges(s, settings).edges.size(), 4U);
    settings.min_len = 7;
    EXPECT_EQ(extract_feature_edges(s, settings).edges.size(), 0U);
    const std::string text = edge_mesh_text(extract_feature_edges(s, FeatureSettings{}), "l.eMesh");
    EXPECT_NE(text.find("class       featureEdgeMesh;"), std::string::npos);
    EXPECT_NE(text.find("\n18\n("), std::string::npos);
}
