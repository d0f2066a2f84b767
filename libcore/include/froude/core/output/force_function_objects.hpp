#pragma once
// OpenFOAM's forces and forceCoeffs function objects (incompressible: `rho rhoInf; rhoInf <value>;`; two-phase: `rho rho;`),
// with their keys, log lines and files:
//   forces       patches (...); CofR (x y z);  [pRef 0]  ->  postProcessing/<name>/<startTime>/force.dat
//                and moment.dat: Time (total) (pressure) (viscous), the pressure part
//                rho sum (p - pRef) S_f, the viscous part rho sum S_f . (-nuEff dev(twoSymm(grad U)))
//                with grad U on the face corrected to the condition's normal gradient;
//   forceCoeffs  the same keys and liftDir, dragDir, magUInf, lRef, Aref -> coefficient.dat:
//                Time Cd Cs Cl CmRoll CmPitch CmYaw Cd(f) Cd(r) Cs(f) Cs(r) Cl(f) Cl(r), coefficients of
//                q = rho magUInf^2 / 2 (forces / (q Aref), moments / (q Aref lRef)), side = lift x drag,
//                roll = drag, pitch = side, yaw = lift, front/rear = half the force +- the moment.
// Schedules as the other function objects (writeControl timeStep | writeTime, writeInterval).
#include <filesystem>
#include <string>

#include "froude/core/output/function_objects.hpp"
#include "froude/core/turbulence/turbulence_model.hpp"

namespace froude {

/// The total, pressure and viscous force and moment (about `centre`) on `patches`.
struct PatchForces {
    Vec3 pressure, viscous, moment_pressure, moment_viscous;
    Vec3 total() const { return pressure + viscous; }
    Vec3 moment() const { return moment_pressure + moment_viscous; }
};
PatchForces patch_forces(const TurbulenceModel& model, const VolField<scalar>& p, std::span<const std::size_t> patches, scalar rho,
                         scalar p_ref, const Vec3& centre);
/// The same for a solver with a density field (two-phase: p in Pa, the viscous stress times the face's density).
PatchForces patch_forces(const TurbulenceModel& model, const VolField<scalar>& p, std::span<const std::size_t> patches,
                         const VolField<scalar>& rho, scalar p_ref, const Vec3& centre);

/// Adds the forces and forceCoeffs entries of `control_dict`'s functions to `objects`. `rho` is the
/// density field of a solver that has one (two-phase: `rho rho;`, p in Pa; rhoInf then only scales the
/// coefficients), null for a kinematic solver (`rho rhoInf; rhoInf <density>;`).
void add_force_function_objects(FunctionObjects& objects, const Dict& control_dict, const TurbulenceModel& model,
                                const VolField<scalar>& p, const std::filesystem::path& case_root, const std::string& start_time,
                                const VolField<scalar>* rho = nullptr);

}  // namespace froude
