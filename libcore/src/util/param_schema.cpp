#include "froude/core/util/param_schema.hpp"

#include "froude/core/io/token_cursor.hpp"

namespace froude {

std::string to_string(ParamKind k) {
    switch (k) {
        case ParamKind::word: return "word";
        case ParamKind::number: return "number";
        case ParamKind::integer: return "integer";
        case ParamKind::switch_value: return "switch";
        case ParamKind::vector3: return "vector";
        case ParamKind::vector_list: return "list of vectors";
        case ParamKind::word_list: return "list of words";
        case ParamKind::field: return "field";
        case ParamKind::function1: return "function of time";
        case ParamKind::dict: return "dictionary";
    }
    return "?";
}

ParamSchema::ParamSchema(std::string model, std::string summary) : model_(std::move(model)), summary_(std::move(summary)) {}

ParamSchema& ParamSchema::required(std::string key, ParamKind kind, std::string help, std::string units) {
    params_.push_back({std::move(key), kind, true, {}, std::move(units), std::move(help)});
    return *this;
}

ParamSchema& ParamSchema::optional(std::string key, ParamKind kind, std::string default_value, std::string help,
                                   std::string units) {
    params_.push_back({std::move(key), kind, false, std::move(default_value), std::move(units), std::move(help)});
    return *this;
}

namespace {

/// Checks the syntax of one value; a TokenCursor does not mark the entry read (the model does).
void check_kind(const Entry& e, ParamKind kind) {
    if (kind == ParamKind::dict) {
        if (!e.is_dict()) e.fail("'" + e.key() + "' must be a dictionary", "key { ... }");
        return;
    }
    if (e.is_dict()) {
        if (kind == ParamKind::function1) return;  // key { type ...; }
        e.fail("'" + e.key() + "' must be a " + to_string(kind) + ", not a dictionary");
    }
    TokenCursor cur(e.tokens(), e);
    switch (kind) {
        case ParamKind::word: cur.read_word(); break;
        case ParamKind::number: cur.read_scalar(); break;
        case ParamKind::integer: cur.read_label(); break;
        case ParamKind::switch_value: cur.read_bool(); break;
        case ParamKind::vector3: cur.read_value<Vec3>(); break;
        case ParamKind::vector_list:
            cur.expect_punct('(');
            while (!cur.accept_punct(')')) cur.read_value<Vec3>();
            break;
        case ParamKind::word_list:
            cur.expect_punct('(');
            while (!cur.accept_punct(')')) cur.read_word();
            break;
        case ParamKind::field: {
            const std::string w = cur.peek().is_word() ? cur.peek().text : std::string();
            if (w != "uniform" && w != "nonuniform") cur.fail("'uniform value' or 'nonuniform List<...> N(...)'");
            return;
        }
        case ParamKind::function1: return;  // its reader validates the many forms
        case ParamKind::dict: break;
    }
    cur.expect_end();
}

}  // namespace

void ParamSchema::validate(const Dict& dict) const {
    std::vector<InputError> errors;
    for (const ParamSpec& p : params_) {
        const Entry* e = nullptr;
        for (std::size_t i = 0; i < dict.size() && !e; ++i)
            if (dict.entry(i).key() == p.key) e = &dict.entry(i);  // look without marking read
        try {
            if (!e) {
                if (!p.required) continue;
                InputErrorInfo info;
                info.pos = dict.pos();
                info.message = model_ + " needs '" + p.key + "' (" + to_string(p.kind) + ": " + p.help + ")";
                info.key_path = dict.path();
                info.hint = "froude help describes " + model_ + "'s parameters";
                throw InputError(std::move(info));
            }
            check_kind(*e, p.kind);
        } catch (const InputError& err) {
            errors.push_back(err);
        }
    }
    if (errors.size() == 1) throw errors.front();
    if (!errors.empty()) throw InputErrors(std::move(errors));
}

std::string ParamSchema::help_text() const {
    std::string s = model_ + (summary_.empty() ? "" : ": " + summary_) + "\n";
    for (const ParamSpec& p : params_) {
        std::string left = "  " + p.key;
        if (left.size() < 18) left.resize(18, ' ');
        s += left + "(" + to_string(p.kind) + (p.required ? ", required" : ", default " + p.default_value) +
             (p.units.empty() ? "" : ", " + p.units) + ") " + p.help + "\n";
    }
    if (params_.empty()) s += "  (no parameters)\n";
    return s;
}

}  // namespace froude
