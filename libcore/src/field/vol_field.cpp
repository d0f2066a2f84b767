#include "froude/core/field/vol_field.hpp"

#include "froude/core/util/error.hpp"

namespace froude {

template <class T>
VolField<T>::VolField(std::string name, const PolyMesh& mesh, DimensionSet dims, std::vector<T> cells, Boundary boundary)
    : name_(std::move(name)), mesh_(&mesh), dims_(dims), cells_(std::move(cells)), boundary_(std::move(boundary)) {
    FROUDE_REQUIRE(cells_.size() == static_cast<std::size_t>(mesh.n_cells()),
                   name_ + ": " + std::to_string(cells_.size()) + " values for " + std::to_string(mesh.n_cells()) + " cells");
    FROUDE_REQUIRE(boundary_.size() == mesh.patches().size(), name_ + ": one boundary condition per patch");
}

template <class T>
bool VolField<T>::has_fixed_level() const {
    for (const auto& bc : boundary_)
        if (bc->fixes_value()) return true;  // empty patches never do
    return false;
}

template <class T>
bool VolField<T>::has_coupled_patches() const {
    for (const auto& bc : boundary_)
        if (bc->coupled()) return true;
    return false;
}

template <class T>
void VolField<T>::correct_boundary(const BcContext& ctx) {
    for (auto& bc : boundary_) bc->evaluate(cells_, ctx);
}

template <class T>
void VolField<T>::store_old_time(int levels) {
    FROUDE_REQUIRE(levels >= 1, "at least one old-time level");
    TimeLevel now{cells_, {}};
    for (const auto& bc : boundary_) now.boundary.emplace_back(bc->values().begin(), bc->values().end());
    old_.insert(old_.begin(), std::move(now));
    if (static_cast<int>(old_.size()) > levels) old_.resize(static_cast<std::size_t>(levels));
}

template <class T>
std::span<const T> VolField<T>::old_time(int level) const {
    FROUDE_REQUIRE(level >= 1 && level <= static_cast<int>(old_.size()),
                   name_ + ": old-time level " + std::to_string(level) + " not stored");
    return old_[static_cast<std::size_t>(level - 1)].cells;
}

template <class T>
const typename VolField<T>::TimeLevel& VolField<T>::old_level(int level) const {
    FROUDE_REQUIRE(level >= 1 && level <= static_cast<int>(old_.size()),
                   name_ + ": old-time level " + std::to_string(level) + " not stored");
    return old_[static_cast<std::size_t>(level - 1)];
}

template <class T>
void VolField<T>::set_old_level(int level, TimeLevel values) {
    FROUDE_REQUIRE(level >= 1 && level <= static_cast<int>(old_.size()),
                   name_ + ": old-time level " + std::to_string(level) + " not stored");
    FROUDE_REQUIRE(values.cells.size() == cells_.size() && values.boundary.size() == boundary_.size(),
                   name_ + ": old-time level of another size");
    old_[static_cast<std::size_t>(level - 1)] = std::move(values);
}

template <class T>
std::span<const T> VolField<T>::old_boundary(int level, std::size_t patch) const {
    FROUDE_REQUIRE(level >= 1 && level <= static_cast<int>(old_.size()),
                   name_ + ": old-time level " + std::to_string(level) + " not stored");
    return old_[static_cast<std::size_t>(level - 1)].boundary[patch];
}

template <class T>
SurfaceField<T>::SurfaceField(std::string name, const PolyMesh& mesh, DimensionSet dims, std::vector<T> faces)
    : name_(std::move(name)), mesh_(&mesh), dims_(dims), faces_(std::move(faces)) {
    FROUDE_REQUIRE(faces_.size() == static_cast<std::size_t>(mesh.n_faces()), name_ + ": one value per face");
}

template <class T>
std::span<const T> SurfaceField<T>::patch(std::size_t p) const {
    const Patch& pp = mesh_->patches()[p];
    return std::span<const T>(faces_).subspan(static_cast<std::size_t>(pp.start), static_cast<std::size_t>(pp.size));
}

template <class T>
void SurfaceField<T>::store_old_time(int levels) {
    FROUDE_REQUIRE(levels >= 1, "at least one old-time level");
    old_.insert(old_.begin(), faces_);
    if (static_cast<int>(old_.size()) > levels) old_.resize(static_cast<std::size_t>(levels));
}

template <class T>
std::span<const T> SurfaceField<T>::old_time(int level) const {
    FROUDE_REQUIRE(level >= 1 && level <= static_cast<int>(old_.size()),
                   name_ + ": old-time level " + std::to_string(level) + " not stored");
    return old_[static_cast<std::size_t>(level - 1)];
}

template class VolField<scalar>;
template class VolField<Vec3>;
template class VolField<SymmTensor>;
template class VolField<Tensor>;
template class SurfaceField<scalar>;
template class SurfaceField<Vec3>;

}  // namespace froude
