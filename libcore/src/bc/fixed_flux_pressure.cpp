#include "froude/core/bc/fixed_flux_pressure.hpp"

#include "froude/core/io/parser.hpp"

namespace froude {

namespace {
/// The dictionary with `gradient uniform 0` added when it has none (the input's own entries are
/// looked up, so they count as read).
Dict with_gradient(const Dict& params) {
    Dict d = params.clone();
    params.find("type");
    params.find("value");
    if (!params.find("gradient")) d.absorb(parse_dictionary("gradient uniform 0;", "fixedFluxPressure"));
    return d;
}
}  // namespace

FixedFluxPressure::FixedFluxPressure(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells)
    : FixedGradient<scalar>(mesh, patch, with_gradient(params), cells) {}

void FixedFluxPressure::set_gradient(std::vector<scalar> gradient) {
    FROUDE_REQUIRE(gradient.size() == size(), "fixedFluxPressure on " + patch().name + ": one gradient per face");
    gradient_ = std::move(gradient);
}

}  // namespace froude
