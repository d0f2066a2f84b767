#include "froude/vof/bc/constant_alpha_contact_angle.hpp"

#include <algorithm>

#include "froude/core/field/field_values.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

ConstantAlphaContactAngle::ConstantAlphaContactAngle(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells)
    : FixedGradient<scalar>(mesh, patch, params, cells, false) {
    theta0_ = params.get<scalar>("theta0");
    if (!(theta0_ >= 0 && theta0_ <= 180)) params.at("theta0").fail("a contact angle is between 0 and 180 degrees", "theta0 in [0, 180]");
    const std::string limit = params.get_choice("limit", {"none", "gradient", "zeroGradient", "alpha"});
    limit_ = limit == "none" ? Limit::none : limit == "gradient" ? Limit::gradient : limit == "zeroGradient" ? Limit::zero_gradient : Limit::alpha;
    // As OpenFOAM: the face values come from the cells and the gradient (zero without one), not
    // from `value` (which is accepted and rewritten).
    if (const Entry* v = params.find("value")) read_field_values<scalar>(*v, size());
}

void ConstantAlphaContactAngle::set_gradient(std::vector<scalar> gradient, std::span<const scalar> cells) {
    FROUDE_REQUIRE(gradient.size() == size(), patch().name + ": one gradient per face");
    gradient_ = std::move(gradient);
    evaluate(cells, {});
}

void ConstantAlphaContactAngle::evaluate(std::span<const scalar> cells, const BcContext& ctx) {
    const auto& dc = delta_coeffs();
    if (limit_ == Limit::gradient) {
        // As OpenFOAM: the step from the current face value that keeps it in [0, 1].
        for (std::size_t i = 0; i < size(); ++i) gradient_[i] = dc[i] * (std::clamp(values_[i] + gradient_[i] / dc[i], 0.0, 1.0) - values_[i]);
    } else if (limit_ == Limit::zero_gradient) {
        std::fill(gradient_.begin(), gradient_.end(), 0.0);
    }
    FixedGradient<scalar>::evaluate(cells, ctx);
    if (limit_ == Limit::alpha) {
        for (auto& v : values_) v = std::clamp(v, 0.0, 1.0);
    }
}

}  // namespace froude
