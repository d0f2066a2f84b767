#include "froude/core/io/parser.hpp"

#include <cstdlib>

#include "froude/core/io/etc_path.hpp"
#include "froude/core/io/file_io.hpp"

namespace froude {

namespace {

constexpr int max_include_depth = 32;
constexpr int max_nesting = 256;

SourcePos pos_of(const Token& t) { return {t.file ? *t.file : std::string(), t.line, t.column}; }

[[noreturn]] void fail_at(const Token& t, const std::string& message, const std::string& expected = {},
                          const std::string& key_path = {}, const std::string& hint = {}) {
    InputErrorInfo info;
    info.pos = pos_of(t);
    info.message = message;
    info.expected = expected;
    info.key_path = key_path;
    info.hint = hint;
    throw InputError(std::move(info));
}

std::string join_path(const Dict& d, const std::string& key) {
    const std::string p = d.path();
    return p.empty() ? key : p + " / " + key;
}

/// Every key visible from `d` (for did-you-mean on an unknown macro).
std::vector<std::string> visible_keys(const Dict& d) {
    std::vector<std::string> keys;
    for (const Dict* s = &d; s; s = s->parent()) {
        for (auto& k : s->keys()) keys.push_back(k);
    }
    return keys;
}

class Parser {
public:
    Parser(const ParseOptions& opts, int depth) : opts_(opts), depth_(depth) {}

    void parse_into(Lexer& lex, Dict& d, bool top, int nesting, bool from_etc);

private:
    void parse_value(Lexer& lex, Dict& d, const Token& key_tok, bool from_etc, int nesting);
    void directive(Lexer& lex, Dict& d, const Token& tok, bool from_etc);
    void include_file(Dict& d, const Token& at, const std::filesystem::path& file, bool from_etc);
    std::filesystem::path expand_path(const Token& at, const std::string& raw, const std::string& including_file) const;
    const Entry& lookup_macro(const Dict& d, const Token& var) const;

    /// Macro expansion copies tokens and dictionaries; a budget stops inputs whose copies grow
    /// exponentially (a dictionary that includes itself by $macro at every level).
    void charge(std::size_t n, const Token& at);
    static std::size_t size_of(const Dict& d);

    const ParseOptions& opts_;
    int depth_;
    std::size_t expanded_ = 0;
};

void Parser::charge(std::size_t n, const Token& at) {
    constexpr std::size_t budget = 200'000;
    expanded_ += n;
    if (expanded_ > budget) {
        fail_at(at, "macro expansion too large (over 200000 copied tokens and entries)", "macros that do not copy themselves recursively");
    }
}

std::size_t Parser::size_of(const Dict& d) {
    std::size_t n = d.size();
    for (std::size_t i = 0; i < d.size(); ++i) {
        const Entry& e = d.entry(i);
        n += e.is_dict() ? size_of(*e.raw_dict()) : e.tokens().size();
    }
    return n;
}

const Entry& Parser::lookup_macro(const Dict& d, const Token& var) const {
    if (const Entry* e = d.find_scoped(var.text)) return *e;
    const std::string guess = did_you_mean(var.text, visible_keys(d));
    fail_at(var, "unknown macro $" + var.text, "a key defined earlier in this dictionary or an enclosing one",
            d.path(), guess.empty() ? "" : "did you mean '$" + guess + "'?");
}

void Parser::parse_into(Lexer& lex, Dict& d, bool top, int nesting, bool from_etc) {
    if (nesting > max_nesting) fail_at(Token{}, "dictionaries nested too deeply (over 256 levels)");
    while (true) {
        std::optional<Token> tok = lex.next();
        if (!tok) {
            if (!top) {
                InputErrorInfo info;
                info.pos = d.pos();
                info.message = "unbalanced braces: dictionary '" + d.name() + "' is never closed";
                info.key_path = d.path();
                info.expected = "'}' before the end of the file";
                throw InputError(std::move(info));
            }
            return;
        }
        if (tok->is_punct('}')) {
            if (top) fail_at(*tok, "unbalanced braces: '}' without a matching '{'");
            return;
        }
        if (tok->is_punct(';')) continue;  // a stray ';' is harmless
        if (tok->kind == TokenKind::Directive) {
            directive(lex, d, *tok, from_etc);
            continue;
        }
        if (tok->kind == TokenKind::Variable) {
            // `$dict;` at key position: copy the dictionary's entries in here.
            const Entry& src = lookup_macro(d, *tok);
            if (!src.is_dict()) {
                fail_at(*tok, "$" + tok->text + " names a value, not a dictionary, so it cannot stand as an entry",
                        "key $" + tok->text + ";", d.path());
            }
            charge(size_of(src.dict()), *tok);
            d.merge(src.dict());
            if (auto p = lex.peek(); p && p->is_punct(';')) lex.next();
            continue;
        }
        if (tok->kind != TokenKind::Word && tok->kind != TokenKind::String && tok->kind != TokenKind::Number) {
            fail_at(*tok, "expected a keyword, found '" + tok->spelling() + "'", "keyword value; or keyword { ... }",
                    d.path());
        }
        if (top && depth_ > 0 && tok->text == "FoamFile") {
            // An included file's own header sets its format but is not part of the includer.
            Dict header("FoamFile");
            parse_value(lex, header, *tok, true, nesting);
            if (const Dict* h = header.sub_or_null("FoamFile")) lex.set_format(stream_format(*h));
            continue;
        }
        const bool header = top && tok->text == "FoamFile";
        parse_value(lex, d, *tok, from_etc || header, nesting);
        if (header) {
            // The header sets the format of what follows (binary lists) and is never "unused".
            if (const Dict* h = d.sub_or_null("FoamFile")) lex.set_format(stream_format(*h));
        }
    }
}

void Parser::parse_value(Lexer& lex, Dict& d, const Token& key_tok, bool from_etc, int nesting) {
    const bool pattern = key_tok.kind == TokenKind::String;
    const std::string key = key_tok.text;
    std::optional<Token> first = lex.next();
    if (!first) fail_at(key_tok, "missing value and ';' after keyword '" + key + "'", "keyword value;", join_path(d, key));
    if (first->is_punct('{')) {
        auto sub = std::make_unique<Dict>(key, pos_of(key_tok));
        // The sub-dictionary sees the enclosing scope while it is parsed (for $macros).
        Entry& e = d.add(std::make_unique<Entry>(key, pattern, pos_of(key_tok), std::move(sub)));
        e.set_exempt(from_etc);
        Dict& target = *e.raw_dict();
        parse_into(lex, target, false, nesting + 1, from_etc);
        if (from_etc) target.set_all_exempt();
        return;
    }
    Tokens value;
    std::vector<char> stack;
    std::optional<Token> tok = std::move(first);
    const Entry* dict_macro = nullptr;
    while (true) {
        if (!tok) {
            fail_at(key_tok, "missing ';' after the value of '" + key + "'", "';' to end the entry",
                    join_path(d, key));
        }
        if (stack.empty() && tok->is_punct(';')) break;
        if (stack.empty() && tok->is_punct('}')) {
            fail_at(*tok, "missing ';' after the value of '" + key + "' (found '}')", "';' before '}'",
                    join_path(d, key));
        }
        if (tok->kind == TokenKind::Punct) {
            const char c = tok->text[0];
            if (c == '(' || c == '[' || c == '{') stack.push_back(c);
            if (c == ')' || c == ']' || c == '}') {
                const char open = c == ')' ? '(' : c == ']' ? '[' : '{';
                if (stack.empty() || stack.back() != open) {
                    fail_at(*tok, std::string("unbalanced '") + c + "' in the value of '" + key + "'",
                            "matching brackets", join_path(d, key));
                }
                stack.pop_back();
            }
            value.push_back(std::move(*tok));
        } else if (tok->kind == TokenKind::Variable) {
            const Entry& src = lookup_macro(d, *tok);
            if (src.is_dict()) {
                dict_macro = &src;
            } else {
                charge(src.tokens().size(), *tok);
                for (const Token& t : src.tokens()) value.push_back(t);
            }
        } else if (tok->kind == TokenKind::Directive) {
            fail_at(*tok, "directive #" + tok->text + " is not accepted inside a value (input files are data)",
                    "plain values", join_path(d, key));
        } else {
            value.push_back(std::move(*tok));
        }
        tok = lex.next();
    }
    if (dict_macro) {
        if (!value.empty()) {
            fail_at(key_tok, "a $macro naming a dictionary must be the whole value of '" + key + "'",
                    "key $dict;", join_path(d, key));
        }
        charge(size_of(dict_macro->dict()), key_tok);
        auto copy = std::make_unique<Dict>(dict_macro->dict().clone());
        Entry& e = d.add(std::make_unique<Entry>(key, pattern, pos_of(key_tok), std::move(copy)));
        e.set_exempt(from_etc);
        return;
    }
    Entry& e = d.add(std::make_unique<Entry>(key, pattern, pos_of(key_tok), std::move(value)));
    e.set_exempt(from_etc);
}

std::filesystem::path Parser::expand_path(const Token& at, const std::string& raw,
                                          const std::string& including_file) const {
    std::string s;
    for (std::size_t i = 0; i < raw.size();) {
        if (raw[i] == '$') {
            std::size_t j = i + 1;
            const bool braced = j < raw.size() && raw[j] == '{';
            if (braced) ++j;
            std::size_t k = j;
            while (k < raw.size() && (std::isalnum(static_cast<unsigned char>(raw[k])) || raw[k] == '_')) ++k;
            const std::string name = raw.substr(j, k - j);
            if (braced && k < raw.size() && raw[k] == '}') ++k;
            if (name == "FOAM_CASE") {
                s += opts_.case_dir.string();
            } else if (const char* v = std::getenv(name.c_str())) {
                s += v;
            } else {
                fail_at(at, "unknown variable $" + name + " in include path \"" + raw + "\"",
                        "$FOAM_CASE, <case>, <system>, <constant> or a set environment variable");
            }
            i = k;
        } else {
            s += raw[i++];
        }
    }
    auto replace_tag = [&](const std::string& tag, const std::filesystem::path& with) {
        if (s.rfind(tag, 0) == 0) s = (with / s.substr(tag.size() + (s.size() > tag.size() && s[tag.size()] == '/'))).string();
    };
    replace_tag("<case>", opts_.case_dir);
    replace_tag("<system>", opts_.case_dir / "system");
    replace_tag("<constant>", opts_.case_dir / "constant");
    std::filesystem::path p(s);
    if (p.is_relative()) p = std::filesystem::path(including_file).parent_path() / p;
    return p;
}

void Parser::include_file(Dict& d, const Token& at, const std::filesystem::path& file, bool from_etc) {
    if (depth_ >= max_include_depth) fail_at(at, "#include nested too deeply (recursive include?)");
    const std::string text = read_file(file);
    Lexer lex(text, file.string());
    Parser inner(opts_, depth_ + 1);
    inner.parse_into(lex, d, true, 0, from_etc);
}

void Parser::directive(Lexer& lex, Dict& d, const Token& tok, bool from_etc) {
    const std::string& name = tok.text;
    const std::string including = tok.file ? *tok.file : std::string();
    auto read_arg = [&](const char* what) {
        std::optional<Token> arg = lex.next();
        if (!arg || (arg->kind != TokenKind::String && arg->kind != TokenKind::Word)) {
            fail_at(tok, "#" + name + " needs " + what, std::string("#") + name + " \"file\"", d.path());
        }
        return *arg;
    };
    if (name == "include" || name == "sinclude" || name == "includeIfPresent") {
        const Token arg = read_arg("a file name");
        const auto path = expand_path(arg, arg.text, including);
        if (!find_file_or_gz(path)) {
            if (name != "include") return;
            fail_at(arg, "#include: cannot find file \"" + arg.text + "\"", "an existing file (looked for " + path.string() + ")",
                    d.path(), "use #sinclude for a file that may be absent");
        }
        include_file(d, arg, path, from_etc);
        return;
    }
    if (name == "includeEtc" || name == "sincludeEtc") {
        const Token arg = read_arg("an etc file name");
        const auto dirs = opts_.etc_dirs.empty() ? etc_dirs() : opts_.etc_dirs;
        for (const auto& dir : dirs) {
            if (find_file_or_gz(dir / arg.text)) {
                include_file(d, arg, dir / arg.text, true);
                return;
            }
        }
        if (name == "sincludeEtc") return;
        std::string looked;
        for (const auto& dir : dirs) looked += (looked.empty() ? "" : ", ") + dir.string();
        fail_at(arg, "#includeEtc: Froude does not ship \"" + arg.text + "\"", "a file in " + looked, d.path());
    }
    if (name == "includeFunc" || name == "includeFunction") {
        Token arg = tok;
        arg.text = lex.read_rest_of_line();
        if (arg.text.empty()) fail_at(tok, "#" + name + " needs a function name", "#includeFunc name", d.path());
        std::string fname = arg.text;
        std::string args;
        if (const auto p = fname.find('('); p != std::string::npos) {
            args = fname.substr(p);
            fname = fname.substr(0, p);
        }
        Dict f(fname, pos_of(tok));
        Token type = arg;
        type.kind = TokenKind::Word;
        type.text = fname;
        f.set("type", {type}, pos_of(tok));
        Token from;
        from.kind = TokenKind::Word;
        from.text = "true";
        f.set("includeFunc", {from}, pos_of(tok));
        if (!args.empty()) {
            Token a = arg;
            a.kind = TokenKind::String;
            a.text = args;
            f.set("args", {a}, pos_of(tok));
        }
        f.mark_all_read();
        Entry& e = d.add(std::make_unique<Entry>(fname, false, pos_of(tok), std::make_unique<Dict>(std::move(f))));
        e.set_exempt(true);
        return;
    }
    if (name == "remove") {
        std::optional<Token> arg = lex.next();
        if (!arg) fail_at(tok, "#remove needs a key or a list of keys", "#remove key or #remove (k1 k2)", d.path());
        if (arg->is_punct('(')) {
            for (auto t = lex.next(); t && !t->is_punct(')'); t = lex.next()) d.remove(t->text);
        } else {
            d.remove(arg->text);
        }
        return;
    }
    if (name == "inputMode") {
        read_arg("a mode");  // deprecated in OpenFOAM; merge is the default and the only mode here
        return;
    }
    static const std::vector<std::string> known{"include", "sinclude", "includeIfPresent", "includeEtc",
                                                "sincludeEtc", "includeFunc", "remove", "inputMode"};
    if (name == "codeStream" || name == "calc" || name == "eval" || name == "includeEntry") {
        fail_at(tok, "#" + name + " is not accepted: input files are data, not code", "plain values or a registered function",
                d.path());
    }
    InputErrorInfo info;
    info.pos = pos_of(tok);
    info.message = "unknown directive #" + name;
    info.key_path = d.path();
    for (const auto& k : known) info.choices.push_back("#" + k);
    const std::string guess = did_you_mean(name, known);
    if (!guess.empty()) info.hint = "did you mean '#" + guess + "'?";
    throw InputError(std::move(info));
}

}  // namespace

StreamFormat stream_format(const Dict& header) {
    StreamFormat f;
    if (const Entry* e = header.find("format")) {
        const std::string v = e->get<std::string>();
        if (v == "binary") {
            f.binary = true;
        } else if (v != "ascii") {
            e->fail("unknown format '" + v + "'", {}, {"ascii", "binary"});
        }
    }
    if (const Entry* e = header.find("arch")) {
        const std::string arch = e->get<std::string>();
        if (arch.find("label=64") != std::string::npos) f.label_bytes = 8;
        if (arch.find("scalar=32") != std::string::npos) f.scalar_bytes = 4;
        if (arch.find("MSB") != std::string::npos && f.binary) {
            e->fail("big-endian (MSB) binary files are not supported", "LSB");
        }
    }
    return f;
}

Dict parse_dictionary(std::string_view text, const std::string& file, const ParseOptions& opts) {
    Lexer lex(text, file);
    Dict d("", SourcePos{file, 1, 1});
    Parser(opts, 0).parse_into(lex, d, true, 0, false);
    return d;
}

Dict read_dictionary(const std::filesystem::path& file, const ParseOptions& opts) {
    const auto found = find_file_or_gz(file);
    const std::string text = read_file(file);
    return parse_dictionary(text, found ? found->string() : file.string(), opts);
}

void parse_dictionary_body(Lexer& lex, Dict& d, const ParseOptions& opts) {
    Parser(opts, 0).parse_into(lex, d, false, 1, false);
}

std::vector<NamedDict> read_named_dicts(const Entry& e, const std::string& what) {
    const Tokens& toks = e.tokens();
    if (toks.empty() || !toks[0].is_punct('(')) e.fail("expected a list of dictionaries '( name { ... } ... )'", what);
    std::vector<NamedDict> out;
    std::size_t i = 1;
    while (i < toks.size() && !toks[i].is_punct(')')) {
        const Token& name = toks[i++];
        if (name.kind != TokenKind::Word || i >= toks.size() || !toks[i].is_punct('{')) {
            fail_at(name, "expected 'name { ... }' in the list '" + e.key() + "', found '" + name.spelling() + "'", what, e.key_path());
        }
        ++i;
        Dict d(name.text, pos_of(name));
        parse_dictionary_tokens(toks, i, d);
        out.push_back({name.text, std::move(d)});
    }
    if (i >= toks.size()) e.fail("the list is never closed", "a closing ')'");
    if (i + 1 != toks.size()) fail_at(toks[i + 1], "unexpected '" + toks[i + 1].spelling() + "' after the list '" + e.key() + "'", "nothing", e.key_path());
    return out;
}

std::vector<Dict> read_dict_list(const Entry& e, const std::string& what) {
    const Tokens& toks = e.tokens();
    if (toks.empty() || !toks[0].is_punct('(')) e.fail("expected a list of dictionaries '( { ... } { ... } )'", what);
    std::vector<Dict> out;
    std::size_t i = 1;
    while (i < toks.size() && !toks[i].is_punct(')')) {
        const Token& open = toks[i++];
        if (!open.is_punct('{')) {
            fail_at(open, "expected '{ ... }' in the list '" + e.key() + "', found '" + open.spelling() + "'", what, e.key_path());
        }
        Dict d(e.key() + "[" + std::to_string(out.size()) + "]", pos_of(open));
        parse_dictionary_tokens(toks, i, d);
        out.push_back(std::move(d));
    }
    if (i >= toks.size()) e.fail("the list is never closed", "a closing ')'");
    if (i + 1 != toks.size()) fail_at(toks[i + 1], "unexpected '" + toks[i + 1].spelling() + "' after the list '" + e.key() + "'", "nothing", e.key_path());
    return out;
}

void parse_dictionary_tokens(const Tokens& tokens, std::size_t& i, Dict& d) {
    auto fail_tok = [&](const Token& t, const std::string& m) { fail_at(t, m, "key value; or key { ... }", d.path()); };
    while (i < tokens.size()) {
        const Token& key = tokens[i++];
        if (key.is_punct('}')) return;
        if (key.is_punct(';')) continue;
        if (key.kind != TokenKind::Word && key.kind != TokenKind::String) fail_tok(key, "expected a keyword, found '" + key.spelling() + "'");
        if (i < tokens.size() && tokens[i].is_punct('{')) {
            ++i;
            auto sub = std::make_unique<Dict>(key.text, pos_of(key));
            Entry& e = d.add(std::make_unique<Entry>(key.text, key.kind == TokenKind::String, pos_of(key), std::move(sub)));
            parse_dictionary_tokens(tokens, i, *e.raw_dict());
            continue;
        }
        Tokens value;
        int depth = 0;
        while (i < tokens.size()) {
            const Token& t = tokens[i];
            if (depth == 0 && (t.is_punct(';') || t.is_punct('}'))) break;
            if (t.is_punct('(') || t.is_punct('[') || t.is_punct('{')) ++depth;
            if (t.is_punct(')') || t.is_punct(']') || t.is_punct('}')) --depth;
            value.push_back(t);
            ++i;
        }
        if (i >= tokens.size() || !tokens[i].is_punct(';')) fail_tok(key, "missing ';' after the value of '" + key.text + "'");
        ++i;
        d.add(std::make_unique<Entry>(key.text, key.kind == TokenKind::String, pos_of(key), std::move(value)));
    }
    fail_at(tokens.empty() ? Token{} : tokens.back(), "unbalanced braces: dictionary '" + d.name() + "' is never closed");
}

Dict read_foam_header(Lexer& lex) {
    Dict d;
    auto t = lex.peek();
    if (!t || !t->is_word() || t->text != "FoamFile") return d;
    lex.next();
    auto brace = lex.next();
    if (!brace || !brace->is_punct('{')) lex.fail("expected '{' after FoamFile", "FoamFile { ... }");
    Dict header("FoamFile", SourcePos{});
    ParseOptions opts;
    Parser(opts, 0).parse_into(lex, header, false, 1, false);
    lex.set_format(stream_format(header));
    return header;
}

}  // namespace froude
