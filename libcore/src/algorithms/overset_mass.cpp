#include "froude/core/algorithms/overset_mass.hpp"

#include <cmath>

namespace froude {

OversetMassReport conserve_overset_mass(const FvContext& fv, std::span<scalar> phi, std::span<const scalar> gamma_faces,
                                        const VolField<scalar>& p, label reference_cell, const SolverControls& controls,
                                        const std::function<void(const SolveReport&)>& record) {
    OversetMassReport report;
    const CellCoupling* c = fv.cell_coupling();
    if (!c || c->hole_side.empty()) return report;
    const PolyMesh& mesh = fv.mesh();
    const auto nc = static_cast<std::size_t>(mesh.n_cells());
    const auto own = mesh.owner();
    const auto nei = mesh.neighbour();
    const auto magSf = mesh.face_mag_areas();
    label nz = 1;
    for (const label z : c->zones) nz = std::max(nz, z + 1);
    // Hole-side receptors, and each grid's fringe faces (a calculated cell beside one of them).
    std::vector<char> fringe(nc, 0);
    for (std::size_t k = 0; k < c->receptors.size(); ++k) fringe[static_cast<std::size_t>(c->receptors[k])] = c->hole_side[k];
    report.imbalance.assign(static_cast<std::size_t>(nz), 0.0);
    std::vector<scalar> area(static_cast<std::size_t>(nz), 0.0), magnitude(static_cast<std::size_t>(nz), 0.0);
    struct FringeFace {
        std::size_t face, cell;
        scalar sign;  ///< +1 if the calculated cell owns the face
    };
    std::vector<FringeFace> faces;
    for (std::size_t f = 0; f < nei.size(); ++f) {
        const auto o = static_cast<std::size_t>(own[f]), n = static_cast<std::size_t>(nei[f]);
        const bool co = c->calculated(own[f]), cn = c->calculated(nei[f]);
        if (co == cn) continue;
        const std::size_t cell = co ? o : n, other = co ? n : o;
        if (!fringe[other]) continue;
        const scalar sign = co ? 1.0 : -1.0;
        const auto z = static_cast<std::size_t>(c->zones[cell]);
        report.imbalance[z] += sign * phi[f];
        area[z] += magSf[f];
        magnitude[z] += std::abs(phi[f]);
        faces.push_back({f, cell, sign});
    }
    // Grids that need the correction, and (below) whether p is fixed somewhere on their boundary.
    std::vector<char> correct(static_cast<std::size_t>(nz), 0), fixed(static_cast<std::size_t>(nz), 0);
    for (std::size_t z = 0; z < correct.size(); ++z) correct[z] = area[z] > 0 && std::abs(report.imbalance[z]) > 1e-14 * magnitude[z];
    bool any = false;
    for (const char k : correct) any = any || k;
    if (!any) return report;

    // The correction potential's matrix: the grids to correct, calculated cells only; every other row psi = 0.
    CsrMatrix A(fv.pattern());
    std::vector<scalar> b(nc, 0.0), psi(nc, 0.0), coeff(static_cast<std::size_t>(mesh.n_faces()), 0.0);
    auto active = [&](std::size_t cell) { return c->calculated(static_cast<label>(cell)) && correct[static_cast<std::size_t>(c->zones[cell])]; };
    const auto& pat = A.pattern();
    auto values = A.values();
    const auto dc = fv.non_orth_delta_coeffs();
    for (std::size_t f = 0; f < nei.size(); ++f) {
        const auto o = static_cast<std::size_t>(own[f]), n = static_cast<std::size_t>(nei[f]);
        if (!active(o) || !active(n)) continue;
        const scalar a = gamma_faces[f] * magSf[f] * dc[f];
        coeff[f] = a;
        values[static_cast<std::size_t>(pat.face_upper()[f])] -= a;
        values[static_cast<std::size_t>(pat.face_lower()[f])] -= a;
        A.diag(static_cast<label>(o)) += a;
        A.diag(static_cast<label>(n)) += a;
    }
    for (std::size_t bp = 0; bp < p.n_patches(); ++bp) {
        const Patch& patch = mesh.patches()[bp];
        if (FvContext::is_empty(patch) || !p.boundary(bp).fixes_value()) continue;
        for (label fl = patch.start; fl < patch.start + patch.size; ++fl) {
            const auto f = static_cast<std::size_t>(fl);
            const auto cell = static_cast<std::size_t>(own[f]);
            if (!active(cell)) continue;
            fixed[static_cast<std::size_t>(c->zones[cell])] = 1;
            const Vec3 n = mesh.face_areas()[f] / magSf[f];
            const scalar a = gamma_faces[f] * magSf[f] / std::max(dot(n, mesh.face_centres()[f] - mesh.cell_centres()[cell]), 1e-300);
            coeff[f] = a;
            A.diag(static_cast<label>(cell)) += a;
        }
    }
    std::vector<scalar> q(faces.size());
    for (std::size_t k = 0; k < faces.size(); ++k) {
        const auto z = static_cast<std::size_t>(c->zones[faces[k].cell]);
        if (!correct[z]) continue;
        q[k] = -report.imbalance[z] * magSf[faces[k].face] / area[z];
        b[faces[k].cell] -= q[k];
    }
    // A grid with p fixed nowhere: psi is set by one pinned cell, whose balance then takes -eps: p's
    // reference cell if the grid holds it (the pressure equation left +eps there), else its first cell.
    std::vector<char> pinned_zone(static_cast<std::size_t>(nz), 0), row_off(nc, 0);
    if (reference_cell >= 0 && active(static_cast<std::size_t>(reference_cell))) {
        const auto z = static_cast<std::size_t>(c->zones[static_cast<std::size_t>(reference_cell)]);
        if (!fixed[z]) pinned_zone[z] = 2;
    }
    for (std::size_t i = 0; i < nc; ++i) {
        const auto z = static_cast<std::size_t>(c->zones[i]);
        const bool pin = active(i) && !fixed[z] &&
                         (pinned_zone[z] == 0 || (pinned_zone[z] == 2 && static_cast<label>(i) == reference_cell));
        if (pin) pinned_zone[z] = 1;
        row_off[i] = !active(i) || pin;
        if (!row_off[i]) continue;
        // psi_i = 0, decoupled from its neighbours.
        for (label j = pat.row_offsets()[i]; j < pat.row_offsets()[i + 1]; ++j) values[static_cast<std::size_t>(j)] = 0;
        A.diag(static_cast<label>(i)) = 1;
        b[i] = 0;
    }
    // A pinned cell's column too (its psi is 0): the matrix stays symmetric, for PCG.
    for (std::size_t f = 0; f < nei.size(); ++f) {
        const auto o = static_cast<std::size_t>(own[f]), n = static_cast<std::size_t>(nei[f]);
        if (row_off[o] && !row_off[n]) values[static_cast<std::size_t>(pat.face_lower()[f])] = 0;  // a_nei,own
        if (row_off[n] && !row_off[o]) values[static_cast<std::size_t>(pat.face_upper()[f])] = 0;  // a_own,nei
    }
    record(fv.linear_solver(controls.field.empty() ? "pcorr" : controls.field, controls).solve(A, psi, b));
    for (std::size_t f = 0; f < nei.size(); ++f) {
        if (coeff[f] != 0) phi[f] += coeff[f] * (psi[static_cast<std::size_t>(own[f])] - psi[static_cast<std::size_t>(nei[f])]);
    }
    for (std::size_t f = nei.size(); f < coeff.size(); ++f) {
        if (coeff[f] != 0) phi[f] += coeff[f] * psi[static_cast<std::size_t>(own[f])];
    }
    for (std::size_t k = 0; k < faces.size(); ++k) phi[faces[k].face] += faces[k].sign * q[k];
    report.corrected = true;
    return report;
}

}  // namespace froude
