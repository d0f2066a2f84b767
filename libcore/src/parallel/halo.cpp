#include "froude/core/parallel/halo.hpp"

#include <string>

#include "froude/core/util/error.hpp"

namespace froude {

namespace {
int extra_int(const Patch& p, const std::string& key) {
    for (const auto& [k, v] : p.extra) {
        if (k == key) return std::stoi(v);
    }
    throw_file_error("", "processor patch " + p.name + " has no " + key, "a mesh written by decomposePar");
}
}  // namespace

int processor_neighbour(const Patch& p, const Communicator& comm) {
    const int me = extra_int(p, "myProcNo");
    if (me != comm.rank()) {
        throw_file_error("", "processor patch " + p.name + " belongs to processor " + std::to_string(me) + ", read by rank " + std::to_string(comm.rank()),
                         "each rank reads its own processorN directory (run with -parallel under mpirun)");
    }
    const int other = extra_int(p, "neighbProcNo");
    if (other < 0 || other >= comm.size()) {
        throw_file_error("", "processor patch " + p.name + " faces processor " + std::to_string(other) + ", but the run has " +
                                 std::to_string(comm.size()) + " rank(s)",
                         "mpirun -np as many ranks as numberOfSubdomains, with -parallel");
    }
    return other;
}

Halo::Halo(const PolyMesh& mesh, const Communicator& comm) : mesh_(mesh), comm_(comm) {
    for (std::size_t i = 0; i < mesh.patches().size(); ++i) {
        const Patch& p = mesh.patches()[i];
        if (p.type != "processor") continue;
        neighbours_.push_back(processor_neighbour(p, comm));
        patches_.push_back(static_cast<label>(i));
    }
}

namespace {

/// The owner cells' values of patch p's faces, component by component.
template <class T>
std::vector<scalar> pack(const PolyMesh& mesh, const Patch& p, std::span<const T> cells) {
    constexpr int n = n_components_v<T>;
    std::vector<scalar> out;
    out.reserve(static_cast<std::size_t>(p.size * n));
    for (label f = p.start; f < p.start + p.size; ++f) {
        const T& v = cells[static_cast<std::size_t>(mesh.owner()[static_cast<std::size_t>(f)])];
        for (int c = 0; c < n; ++c) out.push_back(component(v, c));
    }
    return out;
}

template <class T>
std::vector<T> unpack(const std::vector<scalar>& buffer) {
    constexpr auto n = static_cast<std::size_t>(n_components_v<T>);
    std::vector<T> out(buffer.size() / n);
    for (std::size_t i = 0; i < out.size(); ++i)
        for (std::size_t c = 0; c < n; ++c) component(out[i], static_cast<int>(c)) = buffer[i * n + c];
    return out;
}

}  // namespace

template <class T>
std::vector<std::vector<T>> Halo::exchange(std::span<const T> cells) const {
    std::vector<std::vector<scalar>> send(patches_.size()), recv(patches_.size());
    for (std::size_t k = 0; k < patches_.size(); ++k) {
        send[k] = pack(mesh_, mesh_.patches()[static_cast<std::size_t>(patches_[k])], cells);
        recv[k].resize(send[k].size());
    }
    comm_.exchange(neighbours_, send, recv);
    std::vector<std::vector<T>> out;
    for (const auto& r : recv) out.push_back(unpack<T>(r));
    return out;
}

template <class T>
std::vector<T> exchange_across(const PolyMesh& mesh, const Patch& p, int neighbour, const Communicator& comm, std::span<const T> cells) {
    std::vector<std::vector<scalar>> send{pack(mesh, p, cells)}, recv(1);
    recv[0].resize(send[0].size());
    const int nbr[1] = {neighbour};
    comm.exchange(nbr, send, recv);
    return unpack<T>(recv[0]);
}

template std::vector<std::vector<scalar>> Halo::exchange<scalar>(std::span<const scalar>) const;
template std::vector<std::vector<Vec3>> Halo::exchange<Vec3>(std::span<const Vec3>) const;
template std::vector<std::vector<SymmTensor>> Halo::exchange<SymmTensor>(std::span<const SymmTensor>) const;
template std::vector<std::vector<Tensor>> Halo::exchange<Tensor>(std::span<const Tensor>) const;
template std::vector<scalar> exchange_across<scalar>(const PolyMesh&, const Patch&, int, const Communicator&, std::span<const scalar>);
template std::vector<Vec3> exchange_across<Vec3>(const PolyMesh&, const Patch&, int, const Communicator&, std::span<const Vec3>);
template std::vector<SymmTensor> exchange_across<SymmTensor>(const PolyMesh&, const Patch&, int, const Communicator&, std::span<const SymmTensor>);
template std::vector<Tensor> exchange_across<Tensor>(const PolyMesh&, const Patch&, int, const Communicator&, std::span<const Tensor>);

}  // namespace froude
