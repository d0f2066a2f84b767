#include "froude/core/bc/register_bcs.hpp"

#include "froude/core/bc/calculated.hpp"
#include "froude/core/bc/empty.hpp"
#include "froude/core/bc/fixed_gradient.hpp"
#include "froude/core/bc/fixed_value.hpp"
#include "froude/core/bc/inlet_outlet.hpp"
#include "froude/core/bc/no_slip.hpp"
#include "froude/core/bc/symmetry.hpp"
#include "froude/core/bc/uniform_fixed_value.hpp"
#include "froude/core/bc/zero_gradient.hpp"

namespace froude {

namespace {

template <template <class> class Bc, class T>
void add(BcRegistry<T>& r, const std::string& name, std::string summary) {
    r.add(name,
          [](const PolyMesh& m, label p, const Dict& d, std::span<const T> cells) -> std::unique_ptr<BoundaryCondition<T>> {
              return std::make_unique<Bc<T>>(m, p, d, cells);
          },
          std::move(summary));
}

template <class T>
void register_for(BcRegistry<T>& r) {
    add<FixedValue, T>(r, "fixedValue", "prescribed face value `value`");
    add<ZeroGradient, T>(r, "zeroGradient", "zero normal gradient");
    add<FixedGradient, T>(r, "fixedGradient", "prescribed normal gradient `gradient`");
    add<Calculated, T>(r, "calculated", "value set by the code (derived fields)");
    add<Empty, T>(r, "empty", "not solved in the patch-normal direction (2-D)");
    add<Symmetry, T>(r, "symmetry", "mirror condition: normal component removed");
    add<Symmetry, T>(r, "symmetryPlane", "mirror condition on a plane patch");
    add<Symmetry, T>(r, "slip", "tangential slip: normal component removed");
    add<InletOutlet, T>(r, "inletOutlet", "inletValue where phi < 0, zero gradient otherwise");
    add<UniformFixedValue, T>(r, "uniformFixedValue", "fixed value from a function of time `uniformValue`");
}

}  // namespace

void register_bcs(BcRegistries& r) {
    register_for(r.scalar_bcs);
    register_for(r.vector_bcs);
    register_for(r.symm_tensor_bcs);
    register_for(r.tensor_bcs);
    r.vector_bcs.add("noSlip",
                     [](const PolyMesh& m, label p, const Dict& d, std::span<const Vec3> cells) -> std::unique_ptr<BoundaryCondition<Vec3>> {
                         return std::make_unique<NoSlip>(m, p, d, cells);
                     },
                     "zero velocity on a wall");
}

}  // namespace froude
