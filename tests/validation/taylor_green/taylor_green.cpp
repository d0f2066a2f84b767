// Validation: order of accuracy of Froude's PIMPLE solver on the 2-D Taylor-Green vortex
//     u = -cos x sin y F(t),  v = sin x cos y F(t),  p = -(cos 2x + cos 2y) F(t)^2 / 4,
//     F(t) = exp(-2 nu t),
// an exact solution of the incompressible Navier-Stokes equations, on the box [0, pi]^2. The walls
// carry the exact velocity at every time step (fixedValue, set after the old time level is kept);
// p is zeroGradient there, which the exact p satisfies (dp/dn = 0 on x, y = 0, pi); p is compared
// after removing its volume-weighted mean. Time: backward. Schemes for distorted meshes (the
// default): leastSquares gradients, `skewCorrected linear` interpolation (convection, the Rhie-Chow
// flux and the old flux of ddtCorr alike), Gauss linear corrected Laplacian; `--gauss-linear`
// takes Gauss linear gradients and plain linear interpolation instead (OpenFOAM's usual set).
// PIMPLE with 8 outer correctors in space, 16 in time (the splitting error below the time error: at
// N = 128 and dt = T/40 the diffusion number is 20 and 8 leave it visible), 2 pressure correctors,
// on the distorted meshes 6 non-orthogonal correctors (with 2 the outer iterations diverge on the
// smooth mesh at dt = T/40, diffusion number nu dt / h^2 ~ 5); GAMG for p, PBiCGStab for U, both to
// 1e-12. (SIMPLEC, consistent yes, converges with fewer, but its Rhie-Chow term scales with dt
// and would pollute the time study.)
//
//   space: N = 16, 32, 64, nu = 0.05, dt = T/200 (time error negligible), T = 1; error against the
//          exact solution, observed order log2(e_N / e_2N).
//   time:  one mesh of N cells a side (default 64), nu = 0.5 (the solution falls by e over T, so
//          the time error is large enough to measure), dt = T/40 ... T/320 (Courant number 0.5
//          and below); the order from successive differences
//          log2(|u_dt - u_dt/2| / |u_dt/2 - u_dt/4|), in which the spatial error cancels except
//          the collocated scheme's cross term: the Rhie-Chow pressure term scales with 1/A(U),
//          which depends on dt, by an amount that shrinks with the mesh. On the random mesh it
//          hides the order of backward at N = 32 (U 1.07, p 0.99 on the finest pair) and N = 64
//          (1.90, 1.62); CTest runs that study at N = 128.
// Meshes: `uniform` squares; `smooth`: the squares mapped by x' = x + 0.2 sin^2 x cos 2y,
// y' = y + 0.2 cos 2x sin^2 y (faces up to ~32 degrees non-orthogonal inside, smoothly varying;
// the mesh lines meet the walls at right angles, where zeroGradient p is exact only then);
// `random`: interior points moved at random by up to 20 % of the spacing in x and y, a fresh draw
// on each mesh (non-orthogonal and skewed, the skewness not shrinking relative to the spacing),
// the move scaled by min(1, d / 0.2) with d the distance to the nearest wall, so that the cells at
// the walls tend to rectangles as the mesh is refined (`--no-taper`: full moves up to the first
// row inside; a wall cell's centre then sits off its face's normal by a fixed fraction of the
// spacing, and the boundary conditions, as OpenFOAM's, are first order there).
// The observed order is that of the two finest meshes (smallest steps), >= 1.9 to pass (issue 3's
// target); every pair is printed.
//   taylor_green <scratch dir> uniform|smooth|random space|time [N for time] [ddt scheme for time]
//                [--gauss-linear] [--no-taper]
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "froude/core/algorithms/incompressible_flow.hpp"
#include "froude/core/io/case.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/io/run_control.hpp"
#include "froude/core/io/time.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/core/mesh/poly_mesh_io.hpp"

using namespace froude;
namespace fs = std::filesystem;

namespace {

constexpr double pi = std::numbers::pi;
double nu = 0.05;  // per study (see the file comment)
std::string ddt_scheme = "backward";  // the time study's scheme (argument 5)
bool gauss_linear = false;  // --gauss-linear
double taper_length = 0.2;  // --no-taper: 0
int outer_correctors = 8;  // per study (see the file comment)
constexpr double end_time = 1.0;

double decay(double t) { return std::exp(-2 * nu * t); }
Vec3 exact_U(const Vec3& c, double t) { return Vec3(-std::cos(c.x()) * std::sin(c.y()), std::sin(c.x()) * std::cos(c.y()), 0) * decay(t); }
double exact_p(const Vec3& c, double t) { return -(std::cos(2 * c.x()) + std::cos(2 * c.y())) * decay(t) * decay(t) / 4; }

const char* header(const char* cls, const char* object) {
    static std::string h;
    h = std::string("FoamFile { version 2.0; format ascii; class ") + cls + "; object " + object + "; }\n";
    return h.c_str();
}

void write_file(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

/// The case: blockMesh box (optionally distorted), exact initial fields, PIMPLE controls.
enum class MeshKind { uniform, smooth, random };

void make_case(const fs::path& dir, int n, double dt, MeshKind kind, unsigned seed) {
    fs::remove_all(dir);
    std::ostringstream bm;
    bm.precision(17);
    bm << "convertToMeters 1;\nvertices ((0 0 0) (" << pi << " 0 0) (" << pi << " " << pi << " 0) (0 " << pi << " 0) (0 0 0.1) (" << pi
       << " 0 0.1) (" << pi << " " << pi << " 0.1) (0 " << pi << " 0.1));\n"
       << "blocks (hex (0 1 2 3 4 5 6 7) (" << n << " " << n << " 1) simpleGrading (1 1 1));\n"
       << "boundary ( walls { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }\n"
       << "           frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); } );\n";
    PolyMesh box = block_mesh(parse_dictionary(bm.str(), "blockMeshDict"));
    std::vector<Vec3> points(box.points().begin(), box.points().end());
    if (kind == MeshKind::smooth) {
        for (auto& p : points) {
            const double x = p.x(), y = p.y();
            const double sx = std::sin(x), sy = std::sin(y);
            p = Vec3(x + 0.2 * sx * sx * std::cos(2 * y), y + 0.2 * std::cos(2 * x) * sy * sy, p.z());
        }
    } else if (kind == MeshKind::random) {
        const double h = pi / n;
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> r(-0.2 * h, 0.2 * h);
        std::map<std::pair<long, long>, Vec3> moves;  // the same move for both z layers
        for (auto& p : points) {
            const long i = std::lround(p.x() / h), j = std::lround(p.y() / h);
            if (i == 0 || j == 0 || i == n || j == n) continue;
            auto [it, fresh] = moves.try_emplace({i, j}, Vec3(0, 0, 0));
            if (fresh) {
                const double wall_distance = std::min({p.x(), pi - p.x(), p.y(), pi - p.y()});
                const double taper = taper_length > 0 ? std::min(1.0, wall_distance / taper_length) : 1.0;
                it->second = Vec3(r(rng), r(rng), 0) * taper;
            }
            p += it->second;
        }
    }
    std::vector<label> offsets(static_cast<std::size_t>(box.n_faces()) + 1, 0), face_points;
    for (label f = 0; f < box.n_faces(); ++f) {
        const auto fp = box.face(f);
        face_points.insert(face_points.end(), fp.begin(), fp.end());
        offsets[static_cast<std::size_t>(f) + 1] = static_cast<label>(face_points.size());
    }
    const PolyMesh mesh(points, offsets, face_points, std::vector<label>(box.owner().begin(), box.owner().end()),
                        std::vector<label>(box.neighbour().begin(), box.neighbour().end()), box.patches());
    write_poly_mesh(mesh, dir / "constant" / "polyMesh");

    std::ostringstream U, p;
    U.precision(17);
    p.precision(17);
    U << header("volVectorField", "U") << "dimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector> " << mesh.n_cells() << " (\n";
    p << header("volScalarField", "p") << "dimensions [0 2 -2 0 0 0 0];\ninternalField nonuniform List<scalar> " << mesh.n_cells() << " (\n";
    for (const Vec3& c : mesh.cell_centres()) {
        const Vec3 u = exact_U(c, 0);
        U << "(" << u.x() << " " << u.y() << " 0)\n";
        p << exact_p(c, 0) << "\n";
    }
    const Patch& walls = mesh.patches()[static_cast<std::size_t>(mesh.find_patch("walls"))];
    U << ");\nboundaryField {\n walls { type fixedValue; value nonuniform List<vector> " << walls.size << " (\n";
    for (label f = walls.start; f < walls.start + walls.size; ++f) {
        const Vec3 u = exact_U(mesh.face_centres()[f], 0);
        U << "(" << u.x() << " " << u.y() << " 0)\n";
    }
    U << "); }\n frontAndBack { type empty; }\n}\n";
    p << ");\nboundaryField {\n walls { type zeroGradient; }\n frontAndBack { type empty; }\n}\n";
    write_file(dir / "0" / "U", U.str());
    write_file(dir / "0" / "p", p.str());
    write_file(dir / "constant" / "transportProperties", std::string(header("dictionary", "transportProperties")) + "nu " + std::to_string(nu) + ";\n");
    std::ostringstream cd;
    cd.precision(17);
    cd << header("dictionary", "controlDict") << "application flow;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime "
       << end_time << ";\ndeltaT " << dt << ";\nwriteControl timeStep;\nwriteInterval 100000;\nwritePrecision 10;\n";
    write_file(dir / "system" / "controlDict", cd.str());
    const std::string grad = gauss_linear ? "Gauss linear" : "leastSquares";
    const std::string interp = gauss_linear ? "linear" : "skewCorrected linear";
    write_file(dir / "system" / "fvSchemes", std::string(header("dictionary", "fvSchemes")) + "ddtSchemes { default " + ddt_scheme +
                                                 "; }\ngradSchemes { default " + grad + "; }\n"
                                                 "divSchemes { default none; div(phi,U) Gauss " + interp +
                                                 "; div((nuEff*dev2(T(grad(U))))) Gauss linear; }\n"
                                                 "laplacianSchemes { default Gauss linear corrected; }\n"
                                                 "interpolationSchemes { default " + interp + "; }\nsnGradSchemes { default corrected; }\n");
    write_file(dir / "system" / "fvSolution",
               std::string(header("dictionary", "fvSolution")) +
                   "solvers {\n p { solver GAMG; tolerance 1e-12; relTol 0; }\n pFinal { $p; }\n"
                   " \"(U|UFinal)\" { solver PBiCGStab; preconditioner DILU; tolerance 1e-13; relTol 0; }\n}\n"
                   "PIMPLE { nOuterCorrectors " + std::to_string(outer_correctors) + "; nCorrectors 2; nNonOrthogonalCorrectors " +
                   std::string(kind == MeshKind::uniform ? "0" : "6") + "; pRefCell 0; pRefValue 0; }\n");
}

struct Solution {
    std::vector<Vec3> U;
    std::vector<scalar> p;  ///< mean removed
    std::vector<Vec3> centres;
    std::vector<scalar> volumes;
};

Solution run(const fs::path& dir) {
    Case cs(dir);
    const auto control = RunControl::from_dict(cs.dict("system/controlDict"));
    const PolyMesh mesh = read_poly_mesh(dir / "constant" / "polyMesh");
    Time time(control, 0);
    FvContext fv(mesh, cs.dict("system/fvSchemes"), time);
    BcRegistries bcs;
    register_bcs(bcs);
    const PimpleControl pimple(cs.dict("system/fvSolution"), mesh);
    std::ostringstream quiet;
    Log log(quiet, false);
    FvSources no_sources;
    IncompressibleFlow flow(cs, fv, pimple, bcs, no_sources, "0", log);
    const std::size_t walls = static_cast<std::size_t>(mesh.find_patch("walls"));
    const Patch& wp = mesh.patches()[walls];
    std::vector<Vec3> wall_values(static_cast<std::size_t>(wp.size));
    while (time.advance()) {
        for (label f = 0; f < wp.size; ++f) wall_values[static_cast<std::size_t>(f)] = exact_U(mesh.face_centres()[wp.start + f], time.value());
        flow.start_step();  // keeps U^n (with its boundary values) as the old time level first
        flow.U().boundary(walls).restore_values(wall_values);
        for (int outer = 1; outer <= pimple.n_outer(); ++outer) {
            flow.predict_momentum(outer == pimple.n_outer());
            for (int corr = 1; corr <= pimple.n_correctors(); ++corr) flow.correct_pressure(corr == pimple.n_correctors());
        }
        flow.check_finite();
    }
    Solution s{std::vector<Vec3>(flow.U().cells().begin(), flow.U().cells().end()), std::vector<scalar>(flow.p().cells().begin(), flow.p().cells().end()),
               std::vector<Vec3>(mesh.cell_centres().begin(), mesh.cell_centres().end()),
               std::vector<scalar>(mesh.cell_volumes().begin(), mesh.cell_volumes().end())};
    scalar mean = 0, volume = 0;
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        mean += s.p[i] * s.volumes[i];
        volume += s.volumes[i];
    }
    for (auto& v : s.p) v -= mean / volume;
    return s;
}

/// Volume-weighted RMS of a - b (U: magnitude of the difference).
double rms(const Solution& a, const std::vector<Vec3>& bU, bool velocity, const std::vector<scalar>& bp) {
    double sum = 0, volume = 0;
    for (std::size_t i = 0; i < a.U.size(); ++i) {
        const double d = velocity ? mag_sqr(a.U[i] - bU[i]) : (a.p[i] - bp[i]) * (a.p[i] - bp[i]);
        sum += d * a.volumes[i];
        volume += a.volumes[i];
    }
    return std::sqrt(sum / volume);
}

/// Prints errors and orders; true when the order of the last pair is >= 1.9 for U and p.
bool report_orders(const std::string& what, const std::vector<std::string>& labels, const std::vector<double>& eU, const std::vector<double>& ep) {
    bool ok = true;
    std::cout << what << "\n";
    for (std::size_t k = 0; k < eU.size(); ++k) {
        std::cout << "  " << labels[k] << "  |U| error " << eU[k] << "  p error " << ep[k];
        if (k > 0) {
            const double oU = std::log2(eU[k - 1] / eU[k]), op = std::log2(ep[k - 1] / ep[k]);
            std::cout << "  order U " << oU << "  p " << op;
            if (k + 1 == eU.size()) ok = oU >= 1.9 && op >= 1.9;
        }
        std::cout << "\n";
    }
    return ok;
}

}  // namespace

int main(int argc, char** argv) {
    const std::map<std::string, MeshKind> kinds{{"uniform", MeshKind::uniform}, {"smooth", MeshKind::smooth}, {"random", MeshKind::random}};
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--gauss-linear") {
            gauss_linear = true;
        } else if (a == "--no-taper") {
            taper_length = 0;
        } else {
            args.push_back(a);
        }
    }
    if (args.size() < 3 || !kinds.contains(args[1]) || (args[2] != "space" && args[2] != "time")) {
        std::cerr << "usage: taylor_green <scratch dir> uniform|smooth|random space|time [N for time] [ddt scheme] [--gauss-linear] [--no-taper]\n";
        return 2;
    }
    const fs::path work = args[0];
    const MeshKind kind = kinds.at(args[1]);
    const std::string study = args[2];
    const int time_mesh = args.size() > 3 ? std::stoi(args[3]) : 64;
    if (args.size() > 4) ddt_scheme = args[4];
    const std::string mesh_label = args[1] + (kind == MeshKind::random && taper_length == 0 ? ", untapered" : "") + " mesh, " +
                                   (gauss_linear ? "Gauss linear" : "skewCorrected") + " schemes";
    bool ok = true;
    std::cout.precision(4);
    try {
        if (study == "space") {
            nu = 0.05;
            std::vector<double> eU, ep;
            std::vector<std::string> labels;
            for (int n : {16, 32, 64}) {
                const fs::path dir = work / ("space-" + std::to_string(n));
                make_case(dir, n, end_time / 200, kind, 1234u + static_cast<unsigned>(n));
                const Solution s = run(dir);
                std::vector<Vec3> U(s.U.size());
                std::vector<scalar> p(s.p.size());
                double mean = 0, volume = 0;
                for (std::size_t i = 0; i < U.size(); ++i) {
                    U[i] = exact_U(s.centres[i], end_time);
                    p[i] = exact_p(s.centres[i], end_time);
                    mean += p[i] * s.volumes[i];
                    volume += s.volumes[i];
                }
                for (auto& v : p) v -= mean / volume;  // as from the solution
                eU.push_back(rms(s, U, true, p));
                ep.push_back(rms(s, U, false, p));
                labels.push_back("N = " + std::to_string(n));
            }
            ok = report_orders("space (" + mesh_label + ", nu = 0.05, dt = T/200, T = 1):", labels, eU, ep);
        } else {
            nu = 0.5;
            outer_correctors = 16;
            std::vector<Solution> s;
            for (int steps : {40, 80, 160, 320}) {
                const fs::path dir = work / ("time-" + std::to_string(steps));
                make_case(dir, time_mesh, end_time / steps, kind, 4321u);  // the same mesh for every dt
                s.push_back(run(dir));
            }
            std::vector<double> eU, ep;
            std::vector<std::string> labels;
            for (std::size_t k = 0; k + 1 < s.size(); ++k) {
                eU.push_back(rms(s[k], s[k + 1].U, true, s[k + 1].p));
                ep.push_back(rms(s[k], s[k + 1].U, false, s[k + 1].p));
                labels.push_back("dt = T/" + std::to_string(40 << k) + " - T/" + std::to_string(80 << k));
            }
            ok = report_orders("time (" + mesh_label + ", N = " + std::to_string(time_mesh) + ", nu = 0.5, " + ddt_scheme + "):", labels, eU, ep);
        }
    } catch (const std::exception& e) {
        std::cerr << "taylor_green: " << e.what() << "\n";
        return 1;
    }
    std::cout << (ok ? "PASS" : "FAIL") << ": observed order of the finest pair " << (ok ? ">=" : "below") << " 1.9\n";
    return ok ? 0 : 1;
}
