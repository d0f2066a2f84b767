#include <array>
#include <cmath>

#include "froude/core/fvc/fvc.hpp"

namespace froude::fvc {

std::vector<scalar> flux(const FvContext& fv, std::span<const scalar> phi, const VolField<scalar>& psi, const std::string& key) {
    bool bounded = false;
    const auto scheme = fv.convection_scheme<scalar>(key, phi, &bounded);
    std::vector<scalar> f = froude::interpolate(psi, *scheme);
    for (std::size_t i = 0; i < f.size(); ++i) f[i] *= phi[i];
    for (const Patch& p : fv.mesh().patches()) {
        if (FvContext::is_empty(p)) std::fill(f.begin() + p.start, f.begin() + p.start + p.size, 0.0);
    }
    return f;
}

std::vector<Vec3> reconstruct(const FvContext& fv, std::span<const scalar> phi) {
    const PolyMesh& mesh = fv.mesh();
    const auto n = static_cast<std::size_t>(mesh.n_cells());
    std::vector<std::array<scalar, 6>> M(n, std::array<scalar, 6>{});  // xx xy xz yy yz zz
    std::vector<Vec3> b(n);
    const auto Sf = mesh.face_areas();
    const auto magSf = mesh.face_mag_areas();
    auto add = [&](std::size_t c, std::size_t f) {
        const Vec3 s = Sf[f];
        const scalar inv = 1.0 / magSf[f];
        auto& m = M[c];
        m[0] += s[0] * s[0] * inv;
        m[1] += s[0] * s[1] * inv;
        m[2] += s[0] * s[2] * inv;
        m[3] += s[1] * s[1] * inv;
        m[4] += s[1] * s[2] * inv;
        m[5] += s[2] * s[2] * inv;
        b[c] += s * (inv * phi[f]);
    };
    const auto own = mesh.owner(), nei = mesh.neighbour();
    for (std::size_t f = 0; f < nei.size(); ++f) {
        add(static_cast<std::size_t>(own[f]), f);
        add(static_cast<std::size_t>(nei[f]), f);
    }
    for (const Patch& p : mesh.patches()) {
        if (FvContext::is_empty(p)) continue;
        for (auto f = static_cast<std::size_t>(p.start); f < static_cast<std::size_t>(p.start + p.size); ++f) add(static_cast<std::size_t>(own[f]), f);
    }
    // Directions not solved have no face areas along them: a unit diagonal there keeps M
    // invertible, and the component is zeroed after (as OpenFOAM's inv of a 2-D tensor field).
    const auto& dirs = fv.solution_directions();
    std::vector<Vec3> U(n);
    for (std::size_t c = 0; c < n; ++c) {
        auto m = M[c];
        if (!dirs[0]) m[0] += 1;
        if (!dirs[1]) m[3] += 1;
        if (!dirs[2]) m[5] += 1;
        const scalar a = m[0], bxy = m[1], cxz = m[2], d = m[3], e = m[4], f = m[5];
        const scalar A = d * f - e * e, B = cxz * e - bxy * f, C = bxy * e - cxz * d;
        const scalar det = a * A + bxy * B + cxz * C;
        const scalar D = a * f - cxz * cxz, E = bxy * cxz - a * e, F = a * d - bxy * bxy;
        const Vec3& r = b[c];
        Vec3 u{(A * r[0] + B * r[1] + C * r[2]) / det, (B * r[0] + D * r[1] + E * r[2]) / det, (C * r[0] + E * r[1] + F * r[2]) / det};
        for (int k = 0; k < 3; ++k) {
            if (!dirs[static_cast<std::size_t>(k)]) u[k] = 0;
        }
        U[c] = u;
    }
    return U;
}

}  // namespace froude::fvc
