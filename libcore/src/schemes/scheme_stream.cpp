#include "froude/core/schemes/scheme_stream.hpp"

#include <algorithm>

namespace froude {

std::string read_scheme_name(TokenCursor& spec, const std::vector<std::string>& names, const std::string& what) {
    const Token& t = spec.peek();
    if (spec.at_end() || !t.is_word()) spec.fail("the name of a " + what);
    if (std::find(names.begin(), names.end(), t.text) != names.end()) return spec.next().text;
    InputErrorInfo info;
    info.pos = spec.entry().value_pos();
    if (t.file) info.pos = {*t.file, t.line, t.column};
    info.message = "unknown " + what + " '" + t.text + "'";
    info.key_path = spec.entry().key_path();
    std::string found;
    for (const auto& tok : spec.entry().tokens()) found += (found.empty() ? "" : " ") + tok.spelling();
    info.found = found;
    info.choices = names;
    const std::string guess = did_you_mean(t.text, names);
    info.hint = (guess.empty() ? std::string() : "did you mean '" + guess + "'? ") + "(froude help schemes)";
    throw InputError(std::move(info));
}

scalar read_optional_scalar(TokenCursor& spec, scalar fallback) {
    return !spec.at_end() && spec.peek().is_number() ? spec.read_scalar() : fallback;
}

}  // namespace froude
