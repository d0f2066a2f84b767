#include "froude/core/io/etc_path.hpp"

#include <unistd.h>

#include <cstdlib>

namespace froude {

std::vector<std::filesystem::path> etc_dirs() {
    namespace fs = std::filesystem;
    std::vector<fs::path> dirs;
    if (const char* env = std::getenv("FROUDE_ETC")) dirs.emplace_back(env);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "froude" / "etc");
#ifdef FROUDE_SOURCE_ETC
    dirs.emplace_back(FROUDE_SOURCE_ETC);
#endif
    return dirs;
}

}  // namespace froude
