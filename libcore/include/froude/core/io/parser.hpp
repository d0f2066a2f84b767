#pragma once
// Parser for OpenFOAM's dictionary format: FoamFile header, nested dictionaries, lists, dimension
// sets, comments, $macros with OpenFOAM's scoping, #include / #sinclude / #includeEtc /
// #includeFunc / #remove, quoted regular-expression keys.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/io/lexer.hpp"

namespace froude {

struct ParseOptions {
    std::filesystem::path case_dir;                 ///< for $FOAM_CASE and <case>
    std::vector<std::filesystem::path> etc_dirs;    ///< for #includeEtc; empty = etc_dirs()
};

/// Parse `text` (the contents of `file`) into a top-level dictionary.
Dict parse_dictionary(std::string_view text, const std::string& file, const ParseOptions& opts = {});
/// Read and parse a file (gzip allowed); InputError if it is missing or malformed.
Dict read_dictionary(const std::filesystem::path& file, const ParseOptions& opts = {});

/// Parse dictionary entries from `lex` up to and including the closing '}' into `d` (the
/// opening '{' already read). Used by readers of lists of dictionaries (polyMesh/boundary).
void parse_dictionary_body(Lexer& lex, Dict& d, const ParseOptions& opts = {});

/// Build a dictionary from already-expanded tokens `{ key value; sub { ... } }` starting at
/// tokens[i] (just after the opening '{'); advances i past the closing '}'. Used for
/// dictionaries nested in list values (blockMeshDict boundary, polyMesh lists).
void parse_dictionary_tokens(const Tokens& tokens, std::size_t& i, Dict& d);

/// One element of a list of named dictionaries `( name { ... } name { ... } )`.
struct NamedDict {
    std::string name;
    Dict dict;
};
/// The elements of entry `e` holding a list of named dictionaries (blockMeshDict's boundary,
/// setFieldsDict's regions); InputError naming the entry otherwise. `what` describes an element
/// for the error ("name { type patch; faces (...); }").
std::vector<NamedDict> read_named_dicts(const Entry& e, const std::string& what);

/// The elements of entry `e` holding a list of anonymous dictionaries `( { ... } { ... } )`
/// (topoSetDict's actions); each is named "<key>[i]" for messages.
std::vector<Dict> read_dict_list(const Entry& e, const std::string& what);

/// Parse only the FoamFile header at the start of a lexer's text (if any) and set the lexer's
/// binary format from it; the header dictionary is returned (empty if there is none).
Dict read_foam_header(Lexer& lexer);
/// The stream format a header describes (format ascii|binary; arch "LSB;label=32;scalar=64").
StreamFormat stream_format(const Dict& header);

}  // namespace froude
