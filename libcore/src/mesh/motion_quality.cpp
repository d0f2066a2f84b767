#include "froude/core/mesh/motion_quality.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "froude/core/mesh/mesh_check.hpp"

namespace froude {

namespace {

/// The keys of `d` over the limits `l`.
MotionQualityLimits read_limits(const Dict& d, MotionQualityLimits l) {
    l.max_non_ortho = d.get_or<double>("maxNonOrtho", l.max_non_ortho);
    l.min_vol = d.get_or<double>("minVol", l.min_vol);
    l.min_tet_quality = d.get_or<double>("minTetQuality", l.min_tet_quality);
    l.max_concave = d.get_or<double>("maxConcave", l.max_concave);
    l.max_internal_skewness = d.get_or<double>("maxInternalSkewness", l.max_internal_skewness);
    l.max_boundary_skewness = d.get_or<double>("maxBoundarySkewness", l.max_boundary_skewness);
    l.min_face_weight = d.get_or<double>("minFaceWeight", l.min_face_weight);
    l.min_vol_ratio = d.get_or<double>("minVolRatio", l.min_vol_ratio);
    l.min_twist = d.get_or<double>("minTwist", l.min_twist);
    l.min_determinant = d.get_or<double>("minDeterminant", l.min_determinant);
    l.min_area = d.get_or<double>("minArea", l.min_area);
    l.error_reduction = d.get_or<double>("errorReduction", l.error_reduction);
    l.n_smooth_scale = d.get_or<int>("nSmoothScale", l.n_smooth_scale);
    for (const char* k : {"minTriangleTwist", "minFaceFlatness", "minVolCollapseRatio"}) {
        if (const Entry* e = d.find(k)) e->mark_read();
    }
    return l;
}

}  // namespace

MotionQualityLimits read_motion_quality(const Dict& d) {
    if (const Entry* e = d.find("relaxed")) {
        e->mark_read();
        if (e->is_dict()) e->dict().mark_all_read();  // read by read_relaxed_motion_quality
    }
    return read_limits(d, MotionQualityLimits{});
}

MotionQualityLimits read_relaxed_motion_quality(const Dict& d) {
    const MotionQualityLimits l = read_motion_quality(d);
    const Dict* relaxed = d.sub_or_null("relaxed");
    return relaxed ? read_limits(*relaxed, l) : l;
}

namespace {

/// Signed volume of the tetrahedron (a, b, c, d).
scalar tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) { return dot(b - a, cross(c - a, d - a)) / 6; }

/// OpenFOAM's tetrahedron quality: volume over the cube of the root-mean-square edge, scaled to 1
/// for the regular tetrahedron.
scalar tet_quality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const scalar v = tet_volume(a, b, c, d);
    if (v <= 0) return v;  // inverted or flat: its quality is not positive either
    const scalar l2 = (dot(b - a, b - a) + dot(c - a, c - a) + dot(d - a, d - a) + dot(c - b, c - b) + dot(d - b, d - b) + dot(d - c, d - c)) / 6;
    return l2 > 0 ? v * (6 * std::numbers::sqrt2) / (l2 * std::sqrt(l2)) : -1;
}

}  // namespace

FacesInError faces_in_error(const PolyMesh& mesh, const MotionQualityLimits& l, const std::vector<char>* only) {
    FacesInError e;
    const auto P = mesh.points();
    const auto Sf = mesh.face_areas();
    const auto Cf = mesh.face_centres();
    const auto C = mesh.cell_centres();
    const auto V = mesh.cell_volumes();
    const auto own = mesh.owner();
    const auto nei = mesh.neighbour();
    const label ni = mesh.n_internal_faces();
    std::vector<char> bad(static_cast<std::size_t>(mesh.n_faces()), 0);
    auto mark = [&](label f, QualityCheck k) {
        bad[static_cast<std::size_t>(f)] = 1;
        ++e.count[k];
    };
    const scalar cos_ortho = std::cos(l.max_non_ortho * std::numbers::pi / 180);
    const scalar sin_concave = std::sin(l.max_concave * std::numbers::pi / 180);
    // The cells of the faces checked (all without `only`).
    std::vector<char> checked_cell;
    if (only) {
        checked_cell.assign(static_cast<std::size_t>(mesh.n_cells()), 0);
        for (label f = 0; f < mesh.n_faces(); ++f) {
            if (!(*only)[static_cast<std::size_t>(f)]) continue;
            checked_cell[static_cast<std::size_t>(own[static_cast<std::size_t>(f)])] = 1;
            if (f < ni) checked_cell[static_cast<std::size_t>(nei[static_cast<std::size_t>(f)])] = 1;
        }
    }
    // Cell determinant: det of 3 sum(Sf Sf / |Sf|) / sum |Sf| (1 for a cube, 0 for a flat cell).
    std::vector<char> bad_cell(static_cast<std::size_t>(mesh.n_cells()), 0);
    if (l.min_determinant >= 0) {
        std::vector<std::array<scalar, 6>> tensor(static_cast<std::size_t>(mesh.n_cells()), std::array<scalar, 6>{});
        std::vector<scalar> area(static_cast<std::size_t>(mesh.n_cells()), 0);
        auto add = [&](label c, const Vec3& s) {
            if (only && !checked_cell[static_cast<std::size_t>(c)]) return;
            const scalar m = mag(s);
            if (m <= 0) return;
            auto& t = tensor[static_cast<std::size_t>(c)];
            t[0] += s[0] * s[0] / m, t[1] += s[0] * s[1] / m, t[2] += s[0] * s[2] / m;
            t[3] += s[1] * s[1] / m, t[4] += s[1] * s[2] / m, t[5] += s[2] * s[2] / m;
            area[static_cast<std::size_t>(c)] += m;
        };
        for (label f = 0; f < mesh.n_faces(); ++f) {
            add(own[static_cast<std::size_t>(f)], Sf[static_cast<std::size_t>(f)]);
            if (f < ni) add(nei[static_cast<std::size_t>(f)], Sf[static_cast<std::size_t>(f)]);
        }
        for (std::size_t c = 0; c < tensor.size(); ++c) {
            if (only && !checked_cell[c]) continue;
            auto t = tensor[c];
            const scalar k = 3 / area[c];
            for (auto& x : t) x *= k;
            const scalar det = t[0] * (t[3] * t[5] - t[4] * t[4]) - t[1] * (t[1] * t[5] - t[4] * t[2]) + t[2] * (t[1] * t[4] - t[3] * t[2]);
            bad_cell[c] = std::abs(det) < l.min_determinant;
        }
    }
    for (label f = 0; f < mesh.n_faces(); ++f) {
        const std::size_t F = static_cast<std::size_t>(f);
        if (only && !(*only)[F]) continue;
        const auto pts = mesh.face(f);
        const Vec3& co = C[static_cast<std::size_t>(own[F])];
        const bool internal = f < ni;
        const Vec3 cn = internal ? C[static_cast<std::size_t>(nei[F])] : Cf[F];
        const scalar mag_sf = mag(Sf[F]);
        if (l.min_area >= 0 && mag_sf < l.min_area) mark(f, kArea);
        if (internal && l.max_non_ortho < 180) {
            const Vec3 d = cn - co;
            if (dot(d, Sf[F]) < cos_ortho * mag(d) * mag_sf) mark(f, kNonOrtho);
        }
        // Face pyramids and face-decomposition tets, with each cell's centre.
        bool pyramid_bad = false, tet_bad = false;
        for (int side = 0; side < (internal ? 2 : 1); ++side) {
            const Vec3& c = side ? cn : co;
            const scalar sign = side ? -1 : 1;
            scalar pyramid = 0;
            for (std::size_t i = 0; i < pts.size(); ++i) {
                const Vec3& a = P[static_cast<std::size_t>(pts[i])];
                const Vec3& b = P[static_cast<std::size_t>(pts[(i + 1) % pts.size()])];
                // Outward of the owner: (Cf, a, b) then c behind; the neighbour sees it reversed.
                pyramid += -sign * tet_volume(Cf[F], a, b, c);
                if (l.min_tet_quality > -1e300) {
                    // Positive when the cell's centre is on its own side of the triangle.
                    const scalar q = side ? tet_quality(c, Cf[F], b, a) : tet_quality(c, Cf[F], a, b);
                    tet_bad = tet_bad || q < l.min_tet_quality;
                }
            }
            pyramid_bad = pyramid_bad || pyramid < l.min_vol;
        }
        if (pyramid_bad) mark(f, kPyramid);
        if (tet_bad) mark(f, kTetQuality);
        // Concavity: a corner turning against the face's normal by more than maxConcave.
        if (l.max_concave < 180 && pts.size() > 3) {
            const Vec3 n = Sf[F] / mag_sf;
            bool concave = false;
            for (std::size_t i = 0; i < pts.size() && !concave; ++i) {
                const Vec3& a = P[static_cast<std::size_t>(pts[(i + pts.size() - 1) % pts.size()])];
                const Vec3& b = P[static_cast<std::size_t>(pts[i])];
                const Vec3& c = P[static_cast<std::size_t>(pts[(i + 1) % pts.size()])];
                const Vec3 e0 = b - a, e1 = c - b;
                const scalar m = mag(e0) * mag(e1);
                if (m <= 0) continue;
                const Vec3 x = cross(e0, e1);
                concave = dot(x, n) < 0 && mag(x) / m > sin_concave;
            }
            if (concave) mark(f, kConcave);
        }
        const double skew = face_skewness(mesh, f);
        if (skew > (internal ? l.max_internal_skewness : l.max_boundary_skewness)) mark(f, kSkewness);
        if (internal) {
            const scalar dO = std::abs(dot(Sf[F], Cf[F] - co)), dN = std::abs(dot(Sf[F], cn - Cf[F]));
            if (dO + dN > 0 && std::min(dO, dN) / (dO + dN) < l.min_face_weight) mark(f, kWeight);
            const scalar vo = V[static_cast<std::size_t>(own[F])], vn = V[static_cast<std::size_t>(nei[F])];
            if (std::min(vo, vn) < l.min_vol_ratio * std::max(vo, vn)) mark(f, kVolRatio);
        }
        // Twist: each triangle about the face centre against the cell-to-cell (or to face) direction.
        if (l.min_twist > -1) {
            const Vec3 d = cn - co;
            const scalar md = mag(d);
            bool twisted = false;
            for (std::size_t i = 0; i < pts.size() && md > 0 && !twisted; ++i) {
                const Vec3 t = cross(P[static_cast<std::size_t>(pts[i])] - Cf[F], P[static_cast<std::size_t>(pts[(i + 1) % pts.size()])] - Cf[F]);
                const scalar mt = mag(t);
                twisted = mt > 0 && dot(t, d) / (mt * md) < l.min_twist;
            }
            if (twisted) mark(f, kTwist);
        }
        if (l.min_determinant >= 0 && (bad_cell[static_cast<std::size_t>(own[F])] || (internal && bad_cell[static_cast<std::size_t>(nei[F])]))) mark(f, kDeterminant);
    }
    for (std::size_t f = 0; f < bad.size(); ++f) {
        if (bad[f]) e.faces.push_back(static_cast<label>(f));
    }
    return e;
}

std::string format_faces_in_error(const FacesInError& e, const MotionQualityLimits& l) {
    std::ostringstream s;
    auto line = [&](const std::string& what, QualityCheck k) { s << "    " << what << std::string(55 > what.size() ? 55 - what.size() : 1, ' ') << ": " << e.count[k] << "\n"; };
    auto num = [](double x) {
        std::ostringstream o;
        o << x;
        return o.str();
    };
    line("non-orthogonality > " + num(l.max_non_ortho) + "  degrees", kNonOrtho);
    line("faces with face pyramid volume < " + num(l.min_vol), kPyramid);
    line("faces with face-decomposition tet quality < " + num(l.min_tet_quality), kTetQuality);
    line("faces with concavity > " + num(l.max_concave) + "  degrees", kConcave);
    line("faces with skewness > " + num(l.max_internal_skewness) + "   (internal) or " + num(l.max_boundary_skewness) + "  (boundary)", kSkewness);
    line("faces with interpolation weights (0..1)  < " + num(l.min_face_weight), kWeight);
    line("faces with volume ratio of neighbour cells < " + num(l.min_vol_ratio), kVolRatio);
    line("faces with face twist < " + num(l.min_twist), kTwist);
    line("faces on cells with determinant < " + num(l.min_determinant), kDeterminant);
    if (l.min_area >= 0) line("faces with area < " + num(l.min_area) + " m^2", kArea);
    return s.str();
}

}  // namespace froude
