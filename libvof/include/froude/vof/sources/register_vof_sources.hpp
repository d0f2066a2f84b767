#pragma once
// libvof's finite-volume sources: spongeLayer (sponge_layer.hpp) and relaxationZone (relaxation_zone.hpp).
#include "froude/core/sources/fv_source.hpp"

namespace froude::vof {

void register_vof_sources(SourceRegistry& r);

}  // namespace froude::vof
