#include "froude/core/util/command_line.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "froude/core/util/error.hpp"

namespace froude {

CommandLine::CommandLine(std::string tool, std::string summary) : tool_(std::move(tool)), summary_(std::move(summary)) {
    option("case", "DIR", "case directory (default: the current directory)");
    flag("help", "print this help and exit");
}

CommandLine& CommandLine::flag(std::string name, std::string help) {
    opts_.push_back({std::move(name), "", std::move(help), false, std::nullopt, false});
    return *this;
}

CommandLine& CommandLine::option(std::string name, std::string value_name, std::string help) {
    opts_.push_back({std::move(name), std::move(value_name), std::move(help), true, std::nullopt, false});
    return *this;
}

CommandLine& CommandLine::argument(std::string name, std::string help) {
    opts_.push_back({std::move(name), "", std::move(help), true, std::nullopt, false, true});
    return *this;
}

CommandLine::Opt* CommandLine::find(const std::string& name) {
    for (auto& o : opts_)
        if (o.name == name) return &o;
    return nullptr;
}

bool CommandLine::parse(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        std::string name = a;
        if (name.rfind("--", 0) == 0) name = name.substr(2);
        else if (name.rfind("-", 0) == 0) name = name.substr(1);
        else name.clear();
        if (name == "h") name = "help";
        Opt* o = name.empty() ? nullptr : find(name);
        if (o && o->positional) o = nullptr;
        if (name.empty()) {
            // A plain word: the next declared argument, if one is still free.
            auto free = std::find_if(opts_.begin(), opts_.end(), [](const Opt& x) { return x.positional && !x.given; });
            if (free != opts_.end()) {
                free->given = true;
                free->value = a;
                continue;
            }
        }
        if (!o) {
            InputErrorInfo info;
            info.message = "unknown command-line argument '" + a + "' for " + tool_;
            std::vector<std::string> names;
            for (const auto& x : opts_) {
                if (x.positional) continue;
                info.choices.push_back("-" + x.name);
                names.push_back(x.name);
            }
            const std::string guess = did_you_mean(name.empty() ? a : name, names);
            if (!guess.empty()) info.hint = "did you mean '-" + guess + "'?";
            throw InputError(std::move(info));
        }
        o->given = true;
        if (o->takes_value) {
            if (i + 1 >= argc) {
                InputErrorInfo info;
                info.message = "option -" + o->name + " needs a value";
                info.expected = "-" + o->name + " " + o->value_name;
                throw InputError(std::move(info));
            }
            o->value = argv[++i];
        }
    }
    if (has("help")) {
        std::cout << help();
        return false;
    }
    return true;
}

bool CommandLine::has(const std::string& name) const {
    for (const auto& o : opts_)
        if (o.name == name) return o.given;
    return false;
}

std::optional<std::string> CommandLine::value(const std::string& name) const {
    for (const auto& o : opts_)
        if (o.name == name) return o.value;
    return std::nullopt;
}

double CommandLine::number(const std::string& name, double fallback) const {
    const auto v = value(name);
    if (!v) return fallback;
    std::size_t used = 0;
    double x = 0;
    try {
        x = std::stod(*v, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != v->size()) {
        InputErrorInfo info;
        info.message = "-" + name + ": not a number: '" + *v + "'";
        throw InputError(info);
    }
    return x;
}

std::string CommandLine::case_dir() const {
    const auto v = value("case");
    return v ? *v : std::filesystem::current_path().string();
}

std::string CommandLine::help() const {
    std::string usage = "Usage: froude " + tool_ + " [OPTIONS]";
    for (const auto& o : opts_) {
        if (o.positional) usage += " [" + o.name + "]";
    }
    std::string s = usage + "\n\n" + summary_ + "\n\n";
    for (const auto& o : opts_) {
        if (!o.positional) continue;
        std::string left = "  " + o.name;
        if (left.size() < 24) left.resize(24, ' ');
        else left += "  ";
        s += left + o.help + "\n";
    }
    s += "\nOptions:\n";
    for (const auto& o : opts_) {
        if (o.positional) continue;
        std::string left = "  -" + o.name + (o.takes_value ? " " + o.value_name : "");
        if (left.size() < 24) left.resize(24, ' ');
        else left += "  ";
        s += left + o.help + "\n";
    }
    s += "\nEvery option may also be written with two dashes (--case DIR).\n";
    return s;
}

namespace {
void (*g_error_exit)(int) = nullptr;
std::string g_error_prefix;

int fail(const std::string& text, int code) {
    std::cerr << (g_error_prefix + text + "\n") << std::flush;  // one write: ranks' messages do not interleave
    if (g_error_exit) g_error_exit(code);
    return code;
}
}  // namespace

void set_error_exit(void (*exit)(int code), std::string message_prefix) {
    g_error_exit = exit;
    g_error_prefix = std::move(message_prefix);
}

int run_tool(const std::function<int()>& body) {
    try {
        return body();
    } catch (const InputErrors& e) {
        return fail(e.what(), 1);
    } catch (const InputError& e) {
        return fail(e.what(), 1);
    } catch (const NumericalError& e) {
        return fail(std::string("error: ") + e.what(), 2);
    } catch (const std::exception& e) {
        return fail(std::string("error: ") + e.what(), 3);
    }
}

}  // namespace froude
