#pragma once
// Command-line options in OpenFOAM's style: `-case DIR`, `-help`, `-latestTime`; the GNU
// spelling `--case DIR` is accepted too. Tools declare their options; an unknown option is an
// error that lists the valid ones.
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace froude {

class CommandLine {
public:
    CommandLine(std::string tool, std::string summary);

    /// A flag (`-name`) or an option with a value (`-name VALUE`).
    CommandLine& flag(std::string name, std::string help);
    CommandLine& option(std::string name, std::string value_name, std::string help);
    /// An optional plain argument (`gmshToFoam mesh.msh`), in declaration order; value(name).
    CommandLine& argument(std::string name, std::string help);

    /// Parses argv. Returns false when -help was given (the help text is then printed).
    /// Throws InputError for an unknown option or a missing value.
    bool parse(int argc, char** argv);

    bool has(const std::string& name) const;
    std::optional<std::string> value(const std::string& name) const;
    /// The option's value as a number, `fallback` if not given; InputError "-name: not a number".
    double number(const std::string& name, double fallback) const;
    /// The case directory: -case DIR, or the current directory.
    std::string case_dir() const;
    std::string help() const;

private:
    struct Opt {
        std::string name, value_name, help;
        bool takes_value = false;
        std::optional<std::string> value;
        bool given = false;
        bool positional = false;
    };
    Opt* find(const std::string& name);
    std::string tool_, summary_;
    std::vector<Opt> opts_;
};

/// Runs a tool's body, printing input and numerical errors in Froude's format; returns the
/// process exit code (0 success, 1 input error, 2 numerical error, 3 other failure).
int run_tool(const std::function<int()>& body);

/// How run_tool ends after printing an error. A parallel run installs one that stops every
/// process (the others would wait forever for the failed one), and a prefix naming the rank.
void set_error_exit(void (*exit)(int code), std::string message_prefix);

}  // namespace froude
