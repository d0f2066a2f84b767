#pragma once
// constantAlphaContactAngle: the phase fraction at a wall where the interface meets it at a
// static contact angle `theta0` (degrees, measured through phase 1). The angle itself enters
// through the interface normal on the wall faces, which InterfaceProperties turns to theta0;
// this condition then takes the normal gradient (n_wall . nHat) |grad alpha| that normal implies,
// a fixedGradient, limited by `limit`:
//     none          the gradient as it is;
//     gradient      the gradient cut so that the face value stays in [0, 1];
//     zeroGradient  zero gradient (the angle acts on the curvature only);
//     alpha         the face value clipped to [0, 1] after the gradient is applied.
// As OpenFOAM's alphaContactAngle family (constant angle only for now).
#include "froude/core/bc/fixed_gradient.hpp"

namespace froude {

class ConstantAlphaContactAngle : public FixedGradient<scalar> {
public:
    enum class Limit { none, gradient, zero_gradient, alpha };

    ConstantAlphaContactAngle(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells);
    void evaluate(std::span<const scalar> cells, const BcContext& ctx) override;

    /// The contact angle on each face, degrees.
    std::vector<scalar> theta() const { return std::vector<scalar>(size(), theta0_); }
    /// The normal gradient the turned interface normal implies (set by InterfaceProperties), then
    /// the face values from it.
    void set_gradient(std::vector<scalar> gradient, std::span<const scalar> cells);

private:
    scalar theta0_ = 90;
    Limit limit_ = Limit::none;
};

}  // namespace froude
