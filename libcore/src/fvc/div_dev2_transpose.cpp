#include "froude/core/fvc/fvc.hpp"

#include "froude/core/bc/coupled.hpp"
#include "froude/core/schemes/scheme_stream.hpp"

namespace froude::fvc {

namespace {

/// mu_cell(c): the coefficient in cell c; mu_face(p, i): on face i of patch p.
template <class CellCoeff, class FaceCoeff>
std::vector<Vec3> div_dev2_transpose_impl(const FvContext& fv, CellCoeff&& mu_cell, FaceCoeff&& mu_face, const VolField<Vec3>& U,
                                          const std::string& grad_key, const std::string& div_key) {
    const PolyMesh& mesh = fv.mesh();
    const auto gradU = grad(fv, U, grad_key);
    // The divergence scheme must be `Gauss <interpolation>`; the weights come from it.
    const Entry& e = fv.schemes().lookup(SchemeSection::div, div_key);
    TokenCursor spec(e.tokens(), e);
    read_scheme_name(spec, {"Gauss"}, "divergence scheme");
    read_scheme_name(spec, {"linear"}, "interpolation scheme of a stress divergence");
    spec.expect_end();

    std::vector<Tensor> tau(gradU.size());
    for (std::size_t c = 0; c < tau.size(); ++c) tau[c] = dev2(transpose(gradU[c])) * mu_cell(c);
    std::vector<Vec3> div(static_cast<std::size_t>(mesh.n_cells()));
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto Sf = mesh.face_areas();
    const auto w = mesh.weights();
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    for (std::size_t f = 0; f < n_int; ++f) {
        const auto P = static_cast<std::size_t>(own[f]), N = static_cast<std::size_t>(nei[f]);
        const Vec3 flux = dot(Sf[f], w[f] * tau[P] + (1 - w[f]) * tau[N]);
        div[P] += flux;
        div[N] -= flux;
    }
    for (std::size_t p = 0; p < U.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch)) continue;
        if (const CoupledBoundary<Vec3>* cb = U.boundary(p).coupled()) {
            // As an internal face, with the stress of the cell across.
            const auto tauN = cb->across(std::span<const Tensor>(tau));
            const auto wc = cb->weights();
            for (std::size_t i = 0; i < tauN.size(); ++i) {
                const std::size_t f = static_cast<std::size_t>(patch.start) + i;
                const auto P = static_cast<std::size_t>(own[f]);
                div[P] += dot(Sf[f], wc[i] * tau[P] + (1 - wc[i]) * tauN[i]);
            }
            continue;
        }
        const auto gc = U.boundary(p).gradient_coeffs();
        for (std::size_t i = 0; i < gc.internal.size(); ++i) {
            const std::size_t f = static_cast<std::size_t>(patch.start) + i;
            const auto P = static_cast<std::size_t>(own[f]);
            const Vec3 n = Sf[f] / mesh.face_mag_areas()[f];
            Vec3 sn;
            for (int k = 0; k < 3; ++k) sn[k] = gc.internal[i][k] * U.cells()[P][k] + gc.boundary[i][k];
            const Tensor grad_b = gradU[P] + outer(n, sn - dot(n, gradU[P]));
            div[P] += dot(Sf[f], dev2(transpose(grad_b)) * mu_face(p, i));
        }
    }
    const auto V = mesh.cell_volumes();
    for (std::size_t c = 0; c < div.size(); ++c) div[c] /= V[c];
    return div;
}

}  // namespace

std::vector<Vec3> div_dev2_transpose(const FvContext& fv, scalar nu, const VolField<Vec3>& U, const std::string& grad_key,
                                     const std::string& div_key) {
    return div_dev2_transpose_impl(fv, [nu](std::size_t) { return nu; }, [nu](std::size_t, std::size_t) { return nu; }, U, grad_key, div_key);
}

std::vector<Vec3> div_dev2_transpose(const FvContext& fv, const VolField<scalar>& mu, const VolField<Vec3>& U, const std::string& grad_key,
                                     const std::string& div_key) {
    const auto c = mu.cells();
    return div_dev2_transpose_impl(
        fv, [c](std::size_t i) { return c[i]; }, [&mu](std::size_t p, std::size_t i) { return mu.boundary(p).values()[i]; }, U, grad_key,
        div_key);
}

}  // namespace froude::fvc
