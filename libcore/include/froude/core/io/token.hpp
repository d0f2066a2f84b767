#pragma once
// Tokens of OpenFOAM's text format. A Block holds a whole numeric list read in one go
// (`List<vector> 3 ((0 0 0) ...)` in ASCII, or the raw bytes of a binary list), so that a
// million-value field never becomes a million tokens.
#include <memory>
#include <string>
#include <vector>

#include "froude/core/types.hpp"

namespace froude {

enum class TokenKind {
    Word,       ///< identifier-like text, may contain balanced parentheses: div(phi,U)
    String,     ///< "quoted text" (quotes removed)
    Number,     ///< integer or floating-point literal
    Punct,      ///< one of ; { } ( ) [ ]
    Variable,   ///< $name, ${name}, $:scoped.name
    Directive,  ///< #include, #includeEtc, ...
    Block,      ///< a numeric list read as a whole
};

/// A numeric list of `n_items` items of `n_components` scalars each, flattened.
struct NumericBlock {
    int n_components = 1;
    bool is_label = false;   ///< item type was label (integer)
    std::vector<double> values;
    std::size_t n_items() const {
        return n_components ? values.size() / static_cast<std::size_t>(n_components) : 0;
    }
};

struct Token {
    TokenKind kind = TokenKind::Word;
    std::string text;          ///< word/string/variable/directive text; number as written
    double number = 0;
    bool is_integer = false;
    std::shared_ptr<const NumericBlock> block;
    std::shared_ptr<const std::string> file;
    int line = 0;
    int column = 0;

    bool is_punct(char c) const { return kind == TokenKind::Punct && text.size() == 1 && text[0] == c; }
    bool is_word() const { return kind == TokenKind::Word; }
    bool is_number() const { return kind == TokenKind::Number; }
    /// The token as it would be written back to a file.
    std::string spelling() const;
};

using Tokens = std::vector<Token>;

/// Items of a `List<T>`: number of scalar components and whether integral, or nullopt-like
/// {0,false} for a type name that is not a numeric list.
struct ListItemType {
    int n_components = 0;
    bool is_label = false;
};
ListItemType list_item_type(std::string_view type_name);

}  // namespace froude
