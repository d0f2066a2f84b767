#include "froude/core/mesh/surface_features.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "froude/core/io/file_io.hpp"
#include "froude/core/io/lexer.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

label FeatureEdges::count(FeatureKind k) const { return static_cast<label>(std::count(kinds.begin(), kinds.end(), k)); }

namespace {

bool in_box(const Vec3& x, const std::pair<Vec3, Vec3>& b) {
    for (int k = 0; k < 3; ++k) {
        if (x[k] < b.first[k] || x[k] > b.second[k]) return false;
    }
    return true;
}

struct Edge {
    label a, b;
    std::vector<label> triangles;
};

/// Every edge of the surface with the triangles that share it.
std::vector<Edge> surface_edges(const TriSurface& s) {
    std::vector<std::array<label, 3>> half;  // (a, b, triangle) with a < b
    half.reserve(3 * s.triangles.size());
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            label a = s.triangles[t][static_cast<std::size_t>(k)], b = s.triangles[t][static_cast<std::size_t>((k + 1) % 3)];
            if (a > b) std::swap(a, b);
            half.push_back({a, b, static_cast<label>(t)});
        }
    }
    std::sort(half.begin(), half.end());
    std::vector<Edge> edges;
    for (const auto& h : half) {
        if (edges.empty() || edges.back().a != h[0] || edges.back().b != h[1]) edges.push_back({h[0], h[1], {}});
        edges.back().triangles.push_back(h[2]);
    }
    return edges;
}

}  // namespace

FeatureEdges extract_feature_edges(const TriSurface& s, const FeatureSettings& settings) {
    const auto& P = s.points;
    std::vector<Vec3> normal(s.triangles.size());
    scalar volume = 0;
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        const Vec3 &a = P[static_cast<std::size_t>(s.triangles[t][0])], &b = P[static_cast<std::size_t>(s.triangles[t][1])],
                   &c = P[static_cast<std::size_t>(s.triangles[t][2])];
        const Vec3 n = cross(b - a, c - a);
        volume += dot(a, n) / 6;
        const scalar m = mag(n);
        normal[t] = m > 0 ? n / m : Vec3{};
    }
    const scalar outward = volume < 0 ? -1 : 1;
    const scalar min_cos = std::cos((180.0 - settings.included_angle) * std::numbers::pi / 180.0);

    struct Found {
        label a, b;
        FeatureKind kind;
        bool region;
    };
    std::vector<Found> found;
    for (const Edge& e : surface_edges(s)) {
        const std::size_t n = e.triangles.size();
        if (n == 1) {
            if (settings.open_edges) found.push_back({e.a, e.b, FeatureKind::open, false});
            continue;
        }
        if (n > 2) {
            if (settings.non_manifold_edges) found.push_back({e.a, e.b, FeatureKind::multiple, false});
            continue;
        }
        const std::size_t t0 = static_cast<std::size_t>(e.triangles[0]), t1 = static_cast<std::size_t>(e.triangles[1]);
        const bool region = s.regions[t0] != s.regions[t1];
        const bool sharp = dot(normal[t0], normal[t1]) < min_cos;
        if (!region && !sharp) continue;
        FeatureKind kind = FeatureKind::flat;
        if (sharp) {
            // Convex when the other triangle's free corner lies behind the first one's outward plane.
            label free = -1;
            for (const label p : s.triangles[t1]) {
                if (p != e.a && p != e.b) free = p;
            }
            const scalar side = outward * dot(P[static_cast<std::size_t>(free)] - P[static_cast<std::size_t>(e.a)], normal[t0]);
            kind = side < 0 ? FeatureKind::external : FeatureKind::internal;
        }
        found.push_back({e.a, e.b, kind, region});
    }

    // Subsets by box.
    auto mid = [&](const Found& f) { return 0.5 * (P[static_cast<std::size_t>(f.a)] + P[static_cast<std::size_t>(f.b)]); };
    std::erase_if(found, [&](const Found& f) {
        return (settings.inside_box && !in_box(mid(f), *settings.inside_box)) || (settings.outside_box && in_box(mid(f), *settings.outside_box));
    });

    // Trims: connected sets of edges with too few edges or too little length.
    if (settings.min_elem > 0 || settings.min_len > 0) {
        std::vector<label> parent(P.size());
        std::iota(parent.begin(), parent.end(), label{0});
        auto root = [&](label x) {
            while (parent[static_cast<std::size_t>(x)] != x) x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
            return x;
        };
        for (const Found& f : found) parent[static_cast<std::size_t>(root(f.a))] = root(f.b);
        std::vector<label> n_edges(P.size(), 0);
        std::vector<double> length(P.size(), 0);
        for (const Found& f : found) {
            const std::size_t r = static_cast<std::size_t>(root(f.a));
            ++n_edges[r];
            length[r] += mag(P[static_cast<std::size_t>(f.b)] - P[static_cast<std::size_t>(f.a)]);
        }
        std::erase_if(found, [&](const Found& f) {
            const std::size_t r = static_cast<std::size_t>(root(f.a));
            return n_edges[r] < settings.min_elem || length[r] < settings.min_len;
        });
    }

    std::stable_sort(found.begin(), found.end(), [](const Found& x, const Found& y) { return x.kind < y.kind; });
    FeatureEdges out;
    std::vector<label> renumber(P.size(), -1);
    auto point = [&](label p) {
        label& r = renumber[static_cast<std::size_t>(p)];
        if (r < 0) {
            r = static_cast<label>(out.points.size());
            out.points.push_back(P[static_cast<std::size_t>(p)]);
        }
        return r;
    };
    for (const Found& f : found) {
        out.edges.push_back({point(f.a), point(f.b)});
        out.kinds.push_back(f.kind);
        out.region_edges += f.region ? 1 : 0;
    }
    // Feature points: where three or more edges meet (the end of a line is not one).
    std::vector<int> degree(out.points.size(), 0), external(out.points.size(), 0), internal(out.points.size(), 0);
    for (std::size_t e = 0; e < out.edges.size(); ++e) {
        for (const label p : out.edges[e]) {
            ++degree[static_cast<std::size_t>(p)];
            external[static_cast<std::size_t>(p)] += out.kinds[e] == FeatureKind::external ? 1 : 0;
            internal[static_cast<std::size_t>(p)] += out.kinds[e] == FeatureKind::internal ? 1 : 0;
        }
    }
    for (std::size_t p = 0; p < degree.size(); ++p) {
        if (degree[p] < 3) continue;
        if (external[p] == degree[p]) ++out.convex_points;
        else if (internal[p] == degree[p]) ++out.concave_points;
        else ++out.mixed_points;
    }
    return out;
}

std::string edge_mesh_text(const FeatureEdges& f, const std::string& object) {
    std::string s = foam_header({"featureEdgeMesh", object, "constant/triSurface", false, ""});
    s += "\n// points:\n\n" + std::to_string(f.points.size()) + "\n(\n";
    for (const Vec3& x : f.points) s += format_vector(x, 10) + "\n";
    s += ")\n\n\n// edges:\n\n" + std::to_string(f.edges.size()) + "\n(\n";
    for (const auto& e : f.edges) s += "(" + std::to_string(e[0]) + " " + std::to_string(e[1]) + ")\n";
    return s + ")\n\n" + foam_footer();
}

FeatureEdges read_edge_mesh(const std::filesystem::path& file) {
    if (!find_file_or_gz(file)) throw_file_error(file.string(), "the feature-edge file does not exist", "run surfaceFeatureExtract first");
    const std::string text = read_file(file);
    Lexer lex(text, file.string());
    read_foam_header(lex);
    FeatureEdges f;
    const auto points = lex.read_numeric_list(3, false).block;
    for (std::size_t i = 0; i < points->n_items(); ++i) f.points.push_back(Vec3{points->values[3 * i], points->values[3 * i + 1], points->values[3 * i + 2]});
    const auto edges = lex.read_numeric_list(2, true).block;
    for (std::size_t i = 0; i < edges->n_items(); ++i) {
        const label a = static_cast<label>(edges->values[2 * i]), b = static_cast<label>(edges->values[2 * i + 1]);
        if (a < 0 || b < 0 || a >= static_cast<label>(f.points.size()) || b >= static_cast<label>(f.points.size())) {
            throw_file_error(file.string(), "edge " + std::to_string(i) + " refers to a point it does not have");
        }
        f.edges.push_back({a, b});
        f.kinds.push_back(FeatureKind::external);
    }
    return f;
}

std::string edge_mesh_obj(const FeatureEdges& f) {
    std::string s = "# feature edges: " + std::to_string(f.points.size()) + " points, " + std::to_string(f.edges.size()) + " edges\n";
    for (const Vec3& x : f.points) s += "v " + format_scalar(x[0], 10) + " " + format_scalar(x[1], 10) + " " + format_scalar(x[2], 10) + "\n";
    for (const auto& e : f.edges) s += "l " + std::to_string(e[0] + 1) + " " + std::to_string(e[1] + 1) + "\n";
    return s;
}

}  // namespace froude
