#pragma once
// The sources of a case: the entries of constant/fvOptions (OpenFOAM v1912; system/fvOptions is read too) or
// constant/fvModels (OpenFOAM.org), each a dictionary naming its type,
//     spongeOutlet { type spongeLayer; ... }
// built from the registry (an unknown type lists the known ones). `active no;` leaves an entry out. A solver
// calls add() on each equation before solving it, constrain() on the relaxed momentum equation, correct() on
// each field after, state()/restore_state()/write_state() with the solution, and check_fields() once
// with the fields it solves, so that a source on a field the solver does not have is an error, not a no-op.
#include <memory>
#include <string>
#include <vector>

#include "froude/core/sources/fv_source.hpp"

namespace froude {

class FvSources {
public:
    /// No sources.
    FvSources() = default;
    /// Reads the case's sources (none when no such file exists; two of the files at once is an error).
    FvSources(const SourceContext& ctx, const SourceRegistry& registry);

    bool empty() const { return sources_.empty(); }
    std::size_t size() const { return sources_.size(); }
    const FvSource& operator[](std::size_t i) const { return *sources_[i].source; }

    /// Adds every active source on eqn's field; `rho` as FvSource::add.
    template <class T>
    void add(FvMatrix<T>& eqn, const VolField<scalar>* rho = nullptr) const;
    /// Shows every active source on U the relaxed momentum equation before its solve.
    void constrain(const FvMatrix<Vec3>& eqn);
    /// Lets every active source on the field adjust it after its solve.
    template <class T>
    void correct(VolField<T>& field);
    /// The sources' states for the restart file (arrays named "source:<name>:<quantity>"), and back.
    std::vector<NamedArray> state() const;
    void restore_state(const TimeData& data);
    /// Each source's state files in a time directory.
    void write_state(const std::filesystem::path& time_dir) const;
    /// InputError at the source's entry if it names a field not in `solved`.
    void check_fields(const std::vector<std::string>& solved) const;

private:
    struct Item {
        std::unique_ptr<FvSource> source;
        const Dict* dict = nullptr;
    };
    std::vector<Item> sources_;
    const Time* time_ = nullptr;
};

/// Registers libcore's sources and returns the registry (a solver adds its libraries' own).
SourceRegistry core_source_registry();

}  // namespace froude
