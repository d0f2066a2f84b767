#pragma once
// A case directory: its root, the dictionaries read from it (kept so that keys never read can be
// reported at the end of set-up), and its time directories. In a parallel run each process works in
// its processorN/ directory (`use_processor_directory`): time directories and constant/polyMesh are
// read and written there, system/ and the other constant/ dictionaries are the case root's (as
// OpenFOAM reads them).
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "froude/core/io/dictionary.hpp"
#include "froude/core/io/parser.hpp"

namespace froude {

struct RunControl;

class Case {
public:
    explicit Case(std::filesystem::path root);

    /// The case directory (system/, constant/).
    const std::filesystem::path& root() const { return root_; }
    /// Where this process's time directories and constant/polyMesh are: root()/processorN in a
    /// parallel run, else root().
    const std::filesystem::path& time_root() const { return time_root_; }
    /// Works in root()/processor<rank> from now on; InputError naming the directory if it is missing.
    void use_processor_directory(int rank);
    std::string name() const { return root_.filename().string(); }
    const ParseOptions& parse_options() const { return opts_; }

    /// Read (once) and return a case dictionary such as "system/controlDict" (or "0/U": paths
    /// outside system/ and constant/, and constant/polyMesh/, are below time_root()).
    const Dict& dict(const std::string& relative_path);
    bool has_file(const std::string& relative_path) const;

    /// Time directories present (names that read as numbers), in increasing time.
    std::vector<std::pair<double, std::string>> times() const;
    /// The latest time directory's name; "" if there is none.
    std::string latest_time() const;
    /// The time a run starts from (controlDict's startFrom / startTime) and its directory name;
    /// InputError when that time directory does not exist.
    std::pair<double, std::string> start_time(const RunControl& control);

    /// Entries of every dictionary read so far that nobody looked up.
    std::vector<const Entry*> unread_entries() const;
    /// Text listing the unread entries ("warning: system/fvSolution:12: key 'nCorector' was never
    /// read; did you mean 'nCorrectors'?"), empty if none.
    std::string unread_report() const;

private:
    /// The directory `relative_path` lives below.
    const std::filesystem::path& base_of(const std::string& relative_path) const;
    std::filesystem::path root_, time_root_;
    ParseOptions opts_;
    std::map<std::string, std::unique_ptr<Dict>> dicts_;
};

}  // namespace froude
