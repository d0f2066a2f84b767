// Halo exchange and reductions across MPI ranks (run under mpirun -np 2 and -np 3). Every rank
// builds the same whole mesh, splits it as decomposePar would and keeps its own part; the values
// received across each processor face must be those of the whole mesh's cell on the other side.
#include <gtest/gtest.h>

#include <cmath>

#include "froude/core/parallel/decomposition.hpp"
#include "froude/core/parallel/halo.hpp"
#include "meshes.hpp"

using namespace froude;

namespace {

PolyMesh box(int nx, int ny) { return test::mpi_box(nx, ny); }

scalar f(const Vec3& x) { return 1 + 2 * x.x() - 3 * x.y() + x.x() * x.y(); }
Vec3 g(const Vec3& x) { return {x.y(), -x.x(), 7}; }

/// Exchanges f and g on this rank's part of `whole` split by `proc`; checks every processor face.
void check_exchange(const PolyMesh& whole, const std::vector<label>& proc) {
    const Communicator& comm = Communicator::world();
    auto subs = split_mesh(whole, proc, comm.size());
    const SubMesh& mine = subs[static_cast<std::size_t>(comm.rank())];
    const Halo halo(mine.mesh, comm);
    std::vector<scalar> fs;
    std::vector<Vec3> gs;
    for (const Vec3& c : mine.mesh.cell_centres()) {
        fs.push_back(f(c));
        gs.push_back(g(c));
    }
    // The value each rank computes for a cell is from its own sub-mesh's centre (which may differ
    // from the whole mesh's in the last bit): index every whole cell to its sub-mesh cell.
    std::vector<const Vec3*> centre_of(static_cast<std::size_t>(whole.n_cells()));
    for (const SubMesh& s : subs) {
        for (std::size_t c = 0; c < s.cell_addressing.size(); ++c) centre_of[static_cast<std::size_t>(s.cell_addressing[c])] = &s.mesh.cell_centres()[c];
    }
    const auto fr = halo.exchange<scalar>(fs);
    const auto gr = halo.exchange<Vec3>(gs);
    ASSERT_EQ(fr.size(), halo.patches().size());
    label checked = 0;
    for (std::size_t k = 0; k < halo.patches().size(); ++k) {
        const Patch& p = mine.mesh.patches()[static_cast<std::size_t>(halo.patches()[k])];
        ASSERT_EQ(fr[k].size(), static_cast<std::size_t>(p.size));
        for (label i = 0; i < p.size; ++i) {
            const label a = mine.face_addressing[static_cast<std::size_t>(p.start + i)];
            const auto w = static_cast<std::size_t>(std::abs(a) - 1);
            // The whole mesh's cell across the face: the neighbour if this side owned it, else the owner.
            const auto other = static_cast<std::size_t>(a > 0 ? whole.neighbour()[w] : whole.owner()[w]);
            EXPECT_EQ(proc[other], halo.neighbours()[k]);
            EXPECT_EQ(fr[k][static_cast<std::size_t>(i)], f(*centre_of[other]));
            EXPECT_EQ(gr[k][static_cast<std::size_t>(i)], g(*centre_of[other]));
            ++checked;
        }
    }
    // Every interface face is seen from both sides.
    label faces_between = 0;
    for (label face = 0; face < whole.n_internal_faces(); ++face) {
        faces_between += proc[static_cast<std::size_t>(whole.owner()[static_cast<std::size_t>(face)])] !=
                         proc[static_cast<std::size_t>(whole.neighbour()[static_cast<std::size_t>(face)])];
    }
    EXPECT_EQ(comm.sum(static_cast<long long>(checked)), 2LL * faces_between);
}

}  // namespace

TEST(Halo, SimpleStripsExchangeTheNeighbourCellsValues) {
    const PolyMesh whole = box(12, 5);
    const Communicator& comm = Communicator::world();
    const auto proc = decompose(whole, parse_dictionary("numberOfSubdomains " + std::to_string(comm.size()) +
                                                            "; method simple; coeffs { n (" + std::to_string(comm.size()) + " 1 1); }",
                                                        "decomposeParDict"));
    check_exchange(whole, proc);
}

TEST(Halo, ACellTouchingSeveralProcessors) {
    // 3 x 2 cells; cell 0 (lower left) on rank 0 has faces to cell 1 (rank 1) and cell 3 (the
    // last rank), so its two processor patches lead to different ranks.
    const Communicator& comm = Communicator::world();
    const PolyMesh whole = box(3, 2);
    const label last = comm.size() - 1;
    const std::vector<label> proc{0, 1, 1, last, last, last};
    check_exchange(whole, proc);
    if (comm.rank() == 0) {
        auto subs = split_mesh(whole, proc, comm.size());
        EXPECT_EQ(Halo(subs[0].mesh, comm).patches().size(), comm.size() == 2 ? 1u : 2u);
    }
}

TEST(Communicator, Reductions) {
    const Communicator& comm = Communicator::world();
    const int n = comm.size();
    EXPECT_EQ(comm.sum(static_cast<scalar>(comm.rank() + 1)), n * (n + 1) / 2.0);
    EXPECT_EQ(comm.max(static_cast<scalar>(comm.rank())), n - 1);
    EXPECT_EQ(comm.min(static_cast<scalar>(comm.rank())), 0);
    std::vector<scalar> v{1.0, static_cast<scalar>(comm.rank())};
    comm.sum(v);
    EXPECT_EQ(v[0], n);
    EXPECT_EQ(v[1], n * (n - 1) / 2.0);
}

TEST(Halo, AMeshOfAnotherProcessorIsAnError) {
    // Two processors (lower and upper rows); every rank reads a part that is not its own.
    const Communicator& comm = Communicator::world();
    const PolyMesh whole = box(4, 2);
    const std::vector<label> proc{0, 0, 0, 0, 1, 1, 1, 1};
    const auto subs = split_mesh(whole, proc, 2);
    const SubMesh& other = subs[static_cast<std::size_t>((comm.rank() + 1) % 2)];
    std::string error = "<no error>";
    try {
        const Halo h(other.mesh, comm);
    } catch (const std::exception& e) {
        error = e.what();
    }
    EXPECT_NE(error.find("read by rank " + std::to_string(comm.rank())), std::string::npos) << error;
    EXPECT_NE(error.find("each rank reads its own processorN directory"), std::string::npos) << error;
}
