#include "froude/vof/sources/absorption_zone.hpp"

#include "froude/core/io/writer.hpp"

namespace froude::vof {

namespace {

std::string text(const Vec3& v) { return "(" + format_scalar(v[0], 6) + " " + format_scalar(v[1], 6) + " " + format_scalar(v[2], 6) + ")"; }

}  // namespace

AbsorptionZone::AbsorptionZone(const Dict& dict, const PolyMesh& mesh, const Communicator& comm)
    : length_(dict.get<scalar>("length")), cells_(select(dict, mesh, comm, xi_)) {}

CellSelection AbsorptionZone::select(const Dict& dict, const PolyMesh& mesh, const Communicator& comm, std::vector<scalar>& xi) {
    const auto origin = dict.get<Vec3>("origin");
    auto direction = dict.get<Vec3>("direction");
    const auto length = dict.get<scalar>("length");
    if (!(mag(direction) > 0)) dict.at("direction").fail("the direction has no length", "a vector pointing from the zone's inner edge to the boundary");
    if (!(length > 0)) dict.at("length").fail("the length must be positive", "a length > 0 (m)");
    direction = (1.0 / mag(direction)) * direction;
    std::vector<label> cells;
    const auto centres = mesh.cell_centres();
    for (label c = 0; c < mesh.n_cells(); ++c) {
        const scalar s = dot(centres[static_cast<std::size_t>(c)] - origin, direction) / length;
        if (s > 0 && s <= 1) {
            cells.push_back(c);
            xi.push_back(s);
        }
    }
    return CellSelection(std::move(cells),
                         "slab from " + text(origin) + " along " + text(direction) + " over " + format_scalar(length, 6) + " m",
                         dict.at("origin"), mesh, comm);
}

}  // namespace froude::vof
