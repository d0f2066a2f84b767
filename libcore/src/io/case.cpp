#include "froude/core/io/case.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "froude/core/io/file_io.hpp"
#include "froude/core/io/run_control.hpp"
#include "froude/core/util/error.hpp"

namespace froude {

Case::Case(std::filesystem::path root) : root_(std::filesystem::absolute(std::move(root)).lexically_normal()) {
    if (!root_.empty() && root_.filename().empty()) root_ = root_.parent_path();
    if (!std::filesystem::is_directory(root_)) {
        InputErrorInfo info;
        info.pos.file = root_.string();
        info.message = "case directory does not exist";
        info.hint = "give the case with -case DIR";
        throw InputError(std::move(info));
    }
    opts_.case_dir = root_;
    time_root_ = root_;
}

void Case::use_processor_directory(int rank) {
    const auto dir = root_ / ("processor" + std::to_string(rank));
    if (!std::filesystem::is_directory(dir)) {
        throw_file_error(dir.string(), "processor directory missing (" + std::to_string(rank + 1) + " ranks need processor0 ... processor" +
                                           std::to_string(rank) + ")",
                         "run decomposePar with numberOfSubdomains equal to the mpirun rank count");
    }
    time_root_ = dir;
}

const std::filesystem::path& Case::base_of(const std::string& relative_path) const {
    const bool global = relative_path.starts_with("system/") ||
                        (relative_path.starts_with("constant/") && !relative_path.starts_with("constant/polyMesh/"));
    return global ? root_ : time_root_;
}

const Dict& Case::dict(const std::string& relative_path) {
    auto it = dicts_.find(relative_path);
    if (it != dicts_.end()) return *it->second;
    auto d = std::make_unique<Dict>(read_dictionary(base_of(relative_path) / relative_path, opts_));
    return *dicts_.emplace(relative_path, std::move(d)).first->second;
}

bool Case::has_file(const std::string& relative_path) const {
    return find_file_or_gz(base_of(relative_path) / relative_path).has_value();
}

std::vector<std::pair<double, std::string>> Case::times() const {
    std::vector<std::pair<double, std::string>> out;
    for (const auto& e : std::filesystem::directory_iterator(time_root_)) {
        if (!e.is_directory()) continue;
        const std::string n = e.path().filename().string();
        double v = 0;
        auto [p, ec] = std::from_chars(n.data(), n.data() + n.size(), v);
        if (ec == std::errc() && p == n.data() + n.size()) out.emplace_back(v, n);
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string Case::latest_time() const {
    const auto t = times();
    return t.empty() ? std::string() : t.back().second;
}

std::vector<const Entry*> Case::unread_entries() const {
    std::vector<const Entry*> out;
    for (const auto& [name, d] : dicts_) d->collect_unread(out);
    return out;
}

std::string Case::unread_report() const {
    std::string s;
    for (const Entry* e : unread_entries()) {
        std::string rel = e->pos().file;
        const std::string root = root_.string() + "/";
        if (rel.rfind(root, 0) == 0) rel = rel.substr(root.size());
        s += "warning: " + rel + ":" + std::to_string(e->pos().line) + ": key '" + e->key_path() +
             "' was never read";
        if (e->parent()) {
            // Suggest a key the code did read nearby: a likely typo of it.
            std::vector<std::string> read_keys;
            for (std::size_t i = 0; i < e->parent()->size(); ++i) {
                const Entry& other = e->parent()->entry(i);
                if (other.was_read() && &other != e) read_keys.push_back(other.key());
            }
            const std::string guess = did_you_mean(e->key(), read_keys);
            if (!guess.empty()) s += "; did you mean '" + guess + "'?";
        }
        s += "\n";
    }
    return s;
}

std::pair<double, std::string> Case::start_time(const RunControl& control) {
    const auto all = times();
    if (control.start_from != StartFrom::startTime && !all.empty()) {
        return control.start_from == StartFrom::latestTime ? all.back() : all.front();
    }
    for (const auto& t : all) {
        if (std::abs(t.first - control.start_time) <= 1e-12 * std::max(1.0, std::abs(control.start_time))) return t;
    }
    const Entry& e = dict("system/controlDict").at(control.start_from == StartFrom::startTime ? "startTime" : "startFrom");
    std::string have;
    for (const auto& t : all) have += (have.empty() ? "" : ", ") + t.second;
    e.fail("no time directory for the start time", "a time directory of the case (" + (have.empty() ? std::string("none found") : have) + ")");
}

}  // namespace froude
