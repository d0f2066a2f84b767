#pragma once
// The two halves of a cyclic (periodic) patch pair: OpenFOAM's `type cyclic; neighbourPatch other;`
// in constant/polyMesh/boundary. Each face of one half is the image of a face of the other under a
// translation (`transform translational; separationVector (...)`, or found from the patches'
// centroids when no transform is given, as OpenFOAM's coincidentFullMatch does for parallel
// halves). Faces are matched by their centres, so the halves need not list them in the same order
// (OpenFOAM needs that; Froude's blockMesh writes them so). Rotational cyclics are not supported yet.
#include <span>
#include <string>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"

namespace froude {

struct CyclicPairing {
    label patch = -1;                ///< this half (index into mesh.patches())
    label partner = -1;              ///< the other half
    std::vector<label> partner_face; ///< per face of this half: the matching face's index in the partner
    Vec3 separation;                 ///< x on the partner = x here + separation
};

/// The pairing of cyclic patch `patch`. InputError naming the patch when its neighbourPatch is
/// missing or not a cyclic pointing back, the halves differ in size or area, the transform is not
/// translational, or a face has no image within matchTolerance (default 1e-4) of its size.
CyclicPairing cyclic_pairing(const PolyMesh& mesh, label patch);

/// The values of the partner's cells across each face of the pairing's patch.
template <class T>
std::vector<T> cyclic_across(const PolyMesh& mesh, const CyclicPairing& pairing, std::span<const T> cells) {
    const Patch& partner = mesh.patches()[static_cast<std::size_t>(pairing.partner)];
    std::vector<T> out(pairing.partner_face.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const auto f = static_cast<std::size_t>(partner.start + pairing.partner_face[i]);
        out[i] = cells[static_cast<std::size_t>(mesh.owner()[f])];
    }
    return out;
}

/// The centres of the partner's cells across each face, moved onto this half's side.
std::vector<Vec3> cyclic_neighbour_centres(const PolyMesh& mesh, const CyclicPairing& pairing);

/// The mesh with the faces of each cyclic pair's second half reordered so that face i of one half
/// matches face i of the other, as OpenFOAM requires (blockMesh writes its cyclics so).
PolyMesh with_cyclic_faces_in_order(PolyMesh mesh);

/// The value of a boundary-file entry of the patch (e.g. neighbourPatch), empty when absent.
std::string patch_extra(const Patch& p, const std::string& key);

}  // namespace froude
