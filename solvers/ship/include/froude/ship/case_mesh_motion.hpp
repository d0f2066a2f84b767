#pragma once
// The mesh motion a case asks for in constant/dynamicMeshDict, as the solver mains (`flow`, `vof`) run it:
// zones following rigid bodies (rigidBodyMotion: BodyMeshMotion) or prescribed solid-body motion of zones
// (libcore's MeshMotion), or none. Built at the start time: the summary is logged and the mesh is moved to
// the start time's pose (its points come from constant/polyMesh). One process only, for now.
#include <memory>
#include <string>

#include "froude/core/io/case.hpp"
#include "froude/core/motion/mesh_motion.hpp"
#include "froude/core/output/log.hpp"
#include "froude/core/parallel/communicator.hpp"
#include "froude/core/schemes/fv_context.hpp"
#include "froude/ship/body_mesh_motion.hpp"

namespace froude::ship {

class CaseMeshMotion {
public:
    /// `density`: how the solver's stresses become body forces (BodyMeshMotion::Density).
    CaseMeshMotion(Case& cs, PolyMesh& mesh, FvContext& fv, const std::string& start_time, scalar t0, Log& log,
                   BodyMeshMotion::Density density);

    /// Whether the mesh moves at all.
    bool moving() const { return motion_ != nullptr; }
    /// The bodies (rigidBodyMotion), or null.
    BodyMeshMotion* bodies() { return bodies_.get(); }
    /// The mesh to its pose at time t, and the discretisation's mesh fluxes with it.
    void move(scalar t) const;

private:
    PolyMesh& mesh_;
    FvContext& fv_;
    std::unique_ptr<BodyMeshMotion> bodies_;
    std::unique_ptr<MeshMotion> prescribed_;
    const MeshMotion* motion_ = nullptr;
};

}  // namespace froude::ship
