#include "froude/vof/sources/register_vof_sources.hpp"

#include "froude/vof/sources/relaxation_zone.hpp"
#include "froude/vof/sources/sponge_layer.hpp"

namespace froude::vof {

void register_vof_sources(SourceRegistry& r) {
    r.add("spongeLayer",
          [](const SourceContext& ctx, const std::string& name, const Dict& d) -> std::unique_ptr<FvSource> {
              return std::make_unique<SpongeLayer>(ctx, name, d);
          },
          ParamSchema("spongeLayer", "momentum sink -rho a_s xi^2 (U - Uref) over a slab (a numerical beach)")
              .required("origin", ParamKind::vector3, "a point of the zone's inner edge", "m")
              .required("direction", ParamKind::vector3, "from the inner edge towards the boundary")
              .required("length", ParamKind::number, "thickness of the zone", "m")
              .required("coefficient", ParamKind::number, "a_s, the damping rate at the boundary", "1/s")
              .optional("Uref", ParamKind::vector3, "(0 0 0)", "the velocity the flow relaxes to (a current)", "m/s"));
    r.add("relaxationZone",
          [](const SourceContext& ctx, const std::string& name, const Dict& d) -> std::unique_ptr<FvSource> {
              return std::make_unique<RelaxationZone>(ctx, name, d);
          },
          ParamSchema("relaxationZone", "blends U and alpha towards waves or calm water over a slab (waves2Foam)")
              .required("origin", ParamKind::vector3, "a point of the zone's inner edge", "m")
              .required("direction", ParamKind::vector3, "from the inner edge towards the boundary")
              .required("length", ParamKind::number, "thickness of the zone", "m")
              .required("waterDepth", ParamKind::number, "still-water depth", "m")
              .optional("seaLevel", ParamKind::number, "0", "z of the still-water level", "m")
              .optional("alpha", ParamKind::word, "alpha.water", "the phase fraction field")
              .optional("waves", ParamKind::word, "(calm water)", "the constant/waveProperties entry of the target waves"));
}

}  // namespace froude::vof
