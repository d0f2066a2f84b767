#include "froude/core/sources/fv_sources.hpp"

#include <algorithm>

namespace froude {

FvSources::FvSources(const SourceContext& ctx, const SourceRegistry& registry) : time_(&ctx.fv.time()) {
    std::vector<std::string> present;
    for (const char* file : {"constant/fvModels", "constant/fvOptions", "system/fvOptions"}) {
        if (ctx.cs.has_file(file)) present.emplace_back(file);
    }
    if (present.empty()) return;
    const Dict& list = ctx.cs.dict(present.front());
    if (present.size() > 1) {
        list.fail("both " + present[0] + " and " + present[1] + " exist: the sources would be read twice", "one source file");
    }
    ctx.log.line("Creating finite volume options from \"" + present.front() + "\"\n");
    for (const std::string& name : list.keys()) {
        const Entry& entry = list.at(name);
        if (name == "FoamFile" || !entry.is_dict()) {
            entry.mark_read();
            continue;  // FoamFile-level values (e.g. a $macro definition) are not sources
        }
        const Dict& d = entry.dict();
        if (!d.get_or<bool>("active", true)) {
            ctx.log.line("Source " + name + " is inactive (active no)");
            continue;
        }
        const Entry& type_entry = d.at("type");
        const auto type = type_entry.get<std::string>();
        ctx.log.line("Selecting finite volume options type " + type);
        ctx.log.line("    Source: " + name);
        auto source = registry.create_checked(type, type_entry, FvSource::coeffs(d, type), ctx, name, d);
        for (const std::string& line : source->summary()) ctx.log.line(line);
        sources_.push_back({std::move(source), &d});
    }
    ctx.log.line("");
}

template <class T>
void FvSources::add(FvMatrix<T>& eqn, const VolField<scalar>* rho) const {
    for (const Item& s : sources_) {
        if (s.source->applies_to(eqn.psi().name(), time_->value())) s.source->add(eqn, rho);
    }
}

void FvSources::constrain(const FvMatrix<Vec3>& eqn) {
    for (const Item& s : sources_) {
        if (s.source->applies_to(eqn.psi().name(), time_->value())) s.source->constrain(eqn);
    }
}

template <class T>
void FvSources::correct(VolField<T>& field) {
    for (const Item& s : sources_) {
        if (s.source->applies_to(field.name(), time_->value())) s.source->correct(field);
    }
}

std::vector<NamedArray> FvSources::state() const {
    std::vector<NamedArray> out;
    for (const Item& s : sources_) {
        for (NamedArray& a : s.source->state()) out.push_back({"source:" + s.source->name() + ":" + a.name, std::move(a.values)});
    }
    return out;
}

void FvSources::restore_state(const TimeData& data) {
    for (const Item& s : sources_) {
        TimeData mine;
        const std::string prefix = "source:" + s.source->name() + ":";
        for (const NamedArray& a : data.restart) {
            if (a.name.rfind(prefix, 0) == 0) mine.restart.push_back({a.name.substr(prefix.size()), a.values});
        }
        s.source->restore_state(mine);
    }
}

void FvSources::write_state(const std::filesystem::path& time_dir) const {
    for (const Item& s : sources_) s.source->write_state(time_dir);
}

void FvSources::check_fields(const std::vector<std::string>& solved) const {
    for (const Item& s : sources_) {
        for (const std::string& f : s.source->fields()) {
            if (std::find(solved.begin(), solved.end(), f) == solved.end()) {
                const Dict& params = FvSource::coeffs(*s.dict, s.source->type());
                const Entry* where = params.find("fields");
                if (!where) where = params.find("injectionRateSuSp");
                (where ? *where : s.dict->at("type"))
                    .fail("source '" + s.source->name() + "' acts on field '" + f + "', which this solver does not solve",
                          "fields of this solver", solved);
            }
        }
    }
}

SourceRegistry core_source_registry() {
    SourceRegistry r("finite volume source");
    register_sources(r);
    return r;
}

template void FvSources::add(FvMatrix<scalar>&, const VolField<scalar>*) const;
template void FvSources::add(FvMatrix<Vec3>&, const VolField<scalar>*) const;
template void FvSources::correct(VolField<scalar>&);
template void FvSources::correct(VolField<Vec3>&);

}  // namespace froude
