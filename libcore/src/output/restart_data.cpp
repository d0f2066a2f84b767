#include "froude/core/output/restart_data.hpp"

#include <algorithm>

#include "froude/core/output/xdmf_writer.hpp"

namespace froude {

// The restart file lists its arrays' names separated by spaces, so a solver key's spaces are stored as commas.
void add_solver_states(TimeData& d, std::vector<std::pair<std::string, std::vector<scalar>>> states) {
    for (auto& [key, values] : states) {
        std::string name = "solver:" + key;
        std::replace(name.begin(), name.end(), ' ', ',');
        d.restart.push_back({std::move(name), std::move(values)});
    }
}

std::vector<std::pair<std::string, std::vector<scalar>>> solver_states(const TimeData& d) {
    std::vector<std::pair<std::string, std::vector<scalar>>> out;
    for (const NamedArray& a : d.restart) {
        if (a.name.rfind("solver:", 0) != 0) continue;
        std::string key = a.name.substr(7);
        std::replace(key.begin(), key.end(), ',', ' ');
        out.emplace_back(std::move(key), a.values);
    }
    return out;
}

void add_restart_state(TimeData& d, const Time& time, scalar cumulative_cont_err, std::span<const scalar> phi) {
    d.restart.push_back({"time", time.state()});
    d.restart.push_back({"state", {cumulative_cont_err}});
    d.restart.push_back({"phi", flatten(phi)});
}

std::optional<TimeData> read_restart_state(const std::filesystem::path& time_root, const std::string& time_name, Time& time,
                                           scalar& cumulative_cont_err, std::span<scalar> phi) {
    const auto file = output_dir(time_root) / (time_name + ".h5");
    if (!std::filesystem::exists(file)) return std::nullopt;
    TimeData d = read_time_h5(file);
    const NamedArray* time_state = d.find_restart("time");
    const NamedArray* state = d.find_restart("state");
    const NamedArray* flux = d.find_restart("phi");
    if (!time_state || !state || !flux || time_state->values.size() != 6 || state->values.size() != 1) return std::nullopt;
    FROUDE_REQUIRE(flux->values.size() == phi.size(), file.string() + ": phi of another mesh");
    std::copy(flux->values.begin(), flux->values.end(), phi.begin());
    time.restore(time_state->values);
    cumulative_cont_err = state->values[0];
    return d;
}

void add_old_level(TimeData& d, const VolField<Vec3>& U, const SurfaceField<scalar>& phi) {
    auto keep = [&](std::string key, std::vector<scalar> values) {
        if (values.empty()) values.push_back(0);  // HDF5 keeps no empty datasets; sizes are checked on reading
        d.restart.push_back({std::move(key), std::move(values)});
    };
    keep("U_0", flatten(U.old_time(1)));
    for (std::size_t p = 0; p < U.n_patches(); ++p) keep("U_0:" + U.boundary(p).patch().name, flatten(U.old_boundary(1, p)));
    keep("phi_0", flatten(phi.old_time(1)));
}

bool restore_old_level(const TimeData& d, VolField<Vec3>& U, SurfaceField<scalar>& phi, const std::string& file) {
    const NamedArray* U0 = d.find_restart("U_0");
    if (!U0) return false;
    // Through the fields themselves: U := U^{n-1}, kept as the old time, then U := U^n again.
    const std::vector<Vec3> U_now(U.cells().begin(), U.cells().end());
    std::vector<std::vector<Vec3>> Ub_now;
    for (std::size_t p = 0; p < U.n_patches(); ++p) Ub_now.emplace_back(U.boundary(p).values().begin(), U.boundary(p).values().end());
    const std::vector<scalar> phi_now(phi.faces().begin(), phi.faces().end());
    assign_values<Vec3>(U, unflatten<Vec3>(U0->values), [&](std::size_t p) {
        const NamedArray* a = d.find_restart("U_0:" + U.boundary(p).patch().name);
        FROUDE_REQUIRE(a != nullptr, file + ": no old-time values of U on " + U.boundary(p).patch().name);
        return a->values.size() < 3 ? std::vector<Vec3>{} : unflatten<Vec3>(a->values);
    });
    const NamedArray* phi0 = d.find_restart("phi_0");
    FROUDE_REQUIRE(phi0 && phi0->values.size() == phi_now.size(), file + ": no old-time phi");
    std::copy(phi0->values.begin(), phi0->values.end(), phi.faces().begin());
    U.store_old_time(1);
    phi.store_old_time(1);
    assign_values<Vec3>(U, U_now, [&](std::size_t p) { return Ub_now[p]; });
    std::copy(phi_now.begin(), phi_now.end(), phi.faces().begin());
    return true;
}

}  // namespace froude
