// froude surfaceFeatureExtract: the feature edges of the surfaces named in
// system/surfaceFeatureExtractDict, as OpenFOAM's surfaceFeatureExtract, for snappyHexMesh:
//   DTC-scaled.stl                       // a file of constant/triSurface (.stl, .obj, maybe .gz)
//   {
//       extractionMethod extractFromSurface;
//       includedAngle    150;            // or extractFromSurfaceCoeffs { includedAngle 150; }
//       subsetFeatures { nonManifoldEdges yes; openEdges yes; insideBox (..) (..); outsideBox (..) (..); }
//       trimFeatures   { minElem 0; minLen 0; }
//       writeObj yes;                    // constant/extendedFeatureEdgeMesh/<name>_edgeMesh.obj
//   }
// writes constant/triSurface/<name>.eMesh (ASCII featureEdgeMesh).
#include <filesystem>
#include <iostream>

#include "froude/core/io/file_io.hpp"
#include "froude/core/io/run_context.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/mesh/surface_features.hpp"
#include "froude/core/mesh/tri_surface.hpp"
#include "froude/core/util/command_line.hpp"

namespace {

namespace fs = std::filesystem;
using namespace froude;

std::pair<Vec3, Vec3> read_box(const Entry& e) {
    const auto b = e.get<std::vector<Vec3>>();
    if (b.size() != 2) e.fail("a box is two points", "(xmin ymin zmin) (xmax ymax zmax)");
    for (int k = 0; k < 3; ++k) {
        if (b[0][k] > b[1][k]) e.fail("a box's first corner must be its minimum in every direction", "(xmin ymin zmin) (xmax ymax zmax)");
    }
    return {b[0], b[1]};
}

/// The surface's name without extensions: DTC-scaled.stl.gz -> DTC-scaled.
std::string base_name(const std::string& file) {
    fs::path p(file);
    if (p.extension() == ".gz") p = p.stem();
    return p.stem().string();
}

}  // namespace

int main(int argc, char** argv) {
    return froude::run_tool([&] {
        auto ctx = froude::RunContext::from_command_line(
            argc, argv, "surfaceFeatureExtract", "Feature edges of surfaces (system/surfaceFeatureExtractDict) for snappyHexMesh, as OpenFOAM's surfaceFeatureExtract.",
            [](froude::CommandLine& cl) { cl.option("dict", "FILE", "dictionary to read (default: system/surfaceFeatureExtractDict)"); });
        if (ctx.help_requested()) return 0;
        froude::Case& run = ctx.case_dir();
        const std::string dict_path = ctx.args().value("dict").value_or("system/surfaceFeatureExtractDict");
        const froude::Dict& dict = run.dict(dict_path);
        std::cout << "Note: Feature line extraction only valid on closed manifold surfaces\n\nReading " << dict_path << "\n\n";
        struct Output {
            fs::path emesh, obj;
            std::string text, obj_text;
        };
        std::vector<Output> outputs;
        for (std::size_t i = 0; i < dict.size(); ++i) {
            const froude::Entry& e = dict.entry(i);
            if (e.key() == "FoamFile" || !e.is_dict()) continue;
            e.mark_read();
            const froude::Dict& d = e.dict();
            const std::string method = d.get_choice_or("extractionMethod", {"extractFromSurface", "extractFromFile"}, "extractFromSurface");
            if (method == "extractFromFile") d.at("extractionMethod").fail("extractFromFile is not implemented in Froude yet", "extractionMethod extractFromSurface;");
            froude::FeatureSettings settings;
            const froude::Dict* coeffs = d.sub_or_null("extractFromSurfaceCoeffs");
            const froude::Dict& angle_dict = coeffs && coeffs->contains("includedAngle") ? *coeffs : d;
            const froude::Entry& angle = angle_dict.at("includedAngle");
            settings.included_angle = angle.get<double>();
            if (settings.included_angle < 0 || settings.included_angle > 180) angle.fail("out of range", "0 <= includedAngle <= 180 (degrees)");
            if (const froude::Entry* g = d.find("geometricTestOnly")) (void)g->get<bool>();
            if (const froude::Dict* sub = d.sub_or_null("subsetFeatures")) {
                settings.non_manifold_edges = sub->get_or<bool>("nonManifoldEdges", true);
                settings.open_edges = sub->get_or<bool>("openEdges", true);
                if (const froude::Entry* b = sub->find("insideBox")) settings.inside_box = read_box(*b);
                if (const froude::Entry* b = sub->find("outsideBox")) settings.outside_box = read_box(*b);
            }
            if (const froude::Dict* trim = d.sub_or_null("trimFeatures")) {
                settings.min_elem = trim->get_or<froude::label>("minElem", 0);
                settings.min_len = trim->get_or<double>("minLen", 0.0);
            }
            const bool write_obj = d.get_or<bool>("writeObj", false);
            if (const froude::Entry* v = d.find("writeVTK"); v && v->get<bool>()) std::cout << "Note: writeVTK is not supported; writeObj writes the edges for viewing\n";

            const fs::path file = run.root() / "constant" / "triSurface" / e.key();
            const froude::TriSurface surface = froude::read_tri_surface(file);
            const std::string name = base_name(e.key());
            froude::Vec3 lo = surface.points.front(), hi = lo;
            for (const froude::Vec3& x : surface.points) {
                for (int k = 0; k < 3; ++k) {
                    lo[k] = std::min(lo[k], x[k]);
                    hi[k] = std::max(hi[k], x[k]);
                }
            }
            std::cout << "Surfaces     : " << e.key() << "\nOutput       : " << name << "\n\nStatistics:\nTriangles    : " << surface.triangles.size()
                      << " in " << surface.region_names.size() << " region(s)\nVertices     : " << surface.points.size()
                      << "\nBounding Box : " << froude::format_vector(lo) << " " << froude::format_vector(hi) << "\n\nConstructing feature set from included angle " << settings.included_angle << "\n\n";
            const froude::FeatureEdges f = froude::extract_feature_edges(surface, settings);
            using K = froude::FeatureKind;
            const froude::label special = f.convex_points + f.concave_points + f.mixed_points;
            std::cout << "Feature set:\n    points : " << f.points.size() << "\n    of which\n        convex             : " << f.convex_points
                      << "\n        concave            : " << f.concave_points << "\n        mixed              : " << f.mixed_points
                      << "\n        non-feature        : " << static_cast<froude::label>(f.points.size()) - special << "\n    edges  : " << f.edges.size()
                      << "\n    of which\n        region edges       : " << f.region_edges << "\n        external edges     : " << f.count(K::external)
                      << "\n        internal edges     : " << f.count(K::internal) << "\n        flat edges         : " << f.count(K::flat)
                      << "\n        open edges         : " << f.count(K::open) << "\n        multiply connected : " << f.count(K::multiple) << "\n\n";
            Output out;
            out.emesh = run.root() / "constant" / "triSurface" / (name + ".eMesh");
            out.text = froude::edge_mesh_text(f, name + ".eMesh");
            if (write_obj) {
                out.obj = run.root() / "constant" / "extendedFeatureEdgeMesh" / (name + "_edgeMesh.obj");
                out.obj_text = froude::edge_mesh_obj(f);
            }
            outputs.push_back(std::move(out));
        }
        if (outputs.empty()) froude::throw_file_error((run.root() / dict_path).string(), "names no surface", "a sub-dictionary per surface: name.stl { includedAngle 150; }");
        ctx.check_inputs();
        for (const Output& o : outputs) {
            std::cout << "Writing featureEdgeMesh to \"" << o.emesh.string() << "\"\n";
            froude::write_file_atomic(o.emesh, o.text);
            if (!o.obj.empty()) {
                fs::create_directories(o.obj.parent_path());
                std::cout << "Writing the edges to \"" << o.obj.string() << "\"\n";
                froude::write_file_atomic(o.obj, o.obj_text);
            }
        }
        return ctx.finish();
    });
}
