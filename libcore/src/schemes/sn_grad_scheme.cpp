#include "froude/core/schemes/sn_grad_scheme.hpp"

#include "froude/core/schemes/scheme_stream.hpp"

namespace froude {

SnGradScheme SnGradScheme::read(TokenCursor& spec) {
    const std::string name = read_scheme_name(spec, {"corrected", "limited", "orthogonal", "uncorrected"}, "snGrad scheme");
    SnGradScheme s;
    if (name == "orthogonal") s.kind = Kind::orthogonal;
    if (name == "uncorrected") s.kind = Kind::uncorrected;
    if (name == "corrected") s.kind = Kind::corrected;
    if (name == "limited") {
        s.kind = Kind::limited;
        if (!spec.at_end() && spec.peek().is_word()) read_scheme_name(spec, {"corrected"}, "limited snGrad base scheme");
        s.psi = spec.read_scalar();
        if (s.psi < 0 || s.psi > 1) spec.fail("a limiter coefficient between 0 and 1");
    }
    return s;
}

}  // namespace froude
