#pragma once
// The times a post-processing tool works on: all, `-time 0.5` / `-time 0,0.5,1`, or `-latestTime`.
#include <string>
#include <utility>
#include <vector>

#include "froude/core/util/command_line.hpp"

namespace froude {

/// Adds -time and -latestTime to a tool's options.
void add_time_options(CommandLine& cl);
/// The entries of `available` (time value, name) that the options select; InputError for a
/// -time that matches nothing, listing what exists.
std::vector<std::pair<double, std::string>> select_times(const std::vector<std::pair<double, std::string>>& available,
                                                         const CommandLine& cl);

}  // namespace froude
