#pragma once
// Wall functions, by OpenFOAM name, as boundary conditions of the turbulence fields. The
// conditions hold their coefficients (Cmu, kappa, E, ...) and compute from what the model hands
// them (NearWallInputs); the model decides when (turbulence_model.hpp):
//   nut:     nutkWallFunction (from k), nutUSpaldingWallFunction (from U, Spalding's law),
//            nutLowReWallFunction (nut = 0: the viscous sublayer is resolved)
//   k, q, R: kqRWallFunction (zero gradient)
//   epsilon: epsilonWallFunction,  omega: omegaWallFunction. These fix the value in the wall
//            cells (and the production G there) instead of acting through the face, as OpenFOAM's
//            do; a cell with several wall faces takes the mean of their contributions.
// With y+ = Cmu^1/4 y sqrt(k) / nu and yPlusLam the intersection of the viscous and log laws
// (y+ = ln(E y+) / kappa, about 11.53 for kappa = 0.41, E = 9.8):
//   nutk:    nut_w = nu (y+ kappa / ln(E y+) - 1) above yPlusLam, else 0
//   epsilon: epsilon = Cmu^3/4 k^3/2 / (kappa y),  G = (nut_w + nu) |dU/dn|_w Cmu^1/4 sqrt(k) / (kappa y)
//            (lowReCorrection: epsilon = 2 k nu / y^2 and no G below yPlusLam)
//   omega:   omega_vis = 6 nu / (beta1 y^2), omega_log = sqrt(k) / (Cmu^1/4 kappa y); blended
//            sqrt(omega_vis^2 + omega_log^2) (default) or switched at yPlusLam; G as epsilon's
//            (not in the viscous sublayer when switched)
#include <span>
#include <vector>

#include "froude/core/bc/fixed_value.hpp"
#include "froude/core/bc/register_bcs.hpp"

namespace froude {

/// What a wall function sees on its patch: per face the wall distance of the owner cell's centre,
/// nu, the current nut on the wall, the wall-normal velocity gradient and the near-wall velocity
/// relative to the wall; per cell k.
struct NearWallInputs {
    std::span<const scalar> y;          ///< per face: the wall cell's distance (nearWallDist)
    std::span<const scalar> nu;         ///< per face: the laminar viscosity
    std::span<const scalar> nut_w;      ///< per face
    std::span<const scalar> mag_grad_U; ///< per face: |snGrad U|
    std::span<const scalar> mag_U_p;    ///< per face: |U_P - U_w| tangential to the wall
    std::span<const scalar> k;          ///< per cell (empty if the model has no k)
};

/// yPlusLam(kappa, E): y+ where the viscous and log laws meet (OpenFOAM's 10 fixed-point steps).
scalar y_plus_lam(scalar kappa, scalar E);

/// The log-law coefficients every wall function reads from its patch entry (positive), with
/// yPlusLam; constructing them also checks that the patch is a wall.
struct WallFunctionCoeffs {
    WallFunctionCoeffs(const PolyMesh& mesh, label patch, const Dict& params);
    scalar Cmu, kappa, E, y_plus_lam;
};

/// Base of the nut wall functions: fixed values the model updates with update().
class NutWallFunction : public FixedValue<scalar> {
public:
    NutWallFunction(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells);
    /// Recomputes the wall values of nut.
    void update(const NearWallInputs& in) { values_ = compute(in); }
    /// y+ of each face (for the y+ report), from the model's near-wall state.
    virtual std::vector<scalar> y_plus(const NearWallInputs& in) const;
    const WallFunctionCoeffs& coeffs() const { return c_; }

protected:
    virtual std::vector<scalar> compute(const NearWallInputs& in) const = 0;
    WallFunctionCoeffs c_;
};

class NutkWallFunction : public NutWallFunction {
public:
    using NutWallFunction::NutWallFunction;

protected:
    std::vector<scalar> compute(const NearWallInputs& in) const override;
};

class NutUSpaldingWallFunction : public NutWallFunction {
public:
    using NutWallFunction::NutWallFunction;
    /// y+ = y u_tau / nu from the friction velocity of Spalding's law (needs no k).
    std::vector<scalar> y_plus(const NearWallInputs& in) const override;

protected:
    std::vector<scalar> compute(const NearWallInputs& in) const override;
    /// u_tau solving Spalding's law y+ = u+ + (exp(kappa u+) - 1 - kappa u+ - (kappa u+)^2/2 - (kappa u+)^3/6) / E
    /// by Newton's method, from the previous nut's estimate.
    std::vector<scalar> u_tau(const NearWallInputs& in) const;
};

class NutLowReWallFunction : public NutWallFunction {
public:
    using NutWallFunction::NutWallFunction;
    /// y+ = y sqrt(nu |dU/dn|) / nu: the resolved wall shear.
    std::vector<scalar> y_plus(const NearWallInputs& in) const override;

protected:
    std::vector<scalar> compute(const NearWallInputs& in) const override;
};

/// Base of epsilon and omega wall functions: adds each face's weighted value and production to
/// its wall cell (weights: 1 / the cell's number of such faces).
class CellValueWallFunction : public FixedValue<scalar> {
public:
    CellValueWallFunction(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells);
    virtual void contribute(const NearWallInputs& in, std::span<const scalar> weights, std::span<scalar> G,
                            std::span<scalar> value) const = 0;
    /// The face values: the wall cells' values (a zero-gradient face).
    void set_face_values(std::span<const scalar> cells);

protected:
    WallFunctionCoeffs c_;
};

class EpsilonWallFunction : public CellValueWallFunction {
public:
    EpsilonWallFunction(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells);
    void contribute(const NearWallInputs& in, std::span<const scalar> weights, std::span<scalar> G,
                    std::span<scalar> value) const override;

private:
    bool low_re_correction_ = false;
};

class OmegaWallFunction : public CellValueWallFunction {
public:
    OmegaWallFunction(const PolyMesh& mesh, label patch, const Dict& params, std::span<const scalar> cells);
    void contribute(const NearWallInputs& in, std::span<const scalar> weights, std::span<scalar> G,
                    std::span<scalar> value) const override;

private:
    scalar beta1_ = 0.075;
    bool blended_ = true;
};

/// Adds the wall functions above and the turbulence inlet conditions (turbulence_inlets.hpp)
/// to the registries.
void register_turbulence_bcs(BcRegistries& r);

}  // namespace froude
