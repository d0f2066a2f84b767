#include "froude/vof/bc/outlet_phase_mean_velocity.hpp"

#include "context_fields.hpp"

namespace froude {

OutletPhaseMeanVelocity::OutletPhaseMeanVelocity(const PolyMesh& mesh, label patch, const Dict& params, std::span<const Vec3> cells)
    : Mixed<Vec3>(mesh, patch, params) {
    u_mean_ = read_function1<scalar>(params, "Umean");
    params.get<std::string>("alpha");
    init_values(params, cells, false);
}

void OutletPhaseMeanVelocity::evaluate(std::span<const Vec3> cells, const BcContext& ctx) {
    if (ctx.scalar_field) {  // without the solver's fields (construction): zero gradient, the values as read
        const auto [alpha, wetted] = vof_bc::wetted_part(ctx, *this, mesh_, params_, "to take the mean velocity over");
        const auto Uzg = patch_internal(cells);
        const auto start = static_cast<std::size_t>(patch().start);
        scalar flux = 0;
        for (std::size_t i = 0; i < size(); ++i) flux += alpha[i] * dot(mesh_.face_areas()[start + i], Uzg[i]);
        flux = ctx.sum(flux);
        const scalar Uzg_mean = flux / wetted;
        const scalar Umean = u_mean_->value(ctx.time);
        const auto& n = unit_normals();
        for (std::size_t i = 0; i < size(); ++i) {
            // Either way the faces' phase mean is Umean exactly; a zero divisor (both means zero,
            // or an odd inflowing Umean) leaves the outlet zero-gradient.
            if (Uzg_mean >= Umean) {
                ref_value_[i] = Vec3{};
                fraction_[i] = Uzg_mean != 0 ? 1 - Umean / Uzg_mean : 0.0;
            } else {
                ref_value_[i] = n[i] * (Umean + Uzg_mean);
                fraction_[i] = Umean != 0 ? 1 - Uzg_mean / Umean : 0.0;
            }
        }
    }
    Mixed<Vec3>::evaluate(cells, ctx);
}

}  // namespace froude
