#include "froude/vof/mules.hpp"

#include <algorithm>
#include <cmath>

#include "froude/core/bc/coupled.hpp"
#include "froude/core/fvc/fvc.hpp"

namespace froude::mules {

Controls Controls::from_dict(const Dict& d) {
    Controls c;
    c.n_limiter_iter = d.get_or<label>("nLimiterIter", 3);
    if (c.n_limiter_iter < 1) d.at("nLimiterIter").fail("must be at least 1", "nLimiterIter >= 1 (3 to 5 usual)");
    c.smooth_limiter = d.get_or<scalar>("smoothLimiter", 0.0);
    if (c.smooth_limiter < 0 || c.smooth_limiter > 1) d.at("smoothLimiter").fail("must lie in [0, 1]", "0 <= smoothLimiter <= 1");
    c.extrema_coeff = d.get_or<scalar>("extremaCoeff", 0.0);
    if (c.extrema_coeff < 0) d.at("extremaCoeff").fail("must not be negative", "extremaCoeff >= 0");
    return c;
}

namespace {

constexpr scalar root_vsmall = 1e-150;  // OpenFOAM's ROOTVSMALL
constexpr scalar small_sqr = 1e-30;     // SMALL*SMALL

scalar at(std::span<const scalar> s, std::size_t i) { return s.empty() ? 0.0 : s[i]; }

/// The iteration lets a cell's outflow of correction count on inflow its neighbours' limits later
/// cut, so a few passes can leave cells slightly outside even the global bounds. This pass
/// guarantees those: on the faces of a cell that leaves [psi_min, psi_max], lambda drops to
/// Zalesak's non-compensating limit min(R-(donor), R+(receiver)), R+ = q_plus / inflow and
/// R- = q_minus / outflow of the unlimited correction with q from the global bounds; Zalesak's
/// limits alone bound every cell, so repeating until no cell leaves them ends. The local bounds
/// stay the iteration's business, as in OpenFOAM's MULES (which stops after the passes).
void enforce_bounds(const FvContext& fv, const VolField<scalar>& psi, std::span<const scalar> phi_corr, std::span<const scalar> q_plus,
                    std::span<const scalar> q_minus, std::span<const scalar> sum_plus, std::span<const scalar> sum_minus,
                    std::span<const scalar> range_volume_rate, std::vector<scalar>& lambda) {
    const PolyMesh& mesh = fv.mesh();
    const auto n = q_plus.size();
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    const auto own = mesh.owner(), nei = mesh.neighbour();
    // A cell already outside the bounds (the predictor's solver tolerance) may not move further out.
    std::vector<scalar> r_plus(n), r_minus(n);
    for (std::size_t i = 0; i < n; ++i) {
        r_plus[i] = std::clamp(std::max(q_plus[i], 0.0) / (sum_minus[i] + root_vsmall), 0.0, 1.0);
        r_minus[i] = std::clamp(std::max(q_minus[i], 0.0) / (sum_plus[i] + root_vsmall), 0.0, 1.0);
    }
    std::vector<std::vector<scalar>> r_plus_across(psi.n_patches()), r_minus_across(psi.n_patches());
    for (std::size_t p = 0; p < psi.n_patches(); ++p) {
        if (const CoupledBoundary<scalar>* cb = psi.boundary(p).coupled()) {
            r_plus_across[p] = cb->across(std::span<const scalar>(r_plus));
            r_minus_across[p] = cb->across(std::span<const scalar>(r_minus));
        }
    }
    for (int pass = 0; pass < 100; ++pass) {
        // Net inflow of the limited correction per cell, and the cells outside their bounds.
        std::vector<scalar> net_in(n, 0.0);
        for (std::size_t f = 0; f < lambda.size(); ++f) {
            const scalar lpc = lambda[f] * phi_corr[f];
            net_in[static_cast<std::size_t>(own[f])] -= lpc;
            if (f < n_int) net_in[static_cast<std::size_t>(nei[f])] += lpc;
        }
        // A cell is outside when it would leave the bounds by more than 1e-10 of their range: far
        // above round-off, so that runs differing in round-off (serial and parallel) decide alike,
        // and far below any visible excursion.
        std::vector<scalar> bad(n, 0.0);
        bool any = false;
        for (std::size_t i = 0; i < n; ++i) {
            const scalar slack = 1e-10 * range_volume_rate[i];
            if (net_in[i] > std::max(q_plus[i], 0.0) + slack || -net_in[i] > std::max(q_minus[i], 0.0) + slack) {
                bad[i] = 1;
                any = true;
            }
        }
        if (!fv.comm().any(any)) return;
        auto zalesak = [&](scalar corr, scalar rp_own, scalar rm_own, scalar rp_other, scalar rm_other) {
            return corr > 0 ? std::min(rm_own, rp_other) : std::min(rp_own, rm_other);
        };
        for (std::size_t f = 0; f < n_int; ++f) {
            const auto P = static_cast<std::size_t>(own[f]), N = static_cast<std::size_t>(nei[f]);
            if (bad[P] > 0 || bad[N] > 0) lambda[f] = std::min(lambda[f], zalesak(phi_corr[f], r_plus[P], r_minus[P], r_plus[N], r_minus[N]));
        }
        for (std::size_t p = 0; p < psi.n_patches(); ++p) {
            const Patch& patch = mesh.patches()[p];
            if (FvContext::is_empty(patch)) continue;
            const CoupledBoundary<scalar>* cb = psi.boundary(p).coupled();
            const std::vector<scalar> bad_across = cb ? cb->across(std::span<const scalar>(bad)) : std::vector<scalar>{};
            for (std::size_t i = 0; i < psi.boundary(p).size(); ++i) {
                const std::size_t f = static_cast<std::size_t>(patch.start) + i;
                const auto P = static_cast<std::size_t>(own[f]);
                if (phi_corr[f] == 0) continue;
                if (cb) {
                    if (bad[P] > 0 || bad_across[i] > 0) {
                        lambda[f] = std::min(lambda[f], zalesak(phi_corr[f], r_plus[P], r_minus[P], r_plus_across[p][i], r_minus_across[p][i]));
                    }
                } else if (bad[P] > 0) {
                    lambda[f] = std::min(lambda[f], phi_corr[f] > 0 ? r_minus[P] : r_plus[P]);
                }
            }
        }
    }
}

}  // namespace

std::vector<scalar> limiter(const FvContext& fv, const VolField<scalar>& psi, std::span<const scalar> base,
                            std::span<const scalar> phi_bd, std::span<const scalar> phi_corr, std::span<const scalar> phi_outflow,
                            const Sources& sources, Bounds bounds, const Controls& controls) {
    const PolyMesh& mesh = fv.mesh();
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    const auto n_int = static_cast<std::size_t>(mesh.n_internal_faces());
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto V = mesh.cell_volumes();
    const auto c = psi.cells();
    std::vector<scalar> lambda(static_cast<std::size_t>(mesh.n_faces()), 1.0);

    // Local extrema, the net bounded outflow and the correction's inflow/outflow per cell.
    std::vector<scalar> psi_maxn(n, bounds.min), psi_minn(n, bounds.max);
    std::vector<scalar> sum_bd(n, 0.0), sum_plus(n, 0.0), sum_minus(n, 0.0);
    auto add_corr = [&](std::size_t P, scalar pc) { (pc > 0 ? sum_plus[P] : sum_minus[P]) += std::abs(pc); };
    for (std::size_t f = 0; f < n_int; ++f) {
        const auto P = static_cast<std::size_t>(own[f]), N = static_cast<std::size_t>(nei[f]);
        psi_maxn[P] = std::max(psi_maxn[P], c[N]);
        psi_minn[P] = std::min(psi_minn[P], c[N]);
        psi_maxn[N] = std::max(psi_maxn[N], c[P]);
        psi_minn[N] = std::min(psi_minn[N], c[P]);
        sum_bd[P] += at(phi_bd, f);
        sum_bd[N] -= at(phi_bd, f);
        add_corr(P, phi_corr[f]);
        add_corr(N, -phi_corr[f]);
    }
    for (std::size_t p = 0; p < psi.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch)) continue;
        const BoundaryCondition<scalar>& bc = psi.boundary(p);
        std::vector<scalar> across;
        if (const CoupledBoundary<scalar>* cb = bc.coupled()) across = cb->across(c);
        for (std::size_t i = 0; i < bc.size(); ++i) {
            const std::size_t f = static_cast<std::size_t>(patch.start) + i;
            const auto P = static_cast<std::size_t>(own[f]);
            // Across a coupled face the neighbour's value bounds, a fixed value bounds, and
            // beside other boundaries the cell may reach the global bounds.
            const scalar hi = bc.coupled() ? across[i] : bc.fixes_value() ? bc.values()[i] : bounds.max;
            const scalar lo = bc.coupled() ? across[i] : bc.fixes_value() ? bc.values()[i] : bounds.min;
            psi_maxn[P] = std::max(psi_maxn[P], hi);
            psi_minn[P] = std::min(psi_minn[P], lo);
            sum_bd[P] += at(phi_bd, f);
            add_corr(P, phi_corr[f]);
        }
    }
    const scalar range = bounds.max - bounds.min;
    std::vector<scalar> q_plus_global(n), q_minus_global(n);  // as q_plus, q_minus for the global bounds
    std::vector<scalar> range_rate(n);  // V (1/dt - Sp) (max - min): the flux that moves a cell across the whole range
    for (std::size_t i = 0; i < n; ++i) {
        psi_maxn[i] = std::min(psi_maxn[i] + controls.extrema_coeff * range, bounds.max);
        psi_minn[i] = std::max(psi_minn[i] - controls.extrema_coeff * range, bounds.min);
        if (controls.smooth_limiter > 1e-15) {
            const scalar s = controls.smooth_limiter;
            psi_maxn[i] = std::min(s * c[i] + (1 - s) * psi_maxn[i], bounds.max);
            psi_minn[i] = std::max(s * c[i] + (1 - s) * psi_minn[i], bounds.min);
        }
        // q_plus (q_minus): the net inflow (outflow) of correction a cell can take within its bounds.
        const scalar rdt = 1.0 / fv.time().delta_t();
        const scalar a = rdt - at(sources.Sp, i);
        const scalar q_plus = V[i] * (a * psi_maxn[i] - at(sources.Su, i) - rdt * base[i]) + sum_bd[i];
        const scalar q_minus = V[i] * (at(sources.Su, i) - a * psi_minn[i] + rdt * base[i]) - sum_bd[i];
        psi_maxn[i] = q_plus;  // the arrays hold q_plus, q_minus from here on
        psi_minn[i] = q_minus;
        q_plus_global[i] = V[i] * (a * bounds.max - at(sources.Su, i) - rdt * base[i]) + sum_bd[i];
        range_rate[i] = V[i] * a * range;
        q_minus_global[i] = V[i] * (at(sources.Su, i) - a * bounds.min + rdt * base[i]) - sum_bd[i];
    }

    std::vector<scalar> lambda_minus(n), lambda_plus(n);  // limits on a cell's inflow / outflow of correction
    std::vector<scalar> lim_out(n), lim_in(n);  // the limited correction's outflow and inflow per cell
    for (int iter = 0; iter < controls.n_limiter_iter; ++iter) {
        std::fill(lim_out.begin(), lim_out.end(), 0.0);
        std::fill(lim_in.begin(), lim_in.end(), 0.0);
        for (std::size_t f = 0; f < lambda.size(); ++f) {
            if (f >= n_int && phi_corr[f] == 0) continue;
            const scalar lpc = lambda[f] * phi_corr[f];
            const auto P = static_cast<std::size_t>(own[f]);
            if (lpc > 0) lim_out[P] += lpc;
            else lim_in[P] -= lpc;
            if (f < n_int) {
                const auto N = static_cast<std::size_t>(nei[f]);
                if (lpc > 0) lim_in[N] += lpc;
                else lim_out[N] -= lpc;
            }
        }
        // A cell's inflow of correction may raise it by q_plus beyond what its limited outflow removes,
        // its outflow lower it by q_minus beyond its limited inflow.
        for (std::size_t i = 0; i < n; ++i) {
            lambda_minus[i] = std::clamp((lim_out[i] + psi_maxn[i]) / (sum_minus[i] + root_vsmall), 0.0, 1.0);
            lambda_plus[i] = std::clamp((lim_in[i] + psi_minn[i]) / (sum_plus[i] + root_vsmall), 0.0, 1.0);
        }
        for (std::size_t f = 0; f < n_int; ++f) {
            const auto P = static_cast<std::size_t>(own[f]), N = static_cast<std::size_t>(nei[f]);
            const scalar l = phi_corr[f] > 0 ? std::min(lambda_plus[P], lambda_minus[N]) : std::min(lambda_minus[P], lambda_plus[N]);
            lambda[f] = std::min(lambda[f], l);
        }
        for (std::size_t p = 0; p < psi.n_patches(); ++p) {
            const Patch& patch = mesh.patches()[p];
            if (FvContext::is_empty(patch)) continue;
            const BoundaryCondition<scalar>& bc = psi.boundary(p);
            std::vector<scalar> plus_across, minus_across;
            if (const CoupledBoundary<scalar>* cb = bc.coupled()) {
                // As an internal face, with the other side's cell limits (the same lambda on both sides).
                plus_across = cb->across(std::span<const scalar>(lambda_plus));
                minus_across = cb->across(std::span<const scalar>(lambda_minus));
            }
            for (std::size_t i = 0; i < bc.size(); ++i) {
                const std::size_t f = static_cast<std::size_t>(patch.start) + i;
                const auto P = static_cast<std::size_t>(own[f]);
                if (bc.coupled()) {
                    lambda[f] = std::min(lambda[f], phi_corr[f] > 0 ? std::min(lambda_plus[P], minus_across[i])
                                                                   : std::min(lambda_minus[P], plus_across[i]));
                } else if (!phi_outflow.empty() && phi_outflow[f] > small_sqr) {
                    lambda[f] = std::min(lambda[f], phi_corr[f] > 0 ? lambda_plus[P] : lambda_minus[P]);
                }
            }
        }
    }
    enforce_bounds(fv, psi, phi_corr, q_plus_global, q_minus_global, sum_plus, sum_minus, range_rate, lambda);
    return lambda;
}

namespace {

/// psi = (rdt base + Su - div F) / (rdt - Sp), then the boundary re-evaluated.
void update(const FvContext& fv, VolField<scalar>& psi, std::span<const scalar> base, std::span<const scalar> F,
            const Sources& sources, const BcContext& ctx) {
    const auto divF = fvc::div(fv, F);
    const scalar rdt = 1.0 / fv.time().delta_t();
    auto c = psi.cells();
    for (std::size_t i = 0; i < c.size(); ++i) {
        c[i] = (rdt * base[i] + at(sources.Su, i) - divF[i]) / (rdt - at(sources.Sp, i));
    }
    psi.correct_boundary(ctx);
}

}  // namespace

void explicit_solve(const FvContext& fv, VolField<scalar>& psi, std::span<const scalar> psi0, std::span<const scalar> phi,
                    std::vector<scalar>& phi_psi, const Sources& sources, Bounds bounds, const Controls& controls, const BcContext& ctx) {
    const PolyMesh& mesh = fv.mesh();
    // The bounded flux: upwind on internal and coupled faces, the given flux on other boundary faces.
    std::vector<scalar> phi_bd(phi_psi.begin(), phi_psi.end());
    const auto own = mesh.owner(), nei = mesh.neighbour();
    const auto c = psi.cells();
    for (std::size_t f = 0; f < nei.size(); ++f) phi_bd[f] = phi[f] * (phi[f] >= 0 ? c[static_cast<std::size_t>(own[f])] : c[static_cast<std::size_t>(nei[f])]);
    for (std::size_t p = 0; p < psi.n_patches(); ++p) {
        const CoupledBoundary<scalar>* cb = psi.boundary(p).coupled();
        if (!cb) continue;
        const Patch& patch = mesh.patches()[p];
        const auto across = cb->across(c);
        for (std::size_t i = 0; i < across.size(); ++i) {
            const std::size_t f = static_cast<std::size_t>(patch.start) + i;
            phi_bd[f] = phi[f] * (phi[f] >= 0 ? c[static_cast<std::size_t>(own[f])] : across[i]);
        }
    }
    std::vector<scalar> corr(phi_psi.size());
    for (std::size_t f = 0; f < corr.size(); ++f) corr[f] = phi_psi[f] - phi_bd[f];
    const auto lambda = limiter(fv, psi, psi0, phi_bd, corr, {}, sources, bounds, controls);
    for (std::size_t f = 0; f < corr.size(); ++f) phi_psi[f] = phi_bd[f] + lambda[f] * corr[f];
    update(fv, psi, psi0, phi_psi, sources, ctx);
}

void correct(const FvContext& fv, VolField<scalar>& psi, std::span<const scalar> phi_total, std::vector<scalar>& phi_corr,
             const Sources& sources, Bounds bounds, const Controls& controls, const BcContext& ctx) {
    std::vector<scalar> outflow(phi_total.size());
    for (std::size_t f = 0; f < outflow.size(); ++f) outflow[f] = phi_total[f] + phi_corr[f];
    const std::vector<scalar> base(psi.cells().begin(), psi.cells().end());
    const auto lambda = limiter(fv, psi, base, {}, phi_corr, outflow, sources, bounds, controls);
    for (std::size_t f = 0; f < phi_corr.size(); ++f) phi_corr[f] *= lambda[f];
    update(fv, psi, base, phi_corr, sources, ctx);
}

}  // namespace froude::mules
