#include "froude/core/mesh/cyclic_pairing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "froude/core/io/parser.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

std::string patch_extra(const Patch& p, const std::string& key) {
    for (const auto& [k, v] : p.extra)
        if (k == key) return v;
    return {};
}

namespace {

[[noreturn]] void fail(const Patch& p, const std::string& message, const std::string& hint) {
    throw_file_error("constant/polyMesh/boundary", "cyclic patch '" + p.name + "': " + message, hint);
}

struct HalfGeometry {
    Vec3 centroid;  ///< area-weighted face centre
    Vec3 area;      ///< sum of the area vectors
    scalar mag_area = 0;
};

HalfGeometry half_geometry(const PolyMesh& mesh, const Patch& p) {
    HalfGeometry g;
    for (label f = p.start; f < p.start + p.size; ++f) {
        const auto fi = static_cast<std::size_t>(f);
        g.centroid += mesh.face_mag_areas()[fi] * mesh.face_centres()[fi];
        g.area += mesh.face_areas()[fi];
        g.mag_area += mesh.face_mag_areas()[fi];
    }
    if (g.mag_area > 0) g.centroid /= g.mag_area;
    return g;
}

scalar read_scalar_extra(const Patch& p, const std::string& key, scalar fallback) {
    const std::string text = patch_extra(p, key);
    if (text.empty()) return fallback;
    return parse_dictionary("v " + text + ";", "constant/polyMesh/boundary").get<scalar>("v");
}

}  // namespace

CyclicPairing cyclic_pairing(const PolyMesh& mesh, label patch) {
    const Patch& me = mesh.patches()[static_cast<std::size_t>(patch)];
    const std::string other_name = patch_extra(me, "neighbourPatch");
    if (other_name.empty()) fail(me, "no neighbourPatch", "neighbourPatch <the other half>; in the patch's boundary entry");
    const label other = mesh.find_patch(other_name);
    if (other < 0) fail(me, "neighbourPatch '" + other_name + "' is not a patch of the mesh", "the name of the other half");
    const Patch& them = mesh.patches()[static_cast<std::size_t>(other)];
    if (them.type != "cyclic" || patch_extra(them, "neighbourPatch") != me.name) {
        fail(me, "its neighbourPatch '" + other_name + "' is not a cyclic patch naming '" + me.name + "' back",
             "both halves of type cyclic, each naming the other as neighbourPatch");
    }
    if (them.size != me.size) {
        fail(me, std::to_string(me.size) + " faces, but its neighbourPatch '" + other_name + "' has " + std::to_string(them.size),
             "two halves with matching faces");
    }
    const std::string transform = patch_extra(me, "transform");
    if (transform == "rotational") {
        fail(me, "rotational cyclics are not supported yet", "a translational pair (transform translational, or none)");
    }
    const scalar tolerance = read_scalar_extra(me, "matchTolerance", 1e-4);
    const HalfGeometry a = half_geometry(mesh, me), b = half_geometry(mesh, them);
    if (mag(a.area + b.area) > 1e-6 * std::max(a.mag_area, b.mag_area) + 1e-300 ||
        std::abs(a.mag_area - b.mag_area) > 1e-6 * a.mag_area) {
        fail(me, "its halves are not parallel and equal in area (total areas " + std::to_string(a.mag_area) + " and " +
                     std::to_string(b.mag_area) + "): not a translational pair",
             "two halves that are translated copies of each other");
    }

    CyclicPairing pairing;
    pairing.patch = patch;
    pairing.partner = other;
    pairing.separation = b.centroid - a.centroid;
    if (const std::string text = patch_extra(me, "separationVector"); !text.empty() && transform == "translational") {
        // OpenFOAM's sign convention differs between versions: either sign that maps one half onto the other.
        const Vec3 s = parse_dictionary("v " + text + ";", "constant/polyMesh/boundary").get<Vec3>("v");
        const scalar size = std::sqrt(a.mag_area / std::max<label>(1, me.size));
        if (mag(s - pairing.separation) > tolerance * size && mag(s + pairing.separation) > tolerance * size) {
            fail(me, "separationVector " + text + " does not map it onto '" + other_name + "'", "the translation between the two halves");
        }
    }

    // Face centres of the partner, in buckets of the typical face size; each face looks up its image.
    const auto Cf = mesh.face_centres();
    const auto mag_sf = mesh.face_mag_areas();
    const auto n = static_cast<std::size_t>(me.size);
    pairing.partner_face.assign(n, -1);
    auto matches = [&](std::size_t i, std::size_t j) {
        const auto fa = static_cast<std::size_t>(me.start) + i, fb = static_cast<std::size_t>(them.start) + j;
        const scalar tol = tolerance * std::sqrt(mag_sf[fa]);
        return mag(Cf[fa] + pairing.separation - Cf[fb]) <= tol && std::abs(mag_sf[fa] - mag_sf[fb]) <= tolerance * mag_sf[fa];
    };
    bool in_order = true;
    for (std::size_t i = 0; i < n && in_order; ++i) in_order = matches(i, i);
    if (in_order) {
        for (std::size_t i = 0; i < n; ++i) pairing.partner_face[i] = static_cast<label>(i);
        return pairing;
    }
    const scalar h = std::max(std::sqrt(a.mag_area / static_cast<scalar>(std::max<std::size_t>(1, n))), 1e-300);
    using Key = std::array<long, 3>;
    auto key_of = [h](const Vec3& x) { return Key{std::lround(x.x() / h), std::lround(x.y() / h), std::lround(x.z() / h)}; };
    std::map<Key, std::vector<std::size_t>> buckets;
    for (std::size_t j = 0; j < n; ++j) buckets[key_of(Cf[static_cast<std::size_t>(them.start) + j])].push_back(j);
    std::vector<char> taken(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const Key k = key_of(Cf[static_cast<std::size_t>(me.start) + i] + pairing.separation);
        for (long dx = -1; dx <= 1 && pairing.partner_face[i] < 0; ++dx)
            for (long dy = -1; dy <= 1 && pairing.partner_face[i] < 0; ++dy)
                for (long dz = -1; dz <= 1 && pairing.partner_face[i] < 0; ++dz) {
                    const auto it = buckets.find(Key{k[0] + dx, k[1] + dy, k[2] + dz});
                    if (it == buckets.end()) continue;
                    for (const std::size_t j : it->second) {
                        if (taken[j] || !matches(i, j)) continue;
                        pairing.partner_face[i] = static_cast<label>(j);
                        taken[j] = 1;
                        break;
                    }
                }
        if (pairing.partner_face[i] < 0) {
            const Vec3& c = Cf[static_cast<std::size_t>(me.start) + i];
            fail(me, "face " + std::to_string(i) + " (centre " + std::to_string(c.x()) + " " + std::to_string(c.y()) + " " +
                         std::to_string(c.z()) + ") has no matching face in '" + other_name + "' within matchTolerance " +
                         std::to_string(tolerance),
                 "two halves whose faces are translated copies of each other (or a larger matchTolerance)");
        }
    }
    return pairing;
}

std::vector<Vec3> cyclic_neighbour_centres(const PolyMesh& mesh, const CyclicPairing& pairing) {
    std::vector<Vec3> c = cyclic_across(mesh, pairing, mesh.cell_centres());
    for (Vec3& x : c) x -= pairing.separation;
    return c;
}

PolyMesh with_cyclic_faces_in_order(PolyMesh mesh) {
    // New face f is old face from[f]; only the second halves' faces move.
    std::vector<label> from(static_cast<std::size_t>(mesh.n_faces()));
    for (std::size_t f = 0; f < from.size(); ++f) from[f] = static_cast<label>(f);
    bool moved = false;
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        if (mesh.patches()[p].type != "cyclic") continue;
        const CyclicPairing pairing = cyclic_pairing(mesh, static_cast<label>(p));
        if (pairing.partner < static_cast<label>(p)) continue;
        const label start = mesh.patches()[static_cast<std::size_t>(pairing.partner)].start;
        for (std::size_t i = 0; i < pairing.partner_face.size(); ++i) {
            from[static_cast<std::size_t>(start) + i] = start + pairing.partner_face[i];
            moved = moved || pairing.partner_face[i] != static_cast<label>(i);
        }
    }
    if (!moved) return mesh;
    std::vector<label> offsets{0}, labels, owner;
    for (const label f : from) {
        const auto pts = mesh.face(f);
        labels.insert(labels.end(), pts.begin(), pts.end());
        offsets.push_back(static_cast<label>(labels.size()));
        owner.push_back(mesh.owner()[static_cast<std::size_t>(f)]);
    }
    const auto nei = mesh.neighbour();
    const auto pts = mesh.points();
    PolyMesh out(std::vector<Vec3>(pts.begin(), pts.end()), std::move(offsets), std::move(labels), std::move(owner),
                 std::vector<label>(nei.begin(), nei.end()), mesh.patches());
    out.cell_zones() = mesh.cell_zones();
    out.point_zones() = mesh.point_zones();
    std::vector<label> to(from.size());
    for (std::size_t f = 0; f < from.size(); ++f) to[static_cast<std::size_t>(from[f])] = static_cast<label>(f);
    out.face_zones() = mesh.face_zones();
    for (Zone& z : out.face_zones())
        for (label& f : z.items) f = to[static_cast<std::size_t>(f)];
    return out;
}

}  // namespace froude
