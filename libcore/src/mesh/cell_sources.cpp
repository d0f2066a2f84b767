#include "froude/core/mesh/cell_sources.hpp"

#include <algorithm>
#include <filesystem>

#include "froude/core/io/token_cursor.hpp"
#include "froude/core/mesh/surface_side.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

std::vector<label> CellSource::select(const PolyMesh& mesh) const {
    std::vector<label> cells;
    const auto C = mesh.cell_centres();
    for (std::size_t c = 0; c < C.size(); ++c) {
        if (contains(C[c])) cells.push_back(static_cast<label>(c));
    }
    return cells;
}

std::vector<scalar> CellSource::volume_fractions(const PolyMesh& mesh) const {
    const std::vector<HalfSpace> region = half_spaces();
    FROUDE_REQUIRE(!region.empty(), "volume fractions need a convex region");
    const auto offsets = mesh.cell_face_offsets();
    const auto faces = mesh.cell_face_labels();
    const auto pts = mesh.points();
    std::vector<scalar> fraction(static_cast<std::size_t>(mesh.n_cells()), 0.0);
    for (std::size_t c = 0; c < fraction.size(); ++c) {
        // Whole cells in or out by their points; only the cut ones are clipped.
        bool all_in = true, all_out_of_one = false;
        for (const HalfSpace& h : region) {
            bool any_in = false;
            for (label k = offsets[c]; k < offsets[c + 1]; ++k) {
                for (const label p : mesh.face(faces[static_cast<std::size_t>(k)])) {
                    const bool in = dot(h.normal, pts[static_cast<std::size_t>(p)]) <= h.offset;
                    any_in = any_in || in;
                    all_in = all_in && in;
                }
            }
            if (!any_in) all_out_of_one = true;
        }
        if (all_out_of_one) continue;
        fraction[c] = all_in ? 1.0 : std::min(1.0, clipped_volume(mesh, static_cast<label>(c), region) / mesh.cell_volumes()[c]);
    }
    return fraction;
}

namespace {

/// Positive `key` of `d` (a length).
scalar positive(const Dict& d, const std::string& key) {
    const Entry& e = d.at(key);
    const scalar r = e.get<scalar>();
    if (!(r > 0)) e.fail("must be positive", key + " > 0 (m)");
    return r;
}

class BoxToCell final : public CellSource {
public:
    explicit BoxToCell(const Dict& d) {
        const Entry* e = d.find("box");
        const Entry* list = d.find("boxes");
        if (!e && !list) d.at("box");  // the missing-key error
        if (e && list) list->fail("give either 'box' or 'boxes', not both", "box (min) (max);  or  boxes ((min) (max) ...);");
        const Entry& src = e ? *e : *list;
        TokenCursor cur(src.tokens(), src);
        const bool many = list != nullptr;
        if (many) cur.expect_punct('(');
        do {
            const Vec3 lo = cur.read_value<Vec3>(), hi = cur.read_value<Vec3>();
            for (int k = 0; k < 3; ++k) {
                if (lo[k] > hi[k]) src.fail("a box's first corner must be its minimum in every direction", "box (xmin ymin zmin) (xmax ymax zmax)");
            }
            boxes_.push_back({lo, hi});
        } while (many && !cur.accept_punct(')'));
        cur.expect_end();
    }
    std::vector<HalfSpace> half_spaces() const override {
        if (boxes_.size() != 1) return {};
        const auto& [lo, hi] = boxes_.front();
        std::vector<HalfSpace> h;
        for (int k = 0; k < 3; ++k) {
            Vec3 n{};
            n[k] = 1;
            h.push_back({n, hi[k]});
            h.push_back({n * -1.0, -lo[k]});
        }
        return h;
    }
    bool contains(const Vec3& x) const override {
        for (const auto& [lo, hi] : boxes_) {
            if (x[0] >= lo[0] && x[0] <= hi[0] && x[1] >= lo[1] && x[1] <= hi[1] && x[2] >= lo[2] && x[2] <= hi[2]) return true;
        }
        return false;
    }

private:
    std::vector<std::pair<Vec3, Vec3>> boxes_;
};

class CylinderToCell final : public CellSource {
public:
    explicit CylinderToCell(const Dict& d) : p1_(d.get<Vec3>("p1")), p2_(d.get<Vec3>("p2")), radius_(positive(d, "radius")) {
        if (!(mag_sqr(p2_ - p1_) > 0)) d.at("p2").fail("the axis end points coincide", "p2 different from p1");
    }
    bool contains(const Vec3& x) const override {
        const Vec3 axis = p2_ - p1_;
        const scalar t = dot(x - p1_, axis) / mag_sqr(axis);
        if (t < 0 || t > 1) return false;
        return mag_sqr(x - p1_ - t * axis) <= radius_ * radius_;
    }

private:
    Vec3 p1_, p2_;
    scalar radius_;
};

class SphereToCell final : public CellSource {
public:
    explicit SphereToCell(const Dict& d) : centre_(d.get<Vec3>("centre")), radius_(positive(d, "radius")) {}
    bool contains(const Vec3& x) const override { return mag_sqr(x - centre_) <= radius_ * radius_; }

private:
    Vec3 centre_;
    scalar radius_;
};

/// surfaceToCell: cells by the side of a closed STL surface their points lie on. A cell is inside
/// when all its points are inside (or on) the surface, outside when all are outside (or on), cut
/// otherwise; the side holding outsidePoints is the outside (so a surface may enclose either).
/// `file` is relative to the case directory (or starts with $FOAM_CASE or <case>).
class SurfaceToCell final : public CellSource {
public:
    explicit SurfaceToCell(const Dict& d)
        : include_inside_(d.get<bool>("includeInside")), include_outside_(d.get<bool>("includeOutside")), include_cut_(d.get<bool>("includeCut")) {
        const Entry& file = d.at("file");
        std::string name = file.get<std::string>();
        for (const char* prefix : {"$FOAM_CASE/", "<case>/"}) {
            if (name.starts_with(prefix)) name = name.substr(std::string(prefix).size());
        }
        std::filesystem::path path(name);
        if (path.is_relative()) {
            // The dictionary is <case>/system/<dict>: the case directory is two levels up.
            const std::filesystem::path dict_file(d.top().pos().file);
            path = dict_file.parent_path().parent_path() / path;
        }
        if (!std::filesystem::exists(path)) file.fail("no surface file " + path.string(), "an STL file, relative to the case directory");
        surface_ = std::make_unique<SurfaceSide>(read_tri_surface(path), path.string());
        const Entry& outside = d.at("outsidePoints");
        TokenCursor cur(outside.tokens(), outside);
        cur.expect_punct('(');
        int in = 0, out = 0;
        while (!cur.accept_punct(')')) {
            const Side s = surface_->side(cur.read_value<Vec3>());
            if (s == Side::on) outside.fail("an outside point lies on the surface", "points off the surface, on its outside");
            (s == Side::inside ? in : out) += 1;
        }
        cur.expect_end();
        if (in + out == 0) outside.fail("no outside points", "outsidePoints ((x y z) ...);");
        if (in > 0 && out > 0) outside.fail("outside points on both sides of the surface", "points on one side only: the one to call outside");
        flipped_ = in > 0;
        if (const Entry* e = d.find("nearDistance"); e && e->get<scalar>() > 0) e->fail("selecting cells near the surface is not available yet", "nearDistance -1");
        if (const Entry* e = d.find("curvature"); e && e->get<scalar>() > -1) e->fail("selecting cells by surface curvature is not available yet", "curvature -100");
        d.get_or<bool>("useSurfaceOrientation", false);
    }
    bool contains(const Vec3& x) const override {
        const Side s = surface_->side(x);
        const bool inside = s == Side::on || ((s == Side::inside) != flipped_);
        return inside ? include_inside_ : include_outside_;
    }
    std::vector<label> select(const PolyMesh& mesh) const override {
        const auto pts = mesh.points();
        std::vector<signed char> side(pts.size());  // +1 inside, -1 outside, 0 on
        for (std::size_t p = 0; p < pts.size(); ++p) {
            const Side s = surface_->side(pts[p]);
            side[p] = s == Side::on ? 0 : ((s == Side::inside) != flipped_ ? 1 : -1);
        }
        const auto offsets = mesh.cell_face_offsets();
        const auto faces = mesh.cell_face_labels();
        std::vector<label> cells;
        for (std::size_t c = 0; c + 1 < offsets.size(); ++c) {
            bool any_in = false, any_out = false;
            for (label k = offsets[c]; k < offsets[c + 1]; ++k) {
                for (const label p : mesh.face(faces[static_cast<std::size_t>(k)])) {
                    any_in = any_in || side[static_cast<std::size_t>(p)] > 0;
                    any_out = any_out || side[static_cast<std::size_t>(p)] < 0;
                }
            }
            const bool take = any_in && any_out ? include_cut_ : any_out ? include_outside_ : include_inside_;
            if (take) cells.push_back(static_cast<label>(c));
        }
        return cells;
    }

private:
    std::unique_ptr<SurfaceSide> surface_;
    bool include_inside_, include_outside_, include_cut_;
    bool flipped_ = false;  ///< the outside points lie in the surface's bounded region
};

/// Sources that select by the mesh's topology, not by a region of space.
class TopologicalSource : public CellSource {
public:
    bool contains(const Vec3&) const override { throw ContractError("this cell source selects by mesh topology, not by position"); }
};

/// The connected parts of the mesh (through internal faces) holding the cells nearest the points.
class RegionToCell final : public TopologicalSource {
public:
    explicit RegionToCell(const Dict& d) : points_(d.get<std::vector<Vec3>>("insidePoints")) {
        if (points_.empty()) d.at("insidePoints").fail("no points", "insidePoints ((x y z) ...);");
        if (const Entry* e = d.find("nErode"); e && e->get<label>() != 0) e->fail("eroding the region is not available", "nErode 0");
        if (const Entry* e = d.find("set")) e->fail("restricting the region to a set is not available (Froude has no cellSets)", "no set entry");
    }
    std::vector<label> select(const PolyMesh& mesh) const override {
        const auto C = mesh.cell_centres();
        const auto own = mesh.owner();
        const auto nei = mesh.neighbour();
        const auto off = mesh.cell_face_offsets();
        const auto faces = mesh.cell_face_labels();
        std::vector<char> in(C.size(), 0);
        std::vector<label> front;
        for (const Vec3& x : points_) {
            std::size_t best = 0;
            for (std::size_t c = 1; c < C.size(); ++c)
                if (mag(C[c] - x) < mag(C[best] - x)) best = c;
            if (!C.empty() && !in[best]) {
                in[best] = 1;
                front.push_back(static_cast<label>(best));
            }
        }
        while (!front.empty()) {
            const auto c = static_cast<std::size_t>(front.back());
            front.pop_back();
            for (label k = off[c]; k < off[c + 1]; ++k) {
                const auto f = static_cast<std::size_t>(faces[static_cast<std::size_t>(k)]);
                if (f >= nei.size()) continue;
                const auto other = static_cast<std::size_t>(own[f] == static_cast<label>(c) ? nei[f] : own[f]);
                if (in[other]) continue;
                in[other] = 1;
                front.push_back(static_cast<label>(other));
            }
        }
        std::vector<label> cells;
        for (std::size_t c = 0; c < in.size(); ++c)
            if (in[c]) cells.push_back(static_cast<label>(c));
        return cells;
    }

private:
    std::vector<Vec3> points_;
};

/// The cells of named cellZones (blockMesh's block zone names, constant/polyMesh/cellZones).
class ZoneToCell final : public TopologicalSource {
public:
    explicit ZoneToCell(const Dict& d) {
        if (const Entry* e = d.find("zones")) names_ = e->get<std::vector<std::string>>();
        else if (const Entry* z = d.find("zone")) names_ = {z->get<std::string>()};
        else names_ = {d.at("name").get<std::string>()};  // OpenFOAM's older key
        where_ = d.find("zones") ? d.find("zones") : d.find("zone") ? d.find("zone") : d.find("name");
    }
    std::vector<label> select(const PolyMesh& mesh) const override {
        std::vector<char> in(static_cast<std::size_t>(mesh.n_cells()), 0);
        std::vector<std::string> known;
        for (const Zone& z : mesh.cell_zones()) known.push_back(z.name);
        for (const std::string& name : names_) {
            const auto it = std::find(known.begin(), known.end(), name);
            if (it == known.end()) where_->fail("no cellZone '" + name + "' in the mesh", "the name of a cellZone", known);
            for (const label c : mesh.cell_zones()[static_cast<std::size_t>(it - known.begin())].items) in[static_cast<std::size_t>(c)] = 1;
        }
        std::vector<label> cells;
        for (std::size_t c = 0; c < in.size(); ++c)
            if (in[c]) cells.push_back(static_cast<label>(c));
        return cells;
    }

private:
    std::vector<std::string> names_;
    const Entry* where_ = nullptr;
};

}  // namespace

void register_cell_sources(CellSourceRegistry& r) {
    r.add("boxToCell", [](const Dict& d) -> std::unique_ptr<CellSource> { return std::make_unique<BoxToCell>(d); },
          ParamSchema("boxToCell", "cells whose centres lie in an axis-aligned box: `box (min) (max);` or `boxes ((min) (max) ...);`"));
    r.add("cylinderToCell", [](const Dict& d) -> std::unique_ptr<CellSource> { return std::make_unique<CylinderToCell>(d); },
          ParamSchema("cylinderToCell", "cells whose centres lie in the finite cylinder on the axis p1-p2")
              .required("p1", ParamKind::vector3, "axis start", "m")
              .required("p2", ParamKind::vector3, "axis end", "m")
              .required("radius", ParamKind::number, "radius", "m"));
    r.add("sphereToCell", [](const Dict& d) -> std::unique_ptr<CellSource> { return std::make_unique<SphereToCell>(d); },
          ParamSchema("sphereToCell", "cells whose centres lie in the sphere")
              .required("centre", ParamKind::vector3, "centre", "m")
              .required("radius", ParamKind::number, "radius", "m"));
    r.add("regionToCell", [](const Dict& d) -> std::unique_ptr<CellSource> { return std::make_unique<RegionToCell>(d); },
          ParamSchema("regionToCell", "the connected parts of the mesh holding the cells nearest the points (one component grid of an overset mesh)")
              .required("insidePoints", ParamKind::vector_list, "a point in each part", "m")
              .optional("nErode", ParamKind::integer, "0", "(not available: 0)"));
    r.add("zoneToCell", [](const Dict& d) -> std::unique_ptr<CellSource> { return std::make_unique<ZoneToCell>(d); },
          ParamSchema("zoneToCell", "the cells of named cellZones (blockMesh's block zone names)")
              .optional("zone", ParamKind::word, "", "one cellZone")
              .optional("zones", ParamKind::word, "", "several cellZones: (a b ...)")
              .optional("name", ParamKind::word, "", "one cellZone (OpenFOAM's older key)"));
    r.add("surfaceToCell", [](const Dict& d) -> std::unique_ptr<CellSource> { return std::make_unique<SurfaceToCell>(d); },
          ParamSchema("surfaceToCell", "cells inside, outside or cut by a closed STL surface (by their points)")
              .required("file", ParamKind::word, "the STL file, relative to the case directory")
              .required("outsidePoints", ParamKind::vector_list, "points on the side called outside", "m")
              .required("includeInside", ParamKind::switch_value, "select the cells inside")
              .required("includeOutside", ParamKind::switch_value, "select the cells outside")
              .required("includeCut", ParamKind::switch_value, "select the cells the surface cuts")
              .optional("nearDistance", ParamKind::number, "-1", "(not available: -1)")
              .optional("curvature", ParamKind::number, "-100", "(not available: -100)")
              .optional("useSurfaceOrientation", ParamKind::switch_value, "no", "(the side is found geometrically)"));
}

}  // namespace froude
