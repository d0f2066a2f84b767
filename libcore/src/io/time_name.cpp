#include "froude/core/io/time_name.hpp"

#include <sstream>

namespace froude {

std::string time_name(double t, TimeFormat format, int precision) {
    std::ostringstream os;
    if (format == TimeFormat::fixed) os.setf(std::ios::fixed, std::ios::floatfield);
    if (format == TimeFormat::scientific) os.setf(std::ios::scientific, std::ios::floatfield);
    os.precision(precision);
    os << (t == 0 ? 0.0 : t);  // never "-0"
    return os.str();
}

}  // namespace froude
