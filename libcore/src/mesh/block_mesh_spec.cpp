#include "block_mesh_spec.hpp"

#include <algorithm>
#include <cmath>

#include "froude/core/io/parser.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"

namespace froude::detail {

namespace {

std::vector<GradingSection> read_grading(TokenCursor& cur) {
    if (cur.peek().is_number()) return {GradingSection{1, 1, cur.read_scalar()}};
    std::vector<GradingSection> g;
    cur.expect_punct('(');
    while (!cur.accept_punct(')')) {
        cur.expect_punct('(');
        GradingSection s;
        s.length_fraction = cur.read_scalar();
        s.cell_fraction = cur.read_scalar();
        s.expansion = cur.read_scalar();
        cur.expect_punct(')');
        g.push_back(s);
    }
    if (g.empty()) cur.fail("at least one grading section (lengthFraction cellFraction expansionRatio)");
    return g;
}

std::vector<BlockSpec> read_blocks(const Entry& e, label n_vertices) {
    std::vector<BlockSpec> blocks;
    TokenCursor cur(e.tokens(), e);
    e.mark_read();
    cur.expect_punct('(');
    while (!cur.accept_punct(')')) {
        BlockSpec b;
        const Token& shape = cur.next();
        b.pos = {shape.file ? *shape.file : "", shape.line, shape.column};
        if (!shape.is_word() || shape.text != "hex") cur.fail("a block shape 'hex'");
        cur.expect_punct('(');
        for (auto& v : b.verts) {
            v = cur.read_label();
            if (v < 0 || v >= n_vertices) {
                cur.fail("a vertex label between 0 and " + std::to_string(n_vertices - 1) + " (block uses " + std::to_string(v) + ")");
            }
        }
        cur.expect_punct(')');
        if (cur.peek().is_word()) b.zone = cur.read_word();
        cur.expect_punct('(');
        for (auto& n : b.n) {
            n = cur.read_label();
            if (n < 1) cur.fail("cell counts of at least 1");
        }
        cur.expect_punct(')');
        std::string kind = "simpleGrading";
        if (cur.peek().is_word()) kind = cur.read_word();
        if (kind == "simpleGrading") {
            cur.expect_punct('(');
            std::array<std::vector<GradingSection>, 3> g;
            for (auto& gi : g) gi = read_grading(cur);
            cur.expect_punct(')');
            for (int k = 0; k < 12; ++k) b.grading[static_cast<std::size_t>(k)] = g[static_cast<std::size_t>(k / 4)];
        } else if (kind == "edgeGrading") {
            cur.expect_punct('(');
            for (auto& gi : b.grading) gi = read_grading(cur);
            cur.expect_punct(')');
        } else {
            cur.fail("simpleGrading or edgeGrading");
        }
        blocks.push_back(std::move(b));
    }
    cur.expect_end();
    return blocks;
}

std::vector<CurvedEdgeSpec> read_edges(const Dict& dict, const std::vector<Vec3>& verts) {
    std::vector<CurvedEdgeSpec> edges;
    const Entry* e = dict.find("edges");
    if (!e) return edges;
    TokenCursor cur(e->tokens(), *e);
    cur.expect_punct('(');
    const label nv = static_cast<label>(verts.size());
    while (!cur.accept_punct(')')) {
        const std::string type = cur.read_word();
        CurvedEdgeSpec s{cur.read_label(), cur.read_label(), nullptr};
        if (s.v0 < 0 || s.v0 >= nv || s.v1 < 0 || s.v1 >= nv) cur.fail("edge vertex labels below " + std::to_string(nv));
        const Vec3& a = verts[static_cast<std::size_t>(s.v0)];
        const Vec3& b = verts[static_cast<std::size_t>(s.v1)];
        try {
            if (type == "arc") {
                if (cur.peek().is_word()) {
                    if (cur.read_word() != "origin") cur.fail("arc v0 v1 (point) or arc v0 v1 origin (point)");
                    if (cur.peek().is_number()) cur.read_scalar();  // optional radius factor, 1
                    const Vec3 o = cur.read_value<Vec3>();
                    const Vec3 ra = a - o, rb = b - o;
                    Vec3 mid = ra + rb;
                    mid = o + (0.5 * (mag(ra) + mag(rb)) / mag(mid)) * mid;
                    s.curve = make_arc_edge(a, mid, b);
                } else {
                    s.curve = make_arc_edge(a, cur.read_value<Vec3>(), b);
                }
            } else if (type == "polyLine" || type == "spline") {
                std::vector<Vec3> pts{a};
                for (const Vec3& p : cur.read_list<Vec3>()) pts.push_back(p);
                pts.push_back(b);
                s.curve = type == "polyLine" ? make_polyline_edge(std::move(pts)) : make_spline_edge(std::move(pts));
            } else if (type == "line") {
                s.curve = make_polyline_edge({a, b});
            } else {
                e->fail("unknown edge type '" + type + "'", {}, {"arc", "line", "polyLine", "spline"});
            }
        } catch (const NumericalError& err) {
            e->fail(std::string("bad ") + type + " edge " + std::to_string(s.v0) + "-" + std::to_string(s.v1) + ": " + err.what());
        }
        edges.push_back(std::move(s));
    }
    return edges;
}

std::vector<PatchSpec> read_patches(const Dict& dict) {
    std::vector<PatchSpec> patches;
    auto read_faces = [](TokenCursor& cur) {
        std::vector<Quad> faces;
        cur.expect_punct('(');
        while (!cur.accept_punct(')')) {
            Quad q;
            cur.expect_punct('(');
            for (auto& v : q) v = cur.read_label();
            cur.expect_punct(')');
            faces.push_back(q);
        }
        return faces;
    };
    if (const Entry* e = dict.find("boundary")) {
        for (NamedDict& nd : read_named_dicts(*e, "name { type patch; faces ((a b c d)); }")) {
            const Dict& pd = nd.dict;
            PatchSpec p;
            p.name = nd.name;
            p.pos = pd.pos();
            p.type = pd.get<std::string>("type");
            if (pd.contains("inGroups")) p.groups = pd.get<std::vector<std::string>>("inGroups");
            const Entry& fe = pd.at("faces");
            TokenCursor fc(fe.tokens(), fe);
            p.faces = read_faces(fc);
            fc.expect_end();
            for (std::size_t k = 0; k < pd.size(); ++k) {
                const Entry& x = pd.entry(k);
                if (x.key() == "type" || x.key() == "faces" || x.key() == "inGroups" || x.is_dict()) continue;
                p.extra.emplace_back(x.key(), write_tokens(x.tokens()));
            }
            patches.push_back(std::move(p));
        }
        return patches;
    }
    if (const Entry* e = dict.find("patches")) {
        // Old format: patches ( type name ((faces)) ... );
        TokenCursor cur(e->tokens(), *e);
        cur.expect_punct('(');
        while (!cur.accept_punct(')')) {
            PatchSpec p;
            p.type = cur.read_word();
            p.name = cur.read_word();
            p.faces = read_faces(cur);
            p.pos = e->pos();
            patches.push_back(std::move(p));
        }
    }
    return patches;
}

/// Points of one block, i fastest, then j, then k.
}  // namespace

BlockMeshSpec read_block_mesh_spec(const Dict& dict) {
    BlockMeshSpec s;
    if (dict.contains("convertToMeters")) s.scale = dict.get<scalar>("convertToMeters");
    else if (dict.contains("scale")) s.scale = dict.get<scalar>("scale");
    s.vertices = dict.get<std::vector<Vec3>>("vertices");
    s.blocks = read_blocks(dict.at("blocks"), static_cast<label>(s.vertices.size()));
    s.edges = read_edges(dict, s.vertices);
    s.patches = read_patches(dict);
    if (const Entry* m = dict.find("mergePatchPairs")) {
        if (m->tokens().size() > 2) m->fail("mergePatchPairs is not supported yet", "an empty list ()");
    }
    if (const Dict* dp = dict.sub_or_null("defaultPatch")) {
        s.default_name = dp->get_or<std::string>("name", s.default_name);
        s.default_type = dp->get_or<std::string>("type", s.default_type);
    }
    if (s.blocks.empty()) dict.at("blocks").fail("no blocks", "at least one hex block");
    return s;
}

std::vector<Vec3> block_points(const BlockSpec& b, const std::vector<Vec3>& verts, const std::vector<CurvedEdgeSpec>& curved) {
    const label ni = b.n[0], nj = b.n[1], nk = b.n[2];
    std::array<Vec3, 8> v;
    for (int c = 0; c < 8; ++c) v[static_cast<std::size_t>(c)] = verts[static_cast<std::size_t>(b.verts[static_cast<std::size_t>(c)])];
    // Edge parameters w[e][i] and positions p[e][i].
    std::array<std::vector<scalar>, 12> w;
    std::array<std::vector<Vec3>, 12> p;
    for (std::size_t e = 0; e < 12; ++e) {
        const label n = b.n[e / 4];
        w[e] = divide_edge(b.grading[e], n);
        const label a = b.verts[static_cast<std::size_t>(hex_edges[e][0])];
        const label z = b.verts[static_cast<std::size_t>(hex_edges[e][1])];
        const BlockEdge* curve = nullptr;
        bool reversed = false;
        for (const auto& ce : curved) {
            if (ce.v0 == a && ce.v1 == z) curve = ce.curve.get();
            if (ce.v0 == z && ce.v1 == a) {
                curve = ce.curve.get();
                reversed = true;
            }
        }
        const Vec3& pa = v[static_cast<std::size_t>(hex_edges[e][0])];
        const Vec3& pz = v[static_cast<std::size_t>(hex_edges[e][1])];
        p[e].resize(w[e].size());
        for (std::size_t i = 0; i < w[e].size(); ++i) {
            if (curve) {
                p[e][i] = curve->position(reversed ? 1 - w[e][i] : w[e][i]);
            } else {
                p[e][i] = pa + w[e][i] * (pz - pa);
            }
        }
    }
    std::vector<Vec3> pts(static_cast<std::size_t>((ni + 1) * (nj + 1) * (nk + 1)));
    auto deviation = [&](std::size_t e, std::size_t i) {
        const Vec3& pa = v[static_cast<std::size_t>(hex_edges[e][0])];
        const Vec3& pz = v[static_cast<std::size_t>(hex_edges[e][1])];
        return p[e][i] - (pa + w[e][i] * (pz - pa));
    };
    for (label k = 0; k <= nk; ++k) {
        for (label j = 0; j <= nj; ++j) {
            for (label i = 0; i <= ni; ++i) {
                const auto I = static_cast<std::size_t>(i), J = static_cast<std::size_t>(j), K = static_cast<std::size_t>(k);
                // Importance of each edge at this point: how near the point lies to it, judged
                // by the parameters of the edges across the other two directions.
                std::array<scalar, 12> imp{
                    ((1 - w[4][J]) * (1 - w[8][K]) + (1 - w[5][J]) * (1 - w[9][K])) / 2,
                    (w[4][J] * (1 - w[11][K]) + w[5][J] * (1 - w[10][K])) / 2,
                    (w[7][J] * w[11][K] + w[6][J] * w[10][K]) / 2,
                    ((1 - w[7][J]) * w[8][K] + (1 - w[6][J]) * w[9][K]) / 2,
                    ((1 - w[0][I]) * (1 - w[8][K]) + (1 - w[1][I]) * (1 - w[11][K])) / 2,
                    (w[0][I] * (1 - w[9][K]) + w[1][I] * (1 - w[10][K])) / 2,
                    (w[3][I] * w[9][K] + w[2][I] * w[10][K]) / 2,
                    ((1 - w[3][I]) * w[8][K] + (1 - w[2][I]) * w[11][K]) / 2,
                    ((1 - w[0][I]) * (1 - w[4][J]) + (1 - w[3][I]) * (1 - w[7][J])) / 2,
                    (w[0][I] * (1 - w[5][J]) + w[3][I] * (1 - w[6][J])) / 2,
                    (w[1][I] * w[5][J] + w[2][I] * w[6][J]) / 2,
                    ((1 - w[1][I]) * w[4][J] + (1 - w[2][I]) * w[7][J]) / 2,
                };
                std::array<scalar, 3> coord{};
                Vec3 correction{};
                const std::array<std::size_t, 3> idx{I, J, K};
                for (std::size_t d = 0; d < 3; ++d) {
                    scalar sum = 0;
                    for (std::size_t e = 4 * d; e < 4 * d + 4; ++e) sum += imp[e];
                    for (std::size_t e = 4 * d; e < 4 * d + 4; ++e) {
                        imp[e] /= sum;
                        coord[d] += imp[e] * w[e][idx[d]];
                        correction += imp[e] * deviation(e, idx[d]);
                    }
                }
                const scalar x = coord[0], y = coord[1], z = coord[2];
                const Vec3 base = (1 - x) * (1 - y) * (1 - z) * v[0] + x * (1 - y) * (1 - z) * v[1] +
                                  x * y * (1 - z) * v[2] + (1 - x) * y * (1 - z) * v[3] +
                                  (1 - x) * (1 - y) * z * v[4] + x * (1 - y) * z * v[5] + x * y * z * v[6] +
                                  (1 - x) * y * z * v[7];
                pts[static_cast<std::size_t>(i + (ni + 1) * (j + (nj + 1) * k))] = base + correction;
            }
        }
    }
    return pts;
}

/// (cell, local hex face) of the boundary faces on face `f` of a block, in blockMesh's order.
}  // namespace froude::detail
