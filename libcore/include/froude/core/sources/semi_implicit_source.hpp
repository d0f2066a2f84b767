#pragma once
// OpenFOAM v1912's semiImplicitSource: per field a source S = Su + Sp psi added to the equation's right-hand
// side in the selected cells,
//     injectionRateSuSp { U ((0 0 9.81) 0); k (0.01 -0.5); }
// with volumeMode absolute (Su and Sp are totals over the selection: divided by its volume) or specific (per
// unit volume). Sp < 0 is implicit (a sink proportional to psi), Sp > 0 explicit, as fvm::SuSp. The values are
// in the units of the equation they enter (interFoam's momentum equation is per unit volume of mixture, so no
// density multiplies them). The typed names scalarSemiImplicitSource and vectorSemiImplicitSource (OpenFOAM's
// older spelling, still in many cases) select the same source, their coefficients in <type>Coeffs.
#include <map>

#include "froude/core/sources/fv_source.hpp"

namespace froude {

class SemiImplicitSource final : public FvSource {
public:
    /// `type`: semiImplicitSource, scalarSemiImplicitSource or vectorSemiImplicitSource.
    SemiImplicitSource(const SourceContext& ctx, const std::string& name, const Dict& dict, std::string type = "semiImplicitSource");
    std::string type() const override { return type_; }
    void add(FvMatrix<scalar>& eqn, const VolField<scalar>* rho) const override;
    void add(FvMatrix<Vec3>& eqn, const VolField<scalar>* rho) const override;
    std::vector<std::string> summary() const override;

private:
    template <class T>
    void add_to(FvMatrix<T>& eqn, const T& su, scalar sp) const;
    std::string type_;
    CellSelection cells_;
    scalar volume_divisor_ = 1;  ///< the selection's volume (absolute) or 1 (specific)
    std::map<std::string, std::pair<scalar, scalar>> scalar_rates_;
    std::map<std::string, std::pair<Vec3, scalar>> vector_rates_;
    std::map<std::string, const Entry*> entries_;  ///< each field's rate entry (errors point at it)
};

}  // namespace froude
