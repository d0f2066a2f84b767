#include "froude/core/mesh/searchable_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "froude/core/mesh/tri_surface.hpp"
#include "froude/core/mesh/triangle_search.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

std::optional<SurfaceHit> SearchableSurface::first_hit(const Vec3& a, const Vec3& b) const {
    auto hits = all_hits(a, b);
    if (hits.empty()) return std::nullopt;
    return hits.front();
}

namespace {

Vec3 unit(const Vec3& v) {
    const scalar m = mag(v);
    return m > 0 ? v / m : v;
}

class TriSurfaceMesh final : public SearchableSurface {
public:
    TriSurfaceMesh(const std::string& key, const Dict& d, const std::filesystem::path& dir) : file_((dir / key).string()) {
        surface_ = read_tri_surface(dir / key);
        std::filesystem::path p(key);
        if (p.extension() == ".gz") p = p.stem();
        name_ = d.get_or<std::string>("name", p.stem().string());
        regions_ = surface_.region_names;
        if (const Dict* r = d.sub_or_null("regions")) {
            for (std::size_t i = 0; i < r->size(); ++i) {
                const Entry& e = r->entry(i);
                const auto it = std::find(regions_.begin(), regions_.end(), e.key());
                if (it == regions_.end()) e.fail("the surface has no region '" + e.key() + "'", "one of its regions (the STL solids, OBJ groups)");
                *it = e.dict().get<std::string>("name");
            }
        }
        std::vector<std::array<Vec3, 3>> tris;
        tris.reserve(surface_.triangles.size());
        scalar volume = 0;
        for (const auto& t : surface_.triangles) {
            tris.push_back({surface_.points[static_cast<std::size_t>(t[0])], surface_.points[static_cast<std::size_t>(t[1])], surface_.points[static_cast<std::size_t>(t[2])]});
            volume += dot(tris.back()[0], cross(tris.back()[1] - tris.back()[0], tris.back()[2] - tris.back()[0])) / 6;
        }
        outward_ = volume < 0 ? -1 : 1;
        search_ = std::make_unique<TriangleSearch>(tris);
        lo_ = hi_ = surface_.points.front();
        for (const Vec3& x : surface_.points) {
            for (int k = 0; k < 3; ++k) {
                lo_[k] = std::min(lo_[k], x[k]);
                hi_[k] = std::max(hi_[k], x[k]);
            }
        }
    }
    std::string type() const override { return "triSurfaceMesh"; }
    std::vector<SurfaceHit> all_hits(const Vec3& a, const Vec3& b) const override {
        std::vector<SurfaceHit> out;
        for (const TriangleHit& h : search_->all_hits(a, b)) out.push_back(hit(h));
        return out;
    }
    SurfaceHit nearest(const Vec3& x) const override { return hit(*search_->nearest(x)); }
    Side side(const Vec3& x) const override {
        if (!side_) side_ = std::make_unique<SurfaceSide>(surface_, file_);
        return side_->side(x);
    }
    std::pair<Vec3, Vec3> bounds() const override { return {lo_, hi_}; }
    const TriSurface& surface() const { return surface_; }

private:
    SurfaceHit hit(const TriangleHit& h) const {
        const auto& t = surface_.triangles[static_cast<std::size_t>(h.triangle)];
        const auto& P = surface_.points;
        const Vec3 n = cross(P[static_cast<std::size_t>(t[1])] - P[static_cast<std::size_t>(t[0])], P[static_cast<std::size_t>(t[2])] - P[static_cast<std::size_t>(t[0])]);
        return {h.point, surface_.regions[static_cast<std::size_t>(h.triangle)], outward_ * unit(n), h.t};
    }
    std::string file_;
    TriSurface surface_;
    scalar outward_ = 1;
    std::unique_ptr<TriangleSearch> search_;
    mutable std::unique_ptr<SurfaceSide> side_;
    Vec3 lo_, hi_;
};

/// Analytic shapes: one region.
class Analytic : public SearchableSurface {
protected:
    explicit Analytic(const std::string& key, const Dict& d) {
        name_ = d.get_or<std::string>("name", key);
        regions_ = {"region0"};
    }
};

class SearchableBox final : public Analytic {
public:
    SearchableBox(const std::string& key, const Dict& d) : Analytic(key, d), lo_(d.get<Vec3>("min")), hi_(d.get<Vec3>("max")) {
        for (int k = 0; k < 3; ++k) {
            if (!(lo_[k] < hi_[k])) d.at("max").fail("max must exceed min in every direction", "min (x0 y0 z0); max (x1 y1 z1); x0 < x1 ...");
        }
    }
    std::string type() const override { return "searchableBox"; }
    std::vector<SurfaceHit> all_hits(const Vec3& a, const Vec3& b) const override {
        // Crossings of the six planes inside the box's faces.
        std::vector<SurfaceHit> out;
        const Vec3 d = b - a;
        for (int k = 0; k < 3; ++k) {
            if (d[k] == 0) continue;
            for (const int side : {0, 1}) {
                const scalar plane = side ? hi_[k] : lo_[k];
                const scalar t = (plane - a[k]) / d[k];
                if (t < 0 || t > 1) continue;
                const Vec3 x = a + t * d;
                bool on_face = true;
                for (int j = 0; j < 3; ++j) {
                    if (j != k && (x[j] < lo_[j] || x[j] > hi_[j])) on_face = false;
                }
                if (!on_face) continue;
                Vec3 n{};
                n[k] = side ? 1 : -1;
                out.push_back({x, 0, n, t});
            }
        }
        std::sort(out.begin(), out.end(), [](const SurfaceHit& p, const SurfaceHit& q) { return p.t < q.t; });
        return out;
    }
    SurfaceHit nearest(const Vec3& x) const override {
        Vec3 c = x;
        bool inside = true;
        for (int k = 0; k < 3; ++k) {
            if (x[k] < lo_[k] || x[k] > hi_[k]) inside = false;
            c[k] = std::clamp(x[k], lo_[k], hi_[k]);
        }
        int best_k = 0, best_side = 0;
        scalar best = std::numeric_limits<scalar>::max();
        for (int k = 0; k < 3; ++k) {
            for (const int side : {0, 1}) {
                const scalar dist = std::abs(x[k] - (side ? hi_[k] : lo_[k]));
                if (dist < best) {
                    best = dist;
                    best_k = k;
                    best_side = side;
                }
            }
        }
        if (inside) c[best_k] = best_side ? hi_[best_k] : lo_[best_k];
        Vec3 n{};
        if (inside) {
            n[best_k] = best_side ? 1 : -1;
        } else {
            n = unit(x - c);
        }
        return {c, 0, n, mag(x - c)};
    }
    Side side(const Vec3& x) const override {
        bool on = false;
        for (int k = 0; k < 3; ++k) {
            if (x[k] < lo_[k] || x[k] > hi_[k]) return Side::outside;
            on = on || x[k] == lo_[k] || x[k] == hi_[k];
        }
        return on ? Side::on : Side::inside;
    }
    std::pair<Vec3, Vec3> bounds() const override { return {lo_, hi_}; }

private:
    Vec3 lo_, hi_;
};

class SearchableSphere final : public Analytic {
public:
    SearchableSphere(const std::string& key, const Dict& d) : Analytic(key, d), c_(d.get<Vec3>("centre")), r_(d.get<scalar>("radius")) {
        if (!(r_ > 0)) d.at("radius").fail("must be positive", "radius r; (m)");
    }
    std::string type() const override { return "searchableSphere"; }
    std::vector<SurfaceHit> all_hits(const Vec3& a, const Vec3& b) const override {
        const Vec3 d = b - a, f = a - c_;
        const scalar A = dot(d, d), B = 2 * dot(f, d), C = dot(f, f) - r_ * r_;
        const scalar disc = B * B - 4 * A * C;
        std::vector<SurfaceHit> out;
        if (A == 0 || disc < 0) return out;
        for (const scalar s : {-1.0, 1.0}) {
            const scalar t = (-B + s * std::sqrt(disc)) / (2 * A);
            if (t < 0 || t > 1) continue;
            const Vec3 x = a + t * d;
            out.push_back({x, 0, unit(x - c_), t});
        }
        return out;
    }
    SurfaceHit nearest(const Vec3& x) const override {
        const Vec3 n = mag(x - c_) > 0 ? unit(x - c_) : Vec3{1, 0, 0};
        const Vec3 p = c_ + r_ * n;
        return {p, 0, n, mag(x - p)};
    }
    Side side(const Vec3& x) const override {
        const scalar d = mag(x - c_);
        return d < r_ ? Side::inside : d > r_ ? Side::outside : Side::on;
    }
    std::pair<Vec3, Vec3> bounds() const override { return {c_ - Vec3{r_, r_, r_}, c_ + Vec3{r_, r_, r_}}; }

private:
    Vec3 c_;
    scalar r_;
};

/// The finite cylinder of radius r on the axis point1 -> point2, with flat ends.
class SearchableCylinder final : public Analytic {
public:
    SearchableCylinder(const std::string& key, const Dict& d)
        : Analytic(key, d), p1_(d.get<Vec3>("point1")), p2_(d.get<Vec3>("point2")), r_(d.get<scalar>("radius")) {
        if (!(r_ > 0)) d.at("radius").fail("must be positive", "radius r; (m)");
        len_ = mag(p2_ - p1_);
        if (!(len_ > 0)) d.at("point2").fail("point1 and point2 coincide", "two different points on the axis");
        axis_ = (p2_ - p1_) / len_;
    }
    std::string type() const override { return "searchableCylinder"; }
    std::vector<SurfaceHit> all_hits(const Vec3& a, const Vec3& b) const override {
        std::vector<SurfaceHit> out;
        const Vec3 d = b - a;
        // The side: |(x - p1) - ((x - p1).e) e| = r.
        const Vec3 f = a - p1_;
        const Vec3 dp = d - dot(d, axis_) * axis_, fp = f - dot(f, axis_) * axis_;
        const scalar A = dot(dp, dp), B = 2 * dot(fp, dp), C = dot(fp, fp) - r_ * r_;
        const scalar disc = B * B - 4 * A * C;
        if (A > 0 && disc >= 0) {
            for (const scalar s : {-1.0, 1.0}) {
                const scalar t = (-B + s * std::sqrt(disc)) / (2 * A);
                const Vec3 x = a + t * d;
                const scalar h = dot(x - p1_, axis_);
                if (t < 0 || t > 1 || h < 0 || h > len_) continue;
                out.push_back({x, 0, unit(x - p1_ - h * axis_), t});
            }
        }
        // The ends.
        const scalar dn = dot(d, axis_);
        if (dn != 0) {
            for (const int end : {0, 1}) {
                const Vec3 c = end ? p2_ : p1_;
                const scalar t = dot(c - a, axis_) / dn;
                const Vec3 x = a + t * d;
                if (t < 0 || t > 1 || mag(x - c) > r_) continue;
                out.push_back({x, 0, end ? axis_ : -1.0 * axis_, t});
            }
        }
        std::sort(out.begin(), out.end(), [](const SurfaceHit& p, const SurfaceHit& q) { return p.t < q.t; });
        return out;
    }
    SurfaceHit nearest(const Vec3& x) const override {
        const scalar h = dot(x - p1_, axis_);
        const Vec3 radial = x - p1_ - h * axis_;
        const scalar rho = mag(radial);
        const Vec3 er = rho > 0 ? radial / rho : (std::abs(axis_[0]) < 0.9 ? unit(cross(axis_, Vec3{1, 0, 0})) : unit(cross(axis_, Vec3{0, 1, 0})));
        // Candidates: the side at the clamped height, and each end at the clamped radius.
        const Vec3 side_pt = p1_ + std::clamp(h, 0.0, len_) * axis_ + r_ * er;
        const Vec3 end1 = p1_ + std::min(rho, r_) * er, end2 = p2_ + std::min(rho, r_) * er;
        SurfaceHit best{side_pt, 0, er, mag(x - side_pt)};
        if (mag(x - end1) < best.t) best = {end1, 0, -1.0 * axis_, mag(x - end1)};
        if (mag(x - end2) < best.t) best = {end2, 0, axis_, mag(x - end2)};
        return best;
    }
    Side side(const Vec3& x) const override {
        const scalar h = dot(x - p1_, axis_);
        const scalar rho = mag(x - p1_ - h * axis_);
        if (h < 0 || h > len_ || rho > r_) return Side::outside;
        return (h == 0 || h == len_ || rho == r_) ? Side::on : Side::inside;
    }
    std::pair<Vec3, Vec3> bounds() const override {
        Vec3 lo, hi;
        for (int k = 0; k < 3; ++k) {
            const scalar ext = r_ * std::sqrt(std::max(0.0, 1 - axis_[k] * axis_[k]));
            lo[k] = std::min(p1_[k], p2_[k]) - ext;
            hi[k] = std::max(p1_[k], p2_[k]) + ext;
        }
        return {lo, hi};
    }

private:
    Vec3 p1_, p2_, axis_;
    scalar r_, len_ = 0;
};

}  // namespace

std::unique_ptr<SearchableSurface> make_searchable_surface(const std::string& key, const Dict& d, const std::filesystem::path& dir) {
    const std::string type = d.get_choice("type", {"triSurfaceMesh", "searchableBox", "searchableSphere", "searchableCylinder"});
    if (type == "triSurfaceMesh") return std::make_unique<TriSurfaceMesh>(key, d, dir);
    if (type == "searchableBox") return std::make_unique<SearchableBox>(key, d);
    if (type == "searchableSphere") return std::make_unique<SearchableSphere>(key, d);
    return std::make_unique<SearchableCylinder>(key, d);
}

}  // namespace froude
