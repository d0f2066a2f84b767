// Gradient schemes (see grad_scheme.hpp).
//   Gauss <interp>        grad_P = sum_f S_f phi_f / V_P
//   leastSquares          grad_P = sum_f w_f (phi_f' - phi_P) G_P^-1 d_f, G_P = sum_f d_f d_f / |d_f|^2,
//                         w_f = 1/|d_f|^2, d_f to the neighbour centre (across processor patches
//                         too; to the boundary face along its normal elsewhere), empty directions
//                         removed (2-D)
//   cellLimited <s> k     the gradient of <s> scaled (per component) so that extrapolation to every
//                         face centre stays within the neighbours' range widened by (1/k - 1)
//   cellMDLimited <s> k   as cellLimited, but only the component along each offending face's d is cut
#include <algorithm>
#include <cmath>

#include "froude/core/bc/coupled.hpp"
#include "froude/core/mesh/cyclic_pairing.hpp"
#include "froude/core/parallel/halo.hpp"
#include "froude/core/schemes/fv_context.hpp"
#include "froude/core/schemes/scheme_stream.hpp"
#include "gauss_grad.hpp"

namespace froude {

namespace {

/// Column j of a gradient: the gradient of component j (a vector).
inline Vec3 gcol(const Vec3& g, int) { return g; }
inline Vec3 gcol(const Tensor& g, int j) { return {g[j], g[3 + j], g[6 + j]}; }
inline void set_gcol(Vec3& g, int, const Vec3& v) { g = v; }
inline void set_gcol(Tensor& g, int j, const Vec3& v) {
    g[j] = v[0];
    g[3 + j] = v[1];
    g[6 + j] = v[2];
}

template <class T>
class Gauss final : public GradScheme<T> {
public:
    Gauss(const FvContext& fv, TokenCursor& spec) : fv_(fv), interp_(make_interpolation<T>(fv, {}, spec)) {}
    std::vector<grad_t<T>> grad(const VolField<T>& vf) const override {
        const auto faces = interpolate(vf, *interp_);
        return detail::gauss_grad<T>(fv_.mesh(), faces);
    }

private:
    const FvContext& fv_;
    std::unique_ptr<InterpolationScheme<T>> interp_;
};

template <class T>
class LeastSquares final : public GradScheme<T> {
public:
    explicit LeastSquares(const FvContext& fv) : fv_(fv) {
        const PolyMesh& mesh = fv.mesh();
        const auto n_cells = static_cast<std::size_t>(mesh.n_cells());
        const auto own = mesh.owner(), nei = mesh.neighbour();
        const auto C = mesh.cell_centres();
        std::vector<std::array<scalar, 6>> dd(n_cells, std::array<scalar, 6>{});
        auto add = [&](std::size_t c, const Vec3& d) {
            const scalar w = 1.0 / mag_sqr(d);
            dd[c][0] += w * d[0] * d[0]; dd[c][1] += w * d[0] * d[1]; dd[c][2] += w * d[0] * d[2];
            dd[c][3] += w * d[1] * d[1]; dd[c][4] += w * d[1] * d[2]; dd[c][5] += w * d[2] * d[2];
        };
        const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
        for (std::size_t f = 0; f < n_int; ++f) {
            const Vec3 d = C[static_cast<std::size_t>(nei[f])] - C[static_cast<std::size_t>(own[f])];
            add(static_cast<std::size_t>(own[f]), d);
            add(static_cast<std::size_t>(nei[f]), d);
        }
        boundary_d_.resize(static_cast<std::size_t>(mesh.n_faces()) - n_int);
        // Processor patches: d to the cell across, as for internal faces.
        const Halo halo(mesh, fv.comm());
        const auto across = halo.exchange(C);
        for (std::size_t k = 0; k < halo.patches().size(); ++k) {
            const Patch& p = mesh.patches()[static_cast<std::size_t>(halo.patches()[k])];
            for (std::size_t i = 0; i < static_cast<std::size_t>(p.size); ++i) {
                const std::size_t f = static_cast<std::size_t>(p.start) + i;
                boundary_d_[f - n_int] = across[k][i] - C[static_cast<std::size_t>(own[f])];
            }
        }
        // Cyclic patches: d to the partner's cell, moved back by the translation between the halves.
        for (std::size_t k = 0; k < mesh.patches().size(); ++k) {
            const Patch& p = mesh.patches()[k];
            if (p.type != "cyclic") continue;
            const auto centres = cyclic_neighbour_centres(mesh, cyclic_pairing(mesh, static_cast<label>(k)));
            for (std::size_t i = 0; i < centres.size(); ++i) {
                const std::size_t f = static_cast<std::size_t>(p.start) + i;
                boundary_d_[f - n_int] = centres[i] - C[static_cast<std::size_t>(own[f])];
            }
        }
        for (const Patch& p : mesh.patches()) {
            if (FvContext::is_empty(p)) continue;
            const bool coupled = p.type == "processor" || p.type == "cyclic";
            for (auto f = static_cast<std::size_t>(p.start); f < static_cast<std::size_t>(p.start + p.size); ++f) {
                if (!coupled) {
                    const Vec3 n = mesh.face_areas()[f] / mesh.face_mag_areas()[f];
                    boundary_d_[f - n_int] = n * dot(n, mesh.face_centres()[f] - C[static_cast<std::size_t>(own[f])]);
                }
                add(static_cast<std::size_t>(own[f]), boundary_d_[f - n_int]);
            }
        }
        inv_dd_.resize(n_cells);
        const auto& solve_dirs = fv.solution_directions();
        for (std::size_t c = 0; c < n_cells; ++c) {
            auto m = dd[c];
            // Unsolved directions (2-D) get a unit diagonal so that the inverse exists.
            if (!solve_dirs[0]) { m[0] = 1; m[1] = m[2] = 0; }
            if (!solve_dirs[1]) { m[3] = 1; m[1] = m[4] = 0; }
            if (!solve_dirs[2]) { m[5] = 1; m[2] = m[4] = 0; }
            inv_dd_[c] = invert(m);
        }
    }

    std::vector<grad_t<T>> grad(const VolField<T>& vf) const override {
        const PolyMesh& mesh = fv_.mesh();
        std::vector<grad_t<T>> g(static_cast<std::size_t>(mesh.n_cells()));
        const auto own = mesh.owner(), nei = mesh.neighbour();
        const auto C = mesh.cell_centres();
        const auto c = vf.cells();
        const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
        for (std::size_t f = 0; f < n_int; ++f) {
            const auto P = static_cast<std::size_t>(own[f]), N = static_cast<std::size_t>(nei[f]);
            const Vec3 d = C[N] - C[P];
            const T dv = (c[N] - c[P]) * (1.0 / mag_sqr(d));
            g[P] += outer(apply(inv_dd_[P], d), dv);
            g[N] += outer(apply(inv_dd_[N], d), dv);
        }
        for (std::size_t p = 0; p < vf.n_patches(); ++p) {
            const Patch& patch = mesh.patches()[p];
            if (FvContext::is_empty(patch)) continue;
            // Coupled patches: the values of the cells across (d reaches them).
            const CoupledBoundary<T>* cb = vf.boundary(p).coupled();
            const auto bv = cb ? cb->neighbour_values() : vf.boundary(p).values();
            for (std::size_t i = 0; i < bv.size(); ++i) {
                const std::size_t f = static_cast<std::size_t>(patch.start) + i;
                const auto P = static_cast<std::size_t>(own[f]);
                const Vec3 d = boundary_d_[f - n_int];
                g[P] += outer(apply(inv_dd_[P], d), (bv[i] - c[P]) * (1.0 / mag_sqr(d)));
            }
        }
        return g;
    }

private:
    using Sym = std::array<scalar, 6>;  // xx xy xz yy yz zz
    static Sym invert(const Sym& m) {
        const scalar a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5];
        const scalar A = d * f - e * e, B = c * e - b * f, Cc = b * e - c * d;
        const scalar det = a * A + b * B + c * Cc;
        const scalar r = 1.0 / det;
        return {A * r, B * r, Cc * r, (a * f - c * c) * r, (b * c - a * e) * r, (a * d - b * b) * r};
    }
    static Vec3 apply(const Sym& m, const Vec3& v) {
        return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[1] * v[0] + m[3] * v[1] + m[4] * v[2],
                m[2] * v[0] + m[4] * v[1] + m[5] * v[2]};
    }
    const FvContext& fv_;
    std::vector<Sym> inv_dd_;
    std::vector<Vec3> boundary_d_;
};

template <class T>
class CellLimited final : public GradScheme<T> {
public:
    CellLimited(const FvContext& fv, TokenCursor& spec, bool multi_directional)
        : fv_(fv), base_(make_grad<T>(fv, spec)), md_(multi_directional) {
        k_ = spec.read_scalar();
        if (k_ < 0 || k_ > 1) spec.fail("a limiter coefficient between 0 and 1");
    }
    std::vector<grad_t<T>> grad(const VolField<T>& vf) const override {
        auto g = base_->grad(vf);
        const PolyMesh& mesh = fv_.mesh();
        const auto own = mesh.owner(), nei = mesh.neighbour();
        const auto C = mesh.cell_centres(), Cf = mesh.face_centres();
        const auto n_cells = static_cast<std::size_t>(mesh.n_cells());
        const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
        for (int j = 0; j < n_components_v<T>; ++j) {
            std::vector<scalar> v(n_cells), vmax(n_cells), vmin(n_cells);
            for (std::size_t c = 0; c < n_cells; ++c) v[c] = vmax[c] = vmin[c] = component(vf.cells()[c], j);
            auto widen = [&](std::size_t c, scalar x) { vmax[c] = std::max(vmax[c], x); vmin[c] = std::min(vmin[c], x); };
            for (std::size_t f = 0; f < n_int; ++f) {
                widen(static_cast<std::size_t>(own[f]), v[static_cast<std::size_t>(nei[f])]);
                widen(static_cast<std::size_t>(nei[f]), v[static_cast<std::size_t>(own[f])]);
            }
            for (std::size_t p = 0; p < vf.n_patches(); ++p) {
                const Patch& patch = mesh.patches()[p];
                if (FvContext::is_empty(patch)) continue;
                // Coupled patches: the cells across, as for internal faces.
                const CoupledBoundary<T>* cb = vf.boundary(p).coupled();
                const auto bv = cb ? cb->neighbour_values() : vf.boundary(p).values();
                for (std::size_t i = 0; i < bv.size(); ++i) widen(static_cast<std::size_t>(own[static_cast<std::size_t>(patch.start) + i]), component(bv[i], j));
            }
            for (std::size_t c = 0; c < n_cells; ++c) {
                scalar up = vmax[c] - v[c], down = vmin[c] - v[c];
                if (k_ < 1) {
                    const scalar widen_by = (1 / std::max(k_, 1e-15) - 1) * (up - down);
                    up += widen_by;
                    down -= widen_by;
                }
                vmax[c] = up;
                vmin[c] = down;
            }
            std::vector<scalar> limiter(n_cells, 1.0);
            auto limit_face = [&](std::size_t c, const Vec3& r) {
                Vec3 gc = gcol(g[c], j);
                const scalar extrapolate = dot(r, gc);
                const scalar bound = extrapolate > vmax[c] ? vmax[c] : extrapolate < vmin[c] ? vmin[c] : extrapolate;
                if (bound == extrapolate) return;
                if (md_) {
                    gc += r * ((bound - extrapolate) / mag_sqr(r));
                    set_gcol(g[c], j, gc);
                } else {
                    limiter[c] = std::min(limiter[c], bound / extrapolate);
                }
            };
            for (std::size_t f = 0; f < n_int; ++f) {
                limit_face(static_cast<std::size_t>(own[f]), Cf[f] - C[static_cast<std::size_t>(own[f])]);
                limit_face(static_cast<std::size_t>(nei[f]), Cf[f] - C[static_cast<std::size_t>(nei[f])]);
            }
            for (const Patch& patch : mesh.patches()) {
                if (FvContext::is_empty(patch)) continue;
                for (auto f = static_cast<std::size_t>(patch.start); f < static_cast<std::size_t>(patch.start + patch.size); ++f) {
                    limit_face(static_cast<std::size_t>(own[f]), Cf[f] - C[static_cast<std::size_t>(own[f])]);
                }
            }
            if (!md_) {
                for (std::size_t c = 0; c < n_cells; ++c) set_gcol(g[c], j, gcol(g[c], j) * limiter[c]);
            }
        }
        return g;
    }

private:
    const FvContext& fv_;
    std::unique_ptr<GradScheme<T>> base_;
    bool md_;
    scalar k_ = 1;
};

}  // namespace

template <class T>
std::unique_ptr<GradScheme<T>> make_grad(const FvContext& fv, TokenCursor& spec) {
    const auto& r = fv.grad_registry<T>();
    const std::string name = read_scheme_name(spec, r.names(), r.what());
    return r.create(name, spec.entry(), fv, spec);
}

template <class T>
std::unique_ptr<GradScheme<T>> make_least_squares_grad(const FvContext& fv) {
    return std::make_unique<LeastSquares<T>>(fv);
}

template <class T>
void register_grad_schemes(GradRegistry<T>& r) {
    using Ptr = std::unique_ptr<GradScheme<T>>;
    r.add("Gauss", [](const FvContext& fv, TokenCursor& spec) -> Ptr { return std::make_unique<Gauss<T>>(fv, spec); },
          ParamSchema("Gauss", "Green-Gauss: sum of face values times face areas; then an interpolation scheme"));
    r.add("leastSquares", [](const FvContext& fv, TokenCursor&) -> Ptr { return std::make_unique<LeastSquares<T>>(fv); },
          ParamSchema("leastSquares", "distance-weighted least squares (exact for linear fields away from skewed boundary cells)"));
    r.add("cellLimited", [](const FvContext& fv, TokenCursor& spec) -> Ptr { return std::make_unique<CellLimited<T>>(fv, spec, false); },
          ParamSchema("cellLimited", "limits a gradient scheme to the neighbours' range; then the scheme and k"));
    r.add("cellMDLimited", [](const FvContext& fv, TokenCursor& spec) -> Ptr { return std::make_unique<CellLimited<T>>(fv, spec, true); },
          ParamSchema("cellMDLimited", "multi-directional cellLimited; then the scheme and k"));
}

template std::unique_ptr<GradScheme<scalar>> make_grad<scalar>(const FvContext&, TokenCursor&);
template std::unique_ptr<GradScheme<Vec3>> make_grad<Vec3>(const FvContext&, TokenCursor&);
template std::unique_ptr<GradScheme<scalar>> make_least_squares_grad<scalar>(const FvContext&);
template std::unique_ptr<GradScheme<Vec3>> make_least_squares_grad<Vec3>(const FvContext&);
template void register_grad_schemes<scalar>(GradRegistry<scalar>&);
template void register_grad_schemes<Vec3>(GradRegistry<Vec3>&);

}  // namespace froude
