#pragma once
// Writing OpenFOAM-format text: the banner and FoamFile header, dictionaries, numbers at a given
// precision (as a C++ stream in general format writes them, which is what OpenFOAM does).
#include <string>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/types.hpp"

namespace froude {

struct HeaderInfo {
    std::string class_name;   ///< dictionary, volScalarField, faceCompactList, ...
    std::string object;       ///< file name
    std::string location;     ///< "0", "constant/polyMesh"; empty: omitted
    bool binary = false;
    std::string note;
};

/// Banner, FoamFile header and separator line, as OpenFOAM writes them.
std::string foam_header(const HeaderInfo& h);
/// The closing comment line OpenFOAM ends every file with.
std::string foam_footer();

/// `v` with `precision` significant digits in general format ("0.005", "1e-05", "2").
std::string format_scalar(double v, int precision);
/// "(x y z)", each component as format_scalar writes it.
std::string format_vector(const Vec3& v, int precision = 6);
/// Entries of `d` in OpenFOAM layout (key padded to 16, sub-dictionaries in braces).
std::string write_dict_entries(const Dict& d, int indent = 0);
/// A token stream as text, with OpenFOAM's spacing around parentheses.
std::string write_tokens(const Tokens& tokens);

}  // namespace froude
