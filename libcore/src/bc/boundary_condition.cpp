#include "froude/core/bc/boundary_condition.hpp"

#include "froude/core/field/field_values.hpp"
#include "froude/core/io/writer.hpp"
#include "froude/core/parallel/communicator.hpp"

namespace froude {

scalar BcContext::sum(scalar v) const { return comm ? comm->sum(v) : v; }

template <class T>
BoundaryCondition<T>::BoundaryCondition(const PolyMesh& mesh, label patch, const Dict& params)
    : mesh_(mesh),
      patch_(patch),
      type_(params.get<std::string>("type")),
      values_(static_cast<std::size_t>(mesh.patches()[static_cast<std::size_t>(patch)].size)),
      params_(params.clone()) {
    params_.remove("value");
}

template <class T>
std::vector<T> BoundaryCondition<T>::sn_grad(std::span<const T> cells) const {
    const auto gc = gradient_coeffs();
    std::vector<T> s = patch_internal(cells);
    for (std::size_t i = 0; i < s.size(); ++i) {
        for (int k = 0; k < n_components_v<T>; ++k) component(s[i], k) = component(gc.internal[i], k) * component(s[i], k) + component(gc.boundary[i], k);
    }
    return s;
}

template <class T>
std::vector<T> BoundaryCondition<T>::patch_internal(std::span<const T> cells) const {
    std::vector<T> v(values_.size());
    const label start = patch().start;
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = cells[static_cast<std::size_t>(mesh_.owner()[static_cast<std::size_t>(start) + i])];
    return v;
}

template <class T>
void BoundaryCondition<T>::geometry_changed() {
    delta_coeffs_.clear();
    normals_.clear();
}

template <class T>
const std::vector<scalar>& BoundaryCondition<T>::delta_coeffs() const {
    if (delta_coeffs_.empty() && !values_.empty()) {
        const auto& n = unit_normals();
        delta_coeffs_.resize(values_.size());
        const auto start = static_cast<std::size_t>(patch().start);
        for (std::size_t i = 0; i < n.size(); ++i) {
            const Vec3 d = mesh_.face_centres()[start + i] - mesh_.cell_centres()[static_cast<std::size_t>(mesh_.owner()[start + i])];
            delta_coeffs_[i] = 1.0 / std::max(dot(n[i], d), 1e-300);
        }
    }
    return delta_coeffs_;
}

template <class T>
const std::vector<Vec3>& BoundaryCondition<T>::unit_normals() const {
    if (normals_.empty() && !values_.empty()) {
        normals_.resize(values_.size());
        const auto start = static_cast<std::size_t>(patch().start);
        for (std::size_t i = 0; i < normals_.size(); ++i) {
            normals_[i] = mesh_.face_areas()[start + i] / std::max(mesh_.face_mag_areas()[start + i], 1e-300);
        }
    }
    return normals_;
}

template <class T>
void BoundaryCondition<T>::init_values(const Dict& params, std::span<const T> cells, bool required) {
    if (const Entry* e = params.find("value")) {
        values_ = read_field_values<T>(*e, values_.size());
    } else if (required) {
        params.at("value");  // throws "missing required key"
    } else {
        values_ = patch_internal(cells);
    }
}

template <class T>
void BoundaryCondition<T>::restore_values(std::span<const T> values) {
    FROUDE_REQUIRE(values.size() == values_.size(), patch().name + ": " + std::to_string(values.size()) + " values for " +
                                                        std::to_string(values_.size()) + " faces");
    values_.assign(values.begin(), values.end());
}

template <class T>
std::string BoundaryCondition<T>::write(int precision, bool binary) const {
    std::string s = write_dict_entries(params_, 2);
    std::string key = "value";
    key.resize(16, ' ');
    s += "        " + key + write_field_values<T>(values_, precision, binary) + ";\n";
    return s;
}

template class BoundaryCondition<scalar>;
template class BoundaryCondition<Vec3>;
template class BoundaryCondition<SymmTensor>;
template class BoundaryCondition<Tensor>;

}  // namespace froude
