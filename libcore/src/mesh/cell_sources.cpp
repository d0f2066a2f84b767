#include "froude/core/mesh/cell_sources.hpp"

#include "froude/core/io/token_cursor.hpp"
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
}

}  // namespace froude
