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
#include "froude/core/util/param_schema.hpp"

namespace froude {

namespace {

template <template <class> class Bc, class T>
void add(BcRegistry<T>& r, const std::string& name, ParamSchema schema) {
    r.add(name,
          [](const PolyMesh& m, label p, const Dict& d, std::span<const T> cells) -> std::unique_ptr<BoundaryCondition<T>> {
              return std::make_unique<Bc<T>>(m, p, d, cells);
          },
          std::move(schema));
}

/// `value`, which most conditions accept as the initial face values.
ParamSchema with_value(ParamSchema s, const char* help = "initial face values (default: the cells' values)") {
    return s.optional("value", ParamKind::field, "cell values", help);
}

template <class T>
void register_for(BcRegistry<T>& r) {
    add<FixedValue, T>(r, "fixedValue", ParamSchema("fixedValue", "prescribed face value").required("value", ParamKind::field, "the face values"));
    add<ZeroGradient, T>(r, "zeroGradient", with_value(ParamSchema("zeroGradient", "zero normal gradient: face value = cell value")));
    add<FixedGradient, T>(r, "fixedGradient", with_value(ParamSchema("fixedGradient", "prescribed normal gradient")
                                                              .required("gradient", ParamKind::field, "normal gradient, per unit length")));
    add<Calculated, T>(r, "calculated", with_value(ParamSchema("calculated", "face values set by the code (derived fields)")));
    add<Empty, T>(r, "empty", with_value(ParamSchema("empty", "not solved in the patch-normal direction (2-D, 1-D)")));
    add<Symmetry, T>(r, "symmetry", with_value(ParamSchema("symmetry", "mirror condition: normal component removed")));
    add<Symmetry, T>(r, "symmetryPlane", with_value(ParamSchema("symmetryPlane", "mirror condition on a plane patch")));
    add<Symmetry, T>(r, "slip", with_value(ParamSchema("slip", "tangential slip: normal component removed")));
    add<InletOutlet, T>(r, "inletOutlet", with_value(ParamSchema("inletOutlet", "inletValue where the flux enters, zero gradient where it leaves")
                                                          .required("inletValue", ParamKind::field, "value on inflow faces")
                                                          .optional("phi", ParamKind::word, "phi", "name of the flux field")));
    add<UniformFixedValue, T>(r, "uniformFixedValue", with_value(ParamSchema("uniformFixedValue", "uniform fixed value, a function of time")
                                                                      .required("uniformValue", ParamKind::function1, "the value at time t")));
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
                     with_value(ParamSchema("noSlip", "zero velocity on a wall")));
}

}  // namespace froude
