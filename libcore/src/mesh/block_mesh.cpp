#include "froude/core/mesh/block_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>

#include "block_mesh_spec.hpp"
#include "froude/core/mesh/cyclic_pairing.hpp"

namespace froude {

namespace {

using detail::hex_faces;
using detail::Quad;

Quad sorted(Quad q) {
    std::sort(q.begin(), q.end());
    return q;
}

std::vector<std::pair<label, int>> block_face_cells(const detail::BlockSpec& b, label cell_offset, int f) {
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

/// Points of all blocks merged where blocks meet: new labels in order of first appearance, block
/// by block (as blockMesh numbers them); `merge[b][local]` is the label of block b's point.
struct MergedPoints {
    std::vector<Vec3> points;
    std::vector<std::vector<label>> merge;
};

MergedPoints merge_points(const detail::BlockMeshSpec& spec) {
    const auto& blocks = spec.blocks;
    std::vector<std::vector<Vec3>> bpts(blocks.size());
    scalar min_spacing = 1e300;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        bpts[b] = detail::block_points(blocks[b], spec.vertices, spec.edges);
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
    // Only the faces blocks share (the same four vertex labels, as blockMesh's topology) merge their
    // points: blocks that merely touch or overlap in space (an overset mesh's component grids, in
    // one blockMeshDict) stay apart, as OpenFOAM's blockMesh keeps them.
    std::map<std::array<label, 4>, int> face_count;
    auto face_key = [&](std::size_t b, int f) {
        std::array<label, 4> k{};
        for (std::size_t i = 0; i < 4; ++i) k[i] = blocks[b].verts[static_cast<std::size_t>(detail::hex_faces[static_cast<std::size_t>(f)][i])];
        std::sort(k.begin(), k.end());
        return k;
    };
    for (std::size_t b = 0; b < blocks.size(); ++b)
        for (int f = 0; f < 6; ++f) ++face_count[face_key(b, f)];
    std::vector<std::array<bool, 6>> shared(blocks.size());
    for (std::size_t b = 0; b < blocks.size(); ++b)
        for (int f = 0; f < 6; ++f) shared[b][static_cast<std::size_t>(f)] = face_count[face_key(b, f)] > 1;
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
    MergedPoints out;
    std::vector<Vec3>& points = out.points;
    std::vector<std::vector<label>>& merge = out.merge;
    merge.resize(blocks.size());
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        const label ni = blocks[b].n[0], nj = blocks[b].n[1], nk = blocks[b].n[2];
        merge[b].resize(bpts[b].size());
        for (label k = 0; k <= nk; ++k) {
            for (label j = 0; j <= nj; ++j) {
                for (label i = 0; i <= ni; ++i) {
                    const auto local = static_cast<std::size_t>(i + (ni + 1) * (j + (nj + 1) * k));
                    const Vec3& x = bpts[b][local];
                    const auto& sh = shared[b];
                    const bool on_boundary = (i == 0 && sh[0]) || (i == ni && sh[1]) || (j == 0 && sh[2]) || (j == nj && sh[3]) ||
                                             (k == 0 && sh[4]) || (k == nk && sh[5]);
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
    for (auto& p : points) p *= spec.scale;

    return out;
}

/// Hex cells block by block (i fastest, then j, k), with each block's first cell.
struct HexCells {
    std::vector<std::array<label, 8>> cells;
    std::vector<label> block_offset;
};

HexCells hex_cells(const detail::BlockMeshSpec& spec, const std::vector<std::vector<label>>& merge) {
    const auto& blocks = spec.blocks;
    HexCells out;
    auto& cells = out.cells;
    auto& block_cell_offset = out.block_offset;
    block_cell_offset.resize(blocks.size());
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
    return out;
}

}  // namespace

PolyMesh block_mesh(const Dict& dict) {
    const detail::BlockMeshSpec spec = detail::read_block_mesh_spec(dict);
    const auto& blocks = spec.blocks;
    MergedPoints merged = merge_points(spec);
    std::vector<Vec3> points = std::move(merged.points);
    const auto& merge = merged.merge;
    const HexCells hexes = hex_cells(spec, merge);
    const auto& cells = hexes.cells;
    const auto& block_cell_offset = hexes.block_offset;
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
    for (const detail::PatchSpec& ps : spec.patches) {
        Patch p;
        p.name = ps.name;
        p.type = ps.type;
        p.start = static_cast<label>(owner.size());
        p.in_groups = ps.groups;
        p.extra = ps.extra;
        if (ps.type == "cyclic") {
            // OpenFOAM's blockMesh writes a cyclic's defaults ahead of the entries given.
            for (const auto& entry : {std::pair<std::string, std::string>{"transform", "unknown"}, {"matchTolerance", "0.0001"}}) {
                // (no structured binding: clang 14 cannot capture one)
                if (std::none_of(p.extra.begin(), p.extra.end(), [&](const auto& e) { return e.first == entry.first; })) {
                    p.extra.insert(p.extra.begin(), entry);
                }
            }
        }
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
        p.name = spec.default_name;
        p.type = spec.default_type;
        if (spec.default_type != "patch") p.in_groups = {spec.default_type};
        p.start = default_start;
        p.size = static_cast<label>(owner.size()) - default_start;
        patches.push_back(std::move(p));
    }

    PolyMesh mesh = with_cyclic_faces_in_order(PolyMesh(std::move(points), std::move(offsets), std::move(labels), std::move(owner),
                                                        std::move(neighbour), std::move(patches)));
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