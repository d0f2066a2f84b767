#include "froude/core/schemes/fv_schemes.hpp"

#include <algorithm>

namespace froude {

std::string section_name(SchemeSection s) {
    switch (s) {
        case SchemeSection::ddt: return "ddtSchemes";
        case SchemeSection::grad: return "gradSchemes";
        case SchemeSection::div: return "divSchemes";
        case SchemeSection::laplacian: return "laplacianSchemes";
        case SchemeSection::interpolation: return "interpolationSchemes";
        case SchemeSection::snGrad: return "snGradSchemes";
    }
    return {};
}

FvSchemes::FvSchemes(const Dict& fv_schemes) : dict_(fv_schemes) {
    // OpenFOAM reads every section's `default` (and fluxRequired) when it reads fvSchemes, so
    // these count as read even when no term uses them.
    for (const SchemeSection s : {SchemeSection::ddt, SchemeSection::grad, SchemeSection::div, SchemeSection::laplacian,
                                  SchemeSection::interpolation, SchemeSection::snGrad}) {
        if (const Dict* d = dict_.sub_or_null(section_name(s))) d->find("default");
    }
    if (const Dict* d = dict_.sub_or_null("fluxRequired")) d->mark_all_read();
    if (const Dict* d = dict_.sub_or_null("d2dt2Schemes")) d->mark_all_read();
}

const Entry& FvSchemes::lookup(SchemeSection section, const std::string& key) const {
    const std::pair<SchemeSection, std::string> req{section, key};
    if (std::find(requested_.begin(), requested_.end(), req) == requested_.end()) requested_.push_back(req);
    const std::string name = section_name(section);
    const Dict& d = dict_.sub(name);
    if (const Entry* e = d.find(key)) return *e;
    const Entry* def = d.find("default");
    const bool none = def && !def->tokens().empty() && def->tokens().front().is_word() &&
                      def->tokens().front().text == "none" && def->tokens().size() == 1;
    if (def && !none) return *def;
    InputErrorInfo info;
    info.pos = def ? def->value_pos() : d.pos();
    info.message = "no scheme for '" + key + "' in " + name;
    info.key_path = d.path();
    info.expected = "an entry '" + key + "' in " + name + (def ? " (the default is none)" : " or a default");
    std::vector<std::string> keys = d.keys();
    info.choices = keys;
    const std::string guess = did_you_mean(key, keys);
    if (!guess.empty()) info.hint = "did you mean '" + guess + "'?";
    throw InputError(std::move(info));
}

std::string FvSchemes::requested_report() const {
    std::string s;
    for (const auto& [section, key] : requested_) {
        std::string line = section_name(section);
        line.resize(22, ' ');
        std::string k = key;
        if (k.size() < 28) k.resize(28, ' ');
        line += k + " ";
        const Dict* d = dict_.sub_or_null(section_name(section));
        const Entry* e = d ? d->find(key) : nullptr;
        if (d && !e) e = d->find("default");
        if (e) {
            for (std::size_t i = 0; i < e->tokens().size(); ++i) line += (i ? " " : "") + e->tokens()[i].spelling();
        }
        s += line + "\n";
    }
    return s;
}

}  // namespace froude
