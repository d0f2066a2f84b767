#include "froude/vof/sources/relaxation_zone.hpp"

#include <cmath>
#include <numbers>

#include "froude/core/io/writer.hpp"
#include "froude/core/mesh/cell_clipping.hpp"
#include "froude/vof/waves/wave_models.hpp"

namespace froude::vof {

namespace {

constexpr scalar min_weight = 0.01;

const Dict& zone_coeffs(const Dict& d) { return FvSource::coeffs(d, "relaxationZone"); }

std::vector<std::string> zone_fields(const Dict& d) {
    return {"U", zone_coeffs(d).get_or<std::string>("alpha", "alpha.water")};
}

}  // namespace

RelaxationZone::RelaxationZone(const SourceContext& ctx, const std::string& name, const Dict& dict)
    : FvSource(name, dict, zone_fields(dict)), fv_(ctx.fv), zone_(zone_coeffs(dict), ctx.fv.mesh(), ctx.fv.comm()) {
    const Dict& c = zone_coeffs(dict);
    const PolyMesh& mesh = fv_.mesh();
    depth_ = c.get<scalar>("waterDepth");
    sea_level_ = c.get_or<scalar>("seaLevel", 0.0);
    if (!(depth_ > 0)) c.at("waterDepth").fail("the still-water depth must be positive", "a depth > 0 (m)");
    const Dict& gd = ctx.cs.dict("constant/g");
    const auto g = gd.get<Vec3>("value");
    if (!(mag(g) > 0) || std::abs(g[2]) < (1 - 1e-9) * mag(g) || g[2] > 0) {
        gd.at("value").fail("a relaxation zone needs gravity along -z", "(0 0 -9.81)");
    }
    if (c.contains("waves")) {
        waves_name_ = c.get<std::string>("waves");
        const Dict& all = ctx.cs.dict("constant/waveProperties");
        if (!all.contains(waves_name_)) c.at("waves").fail("no entry '" + waves_name_ + "' in constant/waveProperties", "the name of a waveProperties entry", all.keys());
        waves_ = make_wave_theory(all.sub(waves_name_), depth_, mag(g));
    }
    // Weights and vertical extents of the zone's cells.
    const auto cells = zone_.cells();
    const auto offsets = mesh.cell_face_offsets();
    const auto faces = mesh.cell_face_labels();
    weight_.resize(cells.size());
    z_min_.assign(cells.size(), 1e300);
    z_max_.assign(cells.size(), -1e300);
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const scalar xi = zone_.xi()[i];
        weight_[i] = std::max(1.0 - (std::exp(std::pow(xi, 3.5)) - 1.0) / (std::numbers::e - 1.0), min_weight);
        const auto cell = static_cast<std::size_t>(cells[i]);
        for (label k = offsets[cell]; k < offsets[cell + 1]; ++k) {
            for (const label p : mesh.face(faces[static_cast<std::size_t>(k)])) {
                const scalar z = mesh.points()[static_cast<std::size_t>(p)][2];
                z_min_[i] = std::min(z_min_[i], z);
                z_max_[i] = std::max(z_max_[i], z);
            }
        }
    }
}

void RelaxationZone::update_target() const {
    const scalar t = fv_.time().value();
    if (t == target_time_) return;
    target_time_ = t;
    const PolyMesh& mesh = fv_.mesh();
    const auto cells = zone_.cells();
    const auto centres = mesh.cell_centres();
    alpha_target_.resize(cells.size());
    U_target_.assign(cells.size(), Vec3{});
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto cell = static_cast<std::size_t>(cells[i]);
        const Vec3& x = centres[cell];
        const scalar eta = waves_ ? waves_->elevation(x[0], x[1], t) : 0.0;
        const scalar level = sea_level_ + eta;
        scalar a = 0;
        if (z_max_[i] <= level) a = 1;
        else if (z_min_[i] < level) a = clipped_volume(mesh, cells[i], {HalfSpace{Vec3{0, 0, 1}, level}}) / mesh.cell_volumes()[cell];
        alpha_target_[i] = a;
        if (waves_ && a > 0) U_target_[i] = a * waves_->velocity({x[0], x[1], std::min(x[2] - sea_level_, eta)}, t);
    }
}

void RelaxationZone::add(FvMatrix<Vec3>& eqn, const VolField<scalar>* rho) const {
    update_target();
    const auto cells = zone_.cells();
    const scalar dt = fv_.time().delta_t();
    std::vector<scalar> c(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
        c[i] = (1.0 - weight_[i]) / (weight_[i] * dt) * (rho ? rho->cells()[static_cast<std::size_t>(cells[i])] : 1.0);
    }
    add_relaxation<Vec3>(eqn, cells, c, U_target_);
}

void RelaxationZone::correct(VolField<scalar>& alpha) {
    update_target();
    const auto cells = zone_.cells();
    const std::span<scalar> a = alpha.cells();
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto cell = static_cast<std::size_t>(cells[i]);
        a[cell] = weight_[i] * a[cell] + (1.0 - weight_[i]) * alpha_target_[i];
    }
}

std::vector<std::string> RelaxationZone::summary() const {
    return {"    " + zone_.selection().description(),
            "    target: " + (waves_ ? waves_->type() + " waves of waveProperties entry '" + waves_name_ + "'" : std::string("calm water")) +
                ", still-water level z = " + format_scalar(sea_level_, 6) + " m over " + format_scalar(depth_, 6) + " m"};
}

}  // namespace froude::vof
