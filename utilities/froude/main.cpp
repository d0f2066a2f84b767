// froude: dispatches `froude <tool> [args]` to the executable froude-<tool> installed beside it,
// so Froude's tools never clash with OpenFOAM's binaries of the same names on the PATH.
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

fs::path own_directory() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::current_path() : exe.parent_path();
}

std::vector<std::string> tools(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("froude-", 0) == 0 && e.is_regular_file()) names.push_back(n.substr(7));
    }
    std::sort(names.begin(), names.end());
    return names;
}

void usage(const fs::path& dir) {
    std::cout << "Usage: froude <tool> [-case DIR] [options]\n\n"
                 "Froude: unstructured finite-volume CFD for ship hydrodynamics, in OpenFOAM's case format.\n"
                 "Every tool takes -case DIR (or --case DIR) and -help.\n\nTools:\n";
    for (const auto& t : tools(dir)) std::cout << "  " << t << "\n";
    std::cout << "\n`froude <tool> -help` describes a tool.\n";
}

}  // namespace

int main(int argc, char** argv) {
    const fs::path dir = own_directory();
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-help") || !std::strcmp(argv[1], "-h")) {
        usage(dir);
        return argc < 2 ? 1 : 0;
    }
    const std::string tool = argv[1];
    const fs::path exe = dir / ("froude-" + tool);
    if (!fs::exists(exe)) {
        std::cerr << "error: froude has no tool '" << tool << "'\n  valid choices:";
        for (const auto& t : tools(dir)) std::cerr << " " << t;
        std::cerr << "\n";
        return 1;
    }
    std::vector<char*> args;
    std::string name = exe.string();
    args.push_back(name.data());
    for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
    args.push_back(nullptr);
    ::execv(exe.c_str(), args.data());
    std::cerr << "error: cannot run " << exe.string() << ": " << std::strerror(errno) << "\n";
    return 1;
}
