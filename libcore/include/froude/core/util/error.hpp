#pragma once
// Errors Froude raises: InputError for bad case data (names file:line, key path, what was found,
// what was expected, the valid choices and a did-you-mean), NumericalError for divergence and
// invalid geometry. Both are formatted once, by the run, never by the library that throws.
#include <source_location>
#include <stdexcept>
#include <string>
#include <vector>

namespace froude {

/// A place in an input file. `file` empty means "not from a file".
struct SourcePos {
    std::string file;
    int line = 0;
    int column = 0;
    std::string str() const;  ///< "file:line:column" or "file:line" or ""
};

struct InputErrorInfo {
    SourcePos pos;
    std::string message;             ///< one line: what is wrong
    std::string key_path;            ///< e.g. "gradSchemes / grad(p)"
    std::string found;               ///< the offending text
    std::string expected;            ///< what would have been accepted
    std::vector<std::string> choices;  ///< valid names, for an unknown choice
    std::string hint;                ///< what to do
};

class InputError : public std::runtime_error {
public:
    explicit InputError(InputErrorInfo info,
                        std::source_location where = std::source_location::current());
    const InputErrorInfo& info() const { return info_; }
    const std::source_location& where() const { return where_; }

private:
    InputErrorInfo info_;
    std::source_location where_;
};

/// Several input errors found in one validation pass, reported together.
class InputErrors : public std::runtime_error {
public:
    explicit InputErrors(std::vector<InputError> errors);
    const std::vector<InputError>& errors() const { return errors_; }

private:
    std::vector<InputError> errors_;
};

class NumericalError : public std::runtime_error {
public:
    explicit NumericalError(const std::string& what,
                            std::source_location where = std::source_location::current());
    const std::source_location& where() const { return where_; }

private:
    std::source_location where_;
};

/// Violated precondition at an API boundary (a programming error, not bad input).
class ContractError : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

/// Text of an input error in Froude's format (STYLE.md section 8).
std::string format_input_error(const InputErrorInfo& info);

/// Levenshtein distance, for did-you-mean suggestions.
int edit_distance(std::string_view a, std::string_view b);
/// The closest of `choices` to `word` if it is close enough to be a likely typo, else "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& choices);

[[noreturn]] void throw_contract_error(const char* condition, const std::string& detail,
                                       std::source_location where);

}  // namespace froude

/// Always-on check at API boundaries; `detail` names the offending values.
#define FROUDE_REQUIRE(cond, detail)                                                     \
    do {                                                                                 \
        if (!(cond))                                                                     \
            ::froude::throw_contract_error(#cond, (detail), std::source_location::current()); \
    } while (false)

#ifdef NDEBUG
#define FROUDE_ASSERT(cond) ((void)0)
#else
#define FROUDE_ASSERT(cond) FROUDE_REQUIRE(cond, "")
#endif
