#pragma once
// The run log: OpenFOAM-like lines ("Time = 0.005", "DICPCG:  Solving for p, Initial residual =
// ..."), and on a terminal a one-line progress display (simulated time, % of endTime, wall time,
// ETA) redrawn in place; when the output is not a terminal only the plain lines are written.
// Libraries return data; the run owns the Log and decides what is printed.
#include <iosfwd>
#include <string>

namespace froude {

/// One linear solve, as OpenFOAM reports it.
struct SolveReport {
    std::string solver;   ///< DICPCG, smoothSolver, GAMG, ...
    std::string field;    ///< p, Ux, ...
    double initial_residual = 0;
    double final_residual = 0;
    int iterations = 0;
    bool converged = false;
    std::string note;     ///< said once before the line, e.g. what algorithm Froude maps GAMG to
};

/// "DICPCG:  Solving for p, Initial residual = 1, Final residual = 7.1e-07, No Iterations 35"
/// (`precision` significant digits for the residuals: OpenFOAM logs with controlDict's writePrecision.)
std::string format_solve_line(const SolveReport& r, int precision = 6);
/// "12 s", "3 min 05 s", "2 h 07 min"
std::string format_duration(double seconds);
/// "t = 0.25 / 0.5 (50%)  wall 12 s  ETA 12 s": ETA from the wall time per simulated second so far.
std::string format_progress(double time, double start_time, double end_time, double wall_seconds);

class Log {
public:
    /// `terminal`: whether `out` is an interactive terminal (progress line shown).
    Log(std::ostream& out, bool terminal);
    /// Standard output, with the progress line when it is a terminal.
    static Log standard();

    /// A plain line (the progress line, if shown, is cleared first and redrawn by the next update).
    void line(const std::string& text);
    void solve(const SolveReport& r) {
        if (!r.note.empty()) line(r.note);
        line(format_solve_line(r, precision_));
    }
    /// Significant digits of the numbers in log lines (OpenFOAM: controlDict's writePrecision).
    int precision() const { return precision_; }
    void set_precision(int digits) { precision_ = digits; }
    /// Redraws the progress line (terminal only).
    void progress(double time, double start_time, double end_time, double wall_seconds);
    /// Ends the progress line so that later output starts on a fresh line.
    void finish_progress();
    bool is_terminal() const { return terminal_; }
    /// No progress line from now on (plain lines only).
    void hide_progress() { terminal_ = false; }
    /// Prints nothing from now on (the processes other than the master of a parallel run).
    void silence() { quiet_ = true; }
    bool silent() const { return quiet_; }

private:
    std::ostream& out_;
    bool terminal_;
    int precision_ = 6;
    bool progress_shown_ = false;
    bool quiet_ = false;
};

}  // namespace froude
