#pragma once
// What every Froude executable starts with: the command line (-case, -strict, -help and the tool's
// own options), the case directory, the log, and SIGINT/SIGTERM/SIGUSR1 turned into a stop request that the
// time loop honours (write the current time, exit cleanly). At the end of set-up check_inputs()
// reports every key never read (an error under -strict); finish() prints the closing line.
#include <functional>
#include <memory>
#include <string>

#include "froude/core/io/case.hpp"
#include "froude/core/output/log.hpp"
#include "froude/core/util/command_line.hpp"

namespace froude {

class RunContext {
public:
    /// Parses the command line; `add_options` declares the tool's own options. With -help the
    /// help text is printed and help_requested() is true.
    static RunContext from_command_line(int argc, char** argv, const std::string& tool, const std::string& summary,
                                        const std::function<void(CommandLine&)>& add_options = {});

    bool help_requested() const { return help_; }
    const CommandLine& args() const { return *args_; }
    Case& case_dir() { return *case_; }
    Log& log() { return log_; }

    /// Reports keys of every dictionary read so far that were never read; with -strict that is an
    /// InputError. Call once every model has been built.
    void check_inputs();
    /// Exit code of a successful run, after the closing "End" line.
    int finish();

    /// True once SIGINT, SIGTERM or SIGUSR1 has arrived (handlers installed by from_command_line).
    static bool stop_requested();
    /// (Re)installs the stop handlers: after MPI's start-up, which installs its own.
    static void install_stop_handlers();
    /// Test hook: clears a stop request.
    static void clear_stop_request();

private:
    RunContext() : log_(Log::standard()) {}
    std::unique_ptr<CommandLine> args_;
    std::unique_ptr<Case> case_;
    Log log_;
    bool help_ = false;
};

}  // namespace froude
