#include "froude/core/mesh/block_edges.hpp"

#include <cmath>
#include <numbers>

#include "froude/core/util/error.hpp"

namespace froude {

namespace {

/// Circular arc through three points, parametrised by angle.
class ArcEdge final : public BlockEdge {
public:
    ArcEdge(const Vec3& p1, const Vec3& p2, const Vec3& p3) {
        const Vec3 a = p2 - p1, b = p3 - p1;
        const Vec3 n = cross(a, b);
        const scalar nn = mag_sqr(n);
        if (nn < 1e-30 * mag_sqr(a) * mag_sqr(b)) throw NumericalError("arc edge: the three points are collinear");
        // Centre of the circle through p1, p2, p3.
        centre_ = p1 + (mag_sqr(a) * cross(b, n) + mag_sqr(b) * cross(n, a)) / (2 * nn);
        r1_ = p1 - centre_;
        radius_ = mag(r1_);
        axis_ = n / std::sqrt(nn);
        const Vec3 r3 = p3 - centre_;
        angle_ = std::atan2(dot(cross(r1_, r3), axis_), dot(r1_, r3));
        if (angle_ < 0) angle_ += 2 * std::numbers::pi;
        start_ = p1;
        end_ = p3;
    }
    Vec3 position(scalar lambda) const override {
        if (lambda <= 0) return start_;
        if (lambda >= 1) return end_;
        const scalar t = lambda * angle_;
        const Vec3 e2 = cross(axis_, r1_);
        return centre_ + std::cos(t) * r1_ + std::sin(t) * e2;
    }

private:
    Vec3 centre_, r1_, axis_, start_, end_;
    scalar radius_ = 0, angle_ = 0;
};

/// Cumulative length of the polygon through `pts`, as fractions of its total (0 ... 1).
std::vector<scalar> chord_fractions(const std::vector<Vec3>& pts) {
    std::vector<scalar> s(pts.size(), 0.0);
    for (std::size_t i = 1; i < pts.size(); ++i) s[i] = s[i - 1] + mag(pts[i] - pts[i - 1]);
    for (auto& v : s) v /= s.back();
    return s;
}

/// Piecewise-linear curve parametrised by arc length.
class PolyLineEdge final : public BlockEdge {
public:
    explicit PolyLineEdge(std::vector<Vec3> pts) : pts_(std::move(pts)), s_(chord_fractions(pts_)) {}
    Vec3 position(scalar lambda) const override {
        if (lambda <= 0) return pts_.front();
        if (lambda >= 1) return pts_.back();
        std::size_t i = 1;
        while (i + 1 < s_.size() && s_[i] < lambda) ++i;
        const scalar t = (lambda - s_[i - 1]) / (s_[i] - s_[i - 1]);
        return pts_[i - 1] + t * (pts_[i] - pts_[i - 1]);
    }

private:
    std::vector<Vec3> pts_;
    std::vector<scalar> s_;
};

/// Catmull-Rom spline through the points; each segment's share of the parameter is its share of
/// the control polygon's length (as OpenFOAM's spline edge), end tangents by reflection.
class SplineEdge final : public BlockEdge {
public:
    explicit SplineEdge(std::vector<Vec3> pts) : pts_(std::move(pts)), s_(chord_fractions(pts_)) {}
    Vec3 position(scalar lambda) const override {
        if (lambda <= 0) return pts_.front();
        if (lambda >= 1) return pts_.back();
        std::size_t seg = 0;
        while (seg + 2 < s_.size() && s_[seg + 1] < lambda) ++seg;
        const scalar t = (lambda - s_[seg]) / (s_[seg + 1] - s_[seg]);
        const Vec3& p1 = pts_[seg];
        const Vec3& p2 = pts_[seg + 1];
        const Vec3 p0 = seg == 0 ? 2.0 * p1 - p2 : pts_[seg - 1];
        const Vec3 p3 = seg + 2 < pts_.size() ? pts_[seg + 2] : 2.0 * p2 - p1;
        const scalar t2 = t * t, t3 = t2 * t;
        return 0.5 * ((2.0 * p1) + t * (p2 - p0) + t2 * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) +
                      t3 * (3.0 * p1 - p0 - 3.0 * p2 + p3));
    }

private:
    std::vector<Vec3> pts_;
    std::vector<scalar> s_;
};

}  // namespace

std::unique_ptr<BlockEdge> make_arc_edge(const Vec3& s, const Vec3& m, const Vec3& e) {
    return std::make_unique<ArcEdge>(s, m, e);
}
std::unique_ptr<BlockEdge> make_polyline_edge(std::vector<Vec3> p) { return std::make_unique<PolyLineEdge>(std::move(p)); }
std::unique_ptr<BlockEdge> make_spline_edge(std::vector<Vec3> p) { return std::make_unique<SplineEdge>(std::move(p)); }

std::vector<scalar> divide_edge(const std::vector<GradingSection>& grading, label n) {
    std::vector<GradingSection> g = grading.empty() ? std::vector<GradingSection>{GradingSection{}} : grading;
    scalar sum_len = 0, sum_cells = 0;
    for (const auto& s : g) {
        sum_len += s.length_fraction;
        sum_cells += s.cell_fraction;
    }
    // Cells per section, rounded; the section with the largest share takes the remainder.
    std::vector<label> cells(g.size());
    label total = 0;
    std::size_t largest = 0;
    for (std::size_t s = 0; s < g.size(); ++s) {
        const scalar frac = g[s].cell_fraction / sum_cells;
        cells[s] = static_cast<label>(frac * static_cast<scalar>(n) + 0.5);
        total += cells[s];
        if (frac > g[largest].cell_fraction / sum_cells) largest = s;
    }
    cells[largest] += n - total;
    std::vector<scalar> div(static_cast<std::size_t>(n) + 1, 0.0);
    std::size_t k = 1;
    scalar start = 0;
    for (std::size_t s = 0; s < g.size(); ++s) {
        const label m = cells[s];
        const scalar len = g[s].length_fraction / sum_len;
        // Geometric ratio between consecutive cells giving the section's expansion ratio.
        const scalar r = m > 1 ? std::pow(g[s].expansion, 1.0 / static_cast<scalar>(m - 1)) : 0.0;
        for (label i = 1; i <= m; ++i, ++k) {
            if (std::abs(r - 1) < 1e-15 || m <= 1) {
                div[k] = start + len * static_cast<scalar>(i) / static_cast<scalar>(m);
            } else {
                div[k] = start + len * (1 - std::pow(r, i)) / (1 - std::pow(r, m));
            }
        }
        start = div[k - 1];
    }
    div.back() = 1.0;
    return div;
}

}  // namespace froude
