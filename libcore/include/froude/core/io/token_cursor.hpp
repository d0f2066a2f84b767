#pragma once
// Reads typed values (numbers, vectors, tensors, lists, dimension sets) from the token stream of
// one dictionary entry, with errors that name the entry.
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"

namespace froude {

class TokenCursor {
public:
    TokenCursor(const Tokens& tokens, const Entry& entry) : tokens_(tokens), entry_(entry) {}

    bool at_end() const { return i_ >= tokens_.size(); }
    const Token& peek() const;
    const Token& next();
    void expect_punct(char c);
    bool accept_punct(char c);
    void expect_end();

    double read_scalar();
    label read_label();
    bool read_bool();
    std::string read_word();  ///< a word or a quoted string
    template <class T> T read_value();  ///< scalar or a parenthesised tuple
    template <class T> std::vector<T> read_list();  ///< `N(...)`, `(...)`, `N{v}` or a Block
    std::vector<std::string> read_word_list();
    DimensionSet read_dimensions();

    [[noreturn]] void fail(const std::string& what_expected) const;
    const Entry& entry() const { return entry_; }

private:
    const Tokens& tokens_;
    const Entry& entry_;
    std::size_t i_ = 0;
};

/// The number of a dimensioned scalar entry written any of OpenFOAM's ways: `nu 0.01;`,
/// `nu [0 2 -1 0 0 0 0] 0.01;` or `nu nu [0 2 -1 0 0 0 0] 0.01;` (the dimensions are not checked).
double read_dimensioned_scalar(const Entry& e);

}  // namespace froude
