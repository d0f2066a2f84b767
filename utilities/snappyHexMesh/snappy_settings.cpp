#include "snappy_settings.hpp"

#include "froude/core/io/parser.hpp"
#include "froude/core/util/error.hpp"

namespace froude::snappy {

namespace {

/// patchInfo's type in `d` (or `fallback`).
std::string patch_type(const Dict* d, const std::string& fallback) {
    if (!d) return fallback;
    const Dict* info = d->sub_or_null("patchInfo");
    if (!info) return fallback;
    info->mark_all_read();  // inGroups and the like: carried by the type here
    return info->get<std::string>("type");
}

/// (min max) levels of a refinementSurfaces entry.
std::pair<int, int> levels(const Entry& e) {
    const auto v = e.get<std::vector<int>>();
    if (v.size() != 2 || v[0] < 0 || v[1] < v[0]) e.fail("a surface's levels are (min max) with 0 <= min <= max", "level (0 0);");
    return {v[0], v[1]};
}

[[noreturn]] void not_yet(const Entry& e, const std::string& what) {
    e.fail(what + " is not implemented in Froude's snappyHexMesh yet", "level 0 (refine with topoSet + refineMesh before snappyHexMesh, as the DTCHull tutorial does)");
}

}  // namespace

Settings read_settings(const Dict& dict, const std::filesystem::path& dir) {
    Settings s;
    s.castellated = dict.get_or<bool>("castellatedMesh", true);
    s.snap = dict.get_or<bool>("snap", true);
    s.add_layers = dict.get_or<bool>("addLayers", false);
    if (!s.castellated) dict.at("castellatedMesh").fail("snappyHexMesh without castellation is not implemented in Froude", "castellatedMesh true;");

    // geometry: every entry a surface; patchInfo there is read too (tutorials put it there).
    const Dict& geometry = dict.sub("geometry");
    std::vector<const Dict*> geometry_dicts;
    for (std::size_t i = 0; i < geometry.size(); ++i) {
        const Entry& e = geometry.entry(i);
        if (!e.is_dict()) e.fail("a geometry entry is a dictionary", "name { type triSurfaceMesh; ... }");
        s.geometry.push_back(make_searchable_surface(e.key(), e.dict(), dir));
        geometry_dicts.push_back(&e.dict());
    }

    const Dict& cast = dict.sub("castellatedMeshControls");
    s.max_global_cells = cast.get<label>("maxGlobalCells");
    for (const char* k : {"maxLocalCells", "minRefinementCells", "nCellsBetweenLevels", "allowFreeStandingZoneFaces"}) {
        if (const Entry* e = cast.find(k)) e->mark_read();
    }
    s.feature_angle = cast.get_or<scalar>("resolveFeatureAngle", 30.0);
    s.planar_angle = cast.get_or<scalar>("planarAngle", s.feature_angle);
    s.location_entry = &cast.at("locationInMesh");
    s.location_in_mesh = s.location_entry->get<Vec3>();
    if (const Entry* f = cast.find("features")) {
        for (const Dict& feature : read_dict_list(*f, "{ file \"name.eMesh\"; level 0; }")) {
            s.has_features = true;
            s.features.push_back(read_edge_mesh(dir / feature.get<std::string>("file")));
            const Entry& level = feature.at("level");
            if (level.get<int>() != 0) not_yet(level, "feature-edge refinement above level 0");
            if (const Entry* l = feature.find("levels")) not_yet(*l, "feature-edge refinement by distance");
        }
    }
    if (const Dict* regions = cast.sub_or_null("refinementRegions")) {
        for (std::size_t i = 0; i < regions->size(); ++i) not_yet(regions->entry(i), "refinementRegions");
    }
    const Dict& refinement = cast.sub("refinementSurfaces");
    for (std::size_t i = 0; i < refinement.size(); ++i) {
        const Entry& e = refinement.entry(i);
        std::size_t g = 0;
        while (g < s.geometry.size() && s.geometry[g]->name() != e.key()) ++g;
        if (g == s.geometry.size()) {
            std::vector<std::string> names;
            for (const auto& x : s.geometry) names.push_back(x->name());
            InputErrorInfo info;
            info.pos = e.pos();
            info.message = "refinementSurfaces names '" + e.key() + "', which is no surface of geometry";
            info.choices = names;
            throw InputError(std::move(info));
        }
        const Dict& d = e.dict();
        MeshedSurface m;
        m.surface = s.geometry[g].get();
        std::tie(m.min_level, m.max_level) = levels(d.at("level"));
        if (m.max_level > 0) not_yet(d.at("level"), "surface refinement above level 0");
        const std::string type = patch_type(&d, patch_type(geometry_dicts[g], "wall"));
        const auto& regions = m.surface->regions();
        const Dict* region_dicts = d.sub_or_null("regions");
        for (const std::string& r : regions) {
            // One region: the surface's name; several: surface_region (OpenFOAM's names).
            m.patch_names.push_back(regions.size() == 1 ? m.surface->name() : m.surface->name() + "_" + r);
            const Dict* rd = region_dicts ? region_dicts->sub_or_null(r) : nullptr;
            if (rd && rd->contains("level") && levels(rd->at("level")).second > 0) not_yet(rd->at("level"), "region refinement above level 0");
            m.patch_types.push_back(patch_type(rd, type));
        }
        for (const char* k : {"faceZone", "cellZone", "faceType", "cellZoneInside", "gapLevel"}) {
            if (const Entry* z = d.find(k)) z->fail("'" + std::string(k) + "' (zones from surfaces) is not implemented in Froude's snappyHexMesh yet");
        }
        s.surfaces.push_back(std::move(m));
    }
    if (s.surfaces.empty()) cast.at("refinementSurfaces").fail("no surface to mesh", "refinementSurfaces { name { level (0 0); } }");

    if (const Dict* d = dict.sub_or_null("snapControls")) {
        SnapControls& c = s.snap_controls;
        c.n_smooth_patch = d->get_or<int>("nSmoothPatch", c.n_smooth_patch);
        c.tolerance = d->get_or<double>("tolerance", c.tolerance);
        c.n_solve_iter = d->get_or<int>("nSolveIter", c.n_solve_iter);
        c.n_relax_iter = d->get_or<int>("nRelaxIter", c.n_relax_iter);
        c.n_feature_snap_iter = d->get_or<int>("nFeatureSnapIter", c.n_feature_snap_iter);
        c.implicit_feature_snap = d->get_or<bool>("implicitFeatureSnap", c.implicit_feature_snap);
        c.explicit_feature_snap = d->get_or<bool>("explicitFeatureSnap", c.explicit_feature_snap);
        for (const char* k : {"multiRegionFeatureSnap", "nSmoothInternal", "nFaceSplitInterval", "strictRegionSnap", "detectNearSurfacesSnap"}) {
            if (const Entry* e = d->find(k)) e->mark_read();
        }
    } else if (s.snap) {
        dict.at("snapControls");  // the missing-key error
    }
    if (const Dict* q = dict.sub_or_null("meshQualityControls")) s.quality = read_motion_quality(*q);
    else if (s.snap) dict.at("meshQualityControls");  // the missing-key error
    // Layers come in a later layer of issue 10.
    if (const Dict* d = dict.sub_or_null("addLayersControls")) d->mark_all_read();
    s.merge_tolerance = dict.get_or<scalar>("mergeTolerance", 1e-6);
    for (const char* k : {"debug", "writeFlags", "debugFlags", "outputFlags"}) {
        if (const Entry* e = dict.find(k)) e->mark_read();
    }
    return s;
}

}  // namespace froude::snappy
