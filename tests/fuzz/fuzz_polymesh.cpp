// libFuzzer target: the polyMesh reader. The first byte chooses which file of a valid mesh the
// rest of the input replaces (p points, f faces, o owner, n neighbour, b boundary); reading must
// end in a mesh or an InputError/NumericalError, never a crash.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const char which = static_cast<char>(data[0]);
    const std::filesystem::path dir = scratch();
    const std::filesystem::path seed = FROUDE_FUZZ_SEED_MESH;
    for (const char* f : files) {
        if (f[0] == which) {
            std::ofstream(dir / f, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
        } else {
            std::filesystem::copy_file(seed / f, dir / f, std::filesystem::copy_options::overwrite_existing);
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
