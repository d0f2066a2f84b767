// froude surfaceTransformPoints IN OUT: moves, turns and scales a surface (STL or OBJ), as
// OpenFOAM's surfaceTransformPoints: -translate first, then the rotation (-rollPitchYaw,
// -yawPitchRoll or -rotate-angle, about -origin), then -scale (a number or a vector: a negative
// component mirrors the surface, as z-down hull files need). Regions are kept (ASCII STL solids,
// OBJ groups); an output ending in .gz is compressed.
#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

#include "froude/core/io/run_context.hpp"
#include "froude/core/mesh/tri_surface.hpp"
#include "froude/core/util/command_line.hpp"
#include "froude/core/util/error.hpp"

namespace {

using froude::Vec3;

/// "(x y z)" or a plain number s (as (s s s) when `allow_scalar`).
Vec3 parse_vector(const std::string& option, const std::string& text, bool allow_scalar) {
    std::string t = text;
    for (char& c : t) {
        if (c == '(' || c == ')') c = ' ';
    }
    std::istringstream in(t);
    std::vector<double> v;
    double x = 0;
    while (in >> x) v.push_back(x);
    if (v.size() == 1 && allow_scalar) return {v[0], v[0], v[0]};
    if (v.size() != 3) {
        froude::InputErrorInfo info;
        info.message = "-" + option + " '" + text + "' is not a vector";
        info.expected = allow_scalar ? "a number or '(x y z)'" : "'(x y z)'";
        throw froude::InputError(std::move(info));
    }
    return {v[0], v[1], v[2]};
}

/// Rotation about axis e (unit) by angle a (radians), applied to v.
Vec3 rotate(const Vec3& v, const Vec3& e, double a) {
    return std::cos(a) * v + std::sin(a) * froude::cross(e, v) + (1 - std::cos(a)) * froude::dot(e, v) * e;
}

}  // namespace

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(
            argc, argv, "surfaceTransformPoints", "Translate, rotate and scale a surface (STL or OBJ), as OpenFOAM's surfaceTransformPoints.",
            [](froude::CommandLine& cl) {
                cl.argument("input", "the surface to read");
                cl.argument("output", "the surface to write (.stl: ASCII with a solid per region, .obj; .gz compresses)");
                cl.option("translate", "VECTOR", "translate by '(x y z)' (first)");
                cl.option("rollPitchYaw", "VECTOR", "rotate by '(roll pitch yaw)' degrees: about x, then y, then z");
                cl.option("yawPitchRoll", "VECTOR", "rotate by '(yaw pitch roll)' degrees: about z, then y, then x");
                cl.option("rotate-angle", "AXIS_ANGLE", "rotate '((x y z) angle)' degrees about an axis");
                cl.option("origin", "POINT", "the centre of the rotations (default (0 0 0))");
                cl.option("scale", "FACTOR", "scale by a number or by '(sx sy sz)' (last)");
            });
        if (ctx.help_requested()) return 0;
        const auto in = ctx.args().value("input"), out = ctx.args().value("output");
        if (!in || !out) froude::throw_file_error("surfaceTransformPoints", "needs an input and an output surface", "froude surfaceTransformPoints in.stl out.stl -scale 0.001");
        froude::TriSurface s = froude::read_tri_surface(*in);
        const Vec3 origin = ctx.args().value("origin") ? parse_vector("origin", *ctx.args().value("origin"), false) : Vec3{};
        const double deg = std::numbers::pi / 180;
        if (const auto t = ctx.args().value("translate")) {
            const Vec3 d = parse_vector("translate", *t, false);
            for (Vec3& x : s.points) x += d;
        }
        std::vector<std::pair<Vec3, double>> rotations;  // in order
        if (const auto r = ctx.args().value("rollPitchYaw")) {
            const Vec3 a = parse_vector("rollPitchYaw", *r, false);
            rotations = {{{1, 0, 0}, a[0] * deg}, {{0, 1, 0}, a[1] * deg}, {{0, 0, 1}, a[2] * deg}};
        } else if (const auto y = ctx.args().value("yawPitchRoll")) {
            const Vec3 a = parse_vector("yawPitchRoll", *y, false);
            rotations = {{{0, 0, 1}, a[0] * deg}, {{0, 1, 0}, a[1] * deg}, {{1, 0, 0}, a[2] * deg}};
        } else if (const auto aa = ctx.args().value("rotate-angle")) {
            std::string t = *aa;
            for (char& c : t) {
                if (c == '(' || c == ')') c = ' ';
            }
            std::istringstream ss(t);
            double x = 0, yv = 0, z = 0, angle = 0;
            if (!(ss >> x >> yv >> z >> angle)) froude::throw_file_error("surfaceTransformPoints", "-rotate-angle '" + *aa + "' is not '((x y z) angle)'");
            const Vec3 e{x, yv, z};
            rotations = {{e / froude::mag(e), angle * deg}};
        }
        for (const auto& [axis, angle] : rotations) {
            for (Vec3& x : s.points) x = origin + rotate(x - origin, axis, angle);
        }
        if (const auto sc = ctx.args().value("scale")) {
            const Vec3 k = parse_vector("scale", *sc, true);
            for (Vec3& x : s.points) x = Vec3{x[0] * k[0], x[1] * k[1], x[2] * k[2]};
        }
        Vec3 lo = s.points.front(), hi = lo;
        for (const Vec3& x : s.points) {
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], x[k]);
                hi[k] = std::max(hi[k], x[k]);
            }
        }
        std::cout << "Read " << *in << ": " << s.triangles.size() << " triangles, " << s.region_names.size() << " region(s)\n"
                  << "Bounding box after: (" << lo[0] << " " << lo[1] << " " << lo[2] << ") (" << hi[0] << " " << hi[1] << " " << hi[2] << ")\n"
                  << "Writing " << *out << "\n";
        froude::write_tri_surface(s, *out);
        return ctx.finish();
    });
}
