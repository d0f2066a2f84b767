#include "snappy_settings.hpp"

#include <cmath>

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

/// 1 + r + ... + r^(n-1): a stack's thickness in first layers.
scalar stack(scalar r, int n) {
    scalar sum = 0, term = 1;
    for (int i = 0; i < n; ++i, term *= r) sum += term;
    return sum;
}

/// The r in [1e-3, 1e3] with f(r) = target, f monotonic (bisection on log r).
template <class F> scalar solve_ratio(F f, scalar target) {
    scalar lo = std::log(1e-3), hi = std::log(1e3);
    const bool increasing = f(std::exp(hi)) > f(std::exp(lo));
    for (int it = 0; it < 200; ++it) {
        const scalar mid = 0.5 * (lo + hi);
        if ((f(std::exp(mid)) < target) == increasing) lo = mid;
        else hi = mid;
    }
    return std::exp(0.5 * (lo + hi));
}

/// A patch's layers from its own keys (`own`, may be null) over the global ones (`global`).
/// `how` gets the specification's name.
LayerSpec resolve_layers(const Dict* own, const Dict& global, std::string* how) {
    auto find = [&](const char* k) -> const Entry* {
        const Entry* e = own ? own->find(k) : nullptr;
        return e ? e : global.find(k);
    };
    LayerSpec l;
    if (own) {
        const Entry& n = own->at("nSurfaceLayers");
        l.n_layers = n.get<int>();
        if (l.n_layers < 0) n.fail("nSurfaceLayers is 0 or more");
    }
    const Entry* first = find("firstLayerThickness");
    const Entry* final = find("finalLayerThickness");
    const Entry* total = find("thickness");
    const Entry* ratio = find("expansionRatio");
    const Entry* min = find("minThickness");
    auto positive = [](const Entry* e) {
        const scalar v = e->get<scalar>();
        if (!(v > 0)) e->fail("a layer thickness or expansion ratio is positive");
        return v;
    };
    const int n = std::max(1, l.n_layers);
    std::string spec;
    if (first && ratio) {
        spec = "first layer and expansion ratio";
        l.first_thickness = positive(first);
        l.expansion_ratio = positive(ratio);
    } else if (first && final) {
        spec = "first and final layer";
        l.first_thickness = positive(first);
        l.expansion_ratio = n > 1 ? std::pow(positive(final) / l.first_thickness, 1.0 / (n - 1)) : 1;
    } else if (first && total) {
        spec = "first layer and overall thickness";
        l.first_thickness = positive(first);
        const scalar t = positive(total);
        if (t < l.first_thickness) total->fail("the overall thickness is at least the first layer's");
        l.expansion_ratio = n > 1 ? solve_ratio([&](scalar r) { return l.first_thickness * stack(r, n); }, t) : 1;
    } else if (final && ratio) {
        spec = "final layer and expansion ratio";
        l.expansion_ratio = positive(ratio);
        l.first_thickness = positive(final) / std::pow(l.expansion_ratio, n - 1);
    } else if (final && total) {
        spec = "final layer and overall thickness";
        const scalar f = positive(final), t = positive(total);
        if (t < f) total->fail("the overall thickness is at least the final layer's");
        l.expansion_ratio = n > 1 ? solve_ratio([&](scalar r) { return f * stack(r, n) / std::pow(r, n - 1); }, t) : 1;
        l.first_thickness = f / std::pow(l.expansion_ratio, n - 1);
    } else if (total && ratio) {
        spec = "overall thickness and expansion ratio";
        l.expansion_ratio = positive(ratio);
        l.first_thickness = positive(total) / stack(l.expansion_ratio, n);
    } else {
        const Entry& where = own && own->size() > 0 ? own->entry(0) : global.at("layers");
        where.fail("the layer thickness needs two of firstLayerThickness, finalLayerThickness, thickness and expansionRatio",
                   "finalLayerThickness 0.3; expansionRatio 1.2;");
    }
    l.total_thickness = l.first_thickness * stack(l.expansion_ratio, n);
    if (!min) global.at("minThickness");  // the missing-key error
    l.min_thickness = min->get<scalar>();
    if (l.min_thickness < 0) min->fail("minThickness is 0 or more");
    if (how) *how = spec;
    return l;
}

}  // namespace

LayerSpec layer_spec(const LayerControls& c, const std::string& patch) {
    const Dict* own = c.layers ? c.layers->sub_or_null(patch) : nullptr;
    if (!own) return LayerSpec{};
    return resolve_layers(own, *c.dict, nullptr);
}

Settings read_settings(const Dict& dict, const std::filesystem::path& dir) {
    Settings s;
    s.castellated = dict.get_or<bool>("castellatedMesh", true);
    s.snap = dict.get_or<bool>("snap", true);
    s.add_layers = dict.get_or<bool>("addLayers", false);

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
    if (const Dict* q = dict.sub_or_null("meshQualityControls")) {
        s.quality = read_motion_quality(*q);
        s.relaxed_quality = read_relaxed_motion_quality(*q);
    }
    else if (s.snap) dict.at("meshQualityControls");  // the missing-key error
    if (const Dict* d = dict.sub_or_null("addLayersControls"); d && s.add_layers) {
        LayerControls& c = s.layer_controls;
        c.dict = d;
        c.relative_sizes = d->get<bool>("relativeSizes");
        c.layers = &d->sub("layers");
        for (std::size_t i = 0; i < c.layers->size(); ++i) {
            const Entry& e = c.layers->entry(i);
            if (!e.is_dict()) e.fail("a layers entry is a dictionary", "hull { nSurfaceLayers 3; }");
            resolve_layers(&e.dict(), *d, &c.specification);  // checked now, before anything runs
        }
        c.feature_angle = d->get<scalar>("featureAngle");
        c.slip_feature_angle = d->get_or<scalar>("slipFeatureAngle", 0.5 * c.feature_angle);
        c.n_grow = d->get<int>("nGrow");
        c.n_relax_iter = d->get<int>("nRelaxIter");
        c.n_smooth_surface_normals = d->get<int>("nSmoothSurfaceNormals");
        c.n_smooth_normals = d->get<int>("nSmoothNormals");
        c.n_smooth_thickness = d->get<int>("nSmoothThickness");
        c.max_face_thickness_ratio = d->get<scalar>("maxFaceThicknessRatio");
        c.max_thickness_to_medial_ratio = d->get<scalar>("maxThicknessToMedialRatio");
        // minMedianAxisAngle: the name before OpenFOAM v1712, still read there.
        const Entry* medial = d->find("minMedialAxisAngle");
        if (!medial) medial = d->find("minMedianAxisAngle");
        c.min_medial_axis_angle = (medial ? *medial : d->at("minMedialAxisAngle")).get<scalar>();
        c.n_layer_iter = d->get<int>("nLayerIter");
        c.n_relaxed_iter = d->get_or<int>("nRelaxedIter", c.n_layer_iter);
        if (const Entry* e = d->find("nBufferCellsNoExtrude"); e && e->get<int>() != 0) {
            e->fail("nBufferCellsNoExtrude above 0 is not implemented in Froude's snappyHexMesh yet", "nBufferCellsNoExtrude 0;");
        }
        for (const char* k : {"meshShrinker", "nMedialAxisIter", "nSmoothDisplacement", "additionalReporting", "detectExtrusionIsland", "nOuterIter", "layerTerminationAngle"}) {
            if (const Entry* e = d->find(k)) e->mark_read();
        }
    } else if (s.add_layers) {
        dict.at("addLayersControls");  // the missing-key error
    } else if (d) {
        d->mark_all_read();
    }
    s.merge_tolerance = dict.get_or<scalar>("mergeTolerance", 1e-6);
    for (const char* k : {"debug", "writeFlags", "debugFlags", "outputFlags"}) {
        if (const Entry* e = dict.find(k)) e->mark_read();
    }
    return s;
}

}  // namespace froude::snappy
