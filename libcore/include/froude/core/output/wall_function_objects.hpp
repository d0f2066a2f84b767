#pragma once
// The controlDict function objects that need the turbulence model, with OpenFOAM's names, keys and
// output layout:
//   yPlus            y+ on every wall patch: postProcessing/<name>/<startTime>/yPlus.dat
//                    (Time patch min max average) and a log line per patch; the yPlus field
//                    (wall-patch values) in each written time directory
//   wallShearStress  the kinematic wall shear stress (m^2/s^2) on the wall patches (or `patches`):
//                    postProcessing/<name>/<startTime>/wallShearStress.dat (Time patch min max, as
//                    vectors) and the wallShearStress field in each written time directory
// Schedules as the other function objects (writeControl timeStep | writeTime, writeInterval).
#include <filesystem>
#include <string>

#include "froude/core/output/function_objects.hpp"
#include "froude/core/turbulence/turbulence_model.hpp"

namespace froude {

/// Adds the yPlus and wallShearStress entries of `control_dict`'s functions to `objects`.
void add_wall_function_objects(FunctionObjects& objects, const Dict& control_dict, const TurbulenceModel& model,
                               const std::filesystem::path& case_root, const std::string& start_time);

}  // namespace froude
