#pragma once
// system/fvSchemes: which scheme each discretised term uses. A term is looked up as OpenFOAM looks
// it up: its key (`div(phi,U)`, `grad(p)`) in the section (divSchemes, gradSchemes, ...), exact
// then regular expression, else the section's `default`; a `default none;` means every term must
// be listed. Every key asked for is remembered, so a solver can list them (-listSchemes).
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"

namespace froude {

enum class SchemeSection { ddt, grad, div, laplacian, interpolation, snGrad };

/// OpenFOAM's dictionary name of a section: "ddtSchemes", "gradSchemes", ...
std::string section_name(SchemeSection s);

class FvSchemes {
public:
    /// `fv_schemes` is the parsed system/fvSchemes (it must outlive this object).
    explicit FvSchemes(const Dict& fv_schemes);

    /// The entry whose tokens name the scheme of `key`; InputError naming the section, the key
    /// and the keys present when there is neither an entry nor a usable default.
    const Entry& lookup(SchemeSection section, const std::string& key) const;

    /// The dictionary as read (for keys beside the schemes, such as ddtSchemes' CrankNicolsonVariant).
    const Dict& dict() const { return dict_; }
    /// Every (section, key) looked up so far, in first-use order.
    const std::vector<std::pair<SchemeSection, std::string>>& requested() const { return requested_; }
    /// "divSchemes  div(phi,U)  Gauss linear" lines for -listSchemes.
    std::string requested_report() const;

private:
    const Dict& dict_;
    mutable std::vector<std::pair<SchemeSection, std::string>> requested_;
};

}  // namespace froude
