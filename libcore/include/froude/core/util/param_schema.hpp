#pragma once
// The parameters a selectable model (boundary condition, scheme, solver, ...) declares: key, kind,
// required or default, units, one line of help. The registry checks a model's dictionary against
// its schema before building it (required keys present, values of the declared kind, all problems
// reported together) and prints the schema for `froude help`. Keys a schema does not know are
// left to the unused-key report (a warning, an error under -strict).
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"

namespace froude {

enum class ParamKind {
    word,          ///< a name
    number,        ///< a number
    integer,       ///< an integer
    switch_value,  ///< true/false, on/off, yes/no
    vector3,       ///< (x y z)
    vector_list,   ///< ((x y z) (x y z) ...)
    word_list,     ///< (a b c)
    field,         ///< `uniform v` or `nonuniform List<T> N(...)`
    function1,     ///< a function of time (constant, table, sine, ramps, scale)
    dict,          ///< a sub-dictionary
};

std::string to_string(ParamKind k);

struct ParamSpec {
    std::string key;
    ParamKind kind = ParamKind::word;
    bool required = true;
    std::string default_value;  ///< as text, for help
    std::string units;          ///< "m/s", "" when dimensionless or the field's own
    std::string help;
};

class ParamSchema {
public:
    explicit ParamSchema(std::string model = {}, std::string summary = {});

    ParamSchema& required(std::string key, ParamKind kind, std::string help, std::string units = {});
    ParamSchema& optional(std::string key, ParamKind kind, std::string default_value, std::string help,
                          std::string units = {});

    const std::string& model() const { return model_; }
    const std::string& summary() const { return summary_; }
    const std::vector<ParamSpec>& params() const { return params_; }

    /// InputError(s) for missing required keys and values not of their declared kind.
    void validate(const Dict& dict) const;
    /// "fixedValue: prescribed face value\n  value (field, required) ..."
    std::string help_text() const;

private:
    std::string model_, summary_;
    std::vector<ParamSpec> params_;
};

}  // namespace froude
