#include "froude/core/io/lexer.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace froude {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool ends_word(char c) {
    return is_space(c) || c == ';' || c == '{' || c == '}' || c == '"' || c == '[' || c == ']' ||
           c == '\0';
}
bool is_number_start(char c, char next) {
    if (c >= '0' && c <= '9') return true;
    if (c == '.' ) return next >= '0' && next <= '9';
    if (c == '-' || c == '+') return (next >= '0' && next <= '9') || next == '.';
    return false;
}

}  // namespace

std::string Token::spelling() const {
    switch (kind) {
        case TokenKind::String: {
            std::string s = "\"";
            for (char ch : text) {
                if (ch == '"' || ch == '\\') s += '\\';
                s += ch;
            }
            return s + "\"";
        }
        case TokenKind::Variable: return "$" + text;
        case TokenKind::Directive: return "#" + text;
        case TokenKind::Block: return "<list of " + std::to_string(block ? block->n_items() : 0) + ">";
        default: return text;
    }
}

ListItemType list_item_type(std::string_view t) {
    if (t == "List<scalar>") return {1, false};
    if (t == "List<vector>") return {3, false};
    if (t == "List<symmTensor>") return {6, false};
    if (t == "List<tensor>") return {9, false};
    if (t == "List<sphericalTensor>") return {1, false};
    if (t == "List<label>") return {1, true};
    if (t == "List<bool>") return {1, true};
    return {0, false};
}

Lexer::Lexer(std::string_view text, std::string file)
    : text_(text), file_(std::make_shared<const std::string>(std::move(file))) {}

SourcePos Lexer::pos() const {
    return {*file_, line_, static_cast<int>(i_ - line_start_) + 1};
}

void Lexer::fail(const std::string& message, const std::string& expected) const {
    InputErrorInfo info;
    info.pos = pos();
    info.message = message;
    info.expected = expected;
    throw InputError(std::move(info));
}

void Lexer::advance(std::size_t n) {
    for (std::size_t k = 0; k < n && i_ < text_.size(); ++k, ++i_) {
        if (text_[i_] == '\n') {
            ++line_;
            line_start_ = i_ + 1;
        }
    }
}

void Lexer::skip_space_and_comments() {
    while (i_ < text_.size()) {
        const char c = text_[i_];
        if (is_space(c)) {
            advance();
        } else if (c == '/' && at(1) == '/') {
            while (i_ < text_.size() && text_[i_] != '\n') ++i_;
        } else if (c == '/' && at(1) == '*') {
            const SourcePos start = pos();
            advance(2);
            while (i_ < text_.size() && !(text_[i_] == '*' && at(1) == '/')) advance();
            if (i_ >= text_.size()) {
                InputErrorInfo info;
                info.pos = start;
                info.message = "unterminated /* comment";
                info.expected = "*/ before the end of the file";
                throw InputError(std::move(info));
            }
            advance(2);
        } else {
            break;
        }
    }
}

std::string Lexer::read_rest_of_line() {
    peeked_.reset();
    std::string s;
    while (i_ < text_.size() && text_[i_] != '\n') {
        if (text_[i_] == '/' && (at(1) == '/' || at(1) == '*')) break;
        s += text_[i_++];
    }
    const auto b = s.find_first_not_of(" \t\r");
    const auto e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

bool Lexer::at_end() {
    if (peeked_) return false;
    skip_space_and_comments();
    return i_ >= text_.size();
}

Token Lexer::make(TokenKind kind) const {
    Token t;
    t.kind = kind;
    t.file = file_;
    t.line = line_;
    t.column = static_cast<int>(i_ - line_start_) + 1;
    return t;
}

std::optional<Token> Lexer::peek() {
    if (!peeked_) peeked_ = next();
    return peeked_;
}

std::optional<Token> Lexer::next() {
    if (peeked_) {
        auto t = std::move(peeked_);
        peeked_.reset();
        return t;
    }
    skip_space_and_comments();
    if (i_ >= text_.size()) return std::nullopt;
    Token tok = lex_one();
    if (auto block = try_block_after(tok)) return block;
    return tok;
}

std::optional<Token> Lexer::try_block_after(const Token& tok) {
    if (tok.kind == TokenKind::Word) {
        pending_list_ = list_item_type(tok.text);
        return std::nullopt;
    }
    const ListItemType pending = pending_list_;
    pending_list_ = {};
    if (pending.n_components == 0) return std::nullopt;
    if (tok.kind == TokenKind::Number && tok.is_integer) {
        skip_space_and_comments();
        if (cur() == '(' || cur() == '{') {
            // Re-read from the count: read_numeric_list parses "N(" itself.
            Token block = read_numeric_list_after_count(pending, static_cast<label>(tok.number));
            block.line = tok.line;
            block.column = tok.column;
            return block;
        }
    } else if (tok.is_punct('(')) {
        fail("a List<...> needs its size before '('", "N ( ... )");
    }
    return std::nullopt;
}

Token Lexer::lex_one() {
    const char c = cur();
    if (c == ';' || c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']') {
        Token t = make(TokenKind::Punct);
        t.text = std::string(1, c);
        advance();
        return t;
    }
    if (c == '"') {
        Token t = make(TokenKind::String);
        advance();
        while (true) {
            if (i_ >= text_.size()) fail("unterminated string", "a closing \"");
            const char ch = cur();
            if (ch == '\\' && (at(1) == '"' || at(1) == '\\')) {
                t.text += at(1);
                advance(2);
            } else if (ch == '"') {
                advance();
                break;
            } else {
                t.text += ch;
                advance();
            }
        }
        return t;
    }
    if (c == '$') {
        Token t = make(TokenKind::Variable);
        advance();
        if (cur() == '{') {
            advance();
            while (i_ < text_.size() && cur() != '}') {
                t.text += cur();
                advance();
            }
            if (cur() != '}') fail("unterminated ${...} variable", "a closing }");
            advance();
        } else {
            while (!ends_word(cur()) && cur() != '(' && cur() != ')') {
                t.text += cur();
                advance();
            }
        }
        if (t.text.empty()) fail("'$' without a variable name", "$name or ${name}");
        return t;
    }
    if (c == '#') {
        Token t = make(TokenKind::Directive);
        advance();
        if (cur() == '{') {
            fail("verbatim code blocks (#{ ... #}) are not accepted: input files are data",
                 "plain dictionary entries");
        }
        while (!ends_word(cur()) && cur() != '(' && cur() != ')') {
            t.text += cur();
            advance();
        }
        return t;
    }
    if (is_number_start(c, at(1))) {
        std::size_t j = i_;
        while (j < text_.size()) {
            const char d = text_[j];
            if ((d >= '0' && d <= '9') || d == '.' || d == 'e' || d == 'E' || d == '-' || d == '+')
                ++j;
            else
                break;
        }
        const char after = j < text_.size() ? text_[j] : '\0';
        if (ends_word(after) || after == '(' || after == ')') {
            std::string_view s = text_.substr(i_, j - i_);
            const char* first = s.data() + (s[0] == '+' ? 1 : 0);
            double v = 0;
            auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
            if (ec == std::errc() && ptr == s.data() + s.size()) {
                Token t = make(TokenKind::Number);
                t.text = std::string(s);
                t.number = v;
                t.is_integer = s.find_first_of(".eE") == std::string_view::npos;
                advance(j - i_);
                return t;
            }
        }
    }
    // A word: everything up to a delimiter, with balanced parentheses kept inside.
    Token t = make(TokenKind::Word);
    int depth = 0;
    while (i_ < text_.size()) {
        const char ch = cur();
        if (ends_word(ch)) break;
        if (ch == '(') {
            ++depth;
        } else if (ch == ')') {
            if (depth == 0) break;
            --depth;
        }
        t.text += ch;
        advance();
    }
    if (t.text.empty()) fail(std::string("unexpected character '") + c + "'");
    return t;
}

void Lexer::expect_char(char c, const char* what) {
    skip_space_and_comments();
    if (cur() != c) {
        fail(std::string("expected '") + c + "' " + what,
             std::string("'") + c + "', found '" + (cur() ? std::string(1, cur()) : "end of file") + "'");
    }
    advance();
}

double Lexer::read_number_ascii() {
    skip_space_and_comments();
    const char* first = text_.data() + i_;
    const char* last = text_.data() + text_.size();
    if (first < last && *first == '+') ++first;
    double v = 0;
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || (ptr < last && !ends_word(*ptr) && *ptr != '(' && *ptr != ')')) {
        fail("expected a number in a numeric list", "a number");
    }
    i_ = static_cast<std::size_t>(ptr - text_.data());
    return v;
}

label Lexer::read_count() {
    const label n = read_label_ascii();
    if (n < 0) fail("bad list size", "a non-negative integer");
    return n;
}

label Lexer::read_label_ascii() {
    const double v = read_number_ascii();
    constexpr double lo = static_cast<double>(std::numeric_limits<label>::min());
    constexpr double hi = static_cast<double>(std::numeric_limits<label>::max());
    if (!(v >= lo && v <= hi) || v != std::floor(v)) fail("expected an integer label", "an integer that fits a label");
    return static_cast<label>(v);
}

void Lexer::read_binary(void* dst, std::size_t bytes) {
    if (i_ + bytes > text_.size()) fail("binary list runs past the end of the file");
    std::memcpy(dst, text_.data() + i_, bytes);
    i_ += bytes;
}

bool Lexer::next_list_item() {
    skip_space_and_comments();
    if (cur() == ')') {
        advance();
        return false;
    }
    if (i_ >= text_.size()) fail("list not closed before the end of the file", "')'");
    return true;
}

Token Lexer::read_numeric_list(int n_components, bool is_label) {
    peeked_.reset();
    skip_space_and_comments();
    const int line = line_;
    label n = -1;
    if (cur() != '(') n = read_count();
    Token t = read_numeric_list_after_count({n_components, is_label}, n);
    t.line = line;
    return t;
}

Token Lexer::read_numeric_list_after_count(ListItemType type, label n) {
    auto block = std::make_shared<NumericBlock>();
    block->n_components = type.n_components;
    block->is_label = type.is_label;
    Token t = make(TokenKind::Block);
    skip_space_and_comments();
    const std::size_t nc = static_cast<std::size_t>(type.n_components);
    if (n >= 0 && cur() == '{') {
        // N{value}: a uniform list.
        advance();
        std::vector<double> item(nc);
        const bool paren = nc > 1;
        if (paren) expect_char('(', "opening a list item");
        for (auto& x : item) x = read_number_ascii();
        if (paren) expect_char(')', "closing a list item");
        expect_char('}', "closing a uniform list N{...}");
        if (static_cast<std::size_t>(n) * nc > (std::size_t{1} << 31)) fail("uniform list N{...} too large", "a size below 2^31 values");
        block->values.reserve(static_cast<std::size_t>(n) * nc);
        for (label k = 0; k < n; ++k) block->values.insert(block->values.end(), item.begin(), item.end());
        t.block = std::move(block);
        return t;
    }
    expect_char('(', "opening a list");
    if (format_.binary && n > 0) {
        const std::size_t count = static_cast<std::size_t>(n) * nc;
        const std::size_t item_bytes = static_cast<std::size_t>(type.is_label ? format_.label_bytes : format_.scalar_bytes);
        if (count > (text_.size() - i_) / item_bytes) fail("binary list of " + std::to_string(n) + " items runs past the end of the file");
        block->values.resize(count);
        if (type.is_label) {
            if (format_.label_bytes == 4) {
                std::vector<std::int32_t> raw(count);
                read_binary(raw.data(), count * 4);
                for (std::size_t k = 0; k < count; ++k) block->values[k] = raw[k];
            } else {
                std::vector<std::int64_t> raw(count);
                read_binary(raw.data(), count * 8);
                for (std::size_t k = 0; k < count; ++k) block->values[k] = static_cast<double>(raw[k]);
            }
        } else if (format_.scalar_bytes == 8) {
            read_binary(block->values.data(), count * 8);
        } else {
            std::vector<float> raw(count);
            read_binary(raw.data(), count * 4);
            for (std::size_t k = 0; k < count; ++k) block->values[k] = raw[k];
        }
        expect_char(')', "closing a binary list");
        t.block = std::move(block);
        return t;
    }
    // Each ASCII item takes at least two characters: never reserve more than the text can hold.
    if (n >= 0) block->values.reserve(std::min(static_cast<std::size_t>(n) * nc, (text_.size() - i_) / 2 + 1));
    label count = 0;
    while (next_list_item()) {
        if (nc > 1) {
            expect_char('(', "opening a list item");
            for (std::size_t k = 0; k < nc; ++k) block->values.push_back(read_number_ascii());
            expect_char(')', "closing a list item (wrong number of components?)");
        } else {
            block->values.push_back(read_number_ascii());
        }
        ++count;
    }
    if (n >= 0 && count != n) {
        fail("list has " + std::to_string(count) + " items but its size says " + std::to_string(n),
             std::to_string(n) + " items");
    }
    t.block = std::move(block);
    return t;
}

void Lexer::read_labels(std::vector<label>& out) {
    peeked_.reset();
    const label n = read_count();
    skip_space_and_comments();
    out.clear();
    if (cur() == '{') {
        advance();
        const label v = read_label_ascii();
        expect_char('}', "closing a uniform list N{...}");
        if (static_cast<std::size_t>(n) > text_.size() * 64 + 1024) fail("uniform list N{...} too large");
        out.assign(static_cast<std::size_t>(n), v);
        return;
    }
    expect_char('(', "opening a list");
    if (format_.binary && n > 0) {
        const auto count = static_cast<std::size_t>(n);
        const auto bytes = static_cast<std::size_t>(format_.label_bytes);
        if (count > (text_.size() - i_) / bytes) fail("binary list of " + std::to_string(n) + " labels runs past the end of the file");
        out.resize(count);
        if (format_.label_bytes == static_cast<int>(sizeof(label))) {
            read_binary(out.data(), count * bytes);
        } else if (format_.label_bytes == 8) {
            std::vector<std::int64_t> raw(count);
            read_binary(raw.data(), count * 8);
            for (std::size_t k = 0; k < count; ++k) {
                if (raw[k] < std::numeric_limits<label>::min() || raw[k] > std::numeric_limits<label>::max()) fail("64-bit label does not fit a 32-bit build");
                out[k] = static_cast<label>(raw[k]);
            }
        } else {
            std::vector<std::int32_t> raw(count);
            read_binary(raw.data(), count * 4);
            out.assign(raw.begin(), raw.end());
        }
        expect_char(')', "closing a binary list");
        return;
    }
    out.reserve(std::min(static_cast<std::size_t>(n), (text_.size() - i_) / 2 + 1));
    while (next_list_item()) {
        out.push_back(read_label_ascii());
    }
    if (static_cast<label>(out.size()) != n) {
        fail("list has " + std::to_string(out.size()) + " items but its size says " + std::to_string(n), std::to_string(n) + " items");
    }
}

void Lexer::read_label_list_list(std::vector<label>& offsets, std::vector<label>& items) {
    peeked_.reset();
    const label n = read_count();
    expect_char('(', "opening a list of lists");
    offsets.clear();
    items.clear();
    const std::size_t room = (text_.size() - i_) / 2 + 1;
    offsets.reserve(std::min(static_cast<std::size_t>(n) + 1, room));
    items.reserve(std::min(static_cast<std::size_t>(n) * 4, room));
    offsets.push_back(0);
    for (label f = 0; f < n; ++f) {
        const label k = read_count();
        skip_space_and_comments();
        if (cur() == '{') {
            advance();
            const label v = read_label_ascii();
            expect_char('}', "closing a uniform list");
            if (static_cast<std::size_t>(k) > text_.size()) fail("uniform face list too large");
            for (label j = 0; j < k; ++j) items.push_back(static_cast<label>(v));
        } else {
            expect_char('(', "opening a face's point list");
            for (label j = 0; j < k; ++j) items.push_back(read_label_ascii());
            expect_char(')', "closing a face's point list (wrong point count?)");
        }
        offsets.push_back(static_cast<label>(items.size()));
    }
    expect_char(')', "closing a list of lists (wrong list size?)");
}

}  // namespace froude
