#include "froude/core/mesh/tri_surface.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>

#include "froude/core/io/file_io.hpp"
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

/// Merges coincident vertices as triangles arrive; keeps each triangle's region.
class Builder {
public:
    void region(const std::string& name) {
        const std::string n = name.empty() ? "patch" + std::to_string(s_.region_names.size()) : name;
        const auto it = std::find(s_.region_names.begin(), s_.region_names.end(), n);
        region_ = static_cast<label>(it - s_.region_names.begin());
        if (it == s_.region_names.end()) s_.region_names.push_back(n);
    }
    void add(const std::array<Vec3, 3>& v) {
        std::array<label, 3> t{};
        for (int k = 0; k < 3; ++k) t[static_cast<std::size_t>(k)] = point(v[static_cast<std::size_t>(k)]);
        add(t);
    }
    label point(const Vec3& x) {
        const auto key = std::array<double, 3>{x[0], x[1], x[2]};
        auto [it, fresh] = index_.try_emplace(key, static_cast<label>(s_.points.size()));
        if (fresh) s_.points.push_back(x);
        return it->second;
    }
    void add(const std::array<label, 3>& t) {
        if (region_ < 0) region("");
        s_.triangles.push_back(t);
        s_.regions.push_back(region_);
    }
    TriSurface take() {
        // Regions no triangle uses (an empty solid, a group before its faces) are dropped.
        std::vector<label> used(s_.region_names.size(), 0), renumber(s_.region_names.size(), -1);
        for (const label r : s_.regions) used[static_cast<std::size_t>(r)] = 1;
        std::vector<std::string> names;
        for (std::size_t r = 0; r < used.size(); ++r) {
            if (!used[r]) continue;
            renumber[r] = static_cast<label>(names.size());
            names.push_back(s_.region_names[r]);
        }
        for (label& r : s_.regions) r = renumber[static_cast<std::size_t>(r)];
        s_.region_names = std::move(names);
        return std::move(s_);
    }
    std::vector<Vec3>& points() { return s_.points; }

private:
    TriSurface s_;
    label region_ = -1;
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
        } else if (w == "solid") {
            std::string name;
            words >> name;
            b.region(name);
        } else if (w != "facet" && w != "endfacet" && w != "endsolid") {
            fail(file, number, "unexpected '" + w + "' in an ASCII STL file", "solid, facet normal, outer loop, vertex, endloop, endfacet, endsolid");
        }
    }
    TriSurface s = b.take();
    if (s.triangles.empty()) fail(file, number, "the ASCII STL file holds no facets");
    return s;
}

/// The file's extension without a trailing .gz, lower case.
std::string extension(const std::filesystem::path& file) {
    std::filesystem::path p = file;
    if (p.extension() == ".gz") p = p.stem();
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

}  // namespace

TriSurface read_stl(const std::filesystem::path& file) {
    if (!find_file_or_gz(file)) fail(file, 0, "cannot open the surface file", "an STL file (constant/triSurface/<name>.stl, or .stl.gz)");
    const std::string bytes = read_file(file);
    // Binary when its size is that of its triangle count (an ASCII file may not start with 'solid').
    if (bytes.size() >= 84) {
        std::uint32_t n = 0;
        std::memcpy(&n, bytes.data() + 80, 4);
        if (bytes.size() == 84 + 50 * static_cast<std::size_t>(n)) return read_binary(file, bytes);
    }
    if (bytes.compare(0, 5, "solid") != 0) fail(file, 1, "neither an ASCII STL file (it does not start with 'solid') nor a binary one (its size does not match its triangle count)");
    return read_ascii(file, bytes);
}

TriSurface read_obj(const std::filesystem::path& file) {
    if (!find_file_or_gz(file)) fail(file, 0, "cannot open the surface file", "an OBJ file (constant/triSurface/<name>.obj, or .obj.gz)");
    std::istringstream in(read_file(file));
    std::string line;
    int number = 0;
    Builder b;
    std::vector<label> vertex;  // OBJ vertex -> surface point (coincident vertices merged)
    while (std::getline(in, line)) {
        ++number;
        std::istringstream words(line);
        std::string w;
        if (!(words >> w) || w[0] == '#') continue;
        if (w == "v") {
            double x = 0, y = 0, z = 0;
            if (!(words >> x >> y >> z)) fail(file, number, "a vertex without three coordinates", "v x y z");
            vertex.push_back(b.point(Vec3{x, y, z}));
        } else if (w == "f") {
            std::vector<label> f;
            std::string item;
            while (words >> item) {
                // i, i/t, i//n or i/t/n: the vertex index is the first number.
                long i = 0;
                try {
                    i = std::stol(item.substr(0, item.find('/')));
                } catch (const std::exception&) {
                    fail(file, number, "'" + item + "' is not a vertex index", "f i j k ... (1-based, or negative from the end)");
                }
                const long n = static_cast<long>(vertex.size());
                const long k = i > 0 ? i - 1 : n + i;
                if (i == 0 || k < 0 || k >= n) fail(file, number, "vertex index " + std::to_string(i) + " out of range (" + std::to_string(n) + " vertices so far)");
                f.push_back(vertex[static_cast<std::size_t>(k)]);
            }
            if (f.size() < 3) fail(file, number, "a face with " + std::to_string(f.size()) + " vertices", "three or more");
            for (std::size_t k = 1; k + 1 < f.size(); ++k) b.add(std::array<label, 3>{f[0], f[k], f[k + 1]});
        } else if (w == "g" || w == "o") {
            std::string name;
            words >> name;
            b.region(name);
        }
        // vt, vn, s, usemtl, mtllib, l: nothing a triangulated surface needs.
    }
    TriSurface s = b.take();
    if (s.triangles.empty()) fail(file, number, "the OBJ file holds no faces");
    return s;
}

TriSurface read_tri_surface(const std::filesystem::path& file) {
    const std::string e = extension(file);
    if (e == ".stl" || e == ".stlb") return read_stl(file);
    if (e == ".obj") return read_obj(file);
    fail(file, 0, "unknown surface format '" + e + "'", "an .stl, .stlb or .obj file (optionally .gz)");
}

void write_tri_surface(const TriSurface& s, const std::filesystem::path& file) {
    const std::string e = extension(file);
    const bool gz = file.extension() == ".gz";
    std::ostringstream out;
    out.precision(10);
    const auto& P = s.points;
    if (e == ".stl") {
        for (std::size_t r = 0; r < std::max<std::size_t>(s.region_names.size(), 1); ++r) {
            const std::string name = r < s.region_names.size() ? s.region_names[r] : "patch0";
            out << "solid " << name << "\n";
            for (std::size_t t = 0; t < s.triangles.size(); ++t) {
                if (!s.regions.empty() && static_cast<std::size_t>(s.regions[t]) != r) continue;
                const auto& tri = s.triangles[t];
                const Vec3 &a = P[static_cast<std::size_t>(tri[0])], &b = P[static_cast<std::size_t>(tri[1])], &c = P[static_cast<std::size_t>(tri[2])];
                Vec3 n = cross(b - a, c - a);
                const scalar m = mag(n);
                if (m > 0) n = n / m;
                out << "  facet normal " << n[0] << " " << n[1] << " " << n[2] << "\n    outer loop\n";
                for (const Vec3* v : {&a, &b, &c}) out << "      vertex " << (*v)[0] << " " << (*v)[1] << " " << (*v)[2] << "\n";
                out << "    endloop\n  endfacet\n";
            }
            out << "endsolid " << name << "\n";
        }
    } else if (e == ".obj") {
        out << "# " << P.size() << " vertices, " << s.triangles.size() << " triangles\n";
        for (const Vec3& x : P) out << "v " << x[0] << " " << x[1] << " " << x[2] << "\n";
        for (std::size_t r = 0; r < std::max<std::size_t>(s.region_names.size(), 1); ++r) {
            out << "g " << (r < s.region_names.size() ? s.region_names[r] : "patch0") << "\n";
            for (std::size_t t = 0; t < s.triangles.size(); ++t) {
                if (!s.regions.empty() && static_cast<std::size_t>(s.regions[t]) != r) continue;
                out << "f " << s.triangles[t][0] + 1 << " " << s.triangles[t][1] + 1 << " " << s.triangles[t][2] + 1 << "\n";
            }
        }
    } else {
        fail(file, 0, "unknown surface format '" + e + "' to write", "an .stl or .obj file (optionally .gz)");
    }
    std::filesystem::path target = file;
    if (gz) target.replace_extension();  // write_file_atomic appends the .gz
    write_file_atomic(target, out.str(), gz);
}

}  // namespace froude
