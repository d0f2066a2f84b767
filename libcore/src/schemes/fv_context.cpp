#include "froude/core/schemes/fv_context.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "froude/core/schemes/scheme_stream.hpp"

namespace froude {

FvContext::FvContext(const PolyMesh& mesh, const Dict& fv_schemes, const Time& time, const Communicator& comm)
    : mesh_(mesh), schemes_(fv_schemes), time_(time), comm_(comm), pattern_(std::make_shared<CsrPattern>(mesh)) {
    register_linear_solvers(linear_solvers_);
    register_interpolation_schemes(interp_scalar_);
    register_interpolation_schemes(interp_vector_);
    register_grad_schemes(grad_scalar_);
    register_grad_schemes(grad_vector_);
    register_ddt_schemes(ddt_);

    compute_geometry();
}

void FvContext::compute_geometry() {
    const auto n_int = static_cast<std::size_t>(mesh_.n_internal_faces());
    delta_coeffs_.resize(n_int);
    non_orth_delta_coeffs_.resize(n_int);
    non_orth_correction_.resize(n_int);
    const auto own = mesh_.owner();
    const auto nei = mesh_.neighbour();
    const auto C = mesh_.cell_centres();
    for (std::size_t f = 0; f < n_int; ++f) {
        const Vec3 d = C[static_cast<std::size_t>(nei[f])] - C[static_cast<std::size_t>(own[f])];
        const Vec3 n = mesh_.face_areas()[f] / mesh_.face_mag_areas()[f];
        delta_coeffs_[f] = 1.0 / mag(d);
        non_orth_delta_coeffs_[f] = 1.0 / std::max(dot(n, d), 0.05 * mag(d));
        non_orth_correction_[f] = n - d * non_orth_delta_coeffs_[f];
    }
    // As OpenFOAM's polyMesh::solutionD: a direction with area on empty patches is not solved.
    Vec3 empty_dir{};
    scalar total = 0;
    for (const Patch& p : mesh_.patches()) {
        if (!is_empty(p)) continue;
        for (label f = p.start; f < p.start + p.size; ++f) {
            const Vec3 s = mesh_.face_areas()[static_cast<std::size_t>(f)];
            for (int c = 0; c < 3; ++c) empty_dir[c] += std::abs(s[c]);
        }
    }
    // Over every process: a part may hold no empty faces.
    std::array<scalar, 3> dir_sum{empty_dir[0], empty_dir[1], empty_dir[2]};
    comm_.sum(dir_sum);
    for (int c = 0; c < 3; ++c) empty_dir[c] = dir_sum[static_cast<std::size_t>(c)];
    for (int c = 0; c < 3; ++c) total += empty_dir[c];
    if (total > 0) {
        for (int c = 0; c < 3; ++c) solution_directions_[static_cast<std::size_t>(c)] = empty_dir[c] / total <= 1e-6;
    }
}

void FvContext::set_mesh_motion(MeshFaceMotion motion) {
    FROUDE_REQUIRE(motion.flux.size() == static_cast<std::size_t>(mesh_.n_faces()) && motion.velocity.size() == motion.flux.size(),
                   "mesh motion: one flux and one velocity per face");
    mesh_motion_ = std::move(motion);
    compute_geometry();
    // Everything built from the old geometry is rebuilt on next use.
    skew_correction_.clear();
    grad_scalar_cache_.clear();
    grad_vector_cache_.clear();
    least_squares_scalar_.reset();
    least_squares_vector_.reset();
}

template <>
const InterpolationRegistry<scalar>& FvContext::interpolation_registry<scalar>() const { return interp_scalar_; }
template <>
const InterpolationRegistry<Vec3>& FvContext::interpolation_registry<Vec3>() const { return interp_vector_; }
template <>
const GradRegistry<scalar>& FvContext::grad_registry<scalar>() const { return grad_scalar_; }
template <>
const GradRegistry<Vec3>& FvContext::grad_registry<Vec3>() const { return grad_vector_; }

template <class T>
std::unique_ptr<InterpolationScheme<T>> FvContext::interpolation_scheme(const std::string& key, std::span<const scalar> flux) const {
    const Entry& e = schemes_.lookup(SchemeSection::interpolation, key);
    TokenCursor spec(e.tokens(), e);
    auto s = make_interpolation<T>(*this, flux, spec);
    spec.expect_end();
    return s;
}

template <class T>
std::unique_ptr<InterpolationScheme<T>> FvContext::convection_scheme(const std::string& key, std::span<const scalar> flux,
                                                                     bool* bounded) const {
    const Entry& e = schemes_.lookup(SchemeSection::div, key);
    TokenCursor spec(e.tokens(), e);
    const std::string first = read_scheme_name(spec, {"Gauss", "bounded"}, "convection scheme");
    const bool is_bounded = first == "bounded";
    if (is_bounded) read_scheme_name(spec, {"Gauss"}, "convection scheme");
    if (bounded) *bounded = is_bounded;
    auto s = make_interpolation<T>(*this, flux, spec);
    spec.expect_end();
    return s;
}

namespace {
template <class Cache, class Make>
const auto& cached(Cache& cache, const std::string& key, Make make) {
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, make()).first;
    return *it->second;
}
}  // namespace

template <class T>
const GradScheme<T>& FvContext::grad_scheme(const std::string& key) const {
    auto make = [&] {
        const Entry& e = schemes_.lookup(SchemeSection::grad, key);
        TokenCursor spec(e.tokens(), e);
        auto s = make_grad<T>(*this, spec);
        spec.expect_end();
        return s;
    };
    if constexpr (std::is_same_v<T, scalar>) {
        return cached(grad_scalar_cache_, key, make);
    } else {
        return cached(grad_vector_cache_, key, make);
    }
}

std::span<const Vec3> FvContext::skew_correction_vectors() const {
    if (skew_correction_.empty() && mesh_.n_internal_faces() > 0) {
        const auto n_int = static_cast<std::size_t>(mesh_.n_internal_faces());
        const auto own = mesh_.owner(), nei = mesh_.neighbour();
        const auto C = mesh_.cell_centres();
        skew_correction_.resize(n_int);
        for (std::size_t f = 0; f < n_int; ++f) {
            const scalar w = mesh_.weights()[f];
            skew_correction_[f] = mesh_.face_centres()[f] - (w * C[static_cast<std::size_t>(own[f])] + (1 - w) * C[static_cast<std::size_t>(nei[f])]);
        }
    }
    return skew_correction_;
}

template <class T>
const GradScheme<T>& FvContext::least_squares_grad() const {
    auto& slot = [this]() -> auto& {
        if constexpr (std::is_same_v<T, scalar>) {
            return least_squares_scalar_;
        } else {
            return least_squares_vector_;
        }
    }();
    if (!slot) slot = make_least_squares_grad<T>(*this);
    return *slot;
}

const DdtScheme& FvContext::ddt_scheme(const std::string& key) const {
    return cached(ddt_cache_, key, [&] {
        const Entry& e = schemes_.lookup(SchemeSection::ddt, key);
        TokenCursor spec(e.tokens(), e);
        auto s = make_ddt(ddt_, spec);
        spec.expect_end();
        if (auto* cn = dynamic_cast<CrankNicolson*>(s.get())) {
            // Froude's key beside the schemes: which CrankNicolson (ddt_scheme.hpp).
            if (const Dict* d = schemes_.dict().sub_or_null("ddtSchemes"); d && d->find("CrankNicolsonVariant")) {
                const std::string v = d->get_choice("CrankNicolsonVariant", {"consistent", "OpenFOAM-v1912"});
                cn->set_variant(v == "consistent" ? CrankNicolsonVariant::consistent : CrankNicolsonVariant::openfoam_v1912);
            }
        }
        return s;
    });
}

void FvContext::set_cell_coupling(std::shared_ptr<const CellCoupling> coupling) {
    coupling_ = std::move(coupling);
    pattern_ = std::make_shared<CsrPattern>(mesh_, coupling_.get());
    // A new pattern makes every kept set-up start afresh, in a continued run as in an uninterrupted one.
    pending_solver_states_.clear();
    for (auto& [key, solver] : solver_cache_) solver->restore_kept_state({});
}

LinearSolver& FvContext::linear_solver(const std::string& psi, const SolverControls& controls) const {
    const std::string key = psi + " " + controls.solver + " " + controls.preconditioner + " " + controls.smoother;
    auto it = solver_cache_.find(key);
    if (it == solver_cache_.end()) {
        it = solver_cache_.emplace(key, make_linear_solver(linear_solvers_, controls)).first;
        if (auto pending = pending_solver_states_.find(key); pending != pending_solver_states_.end()) {
            it->second->restore_kept_state(std::move(pending->second));
            pending_solver_states_.erase(pending);
        }
    } else {
        it->second->set_controls(controls);
    }
    return *it->second;
}

std::vector<std::pair<std::string, std::vector<scalar>>> FvContext::solver_states() const {
    std::vector<std::pair<std::string, std::vector<scalar>>> out;
    for (const auto& [key, solver] : solver_cache_) {
        if (std::vector<scalar> s = solver->kept_state(); !s.empty()) out.emplace_back(key, std::move(s));
    }
    return out;
}

void FvContext::restore_solver_states(std::vector<std::pair<std::string, std::vector<scalar>>> states) const {
    for (auto& [key, values] : states) {
        if (auto it = solver_cache_.find(key); it != solver_cache_.end()) {
            it->second->restore_kept_state(std::move(values));
        } else {
            pending_solver_states_[key] = std::move(values);
        }
    }
}

std::vector<std::string> FvContext::solver_setup_summary() const {
    std::vector<std::string> lines;
    for (const auto& [key, solver] : solver_cache_) {
        const SetupStats s = solver->setup_stats();
        if (s.setups == 0) continue;
        const std::string psi = key.substr(0, key.find(' '));
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.2f", s.setup_seconds);
        lines.push_back(solver->controls().solver + " for " + psi + ": " + std::to_string(s.setups) + " AMG hierarch" +
                        (s.setups == 1 ? "y" : "ies") + " for " + std::to_string(s.updates) + " matrices, set-up " + seconds + " s");
    }
    return lines;
}

template std::unique_ptr<InterpolationScheme<scalar>> FvContext::interpolation_scheme<scalar>(const std::string&, std::span<const scalar>) const;
template std::unique_ptr<InterpolationScheme<Vec3>> FvContext::interpolation_scheme<Vec3>(const std::string&, std::span<const scalar>) const;
template std::unique_ptr<InterpolationScheme<scalar>> FvContext::convection_scheme<scalar>(const std::string&, std::span<const scalar>, bool*) const;
template std::unique_ptr<InterpolationScheme<Vec3>> FvContext::convection_scheme<Vec3>(const std::string&, std::span<const scalar>, bool*) const;
template const GradScheme<scalar>& FvContext::grad_scheme<scalar>(const std::string&) const;
template const GradScheme<Vec3>& FvContext::grad_scheme<Vec3>(const std::string&) const;
template const GradScheme<scalar>& FvContext::least_squares_grad<scalar>() const;
template const GradScheme<Vec3>& FvContext::least_squares_grad<Vec3>() const;

}  // namespace froude
