#pragma once
// Small overset meshes for the unit tests: a 2-D channel background and a rotated component block,
// disjoint blocks of one blockMesh mesh overlapping in space, with their connectivity.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "froude/core/io/parser.hpp"
#include "froude/core/mesh/block_mesh.hpp"
#include "froude/overset/connectivity.hpp"

namespace froude::overset::test_grids {

/// A 2-D background [0,4]x[0,1] of nx x ny cells and a component block (cellZone "component")
/// [x0,x1]x[y0,y1] of mx x my cells, rotated by `angle` (radians) about its centre; the component's
/// sides are an overset patch, the background's top and bottom are walls. With `body`, the
/// component is a ring block around a square hole [bx0,bx1]x[by0,by1] whose sides are walls.
inline std::string channel_dict(int nx, int ny, int mx, int my, double angle, double x0 = 1.43, double x1 = 2.57, double y0 = 0.23, double y1 = 0.77) {
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    auto rot = [&](double x, double y) {
        const double dx = x - cx, dy = y - cy;
        return std::to_string(cx + std::cos(angle) * dx - std::sin(angle) * dy) + " " + std::to_string(cy + std::sin(angle) * dx + std::cos(angle) * dy);
    };
    std::string v = "vertices ((0 0 0) (4 0 0) (4 1 0) (0 1 0) (0 0 0.1) (4 0 0.1) (4 1 0.1) (0 1 0.1)";
    for (double z : {0.0, 0.1}) {
        v += " (" + rot(x0, y0) + " " + std::to_string(z) + ") (" + rot(x1, y0) + " " + std::to_string(z) + ") (" + rot(x1, y1) + " " +
             std::to_string(z) + ") (" + rot(x0, y1) + " " + std::to_string(z) + ")";
    }
    v += ");\n";
    return v + "blocks ( hex (0 1 2 3 4 5 6 7) (" + std::to_string(nx) + " " + std::to_string(ny) +
           " 1) simpleGrading (1 1 1) hex (8 9 10 11 12 13 14 15) component (" + std::to_string(mx) + " " + std::to_string(my) +
           " 1) simpleGrading (1 1 1) );\n"
           "boundary ( inlet { type patch; faces ((0 4 7 3)); } outlet { type patch; faces ((1 2 6 5)); }\n"
           "  walls { type wall; faces ((0 1 5 4) (3 7 6 2)); }\n"
           "  overset { type overset; faces ((8 12 15 11) (9 10 14 13) (8 9 13 12) (11 15 14 10)); }\n"
           "  frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7) (8 11 10 9) (12 13 14 15)); } );\n";
}

inline std::vector<scalar> zone_ids(const PolyMesh& mesh) {
    std::vector<scalar> z(static_cast<std::size_t>(mesh.n_cells()), 0.0);
    for (const Zone& zone : mesh.cell_zones())
        if (zone.name == "component" || zone.name == "componentB")
            for (const label c : zone.items) z[static_cast<std::size_t>(c)] = zone.name == "component" ? 1.0 : 2.0;
    return z;
}

struct Overset {
    PolyMesh mesh;
    ComponentGrids grids;
    std::shared_ptr<CellCoupling> coupling;
    ConnectivityReport report;
    Overset(const std::string& dict, ConnectivitySettings s)
        : mesh(block_mesh(parse_dictionary(dict, "blockMeshDict"))), grids(mesh, zone_ids(mesh), "zoneID") {
        Connectivity connectivity(grids, s);
        coupling = connectivity.update(report);
    }
};

}  // namespace froude::overset::test_grids
