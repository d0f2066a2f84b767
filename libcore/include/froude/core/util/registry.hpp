#pragma once
// Run-time selection by name: a typed registry filled explicitly by each library's
// register_models() (no static self-registration, no macros). An unknown name is an InputError
// that lists the registered names with a did-you-mean; a duplicate name is a programming error.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/util/param_schema.hpp"

namespace froude {

template <class Base, class... Args>
class Registry {
public:
    using Factory = std::function<std::unique_ptr<Base>(Args...)>;

    explicit Registry(std::string what) : what_(std::move(what)) {}

    void add(const std::string& name, Factory factory, ParamSchema schema) {
        FROUDE_REQUIRE(!entries_.count(name), what_ + " '" + name + "' registered twice");
        entries_.emplace(name, Item{std::move(factory), std::move(schema)});
    }
    bool contains(const std::string& name) const { return entries_.count(name) > 0; }
    std::vector<std::string> names() const {
        std::vector<std::string> n;
        for (const auto& [k, v] : entries_) n.push_back(k);
        return n;
    }
    const std::string& what() const { return what_; }
    /// The parameters the named model declares (precondition: contains(name)).
    const ParamSchema& schema(const std::string& name) const { return entries_.at(name).schema; }

    /// Builds the named model; `where` (the entry that named it) locates the error otherwise.
    std::unique_ptr<Base> create(const std::string& name, const Entry& where, Args... args) const {
        return find(name, where).factory(std::forward<Args>(args)...);
    }
    /// As create(), first checking `params` against the model's schema.
    std::unique_ptr<Base> create_checked(const std::string& name, const Entry& where, const Dict& params, Args... args) const {
        const Item& item = find(name, where);
        item.schema.validate(params);
        return item.factory(std::forward<Args>(args)...);
    }

private:
    struct Item {
        Factory factory;
        ParamSchema schema;
    };

    const Item& find(const std::string& name, const Entry& where) const {
        auto it = entries_.find(name);
        if (it == entries_.end()) {
            const std::string guess = did_you_mean(name, names());
            InputErrorInfo info;
            info.pos = where.value_pos();
            info.message = "unknown " + what_ + " '" + name + "'";
            info.key_path = where.key_path();
            info.found = name;
            info.choices = names();
            if (!guess.empty()) info.hint = "did you mean '" + guess + "'?";
            throw InputError(std::move(info));
        }
        return it->second;
    }

    std::string what_;
    std::map<std::string, Item> entries_;
};

}  // namespace froude
