#include "froude/vof/interface_properties.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "froude/core/field/calculated_field.hpp"
#include "froude/core/fvc/fvc.hpp"
#include "froude/core/util/error.hpp"
#include "froude/vof/bc/constant_alpha_contact_angle.hpp"

namespace froude {

InterfaceProperties::InterfaceProperties(const FvContext& fv, scalar sigma, scalar c_alpha)
    : fv_(fv), sigma_(sigma), c_alpha_(c_alpha) {
    const auto V = fv.mesh().cell_volumes();
    scalar total = 0;
    for (const scalar v : V) total += v;
    const scalar mean = fv.comm().sum(total) / fv.comm().sum(static_cast<scalar>(V.size()));
    delta_n_ = 1e-8 / std::cbrt(mean);
}

void InterfaceProperties::correct(VolField<scalar>& alpha1) {
    const PolyMesh& mesh = fv_.mesh();
    auto grad = calculated_field<Vec3>("grad(" + alpha1.name() + ")", mesh, fvc::grad(fv_, alpha1, "nHat"));
    const auto own = mesh.owner();
    for (std::size_t p = 0; p < grad.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        if (FvContext::is_empty(patch) || grad.boundary(p).coupled()) continue;
        // The owner's gradient with the boundary condition's normal gradient.
        const auto sn = alpha1.boundary(p).sn_grad(alpha1.cells());
        std::vector<Vec3> gb(sn.size());
        for (std::size_t i = 0; i < gb.size(); ++i) {
            const std::size_t f = static_cast<std::size_t>(patch.start) + i;
            const auto P = static_cast<std::size_t>(own[f]);
            const Vec3 n = mesh.face_areas()[f] / mesh.face_mag_areas()[f];
            const Vec3 g = grad.cells()[P];
            gb[i] = g + n * (sn[i] - dot(n, g));
        }
        grad.boundary(p).restore_values(gb);
    }
    const auto gradf = fvc::interpolate(fv_, grad, "interpolate(" + grad.name() + ")");
    const auto Sf = mesh.face_areas();
    std::vector<Vec3> nHatfv(gradf.size());
    for (std::size_t f = 0; f < gradf.size(); ++f) nHatfv[f] = gradf[f] / (mag(gradf[f]) + delta_n_);
    correct_contact_angles(alpha1, gradf, nHatfv);
    nHatf_.assign(gradf.size(), 0.0);
    for (std::size_t f = 0; f < gradf.size(); ++f) nHatf_[f] = dot(nHatfv[f], Sf[f]);
    for (const Patch& p : mesh.patches()) {
        if (FvContext::is_empty(p)) std::fill(nHatf_.begin() + p.start, nHatf_.begin() + p.start + p.size, 0.0);
    }
    K_ = fvc::div(fv_, nHatf_);
    for (auto& k : K_) k = -k;
}

void InterfaceProperties::restore(std::span<const double> nHatf, std::span<const double> K) {
    FROUDE_REQUIRE(nHatf.size() == static_cast<std::size_t>(fv_.mesh().n_faces()) && K.size() == static_cast<std::size_t>(fv_.mesh().n_cells()),
                   "restart interface data of another mesh");
    nHatf_.assign(nHatf.begin(), nHatf.end());
    K_.assign(K.begin(), K.end());
}

void InterfaceProperties::correct_contact_angles(VolField<scalar>& alpha1, std::span<const Vec3> gradf, std::span<Vec3> nHatfv) const {
    const PolyMesh& mesh = fv_.mesh();
    for (std::size_t p = 0; p < alpha1.n_patches(); ++p) {
        auto* wall = dynamic_cast<ConstantAlphaContactAngle*>(&alpha1.boundary(p));
        if (!wall) continue;
        const Patch& patch = mesh.patches()[p];
        const auto theta = wall->theta();
        std::vector<scalar> gradient(wall->size());
        for (std::size_t i = 0; i < gradient.size(); ++i) {
            const auto f = static_cast<std::size_t>(patch.start) + i;
            const Vec3 nf = mesh.face_areas()[f] / mesh.face_mag_areas()[f];
            const scalar th = theta[i] * std::numbers::pi / 180;
            // Turn nHat in the plane of nHat and the wall normal until nHat . nf = cos(theta):
            // nHat' = a nf + b nHat with a, b from the cosines of the old and new angles.
            const Vec3 n = nHatfv[f];
            const scalar a12 = std::clamp(dot(n, nf), -1.0, 1.0);
            const scalar det = 1 - a12 * a12;
            if (det > 1e-12) {
                const scalar b1 = std::cos(th), b2 = std::cos(std::acos(a12) - th);
                const scalar a = (b1 - a12 * b2) / det, b = (b2 - a12 * b1) / det;
                const Vec3 turned = nf * a + n * b;
                nHatfv[f] = turned / (mag(turned) + delta_n_);
            }
            gradient[i] = dot(nf, nHatfv[f]) * mag(gradf[f]);
        }
        wall->set_gradient(std::move(gradient), alpha1.cells());
    }
}

std::vector<scalar> InterfaceProperties::surface_tension_force(const VolField<scalar>& alpha1) const {
    const PolyMesh& mesh = fv_.mesh();
    if (sigma_ == 0) return std::vector<scalar>(static_cast<std::size_t>(mesh.n_faces()), 0.0);
    std::vector<scalar> sigmaK(K_.size());
    for (std::size_t i = 0; i < sigmaK.size(); ++i) sigmaK[i] = sigma_ * K_[i];
    const auto sigmaKf = fvc::interpolate(fv_, calculated_field<scalar>("sigmaK", mesh, std::move(sigmaK)), "interpolate(sigmaK)");
    auto f = fvc::sn_grad(fv_, alpha1, "snGrad(" + alpha1.name() + ")");
    for (std::size_t i = 0; i < f.size(); ++i) f[i] *= sigmaKf[i];
    for (const Patch& p : mesh.patches()) {
        if (FvContext::is_empty(p)) std::fill(f.begin() + p.start, f.begin() + p.start + p.size, 0.0);
    }
    return f;
}

std::vector<scalar> InterfaceProperties::near_interface(const VolField<scalar>& alpha1) {
    std::vector<scalar> m(alpha1.cells().size());
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = (alpha1.cells()[i] >= 0.01 && alpha1.cells()[i] <= 0.99) ? 1.0 : 0.0;
    return m;
}

}  // namespace froude
