#include "froude/core/linear/solver_controls.hpp"

#include "linear_solvers.hpp"

namespace froude {

SolverControls SolverControls::from_dict(const Dict& solvers, const std::string& field, bool final) {
    const std::string name = final ? field + "Final" : field;
    const Entry* e = solvers.find(name);
    if (!e) {
        InputErrorInfo info;
        info.pos = solvers.pos();
        info.message = "no solver settings for '" + name + "'";
        info.key_path = solvers.path();
        info.expected = "an entry '" + name + "' (or a pattern matching it) in solvers";
        info.choices = solvers.keys();
        throw InputError(std::move(info));
    }
    const Dict& d = e->dict();
    SolverControls c;
    c.field = name;
    c.solver = d.get<std::string>("solver");
    c.where = &d.at("solver");
    c.dict = &d;
    if (const Entry* p = d.find("preconditioner")) {
        // A word, or a dictionary { preconditioner GAMG; ... } as OpenFOAM allows.
        c.preconditioner = p->is_dict() ? p->dict().get<std::string>("preconditioner") : p->get<std::string>();
        c.preconditioner_dict = p->is_dict() ? &p->dict() : &d;
    }
    if (const Entry* s = d.find("smoother")) c.smoother = s->get<std::string>();
    c.tolerance = d.get_or<scalar>("tolerance", c.tolerance);
    c.rel_tol = d.get_or<scalar>("relTol", c.rel_tol);
    c.max_iter = d.get_or<label>("maxIter", c.max_iter);
    c.min_iter = d.get_or<label>("minIter", c.min_iter);
    c.n_sweeps = d.get_or<label>("nSweeps", c.n_sweeps);
    if (c.tolerance < 0) d.at("tolerance").fail("tolerance must not be negative", "a number >= 0");
    if (c.rel_tol < 0) d.at("relTol").fail("relTol must not be negative", "a number >= 0");
    // GAMG's own keys, checked (and marked read) now: the solver itself is built at the first
    // solve, after the run's check for unread keys.
    if (c.solver == "GAMG") gamg_settings(c.dict);
    if (c.preconditioner == "GAMG") gamg_settings(c.preconditioner_dict);
    return c;
}

}  // namespace froude
