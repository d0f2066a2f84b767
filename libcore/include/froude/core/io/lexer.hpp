#pragma once
// Splits OpenFOAM-format text into tokens: comments, words with balanced parentheses, quoted
// strings, numbers, punctuation, $variables and #directives; numeric lists after `List<T>` are
// read as a single Block (ASCII or binary).
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "froude/core/io/token.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

/// Binary layout of a file, from the FoamFile header's `format` and `arch` entries.
struct StreamFormat {
    bool binary = false;
    int label_bytes = 4;
    int scalar_bytes = 8;
};

class Lexer {
public:
    /// `text` must outlive the lexer; `file` names it in tokens and errors.
    Lexer(std::string_view text, std::string file);

    std::optional<Token> next();
    std::optional<Token> peek();
    void set_format(const StreamFormat& f) { format_ = f; }
    const StreamFormat& format() const { return format_; }

    /// Read a list `N(...)`, `N{v}` or `(...)` of numeric items (`n_components` scalars each,
    /// parenthesised when more than one) into a Block token. Used after `List<T>` and by readers
    /// that know the item type (polyMesh points, owner).
    Token read_numeric_list(int n_components, bool is_label);
    /// Read a label list `N(...)`, `N{v}` or binary into `out` without an intermediate Block.
    void read_labels(std::vector<label>& out);
    /// Read a faceList/labelListList: `N( k(a b c) ...)` -> offsets + flat labels.
    void read_label_list_list(std::vector<label>& offsets, std::vector<label>& items);

    /// The rest of the current line, trimmed (for #includeFunc name(args...)).
    std::string read_rest_of_line();
    SourcePos pos() const;
    [[noreturn]] void fail(const std::string& message, const std::string& expected = {}) const;
    bool at_end();

private:
    void skip_space_and_comments();
    char cur() const { return i_ < text_.size() ? text_[i_] : '\0'; }
    char at(std::size_t k) const { return i_ + k < text_.size() ? text_[i_ + k] : '\0'; }
    void advance(std::size_t n = 1);
    Token make(TokenKind kind) const;
    Token lex_one();
    std::optional<Token> try_block_after(const Token& tok);
    Token read_numeric_list_after_count(ListItemType type, label n);
    double read_number_ascii();
    /// Inside a list: false (and the ')' consumed) at its end; true when an item follows.
    bool next_list_item();
    label read_count();
    label read_label_ascii();
    void expect_char(char c, const char* what);
    void read_binary(void* dst, std::size_t bytes);

    std::string_view text_;
    std::shared_ptr<const std::string> file_;
    std::size_t i_ = 0;
    int line_ = 1;
    std::size_t line_start_ = 0;
    StreamFormat format_;
    std::optional<Token> peeked_;
    ListItemType pending_list_;  ///< set after a `List<T>` word
};

}  // namespace froude
