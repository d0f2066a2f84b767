#include "froude/core/io/time.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "froude/core/util/error.hpp"

namespace froude {

Time::Time(const RunControl& control, double start_value)
    : control_(control), value_(start_value), start_value_(start_value), delta_t_(control.delta_t),
      delta_t0_(control.delta_t), last_step_(control.delta_t),
      precision_(control.time_precision) {
    if (control_.write_control == WriteControl::runTime ||
        control_.write_control == WriteControl::adjustableRunTime) {
        write_time_index_ = static_cast<long>((value_ - start_value_ + 0.5 * delta_t_) / control_.write_interval);
    }
    // As OpenFOAM's Time, the step is first fitted to the write times when a solver sets it
    // (set_delta_t), not on construction.
}

void Time::adjust_to_write_time() {
    // Shorten or stretch the step so that an integer number of steps reaches the next write.
    const double to_next = std::max(0.0, (static_cast<double>(write_time_index_) + 1) * control_.write_interval -
                                             (value_ - start_value_));
    // The nearest whole number of steps (OpenFOAM v1912: round half away from zero, at least one).
    const double n_steps = to_next / delta_t_;
    if (n_steps < static_cast<double>(std::numeric_limits<long>::max())) {
        const double n = std::max(1.0, std::round(n_steps));
        const double dt = to_next / n;
        delta_t_ = dt >= delta_t_ ? std::min(dt, 2.0 * delta_t_) : std::max(dt, 0.2 * delta_t_);
    }
}

void Time::set_delta_t(double dt) {
    delta_t_ = std::min({dt, 1.2 * delta_t_, control_.max_delta_t});
    if (control_.write_control == WriteControl::adjustableRunTime) adjust_to_write_time();
}

std::vector<double> Time::state() const {
    return {static_cast<double>(index_), delta_t_, delta_t0_, value_, start_value_, static_cast<double>(write_time_index_)};
}

bool Time::restore(std::span<const double> s) {
    if (s.size() != 6) return false;
    index_ = std::lround(s[0]);
    start_index_ = index_;
    delta_t_ = s[1];
    last_step_ = s[1];  // the step that reached the saved time: the next step's deltaT0
    delta_t0_ = s[2];
    value_ = s[3];
    start_value_ = s[4];
    write_time_index_ = std::lround(s[5]);
    return true;
}

bool Time::finished() const {
    // As OpenFOAM's Time::run(), with the step that reached the current time: a step proposed
    // since (set_delta_t) does not end the run early.
    return stop_requested_ || value_ >= control_.end_time - 0.5 * last_step_;
}

bool Time::advance() {
    if (finished()) return false;
    const double previous = value_;
    delta_t0_ = last_step_;
    last_step_ = delta_t_;
    value_ += delta_t_;
    ++index_;
    while (precision_ < 15 && time_name(value_, control_.time_format, precision_) ==
                                  time_name(previous, control_.time_format, precision_)) {
        ++precision_;
    }
    write_time_ = false;
    switch (control_.write_control) {
        case WriteControl::timeStep:
            write_time_ = index_ % std::max<long>(1, std::lround(control_.write_interval)) == 0;
            break;
        case WriteControl::runTime:
        case WriteControl::adjustableRunTime: {
            const long w = static_cast<long>((value_ - start_value_ + 0.5 * delta_t_) / control_.write_interval);
            if (w > write_time_index_) {
                write_time_ = true;
                write_time_index_ = w;
            }
            break;
        }
        case WriteControl::cpuTime:
        case WriteControl::clockTime:
            write_time_ = false;  // wall-clock writes are decided by the run, not by simulated time
            break;
    }
    if (value_ >= control_.end_time - 0.5 * delta_t_) write_time_ = true;
    return true;
}

void Time::begin_sub_cycle(int n) {
    FROUDE_REQUIRE(n >= 1, "at least one sub-step");
    FROUDE_REQUIRE(n_sub_steps_ == 0, "sub-cycles do not nest");
    n_sub_steps_ = n;
    sub_step_ = 0;
    whole_value_ = value_;
    whole_delta_t_ = delta_t_;
    whole_delta_t0_ = delta_t0_;
    delta_t_ = whole_delta_t_ / n;
    delta_t0_ = delta_t_;
    value_ = whole_value_ - whole_delta_t_;
}

bool Time::next_sub_step() {
    FROUDE_REQUIRE(n_sub_steps_ > 0, "next_sub_step outside a sub-cycle");
    if (sub_step_ == n_sub_steps_) return false;
    ++sub_step_;
    // The last sub-step lands exactly on the whole step's time.
    value_ = sub_step_ == n_sub_steps_ ? whole_value_ : whole_value_ - whole_delta_t_ + sub_step_ * delta_t_;
    return true;
}

void Time::end_sub_cycle() {
    FROUDE_REQUIRE(n_sub_steps_ > 0, "end_sub_cycle outside a sub-cycle");
    value_ = whole_value_;
    delta_t_ = whole_delta_t_;
    delta_t0_ = whole_delta_t0_;
    n_sub_steps_ = 0;
    sub_step_ = 0;
}

}  // namespace froude
