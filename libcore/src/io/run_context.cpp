#include "froude/core/io/run_context.hpp"

#include <atomic>
#include <csignal>
#include <iostream>

namespace froude {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) { g_stop.store(true); }

}  // namespace

RunContext RunContext::from_command_line(int argc, char** argv, const std::string& tool, const std::string& summary,
                                         const std::function<void(CommandLine&)>& add_options) {
    RunContext run;
    run.args_ = std::make_unique<CommandLine>(tool, summary);
    run.args_->flag("strict", "keys that are never read are errors, not warnings");
    if (add_options) add_options(*run.args_);
    run.help_ = !run.args_->parse(argc, argv);
    if (run.help_) return run;
    run.case_ = std::make_unique<Case>(run.args_->case_dir());
    install_stop_handlers();
    return run;
}

void RunContext::check_inputs() {
    const std::string report = case_->unread_report();
    if (report.empty()) return;
    if (args_->has("strict")) {
        InputErrorInfo info;
        info.message = "-strict: keys that were never read (typos?)";
        info.hint = report.substr(0, report.size() - 1);
        throw InputError(std::move(info));
    }
    if (!log_.silent()) std::cerr << report;
}

int RunContext::finish() {
    log_.finish_progress();
    log_.line("End");
    return 0;
}

void RunContext::install_stop_handlers() {
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    // OpenMPI's mpirun kills the job on SIGTERM/SIGINT but forwards SIGUSR1 to every rank: the
    // clean stop of a parallel run (`kill -USR1 <mpirun>`).
    std::signal(SIGUSR1, on_stop_signal);
}

bool RunContext::stop_requested() { return g_stop.load(); }
void RunContext::clear_stop_request() { g_stop.store(false); }

}  // namespace froude
