#include "froude/core/output/log.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "froude/core/io/writer.hpp"

namespace froude {

std::string format_solve_line(const SolveReport& r, int precision) {
    return r.solver + ":  Solving for " + r.field + ", Initial residual = " + format_scalar(r.initial_residual, precision) +
           ", Final residual = " + format_scalar(r.final_residual, precision) + ", No Iterations " + std::to_string(r.iterations);
}

std::string format_duration(double seconds) {
    if (!(seconds >= 0) || !std::isfinite(seconds)) return "?";
    const long s = std::lround(seconds);
    char buf[64];
    if (s < 60) {
        std::snprintf(buf, sizeof buf, "%ld s", s);
    } else if (s < 3600) {
        std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
    } else {
        std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
    }
    return buf;
}

std::string format_progress(double time, double start_time, double end_time, double wall_seconds) {
    const double span = end_time - start_time;
    const double done = span > 0 ? std::clamp((time - start_time) / span, 0.0, 1.0) : 1.0;
    std::string s = "t = " + format_scalar(time, 6) + " / " + format_scalar(end_time, 6) + " (" +
                    std::to_string(static_cast<int>(std::floor(100 * done))) + "%)  wall " + format_duration(wall_seconds);
    if (done > 0 && done < 1) s += "  ETA " + format_duration(wall_seconds * (1 - done) / done);
    return s;
}

Log::Log(std::ostream& out, bool terminal) : out_(out), terminal_(terminal) {}

Log Log::standard() { return Log(std::cout, ::isatty(STDOUT_FILENO) == 1); }

void Log::line(const std::string& text) {
    if (quiet_) return;
    if (progress_shown_) {
        out_ << "\r\033[K";
        progress_shown_ = false;
    }
    out_ << text << '\n';
}

void Log::progress(double time, double start_time, double end_time, double wall_seconds) {
    if (!terminal_ || quiet_) return;
    out_ << "\r\033[K" << format_progress(time, start_time, end_time, wall_seconds) << std::flush;
    progress_shown_ = true;
}

void Log::finish_progress() {
    if (progress_shown_) out_ << '\n';
    progress_shown_ = false;
}

}  // namespace froude
