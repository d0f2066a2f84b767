#pragma once
// Bodies that move mesh zones: OpenFOAM's rigidBodyMotion in constant/dynamicMeshDict
//     dynamicFvMesh dynamicOversetFvMesh;            (or dynamicMotionSolverFvMesh)
//     motionSolver  rigidBodyMotion;                 (or solver rigidBodyMotion;)
//     rigidBodyMotionCoeffs { rho rhoInf; rhoInf 1000; accelerationRelaxation 0.7; solver { type Newmark; }
//                             (rho rho; in a two-phase solver: its density field)
//                             bodies { cylinder { type rigidBody; mass ...; patches (cylinder); ... } }
//                             restraints { ... } }
// read by read_rigid_body_motion (lib6dof's body tree, integrator, restraints). Each body with patches
// moves, rigidly, the connected part of the mesh that holds them: an overset component grid, or the whole
// mesh when it is one piece (innerDistance/outerDistance, OpenFOAM's mesh morphing, are accepted and
// unused: Froude does not deform meshes). Two moving bodies in one piece of mesh are an error.
//
// A time step, loosely coupled as OpenFOAM's dynamic meshes are, at its start (step()): the pressure and
// viscous forces on each body's patches from the flow of the last step (about its centre of mass, times
// rhoInf for a kinematic solver) become its fluid wrench, relaxed by accelerationRelaxation against the
// last one; lib6dof takes the bodies to the end of the step; the zones take their poses, and
// mesh_motion() moves the mesh and gives its face motion. The mesh therefore always stands where the
// bodies are. The poses map the mesh of constant/polyMesh, which holds the bodies at their reference state
// (zero joint coordinates), so a restarted run places its zones exactly; <time>/uniform/rigidBodyMotionState
// keeps the bodies' state and the wrench in use, from which a restart continues to the last bit.
// Each step appends to postProcessing/rigidBodyMotion/<startTime>/<body>.dat:
//     Time  centre of mass (x y z)  velocity (x y z)  angular velocity (x y z)  fluid force (x y z)  moment (x y z)
// (the relaxed fluid wrench the step used, moment about the centre of mass) and, with `report on`, logs
// OpenFOAM's "Rigid-body motion of the <body>" lines.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "froude/core/io/case.hpp"
#include "froude/core/mesh/poly_mesh.hpp"
#include "froude/core/motion/mesh_motion.hpp"
#include "froude/core/output/log.hpp"
#include "froude/core/turbulence/turbulence_model.hpp"
#include "froude/sixdof/rigid_body_motion.hpp"

namespace froude::ship {

class BodyMeshMotion {
public:
    /// True when constant/dynamicMeshDict asks for rigidBodyMotion.
    static bool requested(Case& cs);
    /// The bodies of the case, at the state of `start_time` (its rigidBodyMotionState; none at the
    /// first time of a run: the reference state). InputErrors at the dictionary's entries.
    /// How the flow solver's stresses become forces: kinematic (p/rho and nu, times rhoInf: `rho rhoInf;
    /// rhoInf 1000;`) or with the solver's density field (p in Pa; `rho rho;` or no entry).
    enum class Density { kinematic, field };
    BodyMeshMotion(Case& cs, const PolyMesh& mesh, const std::string& start_time, scalar t0, Log& log, Density density = Density::kinematic);

    /// The zones the bodies move, posed as the bodies stand now.
    const MeshMotion& mesh_motion() const { return *mesh_motion_; }
    /// A time step of length dt: the fluid wrench from the flow as it stands, the bodies at the step's end,
    /// the zones posed there (then move the mesh with mesh_motion()).
    /// `rho` the density field of a solver that has one (Density::field), null for a kinematic one.
    void step(scalar dt, const TurbulenceModel& turbulence, const VolField<scalar>& p, const VolField<scalar>* rho = nullptr);
    /// The state file of a write time (<time_dir>/uniform/rigidBodyMotionState).
    void write(const std::filesystem::path& time_dir, const std::string& time_name) const;
    /// One line per body and zone, for the log at the start.
    std::vector<std::string> summary() const;

    const sixdof::RigidBodyMotion& motion() const { return *motion_; }

private:
    struct MovingBody {
        int body = -1;                       ///< index in the tree
        std::vector<std::size_t> patches;    ///< mesh patches its forces come from
        SetPoseMotion* zone_pose = nullptr;  ///< owned by mesh_motion_
        sixdof::BodyMotion reference;        ///< its pose at the reference state (the mesh's)
        std::unique_ptr<std::ofstream> history;  ///< postProcessing/rigidBodyMotion/<startTime>/<body>.dat
    };
    void pose_zones();
    void report();
    void record();

    std::unique_ptr<sixdof::RigidBodyMotion> motion_;
    std::unique_ptr<MeshMotion> mesh_motion_;
    std::vector<MovingBody> bodies_;
    std::vector<std::string> summary_;
    scalar rho_ = 1;  ///< multiplies the kinematic solver's stresses
    bool report_ = false;
    Log& log_;
};

}  // namespace froude::ship
