#include "froude/ship/case_mesh_motion.hpp"

namespace froude::ship {

CaseMeshMotion::CaseMeshMotion(Case& cs, PolyMesh& mesh, FvContext& fv, const std::string& start_time, scalar t0, Log& log,
                               BodyMeshMotion::Density density)
    : mesh_(mesh), fv_(fv) {
    if (BodyMeshMotion::requested(cs)) {
        bodies_ = std::make_unique<BodyMeshMotion>(cs, mesh, start_time, t0, log, density);
        motion_ = &bodies_->mesh_motion();
    } else {
        prescribed_ = MeshMotion::from_case(cs, mesh);
        motion_ = prescribed_.get();
    }
    if (!motion_) return;
    if (fv.comm().parallel()) cs.dict("constant/dynamicMeshDict").at("dynamicFvMesh").fail("a moving mesh runs on one process only (for now)", "a serial run");
    for (const auto& line : motion_->summary()) log.line(line);
    if (bodies_)
        for (const auto& line : bodies_->summary()) log.line(line);
    move(t0);
}

void CaseMeshMotion::move(scalar t) const {
    motion_->move(mesh_, t);
    fv_.set_mesh_motion(motion_->face_motion(mesh_, t));
}

}  // namespace froude::ship
