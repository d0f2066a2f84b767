#pragma once
// A case directory: its root, the dictionaries read from it (kept so that keys never read can be
// reported at the end of set-up), and its time directories.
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

    const std::filesystem::path& root() const { return root_; }
    std::string name() const { return root_.filename().string(); }
    const ParseOptions& parse_options() const { return opts_; }

    /// Read (once) and return a case dictionary such as "system/controlDict".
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
    std::filesystem::path root_;
    ParseOptions opts_;
    std::map<std::string, std::unique_ptr<Dict>> dicts_;
};

}  // namespace froude
