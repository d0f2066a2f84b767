// Domain decomposition: the methods' cuts and the processor sub-meshes (every cell and face once,
// processor patches that match face by face on both sides, OpenFOAM's addressing conventions).
#include <gtest/gtest.h>

#include <map>

#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/parallel/decomposition.hpp"
#include "test_helpers.hpp"

using namespace froude;
using froude::test::error_of;

namespace {

/// nx x ny x 1 cells on a 2 x 1 box (2-D: front and back empty).
PolyMesh box(int nx, int ny) {
    return block_mesh(parse_dictionary(R"(
vertices ((0 0 0) (2 0 0) (2 1 0) (0 1 0) (0 0 0.1) (2 0 0.1) (2 1 0.1) (0 1 0.1));
blocks ( hex (0 1 2 3 4 5 6 7) ()" + std::to_string(nx) + " " + std::to_string(ny) + R"( 1) simpleGrading (1 1 1) );
boundary (
    left { type patch; faces ((0 4 7 3)); }
    right { type patch; faces ((1 2 6 5)); }
    walls { type wall; faces ((0 1 5 4) (3 7 6 2)); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
)", "blockMeshDict"));
}

Dict decompose_dict(const std::string& body) { return parse_dictionary(body, "system/decomposeParDict"); }

/// Checks the sub-meshes against the whole mesh: cells, faces, processor patch pairs, addressing.
void expect_consistent(const PolyMesh& whole, const std::vector<label>& proc, const std::vector<SubMesh>& subs) {
    std::vector<int> cell_seen(static_cast<std::size_t>(whole.n_cells()), 0), face_seen(static_cast<std::size_t>(whole.n_faces()), 0);
    scalar volume = 0;
    std::map<std::pair<label, label>, const Patch*> proc_patches;
    for (std::size_t p = 0; p < subs.size(); ++p) {
        const SubMesh& s = subs[p];
        ASSERT_EQ(s.cell_addressing.size(), static_cast<std::size_t>(s.mesh.n_cells()));
        for (std::size_t c = 0; c < s.cell_addressing.size(); ++c) {
            const auto w = static_cast<std::size_t>(s.cell_addressing[c]);
            ++cell_seen[w];
            EXPECT_EQ(proc[w], static_cast<label>(p));
            EXPECT_NEAR(mag(s.mesh.cell_centres()[c] - whole.cell_centres()[w]), 0, 1e-14);
            volume += s.mesh.cell_volumes()[c];
        }
        ASSERT_EQ(s.face_addressing.size(), static_cast<std::size_t>(s.mesh.n_faces()));
        for (label f = 0; f < s.mesh.n_faces(); ++f) {
            const label a = s.face_addressing[static_cast<std::size_t>(f)];
            const auto w = static_cast<std::size_t>(std::abs(a) - 1);
            ++face_seen[w];
            // A flipped face (negative address) points the other way.
            const Vec3 expected = whole.face_areas()[w] * (a > 0 ? 1.0 : -1.0);
            EXPECT_NEAR(mag(s.mesh.face_areas()[static_cast<std::size_t>(f)] - expected), 0, 1e-14);
        }
        ASSERT_EQ(s.boundary_addressing.size(), s.mesh.patches().size());
        for (std::size_t i = 0; i < s.mesh.patches().size(); ++i) {
            const Patch& patch = s.mesh.patches()[i];
            if (i < whole.patches().size()) {
                EXPECT_EQ(s.boundary_addressing[i], static_cast<label>(i));
                EXPECT_EQ(patch.name, whole.patches()[i].name);
                continue;
            }
            EXPECT_EQ(s.boundary_addressing[i], -1);
            EXPECT_EQ(patch.type, "processor");
            label me = -1, other = -1;
            for (const auto& [k, v] : patch.extra) {
                if (k == "myProcNo") me = std::stoi(v);
                if (k == "neighbProcNo") other = std::stoi(v);
            }
            EXPECT_EQ(me, static_cast<label>(p));
            EXPECT_EQ(patch.name, processor_patch_name(me, other));
            proc_patches[{me, other}] = &patch;
        }
    }
    for (int n : cell_seen) EXPECT_EQ(n, 1);
    // Faces between processors appear on both sides, every other face once.
    for (label f = 0; f < whole.n_faces(); ++f) {
        const bool between = f < whole.n_internal_faces() &&
                             proc[static_cast<std::size_t>(whole.owner()[static_cast<std::size_t>(f)])] !=
                                 proc[static_cast<std::size_t>(whole.neighbour()[static_cast<std::size_t>(f)])];
        EXPECT_EQ(face_seen[static_cast<std::size_t>(f)], between ? 2 : 1) << "face " << f;
    }
    scalar whole_volume = 0;
    for (scalar v : whole.cell_volumes()) whole_volume += v;
    EXPECT_NEAR(volume, whole_volume, 1e-12);
    // The two sides of each processor interface: the same faces in the same order, opposite normals.
    for (const auto& [key, patch] : proc_patches) {
        const auto it = proc_patches.find({key.second, key.first});
        ASSERT_NE(it, proc_patches.end()) << patch->name << " has no partner";
        const Patch& other = *it->second;
        ASSERT_EQ(patch->size, other.size);
        const PolyMesh& a = subs[static_cast<std::size_t>(key.first)].mesh;
        const PolyMesh& b = subs[static_cast<std::size_t>(key.second)].mesh;
        for (label i = 0; i < patch->size; ++i) {
            const auto fa = static_cast<std::size_t>(patch->start + i), fb = static_cast<std::size_t>(other.start + i);
            EXPECT_NEAR(mag(a.face_centres()[fa] - b.face_centres()[fb]), 0, 1e-14);
            EXPECT_NEAR(mag(a.face_areas()[fa] + b.face_areas()[fb]), 0, 1e-14);
        }
    }
}

}  // namespace

TEST(Decomposition, SimpleCutsEqualCountsAndSubMeshesMatchTheWholeMesh) {
    const PolyMesh mesh = box(20, 10);
    const auto proc = decompose(mesh, decompose_dict("numberOfSubdomains 4; method simple; simpleCoeffs { n (2 2 1); delta 0.001; }"));
    std::vector<int> count(4, 0);
    for (label p : proc) ++count[static_cast<std::size_t>(p)];
    for (int n : count) EXPECT_EQ(n, 50);
    // x first: processor 0 holds the left half's lower half.
    for (std::size_t c = 0; c < proc.size(); ++c) {
        const Vec3 x = mesh.cell_centres()[c];
        EXPECT_EQ(proc[c], (x.x() > 1 ? 1 : 0) + (x.y() > 0.5 ? 2 : 0));
    }
    const auto subs = split_mesh(mesh, proc, 4);
    expect_consistent(mesh, proc, subs);
    // Processor 0 touches 1 and 2 across faces (3 only at a corner point): two processor patches.
    EXPECT_EQ(subs[0].mesh.patches().size(), mesh.patches().size() + 2);
}

TEST(Decomposition, HierarchicalCutsAlongTheOrder) {
    const PolyMesh mesh = box(9, 7);
    const auto proc = decompose(mesh, decompose_dict("numberOfSubdomains 6; method hierarchical; coeffs { n (3 2 1); order yxz; }"));
    std::vector<int> count(6, 0);
    for (label p : proc) ++count[static_cast<std::size_t>(p)];
    // 63 cells: y first into 2 (32, 31), each into 3 along x.
    int total = 0;
    for (int n : count) {
        EXPECT_GE(n, 10);
        EXPECT_LE(n, 11);
        total += n;
    }
    EXPECT_EQ(total, 63);
    // order yxz: processors 0-2 below 3-5 (the first cut is along y), each row cut along x.
    scalar lower_top = -1, upper_bottom = 2;
    for (std::size_t c = 0; c < proc.size(); ++c) {
        const scalar y = mesh.cell_centres()[c].y();
        if (proc[c] < 3) lower_top = std::max(lower_top, y);
        else upper_bottom = std::min(upper_bottom, y);
    }
    EXPECT_LE(lower_top, upper_bottom + 1e-12);
    const auto subs = split_mesh(mesh, proc, 6);
    expect_consistent(mesh, proc, subs);
}

TEST(Decomposition, BadDictionariesNameTheKey) {
    const PolyMesh mesh = box(4, 2);
    EXPECT_NE(error_of([&] { decompose(mesh, decompose_dict("numberOfSubdomains 4; method simple; simpleCoeffs { n (3 1 1); }")); })
                  .find("the product of n is 3, numberOfSubdomains is 4"),
              std::string::npos);
    EXPECT_NE(error_of([&] { decompose(mesh, decompose_dict("numberOfSubdomains 2; method scoth; coeffs { n (2 1 1); }")); }).find("scoth"),
              std::string::npos);
    EXPECT_NE(error_of([&] { decompose(mesh, decompose_dict("numberOfSubdomains 2; method simple;")); }).find("simpleCoeffs"),
              std::string::npos);
    EXPECT_NE(error_of([&] { decompose(mesh, decompose_dict("numberOfSubdomains 9; method simple; coeffs { n (9 1 1); }")); })
                  .find("exceeds the 8 cells"),
              std::string::npos);
}

namespace {

/// Cells per processor and processor faces (internal faces between processors) of a partition.
std::pair<std::vector<label>, label> partition_stats(const PolyMesh& mesh, const std::vector<label>& proc, label n) {
    std::vector<label> count(static_cast<std::size_t>(n), 0);
    for (label p : proc) ++count[static_cast<std::size_t>(p)];
    label cut = 0;
    for (label f = 0; f < mesh.n_internal_faces(); ++f) {
        cut += proc[static_cast<std::size_t>(mesh.owner()[static_cast<std::size_t>(f)])] != proc[static_cast<std::size_t>(mesh.neighbour()[static_cast<std::size_t>(f)])];
    }
    return {count, cut};
}

}  // namespace

TEST(Decomposition, ScotchAndMetisBalanceTheCellsWithASmallCut) {
    const PolyMesh mesh = box(40, 20);  // 800 cells
    for (const char* method : {"scotch", "metis"}) {
        SCOPED_TRACE(method);
        const Dict d = decompose_dict(std::string("numberOfSubdomains 4; method ") + method + ";");
        const auto proc = decompose(mesh, d);
        const auto [count, cut] = partition_stats(mesh, proc, 4);
        for (label c : count) EXPECT_NEAR(c, 200, 200 * 0.05);  // within 5% of the mean
        // The best cut of a 40 x 20 box into four equal parts is 60 faces (four strips, or 2 x 2
        // blocks); a graph partitioner stays within 25% of it.
        EXPECT_LE(cut, 75);
        EXPECT_EQ(decompose(mesh, d), proc);  // repeatable
        expect_consistent(mesh, proc, split_mesh(mesh, proc, 4));
    }
}

TEST(Decomposition, ProcessorWeightsShareTheCellsInProportion) {
    const PolyMesh mesh = box(40, 20);
    for (const char* method : {"scotch", "metis"}) {
        SCOPED_TRACE(method);
        const auto proc = decompose(mesh, decompose_dict(std::string("numberOfSubdomains 2; method ") + method + "; " + method +
                                                         "Coeffs { processorWeights (1 3); }"));
        const auto [count, cut] = partition_stats(mesh, proc, 2);
        EXPECT_NEAR(count[0], 200, 200 * 0.1);
        EXPECT_NEAR(count[1], 600, 600 * 0.1);
    }
    EXPECT_NE(error_of([&] { decompose(mesh, decompose_dict("numberOfSubdomains 2; method scotch; scotchCoeffs { processorWeights (1 2 3); }")); })
                  .find("processorWeights has 3 values for 2 subdomains"),
              std::string::npos);
    EXPECT_NE(error_of([&] { decompose(mesh, decompose_dict("numberOfSubdomains 2; method metis; metisCoeffs { method kway; }")); }).find("k-way"),
              std::string::npos);
}
