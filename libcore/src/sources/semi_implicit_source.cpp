#include "froude/core/sources/semi_implicit_source.hpp"

#include <utility>

#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"

namespace froude {

namespace {

std::vector<std::string> rate_fields(const Dict& dict, const std::string& type) {
    return FvSource::coeffs(dict, type).sub("injectionRateSuSp").keys();
}

}  // namespace

SemiImplicitSource::SemiImplicitSource(const SourceContext& ctx, const std::string& name, const Dict& dict, std::string type)
    : FvSource(name, dict, rate_fields(dict, type)), type_(std::move(type)), cells_(coeffs(dict, type_), ctx.fv.mesh(), ctx.fv.comm()) {
    const Dict& c = coeffs(dict, type_);
    if (c.get_choice("volumeMode", {"absolute", "specific"}) == "absolute") volume_divisor_ = cells_.volume();
    const Dict& rates = c.sub("injectionRateSuSp");
    for (const std::string& field : rates.keys()) {
        const Entry& e = rates.at(field);
        e.mark_read();
        entries_[field] = &e;
        TokenCursor cur(e.tokens(), e);
        cur.expect_punct('(');
        const bool vector = cur.peek().is_punct('(');
        if (vector) {
            const auto su = cur.read_value<Vec3>();
            vector_rates_[field] = {su / volume_divisor_, cur.read_scalar() / volume_divisor_};
        } else {
            const scalar su = cur.read_scalar();
            scalar_rates_[field] = {su / volume_divisor_, cur.read_scalar() / volume_divisor_};
        }
        cur.expect_punct(')');
        cur.expect_end();
    }
}

template <class T>
void SemiImplicitSource::add_to(FvMatrix<T>& eqn, const T& su, scalar sp) const {
    const auto volumes = eqn.fv().mesh().cell_volumes();
    CsrMatrix& A = eqn.matrix();
    std::vector<T>& source = eqn.source();
    const std::span<const T> psi = std::as_const(eqn.psi()).cells();
    // Right-hand side Su + Sp psi: A psi = source, so Sp < 0 goes to the diagonal, Sp > 0 to the source.
    for (const label cell : cells_.cells()) {
        const auto i = static_cast<std::size_t>(cell);
        const scalar v = volumes[i];
        source[i] += v * su;
        if (sp < 0) {
            A.diag(cell) -= v * sp;
        } else {
            source[i] += v * sp * psi[i];
        }
    }
}

void SemiImplicitSource::add(FvMatrix<scalar>& eqn, const VolField<scalar>*) const {
    const auto it = scalar_rates_.find(eqn.psi().name());
    if (it == scalar_rates_.end()) {
        entries_.at(eqn.psi().name())->fail("the rate of scalar field '" + eqn.psi().name() + "' is given as a vector", "(Su Sp)");
    }
    add_to(eqn, it->second.first, it->second.second);
}

void SemiImplicitSource::add(FvMatrix<Vec3>& eqn, const VolField<scalar>*) const {
    const auto it = vector_rates_.find(eqn.psi().name());
    if (it == vector_rates_.end()) {
        entries_.at(eqn.psi().name())->fail("the rate of vector field '" + eqn.psi().name() + "' is given as a scalar",
                                            "((Sux Suy Suz) Sp)");
    }
    add_to(eqn, it->second.first, it->second.second);
}

std::vector<std::string> SemiImplicitSource::summary() const {
    return {"    " + cells_.description()};
}

}  // namespace froude
