#include "froude/core/io/token_cursor.hpp"

#include <cmath>

namespace froude {

namespace {
const Token& end_token() {
    static const Token t = [] {
        Token e;
        e.kind = TokenKind::Punct;
        e.text = "<end of entry>";
        return e;
    }();
    return t;
}
}  // namespace

const Token& TokenCursor::peek() const { return at_end() ? end_token() : tokens_[i_]; }

const Token& TokenCursor::next() {
    if (at_end()) fail("more values");
    return tokens_[i_++];
}

void TokenCursor::fail(const std::string& what_expected) const {
    InputErrorInfo info;
    const Token* t = at_end() ? nullptr : &tokens_[i_];
    info.pos = entry_.pos();
    if (t && t->file) info.pos = {*t->file, t->line, t->column};
    info.message = "bad value for '" + entry_.key() + "'";
    info.key_path = entry_.key_path();
    std::string found;
    for (const auto& tok : tokens_) found += (found.empty() ? "" : " ") + tok.spelling();
    info.found = found;
    info.expected = what_expected + (t ? ", found '" + t->spelling() + "'" : ", found the end of the entry");
    throw InputError(std::move(info));
}

void TokenCursor::expect_punct(char c) {
    if (!peek().is_punct(c)) fail(std::string("'") + c + "'");
    ++i_;
}

bool TokenCursor::accept_punct(char c) {
    if (peek().is_punct(c)) {
        ++i_;
        return true;
    }
    return false;
}

void TokenCursor::expect_end() {
    if (!at_end()) fail("nothing more (too many values?)");
}

double TokenCursor::read_scalar() {
    const Token& t = peek();
    if (t.kind != TokenKind::Number) fail("a number");
    ++i_;
    return t.number;
}

label TokenCursor::read_label() {
    const Token& t = peek();
    if (t.kind != TokenKind::Number || !t.is_integer || !(std::abs(t.number) <= 2147483647.0)) fail("an integer");
    ++i_;
    return static_cast<label>(t.number);
}

bool TokenCursor::read_bool() {
    const Token& t = peek();
    if (t.kind == TokenKind::Word) {
        static const std::vector<std::string> yes{"true", "on", "yes", "y", "t"};
        static const std::vector<std::string> no{"false", "off", "no", "n", "f", "none"};
        for (const auto& w : yes)
            if (t.text == w) return ++i_, true;
        for (const auto& w : no)
            if (t.text == w) return ++i_, false;
    } else if (t.kind == TokenKind::Number && t.is_integer && (t.number == 0 || t.number == 1)) {
        ++i_;
        return t.number != 0;
    }
    fail("a switch (true/false, on/off, yes/no)");
}

std::string TokenCursor::read_word() {
    const Token& t = peek();
    if (t.kind != TokenKind::Word && t.kind != TokenKind::String) fail("a word");
    ++i_;
    return t.text;
}

template <class T>
T TokenCursor::read_value() {
    if constexpr (std::is_same_v<T, scalar>) {
        return read_scalar();
    } else if constexpr (std::is_same_v<T, label>) {
        return read_label();
    } else if constexpr (std::is_same_v<T, std::string>) {
        return read_word();
    } else {
        T v{};
        constexpr int n = T::n_components;
        const std::string what = "a " + std::string(foam_type_name<T>()) + " of " +
                                 std::to_string(n) + " numbers in parentheses";
        if (!peek().is_punct('(')) fail(what);
        ++i_;
        for (int k = 0; k < n; ++k) {
            if (peek().kind != TokenKind::Number) fail(what);
            v[k] = next().number;
        }
        if (!peek().is_punct(')')) fail(what);
        ++i_;
        return v;
    }
}

template <class T>
std::vector<T> TokenCursor::read_list() {
    std::vector<T> out;
    if (peek().is_word() && peek().text.rfind("List<", 0) == 0) ++i_;
    const Token& first = peek();
    if constexpr (!std::is_same_v<T, std::string>) {
        if (first.kind == TokenKind::Block) {
            ++i_;
            const NumericBlock& b = *first.block;
            const int nc = n_components_v<T>;
            if (b.n_components != nc) fail("a list of " + std::string(foam_type_name<T>()));
            out.resize(b.n_items());
            for (std::size_t k = 0; k < out.size(); ++k) {
                if constexpr (std::is_integral_v<T>) {
                    if (!(std::abs(b.values[k]) <= 2147483647.0) || b.values[k] != std::floor(b.values[k])) fail("a list of integers");
                    out[k] = static_cast<T>(b.values[k]);
                } else if constexpr (std::is_arithmetic_v<T>) {
                    out[k] = static_cast<T>(b.values[k]);
                } else {
                    for (int c = 0; c < nc; ++c)
                        out[k][c] = b.values[k * static_cast<std::size_t>(nc) + static_cast<std::size_t>(c)];
                }
            }
            return out;
        }
    }
    label n = -1;
    if (first.kind == TokenKind::Number && first.is_integer) n = read_label();
    if (n >= 0 && accept_punct('{')) {
        const T v = read_value<T>();
        expect_punct('}');
        if (n > (label{1} << 28)) fail("a uniform list N{...} of at most 2^28 items");
        out.assign(static_cast<std::size_t>(n), v);
        return out;
    }
    expect_punct('(');
    while (!peek().is_punct(')')) {
        if (at_end()) fail("')' closing the list");
        out.push_back(read_value<T>());
    }
    ++i_;
    if (n >= 0 && static_cast<label>(out.size()) != n) {
        fail("a list of " + std::to_string(n) + " items as its size says (it has " +
             std::to_string(out.size()) + ")");
    }
    return out;
}

std::vector<std::string> TokenCursor::read_word_list() { return read_list<std::string>(); }

DimensionSet TokenCursor::read_dimensions() {
    DimensionSet d;
    const std::string what = "a dimension set [M L T Theta N I J] of 5 or 7 numbers";
    if (!peek().is_punct('[')) fail(what);
    ++i_;
    int n = 0;
    while (!peek().is_punct(']')) {
        if (peek().kind != TokenKind::Number || n >= 7) fail(what);
        d.exponents[static_cast<std::size_t>(n++)] = next().number;
    }
    ++i_;
    if (n != 5 && n != 7) fail(what);
    return d;
}

template scalar TokenCursor::read_value<scalar>();
template label TokenCursor::read_value<label>();
template std::string TokenCursor::read_value<std::string>();
template Vec3 TokenCursor::read_value<Vec3>();
template SymmTensor TokenCursor::read_value<SymmTensor>();
template Tensor TokenCursor::read_value<Tensor>();
template std::vector<scalar> TokenCursor::read_list<scalar>();
template std::vector<label> TokenCursor::read_list<label>();
template std::vector<std::string> TokenCursor::read_list<std::string>();
template std::vector<Vec3> TokenCursor::read_list<Vec3>();
template std::vector<SymmTensor> TokenCursor::read_list<SymmTensor>();
template std::vector<Tensor> TokenCursor::read_list<Tensor>();

// ---- Entry::get<T> ----

template <class T>
T Entry::get() const {
    mark_read();
    if (is_dict()) fail("expected a value but found a dictionary", "key value;");
    TokenCursor cur(tokens_, *this);
    T v;
    if constexpr (std::is_same_v<T, bool>) {
        v = cur.read_bool();
    } else if constexpr (std::is_same_v<T, DimensionSet>) {
        v = cur.read_dimensions();
    } else if constexpr (std::is_same_v<T, Tokens>) {
        return tokens_;
    } else if constexpr (requires { typename T::value_type; } && !std::is_same_v<T, std::string>) {
        v = cur.read_list<typename T::value_type>();
    } else {
        v = cur.read_value<T>();
    }
    cur.expect_end();
    return v;
}

template scalar Entry::get<scalar>() const;
template label Entry::get<label>() const;
template bool Entry::get<bool>() const;
template std::string Entry::get<std::string>() const;
template Vec3 Entry::get<Vec3>() const;
template SymmTensor Entry::get<SymmTensor>() const;
template Tensor Entry::get<Tensor>() const;
template DimensionSet Entry::get<DimensionSet>() const;
template Tokens Entry::get<Tokens>() const;
template std::vector<scalar> Entry::get<std::vector<scalar>>() const;
template std::vector<label> Entry::get<std::vector<label>>() const;
template std::vector<std::string> Entry::get<std::vector<std::string>>() const;
template std::vector<Vec3> Entry::get<std::vector<Vec3>>() const;

double read_dimensioned_scalar(const Entry& e) {
    TokenCursor c(e.tokens(), e);
    if (!c.at_end() && c.peek().is_word()) c.next();
    if (!c.at_end() && c.peek().is_punct('[')) c.read_dimensions();
    const double v = c.read_scalar();
    c.expect_end();
    return v;
}

}  // namespace froude
