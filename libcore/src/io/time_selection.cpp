#include "froude/core/io/time_selection.hpp"

#include <cmath>
#include <sstream>

#include "froude/core/util/error.hpp"

namespace froude {

void add_time_options(CommandLine& cl) {
    cl.option("time", "TIMES", "only these times (comma-separated values)");
    cl.flag("latestTime", "only the latest time");
}

std::vector<std::pair<double, std::string>> select_times(const std::vector<std::pair<double, std::string>>& available,
                                                         const CommandLine& cl) {
    if (cl.has("latestTime")) {
        if (available.empty()) return {};
        return {available.back()};
    }
    const auto spec = cl.value("time");
    if (!spec) return available;
    std::vector<std::pair<double, std::string>> out;
    std::stringstream ss(*spec);
    std::string item;
    while (std::getline(ss, item, ',')) {
        double t = 0;
        try {
            t = std::stod(item);
        } catch (const std::exception&) {
            InputErrorInfo info;
            info.message = "-time " + *spec + ": '" + item + "' is not a number";
            throw InputError(std::move(info));
        }
        bool found = false;
        for (const auto& a : available) {
            if (std::abs(a.first - t) <= 1e-12 * std::max(1.0, std::abs(t))) {
                out.push_back(a);
                found = true;
            }
        }
        if (!found) {
            InputErrorInfo info;
            info.message = "-time: no time " + item + " in the case";
            for (const auto& a : available) info.choices.push_back(a.second);
            throw InputError(std::move(info));
        }
    }
    return out;
}

}  // namespace froude
