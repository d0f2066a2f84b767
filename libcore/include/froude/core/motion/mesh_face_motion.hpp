#pragma once
// What the discretisation needs of a moving mesh at one time, per face: the volume flux its motion
// sweeps (m^3/s) and its centre's velocity (zero on static faces). MeshMotion computes it.
#include <vector>

#include "froude/core/types.hpp"

namespace froude {

struct MeshFaceMotion {
    std::vector<scalar> flux;
    std::vector<Vec3> velocity;
};

}  // namespace froude
