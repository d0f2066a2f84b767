#include "level0_edge.hpp"

#include <algorithm>
#include <limits>

#include "froude/core/io/file_io.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/io/writer.hpp"

namespace froude::snappy {

scalar shortest_edge(const PolyMesh& mesh) {
    scalar best = std::numeric_limits<scalar>::max();
    const auto P = mesh.points();
    for (const auto& [a, b] : mesh_edges(mesh)) best = std::min(best, mag(P[static_cast<std::size_t>(a)] - P[static_cast<std::size_t>(b)]));
    return best;
}

std::optional<scalar> read_level0_edge(const std::filesystem::path& mesh_dir) {
    const auto file = mesh_dir / "level0Edge";
    if (!std::filesystem::exists(file)) return std::nullopt;
    const Dict d = read_dictionary(file);
    if (const Entry* e = d.find("dimensions")) e->mark_read();
    const Entry& v = d.at("value");
    const scalar x = v.get<scalar>();
    if (!(x > 0)) v.fail("the level-0 edge length is positive");
    return x;
}

void write_level0_edge(const std::filesystem::path& mesh_dir, scalar value) {
    write_file_atomic(mesh_dir / "level0Edge", foam_header({"uniformDimensionedScalarField", "level0Edge", "constant/polyMesh", false, ""}) +
                                                   "dimensions      [0 1 0 0 0 0 0];\n\nvalue           " + format_scalar(value, 15) + ";\n\n" + foam_footer());
}

}  // namespace froude::snappy
