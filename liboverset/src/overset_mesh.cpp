#include "froude/overset/overset_mesh.hpp"

#include "froude/core/field/calculated_field.hpp"
#include "froude/core/field/field_io.hpp"

namespace froude::overset {

namespace {

ConnectivitySettings read_settings(const Dict& fv_schemes, Log& log) {
    ConnectivitySettings s;
    const Dict* d = fv_schemes.sub_or_null("oversetInterpolation");
    if (!d) fv_schemes.fail("an overset case needs oversetInterpolation { method inverseDistance; } in system/fvSchemes");
    const std::string method = d->get_choice("method", {"inverseDistance", "leastSquares", "cellVolumeWeight"});
    if (method == "cellVolumeWeight") log.line("Overset: oversetInterpolation cellVolumeWeight is computed with inverse-distance weights");
    s.method = weight_method(method);
    s.n_layers = d->get_or<label>("nLayers", 2);
    if (s.n_layers < 1) d->at("nLayers").fail("a whole number of fringe layers of at least 1");
    s.hole_margin = d->get_or<scalar>("holeMargin", 0.0);
    if (s.hole_margin < 0) d->at("holeMargin").fail("a distance >= 0");
    s.max_orphans = d->get_or<label>("maxOrphans", 0);
    s.priority_holes = d->get_or<bool>("priorityHoles", true);
    // inverseDistance's search boxes of OpenFOAM: Froude's donor search needs none.
    for (const char* k : {"searchBox", "searchBoxDivisions", "holeLayers", "useLayer"}) (void)d->find(k);
    return s;
}

}  // namespace

bool OversetMesh::requested(Case& cs) {
    if (!cs.has_file("constant/dynamicMeshDict")) return false;
    const Entry* type = cs.dict("constant/dynamicMeshDict").find("dynamicFvMesh");
    return type && type->get<std::string>() == "dynamicOversetFvMesh";
}

std::unique_ptr<OversetMesh> OversetMesh::from_case(Case& cs, const PolyMesh& mesh, const BcRegistries& bcs,
                                                    const std::string& time_name, Log& log) {
    if (!requested(cs)) return nullptr;
    VolField<scalar> zone = vol_field_from_file<scalar>("zoneID", cs.dict(time_name + "/zoneID"), mesh, bcs);
    auto om = std::make_unique<OversetMesh>(mesh, zone.cells(), (cs.time_root() / time_name / "zoneID").string(),
                                            read_settings(cs.dict("system/fvSchemes"), log));
    om->zone_id_.emplace(std::move(zone));
    log.line("Overset: " + std::to_string(om->grids().n_zones()) + " component grids");
    return om;
}

OversetMesh::OversetMesh(const PolyMesh& mesh, std::span<const scalar> zone_id, const std::string& zone_source,
                         ConnectivitySettings settings)
    : grids_(mesh, zone_id, zone_source),
      connectivity_(grids_, settings),
      cell_types_(calculated_field<scalar>("cellTypes", mesh, std::vector<scalar>(static_cast<std::size_t>(mesh.n_cells()), 0.0))) {}

void OversetMesh::update(FvContext& fv, Log& log) {
    coupling_ = connectivity_.update(report_);
    auto v = cell_types_.cells();
    for (std::size_t c = 0; c < v.size(); ++c) v[c] = static_cast<scalar>(coupling_->types[c]);
    extrapolate_boundary(cell_types_);
    fv.set_cell_coupling(coupling_);
    log.line(report_.summary());
}

}  // namespace froude::overset
