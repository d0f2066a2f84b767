#include "froude/core/io/dictionary.hpp"

#include <regex.h>

#include <algorithm>
#include <memory>

namespace froude {

// ---------------------------------------------------------------- CompiledPattern

/// The whole name must match, as OpenFOAM's regExp::match: the expression is anchored. glibc's
/// POSIX matcher does not backtrack exponentially on nested repetitions (std::regex does: the
/// dictionary fuzzer found keys like "d.****...*" that took minutes).
struct CompiledPattern {
    CompiledPattern(const std::string& key, std::string& error) {
        if (has_quantifier_run(key)) {
            // POSIX leaves "a**" undefined; glibc nests the repetitions, and long runs of them
            // take minutes to compile (found by the dictionary fuzzer).
            error = "two repetition operators in a row (*, +, ?)";
            return;
        }
        const std::string anchored = "^(" + key + ")$";
        const int status = regcomp(&re, anchored.c_str(), REG_EXTENDED | REG_NOSUB);
        if (status != 0) {
            char buf[256];
            regerror(status, &re, buf, sizeof buf);
            error = buf;
            return;
        }
        compiled = true;
    }
    ~CompiledPattern() {
        if (compiled) regfree(&re);
    }
    CompiledPattern(const CompiledPattern&) = delete;
    CompiledPattern& operator=(const CompiledPattern&) = delete;
    bool matches(std::string_view name) const { return regexec(&re, std::string(name).c_str(), 0, nullptr, 0) == 0; }

    /// True if an unescaped *, + or ? (outside a bracket expression) follows another one.
    static bool has_quantifier_run(const std::string& key) {
        bool after_quantifier = false, in_bracket = false;
        for (std::size_t i = 0; i < key.size(); ++i) {
            const char c = key[i];
            if (in_bracket) {
                in_bracket = c != ']';
                continue;
            }
            const bool quantifier = c == '*' || c == '+' || c == '?';
            if (quantifier && after_quantifier) return true;
            after_quantifier = quantifier;
            if (c == '\\') ++i;
            if (c == '[') in_bracket = true;
        }
        return false;
    }

    regex_t re{};
    bool compiled = false;
};

// ---------------------------------------------------------------- Entry

Entry::Entry(std::string key, bool is_pattern, SourcePos pos, Tokens tokens)
    : key_(std::move(key)), is_pattern_(is_pattern), pos_(std::move(pos)), tokens_(std::move(tokens)) {
    if (is_pattern_) {
        std::string error;
        auto pattern = std::make_shared<CompiledPattern>(key_, error);
        if (!error.empty()) {
            InputErrorInfo info;
            info.pos = pos_;
            info.message = "invalid regular expression key \"" + key_ + "\": " + error;
            info.expected = "a valid regular expression (POSIX extended syntax, as OpenFOAM's)";
            throw InputError(std::move(info));
        }
        regex_ = std::move(pattern);
    }
}

Entry::Entry(std::string key, bool is_pattern, SourcePos pos, std::unique_ptr<Dict> dict)
    : Entry(std::move(key), is_pattern, std::move(pos), Tokens{}) {
    dict_ = std::move(dict);
}

bool Entry::matches(std::string_view name) const {
    if (!is_pattern_) return key_ == name;
    return regex_->matches(name);
}

const Dict& Entry::dict() const {
    if (!dict_) fail("expected a dictionary { ... } but found a value", "key { ... }");
    mark_read();
    return *dict_;
}

Dict& Entry::dict() {
    if (!dict_) fail("expected a dictionary { ... } but found a value", "key { ... }");
    mark_read();
    return *dict_;
}

SourcePos Entry::value_pos() const {
    if (tokens_.empty() || !tokens_.front().file) return pos_;
    return {*tokens_.front().file, tokens_.front().line, tokens_.front().column};
}

std::string Entry::key_path() const {
    std::string p = parent_ ? parent_->path() : std::string();
    return p.empty() ? key_ : p + " / " + key_;
}

void Entry::fail(const std::string& message, const std::string& expected,
                 std::vector<std::string> choices) const {
    InputErrorInfo info;
    info.pos = pos_;
    info.message = message;
    info.key_path = key_path();
    std::string found;
    for (const auto& t : tokens_) found += (found.empty() ? "" : " ") + t.spelling();
    info.found = found;
    info.expected = expected;
    info.choices = std::move(choices);
    throw InputError(std::move(info));
}

std::unique_ptr<Entry> Entry::clone() const {
    std::unique_ptr<Entry> e;
    if (dict_) {
        e = std::make_unique<Entry>(key_, is_pattern_, pos_, std::make_unique<Dict>(dict_->clone()));
    } else {
        e = std::make_unique<Entry>(key_, is_pattern_, pos_, tokens_);
    }
    e->read_ = read_;
    e->exempt_ = exempt_;
    return e;
}

// ---------------------------------------------------------------- Dict

Dict::Dict(std::string name, SourcePos pos) : name_(std::move(name)), pos_(std::move(pos)) {}

Dict::Dict(Dict&& o) noexcept
    : name_(std::move(o.name_)),
      pos_(std::move(o.pos_)),
      parent_(o.parent_),
      entries_(std::move(o.entries_)),
      index_(std::move(o.index_)),
      n_patterns_(o.n_patterns_) {
    for (auto& e : entries_) adopt(*e);
}

Dict& Dict::operator=(Dict&& o) noexcept {
    name_ = std::move(o.name_);
    pos_ = std::move(o.pos_);
    parent_ = o.parent_;
    entries_ = std::move(o.entries_);
    index_ = std::move(o.index_);
    n_patterns_ = o.n_patterns_;
    for (auto& e : entries_) adopt(*e);
    return *this;
}

void Dict::rebuild_index() {
    index_.clear();
    n_patterns_ = 0;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        if (entries_[i]->is_pattern_) {
            ++n_patterns_;
        } else {
            index_[entries_[i]->key_] = i;
        }
    }
}

Dict::~Dict() = default;

void Dict::adopt(Entry& e) {
    e.parent_ = this;
    if (e.dict_) e.dict_->parent_ = this;
}

Dict Dict::clone() const {
    Dict d(name_, pos_);
    for (const auto& e : entries_) {
        d.entries_.push_back(e->clone());
        d.adopt(*d.entries_.back());
    }
    d.rebuild_index();
    return d;
}

const Dict& Dict::top() const {
    const Dict* d = this;
    while (d->parent_) d = d->parent_;
    return *d;
}

std::string Dict::path() const {
    if (!parent_) return {};
    const std::string p = parent_->path();
    return p.empty() ? name_ : p + " / " + name_;
}

const Entry* Dict::find_local(std::string_view key, bool mark) const {
    const Entry* hit = nullptr;
    if (auto it = index_.find(std::string(key)); it != index_.end()) hit = entries_[it->second].get();
    if (!hit && n_patterns_ > 0) {
        for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
            if ((*it)->is_pattern_ && (*it)->matches(key)) {
                hit = it->get();
                break;
            }
        }
    }
    if (hit && mark) hit->mark_read();
    return hit;
}

const Entry* Dict::find(std::string_view key) const { return find_local(key, true); }

const Entry* Dict::find_recursive(std::string_view key) const {
    for (const Dict* d = this; d; d = d->parent_) {
        if (const Entry* e = d->find_local(key, true)) return e;
    }
    return nullptr;
}

const Entry* Dict::find_scoped(std::string_view name) const {
    if (name.empty()) return nullptr;
    if (name[0] == ':') return top().find_scoped(name.substr(1));
    if (name[0] == '.') {
        // `.a` is this dictionary's a; each further dot climbs one level.
        std::size_t dots = 0;
        while (dots < name.size() && name[dots] == '.') ++dots;
        const Dict* d = this;
        for (std::size_t k = 1; k < dots && d; ++k) d = d->parent_;
        if (!d) return nullptr;
        const std::string_view rest = name.substr(dots);
        const Entry* e = d->find_local(rest, true);
        if (e) return e;
        const auto sep = rest.find_first_of("./");
        if (sep == std::string_view::npos) return nullptr;
        const Entry* head = d->find_local(rest.substr(0, sep), true);
        if (!head || !head->is_dict()) return nullptr;
        return head->dict_->find_scoped("." + std::string(rest.substr(sep + 1)));
    }
    if (const Entry* e = find_recursive(name)) return e;
    const auto sep = name.find_first_of("./");
    if (sep == std::string_view::npos) return nullptr;
    const Entry* head = find_recursive(name.substr(0, sep));
    if (!head || !head->is_dict()) return nullptr;
    return head->dict_->find_scoped("." + std::string(name.substr(sep + 1)));
}

bool Dict::contains(std::string_view key) const { return find_local(key, false) != nullptr; }

const Entry& Dict::at(std::string_view key) const {
    if (const Entry* e = find(key)) return *e;
    InputErrorInfo info;
    info.pos = pos_;
    info.message = "missing required key '" + std::string(key) + "'";
    info.key_path = path();
    info.expected = "an entry '" + std::string(key) + "' in " + (path().empty() ? "this file" : path());
    const std::string guess = did_you_mean(key, keys());
    if (!guess.empty()) info.hint = "did you mean '" + guess + "'? (found '" + guess + "' here)";
    throw InputError(std::move(info));
}

const Dict& Dict::sub(std::string_view key) const { return at(key).dict(); }

const Dict* Dict::sub_or_null(std::string_view key) const {
    const Entry* e = find(key);
    return e && e->is_dict() ? e->dict_.get() : nullptr;
}

std::string Dict::get_choice(std::string_view key, const std::vector<std::string>& choices) const {
    const Entry& e = at(key);
    const std::string w = e.get<std::string>();
    if (std::find(choices.begin(), choices.end(), w) != choices.end()) return w;
    const std::string guess = did_you_mean(w, choices);
    InputErrorInfo info;
    info.pos = e.value_pos();
    info.message = "unknown " + std::string(key) + " '" + w + "'";
    info.key_path = e.key_path();
    info.found = w;
    info.choices = choices;
    if (!guess.empty()) info.hint = "did you mean '" + guess + "'?";
    throw InputError(std::move(info));
}

std::string Dict::get_choice_or(std::string_view key, const std::vector<std::string>& choices,
                                const std::string& fallback) const {
    return contains(key) ? get_choice(key, choices) : fallback;
}

Entry& Dict::add(std::unique_ptr<Entry> entry) {
    std::unique_ptr<Entry>* same = nullptr;
    if (!entry->is_pattern_) {
        if (auto it = index_.find(entry->key_); it != index_.end()) same = &entries_[it->second];
    } else {
        for (auto& e : entries_)
            if (e->is_pattern_ && e->key_ == entry->key_) same = &e;
    }
    if (same) {
        auto& e = *same;
        if (e->dict_ && entry->dict_) {
            e->dict_->absorb(std::move(*entry->dict_));
            return *e;
        }
        e = std::move(entry);
        adopt(*e);
        return *e;
    }
    entries_.push_back(std::move(entry));
    Entry& added = *entries_.back();
    adopt(added);
    if (added.is_pattern_) {
        ++n_patterns_;
    } else {
        index_[added.key_] = entries_.size() - 1;
    }
    return added;
}

Entry& Dict::set(std::string key, Tokens tokens, SourcePos pos) {
    return add(std::make_unique<Entry>(std::move(key), false, std::move(pos), std::move(tokens)));
}

Dict& Dict::set_dict(std::string key, Dict dict) {
    dict.name_ = key;
    auto e = std::make_unique<Entry>(key, false, dict.pos_, std::make_unique<Dict>(std::move(dict)));
    remove(key);
    return add(std::move(e)).dict();
}

bool Dict::remove(std::string_view key) {
    const auto n = entries_.size();
    std::erase_if(entries_, [&](const auto& e) { return e->key_ == key; });
    rebuild_index();
    return entries_.size() != n;
}

void Dict::merge(const Dict& other) { absorb(other.clone()); }

void Dict::absorb(Dict&& other) {
    for (auto& e : other.entries_) {
        if (e->dict_) e->dict_->name_ = e->key_;
        add(std::move(e));
    }
    other.entries_.clear();
    other.index_.clear();
    other.n_patterns_ = 0;
}

std::vector<std::string> Dict::keys() const {
    std::vector<std::string> k;
    k.reserve(entries_.size());
    for (const auto& e : entries_) k.push_back(e->key_);
    return k;
}

void Dict::collect_unread(std::vector<const Entry*>& out) const {
    for (const auto& e : entries_) {
        if (e->exempt_) continue;
        if (!e->read_) {
            out.push_back(e.get());
        } else if (e->dict_) {
            e->dict_->collect_unread(out);
        }
    }
}

void Dict::mark_all_read() const {
    for (const auto& e : entries_) {
        e->read_ = true;
        if (e->dict_) e->dict_->mark_all_read();
    }
}

void Dict::set_all_exempt() {
    for (auto& e : entries_) {
        e->exempt_ = true;
        if (e->dict_) e->dict_->set_all_exempt();
    }
}

void Dict::fail(const std::string& message, const std::string& expected) const {
    InputErrorInfo info;
    info.pos = pos_;
    info.message = message;
    info.key_path = path();
    info.expected = expected;
    throw InputError(std::move(info));
}

}  // namespace froude
