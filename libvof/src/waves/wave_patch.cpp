#include "froude/vof/waves/wave_patch.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "froude/core/field/vol_field.hpp"
#include "froude/vof/waves/wave_models.hpp"

namespace froude::vof {

namespace {

[[noreturn]] void missing(const Patch& p, const std::string& what) {
    InputErrorInfo info;
    info.message = "the wave conditions on patch '" + p.name + "' need " + what;
    info.hint = "run them in froude vof, with constant/g and constant/waveProperties";
    throw InputError(info);
}

}  // namespace

WavePatch::WavePatch(const PolyMesh& mesh, const Patch& patch, const BcContext& ctx, std::optional<scalar> restored_depth)
    : mesh_(mesh), patch_(patch) {
    if (!ctx.case_dict) missing(patch, "the case's constant/waveProperties");
    if (!ctx.g || !(mag(*ctx.g) > 0)) missing(patch, "gravity (constant/g)");
    const Dict& all = ctx.case_dict("constant/waveProperties");
    if (!all.contains(patch.name)) all.fail("no entry for patch '" + patch.name + "'", patch.name + " { alpha alpha.water; waveModel StokesI; ... }");
    dict_ = &all.sub(patch.name);
    const Dict& d = *dict_;
    alpha_name_ = d.get<std::string>("alpha");
    if (const label n = d.get_or<label>("nPaddle", 1); n != 1) d.at("nPaddle").fail("Froude's wave paddles are one per patch", "nPaddle 1;");
    g_ = mag(*ctx.g);

    // Local frame: x the inward normal, z up.
    const auto start = static_cast<std::size_t>(patch.start), n = static_cast<std::size_t>(patch.size);
    Vec3 S{};
    for (std::size_t i = 0; i < n; ++i) S = S + mesh.face_areas()[start + i];
    S = Vec3{ctx.sum(S[0]), ctx.sum(S[1]), ctx.sum(S[2])};
    ez_ = (-1.0 / g_) * *ctx.g;
    ex_ = (-1.0 / mag(S)) * S;
    ex_ = ex_ - dot(ex_, ez_) * ez_;
    ex_ = (1.0 / mag(ex_)) * ex_;
    ey_ = cross(ez_, ex_);
    // Extents of the patch and of each face in the local frame.
    scalar xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300, zmin = 1e300, zmax = -1e300;
    z_.resize(n);
    z_min_.assign(n, 1e300);
    z_max_.assign(n, -1e300);
    for (std::size_t i = 0; i < n; ++i) {
        z_[i] = dot(mesh.face_centres()[start + i], ez_);
        for (const label pt : mesh.face(static_cast<label>(start + i))) {
            const Vec3& P = mesh.points()[static_cast<std::size_t>(pt)];
            const scalar x = dot(P, ex_), y = dot(P, ey_), z = dot(P, ez_);
            xmin = std::min(xmin, x), xmax = std::max(xmax, x), ymin = std::min(ymin, y), ymax = std::max(ymax, y);
            zmin = std::min(zmin, z), zmax = std::max(zmax, z);
            z_min_[i] = std::min(z_min_[i], z);
            z_max_[i] = std::max(z_max_[i], z);
        }
    }
    x_paddle_ = 0.5 * (xmin + xmax);
    y_paddle_ = 0.5 * (ymin + ymax);
    z_min0_ = zmin;
    z_span_ = zmax - zmin;

    const std::string model = d.get<std::string>("waveModel");
    absorbing_only_ = model == "shallowWaterAbsorption";
    active_absorption_ = absorbing_only_ || d.get_or<bool>("activeAbsorption", false);
    // Still-water depth: given, restored, or measured now.
    if (restored_depth) depth_ = *restored_depth;
    else if (d.contains("waterDepthRef")) depth_ = d.get<scalar>("waterDepthRef");
    else if (d.contains("waterDepth")) depth_ = d.get<scalar>("waterDepth") + d.get_or<scalar>("initialDepth", 0.0);
    else depth_ = measured_level(ctx);
    if (!(depth_ > 0)) d.fail("no water against patch '" + patch.name + "' to make waves in (the depth is 0)", "water against the patch (setFields) or waterDepth");
    if (!absorbing_only_) theory_ = make_wave_theory(d, depth_, g_);
    else if (const Entry* e = d.find("initialDepth")) e->mark_read();
    if (d.get_or<bool>("returnFlow", false)) {
        if (!theory_) d.at("returnFlow").fail("an absorbing patch makes no waves to compensate", "returnFlow on a wave-making patch");
        return_speed_ = mean_wave_flux() / depth_;
    }

    alpha_.assign(n, 0.0);
    U_.assign(n, Vec3{});
    // What the mesh resolves, and the validity of the absorption, once.
    std::cout << "Wave patch " << patch.name << ": " << model << ", still-water depth " << depth_ << " m";
    if (theory_) {
        const scalar k = wave_number(2 * std::numbers::pi / theory_->parameters().T, depth_, g_, theory_->parameters().current);
        const scalar L = 2 * std::numbers::pi / k;
        // The cells the surface moves through: faces within a wave height of the still-water level.
        const scalar H = theory_->parameters().H;
        scalar dx = 0, dz = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const scalar lo = z_min_[i] - z_min0_, hi = z_max_[i] - z_min0_;
            if (hi < depth_ - H || lo > depth_ + H) continue;
            const std::size_t c = static_cast<std::size_t>(mesh.owner()[start + i]);
            dx = std::max(dx, 2 * std::abs(dot(mesh.face_centres()[start + i] - mesh.cell_centres()[c], ex_)));
            dz = std::max(dz, hi - lo);
        }
        const scalar per_L = dx > 0 ? L / dx : 0, per_H = dz > 0 ? theory_->parameters().H / dz : 0;
        std::cout << ", wavelength " << L << " m (kh = " << k * depth_ << "), " << per_L << " cells per wavelength, " << per_H
                  << " per height";
        if (return_speed_ != 0) std::cout << ", return flow " << return_speed_ << " m/s against the waves' mean mass flux";
        std::cout << "\n";
        if (per_L < 60) std::cout << "Warning: patch " << patch.name << ": fewer than 60 cells per wavelength (" << per_L << ")\n";
        if (per_H < 10) std::cout << "Warning: patch " << patch.name << ": fewer than 10 cells per wave height (" << per_H << ")\n";
        if (active_absorption_ && k * depth_ > 0.1 * std::numbers::pi)
            std::cout << "Warning: patch " << patch.name << ": activeAbsorption is a shallow-water model (kh < pi/10); here kh = "
                      << k * depth_ << ": waves reflected back to the paddle are only partly absorbed\n";
    } else {
        std::cout << "\n";
    }
}

scalar WavePatch::mean_wave_flux() const {
    // The flux per unit width the faces carry, averaged over four periods after the ramp: the velocity below the
    // still-water level, and at it for the wetted part above (as update() prescribes), less the current.
    const WaveParameters& p = theory_->parameters();
    constexpr int n_t = 1024, n_z = 200;
    scalar sum = 0;
    for (int it = 0; it < n_t; ++it) {
        const scalar t = p.ramp_time + 4 * p.T * (it + 0.5) / n_t;
        const scalar eta = theory_->elevation(x_paddle_, y_paddle_, t);
        const scalar top = std::min(eta, 0.0), dz = (top + depth_) / n_z;
        scalar q = 0;
        for (int iz = 0; iz < n_z; ++iz) q += (theory_->velocity({x_paddle_, y_paddle_, -depth_ + (iz + 0.5) * dz}, t)[0] - p.current) * dz;
        if (eta > 0) q += eta * (theory_->velocity({x_paddle_, y_paddle_, 0.0}, t)[0] - p.current);
        sum += q;
    }
    return sum / n_t;
}

scalar WavePatch::measured_level(const BcContext& ctx) const {
    const VolField<scalar>* alpha = ctx.scalar_field ? ctx.scalar_field(alpha_name_) : nullptr;
    if (!alpha) dict_->at("alpha").fail("the solver has no field '" + alpha_name_ + "'", "the phase fraction of the water (alpha.water)");
    const auto start = static_cast<std::size_t>(patch_.start);
    scalar area = 0, wet = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(patch_.size); ++i) {
        const scalar a = mesh_.face_mag_areas()[start + i];
        area += a;
        wet += a * std::clamp(alpha->cells()[static_cast<std::size_t>(mesh_.owner()[start + i])], 0.0, 1.0);
    }
    area = ctx.sum(area);
    wet = ctx.sum(wet);
    return dict_->get_or<scalar>("initialDepth", 0.0) + (area > 0 ? wet * z_span_ / area : 0.0);
}

void WavePatch::update(const BcContext& ctx) {
    if (ctx.time == updated_at_) return;
    updated_at_ = ctx.time;
    const std::size_t n = z_.size();
    const scalar t = ctx.time;
    // Target level above the bed at the paddle.
    const scalar eta = theory_ ? theory_->elevation(x_paddle_, y_paddle_, t) : 0.0;
    const scalar level = depth_ + eta;
    for (std::size_t i = 0; i < n; ++i) {
        const scalar lo = z_min_[i] - z_min0_, hi = z_max_[i] - z_min0_;
        alpha_[i] = hi <= level ? 1.0 : lo >= level ? 0.0 : (level - lo) / (hi - lo);
        U_[i] = Vec3{};
        if (!theory_ || alpha_[i] <= 0) continue;
        // Below the still-water level at the face centre, above it at the still-water level.
        const scalar z = std::min(z_[i] - z_min0_, depth_) - depth_;
        const Vec3 u = theory_->velocity({x_paddle_, y_paddle_, z}, t);   // (along x, along y, up), local
        U_[i] = alpha_[i] * u;
    }
    if (return_speed_ != 0) {
        // The waves' mean flux grows with the square of the ramped amplitude.
        const scalar r = theory_->ramp(t);
        for (std::size_t i = 0; i < n; ++i) U_[i][0] -= alpha_[i] * return_speed_ * r * r;
    }
    if (active_absorption_) {
        const scalar h_m = measured_level(ctx);
        const scalar correction = h_m > 0 ? (level - h_m) * std::sqrt(g_ / h_m) : 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            if (z_min_[i] - z_min0_ < h_m) U_[i][0] += correction;
            else U_[i][0] = 0;
        }
    }
    for (auto& u : U_) u = u[0] * ex_ + u[1] * ey_ + u[2] * ez_;
}

}  // namespace froude::vof
