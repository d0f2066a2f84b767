#include "froude/core/mesh/mesh_check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "froude/core/io/writer.hpp"

namespace froude {

namespace {

constexpr double vsmall = 1e-300;
constexpr double root_vsmall = 1e-150;

std::string vec_str(const Vec3& v) { return format_vector(v); }

CellShapeCounts count_shapes(const PolyMesh& mesh) {
    CellShapeCounts s;
    const auto off = mesh.cell_face_offsets();
    const auto cf = mesh.cell_face_labels();
    for (label c = 0; c < mesh.n_cells(); ++c) {
        int tri = 0, quad = 0, other = 0;
        std::vector<label> pts;
        for (label k = off[static_cast<std::size_t>(c)]; k < off[static_cast<std::size_t>(c) + 1]; ++k) {
            const auto f = mesh.face(cf[static_cast<std::size_t>(k)]);
            (f.size() == 3 ? tri : f.size() == 4 ? quad : other)++;
            pts.insert(pts.end(), f.begin(), f.end());
        }
        std::sort(pts.begin(), pts.end());
        const auto n_pts = std::unique(pts.begin(), pts.end()) - pts.begin();
        if (other == 0 && quad == 6 && tri == 0 && n_pts == 8) ++s.hexahedra;
        else if (other == 0 && quad == 3 && tri == 2 && n_pts == 6) ++s.prisms;
        else if (other == 0 && quad == 1 && tri == 4 && n_pts == 5) ++s.pyramids;
        else if (other == 0 && quad == 0 && tri == 4 && n_pts == 4) ++s.tetrahedra;
        else if (other == 0 && quad == 4 && tri == 2 && n_pts == 7) ++s.wedges;
        else if (other == 0 && quad == 2 && tri == 2 && n_pts == 5) ++s.tet_wedges;
        else ++s.polyhedra;
    }
    return s;
}

}  // namespace

double face_skewness(const PolyMesh& mesh, label face) {
    const std::size_t f = static_cast<std::size_t>(face);
    const auto sf = mesh.face_areas();
    const auto cf = mesh.face_centres();
    const auto cc = mesh.cell_centres();
    const auto pts = mesh.points();
    const Vec3& c_own = cc[static_cast<std::size_t>(mesh.owner()[f])];
    // d: owner to neighbour centre, or for a boundary face owner to its projection on the face normal.
    Vec3 d;
    if (face < mesh.n_internal_faces()) {
        d = cc[static_cast<std::size_t>(mesh.neighbour()[f])] - c_own;
    } else {
        const Vec3 n = sf[f] / (mag(sf[f]) + root_vsmall);
        d = n * dot(n, cf[f] - c_own);
    }
    const Vec3 cpf = cf[f] - c_own;
    const Vec3 sv = cpf - (dot(sf[f], cpf) / (dot(sf[f], d) + root_vsmall)) * d;
    const Vec3 sv_hat = sv / (mag(sv) + root_vsmall);
    double fd = 0.2 * mag(d) + root_vsmall;
    for (label p : mesh.face(face)) fd = std::max(fd, std::abs(dot(sv_hat, pts[static_cast<std::size_t>(p)] - cf[f])));
    return mag(sv) / fd;
}

MeshCheckReport check_mesh(const PolyMesh& mesh, const MeshCheckLimits& lim) {
    MeshCheckReport r;
    r.shapes = count_shapes(mesh);
    const auto pts = mesh.points();
    const auto sf = mesh.face_areas();
    const auto cf = mesh.face_centres();
    const auto cc = mesh.cell_centres();
    const auto vol = mesh.cell_volumes();
    const auto own = mesh.owner();
    const auto nei = mesh.neighbour();
    const std::size_t nf = static_cast<std::size_t>(mesh.n_faces());
    const std::size_t ni = static_cast<std::size_t>(mesh.n_internal_faces());
    const std::size_t nc = static_cast<std::size_t>(mesh.n_cells());

    // Bounding box and unused points.
    r.bb_min = Vec3(1e300, 1e300, 1e300);
    r.bb_max = Vec3(-1e300, -1e300, -1e300);
    std::vector<char> used(pts.size(), 0);
    for (label p : mesh.face_point_labels()) used[static_cast<std::size_t>(p)] = 1;
    for (std::size_t p = 0; p < pts.size(); ++p) {
        if (!used[p]) {
            ++r.n_unused_points;
            continue;
        }
        for (int d = 0; d < 3; ++d) {
            r.bb_min[d] = std::min(r.bb_min[d], pts[p][d]);
            r.bb_max[d] = std::max(r.bb_max[d], pts[p][d]);
        }
    }
    // Solution directions: those with no component of the empty patches' area vectors
    // (OpenFOAM: sum of |Sf| components over empty faces, normalised, above 1e-6 removes it).
    Vec3 empty_dirs{};
    for (const Patch& p : mesh.patches()) {
        if (p.type != "empty") continue;
        for (label f = p.start; f < p.start + p.size; ++f) {
            for (int d = 0; d < 3; ++d) empty_dirs[d] += std::abs(sf[static_cast<std::size_t>(f)][d]);
        }
    }
    const double mag_empty = mag(empty_dirs);
    r.n_solution_dirs = 0;
    for (int d = 0; d < 3; ++d) {
        r.solution_dirs[static_cast<std::size_t>(d)] = !(mag_empty > 0 && empty_dirs[d] / mag_empty > 1e-6);
        r.n_solution_dirs += r.solution_dirs[static_cast<std::size_t>(d)];
    }
    // In a 1-D or 2-D mesh every edge must lie along solution directions only or along the empty
    // direction only.
    if (r.n_solution_dirs < 3) {
        std::vector<std::pair<label, label>> bad;
        for (label f = 0; f < mesh.n_faces(); ++f) {
            const auto fp = mesh.face(f);
            for (std::size_t i = 0; i < fp.size(); ++i) {
                const label p0 = fp[i], p1 = fp[(i + 1) % fp.size()];
                if (p0 >= p1) continue;
                Vec3 d = pts[static_cast<std::size_t>(p1)] - pts[static_cast<std::size_t>(p0)];
                const double md = mag(d);
                if (md <= root_vsmall) continue;
                d /= md;
                int n_empty = 0, n_solved = 0;
                for (int c = 0; c < 3; ++c) {
                    if (std::abs(d[c]) > 1e-6) (r.solution_dirs[static_cast<std::size_t>(c)] ? n_solved : n_empty)++;
                }
                if (n_empty > 1 || (n_empty == 1 && n_solved > 0)) bad.emplace_back(p0, p1);
            }
        }
        std::sort(bad.begin(), bad.end());
        r.n_misaligned_edges = static_cast<label>(std::unique(bad.begin(), bad.end()) - bad.begin());
    }

    // Closedness: boundary openness; per-cell openness and aspect ratio.
    r.aspect_ratio = {-1e300, -1};  // as OpenFOAM: -1 is reported for a mesh with no solution direction
    Vec3 sum_b{}, sum_mag_b{};
    for (std::size_t f = ni; f < nf; ++f) {
        sum_b += sf[f];
        for (int d = 0; d < 3; ++d) sum_mag_b[d] += std::abs(sf[f][d]);
    }
    for (int d = 0; d < 3; ++d) r.boundary_openness[d] = sum_b[d] / (sum_mag_b[d] + vsmall);
    std::vector<Vec3> sum_closed(nc), sum_mag_closed(nc);
    for (std::size_t f = 0; f < nf; ++f) {
        const auto o = static_cast<std::size_t>(own[f]);
        sum_closed[o] += sf[f];
        for (int d = 0; d < 3; ++d) sum_mag_closed[o][d] += std::abs(sf[f][d]);
        if (f < ni) {
            const auto n = static_cast<std::size_t>(nei[f]);
            sum_closed[n] -= sf[f];
            for (int d = 0; d < 3; ++d) sum_mag_closed[n][d] += std::abs(sf[f][d]);
        }
    }
    for (std::size_t c = 0; c < nc; ++c) {
        double open = 0;
        for (int d = 0; d < 3; ++d) open = std::max(open, std::abs(sum_closed[c][d]) / (sum_mag_closed[c][d] + root_vsmall));
        if (open > r.cell_openness.value) r.cell_openness = {open, static_cast<label>(c)};
        if (open > lim.closedness) ++r.n_open_cells;
        double lo = 1e300, hi = -1e300;
        for (int d = 0; d < 3; ++d) {
            if (!r.solution_dirs[static_cast<std::size_t>(d)]) continue;
            lo = std::min(lo, sum_mag_closed[c][d]);
            hi = std::max(hi, sum_mag_closed[c][d]);
        }
        double aspect = hi / (lo + root_vsmall);
        if (r.n_solution_dirs == 3) {
            const double v = std::max(root_vsmall, vol[c]);
            const double s = sum_mag_closed[c].x() + sum_mag_closed[c].y() + sum_mag_closed[c].z();
            aspect = std::max(aspect, s / (6.0 * std::pow(v, 2.0 / 3.0)));
        }
        if (aspect > r.aspect_ratio.value) r.aspect_ratio = {aspect, static_cast<label>(c)};
        if (aspect > lim.aspect_ratio) ++r.n_high_aspect;
    }

    // Face areas and cell volumes.
    r.min_face_area = {1e300, -1};
    for (std::size_t f = 0; f < nf; ++f) {
        const double a = mesh.face_mag_areas()[f];
        if (a < r.min_face_area.value) r.min_face_area = {a, static_cast<label>(f)};
        r.max_face_area = std::max(r.max_face_area, a);
    }
    r.min_volume = {1e300, -1};
    for (std::size_t c = 0; c < nc; ++c) {
        if (vol[c] < r.min_volume.value) r.min_volume = {vol[c], static_cast<label>(c)};
        r.max_volume = std::max(r.max_volume, vol[c]);
        r.total_volume += vol[c];
        if (vol[c] < vsmall) ++r.n_negative_volumes;
    }

    // Non-orthogonality, pyramids and skewness.
    double sum_cos = 0;  // OpenFOAM averages the cosine, then takes the angle
    for (std::size_t f = 0; f < nf; ++f) {
        const Vec3& co = cc[static_cast<std::size_t>(own[f])];
        if (dot(sf[f], cf[f] - co) <= 0) ++r.n_wrong_pyramids;
        double skew = 0;
        if (f < ni) {
            const Vec3& cn = cc[static_cast<std::size_t>(nei[f])];
            if (dot(sf[f], cn - cf[f]) <= 0) ++r.n_wrong_pyramids;
            const Vec3 d = cn - co;
            const double cosine = std::clamp(dot(d, sf[f]) / (mag(d) * mag(sf[f]) + vsmall), -1.0, 1.0);
            const double angle = std::acos(cosine) * 180.0 / std::numbers::pi;
            sum_cos += cosine;
            if (angle > r.non_orthogonality.value) r.non_orthogonality = {angle, static_cast<label>(f)};
            if (angle > lim.non_orthogonality) ++r.n_severe_non_orthogonal;
            if (cosine < 0) ++r.n_wrong_non_orthogonal;
            skew = face_skewness(mesh, static_cast<label>(f));
            if (own[f] >= nei[f]) ++r.n_not_upper_triangular;
        } else {
            skew = face_skewness(mesh, static_cast<label>(f));
        }
        if (skew > r.skewness.value) r.skewness = {skew, static_cast<label>(f)};
        if (skew > lim.skewness) ++r.n_skew_faces;
    }
    r.average_non_orthogonality =
        ni ? std::acos(std::clamp(sum_cos / static_cast<double>(ni), -1.0, 1.0)) * 180.0 / std::numbers::pi : 0;

    auto fail = [&](const std::string& s) { r.failures.push_back(s); };
    const double open_b = std::max({std::abs(r.boundary_openness.x()), std::abs(r.boundary_openness.y()), std::abs(r.boundary_openness.z())});
    if (open_b > lim.closedness) fail("boundary is open: openness " + vec_str(r.boundary_openness) + " (possible hole in the boundary)");
    if (r.n_open_cells) fail(std::to_string(r.n_open_cells) + " open cells, worst cell " + std::to_string(r.cell_openness.where) + " (openness " + format_scalar(r.cell_openness.value, 6) + ")");
    if (r.n_high_aspect) fail(std::to_string(r.n_high_aspect) + " cells with aspect ratio over " + format_scalar(lim.aspect_ratio, 6) + ", worst cell " + std::to_string(r.aspect_ratio.where) + " (" + format_scalar(r.aspect_ratio.value, 6) + ")");
    if (r.min_face_area.value < vsmall) fail("zero or negative face area: face " + std::to_string(r.min_face_area.where));
    if (r.n_negative_volumes) fail(std::to_string(r.n_negative_volumes) + " zero or negative cell volumes, worst cell " + std::to_string(r.min_volume.where) + " (volume " + format_scalar(r.min_volume.value, 6) + ")");
    if (r.n_wrong_non_orthogonal) fail(std::to_string(r.n_wrong_non_orthogonal) + " faces over 90 degrees non-orthogonal (inverted), worst face " + std::to_string(r.non_orthogonality.where));
    if (r.n_wrong_pyramids) fail(std::to_string(r.n_wrong_pyramids) + " incorrectly oriented face pyramids");
    if (r.n_skew_faces) fail(std::to_string(r.n_skew_faces) + " faces with skewness over " + format_scalar(lim.skewness, 6) + ", worst face " + std::to_string(r.skewness.where) + " (" + format_scalar(r.skewness.value, 6) + ")");
    if (r.n_misaligned_edges) fail(std::to_string(r.n_misaligned_edges) + " edges not aligned with or perpendicular to the solution directions (a 2-D mesh must be one cell thick and extruded straight)");
    if (r.n_not_upper_triangular) fail(std::to_string(r.n_not_upper_triangular) + " internal faces with owner >= neighbour (not upper-triangular)");
    return r;
}

std::string format_check_report(const PolyMesh& mesh, const MeshCheckReport& r) {
    std::ostringstream os;
    os << "Mesh stats\n"
       << "    points:           " << mesh.n_points() << "\n"
       << "    faces:            " << mesh.n_faces() << "\n"
       << "    internal faces:   " << mesh.n_internal_faces() << "\n"
       << "    cells:            " << mesh.n_cells() << "\n"
       << "    faces per cell:   " << format_scalar(mesh.n_cells() ? (2.0 * mesh.n_internal_faces() + (mesh.n_faces() - mesh.n_internal_faces())) / mesh.n_cells() : 0, 6) << "\n"
       << "    boundary patches: " << mesh.patches().size() << "\n"
       << "    point zones:      " << mesh.point_zones().size() << "\n"
       << "    face zones:       " << mesh.face_zones().size() << "\n"
       << "    cell zones:       " << mesh.cell_zones().size() << "\n\n"
       << "Overall number of cells of each type:\n"
       << "    hexahedra:     " << r.shapes.hexahedra << "\n    prisms:        " << r.shapes.prisms << "\n"
       << "    wedges:        " << r.shapes.wedges << "\n    pyramids:      " << r.shapes.pyramids << "\n"
       << "    tet wedges:    " << r.shapes.tet_wedges << "\n    tetrahedra:    " << r.shapes.tetrahedra << "\n"
       << "    polyhedra:     " << r.shapes.polyhedra << "\n\n";
    os << "Checking topology...\n";
    os << "    Upper triangular ordering " << (r.n_not_upper_triangular ? "***FAILED" : "OK") << ".\n";
    os << "    Point usage " << (r.n_unused_points ? "***" + std::to_string(r.n_unused_points) + " unused points" : std::string("OK")) << ".\n\n";
    os << "Checking patch topology for multiply connected surfaces...\n"
       << "    Patch               Faces    Points\n";
    for (const Patch& p : mesh.patches()) {
        std::vector<label> pp;
        for (label f = p.start; f < p.start + p.size; ++f) for (label v : mesh.face(f)) pp.push_back(v);
        std::sort(pp.begin(), pp.end());
        const auto np = std::unique(pp.begin(), pp.end()) - pp.begin();
        std::string name = p.name;
        name.resize(std::max<std::size_t>(20, name.size() + 1), ' ');
        os << "    " << name << p.size << "    " << np << "\n";
    }
    os << "\nChecking geometry...\n"
       << "    Overall domain bounding box " << vec_str(r.bb_min) << " " << vec_str(r.bb_max) << "\n"
       << "    Mesh has " << r.n_solution_dirs << " solution (non-empty) directions (" << r.solution_dirs[0] << " "
       << r.solution_dirs[1] << " " << r.solution_dirs[2] << ")\n";
    if (r.n_solution_dirs < 3) {
        if (r.n_misaligned_edges) {
            os << " ***Number of edges not aligned with or perpendicular to non-empty directions: " << r.n_misaligned_edges << "\n";
        } else {
            os << "    All edges aligned with or perpendicular to non-empty directions.\n";
        }
    }
    os
       << "    Boundary openness " << vec_str(r.boundary_openness) << " OK.\n"
       << "    Max cell openness = " << format_scalar(r.cell_openness.value, 6) << (r.n_open_cells ? " ***open cells" : " OK") << ".\n"
       << "    Max aspect ratio = " << format_scalar(r.aspect_ratio.value, 6) << (r.n_high_aspect ? " ***high aspect ratio cells" : " OK") << ".\n"
       << "    Minimum face area = " << format_scalar(r.min_face_area.value, 6) << ". Maximum face area = " << format_scalar(r.max_face_area, 6) << ".\n"
       << "    Min volume = " << format_scalar(r.min_volume.value, 6) << ". Max volume = " << format_scalar(r.max_volume, 6)
       << ".  Total volume = " << format_scalar(r.total_volume, 6) << ".  Cell volumes " << (r.n_negative_volumes ? "***FAILED" : "OK") << ".\n"
       << "    Mesh non-orthogonality Max: " << format_scalar(r.non_orthogonality.value, 6) << " average: " << format_scalar(r.average_non_orthogonality, 6) << "\n";
    if (r.n_severe_non_orthogonal) os << "   *Number of severely non-orthogonal (> 70 degrees) faces: " << r.n_severe_non_orthogonal << ".\n";
    os << "    Non-orthogonality check " << (r.n_wrong_non_orthogonal ? "***FAILED" : "OK") << ".\n"
       << "    Face pyramids " << (r.n_wrong_pyramids ? "***FAILED" : "OK") << ".\n"
       << "    Max skewness = " << format_scalar(r.skewness.value, 6) << (r.n_skew_faces ? " ***highly skew faces" : " OK") << ".\n\n";
    if (r.ok()) {
        os << "Mesh OK.\n";
    } else {
        os << "Failed " << r.failures.size() << " mesh checks:\n";
        for (const auto& f : r.failures) os << "  ***" << f << "\n";
    }
    return os.str();
}

}  // namespace froude
