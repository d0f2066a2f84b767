#pragma once
// Reading a scheme specification such as `Gauss linearUpwind grad(U)` or `limitedLinear 1` from
// the tokens of its fvSchemes entry, with errors at the offending word.
#include <string>
#include <vector>

#include "froude/core/io/token_cursor.hpp"

namespace froude {

/// The next word, which must be one of `names` (InputError at the word otherwise, listing them
/// with a did-you-mean; `what` is e.g. "interpolation scheme").
std::string read_scheme_name(TokenCursor& spec, const std::vector<std::string>& names, const std::string& what);

/// The next number if there is one, else `fallback`.
scalar read_optional_scalar(TokenCursor& spec, scalar fallback);

}  // namespace froude
