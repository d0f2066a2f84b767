// libcore's finite-volume sources, by the names OpenFOAM's fvOptions use.
#include "froude/core/sources/fv_source.hpp"
#include "froude/core/sources/mean_velocity_force.hpp"
#include "froude/core/sources/semi_implicit_source.hpp"
#include "froude/core/util/param_schema.hpp"

namespace froude {

void register_sources(SourceRegistry& r) {
    for (const char* type : {"semiImplicitSource", "scalarSemiImplicitSource", "vectorSemiImplicitSource"}) {
        r.add(type,
              [type](const SourceContext& ctx, const std::string& name, const Dict& d) -> std::unique_ptr<FvSource> {
                  return std::make_unique<SemiImplicitSource>(ctx, name, d, type);
              },
              ParamSchema(type, "explicit and implicit source Su + Sp psi per field in the selected cells")
                  .required("selectionMode", ParamKind::word, "all or cellZone")
                  .required("volumeMode", ParamKind::word, "absolute (totals over the selection) or specific (per unit volume)")
                  .required("injectionRateSuSp", ParamKind::dict, "per field (Su Sp)"));
    }
    r.add("meanVelocityForce",
          [](const SourceContext& ctx, const std::string& name, const Dict& d) -> std::unique_ptr<FvSource> {
              return std::make_unique<MeanVelocityForce>(ctx, name, d);
          },
          ParamSchema("meanVelocityForce", "the uniform pressure gradient that keeps the mean velocity of the selection at Ubar")
              .required("selectionMode", ParamKind::word, "all or cellZone")
              .required("fields", ParamKind::word_list, "the velocity field, (U)")
              .required("Ubar", ParamKind::vector3, "the mean velocity to keep")
              .optional("relaxation", ParamKind::number, "1", "factor on each gradient increment, in (0, 1]"));
}

}  // namespace froude
