#pragma once
// Green-Gauss gradient from face values (private to libcore): grad_P = sum_f S_f phi_f / V_P over
// the cell's faces (outward S_f), empty patches skipped.
#include <span>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"
#include "froude/core/schemes/fv_context.hpp"

namespace froude::detail {

template <class T>
std::vector<grad_t<T>> gauss_grad(const PolyMesh& mesh, std::span<const T> face_values) {
    std::vector<grad_t<T>> g(static_cast<std::size_t>(mesh.n_cells()));
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto Sf = mesh.face_areas();
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    for (std::size_t f = 0; f < n_int; ++f) {
        const grad_t<T> s = outer(Sf[f], face_values[f]);
        g[static_cast<std::size_t>(own[f])] += s;
        g[static_cast<std::size_t>(nei[f])] -= s;
    }
    for (const Patch& p : mesh.patches()) {
        if (FvContext::is_empty(p)) continue;
        for (auto f = static_cast<std::size_t>(p.start); f < static_cast<std::size_t>(p.start + p.size); ++f) {
            g[static_cast<std::size_t>(own[f])] += outer(Sf[f], face_values[f]);
        }
    }
    const auto V = mesh.cell_volumes();
    for (std::size_t c = 0; c < g.size(); ++c) g[c] /= V[c];
    return g;
}

}  // namespace froude::detail
