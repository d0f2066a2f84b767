#include "froude/vof/two_phase_mixture.hpp"

#include <algorithm>

#include "froude/core/io/token_cursor.hpp"

namespace froude {

namespace {

scalar read_property(const Dict& d, const std::string& key) { return read_dimensioned_scalar(d.at(key)); }

Phase read_phase(const Dict& tp, const std::string& name) {
    const Dict& d = tp.sub(name);
    if (const Entry* m = d.find("transportModel")) {
        if (m->get<std::string>() != "Newtonian") m->fail("transport model '" + m->get<std::string>() + "' is not available", "Newtonian");
    }
    Phase p{name, read_property(d, "nu"), read_property(d, "rho")};
    if (!(p.nu > 0)) d.at("nu").fail("the viscosity of phase '" + name + "' must be positive", "nu > 0 (m^2/s)");
    if (!(p.rho > 0)) d.at("rho").fail("the density of phase '" + name + "' must be positive", "rho > 0 (kg/m^3)");
    return p;
}

}  // namespace

TwoPhaseMixture::TwoPhaseMixture(const Dict& tp) {
    const Entry& pe = tp.at("phases");
    const auto names = pe.get<std::vector<std::string>>();
    if (names.size() != 2 || names[0] == names[1]) pe.fail("a two-phase mixture names two different phases", "phases (water air);");
    phase1_ = read_phase(tp, names[0]);
    phase2_ = read_phase(tp, names[1]);
    sigma_ = read_property(tp, "sigma");
    if (sigma_ < 0) tp.at("sigma").fail("the surface tension coefficient must not be negative", "sigma >= 0 (N/m)");
}

scalar TwoPhaseMixture::nu(scalar alpha1) const {
    const scalar a = std::clamp(alpha1, 0.0, 1.0);
    const scalar mu = a * phase1_.rho * phase1_.nu + (1 - a) * phase2_.rho * phase2_.nu;
    return mu / (a * phase1_.rho + (1 - a) * phase2_.rho);
}

}  // namespace froude
