#pragma once
// The motion of a mesh's points that constant/dynamicMeshDict prescribes (OpenFOAM's dynamicFvMesh
// with a solid-body motion solver):
//   dynamicFvMesh  staticFvMesh | dynamicMotionSolverFvMesh | dynamicOversetFvMesh;
//   solver         multiSolidBodyMotionSolver;
//                  multiSolidBodyMotionSolverCoeffs { <cellZone> { solidBodyMotionFunction ...; } ... }
//              or  solidBody;  solidBodyCoeffs { cellZone <name>; solidBodyMotionFunction ...; }
//                  (no cellZone: the whole mesh moves)
//              or  displacementLaplacian, accepted as static (OpenFOAM's overset cylinder tutorial
//                  names it with zero pointDisplacement; Froude does not deform meshes).
// Each moving zone's points take x = R(t) x0 + c(t) from their positions in constant/polyMesh, so
// a restarted run finds them exactly where they were. A zone must share no point with the cells
// around it (a component grid of an overset mesh, or a whole mesh): rigid zones do not deform.
// The mesh flux of a face is the flux of the rigid velocity through it, summed over the triangles
// the geometry is computed on, v(x_t) . S_t: exact for the linear velocity field, so each cell's
// mesh fluxes sum to zero to round-off, as its constant volume asks (the geometric conservation law).
#include <memory>
#include <string>
#include <vector>

#include "froude/core/mesh/poly_mesh.hpp"
#include "froude/core/motion/mesh_face_motion.hpp"
#include "froude/core/motion/solid_body_motion.hpp"

namespace froude {

class Case;

class MeshMotion {
public:
    struct MovingZone {
        std::string name;                 ///< the cellZone ("" for the whole mesh)
        std::string description;          ///< what the log calls it, when not "cellZone <name>" (a body's piece)
        std::string function;             ///< the solidBodyMotionFunction's name
        std::vector<label> cells, points, faces;
        std::unique_ptr<SolidBodyMotion> motion;
    };

    /// The motion constant/dynamicMeshDict asks for; null when the mesh is static (no file,
    /// staticFvMesh, or a static overset mesh).
    static std::unique_ptr<MeshMotion> from_case(Case& cs, const PolyMesh& mesh);
    /// The same from the dictionary's contents.
    static std::unique_ptr<MeshMotion> from_dict(const Dict& dynamic_mesh_dict, const PolyMesh& mesh);
    MeshMotion(const PolyMesh& mesh, std::vector<MovingZone> zones);
    /// A zone of `cells` in the motion `motion` (named `function` in the log), with its faces and points.
    static MovingZone rigid_zone(const PolyMesh& mesh, std::string name, std::vector<label> cells, std::string function,
                                 std::unique_ptr<SolidBodyMotion> motion);
    /// The first point of the zone that a cell outside it shares (a rigid zone would drag it along), or -1.
    static label shared_point(const PolyMesh& mesh, const MovingZone& zone);

    /// Moves the zones' points to their positions at time t; the geometry is recomputed.
    void move(PolyMesh& mesh, scalar t) const;
    /// The faces' mesh flux and velocity at time t, with the mesh at its positions of t.
    MeshFaceMotion face_motion(const PolyMesh& mesh, scalar t) const;
    const std::vector<MovingZone>& zones() const { return zones_; }
    /// One line per zone: "Mesh motion: cellZone rotor (1200 cells, 1300 points) rotatingMotion".
    std::vector<std::string> summary() const;

private:
    std::vector<Vec3> points0_;
    std::vector<MovingZone> zones_;
};

}  // namespace froude
