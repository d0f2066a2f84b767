#include "froude/core/mesh/surface_side.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include "froude/core/util/error.hpp"

namespace froude {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
}  // namespace

struct SurfaceSide::Impl {
    Mesh mesh;
    std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> side;
};

SurfaceSide::SurfaceSide(const TriSurface& surface, const std::string& what) : impl_(std::make_unique<Impl>()) {
    namespace PMP = CGAL::Polygon_mesh_processing;
    std::vector<Point> points;
    points.reserve(surface.points.size());
    for (const Vec3& p : surface.points) points.emplace_back(p[0], p[1], p[2]);
    std::vector<std::vector<std::size_t>> polygons;
    polygons.reserve(surface.triangles.size());
    for (const auto& t : surface.triangles) {
        polygons.push_back({static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2])});
    }
    // Orientation made consistent first (STL files often mix it); non-manifold spots are split.
    PMP::orient_polygon_soup(points, polygons);
    PMP::polygon_soup_to_polygon_mesh(points, polygons, impl_->mesh);
    if (!CGAL::is_closed(impl_->mesh)) {
        std::size_t open_edges = 0;
        for (const auto h : impl_->mesh.halfedges()) open_edges += impl_->mesh.is_border(h) ? 1 : 0;
        InputErrorInfo info;
        info.pos = {what, 0, 0};
        info.message = "the surface is not closed (" + std::to_string(open_edges) + " edges belong to one triangle only): it has no inside";
        info.expected = "a closed, watertight STL surface";
        throw InputError(std::move(info));
    }
    impl_->side = std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, Kernel>>(impl_->mesh);
}

SurfaceSide::~SurfaceSide() = default;

Side SurfaceSide::side(const Vec3& x) const {
    switch ((*impl_->side)(Point(x[0], x[1], x[2]))) {
        case CGAL::ON_BOUNDED_SIDE: return Side::inside;
        case CGAL::ON_UNBOUNDED_SIDE: return Side::outside;
        default: return Side::on;
    }
}

}  // namespace froude
