#include "froude/core/parallel/graph_partition.hpp"

#include <metis.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>

// scotch.h wants stdio and stdint first.
#include <scotch.h>

#include "froude/core/util/error.hpp"

namespace froude {

namespace {

/// The cell graph in CSR form: the neighbours of cell c are adjacency[offsets[c] .. offsets[c+1]).
struct CellGraph {
    std::vector<label> offsets, adjacency;
};

CellGraph cell_graph(const PolyMesh& mesh) {
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    const auto own = mesh.owner(), nei = mesh.neighbour();
    CellGraph g;
    g.offsets.assign(n + 1, 0);
    for (std::size_t f = 0; f < nei.size(); ++f) {
        ++g.offsets[static_cast<std::size_t>(own[f]) + 1];
        ++g.offsets[static_cast<std::size_t>(nei[f]) + 1];
    }
    for (std::size_t c = 0; c < n; ++c) g.offsets[c + 1] += g.offsets[c];
    g.adjacency.resize(static_cast<std::size_t>(g.offsets[n]));
    std::vector<label> fill(g.offsets.begin(), g.offsets.end() - 1);
    for (std::size_t f = 0; f < nei.size(); ++f) {
        g.adjacency[static_cast<std::size_t>(fill[static_cast<std::size_t>(own[f])]++)] = nei[f];
        g.adjacency[static_cast<std::size_t>(fill[static_cast<std::size_t>(nei[f])]++)] = own[f];
    }
    return g;
}

/// processorWeights (n positive numbers), or empty.
std::vector<scalar> processor_weights(const Dict* coeffs, label n_parts) {
    if (!coeffs) return {};
    const Entry* e = coeffs->find("processorWeights");
    if (!e) return {};
    const auto w = e->get<std::vector<scalar>>();
    if (static_cast<label>(w.size()) != n_parts) {
        e->fail("processorWeights has " + std::to_string(w.size()) + " values for " + std::to_string(n_parts) + " subdomains",
                "one weight per subdomain");
    }
    for (scalar x : w) {
        if (!(x > 0)) e->fail("processor weights must be positive", "numbers > 0");
    }
    return w;
}

void check_partition(const std::vector<label>& part, label n_parts, const char* library) {
    for (label p : part) FROUDE_REQUIRE(p >= 0 && p < n_parts, std::string(library) + " returned processor " + std::to_string(p));
}

}  // namespace

std::vector<label> scotch_partition(const PolyMesh& mesh, label n_parts, const Dict* coeffs) {
    static_assert(sizeof(SCOTCH_Num) == sizeof(label), "Debian's libscotch numbers with 32-bit ints, as Froude's labels");
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    std::vector<label> part(n, 0);
    const auto weights = processor_weights(coeffs, n_parts);
    std::string strategy;
    if (coeffs) {
        if (const Entry* e = coeffs->find("strategy")) strategy = e->get<std::string>();
    }
    if (n_parts == 1) return part;
    CellGraph g = cell_graph(mesh);
    SCOTCH_Graph graph, bound;
    SCOTCH_Strat strat;
    SCOTCH_Arch arch;
    SCOTCH_Context context;
    FROUDE_REQUIRE(SCOTCH_graphInit(&graph) == 0 && SCOTCH_graphInit(&bound) == 0, "SCOTCH_graphInit failed");
    SCOTCH_stratInit(&strat);
    SCOTCH_archInit(&arch);
    // Debian's scotch maps with threads: only a deterministic context with a fixed seed gives the
    // same partition on every run.
    SCOTCH_contextInit(&context);
    SCOTCH_contextOptionSetNum(&context, SCOTCH_OPTIONNUMDETERMINISTIC, 1);
    SCOTCH_contextOptionSetNum(&context, SCOTCH_OPTIONNUMRANDOMFIXEDSEED, 1);
    auto cleanup = [&] {
        SCOTCH_archExit(&arch);
        SCOTCH_stratExit(&strat);
        SCOTCH_graphExit(&bound);
        SCOTCH_graphExit(&graph);
        SCOTCH_contextExit(&context);
    };
    int status = SCOTCH_graphBuild(&graph, 0, static_cast<SCOTCH_Num>(n), g.offsets.data(), nullptr, nullptr, nullptr,
                                   static_cast<SCOTCH_Num>(g.adjacency.size()), g.adjacency.data(), nullptr);
    if (status == 0) status = SCOTCH_graphCheck(&graph);
    if (status == 0 && !strategy.empty()) {
        if (SCOTCH_stratGraphMap(&strat, strategy.c_str()) != 0) {
            cleanup();
            coeffs->at("strategy").fail("scotch does not accept this mapping strategy", "a SCOTCH graph-mapping strategy string");
        }
    }
    if (status == 0) {
        if (weights.empty()) {
            status = SCOTCH_archCmplt(&arch, static_cast<SCOTCH_Num>(n_parts));
        } else {
            // Integer weights in proportion (scotch takes integers).
            const scalar wmin = *std::min_element(weights.begin(), weights.end());
            std::vector<SCOTCH_Num> w;
            for (scalar x : weights) w.push_back(static_cast<SCOTCH_Num>(std::lround(100 * x / wmin)));
            status = SCOTCH_archCmpltw(&arch, static_cast<SCOTCH_Num>(n_parts), w.data());
        }
    }
    if (status == 0) status = SCOTCH_contextBindGraph(&context, &graph, &bound);
    if (status == 0) {
        SCOTCH_contextRandomReset(&context);
        status = SCOTCH_graphMap(&bound, &arch, &strat, part.data());
    }
    cleanup();
    FROUDE_REQUIRE(status == 0, "scotch failed to partition the cell graph (" + std::to_string(n) + " cells into " + std::to_string(n_parts) + ")");
    check_partition(part, n_parts, "scotch");
    return part;
}

std::vector<label> metis_partition(const PolyMesh& mesh, label n_parts, const Dict* coeffs) {
    static_assert(sizeof(idx_t) == sizeof(label), "Debian's METIS indexes with 32-bit ints, as Froude's labels");
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    std::vector<label> part(n, 0);
    const auto weights = processor_weights(coeffs, n_parts);
    bool recursive = false;
    if (coeffs) {
        if (coeffs->find("method")) recursive = coeffs->get_choice("method", {"k-way", "recursive"}) == "recursive";
        if (const Entry* o = coeffs->find("options")) o->mark_read();  // METIS option arrays: the defaults are used
    }
    if (n_parts == 1) return part;
    CellGraph g = cell_graph(mesh);
    idx_t nvtxs = static_cast<idx_t>(n), ncon = 1, nparts = n_parts, objval = 0;
    std::vector<real_t> tpwgts;
    if (!weights.empty()) {
        const scalar total = std::accumulate(weights.begin(), weights.end(), 0.0);
        for (scalar x : weights) tpwgts.push_back(static_cast<real_t>(x / total));
    }
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_NUMBERING] = 0;
    real_t* tp = tpwgts.empty() ? nullptr : tpwgts.data();
    const int status = recursive ? METIS_PartGraphRecursive(&nvtxs, &ncon, g.offsets.data(), g.adjacency.data(), nullptr, nullptr, nullptr,
                                                            &nparts, tp, nullptr, options, &objval, part.data())
                                 : METIS_PartGraphKway(&nvtxs, &ncon, g.offsets.data(), g.adjacency.data(), nullptr, nullptr, nullptr,
                                                       &nparts, tp, nullptr, options, &objval, part.data());
    FROUDE_REQUIRE(status == METIS_OK, "METIS failed to partition the cell graph (status " + std::to_string(status) + ")");
    check_partition(part, n_parts, "METIS");
    return part;
}

}  // namespace froude
