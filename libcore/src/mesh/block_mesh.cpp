#include "froude/core/mesh/block_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

#include "froude/core/io/parser.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/mesh/block_edges.hpp"

namespace froude {

namespace {

using Quad = std::array<label, 4>;

// OpenFOAM's hex model: the six faces (outward normals) in its order, and the twelve edges in
// the order edgeGrading lists them (four along x, four along y, four along z).
constexpr std::array<Quad, 6> hex_faces{{{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}}};
constexpr std::array<std::array<int, 2>, 12> hex_edges{
    {{0, 1}, {3, 2}, {7, 6}, {4, 5}, {0, 3}, {1, 2}, {5, 6}, {4, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

struct BlockSpec {
    std::array<label, 8> verts{};
    std::array<label, 3> n{};
    std::string zone;
    std::array<std::vector<GradingSection>, 12> grading;
    SourcePos pos;
};

struct CurvedEdgeSpec {
    label v0, v1;
    std::unique_ptr<BlockEdge> curve;
};

struct PatchSpec {
    std::string name, type;
    std::vector<std::string> groups;
    std::vector<Quad> faces;
    std::vector<std::pair<std::string, std::string>> extra;
    SourcePos pos;
};

Quad sorted(Quad q) {
    std::sort(q.begin(), q.end());
    return q;
}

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
        TokenCursor cur(e->tokens(), *e);
        cur.expect_punct('(');
        std::size_t i = 1;
        const Tokens& toks = e->tokens();
        while (i < toks.size() && !toks[i].is_punct(')')) {
            const Token& name = toks[i++];
            if (i >= toks.size() || !toks[i].is_punct('{')) {
                e->fail("expected 'name { type ...; faces (...); }' in boundary", "name { type patch; faces ((a b c d)); }");
            }
            ++i;
            Dict pd(name.text, {name.file ? *name.file : "", name.line, name.column});
            parse_dictionary_tokens(toks, i, pd);
            PatchSpec p;
            p.name = name.text;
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
std::vector<std::pair<label, int>> block_face_cells(const BlockSpec& b, label cell_offset, int f) {
    const label ni = b.n[0], nj = b.n[1], nk = b.n[2];
    auto cell = [&](label i, label j, label k) { return cell_offset + i + ni * (j + nj * k); };
    std::vector<std::pair<label, int>> out;
    switch (f) {
        case 0: case 1:
            for (label k = 0; k < nk; ++k)
                for (label j = 0; j < nj; ++j) out.emplace_back(cell(f == 0 ? 0 : ni - 1, j, k), f);
            break;
        case 2: case 3:
            for (label i = 0; i < ni; ++i)
                for (label k = 0; k < nk; ++k) out.emplace_back(cell(i, f == 2 ? 0 : nj - 1, k), f);
            break;
        default:
            for (label i = 0; i < ni; ++i)
                for (label j = 0; j < nj; ++j) out.emplace_back(cell(i, j, f == 4 ? 0 : nk - 1), f);
            break;
    }
    return out;
}

struct QuadHash {
    std::size_t operator()(const Quad& q) const {
        std::size_t h = 1469598103934665603ull;
        for (label v : q) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
        return h;
    }
};

}  // namespace

PolyMesh block_mesh(const Dict& dict) {
    scalar scale = 1;
    if (dict.contains("convertToMeters")) scale = dict.get<scalar>("convertToMeters");
    else if (dict.contains("scale")) scale = dict.get<scalar>("scale");
    std::vector<Vec3> verts = dict.get<std::vector<Vec3>>("vertices");
    const std::vector<BlockSpec> blocks = read_blocks(dict.at("blocks"), static_cast<label>(verts.size()));
    const std::vector<CurvedEdgeSpec> curved = read_edges(dict, verts);
    const std::vector<PatchSpec> patch_specs = read_patches(dict);
    if (const Entry* m = dict.find("mergePatchPairs")) {
        if (!m->get<Tokens>().empty() && m->tokens().size() > 2) m->fail("mergePatchPairs is not supported yet", "an empty list ()");
    }
    std::string default_name = "defaultFaces", default_type = "empty";
    if (const Dict* dp = dict.sub_or_null("defaultPatch")) {
        default_name = dp->get_or<std::string>("name", default_name);
        default_type = dp->get_or<std::string>("type", default_type);
    }
    if (blocks.empty()) dict.at("blocks").fail("no blocks", "at least one hex block");

    // ---- points, merged across blocks: new labels in order of first appearance ----
    std::vector<std::vector<Vec3>> bpts(blocks.size());
    scalar min_spacing = 1e300;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        bpts[b] = block_points(blocks[b], verts, curved);
        const label ni = blocks[b].n[0], nj = blocks[b].n[1];
        for (label k = 0; k <= blocks[b].n[2]; k += std::max<label>(1, blocks[b].n[2])) {
            for (label i = 0; i < ni; ++i) {
                const auto a = static_cast<std::size_t>(i + (ni + 1) * (nj + 1) * k);
                min_spacing = std::min(min_spacing, mag(bpts[b][a + 1] - bpts[b][a]));
            }
        }
        for (label j = 0; j < nj; ++j) min_spacing = std::min(min_spacing, mag(bpts[b][static_cast<std::size_t>((j + 1) * (ni + 1))] - bpts[b][static_cast<std::size_t>(j * (ni + 1))]));
        const auto stride = static_cast<std::size_t>((ni + 1) * (nj + 1));
        for (label k = 0; k < blocks[b].n[2]; ++k) min_spacing = std::min(min_spacing, mag(bpts[b][(static_cast<std::size_t>(k) + 1) * stride] - bpts[b][static_cast<std::size_t>(k) * stride]));
    }
    const scalar tol = 1e-4 * min_spacing;
    const scalar cell_size = std::max(tol * 1e3, 1e-300);
    struct Key {
        long x, y, z;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            return static_cast<std::size_t>(k.x * 73856093L ^ k.y * 19349663L ^ k.z * 83492791L);
        }
    };
    std::unordered_map<Key, std::vector<label>, KeyHash> grid;
    std::vector<Vec3> points;
    std::vector<std::vector<label>> merge(blocks.size());
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        const label ni = blocks[b].n[0], nj = blocks[b].n[1], nk = blocks[b].n[2];
        merge[b].resize(bpts[b].size());
        for (label k = 0; k <= nk; ++k) {
            for (label j = 0; j <= nj; ++j) {
                for (label i = 0; i <= ni; ++i) {
                    const auto local = static_cast<std::size_t>(i + (ni + 1) * (j + (nj + 1) * k));
                    const Vec3& x = bpts[b][local];
                    const bool on_boundary = i == 0 || i == ni || j == 0 || j == nj || k == 0 || k == nk;
                    label found = -1;
                    const Key key{std::lround(x.x() / cell_size), std::lround(x.y() / cell_size), std::lround(x.z() / cell_size)};
                    if (on_boundary) {
                        for (long dx = -1; dx <= 1 && found < 0; ++dx)
                            for (long dy = -1; dy <= 1 && found < 0; ++dy)
                                for (long dz = -1; dz <= 1 && found < 0; ++dz) {
                                    auto it = grid.find({key.x + dx, key.y + dy, key.z + dz});
                                    if (it == grid.end()) continue;
                                    for (label q : it->second) {
                                        if (mag(points[static_cast<std::size_t>(q)] - x) < tol) {
                                            found = q;
                                            break;
                                        }
                                    }
                                }
                    }
                    if (found < 0) {
                        found = static_cast<label>(points.size());
                        points.push_back(x);
                        if (on_boundary) grid[key].push_back(found);
                    } else {
                        points[static_cast<std::size_t>(found)] = x;  // the last block's value, as blockMesh
                    }
                    merge[b][local] = found;
                }
            }
        }
    }
    for (auto& p : points) p *= scale;

    // ---- cells (hexes), block by block ----
    std::vector<std::array<label, 8>> cells;
    std::vector<label> block_cell_offset(blocks.size());
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        block_cell_offset[b] = static_cast<label>(cells.size());
        const label ni = blocks[b].n[0], nj = blocks[b].n[1], nk = blocks[b].n[2];
        auto pl = [&](label i, label j, label k) { return merge[b][static_cast<std::size_t>(i + (ni + 1) * (j + (nj + 1) * k))]; };
        for (label k = 0; k < nk; ++k)
            for (label j = 0; j < nj; ++j)
                for (label i = 0; i < ni; ++i) {
                    std::array<label, 8> c{pl(i, j, k), pl(i + 1, j, k), pl(i + 1, j + 1, k), pl(i, j + 1, k),
                                           pl(i, j, k + 1), pl(i + 1, j, k + 1), pl(i + 1, j + 1, k + 1), pl(i, j + 1, k + 1)};
                    std::array<label, 8> s = c;
                    std::sort(s.begin(), s.end());
                    if (std::adjacent_find(s.begin(), s.end()) != s.end()) {
                        InputErrorInfo info;
                        info.pos = blocks[b].pos;
                        info.message = "block " + std::to_string(b) + " has collapsed (degenerate) cells";
                        info.expected = "eight distinct vertices per block (wedge/prism blocks are not supported yet)";
                        throw InputError(std::move(info));
                    }
                    cells.push_back(c);
                }
    }
    const std::size_t nc = cells.size();
    auto cell_face = [&](std::size_t c, int f) {
        Quad q;
        for (int k = 0; k < 4; ++k) q[static_cast<std::size_t>(k)] = cells[c][static_cast<std::size_t>(hex_faces[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)])];
        return q;
    };

    // ---- face connectivity: neighbour of each cell face ----
    std::vector<std::array<label, 6>> nbr(nc);
    for (auto& a : nbr) a.fill(-1);
    {
        std::unordered_map<Quad, std::pair<label, int>, QuadHash> seen;
        seen.reserve(nc * 4);
        for (std::size_t c = 0; c < nc; ++c) {
            for (int f = 0; f < 6; ++f) {
                auto [it, inserted] = seen.try_emplace(sorted(cell_face(c, f)), static_cast<label>(c), f);
                if (!inserted) {
                    const auto [oc, of] = it->second;
                    if (oc < 0) throw NumericalError("blockMesh: a face is shared by more than two cells");
                    nbr[c][static_cast<std::size_t>(f)] = oc;
                    nbr[static_cast<std::size_t>(oc)][static_cast<std::size_t>(of)] = static_cast<label>(c);
                    it->second = {-1, 0};
                }
            }
        }
    }
    std::vector<std::array<label, 6>> face_id(nc);
    for (auto& a : face_id) a.fill(-1);
    std::vector<label> offsets{0}, labels, owner, neighbour;
    auto add_face = [&](std::size_t c, int f) {
        for (label v : cell_face(c, f)) labels.push_back(v);
        offsets.push_back(static_cast<label>(labels.size()));
        owner.push_back(static_cast<label>(c));
        face_id[c][static_cast<std::size_t>(f)] = static_cast<label>(owner.size() - 1);
    };
    // Internal faces: each cell's faces towards higher-numbered neighbours, by neighbour.
    for (std::size_t c = 0; c < nc; ++c) {
        std::vector<std::pair<label, int>> up;
        for (int f = 0; f < 6; ++f)
            if (nbr[c][static_cast<std::size_t>(f)] > static_cast<label>(c)) up.emplace_back(nbr[c][static_cast<std::size_t>(f)], f);
        std::sort(up.begin(), up.end());
        for (const auto& [n, f] : up) {
            add_face(c, f);
            neighbour.push_back(n);
            // The neighbour's matching face gets the same label.
            for (int g = 0; g < 6; ++g)
                if (nbr[static_cast<std::size_t>(n)][static_cast<std::size_t>(g)] == static_cast<label>(c))
                    face_id[static_cast<std::size_t>(n)][static_cast<std::size_t>(g)] = face_id[c][static_cast<std::size_t>(f)];
        }
    }

    // ---- boundary patches ----
    std::vector<Patch> patches;
    std::vector<std::pair<Quad, std::pair<std::size_t, int>>> block_faces;
    for (std::size_t b = 0; b < blocks.size(); ++b)
        for (int f = 0; f < 6; ++f) {
            Quad q;
            for (int k = 0; k < 4; ++k) q[static_cast<std::size_t>(k)] = blocks[b].verts[static_cast<std::size_t>(hex_faces[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)])];
            block_faces.push_back({sorted(q), {b, f}});
        }
    for (const PatchSpec& ps : patch_specs) {
        Patch p;
        p.name = ps.name;
        p.type = ps.type;
        p.start = static_cast<label>(owner.size());
        p.in_groups = ps.groups;
        p.extra = ps.extra;
        if (ps.type != "patch" && std::find(p.in_groups.begin(), p.in_groups.end(), ps.type) == p.in_groups.end()) {
            p.in_groups.insert(p.in_groups.begin(), ps.type);
        }
        for (const Quad& q : ps.faces) {
            std::vector<std::pair<std::size_t, int>> hits;
            for (const auto& [key, bf] : block_faces)
                if (key == sorted(q)) hits.push_back(bf);
            auto face_str = [&] {
                return "(" + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
                       std::to_string(q[3]) + ")";
            };
            InputErrorInfo info;
            info.pos = ps.pos;
            info.key_path = "boundary / " + ps.name + " / faces";
            if (hits.empty()) {
                info.message = "face " + face_str() + " of patch '" + ps.name + "' is not a face of any block";
                info.expected = "four vertex labels of one block face";
                throw InputError(std::move(info));
            }
            if (hits.size() > 1) {
                info.message = "face " + face_str() + " of patch '" + ps.name + "' is shared by blocks " +
                               std::to_string(hits[0].first) + " and " + std::to_string(hits[1].first) + " (an internal face)";
                info.expected = "a face on the outside of the block structure";
                throw InputError(std::move(info));
            }
            const auto [b, f] = hits[0];
            for (const auto& [c, cf] : block_face_cells(blocks[b], block_cell_offset[b], f)) {
                const auto cc = static_cast<std::size_t>(c);
                if (face_id[cc][static_cast<std::size_t>(cf)] >= 0) {
                    info.message = "face " + face_str() + " of patch '" + ps.name + "' is already used (internal or in another patch)";
                    info.expected = "each boundary block face in one patch";
                    throw InputError(std::move(info));
                }
                add_face(cc, cf);
            }
        }
        p.size = static_cast<label>(owner.size()) - p.start;
        patches.push_back(std::move(p));
    }
    // ---- block faces in no patch go to the default patch, block by block as blockMesh does ----
    const label default_start = static_cast<label>(owner.size());
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        for (int f = 0; f < 6; ++f) {
            for (const auto& [c, cf] : block_face_cells(blocks[b], block_cell_offset[b], f)) {
                const auto cc = static_cast<std::size_t>(c);
                if (face_id[cc][static_cast<std::size_t>(cf)] < 0) add_face(cc, cf);
            }
        }
    }
    if (static_cast<label>(owner.size()) > default_start) {
        Patch p;
        p.name = default_name;
        p.type = default_type;
        if (default_type != "patch") p.in_groups = {default_type};
        p.start = default_start;
        p.size = static_cast<label>(owner.size()) - default_start;
        patches.push_back(std::move(p));
    }

    PolyMesh mesh(std::move(points), std::move(offsets), std::move(labels), std::move(owner), std::move(neighbour),
                  std::move(patches));
    // ---- cell zones from named blocks, in order of first appearance ----
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        if (blocks[b].zone.empty()) continue;
        auto it = std::find_if(mesh.cell_zones().begin(), mesh.cell_zones().end(), [&](const Zone& z) { return z.name == blocks[b].zone; });
        if (it == mesh.cell_zones().end()) {
            mesh.cell_zones().push_back(Zone{blocks[b].zone, {}, {}});
            it = mesh.cell_zones().end() - 1;
        }
        const label n = blocks[b].n[0] * blocks[b].n[1] * blocks[b].n[2];
        for (label c = 0; c < n; ++c) it->items.push_back(block_cell_offset[b] + c);
    }
    return mesh;
}

}  // namespace froude
