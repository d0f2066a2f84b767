#pragma once
// The discretisation context every fvm:: and fvc:: operator takes: the mesh, the schemes of
// system/fvSchemes, simulated time (for ddt), the matrix pattern shared by all equations, the
// linear solvers, and the geometry of finite-volume discretisation computed once per mesh:
//     delta coefficients 1/|d| (d = C_N - C_P, internal faces),
//     non-orthogonal delta coefficients 1/max(n . d, 0.05 |d|),
//     non-orthogonal correction vectors k = n - d / max(n . d, 0.05 |d|)   (OpenFOAM's),
//     skew correction vectors C_f - C_i, C_i = w C_P + (1 - w) C_N where the line P-N crosses the
//     face (w the linear weight).
// In a parallel run the mesh is this process's part and `comm` the run's processes: operators
// reduce over it. Holds the mesh, dictionary, time and communicator by reference: they must outlive it.
#include <array>
#include <map>
#include <memory>
#include <string>

#include "froude/core/io/time.hpp"
#include "froude/core/linear/csr_matrix.hpp"
#include "froude/core/linear/linear_solver.hpp"
#include "froude/core/motion/mesh_face_motion.hpp"
#include "froude/core/parallel/communicator.hpp"
#include "froude/core/schemes/ddt/ddt_scheme.hpp"
#include "froude/core/schemes/fv_schemes.hpp"
#include "froude/core/schemes/grad/grad_scheme.hpp"
#include "froude/core/schemes/interpolation/interpolation_scheme.hpp"

namespace froude {

class FvContext {
public:
    FvContext(const PolyMesh& mesh, const Dict& fv_schemes, const Time& time, const Communicator& comm = Communicator::self());
    FvContext(const FvContext&) = delete;
    FvContext& operator=(const FvContext&) = delete;

    const PolyMesh& mesh() const { return mesh_; }
    const FvSchemes& schemes() const { return schemes_; }
    const Time& time() const { return time_; }
    const Communicator& comm() const { return comm_; }
    const std::shared_ptr<const CsrPattern>& pattern() const { return pattern_; }
    /// Overset constraints on the cells (null for an ordinary mesh). Setting them rebuilds the
    /// shared pattern with the donors' columns: matrices built before keep the old pattern, so
    /// set it before assembling a time step's equations. Every FvMatrix::solve then applies them.
    void set_cell_coupling(std::shared_ptr<const CellCoupling> coupling);
    const CellCoupling* cell_coupling() const { return coupling_.get(); }
    /// A moving mesh: after its points moved (MeshMotion::move), the faces' mesh flux and velocity
    /// at the new time; the discretisation's geometry is recomputed and schemes built on the old
    /// geometry are rebuilt on next use. Matrices assembled before are stale.
    void set_mesh_motion(MeshFaceMotion motion);
    /// Whether the mesh moves (set_mesh_motion was called).
    bool moving() const { return !mesh_motion_.flux.empty(); }
    /// Per face: the volume flux its motion sweeps (m^3/s), and its velocity; empty on a static mesh.
    std::span<const scalar> mesh_flux() const { return mesh_motion_.flux; }
    std::span<const Vec3> mesh_velocity() const { return mesh_motion_.velocity; }
    const LinearSolverRegistry& linear_solvers() const { return linear_solvers_; }
    /// The linear solver for field `psi` with these controls, kept between solves so that set-up
    /// work (AMG hierarchy, direct analysis) is reused: one per field, solver and preconditioner
    /// (p and pFinal share theirs when they name the same solver, preconditioner and smoother; the
    /// tolerances are updated, the set-up keys are the first entry's).
    LinearSolver& linear_solver(const std::string& psi, const SolverControls& controls) const;
    /// The linear solvers' kept set-ups (LinearSolver::kept_state), by solver key, for the restart
    /// file; and back from it: each is handed to its solver now or when the solver is first built.
    std::vector<std::pair<std::string, std::vector<scalar>>> solver_states() const;
    void restore_solver_states(std::vector<std::pair<std::string, std::vector<scalar>>> states) const;
    /// One line per solver that kept set-up work: "GAMG for p: 3 AMG hierarchies for 400 matrices, set-up 0.42 s".
    std::vector<std::string> solver_setup_summary() const;

    std::span<const scalar> delta_coeffs() const { return delta_coeffs_; }
    std::span<const scalar> non_orth_delta_coeffs() const { return non_orth_delta_coeffs_; }
    std::span<const Vec3> non_orth_correction_vectors() const { return non_orth_correction_; }
    /// Built on first use (only skewCorrected schemes need them).
    std::span<const Vec3> skew_correction_vectors() const;
    /// Directions the equations are solved in: false for the normal of empty patches (2-D, 1-D).
    const std::array<bool, 3>& solution_directions() const { return solution_directions_; }
    /// Empty patches hold no faces for the discretisation (as OpenFOAM's emptyFvPatch).
    static bool is_empty(const Patch& p) { return p.type == "empty"; }

    /// The interpolation scheme `key` of interpolationSchemes, with the face flux if it needs one.
    template <class T>
    std::unique_ptr<InterpolationScheme<T>> interpolation_scheme(const std::string& key, std::span<const scalar> flux = {}) const;
    /// A convection scheme `[bounded] Gauss <interpolation>` of divSchemes.
    template <class T>
    std::unique_ptr<InterpolationScheme<T>> convection_scheme(const std::string& key, std::span<const scalar> flux, bool* bounded) const;
    /// The gradient scheme `key` of gradSchemes (built once, then cached).
    template <class T>
    const GradScheme<T>& grad_scheme(const std::string& key) const;
    /// The least-squares gradient (built once): exact for linear fields in the interior of any
    /// mesh, the gradient skew corrections take.
    template <class T>
    const GradScheme<T>& least_squares_grad() const;
    /// The time scheme `key` of ddtSchemes (built once, then cached).
    const DdtScheme& ddt_scheme(const std::string& key) const;

    template <class T>
    const InterpolationRegistry<T>& interpolation_registry() const;
    template <class T>
    const GradRegistry<T>& grad_registry() const;

private:
    void compute_geometry();
    const PolyMesh& mesh_;
    FvSchemes schemes_;
    const Time& time_;
    const Communicator& comm_;
    std::shared_ptr<const CsrPattern> pattern_;
    std::shared_ptr<const CellCoupling> coupling_;
    MeshFaceMotion mesh_motion_;
    LinearSolverRegistry linear_solvers_{"linear solver"};
    InterpolationRegistry<scalar> interp_scalar_{"interpolation scheme"};
    InterpolationRegistry<Vec3> interp_vector_{"interpolation scheme"};
    GradRegistry<scalar> grad_scalar_{"gradient scheme"};
    GradRegistry<Vec3> grad_vector_{"gradient scheme"};
    DdtRegistry ddt_{"ddt scheme"};
    std::vector<scalar> delta_coeffs_, non_orth_delta_coeffs_;
    std::vector<Vec3> non_orth_correction_;
    mutable std::vector<Vec3> skew_correction_;
    std::array<bool, 3> solution_directions_{true, true, true};
    mutable std::map<std::string, std::unique_ptr<GradScheme<scalar>>> grad_scalar_cache_;
    mutable std::map<std::string, std::unique_ptr<GradScheme<Vec3>>> grad_vector_cache_;
    mutable std::unique_ptr<GradScheme<scalar>> least_squares_scalar_;
    mutable std::unique_ptr<GradScheme<Vec3>> least_squares_vector_;
    mutable std::map<std::string, std::unique_ptr<DdtScheme>> ddt_cache_;
    mutable std::map<std::string, std::unique_ptr<LinearSolver>> solver_cache_;
    mutable std::map<std::string, std::vector<scalar>> pending_solver_states_;  ///< restored, solver not built yet
};

}  // namespace froude
