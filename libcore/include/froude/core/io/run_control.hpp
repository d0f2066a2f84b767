#pragma once
// The run controls of system/controlDict (start/end, time step, write control, output format),
// validated once with OpenFOAM's keys and choices.
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/io/time_name.hpp"

namespace froude {

enum class StartFrom { firstTime, startTime, latestTime };
enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
enum class WriteControl { timeStep, runTime, adjustableRunTime, cpuTime, clockTime };

struct RunControl {
    StartFrom start_from = StartFrom::startTime;
    double start_time = 0;
    StopAt stop_at = StopAt::endTime;
    double end_time = 0;
    double delta_t = 1;
    WriteControl write_control = WriteControl::timeStep;
    double write_interval = 1;
    int purge_write = 0;
    bool write_binary = false;
    int write_precision = 6;
    bool write_compression = false;
    TimeFormat time_format = TimeFormat::general;
    int time_precision = 6;
    bool adjust_time_step = false;
    double max_co = 1;
    double max_delta_t = 1e300;

    /// Function objects the controlDict asks for (functions { ... }, #includeFunc) that Froude
    /// does not provide, as "name (type)"; the run warns about them once and goes on.
    std::vector<std::string> unsupported_functions;

    static RunControl from_dict(const Dict& control_dict);
    /// One warning line naming every unsupported function object, or "" if there is none.
    std::string function_objects_warning() const;
    std::string time_name(double t) const { return froude::time_name(t, time_format, time_precision); }
};

}  // namespace froude
