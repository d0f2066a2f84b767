// Euler, backward and steadyState time schemes (see ddt_scheme.hpp for the formulas).
#include "froude/core/schemes/ddt/ddt_scheme.hpp"

#include "froude/core/schemes/scheme_stream.hpp"

namespace froude {

namespace {

class Euler final : public DdtScheme {
public:
    std::array<scalar, 3> coefficients(const Time&, int) const override { return {1, 1, 0}; }
    int n_old_times() const override { return 1; }
};

class Backward final : public DdtScheme {
public:
    std::array<scalar, 3> coefficients(const Time& time, int n_old) const override {
        if (n_old < 2) return {1, 1, 0};  // first step: only one old level, Euler
        const scalar dt = time.delta_t(), dt0 = time.delta_t0();
        const scalar c0 = 1 + dt / (dt + dt0);
        const scalar c2 = dt * dt / (dt0 * (dt + dt0));
        return {c0, c0 + c2, c2};
    }
    int n_old_times() const override { return 2; }
};

class SteadyState final : public DdtScheme {
public:
    std::array<scalar, 3> coefficients(const Time&, int) const override { return {0, 0, 0}; }
    int n_old_times() const override { return 0; }
    bool is_steady() const override { return true; }
};

template <class S>
void add(DdtRegistry& r, const std::string& name, const std::string& summary) {
    r.add(name, [](TokenCursor&) -> std::unique_ptr<DdtScheme> { return std::make_unique<S>(); }, ParamSchema(name, summary));
}

}  // namespace

std::unique_ptr<DdtScheme> make_ddt(const DdtRegistry& r, TokenCursor& spec) {
    const std::string name = read_scheme_name(spec, r.names(), r.what());
    return r.create(name, spec.entry(), spec);
}

void register_ddt_schemes(DdtRegistry& r) {
    add<Euler>(r, "Euler", "first-order implicit Euler");
    add<Backward>(r, "backward", "second-order backward differencing (three time levels)");
    add<SteadyState>(r, "steadyState", "no time derivative");
}

}  // namespace froude
