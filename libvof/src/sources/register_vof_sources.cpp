#include "froude/vof/sources/register_vof_sources.hpp"

#include "froude/vof/sources/relaxation_zone.hpp"
#include "froude/vof/sources/sponge_layer.hpp"

namespace froude::vof {

namespace {

template <class Source>
void add(SourceRegistry& r, const std::string& type, ParamSchema schema) {
    r.add(type,
          [](const SourceContext& ctx, const std::string& name, const Dict& d) -> std::unique_ptr<FvSource> {
              return std::make_unique<Source>(ctx, name, d);
          },
          std::move(schema));
}

/// The keys of the slab both absorbers occupy (absorption_zone.hpp).
ParamSchema slab(const std::string& type, const std::string& summary) {
    ParamSchema s(type, summary);
    s.required("origin", ParamKind::vector3, "a point of the zone's inner edge", "m")
        .required("direction", ParamKind::vector3, "from the inner edge towards the boundary")
        .required("length", ParamKind::number, "thickness of the zone", "m");
    return s;
}

}  // namespace

void register_vof_sources(SourceRegistry& r) {
    add<SpongeLayer>(r, "spongeLayer",
                     slab("spongeLayer", "momentum sink -rho a_s xi^2 (U - Uref) over a slab (a numerical beach)")
                         .required("coefficient", ParamKind::number, "a_s, the damping rate at the boundary", "1/s")
                         .optional("Uref", ParamKind::vector3, "(0 0 0)", "the velocity the flow relaxes to (a current)", "m/s"));
    add<RelaxationZone>(r, "relaxationZone",
                        slab("relaxationZone", "blends U and alpha towards waves or calm water over a slab (waves2Foam)")
                            .required("waterDepth", ParamKind::number, "still-water depth", "m")
                            .optional("seaLevel", ParamKind::number, "0", "z of the still-water level", "m")
                            .optional("alpha", ParamKind::word, "alpha.water", "the phase fraction field")
                            .optional("waves", ParamKind::word, "(calm water)", "the constant/waveProperties entry of the target waves"));
}

}  // namespace froude::vof
