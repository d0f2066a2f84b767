#include "froude/core/util/error.hpp"

#include <algorithm>
#include <sstream>

namespace froude {

std::string SourcePos::str() const {
    if (file.empty()) return {};
    std::string s = file;
    if (line > 0) {
        s += ":" + std::to_string(line);
        if (column > 0) s += ":" + std::to_string(column);
    }
    return s;
}

std::string format_input_error(const InputErrorInfo& info) {
    std::ostringstream os;
    os << "error: ";
    const std::string where = info.pos.str();
    if (!where.empty()) os << where << ": ";
    os << info.message;
    if (!info.key_path.empty() || !info.found.empty()) {
        os << "\n  in " << (info.key_path.empty() ? std::string("(top level)") : info.key_path);
        if (!info.found.empty()) os << " -> \"" << info.found << "\"";
    }
    if (!info.expected.empty()) os << "\n  expected " << info.expected;
    if (!info.choices.empty()) {
        os << "\n  valid choices: ";
        for (std::size_t i = 0; i < info.choices.size(); ++i) {
            os << (i ? ", " : "") << info.choices[i];
        }
    }
    if (!info.hint.empty()) os << "\n  " << info.hint;
    return os.str();
}

void throw_file_error(const std::string& path, const std::string& message, const std::string& hint) {
    InputErrorInfo info;
    info.pos.file = path;
    info.message = message;
    info.hint = hint;
    throw InputError(info);
}

InputError::InputError(InputErrorInfo info, SourceLocation where)
    : std::runtime_error(format_input_error(info)), info_(std::move(info)), where_(where) {}

static std::string join_errors(const std::vector<InputError>& errors) {
    std::string s;
    for (const auto& e : errors) {
        if (!s.empty()) s += "\n";
        s += e.what();
    }
    return s;
}

InputErrors::InputErrors(std::vector<InputError> errors)
    : std::runtime_error(join_errors(errors)), errors_(std::move(errors)) {}

NumericalError::NumericalError(const std::string& what, SourceLocation where)
    : std::runtime_error(what), where_(where) {}

int edit_distance(std::string_view a, std::string_view b) {
    // Optimal string alignment: insertions, deletions, substitutions and adjacent transpositions
    // ("PGC" -> "PCG") each cost one, which is how people mistype.
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    }
    return d[n][m];
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& choices) {
    std::string best;
    int best_d = 1 << 30;
    for (const auto& c : choices) {
        const int d = edit_distance(word, c);
        if (d < best_d) {
            best_d = d;
            best = c;
        }
    }
    // A typo: at most a third of the word's letters differ (and at least one may).
    const int limit = std::max(1, static_cast<int>(word.size()) / 3);
    return best_d <= limit ? best : std::string();
}

void throw_contract_error(const char* condition, const std::string& detail,
                          SourceLocation where) {
    std::string msg = std::string(where.file_name()) + ":" + std::to_string(where.line_number()) +
                      ": requirement failed: " + condition;
    if (!detail.empty()) msg += " (" + detail + ")";
    throw ContractError(msg);
}

}  // namespace froude
