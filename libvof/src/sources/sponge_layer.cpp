#include "froude/vof/sources/sponge_layer.hpp"

#include "froude/core/io/writer.hpp"

namespace froude::vof {

namespace {

std::vector<std::string> sponge_fields(const Dict& d) {
    return d.contains("fields") ? d.get<std::vector<std::string>>("fields") : std::vector<std::string>{"U"};
}

}  // namespace

SpongeLayer::SpongeLayer(const SourceContext& ctx, const std::string& name, const Dict& dict)
    : FvSource(name, dict, sponge_fields(coeffs(dict, "spongeLayer"))),
      zone_(coeffs(dict, "spongeLayer"), ctx.fv.mesh(), ctx.fv.comm()) {
    const Dict& c = coeffs(dict, "spongeLayer");
    coefficient_ = c.get<scalar>("coefficient");
    if (!(coefficient_ > 0)) c.at("coefficient").fail("the damping coefficient must be positive", "a_s > 0 (1/s)");
    U_ref_ = c.get_or<Vec3>("Uref", Vec3{});
    target_.assign(zone_.cells().size(), U_ref_);
}

void SpongeLayer::add(FvMatrix<Vec3>& eqn, const VolField<scalar>* rho) const {
    const auto cells = zone_.cells();
    const std::vector<scalar>& xi = zone_.xi();
    std::vector<scalar> c(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
        c[i] = coefficient_ * xi[i] * xi[i] * (rho ? rho->cells()[static_cast<std::size_t>(cells[i])] : 1.0);
    }
    add_relaxation<Vec3>(eqn, cells, c, target_);
}

std::vector<std::string> SpongeLayer::summary() const {
    return {"    " + zone_.selection().description(), "    damping coefficient a_s = " + format_scalar(coefficient_, 6) + " 1/s"};
}

}  // namespace froude::vof
