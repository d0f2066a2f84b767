#pragma once
#include <span>
#include <vector>
// Simulated time: the current value, step index and time step, and OpenFOAM's write-time logic
// (writeControl timeStep / runTime / adjustableRunTime, with the time step adjusted to land on
// write times when asked).
#include <string>

#include "froude/core/io/run_control.hpp"

namespace froude {

class Time {
public:
    Time(const RunControl& control, double start_value);

    double value() const { return value_; }
    double delta_t() const { return delta_t_; }
    /// The step that led to the previous time level (OpenFOAM's deltaT0; used by backward).
    double delta_t0() const { return delta_t0_; }
    long index() const { return index_; }
    /// The step index the run started from (0, or the restored index): its first step is this + 1.
    long start_index() const { return start_index_; }
    /// The time directory name; the precision grows (up to 15 digits) when two successive times
    /// would otherwise share a name, as OpenFOAM does.
    std::string name() const { return time_name(value_, control_.time_format, precision_); }
    int time_precision() const { return precision_; }
    const RunControl& control() const { return control_; }

    /// Proposes a time step (e.g. from a Courant limit); clipped to maxDeltaT, to a 20% increase
    /// per step, and (adjustableRunTime) so that the next write time is hit exactly.
    void set_delta_t(double dt);
    /// Steps forward; false when endTime has been reached (nothing is advanced then).
    bool advance();
    bool is_write_time() const { return write_time_; }
    /// True once endTime is within half of the step that reached the current time (or a stop was asked).
    bool finished() const;
    /// What continuing exactly needs, for the restart file: step counter, step sizes, the exact
    /// time value (the directory name rounds it) and the run's write-time reference (its first
    /// start and the index of the last write time), as numbers.
    std::vector<double> state() const;
    /// Restores state() of a run being continued, so that write times, adjusted steps and
    /// two-level schemes carry on exactly as if it had never stopped (OpenFOAM's uniform/time,
    /// and more: OpenFOAM re-counts write times from the restart). False if `s` is not a state.
    bool restore(std::span<const double> s);
    /// OpenFOAM's subCycle: splits the step just taken, [t - dt, t], into `n` equal sub-steps.
    /// Until end_sub_cycle(), value() and delta_t() are those of the sub-step reached by the last
    /// next_sub_step() (the first call reaches t - dt + dt/n, the n-th exactly t).
    void begin_sub_cycle(int n);
    /// Moves to the next sub-step; false after the last one.
    bool next_sub_step();
    /// The sub-step reached, 1..n (0 before the first next_sub_step()).
    int sub_step() const { return sub_step_; }
    /// Back to the whole step, exactly as before begin_sub_cycle().
    void end_sub_cycle();
    bool sub_cycling() const { return n_sub_steps_ > 0; }

    /// Ask for a write at the current time and a stop (used on SIGINT/SIGTERM).
    void request_write_and_stop() { write_time_ = true; stop_requested_ = true; }

private:
    void adjust_to_write_time();
    RunControl control_;
    double value_;
    double start_value_;
    double delta_t_;
    double delta_t0_;
    double last_step_;
    long index_ = 0;
    long start_index_ = 0;
    int precision_;
    long write_time_index_ = 0;
    bool write_time_ = false;
    bool stop_requested_ = false;
    int n_sub_steps_ = 0;  ///< 0 when not sub-cycling
    int sub_step_ = 0;
    double whole_value_ = 0, whole_delta_t_ = 0, whole_delta_t0_ = 0;
};

}  // namespace froude
