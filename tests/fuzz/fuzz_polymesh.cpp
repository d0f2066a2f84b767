// libFuzzer target: the polyMesh reader. The first byte chooses which file of a valid mesh the
// rest of the input replaces (p points, f faces, o owner, n neighbour, b boundary); reading must
// end in a mesh or an InputError/NumericalError, never a crash.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>
#include <unistd.h>

#include "froude/core/mesh/poly_mesh_io.hpp"
#include "froude/core/util/error.hpp"

namespace {

const char* const files[] = {"points", "faces", "owner", "neighbour", "boundary"};

std::filesystem::path scratch() {
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() / ("froude_fuzz_polymesh_" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

/// The seed mesh's files, read once: copying them per input with std::filesystem::copy_file can
/// fail with EINTR when libFuzzer's timer signal arrives (a harness failure, not a finding).
const std::string& seed_file(const char* name) {
    static const auto contents = [] {
        std::vector<std::string> c;
        for (const char* f : files) {
            std::ifstream in(std::filesystem::path(FROUDE_FUZZ_SEED_MESH) / f, std::ios::binary);
            c.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
        return c;
    }();
    for (std::size_t i = 0; i < std::size(files); ++i)
        if (files[i] == name) return contents[i];
    return contents[0];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const char which = static_cast<char>(data[0]);
    const std::filesystem::path dir = scratch();
    for (const char* f : files) {
        std::ofstream out(dir / f, std::ios::binary | std::ios::trunc);
        if (f[0] == which) {
            out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
        } else {
            const std::string& seed = seed_file(f);
            out.write(seed.data(), static_cast<std::streamsize>(seed.size()));
        }
    }
    try {
        const froude::PolyMesh mesh = froude::read_poly_mesh(dir);
        (void)mesh.memory_bytes();
    } catch (const froude::InputError&) {
    } catch (const froude::NumericalError&) {
    }
    return 0;
}
