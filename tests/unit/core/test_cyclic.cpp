// Cyclic (periodic) patch pairs: face matching, blockMesh ordering, errors, and the coupled condition.
#include <gtest/gtest.h>

#include <numeric>

#include "froude/core/bc/cyclic.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/cyclic_pairing.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"
#include "test_helpers.hpp"

using namespace froude;

namespace {

const std::filesystem::path data_dir = std::filesystem::path(FROUDE_TEST_DATA) / "blockMesh";

/// The two-block periodic channel of tests/data/blockMesh/cyclic, with the right half's block faces
/// listed in `right_faces` order (and the walls' faces swappable, for a broken pair).
PolyMesh channel(const std::string& right_faces, const std::string& right_extra = "", const std::string& wall_faces = "(0 1 5 4) (9 11 10 8)") {
    const std::string text = R"(
convertToMeters 1;
vertices ((0 0 0) (2 0 0) (2 0.4 0) (0 0.4 0) (0 0 0.1) (2 0 0.1) (2 0.4 0.1) (0 0.4 0.1)
          (2 1 0) (0 1 0) (2 1 0.1) (0 1 0.1));
blocks (hex (0 1 2 3 4 5 6 7) (3 4 1) simpleGrading (1 2 1) hex (3 2 8 9 7 6 10 11) (3 5 1) simpleGrading (1 0.5 1));
boundary
(
    left  { type cyclic; neighbourPatch right; faces ((0 4 7 3) (3 7 11 9)); }
    right { type cyclic; neighbourPatch left; )" + right_extra + " faces (" + right_faces + R"(); }
    walls { type wall; faces ()" + wall_faces + R"(); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7) (3 9 8 2) (7 6 10 11)); }
);
)";
    return block_mesh(parse_dictionary(text, "blockMeshDict"));
}

void expect_faces_match(const PolyMesh& mesh, const CyclicPairing& pr) {
    const Patch& a = mesh.patches()[static_cast<std::size_t>(pr.patch)];
    const Patch& b = mesh.patches()[static_cast<std::size_t>(pr.partner)];
    for (label i = 0; i < a.size; ++i) {
        const Vec3 ca = mesh.face_centres()[static_cast<std::size_t>(a.start + i)];
        const Vec3 cb = mesh.face_centres()[static_cast<std::size_t>(b.start + pr.partner_face[static_cast<std::size_t>(i)])];
        EXPECT_LT(mag(ca + pr.separation - cb), 1e-12) << "face " << i;
    }
}

}  // namespace

TEST(CyclicPairing, HalvesOfTheOpenFoamMeshPairFaceByFace) {
    const PolyMesh mesh = read_poly_mesh(data_dir / "cyclic" / "constant" / "polyMesh");
    const CyclicPairing pr = cyclic_pairing(mesh, mesh.find_patch("left"));
    EXPECT_EQ(pr.partner, mesh.find_patch("right"));
    EXPECT_LT(mag(pr.separation - Vec3(2, 0, 0)), 1e-14);
    std::vector<label> identity(pr.partner_face.size());
    std::iota(identity.begin(), identity.end(), 0);
    EXPECT_EQ(pr.partner_face, identity);
    expect_faces_match(mesh, pr);
    const CyclicPairing back = cyclic_pairing(mesh, mesh.find_patch("right"));
    EXPECT_LT(mag(back.separation + Vec3(2, 0, 0)), 1e-14);
}

TEST(CyclicPairing, BlockMeshOrdersASecondHalfListedInAnotherBlockOrder) {
    // OpenFOAM's blockMesh stops here ("face 0 area does not match neighbour"); Froude's reorders.
    const PolyMesh mesh = channel("(2 8 10 6) (1 2 6 5)");
    const CyclicPairing pr = cyclic_pairing(mesh, mesh.find_patch("left"));
    for (std::size_t i = 0; i < pr.partner_face.size(); ++i) EXPECT_EQ(pr.partner_face[i], static_cast<label>(i));
    expect_faces_match(mesh, pr);
}

TEST(CyclicPairing, FacesOutOfOrderArePairedByTheirCentres) {
    const PolyMesh ordered = read_poly_mesh(data_dir / "cyclic" / "constant" / "polyMesh");
    // The right half's faces reversed, as another mesher might write them.
    const Patch& right = ordered.patches()[static_cast<std::size_t>(ordered.find_patch("right"))];
    std::vector<label> offsets{0}, labels, owner;
    for (label f = 0; f < ordered.n_faces(); ++f) {
        const label g = f >= right.start && f < right.start + right.size ? right.start + right.size - 1 - (f - right.start) : f;
        const auto pts = ordered.face(g);
        labels.insert(labels.end(), pts.begin(), pts.end());
        offsets.push_back(static_cast<label>(labels.size()));
        owner.push_back(ordered.owner()[static_cast<std::size_t>(g)]);
    }
    const auto pts = ordered.points();
    const auto nei = ordered.neighbour();
    const PolyMesh mesh(std::vector<Vec3>(pts.begin(), pts.end()), offsets, labels, owner, std::vector<label>(nei.begin(), nei.end()),
                        ordered.patches());
    const CyclicPairing pr = cyclic_pairing(mesh, mesh.find_patch("left"));
    for (label i = 0; i < right.size; ++i) EXPECT_EQ(pr.partner_face[static_cast<std::size_t>(i)], right.size - 1 - i);
    expect_faces_match(mesh, pr);
    // with_cyclic_faces_in_order restores OpenFOAM's order.
    const PolyMesh restored = with_cyclic_faces_in_order(PolyMesh(std::vector<Vec3>(pts.begin(), pts.end()), offsets, labels, owner,
                                                                  std::vector<label>(nei.begin(), nei.end()), ordered.patches()));
    EXPECT_TRUE(std::ranges::equal(restored.owner(), ordered.owner()));
    EXPECT_TRUE(std::ranges::equal(restored.face_point_labels(), ordered.face_point_labels()));
}

TEST(CyclicPairing, MismatchedHalvesAreErrorsNamingThePatch) {
    using test::error_of;
    // The right half given as the walls' faces: 6 faces against 9.
    EXPECT_NE(error_of([] { channel("(0 1 5 4) (9 11 10 8)", "", "(1 2 6 5) (2 8 10 6)"); })
                  .find("cyclic patch 'left': 9 faces, but its neighbourPatch 'right' has 6"),
              std::string::npos);
    EXPECT_NE(error_of([] { channel("(1 2 6 5) (2 8 10 6)", "transform rotational;"); }).find("rotational cyclics are not supported"),
              std::string::npos);
    EXPECT_NE(error_of([] { channel("(1 2 6 5) (2 8 10 6)", "transform translational; separationVector (1 0 0);"); })
                  .find("separationVector (1 0 0) does not map it"),
              std::string::npos);
    EXPECT_EQ(error_of([] { channel("(1 2 6 5) (2 8 10 6)", "transform translational; separationVector (-2 0 0);"); }), "<no error>");
    const std::string lonely = error_of([] {
        block_mesh(parse_dictionary(R"(
vertices ((0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1));
blocks (hex (0 1 2 3 4 5 6 7) (1 1 1) simpleGrading (1 1 1));
boundary ( left { type cyclic; neighbourPatch rihgt; faces ((0 4 7 3)); } right { type cyclic; neighbourPatch left; faces ((1 2 6 5)); } );
)", "blockMeshDict"));
    });
    EXPECT_NE(lonely.find("neighbourPatch 'rihgt' is not a patch of the mesh"), std::string::npos) << lonely;
}

TEST(CyclicBoundary, TheCellsAcrossAreThePartnersWithTheirCentresMovedBack) {
    const PolyMesh mesh = read_poly_mesh(data_dir / "cyclic" / "constant" / "polyMesh");
    const label left = mesh.find_patch("left");
    std::vector<scalar> x(static_cast<std::size_t>(mesh.n_cells()));
    for (std::size_t c = 0; c < x.size(); ++c) x[c] = mesh.cell_centres()[c].x();
    const Dict params = parse_dictionary("type cyclic;", "U");
    const Cyclic<scalar> bc(mesh, left, params, x);
    const Patch& p = mesh.patches()[static_cast<std::size_t>(left)];
    for (label i = 0; i < p.size; ++i) {
        const auto f = static_cast<std::size_t>(p.start + i);
        const Vec3 CP = mesh.cell_centres()[static_cast<std::size_t>(mesh.owner()[f])];
        // The left half's owner cells are the first column (x = 1/3); across lies the last column (x = 5/3) moved back by 2.
        EXPECT_NEAR(bc.neighbour_values()[static_cast<std::size_t>(i)], 2 - CP.x(), 1e-12);
        EXPECT_NEAR(bc.deltas()[static_cast<std::size_t>(i)].x(), -2 * CP.x(), 1e-12);
        EXPECT_NEAR(bc.deltas()[static_cast<std::size_t>(i)].y(), 0, 1e-12);
        EXPECT_NEAR(bc.weights()[static_cast<std::size_t>(i)], 0.5, 1e-12);
        EXPECT_NEAR(bc.values()[static_cast<std::size_t>(i)], 1.0, 1e-12);  // the face value: average of 1/3 and 5/3
    }
}
