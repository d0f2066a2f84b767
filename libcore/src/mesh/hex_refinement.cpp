#include "froude/core/mesh/hex_refinement.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "froude/core/mesh/mesh_assembly.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

namespace {

// The local hexahedron, numbered as OpenFOAM's hex cell model: corner k sits at (u, v, w) =
// kCorner[k] in the unit cube; axes 0, 1, 2 are u, v, w. Points of a split cell are addressed on
// the half lattice {0, 1, 2}^3 (1 = the middle of an axis).
constexpr std::array<std::array<int, 3>, 8> kCorner{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
// Hex faces by (axis, side): index 2 * axis + side; their corners (for matching only).
constexpr std::array<std::array<int, 4>, 6> kFace{{{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}}};

int corner_at(int u, int v, int w) {
    for (int k = 0; k < 8; ++k) {
        if (kCorner[static_cast<std::size_t>(k)] == std::array<int, 3>{u, v, w}) return k;
    }
    return -1;
}

struct Hex {
    label cell = -1;
    std::array<label, 8> corner{};  ///< mesh point of each local corner
    std::array<label, 6> face{};    ///< mesh face of each local face
    int cut = 0;                    ///< bit a set: split across axis a
    int local(label point) const {
        for (int k = 0; k < 8; ++k) {
            if (corner[static_cast<std::size_t>(k)] == point) return k;
        }
        return -1;
    }
};

/// How a face shared with a split cell is divided: its corners in its own point order, the cuts
/// along k0 -> k1 (s) and k0 -> k3 (t) that either side makes, and its new centre point.
struct FaceSplit {
    std::array<label, 4> k{};
    bool cut_s = false, cut_t = false;
    label centre = -1;
};

[[noreturn]] void fail_cell(const PolyMesh& mesh, label c, const std::string& why) {
    const Vec3 x = mesh.cell_centres()[static_cast<std::size_t>(c)];
    std::ostringstream m;
    m << "cell " << c << " (centre (" << x[0] << " " << x[1] << " " << x[2] << ")) cannot be split: " << why;
    InputErrorInfo info;
    info.message = m.str();
    info.hint = "refine hexahedral cells only, coarse levels before finer ones";
    throw InputError(std::move(info));
}

class Refiner {
public:
    Refiner(const PolyMesh& mesh, std::span<const label> cells, const CellDirections& directions_of) : mesh_(mesh) {
        hex_of_.assign(static_cast<std::size_t>(mesh.n_cells()), -1);
        std::vector<label> sorted(cells.begin(), cells.end());
        std::sort(sorted.begin(), sorted.end());
        sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
        for (const label c : sorted) {
            FROUDE_REQUIRE(c >= 0 && c < mesh.n_cells(), "cell label in range");
            hex_of_[static_cast<std::size_t>(c)] = static_cast<label>(hexes_.size());
            const std::vector<Vec3> directions = directions_of(c);
            FROUDE_REQUIRE(!directions.empty() && directions.size() <= 3, "one to three directions");
            hexes_.push_back(make_hex(c, directions));
        }
        check_coupled();
        points_.assign(mesh.points().begin(), mesh.points().end());
    }

    HexRefinement run() {
        number_cells();
        for (const Hex& h : hexes_) make_edge_points(h);
        for (const Hex& h : hexes_) {
            for (int f = 0; f < 6; ++f) add_face_split(h, f);
        }
        for (auto& [f, s] : splits_) {
            if (s.cut_s && s.cut_t) s.centre = add_point(0.25 * (P(s.k[0]) + P(s.k[1]) + P(s.k[2]) + P(s.k[3])));
        }
        for (Hex& h : hexes_) {
            if (h.cut == 7) {
                Vec3 sum{};
                for (const label p : h.corner) sum += P(p);
                cell_centre_[h.cell] = add_point(0.125 * sum);
            }
        }
        for (label f = 0; f < mesh_.n_faces(); ++f) emit_original_face(f);
        for (const Hex& h : hexes_) emit_inner_faces(h);
        return assemble();
    }

private:
    const Vec3& P(label p) const { return points_[static_cast<std::size_t>(p)]; }
    label add_point(const Vec3& x) {
        points_.push_back(x);
        return static_cast<label>(points_.size() - 1);
    }

    Hex make_hex(label c, std::span<const Vec3> directions) const {
        const auto offs = mesh_.cell_face_offsets();
        const auto cf = mesh_.cell_face_labels();
        const label n_faces = offs[static_cast<std::size_t>(c) + 1] - offs[static_cast<std::size_t>(c)];
        if (n_faces != 6) fail_cell(mesh_, c, "it has " + std::to_string(n_faces) + " faces, not a hexahedron's 6");
        std::array<label, 6> faces{};
        for (int i = 0; i < 6; ++i) faces[static_cast<std::size_t>(i)] = cf[static_cast<std::size_t>(offs[static_cast<std::size_t>(c)] + i)];
        // A corner belongs to three of the cell's faces, a point left on an edge to two.
        std::vector<std::pair<label, int>> count;
        for (const label f : faces) {
            for (const label p : mesh_.face(f)) {
                auto it = std::find_if(count.begin(), count.end(), [&](const auto& e) { return e.first == p; });
                if (it == count.end()) count.emplace_back(p, 1);
                else ++it->second;
            }
        }
        auto is_corner = [&](label p) {
            for (const auto& [q, n] : count) {
                if (q == p) return n == 3;
            }
            return false;
        };
        const auto n_corners = std::count_if(count.begin(), count.end(), [](const auto& e) { return e.second == 3; });
        if (n_corners != 8) fail_cell(mesh_, c, "it has " + std::to_string(n_corners) + " corners, not a hexahedron's 8");
        // Corner polygons of the faces, and the corners each corner shares an edge with.
        std::array<std::vector<label>, 6> corners_of;
        std::vector<std::pair<label, std::vector<label>>> adjacent;
        auto adj = [&](label p) -> std::vector<label>& {
            for (auto& [q, v] : adjacent) {
                if (q == p) return v;
            }
            adjacent.emplace_back(p, std::vector<label>{});
            return adjacent.back().second;
        };
        for (int i = 0; i < 6; ++i) {
            for (const label p : mesh_.face(faces[static_cast<std::size_t>(i)])) {
                if (is_corner(p)) corners_of[static_cast<std::size_t>(i)].push_back(p);
            }
            const auto& k = corners_of[static_cast<std::size_t>(i)];
            if (k.size() != 4) fail_cell(mesh_, c, "a face has " + std::to_string(k.size()) + " corners, not a quadrilateral's 4");
            for (std::size_t j = 0; j < 4; ++j) {
                const label a = k[j], b = k[(j + 1) % 4];
                auto& va = adj(a);
                if (std::find(va.begin(), va.end(), b) == va.end()) va.push_back(b);
                auto& vb = adj(b);
                if (std::find(vb.begin(), vb.end(), a) == vb.end()) vb.push_back(a);
            }
        }
        // Bottom (w = 0) from the first face, outward: (0 3 2 1).
        Hex h;
        h.cell = c;
        std::array<label, 4> b{};
        const auto& k0 = corners_of[0];
        const bool outward = mesh_.owner()[static_cast<std::size_t>(faces[0])] == c;
        for (std::size_t j = 0; j < 4; ++j) b[j] = outward ? k0[j] : k0[(4 - j) % 4];
        h.corner[0] = b[0];
        h.corner[3] = b[1];
        h.corner[2] = b[2];
        h.corner[1] = b[3];
        for (int j = 0; j < 4; ++j) {
            const auto& v = adj(h.corner[static_cast<std::size_t>(j)]);
            if (v.size() != 3) fail_cell(mesh_, c, "a corner has " + std::to_string(v.size()) + " edges, not 3");
            label top = -1;
            for (const label q : v) {
                if (std::find(b.begin(), b.end(), q) == b.end()) top = q;
            }
            if (top < 0) fail_cell(mesh_, c, "its faces do not form a hexahedron");
            h.corner[static_cast<std::size_t>(j) + 4] = top;
        }
        // Each local face is one of the cell's faces.
        std::array<std::vector<label>, 6> sorted_corners = corners_of;
        for (auto& v : sorted_corners) std::sort(v.begin(), v.end());
        for (int lf = 0; lf < 6; ++lf) {
            std::array<label, 4> want{};
            for (int j = 0; j < 4; ++j) want[static_cast<std::size_t>(j)] = h.corner[static_cast<std::size_t>(kFace[static_cast<std::size_t>(lf)][static_cast<std::size_t>(j)])];
            std::sort(want.begin(), want.end());
            int found = -1;
            for (int i = 0; i < 6; ++i) {
                const auto& have = sorted_corners[static_cast<std::size_t>(i)];
                if (std::equal(have.begin(), have.end(), want.begin())) found = i;
            }
            if (found < 0) fail_cell(mesh_, c, "its faces do not form a hexahedron");
            h.face[static_cast<std::size_t>(lf)] = faces[static_cast<std::size_t>(found)];
        }
        // The axis each direction splits: the one most nearly parallel to it.
        std::array<Vec3, 3> axis{};
        for (int k = 0; k < 8; ++k) {
            for (int a = 0; a < 3; ++a) {
                const scalar sign = kCorner[static_cast<std::size_t>(k)][static_cast<std::size_t>(a)] ? 0.25 : -0.25;
                axis[static_cast<std::size_t>(a)] += sign * mesh_.points()[static_cast<std::size_t>(h.corner[static_cast<std::size_t>(k)])];
            }
        }
        for (const Vec3& d : directions) {
            int best = 0;
            scalar best_cos = -1;
            for (int a = 0; a < 3; ++a) {
                const scalar cosine = std::abs(dot(d, axis[static_cast<std::size_t>(a)])) / (mag(d) * mag(axis[static_cast<std::size_t>(a)]));
                if (cosine > best_cos) {
                    best_cos = cosine;
                    best = a;
                }
            }
            if (h.cut & (1 << best)) fail_cell(mesh_, c, "two of the directions are nearest to the same axis of the cell");
            h.cut |= 1 << best;
        }
        return h;
    }

    void check_coupled() const {
        for (const Patch& p : mesh_.patches()) {
            if (!p.is_coupled()) continue;
            for (label f = p.start; f < p.start + p.size; ++f) {
                const label c = mesh_.owner()[static_cast<std::size_t>(f)];
                if (hex_of_[static_cast<std::size_t>(c)] >= 0) fail_cell(mesh_, c, "it lies on the coupled patch " + p.name);
            }
        }
    }

    void number_cells() {
        base_.resize(static_cast<std::size_t>(mesh_.n_cells()));
        label next = 0;
        for (label c = 0; c < mesh_.n_cells(); ++c) {
            base_[static_cast<std::size_t>(c)] = next;
            const label h = hex_of_[static_cast<std::size_t>(c)];
            const label n = h < 0 ? 1 : label{1} << std::popcount(static_cast<unsigned>(hexes_[static_cast<std::size_t>(h)].cut));
            for (label i = 0; i < n; ++i) cell_map_.push_back(c);
            next += n;
        }
    }

    /// The points of face `f` from corner `a` to corner `b` (not passing another corner of `h`).
    std::vector<label> chain(const Hex& h, label f, label a, label b) const {
        const auto pts = mesh_.face(f);
        const std::size_t n = pts.size();
        const std::size_t ia = static_cast<std::size_t>(std::find(pts.begin(), pts.end(), a) - pts.begin());
        for (const int step : {1, -1}) {
            std::vector<label> out{a};
            std::size_t i = ia;
            while (true) {
                i = (i + n + static_cast<std::size_t>(step)) % n;
                out.push_back(pts[i]);
                if (pts[i] == b) return out;
                if (h.local(pts[i]) >= 0) break;
            }
        }
        FROUDE_REQUIRE(false, "the corners of a hexahedron's edge lie on one of its faces");
        return {};
    }

    /// Midpoints of the edges across which `h` is split: a point already there is kept, else a
    /// new one is put into the mesh edge it falls on.
    void make_edge_points(const Hex& h) {
        for (int a = 0; a < 3; ++a) {
            if (!(h.cut & (1 << a))) continue;
            for (int k = 0; k < 8; ++k) {
                const auto& x = kCorner[static_cast<std::size_t>(k)];
                if (x[static_cast<std::size_t>(a)] != 0) continue;
                std::array<int, 3> y = x;
                y[static_cast<std::size_t>(a)] = 1;
                const label pa = h.corner[static_cast<std::size_t>(k)], pb = h.corner[static_cast<std::size_t>(corner_at(y[0], y[1], y[2]))];
                const std::uint64_t key = edge_key(pa, pb);
                if (edge_mid_.count(key)) continue;
                // A face of h holding the edge: the local face across the third axis at this side.
                const int other = 3 - a - ((a + 1) % 3);  // any axis but a
                const int lf = 2 * other + x[static_cast<std::size_t>(other)];
                const std::vector<label> ch = chain(h, h.face[static_cast<std::size_t>(lf)], pa, pb);
                const Vec3 A = P(pa), B = P(pb), M = 0.5 * (A + B);
                const scalar L2 = dot(B - A, B - A);
                label mid = -1;
                for (std::size_t i = 1; i + 1 < ch.size() && mid < 0; ++i) {
                    if (dot(P(ch[i]) - M, P(ch[i]) - M) < 1e-8 * L2) mid = ch[i];
                }
                if (mid < 0) {
                    mid = add_point(M);
                    for (std::size_t i = 0; i + 1 < ch.size(); ++i) {
                        const scalar t0 = dot(P(ch[i]) - A, B - A) / L2, t1 = dot(P(ch[i + 1]) - A, B - A) / L2;
                        if (t0 < 0.5 && t1 > 0.5) {
                            inserted_[edge_key(ch[i], ch[i + 1])].push_back(mid);
                            break;
                        }
                    }
                }
                edge_mid_[key] = mid;
            }
        }
    }

    label edge_mid(label a, label b) const {
        const auto it = edge_mid_.find(edge_key(a, b));
        FROUDE_REQUIRE(it != edge_mid_.end(), "the midpoint of a split edge exists");
        return it->second;
    }

    /// The face's corners in its own order, and the cuts `h` makes across it.
    void add_face_split(const Hex& h, int lf) {
        const label f = h.face[static_cast<std::size_t>(lf)];
        FaceSplit& s = splits_[f];
        std::size_t n = 0;
        for (const label p : mesh_.face(f)) {
            if (h.local(p) >= 0 && n < 4) s.k[n++] = p;
        }
        const auto& c0 = kCorner[static_cast<std::size_t>(h.local(s.k[0]))];
        const auto& c1 = kCorner[static_cast<std::size_t>(h.local(s.k[1]))];
        const auto& c3 = kCorner[static_cast<std::size_t>(h.local(s.k[3]))];
        for (int a = 0; a < 3; ++a) {
            if (!(h.cut & (1 << a))) continue;
            if (c0[static_cast<std::size_t>(a)] != c1[static_cast<std::size_t>(a)]) s.cut_s = true;
            if (c0[static_cast<std::size_t>(a)] != c3[static_cast<std::size_t>(a)]) s.cut_t = true;
        }
    }

    /// Face `f`'s points with the points put into its edges.
    std::vector<label> ring(label f) const {
        const auto pts = mesh_.face(f);
        std::vector<label> out;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const label p = pts[i], q = pts[(i + 1) % pts.size()];
            out.push_back(p);
            const auto it = inserted_.find(edge_key(p, q));
            if (it == inserted_.end()) continue;
            std::vector<label> extra = it->second;
            std::sort(extra.begin(), extra.end(), [&](label x, label y) { return dot(P(x) - P(p), P(x) - P(p)) < dot(P(y) - P(p), P(y) - P(p)); });
            out.insert(out.end(), extra.begin(), extra.end());
        }
        return out;
    }

    /// The point of face split `s` at (i, j) on its half lattice (s along k0 -> k1, t along k0 -> k3).
    label face_point(const FaceSplit& s, int i, int j) const {
        if ((i == 0 || i == 2) && (j == 0 || j == 2)) {
            static constexpr int idx[3][3] = {{0, -1, 3}, {-1, -1, -1}, {1, -1, 2}};
            return s.k[static_cast<std::size_t>(idx[i][j])];
        }
        if (i == 1 && j == 1) return s.centre;
        if (j == 0) return edge_mid(s.k[0], s.k[1]);
        if (j == 2) return edge_mid(s.k[3], s.k[2]);
        if (i == 0) return edge_mid(s.k[0], s.k[3]);
        return edge_mid(s.k[1], s.k[2]);
    }

    /// The new cell of split cell `h` holding the part of its face split `s` around face-lattice
    /// position (sc, tc) (in half units, strictly inside (0, 2)).
    label sub_cell(const Hex& h, const FaceSplit& s, scalar sc, scalar tc) const {
        const auto& c0 = kCorner[static_cast<std::size_t>(h.local(s.k[0]))];
        const auto& c1 = kCorner[static_cast<std::size_t>(h.local(s.k[1]))];
        const auto& c3 = kCorner[static_cast<std::size_t>(h.local(s.k[3]))];
        std::array<int, 3> idx{};
        for (int a = 0; a < 3; ++a) {
            const std::size_t A = static_cast<std::size_t>(a);
            if (!(h.cut & (1 << a))) continue;
            if (c0[A] != c1[A]) idx[A] = (sc < 1) == (c0[A] == 0) ? 0 : 1;
            else if (c0[A] != c3[A]) idx[A] = (tc < 1) == (c0[A] == 0) ? 0 : 1;
            else idx[A] = c0[A];
        }
        return sub_cell(h, idx);
    }
    label sub_cell(const Hex& h, const std::array<int, 3>& idx) const {
        const int nu = (h.cut & 1) ? 2 : 1, nv = (h.cut & 2) ? 2 : 1;
        return base_[static_cast<std::size_t>(h.cell)] + idx[0] + nu * (idx[1] + nv * idx[2]);
    }

    void emit(const std::vector<label>& pts, label owner, label neighbour, label patch, label origin) {
        faces_.add_face(pts, owner, neighbour, patch, origin);
    }

    void emit_original_face(label f) {
        const label o = mesh_.owner()[static_cast<std::size_t>(f)];
        const bool internal = f < mesh_.n_internal_faces();
        const label n = internal ? mesh_.neighbour()[static_cast<std::size_t>(f)] : -1;
        const label patch = internal ? -1 : boundary_patch(mesh_, f);
        const label ho = hex_of_[static_cast<std::size_t>(o)], hn = n >= 0 ? hex_of_[static_cast<std::size_t>(n)] : -1;
        if (ho < 0 && hn < 0) {
            emit(ring(f), base_[static_cast<std::size_t>(o)], n >= 0 ? base_[static_cast<std::size_t>(n)] : -1, patch, f);
            return;
        }
        const FaceSplit& s = splits_.at(f);
        const std::vector<label> rg = ring(f);
        auto pos = [&](label p) { return static_cast<std::size_t>(std::find(rg.begin(), rg.end(), p) - rg.begin()); };
        const std::vector<std::pair<int, int>> si = s.cut_s ? std::vector<std::pair<int, int>>{{0, 1}, {1, 2}} : std::vector<std::pair<int, int>>{{0, 2}};
        const std::vector<std::pair<int, int>> ti = s.cut_t ? std::vector<std::pair<int, int>>{{0, 1}, {1, 2}} : std::vector<std::pair<int, int>>{{0, 2}};
        for (const auto& [t0, t1] : ti) {
            for (const auto& [s0, s1] : si) {
                const std::array<std::array<int, 2>, 4> corner{{{s0, t0}, {s1, t0}, {s1, t1}, {s0, t1}}};
                std::vector<label> poly;
                for (int q = 0; q < 4; ++q) {
                    const auto& A = corner[static_cast<std::size_t>(q)];
                    const auto& B = corner[static_cast<std::size_t>((q + 1) % 4)];
                    const label pa = face_point(s, A[0], A[1]);
                    poly.push_back(pa);
                    const bool on_boundary = (A[1] == B[1] && (A[1] == 0 || A[1] == 2)) || (A[0] == B[0] && (A[0] == 0 || A[0] == 2));
                    if (!on_boundary) continue;
                    const label pb = face_point(s, B[0], B[1]);
                    for (std::size_t i = (pos(pa) + 1) % rg.size(); rg[i] != pb; i = (i + 1) % rg.size()) poly.push_back(rg[i]);
                }
                const scalar sc = 0.5 * (s0 + s1), tc = 0.5 * (t0 + t1);
                const label own = ho >= 0 ? sub_cell(hexes_[static_cast<std::size_t>(ho)], s, sc, tc) : base_[static_cast<std::size_t>(o)];
                const label nei = n < 0 ? -1 : hn >= 0 ? sub_cell(hexes_[static_cast<std::size_t>(hn)], s, sc, tc) : base_[static_cast<std::size_t>(n)];
                emit(poly, own, nei, patch, f);
            }
        }
    }

    /// The point of split cell `h` at (x[0], x[1], x[2]) on its half lattice.
    label lattice_point(const Hex& h, const std::array<int, 3>& x) const {
        const int ones = static_cast<int>(std::count(x.begin(), x.end(), 1));
        if (ones == 3) return cell_centre_.at(h.cell);
        if (ones == 0) return h.corner[static_cast<std::size_t>(corner_at(x[0] / 2, x[1] / 2, x[2] / 2))];
        if (ones == 1) {
            std::array<int, 3> lo = x, hi = x;
            for (std::size_t a = 0; a < 3; ++a) {
                if (x[a] == 1) {
                    lo[a] = 0;
                    hi[a] = 2;
                }
            }
            return edge_mid(h.corner[static_cast<std::size_t>(corner_at(lo[0] / 2, lo[1] / 2, lo[2] / 2))],
                            h.corner[static_cast<std::size_t>(corner_at(hi[0] / 2, hi[1] / 2, hi[2] / 2))]);
        }
        for (int a = 0; a < 3; ++a) {
            if (x[static_cast<std::size_t>(a)] != 1) return face_centre(h, 2 * a + x[static_cast<std::size_t>(a)] / 2);
        }
        return -1;
    }
    label face_centre(const Hex& h, int lf) const {
        const auto it = splits_.find(h.face[static_cast<std::size_t>(lf)]);
        return it == splits_.end() ? -1 : it->second.centre;
    }

    /// The faces inside split cell `h`, on its mid-planes.
    void emit_inner_faces(const Hex& h) {
        for (int a = 0; a < 3; ++a) {
            if (!(h.cut & (1 << a))) continue;
            const int b = (a + 1) % 3, c = (a + 2) % 3;
            const auto ranges = [&](int axis) {
                return (h.cut & (1 << axis)) ? std::vector<std::pair<int, int>>{{0, 1}, {1, 2}} : std::vector<std::pair<int, int>>{{0, 2}};
            };
            for (const auto& [c0, c1] : ranges(c)) {
                for (const auto& [b0, b1] : ranges(b)) {
                    const std::array<std::array<int, 2>, 4> corner{{{b0, c0}, {b1, c0}, {b1, c1}, {b0, c1}}};
                    auto at = [&](int bb, int cc) {
                        std::array<int, 3> x{};
                        x[static_cast<std::size_t>(a)] = 1;
                        x[static_cast<std::size_t>(b)] = bb;
                        x[static_cast<std::size_t>(c)] = cc;
                        return x;
                    };
                    std::vector<label> poly;
                    for (int q = 0; q < 4; ++q) {
                        const auto& A = corner[static_cast<std::size_t>(q)];
                        const auto& B = corner[static_cast<std::size_t>((q + 1) % 4)];
                        poly.push_back(lattice_point(h, at(A[0], A[1])));
                        // Along a face of the cell, over its whole width: the face's centre lies on
                        // it if the face is split both ways (by the neighbour's cuts too).
                        const bool along_b = A[1] == B[1] && (A[1] == 0 || A[1] == 2) && std::abs(A[0] - B[0]) == 2;
                        const bool along_c = A[0] == B[0] && (A[0] == 0 || A[0] == 2) && std::abs(A[1] - B[1]) == 2;
                        if (along_b || along_c) {
                            const int fixed_axis = along_b ? c : b;
                            const int side = (along_b ? A[1] : A[0]) / 2;
                            const label centre = face_centre(h, 2 * fixed_axis + side);
                            if (centre >= 0) poly.push_back(centre);
                        }
                    }
                    std::array<int, 3> lo{}, hi{};
                    lo[static_cast<std::size_t>(a)] = 0;
                    hi[static_cast<std::size_t>(a)] = 1;
                    lo[static_cast<std::size_t>(b)] = hi[static_cast<std::size_t>(b)] = (h.cut & (1 << b)) && b0 >= 1 ? 1 : 0;
                    lo[static_cast<std::size_t>(c)] = hi[static_cast<std::size_t>(c)] = (h.cut & (1 << c)) && c0 >= 1 ? 1 : 0;
                    emit(poly, sub_cell(h, lo), sub_cell(h, hi), -1, -1);
                }
            }
        }
    }

    HexRefinement assemble() {
        HexRefinement r;
        MeshAssembly::Result m = faces_.assemble(mesh_, std::move(points_), cell_map_);
        r.mesh = std::move(m.mesh);
        r.face_map = std::move(m.face_map);
        r.cell_map = std::move(cell_map_);
        for (std::size_t c = 0; c < r.cell_map.size(); ++c) {
            if (hex_of_[static_cast<std::size_t>(r.cell_map[c])] >= 0) r.refined_cells.push_back(static_cast<label>(c));
        }
        return r;
    }

    const PolyMesh& mesh_;
    std::vector<Hex> hexes_;
    std::vector<label> hex_of_, base_, cell_map_;
    std::vector<Vec3> points_;
    std::unordered_map<std::uint64_t, label> edge_mid_;
    std::unordered_map<std::uint64_t, std::vector<label>> inserted_;
    std::unordered_map<label, FaceSplit> splits_;
    std::unordered_map<label, label> cell_centre_;
    MeshAssembly faces_;
};

}  // namespace

HexRefinement refine_hex_cells(const PolyMesh& mesh, std::span<const label> cells, std::span<const Vec3> directions) {
    const std::vector<Vec3> same(directions.begin(), directions.end());
    return Refiner(mesh, cells, [&](label) { return same; }).run();
}

HexRefinement refine_hex_cells(const PolyMesh& mesh, std::span<const label> cells, const CellDirections& directions) {
    return Refiner(mesh, cells, directions).run();
}

std::vector<Vec3> patch_normals_of_cells(const PolyMesh& mesh, label patch) {
    // A wave from the patch's faces through the cells' faces: each cell takes the unit normal of
    // the patch face whose wave reached it first (breadth-first, in face order within a front).
    const auto n_cells = static_cast<std::size_t>(mesh.n_cells());
    std::vector<Vec3> normal(n_cells, Vec3{0, 0, 0});
    std::vector<char> set(n_cells, 0);
    std::vector<label> front, next;
    const Patch& p = mesh.patches()[static_cast<std::size_t>(patch)];
    for (label f = p.start; f < p.start + p.size; ++f) {
        const auto c = static_cast<std::size_t>(mesh.owner()[static_cast<std::size_t>(f)]);
        if (set[c]) continue;
        const Vec3 s = mesh.face_areas()[static_cast<std::size_t>(f)];
        normal[c] = s / mag(s);
        set[c] = 1;
        front.push_back(static_cast<label>(c));
    }
    const auto offsets = mesh.cell_face_offsets();
    const auto faces = mesh.cell_face_labels();
    while (!front.empty()) {
        next.clear();
        for (const label c : front) {
            for (label k = offsets[static_cast<std::size_t>(c)]; k < offsets[static_cast<std::size_t>(c) + 1]; ++k) {
                const label f = faces[static_cast<std::size_t>(k)];
                if (f >= mesh.n_internal_faces()) continue;
                const label o = mesh.owner()[static_cast<std::size_t>(f)];
                const auto other = static_cast<std::size_t>(o == c ? mesh.neighbour()[static_cast<std::size_t>(f)] : o);
                if (set[other]) continue;
                set[other] = 1;
                normal[other] = normal[static_cast<std::size_t>(c)];
                next.push_back(static_cast<label>(other));
            }
        }
        front.swap(next);
    }
    return normal;
}

}  // namespace froude
