#pragma once
// Where Froude's shipped etc files (caseDicts/setConstraintTypes, ...) live: $FROUDE_ETC, the
// install tree (<prefix>/share/froude/etc) or the source tree.
#include <filesystem>
#include <vector>

namespace froude {
std::vector<std::filesystem::path> etc_dirs();
}
