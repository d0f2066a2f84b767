#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "froude/core/io/file_io.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/mesh_check.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/io/parser.hpp"

using namespace froude;

namespace {

using Face = std::vector<label>;

/// A mesh from cells given as lists of faces (any orientation; convex cells): each face is turned
/// to point out of its owner, internal faces are ordered upper-triangular, boundary faces go into
/// one patch.
PolyMesh mesh_from_cells(std::vector<Vec3> pts, const std::vector<std::vector<Face>>& cells) {
    std::map<std::vector<label>, std::vector<std::pair<label, Face>>> by_key;
    for (std::size_t c = 0; c < cells.size(); ++c) {
        Vec3 centre{};
        label n = 0;
        for (const Face& f : cells[c])
            for (label p : f) centre += pts[static_cast<std::size_t>(p)], ++n;
        centre /= static_cast<double>(n);
        for (Face f : cells[c]) {
            Vec3 fc{}, area{};
            for (label p : f) fc += pts[static_cast<std::size_t>(p)];
            fc /= static_cast<double>(f.size());
            for (std::size_t i = 0; i < f.size(); ++i)
                area += cross(pts[static_cast<std::size_t>(f[i])] - fc, pts[static_cast<std::size_t>(f[(i + 1) % f.size()])] - fc);
            if (dot(area, fc - centre) < 0) std::reverse(f.begin(), f.end());
            std::vector<label> key = f;
            std::sort(key.begin(), key.end());
            by_key[key].emplace_back(static_cast<label>(c), f);
        }
    }
    struct Int { label own, nei; Face f; };
    std::vector<Int> internal;
    std::vector<std::pair<label, Face>> boundary;
    for (auto& [k, v] : by_key) {
        if (v.size() == 2) {
            const auto& a = v[0].first < v[1].first ? v[0] : v[1];
            const auto& b = v[0].first < v[1].first ? v[1] : v[0];
            internal.push_back({a.first, b.first, a.second});
        } else {
            boundary.push_back(v[0]);
        }
    }
    std::sort(internal.begin(), internal.end(), [](const Int& a, const Int& b) { return std::tie(a.own, a.nei) < std::tie(b.own, b.nei); });
    std::sort(boundary.begin(), boundary.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<label> off{0}, lab, own, nei;
    for (const auto& i : internal) {
        lab.insert(lab.end(), i.f.begin(), i.f.end());
        off.push_back(static_cast<label>(lab.size()));
        own.push_back(i.own);
        nei.push_back(i.nei);
    }
    for (const auto& [c, f] : boundary) {
        lab.insert(lab.end(), f.begin(), f.end());
        off.push_back(static_cast<label>(lab.size()));
        own.push_back(c);
    }
    Patch p{"walls", "wall", static_cast<label>(internal.size()), static_cast<label>(boundary.size()), {"wall"}, {}};
    return PolyMesh(std::move(pts), std::move(off), std::move(lab), std::move(own), std::move(nei), {p});
}

/// Unit-cube corners, index = x + 2y + 4z.
std::vector<Vec3> cube_points() {
    std::vector<Vec3> p;
    for (int i = 0; i < 8; ++i) p.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    return p;
}

std::vector<Face> hex_faces(label a0, label a1, label a2, label a3, label b0, label b1, label b2, label b3) {
    return {{a0, a1, a2, a3}, {b0, b1, b2, b3}, {a0, a1, b1, b0}, {a1, a2, b2, b1}, {a2, a3, b3, b2}, {a3, a0, b0, b3}};
}

void expect_closed_cells(const PolyMesh& m) {
    std::vector<Vec3> sum(static_cast<std::size_t>(m.n_cells()));
    for (label f = 0; f < m.n_faces(); ++f) {
        sum[static_cast<std::size_t>(m.owner()[f])] += m.face_areas()[f];
        if (f < m.n_internal_faces()) sum[static_cast<std::size_t>(m.neighbour()[f])] -= m.face_areas()[f];
    }
    for (const Vec3& s : sum) EXPECT_LT(mag(s), 1e-15);
}

double total_volume(const PolyMesh& m) {
    double v = 0;
    for (double x : m.cell_volumes()) v += x;
    return v;
}

}  // namespace

TEST(PolyMesh, HexVolumeAndCentre) {
    const auto m = mesh_from_cells(cube_points(), {hex_faces(0, 1, 3, 2, 4, 5, 7, 6)});
    EXPECT_NEAR(m.cell_volumes()[0], 1.0, 1e-12);
    EXPECT_NEAR(mag(m.cell_centres()[0] - Vec3(0.5, 0.5, 0.5)), 0.0, 1e-12);
    expect_closed_cells(m);
    EXPECT_EQ(check_mesh(m).shapes.hexahedra, 1);
}

TEST(PolyMesh, CubeAsTwoPrisms) {
    const auto m = mesh_from_cells(cube_points(), {
        {{0, 1, 3}, {4, 5, 7}, {0, 1, 5, 4}, {1, 3, 7, 5}, {3, 0, 4, 7}},
        {{0, 3, 2}, {4, 7, 6}, {0, 3, 7, 4}, {3, 2, 6, 7}, {2, 0, 4, 6}},
    });
    EXPECT_EQ(m.n_internal_faces(), 1);
    for (double v : m.cell_volumes()) EXPECT_NEAR(v, 0.5, 1e-12);
    expect_closed_cells(m);
    EXPECT_EQ(check_mesh(m).shapes.prisms, 2);
}

TEST(PolyMesh, CubeAsSixTets) {
    // Kuhn decomposition along the diagonal 0 -> 7: each path of unit steps is one tet.
    std::vector<std::vector<Face>> cells;
    const int perm[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
    for (const auto& p : perm) {
        const label v0 = 0, v1 = p[0], v2 = p[0] + p[1], v3 = 7;
        cells.push_back({{v0, v1, v2}, {v0, v1, v3}, {v0, v2, v3}, {v1, v2, v3}});
    }
    const auto m = mesh_from_cells(cube_points(), cells);
    for (double v : m.cell_volumes()) EXPECT_NEAR(v, 1.0 / 6.0, 1e-12);
    EXPECT_NEAR(total_volume(m), 1.0, 1e-12);
    expect_closed_cells(m);
    EXPECT_EQ(check_mesh(m).shapes.tetrahedra, 6);
}

TEST(PolyMesh, CubeAsSixPyramids) {
    auto pts = cube_points();
    pts.emplace_back(0.5, 0.5, 0.5);
    const label c = 8;
    const std::vector<Face> quads = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {1, 3, 7, 5}, {3, 2, 6, 7}, {2, 0, 4, 6}};
    std::vector<std::vector<Face>> cells;
    for (const Face& q : quads) {
        std::vector<Face> cell{q};
        for (std::size_t i = 0; i < 4; ++i) cell.push_back({q[i], q[(i + 1) % 4], c});
        cells.push_back(cell);
    }
    const auto m = mesh_from_cells(pts, cells);
    for (double v : m.cell_volumes()) EXPECT_NEAR(v, 1.0 / 6.0, 1e-12);
    expect_closed_cells(m);
    EXPECT_EQ(check_mesh(m).shapes.pyramids, 6);
}

TEST(PolyMesh, GeneralPolyhedronWithSplitFace) {
    // A unit cube beside two half-height cells: the cube's shared face is split in two, so the
    // cube is a 7-faced polyhedron with 10 points.
    std::vector<Vec3> pts = cube_points();
    for (double x : {2.0}) {
        pts.emplace_back(x, 0, 0); pts.emplace_back(x, 1, 0); pts.emplace_back(x, 0, 1); pts.emplace_back(x, 1, 1);  // 8..11
    }
    pts.emplace_back(1, 0.5, 0); pts.emplace_back(1, 0.5, 1); pts.emplace_back(2, 0.5, 0); pts.emplace_back(2, 0.5, 1);  // 12..15
    std::vector<Face> cube{{0, 2, 6, 4}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 12, 3, 2}, {4, 5, 13, 7, 6},
                           {1, 12, 13, 5}, {12, 3, 7, 13}};
    const auto m = mesh_from_cells(pts, {cube, hex_faces(1, 8, 14, 12, 5, 10, 15, 13), hex_faces(12, 14, 9, 3, 13, 15, 11, 7)});
    EXPECT_NEAR(m.cell_volumes()[0], 1.0, 1e-12);
    EXPECT_NEAR(m.cell_volumes()[1], 0.5, 1e-12);
    EXPECT_NEAR(total_volume(m), 2.0, 1e-12);
    expect_closed_cells(m);
    const auto r = check_mesh(m);
    EXPECT_EQ(r.shapes.polyhedra, 1);
    EXPECT_EQ(r.shapes.hexahedra, 2);
    EXPECT_TRUE(r.ok()) << format_check_report(m, r);
}

TEST(PolyMesh, InvertedCellFailsCheckNamingIt) {
    // A hex with its top face pushed below its bottom: negative volume.
    auto pts = cube_points();
    for (int i = 4; i < 8; ++i) pts[static_cast<std::size_t>(i)][2] = -1;
    std::vector<label> off{0, 4, 8, 12, 16, 20, 24};
    // Faces oriented as for the upright cube, so the cell is inside out.
    std::vector<label> lab{0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 1, 3, 7, 5, 3, 2, 6, 7, 2, 0, 4, 6};
    PolyMesh m(pts, off, lab, std::vector<label>(6, 0), {}, {Patch{"walls", "wall", 0, 6, {}, {}}});
    const auto r = check_mesh(m);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.n_negative_volumes, 1);
    EXPECT_NE(format_check_report(m, r).find("zero or negative cell volumes, worst cell 0"), std::string::npos);
}

TEST(PolyMesh, DomainVolumeOfGradedBlock) {
    const Dict d = parse_dictionary(R"D(
vertices ((0 0 0) (3 0 0) (3 2 0) (0 2 0) (0 0 1) (3 0 1) (3 2 1) (0 2 1));
blocks ( hex (0 1 2 3 4 5 6 7) (7 5 3) simpleGrading (3 0.2 ((0.5 0.5 4) (0.5 0.5 0.25))) );
)D", "blockMeshDict");
    const PolyMesh m = block_mesh(d);
    EXPECT_NEAR(total_volume(m), 6.0, 1e-12);
    expect_closed_cells(m);
}

namespace {
void round_trip(bool binary, bool compress) {
    const Dict d = read_dictionary(std::filesystem::path(FROUDE_TEST_DATA) / "blockMesh" / "arcs" / "system" / "blockMeshDict");
    const PolyMesh m = block_mesh(d);
    const auto dir = std::filesystem::temp_directory_path() / ("froude_rt_" + std::to_string(binary) + std::to_string(compress));
    std::filesystem::remove_all(dir);
    write_poly_mesh(m, dir, {binary, 17, compress});
    if (compress) {
        EXPECT_TRUE(std::filesystem::exists(dir / "points.gz"));
    }
    const PolyMesh r = read_poly_mesh(dir);
    ASSERT_EQ(r.n_points(), m.n_points());
    for (label i = 0; i < m.n_points(); ++i) {
        if (binary) {
            EXPECT_EQ(r.points()[i], m.points()[i]);
        } else {
            EXPECT_LT(mag(r.points()[i] - m.points()[i]), 1e-15);
        }
    }
    EXPECT_TRUE(std::ranges::equal(r.face_point_labels(), m.face_point_labels()));
    EXPECT_TRUE(std::ranges::equal(r.face_offsets(), m.face_offsets()));
    EXPECT_TRUE(std::ranges::equal(r.owner(), m.owner()));
    EXPECT_TRUE(std::ranges::equal(r.neighbour(), m.neighbour()));
    ASSERT_EQ(r.cell_zones().size(), 1u);
    EXPECT_EQ(r.cell_zones()[0].items, m.cell_zones()[0].items);
    EXPECT_EQ(r.patches()[1].in_groups, m.patches()[1].in_groups);
}
}  // namespace

TEST(PolyMeshIO, AsciiRoundTrip) { round_trip(false, false); }
TEST(PolyMeshIO, BinaryRoundTripIsBitExact) { round_trip(true, false); }
TEST(PolyMeshIO, CompressedBinaryRoundTrip) { round_trip(true, true); }
TEST(PolyMeshIO, CompressedAsciiRoundTrip) { round_trip(false, true); }

TEST(PolyMeshIO, TruncatedFileNamesTheFile) {
    const auto dir = std::filesystem::temp_directory_path() / "froude_bad_mesh";
    std::filesystem::remove_all(dir);
    const Dict d = read_dictionary(std::filesystem::path(FROUDE_TEST_DATA) / "blockMesh" / "cavity" / "system" / "blockMeshDict");
    write_poly_mesh(block_mesh(d), dir);
    const std::string text = read_file(dir / "points");
    write_file_atomic(dir / "points", text.substr(0, text.size() / 2));
    try {
        read_poly_mesh(dir);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("froude_bad_mesh/points:"), std::string::npos) << e.what();
    }
}

TEST(AtomicWrite, CrashBeforeRenameKeepsPreviousFile) {
    const auto file = std::filesystem::temp_directory_path() / "froude_atomic" / "U";
    write_file_atomic(file, "old contents");
    set_atomic_write_hook([](const std::filesystem::path&) { throw std::runtime_error("simulated crash"); });
    EXPECT_THROW(write_file_atomic(file, "new contents"), std::runtime_error);
    set_atomic_write_hook({});
    EXPECT_EQ(read_file(file), "old contents");
    for (const auto& e : std::filesystem::directory_iterator(file.parent_path()))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left a temporary file";
}
