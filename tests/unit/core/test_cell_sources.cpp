// Cell selections by region (setFields' topoSet sources, surfaceToCell with its STL reader and
// inside/outside test) and the volume of cells inside half-spaces.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/cell_clipping.hpp"
#include "froude/core/mesh/cell_sources.hpp"
#include "froude/core/mesh/surface_side.hpp"
#include "froude/core/mesh/tri_surface.hpp"
#include "froude/core/util/error.hpp"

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

TEST(CellClipping, OnePlaneWithoutAllocatingEqualsTheRegionForm) {
    // The single-plane form (summed corner and wedge volumes) against the tetrahedra kept by the
    // region form, cell by cell on a graded mesh, for planes cutting 0, 1, 2 or 3 corners of the tetrahedra.
    const PolyMesh m = cube(4, 2.5);
    for (const HalfSpace h : {HalfSpace{Vec3{1, 2, 0.5}, 1.2}, HalfSpace{Vec3{-0.3, 1, -1}, 0.1}, HalfSpace{Vec3{0, 0, 1}, 0.41},
                              HalfSpace{Vec3{1, 1, 1}, 1.7}, HalfSpace{Vec3{1, 0, 0}, -1}}) {
        for (label c = 0; c < m.n_cells(); ++c) EXPECT_NEAR(clipped_volume(m, c, h), clipped_volume(m, c, std::vector<HalfSpace>{h}), 1e-16);
    }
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

namespace {

/// The 12 triangles of the box [lo, hi]^3, every other one reversed (STL files mix orientation).
std::vector<std::array<Vec3, 3>> box_triangles(scalar lo, scalar hi) {
    auto v = [&](int i, int j, int k) { return Vec3{i ? hi : lo, j ? hi : lo, k ? hi : lo}; };
    const int quads[6][4][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                                {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
                                {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
    std::vector<std::array<Vec3, 3>> tris;
    for (const auto& q : quads) {
        auto p = [&](int n) { return v(q[n][0], q[n][1], q[n][2]); };
        tris.push_back({p(0), p(1), p(2)});
        tris.push_back(tris.size() % 4 == 1 ? std::array<Vec3, 3>{p(0), p(3), p(2)} : std::array<Vec3, 3>{p(0), p(2), p(3)});
    }
    return tris;
}

std::filesystem::path write_ascii_stl(const std::string& name, const std::vector<std::array<Vec3, 3>>& tris) {
    const auto path = std::filesystem::temp_directory_path() / ("froude-test-" + name + ".stl");
    std::ofstream out(path);
    out << "solid " << name << "\n";
    for (const auto& t : tris) {
        out << "  facet normal 0 0 0\n    outer loop\n";
        for (const Vec3& p : t) out << "      vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
        out << "    endloop\n  endfacet\n";
    }
    out << "endsolid " << name << "\n";
    return path;
}

std::filesystem::path write_binary_stl(const std::string& name, const std::vector<std::array<Vec3, 3>>& tris) {
    const auto path = std::filesystem::temp_directory_path() / ("froude-test-" + name + ".stl");
    std::ofstream out(path, std::ios::binary);
    std::string header(80, ' ');
    header.replace(0, 5, "solid");  // as some writers do: it must still be read as binary
    out.write(header.data(), 80);
    const auto n = static_cast<std::uint32_t>(tris.size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : tris) {
        float rec[12] = {0, 0, 0};
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) rec[3 + 3 * k + c] = static_cast<float>(t[static_cast<std::size_t>(k)][c]);
        out.write(reinterpret_cast<const char*>(rec), 48);
        const std::uint16_t attr = 0;
        out.write(reinterpret_cast<const char*>(&attr), 2);
    }
    return path;
}

}  // namespace

TEST(TriSurface, ReadsAsciiAndBinaryStlAndMergesVertices) {
    const auto tris = box_triangles(0.25, 0.75);
    for (const auto& path : {write_ascii_stl("box-ascii", tris), write_binary_stl("box-binary", tris)}) {
        const TriSurface s = read_stl(path);
        EXPECT_EQ(s.triangles.size(), 12U) << path;
        EXPECT_EQ(s.points.size(), 8U) << path;
    }
}

TEST(TriSurface, MalformedStlNamesTheLine) {
    const auto path = std::filesystem::temp_directory_path() / "froude-test-bad.stl";
    std::ofstream(path) << "solid bad\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n";
    try {
        read_stl(path);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("froude-test-bad.stl:4"), std::string::npos) << m;
        EXPECT_NE(m.find("vertex without three coordinates"), std::string::npos) << m;
    }
}

TEST(SurfaceSide, InsideOutsideOfAClosedSurfaceAndAnOpenOneRejected) {
    TriSurface s = read_stl(write_ascii_stl("box-side", box_triangles(0.25, 0.75)));
    const SurfaceSide side(s, "box");
    EXPECT_EQ(side.side(Vec3{0.5, 0.5, 0.5}), Side::inside);
    EXPECT_EQ(side.side(Vec3{0.74, 0.26, 0.5}), Side::inside);
    EXPECT_EQ(side.side(Vec3{0.9, 0.5, 0.5}), Side::outside);
    EXPECT_EQ(side.side(Vec3{0.75, 0.5, 0.5}), Side::on);
    s.triangles.pop_back();
    try {
        const SurfaceSide open(s, "box-open.stl");
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
    }
}

TEST(CellSources, SurfaceToCellSelectsInsideCutOrOutsideByThePoints) {
    const PolyMesh m = cube(4, 1.0);  // cells 0.25 wide
    const std::string aligned = write_ascii_stl("box-aligned", box_triangles(0.25, 0.75)).string();
    const std::string inner = write_ascii_stl("box-inner", box_triangles(0.3, 0.7)).string();
    auto select = [&](const std::string& file, const std::string& outside, const char* in, const char* out, const char* cut) {
        return source("surfaceToCell", "file \"" + file + "\"; outsidePoints ((" + outside + ")); includeInside " + in +
                                           "; includeOutside " + out + "; includeCut " + cut + ";")
            ->select(m)
            .size();
    };
    EXPECT_EQ(select(aligned, "0.9 0.9 0.9", "yes", "no", "no"), 8U);    // the 2^3 cells within the box (points on it count in)
    EXPECT_EQ(select(aligned, "0.9 0.9 0.9", "no", "yes", "no"), 56U);   // the rest
    EXPECT_EQ(select(aligned, "0.5 0.5 0.5", "yes", "no", "no"), 56U);   // outside points inside the box: the sides swap
    EXPECT_EQ(select(inner, "0.9 0.9 0.9", "yes", "no", "no"), 0U);      // no cell wholly within [0.3, 0.7]^3
    EXPECT_EQ(select(inner, "0.9 0.9 0.9", "no", "no", "yes"), 8U);      // the eight it cuts
    EXPECT_THROW(source("surfaceToCell", "file \"" + aligned +
                                             "\"; outsidePoints ((0.9 0.9 0.9) (0.5 0.5 0.5)); includeInside yes; includeOutside no; includeCut no;"),
                 InputError);
}
