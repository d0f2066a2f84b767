#include "froude/core/sources/fv_source.hpp"

#include <algorithm>

namespace froude {

FvSource::FvSource(const std::string& name, const Dict& dict, std::vector<std::string> default_fields)
    : name_(name), fields_(std::move(default_fields)) {
    const Dict& c = coeffs(dict, dict.get<std::string>("type"));
    if (fields_.empty()) fields_ = c.get<std::vector<std::string>>("fields");
    if (c.contains("timeStart")) {
        time_start_ = c.get<scalar>("timeStart");
        duration_ = c.get<scalar>("duration");
        if (time_start_ < 0) c.at("timeStart").fail("timeStart must not be negative", "a time >= 0");
        if (duration_ <= 0) c.at("duration").fail("duration must be positive", "a time span > 0");
    }
}

bool FvSource::applies_to(const std::string& field, scalar t) const {
    if (std::find(fields_.begin(), fields_.end(), field) == fields_.end()) return false;
    return time_start_ < 0 || (t >= time_start_ && t <= time_start_ + duration_);
}

void FvSource::add(FvMatrix<scalar>&, const VolField<scalar>*) const {}
void FvSource::add(FvMatrix<Vec3>&, const VolField<scalar>*) const {}
void FvSource::constrain(const FvMatrix<Vec3>&) {}
void FvSource::correct(VolField<scalar>&) {}
void FvSource::correct(VolField<Vec3>&) {}
void FvSource::restore_state(const TimeData&) {}
void FvSource::write_state(const std::filesystem::path&) const {}

const Dict& FvSource::coeffs(const Dict& dict, const std::string& type) {
    const Dict* c = dict.sub_or_null(type + "Coeffs");
    return c ? *c : dict;
}

template <class T>
void FvSource::add_relaxation(FvMatrix<T>& eqn, std::span<const label> cells, std::span<const scalar> c,
                              std::span<const T> target) {
    const auto volumes = eqn.fv().mesh().cell_volumes();
    CsrMatrix& A = eqn.matrix();
    std::vector<T>& source = eqn.source();
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto cell = static_cast<std::size_t>(cells[i]);
        const scalar cv = c[i] * volumes[cell];
        A.diag(cells[i]) += cv;
        source[cell] += cv * target[i];
    }
}

template void FvSource::add_relaxation(FvMatrix<scalar>&, std::span<const label>, std::span<const scalar>, std::span<const scalar>);
template void FvSource::add_relaxation(FvMatrix<Vec3>&, std::span<const label>, std::span<const scalar>, std::span<const Vec3>);

}  // namespace froude
