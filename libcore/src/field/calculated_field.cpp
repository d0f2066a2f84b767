#include "froude/core/field/calculated_field.hpp"

#include "froude/core/bc/calculated.hpp"
#include "froude/core/bc/cyclic.hpp"
#include "froude/core/bc/empty.hpp"
#include "froude/core/bc/processor.hpp"

namespace froude {

namespace {
Dict type_dict(const std::string& type) {
    Dict d;
    Token t;
    t.kind = TokenKind::Word;
    t.text = type;
    d.set("type", Tokens{t});
    return d;
}
}  // namespace

template <class T>
VolField<T> calculated_field(std::string name, const PolyMesh& mesh, std::vector<T> cells, DimensionSet dims) {
    static const Dict calculated = type_dict("calculated");
    static const Dict empty = type_dict("empty");
    static const Dict processor = type_dict("processor");
    static const Dict cyclic = type_dict("cyclic");
    typename VolField<T>::Boundary bcs;
    for (std::size_t p = 0; p < mesh.patches().size(); ++p) {
        if (mesh.patches()[p].type == "empty") {
            bcs.push_back(std::make_unique<Empty<T>>(mesh, static_cast<label>(p), empty, cells));
        } else if (mesh.patches()[p].type == "processor") {
            bcs.push_back(std::make_unique<Processor<T>>(mesh, static_cast<label>(p), processor, cells));
        } else if (mesh.patches()[p].type == "cyclic") {
            bcs.push_back(std::make_unique<Cyclic<T>>(mesh, static_cast<label>(p), cyclic, cells));
        } else {
            bcs.push_back(std::make_unique<Calculated<T>>(mesh, static_cast<label>(p), calculated, cells));
        }
    }
    return VolField<T>(std::move(name), mesh, dims, std::move(cells), std::move(bcs));
}

template <class T>
void extrapolate_boundary(VolField<T>& f) {
    const PolyMesh& mesh = f.mesh();
    const auto own = mesh.owner();
    std::vector<T> v;
    for (std::size_t p = 0; p < f.n_patches(); ++p) {
        const Patch& patch = mesh.patches()[p];
        v.resize(f.boundary(p).size());  // 0 on empty patches
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = f.cells()[static_cast<std::size_t>(own[static_cast<std::size_t>(patch.start) + i])];
        f.boundary(p).restore_values(v);
    }
}

template VolField<scalar> calculated_field<scalar>(std::string, const PolyMesh&, std::vector<scalar>, DimensionSet);
template VolField<Vec3> calculated_field<Vec3>(std::string, const PolyMesh&, std::vector<Vec3>, DimensionSet);
template void extrapolate_boundary<scalar>(VolField<scalar>&);
template void extrapolate_boundary<Vec3>(VolField<Vec3>&);

}  // namespace froude
