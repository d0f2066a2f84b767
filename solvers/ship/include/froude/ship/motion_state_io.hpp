#pragma once
// The rigid-body and controller state written with every time, <time>/uniform/rigidBodyMotionState (the
// file OpenFOAM's rigidBodyMotion writes, in Froude's layout): t, one entry per joint (body, type, DOF names,
// q, v, a), one per controller (its named values) and, from a flow coupling, the fluid wrench on each body,
// at 17 significant digits so a restart continues
// exactly. A restart from a time without the file is an error, never a silent reset to the initial pose.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "froude/core/io/case.hpp"
#include "froude/sixdof/controllers/controller.hpp"
#include "froude/sixdof/state_record.hpp"

namespace froude::ship {

struct MotionStateFile {
    sixdof::StateRecord bodies;
    std::vector<std::pair<std::string, sixdof::ControllerState>> controllers;
    /// The relaxed fluid wrench in use per body, (Fx Fy Fz Mx My Mz) about its centre of mass (a flow
    /// coupling writes it; empty otherwise).
    std::vector<std::pair<std::string, std::vector<double>>> fluid_wrenches;

    /// The saved state of controller `name`; InputError naming the file if it is not there.
    const sixdof::ControllerState& controller(const std::string& name) const;
    std::string path;   // where it was read from
};

/// The file's text (FoamFile header included).
std::string motion_state_text(const MotionStateFile& s, const std::string& time_name);
/// Writes <time_dir>/uniform/rigidBodyMotionState atomically.
void write_motion_state(const std::filesystem::path& time_dir, const std::string& time_name, const MotionStateFile& s);
/// Reads the state of time `time_name` of the case; an InputError naming the missing file (and what to do)
/// if that time has none.
MotionStateFile read_motion_state(Case& cs, const std::string& time_name);

}  // namespace froude::ship
