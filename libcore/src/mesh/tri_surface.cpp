#include "froude/core/mesh/tri_surface.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "froude/core/util/error.hpp"

namespace froude {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, int line, const std::string& message, const std::string& expected = {}) {
    InputErrorInfo info;
    info.pos = {file.string(), line, 0};
    info.message = message;
    info.expected = expected;
    throw InputError(std::move(info));
}

/// Merges coincident vertices as triangles arrive.
class Builder {
public:
    void add(const std::array<Vec3, 3>& v) {
        std::array<label, 3> t{};
        for (int k = 0; k < 3; ++k) {
            const auto key = std::array<double, 3>{v[k][0], v[k][1], v[k][2]};
            auto [it, fresh] = index_.try_emplace(key, static_cast<label>(s_.points.size()));
            if (fresh) s_.points.push_back(v[k]);
            t[k] = it->second;
        }
        s_.triangles.push_back(t);
    }
    TriSurface take() { return std::move(s_); }

private:
    TriSurface s_;
    std::map<std::array<double, 3>, label> index_;
};

TriSurface read_binary(const std::filesystem::path& file, const std::string& bytes) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    Builder b;
    for (std::uint32_t i = 0; i < n; ++i) {
        const char* rec = bytes.data() + 84 + 50 * static_cast<std::size_t>(i);
        std::array<Vec3, 3> v{};
        for (int k = 0; k < 3; ++k) {
            float xyz[3];
            std::memcpy(xyz, rec + 12 + 12 * k, 12);
            v[static_cast<std::size_t>(k)] = Vec3{xyz[0], xyz[1], xyz[2]};
        }
        b.add(v);
    }
    TriSurface s = b.take();
    if (s.triangles.empty()) fail(file, 0, "the binary STL file holds no triangles");
    return s;
}

TriSurface read_ascii(const std::filesystem::path& file, const std::string& text) {
    std::istringstream in(text);
    std::string line;
    int number = 0, n_vertices = 0, loop_line = 0;
    std::array<Vec3, 3> v{};
    Builder b;
    while (std::getline(in, line)) {
        ++number;
        std::istringstream words(line);
        std::string w;
        if (!(words >> w)) continue;
        if (w == "vertex") {
            if (n_vertices == 3) fail(file, number, "a facet with more than three vertices", "triangles only (3 vertices per loop)");
            double x = 0, y = 0, z = 0;
            if (!(words >> x >> y >> z)) fail(file, number, "a vertex without three coordinates", "vertex x y z");
            v[static_cast<std::size_t>(n_vertices++)] = Vec3{x, y, z};
        } else if (w == "outer") {
            n_vertices = 0;
            loop_line = number;
        } else if (w == "endloop") {
            if (n_vertices != 3) fail(file, loop_line, "a facet with " + std::to_string(n_vertices) + " vertices", "triangles only (3 vertices per loop)");
            b.add(v);
        } else if (w != "solid" && w != "facet" && w != "endfacet" && w != "endsolid") {
            fail(file, number, "unexpected '" + w + "' in an ASCII STL file", "solid, facet normal, outer loop, vertex, endloop, endfacet, endsolid");
        }
    }
    TriSurface s = b.take();
    if (s.triangles.empty()) fail(file, number, "the ASCII STL file holds no facets");
    return s;
}

}  // namespace

TriSurface read_stl(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) fail(file, 0, "cannot open the surface file", "an STL file (constant/triSurface/<name>.stl)");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // Binary when its size is that of its triangle count (an ASCII file may not start with 'solid').
    if (bytes.size() >= 84) {
        std::uint32_t n = 0;
        std::memcpy(&n, bytes.data() + 80, 4);
        if (bytes.size() == 84 + 50 * static_cast<std::size_t>(n)) return read_binary(file, bytes);
    }
    if (bytes.compare(0, 5, "solid") != 0) fail(file, 1, "neither an ASCII STL file (it does not start with 'solid') nor a binary one (its size does not match its triangle count)");
    return read_ascii(file, bytes);
}

}  // namespace froude
