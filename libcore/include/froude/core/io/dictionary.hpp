#pragma once
// An OpenFOAM dictionary: ordered entries, each a key (a literal word or, when quoted, a regular
// expression) with either a token stream or a sub-dictionary. Look-up follows OpenFOAM's
// precedence: an exact key first, then the last pattern that matches. Every look-up marks the
// entry as read, so keys that were never read can be reported with file:line.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "froude/core/io/token.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

class Dict;

/// A key's POSIX extended regular expression (OpenFOAM's regExp), compiled once (private).
struct CompiledPattern;

class Entry {
public:
    Entry(std::string key, bool is_pattern, SourcePos pos, Tokens tokens);
    Entry(std::string key, bool is_pattern, SourcePos pos, std::unique_ptr<Dict> dict);

    const std::string& key() const { return key_; }
    bool is_pattern() const { return is_pattern_; }
    bool matches(std::string_view name) const;
    bool is_dict() const { return dict_ != nullptr; }
    const Dict& dict() const;  ///< InputError if the entry is not a dictionary
    Dict& dict();
    /// The sub-dictionary without marking the entry read (nullptr for a value); for builders.
    Dict* raw_dict() { return dict_.get(); }
    const Dict* raw_dict() const { return dict_.get(); }
    const Tokens& tokens() const { return tokens_; }
    Tokens& tokens() { return tokens_; }
    const SourcePos& pos() const { return pos_; }
    /// Where the value starts (the key's position for a dictionary or an empty value).
    SourcePos value_pos() const;
    const Dict* parent() const { return parent_; }
    std::string key_path() const;  ///< "boundaryField / inlet / value"

    void mark_read() const { read_ = true; }
    bool was_read() const { return read_; }
    /// Entries from shipped etc files and headers are never reported as unused.
    void set_exempt(bool e) { exempt_ = e; }
    bool is_exempt() const { return exempt_; }

    /// The entry's value as T; InputError naming the entry when it does not parse.
    template <class T> T get() const;

    /// An InputError at this entry's position.
    [[noreturn]] void fail(const std::string& message, const std::string& expected = {},
                           std::vector<std::string> choices = {}) const;

    std::unique_ptr<Entry> clone() const;

private:
    friend class Dict;
    std::string key_;
    bool is_pattern_ = false;
    std::shared_ptr<const CompiledPattern> regex_;  ///< for a pattern key
    SourcePos pos_;
    Tokens tokens_;
    std::unique_ptr<Dict> dict_;
    const Dict* parent_ = nullptr;
    mutable bool read_ = false;
    bool exempt_ = false;
};

class Dict {
public:
    Dict() = default;
    explicit Dict(std::string name, SourcePos pos = {});
    Dict(Dict&& other) noexcept;
    Dict& operator=(Dict&& other) noexcept;
    Dict(const Dict&) = delete;
    Dict& operator=(const Dict&) = delete;
    ~Dict();

    /// Deep copy (read marks included); the copy has no parent.
    Dict clone() const;

    const std::string& name() const { return name_; }
    const SourcePos& pos() const { return pos_; }
    /// Where the value starts (the key's position for a dictionary or an empty value).
    SourcePos value_pos() const;
    const Dict* parent() const { return parent_; }
    const Dict& top() const;
    std::string path() const;  ///< key path from the top: "a / b"

    // ---- look-up (marks entries read) ----
    /// Exact key, then the last matching pattern; nullptr if none.
    const Entry* find(std::string_view key) const;
    /// As find(), then in the enclosing dictionaries.
    const Entry* find_recursive(std::string_view key) const;
    /// OpenFOAM macro look-up: `a`, `a.b`, `:a.b` (from the top), `..a` (parent's a), `a/b`.
    const Entry* find_scoped(std::string_view name) const;
    bool contains(std::string_view key) const;
    const Entry& at(std::string_view key) const;  ///< InputError "missing key" if absent
    const Dict& sub(std::string_view key) const;  ///< InputError if absent or not a dictionary
    const Dict* sub_or_null(std::string_view key) const;

    template <class T> T get(std::string_view key) const { return at(key).template get<T>(); }
    template <class T> T get_or(std::string_view key, const T& fallback) const {
        const Entry* e = find(key);
        return e ? e->template get<T>() : fallback;
    }
    /// A word that must be one of `choices`; else an InputError with did-you-mean.
    std::string get_choice(std::string_view key, const std::vector<std::string>& choices) const;
    std::string get_choice_or(std::string_view key, const std::vector<std::string>& choices,
                              const std::string& fallback) const;

    // ---- modification ----
    /// Adds an entry as OpenFOAM's default merge mode does: a primitive replaces an entry of the
    /// same key in place; a dictionary merges into an existing dictionary of that key.
    Entry& add(std::unique_ptr<Entry> entry);
    Entry& set(std::string key, Tokens tokens, SourcePos pos = {});
    Dict& set_dict(std::string key, Dict dict);
    /// Removes the entries whose key is spelled `key` (a pattern only by its own text).
    bool remove(std::string_view key);
    /// Copy every entry of `other` into this dictionary (the `$dict;` macro at key position).
    void merge(const Dict& other);
    /// As merge(), taking the entries of `other` instead of copying them.
    void absorb(Dict&& other);

    // ---- iteration ----
    std::size_t size() const { return entries_.size(); }
    const Entry& entry(std::size_t i) const { return *entries_[i]; }
    std::vector<std::string> keys() const;  ///< in order, patterns included; does not mark read

    /// Entries (recursively) never read, in file order.
    void collect_unread(std::vector<const Entry*>& out) const;
    /// Mark this dictionary and everything below as read or exempt.
    void mark_all_read() const;
    void set_all_exempt();

    [[noreturn]] void fail(const std::string& message, const std::string& expected = {}) const;

private:
    friend class Entry;
    void adopt(Entry& e);
    const Entry* find_local(std::string_view key, bool mark) const;
    std::string name_;
    SourcePos pos_;
    const Dict* parent_ = nullptr;
    void rebuild_index();
    std::vector<std::unique_ptr<Entry>> entries_;
    std::unordered_map<std::string, std::size_t> index_;  ///< literal key -> position in entries_
    std::size_t n_patterns_ = 0;
};

/// Dimension set [mass length time temperature moles current luminous intensity].
struct DimensionSet {
    std::array<double, 7> exponents{};
    friend bool operator==(const DimensionSet&, const DimensionSet&) = default;
};

}  // namespace froude
