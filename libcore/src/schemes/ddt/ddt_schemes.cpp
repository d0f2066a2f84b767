// Euler, backward and steadyState time schemes (see ddt_scheme.hpp for the formulas).
#include "froude/core/schemes/ddt/ddt_scheme.hpp"

#include <algorithm>

#include "froude/core/schemes/scheme_stream.hpp"
#include "froude/core/util/error.hpp"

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

}  // namespace

std::array<scalar, 3> CrankNicolson::coefficients(const Time&, int) const { return {1, 1, 0}; }

CrankNicolson::Derivative& CrankNicolson::derivative(const std::string& name, const Time& time, std::size_t size) const {
    auto [it, fresh] = derivatives_.try_emplace(name);
    if (fresh) {
        // Asked for in the run's first step, or before it (terms built ahead of the loop): that step.
        it->second.start_index = std::max(time.index(), time.start_index() + 1);
        it->second.updated_index = time.index();
        it->second.values.assign(size, 0.0);
    }
    FROUDE_REQUIRE(it->second.values.size() == size, "CrankNicolson: " + name + " changed size");
    return it->second;
}

scalar CrankNicolson::coefficient(const std::string& name, const Time& time) const {
    const auto it = derivatives_.find(name);
    const long start = it == derivatives_.end() ? std::max(time.index(), time.start_index() + 1) : it->second.start_index;
    return time.index() > start ? 1 + psi_ : 1;
}

std::span<const scalar> CrankNicolson::old_derivative(const std::string& name, const Time& time, std::span<const scalar> old,
                                                      std::span<const scalar> old_old, OldOldLevel level) const {
    Derivative& d = derivative(name, time, old.size());
    const bool v1912 = variant_ == CrankNicolsonVariant::openfoam_v1912;
    if (d.updated_index != time.index() || (v1912 && time.index() > d.start_index)) {
        d.updated_index = time.index();
        const scalar r0 = (time.index() > d.start_index + 1 ? 1 + psi_ : 1) / time.delta_t0();
        const bool copied = v1912 && level == OldOldLevel::made_on_first_use && time.index() == d.start_index + 1;
        for (std::size_t i = 0; i < old.size(); ++i) d.values[i] = (copied ? 0.0 : r0 * (old[i] - old_old[i])) - psi_ * d.values[i];
    }
    return d.values;
}

std::map<std::string, std::vector<scalar>> CrankNicolson::state() const {
    std::map<std::string, std::vector<scalar>> out;
    for (const auto& [name, d] : derivatives_) out[name] = d.values;
    return out;
}

void CrankNicolson::restore(const std::string& name, std::vector<scalar> values, const Time& time) const {
    derivatives_[name] = Derivative{-2, time.index(), std::move(values)};
}

namespace {

template <class S>
void add(DdtRegistry& r, const std::string& name, const std::string& summary) {
    r.add(name, [](TokenCursor&) -> std::unique_ptr<DdtScheme> { return std::make_unique<S>(); }, ParamSchema(name, summary));
}

}  // namespace

std::unique_ptr<DdtScheme> make_ddt(const DdtRegistry& r, TokenCursor& spec) {
    const std::string name = read_scheme_name(spec, r.names(), r.what());
    return r.create(name, spec.entry(), spec);
}

const DdtScheme& euler_ddt() {
    static const Euler euler;
    return euler;
}

void register_ddt_schemes(DdtRegistry& r) {
    add<Euler>(r, "Euler", "first-order implicit Euler");
    add<Backward>(r, "backward", "second-order backward differencing (three time levels)");
    add<SteadyState>(r, "steadyState", "no time derivative");
    r.add("CrankNicolson", [](TokenCursor& spec) -> std::unique_ptr<DdtScheme> {
        const scalar psi = spec.read_scalar();
        if (psi < 0 || psi > 1) spec.fail("an off-centring coefficient psi between 0 (Euler) and 1 (Crank-Nicolson)");
        return std::make_unique<CrankNicolson>(psi);
    }, ParamSchema("CrankNicolson", "second-order Crank-Nicolson, off-centred by psi in [0, 1] (1: pure Crank-Nicolson)"));
}

}  // namespace froude
