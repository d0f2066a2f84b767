#pragma once
// Errors Froude raises: InputError for bad case data (names file:line, key path, what was found,
// what was expected, the valid choices and a did-you-mean), NumericalError for divergence and
// invalid geometry. Both are formatted once, by the run, never by the library that throws.
#include <stdexcept>
#include <string>
#include <vector>

namespace froude {

/// Where in Froude's code an error was raised. (SourceLocation is not usable with every
/// compiler Froude supports: clang 14 with libstdc++ 12 lacks it.)
struct SourceLocation {
    const char* file = "";
    int line = 0;
    static constexpr SourceLocation current(const char* file = __builtin_FILE(), int line = __builtin_LINE()) {
        return {file, line};
    }
    const char* file_name() const { return file; }
    int line_number() const { return line; }
};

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
                        SourceLocation where = SourceLocation::current());
    const InputErrorInfo& info() const { return info_; }
    const SourceLocation& where() const { return where_; }

private:
    InputErrorInfo info_;
    SourceLocation where_;
};

/// Several input errors found in one validation pass, reported together.
/// An InputError about a file or directory as a whole (no line): `message`, and what to do.
[[noreturn]] void throw_file_error(const std::string& path, const std::string& message, const std::string& hint = {});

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
                            SourceLocation where = SourceLocation::current());
    const SourceLocation& where() const { return where_; }

private:
    SourceLocation where_;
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
                                       SourceLocation where);

}  // namespace froude

/// Always-on check at API boundaries; `detail` names the offending values.
#define FROUDE_REQUIRE(cond, detail)                                                     \
    do {                                                                                 \
        if (!(cond))                                                                     \
            ::froude::throw_contract_error(#cond, (detail), ::froude::SourceLocation::current()); \
    } while (false)

#ifdef NDEBUG
#define FROUDE_ASSERT(cond) ((void)0)
#else
#define FROUDE_ASSERT(cond) FROUDE_REQUIRE(cond, "")
#endif
