#include "froude/core/fvm/fv_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "froude/core/bc/coupled.hpp"
#include "froude/core/linear/coupled_rows.hpp"
#include "froude/core/linear/matrix_interfaces.hpp"

namespace froude {

namespace {

template <class T>
scalar cmpt_av(const T& v) {
    scalar s = 0;
    for (int c = 0; c < n_components_v<T>; ++c) s += component(v, c);
    return s / n_components_v<T>;
}
template <class T>
scalar cmpt_max_mag(const T& v) {
    scalar s = 0;
    for (int c = 0; c < n_components_v<T>; ++c) s = std::max(s, std::abs(component(v, c)));
    return s;
}
template <class T>
scalar cmpt_min(const T& v) {
    scalar s = component(v, 0);
    for (int c = 1; c < n_components_v<T>; ++c) s = std::min(s, component(v, c));
    return s;
}
template <class T>
T cmpt_multiply(const T& a, const T& b) {
    T r{};
    for (int c = 0; c < n_components_v<T>; ++c) component(r, c) = component(a, c) * component(b, c);
    return r;
}

}  // namespace

template <class T>
FvMatrix<T>::FvMatrix(const FvContext& fv, VolField<T>& psi)
    : fv_(&fv), psi_(&psi), A_(fv.pattern()), source_(static_cast<std::size_t>(fv.mesh().n_cells())) {
    const auto& patches = fv.mesh().patches();
    internal_.resize(patches.size());
    boundary_.resize(patches.size());
    for (std::size_t p = 0; p < patches.size(); ++p) {
        const auto n = FvContext::is_empty(patches[p]) ? 0 : static_cast<std::size_t>(patches[p].size);
        internal_[p].assign(n, T{});
        boundary_[p].assign(n, T{});
    }
}

template <class T>
FvMatrix<T>& FvMatrix<T>::operator+=(const FvMatrix& o) {
    FROUDE_REQUIRE(psi_ == o.psi_, "adding equations of different fields (" + psi_->name() + ", " + o.psi_->name() + ")");
    auto a = A_.values();
    const auto b = o.A_.values();
    for (std::size_t i = 0; i < a.size(); ++i) a[i] += b[i];
    for (std::size_t i = 0; i < source_.size(); ++i) source_[i] += o.source_[i];
    for (std::size_t p = 0; p < internal_.size(); ++p) {
        for (std::size_t i = 0; i < internal_[p].size(); ++i) {
            internal_[p][i] += o.internal_[p][i];
            boundary_[p][i] += o.boundary_[p][i];
        }
    }
    if (!o.face_flux_correction_.empty()) {
        // Internal faces only, or every face (with coupled patches).
        if (face_flux_correction_.size() < o.face_flux_correction_.size()) face_flux_correction_.resize(o.face_flux_correction_.size(), T{});
        for (std::size_t i = 0; i < o.face_flux_correction_.size(); ++i) face_flux_correction_[i] += o.face_flux_correction_[i];
    }
    return *this;
}

template <class T>
FvMatrix<T>& FvMatrix<T>::operator*=(scalar s) {
    for (auto& v : A_.values()) v *= s;
    for (auto& v : source_) v *= s;
    for (std::size_t p = 0; p < internal_.size(); ++p) {
        for (auto& v : internal_[p]) v *= s;
        for (auto& v : boundary_[p]) v *= s;
    }
    for (auto& v : face_flux_correction_) v *= s;
    return *this;
}

template <class T>
FvMatrix<T>& FvMatrix<T>::operator-=(const FvMatrix& o) {
    negate();
    *this += o;
    return negate();
}

template <class T>
FvMatrix<T>& FvMatrix<T>::add_source(std::span<const T> s) {
    const auto V = fv_->mesh().cell_volumes();
    for (std::size_t i = 0; i < source_.size(); ++i) source_[i] -= V[i] * s[i];
    return *this;
}

template <class T>
void FvMatrix<T>::relax(scalar alpha) {
    if (alpha <= 0) return;
    const PolyMesh& mesh = fv_->mesh();
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    std::vector<scalar> D(n), sum_off(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) D[i] = A_.diag(static_cast<label>(i));
    const std::vector<scalar> D0 = D;
    const auto& pat = A_.pattern();
    const auto v = A_.values();
    const auto own = pat.face_owner(), nei = pat.face_neighbour(), up = pat.face_upper(), lo = pat.face_lower();
    for (std::size_t f = 0; f < own.size(); ++f) {
        sum_off[static_cast<std::size_t>(own[f])] += std::abs(v[static_cast<std::size_t>(up[f])]);
        sum_off[static_cast<std::size_t>(nei[f])] += std::abs(v[static_cast<std::size_t>(lo[f])]);
    }
    const auto mesh_own = mesh.owner();
    std::vector<char> coupled(internal_.size(), 0);
    for (std::size_t p = 0; p < internal_.size(); ++p) coupled[p] = psi_->boundary(p).coupled() != nullptr;
    auto each_boundary_face = [&](auto&& fn) {
        for (std::size_t p = 0; p < internal_.size(); ++p) {
            const auto start = static_cast<std::size_t>(mesh.patches()[p].start);
            for (std::size_t i = 0; i < internal_[p].size(); ++i) fn(p, i, static_cast<std::size_t>(mesh_own[start + i]));
        }
    };
    // Boundary part of the diagonal: on coupled faces its first component, with the coefficient
    // across counted as off-diagonal (as OpenFOAM's relax); elsewhere its largest component, for
    // stability.
    each_boundary_face([&](std::size_t p, std::size_t i, std::size_t c) {
        if (coupled[p]) {
            D[c] += component(internal_[p][i], 0);
            sum_off[c] += std::abs(component(boundary_[p][i], 0));
        } else {
            D[c] += cmpt_max_mag(internal_[p][i]);
        }
    });
    // Diagonal dominance, then the relaxation itself.
    for (std::size_t i = 0; i < n; ++i) D[i] = std::max(std::abs(D[i]), sum_off[i]) / alpha;
    each_boundary_face([&](std::size_t p, std::size_t i, std::size_t c) {
        D[c] -= coupled[p] ? component(internal_[p][i], 0) : cmpt_min(internal_[p][i]);
    });
    const auto psi = psi_->cells();
    for (std::size_t i = 0; i < n; ++i) {
        source_[i] += (D[i] - D0[i]) * psi[i];
        A_.diag(static_cast<label>(i)) = D[i];
    }
}

template <class T>
bool FvMatrix<T>::needs_reference() const {
    return !fv_->comm().any(psi_->has_fixed_level());
}

template <class T>
void FvMatrix<T>::set_reference(label cell, scalar value) {
    if constexpr (std::is_same_v<T, scalar>) {
        const bool needed = needs_reference();  // collective: every process asks
        if (cell < 0 || !needed) return;
        const scalar d = A_.diag(cell);
        source_[static_cast<std::size_t>(cell)] += d * value;
        A_.diag(cell) += d;
    } else {
        FROUDE_REQUIRE(false, "set_reference is for scalar equations");
    }
}

template <class T>
void FvMatrix<T>::set_values(std::span<const label> cells, std::span<const T> values) {
    FROUDE_REQUIRE(cells.size() == values.size(), "set_values: one value per cell");
    const PolyMesh& mesh = fv_->mesh();
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto offsets = mesh.cell_face_offsets(), faces = mesh.cell_face_labels();
    const auto upper = A_.pattern().face_upper(), lower = A_.pattern().face_lower();
    auto a = A_.values();
    const label n_int = mesh.n_internal_faces();
    auto psi = psi_->cells();
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const label c = cells[k];
        const auto ci = static_cast<std::size_t>(c);
        const T& v = values[k];
        psi[ci] = v;
        source_[ci] = A_.diag(c) * v;
        for (auto j = offsets[ci]; j < offsets[ci + 1]; ++j) {
            const label f = faces[static_cast<std::size_t>(j)];
            const auto fi = static_cast<std::size_t>(f);
            if (f < n_int) {
                // The other row's coefficient multiplying this cell moves to its source.
                const bool owner_side = own[fi] == c;
                const auto other = static_cast<std::size_t>(owner_side ? nei[fi] : own[fi]);
                const auto pos_other = static_cast<std::size_t>(owner_side ? lower[fi] : upper[fi]);
                source_[other] -= a[pos_other] * v;
                a[static_cast<std::size_t>(upper[fi])] = 0;
                a[static_cast<std::size_t>(lower[fi])] = 0;
                continue;
            }
            for (std::size_t p = 0; p < internal_.size(); ++p) {
                const Patch& patch = mesh.patches()[p];
                if (f < patch.start || f >= patch.start + patch.size || internal_[p].empty()) continue;
                const auto i = static_cast<std::size_t>(f - patch.start);
                internal_[p][i] = T{};
                boundary_[p][i] = T{};
            }
        }
    }
}

template <class T>
std::vector<SolveReport> FvMatrix<T>::solve(const SolverControls& controls, const BcContext& ctx) {
    const PolyMesh& mesh = fv_->mesh();
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    const auto mesh_own = mesh.owner();
    std::vector<scalar> saved_diag(n), x(n), b(n);
    for (std::size_t i = 0; i < n; ++i) saved_diag[i] = A_.diag(static_cast<label>(i));
    LinearSolver& solver = fv_->linear_solver(psi_->name(), controls);
    // Coupled patches: their boundary coefficients multiply the cells across (interfaces).
    MatrixInterfaces interfaces(fv_->comm());
    std::vector<std::size_t> coupled_patches;
    for (std::size_t p = 0; p < internal_.size(); ++p) {
        const CoupledBoundary<T>* cb = psi_->boundary(p).coupled();
        if (!cb) continue;
        coupled_patches.push_back(p);
        MatrixInterface mi;
        const auto start = static_cast<std::size_t>(mesh.patches()[p].start);
        for (std::size_t i = 0; i < internal_[p].size(); ++i) mi.rows.push_back(mesh_own[start + i]);
        mi.coeffs.resize(mi.rows.size());
        mi.other = [cb](std::span<const scalar> v) { return cb->across(v); };
        interfaces.patches().push_back(std::move(mi));
    }
    struct Detach {  // the interfaces live in this call only, whatever happens in the solve
        CsrMatrix& A;
        ~Detach() { A.set_interfaces(nullptr); }
    } detach{A_};
    A_.set_interfaces(interfaces.patches().empty() ? nullptr : &interfaces);
    std::vector<SolveReport> reports;
    auto psi = psi_->cells();
    for (int c = 0; c < n_components_v<T>; ++c) {
        if constexpr (!std::is_same_v<T, scalar>) {
            if (n_components_v<T> == 3 && !fv_->solution_directions()[static_cast<std::size_t>(c)]) continue;
        }
        for (std::size_t i = 0; i < n; ++i) {
            b[i] = component(source_[i], c);
            x[i] = component(psi[i], c);
        }
        for (std::size_t p = 0; p < internal_.size(); ++p) {
            const auto start = static_cast<std::size_t>(mesh.patches()[p].start);
            for (std::size_t i = 0; i < internal_[p].size(); ++i) {
                const auto cell = static_cast<std::size_t>(mesh_own[start + i]);
                A_.diag(static_cast<label>(cell)) += component(internal_[p][i], c);
            }
        }
        for (std::size_t p = 0, k = 0; p < internal_.size(); ++p) {
            if (k < coupled_patches.size() && coupled_patches[k] == p) {
                auto& coeffs = interfaces.patches()[k++].coeffs;
                for (std::size_t i = 0; i < coeffs.size(); ++i) coeffs[i] = -component(boundary_[p][i], c);
                continue;
            }
            const auto start = static_cast<std::size_t>(mesh.patches()[p].start);
            for (std::size_t i = 0; i < internal_[p].size(); ++i) b[static_cast<std::size_t>(mesh_own[start + i])] += component(boundary_[p][i], c);
        }
        std::optional<CoupledRows> overset;  // receptor and hole rows, for this solve only
        if (const CellCoupling* cc = fv_->cell_coupling()) overset.emplace(*cc, A_, b, x);
        SolveReport r = solver.solve(A_, x, b);
        overset.reset();
        r.field = psi_->name();
        if constexpr (!std::is_same_v<T, scalar>) r.field += "xyz"[c];
        reports.push_back(r);
        for (std::size_t i = 0; i < n; ++i) {
            component(psi[i], c) = x[i];
            A_.diag(static_cast<label>(i)) = saved_diag[i];
        }
    }
    psi_->correct_boundary(ctx);
    return reports;
}

template <class T>
std::vector<scalar> FvMatrix<T>::A() const {
    const PolyMesh& mesh = fv_->mesh();
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    std::vector<scalar> a(n);
    for (std::size_t i = 0; i < n; ++i) a[i] = A_.diag(static_cast<label>(i));
    const auto mesh_own = mesh.owner();
    for (std::size_t p = 0; p < internal_.size(); ++p) {
        const auto start = static_cast<std::size_t>(mesh.patches()[p].start);
        for (std::size_t i = 0; i < internal_[p].size(); ++i) a[static_cast<std::size_t>(mesh_own[start + i])] += cmpt_av(internal_[p][i]);
    }
    const auto V = mesh.cell_volumes();
    for (std::size_t i = 0; i < n; ++i) a[i] /= V[i];
    return a;
}

template <class T>
std::vector<scalar> FvMatrix<T>::H1() const {
    const auto& pat = A_.pattern();
    const auto v = A_.values();
    const auto own = pat.face_owner(), nei = pat.face_neighbour(), up = pat.face_upper(), lo = pat.face_lower();
    std::vector<scalar> h(static_cast<std::size_t>(A_.n_rows()), 0.0);
    for (std::size_t f = 0; f < own.size(); ++f) {
        h[static_cast<std::size_t>(own[f])] -= v[static_cast<std::size_t>(up[f])];
        h[static_cast<std::size_t>(nei[f])] -= v[static_cast<std::size_t>(lo[f])];
    }
    // Coupled patches: the coefficient of the cell across (component average) is off-diagonal.
    const PolyMesh& mesh = fv_->mesh();
    for (std::size_t p = 0; p < boundary_.size(); ++p) {
        if (!psi_->boundary(p).coupled()) continue;
        const auto start = static_cast<std::size_t>(mesh.patches()[p].start);
        for (std::size_t i = 0; i < boundary_[p].size(); ++i) h[static_cast<std::size_t>(mesh.owner()[start + i])] += cmpt_av(boundary_[p][i]);
    }
    const auto V = mesh.cell_volumes();
    for (std::size_t i = 0; i < h.size(); ++i) h[i] /= V[i];
    return h;
}

template <class T>
std::vector<T> FvMatrix<T>::H() const {
    const PolyMesh& mesh = fv_->mesh();
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    const auto psi = psi_->cells();
    std::vector<T> h(source_);
    // The boundary diagonal differs per component; A() uses its component average, so H takes
    // the difference: (av(ic) - ic_c) psi_c.
    const auto mesh_own = mesh.owner();
    for (std::size_t p = 0; p < internal_.size(); ++p) {
        const auto start = static_cast<std::size_t>(mesh.patches()[p].start);
        for (std::size_t i = 0; i < internal_[p].size(); ++i) {
            const auto cell = static_cast<std::size_t>(mesh_own[start + i]);
            const T& ic = internal_[p][i];
            const scalar av = cmpt_av(ic);
            for (int c = 0; c < n_components_v<T>; ++c) component(h[cell], c) += (av - component(ic, c)) * component(psi[cell], c);
        }
        // The boundary coefficients: constants, or on coupled patches times the cells across.
        const CoupledBoundary<T>* cb = psi_->boundary(p).coupled();
        const auto N = cb ? cb->neighbour_values() : std::span<const T>{};
        for (std::size_t i = 0; i < internal_[p].size(); ++i) {
            const auto cell = static_cast<std::size_t>(mesh_own[start + i]);
            h[cell] += cb ? cmpt_multiply(boundary_[p][i], N[i]) : boundary_[p][i];
        }
    }
    const auto& pat = A_.pattern();
    const auto v = A_.values();
    const auto own = pat.face_owner(), nei = pat.face_neighbour(), up = pat.face_upper(), lo = pat.face_lower();
    for (std::size_t f = 0; f < own.size(); ++f) {
        const auto P = static_cast<std::size_t>(own[f]), N = static_cast<std::size_t>(nei[f]);
        h[P] -= v[static_cast<std::size_t>(up[f])] * psi[N];
        h[N] -= v[static_cast<std::size_t>(lo[f])] * psi[P];
    }
    const auto V = mesh.cell_volumes();
    for (std::size_t i = 0; i < n; ++i) h[i] /= V[i];
    // Components of directions not solved (2-D, 1-D) are zero, as OpenFOAM's H(): otherwise they
    // evolve unchecked through H/A from one iteration to the next.
    if constexpr (n_components_v<T> == 3) {
        for (int c = 0; c < 3; ++c) {
            if (fv_->solution_directions()[static_cast<std::size_t>(c)]) continue;
            for (auto& x : h) component(x, c) = 0;
        }
    }
    return h;
}

template <class T>
std::vector<T> FvMatrix<T>::flux() const {
    const PolyMesh& mesh = fv_->mesh();
    std::vector<T> phi(static_cast<std::size_t>(mesh.n_faces()));
    const auto psi = psi_->cells();
    const auto& pat = A_.pattern();
    const auto v = A_.values();
    const auto own = pat.face_owner(), nei = pat.face_neighbour(), up = pat.face_upper(), lo = pat.face_lower();
    for (std::size_t f = 0; f < own.size(); ++f) {
        phi[f] = v[static_cast<std::size_t>(up[f])] * psi[static_cast<std::size_t>(nei[f])] -
                 v[static_cast<std::size_t>(lo[f])] * psi[static_cast<std::size_t>(own[f])];
    }
    const auto mesh_own = mesh.owner();
    for (std::size_t p = 0; p < internal_.size(); ++p) {
        const auto start = static_cast<std::size_t>(mesh.patches()[p].start);
        // The boundary coefficients: constants, or on coupled patches times the cells across.
        const CoupledBoundary<T>* cb = psi_->boundary(p).coupled();
        const auto N = cb ? cb->neighbour_values() : std::span<const T>{};
        for (std::size_t i = 0; i < internal_[p].size(); ++i) {
            const auto cell = static_cast<std::size_t>(mesh_own[start + i]);
            phi[start + i] = cmpt_multiply(internal_[p][i], psi[cell]) - (cb ? cmpt_multiply(boundary_[p][i], N[i]) : boundary_[p][i]);
        }
    }
    for (std::size_t f = 0; f < face_flux_correction_.size(); ++f) phi[f] += face_flux_correction_[f];
    return phi;
}

template class FvMatrix<scalar>;
template class FvMatrix<Vec3>;

}  // namespace froude
