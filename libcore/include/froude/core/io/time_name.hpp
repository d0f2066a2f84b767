#pragma once
// Time directory names exactly as OpenFOAM forms them: a C++ stream in the controlDict's
// timeFormat (general/fixed/scientific) with timePrecision digits ("0.5", "0.005", "1e-05").
#include <string>

namespace froude {

enum class TimeFormat { general, fixed, scientific };

std::string time_name(double t, TimeFormat format = TimeFormat::general, int precision = 6);

}  // namespace froude
