#include "froude/core/bc/register_bcs.hpp"

#include "froude/core/bc/calculated.hpp"
#include "froude/core/bc/cyclic.hpp"
#include "froude/core/bc/empty.hpp"
#include "froude/core/bc/fixed_flux_pressure.hpp"
#include "froude/core/bc/flow_rate_inlet_velocity.hpp"
#include "froude/core/bc/outlet_inlet.hpp"
#include "froude/core/bc/pressure_inlet_outlet_velocity.hpp"
#include "froude/core/bc/processor.hpp"
#include "froude/core/bc/total_pressure.hpp"
#include "froude/core/bc/fixed_gradient.hpp"
#include "froude/core/bc/fixed_value.hpp"
#include "froude/core/bc/inlet_outlet.hpp"
#include "froude/core/bc/mixed.hpp"
#include "froude/core/bc/moving_wall_velocity.hpp"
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
    add<OutletInlet, T>(r, "outletInlet", with_value(ParamSchema("outletInlet", "outletValue where the flux leaves, zero gradient where it enters")
                                                          .required("outletValue", ParamKind::field, "value on outflow faces")
                                                          .optional("phi", ParamKind::word, "phi", "name of the flux field")));
    add<Mixed, T>(r, "mixed", with_value(ParamSchema("mixed", "blend of a fixed value and a fixed gradient per face")
                                              .required("refValue", ParamKind::field, "the value where valueFraction is 1")
                                              .required("refGradient", ParamKind::field, "the normal gradient where valueFraction is 0")
                                              .required("valueFraction", ParamKind::field, "0 (gradient) to 1 (value) per face")));
    // The overset condition itself is zero gradient: the cells beside it are receptors, whose rows
    // the overset coupling replaces (liboverset), so its coefficients never reach a solution.
    add<ZeroGradient, T>(r, "overset", with_value(ParamSchema("overset", "outer boundary of an overset component grid: its cells are interpolated from the other grids")));
    add<Processor, T>(r, "processor", with_value(ParamSchema("processor", "faces shared with another process (decomposePar); values exchanged each evaluation")));
    add<Cyclic, T>(r, "cyclic", with_value(ParamSchema("cyclic", "one half of a periodic pair (boundary file: neighbourPatch); the cells of the other half lie across its faces")));
    add<UniformFixedValue, T>(r, "uniformFixedValue", with_value(ParamSchema("uniformFixedValue", "uniform fixed value, a function of time")
                                                                      .required("uniformValue", ParamKind::function1, "the value at time t")));
}

}  // namespace

void register_bcs(BcRegistries& r) {
    register_for(r.scalar_bcs);
    register_for(r.vector_bcs);
    register_for(r.symm_tensor_bcs);
    register_for(r.tensor_bcs);
    r.vector_bcs.add("movingWallVelocity",
                     [](const PolyMesh& m, label p, const Dict& d, std::span<const Vec3> cells) -> std::unique_ptr<BoundaryCondition<Vec3>> {
                         return std::make_unique<MovingWallVelocity>(m, p, d, cells);
                     },
                     ParamSchema("movingWallVelocity", "wall moving with the mesh: the face velocity, no flux through it (on a static mesh: the fixed value)")
                         .required("value", ParamKind::field, "the wall velocity"));
    r.vector_bcs.add("flowRateInletVelocity",
                     [](const PolyMesh& m, label p, const Dict& d, std::span<const Vec3> cells) -> std::unique_ptr<BoundaryCondition<Vec3>> {
                         return std::make_unique<FlowRateInletVelocity>(m, p, d, cells);
                     },
                     with_value(ParamSchema("flowRateInletVelocity", "uniform normal inflow carrying a volumetric flow rate")
                                    .required("volumetricFlowRate", ParamKind::function1, "flow rate Q(t)", "m^3/s")
                                    .optional("extrapolateProfile", ParamKind::switch_value, "no", "(not available yet)")));
    r.vector_bcs.add("pressureInletOutletVelocity",
                     [](const PolyMesh& m, label p, const Dict& d, std::span<const Vec3> cells) -> std::unique_ptr<BoundaryCondition<Vec3>> {
                         return std::make_unique<PressureInletOutletVelocity>(m, p, d, cells);
                     },
                     with_value(ParamSchema("pressureInletOutletVelocity", "beside a pressure condition: zero gradient out, normal zero gradient in")
                                    .optional("tangentialVelocity", ParamKind::field, "0", "tangential velocity on inflow", "m/s")
                                    .optional("phi", ParamKind::word, "phi", "name of the flux field")));
    r.scalar_bcs.add("totalPressure",
                     [](const PolyMesh& m, label p, const Dict& d, std::span<const scalar> cells) -> std::unique_ptr<BoundaryCondition<scalar>> {
                         return std::make_unique<TotalPressure>(m, p, d, cells);
                     },
                     with_value(ParamSchema("totalPressure", "p = p0 - |U|^2/2 where the flux enters, p0 where it leaves (kinematic)")
                                    .required("p0", ParamKind::field, "total pressure", "m^2/s^2")
                                    .optional("U", ParamKind::word, "U", "name of the velocity")
                                    .optional("phi", ParamKind::word, "phi", "name of the flux")
                                    .optional("rho", ParamKind::word, "none", "none (incompressible)")
                                    .optional("psi", ParamKind::word, "none", "none (incompressible)")
                                    .optional("gamma", ParamKind::number, "1", "(compressible only)")));
    r.scalar_bcs.add("fixedFluxPressure",
                     [](const PolyMesh& m, label p, const Dict& d, std::span<const scalar> cells) -> std::unique_ptr<BoundaryCondition<scalar>> {
                         return std::make_unique<FixedFluxPressure>(m, p, d, cells);
                     },
                     with_value(ParamSchema("fixedFluxPressure", "pressure gradient that makes the flux match the velocity condition")
                                    .optional("gradient", ParamKind::field, "0", "initial gradient (set by the solver)")));
    r.vector_bcs.add("noSlip",
                     [](const PolyMesh& m, label p, const Dict& d, std::span<const Vec3> cells) -> std::unique_ptr<BoundaryCondition<Vec3>> {
                         return std::make_unique<NoSlip>(m, p, d, cells);
                     },
                     with_value(ParamSchema("noSlip", "zero velocity on a wall")));
}

}  // namespace froude
