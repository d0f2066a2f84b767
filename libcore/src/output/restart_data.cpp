#include "froude/core/output/restart_data.hpp"

#include "froude/core/output/xdmf_writer.hpp"

namespace froude {

void add_restart_state(TimeData& d, const Time& time, scalar cumulative_cont_err, std::span<const scalar> phi) {
    d.restart.push_back({"time", time.state()});
    d.restart.push_back({"state", {cumulative_cont_err}});
    d.restart.push_back({"phi", flatten(phi)});
}

std::optional<TimeData> read_restart_state(const std::filesystem::path& time_root, const std::string& time_name, Time& time,
                                           scalar& cumulative_cont_err, std::span<scalar> phi) {
    const auto file = output_dir(time_root) / (time_name + ".h5");
    if (!std::filesystem::exists(file)) return std::nullopt;
    TimeData d = read_time_h5(file);
    const NamedArray* time_state = d.find_restart("time");
    const NamedArray* state = d.find_restart("state");
    const NamedArray* flux = d.find_restart("phi");
    if (!time_state || !state || !flux || time_state->values.size() != 6 || state->values.size() != 1) return std::nullopt;
    FROUDE_REQUIRE(flux->values.size() == phi.size(), file.string() + ": phi of another mesh");
    std::copy(flux->values.begin(), flux->values.end(), phi.begin());
    time.restore(time_state->values);
    cumulative_cont_err = state->values[0];
    return d;
}

}  // namespace froude
