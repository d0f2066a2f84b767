#include "froude/core/mesh/cell_clipping.hpp"

#include <array>
#include <cmath>

namespace froude {

namespace {

using Tet = std::array<Vec3, 4>;

scalar tet_volume(const Tet& t) { return std::abs(dot(t[1] - t[0], cross(t[2] - t[0], t[3] - t[0]))) / 6.0; }

/// Appends the part of t with n . x <= d, as tetrahedra.
void clip(const Tet& t, const HalfSpace& h, std::vector<Tet>& out) {
    std::array<scalar, 4> s{};
    std::vector<int> in, outside;
    for (int i = 0; i < 4; ++i) {
        s[static_cast<std::size_t>(i)] = dot(h.normal, t[static_cast<std::size_t>(i)]) - h.offset;
        (s[static_cast<std::size_t>(i)] <= 0 ? in : outside).push_back(i);
    }
    auto cut = [&](int a, int b) {  // where the edge a-b crosses the plane
        const scalar sa = s[static_cast<std::size_t>(a)], sb = s[static_cast<std::size_t>(b)];
        return t[static_cast<std::size_t>(a)] + (t[static_cast<std::size_t>(b)] - t[static_cast<std::size_t>(a)]) * (sa / (sa - sb));
    };
    auto P = [&](int i) { return t[static_cast<std::size_t>(i)]; };
    switch (in.size()) {
        case 0: return;
        case 4: out.push_back(t); return;
        case 1: {
            const int a = in[0];
            out.push_back({P(a), cut(a, outside[0]), cut(a, outside[1]), cut(a, outside[2])});
            return;
        }
        case 3: {
            // The tetrahedron minus the corner beyond the plane: a prism with one triangle
            // (the three inside points) and the other (their cuts with the outside point's edges).
            const int o = outside[0];
            const Vec3 a = P(in[0]), b = P(in[1]), c = P(in[2]);
            const Vec3 a2 = cut(in[0], o), b2 = cut(in[1], o), c2 = cut(in[2], o);
            out.push_back({a, b, c, a2});
            out.push_back({b, c, a2, b2});
            out.push_back({c, a2, b2, c2});
            return;
        }
        default: {
            // Two inside (a, b), two outside (c, d): a wedge with triangles (a, ac, ad), (b, bc, bd).
            const Vec3 a = P(in[0]), b = P(in[1]);
            const Vec3 ac = cut(in[0], outside[0]), ad = cut(in[0], outside[1]);
            const Vec3 bc = cut(in[1], outside[0]), bd = cut(in[1], outside[1]);
            out.push_back({a, ac, ad, b});
            out.push_back({ac, ad, b, bc});
            out.push_back({ad, b, bc, bd});
            return;
        }
    }
}

/// Volume of the part of t with n . x <= d (the cases of `clip`, summed rather than kept).
scalar clipped_tet_volume(const Tet& t, const HalfSpace& h) {
    std::array<scalar, 4> s{};
    int n_in = 0;
    for (std::size_t i = 0; i < 4; ++i) {
        s[i] = dot(h.normal, t[i]) - h.offset;
        n_in += s[i] <= 0;
    }
    if (n_in == 0) return 0;
    const scalar whole = tet_volume(t);
    if (n_in == 4) return whole;
    // The corner cut off by the plane is similar to t: a single point on its side keeps the
    // fraction s_a^3 / prod (s_a - s_b) of the volume; two points on each side are the whole
    // less the two corner tetrahedra's complements, written through either side's corners.
    auto corner = [&](std::size_t a) {  // fraction of t in the corner at a cut by the plane
        scalar f = 1;
        for (std::size_t b = 0; b < 4; ++b) {
            if (b != a) f *= s[a] / (s[a] - s[b]);
        }
        return f;
    };
    if (n_in == 1 || n_in == 3) {
        const bool lone_inside = n_in == 1;
        std::size_t a = 0;
        while ((s[a] <= 0) != lone_inside) ++a;
        const scalar f = corner(a);
        return whole * (lone_inside ? f : 1 - f);
    }
    // Two and two (a, b inside; c, d outside): the wedge of `clip`, summed.
    std::array<std::size_t, 2> in{}, out{};
    for (std::size_t i = 0, ki = 0, ko = 0; i < 4; ++i) (s[i] <= 0 ? in[ki++] : out[ko++]) = i;
    auto cut = [&](std::size_t a, std::size_t b) { return t[a] + (t[b] - t[a]) * (s[a] / (s[a] - s[b])); };
    const Vec3 a = t[in[0]], b = t[in[1]];
    const Vec3 ac = cut(in[0], out[0]), ad = cut(in[0], out[1]), bc = cut(in[1], out[0]), bd = cut(in[1], out[1]);
    return tet_volume({a, ac, ad, b}) + tet_volume({ac, ad, b, bc}) + tet_volume({ad, b, bc, bd});
}

}  // namespace

scalar clipped_volume(const PolyMesh& mesh, label cell, const HalfSpace& half) {
    const auto offsets = mesh.cell_face_offsets();
    const auto faces = mesh.cell_face_labels();
    const Vec3 cc = mesh.cell_centres()[static_cast<std::size_t>(cell)];
    const auto pts = mesh.points();
    scalar v = 0;
    for (label k = offsets[static_cast<std::size_t>(cell)]; k < offsets[static_cast<std::size_t>(cell) + 1]; ++k) {
        const label f = faces[static_cast<std::size_t>(k)];
        const Vec3 fc = mesh.face_centres()[static_cast<std::size_t>(f)];
        const auto fp = mesh.face(f);
        for (std::size_t i = 0; i < fp.size(); ++i) {
            v += clipped_tet_volume({cc, fc, pts[static_cast<std::size_t>(fp[i])], pts[static_cast<std::size_t>(fp[(i + 1) % fp.size()])]}, half);
        }
    }
    return v;
}

scalar clipped_volume(const PolyMesh& mesh, label cell, const std::vector<HalfSpace>& region) {
    const auto offsets = mesh.cell_face_offsets();
    const auto faces = mesh.cell_face_labels();
    const Vec3 cc = mesh.cell_centres()[static_cast<std::size_t>(cell)];
    const auto pts = mesh.points();
    std::vector<Tet> tets;
    for (label k = offsets[static_cast<std::size_t>(cell)]; k < offsets[static_cast<std::size_t>(cell) + 1]; ++k) {
        const label f = faces[static_cast<std::size_t>(k)];
        const Vec3 fc = mesh.face_centres()[static_cast<std::size_t>(f)];
        const auto fp = mesh.face(f);
        for (std::size_t i = 0; i < fp.size(); ++i) {
            tets.push_back({cc, fc, pts[static_cast<std::size_t>(fp[i])], pts[static_cast<std::size_t>(fp[(i + 1) % fp.size()])]});
        }
    }
    for (const HalfSpace& h : region) {
        std::vector<Tet> kept;
        for (const Tet& t : tets) clip(t, h, kept);
        tets = std::move(kept);
    }
    scalar v = 0;
    for (const Tet& t : tets) v += tet_volume(t);
    return v;
}

}  // namespace froude
